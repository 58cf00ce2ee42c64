/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/types.h>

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

} // namespace apps
} // namespace sgc
} // namespace pcl
