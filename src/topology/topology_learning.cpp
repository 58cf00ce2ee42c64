/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "topology/topology_learning.h"

#include "topology/coalescing.h"
#include "topology/cut_out.h"

#include "util/assert.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl {
namespace sgc {
namespace {

// The centroid of a face added by coalescing.
constexpr Reach kNewFaceReach{1.0f, 2.0f};
constexpr std::size_t kSmallHoleEdges = 3; // supported holes up to this size are closed
constexpr float kAcrossMaxCosine = 0.3f;   // |cos| between vertex normal and samples' normal

/** True when v's normal stands more than about 73 degrees off the plane of
 * the samples nearest to it (where they are flat). */
bool
standsAcrossSamples(const Network& net,
                    const SampleSet& samples,
                    VertexId v,
                    const std::function<Eigen::Vector3f(VertexId)>& normal_of)
{
  // The plane of the nearest sample's block, if that sample lies on it (a
  // block may reach over an edge onto another face).
  float d2 = 0.0f;
  const std::size_t nearest = samples.searchIndex().nearest(net.mesh.position(v), d2);
  const std::size_t block = nearest / SampleSet::kBlock;
  const SampleSet::Plane& plane = samples.blockPlane(block);
  const Eigen::Vector3f& m = plane.normal;
  if (!(m.squaredNorm() > 0.0f) ||
      std::abs(m.dot(samples[nearest].position) - plane.offset) > samples.localSpacing(block))
    return false;
  const Eigen::Vector3f n = normal_of(v);
  const float len = n.norm();
  return len > 0.0f && std::abs(m.dot(n)) < kAcrossMaxCosine * len;
}

/** Brings the boundary list up to date: rebuilt when dirty, else pruned of
 * what left the boundary and of repeats (splits and collapses append). */
void
refreshBoundary(Network& net)
{
  const NeuralMesh& mesh = net.mesh;
  if (net.boundary_dirty) {
    net.boundary.clear();
    for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i) {
      const VertexId v(i);
      if (!mesh.isDeleted(v) && !mesh.isIsolated(v) && mesh.isBoundary(v))
        net.boundary.push_back(v);
    }
    net.boundary_dirty = false;
    return;
  }
  std::vector<VertexId>& b = net.boundary;
  b.erase(std::remove_if(b.begin(), b.end(),
                         [&](VertexId v) {
                           return mesh.isDeleted(v) || mesh.isIsolated(v) || !mesh.isBoundary(v);
                         }),
          b.end());
  std::sort(b.begin(), b.end(), [](VertexId x, VertexId y) { return x.idx < y.idx; });
  b.erase(std::unique(b.begin(), b.end()), b.end());
}

} // namespace

void
cutOut(Network& net, VertexId v, const Parameters& parameters, Statistics& s)
{
  std::vector<VertexId> removed;
  aggressiveCutOut(net.mesh, v, parameters, removed);
  net.forget(removed, s);
  ++s.cut_outs;
}

void
cure(Network& net, std::vector<VertexId> candidates, const Parameters& parameters, Statistics& s)
{
  std::vector<VertexId> ring;
  for (const VertexId c : candidates)
    net.mesh.forEachOutgoing(c, [&](HalfedgeId h) { ring.push_back(net.mesh.toVertex(h)); });
  candidates.insert(candidates.end(), ring.begin(), ring.end());
  std::vector<VertexId> removed;
  cureBoundaries(net.mesh, std::move(candidates), parameters, removed);
  net.forget(removed, s);
}

bool
isUnsupported(const Network& net, const SampleSet& samples, VertexId v, const Reach& reach)
{
  if (net.mesh.isIsolated(v))
    return false;
  return !samples.isSupported(net.mesh.position(v), net.mesh.meanEdgeLength(v),
                              net.mean_edge_length, reach);
}

void
coalesceNetwork(Network& net, const SampleSet& samples, Statistics& s)
{
  refreshBoundary(net);
  if (net.boundary.empty())
    return;
  const float inf = std::numeric_limits<float>::infinity();
  const std::size_t joins =
      coalesceBoundaries(net.mesh, net.boundary, kSmallHoleEdges, [&](const Eigen::Vector3f& p) {
        return samples.isSupported(p, inf, net.mean_edge_length, kNewFaceReach);
      });
  if (joins == 0)
    return;
  s.coalescings += joins; // joins only turn boundary vertices into interior ones
  PCL_SGC_EXPENSIVE_VALIDATE(net.mesh);
}

void
cutOutAcrossSamples(Network& net,
                    const SampleSet& samples,
                    const Parameters& parameters,
                    const std::function<Eigen::Vector3f(VertexId)>& normal_of,
                    Statistics& s)
{
  const NeuralMesh& mesh = net.mesh;
  std::vector<VertexId> across;
  for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i) {
    const VertexId v(i);
    if (!mesh.isDeleted(v) && !mesh.isIsolated(v) && !mesh.isBoundary(v) &&
        standsAcrossSamples(net, samples, v, normal_of))
      across.push_back(v);
  }
  const std::uint64_t restarts = s.restarts;
  for (const VertexId v : across) {
    // A restart (the network cured away) reuses the slots: stop there.
    if (s.restarts != restarts)
      return;
    if (!mesh.isDeleted(v) && !mesh.isIsolated(v))
      cutOut(net, v, parameters, s);
  }
}

} // namespace sgc
} // namespace pcl
