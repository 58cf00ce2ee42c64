/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_sgc/sample_budget.h>
#include <pcl_sgc/engine.h>
#include "util/random.h"

#include <unistd.h>

#include <algorithm>

namespace pcl {
namespace sgc {

namespace {

/** What one kept sample costs a reconstruction, whole process (docs/scale.md). */
constexpr std::uint64_t kBytesPerSample = 256;

/** A uniform integer in [0, n) from a 64-bit draw: the high half of the 128-bit product
 * (Lemire's multiply-shift), exact integer arithmetic, the same everywhere. Random::index
 * covers only n < 2^32; a file can hold more points. */
std::uint64_t
below(std::uint64_t draw, std::uint64_t n)
{
  __extension__ using Wide = unsigned __int128;
  return static_cast<std::uint64_t>((static_cast<Wide>(draw) * n) >> 64);
}

} // namespace

std::size_t
samplesPerVertexBudget()
{
  return 16;
}

std::uint64_t
physicalMemoryBytes()
{
  // Neither the standard library nor Boost tells the physical memory: POSIX sysconf does.
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page_size = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0)
    return 0;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size);
}

std::uint64_t
sampleBudget(const Parameters& parameters, std::uint64_t input_points)
{
  if (parameters.max_samples != 0)
    return parameters.max_samples;
  const std::uint64_t target =
      parameters.target_vertices != 0
          ? parameters.target_vertices
          : defaultVertexTarget(static_cast<std::size_t>(input_points));
  std::uint64_t budget = std::max<std::uint64_t>(samplesPerVertexBudget() * target,
                                                 kMinSampleBudget);
  const std::uint64_t memory = physicalMemoryBytes();
  if (memory != 0)
    budget = std::min(budget, memory / 2 / kBytesPerSample);
  return std::max<std::uint64_t>(budget, 4);
}

void
keepVertexTarget(Parameters& parameters, std::uint64_t input_points)
{
  if (parameters.target_vertices == 0)
    parameters.target_vertices = static_cast<std::uint32_t>(std::min<std::uint64_t>(
        defaultVertexTarget(static_cast<std::size_t>(input_points)), 0xffffffffu));
}

ReservoirSampler::ReservoirSampler(std::uint64_t capacity, std::uint64_t seed)
: capacity_(capacity), random_(std::make_unique<Random>(seed))
{}

ReservoirSampler::~ReservoirSampler() = default;
ReservoirSampler::ReservoirSampler(ReservoirSampler&&) noexcept = default;
ReservoirSampler&
ReservoirSampler::operator=(ReservoirSampler&&) noexcept = default;

std::uint64_t
ReservoirSampler::offer()
{
  const std::uint64_t i = offered_++;
  if (capacity_ == 0 || i < capacity_)
    return i;
  const std::uint64_t slot = below(random_->next(), i + 1);
  return slot < capacity_ ? slot : kDrop;
}

} // namespace sgc
} // namespace pcl
