/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_sgc/engine.h>
#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/self_intersections.h>

#include <gtest/gtest.h>

#include <boost/multiprecision/cpp_bin_float.hpp>

#include <Eigen/Geometry>

#include "procedural_shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace pcl {
namespace sgc {
namespace test {
namespace {

using V = Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;

TriangleMesh
meshOf(const std::vector<V>& vertices, const std::vector<Triangle>& triangles)
{
  TriangleMesh mesh;
  mesh.vertices.assign(vertices.begin(), vertices.end());
  mesh.triangles = triangles;
  return mesh;
}

/** Two separate triangles (indices 0-2 and 3-5): their pair count. */
std::size_t
pairsOfTwo(const V& a0, const V& a1, const V& a2, const V& b0, const V& b1, const V& b2)
{
  const SelfIntersectionReport r =
      findSelfIntersections(meshOf({a0, a1, a2, b0, b1, b2}, {{0, 1, 2}, {3, 4, 5}}));
  EXPECT_EQ(r.face_pairs, trianglesIntersect(a0, a1, a2, b0, b1, b2) ? 1u : 0u);
  return r.face_pairs;
}

TEST(SelfIntersections, CrossingTrianglesAreOnePair)
{
  const SelfIntersectionReport r = findSelfIntersections(
      meshOf({V(0, 0, 0), V(2, 0, 0), V(0, 2, 0), V(0.5, 0.5, -1), V(0.5, 0.5, 1), V(3, 3, 0.5)},
             {{0, 1, 2}, {3, 4, 5}}));
  EXPECT_EQ(r.face_pairs, 1u);
  EXPECT_EQ(r.faces, 2u);
  EXPECT_EQ(r.skipped_faces, 0u);
  ASSERT_EQ(r.pairs.size(), 1u);
  EXPECT_EQ(r.pairs[0], (std::array<std::uint32_t, 2>{0, 1}));
}

TEST(SelfIntersections, SeparateTrianglesDoNotIntersect)
{
  // Below the plane and beside the triangle: the boxes overlap, the triangles do not.
  EXPECT_EQ(
      pairsOfTwo(V(0, 0, 0), V(2, 0, 0), V(0, 2, 0), V(1.5, 1.5, -1), V(1.5, 1.5, 1), V(3, 3, 0)),
      0u);
  EXPECT_EQ(pairsOfTwo(V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), V(0, 0, 1), V(1, 0, 1), V(0, 1, 1)), 0u);
}

// Geometric contact of faces that share no vertex index is an intersection:
// the surface touches itself there.
TEST(SelfIntersections, TouchingCountsAsIntersecting)
{
  const V a0(0, 0, 0), a1(2, 0, 0), a2(0, 2, 0);
  // A corner on the interior, on an edge, on a corner (a separate vertex at the same place).
  EXPECT_EQ(pairsOfTwo(a0, a1, a2, V(0.5, 0.5, 0), V(0.5, 0.5, 1), V(1, 0.5, 1)), 1u);
  EXPECT_EQ(pairsOfTwo(a0, a1, a2, V(1, 0, 0), V(1, -1, 1), V(1, 1, 1)), 1u);
  EXPECT_EQ(pairsOfTwo(a0, a1, a2, V(2, 0, 0), V(3, 0, 1), V(3, 1, 1)), 1u);
  // An edge lying in the interior, and an edge along an edge.
  EXPECT_EQ(pairsOfTwo(a0, a1, a2, V(0.2, 0.2, 0), V(0.8, 0.2, 0), V(0.5, 0.2, 1)), 1u);
  EXPECT_EQ(pairsOfTwo(a0, a1, a2, V(0.5, 0, 0), V(1.5, 0, 0), V(1, 0, -1)), 1u);
  // Just off: a corner 1e-9 above the plane.
  EXPECT_EQ(pairsOfTwo(a0, a1, a2, V(0.5, 0.5, 1e-9), V(0.5, 0.5, 1), V(1, 0.5, 1)), 0u);
}

TEST(SelfIntersections, CoplanarTriangles)
{
  const V a0(0, 0, 0), a1(2, 0, 0), a2(0, 2, 0);
  // Overlapping, one inside the other, sharing only a boundary segment, disjoint.
  EXPECT_EQ(pairsOfTwo(a0, a1, a2, V(1, -1, 0), V(1, 1, 0), V(-1, 1, 0)), 1u);
  EXPECT_EQ(pairsOfTwo(a0, a1, a2, V(0.1, 0.1, 0), V(0.5, 0.1, 0), V(0.1, 0.5, 0)), 1u);
  EXPECT_EQ(pairsOfTwo(a0, a1, a2, V(0.5, 0, 0), V(1.5, 0, 0), V(1, -1, 0)), 1u);
  EXPECT_EQ(pairsOfTwo(a0, a1, a2, V(2, 2, 0), V(3, 2, 0), V(2, 3, 0)), 0u);
  EXPECT_EQ(pairsOfTwo(a0, a1, a2, V(1.1, 1.1, 0), V(3, 1, 0), V(1, 3, 0)), 0u);
  // The same in a tilted plane (no coordinate plane).
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, V(1, 2, 3).normalized()).toRotationMatrix();
  EXPECT_EQ(pairsOfTwo(r * a0, r * a1, r * a2, r * V(2, 2, 0), r * V(3, 2, 0), r * V(2, 3, 0)), 0u);
}

TEST(SelfIntersections, DegenerateFacesAreSkipped)
{
  const SelfIntersectionReport r =
      findSelfIntersections(meshOf({V(0, 0, 0),
                                    V(2, 0, 0),
                                    V(0, 2, 0),
                                    V(-1, 0.5, 0),
                                    V(3, 0.5, 0),
                                    V(1, 0.5, 0),
                                    V(0.5, std::nan(""), 0)},
                                   {{0, 1, 2}, {3, 4, 5}, {3, 3, 4}, {0, 1, 9}, {0, 6, 1}}));
  EXPECT_EQ(r.face_pairs, 0u);
  // Collinear corners, repeated index, index out of range, a corner not finite.
  EXPECT_EQ(r.skipped_faces, 4u);
  EXPECT_FALSE(trianglesIntersect(
      V(0, 0, 0), V(2, 0, 0), V(0, 2, 0), V(-1, 0.5, 0), V(3, 0.5, 0), V(1, 0.5, 0)));
  EXPECT_FALSE(trianglesIntersect(
      V(0, 0, 0), V(2, 0, 0), V(0, 2, 0), V(0.5, 0.5, -1), V(0.5, 0.5, 1), V(std::nan(""), 1, 0)));
}

using Exact = boost::multiprecision::number<
    boost::multiprecision::cpp_bin_float<1200, boost::multiprecision::digit_base_2>>;

/** orient3d in 1200-bit floating point: exact for coordinates within a few
 * powers of two of each other (products of three differences need ~330 bits). */
int
referenceOrient3d(const V& a, const V& b, const V& c, const V& d)
{
  std::array<std::array<Exact, 3>, 3> m;
  for (int k = 0; k < 3; ++k) {
    m[0][k] = Exact(b[k]) - Exact(a[k]);
    m[1][k] = Exact(c[k]) - Exact(a[k]);
    m[2][k] = Exact(d[k]) - Exact(a[k]);
  }
  const Exact det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) +
                    m[0][1] * (m[1][2] * m[2][0] - m[1][0] * m[2][2]) +
                    m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  return det > 0 ? 1 : (det < 0 ? -1 : 0);
}

