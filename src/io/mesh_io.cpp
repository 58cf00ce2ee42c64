/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_sgc/point_io.h>
#include "io_detail.h"
#include <pcl/console/print.h>
#include "mesh_files.h"
#include <pcl/io/ply_io.h>
#include <pcl/io/vtk_lib_io.h>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

namespace pcl {
namespace sgc {

using namespace detail; // the helpers of io_detail.h

namespace {

namespace fs = std::filesystem;

bool
isMeshExtension(const std::string& extension)
{
  return extension == ".ply" || extension == ".vtk" || extension == ".obj" || extension == ".stl";
}

/** vtkSTLReader (behind PCL's STL loader) quietly returns the triangles before the end of a
 * truncated binary STL: a binary file shorter than the triangle count in its header says is
 * rejected first. ASCII files (starting with "solid") and files too short for a header are
 * left to the reader, which reports those. */
bool
checkStlSize(const std::string& path, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  char header[84] = {};
  in.read(header, sizeof(header));
  if (in.gcount() < static_cast<std::streamsize>(sizeof(header)) ||
      std::string(header, 5) == "solid")
    return true;
  std::uint64_t triangles = 0;
  for (int k = 0; k < 4; ++k)
    triangles |= static_cast<std::uint64_t>(static_cast<unsigned char>(header[80 + k])) << (8 * k);
  std::error_code status;
  const std::uintmax_t size = fs::file_size(path, status);
  if (!status && size < 84 + 50 * triangles)
    return fail(error,
                path,
                "truncated binary STL (the header announces " + std::to_string(triangles) +
                    " triangles, the file holds " + std::to_string((size - 84) / 50) + ")");
  return true;
}

/** Reads a mesh file whose extension isMeshExtension(); the header guards run first (the
 * readers must not see a file whose header promises more than it holds). */
bool
readPolygonMesh(const std::string& path,
                const std::string& extension,
                pcl::PolygonMesh& mesh,
                std::string& error)
{
  std::string reason;
  if (extension == ".ply") {
    if (!checkPlyDeclaredSize(path, error))
      return false;
    if (!checkPlyGridSize(path, reason))
      return fail(error, path, reason);
    if (!guardedRead([&] { return pcl::io::loadPLYFile(path, mesh) >= 0; }))
      return fail(error, path, "mesh reader failed");
    return true;
  }
  if (extension == ".stl") {
    if (!checkStlSize(path, error))
      return false;
    if (!guardedRead([&] { return pcl::io::loadPolygonFileSTL(path, mesh) >= 0; }))
      return fail(error, path, "mesh reader failed");
    return true;
  }
  const bool read =
      extension == ".obj"
          ? guardedRead([&] { return readObjMesh(path, mesh, reason); })
          : checkVtkDeclaredSize(path, reason) &&
                guardedRead([&] { return readVtkMesh(path, mesh, reason); });
  return read || fail(error, path, reason.empty() ? "mesh reader failed" : reason);
}

bool
writePolygonMesh(const std::string& path,
                 const std::string& extension,
                 const pcl::PolygonMesh& mesh,
                 std::string& reason)
{
  if (extension == ".ply")
    return writePlyMesh(path, mesh, reason);
  if (extension == ".obj")
    return writeObjMesh(path, mesh, reason);
  if (extension == ".vtk")
    return writeVtkMesh(path, mesh, reason);
  return writeStlMesh(path, mesh, reason);
}

/** The index of the first polygon with a vertex index out of range, or -1. */
long long
firstBadPolygon(const pcl::PolygonMesh& mesh)
{
  const std::uint64_t vertex_count = pointCount(mesh.cloud);
  for (std::size_t i = 0; i < mesh.polygons.size(); ++i)
    for (const auto index : mesh.polygons[i].vertices)
      if (index < 0 || static_cast<std::uint64_t>(index) >= vertex_count)
        return static_cast<long long>(i);
  return -1;
}

/** Makes a rename in directory durable; file systems that cannot sync a directory are
 * not an error (the file itself was synced before the rename). */
void
syncDirectory(const fs::path& directory)
{
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

/** A hidden, unique sibling of path with the same extension. */
fs::path
temporarySibling(const fs::path& path)
{
  static std::atomic<unsigned> counter{0};
  std::random_device entropy;
  const std::string tag = std::to_string(entropy()) + "-" + std::to_string(counter.fetch_add(1));
  return path.parent_path() /
         ("." + path.stem().string() + ".tmp-" + tag + path.extension().string());
}

/** Appends the fan triangulation of one polygon; false if an index is out of range. */
bool
appendFan(const pcl::Vertices& polygon, std::size_t vertex_count, std::vector<Triangle>& triangles)
{
  for (const auto index : polygon.vertices)
    if (static_cast<std::size_t>(index) >= vertex_count)
      return false;
  for (std::size_t k = 1; k + 1 < polygon.vertices.size(); ++k)
    triangles.push_back({static_cast<std::uint32_t>(polygon.vertices[0]),
                         static_cast<std::uint32_t>(polygon.vertices[k]),
                         static_cast<std::uint32_t>(polygon.vertices[k + 1])});
  return true;
}

} // namespace

bool
loadPolygonMesh(const std::string& path, pcl::PolygonMesh& mesh, std::string& error)
{
  if (!checkReadableFile(path, error))
    return false;
  const std::string extension = lowerCaseExtension(path);
  if (!isMeshExtension(extension))
    return fail(error,
                path,
                "unknown mesh extension '" + extension + "' (expected .ply, .vtk, .obj or .stl)");
  mesh = pcl::PolygonMesh();
  if (!readPolygonMesh(path, extension, mesh, error))
    return false;
  if (pointCount(mesh.cloud) == 0)
    return fail(error, path, "the mesh has no vertices");
  if (!checkCloudSize(path, mesh.cloud, error))
    return false;
  const long long bad = firstBadPolygon(mesh);
  if (bad >= 0)
    return fail(error,
                path,
                "polygon " + std::to_string(bad) + " has a vertex index out of range (" +
                    std::to_string(pointCount(mesh.cloud)) + " vertices)");
  return true;
}

bool
toTriangleMesh(const pcl::PolygonMesh& polygon_mesh, TriangleMesh& mesh, std::string& error)
{
  error.clear();
  const pcl::PCLPointCloud2& cloud = polygon_mesh.cloud;
  if (cloud.data.size() < pointCount(cloud) * cloud.point_step) {
    error = "polygon mesh: the cloud data is shorter than width * height * point_step";
    return false;
  }
  TriangleMesh result;
  if (!extractXyz(cloud, result.vertices)) {
    error = "polygon mesh: the cloud has no x, y and z fields";
    return false;
  }
  for (std::size_t i = 0; i < result.vertices.size(); ++i)
    if (!result.vertices[i].allFinite()) {
      error = "polygon mesh: vertex " + std::to_string(i) + " has a non-finite coordinate";
      return false;
    }
  const char* const normal_names[3] = {"normal_x", "normal_y", "normal_z"};
  if (!extractTriples(cloud, normal_names, result.normals))
    result.normals.clear();
  std::size_t skipped = 0;
  for (std::size_t i = 0; i < polygon_mesh.polygons.size(); ++i) {
    const pcl::Vertices& polygon = polygon_mesh.polygons[i];
    if (polygon.vertices.size() < 3) {
      ++skipped;
      continue;
    }
    if (!appendFan(polygon, result.vertices.size(), result.triangles)) {
      error = "polygon mesh: polygon " + std::to_string(i) + " has a vertex index out of range";
      return false;
    }
  }
  if (skipped > 0)
    PCL_WARN("[pcl::sgc::toTriangleMesh] skipped %zu polygon(s) with fewer than 3 vertices\n",
             skipped);
  mesh = std::move(result);
  return true;
}

bool
loadTriangleMesh(const std::string& path, TriangleMesh& mesh, std::string& error)
{
  pcl::PolygonMesh polygon_mesh;
  if (!loadPolygonMesh(path, polygon_mesh, error))
    return false;
  std::string reason;
  return toTriangleMesh(polygon_mesh, mesh, reason) || fail(error, path, reason);
}

bool
savePolygonMesh(const std::string& path, const pcl::PolygonMesh& mesh, std::string& error)
{
  const std::string extension = lowerCaseExtension(path);
  if (!isMeshExtension(extension))
    return fail(error,
                path,
                "unknown mesh extension '" + extension + "' (expected .ply, .vtk, .obj or .stl)");
  if (pointCount(mesh.cloud) == 0)
    return fail(error, path, "refusing to write a mesh without vertices");
  const fs::path destination = fs::absolute(fs::path(path));
  std::error_code ec;
  if (!fs::is_directory(destination.parent_path(), ec))
    return fail(error, path, "the directory does not exist");
  if (fs::is_directory(destination, ec))
    return fail(error, path, "the destination is a directory");

  const long long bad = firstBadPolygon(mesh);
  if (bad >= 0)
    return fail(error,
                path,
                "refusing to write polygon " + std::to_string(bad) +
                    ", which has a vertex index out of range");

  const fs::path temporary = temporarySibling(destination);
  std::string reason;
  const bool written = writePolygonMesh(temporary.string(), extension, mesh, reason);
  if (!written || !fs::is_regular_file(temporary, ec) || fs::file_size(temporary, ec) == 0) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    return fail(error,
                path,
                "cannot write the file" + (reason.empty() ? std::string() : ": " + reason));
  }
  fs::rename(temporary, destination, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    return fail(error, path, "cannot move the temporary file into place: " + ec.message());
  }
  syncDirectory(destination.parent_path());
  return true;
}

pcl::PolygonMesh
toPolygonMesh(const TriangleMesh& mesh)
{
  return toPolygonMesh(mesh, pcl::PCLPointField::FLOAT32);
}

pcl::PolygonMesh
toPolygonMesh(const TriangleMesh& mesh, std::uint8_t coordinate_datatype)
{
  pcl::PolygonMesh result;
  const bool has_normals = mesh.normals.size() == mesh.vertices.size() && !mesh.vertices.empty();
  result.cloud = floatCloud(mesh.vertices, has_normals ? &mesh.normals : nullptr);
  if (coordinate_datatype == pcl::PCLPointField::FLOAT64)
    result.cloud = withCoordinates(result.cloud, mesh.vertices, coordinate_datatype);
  result.polygons.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) {
    pcl::Vertices polygon;
    polygon.vertices.assign(t.begin(), t.end());
    result.polygons.push_back(polygon);
  }
  return result;
}

} // namespace sgc
} // namespace pcl
