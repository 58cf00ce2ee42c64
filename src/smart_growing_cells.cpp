/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Explicit instantiations of pcl::SmartGrowingCells for the common point types
// (declared extern in the header unless PCL_NO_PRECOMPILE is defined).
#include <pcl_sgc/impl/smart_growing_cells.hpp>
#include <pcl/point_types.h>

template class pcl::SmartGrowingCells<pcl::PointXYZ>;
template class pcl::SmartGrowingCells<pcl::PointXYZI>;
template class pcl::SmartGrowingCells<pcl::PointXYZRGB>;
template class pcl::SmartGrowingCells<pcl::PointXYZRGBA>;
template class pcl::SmartGrowingCells<pcl::PointNormal>;
template class pcl::SmartGrowingCells<pcl::PointXYZRGBNormal>;
template class pcl::SmartGrowingCells<pcl::PointXYZINormal>;