int
plainOrient3d(const V& a, const V& b, const V& c, const V& d)
{
  const double det = (b - a).cross(c - a).dot(d - a);
  return det > 0 ? 1 : (det < 0 ? -1 : 0);
}

/** Points within a few ulps of the plane through a, b, c (coordinates near 1:
 * offsets of multiples of 2^-52), where rounding decides plain double signs. */
std::vector<V>
nearPlanePoints(const V& a, const V& b, const V& c, int count)
{
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> unit(0.1, 0.4);
  std::uniform_int_distribution<int> ulps(-4, 4);
  std::vector<V> points;
  for (int i = 0; i < count; ++i) {
    V p = a + unit(rng) * (b - a) + unit(rng) * (c - a);
    for (int k = 0; k < 3; ++k)
      p[k] += ulps(rng) * 0x1p-52;
    points.push_back(p);
  }
  return points;
}

TEST(SelfIntersections, NearlyCoplanarSignsAreExact)
{
  const V a(1.0 + 0x1p-52, 1.0, 1.0), b(1.75, 1.25 + 0x1p-50, 1.5), c(1.25, 1.875, 1.125 - 0x1p-51);
  int plain_wrong = 0;
  int above = 0, below = 0;
  for (const V& p : nearPlanePoints(a, b, c, 2000)) {
    const int exact = referenceOrient3d(a, b, c, p);
    ASSERT_EQ(orient3dSign(a, b, c, p), exact);
    ASSERT_EQ(orient3dSign(b, c, a, p), exact);
    ASSERT_EQ(orient3dSign(a, c, b, p), -exact);
    plain_wrong += plainOrient3d(a, b, c, p) != exact;
    above += exact > 0;
    below += exact < 0;
    // A triangle from p away above the plane: it meets (a, b, c) exactly when
    // p is on the plane or below it (p projects inside the triangle).
    const V n = (b - a).cross(c - a).normalized();
    EXPECT_EQ(trianglesIntersect(a, b, c, p, p + 0.25 * n + V(0.01, 0, 0), p + 0.25 * n),
              exact <= 0);
  }
  // The plain double determinant gets some of these signs wrong.
  EXPECT_GT(plain_wrong, 0);
  EXPECT_GT(above, 0);
  EXPECT_GT(below, 0);
}

