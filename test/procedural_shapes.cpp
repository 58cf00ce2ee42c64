/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "procedural_shapes.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace pcl {
namespace sgc {
namespace test {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;

/** Uniform unit vector: z uniform in [-1, 1], azimuth uniform (Archimedes). */
Eigen::Vector3d
uniformDirection(SplitMix64& rng)
{
  const double z = rng.uniform(-1.0, 1.0);
  const double phi = rng.uniform(0.0, kTwoPi);
  const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {s * std::cos(phi), s * std::sin(phi), z};
}

/** Flips the faces of a closed, star-shaped (about the origin) mesh that point inwards. */
void
orientOutwards(TriangleMesh& mesh)
{
  for (Triangle& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d& b = mesh.vertices[t[1]];
    const Eigen::Vector3d& c = mesh.vertices[t[2]];
    if ((b - a).cross(c - a).dot(a + b + c) < 0.0)
      std::swap(t[1], t[2]);
  }
}

/** The 12 vertices and 20 faces of the icosahedron inscribed in the unit sphere. */
TriangleMesh
icosahedron()
{
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh mesh;
  for (const double s : {-1.0, 1.0})
    for (const double t : {-phi, phi}) {
      mesh.vertices.emplace_back(0.0, s, t);
      mesh.vertices.emplace_back(s, t, 0.0);
      mesh.vertices.emplace_back(t, 0.0, s);
    }
  // faces = triples of mutually adjacent vertices (adjacent = at the edge length 2)
  const auto adjacent = [&](std::size_t i, std::size_t j) {
    return std::abs((mesh.vertices[i] - mesh.vertices[j]).norm() - 2.0) < 1e-9;
  };
  const std::size_t n = mesh.vertices.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k)
        if (adjacent(i, j) && adjacent(j, k) && adjacent(i, k))
          mesh.triangles.push_back({static_cast<std::uint32_t>(i),
                                    static_cast<std::uint32_t>(j),
                                    static_cast<std::uint32_t>(k)});
  for (Eigen::Vector3d& v : mesh.vertices)
    v.normalize();
  return mesh;
}

/** Splits every face in four through its edge midpoints, projected on the unit sphere. */
TriangleMesh
subdivideOnSphere(const TriangleMesh& mesh)
{
  TriangleMesh result;
  result.vertices = mesh.vertices;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
  const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const auto key = std::minmax(a, b);
    const auto found = midpoints.find(key);
    if (found != midpoints.end())
      return found->second;
    const auto index = static_cast<std::uint32_t>(result.vertices.size());
    result.vertices.push_back((mesh.vertices[a] + mesh.vertices[b]).normalized());
    midpoints.emplace(key, index);
    return index;
  };
  for (const Triangle& t : mesh.triangles) {
    const std::uint32_t ab = midpoint(t[0], t[1]);
    const std::uint32_t bc = midpoint(t[1], t[2]);
    const std::uint32_t ca = midpoint(t[2], t[0]);
    result.triangles.push_back({t[0], ab, ca});
    result.triangles.push_back({ab, t[1], bc});
    result.triangles.push_back({ca, bc, t[2]});
    result.triangles.push_back({ab, bc, ca});
  }
  return result;
}

/** Two triangles per cell of a cols x rows vertex lattice; wrap closes it in both directions. */
std::vector<Triangle>
latticeTriangles(int cols, int rows, bool wrap)
{
  const int cells_u = wrap ? cols : cols - 1;
  const int cells_v = wrap ? rows : rows - 1;
  const auto index = [&](int i, int j) {
    return static_cast<std::uint32_t>((j % rows) * cols + (i % cols));
  };
  std::vector<Triangle> triangles;
  for (int j = 0; j < cells_v; ++j)
    for (int i = 0; i < cells_u; ++i) {
      triangles.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1)});
      triangles.push_back({index(i, j), index(i + 1, j + 1), index(i, j + 1)});
    }
  return triangles;
}

} // namespace

