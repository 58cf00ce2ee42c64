/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "learning/adaption.h"

#include <Eigen/Geometry>

namespace pcl {
namespace sgc {
namespace {

using Vec3 = Eigen::Vector3f;

/** Smooths v given its ring. Kept out of line: inlined into adapt()'s loop,
 * GCC 12 made the adaption 6 % more instructions (callgrind, zipper at 5,000
 * vertices: whole run 5.219e9 against 5.142e9 out of line). */
[[gnu::noinline]] void
smoothVertex(NeuralMesh& mesh, VertexId v, const RingView& r, float eps)
{
  const VertexId* ring = r.ids;
  const unsigned n = r.size;
  if (n == 0)
    return;
  const Vec3 p = mesh.position(v);
  if (r.boundary) {
    // Along the boundary only: pulling a boundary vertex towards its interior
    // neighbours would make every hole grow. Its two boundary neighbours are
    // the first and the last of its ring.
    const Vec3 mid = 0.5f * (mesh.position(ring[0]) + mesh.position(ring[n - 1]));
    mesh.position(v) = p + eps * (mid - p);
    return;
  }
  Vec3 sum = Vec3::Zero();
  for (unsigned i = 0; i < n; ++i)
    sum += mesh.position(ring[i]) - p;
  const Vec3 normal = fanNormal(mesh, v, r);
  // Tangential part only: the uniform Laplacian's normal part would shrink
  // the whole network towards its centre faster than winners pull it out.
  Vec3 laplacian = sum / static_cast<float>(n);
  const float len2 = normal.squaredNorm();
  if (len2 > 0.0f)
    laplacian -= normal * (normal.dot(laplacian) / len2);
  mesh.position(v) = p + eps * laplacian;
}

} // namespace

RingView
ringOf(Network& net, VertexId v, std::vector<VertexId>& scratch)
{
  if (const RingCache::Ring* r = net.rings.get(net.mesh, v))
    return {r->ids.data(), r->size, r->boundary};
  scratch.clear();
  net.mesh.forEachOutgoing(v, [&](HalfedgeId h) { scratch.push_back(net.mesh.toVertex(h)); });
  return {scratch.data(), static_cast<unsigned>(scratch.size()), net.mesh.isBoundary(v)};
}

Vec3
fanNormal(const NeuralMesh& mesh, VertexId v, const RingView& ring)
{
  if (ring.size == 0)
    return Vec3::Zero();
  const Vec3& p = mesh.position(v);
  const Vec3 first = mesh.position(ring.ids[0]) - p;
  Vec3 previous = first;
  Vec3 normal = Vec3::Zero();
  for (unsigned i = 1; i < ring.size; ++i) {
    const Vec3 q = mesh.position(ring.ids[i]) - p;
    normal += q.cross(previous);
    previous = q;
  }
  // On a boundary the face of halfedge(v), (v, ids[0], ids[size-1]), is the gap.
  if (!ring.boundary)
    normal += first.cross(previous);
  return normal;
}

Vec3
vertexNormal(Network& net, VertexId v)
{
  std::vector<VertexId> scratch;
  return fanNormal(net.mesh, v, ringOf(net, v, scratch));
}

void
adapt(Network& net, VertexId winner, const Vec3& sample, float eps_winner, float eps_neighbour)
{
  Vec3& p = net.mesh.position(winner);
  p += eps_winner * (sample - p);
  if (eps_neighbour <= 0.0f)
    return;
  std::vector<VertexId> winner_scratch, scratch;
  const RingView ring = ringOf(net, winner, winner_scratch);
  for (unsigned i = 0; i < ring.size; ++i)
    net.rings.prefetch(ring.ids[i]);
  for (unsigned i = 0; i < ring.size; ++i)
    smoothVertex(net.mesh, ring.ids[i], ringOf(net, ring.ids[i], scratch), eps_neighbour);
}

} // namespace sgc
} // namespace pcl