// Exactly coplanar corners (the filter cannot decide a zero), negative
// coordinates, and scales where the double determinant overflows or underflows.
TEST(SelfIntersections, ExactPathHandlesSignsAndScales)
{
  const V a(-1, -2, -3), b(-3, -1, -2), c(-2, -3, -1);
  const V on = a + (b - a) * 3 + (c - a) * -2; // small integers: exact
  const V off = on + V(0, 0, -0x1p-48);
  const int expected = referenceOrient3d(a, b, c, off);
  ASSERT_NE(expected, 0);
  for (const double scale : {1.0, 0x1p900, 0x1p-1000}) {
    EXPECT_EQ(orient3dSign(scale * a, scale * b, scale * c, scale * on), 0) << scale;
    EXPECT_EQ(orient3dSign(scale * a, scale * b, scale * c, scale * off), expected) << scale;
    EXPECT_EQ(orient3dSign(scale * b, scale * a, scale * c, scale * off), -expected) << scale;
  }
  // A coplanar pair decided in the exact path at both scales.
  for (const double scale : {0x1p900, 0x1p-1000})
    EXPECT_TRUE(trianglesIntersect(scale * a,
                                   scale * b,
                                   scale * c,
                                   scale * ((a + b + c) / 3),
                                   scale * on,
                                   scale * (on + V(1, -1, 0))));
}

TEST(SelfIntersections, ClosedSphereIsClean)
{
  const SelfIntersectionReport r = findSelfIntersections(icosphere(4));
  EXPECT_EQ(r.face_pairs, 0u);
  EXPECT_EQ(r.faces, 0u);
  EXPECT_EQ(r.skipped_faces, 0u);
  EXPECT_TRUE(r.pairs.empty());
}

