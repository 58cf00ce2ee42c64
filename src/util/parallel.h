/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief Worker threads for a requested count: 0 = every core of the machine. */
inline unsigned
resolveThreads(unsigned requested)
{
  return requested != 0 ? requested : std::max(1u, std::thread::hardware_concurrency());
}

/** \brief Runs job(i) for every i in [0, n) on up to threads threads (0 = every core),
 * the calling thread one of them; items are handed out one at a time, so uneven jobs
 * balance. Each job must write only its own slot and must not throw: the result is then
 * the same for any thread count.
 *
 * Hand-written rather than OpenMP: the library must not make its users link an OpenMP
 * runtime, and std::thread is all the two cases here need. */
template <typename Job>
void
parallelFor(std::size_t n, unsigned threads, Job job)
{
  const std::size_t workers = std::min<std::size_t>(n, resolveThreads(threads));
  if (workers <= 1) {
    for (std::size_t i = 0; i < n; ++i)
      job(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  auto work = [&]() {
    for (std::size_t i = next++; i < n; i = next++)
      job(i);
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (std::size_t t = 1; t < workers; ++t)
    pool.emplace_back(work);
  work();
  for (std::thread& t : pool)
    t.join();
}

/** \brief Runs job(begin, end) over [0, n) cut into ranges of grain items (the last may be
 * shorter) on up to threads threads; for loops over many cheap items, such as samples.
 * Same contract as parallelFor(). */
template <typename Job>
void
parallelRanges(std::size_t n, std::size_t grain, unsigned threads, Job job)
{
  grain = std::max<std::size_t>(grain, 1);
  parallelFor((n + grain - 1) / grain, threads, [&](std::size_t r) {
    job(r * grain, std::min(n, (r + 1) * grain));
  });
}

} // namespace sgc
} // namespace pcl
