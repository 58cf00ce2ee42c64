/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "learning/signal_counters.h"
#include "mesh/neural_mesh.h"
#include "mesh/ring_cache.h"
#include "spatial/winner_index.h"

#include <pcl_sgc/engine.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief The neural network the phases share: the mesh and the state that
 * follows its vertices (signal counters, generations, the ring cache, the
 * winner index's snapshot, the boundary list). One place holds it, so a
 * phase that removes vertices tells the network (forget()) instead of
 * repairing the others' state. */
struct Network {
  NeuralMesh mesh;
  RingCache rings; ///< the rings adaption and the winner walk read
  SignalCounters counters;
  WinnerIndex index;
  std::vector<std::uint32_t> generation; ///< per vertex slot, bumped on every reuse
  std::vector<VertexId> boundary;        ///< boundary vertices, rebuilt when dirty
  bool boundary_dirty = false;           ///< boundary must be rebuilt from scratch
  float mean_edge_length = 0.0f;         ///< over all edges, at the last valence sweep
  /** Starts training again from a new seed when the network has been cut
   * down to less than a tetrahedron (set by the training loop). */
  std::function<void(Statistics&)> reseed;

  /** \brief Counts new vertex v (a split's, a seed's) from counter on. */
  void
  addVertex(VertexId v, double counter)
  {
    if (generation.size() <= v.idx)
      generation.resize(mesh.vertexCapacity(), 0);
    ++generation[v.idx];
    counters.insert(v, counter);
  }
  /** \brief A sample's memory of its winner v: valid until v's slot is reused. */
  std::uint64_t
  memoryKey(VertexId v) const
  {
    return (static_cast<std::uint64_t>(generation[v.idx]) << 32) | v.idx;
  }
  /** \brief True when the vertex a memory key names is still the one it named. */
  bool
  isRemembered(std::uint64_t key) const
  {
    const VertexId v(static_cast<std::uint32_t>(key & 0xffffffffu));
    return v.idx < mesh.vertexCapacity() && !mesh.isDeleted(v) && memoryKey(v) == key;
  }
  /** \brief The vertices a cut-out, a prune or a merge removed: their counters
   * go, the boundary list is rebuilt; a network cut below a tetrahedron is
   * seeded again. */
  void
  forget(const std::vector<VertexId>& removed, Statistics& s);
  /** \brief Every vertex slot that is not deleted. */
  std::vector<VertexId>
  liveVertices() const;
};

} // namespace sgc
} // namespace pcl
