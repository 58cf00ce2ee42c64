/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_sgc/mesh_metrics.h>

#include <gtest/gtest.h>

#include "eval/statistics.h"
#include "procedural_shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <vector>

namespace pcl {
namespace sgc {
namespace test {
namespace {

constexpr double kPi = 3.14159265358979323846;

TriangleMesh
fromTriangles(const Points& vertices, const std::vector<Triangle>& triangles)
{
  TriangleMesh mesh;
  mesh.vertices = vertices;
  mesh.triangles = triangles;
  return mesh;
}

/** Appends b (shifted by offset) to a as a separate component. */
TriangleMesh
merged(const TriangleMesh& a, const TriangleMesh& b, const Eigen::Vector3d& offset)
{
  TriangleMesh result = a;
  const auto base = static_cast<std::uint32_t>(a.vertices.size());
  for (const Eigen::Vector3d& v : b.vertices)
    result.vertices.push_back(v + offset);
  for (const Triangle& t : b.triangles)
    result.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  result.normals.clear();
  return result;
}

/** Replaces the shared diagonal of grid cell (i, j) of gridPatch(n) by the other diagonal. */
void
flipCellDiagonal(TriangleMesh& grid, int n, int i, int j)
{
  const auto index = [n](int x, int y) { return static_cast<std::uint32_t>(y * (n + 1) + x); };
  const std::size_t cell = 2 * static_cast<std::size_t>(j * n + i);
  const std::uint32_t v00 = index(i, j), v10 = index(i + 1, j), v11 = index(i + 1, j + 1),
                      v01 = index(i, j + 1);
  grid.triangles[cell] = {v00, v10, v01};
  grid.triangles[cell + 1] = {v10, v11, v01};
}

/** gridPatch(n) sheared so that every cell is two equilateral triangles. */
TriangleMesh
triangularLattice(int n)
{
  TriangleMesh mesh = gridPatch(n);
  for (Eigen::Vector3d& v : mesh.vertices)
    v = Eigen::Vector3d(v.x() - 0.5 * v.y(), v.y() * std::sqrt(3.0) / 2.0, 0.0);
  return mesh;
}

/** Closed capsule around the z axis: a cylinder of radius 1 and length 4 with
 * hemispherical ends, triangulated by rings of vertices along the profile, the
 * rings and the vertices on each ring cap_spacing apart on the hemispheres and
 * side_spacing apart on the cylinder (consecutive rings stitched by angle, a
 * vertex at each pole). Outward-oriented, genus 0. */
TriangleMesh
capsuleMesh(double cap_spacing, double side_spacing)
{
  constexpr double kRadius = 1.0, kHalfLength = 2.0;
  const double quarter_arc = kPi * kRadius / 2.0;
  const int cap_steps = static_cast<int>(std::lround(quarter_arc / cap_spacing));
  const int side_steps = static_cast<int>(std::lround(2.0 * kHalfLength / side_spacing));
  // Profile positions (arc length from the bottom pole) of the rings.
  std::vector<double> arc;
  for (int i = 1; i <= cap_steps; ++i)
    arc.push_back(quarter_arc * i / cap_steps);
  for (int i = 1; i < side_steps; ++i)
    arc.push_back(quarter_arc + 2.0 * kHalfLength * i / side_steps);
  for (int i = 0; i < cap_steps; ++i)
    arc.push_back(quarter_arc + 2.0 * kHalfLength + quarter_arc * i / cap_steps);

  TriangleMesh mesh;
  mesh.vertices.emplace_back(0.0, 0.0, -kHalfLength - kRadius);
  std::vector<std::uint32_t> ring_start;
  std::vector<int> ring_size;
  for (std::size_t k = 0; k < arc.size(); ++k) {
    const double s = arc[k];
    double r = kRadius, z = 0.0, spacing = side_spacing;
    if (s <= quarter_arc) {
      const double phi = s / kRadius;
      r = kRadius * std::sin(phi);
      z = -kHalfLength - kRadius * std::cos(phi);
      spacing = cap_spacing;
    }
    else if (s >= quarter_arc + 2.0 * kHalfLength) {
      const double phi = (s - 2.0 * kHalfLength) / kRadius;
      r = kRadius * std::sin(phi);
      z = kHalfLength - kRadius * std::cos(phi);
      spacing = cap_spacing;
    }
    else
      z = s - quarter_arc - kHalfLength;
    const int m = std::max(3, static_cast<int>(std::lround(2.0 * kPi * r / spacing)));
    ring_start.push_back(static_cast<std::uint32_t>(mesh.vertices.size()));
    ring_size.push_back(m);
    const double offset = (k % 2 == 0) ? 0.0 : 0.5; // staggered rings
    for (int i = 0; i < m; ++i) {
      const double theta = 2.0 * kPi * (i + offset) / m;
      mesh.vertices.emplace_back(r * std::cos(theta), r * std::sin(theta), z);
    }
  }
  const auto top = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.emplace_back(0.0, 0.0, kHalfLength + kRadius);

  const auto at = [&](std::size_t k, int i) { return ring_start[k] + i % ring_size[k]; };
  const auto angle = [&](std::size_t k, int i) {
    return (i + ((k % 2 == 0) ? 0.0 : 0.5)) / ring_size[k];
  };
  for (int i = 0; i < ring_size.front(); ++i)
    mesh.triangles.push_back({0u, at(0, i + 1), at(0, i)});
  for (std::size_t k = 0; k + 1 < arc.size(); ++k) {
    int i = 0, j = 0;
    while (i < ring_size[k] || j < ring_size[k + 1]) {
      if (j == ring_size[k + 1] || (i < ring_size[k] && angle(k, i + 1) <= angle(k + 1, j + 1))) {
        mesh.triangles.push_back({at(k, i), at(k, i + 1), at(k + 1, j)});
        ++i;
      }
      else {
        mesh.triangles.push_back({at(k, i), at(k + 1, j + 1), at(k + 1, j)});
        ++j;
      }
    }
  }
  const std::size_t last = arc.size() - 1;
  for (int i = 0; i < ring_size.back(); ++i)
    mesh.triangles.push_back({at(last, i), at(last, i + 1), top});
  return mesh;
}

double
bruteForceDistance(const Eigen::Vector3d& p, const TriangleMesh& mesh)
{
  double best = std::numeric_limits<double>::infinity();
  for (const Triangle& t : mesh.triangles) {
    const Eigen::Vector3d q =
        closestPointOnTriangle(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    best = std::min(best, (q - p).norm());
  }
  return best;
}

/** Largest gap between the unit sphere and the planes of the icosphere's faces. */
double
chordError(const TriangleMesh& sphere)
{
  double error = 0.0;
  for (const Triangle& t : sphere.triangles) {
    const Eigen::Vector3d& a = sphere.vertices[t[0]];
    const Eigen::Vector3d n =
        (sphere.vertices[t[1]] - a).cross(sphere.vertices[t[2]] - a).normalized();
    error = std::max(error, 1.0 - std::abs(n.dot(a)));
  }
  return error;
}

// ---------------------------------------------------------------------------
// Topology.

TEST(MeshTopology, IcosphereIsAnOrientedGenusZeroSphere)
{
  for (int subdivisions = 0; subdivisions <= 3; ++subdivisions) {
    const TopologyReport t = computeTopology(icosphere(subdivisions));
    EXPECT_EQ(t.components, 1u);
    EXPECT_EQ(t.euler_characteristic, 2);
    EXPECT_EQ(t.boundary_loops, 0u);
    EXPECT_EQ(t.non_manifold_edges, 0u);
    EXPECT_EQ(t.non_manifold_vertices, 0u);
    EXPECT_EQ(t.unreferenced_vertices, 0u);
    EXPECT_TRUE(t.oriented);
    ASSERT_EQ(t.per_component.size(), 1u);
    EXPECT_EQ(t.per_component[0].genus, 0);
    EXPECT_EQ(t.per_component[0].faces, 20u << (2 * subdivisions));
  }
}

TEST(MeshTopology, IcosphereFacesPointOutwards)
{
  const TriangleMesh mesh = icosphere(2);
  for (const Triangle& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d n = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
    EXPECT_GT(n.dot(a), 0.0);
  }
}

TEST(MeshTopology, TorusHasGenusOne)
{
  const TriangleMesh mesh = torusMesh(24, 12);
  const TopologyReport t = computeTopology(mesh);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler_characteristic, 0);
  EXPECT_EQ(t.boundary_loops, 0u);
  EXPECT_EQ(t.non_manifold_edges, 0u);
  EXPECT_EQ(t.non_manifold_vertices, 0u);
  EXPECT_TRUE(t.oriented);
  ASSERT_EQ(t.per_component.size(), 1u);
  EXPECT_EQ(t.per_component[0].genus, 1);
  // outward: the face normal agrees with the analytic vertex normal
  for (const Triangle& tri : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[tri[0]];
    const Eigen::Vector3d n = (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a);
    EXPECT_GT(n.dot(mesh.normals[tri[0]]), 0.0);
  }
}

TEST(MeshTopology, GridPatchHasOneBoundaryLoop)
{
  const TopologyReport t = computeTopology(gridPatch(6));
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.boundary_loops, 1u);
  EXPECT_EQ(t.euler_characteristic, 1);
  EXPECT_TRUE(t.oriented);
  EXPECT_EQ(t.non_manifold_vertices, 0u);
  ASSERT_EQ(t.per_component.size(), 1u);
  EXPECT_EQ(t.per_component[0].boundary_loops, 1u);
  EXPECT_EQ(t.per_component[0].genus, 0);
}

TEST(MeshTopology, DisjointMeshesAreSeparateComponents)
{
  const TriangleMesh sphere = icosphere(1);
  const TriangleMesh torus = torusMesh(16, 8);
  const TopologyReport t = computeTopology(merged(sphere, torus, Eigen::Vector3d(5.0, 0.0, 0.0)));
  EXPECT_EQ(t.components, 2u);
  EXPECT_EQ(t.euler_characteristic, 2);
  ASSERT_EQ(t.per_component.size(), 2u);
  // sorted by decreasing face count: the torus (256 faces) before the sphere (80)
  EXPECT_EQ(t.per_component[0].faces, torus.triangles.size());
  EXPECT_EQ(t.per_component[0].genus, 1);
  EXPECT_EQ(t.per_component[1].faces, sphere.triangles.size());
  EXPECT_EQ(t.per_component[1].genus, 0);
}

TEST(MeshTopology, BowTieHasOneNonManifoldVertex)
{
  const Points v = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  const TopologyReport t = computeTopology(fromTriangles(v, {{0, 1, 2}, {0, 3, 4}}));
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.non_manifold_vertices, 1u);
  EXPECT_EQ(t.non_manifold_edges, 0u);
  EXPECT_EQ(t.boundary_loops, 2u);
  EXPECT_TRUE(t.oriented);
}

TEST(MeshTopology, EdgeWithThreeFacesIsNonManifold)
{
  const Points v = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}};
  const TopologyReport t = computeTopology(fromTriangles(v, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}));
  EXPECT_EQ(t.non_manifold_edges, 1u);
  EXPECT_EQ(t.non_manifold_vertices, 0u);
  EXPECT_EQ(t.components, 1u);
}

