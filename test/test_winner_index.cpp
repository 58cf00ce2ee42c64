/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "neural_mesh_io.h"
#include "procedural_shapes.h"
#include "util/random.h"
#include "spatial/winner_index.h"

#include <gtest/gtest.h>

namespace pcl {
namespace sgc {
namespace {

NeuralMesh
sphereMesh(int subdivisions)
{
  return test::toNeuralMesh(test::icosphere(subdivisions));
}

Eigen::Vector3f
randomPointNearSphere(Random& rng)
{
  Eigen::Vector3f p;
  do {
    p = Eigen::Vector3f(float(rng.uniform() * 2 - 1), float(rng.uniform() * 2 - 1),
                        float(rng.uniform() * 2 - 1));
  } while (p.squaredNorm() < 1e-4f || p.squaredNorm() > 1.0f);
  return p.normalized() * float(0.95 + 0.1 * rng.uniform());
}

TEST(WinnerIndex, KdTreeCandidateIsExactRightAfterARebuild)
{
  const NeuralMesh mesh = sphereMesh(3);
  WinnerIndex index;
  index.rebuild(mesh);
  Random rng(5);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3f p = randomPointNearSphere(rng);
    const VertexId exact = WinnerIndex::bruteForce(mesh, p);
    const VertexId found = index.candidate(p, mesh);
    EXPECT_FLOAT_EQ((mesh.position(found) - p).squaredNorm(),
                    (mesh.position(exact) - p).squaredNorm());
  }
}

TEST(WinnerIndex, WalkFromAnywhereFindsTheNearestVertexOnAConvexMesh)
{
  const NeuralMesh mesh = sphereMesh(3);
  RingCache rings;
  rings.fit(mesh);
  Random rng(9);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3f p = randomPointNearSphere(rng);
    const VertexId start(rng.index(static_cast<std::uint32_t>(mesh.vertexCapacity())));
    const VertexId found = WinnerIndex::walk(mesh, rings, start, p);
    const VertexId exact = WinnerIndex::bruteForce(mesh, p);
    EXPECT_FLOAT_EQ((mesh.position(found) - p).squaredNorm(),
                    (mesh.position(exact) - p).squaredNorm());
  }
}

TEST(WinnerIndex, StaleSnapshotStillGivesLiveVertices)
{
  NeuralMesh mesh = sphereMesh(2);
  WinnerIndex index;
  index.rebuild(mesh);
  // Delete a third of the vertices by collapses, then ask again.
  std::size_t collapsed = 0;
  for (std::uint32_t h = 0; h < mesh.halfedgeCapacity() && collapsed < 50; h += 6) {
    if (mesh.isCollapseOk(HalfedgeId(h))) {
      mesh.collapse(HalfedgeId(h));
      ++collapsed;
    }
  }
  ASSERT_EQ(mesh.validate(), "");
  Random rng(2);
  for (int i = 0; i < 500; ++i) {
    const VertexId v = index.candidate(randomPointNearSphere(rng), mesh);
    EXPECT_FALSE(mesh.isDeleted(v));
  }
}

TEST(WinnerIndex, ASlotReusedFarAwayIsNoCandidate)
{
  // A collapse frees the slot of the vertex nearest to p, a split on the far
  // side of the sphere takes it: the snapshot still lists the slot at p. A
  // walk from there would end at the point of the far side nearest to p, two
  // radii away, and train that vertex through the sphere.
  NeuralMesh mesh = sphereMesh(3);
  WinnerIndex index;
  index.rebuild(mesh);
  const Eigen::Vector3f p(0.0f, 0.0f, 1.0f);
  const VertexId nearest = index.candidate(p, mesh);
  ASSERT_TRUE(mesh.isCollapseOk(mesh.halfedge(nearest)));
  mesh.collapse(mesh.halfedge(nearest));
  const VertexId far_vertex = WinnerIndex::bruteForce(mesh, -p);
  const HalfedgeId far_edge = mesh.halfedge(far_vertex);
  const VertexId reused =
      mesh.splitEdge(NeuralMesh::edge(far_edge),
                     0.5f * (mesh.position(far_vertex) + mesh.position(mesh.toVertex(far_edge))));
  ASSERT_EQ(reused, nearest); // the freed slot was taken
  ASSERT_EQ(mesh.validate(), "");
  const VertexId found = index.candidate(p, mesh);
  EXPECT_NE(found, reused);
  EXPECT_LT((mesh.position(found) - p).norm(), 0.5f);
}

} // namespace
} // namespace sgc
} // namespace pcl
