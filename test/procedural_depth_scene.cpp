/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "procedural_depth_scene.h"

#include <boost/pending/disjoint_sets.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <utility>

namespace pcl {
namespace sgc {
namespace test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kFloorY = 1.0;
constexpr double kWallZ = 4.0;

const Eigen::AlignedBox2d kFloor(Eigen::Vector2d(-2.5, 0.8), Eigen::Vector2d(2.5, 3.3)); // x, z
const Eigen::AlignedBox2d kWall(Eigen::Vector2d(-2.5, -3.0), Eigen::Vector2d(2.5, 1.0)); // x, y
const Eigen::AlignedBox3d kBox(Eigen::Vector3d(-1.0, 0.3, 2.4), Eigen::Vector3d(-0.4, 0.9, 2.9));
const Eigen::Vector3d kSphereCentre(0.7, 0.55, 2.7);
constexpr double kSphereRadius = 0.35;

/** Distance from p to the rectangle of the plane coordinate[axis] = level whose other two
 * coordinates (in order) lie in extent. */
double
rectangleDistance(const Eigen::Vector3d& p,
                  int axis,
                  double level,
                  const Eigen::AlignedBox2d& extent)
{
  const Eigen::Vector2d in_plane(p[axis == 0 ? 1 : 0], p[axis == 2 ? 1 : 2]);
  return std::hypot(p[axis] - level, extent.exteriorDistance(in_plane));
}

/** Distance from p to the surface of the box (from inside: to its nearest face). */
double
boxDistance(const Eigen::Vector3d& p)
{
  if (!kBox.contains(p))
    return kBox.exteriorDistance(p);
  return std::min((p - kBox.min()).minCoeff(), (kBox.max() - p).minCoeff());
}

/** The smallest t > 0 with t r in the box, or NaN (slab test; r.z() = 1). */
double
boxHit(const Eigen::Vector3d& r)
{
  const Eigen::Array3d t1 = kBox.min().array() / r.array();
  const Eigen::Array3d t2 = kBox.max().array() / r.array();
  const double t_near = t1.min(t2).maxCoeff();
  const double t_far = t1.max(t2).minCoeff();
  return t_near <= t_far && t_near > 0.0 ? t_near : kNaN;
}

/** The smallest t > 0 with t r on the sphere, or NaN. */
double
sphereHit(const Eigen::Vector3d& r)
{
  const double a = r.squaredNorm();
  const double b = r.dot(kSphereCentre);
  const double c = kSphereCentre.squaredNorm() - kSphereRadius * kSphereRadius;
  const double discriminant = b * b - a * c;
  if (discriminant < 0.0)
    return kNaN;
  const double t = (b - std::sqrt(discriminant)) / a;
  return t > 0.0 ? t : kNaN;
}

/** Standard normal deviate by Box-Muller (std::normal_distribution differs between
 * standard libraries). */
double
standardNormal(std::mt19937& rng)
{
  constexpr double kScale = 1.0 / 4294967296.0;
  const double u1 = (static_cast<double>(rng()) + 0.5) * kScale;
  const double u2 = (static_cast<double>(rng()) + 0.5) * kScale;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

/** Per object, the components (faces sharing a vertex) holding a vertex nearest to it. */
std::array<std::size_t, kSceneObjects>
componentsPerObject(const TriangleMesh& mesh, const std::vector<SceneObject>& nearest)
{
  boost::disjoint_sets_with_storage<> components(mesh.vertices.size());
  for (const Triangle& t : mesh.triangles) {
    components.union_set(t[0], t[1]);
    components.union_set(t[0], t[2]);
  }
  std::set<std::pair<int, std::size_t>> object_components;
  for (const Triangle& t : mesh.triangles)
    for (const std::uint32_t v : t)
      object_components.emplace(static_cast<int>(nearest[v]), components.find_set(v));
  std::array<std::size_t, kSceneObjects> counts{};
  for (const auto& [object, component] : object_components)
    ++counts[object];
  return counts;
}

} // namespace

ProceduralDepthScene::ProceduralDepthScene(const DepthSceneSettings& settings) : settings_(settings)
{}

double
ProceduralDepthScene::focalLength() const
{
  return 525.0 * settings_.width / 640.0;
}

Eigen::Vector2d
ProceduralDepthScene::principalPoint() const
{
  return {0.5 * (settings_.width - 1), 0.5 * (settings_.height - 1)};
}

Eigen::Vector3d
ProceduralDepthScene::ray(int u, int v) const
{
  const Eigen::Vector2d c = principalPoint();
  return {(u - c.x()) / focalLength(), (v - c.y()) / focalLength(), 1.0};
}

double
ProceduralDepthScene::noiseSigma(double z) const
{
  return kSigmaPerZ2 * z * z;
}

double
ProceduralDepthScene::quantizedDepth(double z) const
{
  const double fb = focalLength() * kBaseline;
  return fb / (std::round(fb / z / kDisparityStep) * kDisparityStep);
}

SceneObject
ProceduralDepthScene::trace(const Eigen::Vector3d& r, double& z)
{
  SceneObject hit = SceneObject::none;
  z = kNaN;
  const auto consider = [&](double t, SceneObject object) {
    if (t > 0.0 && !(t >= z)) {
      z = t;
      hit = object;
    }
  };
  if (r.y() > 0.0) {
    const double t = kFloorY / r.y();
    if (kFloor.contains(Eigen::Vector2d(t * r.x(), t)))
      consider(t, SceneObject::floor);
  }
  if (kWall.contains(Eigen::Vector2d(kWallZ * r.x(), kWallZ * r.y())))
    consider(kWallZ, SceneObject::wall);
  consider(boxHit(r), SceneObject::box);
  consider(sphereHit(r), SceneObject::sphere);
  return hit;
}

double
ProceduralDepthScene::distance(const Eigen::Vector3d& p, SceneObject* nearest)
{
  const double distances[] = {rectangleDistance(p, 1, kFloorY, kFloor),
                              rectangleDistance(p, 2, kWallZ, kWall),
                              boxDistance(p),
                              std::abs((p - kSphereCentre).norm() - kSphereRadius)};
  const auto best = std::min_element(std::begin(distances), std::end(distances));
  if (nearest)
    *nearest = static_cast<SceneObject>(1 + (best - std::begin(distances)));
  return *best;
}

DepthSceneScore
ProceduralDepthScene::score(const TriangleMesh& mesh) const
{
  DepthSceneScore result;
  std::vector<SceneObject> nearest(mesh.vertices.size(), SceneObject::none);
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const Triangle& t : mesh.triangles)
    for (const std::uint32_t v : t)
      used[v] = true;
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (!used[v])
      continue;
    const double ratio = distance(mesh.vertices[v], &nearest[v]) / noiseSigma(mesh.vertices[v].z());
    sum += ratio * ratio;
    ++count;
  }
  for (const Triangle& t : mesh.triangles)
    result.faces_joining_objects +=
        nearest[t[0]] != nearest[t[1]] || nearest[t[0]] != nearest[t[2]] ? 1 : 0;
  result.components_per_object = componentsPerObject(mesh, nearest);
  result.rms_distance_over_sigma = count > 0 ? std::sqrt(sum / count) : kNaN;
  return result;
}

