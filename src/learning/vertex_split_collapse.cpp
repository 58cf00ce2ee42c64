/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "learning/vertex_split_collapse.h"

#include "mesh/delaunay_flips.h"
#include "mesh/predicates.h"
#include "topology/topology_learning.h"

#include <chrono>

namespace pcl {
namespace sgc {
namespace {

using Clock = std::chrono::steady_clock;
using Vec3 = Eigen::Vector3f;

double
seconds(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

constexpr float kCollapseMinCosine = 0.25f; // a collapse turns no remaining face by 75 degrees or more

/** Moving fromVertex(h) onto toVertex(h) flips no remaining face. */
bool
collapseKeepsFaces(const NeuralMesh& mesh, HalfedgeId h)
{
  const VertexId v0 = mesh.fromVertex(h);
  const VertexId v1 = mesh.toVertex(h);
  return moveKeepsFaces(mesh, v0, mesh.position(v0), mesh.position(v1), kCollapseMinCosine, v1);
}

/** Valence deviation from 6 at the vertices whose valence collapsing h changes. */
int
collapseIrregularity(const NeuralMesh& mesh, HalfedgeId h)
{
  const VertexId v0 = mesh.fromVertex(h);
  const VertexId v1 = mesh.toVertex(h);
  const int merged = static_cast<int>(mesh.valence(v0) + mesh.valence(v1)) - 4;
  int score = (merged - 6) * (merged - 6);
  const HalfedgeId o = NeuralMesh::opposite(h);
  for (const HalfedgeId side : {h, o}) {
    if (mesh.isBoundary(side))
      continue;
    const int val = static_cast<int>(mesh.valence(mesh.toVertex(mesh.next(side)))) - 1;
    score += (val - 6) * (val - 6);
  }
  return score;
}

} // namespace

void
splitBest(Network& net, Statistics& s)
{
  const auto t0 = Clock::now();
  const VertexId v = net.counters.best();
  HalfedgeId longest;
  float longest_len = -1.0f;
  net.mesh.forEachOutgoing(v, [&](HalfedgeId h) {
    const float len = net.mesh.edgeLengthSquared(h);
    if (len > longest_len) {
      longest_len = len;
      longest = h;
    }
  });
  const Vec3 mid = 0.5f * (net.mesh.position(v) + net.mesh.position(net.mesh.toVertex(longest)));
  const bool on_boundary = net.mesh.isBoundary(NeuralMesh::edge(longest));
  const VertexId m = net.mesh.splitEdge(NeuralMesh::edge(longest), mid);
  if (on_boundary)
    net.boundary.push_back(m);
  const double half = 0.5 * net.counters.value(v);
  net.counters.set(v, half);
  net.addVertex(m, half);
  s.flips += flipAround(net.mesh, m);
  ++s.splits;
  s.seconds_split += seconds(t0, Clock::now());
}

bool
collapseVertex(Network& net, VertexId v, const Parameters& parameters, Statistics& s)
{
  HalfedgeId best;
  int best_score = 0;
  net.mesh.forEachOutgoing(v, [&](HalfedgeId h) {
    if (!net.mesh.isCollapseOk(h) || !collapseKeepsFaces(net.mesh, h))
      return;
    const int score = collapseIrregularity(net.mesh, h);
    if (!best.valid() || score < best_score) {
      best = h;
      best_score = score;
    }
  });
  if (!best.valid())
    return false;
  const VertexId keep = net.mesh.toVertex(best);
  net.mesh.collapse(best);
  if (net.mesh.isBoundary(keep)) {
    net.boundary.push_back(keep); // listed already unless v was the boundary vertex
    cure(net, {keep}, parameters, s); // a collapse along a boundary can leave a spike
  }
  if (!net.mesh.isDeleted(keep))
    s.flips += flipAround(net.mesh, keep);
  ++s.collapses;
  return true;
}

} // namespace sgc
} // namespace pcl
