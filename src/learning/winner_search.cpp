/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "learning/winner_search.h"

#include "util/parallel.h"
#include "util/prefetch.h"

namespace pcl {
namespace sgc {
namespace {

using Vec3 = Eigen::Vector3f;

constexpr float kSuspiciousDistance = 4.0f; // squared, in local edge lengths: (2 edges)^2
constexpr std::size_t kSamplesPerRange = 1024; // samples per range of findWinners()

/** Where the walk for sample sample_index starts: its remembered winner, or,
 * for a sample drawn for the first time, its predecessor's (samples are in
 * spatial, Morton, order, so a neighbour's memory is a good start); invalid
 * when neither is remembered. */
VertexId
rememberedStart(const Network& net, const SampleSet& samples, std::uint32_t sample_index)
{
  const std::uint64_t key = samples[sample_index].memory;
  if (net.isRemembered(key))
    return Network::rememberedVertex(key);
  if (sample_index > 0 && net.isRemembered(samples[sample_index - 1].memory))
    return Network::rememberedVertex(samples[sample_index - 1].memory);
  return VertexId();
}

/** True when the walk's result w lies much farther from the sample than the
 * local edge length: the remembered winner may have drifted far since, and
 * the kd-tree's candidate is to be walked from too. */
bool
isSuspicious(Network& net, VertexId w, const Vec3& sample)
{
  const float d2 = (net.mesh.position(w) - sample).squaredNorm();
  // The walk has just read w's ring: its first edge is halfedge(w)'s.
  const RingCache::Ring* ring = net.rings.get(net.mesh, w);
  const float edge2 = ring != nullptr && ring->size > 0
                          ? (net.mesh.position(ring->ids[0]) - net.mesh.position(w)).squaredNorm()
                          : net.mesh.edgeLengthSquared(net.mesh.halfedge(w));
  return !(d2 <= kSuspiciousDistance * edge2);
}

/** The walk from the winner index's candidate, or w (valid or not) when that
 * ends farther from the sample. */
VertexId
closerByIndex(Network& net, VertexId w, const Vec3& sample)
{
  const VertexId other =
      WinnerIndex::walk(net.mesh, net.rings, net.index.candidate(sample, net.mesh), sample);
  if (!w.valid())
    return other;
  return (net.mesh.position(other) - sample).squaredNorm() <
                 (net.mesh.position(w) - sample).squaredNorm()
             ? other
             : w;
}

} // namespace

VertexId
findWinner(Network& net, const SampleSet& samples, const Vec3& sample, std::uint32_t sample_index)
{
  const VertexId start = rememberedStart(net, samples, sample_index);
  if (!start.valid())
    return WinnerIndex::walk(net.mesh, net.rings, net.index.candidate(sample, net.mesh), sample);
  const VertexId w = WinnerIndex::walk(net.mesh, net.rings, start, sample);
  return isSuspicious(net, w, sample) ? closerByIndex(net, w, sample) : w;
}

void
findWinners(Network& net,
            SampleSet& samples,
            const std::vector<std::uint32_t>& indices,
            unsigned threads,
            std::vector<VertexId>& winners)
{
  winners.assign(indices.size(), VertexId());
  // The walks share the ring cache, read-only once every ring is stored; the
  // winner index's queries share its buffers (and may rebuild it), so the
  // lookups that need it run afterwards, one after another, in index order.
  net.rings.refresh(net.mesh);
  std::vector<char> needs_index(indices.size(), 0);
  parallelRanges(indices.size(), kSamplesPerRange, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      const Vec3& sample = samples[indices[k]].position;
      const VertexId start = rememberedStart(net, samples, indices[k]);
      if (start.valid())
        winners[k] = WinnerIndex::walk(net.mesh, net.rings, start, sample);
      needs_index[k] = !start.valid() || isSuspicious(net, winners[k], sample);
    }
  });
  for (std::size_t k = 0; k < indices.size(); ++k)
    if (needs_index[k])
      winners[k] = closerByIndex(net, winners[k], samples[indices[k]].position);
  for (std::size_t k = 0; k < indices.size(); ++k)
    samples[indices[k]].memory = net.memoryKey(winners[k]);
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
