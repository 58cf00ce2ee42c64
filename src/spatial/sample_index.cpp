/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "spatial/sample_index.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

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

float
SampleIndex::nearestSquaredDistance(const Eigen::Vector3f& p) const
{
  float d2 = 0.0f;
  nearest(p, d2);
  return d2;
}

std::size_t
SampleIndex::nearest(const Eigen::Vector3f& p, float& squared_distance) const
{
  squared_distance = 0.0f;
  if (!impl_->built ||
      !impl_->tree.nearestKSearch(pcl::PointXYZ(p.x(), p.y(), p.z()), 1, impl_->idx, impl_->dist))
    return 0;
  squared_distance = impl_->dist[0];
  return static_cast<std::size_t>(impl_->idx[0]);
}

void
SampleIndex::nearestK(const Eigen::Vector3f& p, int k, std::vector<std::size_t>& indices) const
{
  indices.clear();
  if (!impl_->built || k < 1)
    return;
  const int found =
      impl_->tree.nearestKSearch(pcl::PointXYZ(p.x(), p.y(), p.z()), k, impl_->idx, impl_->dist);
  for (int i = 0; i < found; ++i)
    indices.push_back(static_cast<std::size_t>(impl_->idx[i]));
}

void
SampleIndex::withinRadius(const Eigen::Vector3f& p,
                          float radius,
                          unsigned max_count,
                          std::vector<std::size_t>& indices) const
{
  indices.clear();
  if (!impl_->built || !(radius > 0.0f) || max_count == 0)
    return;
  const int found = impl_->tree.radiusSearch(pcl::PointXYZ(p.x(), p.y(), p.z()), radius, impl_->idx,
                                             impl_->dist, max_count);
  for (int i = 0; i < found; ++i)
    indices.push_back(static_cast<std::size_t>(impl_->idx[i]));
}

std::vector<float>
SampleIndex::spacings(const std::vector<Eigen::Vector3f>& points, std::size_t stride) const
{
  std::vector<float> out;
  if (!impl_->built || stride == 0)
    return out;
  out.reserve(points.size() / stride + 1);
  for (std::size_t i = 0; i < points.size(); i += stride) {
    const Eigen::Vector3f& p = points[i];
    // Exact duplicates do not tell the spacing: the first neighbour at a
    // positive distance among the closest few is used.
    const int found = impl_->tree.nearestKSearch(pcl::PointXYZ(p.x(), p.y(), p.z()), 4,
                                                 impl_->idx, impl_->dist);
    float spacing = 0.0f;
    for (int k = 0; k < found && spacing == 0.0f; ++k)
      if (impl_->dist[k] > 0.0f)
        spacing = std::sqrt(impl_->dist[k]);
    out.push_back(spacing);
  }
  return out;
}

std::vector<float>
SampleIndex::neighbourRadii(const std::vector<Eigen::Vector3f>& points,
                            std::size_t stride,
                            int k) const
{
  std::vector<float> out;
  if (!impl_->built || stride == 0 || k < 1)
    return out;
  out.reserve(points.size() / stride + 1);
  for (std::size_t i = 0; i < points.size(); i += stride) {
    const Eigen::Vector3f& p = points[i];
    const int found = impl_->tree.nearestKSearch(pcl::PointXYZ(p.x(), p.y(), p.z()), k,
                                                 impl_->idx, impl_->dist);
    out.push_back(found > 0 ? std::sqrt(impl_->dist[found - 1]) : 0.0f);
  }
  return out;
}

} // namespace sgc
} // namespace pcl