std::uint64_t
SplitMix64::next()
{
  state_ += 0x9e3779b97f4a7c15ULL;
  std::uint64_t z = state_;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double
SplitMix64::uniform()
{
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

double
SplitMix64::uniform(double lo, double hi)
{
  return lo + (hi - lo) * uniform();
}

Points
withNoise(Points points, double sigma, std::uint64_t seed)
{
  SplitMix64 random(seed);
  const auto gaussian = [&random] {
    const double radius = std::sqrt(-2.0 * std::log(1.0 - random.uniform()));
    return radius * std::cos(kTwoPi * random.uniform());
  };
  for (Eigen::Vector3d& p : points)
    p += sigma * Eigen::Vector3d(gaussian(), gaussian(), gaussian());
  return points;
}

Points
sampleSphere(std::size_t n, double radius, const Eigen::Vector3d& center, std::uint64_t seed)
{
  SplitMix64 rng(seed);
  Points points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    points.push_back(center + radius * uniformDirection(rng));
  return points;
}

Points
sampleEllipsoid(std::size_t n, const Eigen::Vector3d& radii, std::uint64_t seed)
{
  // The map d -> radii .* d scales the area element by prod(radii) * |d ./ radii|, so a
  // uniform direction accepted with probability |d ./ radii| * min(radii) is area-uniform.
  SplitMix64 rng(seed);
  const double min_radius = radii.minCoeff();
  Points points;
  points.reserve(n);
  while (points.size() < n) {
    const Eigen::Vector3d d = uniformDirection(rng);
    if (rng.uniform() * (1.0 / min_radius) <= d.cwiseQuotient(radii).norm())
      points.push_back(radii.cwiseProduct(d));
  }
  return points;
}

Points
sampleTorus(std::size_t n, double R, double r, std::uint64_t seed)
{
  // The area element is proportional to R + r cos(v): rejection on v.
  SplitMix64 rng(seed);
  Points points;
  points.reserve(n);
  while (points.size() < n) {
    const double u = rng.uniform(0.0, kTwoPi);
    const double v = rng.uniform(0.0, kTwoPi);
    if (rng.uniform() * (R + r) > R + r * std::cos(v))
      continue;
    const double ring = R + r * std::cos(v);
    points.emplace_back(ring * std::cos(u), ring * std::sin(u), r * std::sin(v));
  }
  return points;
}

Points
sampleCube(std::size_t n, double edge, std::uint64_t seed)
{
  SplitMix64 rng(seed);
  const double h = edge / 2.0;
  Points points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int face = std::min(5, static_cast<int>(rng.uniform() * 6.0));
    const int axis = face / 2;
    Eigen::Vector3d p;
    p[axis] = (face % 2) ? h : -h;
    p[(axis + 1) % 3] = rng.uniform(-h, h);
    p[(axis + 2) % 3] = rng.uniform(-h, h);
    points.push_back(p);
  }
  return points;
}

Points
samplePlanarPatch(std::size_t n, double size, std::uint64_t seed)
{
  SplitMix64 rng(seed);
  const double h = size / 2.0;
  Points points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = rng.uniform(-h, h);
    const double y = rng.uniform(-h, h);
    points.emplace_back(x, y, 0.0);
  }
  return points;
}

Points
sampleLopsidedSphere(std::size_t n, double ratio, std::uint64_t seed)
{
  SplitMix64 rng(seed);
  Points points;
  points.reserve(n);
  while (points.size() < n) {
    const Eigen::Vector3d d = uniformDirection(rng);
    if (d.x() >= 0.0 || rng.uniform(0.0, ratio) < 1.0)
      points.push_back(d);
  }
  return points;
}

std::vector<PatchHole>
holedPatchHoles()
{
  return {{-0.4, -0.3, 0.18}, {0.35, -0.2, 0.15}, {0.0, 0.45, 0.2}};
}

double
wavyHeight(double x, double y)
{
  return 0.1 * std::sin(3.0 * x) * std::cos(2.0 * y);
}

