/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "sample_index.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace sgc {

struct SampleIndex::Impl {
  pcl::KdTreeFLANN<pcl::PointXYZ> tree{false};
  bool built = false;
  mutable std::vector<int> idx;
  mutable std::vector<float> dist;
};

SampleIndex::SampleIndex() : impl_(std::make_unique<Impl>()) {}
SampleIndex::~SampleIndex() = default;

void
SampleIndex::build(const std::vector<Eigen::Vector3f>& points)
{
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(points.size());
  for (const Eigen::Vector3f& p : points)
    cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  impl_->built = !cloud->empty();
  if (impl_->built)
    impl_->tree.setInputCloud(cloud);
}

bool
SampleIndex::empty() const
{
  return !impl_->built;
}

float
SampleIndex::nearestSquaredDistance(const Eigen::Vector3f& p) const
{
  if (!impl_->tree.nearestKSearch(pcl::PointXYZ(p.x(), p.y(), p.z()), 1, impl_->idx, impl_->dist))
    return 0.0f;
  return impl_->dist[0];
}

float
SampleIndex::meanSpacing(const std::vector<Eigen::Vector3f>& points, std::size_t max_queries) const
{
  if (points.size() < 2 || max_queries == 0)
    return 0.0f;
  const std::size_t stride = std::max<std::size_t>(1, points.size() / max_queries);
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < points.size(); i += stride) {
    const Eigen::Vector3f& p = points[i];
    // Exact duplicates do not tell the spacing: the first neighbour at a
    // positive distance among the closest few is used.
    const int found = impl_->tree.nearestKSearch(pcl::PointXYZ(p.x(), p.y(), p.z()), 4,
                                                 impl_->idx, impl_->dist);
    for (int k = 0; k < found; ++k)
      if (impl_->dist[k] > 0.0f) {
        sum += std::sqrt(impl_->dist[k]);
        ++n;
        break;
      }
  }
  return n == 0 ? 0.0f : static_cast<float>(sum / static_cast<double>(n));
}

} // namespace sgc
} // namespace pcl
