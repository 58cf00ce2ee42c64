/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "procedural_parts.h"

#include "procedural_shapes.h"

#include "mesh/closest_point.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <utility>

namespace pcl {
namespace sgc {
namespace test {
namespace {

using V3 = Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kCylinderHalfHeight = 1.0;
constexpr double kPlateHalf = 1.5;      // plate half width
constexpr double kPlateHalfThick = 0.25; // plate half thickness
constexpr double kPinRadius = 0.5;      // the cylinder through the plate
constexpr double kFillet = 0.4;         // fillet radius of the box
constexpr double kFilletAxis = 1.0 - kFillet;

/** A piece of a surface: its area and a sampler that may reject (return false). */
struct Piece {
  double area;
  std::function<bool(SplitMix64&, V3&)> sample;
};

Piece
rectangle(int axis, double level, double u0, double u1, double v0, double v1)
{
  return {(u1 - u0) * (v1 - v0), [=](SplitMix64& rng, V3& p) {
            p[axis] = level;
            p[(axis + 1) % 3] = rng.uniform(u0, u1);
            p[(axis + 2) % 3] = rng.uniform(v0, v1);
            return true;
          }};
}

/** The side of the cylinder of the given radius round the z axis, z in [z0, z1]. */
Piece
cylinderSide(double radius, double z0, double z1)
{
  return {2.0 * kPi * radius * (z1 - z0), [=](SplitMix64& rng, V3& p) {
            const double a = rng.uniform(0.0, 2.0 * kPi);
            p = V3(radius * std::cos(a), radius * std::sin(a), rng.uniform(z0, z1));
            return true;
          }};
}

/** The disc of the given radius round the z axis at height z. */
Piece
disc(double radius, double z)
{
  return {kPi * radius * radius, [=](SplitMix64& rng, V3& p) {
            p = V3(rng.uniform(-radius, radius), rng.uniform(-radius, radius), z);
            return p.head<2>().squaredNorm() <= radius * radius;
          }};
}

/** The square of half width half at height z without the disc of radius hole. */
Piece
squareWithHole(double half, double hole, double z)
{
  return {4.0 * half * half - kPi * hole * hole, [=](SplitMix64& rng, V3& p) {
            p = V3(rng.uniform(-half, half), rng.uniform(-half, half), z);
            return p.head<2>().squaredNorm() > hole * hole;
          }};
}

/** (y, z) outside the fillet's arc in the corner it rounds. */
bool
cutByFillet(double y, double z)
{
  return y > kFilletAxis && z > kFilletAxis &&
         (y - kFilletAxis) * (y - kFilletAxis) + (z - kFilletAxis) * (z - kFilletAxis) > kFillet * kFillet;
}

std::vector<Piece>
pieces(Part part)
{
  switch (part) {
  case Part::capped_cylinder:
    return {cylinderSide(1.0, -kCylinderHalfHeight, kCylinderHalfHeight), disc(1.0, kCylinderHalfHeight),
            disc(1.0, -kCylinderHalfHeight)};
  case Part::cylinder_through_plate: {
    const double h = kPlateHalf, t = kPlateHalfThick;
    return {squareWithHole(h, kPinRadius, t), squareWithHole(h, kPinRadius, -t),
            rectangle(0, h, -h, h, -t, t), rectangle(0, -h, -h, h, -t, t),
            rectangle(1, h, -t, t, -h, h), rectangle(1, -h, -t, t, -h, h),
            cylinderSide(kPinRadius, t, kCylinderHalfHeight), cylinderSide(kPinRadius, -kCylinderHalfHeight, -t),
            disc(kPinRadius, kCylinderHalfHeight), disc(kPinRadius, -kCylinderHalfHeight)};
  }
  case Part::filleted_box: {
    const double cut = kFillet * kFillet * (1.0 - kPi / 4.0);
    const auto xFace = [cut](double x) {
      return Piece{4.0 - cut, [x](SplitMix64& rng, V3& p) {
                     p = V3(x, rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
                     return !cutByFillet(p.y(), p.z());
                   }};
    };
    const Piece fillet{kPi / 2.0 * kFillet * 2.0, [](SplitMix64& rng, V3& p) {
                         const double a = rng.uniform(0.0, kPi / 2.0);
                         p = V3(rng.uniform(-1.0, 1.0), kFilletAxis + kFillet * std::cos(a),
                                kFilletAxis + kFillet * std::sin(a));
                         return true;
                       }};
    // Face y = 1 (axis 1: u = z, v = x) and z = 1 (axis 2: u = x, v = y).
    return {rectangle(1, 1.0, -1.0, kFilletAxis, -1.0, 1.0), rectangle(2, 1.0, -1.0, 1.0, -1.0, kFilletAxis),
            rectangle(1, -1.0, -1.0, 1.0, -1.0, 1.0),        rectangle(2, -1.0, -1.0, 1.0, -1.0, 1.0),
            xFace(1.0), xFace(-1.0), fillet};
  }
  }
  return {};
}

/** Signed distance to an axis-aligned extrusion: d2 in the cross-section,
 * along the extrusion axis |t| <= half. */
double
extrude(double d2, double t, double half)
{
  const double a = d2, b = std::abs(t) - half;
  return std::min(std::max(a, b), 0.0) + std::hypot(std::max(a, 0.0), std::max(b, 0.0));
}

/** Signed distance to the rectangle |u| <= hu, |v| <= hv in the plane. */
double
rectangleDistance(double u, double v, double hu, double hv)
{
  return extrude(std::abs(u) - hu, v, hv);
}

double
cappedCylinder(const V3& p, double radius, double half)
{
  return extrude(p.head<2>().norm() - radius, p.z(), half);
}

double
filletedBox(const V3& p)
{
  const double section = (p.y() > kFilletAxis && p.z() > kFilletAxis)
                             ? std::hypot(p.y() - kFilletAxis, p.z() - kFilletAxis) - kFillet
                             : rectangleDistance(p.y(), p.z(), 1.0, 1.0);
  return extrude(section, p.x(), 1.0);
}

/** Crease points along the segment a-b at most spacing apart. */
void
segment(const V3& a, const V3& b, double spacing, std::vector<CreasePoint>& out)
{
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
  for (int i = 0; i <= n; ++i)
    out.push_back({a + (b - a) * (static_cast<double>(i) / n), 90.0});
}

/** Crease points along the arc centre + r (cos a e1 + sin a e2), a in [a0, a1]. */
void
arc(const V3& centre, const V3& e1, const V3& e2, double r, double a0, double a1, double spacing,
    std::vector<CreasePoint>& out)
{
  const int n = std::max(1, static_cast<int>(std::ceil(r * (a1 - a0) / spacing)));
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * static_cast<double>(i) / n;
    out.push_back({centre + r * (std::cos(a) * e1 + std::sin(a) * e2), 90.0});
  }
}

void
circle(double radius, double z, double spacing, std::vector<CreasePoint>& out)
{
  arc(V3(0, 0, z), V3::UnitX(), V3::UnitY(), radius, 0.0, 2.0 * kPi, spacing, out);
}

/** The twelve edges of the box |x| <= h.x(), ... and its corners. */
void
boxEdges(const V3& h, double spacing, std::vector<CreasePoint>& out, std::vector<V3>& corners)
{
  for (int axis = 0; axis < 3; ++axis)
    for (const double s1 : {-1.0, 1.0})
      for (const double s2 : {-1.0, 1.0}) {
        V3 a, b;
        a[axis] = -h[axis];
        b[axis] = h[axis];
        a[(axis + 1) % 3] = b[(axis + 1) % 3] = s1 * h[(axis + 1) % 3];
        a[(axis + 2) % 3] = b[(axis + 2) % 3] = s2 * h[(axis + 2) % 3];
        segment(a, b, spacing, out);
      }
  for (const double x : {-1.0, 1.0})
    for (const double y : {-1.0, 1.0})
      for (const double z : {-1.0, 1.0})
        corners.emplace_back(x * h.x(), y * h.y(), z * h.z());
}

/** The filleted box's creases: its sharp edges, the edge y = z = 1 replaced
 * by the arcs where the fillet meets the faces x = +-1. */
void
filletedBoxCreases(double spacing, std::vector<CreasePoint>& out, std::vector<V3>& corners)
{
  std::vector<CreasePoint> edges;
  boxEdges(V3(1, 1, 1), spacing, edges, corners);
  for (const CreasePoint& c : edges) {
    const V3& p = c.position;
    // Drop the rounded edge and the parts of the edges at (x, 1, z) and (x, y, 1) beyond the fillet.
    if ((p.y() > kFilletAxis + 1e-9 && p.z() > kFilletAxis + 1e-9))
      continue;
    out.push_back(c);
  }
  for (const double x : {-1.0, 1.0})
    arc(V3(x, kFilletAxis, kFilletAxis), V3::UnitY(), V3::UnitZ(), kFillet, 0.0, kPi / 2.0, spacing, out);
  corners.erase(std::remove_if(corners.begin(), corners.end(),
                               [](const V3& c) { return c.y() > 0.0 && c.z() > 0.0; }),
                corners.end());
}

/** Distance from p to the segment a-b. */
double
segmentDistance(const V3& p, const V3& a, const V3& b)
{
  const V3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

struct MeshEdges {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ends;
  std::vector<double> dihedral_degrees; // 0 on boundary and non-manifold edges
};

V3
faceNormal(const TriangleMesh& mesh, const Triangle& t)
{
  const V3& a = mesh.vertices[t[0]];
  return (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).normalized();
}

MeshEdges
meshEdges(const TriangleMesh& mesh)
{
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> faces;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
      faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  MeshEdges edges;
  for (const auto& [ends, around] : faces) {
    double angle = 0.0;
    if (around.size() == 2) {
      const double c = faceNormal(mesh, mesh.triangles[around[0]]).dot(faceNormal(mesh, mesh.triangles[around[1]]));
      angle = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / kPi;
    }
    edges.ends.push_back(ends);
    edges.dihedral_degrees.push_back(angle);
  }
  return edges;
}

double
distanceToMesh(const V3& p, const TriangleMesh& mesh)
{
  double best = std::numeric_limits<double>::infinity();
  for (const Triangle& t : mesh.triangles) {
    const V3& a = mesh.vertices[t[0]];
    const V3& b = mesh.vertices[t[1]];
    const V3& c = mesh.vertices[t[2]];
    const V3 w = closestPointBarycentric(p, a, b, c);
    best = std::min(best, (w.x() * a + w.y() * b + w.z() * c - p).squaredNorm());
  }
  return std::sqrt(best);
}

/** The fillet's middle: away from its ends (|x| <= 0.7) and from the lines
 * where it meets the faces (angle within [0.15, 0.85] of its quarter turn). */
bool
onFilletMiddle(const V3& p)
{
  const double a = std::atan2(p.z() - kFilletAxis, p.y() - kFilletAxis);
  return std::abs(p.x()) <= 0.7 && a >= 0.15 * kPi / 2.0 && a <= 0.85 * kPi / 2.0 &&
         std::abs(std::hypot(p.y() - kFilletAxis, p.z() - kFilletAxis) - kFillet) < 0.25 * kFillet;
}

} // namespace

bool
partFromName(const std::string& name, Part& part)
{
  static const std::array<std::pair<const char*, Part>, 3> names{
      {{"capped_cylinder", Part::capped_cylinder},
       {"cylinder_through_plate", Part::cylinder_through_plate},
       {"filleted_box", Part::filleted_box}}};
  for (const auto& [n, p] : names)
    if (name == n) {
      part = p;
      return true;
    }
  return false;
}

Points
samplePart(Part part, std::size_t n, std::uint64_t seed)
{
  const std::vector<Piece> all = pieces(part);
  double total = 0.0;
  for (const Piece& piece : all)
    total += piece.area;
  SplitMix64 rng(seed);
  Points points;
  points.reserve(n);
  while (points.size() < n) {
    double pick = rng.uniform(0.0, total);
    std::size_t k = 0;
    while (k + 1 < all.size() && pick >= all[k].area) {
      pick -= all[k].area;
      ++k;
    }
    // Rejection inside a piece keeps its density uniform; its area is its
    // kept part, so the pieces' densities agree.
    V3 p;
    while (!all[k].sample(rng, p)) {
    }
    points.push_back(p);
  }
  return points;
}

double
partDistance(Part part, const Eigen::Vector3d& p)
{
  switch (part) {
  case Part::capped_cylinder:
    return std::abs(cappedCylinder(p, 1.0, kCylinderHalfHeight));
  case Part::cylinder_through_plate: {
    const double plate = extrude(rectangleDistance(p.x(), p.y(), kPlateHalf, kPlateHalf), p.z(), kPlateHalfThick);
    return std::abs(std::min(plate, cappedCylinder(p, kPinRadius, kCylinderHalfHeight)));
  }
  case Part::filleted_box:
    return std::abs(filletedBox(p));
  }
  return 0.0;
}

std::vector<CreasePoint>
partCreases(Part part, double spacing, double margin)
{
  std::vector<CreasePoint> all;
  std::vector<V3> corners;
  switch (part) {
  case Part::capped_cylinder:
    circle(1.0, kCylinderHalfHeight, spacing, all);
    circle(1.0, -kCylinderHalfHeight, spacing, all);
    break;
  case Part::cylinder_through_plate:
    boxEdges(V3(kPlateHalf, kPlateHalf, kPlateHalfThick), spacing, all, corners);
    for (const double z : {-kCylinderHalfHeight, -kPlateHalfThick, kPlateHalfThick, kCylinderHalfHeight})
      circle(kPinRadius, z, spacing, all);
    break;
  case Part::filleted_box:
    filletedBoxCreases(spacing, all, corners);
    break;
  }
  std::vector<CreasePoint> kept;
  for (const CreasePoint& c : all) {
    bool near_corner = false;
    for (const V3& corner : corners)
      near_corner = near_corner || (c.position - corner).norm() < margin;
    if (!near_corner)
      kept.push_back(c);
  }
  return kept;
}

CreaseScore
scoreCreases(Part part, const TriangleMesh& mesh)
{
  CreaseScore score;
  const MeshEdges edges = meshEdges(mesh);
  double sum = 0.0;
  for (const auto& [a, b] : edges.ends)
    sum += (mesh.vertices[a] - mesh.vertices[b]).norm();
  if (edges.ends.empty())
    return score;
  const double e = sum / static_cast<double>(edges.ends.size());
  score.mean_edge_length = e;
  const std::vector<CreasePoint> creases = partCreases(part, 0.25 * e, e);
  score.crease_points = creases.size();
  for (const CreasePoint& c : creases) {
    score.max_crease_to_mesh = std::max(score.max_crease_to_mesh, distanceToMesh(c.position, mesh) / e);
    double largest = 0.0;
    for (std::size_t k = 0; k < edges.ends.size(); ++k) {
      const V3& a = mesh.vertices[edges.ends[k].first];
      const V3& b = mesh.vertices[edges.ends[k].second];
      if (segmentDistance(c.position, a, b) <= 0.35 * e)
        largest = std::max(largest, edges.dihedral_degrees[k]);
    }
    const double error = std::abs(largest - c.angle_degrees);
    if (error > score.max_dihedral_error) {
      score.max_dihedral_error = error;
      score.worst_dihedral_point = c.position;
    }
    score.points_off_by_15_degrees += error > 15.0;
  }
  for (const V3& v : mesh.vertices) {
    bool near = false;
    for (std::size_t k = 0; k < creases.size() && !near; ++k)
      near = (creases[k].position - v).norm() <= e;
    if (near)
      score.max_mesh_to_truth_near_creases = std::max(score.max_mesh_to_truth_near_creases, partDistance(part, v) / e);
  }
  if (part == Part::filleted_box) {
    for (std::size_t k = 0; k < edges.ends.size(); ++k) {
      const V3& a = mesh.vertices[edges.ends[k].first];
      const V3& b = mesh.vertices[edges.ends[k].second];
      if (onFilletMiddle(a) && onFilletMiddle(b))
        score.fillet_max_dihedral = std::max(score.fillet_max_dihedral, edges.dihedral_degrees[k]);
    }
    for (const V3& v : mesh.vertices)
      if (onFilletMiddle(v))
        score.fillet_max_distance = std::max(score.fillet_max_distance, partDistance(part, v) / e);
  }
  return score;
}

std::string
toText(const CreaseScore& s)
{
  char line[512];
  std::snprintf(line, sizeof line,
                "creases: %zu points, crease->mesh max %.3f, mesh->truth near creases max %.3f (edge lengths), "
                "dihedral error max %.1f deg at (%.3g %.3g %.3g), %zu points off by > 15 deg; fillet: dihedral max %.1f deg, "
                "distance max %.3f; mean edge %.4g",
                s.crease_points, s.max_crease_to_mesh, s.max_mesh_to_truth_near_creases, s.max_dihedral_error,
                s.worst_dihedral_point.x(), s.worst_dihedral_point.y(), s.worst_dihedral_point.z(),
                s.points_off_by_15_degrees, s.fillet_max_dihedral, s.fillet_max_distance, s.mean_edge_length);
  return line;
}

} // namespace test
} // namespace sgc
} // namespace pcl
