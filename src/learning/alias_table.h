/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "util/random.h"

#include <cstdint>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief Draws an index i with probability proportional to a weight w_i in
 * O(1) (Walker's alias method): each slot holds its own index with some
 * probability and else an alias that absorbs the excess of heavier slots. */
class AliasTable {
public:
  /** \brief Rebuilds the table for the given weights (finite, >= 0, not all
   * zero; an empty list gives an empty table). */
  void
  build(const std::vector<double>& weights);
  bool
  empty() const
  {
    return slots_.empty();
  }
  /** \brief An index drawn by weight, from one number of rng. Requires !empty(). */
  std::uint32_t
  draw(Random& rng) const
  {
    const std::uint64_t r = rng.next();
    const auto slot = static_cast<std::uint32_t>(((r >> 32) * slots_.size()) >> 32);
    const Slot& s = slots_[slot];
    return static_cast<std::uint32_t>(r & 0xffffffffu) < s.keep ? slot : s.alias;
  }

private:
  struct Slot {
    std::uint32_t keep;  ///< probability of keeping the slot, times 2^32
    std::uint32_t alias; ///< the index drawn otherwise
  };
  std::vector<Slot> slots_;
};

} // namespace sgc
} // namespace pcl
