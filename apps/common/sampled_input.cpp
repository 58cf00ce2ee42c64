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

namespace {

/** read(budget) within fileSampleBudget(); when it kept fewer points than the file has
 * finite ones, the vertex target follows the whole input. */
template <typename Read>
bool
readWithinBudget(const std::string& path,
                 const PointFileHeader& header,
                 Parameters& parameters,
                 const PointFileStatistics& statistics,
                 Read read)
{
  const std::uint64_t budget = fileSampleBudget(parameters, path, header);
  if (!read(budget))
    return false;
  if (statistics.finite_points > budget)
    keepVertexTarget(parameters, statistics.finite_points);
  return true;
}

} // namespace

bool
readSampledPoints(const std::string& path,
                  const PointFileHeader& header,
                  Parameters& parameters,
                  Points& points,
                  PointFileStatistics& statistics,
                  std::string& error,
                  const ReadProgressCallback& progress)
{
  return readWithinBudget(path, header, parameters, statistics, [&](std::uint64_t budget) {
    return readPointsSubsampled(path, budget, parameters.seed, points, statistics, error, progress);
  });
}

bool
readSampledCloud(const std::string& path,
                 const PointFileHeader& header,
                 Parameters& parameters,
                 pcl::PCLPointCloud2& cloud,
                 PointFileStatistics& statistics,
                 std::string& error,
                 const ReadProgressCallback& progress)
{
  return readWithinBudget(path, header, parameters, statistics, [&](std::uint64_t budget) {
    return readCloudSubsampled(path, budget, parameters.seed, cloud, statistics, error, progress);
  });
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
