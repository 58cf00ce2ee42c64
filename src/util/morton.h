/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cstdint>

namespace pcl {
namespace sgc {

/** \brief Morton code of a point of the training frame ([-0.5, 0.5]^3):
 * the interleaved bits of its 21-bit grid coordinates. Sorting by it puts
 * points that are close in space close in memory. */
inline std::uint64_t
mortonCode(const Eigen::Vector3f& p)
{
  const auto spread = [](float v) {
    auto x = static_cast<std::uint64_t>(std::clamp(v + 0.5f, 0.0f, 1.0f) * 2097151.0f);
    x = (x | (x << 32)) & 0x1f00000000ffffull;
    x = (x | (x << 16)) & 0x1f0000ff0000ffull;
    x = (x | (x << 8)) & 0x100f00f00f00f00full;
    x = (x | (x << 4)) & 0x10c30c30c30c30c3ull;
    x = (x | (x << 2)) & 0x1249249249249249ull;
    return x;
  };
  return spread(p.x()) | (spread(p.y()) << 1) | (spread(p.z()) << 2);
}

} // namespace sgc
} // namespace pcl
