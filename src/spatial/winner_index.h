/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "mesh/ring_cache.h"

#include "mesh/neural_mesh.h"

#include <memory>

namespace pcl {
namespace sgc {

/** \brief Nearest-vertex lookup for the training loop: a pcl::KdTreeFLANN
 * over a snapshot of the neural vertices, refined by a greedy walk along the
 * mesh from the snapshot's answer (or from the sample's previous winner).
 *
 * The vertices move every step and the mesh grows, so the snapshot is only a
 * good starting point: the walk moves to a closer neighbour until none is
 * closer, which on a well-shaped mesh ends at the exact nearest vertex. The
 * snapshot is rebuilt when the number of vertices has changed by a factor
 * (geometric growth keeps the rebuild cost linear in the final size).
 *
 * Attached to a mesh (attach()), the snapshot is marked stale when the mesh
 * is compacted or cleared (its ids are no longer the mesh's), so that the
 * next candidate() rebuilds it; rebuild() right after compact() costs no
 * second rebuild. */
class WinnerIndex : public MeshSubscriber {
public:
  WinnerIndex();
  ~WinnerIndex();
  WinnerIndex(const WinnerIndex&) = delete;
  WinnerIndex&
  operator=(const WinnerIndex&) = delete;

  /** \brief Rebuilds the snapshot from the live vertices of mesh. */
  void
  rebuild(const NeuralMesh& mesh);
  /** \brief True when the vertex count drifted by more than the rebuild factor. */
  bool
  isStale(const NeuralMesh& mesh) const;
  /** \brief A live vertex near p: of the snapshot's 8 nearest to p, the live
   * one nearest to p now (rebuilding the snapshot if all were deleted). */
  VertexId
  candidate(const Eigen::Vector3f& p, const NeuralMesh& mesh);
  /** \brief Greedy descent from start to a vertex none of whose neighbours is
   * closer to p, reading the rings from rings (fitted to mesh). */
  static VertexId
  walk(const NeuralMesh& mesh, RingCache& rings, VertexId start, const Eigen::Vector3f& p);
  /** \brief The exact nearest live vertex by brute force (for checks). */
  static VertexId
  bruteForce(const NeuralMesh& mesh, const Eigen::Vector3f& p);
  /** \brief Number of snapshot rebuilds so far. */
  std::size_t
  rebuilds() const
  {
    return rebuilds_;
  }

private:
  void
  onCompact(const std::vector<std::uint32_t>& new_id) override;
  void
  onClear() override;

  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t built_count_ = 0;
  std::size_t rebuilds_ = 0;
};

} // namespace sgc
} // namespace pcl
