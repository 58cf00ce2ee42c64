/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "learning/network.h"

#include "util/assert.h"

namespace pcl {
namespace sgc {

void
Network::forget(const std::vector<VertexId>& removed, Statistics& s)
{
  s.cut_vertices += removed.size();
  boundary_dirty = boundary_dirty || !removed.empty();
  PCL_SGC_EXPENSIVE_VALIDATE(mesh);
  // Curing can cascade through a small or badly shaped network until nothing
  // is left; training then starts again from a new seed.
  if (mesh.numFaces() < 4) {
    reseed();
    ++s.restarts;
  }
}

std::vector<VertexId>
Network::liveVertices() const
{
  std::vector<VertexId> live;
  for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i)
    if (!mesh.isDeleted(VertexId(i)))
      live.push_back(VertexId(i));
  return live;
}

} // namespace sgc
} // namespace pcl
