/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * Depth images (pcl::sgc::meshDepthImage): procedural frames whose truth is
 * exact - planes, a step, a ball before a wall - rendered by a pinhole camera
 * with Kinect-like noise (sigma = 1.4e-3 z^2, disparity quantized to 1/8
 * pixel).
 */
#include <pcl_sgc/depth_image.h>
#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/self_intersections.h>
#include <pcl_sgc/smart_growing_cells.h>

#include "procedural_depth_scene.h"
#include "util/assert.h"

#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <vector>

namespace {

using pcl::sgc::DepthImage;
using pcl::sgc::TriangleMesh;

constexpr double kFocal = 150.0;    // pixels, for a 160 x 120 frame
constexpr double kKinectFocal = 525.0; // pixels, a Kinect's at 640 x 480
constexpr double kBaseline = 0.075;    // metres, a Kinect's
constexpr double kSigma = 1.4e-3;   // sigma = kSigma z^2

double
sigmaAt(double z)
{
  return kSigma * z * z;
}

/** A surface of the scene: the ray parameter (depth along the view axis) of
 * the first hit of the ray through (u, v), if any. */
using Surface = std::function<std::optional<double>(const Eigen::Vector3d& ray)>;

Eigen::Vector3d
rayOf(double u, double v, std::uint32_t width, std::uint32_t height)
{
  return {(u - 0.5 * (width - 1)) / kFocal, (v - 0.5 * (height - 1)) / kFocal, 1.0};
}

/** The plane n.p = d, seen where it lies in front of the camera. */
Surface
plane(const Eigen::Vector3d& n, double d, std::function<bool(const Eigen::Vector3d&)> inside = {})
{
  return [=](const Eigen::Vector3d& ray) -> std::optional<double> {
    const double t = d / n.dot(ray);
    if (!(t > 0) || (inside && !inside(t * ray)))
      return std::nullopt;
    return t;
  };
}

Surface
ball(const Eigen::Vector3d& centre, double radius)
{
  return [=](const Eigen::Vector3d& ray) -> std::optional<double> {
    // |t ray - c|^2 = r^2, nearest root.
    const double a = ray.squaredNorm(), b = -2 * ray.dot(centre), c = centre.squaredNorm() - radius * radius;
    const double disc = b * b - 4 * a * c;
    if (disc < 0)
      return std::nullopt;
    const double t = (-b - std::sqrt(disc)) / (2 * a);
    return t > 0 ? std::optional<double>(t) : std::nullopt;
  };
}

/** Renders the nearest surface per pixel with noise and quantized disparity;
 * label receives the index of the surface seen (-1 = none). With
 * noise_block > 1 the pixels of each noise_block x noise_block block share
 * one noise draw (errors correlated as a stereo matcher's window makes them). */
DepthImage
render(const std::vector<Surface>& scene, std::uint32_t width, std::uint32_t height, std::uint64_t seed,
       std::vector<int>* label = nullptr, std::uint32_t noise_block = 1)
{
  DepthImage image;
  image.width = width;
  image.height = height;
  image.points.assign(std::size_t(width) * height, Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
  if (label)
    label->assign(image.points.size(), -1);
  std::mt19937_64 random(seed);
  // Box-Muller on the generator's raw bits: the same numbers with every standard library.
  auto gaussian = [&random]() {
    const double u1 = (double(random() >> 11) + 1.0) / 9007199254740993.0;
    const double u2 = double(random() >> 11) / 9007199254740992.0;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  };
  std::vector<double> noises(image.points.size(), 0.0);
  for (std::uint32_t v = 0; v < height; ++v)
    for (std::uint32_t u = 0; u < width; ++u) {
      const Eigen::Vector3d ray = rayOf(u, v, width, height);
      double best = std::numeric_limits<double>::infinity();
      int seen = -1;
      for (std::size_t s = 0; s < scene.size(); ++s)
        if (const auto t = scene[s](ray); t && *t < best) {
          best = *t;
          seen = static_cast<int>(s);
        }
      // Drawn for every pixel: frames differ only where they differ.
      noises[std::size_t(v) * width + u] = gaussian();
      const std::uint32_t u0 = u / noise_block * noise_block, v0 = v / noise_block * noise_block;
      const double noise = noises[std::size_t(v0) * width + u0];
      if (seen < 0)
        continue;
      // Quantized like a Kinect's 640 x 480 disparity (f = 525), whatever the frame's size.
      const double z = best + sigmaAt(best) * noise;
      const double disparity = std::round(8.0 * kKinectFocal * kBaseline / z) / 8.0;
      image.points[std::size_t(v) * width + u] = (kKinectFocal * kBaseline / disparity) * ray;
      if (label)
        (*label)[std::size_t(v) * width + u] = seen;
    }
  return image;
}

bool
mesh(const DepthImage& image, TriangleMesh& out, pcl::sgc::Statistics& statistics,
     std::uint32_t vertices = 1500)
{
  pcl::sgc::Parameters parameters;
  parameters.target_vertices = vertices;
  std::string error;
  const bool ok = pcl::sgc::meshDepthImage(image, parameters, out, statistics, error);
  EXPECT_TRUE(ok) << error;
  return ok;
}

/** Every face turns its front to the sensor at the origin. */
void
expectFacesTheSensor(const TriangleMesh& m)
{
  for (const pcl::sgc::Triangle& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[t[0]];
    const Eigen::Vector3d n = (m.vertices[t[1]] - a).cross(m.vertices[t[2]] - a);
    ASSERT_GT(n.dot(-a), 0.0);
  }
}

void
expectClean(const TriangleMesh& m)
{
  const pcl::sgc::TopologyReport topology = pcl::sgc::computeTopology(m);
  EXPECT_EQ(topology.non_manifold_edges, 0u);
  EXPECT_EQ(topology.non_manifold_vertices, 0u);
  EXPECT_EQ(topology.unreferenced_vertices, 0u);
  EXPECT_TRUE(topology.oriented);
  EXPECT_EQ(pcl::sgc::findSelfIntersections(m).face_pairs, 0u);
  for (const auto& c : topology.per_component)
    EXPECT_EQ(c.genus, 0);
  expectFacesTheSensor(m);
}

/** Median angle between the normals of faces across each interior edge, degrees. */
double
medianDihedral(const TriangleMesh& m)
{
  std::vector<std::pair<std::uint64_t, Eigen::Vector3d>> edges;
  for (const pcl::sgc::Triangle& t : m.triangles) {
    const Eigen::Vector3d n =
        (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).normalized();
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
      edges.emplace_back((a << 32) | b, n);
    }
  }
  std::sort(edges.begin(), edges.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<double> angles;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i)
    if (edges[i].first == edges[i + 1].first)
      angles.push_back(std::acos(std::clamp(edges[i].second.dot(edges[i + 1].second), -1.0, 1.0)) * 180.0 / M_PI);
  std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
  return angles[angles.size() / 2];
}

/** RMS distance of the vertices from the plane n.p = d along the view axis
 * (each vertex lies on its pixel ray by construction), in noise sigmas there. */
double
rmsToPlane(const TriangleMesh& m, const Eigen::Vector3d& n, double d)
{
  double sum = 0;
  for (const Eigen::Vector3d& p : m.vertices) {
    const double truth = d / n.dot(p / p.z());
    sum += std::pow((p.z() - truth) / sigmaAt(truth), 2);
  }
  return std::sqrt(sum / double(m.vertices.size()));
}

} // namespace

