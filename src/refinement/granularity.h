/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "learning/alias_table.h"
#include "spatial/sample_set.h"
#include "util/random.h"

#include <pcl_sgc/parameters.h>

#include <cstdint>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief Curvature-driven granularity adaption (the paper's section 2.2.4,
 * with a fixed-scale sample curvature instead of Eq. (1): docs/algorithm.md).
 * Samples are drawn in proportion to the vertex density wanted where they
 * lie, so the counters settle on finer cells where the surface bends; the
 * final fit keeps as many samples per vertex there (fitDensity()). */
class Granularity {
public:
  /** \brief Uniform drawing: no adaption. */
  void
  clear();
  /** \brief The draws for target_vertices from the samples' curvature, or
   * none when parameters switch the adaption off, on parameters.num_threads
   * threads (the same draws for any number). Requires samples.index(). */
  void
  prepare(const SampleSet& samples, const Parameters& parameters, std::size_t target_vertices);
  /** \brief True when samples are drawn uniformly. */
  bool
  empty() const
  {
    return draws_.empty();
  }
  /** \brief A sample index drawn by the density. Requires !empty(). */
  std::uint32_t
  draw(const SampleSet& samples, Random& rng) const;
  /** \brief Per block, the vertex density relative to no adaption at the same
   * vertex count; empty = 1 everywhere. */
  const std::vector<double>&
  fitDensity() const
  {
    return fit_density_;
  }

private:
  static std::vector<float>
  surfaceVariations(const SampleSet& samples,
                    float radius,
                    std::size_t target_vertices,
                    unsigned threads);
  static std::vector<double>
  curvatureDensity(const std::vector<float>& variation, double strength);
  static void
  capVerticesPerSample(const SampleSet& samples,
                       std::vector<double>& density,
                       const std::vector<double>& gain,
                       std::size_t target_vertices);
  static std::vector<double>
  relativeVertexDensity(const SampleSet& samples,
                        const std::vector<double>& density,
                        const std::vector<double>& gain);

  AliasTable draws_;                 ///< blocks of samples by density; empty = uniform
  std::vector<double> fit_density_;  ///< per block, relative vertex density; empty = 1
};

} // namespace sgc
} // namespace pcl