DepthFrame
ProceduralDepthScene::render(std::uint32_t seed) const
{
  std::mt19937 rng(seed);
  DepthFrame frame;
  const auto width = static_cast<std::uint32_t>(settings_.width);
  const auto height = static_cast<std::uint32_t>(settings_.height);
  frame.cloud.resize(width, height);
  frame.cloud.is_dense = false;
  frame.cloud.sensor_origin_.setZero();
  frame.label.assign(frame.cloud.size(), SceneObject::none);
  frame.truth.assign(frame.cloud.size(), Eigen::Vector3d::Constant(kNaN));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < settings_.height; ++v)
    for (int u = 0; u < settings_.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      const Eigen::Vector3d r = ray(u, v);
      double z = kNaN;
      frame.label[i] = trace(r, z);
      frame.cloud[i] = pcl::PointXYZ(nan, nan, nan);
      if (frame.label[i] == SceneObject::none)
        continue;
      frame.truth[i] = z * r;
      double measured = z + settings_.noise_scale * noiseSigma(z) * standardNormal(rng);
      if (settings_.quantize)
        measured = quantizedDepth(measured);
      if (z > kMaxDepth || !(measured > 0.0 && measured <= kMaxDepth))
        continue;
      const Eigen::Vector3f point = (measured * r).cast<float>();
      frame.cloud[i] = pcl::PointXYZ(point.x(), point.y(), point.z());
    }
  return frame;
}

} // namespace test
} // namespace sgc
} // namespace pcl
