/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

namespace pcl {
namespace sgc {
namespace detail {

/** \brief Cache hint: starts loading the cache line holding p (no effect on
 * compilers without a prefetch builtin). */
inline void
prefetch(const void* p)
{
#if defined(__GNUC__)
  __builtin_prefetch(p);
#else
  static_cast<void>(p);
#endif
}

} // namespace detail
} // namespace sgc
} // namespace pcl