TEST(MeshTopology, FlippedFaceIsNotOriented)
{
  TriangleMesh mesh = icosphere(1);
  std::swap(mesh.triangles[7][1], mesh.triangles[7][2]);
  const TopologyReport t = computeTopology(mesh);
  EXPECT_FALSE(t.oriented);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.non_manifold_edges, 0u);
  EXPECT_EQ(t.euler_characteristic, 2);
}

TEST(MeshTopology, UnreferencedAndOutOfRangeAreReported)
{
  TriangleMesh mesh = gridPatch(2);
  mesh.vertices.emplace_back(9.0, 9.0, 9.0);
  mesh.triangles.push_back({0, 1, 1000});
  const TopologyReport t = computeTopology(mesh);
  EXPECT_EQ(t.unreferenced_vertices, 1u);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.per_component[0].faces, 8u);
}

TEST(MeshTopology, EmptyMesh)
{
  const TopologyReport t = computeTopology(TriangleMesh{});
  EXPECT_EQ(t.components, 0u);
  EXPECT_EQ(t.euler_characteristic, 0);
  EXPECT_TRUE(t.per_component.empty());
}

// ---------------------------------------------------------------------------
// Quality.

TEST(MeshQuality, RegularSquareGrid)
{
  const int n = 8;
  const QualityReport q = computeQuality(gridPatch(n));
  EXPECT_DOUBLE_EQ(q.delaunay_fraction, 1.0); // cocircular quads: 90 + 90 degrees, a tie
  EXPECT_DOUBLE_EQ(q.min_angle_30_fraction, 1.0);
  EXPECT_DOUBLE_EQ(q.valence6_fraction, 1.0);
  EXPECT_DOUBLE_EQ(q.valence_outside_5_7_fraction, 0.0);
  EXPECT_EQ(q.degenerate_faces, 0u);
  EXPECT_EQ(q.duplicate_faces, 0u);
  const double axis_edges = 2.0 * n * (n + 1), diagonals = n * n;
  const double expected = (axis_edges + diagonals * std::sqrt(2.0)) / n / (axis_edges + diagonals);
  EXPECT_NEAR(q.mean_edge_length, expected, 1e-12);
  std::size_t referenced = 0;
  for (const std::size_t count : q.valence_histogram)
    referenced += count;
  EXPECT_EQ(referenced, static_cast<std::size_t>((n + 1) * (n + 1)));
}

