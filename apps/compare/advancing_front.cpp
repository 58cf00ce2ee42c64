/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "compare/advancing_front.h"

#include <pcl/conversions.h>

#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cstddef>
#include <exception>
#include <iterator>
#include <vector>

namespace pcl {
namespace sgc {
namespace apps {

bool
advancingFrontMesh(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                   const AdvancingFrontOptions& options,
                   pcl::PolygonMesh& mesh,
                   std::string& error)
{
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  std::vector<Point> points;
  points.reserve(cloud.size());
  for (const pcl::PointXYZ& p : cloud.points)
    points.emplace_back(p.x, p.y, p.z);
  std::vector<std::array<std::size_t, 3>> triangles;
  try {
    CGAL::advancing_front_surface_reconstruction(points.begin(),
                                                 points.end(),
                                                 std::back_inserter(triangles),
                                                 options.radius_ratio_bound,
                                                 options.beta);
  }
  catch (const std::exception& e) {
    error = std::string("CGAL's advancing front failed: ") + e.what();
    return false;
  }
  if (triangles.empty()) {
    error = "CGAL's advancing front made no triangle";
    return false;
  }
  pcl::toPCLPointCloud2(cloud, mesh.cloud);
  mesh.polygons.clear();
  mesh.polygons.reserve(triangles.size());
  for (const std::array<std::size_t, 3>& t : triangles) {
    pcl::Vertices face;
    face.vertices = {static_cast<pcl::index_t>(t[0]),
                     static_cast<pcl::index_t>(t[1]),
                     static_cast<pcl::index_t>(t[2])};
    mesh.polygons.push_back(face);
  }
  return true;
}

} // namespace apps
} // namespace sgc
} // namespace pcl
