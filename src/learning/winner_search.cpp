/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "learning/winner_search.h"

#include "util/prefetch.h"

namespace pcl {
namespace sgc {
namespace {

using Vec3 = Eigen::Vector3f;

constexpr float kSuspiciousDistance = 4.0f; // squared, in local edge lengths: (2 edges)^2

} // namespace

VertexId
findWinner(Network& net, const SampleSet& samples, const Vec3& sample, std::uint32_t sample_index)
{
  const std::uint64_t key = samples[sample_index].memory;
  VertexId start = net.isRemembered(key) ? Network::rememberedVertex(key) : VertexId();
  // Samples are in spatial (Morton) order, so a neighbour's memory is a good
  // start for a sample drawn for the first time.
  if (!start.valid() && sample_index > 0 && net.isRemembered(samples[sample_index - 1].memory))
    start = Network::rememberedVertex(samples[sample_index - 1].memory);
  if (!start.valid())
    return WinnerIndex::walk(net.mesh, net.rings, net.index.candidate(sample, net.mesh), sample);
  // The remembered winner may have drifted far since: a result much farther
  // from the sample than the local edge length is checked against the kd-tree.
  const VertexId w = WinnerIndex::walk(net.mesh, net.rings, start, sample);
  const float d2 = (net.mesh.position(w) - sample).squaredNorm();
  // The walk has just read w's ring: its first edge is halfedge(w)'s.
  const RingCache::Ring* ring = net.rings.get(net.mesh, w);
  const float edge2 = ring != nullptr && ring->size > 0
                          ? (net.mesh.position(ring->ids[0]) - net.mesh.position(w)).squaredNorm()
                          : net.mesh.edgeLengthSquared(net.mesh.halfedge(w));
  if (d2 <= kSuspiciousDistance * edge2)
    return w;
  const VertexId other = WinnerIndex::walk(net.mesh, net.rings, net.index.candidate(sample, net.mesh), sample);
  return (net.mesh.position(other) - sample).squaredNorm() < d2 ? other : w;
}

void
prefetchRemembered(const Network& net, std::uint64_t key)
{
  const VertexId v = Network::rememberedVertex(key);
  if (v.idx >= net.mesh.vertexCapacity())
    return;
  detail::prefetch(net.generation.address(v));
  net.mesh.prefetch(v);
}

void
checkWinner(const Network& net, VertexId winner, const Vec3& sample, Statistics& s)
{
  const VertexId exact = WinnerIndex::bruteForce(net.mesh, sample);
  ++s.winner_checks;
  if ((net.mesh.position(winner) - sample).squaredNorm() <=
      (net.mesh.position(exact) - sample).squaredNorm())
    ++s.winner_exact;
}

} // namespace sgc
} // namespace pcl