TEST(MeshQuality, FlippedDiagonalOfSquareCellIsStillDelaunay)
{
  TriangleMesh grid = gridPatch(6);
  flipCellDiagonal(grid, 6, 2, 3);
  EXPECT_DOUBLE_EQ(computeQuality(grid).delaunay_fraction, 1.0);
}

TEST(MeshQuality, FlippedDiagonalOfEquilateralLatticeBreaksTwoFaces)
{
  const int n = 6;
  const TriangleMesh lattice = triangularLattice(n);
  EXPECT_DOUBLE_EQ(computeQuality(lattice).delaunay_fraction, 1.0);
  TriangleMesh flipped = lattice;
  flipCellDiagonal(flipped, n, 2, 3);
  ASSERT_TRUE(computeTopology(flipped).oriented);
  const double faces = 2.0 * n * n;
  const QualityReport q = computeQuality(flipped);
  EXPECT_NEAR(q.delaunay_fraction, (faces - 2.0) / faces, 1e-12);
  // the two new triangles have angles 30, 30, 120 degrees: still >= 30
  EXPECT_DOUBLE_EQ(q.min_angle_30_fraction, 1.0);
}

TEST(MeshQuality, IcosphereValences)
{
  const TriangleMesh mesh = icosphere(2);
  const QualityReport q = computeQuality(mesh);
  ASSERT_GE(q.valence_histogram.size(), 7u);
  EXPECT_EQ(q.valence_histogram[5], 12u);
  EXPECT_EQ(q.valence_histogram[6], mesh.vertices.size() - 12);
  EXPECT_NEAR(q.valence6_fraction, (mesh.vertices.size() - 12.0) / mesh.vertices.size(), 1e-12);
  EXPECT_DOUBLE_EQ(q.valence_outside_5_7_fraction, 0.0);
}

TEST(MeshQuality, UniformCapsuleHasFlatToCurvedRatioOne)
{
  for (const double spacing : {0.1, 0.05}) {
    const TriangleMesh capsule = capsuleMesh(spacing, spacing);
    const TopologyReport t = computeTopology(capsule);
    ASSERT_TRUE(t.oriented);
    ASSERT_EQ(t.components, 1u);
    ASSERT_EQ(t.boundary_loops, 0u);
    ASSERT_EQ(t.euler_characteristic, 2);
    EXPECT_NEAR(computeQuality(capsule).flat_to_curved_edge_ratio, 1.0, 0.05) << spacing;
  }
}

TEST(MeshQuality, FlatToCurvedRatioMeasuresFinerCurvedEnds)
{
  // Curvature is taken at a fixed scale, so the finer (and therefore locally
  // flatter-looking) hemispheres still rank as the most curved quarter.
  const double finer_ends = computeQuality(capsuleMesh(0.05, 0.1)).flat_to_curved_edge_ratio;
  EXPECT_NEAR(finer_ends, 2.0, 0.1);
  const double coarser_ends = computeQuality(capsuleMesh(0.1, 0.05)).flat_to_curved_edge_ratio;
  EXPECT_NEAR(coarser_ends, 0.5, 0.025);
  TriangleMesh scaled = capsuleMesh(0.05, 0.1);
  for (Eigen::Vector3d& v : scaled.vertices)
    v *= 10.0;
  EXPECT_NEAR(computeQuality(scaled).flat_to_curved_edge_ratio, finer_ends, 1e-9);
}