TEST(SelfIntersections, VertexPushedThroughTheSphereIntersects)
{
  TriangleMesh sphere = icosphere(3);
  sphere.vertices[0] = -1.5 * sphere.vertices[0]; // out through the far side
  const SelfIntersectionReport r = findSelfIntersections(sphere, 1000);
  EXPECT_GT(r.face_pairs, 0u);
  ASSERT_EQ(r.pairs.size(), r.face_pairs);
  EXPECT_TRUE(std::is_sorted(r.pairs.begin(), r.pairs.end()));
  // Every pair holds a face of the moved vertex.
  for (const auto& pair : r.pairs) {
    const Triangle& a = sphere.triangles[pair[0]];
    const Triangle& b = sphere.triangles[pair[1]];
    EXPECT_TRUE(std::count(a.begin(), a.end(), 0u) + std::count(b.begin(), b.end(), 0u) == 1);
  }
  const SelfIntersectionReport few = findSelfIntersections(sphere, 3);
  EXPECT_EQ(few.face_pairs, r.face_pairs);
  EXPECT_EQ(few.faces, r.faces);
  ASSERT_EQ(few.pairs.size(), 3u);
  EXPECT_TRUE(std::equal(few.pairs.begin(), few.pairs.end(), r.pairs.begin()));
}

/** The grid sheet bent along x into the curve (x(t), z(t)), t in [t0, t1]. */
TriangleMesh
bentSheet(int n, double t0, double t1, V (*curve)(double))
{
  TriangleMesh sheet = gridPatch(n);
  for (V& p : sheet.vertices) {
    const V q = curve(t0 + (t1 - t0) * p.x());
    p = V(q.x(), p.y(), q.z());
  }
  sheet.normals.clear();
  return sheet;
}

TEST(SelfIntersections, FoldedSheets)
{
  // A figure-eight cross-section crosses itself along the line x = z = 0.
  const TriangleMesh eight = bentSheet(
      40, 0.3, 2 * kPi - 0.3, [](double t) { return V(std::cos(t), 0, std::sin(2 * t) / 2); });
  const SelfIntersectionReport crossing = findSelfIntersections(eight, 1000);
  EXPECT_GT(crossing.face_pairs, 0u);
  for (const auto& pair : crossing.pairs)
    for (const std::uint32_t f : pair)
      for (const std::uint32_t i : eight.triangles[f])
        EXPECT_LT(std::abs(eight.vertices[i].x()), 0.2);
  // A hairpin (a U lying on its side) that folds back 0.2 above itself does not.
  const TriangleMesh hairpin = bentSheet(40, 0.0, 2.0 + kPi, [](double t) {
    if (t <= 1.0)
      return V(t, 0, 0);
    if (t <= 1.0 + kPi)
      return V(1.0 + 0.1 * std::sin(t - 1.0), 0, 0.1 - 0.1 * std::cos(t - 1.0));
    return V(2.0 + kPi - t, 0, 0.2);
  });
  EXPECT_EQ(findSelfIntersections(hairpin).face_pairs, 0u);
  // Folded flat onto itself: the flap's faces overlap the base's in one plane.
  TriangleMesh flat = gridPatch(20);
  for (V& p : flat.vertices)
    if (p.x() > 0.5)
      p.x() = 1.0 - p.x();
  const SelfIntersectionReport coplanar = findSelfIntersections(flat);
  EXPECT_GT(coplanar.face_pairs, 20u * 20u);
}

int
sign(double x)
{
  return x > 0 ? 1 : (x < 0 ? -1 : 0);
}

