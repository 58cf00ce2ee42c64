/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "voxel_leaf.h"

#include "command_line.h"

#include <cmath>
#include <cstdint>
#include <limits>

namespace pcl {
namespace sgc {
namespace apps {

namespace {

/** Voxels pcl::VoxelGrid would number for the box at this leaf (its formula, in double). */
double
voxelCount(const Eigen::Vector3d& extent, double leaf)
{
  double count = 1.0;
  for (int k = 0; k < 3; ++k)
    count *= std::floor(extent[k] / leaf) + 1.0;
  return count;
}

} // namespace

bool
checkVoxelLeaf(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double leaf, std::string& error)
{
  constexpr double kMaxVoxels = static_cast<double>(std::numeric_limits<std::int32_t>::max());
  const Eigen::Vector3d extent = (hi - lo).cwiseMax(0.0);
  if (!(leaf > 0.0) || !extent.allFinite()) {
    error = "invalid voxel leaf or bounds";
    return false;
  }
  if (voxelCount(extent, leaf) <= kMaxVoxels)
    return true;
  // The count falls monotonically with the leaf: double it until it fits, then bisect.
  double small = leaf, large = leaf;
  while (voxelCount(extent, large) > kMaxVoxels)
    large *= 2.0;
  for (int i = 0; i < 60; ++i) {
    const double middle = 0.5 * (small + large);
    (voxelCount(extent, middle) > kMaxVoxels ? small : large) = middle;
  }
  error = format("voxel leaf %g is too small for this cloud (%.3g x %.3g x %.3g): PCL's voxel "
                 "grid would need %.3g voxels, at most %.0f; use a leaf of at least %.3g",
                 leaf,
                 extent.x(),
                 extent.y(),
                 extent.z(),
                 voxelCount(extent, leaf),
                 kMaxVoxels,
                 large);
  return false;
}

} // namespace apps
} // namespace sgc
} // namespace pcl
