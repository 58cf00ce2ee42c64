/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace pcl {
namespace sgc {
namespace apps {

/** Removes the points with a NaN or infinite coordinate, keeping the order of the others; the
 * cloud becomes unorganized (height 1) and dense. Unlike pcl::removeNaNFromPointCloud, it
 * also checks a cloud that claims to be dense and removes infinite coordinates. */
void
removeNonFinite(pcl::PointCloud<pcl::PointXYZ>& cloud);

} // namespace apps
} // namespace sgc
} // namespace pcl