/** The closed segment pq meets the closed triangle abc (small integer corners). */
bool
segmentMeetsTriangle(const V& p, const V& q, const V& a, const V& b, const V& c)
{
  const V n = (b - a).cross(c - a);
  const int sp = sign(n.dot(p - a)), sq = sign(n.dot(q - a));
  if (sp * sq > 0)
    return false;
  if (sp != 0 || sq != 0) {
    // The segment meets the plane at one point: inside when the segment passes
    // on the same side of (or through) all three edges.
    const int s1 = sign((b - a).cross(p - a).dot(q - a));
    const int s2 = sign((c - b).cross(p - b).dot(q - b));
    const int s3 = sign((a - c).cross(p - c).dot(q - c));
    return !((s1 < 0 || s2 < 0 || s3 < 0) && (s1 > 0 || s2 > 0 || s3 > 0));
  }
  // In the plane: a closed end inside, or the segment crosses an edge (in 3D
  // cross products along n).
  const auto inside = [&](const V& x) {
    const int s1 = sign((b - a).cross(x - a).dot(n));
    const int s2 = sign((c - b).cross(x - b).dot(n));
    const int s3 = sign((a - c).cross(x - c).dot(n));
    return !((s1 < 0 || s2 < 0 || s3 < 0) && (s1 > 0 || s2 > 0 || s3 > 0));
  };
  if (inside(p) || inside(q))
    return true;
  const std::array<V, 3> t{a, b, c};
  for (int i = 0; i < 3; ++i) {
    const V& r = t[i];
    const V& s = t[(i + 1) % 3];
    const int o1 = sign((q - p).cross(r - p).dot(n)), o2 = sign((q - p).cross(s - p).dot(n));
    const int o3 = sign((s - r).cross(p - r).dot(n)), o4 = sign((s - r).cross(q - r).dot(n));
    if (o1 * o2 < 0 && o3 * o4 < 0)
      return true;
    // Touching cases have an end inside the triangle (tested above) or a
    // triangle corner on the segment.
    if (o1 == 0 && (r - p).dot(r - q) <= 0)
      return true;
  }
  return false;
}

/** The closed triangles of integer corners meet, decided by an independent
 * rule: some edge of one meets the other triangle (plain double arithmetic is
 * exact on small integers). */
bool
referenceIntersect(const std::array<V, 3>& a, const std::array<V, 3>& b)
{
  for (int i = 0; i < 3; ++i) {
    if (segmentMeetsTriangle(a[i], a[(i + 1) % 3], b[0], b[1], b[2]) ||
        segmentMeetsTriangle(b[i], b[(i + 1) % 3], a[0], a[1], a[2]))
      return true;
  }
  return false;
}

TEST(SelfIntersections, AgreesWithEdgeTestOnIntegerTriangles)
{
  // Corners on a 4 x 4 x 4 lattice: touching, coplanar and collinear cases abound.
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> coordinate(0, 3);
  const auto corner = [&] { return V(coordinate(rng), coordinate(rng), coordinate(rng)); };
  int tested = 0, intersecting = 0, coplanar = 0;
  while (tested < 20000) {
    std::array<V, 3> a{corner(), corner(), corner()};
    std::array<V, 3> b{corner(), corner(), corner()};
    for (V* p : {&a[0], &a[1], &a[2], &b[0], &b[1], &b[2]}) {
      if (tested % 4 == 0)
        p->z() = 1; // both in a coordinate plane
      else if (tested % 4 == 1)
        p->y() = 3 - p->x(); // both in a tilted plane
    }
    if ((a[1] - a[0]).cross(a[2] - a[0]).isZero() || (b[1] - b[0]).cross(b[2] - b[0]).isZero())
      continue;
    ++tested;
    const bool expected = referenceIntersect(a, b);
    ASSERT_EQ(trianglesIntersect(a[0], a[1], a[2], b[0], b[1], b[2]), expected)
        << a[0].transpose() << " | " << a[1].transpose() << " | " << a[2].transpose() << " vs "
        << b[0].transpose() << " | " << b[1].transpose() << " | " << b[2].transpose();
    ASSERT_EQ(trianglesIntersect(b[2], b[0], b[1], a[1], a[0], a[2]), expected);
    intersecting += expected;
    const V n = (a[1] - a[0]).cross(a[2] - a[0]);
    coplanar += n.dot(b[0] - a[0]) == 0 && n.dot(b[1] - a[0]) == 0 && n.dot(b[2] - a[0]) == 0;
  }
  EXPECT_GT(intersecting, 1000);
  EXPECT_GT(coplanar, 5000);
}

