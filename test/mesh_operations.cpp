/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "mesh_operations.h"

namespace pcl {
namespace sgc {
namespace test {

std::vector<VertexId>
connectedVertices(const NeuralMesh& mesh)
{
  std::vector<VertexId> live;
  for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i)
    if (!mesh.isDeleted(VertexId(i)) && !mesh.isIsolated(VertexId(i)))
      live.push_back(VertexId(i));
  return live;
}

VertexId
randomOperation(NeuralMesh& mesh, Random& rng)
{
  const auto e = EdgeId(rng.index(static_cast<std::uint32_t>(mesh.halfedgeCapacity() / 2)));
  if (mesh.isDeleted(e))
    return VertexId();
  const HalfedgeId h = NeuralMesh::halfedge(e, static_cast<int>(rng.index(2)));
  switch (rng.index(3)) {
  case 0:
    return mesh.splitEdge(
        e, 0.5f * (mesh.position(mesh.fromVertex(h)) + mesh.position(mesh.toVertex(h))));
  case 1:
    if (mesh.isCollapseOk(h))
      mesh.collapse(h);
    break;
  default:
    if (mesh.isFlipOk(e))
      mesh.flip(e);
  }
  return VertexId();
}

::testing::AssertionResult
ringsAreCurrent(const NeuralMesh& mesh, RingCache& cache)
{
  cache.fit(mesh);
  for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i) {
    const VertexId v(i);
    if (mesh.isDeleted(v))
      continue;
    std::vector<VertexId> walked;
    mesh.forEachOutgoing(v, [&](HalfedgeId h) { walked.push_back(mesh.toVertex(h)); });
    const RingCache::Ring* ring = cache.get(mesh, v);
    if (ring == nullptr) {
      if (walked.size() <= RingCache::kCapacity)
        return ::testing::AssertionFailure() << "vertex " << i << ": ring not stored";
      continue;
    }
    const std::vector<VertexId> stored(ring->ids.begin(), ring->ids.begin() + ring->size);
    if (stored != walked || ring->boundary != mesh.isBoundary(v))
      return ::testing::AssertionFailure() << "vertex " << i << ": stale ring";
  }
  return ::testing::AssertionSuccess();
}

} // namespace test
} // namespace sgc
} // namespace pcl