Points
sampleHoledPatch(std::size_t n, std::uint64_t seed)
{
  SplitMix64 rng(seed);
  const std::vector<PatchHole> holes = holedPatchHoles();
  Points points;
  points.reserve(n);
  while (points.size() < n) {
    const double x = rng.uniform(-1.0, 1.0);
    const double y = rng.uniform(-1.0, 1.0);
    const bool in_hole = std::any_of(holes.begin(), holes.end(), [&](const PatchHole& h) {
      return std::hypot(x - h.x, y - h.y) < h.radius;
    });
    if (!in_hole)
      points.emplace_back(x, y, wavyHeight(x, y));
  }
  return points;
}

double
blobRadius(const Eigen::Vector3d& direction, double radius)
{
  const double x = direction.x(), y = direction.y(), z = direction.z();
  const double harmonics = 0.1 * x + 0.12 * (3.0 * z * z - 1.0) / 2.0 + 0.15 * x * y +
                           0.08 * (x * x * x - 3.0 * x * y * y);
  return radius * (1.0 + harmonics);
}

Points
sampleBlob(std::size_t n, double radius, std::uint64_t seed)
{
  SplitMix64 rng(seed);
  Points points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d d = uniformDirection(rng);
    points.push_back(blobRadius(d, radius) * d);
  }
  return points;
}

double
sphereDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& center, double radius)
{
  return std::abs((p - center).norm() - radius);
}

double
ellipsoidDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& radii)
{
  // Closest point x_i = a_i^2 p_i / (a_i^2 + t), with t the root of
  // g(t) = sum (a_i p_i / (a_i^2 + t))^2 - 1, decreasing on (-min a^2, inf).
  const Eigen::Vector3d a2 = radii.cwiseProduct(radii);
  const auto g = [&](double t) {
    return (radii.cwiseProduct(p).array() / (a2.array() + t)).square().sum() - 1.0;
  };
  double lo = -a2.minCoeff();
  double hi = radii.maxCoeff() * p.norm();
  for (int i = 0; i < 200 && hi - lo > 1e-15 * (1.0 + std::abs(hi)); ++i) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) > 0.0 ? lo : hi) = mid;
  }
  const double t = 0.5 * (lo + hi);
  Eigen::Vector3d x;
  for (int i = 0; i < 3; ++i)
    x[i] = a2[i] + t > 1e-300 ? a2[i] * p[i] / (a2[i] + t) : 0.0;
  // On the medial axis the smallest-axis coordinate is undetermined by t: complete it.
  const double level = x.cwiseQuotient(radii).squaredNorm();
  if (level < 1.0 - 1e-12) {
    Eigen::Index k = 0;
    radii.minCoeff(&k);
    const double rest = level - (x[k] / radii[k]) * (x[k] / radii[k]);
    x[k] = std::copysign(radii[k] * std::sqrt(std::max(0.0, 1.0 - rest)), p[k]);
  }
  return (p - x).norm();
}

double
torusDistance(const Eigen::Vector3d& p, double R, double r)
{
  const double ring = std::hypot(p.x(), p.y()) - R;
  return std::abs(std::hypot(ring, p.z()) - r);
}

double
cubeDistance(const Eigen::Vector3d& p, double edge)
{
  const Eigen::Vector3d excess = p.cwiseAbs() - Eigen::Vector3d::Constant(edge / 2.0);
  if (excess.maxCoeff() > 0.0)
    return excess.cwiseMax(0.0).norm();
  return -excess.maxCoeff();
}

double
planarPatchDistance(const Eigen::Vector3d& p, double size)
{
  const double h = size / 2.0;
  const double dx = std::max(0.0, std::abs(p.x()) - h);
  const double dy = std::max(0.0, std::abs(p.y()) - h);
  return std::sqrt(dx * dx + dy * dy + p.z() * p.z());
}

double
blobRadialDistance(const Eigen::Vector3d& p, double radius)
{
  const double norm = p.norm();
  if (norm == 0.0)
    return blobRadius(Eigen::Vector3d::UnitX(), radius);
  return std::abs(norm - blobRadius(p / norm, radius));
}

TriangleMesh
icosphere(int subdivisions)
{
  TriangleMesh mesh = icosahedron();
  for (int i = 0; i < subdivisions; ++i)
    mesh = subdivideOnSphere(mesh);
  orientOutwards(mesh);
  mesh.normals = mesh.vertices;
  return mesh;
}

