/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "util/assert.h"

#include <cstdio>
#include <cstdlib>

namespace pcl {
namespace sgc {
namespace detail {

void
assertionFailed(const char* condition, const char* file, int line, const char* message)
{
  std::fprintf(stderr, "pcl_sgc: internal check failed: %s (%s) at %s:%d\n", condition, message,
               file, line);
  std::abort();
}

} // namespace detail
} // namespace sgc
} // namespace pcl