TEST(MeshQuality, FlatToCurvedRatioUndefinedOnTinyMeshes)
{
  const Points v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_TRUE(std::isnan(
      computeQuality(fromTriangles(v, {{0, 1, 2}, {1, 3, 2}})).flat_to_curved_edge_ratio));
}

TEST(MeshQuality, DegenerateAndDuplicateFaces)
{
  const Points v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
  const QualityReport q =
      computeQuality(fromTriangles(v, {{0, 1, 2}, {2, 1, 0}, {0, 1, 3}, {0, 0, 2}}));
  EXPECT_EQ(q.duplicate_faces, 1u);
  EXPECT_EQ(q.degenerate_faces, 2u); // collinear (0,1,3) and repeated-index (0,0,2)
}

// ---------------------------------------------------------------------------
// Closest point and distances.

TEST(ClosestPoint, EachVoronoiRegionOfATriangle)
{
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  const struct {
    Eigen::Vector3d p, expected;
  } cases[] = {
      {{-1, -1, 0.5}, a},
      {{2, -0.5, 1}, b},
      {{-0.3, 2, -1}, c},
      {{0.5, -1, 0.3}, {0.5, 0, 0}},
      {{1, 1, 0.7}, {0.5, 0.5, 0}},
      {{-1, 0.4, 2}, {0, 0.4, 0}},
      {{0.2, 0.3, 5}, {0.2, 0.3, 0}},
      {{0.2, 0.3, -5}, {0.2, 0.3, 0}},
      {{0.25, 0.25, 0}, {0.25, 0.25, 0}},
  };
  for (const auto& test_case : cases) {
    EXPECT_LT((closestPointOnTriangle(test_case.p, a, b, c) - test_case.expected).norm(), 1e-14)
        << test_case.p.transpose();
    // the answer does not depend on the vertex order
    EXPECT_LT((closestPointOnTriangle(test_case.p, c, b, a) - test_case.expected).norm(), 1e-14);
  }
}

TEST(ClosestPoint, DegenerateTriangleActsAsSegment)
{
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(2, 0, 0);
  const Eigen::Vector3d q = closestPointOnTriangle({1.5, 1, 0}, a, b, c);
  EXPECT_LT((q - Eigen::Vector3d(1.5, 0, 0)).norm(), 1e-14);
  const Eigen::Vector3d r = closestPointOnTriangle({-1, 0, 0}, a, a, a);
  EXPECT_LT(r.norm(), 1e-14);
}

TEST(ClosestPoint, MatchesBruteForceOnRandomTriangles)
{
  SplitMix64 rng(42);
  const auto random_point = [&rng](double extent) {
    return Eigen::Vector3d(
        rng.uniform(-extent, extent), rng.uniform(-extent, extent), rng.uniform(-extent, extent));
  };
  constexpr int kGrid = 150;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d a = random_point(1.0), b = random_point(1.0), c = random_point(1.0);
    const Eigen::Vector3d p = random_point(2.0);
    const Eigen::Vector3d q = closestPointOnTriangle(p, a, b, c);
    double brute = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= kGrid; ++i)
      for (int j = 0; i + j <= kGrid; ++j) {
        const Eigen::Vector3d g = a + (b - a) * i / kGrid + (c - a) * j / kGrid;
        brute = std::min(brute, (g - p).norm());
      }
    const double spacing = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()}) / kGrid;
    EXPECT_LE((q - p).norm(), brute + 1e-12) << "trial " << trial;
    EXPECT_GE((q - p).norm(), brute - spacing) << "trial " << trial;
    // q lies in the triangle: its barycentric coordinates are in [0, 1]
    const Eigen::Vector3d n = (b - a).cross(c - a);
    EXPECT_LT(std::abs(n.normalized().dot(q - a)), 1e-9);
    EXPECT_GE(n.dot((b - a).cross(q - a)), -1e-12);
    EXPECT_GE(n.dot((c - b).cross(q - b)), -1e-12);
    EXPECT_GE(n.dot((a - c).cross(q - c)), -1e-12);
  }
}

TEST(MeshDistance, TreeMatchesBruteForce)
{
  const TriangleMesh mesh = torusMesh(20, 10);
  SplitMix64 rng(7);
  Points queries;
  for (int i = 0; i < 300; ++i)
    queries.emplace_back(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-1, 1));
  const std::vector<double> distances = distancesToMesh(queries, mesh);
  ASSERT_EQ(distances.size(), queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i)
    EXPECT_NEAR(distances[i], bruteForceDistance(queries[i], mesh), 1e-12);
}

TEST(MeshDistance, IcosphereAgainstAnalyticSphere)
{
  const TriangleMesh mesh = icosphere(4);
  const double chord = chordError(mesh);
  ASSERT_GT(chord, 0.0);
  for (const double radius : {1.0, 1.5, 0.5}) {
    const Points samples = sampleSphere(2000, radius, Eigen::Vector3d::Zero(), 3);
    const std::vector<double> d = distancesToMesh(samples, mesh);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double analytic = sphereDistance(samples[i], Eigen::Vector3d::Zero(), 1.0);
      EXPECT_LE(std::abs(d[i] - analytic), chord + 1e-12) << "radius " << radius;
    }
  }
}

