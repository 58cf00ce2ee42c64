/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "topology/cleanup.h"

#include "spatial/sample_index.h"
#include "topology/coalescing.h"
#include "topology/cut_out.h"
#include "topology/topology_learning.h"

#include "util/assert.h"

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl {
namespace sgc {
namespace {

using Vec3 = Eigen::Vector3f;

// After growth the mesh has converged: flaps left by cut membranes are pruned,
// and a boundary vertex (it wins samples from one side only, so it sits at
// the samples' edge) is pruned sooner: no tongue reaches into a hole.
constexpr Reach kFinalReach{1.0f, 4.0f};
constexpr Reach kFinalBoundaryReach{1.0f, 2.0f};
constexpr int kPruneRounds = 3; // final prune rounds (each can expose new flap vertices)
constexpr int kFinalCoalescingSweeps = 8;
constexpr std::size_t kFinalHoleEdges = 12; // largest sampled hole filled at the end
// A hole of at most this many edges (about an edge length across) is below
// the mesh's resolution: it is filled at the end whether or not samples
// cover it (a gap between scans, not a feature the mesh could represent).
constexpr std::size_t kUnresolvedHoleEdges = 4;
// A sample at least kRimClearance radii inside a hole's rim and at most
// kRimReach radii from its centre covers the hole (isSampledHole()).
constexpr float kRimClearance = 0.5f;
constexpr float kRimReach = 1.5f;
constexpr double kShadowComponentShare = 0.1; // components below this share of the vertices are "small"
constexpr float kShadowEdges = 2.0f;          // "hugging": within this many mean edge lengths
constexpr double kFragmentShare = 0.01; // closed components below this share of the faces are fragments

bool
pruneUnsupportedOnce(Network& net, const SampleSet& samples, const Parameters& parameters, Statistics& s)
{
  NeuralMesh& mesh = net.mesh;
  std::vector<VertexId> unsupported;
  for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i) {
    const VertexId v(i);
    if (!mesh.isDeleted(v) && !mesh.isIsolated(v) &&
        isUnsupported(net, samples, v, mesh.isBoundary(v) ? kFinalBoundaryReach : kFinalReach))
      unsupported.push_back(v);
  }
  if (unsupported.empty() || unsupported.size() * 2 > mesh.numVertices())
    return false;
  std::vector<VertexId> ring;
  std::vector<VertexId> removed;
  for (const VertexId v : unsupported) {
    if (mesh.isDeleted(v))
      continue;
    mesh.forEachOutgoing(v, [&](HalfedgeId h) { ring.push_back(mesh.toVertex(h)); });
    mesh.deleteVertex(v, &removed);
  }
  cureBoundaries(mesh, std::move(ring), parameters, removed);
  net.forget(removed, s);
  return true;
}

/** The boundary loop after v (at most kFinalHoleEdges + 1 vertices). */
std::vector<VertexId>
holeLoop(const NeuralMesh& mesh, VertexId v)
{
  std::vector<VertexId> loop;
  const HalfedgeId start = mesh.halfedge(v);
  HalfedgeId h = start;
  do {
    loop.push_back(mesh.toVertex(h));
    h = mesh.next(h);
  } while (h != start && loop.size() <= kFinalHoleEdges);
  return loop;
}

/** True when the hole `loop` has samples inside: the sample nearest to its
 * centre is much closer than its radius (over a real opening, or around a
 * tube's cross-section, about as far as the radius), or lies well inside its
 * rim, or the hole is below the sampling's resolution. */
bool
isSampledHole(const NeuralMesh& mesh, const SampleSet& samples, const std::vector<VertexId>& loop)
{
  Vec3 centre = Vec3::Zero();
  for (const VertexId u : loop)
    centre += mesh.position(u);
  centre /= static_cast<float>(loop.size());
  float radius = 0.0f;
  for (const VertexId u : loop)
    radius += (mesh.position(u) - centre).norm();
  radius /= static_cast<float>(loop.size());
  // A hole no wider than the samples' spacing there is below the
  // sampling's resolution: the centre test cannot tell it from a gap.
  float d2 = 0.0f;
  const std::size_t nearest = samples.searchIndex().nearest(centre, d2);
  const float spacing = samples.localSpacing(nearest / SampleSet::kBlock);
  // On a curved surface the centre lies off it: the sample nearest to it then
  // tells a covered hole by lying well inside the outline, away from its rim
  // (over an opening it is a sample of the rim), and near the centre (not on
  // another layer of the scene).
  float rim2 = std::numeric_limits<float>::infinity();
  for (const VertexId u : loop)
    rim2 = std::min(rim2, (mesh.position(u) - samples[nearest].position).squaredNorm());
  const float r2 = radius * radius;
  return loop.size() <= kUnresolvedHoleEdges || d2 <= std::max(0.25f * r2, spacing * spacing) ||
         (rim2 >= kRimClearance * kRimClearance * r2 && d2 <= kRimReach * kRimReach * r2);
}

void
fillSampledHoles(Network& net, const SampleSet& samples, Statistics& s)
{
  NeuralMesh& mesh = net.mesh;
  net.boundary_dirty = true;
  coalesceNetwork(net, samples, s);
  const std::vector<VertexId> boundary = net.boundary;
  for (const VertexId v : boundary) {
    if (mesh.isDeleted(v) || !mesh.isBoundary(v) || mesh.isIsolated(v))
      continue;
    const std::vector<VertexId> loop = holeLoop(mesh, v);
    if (loop.size() > kFinalHoleEdges || !isSampledHole(mesh, samples, loop))
      continue;
    s.coalescings += closeSmallHole(mesh, v, kFinalHoleEdges, [](const Vec3&) { return true; }, true);
  }
  net.boundary_dirty = true;
  PCL_SGC_EXPENSIVE_VALIDATE(mesh);
}

} // namespace

void
pruneUnsupported(Network& net, const SampleSet& samples, const Parameters& parameters, Statistics& s)
{
  // After growth the mesh has converged onto the samples: a stricter reach
  // than during growth also removes the narrow flaps a cut membrane leaves.
  for (int round = 0; round < kPruneRounds; ++round)
    if (!pruneUnsupportedOnce(net, samples, parameters, s))
      return;
}

void
closeRemainingHoles(Network& net, const SampleSet& samples, Statistics& s)
{
  // Holes opened late in growth had no time to close by coalescing: a few
  // sweeps close the small and the narrow ones (each refuses unsupported faces).
  for (int sweep = 0; sweep < kFinalCoalescingSweeps; ++sweep) {
    const std::uint64_t before = s.coalescings;
    coalesceNetwork(net, samples, s);
    if (s.coalescings == before)
      break;
  }
  fillSampledHoles(net, samples, s);
}

std::vector<std::uint32_t>
componentLabels(const NeuralMesh& mesh)
{
  // Union-find (boost's) over the vertex slots, joined through faces; a
  // label is its set's representative, so callers only compare labels.
  std::vector<std::uint32_t> rank(mesh.vertexCapacity(), 0);
  std::vector<std::uint32_t> parent(mesh.vertexCapacity());
  boost::disjoint_sets<std::uint32_t*, std::uint32_t*> sets(rank.data(), parent.data());
  for (std::uint32_t i = 0; i < parent.size(); ++i)
    sets.make_set(i);
  for (std::uint32_t f = 0; f < mesh.faceCapacity(); ++f) {
    if (mesh.isDeleted(FaceId(f)))
      continue;
    const auto v = mesh.faceVertices(FaceId(f));
    sets.union_set(v[0].idx, v[1].idx);
    sets.union_set(v[0].idx, v[2].idx);
  }
  for (std::uint32_t i = 0; i < parent.size(); ++i)
    parent[i] = sets.find_set(i);
  return parent;
}

void
removeShadowComponents(Network& net, Statistics& s)
{
  // A small component that hugs a large one is a leftover of a cut-out
  // membrane (a bubble inside a tube, a second sheet over a surface), not a
  // separate part of the object: most of its vertices lie within two edge
  // lengths of the large components.
  NeuralMesh& mesh = net.mesh;
  const std::vector<std::uint32_t> label = componentLabels(mesh);
  const auto live = [&](std::uint32_t i) {
    return !mesh.isDeleted(VertexId(i)) && !mesh.isIsolated(VertexId(i));
  };
  std::vector<std::uint32_t> size(label.size(), 0);
  for (std::uint32_t i = 0; i < label.size(); ++i)
    if (live(i))
      ++size[label[i]];
  const auto large = [&](std::uint32_t i) {
    return static_cast<double>(size[label[i]]) >=
           kShadowComponentShare * static_cast<double>(mesh.numVertices());
  };
  std::vector<Vec3> anchors;
  bool any_small = false;
  for (std::uint32_t i = 0; i < label.size(); ++i) {
    if (!live(i))
      continue;
    if (large(i))
      anchors.push_back(mesh.position(VertexId(i)));
    else
      any_small = true;
  }
  if (!any_small || anchors.empty())
    return;
  SampleIndex index;
  index.build(anchors);
  const float reach = kShadowEdges * net.mean_edge_length;
  std::vector<std::uint32_t> hugging(label.size(), 0);
  for (std::uint32_t i = 0; i < label.size(); ++i)
    if (live(i) && !large(i) &&
        index.nearestSquaredDistance(mesh.position(VertexId(i))) <= reach * reach)
      ++hugging[label[i]];
  std::vector<VertexId> removed;
  for (std::uint32_t i = 0; i < label.size(); ++i) {
    const VertexId v(i);
    if (live(i) && !large(i) && 2 * hugging[label[i]] >= size[label[i]])
      mesh.deleteVertex(v, &removed);
  }
  if (!removed.empty())
    net.forget(removed, s);
}

void
removeClosedFragments(Network& net, Statistics& s)
{
  // One sensor (or a sweep of one) sees a surface from one side: its real
  // parts come out open. A small closed bubble beside them wraps a cluster of
  // noise or of scattered returns (foliage), not a part that was seen all round.
  NeuralMesh& mesh = net.mesh;
  const std::vector<std::uint32_t> label = componentLabels(mesh);
  std::vector<std::size_t> faces(label.size(), 0);
  std::vector<char> open(label.size(), 0);
  for (std::uint32_t f = 0; f < mesh.faceCapacity(); ++f)
    if (!mesh.isDeleted(FaceId(f)))
      ++faces[label[mesh.faceVertices(FaceId(f))[0].idx]];
  for (std::uint32_t i = 0; i < label.size(); ++i)
    if (!mesh.isDeleted(VertexId(i)) && !mesh.isIsolated(VertexId(i)) && mesh.isBoundary(VertexId(i)))
      open[label[i]] = 1;
  const auto largest = static_cast<std::size_t>(
      std::max_element(faces.begin(), faces.end()) - faces.begin());
  if (!open[largest])
    return;
  const double small = kFragmentShare * static_cast<double>(mesh.numFaces());
  std::vector<VertexId> removed;
  for (std::uint32_t i = 0; i < label.size(); ++i) {
    const VertexId v(i);
    if (!mesh.isDeleted(v) && !mesh.isIsolated(v) && !open[label[i]] &&
        static_cast<double>(faces[label[i]]) < small)
      mesh.deleteVertex(v, &removed);
  }
  if (!removed.empty())
    net.forget(removed, s);
}

} // namespace sgc
} // namespace pcl
