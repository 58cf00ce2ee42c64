/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/types.h>
#include <pcl/PCLPointCloud2.h>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

/** \file vtk_mesh.h
 * A mesh loaded by the library's guarded loaders (pcl_sgc/point_io.h) as VTK data, for tools
 * that hand meshes to VTK: VTK's own readers never see the file. */

namespace pcl {
namespace sgc {
namespace apps {

/** The vertices (as float points, like VTK's mesh readers give them) and triangles of mesh,
 * whose vertex indices must be in range (as pcl::sgc::toTriangleMesh() guarantees). */
vtkSmartPointer<vtkPolyData>
toPolyData(const TriangleMesh& mesh);

/** Sets the point scalars of poly_data ("Colors", three unsigned chars per point) from the
 * rgba or rgb field of cloud (PCL's readers load PLY red/green/blue into these), one point
 * per cloud point; false, poly_data unchanged, when the cloud has neither field or another
 * number of points. */
bool
addVertexColors(const pcl::PCLPointCloud2& cloud, vtkPolyData& poly_data);

} // namespace apps
} // namespace sgc
} // namespace pcl