TEST(DepthImage, APlaneBecomesOneFlatSheetWithinHalfTheNoise)
{
  // A floor-like plane seen obliquely, from 1.2 m to beyond 4 m.
  const Eigen::Vector3d n(0.0, 1.0, 0.8); // seen from 0.8 m (bottom rows) to 2.5 m (top)
  const DepthImage image = render({plane(n, 1.0)}, 160, 120, 1);
  TriangleMesh m;
  pcl::sgc::Statistics s;
  ASSERT_TRUE(mesh(image, m, s));
  expectClean(m);
  EXPECT_TRUE(s.depth_image);
  EXPECT_EQ(pcl::sgc::computeTopology(m).components, 1u);
  const double rms = rmsToPlane(m, n, 1.0);
  std::printf("plane: %zu vertices, RMS depth error %.3f sigma, median dihedral %.2f deg, noise %.3g\n",
              m.vertices.size(), rms, medianDihedral(m), s.depth_noise);
  EXPECT_LE(rms, 0.5);
  EXPECT_LE(medianDihedral(m), 2.0);
  // The estimate sees the quantization terraces (a 16-sample scatter read 0 on Kinect frames).
  EXPECT_GT(s.depth_noise, 0.3 * kSigma);
  EXPECT_LT(s.depth_noise, 3.0 * kSigma);
}

