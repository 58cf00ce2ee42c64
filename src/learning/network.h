/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "learning/signal_counters.h"
#include "mesh/neural_mesh.h"
#include "mesh/ring_cache.h"
#include "mesh/vertex_generations.h"
#include "spatial/winner_index.h"

#include <pcl_sgc/engine.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief The neural network the phases share: the mesh and the state that
 * follows its vertices. The signal counters, the ring cache, the winner
 * index's snapshot and the vertex generations subscribe to the mesh's
 * mutation hooks (a removed vertex loses its counter, compact() renumbers
 * them all), so a phase that splits, collapses or cuts never repairs
 * another's state; it reports removed vertices to forget() only for the
 * statistics, the boundary list and a reseed. */
struct Network {
  NeuralMesh mesh;
  RingCache rings; ///< the rings adaption and the winner walk read
  SignalCounters counters;
  WinnerIndex index;
  VertexGenerations generation{mesh}; ///< per vertex slot, bumped on every reuse
  std::vector<VertexId> boundary;     ///< boundary vertices, rebuilt when dirty
  bool boundary_dirty = false;        ///< boundary must be rebuilt from scratch
  float mean_edge_length = 0.0f;      ///< over all edges, at the last valence sweep
  /** Starts training again from a new seed when the network has been cut
   * down to less than a tetrahedron (set by the training loop). */
  std::function<void()> reseed;

  Network()
  {
    counters.attach(mesh);
    rings.attach(mesh);
    index.attach(mesh);
  }
  Network(const Network&) = delete;
  Network&
  operator=(const Network&) = delete;

  /** \brief Counts new vertex v (a split's, a seed's) from counter on. */
  void
  addVertex(VertexId v, double counter)
  {
    counters.insert(v, counter);
  }
  /** \brief The vertex slot a memory key names (valid or not). */
  static VertexId
  rememberedVertex(std::uint64_t key)
  {
    return VertexId(static_cast<std::uint32_t>(key & 0xffffffffu));
  }
  /** \brief A sample's memory of its winner v: valid until v's slot is reused. */
  std::uint64_t
  memoryKey(VertexId v) const
  {
    return (static_cast<std::uint64_t>(generation[v]) << 32) | v.idx;
  }
  /** \brief True when the vertex a memory key names is still the one it named. */
  bool
  isRemembered(std::uint64_t key) const
  {
    const VertexId v = rememberedVertex(key);
    return v.idx < mesh.vertexCapacity() && !mesh.isDeleted(v) && memoryKey(v) == key;
  }
  /** \brief The vertices a cut-out, a prune or a merge removed (their
   * counters went with them): counted, the boundary list is rebuilt; a
   * network cut below a tetrahedron is seeded again. */
  void
  forget(const std::vector<VertexId>& removed, Statistics& s);
  /** \brief Every vertex slot that is not deleted. */
  std::vector<VertexId>
  liveVertices() const;
};

} // namespace sgc
} // namespace pcl
