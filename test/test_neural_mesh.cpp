/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "mesh_operations.h"
#include "neural_mesh_io.h"
#include "procedural_shapes.h"
#include "util/random.h"
#include "mesh/ring_cache.h"

#include <pcl_sgc/mesh_metrics.h>
#include "mesh/neural_mesh.h"

#include <gtest/gtest.h>

namespace pcl {
namespace sgc {
namespace {

using test::connectedVertices;
using test::randomOperation;
using test::ringsAreCurrent;
using test::toNeuralMesh;
using test::toTriangleMesh;

long
euler(const NeuralMesh& m)
{
  return static_cast<long>(m.numVertices()) - static_cast<long>(m.numEdges()) +
         static_cast<long>(m.numFaces());
}

TEST(NeuralMesh, BuildsAClosedIcosphere)
{
  const NeuralMesh mesh = toNeuralMesh(test::icosphere(2));
  EXPECT_EQ(mesh.validate(), "");
  EXPECT_EQ(mesh.numVertices(), 162u);
  EXPECT_EQ(mesh.numFaces(), 320u);
  EXPECT_EQ(euler(mesh), 2);
  for (std::uint32_t v = 0; v < mesh.vertexCapacity(); ++v)
    EXPECT_FALSE(mesh.isBoundary(VertexId(v)));
}

TEST(NeuralMesh, MeanEdgeLengthAveragesTheEdgesAtAVertex)
{
  NeuralMesh mesh;
  const VertexId a = mesh.addVertex({0, 0, 0});
  const VertexId b = mesh.addVertex({3, 0, 0});
  const VertexId c = mesh.addVertex({0, 4, 0});
  const VertexId lone = mesh.addVertex({1, 1, 1});
  ASSERT_TRUE(mesh.addTriangle(a, b, c).valid());
  EXPECT_FLOAT_EQ(mesh.meanEdgeLength(a), 3.5f);
  EXPECT_FLOAT_EQ(mesh.meanEdgeLength(b), 4.0f);
  EXPECT_FLOAT_EQ(mesh.meanEdgeLength(lone), 0.0f);
}

TEST(NeuralMesh, AddTriangleRefusesNonManifoldFaces)
{
  NeuralMesh mesh;
  std::vector<VertexId> v;
  for (int i = 0; i < 6; ++i)
    v.push_back(mesh.addVertex(NeuralMesh::Position(float(i), float(i * i), 0)));
  ASSERT_TRUE(mesh.addTriangle(v[0], v[1], v[2]).valid());
  // Same orientation over an existing half-edge: the edge would carry two faces on one side.
  EXPECT_FALSE(mesh.addTriangle(v[0], v[1], v[3]).valid());
  // A face meeting the mesh only at a vertex would make a bow-tie.
  EXPECT_FALSE(mesh.addTriangle(v[0], v[4], v[5]).valid());
  EXPECT_EQ(mesh.validate(), "");
  EXPECT_FALSE(mesh.addTriangle(v[0], v[0], v[5]).valid());
  // Across the edge, properly oriented: accepted.
  EXPECT_TRUE(mesh.addTriangle(v[1], v[0], v[3]).valid());
  EXPECT_EQ(mesh.validate(), "");
  EXPECT_EQ(mesh.numFaces(), 2u);
  EXPECT_EQ(mesh.numEdges(), 5u);
}

TEST(NeuralMesh, SplitAddsOneVertexThreeEdgesTwoFaces)
{
  NeuralMesh mesh = toNeuralMesh(test::icosphere(1));
  const std::size_t v = mesh.numVertices(), e = mesh.numEdges(), f = mesh.numFaces();
  const EdgeId edge(7);
  const auto a = mesh.position(mesh.fromVertex(NeuralMesh::halfedge(edge, 0)));
  const auto b = mesh.position(mesh.toVertex(NeuralMesh::halfedge(edge, 0)));
  const VertexId m = mesh.splitEdge(edge, 0.5f * (a + b));
  EXPECT_EQ(mesh.validate(), "");
  EXPECT_EQ(mesh.numVertices(), v + 1);
  EXPECT_EQ(mesh.numEdges(), e + 3);
  EXPECT_EQ(mesh.numFaces(), f + 2);
  EXPECT_EQ(mesh.valence(m), 4u);
}

TEST(NeuralMesh, SplitOfABoundaryEdgeAddsOneFace)
{
  NeuralMesh mesh = toNeuralMesh(test::gridPatch(4));
  std::uint32_t boundary_edge = 0;
  while (!mesh.isBoundary(EdgeId(boundary_edge)))
    ++boundary_edge;
  const std::size_t e = mesh.numEdges(), f = mesh.numFaces();
  const VertexId m = mesh.splitEdge(EdgeId(boundary_edge), NeuralMesh::Position(9, 9, 9));
  EXPECT_EQ(mesh.validate(), "");
  EXPECT_EQ(mesh.numEdges(), e + 2);
  EXPECT_EQ(mesh.numFaces(), f + 1);
  EXPECT_TRUE(mesh.isBoundary(m));
  EXPECT_EQ(mesh.valence(m), 3u);
}

TEST(NeuralMesh, CollapseRemovesOneVertexThreeEdgesTwoFaces)
{
  NeuralMesh mesh = toNeuralMesh(test::icosphere(2));
  const HalfedgeId h = NeuralMesh::halfedge(EdgeId(11), 0);
  ASSERT_TRUE(mesh.isCollapseOk(h));
  const std::size_t v = mesh.numVertices(), e = mesh.numEdges(), f = mesh.numFaces();
  mesh.collapse(h);
  EXPECT_EQ(mesh.validate(), "");
  EXPECT_EQ(mesh.numVertices(), v - 1);
  EXPECT_EQ(mesh.numEdges(), e - 3);
  EXPECT_EQ(mesh.numFaces(), f - 2);
}

TEST(NeuralMesh, TetrahedronCannotCollapse)
{
  NeuralMesh mesh;
  std::vector<VertexId> v;
  for (int i = 0; i < 4; ++i)
    v.push_back(mesh.addVertex(NeuralMesh::Position::Random()));
  mesh.addTriangle(v[0], v[1], v[2]);
  mesh.addTriangle(v[0], v[3], v[1]);
  mesh.addTriangle(v[0], v[2], v[3]);
  mesh.addTriangle(v[1], v[3], v[2]);
  ASSERT_EQ(mesh.validate(), "");
  for (std::uint32_t h = 0; h < mesh.halfedgeCapacity(); ++h)
    EXPECT_FALSE(mesh.isCollapseOk(HalfedgeId(h)));
}

TEST(NeuralMesh, FlipKeepsCountsAndChangesValences)
{
  NeuralMesh mesh = toNeuralMesh(test::icosphere(2));
  const EdgeId e(20);
  const HalfedgeId h = NeuralMesh::halfedge(e, 0);
  const VertexId a = mesh.fromVertex(h), b = mesh.toVertex(h);
  const VertexId c = mesh.toVertex(mesh.next(h));
  const unsigned va = mesh.valence(a), vc = mesh.valence(c);
  ASSERT_TRUE(mesh.isFlipOk(e));
  mesh.flip(e);
  EXPECT_EQ(mesh.validate(), "");
  EXPECT_EQ(mesh.valence(a), va - 1);
  EXPECT_EQ(mesh.valence(c), vc + 1);
  EXPECT_FALSE(mesh.findHalfedge(a, b).valid());
  EXPECT_EQ(euler(mesh), 2);
}

TEST(NeuralMesh, DeleteFaceAndVertexLeaveBoundaries)
{
  NeuralMesh mesh = toNeuralMesh(test::icosphere(2));
  mesh.deleteFace(FaceId(0));
  EXPECT_EQ(mesh.validate(), "");
  TopologyReport t = computeTopology(toTriangleMesh(mesh));
  EXPECT_EQ(t.boundary_loops, 1u);
  EXPECT_EQ(t.euler_characteristic, 1);

  NeuralMesh other = toNeuralMesh(test::icosphere(2));
  other.deleteVertex(VertexId(100));
  EXPECT_EQ(other.validate(), "");
  EXPECT_TRUE(other.isDeleted(VertexId(100)));
  t = computeTopology(toTriangleMesh(other));
  EXPECT_EQ(t.boundary_loops, 1u);
  EXPECT_EQ(t.non_manifold_vertices, 0u);
}

TEST(NeuralMesh, DeletingAnIsolatedTriangleRemovesEverything)
{
  NeuralMesh mesh;
  const VertexId a = mesh.addVertex({0, 0, 0});
  const VertexId b = mesh.addVertex({1, 0, 0});
  const VertexId c = mesh.addVertex({0, 1, 0});
  const FaceId f = mesh.addTriangle(a, b, c);
  mesh.deleteFace(f);
  EXPECT_EQ(mesh.validate(), "");
  EXPECT_EQ(mesh.numVertices(), 0u);
  EXPECT_EQ(mesh.numEdges(), 0u);
  EXPECT_EQ(mesh.numFaces(), 0u);
}

/** Random splits, collapses and flips, validating after each one. */
void
randomOperations(NeuralMesh& mesh, int operations, std::uint64_t seed, long expected_euler)
{
  Random rng(seed);
  for (int i = 0; i < operations; ++i) {
    randomOperation(mesh, rng);
    const std::string error = mesh.validate();
    ASSERT_EQ(error, "") << "after operation " << i;
    ASSERT_EQ(euler(mesh), expected_euler);
  }
}

TEST(NeuralMesh, RandomOperationsKeepAClosedMeshValid)
{
  NeuralMesh mesh = toNeuralMesh(test::icosphere(1));
  randomOperations(mesh, 3000, 7, 2);
  const TopologyReport t = computeTopology(toTriangleMesh(mesh));
  EXPECT_EQ(t.components, 1u);
  EXPECT_TRUE(t.oriented);
  EXPECT_EQ(t.non_manifold_edges + t.non_manifold_vertices, 0u);
}

TEST(NeuralMesh, RandomOperationsKeepAnOpenMeshValid)
{
  NeuralMesh mesh = toNeuralMesh(test::gridPatch(6));
  randomOperations(mesh, 3000, 11, 1);
  const TopologyReport t = computeTopology(toTriangleMesh(mesh));
  EXPECT_EQ(t.boundary_loops, 1u);
  EXPECT_EQ(t.non_manifold_edges + t.non_manifold_vertices, 0u);
}

TEST(NeuralMesh, RandomOperationsKeepATorusValid)
{
  NeuralMesh mesh = toNeuralMesh(test::torusMesh(12, 8));
  randomOperations(mesh, 3000, 13, 0);
  EXPECT_EQ(computeTopology(toTriangleMesh(mesh)).per_component.at(0).genus, 1);
}

/** Whether no corner of the face of h is on a boundary. */
bool
hasInteriorCorners(const NeuralMesh& mesh, HalfedgeId h)
{
  for (int i = 0; i < 3; ++i, h = mesh.next(h))
    if (mesh.isBoundary(mesh.toVertex(h)))
      return false;
  return true;
}

/** Whether v and all its neighbours are interior vertices. */
bool
hasInteriorRing(const NeuralMesh& mesh, VertexId v)
{
  bool interior = !mesh.isBoundary(v);
  mesh.forEachOutgoing(v, [&](HalfedgeId h) {
    interior = interior && !mesh.isBoundary(mesh.toVertex(h));
  });
  return interior;
}

TEST(RingCache, StoredRingsFollowEveryOperation)
{
  for (NeuralMesh mesh : {toNeuralMesh(test::icosphere(1)), toNeuralMesh(test::gridPatch(6)),
                          toNeuralMesh(test::torusMesh(12, 8))}) {
    RingCache cache;
    ASSERT_TRUE(ringsAreCurrent(mesh, cache));
    Random rng(5);
    for (int i = 0; i < 2000; ++i) {
      const auto e = EdgeId(rng.index(static_cast<std::uint32_t>(mesh.halfedgeCapacity() / 2)));
      if (mesh.isDeleted(e))
        continue;
      const HalfedgeId h = NeuralMesh::halfedge(e, static_cast<int>(rng.index(2)));
      const std::uint32_t op = rng.index(7);
      const Eigen::Vector3f mid =
          0.5f * (mesh.position(mesh.fromVertex(h)) + mesh.position(mesh.toVertex(h)));
      if (op == 0)
        mesh.splitEdge(e, mid);
      else if (op == 1 && mesh.isCollapseOk(h))
        mesh.collapse(h);
      else if (op == 2 && mesh.isFlipOk(e))
        mesh.flip(e);
      else if (op == 3 && i % 100 == 0)
        mesh.compact(connectedVertices(mesh));
      else if (op == 4 && !mesh.isBoundary(h) && hasInteriorCorners(mesh, h))
        mesh.deleteFace(mesh.face(h)); // opens a hole, every corner keeps one fan
      else if (op == 5 && mesh.isBoundary(h) && mesh.toVertex(mesh.next(h)) != mesh.fromVertex(h))
        mesh.addTriangle(mesh.fromVertex(h), mesh.toVertex(h), mesh.toVertex(mesh.next(h)));
      else if (op == 6 && hasInteriorRing(mesh, mesh.fromVertex(h)))
        mesh.deleteVertex(mesh.fromVertex(h)); // a hole, every neighbour keeps one fan
      ASSERT_EQ(mesh.validate(), "") << "after operation " << i;
      ASSERT_TRUE(ringsAreCurrent(mesh, cache)) << "after operation " << i;
    }
    // Another mesh assigned to the same object: no stored stamp matches.
    mesh = toNeuralMesh(test::icosphere(2));
    ASSERT_TRUE(ringsAreCurrent(mesh, cache));
    mesh.clear();
    mesh = toNeuralMesh(test::gridPatch(4));
    ASSERT_TRUE(ringsAreCurrent(mesh, cache));
  }
}

} // namespace
} // namespace sgc
} // namespace pcl