TEST(DepthImage, CorrelatedNoiseIsMeasuredAndAveraged)
{
  // One tilted plane at 1.5-2.9 m, its noise independent per pixel or shared
  // by 4 x 4 blocks: the estimate finds the correlation area (1 and 16
  // pixels), and the fit averages the correlated errors as well.
  // The expensive-checks build takes a quarter of the pixels and vertices.
  const std::uint32_t shrink = PCL_SGC_EXPENSIVE_CHECKS_ENABLED ? 2 : 1;
  const Eigen::Vector3d n(0.0, 0.4, 1.0);
  for (const std::uint32_t block : {1u, 4u}) {
    const DepthImage image = render({plane(n, 2.0)}, 320 / shrink, 240 / shrink, 7, nullptr, block);
    TriangleMesh m;
    pcl::sgc::Statistics s;
    ASSERT_TRUE(mesh(image, m, s, 3000 / (shrink * shrink)));
    expectClean(m);
    EXPECT_EQ(pcl::sgc::computeTopology(m).components, 1u);
    const double rms = rmsToPlane(m, n, 2.0);
    const pcl::sgc::QualityReport quality = pcl::sgc::computeQuality(m);
    std::printf("plane, noise blocks of %u: correlation area %.1f pixels, RMS %.3f sigma, "
                "dihedral median %.2f p90 %.2f deg\n",
                block, s.depth_noise_pixels, rms, quality.dihedral_median_degrees,
                quality.dihedral_p90_degrees);
    const double area = double(block * block);
    EXPECT_GE(s.depth_noise_pixels, 0.6 * area);
    EXPECT_LE(s.depth_noise_pixels, 1.6 * area);
    EXPECT_LE(rms, block == 1 ? 0.5 : 1.0);
    EXPECT_LE(quality.dihedral_p90_degrees, 12.0);
  }
}

TEST(DepthImage, PiecesWithTooFewIndependentErrorsAreDroppedAndCounted)
{
  // A 16 x 16 pixel square at 1.5 m before a wall at 2.5 m, 8,000 vertices
  // (9.6 pixels each): with independent noise the square (256 pixels, over
  // 24 vertices' worth) is meshed; with noise shared by 4 x 4 blocks it holds
  // 16 independent errors, under the 24 a piece needs, and is dropped and
  // counted.
  // The expensive-checks build takes a quarter of the pixels and vertices
  // (the same pixels per vertex).
  const std::uint32_t shrink = PCL_SGC_EXPENSIVE_CHECKS_ENABLED ? 2 : 1;
  const auto square = [](const Eigen::Vector3d& p) {
    return std::abs(p.x() / p.z() * kFocal) < 8.0 && std::abs(p.y() / p.z() * kFocal) < 8.0;
  };
  for (const std::uint32_t block : {1u, 4u}) {
    std::vector<int> label;
    const DepthImage image = render({plane({0, 0, 1}, 2.5), plane({0, 0, 1}, 1.5, square)},
                                    320 / shrink, 240 / shrink, 8, &label, block);
    const std::size_t square_pixels = std::size_t(std::count(label.begin(), label.end(), 1));
    TriangleMesh m;
    pcl::sgc::Statistics s;
    ASSERT_TRUE(mesh(image, m, s, 8000 / (shrink * shrink)));
    expectClean(m);
    std::size_t near = 0;
    for (const Eigen::Vector3d& p : m.vertices)
      near += p.z() < 2.0 ? 1 : 0;
    if (block == 1) {
      EXPECT_EQ(pcl::sgc::computeTopology(m).components, 2u);
      EXPECT_GT(near, 0u);
      EXPECT_EQ(s.depth_dropped_regions, 0u);
    } else {
      EXPECT_EQ(pcl::sgc::computeTopology(m).components, 1u);
      EXPECT_EQ(near, 0u);
      EXPECT_EQ(s.depth_dropped_regions, 1u);
      EXPECT_GE(s.depth_dropped_pixels, square_pixels);
    }
  }
}

