/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace pcl {
namespace sgc {
namespace apps {

/** The set-up pcl_sgc_compare and pcl_sgc_benchmark run pcl::OrganizedFastMesh with, as a
 * text for reports. */
extern const char* const kOrganizedFastMeshSetup;

/** pcl::OrganizedFastMesh on an organized cloud: triangles between neighbouring pixels with
 * PCL's adaptive cut, shadowed faces (seen edge-on from the sensor, PCL's default angle
 * tolerance) left out, then the vertices no triangle uses (invalid and shadowed pixels)
 * removed with pcl::surface::SimplificationRemoveUnusedVertices. Needs neither normals nor
 * parameters. */
pcl::PolygonMesh
organizedFastMesh(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud);

} // namespace apps
} // namespace sgc
} // namespace pcl
