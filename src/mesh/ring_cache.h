/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "util/assert.h"
#include "mesh/neural_mesh.h"
#include "util/prefetch.h"

#include <array>
#include <cstdint>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief Each vertex's one-ring, kept between training steps.
 *
 * A walk around a vertex is a chain of dependent loads (nextOutgoing(),
 * toVertex()); a training step reads the rings of the winner and of all its
 * neighbours, while the mesh changes around only a few vertices per hundred
 * steps. A ring is stored in one cache line with the vertex's
 * NeuralMesh::ringStamp() and walked again only when the stamp moved on.
 *
 * Attached to a mesh (attach()), the cache fits itself: it grows with every
 * vertex added and is reset to the new vertex count by compact() (whose new
 * ring stamps make every stored ring stale anyway) and emptied by clear(). */
class RingCache : public MeshSubscriber {
public:
  /// The largest ring stored; larger ones are walked each time.
  static constexpr unsigned kCapacity = 13;
  /** \brief One vertex's stored ring, a cache line. */
  struct alignas(64) Ring {
    std::uint64_t stamp = 0; ///< NeuralMesh::ringStamp() when stored; 0 = never
    std::uint8_t size = 0;   ///< kCapacity + 1: too large to store
    bool boundary = false;   ///< NeuralMesh::isBoundary(VertexId)
    /// Neighbours in nextOutgoing() order from NeuralMesh::halfedge(v).
    std::array<VertexId, kCapacity> ids;
  };

  /** \brief Makes room for every vertex of mesh (call after vertices were
   * added, before get()). */
  void
  fit(const NeuralMesh& mesh)
  {
    if (rings_.size() < mesh.vertexCapacity())
      rings_.resize(mesh.vertexCapacity());
  }
  /** \brief v's ring, current for mesh as it is now; nullptr for a ring of
   * more than kCapacity vertices. The pointer stays valid until the next
   * fit() or clear(). */
  const Ring*
  get(const NeuralMesh& mesh, VertexId v)
  {
    PCL_SGC_ASSERT(v.idx < rings_.size());
    Ring& r = rings_[v.idx];
    if (r.stamp != mesh.ringStamp(v))
      store(mesh, v, r);
    PCL_SGC_EXPENSIVE_ASSERT(isCurrent(mesh, v, r));
    return r.size <= kCapacity ? &r : nullptr;
  }
  /** \brief Stores the ring of every vertex of mesh whose stored ring is
   * stale: until the mesh's connectivity changes, get() then only reads, and
   * walks on several threads may share the cache (moving vertices leaves the
   * rings current). */
  void
  refresh(const NeuralMesh& mesh);
  /** \brief Cache hint: starts loading v's stored ring. */
  void
  prefetch(VertexId v) const
  {
    detail::prefetch(&rings_[v.idx]);
  }
  /** \brief Forgets every stored ring. */
  void
  clear()
  {
    rings_.clear();
  }
  /** \brief Fits the cache to mesh and keeps it fitted from now on (see the
   * class comment); get() pointers then stay valid until the next vertex is
   * added, compact() or clear(). A copy of the cache is not attached. */
  void
  attach(NeuralMesh& mesh)
  {
    fit(mesh);
    MeshSubscriber::attach(mesh);
  }
  /** \brief Number of vertex slots the cache has room for. */
  std::size_t
  size() const
  {
    return rings_.size();
  }

private:
  void
  onVertexAdded(VertexId v) override
  {
    if (v.idx >= rings_.size())
      rings_.resize(v.idx + 1);
  }
  void
  onCompact(const std::vector<std::uint32_t>& /*new_id*/) override
  {
    rings_.assign(observed()->vertexCapacity(), Ring());
  }
  void
  onClear() override
  {
    rings_.clear();
  }
  static void
  store(const NeuralMesh& mesh, VertexId v, Ring& r);
  /** \brief Whether r is what store() would write now. */
  static bool
  isCurrent(const NeuralMesh& mesh, VertexId v, const Ring& r);

  std::vector<Ring> rings_;
};

} // namespace sgc
} // namespace pcl
