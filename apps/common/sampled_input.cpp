/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "sampled_input.h"

#include <pcl_sgc/engine.h>
#include <pcl_sgc/sample_budget.h>

#include <algorithm>
#include <filesystem>

namespace pcl {
namespace sgc {
namespace apps {

namespace {

/** A target derived from the input count is kept for the whole input. */
void
keepVertexTarget(Parameters& parameters, std::uint64_t input_points)
{
  if (parameters.target_vertices == 0)
    parameters.target_vertices = static_cast<std::uint32_t>(std::min<std::uint64_t>(
        defaultVertexTarget(static_cast<std::size_t>(input_points)), 0xffffffffu));
}

} // namespace

std::uint64_t
fileSampleBudget(const Parameters& parameters,
                 const std::string& path,
                 const PointFileHeader& header)
{
  std::uint64_t points = header.points;
  if (points == 0) {
    std::error_code ec;
    points = std::filesystem::file_size(path, ec) / 6;
  }
  return sampleBudget(parameters, points);
}

bool
readSampledPoints(const std::string& path,
                  const PointFileHeader& header,
                  Parameters& parameters,
                  Points& points,
                  PointFileStatistics& statistics,
                  std::string& error,
                  const ReadProgressCallback& progress)
{
  const std::uint64_t budget = fileSampleBudget(parameters, path, header);
  if (!readPointsSubsampled(path, budget, parameters.seed, points, statistics, error, progress))
    return false;
  if (points.size() < statistics.finite_points)
    keepVertexTarget(parameters, statistics.finite_points);
  return true;
}

std::size_t
applySampleBudget(Points& points, Parameters& parameters)
{
  const std::size_t n = points.size();
  const std::uint64_t budget = sampleBudget(parameters, n);
  if (n <= budget)
    return n;
  ReservoirSampler sampler(budget, parameters.seed);
  Points kept;
  kept.reserve(static_cast<std::size_t>(budget));
  for (const Eigen::Vector3d& p : points)
    sampler.offer(p, kept);
  points = std::move(kept);
  keepVertexTarget(parameters, n);
  return n;
}

} // namespace apps
} // namespace sgc
} // namespace pcl
