/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <string>

/** \file assert.h
 * Two tiers of invariant checks.
 *  - PCL_SGC_ASSERT(cond): cheap checks (O(1)), active whenever NDEBUG is not
 *    defined (Debug builds).
 *  - PCL_SGC_EXPENSIVE_ASSERT(cond): expensive checks (e.g. full mesh
 *    validation after every topological operation), active only when the
 *    project is configured with -DPCL_SGC_EXPENSIVE_CHECKS=ON, in any build type.
 * A failed check is a bug in pcl_sgc, never a user error: it prints the
 * condition and location and aborts. */

namespace pcl {
namespace sgc {
namespace detail {
[[noreturn]] void
assertionFailed(const char* condition, const char* file, int line, const char* message);
} // namespace detail
} // namespace sgc
} // namespace pcl

#define PCL_SGC_CHECK_IMPL(cond, msg)                                                  \
  ((cond) ? static_cast<void>(0)                                                       \
          : ::pcl::sgc::detail::assertionFailed(#cond, __FILE__, __LINE__, (msg)))

#ifndef NDEBUG
#define PCL_SGC_ASSERT(cond) PCL_SGC_CHECK_IMPL(cond, "")
#define PCL_SGC_ASSERT_MSG(cond, msg) PCL_SGC_CHECK_IMPL(cond, msg)
#else
#define PCL_SGC_ASSERT(cond) static_cast<void>(0)
#define PCL_SGC_ASSERT_MSG(cond, msg) static_cast<void>(0)
#endif

#if defined(PCL_SGC_EXPENSIVE_CHECKS) && PCL_SGC_EXPENSIVE_CHECKS
#define PCL_SGC_EXPENSIVE_CHECKS_ENABLED 1
#define PCL_SGC_EXPENSIVE_ASSERT(cond) PCL_SGC_CHECK_IMPL(cond, "expensive check")
/** Validates a structure whose validate() returns an empty string when valid,
 * and aborts with the first violation otherwise. */
#define PCL_SGC_EXPENSIVE_VALIDATE(object)                                             \
  do {                                                                                 \
    const std::string pcl_sgc_violation_ = (object).validate();                        \
    if (!pcl_sgc_violation_.empty())                                                   \
      ::pcl::sgc::detail::assertionFailed(#object ".validate()", __FILE__, __LINE__,   \
                                          pcl_sgc_violation_.c_str());                 \
  } while (false)
#else
#define PCL_SGC_EXPENSIVE_CHECKS_ENABLED 0
#define PCL_SGC_EXPENSIVE_ASSERT(cond) static_cast<void>(0)
#define PCL_SGC_EXPENSIVE_VALIDATE(object) static_cast<void>(0)
#endif
