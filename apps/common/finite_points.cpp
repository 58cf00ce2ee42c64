/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "finite_points.h"

#include <algorithm>
#include <cmath>

namespace pcl {
namespace sgc {
namespace apps {

void
removeNonFinite(pcl::PointCloud<pcl::PointXYZ>& cloud)
{
  cloud.erase(std::remove_if(cloud.begin(),
                             cloud.end(),
                             [](const pcl::PointXYZ& p) {
                               return !std::isfinite(p.x) || !std::isfinite(p.y) ||
                                      !std::isfinite(p.z);
                             }),
              cloud.end());
  cloud.is_dense = true;
}

} // namespace apps
} // namespace sgc
} // namespace pcl
