/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "mesh/ring_cache.h"

namespace pcl {
namespace sgc {

void
RingCache::store(const NeuralMesh& mesh, VertexId v, Ring& r)
{
  r.stamp = mesh.ringStamp(v);
  r.boundary = mesh.isBoundary(v);
  r.size = 0;
  const HalfedgeId start = mesh.halfedge(v);
  if (!start.valid())
    return;
  HalfedgeId h = start;
  do {
    if (r.size == kCapacity) {
      r.size = kCapacity + 1;
      return;
    }
    r.ids[r.size++] = mesh.toVertex(h);
    h = mesh.nextOutgoing(h);
  } while (h != start);
}

void
RingCache::refresh(const NeuralMesh& mesh)
{
  fit(mesh);
  for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i)
    if (!mesh.isDeleted(VertexId(i)))
      get(mesh, VertexId(i));
}

bool
RingCache::isCurrent(const NeuralMesh& mesh, VertexId v, const Ring& r)
{
  Ring fresh;
  store(mesh, v, fresh);
  if (fresh.size != r.size || fresh.boundary != r.boundary)
    return false;
  const unsigned n = r.size <= kCapacity ? r.size : 0;
  for (unsigned i = 0; i < n; ++i)
    if (fresh.ids[i] != r.ids[i])
      return false;
  return true;
}

} // namespace sgc
} // namespace pcl
