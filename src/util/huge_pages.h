/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace pcl {
namespace sgc {

/** \brief Asks the kernel to back a large, randomly accessed array by huge
 * pages (far fewer TLB misses in the training loop). Call it on memory that
 * is allocated but not yet touched; a no-op where it is not supported. */
inline void
adviseHugePages(void* data, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto first = reinterpret_cast<std::uintptr_t>(data);
  const auto begin = (first + kHuge - 1) & ~(kHuge - 1);
  const auto end = (first + bytes) & ~(kHuge - 1);
  if (end > begin)
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

} // namespace sgc
} // namespace pcl
