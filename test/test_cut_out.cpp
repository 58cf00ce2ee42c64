/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "cut_out.h"
#include "neural_mesh_io.h"
#include "procedural_shapes.h"

#include <pcl_sgc/mesh_metrics.h>

#include <gtest/gtest.h>

namespace pcl {
namespace sgc {
namespace {

using test::toNeuralMesh;
using test::toTriangleMesh;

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
