/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/* Point-to-nearest-point distances through PCL's kd-tree. */
#include "eval/nearest_points.h"

#include "eval/edge_table.h"
#include "util/parallel.h"

namespace pcl {
namespace sgc {
namespace eval {

pcl::PointCloud<pcl::PointXYZ>::Ptr
toFloatCloud(const Points& points)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  for (const Eigen::Vector3d& p : points)
    cloud->push_back(pcl::PointXYZ(
        static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  return cloud;
}

std::vector<double>
distancesToKthNearest(const pcl::KdTreeFLANN<pcl::PointXYZ>& tree,
                      const Points& samples,
                      const Points& queries,
                      int k,
                      unsigned threads)
{
  std::vector<double> distances(queries.size(), kNaN);
  if (samples.size() < static_cast<std::size_t>(k))
    return distances;
  // The searches are const: ranges share the tree, each with its own buffers.
  parallelRanges(queries.size(), kQueriesPerRange, threads, [&](std::size_t begin, std::size_t end) {
    pcl::Indices indices(k);
    std::vector<float> squared(k);
    for (std::size_t i = begin; i < end; ++i) {
      const Eigen::Vector3d& q = queries[i];
      const pcl::PointXYZ query(
          static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()));
      if (tree.nearestKSearch(query, k, indices, squared) == k)
        distances[i] = (samples[indices[k - 1]] - q).norm();
    }
  });
  return distances;
}

std::vector<double>
distancesToNearest(const Points& points, const Points& queries, unsigned threads)
{
  if (points.empty())
    return std::vector<double>(queries.size(), kNaN);
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(toFloatCloud(points));
  return distancesToKthNearest(tree, points, queries, 1, threads);
}

} // namespace eval
} // namespace sgc
} // namespace pcl
