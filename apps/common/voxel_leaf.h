/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <Eigen/Core>

#include <string>

namespace pcl {
namespace sgc {
namespace apps {

/** Fails with a reason when pcl::VoxelGrid cannot use leaf on points inside [lo, hi]: PCL
 * numbers the voxels with 32-bit integers and, when there would be more than 2^31 - 1 of
 * them, only warns and passes the cloud through unfiltered (its own count, in 64-bit
 * integers, can itself overflow for tiny leaves; this one is computed in double). The
 * reason names the smallest leaf that works. */
bool
checkVoxelLeaf(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double leaf, std::string& error);

} // namespace apps
} // namespace sgc
} // namespace pcl
