/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "sampled_input.h"

#include <pcl_sgc/sample_budget.h>

#include <filesystem>

namespace pcl {
namespace sgc {
namespace apps {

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
  const auto every = [](const Eigen::Vector3d&) { return true; };
  Points kept;
  if (subsampleWithinBudget(parameters, n, points, every, kept))
    points = std::move(kept);
  return n;
}

} // namespace apps
} // namespace sgc
} // namespace pcl
