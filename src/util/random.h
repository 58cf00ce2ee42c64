/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <cstdint>

namespace pcl {
namespace sgc {

/** \brief A small, fast pseudo-random generator (SplitMix64) whose integers are
 * mapped to ranges by our own arithmetic, so a seed gives the same sequence
 * with every compiler and standard library. */
class Random {
public:
  explicit Random(std::uint64_t seed = 1) : state_(seed) {}

  std::uint64_t
  next()
  {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  /** \brief An integer in [0, n), n < 2^32 (multiply-shift mapping). */
  std::uint32_t
  index(std::uint32_t n)
  {
    return static_cast<std::uint32_t>(((next() >> 32) * static_cast<std::uint64_t>(n)) >> 32);
  }
  /** \brief A double in [0, 1). */
  double
  uniform()
  {
    return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0);
  }

private:
  std::uint64_t state_;
};

} // namespace sgc
} // namespace pcl
