/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "organized_fast_mesh.h"

#include <pcl/surface/organized_fast_mesh.h>
#include <pcl/surface/simplification_remove_unused_vertices.h>

namespace pcl {
namespace sgc {
namespace apps {

const char* const kOrganizedFastMeshSetup =
    "pixel size 1, adaptive cut, shadowed faces left out, unused vertices removed";

pcl::PolygonMesh
organizedFastMesh(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud)
{
  pcl::OrganizedFastMesh<pcl::PointXYZ> ofm;
  ofm.setTrianglePixelSize(1);
  ofm.setTriangulationType(pcl::OrganizedFastMesh<pcl::PointXYZ>::TRIANGLE_ADAPTIVE_CUT);
  ofm.storeShadowedFaces(false);
  ofm.setInputCloud(cloud);
  pcl::PolygonMesh grid, mesh;
  ofm.reconstruct(grid);
  pcl::surface::SimplificationRemoveUnusedVertices().simplify(grid, mesh);
  return mesh;
}

} // namespace apps
} // namespace sgc
} // namespace pcl
