/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/depth_image.h>
#include <pcl_sgc/types.h>
#include <pcl/PCLPointCloud2.h>
#include <pcl/PolygonMesh.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

/** \file point_io.h
 * Loading point clouds and meshes, saving meshes atomically. Every function reports failure
 * by returning false and setting a one-line, human-readable error (starting with the path);
 * it never throws and never prints. File formats are chosen by the extension, compared
 * case-insensitively. */

namespace pcl {
namespace sgc {

/** \brief The extension of the file name of path in lower case, with its dot (".ply"), or
 * empty when the name has none: what the functions below choose the file format by. */
std::string
lowerCaseExtension(const std::string& path);

/** \brief Load a point cloud, its fields as the file gives them (any PCL scalar type).
 *  - .pcd: ascii, binary or binary_compressed;
 *  - .ply: the vertex element only (faces of a mesh PLY are ignored);
 *  - .xyz / .txt: the first three whitespace- or comma-separated numbers of each line;
 *  - .pts (Leica): lines of x y z, x y z intensity, x y z r g b or x y z intensity r g b
 *    (as many columns on every line as on the first), a line holding one integer (the
 *    point count before each scan) skipped.
 *  In text files blank lines and lines starting with '#' are skipped, and so is a first line
 *  whose first word is not a number (a header such as "x y z" or "//X Y Z"); a line with
 *  too few numbers is an error naming its (1-based) line number. Text clouds are loaded as
 *  FLOAT64 fields x, y, z (the file's precision), plus FLOAT32 intensity and rgb (PCL's
 *  packed colour) from a .pts file that has them.
 * Fails on a missing or empty file, an unknown extension, a reader failure, a header
 * promising more data than the file holds, zero points, a missing x, y or z field, an x,
 * y or z with a COUNT other than 1, or a field name given twice.
 * \param[in] path file to read
 * \param[out] cloud the loaded cloud (unspecified on failure)
 * \param[out] error the reason on failure
 * \return true on success */
bool
loadPointCloud(const std::string& path, pcl::PCLPointCloud2& cloud, std::string& error);

/** \brief loadPointCloud(), also giving the sensor's position: a PCD's VIEWPOINT
 * translation (which PCLPointCloud2 cannot hold), the origin for the other formats. */
bool
loadPointCloud(const std::string& path,
               pcl::PCLPointCloud2& cloud,
               Eigen::Vector3d& sensor_origin,
               std::string& error);

/** \brief Load the x, y, z coordinates of a point cloud as doubles (see loadPointCloud()),
 * skipping points with a NaN or infinite coordinate. Fails also when the cloud has no x, y
 * or z field or no finite point. Text files are parsed directly in double precision. */
bool
loadPoints(const std::string& path, Points& points, std::string& error);

/** \brief What readPointsSubsampled() saw of every point of a file, whether kept or not. */
struct PointFileStatistics {
  std::uint64_t points = 0;        ///< point records read
  std::uint64_t finite_points = 0; ///< of which with finite x, y and z
  Eigen::AlignedBox3d bounds;      ///< of the finite points (empty when there is none)
  /** \brief False when the file could not be read in one pass and was loaded whole
   * (loadPoints()) and subsampled after: a binary_compressed PCD, a PLY whose vertex
   * element follows an element with a list property. */
  bool streamed = true;
};

/** \brief Called while a file is read with the fraction of its bytes read so far, in
 * [0, 1], 1 last; returning false stops the reading. */
using ReadProgressCallback = std::function<bool(double fraction)>;

/** \brief The x, y, z of a point cloud file (the formats of loadPointCloud()) as doubles,
 * read in one pass without holding more than max_samples points: of more finite points
 * than that, a uniform random subsample of max_samples (ReservoirSampler of
 * sample_budget.h with seed; the same seed keeps the same points), in the order the sampler
 * leaves them; else every finite point in file order, exactly as loadPoints() gives them.
 * Non-finite points are skipped. statistics counts every point of the file.
 * Checks what loadPoints() checks (declared sizes, truncated bodies, fields) and fails as it
 * does, with a one-line error; also when progress returns false ("reading cancelled").
 * \param[in] max_samples 0 keeps every finite point
 * \param[in] progress may be empty */
bool
readPointsSubsampled(const std::string& path,
                     std::uint64_t max_samples,
                     std::uint64_t seed,
                     Points& points,
                     PointFileStatistics& statistics,
                     std::string& error,
                     const ReadProgressCallback& progress = {});

/** \brief readPointsSubsampled() keeping every field: of more finite points than
 * max_samples, the same uniform random subsample (same seed, same points, same order), each
 * kept point with its whole record (colour, intensity, normals, ...), as an unorganized
 * cloud of the file's fields (as loadPointCloud() gives them); else every finite point in
 * file order. A binary PCD is read in one pass holding only the kept records; other files
 * are loaded whole (loadPointCloud()) and then subsampled (statistics.streamed false). */
bool
readCloudSubsampled(const std::string& path,
                    std::uint64_t max_samples,
                    std::uint64_t seed,
                    pcl::PCLPointCloud2& cloud,
                    PointFileStatistics& statistics,
                    std::string& error,
                    const ReadProgressCallback& progress = {});

/** \brief What the header of a point cloud file declares, read without its body. */
struct PointFileHeader {
  std::uint64_t points = 0; ///< 0 for text formats (they have no header)
  std::uint32_t height = 1; ///< above 1: organized
  std::vector<std::string> fields; ///< the names of the point fields (PLY: vertex properties)
  Eigen::Vector3d sensor_origin = Eigen::Vector3d::Zero(); ///< a PCD's VIEWPOINT translation
};

/** \brief The header of a PCD or PLY file (after the size checks of loadPointCloud()); for
 * .xyz and .txt fields x, y, z and no count, for .pts no field (its columns are only known
 * from its first point line). \return false with the reason on a bad header. */
bool
readPointFileHeader(const std::string& path, PointFileHeader& header, std::string& error);

/** \brief An organized point cloud file (a PCD or PLY whose height is above 1) as a
 * depth image, non-finite points kept in place, with the sensor origin of a PCD's
 * VIEWPOINT (its rotation is not read: the image is taken as seen along +z).
 * \return false with the reason in error when the file cannot be loaded or is not
 * organized (then organized is false). */
bool
loadDepthImage(const std::string& path, DepthImage& image, bool& organized, std::string& error);

/** \brief The x, y, z of every point of cloud (as loadPointCloud() gives it) as doubles,
 * whatever the scalar type of each field, non-finite points included. \return false when x,
 * y or z is missing or does not lie inside the point records. */
bool
getPoints(const pcl::PCLPointCloud2& cloud, Points& points);

/** \brief The values of the field called name of every point of cloud, converted to double
 * from whatever PCL scalar type it has (its first element when its COUNT is above 1).
 * \return false when the cloud has no such field or it does not lie inside the records. */
bool
getFieldValues(const pcl::PCLPointCloud2& cloud,
               const std::string& name,
               std::vector<double>& values);

/** \brief Load a polygon mesh from .ply (PCL's PLY reader), .vtk (VTK's legacy reader),
 * .obj (v, vn and f lines) or .stl.
 * x, y and z come as FLOAT64 fields when the file holds double coordinates (PLY
 * `property double`, VTK `double` points, OBJ numbers with more digits than a float keeps),
 * else as FLOAT32. Fails on a missing or empty file, an unknown extension, a header that
 * declares more data than the file holds (PLY elements or obj_info grid, VTK counts), a
 * binary STL shorter than its triangle count says, a reader failure, no vertex or a polygon
 * with a vertex index out of range. */
bool
loadPolygonMesh(const std::string& path, pcl::PolygonMesh& mesh, std::string& error);

/** \brief Convert a polygon mesh to a TriangleMesh: x, y, z (of any datatype, read as
 * double; and normal_x/y/z when all three are present) from the cloud, polygons with more
 * than three vertices fan-triangulated around their first vertex, polygons with fewer than
 * three vertices skipped.
 * Fails when x, y or z is missing, a vertex has a NaN or infinite coordinate or a polygon
 * index is out of range. */
bool
toTriangleMesh(const pcl::PolygonMesh& polygon_mesh, TriangleMesh& mesh, std::string& error);

/** \brief loadPolygonMesh() then toTriangleMesh(): a mesh file as a TriangleMesh. */
bool
loadTriangleMesh(const std::string& path, TriangleMesh& mesh, std::string& error);

/** \brief Save a polygon mesh as .ply (binary), .vtk (legacy binary), .obj or .stl (binary).
 * x, y and z are written in the datatype of the mesh cloud's fields: FLOAT64 as PLY
 * `property double`, VTK `double` points and OBJ numbers of 17 significant digits, anything
 * else as float (9 digits in OBJ); STL holds float only (a PCL_WARN says when double
 * coordinates lose precision). PLY also keeps normal_x/y/z (as nx, ny, nz), rgb / rgba (as
 * red, green, blue [, alpha]) and every other single-valued field; OBJ the normals; VTK the
 * normals and colours.
 * The mesh is written to a temporary file in the destination directory, every write
 * checked and the file synced to the disk, then renamed into place, so a failure (a full
 * disk included) leaves neither a partial file nor a changed destination. Fails on an
 * unknown extension, a missing or unwritable directory, a mesh without vertices, a polygon
 * with a vertex index out of range or a write failure. */
bool
savePolygonMesh(const std::string& path, const pcl::PolygonMesh& mesh, std::string& error);

/** \brief Convert a TriangleMesh to a polygon mesh with FLOAT32 fields x, y, z, plus
 * normal_x, normal_y, normal_z when mesh.normals has one normal per vertex. */
pcl::PolygonMesh
toPolygonMesh(const TriangleMesh& mesh);

/** \brief toPolygonMesh() with x, y, z of coordinate_datatype: pcl::PCLPointField::FLOAT64
 * keeps the double coordinates of mesh (savePolygonMesh() then writes them as double), any
 * other value gives FLOAT32. The normals stay FLOAT32. */
pcl::PolygonMesh
toPolygonMesh(const TriangleMesh& mesh, std::uint8_t coordinate_datatype);

} // namespace sgc
} // namespace pcl
