/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/types.h>
#include <pcl/PCLPointCloud2.h>
#include <pcl/PolygonMesh.h>

#include <cstdint>
#include <string>

/** \file mesh_files.h
 * The format-specific halves of the mesh files of pcl_sgc::io (mesh_io.cpp chooses by the
 * extension): the writers (mesh_writers.cpp), which write x, y and z in the datatype of the
 * mesh cloud and check every byte on its way to the disk, and the readers and header guards
 * (mesh_readers.cpp). Not installed. Every function returns false with a reason (without
 * the path) on failure. */

namespace pcl {
namespace sgc {
namespace detail {

/** The datatype x, y and z are written in: FLOAT64 when one of them is FLOAT64, else
 * FLOAT32. */
std::uint8_t
coordinateDatatype(const pcl::PCLPointCloud2& cloud);

/** cloud with x, y and z replaced by fields of the given datatype (FLOAT32 or FLOAT64)
 * holding coordinates (one per point), first in each point; the other fields keep their
 * values, order, datatype and count. */
pcl::PCLPointCloud2
withCoordinates(const pcl::PCLPointCloud2& cloud,
                const Points& coordinates,
                std::uint8_t datatype);

/** Binary little-endian PLY: x, y, z as float or double, normal_* as nx, ny, nz, rgb / rgba
 * as red, green, blue [, alpha] uchar, every other single-valued field under its own name
 * and type; faces as a list of int. */
bool
writePlyMesh(const std::string& path, const pcl::PolygonMesh& mesh, std::string& reason);

/** OBJ: v (9 significant digits for float coordinates, 17 for double), vn when the cloud
 * has normal_x/y/z, f (with //normal when it has). */
bool
writeObjMesh(const std::string& path, const pcl::PolygonMesh& mesh, std::string& reason);

/** Legacy binary VTK through VTK's writer, the points float or double. */
bool
writeVtkMesh(const std::string& path, const pcl::PolygonMesh& mesh, std::string& reason);

/** Binary STL through VTK's writer (float32 by format). */
bool
writeStlMesh(const std::string& path, const pcl::PolygonMesh& mesh, std::string& reason);

/** OBJ: v, vn and f lines (f with i, i/t, i//n or i/t/n, negative indices relative);
 * other lines are ignored. x, y, z are FLOAT32 when a float holds every digit of every
 * coordinate in the file, else FLOAT64; normal_x/y/z when there is one vn per v. */
bool
readObjMesh(const std::string& path, pcl::PolygonMesh& mesh, std::string& reason);

/** Legacy VTK through VTK's reader; x, y, z are FLOAT64 when the file's points are
 * double. */
bool
readVtkMesh(const std::string& path, pcl::PolygonMesh& mesh, std::string& reason);

/** Before VTK's legacy reader (which allocates what POINTS, POLYGONS, POINT_DATA, FIELD
 * arrays ... declare): no declaration may ask for more values than the file has bytes. */
bool
checkVtkDeclaredSize(const std::string& path, std::string& reason);

/** Before PCL's PLY reader, which sizes the vertex buffer by the grid that the vertex
 * element and obj_info num_cols / num_rows set (in header order): that grid must not have
 * more cells than the file has bytes. */
bool
checkPlyGridSize(const std::string& path, std::string& reason);

} // namespace detail
} // namespace sgc
} // namespace pcl
