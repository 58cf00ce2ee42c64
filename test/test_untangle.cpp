/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_sgc/engine.h>
#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/self_intersections.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "mesh_truths.h"
#include "neural_mesh_io.h"
#include "procedural_shapes.h"
#include "refinement/untangle.h"
#include "run_engine.h"
#include "util/assert.h"
#include "util/float_rounding.h"

#include <cmath>
#include <utility>
#include <vector>

namespace pcl {
namespace sgc {
namespace test {
namespace {

std::size_t
pairsOf(const NeuralMesh& mesh)
{
  return findSelfIntersections(toTriangleMesh(mesh), 0).face_pairs;
}

/** Untangles mesh with the default options; checks that it ends valid and
 * without intersections and that it had some. */
UntangleReport
untangleIntersecting(NeuralMesh& mesh)
{
  EXPECT_GT(pairsOf(mesh), 0u);
  std::vector<VertexId> removed;
  const UntangleReport report = untangle(mesh, UntangleOptions(), {}, removed);
  EXPECT_GT(report.pairs_before, 0u);
  EXPECT_EQ(report.pairs_after, 0u);
  EXPECT_EQ(pairsOf(mesh), 0u);
  EXPECT_EQ(mesh.validate(), "");
  return report;
}

/** Untangles mesh by deleting faces only (no pushing, no relaxing), as the
 * last resort does; checks that it ends valid. */
UntangleReport
untangleByDeleting(NeuralMesh& mesh)
{
  UntangleOptions delete_only;
  delete_only.push_rounds = 0;
  delete_only.relax_rounds = 0;
  std::vector<VertexId> removed;
  const UntangleReport report = untangle(mesh, delete_only, {}, removed);
  EXPECT_EQ(mesh.validate(), "");
  return report;
}

TEST(Untangle, LeavesAMeshWithoutIntersectionsUntouched)
{
  const TriangleMesh sphere = icosphere(3);
  NeuralMesh mesh = toNeuralMesh(sphere);
  std::vector<VertexId> removed;
  const UntangleReport report = untangle(mesh, UntangleOptions(), {}, removed);
  EXPECT_EQ(report.pairs_before, 0u);
  EXPECT_EQ(report.relaxed_vertices, 0u);
  EXPECT_TRUE(removed.empty());
  const TriangleMesh after = toTriangleMesh(mesh);
  ASSERT_EQ(after.vertices.size(), sphere.vertices.size());
  for (std::size_t i = 0; i < after.vertices.size(); ++i)
    EXPECT_EQ(after.vertices[i], roundedToFloat(sphere.vertices[i]));
}

TEST(Untangle, RelaxingUnfoldsAFoldedFan)
{
  // An interior vertex of a flat grid pulled across its neighbours: its fan
  // folds over the faces beyond (a coplanar overlap counts as intersecting).
  TriangleMesh grid = gridPatch(6);
  const std::size_t center = 3 * 7 + 3;
  grid.vertices[center] += Eigen::Vector3d(2.5 / 6.0, 0.3 / 6.0, 0.0);
  NeuralMesh mesh = toNeuralMesh(grid);
  EXPECT_EQ(untangleIntersecting(mesh).deleted_faces, 0u);
  EXPECT_EQ(mesh.numFaces(), grid.triangles.size());
}

TEST(Untangle, CutsTwoFlatSheetsThroughEachOtherApart)
{
  // Two flat 8 x 8 grids crossing at right angles: relaxing moves no vertex of
  // a flat grid, and pushing one grid's faces off the other's plane bends it
  // through the next faces, so faces are deleted along the crossing.
  const TriangleMesh grid = gridPatch(8);
  TriangleMesh crossing = grid;
  const auto offset = static_cast<std::uint32_t>(grid.vertices.size());
  for (const Eigen::Vector3d& p : grid.vertices)
    crossing.vertices.emplace_back(0.53, p.x(), p.y() - 0.47);
  for (const Triangle& t : grid.triangles)
    crossing.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  NeuralMesh mesh = toNeuralMesh(crossing);
  EXPECT_GT(untangleIntersecting(mesh).deleted_faces, 0u);
  EXPECT_GE(mesh.numFaces(), crossing.triangles.size() * 8 / 10);
}

TEST(Untangle, NoisySphereAtOneVertexPerSampleComesOutClean)
{
  // 1,500 samples with noise of 8-10 % of the radius, one vertex per sample:
  // each of these meshes intersected itself in 2 pairs before the untangling.
  const std::vector<std::pair<int, double>> runs{{1, 0.08}, {2, 0.1}, {3, 0.1}};
  for (const auto& [seed, sigma] : runs) {
    SCOPED_TRACE(seed);
    const Points samples =
        withNoise(sampleSphere(1500, 1.0, Eigen::Vector3d::Zero(), seed), sigma, seed + 100);
    Parameters p;
    p.target_vertices = 1500;
    Statistics stats;
    const TriangleMesh mesh = runEngine(samples, p, &stats);
    EXPECT_GT(stats.untangled_pairs, 0u);
    EXPECT_EQ(stats.self_intersecting_pairs, 0u);
    expectClosedSurface(mesh, 0);
  }
}

TEST(Untangle, DeletingLeavesAClosedSurfaceClosed)
{
  // A knot in a closed icosphere: a vertex and its ring drawn together to a
  // thousandth of their size and turned over (each point mirrored through
  // the vertex), so the tiny faces of its fan and the long faces around them
  // fold through each other. Without pushing and relaxing, faces are deleted
  // there; the holes so opened are closed again (widened first where a fan
  // still meets the knot): the sphere stays closed.
  const TriangleMesh sphere = icosphere(3);
  TriangleMesh knotted = sphere;
  const Eigen::Vector3d centre = sphere.vertices[0];
  for (const Triangle& t : sphere.triangles)
    if (t[0] == 0 || t[1] == 0 || t[2] == 0)
      for (const std::uint32_t v : t)
        knotted.vertices[v] = centre - 1e-3 * (sphere.vertices[v] - centre);
  NeuralMesh mesh = toNeuralMesh(knotted);
  ASSERT_GT(pairsOf(mesh), 0u);
  const UntangleReport report = untangleByDeleting(mesh);
  EXPECT_GT(report.deleted_faces, 0u);
  EXPECT_GT(report.refilled_holes, 0u);
  expectClosedSurface(toTriangleMesh(mesh), 0);

  NeuralMesh with_defaults = toNeuralMesh(knotted);
  untangleIntersecting(with_defaults);
  expectClosedSurface(toTriangleMesh(with_defaults), 0);
}

TEST(Untangle, AHoleWhoseCentreFanIntersectsIsClosedFromACorner)
{
  // Two faces of a closed icosphere, (a, c, b) and (c, a, d), meet along a
  // ridge a-c; below it lie the quad's centre M (the mean of a, b, c, d) and,
  // deeper, the valley diagonal b-d's middle V. A thin tetrahedron of tiny
  // faces runs along the line through the ridge's middle R, M and V, from
  // above R to between M and V: it cuts both faces (deleted, the larger of
  // their pairs), so a fan around a new vertex at M meets it and so would
  // the faces from corner a or c; the two faces from corner b or d (the
  // valley) pass below it and close the sphere again.
  const TriangleMesh sphere = icosphere(1);
  const Triangle f1 = sphere.triangles[0];
  const std::uint32_t a = f1[0], c = f1[1], b = f1[2];
  std::uint32_t d = 0;
  for (const Triangle& t : sphere.triangles)
    for (int k = 0; k < 3; ++k)
      if (t[k] == c && t[(k + 1) % 3] == a)
        d = t[(k + 2) % 3];
  const Eigen::Vector3d& pa = sphere.vertices[a];
  const Eigen::Vector3d& pc = sphere.vertices[c];
  const Eigen::Vector3d r = 0.5 * (pa + pc);
  const Eigen::Vector3d v = 0.5 * (sphere.vertices[b] + sphere.vertices[d]);
  const Eigen::Vector3d m = 0.5 * (r + v);
  const Eigen::Vector3d up = r - v;
  const Eigen::Vector3d top = r + 0.5 * up;
  const Eigen::Vector3d bottom = m - 0.25 * up;
  const Eigen::Vector3d side = up.normalized().cross((pc - pa).normalized());
  const double w = 0.05 * up.norm();
  TriangleMesh pierced = sphere;
  const auto n = static_cast<std::uint32_t>(pierced.vertices.size());
  pierced.vertices.push_back(top);
  for (int k = 0; k < 3; ++k) {
    const double angle = 2.0943951023931953 * k;
    pierced.vertices.push_back(bottom + w * (std::cos(angle) * side +
                                             std::sin(angle) * (pc - pa).normalized()));
  }
  pierced.triangles.push_back({n, n + 1, n + 2});
  pierced.triangles.push_back({n, n + 2, n + 3});
  pierced.triangles.push_back({n, n + 3, n + 1});
  pierced.triangles.push_back({n + 1, n + 3, n + 2});
  NeuralMesh mesh = toNeuralMesh(pierced);
  ASSERT_GT(pairsOf(mesh), 0u);
  const UntangleReport report = untangleByDeleting(mesh);
  EXPECT_EQ(report.deleted_faces, 2u);
  EXPECT_EQ(report.refilled_holes, 1u);
  const TriangleMesh out = toTriangleMesh(mesh);
  EXPECT_EQ(findSelfIntersections(out, 0).face_pairs, 0u);
  EXPECT_EQ(out.triangles.size(), pierced.triangles.size());
  const TopologyReport topology = computeTopology(out);
  EXPECT_EQ(topology.components, 2u); // the sphere closed again, and the tetrahedron
  EXPECT_EQ(topology.boundary_loops, 0u);
  EXPECT_EQ(topology.euler_characteristic, 4);
  EXPECT_EQ(topology.non_manifold_edges, 0u);
}

TEST(Untangle, FindsPairsThatOnlyTouchOnceRoundedToFloat)
{
  // Two triangles in parallel planes x = 1 and x = 1 + 1e-9 (where the output
  // puts them), one over the other: apart in double, coplanar and overlapping
  // once the coordinates are rounded to float, as files store them.
  TriangleMesh two;
  two.vertices = {{0.0, 0.0, 0.0},
                  {0.0, 1.0, 0.0},
                  {0.0, 0.0, 1.0},
                  {1.0, 0.1, 0.1},
                  {1.0, 0.9, 0.1},
                  {1.0, 0.1, 0.9}};
  two.triangles = {{0, 1, 2}, {3, 4, 5}};
  NeuralMesh mesh = toNeuralMesh(two);
  const Placement place = [](const NeuralMesh::Position& q) {
    return Eigen::Vector3d(1.0 + 1e-9 * q.x(), q.y(), q.z());
  };
  std::vector<VertexId> removed;
  const UntangleReport report = untangle(mesh, UntangleOptions(), place, removed);
  EXPECT_EQ(report.pairs_before, 1u);
  TriangleMesh saved = toTriangleMesh(mesh);
  for (Eigen::Vector3d& v : saved.vertices)
    v = roundedToFloat(place(v.cast<float>()));
  EXPECT_EQ(findSelfIntersections(saved, 0).face_pairs, 0u);
}

TEST(FloatRounding, RoundsEveryCoordinate)
{
  // 0.1 rounded to float is 0x1.99999ap-4 (0.100000001490116...).
  EXPECT_EQ(roundedToFloat(Eigen::Vector3d(0.1, 0.1, 0.1)),
            Eigen::Vector3d::Constant(0x1.99999ap-4));
}

TEST(ClosedFragments, ANoiseBallOverAnOpenSheetIsRemoved)
{
  // A flat patch (an open sheet) and a small ball of scattered points above
  // it, which the network wraps in a closed bubble (checked: without
  // removeClosedFragments() the mesh has 2 components).
  Points samples = samplePlanarPatch(4000, 1.0, 5);
  const Points ball = withNoise(Points(150, Eigen::Vector3d(0.0, 0.0, 0.2)), 0.01, 6);
  samples.insert(samples.end(), ball.begin(), ball.end());
  Parameters p;
  p.target_vertices = 1000;
  const TopologyReport topology = computeTopology(runEngine(samples, p));
  ASSERT_EQ(topology.components, 1u);
  EXPECT_EQ(topology.boundary_loops, 1u);
}

} // namespace
} // namespace test
} // namespace sgc
} // namespace pcl