TEST(MeshDistance, ReportOnSphereSamples)
{
  const TriangleMesh mesh = icosphere(4);
  const double chord = chordError(mesh);
  const Points samples = sampleSphere(5000, 1.0, Eigen::Vector3d::Zero(), 11);
  const DistanceReport d = computeDistances(samples, mesh);
  EXPECT_GT(d.rms_samples_to_mesh, 0.0);
  EXPECT_LE(d.rms_samples_to_mesh, d.max_samples_to_mesh);
  EXPECT_LE(d.max_samples_to_mesh, chord + 1e-12);
  EXPECT_GT(d.max_mesh_to_samples, 0.0);
  EXPECT_LT(d.max_mesh_to_samples, 0.1);
  EXPECT_NEAR(d.bbox_longest_edge, 2.0, 0.02);
  // about sqrt(area / n) for a uniform sample, times a constant below 1
  const double typical = std::sqrt(4.0 * std::acos(-1.0) / 5000);
  EXPECT_GT(d.mean_sample_spacing, 0.1 * typical);
  EXPECT_LT(d.mean_sample_spacing, typical);
  EXPECT_GE(d.samples_within_tenth_spacing_fraction, 0.0);
  EXPECT_LE(d.samples_within_tenth_spacing_fraction, 1.0);
}

TEST(MeshDistance, SamplesOnThePlaneOfAGrid)
{
  const TriangleMesh grid = gridPatch(4);
  Points samples = samplePlanarPatch(500, 1.0, 5);
  for (Eigen::Vector3d& p : samples)
    p += Eigen::Vector3d(0.5, 0.5, 0.0);
  const DistanceReport d = computeDistances(samples, grid);
  EXPECT_LT(d.max_samples_to_mesh, 1e-12);
  EXPECT_DOUBLE_EQ(d.samples_within_tenth_spacing_fraction, 1.0);
}

TEST(MeshDistance, EmptyInputsGiveNaNNotCrashes)
{
  const DistanceReport no_samples = computeDistances({}, icosphere(0));
  EXPECT_TRUE(std::isnan(no_samples.rms_samples_to_mesh));
  EXPECT_TRUE(std::isnan(no_samples.mean_sample_spacing));
  const DistanceReport no_mesh = computeDistances(sampleSphere(10, 1.0, {0, 0, 0}, 1), {});
  EXPECT_TRUE(std::isnan(no_mesh.max_samples_to_mesh));
  EXPECT_TRUE(std::isnan(no_mesh.rms_mesh_to_samples));
  EXPECT_GT(no_mesh.mean_sample_spacing, 0.0);
}

// ---------------------------------------------------------------------------
// Evaluation and formatting.

