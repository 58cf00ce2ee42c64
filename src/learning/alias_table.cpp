/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "learning/alias_table.h"

#include "util/assert.h"

#include <algorithm>
#include <cmath>

namespace pcl {
namespace sgc {

void
AliasTable::build(const std::vector<double>& weights)
{
  const std::size_t n = weights.size();
  slots_.assign(n, Slot{0xffffffffu, 0});
  if (n == 0)
    return;
  double total = 0.0;
  for (const double w : weights) {
    PCL_SGC_ASSERT(std::isfinite(w) && w >= 0.0);
    total += w;
  }
  PCL_SGC_ASSERT(total > 0.0);
  // Each slot's share, scaled so that the mean is 1; slots below 1 are
  // topped up from slots above 1 (Vose's two worklists).
  std::vector<double> share(n);
  std::vector<std::uint32_t> small, large;
  for (std::size_t i = 0; i < n; ++i) {
    share[i] = weights[i] * static_cast<double>(n) / total;
    (share[i] < 1.0 ? small : large).push_back(static_cast<std::uint32_t>(i));
  }
  constexpr double kScale = 4294967295.0;
  while (!small.empty() && !large.empty()) {
    const std::uint32_t s = small.back();
    small.pop_back();
    const std::uint32_t l = large.back();
    slots_[s] = Slot{static_cast<std::uint32_t>(share[s] * kScale), l};
    share[l] -= 1.0 - share[s];
    if (share[l] < 1.0) {
      large.pop_back();
      small.push_back(l);
    }
  }
  // What is left holds a share of 1 up to rounding: it keeps its own index.
  for (const std::uint32_t i : small)
    slots_[i] = Slot{0xffffffffu, i};
  for (const std::uint32_t i : large)
    slots_[i] = Slot{0xffffffffu, i};
}

} // namespace sgc
} // namespace pcl