TEST(SelfIntersections, BroadPhaseAgreesWithAllPairs)
{
  // A soup of 500 small triangles, some sharing corners, plus five that span the box.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> offset(-0.04, 0.04);
  TriangleMesh soup;
  for (int f = 0; f < 500; ++f) {
    const V c(unit(rng), unit(rng), unit(rng));
    const auto base = static_cast<std::uint32_t>(soup.vertices.size());
    soup.vertices.push_back(c + V(offset(rng), offset(rng), offset(rng)));
    soup.vertices.push_back(c + V(offset(rng), offset(rng), offset(rng)));
    soup.vertices.push_back(c + V(offset(rng), offset(rng), offset(rng)));
    Triangle t{base, base + 1, base + 2};
    if (f % 7 == 3)
      t[0] = base - 1; // shares a corner with the previous face
    soup.triangles.push_back(t);
  }
  for (int f = 0; f < 5; ++f) {
    const auto base = static_cast<std::uint32_t>(soup.vertices.size());
    soup.vertices.push_back(V(0, unit(rng), unit(rng)));
    soup.vertices.push_back(V(1, unit(rng), unit(rng)));
    soup.vertices.push_back(V(unit(rng), 1, unit(rng)));
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  std::vector<std::array<std::uint32_t, 2>> expected;
  for (std::uint32_t i = 0; i < soup.triangles.size(); ++i)
    for (std::uint32_t j = i + 1; j < soup.triangles.size(); ++j) {
      const Triangle& a = soup.triangles[i];
      const Triangle& b = soup.triangles[j];
      bool shared = false;
      for (const auto u : a)
        shared = shared || std::count(b.begin(), b.end(), u) > 0;
      const auto& v = soup.vertices;
      if (!shared && trianglesIntersect(v[a[0]], v[a[1]], v[a[2]], v[b[0]], v[b[1]], v[b[2]]))
        expected.push_back({i, j});
    }
  ASSERT_GT(expected.size(), 50u);
  const SelfIntersectionReport r = findSelfIntersections(soup, expected.size() + 10);
  EXPECT_EQ(r.face_pairs, expected.size());
  EXPECT_EQ(r.pairs, expected);
  // The same again: deterministic.
  EXPECT_EQ(findSelfIntersections(soup, expected.size()).pairs, expected);
}

TEST(SelfIntersections, EvaluationReportsThem)
{
  TriangleMesh sphere = icosphere(3);
  sphere.vertices[0] = -1.5 * sphere.vertices[0];
  const SelfIntersectionReport direct = findSelfIntersections(sphere);
  const MeshEvaluation e = evaluateMesh({}, sphere);
  EXPECT_EQ(e.self_intersections.face_pairs, direct.face_pairs);
  EXPECT_EQ(e.self_intersections.faces, direct.faces);
  EXPECT_EQ(e.self_intersections.pairs.size(), MeshEvaluation::kListedSelfIntersections);
  const std::string n = std::to_string(direct.face_pairs);
  EXPECT_NE(toJson(e).find("\"self_intersections\":{\"face_pairs\":" + n + ","), std::string::npos);
  const std::string pair =
      std::to_string(direct.pairs[0][0]) + "/" + std::to_string(direct.pairs[0][1]);
  EXPECT_NE(toText(e).find("self-intersections: " + n + " face pair(s)"), std::string::npos);
  EXPECT_NE(toText(e).find("first " + pair), std::string::npos);
  EXPECT_NE(
      toJson(evaluateMesh({}, icosphere(2))).find("\"self_intersections\":{\"face_pairs\":0,"),
      std::string::npos);
}

TEST(SelfIntersections, EngineStatisticsCountThem)
{
  Parameters parameters;
  parameters.target_vertices = 300;
  Engine engine;
  engine.setParameters(parameters);
  engine.setSamples(sampleSphere(3000, 1.0, V::Zero(), 7));
  TriangleMesh mesh;
  std::string error;
  ASSERT_TRUE(engine.run(mesh, error)) << error;
  EXPECT_EQ(engine.getStatistics().self_intersecting_pairs, findSelfIntersections(mesh).face_pairs);
  EXPECT_EQ(engine.getStatistics().self_intersecting_pairs, 0u);
}

} // namespace
} // namespace test
} // namespace sgc
} // namespace pcl