TEST(MeshEvaluation, JsonAndTextContainTheFields)
{
  const MeshEvaluation e =
      evaluateMesh(sampleSphere(1000, 1.0, Eigen::Vector3d::Zero(), 5), icosphere(3));
  EXPECT_EQ(e.topology.components, 1u);
  const std::string json = toJson(e);
  for (const char* key : {"\"topology\"",
                          "\"quality\"",
                          "\"distance\"",
                          "\"per_component\"",
                          "\"genus\":0",
                          "\"oriented\":true",
                          "\"delaunay_fraction\"",
                          "\"valence_histogram\"",
                          "\"rms_samples_to_mesh\"",
                          "\"samples_within_tenth_spacing_fraction\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_EQ(json.front(), '{');
  EXPECT_EQ(json.back(), '}');
  EXPECT_EQ(std::count(json.begin(), json.end(), '{'), std::count(json.begin(), json.end(), '}'));
  const std::string text = toText(e);
  EXPECT_NE(text.find("1 component(s)"), std::string::npos);
  EXPECT_NE(text.find("genus 0"), std::string::npos);
}

TEST(MeshEvaluation, NonFiniteValuesAreJsonNull)
{
  const std::string json = toJson(evaluateMesh({}, icosphere(0)));
  EXPECT_NE(json.find("\"rms_samples_to_mesh\":null"), std::string::npos);
  EXPECT_EQ(json.find("nan"), std::string::npos);
}

/** The origin-centred cube of the given edge, each face an n x n grid of
 * square cells cut in two, welded along the cube's edges, faces outwards. */
TriangleMesh
griddedCube(double edge, int n)
{
  TriangleMesh mesh;
  std::map<std::array<int, 3>, std::uint32_t> index_of;
  const auto vertex = [&](std::array<int, 3> g) {
    const auto [it, added] = index_of.emplace(g, static_cast<std::uint32_t>(mesh.vertices.size()));
    if (added)
      mesh.vertices.emplace_back(Eigen::Vector3d(g[0], g[1], g[2]) * edge / n -
                                 Eigen::Vector3d::Constant(0.5 * edge));
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (const int side : {0, n})
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          std::array<std::uint32_t, 4> corner{};
          const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
          for (int c = 0; c < 4; ++c) {
            std::array<int, 3> g{};
            g[axis] = side;
            g[(axis + 1) % 3] = i + di[c];
            g[(axis + 2) % 3] = j + dj[c];
            corner[c] = vertex(g);
          }
          if (side == n) {
            mesh.triangles.push_back({corner[0], corner[1], corner[2]});
            mesh.triangles.push_back({corner[0], corner[2], corner[3]});
          }
          else {
            mesh.triangles.push_back({corner[0], corner[2], corner[1]});
            mesh.triangles.push_back({corner[0], corner[3], corner[2]});
          }
        }
  return mesh;
}

TEST(FeatureDistance, ACubeHasTwelveSharpEdgesAndNoDistanceToItself)
{
  const TriangleMesh truth = griddedCube(1.0, 1);
  ASSERT_EQ(computeTopology(truth).euler_characteristic, 2);
  const FeatureDistanceReport r =
      computeFeatureDistances(griddedCube(1.0, 4), truth, sampleCube(5000, 1.0, 1), 30.0, 1.0);
  EXPECT_EQ(r.feature_edges, 12u);
  EXPECT_NEAR(r.feature_length, 12.0, 1e-12);
  EXPECT_GT(r.seen_feature_points, 0u);
  EXPECT_EQ(r.unseen_feature_points, 0u);
  EXPECT_LT(r.max_feature_to_mesh, 1e-12);
  EXPECT_GT(r.mesh_points_near_features, 0u);
  EXPECT_LT(r.max_mesh_to_truth_near_features, 1e-12);
  EXPECT_LT(r.max_mesh_to_truth, 1e-12);
}

TEST(FeatureDistance, ALargerCubeStandsOffByItsFaceAndCornerDistances)
{
  // Edge 1.2 around the unit cube: each point of the unit cube's edges is 0.1
  // from the nearest face, the larger cube's corners are sqrt(3) x 0.1 from
  // the unit cube's (the farthest of its points).
  const FeatureDistanceReport r = computeFeatureDistances(
      griddedCube(1.2, 4), griddedCube(1.0, 1), sampleCube(5000, 1.0, 1), 30.0, 1.0);
  EXPECT_NEAR(r.max_feature_to_mesh, 0.1, 1e-9);
  EXPECT_NEAR(r.rms_feature_to_mesh, 0.1, 1e-9);
  EXPECT_NEAR(r.max_mesh_to_truth_near_features, std::sqrt(3.0) * 0.1, 1e-9);
  EXPECT_NEAR(r.max_mesh_to_truth, std::sqrt(3.0) * 0.1, 1e-9);
  EXPECT_NE(toText(r).find("12 sharp edge(s)"), std::string::npos);
}

TEST(FeatureDistance, FeaturesWithNoSampleNearAreNotScored)
{
  // Samples on the face z = 0.5 only: its four edges are seen, the other eight
  // edges' points away from that face are not.
  Points top;
  for (const Eigen::Vector3d& p : sampleCube(20000, 1.0, 2))
    if (p.z() > 0.5 - 1e-12)
      top.push_back(p);
  const FeatureDistanceReport r =
      computeFeatureDistances(griddedCube(1.0, 4), griddedCube(1.0, 1), top, 30.0, 1.0);
  EXPECT_GT(r.seen_feature_points, 0u);
  EXPECT_GT(r.unseen_feature_points, r.seen_feature_points);
  const FeatureDistanceReport none =
      computeFeatureDistances(griddedCube(1.0, 4), griddedCube(1.0, 1), {}, 30.0, 1.0);
  EXPECT_EQ(none.seen_feature_points, 0u);
  EXPECT_TRUE(std::isnan(none.max_feature_to_mesh));
  const FeatureDistanceReport empty =
      computeFeatureDistances({}, griddedCube(1.0, 1), top, 30.0, 1.0);
  EXPECT_TRUE(std::isnan(empty.max_feature_to_mesh));
}

TEST(FeatureDistance, NoSharpEdgesOnASphere)
{
  const FeatureDistanceReport r = computeFeatureDistances(
      icosphere(3), icosphere(3), sampleSphere(1000, 1.0, Eigen::Vector3d::Zero(), 3), 30.0, 1.0);
  EXPECT_EQ(r.feature_edges, 0u);
  EXPECT_EQ(r.seen_feature_points + r.unseen_feature_points, 0u);
  EXPECT_TRUE(std::isnan(r.max_feature_to_mesh));
  EXPECT_TRUE(std::isnan(r.max_mesh_to_truth_near_features));
}

// ---------------------------------------------------------------------------
// Procedural shapes: samples lie on their analytic surfaces.

TEST(ProceduralShapes, SamplesLieOnTheirSurfaces)
{
  for (const Eigen::Vector3d& p : sampleSphere(500, 2.0, {1, 2, 3}, 1))
    EXPECT_LT(sphereDistance(p, {1, 2, 3}, 2.0), 1e-12);
  for (const Eigen::Vector3d& p : sampleEllipsoid(500, {3, 2, 1}, 2))
    EXPECT_LT(ellipsoidDistance(p, {3, 2, 1}), 1e-9);
  for (const Eigen::Vector3d& p : sampleTorus(500, 2.0, 0.5, 3))
    EXPECT_LT(torusDistance(p, 2.0, 0.5), 1e-12);
  for (const Eigen::Vector3d& p : sampleCube(500, 2.0, 4))
    EXPECT_LT(cubeDistance(p, 2.0), 1e-12);
  for (const Eigen::Vector3d& p : samplePlanarPatch(500, 2.0, 5))
    EXPECT_LT(planarPatchDistance(p, 2.0), 1e-12);
  for (const Eigen::Vector3d& p : sampleBlob(500, 1.0, 6))
    EXPECT_LT(blobRadialDistance(p, 1.0), 1e-12);
}

TEST(ProceduralShapes, DeterministicAndSeedDependent)
{
  const Points a = sampleTorus(100, 1.0, 0.3, 9);
  const Points b = sampleTorus(100, 1.0, 0.3, 9);
  const Points c = sampleTorus(100, 1.0, 0.3, 10);
  EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin()));
  EXPECT_FALSE(std::equal(a.begin(), a.end(), c.begin()));
}

