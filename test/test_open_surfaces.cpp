/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "procedural_shapes.h"
#include "run_engine.h"

#include <pcl_sgc/engine.h>
#include <pcl_sgc/mesh_metrics.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

namespace pcl {
namespace sgc {
namespace {

struct Result {
  TriangleMesh mesh;
  Statistics statistics;
};

Result
reconstruct(const Points& samples,
            std::uint32_t vertices,
            InitialSurface surface = InitialSurface::automatic,
            const Eigen::Vector3d& viewpoint = Eigen::Vector3d::Zero())
{
  Parameters p;
  p.target_vertices = vertices;
  p.initial_surface = surface;
  Result run;
  run.mesh = test::runEngine(samples, p, &run.statistics, viewpoint);
  return run;
}

Eigen::Vector3d
faceNormal(const TriangleMesh& mesh, const Triangle& t)
{
  const Eigen::Vector3d& a = mesh.vertices[t[0]];
  return (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
}

/** Share of the faces whose normal points along `direction`. */
double
shareFacing(const TriangleMesh& mesh, const Eigen::Vector3d& direction)
{
  std::size_t along = 0;
  for (const Triangle& t : mesh.triangles)
    if (faceNormal(mesh, t).dot(direction) > 0.0)
      ++along;
  return static_cast<double>(along) / static_cast<double>(mesh.triangles.size());
}

/** One manifold, oriented component with `loops` boundary loops, genus 0,
 * well-shaped triangles, and no membrane: no vertex farther than two mean
 * edge lengths from a sample. */
void
expectOpenSheet(const Points& samples, const TriangleMesh& mesh, std::size_t loops)
{
  const MeshEvaluation r = evaluateMesh(samples, mesh);
  EXPECT_EQ(r.topology.components, 1u);
  EXPECT_EQ(r.topology.boundary_loops, loops);
  EXPECT_EQ(r.topology.euler_characteristic, 2 - static_cast<long>(loops));
  EXPECT_EQ(r.topology.non_manifold_edges, 0u);
  EXPECT_EQ(r.topology.non_manifold_vertices, 0u);
  EXPECT_TRUE(r.topology.oriented);
  EXPECT_GT(r.quality.delaunay_fraction, 0.95);
  EXPECT_LE(r.distance.max_mesh_to_samples, 2.0 * r.quality.mean_edge_length);
}

TEST(OpenSurfaces, CoplanarPointsGiveAFlatOpenMesh)
{
  const Points samples = test::samplePlanarPatch(test::sized(8000, 4000), 2.0, 3);
  const Result run = reconstruct(samples, test::sized(2000, 800));
  EXPECT_TRUE(run.statistics.sheet_seed);
  expectOpenSheet(samples, run.mesh, 1);
  for (const Eigen::Vector3d& v : run.mesh.vertices)
    EXPECT_LE(std::abs(v.z()), 1e-6);
  // The viewpoint (the origin) lies in the plane: the faces face +z.
  EXPECT_EQ(shareFacing(run.mesh, Eigen::Vector3d::UnitZ()), 1.0);
}

TEST(OpenSurfaces, HoledPatchKeepsItsHolesOpen)
{
  const Points samples = test::sampleHoledPatch(test::sized(20000, 8000), 5);
  const Result run = reconstruct(samples, test::sized(5000, 1500));
  EXPECT_TRUE(run.statistics.sheet_seed);
  expectOpenSheet(samples, run.mesh, 4);
  // No face over a hole: every face centre lies outside every hole, up to
  // one mean edge length (boundary triangles straddle the circle).
  const double slack = evaluateMesh(samples, run.mesh).quality.mean_edge_length;
  for (const Triangle& t : run.mesh.triangles) {
    const Eigen::Vector3d c =
        (run.mesh.vertices[t[0]] + run.mesh.vertices[t[1]] + run.mesh.vertices[t[2]]) / 3.0;
    for (const test::PatchHole& h : test::holedPatchHoles())
      EXPECT_GT(std::hypot(c.x() - h.x, c.y() - h.y), h.radius - slack);
  }
}

TEST(OpenSurfaces, SheetFacesTheViewpoint)
{
  const Points samples = test::sampleHoledPatch(8000, 6);
  const Result above = reconstruct(samples, 1000, InitialSurface::automatic, {0.2, 0.1, 5.0});
  EXPECT_EQ(shareFacing(above.mesh, Eigen::Vector3d::UnitZ()), 1.0);
  const Result below = reconstruct(samples, 1000, InitialSurface::automatic, {0.2, 0.1, -5.0});
  EXPECT_EQ(shareFacing(below.mesh, -Eigen::Vector3d::UnitZ()), 1.0);
}

TEST(OpenSurfaces, ClosedSurfacesStartFromATetrahedron)
{
  EXPECT_FALSE(reconstruct(test::sampleSphere(8000, 1.0, Eigen::Vector3d::Zero(), 1), 200)
                   .statistics.sheet_seed);
  EXPECT_FALSE(reconstruct(test::sampleTorus(8000, 1.0, 0.35, 1), 200).statistics.sheet_seed);
  EXPECT_FALSE(reconstruct(test::sampleCube(8000, 1.0, 1), 200).statistics.sheet_seed);
}

TEST(OpenSurfaces, InitialSurfaceCanBeForced)
{
  const Result closed = reconstruct(test::samplePlanarPatch(4000, 2.0, 4), 500, InitialSurface::closed);
  EXPECT_FALSE(closed.statistics.sheet_seed);
  const Points sphere = test::sampleSphere(8000, 1.0, Eigen::Vector3d::Zero(), 2);
  const Result sheet = reconstruct(sphere, 1000, InitialSurface::sheet);
  EXPECT_TRUE(sheet.statistics.sheet_seed);
  const TopologyReport t = computeTopology(sheet.mesh);
  EXPECT_EQ(t.non_manifold_edges, 0u);
  EXPECT_TRUE(t.oriented);
}

} // namespace
} // namespace sgc
} // namespace pcl
