/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/parameters.h>
#include <pcl_sgc/point_io.h>
#include <pcl_sgc/types.h>

#include <cstdint>
#include <string>

/** \file sampled_input.h
 * The sample budget (Parameters::max_samples, pcl::sgc::sampleBudget()) as the tools apply
 * it to a point cloud file read in one pass, or to points already in memory. */

namespace pcl {
namespace sgc {
namespace apps {

/** The sample budget of the file at path whose header is header: sampleBudget() of the
 * count the header declares or, for a text file (no count), of one point per 6 bytes, the
 * most it can hold ("0 0 0\n"), so that the budget is never smaller than the real one. */
std::uint64_t
fileSampleBudget(const Parameters& parameters,
                 const std::string& path,
                 const PointFileHeader& header);

/** readPointsSubsampled() within fileSampleBudget(). When fewer points are kept than the
 * file has finite ones and parameters.target_vertices is 0, it becomes
 * defaultVertexTarget() of the finite points: the vertex target follows the whole input. */
bool
readSampledPoints(const std::string& path,
                  const PointFileHeader& header,
                  Parameters& parameters,
                  Points& points,
                  PointFileStatistics& statistics,
                  std::string& error,
                  const ReadProgressCallback& progress = {});

/** readCloudSubsampled() within fileSampleBudget(), every field of the kept points kept;
 * the vertex target as readSampledPoints() keeps it. */
bool
readSampledCloud(const std::string& path,
                 const PointFileHeader& header,
                 Parameters& parameters,
                 pcl::PCLPointCloud2& cloud,
                 PointFileStatistics& statistics,
                 std::string& error,
                 const ReadProgressCallback& progress = {});

/** The same for points in memory: more than sampleBudget() of them are reduced to a
 * ReservoirSampler subsample (what readPointsSubsampled() keeps of a file holding them in
 * this order). \return the points there were. */
std::size_t
applySampleBudget(Points& points, Parameters& parameters);

} // namespace apps
} // namespace sgc
} // namespace pcl
