/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/parameters.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>

/** \file sample_budget.h
 * The sample budget (Parameters::max_samples): how many samples a reconstruction keeps of
 * a larger unorganized input, and the uniform reservoir sampler that picks them, the same
 * one for a file read in one pass (readPointsSubsampled() of point_io.h) and for a cloud in
 * memory (pcl::SmartGrowingCells). docs/scale.md explains the choice and the figures. */

namespace pcl {
namespace sgc {

class Random;

/** \brief Inputs of at most this many finite points are never reduced by the automatic
 * budget. */
constexpr std::size_t kMinSampleBudget = 2000000;

/** \brief Samples per target vertex the automatic budget keeps: past it, more samples no
 * longer lower the samples-to-mesh RMS on the raw bunny scans (docs/scale.md). */
std::size_t
samplesPerVertexBudget();

/** \brief The machine's physical memory in bytes (0 when it cannot be told). */
std::uint64_t
physicalMemoryBytes();

/** \brief The sample budget of a run on input_points finite points with parameters:
 * Parameters::max_samples when it is set, else the automatic one,
 * max(samplesPerVertexBudget() x target, kMinSampleBudget) capped so that the kept samples
 * fit in half of physicalMemoryBytes() at 256 bytes each (what a sample costs the
 * reconstruction, measured in docs/scale.md), where target is Parameters::target_vertices or,
 * when that is 0, defaultVertexTarget(input_points). Never below 4. */
std::uint64_t
sampleBudget(const Parameters& parameters, std::uint64_t input_points);

/** \brief Keeps the vertex target of the whole input for a run on a subsample of it: an
 * automatic Parameters::target_vertices (0) becomes defaultVertexTarget(input_points). */
void
keepVertexTarget(Parameters& parameters, std::uint64_t input_points);

/** \brief Uniform reservoir sampling (Vitter's Algorithm R): of the items offered one by
 * one, keeps a uniform random subset of at most capacity, in one pass, without knowing how
 * many will come. Every offer draws one number from the project's own generator
 * (src/util/random.h) and maps it by integer arithmetic, so the same seed keeps the same
 * items with every compiler and standard library. The caller stores the items: offer()
 * says where the new one goes. */
class ReservoirSampler {
public:
  /** \brief Offer() returns this when the item is not kept. */
  static constexpr std::uint64_t kDrop = std::numeric_limits<std::uint64_t>::max();

  /** \brief capacity 0 keeps every item. */
  ReservoirSampler(std::uint64_t capacity, std::uint64_t seed);
  ~ReservoirSampler();
  ReservoirSampler(ReservoirSampler&&) noexcept;
  ReservoirSampler&
  operator=(ReservoirSampler&&) noexcept;

  /** \brief The slot of the next item: the count of items kept so far while the reservoir
   * fills (append it), then the slot it replaces, or kDrop. */
  std::uint64_t
  offer();

  /** \brief Offers item: appends it to kept, puts it in place of the item it replaces, or
   * drops it. kept (a std::vector) must hold what the earlier offers put there. */
  template <typename Container>
  void
  offer(const typename Container::value_type& item, Container& kept)
  {
    const std::uint64_t slot = offer();
    if (slot == kDrop)
      return;
    if (slot == kept.size())
      kept.push_back(item);
    else
      kept[static_cast<std::size_t>(slot)] = item;
  }

  /** \brief Items offered so far. */
  std::uint64_t
  offered() const
  {
    return offered_;
  }

private:
  std::uint64_t capacity_;
  std::uint64_t offered_ = 0;
  std::unique_ptr<Random> random_;
};

/** \brief The sample budget applied to items in memory: when more than
 * sampleBudget(parameters, input_points) of them pass keep (input_points of them do), kept
 * becomes a ReservoirSampler subsample of those, offered in order (what
 * readPointsSubsampled() keeps of a file holding them in this order), and
 * keepVertexTarget(parameters, input_points) holds the vertex target to the whole input.
 * \return true when the items were reduced (else kept is left as it was). */
template <typename Container, typename Keep>
bool
subsampleWithinBudget(Parameters& parameters,
                      std::uint64_t input_points,
                      const Container& items,
                      Keep keep,
                      Container& kept)
{
  const std::uint64_t budget = sampleBudget(parameters, input_points);
  if (input_points <= budget)
    return false;
  ReservoirSampler sampler(budget, parameters.seed);
  kept.clear();
  kept.reserve(static_cast<std::size_t>(budget));
  for (const auto& item : items)
    if (keep(item))
      sampler.offer(item, kept);
  keepVertexTarget(parameters, input_points);
  return true;
}

} // namespace sgc
} // namespace pcl
