/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "mesh/neural_mesh.h"
#include "util/prefetch.h"

#include <cstdint>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief The signal counters (resource terms) of the neural vertices, with
 * O(1) global decay and cheap access to the best and the worst vertex.
 *
 * A counter's value is stored multiplied by a global scale; decaying every
 * counter by a factor a only divides the scale by a. The best vertex is the
 * top of an indexed max-heap kept exact on every change (a win moves a
 * vertex up a level or two at most); the worst is the top of an indexed
 * min-heap that is repaired lazily: a win only raises a vertex's true value
 * above the key the heap recorded, and the top is re-sifted when it is read.
 *
 * Attached to a mesh (attach()), the counters follow it themselves: the
 * counter of a vertex the mesh removes is erased (if it has one) when the
 * mesh reports the removal (MeshObserver::onVertexRemoved()), the counters
 * are renumbered with the new ids when the mesh is compacted (as renumber(),
 * dropping the counters of vertices compact() drops) and all are dropped
 * when it is cleared. Insertion stays with the caller, who chooses the
 * value. A copy of the counters is not attached. */
class SignalCounters : public MeshSubscriber {
public:
  /** \brief Makes room for vertex ids below capacity. */
  void
  reserve(std::size_t capacity);
  /** \brief Starts counting vertex v with the given value. */
  void
  insert(VertexId v, double value);
  /** \brief Stops counting vertex v. */
  void
  erase(VertexId v);
  /** \brief Adds amount to v's counter. */
  void
  add(VertexId v, double amount);
  /** \brief Multiplies every counter by factor (0 < factor <= 1), in O(1). */
  void
  decayAll(double factor);
  /** \brief Sets v's counter to value. */
  void
  set(VertexId v, double value);
  double
  value(VertexId v) const
  {
    return stored_[v.idx] / scale_;
  }
  /** \brief Mean counter over the counted vertices (0 when none). */
  double
  mean() const;
  std::size_t
  size() const
  {
    return max_heap_.size();
  }
  bool
  contains(VertexId v) const
  {
    return v.idx < max_pos_.size() && max_pos_[v.idx] != kNone;
  }
  /** \brief The vertex with the highest counter. Requires size() > 0. */
  VertexId
  best() const
  {
    return VertexId(max_heap_.front().v);
  }
  /** \brief Cache hint: starts loading where v sits in the max-heap (call
   * some work ahead of add(v)). */
  void
  prefetch(VertexId v) const
  {
    detail::prefetch(&max_pos_[v.idx]);
    detail::prefetch(&stored_[v.idx]);
  }
  /** \brief The vertex with the lowest counter. Requires size() > 0. */
  VertexId
  worst();
  /** \brief Renumbers the counted vertices: vertex v becomes new_id[v.idx]
   * (every counted vertex must have a valid new id). */
  void
  renumber(const std::vector<std::uint32_t>& new_id);
  /** \brief Checks both heaps and the running total (for tests). */
  bool
  isConsistent() const;

private:
  static constexpr std::uint32_t kNone = 0xffffffffu;
  void
  onVertexRemoved(VertexId v) override;
  void
  onCompact(const std::vector<std::uint32_t>& new_id) override;
  void
  onClear() override;
  /** Renumbering with new_id; the counters of vertices without a new id are
   * dropped when drop_unmapped, else there must be none. */
  void
  renumber(const std::vector<std::uint32_t>& new_id, bool drop_unmapped);
  void
  renormalize();
  void
  maxSiftUp(std::uint32_t pos);
  void
  maxSiftDown(std::uint32_t pos);
  void
  minSiftUp(std::uint32_t pos);
  void
  minSiftDown(std::uint32_t pos);
  /// A max-heap slot holds its key (stored_[v]), so a sift reads one array.
  struct MaxEntry {
    double key;
    std::uint32_t v;
  };
  void
  maxPlace(std::uint32_t pos, const MaxEntry& e)
  {
    max_heap_[pos] = e;
    max_pos_[e.v] = pos;
  }
  void
  minPlace(std::uint32_t pos, std::uint32_t v)
  {
    min_heap_[pos] = v;
    min_pos_[v] = pos;
  }
  /// Keys and slot writers of the two heaps, for the generic sifts.
  static auto
  maxKey()
  {
    return [](const MaxEntry& e) { return e.key; };
  }
  auto
  maxPlacer()
  {
    return [this](std::uint32_t pos, const MaxEntry& e) { maxPlace(pos, e); };
  }
  auto
  minKey() const
  {
    return [this](std::uint32_t v) { return recorded_[v]; };
  }
  auto
  minPlacer()
  {
    return [this](std::uint32_t pos, std::uint32_t v) { minPlace(pos, v); };
  }

  std::vector<double> stored_;   // value * scale_
  std::vector<double> recorded_; // min-heap key, <= stored_
  std::vector<MaxEntry> max_heap_;
  std::vector<std::uint32_t> min_heap_;
  std::vector<std::uint32_t> max_pos_, min_pos_;
  double scale_ = 1.0;
  double total_stored_ = 0.0;
};

} // namespace sgc
} // namespace pcl
