/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/types.h>

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

/** \file nearest_points.h
 * Point-to-point distances: neighbours found in PCL's float kd-tree, the
 * distance to them measured in double. */

namespace pcl {
namespace sgc {
namespace eval {

/** The points rounded to float. */
pcl::PointCloud<pcl::PointXYZ>::Ptr
toFloatCloud(const Points& points);

/** Queries per range when a loop over queries runs on several threads. */
constexpr std::size_t kQueriesPerRange = 4096;

/** Exact (double) distance from each query to its k-th nearest sample (k = 1 or 2), the
 * neighbour being found in tree (built over toFloatCloud(samples)), on threads threads
 * (0 = every core; the result is the same for any number). NaN when there are fewer
 * than k samples. */
std::vector<double>
distancesToKthNearest(const pcl::KdTreeFLANN<pcl::PointXYZ>& tree,
                      const Points& samples,
                      const Points& queries,
                      int k,
                      unsigned threads);

/** Distance from each query to its nearest point, on threads threads; NaN without points. */
std::vector<double>
distancesToNearest(const Points& points, const Points& queries, unsigned threads);

} // namespace eval
} // namespace sgc
} // namespace pcl