TEST(DepthImage, AStepCutsTheSurfaceIntoTwoPieces)
{
  // Left half at 1.5 m, right half at 2.5 m: no face may span the jump.
  const auto left = [](const Eigen::Vector3d& p) { return p.x() / p.z() < 0.0; };
  const auto right = [](const Eigen::Vector3d& p) { return p.x() / p.z() >= 0.0; };
  const DepthImage image =
      render({plane({0, 0, 1}, 1.5, left), plane({0, 0, 1}, 2.5, right)}, 160, 120, 2);
  TriangleMesh m;
  pcl::sgc::Statistics s;
  ASSERT_TRUE(mesh(image, m, s));
  expectClean(m);
  EXPECT_EQ(pcl::sgc::computeTopology(m).components, 2u);
  for (const pcl::sgc::Triangle& t : m.triangles) {
    const bool near = m.vertices[t[0]].z() < 2.0;
    EXPECT_EQ(m.vertices[t[1]].z() < 2.0, near);
    EXPECT_EQ(m.vertices[t[2]].z() < 2.0, near);
  }
}

TEST(DepthImage, ABallBeforeAWallStaysSeparateAndRound)
{
  const Eigen::Vector3d centre(0.05, 0.0, 1.6);
  const double radius = 0.25;
  std::vector<int> label;
  const DepthImage image = render({plane({0, 0, 1}, 2.6), ball(centre, radius)}, 160, 120, 3, &label);
  TriangleMesh m;
  pcl::sgc::Statistics s;
  ASSERT_TRUE(mesh(image, m, s, 2500));
  expectClean(m);
  // Two pieces: the wall (with the ball's outline and shadow cut out) and the ball.
  const pcl::sgc::TopologyReport topology = pcl::sgc::computeTopology(m);
  EXPECT_EQ(topology.components, 2u);
  std::size_t on_ball = 0;
  double sum = 0;
  for (const pcl::sgc::Triangle& t : m.triangles) {
    int kinds = 0;
    for (const std::uint32_t v : t)
      kinds |= m.vertices[v].z() < 2.2 ? 1 : 2;
    EXPECT_NE(kinds, 3) << "a face joins the ball and the wall";
  }
  double bias = 0;
  for (const Eigen::Vector3d& p : m.vertices)
    if (p.z() < 2.2) {
      ++on_ball;
      const double d = ((p - centre).norm() - radius) / sigmaAt(p.z());
      sum += d * d;
      bias += d;
    }
  ASSERT_GT(on_ball, 50u);
  const double rms = std::sqrt(sum / double(on_ball));
  std::printf("ball: %zu vertices, RMS distance %.3f sigma, mean %.3f sigma\n", on_ball, rms,
              bias / double(on_ball));
  // Plane fits and the smoothing flatten a curved patch a little: 2.23 sigma
  // RMS (of which a mean of 2.16 sigma inwards) at 230 vertices when this was
  // written, where the plane above is within 0.07 sigma (docs/algorithm.md,
  // Depth images).
  EXPECT_LE(rms, 2.5);
}

TEST(DepthImage, AnOrthographicGridIsNoDepthImage)
{
  DepthImage image;
  image.width = 20;
  image.height = 10;
  for (std::uint32_t v = 0; v < image.height; ++v)
    for (std::uint32_t u = 0; u < image.width; ++u)
      image.points.emplace_back(0.01 * u, 0.01 * v, 1.0 + 0.2 * std::sin(0.3 * u));
  std::string why;
  EXPECT_FALSE(pcl::sgc::isPinholeDepthImage(image, why));
  EXPECT_NE(why.find("pixel rays"), std::string::npos) << why;
  TriangleMesh m;
  pcl::sgc::Statistics s;
  std::string error;
  EXPECT_FALSE(pcl::sgc::meshDepthImage(image, pcl::sgc::Parameters(), m, s, error));
  EXPECT_TRUE(m.triangles.empty());
  EXPECT_FALSE(error.empty());
}

TEST(DepthImage, TheSameSeedGivesTheSameMesh)
{
  const DepthImage image = render({plane({0, 0, 1}, 2.6), ball({0.0, 0.05, 1.5}, 0.3)}, 160, 120, 4);
  TriangleMesh a, b;
  pcl::sgc::Statistics s;
  ASSERT_TRUE(mesh(image, a, s));
  ASSERT_TRUE(mesh(image, b, s));
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles, b.triangles);
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
    ASSERT_EQ(a.vertices[i], b.vertices[i]);
}