TEST(ProceduralShapes, AnalyticDistancesOffTheSurface)
{
  EXPECT_NEAR(sphereDistance({0, 0, 3}, {0, 0, 0}, 1.0), 2.0, 1e-15);
  EXPECT_NEAR(torusDistance({0, 0, 0}, 2.0, 0.5), 1.5, 1e-15);
  EXPECT_NEAR(torusDistance({2, 0, 1}, 2.0, 0.5), 0.5, 1e-15);
  EXPECT_NEAR(cubeDistance({0, 0, 0}, 2.0), 1.0, 1e-15);
  EXPECT_NEAR(cubeDistance({2, 2, 0}, 2.0), std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(ellipsoidDistance({5, 0, 0}, {3, 2, 1}), 2.0, 1e-9);
  EXPECT_NEAR(ellipsoidDistance({0, 0, 0}, {3, 2, 1}), 1.0, 1e-9);
  EXPECT_NEAR(ellipsoidDistance({0, 0, 4}, {3, 2, 1}), 3.0, 1e-9);
  EXPECT_NEAR(planarPatchDistance({2, 0, 1}, 2.0), std::sqrt(2.0), 1e-15);
}

TEST(ProceduralShapes, EllipsoidDistanceMatchesDenseSearch)
{
  const Eigen::Vector3d radii(2.0, 1.2, 0.7);
  SplitMix64 rng(13);
  const Points surface = sampleEllipsoid(200000, radii, 14);
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector3d p(rng.uniform(-3, 3), rng.uniform(-2, 2), rng.uniform(-1.5, 1.5));
    double nearest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& s : surface)
      nearest = std::min(nearest, (s - p).norm());
    const double d = ellipsoidDistance(p, radii);
    EXPECT_LE(d, nearest + 1e-9);
    EXPECT_GE(d, nearest - 0.02);
  }
}

// ---------------------------------------------------------------------------
// Dihedral angles, small components, genus, the view from the sensor.

TEST(DihedralAngles, FlatGridHasNoBend)
{
  const TriangleMesh grid = gridPatch(5);
  const std::vector<double> angles = dihedralAngles(grid);
  // 5 x 5 cells: 60 horizontal and vertical edges and 25 diagonals, 20 on the boundary
  EXPECT_EQ(angles.size(), 65u);
  for (const double a : angles)
    EXPECT_EQ(a, 0.0);
  const QualityReport q = computeQuality(grid);
  EXPECT_EQ(q.dihedral_median_degrees, 0.0);
  EXPECT_EQ(q.dihedral_p90_degrees, 0.0);
}

TEST(DihedralAngles, CubeGridBendsNinetyDegreesAlongItsEdges)
{
  for (const int n : {4, 10}) {
    const std::vector<double> angles = dihedralAngles(griddedCube(1.0, n));
    // 3n^2 - 2n interior edges in each face, n along each of the 12 cube edges
    ASSERT_EQ(angles.size(), static_cast<std::size_t>(18 * n * n));
    const auto bent =
        std::count_if(angles.begin(), angles.end(), [](double a) { return a > 1e-9; });
    EXPECT_EQ(bent, 12 * n);
    for (const double a : angles)
      EXPECT_TRUE(std::abs(a) < 1e-9 || std::abs(a - 90.0) < 1e-9) << a;
  }
  // n = 4: 48 of 288 angles (1/6) are 90 degrees, so the 90th percentile is 90;
  // n = 10: 120 of 1800 (1/15), so it is 0
  const QualityReport q4 = computeQuality(griddedCube(1.0, 4));
  EXPECT_NEAR(q4.dihedral_median_degrees, 0.0, 1e-9);
  EXPECT_NEAR(q4.dihedral_p90_degrees, 90.0, 1e-9);
  EXPECT_NEAR(computeQuality(griddedCube(1.0, 10)).dihedral_p90_degrees, 0.0, 1e-9);
}

TEST(DihedralAngles, FoldedPairWhateverItsOrientation)
{
  // faces 0-1-2 (normal +z) and 0-3-1 with corner 3 lifted 60 degrees off the
  // plane of the first towards it: the normals are 120 degrees apart
  const Points v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, std::cos(kPi / 3.0), std::sin(kPi / 3.0)}};
  TriangleMesh pair = fromTriangles(v, {{0, 1, 2}, {0, 3, 1}});
  std::vector<double> angles = dihedralAngles(pair);
  ASSERT_EQ(angles.size(), 1u);
  EXPECT_NEAR(angles[0], 120.0, 1e-9);
  pair.triangles[1] = {0, 1, 3}; // the second face flipped: the same bend
  angles = dihedralAngles(pair);
  ASSERT_EQ(angles.size(), 1u);
  EXPECT_NEAR(angles[0], 120.0, 1e-9);
}

