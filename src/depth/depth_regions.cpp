/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "depth_regions.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pcl {
namespace sgc {
namespace depth {

namespace {

/** Flood fill of the region holding seed. Hand-written rather than
 * pcl::OrganizedConnectedComponentSegmentation, which needs a PCL cloud and a
 * comparator class; the fill over the inverse-depth grid is this loop. */
std::size_t
fill(const DepthField& f, std::size_t seed, std::int32_t id, const JumpRule& rule,
     std::vector<std::int32_t>& label, std::vector<std::size_t>& stack)
{
  std::size_t count = 0;
  stack.assign(1, seed);
  label[seed] = id;
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    ++count;
    const std::uint32_t u = static_cast<std::uint32_t>(i % f.width);
    const std::uint32_t v = static_cast<std::uint32_t>(i / f.width);
    const std::size_t next[4] = {u > 0 ? i - 1 : i,
                                 u + 1 < f.width ? i + 1 : i,
                                 v > 0 ? i - f.width : i,
                                 v + 1 < f.height ? i + f.width : i};
    for (const std::size_t j : next)
      if (j != i && label[j] == -2 && joined(f, i, j, rule)) {
        label[j] = id;
        stack.push_back(j);
      }
  }
  return count;
}

} // namespace

Regions
findRegions(const DepthField& f, const JumpRule& rule, std::size_t min_pixels)
{
  Regions r;
  r.label.assign(f.w.size(), -1);
  for (std::size_t i = 0; i < f.w.size(); ++i)
    if (f.isValid(i))
      r.label[i] = -2; // valid, not yet labelled
  std::vector<std::size_t> sizes, stack;
  for (std::size_t i = 0; i < f.w.size(); ++i)
    if (r.label[i] == -2)
      sizes.push_back(fill(f, i, static_cast<std::int32_t>(sizes.size()), rule, r.label, stack));
  // Renumber: kept regions by size, largest first (ties by first pixel), dropped ones -1.
  std::vector<std::int32_t> order(sizes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::int32_t a, std::int32_t b) { return sizes[a] > sizes[b]; });
  std::vector<std::int32_t> renumber(sizes.size(), -1);
  for (const std::int32_t old : order) {
    if (sizes[old] < min_pixels) {
      r.dropped_pixels += sizes[old];
      ++r.dropped_regions;
      continue;
    }
    renumber[old] = static_cast<std::int32_t>(r.pixels.size());
    r.pixels.push_back(sizes[old]);
  }
  for (std::int32_t& l : r.label)
    if (l >= 0)
      l = renumber[l];
  return r;
}

} // namespace depth
} // namespace sgc
} // namespace pcl
