/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "topology/coalescing.h"
#include "neural_mesh_io.h"
#include "procedural_shapes.h"

#include <pcl_sgc/mesh_metrics.h>

#include <gtest/gtest.h>

#include <algorithm>

namespace pcl {
namespace sgc {
namespace {

using test::toNeuralMesh;
using test::toTriangleMesh;

bool
everywhere(const Eigen::Vector3f&)
{
  return true;
}

bool
nowhere(const Eigen::Vector3f&)
{
  return false;
}

/** A torus mesh with the faces of lattice column 0 removed: a tube whose two
 * rims face each other one edge length apart. */
TriangleMesh
cutTorus(int nu, int nv)
{
  TriangleMesh torus = test::torusMesh(nu, nv);
  std::vector<Triangle> kept;
  for (std::size_t t = 0; t < torus.triangles.size(); ++t)
    if ((t / 2) % static_cast<std::size_t>(nu) != 0)
      kept.push_back(torus.triangles[t]);
  torus.triangles = kept;
  torus.normals.clear();
  return torus;
}

std::vector<VertexId>
boundaryVertices(const NeuralMesh& mesh)
{
  std::vector<VertexId> boundary;
  for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i)
    if (!mesh.isDeleted(VertexId(i)) && !mesh.isIsolated(VertexId(i)) &&
        mesh.isBoundary(VertexId(i)))
      boundary.push_back(VertexId(i));
  return boundary;
}

TEST(Coalescing, BoundaryNormalPointsAwayFromTheFaces)
{
  // gridPatch(n) spans [0, 1]^2 in the z = 0 plane; vertex 0 side x = 0 is open.
  NeuralMesh mesh = toNeuralMesh(test::gridPatch(6));
  VertexId left;
  for (const VertexId v : boundaryVertices(mesh)) {
    const Eigen::Vector3f& p = mesh.position(v);
    if (p.x() == 0.0f && p.y() > 0.3f && p.y() < 0.7f)
      left = v;
  }
  ASSERT_TRUE(left.valid());
  const Eigen::Vector3f n = boundaryNormal(mesh, left);
  // The lattice's diagonals tilt it a little towards them.
  EXPECT_LT(n.x(), -0.85f);
  EXPECT_NEAR(n.norm(), 1.0f, 1e-5f);
  EXPECT_NEAR(n.z(), 0.0f, 1e-5f);
}

TEST(Coalescing, TriangularHoleIsClosedWithOneFace)
{
  NeuralMesh mesh = toNeuralMesh(test::icosphere(1));
  const auto corners = mesh.faceVertices(FaceId(7));
  mesh.deleteFace(FaceId(7));
  EXPECT_EQ(closeSmallHole(mesh, corners[0], 3, everywhere), 1u);
  EXPECT_EQ(mesh.validate(), "");
  const TopologyReport t = computeTopology(toTriangleMesh(mesh));
  EXPECT_EQ(t.boundary_loops, 0u);
  EXPECT_EQ(t.euler_characteristic, 2);
}

TEST(Coalescing, SmallHoleIsClosedCornerByCorner)
{
  NeuralMesh mesh = toNeuralMesh(test::icosphere(2));
  std::vector<VertexId> ring;
  mesh.forEachOutgoing(VertexId(30), [&](HalfedgeId h) { ring.push_back(mesh.toVertex(h)); });
  mesh.deleteVertex(VertexId(30));
  EXPECT_EQ(closeSmallHole(mesh, ring[0], 8, everywhere), ring.size() - 2);
  EXPECT_EQ(mesh.validate(), "");
  const TopologyReport t = computeTopology(toTriangleMesh(mesh));
  EXPECT_EQ(t.boundary_loops, 0u);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_TRUE(t.oriented);
}

TEST(Coalescing, HoleOverUnsupportedSpaceOrAboveTheLimitStaysOpen)
{
  NeuralMesh mesh = toNeuralMesh(test::icosphere(2));
  std::vector<VertexId> ring;
  mesh.forEachOutgoing(VertexId(30), [&](HalfedgeId h) { ring.push_back(mesh.toVertex(h)); });
  mesh.deleteVertex(VertexId(30));
  const std::size_t faces = mesh.numFaces();
  EXPECT_EQ(closeSmallHole(mesh, ring[0], 8, nowhere), 0u);
  EXPECT_EQ(closeSmallHole(mesh, ring[0], ring.size() - 1, everywhere), 0u);
  EXPECT_EQ(mesh.numFaces(), faces);
  EXPECT_EQ(mesh.validate(), "");
}

TEST(Coalescing, FacingRimsPassTheSphereTest)
{
  NeuralMesh mesh = toNeuralMesh(cutTorus(32, 12));
  // Vertex i of ring j is j * nu + i: rims at u index 0 and 1.
  const VertexId a(0);
  const VertexId b(1);
  const VertexId far(16);
  ASSERT_TRUE(mesh.isBoundary(a) && mesh.isBoundary(b));
  EXPECT_TRUE(isCoalescingCandidate(mesh, a, b));
  EXPECT_TRUE(isCoalescingCandidate(mesh, b, a));
  EXPECT_FALSE(mesh.isBoundary(far));
  // Two vertices of the same rim: their boundary normals agree.
  EXPECT_FALSE(isCoalescingCandidate(mesh, a, VertexId(32)));
}

TEST(Coalescing, LongSideJoinZipsACutTorusClosed)
{
  NeuralMesh mesh = toNeuralMesh(cutTorus(32, 12));
  {
    const TopologyReport t = computeTopology(toTriangleMesh(mesh));
    ASSERT_EQ(t.boundary_loops, 2u);
  }
  ASSERT_TRUE(coalesce(mesh, VertexId(0), VertexId(1), everywhere));
  EXPECT_EQ(mesh.validate(), "");
  const TopologyReport t = computeTopology(toTriangleMesh(mesh));
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.boundary_loops, 0u);
  EXPECT_EQ(t.euler_characteristic, 0); // genus 1
  EXPECT_TRUE(t.oriented);
  EXPECT_EQ(t.non_manifold_edges + t.non_manifold_vertices, 0u);
}

TEST(Coalescing, JoinOverUnsupportedSpaceIsRefused)
{
  NeuralMesh mesh = toNeuralMesh(cutTorus(32, 12));
  const std::size_t faces = mesh.numFaces();
  EXPECT_FALSE(coalesce(mesh, VertexId(0), VertexId(1), nowhere));
  EXPECT_EQ(mesh.numFaces(), faces);
  EXPECT_EQ(mesh.validate(), "");
}

TEST(Coalescing, SweepJoinsTheRimsOfACutTorus)
{
  NeuralMesh mesh = toNeuralMesh(cutTorus(32, 12));
  EXPECT_GT(coalesceBoundaries(mesh, boundaryVertices(mesh), 3, everywhere), 0u);
  EXPECT_EQ(mesh.validate(), "");
  const TopologyReport t = computeTopology(toTriangleMesh(mesh));
  EXPECT_EQ(t.boundary_loops, 0u);
  EXPECT_EQ(t.euler_characteristic, 0);
}

} // namespace
} // namespace sgc
} // namespace pcl