TEST(DepthImage, CancellingGivesAValidMesh)
{
  const DepthImage image = render({plane({0, 0, 1}, 2.0)}, 160, 120, 5);
  pcl::sgc::Parameters parameters;
  parameters.target_vertices = 2000;
  int calls = 0;
  TriangleMesh m;
  pcl::sgc::Statistics s;
  std::string error;
  pcl::sgc::meshDepthImage(image, parameters, m, s, error, [&calls](const pcl::sgc::Progress& p) {
    EXPECT_GE(p.fraction, 0.0);
    EXPECT_LE(p.fraction, 1.0);
    ++calls;
    return false;
  });
  EXPECT_EQ(calls, 1);
  EXPECT_TRUE(s.cancelled);
  if (!m.triangles.empty())
    expectClean(m);
}

TEST(DepthImage, TheClassMeshesAnOrganizedFrameAsADepthImage)
{
  const DepthImage image = render({plane({0, 0, 1}, 2.6), ball({0.0, 0.0, 1.5}, 0.3)}, 160, 120, 6);
  pcl::PointCloud<pcl::PointXYZRGB>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZRGB>(160, 120));
  for (std::size_t i = 0; i < image.points.size(); ++i) {
    pcl::PointXYZRGB& p = (*cloud)[i];
    p.getVector3fMap() = image.points[i].cast<float>();
    p.r = 200;
    p.g = p.z < 2.0f ? 20 : 100;
    p.b = 10;
  }
  cloud->is_dense = false;
  pcl::SmartGrowingCells<pcl::PointXYZRGB> sgc;
  sgc.setTargetVertices(1500);
  sgc.setInputCloud(cloud);
  pcl::PolygonMesh out;
  sgc.reconstruct(out);
  ASSERT_FALSE(out.polygons.empty());
  EXPECT_TRUE(sgc.getStatistics().depth_image);
  expectClean(sgc.getTriangleMesh());
  // Off: the same frame as any cloud.
  sgc.setDepthImage(false);
  sgc.reconstruct(out);
  ASSERT_FALSE(out.polygons.empty());
  EXPECT_FALSE(sgc.getStatistics().depth_image);
}

TEST(DepthImage, TheProceduralSceneMeetsIssue17)
{
  // Floor, wall, box and ball, 640 x 480, Kinect noise and quantization
  // (test/procedural_depth_scene.h), meshed as pcl_sgc_reconstruct would at
  // 20,000 vertices; the expensive-checks build (Debug, every mesh operation
  // checked) takes a 320 x 240 frame at 5,000 vertices and checks the truths,
  // not the figures.
  pcl::sgc::test::DepthSceneSettings settings;
  if (PCL_SGC_EXPENSIVE_CHECKS_ENABLED) {
    settings.width = 320;
    settings.height = 240;
  }
  const pcl::sgc::test::ProceduralDepthScene scene(settings);
  const pcl::sgc::test::DepthFrame frame = scene.render(1);
  DepthImage image;
  image.width = frame.cloud.width;
  image.height = frame.cloud.height;
  for (const pcl::PointXYZ& p : frame.cloud)
    image.points.emplace_back(p.x, p.y, p.z);
  TriangleMesh m;
  pcl::sgc::Statistics s;
  ASSERT_TRUE(mesh(image, m, s, PCL_SGC_EXPENSIVE_CHECKS_ENABLED ? 5000 : 20000));
  expectClean(m);
  const pcl::sgc::test::DepthSceneScore score = scene.score(m);
  EXPECT_EQ(score.faces_joining_objects, 0u);
  for (int object = 1; object < pcl::sgc::test::kSceneObjects; ++object)
    EXPECT_EQ(score.components_per_object[object], 1u) << "object " << object;
  if (PCL_SGC_EXPENSIVE_CHECKS_ENABLED)
    return;
  EXPECT_LE(score.rms_distance_over_sigma, 0.5);
  const pcl::sgc::QualityReport quality = pcl::sgc::computeQuality(m);
  const pcl::sgc::ViewReport view = pcl::sgc::computeView(m, Eigen::Vector3d::Zero());
  std::printf("scene: RMS %.3f sigma, dihedral median %.2f p90 %.2f deg, edge-on %.2f %%\n",
              score.rms_distance_over_sigma, quality.dihedral_median_degrees, quality.dihedral_p90_degrees,
              100.0 * view.edge_on_area_fraction);
  EXPECT_LE(quality.dihedral_median_degrees, 2.0);
  EXPECT_LE(quality.dihedral_p90_degrees, 12.0);
  EXPECT_LE(view.edge_on_area_fraction, 0.02);
  EXPECT_EQ(pcl::sgc::computeTopology(m).small_components, 0u);
}