namespace {
const Eigen::Vector3d kDoubleTorusShift(0.9, 0.0, 0.0);
constexpr double kDoubleTorusTube = 0.3;
} // namespace

Points
sampleDoubleTorus(std::size_t n, std::uint64_t seed)
{
  Points out;
  const Points left = sampleTorus(n / 2, 1.0, kDoubleTorusTube, seed);
  const Points right = sampleTorus(n / 2, 1.0, kDoubleTorusTube, seed + 1);
  for (const Eigen::Vector3d& p : left) {
    const Eigen::Vector3d q = p - kDoubleTorusShift;
    if (std::hypot(std::hypot(q.x() - kDoubleTorusShift.x(), q.y()) - 1.0, q.z()) >= kDoubleTorusTube)
      out.push_back(q);
  }
  for (const Eigen::Vector3d& p : right) {
    const Eigen::Vector3d q = p + kDoubleTorusShift;
    if (std::hypot(std::hypot(q.x() + kDoubleTorusShift.x(), q.y()) - 1.0, q.z()) >= kDoubleTorusTube)
      out.push_back(q);
  }
  return out;
}

const Eigen::Vector3d kHandleCentre(1.0, 0.0, 0.0);
constexpr double kHandleRadius = 0.5;

Points
sampleSphereWithHandle(std::size_t n, double tube, std::uint64_t seed)
{
  const double sphere_area = 2.0 * kTwoPi;
  const double torus_area = kTwoPi * kTwoPi * kHandleRadius * tube;
  const auto torus_n = static_cast<std::size_t>(n * torus_area / (sphere_area + torus_area));
  Points out;
  for (const Eigen::Vector3d& p : sampleSphere(n - torus_n, 1.0, Eigen::Vector3d::Zero(), seed)) {
    const Eigen::Vector3d q = p - kHandleCentre;
    if (std::hypot(std::hypot(q.x(), q.z()) - kHandleRadius, q.y()) >= tube)
      out.push_back(p);
  }
  // sampleTorus() is around the z axis; (x, y, z) -> (x, z, y) puts it around the y axis.
  for (const Eigen::Vector3d& p : sampleTorus(torus_n, kHandleRadius, tube, seed + 1)) {
    const Eigen::Vector3d q = kHandleCentre + Eigen::Vector3d(p.x(), p.z(), p.y());
    if (q.norm() >= 1.0)
      out.push_back(q);
  }
  return out;
}

Points
sampleSpheresAndTorus(std::size_t n, std::uint64_t seed)
{
  Points out = sampleSphere(n / 4, 0.5, Eigen::Vector3d(-1.8, 0.0, 0.0), seed);
  const Points middle = sampleSphere(n / 4, 0.5, Eigen::Vector3d::Zero(), seed + 1);
  out.insert(out.end(), middle.begin(), middle.end());
  for (const Eigen::Vector3d& p : sampleTorus(n / 2, 0.6, 0.2, seed + 2))
    out.push_back(p + Eigen::Vector3d(1.9, 0.0, 0.0));
  return out;
}

TriangleMesh
gridPatch(int n)
{
  TriangleMesh mesh;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      mesh.vertices.emplace_back(static_cast<double>(i) / n, static_cast<double>(j) / n, 0.0);
      mesh.normals.emplace_back(0.0, 0.0, 1.0);
    }
  mesh.triangles = latticeTriangles(n + 1, n + 1, false);
  return mesh;
}

TriangleMesh
torusMesh(int nu, int nv, double R, double r)
{
  TriangleMesh mesh;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double u = kTwoPi * i / nu;
      const double v = kTwoPi * j / nv;
      const Eigen::Vector3d normal(
          std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
      mesh.vertices.push_back(Eigen::Vector3d(R * std::cos(u), R * std::sin(u), 0.0) + r * normal);
      mesh.normals.push_back(normal);
    }
  mesh.triangles = latticeTriangles(nu, nv, true);
  return mesh;
}

} // namespace test
} // namespace sgc
} // namespace pcl
