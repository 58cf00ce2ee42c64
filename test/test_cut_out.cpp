/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "topology/coalescing.h"
#include "topology/cut_out.h"
#include "neural_mesh_io.h"
#include "procedural_shapes.h"

#include <pcl_sgc/mesh_metrics.h>

#include <gtest/gtest.h>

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

TEST(CutOut, AcuteTriangleFollowsFootnoteOne)
{
  NeuralMesh mesh;
  const VertexId a = mesh.addVertex({0, 0, 0});
  const VertexId b = mesh.addVertex({1, 0, 0});
  const VertexId c = mesh.addVertex({0.5f, 0.8f, 0});
  const VertexId d = mesh.addVertex({0.5f, -0.1f, 0});
  const FaceId good = mesh.addTriangle(a, b, c);
  const FaceId sliver = mesh.addTriangle(b, a, d);
  EXPECT_FALSE(isAcuteTriangle(mesh, good, 0.5f));
  EXPECT_TRUE(isAcuteTriangle(mesh, sliver, 0.5f));
}

TEST(CutOut, CuttingAVertexOpensOneHoleAndKeepsTheMeshManifold)
{
  NeuralMesh mesh = toNeuralMesh(test::icosphere(2));
  Parameters p;
  std::vector<VertexId> removed;
  aggressiveCutOut(mesh, VertexId(5), p, removed);
  EXPECT_EQ(mesh.validate(), "");
  EXPECT_EQ(removed.front(), VertexId(5));
  const TopologyReport t = computeTopology(toTriangleMesh(mesh));
  EXPECT_EQ(t.boundary_loops, 1u);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.non_manifold_vertices + t.non_manifold_edges, 0u);
}

TEST(CutOut, CuringRemovesANeedleEyeAndSpikes)
{
  // Deleting two opposite neighbours of w leaves w between two holes: a
  // needle eye, which curing must resolve into a manifold mesh.
  NeuralMesh mesh = toNeuralMesh(test::icosphere(2));
  const VertexId w(20);
  std::vector<VertexId> ring;
  mesh.forEachOutgoing(w, [&](HalfedgeId h) { ring.push_back(mesh.toVertex(h)); });
  ASSERT_GE(ring.size(), 5u);
  std::vector<VertexId> candidates = ring;
  candidates.push_back(w);
  std::vector<VertexId> removed;
  mesh.deleteVertex(ring[0], &removed);
  mesh.deleteVertex(ring[ring.size() / 2], &removed);
  ASSERT_EQ(mesh.fanCount(w), 2u);
  cureBoundaries(mesh, candidates, Parameters(), removed);
  EXPECT_EQ(mesh.validate(), "");
  const TopologyReport t = computeTopology(toTriangleMesh(mesh));
  EXPECT_EQ(t.non_manifold_vertices + t.non_manifold_edges, 0u);
  EXPECT_EQ(t.components, 1u);
  for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i) {
    const VertexId u(i);
    if (!mesh.isDeleted(u) && mesh.isBoundary(u)) {
      EXPECT_GT(mesh.valence(u), 2u) << "spike left at vertex " << i;
    }
  }
}

TEST(CutOut, ABridgeBetweenATriangularHoleAndAnotherBoundaryIsCured)
{
  // Fig. 11: face f lies between a 3-vertex hole (across its edge a-b) and a
  // second hole (across its edge x-b). Its corner b then sits on both holes,
  // a needle eye whose smallest fan is f alone: curing deletes the bridge,
  // and the merged hole closes with faces.
  NeuralMesh mesh = toNeuralMesh(test::icosphere(2));
  const auto t = mesh.faceVertices(FaceId(0));
  const VertexId a = t[0];
  const VertexId b = t[1];
  mesh.deleteFace(FaceId(0));
  const HalfedgeId ba = mesh.findHalfedge(b, a);
  ASSERT_TRUE(ba.valid() && !mesh.isBoundary(ba));
  const FaceId bridge = mesh.face(ba);
  const VertexId x = mesh.toVertex(mesh.next(ba));
  const HalfedgeId bx = mesh.findHalfedge(b, x);
  ASSERT_TRUE(bx.valid() && !mesh.isBoundary(bx));
  mesh.deleteFace(mesh.face(bx));
  ASSERT_EQ(mesh.fanCount(b), 2u);
  ASSERT_EQ(computeTopology(toTriangleMesh(mesh)).boundary_loops, 2u); // the two holes meet at b

  std::vector<VertexId> removed;
  cureBoundaries(mesh, {a, b, t[2], x}, Parameters(), removed);
  EXPECT_EQ(mesh.validate(), "");
  EXPECT_TRUE(mesh.isDeleted(bridge));
  EXPECT_FALSE(mesh.isDeleted(b));
  EXPECT_EQ(mesh.fanCount(b), 1u);
  TopologyReport cured = computeTopology(toTriangleMesh(mesh));
  EXPECT_EQ(cured.non_manifold_vertices + cured.non_manifold_edges, 0u);
  EXPECT_EQ(cured.boundary_loops, 1u);

  EXPECT_GT(closeSmallHole(mesh, b, 8, everywhere), 0u);
  EXPECT_EQ(mesh.validate(), "");
  const TopologyReport closed = computeTopology(toTriangleMesh(mesh));
  EXPECT_EQ(closed.boundary_loops, 0u);
  EXPECT_EQ(closed.euler_characteristic, 2);
  EXPECT_EQ(closed.non_manifold_vertices + closed.non_manifold_edges, 0u);
}

TEST(CutOut, ALoneTriangleIsCuredAway)
{
  NeuralMesh mesh;
  const VertexId a = mesh.addVertex({0, 0, 0});
  const VertexId b = mesh.addVertex({1, 0, 0});
  const VertexId c = mesh.addVertex({0, 1, 0});
  mesh.addTriangle(a, b, c);
  std::vector<VertexId> removed;
  cureBoundaries(mesh, {a}, Parameters(), removed);
  EXPECT_EQ(mesh.numFaces(), 0u);
  EXPECT_EQ(mesh.numVertices(), 0u);
  EXPECT_EQ(removed.size(), 3u);
}

} // namespace
} // namespace sgc
} // namespace pcl
