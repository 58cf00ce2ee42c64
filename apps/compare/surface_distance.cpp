/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "compare/surface_distance.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace pcl {
namespace sgc {
namespace apps {

namespace {

constexpr double kMaxSubdivision = 256.0;

/** The samples around their bounding box's centre, in float for PCL's kd-tree. */
pcl::PointCloud<pcl::PointXYZ>::Ptr
centredCloud(const Points& samples, Eigen::Vector3d& centre)
{
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d high = -low;
  for (const Eigen::Vector3d& p : samples) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  centre = 0.5 * (low + high);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(samples.size());
  for (const Eigen::Vector3d& p : samples) {
    const Eigen::Vector3f q = (p - centre).cast<float>();
    cloud->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  }
  return cloud;
}

} // namespace

SurfaceToSamples
surfaceToSamples(const TriangleMesh& mesh, const Points& samples, double spacing, double far)
{
  SurfaceToSamples result;
  Eigen::Vector3d centre;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(centredCloud(samples, centre));
  pcl::Indices index(1);
  std::vector<float> squared(1);
  double weighted = 0.0;
  double area = 0.0;
  double far_area = 0.0;
  const double far_squared = far * far;
  for (const Triangle& t : mesh.triangles) {
    if (t[0] >= mesh.vertices.size() || t[1] >= mesh.vertices.size() ||
        t[2] >= mesh.vertices.size())
      continue;
    const Eigen::Vector3d a = mesh.vertices[t[0]] - centre;
    const Eigen::Vector3d ab = mesh.vertices[t[1]] - mesh.vertices[t[0]];
    const Eigen::Vector3d ac = mesh.vertices[t[2]] - mesh.vertices[t[0]];
    const double face_area = 0.5 * ab.cross(ac).norm();
    if (!(face_area > 0.0))
      continue;
    const double longest = std::max({ab.norm(), ac.norm(), (ac - ab).norm()});
    const int m = static_cast<int>(std::clamp(std::ceil(longest / spacing), 1.0, kMaxSubdivision));
    const double piece = face_area / (static_cast<double>(m) * m);
    // Sub-triangle (i, j) has its corner at barycentric (i / m, j / m); the upright ones
    // have their centroid a third of a step further along both axes, the inverted ones two
    // thirds.
    for (int i = 0; i < m; ++i)
      for (int j = 0; i + j < m; ++j)
        for (int inverted = 0; inverted < (i + j + 1 < m ? 2 : 1); ++inverted) {
          const double shift = inverted ? 2.0 / 3.0 : 1.0 / 3.0;
          const Eigen::Vector3d p = a + ((i + shift) / m) * ab + ((j + shift) / m) * ac;
          const Eigen::Vector3f q = p.cast<float>();
          if (tree.nearestKSearch(pcl::PointXYZ(q.x(), q.y(), q.z()), 1, index, squared) < 1)
            continue;
          const double d2 = static_cast<double>(squared[0]);
          weighted += piece * d2;
          area += piece;
          if (d2 > far_squared)
            far_area += piece;
          result.max = std::max(result.max, std::sqrt(d2));
          ++result.points;
        }
  }
  if (!(area > 0.0)) {
    result.rms = result.max = result.far_area_fraction = std::numeric_limits<double>::quiet_NaN();
    return result;
  }
  result.rms = std::sqrt(weighted / area);
  result.far_area_fraction = far_area / area;
  return result;
}

} // namespace apps
} // namespace sgc
} // namespace pcl