TEST(DihedralAngles, PercentilesInterpolateBetweenOrderStatistics)
{
  EXPECT_DOUBLE_EQ(eval::percentile({90.0, 0.0}, 0.5), 45.0);
  EXPECT_DOUBLE_EQ(eval::percentile({90.0, 0.0}, 0.9), 81.0);
  EXPECT_DOUBLE_EQ(eval::percentile({3.0, 1.0, 2.0}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(eval::percentile({3.0, 1.0, 2.0}, 1.0), 3.0);
  EXPECT_TRUE(std::isnan(eval::percentile({}, 0.5)));
}

TEST(DihedralAngles, NoInteriorEdgeIsNaN)
{
  const Points v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const QualityReport q = computeQuality(fromTriangles(v, {{0, 1, 2}}));
  EXPECT_TRUE(std::isnan(q.dihedral_median_degrees));
  EXPECT_TRUE(std::isnan(q.dihedral_p90_degrees));
}

TEST(MeshTopology, SmallComponentsAndLargestGenus)
{
  // two spheres (80 faces each) and a torus (16 x 8 x 2 = 256 faces): none under 1 %
  const TriangleMesh spheres = merged(icosphere(1), icosphere(1), Eigen::Vector3d(3.0, 0.0, 0.0));
  const TopologyReport two = computeTopology(spheres);
  EXPECT_EQ(two.components, 2u);
  EXPECT_EQ(two.small_components, 0u);
  EXPECT_EQ(two.largest_genus, 0);
  TriangleMesh mesh = merged(spheres, torusMesh(16, 8), Eigen::Vector3d(0.0, 5.0, 0.0));
  TopologyReport t = computeTopology(mesh);
  EXPECT_EQ(t.components, 3u);
  EXPECT_EQ(t.small_components, 0u);
  EXPECT_EQ(t.largest_genus, 1);
  // a lone triangle is 1 face of 417 (under 1 %); an icosahedron, 20 of 437, is not
  const Points v = {{9, 9, 9}, {10, 9, 9}, {9, 10, 9}};
  mesh = merged(mesh, fromTriangles(v, {{0, 1, 2}}), Eigen::Vector3d::Zero());
  t = computeTopology(mesh);
  EXPECT_EQ(t.small_components, 1u);
  mesh = merged(mesh, icosphere(0), Eigen::Vector3d(0.0, -5.0, 0.0));
  t = computeTopology(mesh);
  EXPECT_EQ(t.components, 5u);
  EXPECT_EQ(t.small_components, 1u);
  EXPECT_EQ(t.largest_genus, 1);
}

TEST(MeshTopology, GenusCountsBoundaries)
{
  // a torus with one face removed: euler -1, one boundary loop, genus 1 (chi = 2 - 2g - b)
  TriangleMesh torus = torusMesh(16, 8);
  torus.triangles.pop_back();
  const TopologyReport t = computeTopology(torus);
  ASSERT_EQ(t.per_component.size(), 1u);
  EXPECT_EQ(t.per_component[0].euler, -1);
  EXPECT_EQ(t.per_component[0].boundary_loops, 1u);
  EXPECT_EQ(t.largest_genus, 1);
  // an open grid: genus 0 with its boundary
  EXPECT_EQ(computeTopology(gridPatch(4)).largest_genus, 0);
}

TEST(ViewMetrics, TriangleSeenEdgeOnOrFaceOn)
{
  const Points v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const TriangleMesh triangle = fromTriangles(v, {{0, 1, 2}});
  const Eigen::Vector3d centroid(1.0 / 3.0, 1.0 / 3.0, 0.0);
  const auto seenAt = [&](double degrees) {
    const double a = degrees * kPi / 180.0;
    return computeView(triangle, centroid - 5.0 * Eigen::Vector3d(std::sin(a), 0.0, std::cos(a)));
  };
  EXPECT_EQ(seenAt(0.0).edge_on_area_fraction, 0.0);
  EXPECT_EQ(seenAt(75.0).edge_on_area_fraction, 0.0);
  EXPECT_EQ(seenAt(79.9).edge_on_faces, 0u);
  EXPECT_EQ(seenAt(80.1).edge_on_faces, 1u);
  EXPECT_EQ(seenAt(85.0).edge_on_area_fraction, 1.0);
  EXPECT_EQ(seenAt(90.0).edge_on_area_fraction, 1.0);
  // from behind: the normal's line counts, not its direction
  EXPECT_EQ(seenAt(180.0 - 85.0).edge_on_area_fraction, 1.0);
  EXPECT_EQ(seenAt(180.0).edge_on_area_fraction, 0.0);
  const ViewReport r = seenAt(85.0);
  EXPECT_EQ(r.sensor_origin,
            centroid - 5.0 * Eigen::Vector3d(
                                 std::sin(85.0 * kPi / 180.0), 0.0, std::cos(85.0 * kPi / 180.0)));
}

TEST(ViewMetrics, AreaFractionOfACubeSeenAlongItsAxis)
{
  // from far along +z the four side faces are edge-on: 4 of 6 equal faces
  const ViewReport r = computeView(griddedCube(1.0, 3), Eigen::Vector3d(0.0, 0.0, 1e6));
  EXPECT_NEAR(r.edge_on_area_fraction, 4.0 / 6.0, 1e-12);
  EXPECT_EQ(r.edge_on_faces, 4u * 18u);
  EXPECT_TRUE(
      std::isnan(computeView(TriangleMesh{}, Eigen::Vector3d::Zero()).edge_on_area_fraction));
}

TEST(MeshEvaluation, ViewOnlyWithASensor)
{
  const Points samples = sampleSphere(500, 1.0, Eigen::Vector3d::Zero(), 3);
  const MeshEvaluation without = evaluateMesh(samples, icosphere(2));
  EXPECT_FALSE(without.view.has_value());
  EXPECT_EQ(toJson(without).find("\"view\""), std::string::npos);
  const MeshEvaluation with = evaluateMesh(samples, icosphere(2), Eigen::Vector3d(0, 0, 10));
  ASSERT_TRUE(with.view.has_value());
  const std::string json = toJson(with);
  for (const char* key : {"\"view\":{\"sensor_origin\":[0,0,10]",
                          "\"edge_on_area_fraction\"",
                          "\"dihedral_median_degrees\"",
                          "\"dihedral_p90_degrees\"",
                          "\"small_components\":0",
                          "\"largest_genus\":0"})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_NE(toText(with).find("view from 0,0,10"), std::string::npos);
}

} // namespace
} // namespace test
} // namespace sgc
} // namespace pcl
