/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file mesh_writers.cpp
 * The mesh writers. PLY and OBJ are written here rather than with pcl::io::savePLYFileBinary
 * and pcl::io::saveOBJFile: those write x, y and z as float whatever the field type (a
 * FLOAT64 coordinate fails with "no XYZ data"), do not check their std::ofstream (a full
 * disk left a truncated file behind a success), and saveOBJFile writes the file name it is
 * given (the temporary sibling) into the header. VTK and STL go through VTK's writers, which
 * check the disk themselves, with the points given as double when the cloud has them. */
#include "mesh_files.h"
#include "io_detail.h"
#include "util/float_rounding.h"

#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/io/vtk_lib_io.h>

#include <vtkErrorCode.h>
#include <vtkPoints.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <set>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

namespace pcl {
namespace sgc {
namespace detail {

namespace {

/** A new file written through a buffer, every write(2) checked, then fsync'ed and closed
 * with their results checked too: the first failure is kept and reported by finish(). */
class CheckedFile {
public:
  explicit CheckedFile(const std::string& path)
  : fd_(::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666))
  {
    if (fd_ < 0)
      error_ = errno;
    buffer_.reserve(kBufferSize);
  }
  CheckedFile(const CheckedFile&) = delete;
  CheckedFile&
  operator=(const CheckedFile&) = delete;
  ~CheckedFile()
  {
    if (fd_ >= 0)
      ::close(fd_);
  }

  void
  write(const void* data, std::size_t size)
  {
    const char* bytes = static_cast<const char*>(data);
    buffer_.insert(buffer_.end(), bytes, bytes + size);
    if (buffer_.size() >= kBufferSize)
      flush();
  }

  void
  write(const std::string& text)
  {
    write(text.data(), text.size());
  }

  template <typename T>
  void
  writeValue(T value)
  {
    write(&value, sizeof(value));
  }

  /** Writes what is buffered, then fsync() and close(); false with the reason of the first
   * failure of any step. */
  bool
  finish(std::string& reason)
  {
    flush();
    if (fd_ >= 0 && error_ == 0 && ::fsync(fd_) != 0)
      error_ = errno;
    if (fd_ >= 0 && ::close(fd_) != 0 && error_ == 0)
      error_ = errno;
    fd_ = -1;
    if (error_ != 0)
      reason = std::strerror(error_);
    return error_ == 0;
  }

private:
  static constexpr std::size_t kBufferSize = std::size_t{1} << 20;

  void
  flush()
  {
    std::size_t done = 0;
    while (fd_ >= 0 && error_ == 0 && done < buffer_.size()) {
      const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
      if (n < 0 && errno == EINTR)
        continue;
      if (n <= 0)
        error_ = n < 0 ? errno : ENOSPC;
      else
        done += static_cast<std::size_t>(n);
    }
    buffer_.clear();
  }

  int fd_;
  int error_ = 0;
  std::vector<char> buffer_;
};

/** fsync() of a file written by someone else (VTK's writers). */
bool
syncFile(const std::string& path, std::string& reason)
{
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    reason = std::strerror(errno);
    if (fd >= 0)
      ::close(fd);
    return false;
  }
  ::close(fd);
  return true;
}

bool
hostIsLittleEndian()
{
  const std::uint16_t probe = 1;
  std::uint8_t first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

const char*
plyTypeName(std::uint8_t datatype)
{
  switch (datatype) {
  case pcl::PCLPointField::INT8:
    return "char";
  case pcl::PCLPointField::UINT8:
    return "uchar";
  case pcl::PCLPointField::INT16:
    return "short";
  case pcl::PCLPointField::UINT16:
    return "ushort";
  case pcl::PCLPointField::INT32:
    return "int";
  case pcl::PCLPointField::UINT32:
    return "uint";
  case pcl::PCLPointField::FLOAT32:
    return "float";
  case pcl::PCLPointField::FLOAT64:
    return "double";
  default:
    return nullptr;
  }
}

bool
isCoordinate(const std::string& name)
{
  return name == "x" || name == "y" || name == "z";
}

/** PCL's packed colour: rgb or rgba in a 32-bit word (any other size is written as a
 * plain field). */
bool
isColor(const pcl::PCLPointField& field)
{
  return (field.name == "rgb" || field.name == "rgba") && pcl::getFieldSize(field.datatype) == 4;
}

/** One vertex property of the PLY file: a coordinate, a colour (3 or 4 uchar properties)
 * or the raw bytes of any other single-valued field. */
struct PlyColumn {
  const pcl::PCLPointField* field;
  int coordinate; ///< 0, 1, 2 for x, y, z; -1 otherwise
};

/** The columns in field order, with the header lines that declare them. Fields PLY cannot
 * carry (several values, an unknown datatype, a name given twice) are left out with a
 * warning, as PCL's writer does with fields it does not know. */
std::vector<PlyColumn>
plyColumns(const pcl::PCLPointCloud2& cloud, std::uint8_t coordinates, std::string& header)
{
  std::vector<PlyColumn> columns;
  std::set<std::string> declared;
  const char* const coordinate_type = plyTypeName(coordinates);
  for (const pcl::PCLPointField& field : cloud.fields) {
    std::string name = field.name;
    if (name == "normal_x" || name == "normal_y" || name == "normal_z")
      name = "n" + name.substr(7);
    const char* type = plyTypeName(field.datatype);
    const bool blank = name.empty() || name.find_first_of(" \t\r\n") != std::string::npos;
    if (name == "_" || blank || type == nullptr || field.count > 1 ||
        std::uint64_t{field.offset} + pcl::getFieldSize(field.datatype) > cloud.point_step ||
        !declared.insert(isColor(field) ? std::string("red") : name).second) {
      PCL_WARN("[pcl::sgc::savePolygonMesh] field '%s' is not written to the PLY file\n",
               field.name.c_str());
      continue;
    }
    if (isCoordinate(name)) {
      columns.push_back({&field, name[0] - 'x'});
      header += std::string("property ") + coordinate_type + " " + name + "\n";
    }
    else if (isColor(field)) {
      columns.push_back({&field, -1});
      header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
      if (name == "rgba")
        header += "property uchar alpha\n";
    }
    else {
      columns.push_back({&field, -1});
      header += std::string("property ") + type + " " + name + "\n";
    }
  }
  return columns;
}

void
writePlyColumn(CheckedFile& file,
               const PlyColumn& column,
               const std::uint8_t* point,
               const Eigen::Vector3d& xyz,
               std::uint8_t coordinates)
{
  const pcl::PCLPointField& field = *column.field;
  if (column.coordinate >= 0) {
    if (coordinates == pcl::PCLPointField::FLOAT64)
      file.writeValue(xyz[column.coordinate]);
    else
      file.writeValue(static_cast<float>(xyz[column.coordinate]));
  }
  else if (isColor(field)) {
    // pcl::RGB packs the colour as 0xAARRGGBB in a 32-bit word (float or uint32).
    std::uint32_t packed = 0;
    std::memcpy(&packed, point + field.offset, sizeof(packed));
    const std::uint8_t rgba[4] = {static_cast<std::uint8_t>(packed >> 16),
                                  static_cast<std::uint8_t>(packed >> 8),
                                  static_cast<std::uint8_t>(packed),
                                  static_cast<std::uint8_t>(packed >> 24)};
    file.write(rgba, field.name == "rgba" ? 4 : 3);
  }
  else {
    file.write(point + field.offset, pcl::getFieldSize(field.datatype));
  }
}

/** The largest polygon, which decides the PLY list's count type. */
std::size_t
largestPolygon(const pcl::PolygonMesh& mesh)
{
  std::size_t largest = 0;
  for (const pcl::Vertices& polygon : mesh.polygons)
    largest = std::max(largest, polygon.vertices.size());
  return largest;
}

/** printf into a std::string for one short line. */
template <typename... Args>
std::string
line(const char* format, Args... args)
{
  char text[160];
  const int n = std::snprintf(text, sizeof(text), format, args...);
  return std::string(text, static_cast<std::size_t>(std::max(0, n)));
}

bool
hasNormals(const pcl::PCLPointCloud2& cloud)
{
  int found = 0;
  for (const pcl::PCLPointField& field : cloud.fields)
    found += field.name == "normal_x" || field.name == "normal_y" || field.name == "normal_z";
  return found == 3;
}

/** The mesh as VTK data (PCL's conversion: polygons, normals, colours), the points double
 * when the cloud's coordinates are; false if x, y or z is missing. */
bool
toVtkPolyData(const pcl::PolygonMesh& mesh, vtkSmartPointer<vtkPolyData>& poly_data)
{
  Points xyz;
  if (!extractXyz(mesh.cloud, xyz))
    return false;
  bool all_float = true;
  for (const pcl::PCLPointField& field : mesh.cloud.fields)
    all_float = all_float && (!isCoordinate(field.name) ||
                              field.datatype == pcl::PCLPointField::FLOAT32);
  if (all_float) {
    pcl::io::mesh2vtk(mesh, poly_data);
    return true;
  }
  // mesh2vtk reads x, y and z as float whatever their type: give it float copies, then put
  // the double points in when the cloud has them.
  pcl::PolygonMesh float_mesh;
  float_mesh.cloud = withCoordinates(mesh.cloud, xyz, pcl::PCLPointField::FLOAT32);
  float_mesh.polygons = mesh.polygons;
  pcl::io::mesh2vtk(float_mesh, poly_data);
  if (coordinateDatatype(mesh.cloud) != pcl::PCLPointField::FLOAT64)
    return true;
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(xyz.size()));
  for (std::size_t i = 0; i < xyz.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), xyz[i].data());
  poly_data->SetPoints(points);
  return true;
}

/** Runs a VTK writer already given its input and file name, then syncs the file. */
template <typename Writer>
bool
runVtkWriter(Writer& writer, const std::string& path, std::string& reason)
{
  writer.SetFileTypeToBinary();
  if (writer.Write() == 0 || writer.GetErrorCode() != 0) {
    reason = std::string("VTK's writer failed (") +
             vtkErrorCode::GetStringFromErrorCode(writer.GetErrorCode()) + ")";
    return false;
  }
  return syncFile(path, reason);
}

} // namespace

std::uint8_t
coordinateDatatype(const pcl::PCLPointCloud2& cloud)
{
  for (const pcl::PCLPointField& field : cloud.fields)
    if (isCoordinate(field.name) && field.datatype == pcl::PCLPointField::FLOAT64)
      return pcl::PCLPointField::FLOAT64;
  return pcl::PCLPointField::FLOAT32;
}

bool
writePlyMesh(const std::string& path, const pcl::PolygonMesh& mesh, std::string& reason)
{
  const pcl::PCLPointCloud2& cloud = mesh.cloud;
  Points xyz;
  if (!extractXyz(cloud, xyz)) {
    reason = "the mesh cloud has no x, y and z fields";
    return false;
  }
  const std::uint8_t coordinates = coordinateDatatype(cloud);
  const bool short_lists = largestPolygon(mesh) <= 255;
  std::string header = "ply\nformat ";
  header += hostIsLittleEndian() ? "binary_little_endian 1.0\n" : "binary_big_endian 1.0\n";
  header += "comment pcl_sgc generated\n";
  header += "element vertex " + std::to_string(xyz.size()) + "\n";
  const std::vector<PlyColumn> columns = plyColumns(cloud, coordinates, header);
  header += "element face " + std::to_string(mesh.polygons.size()) + "\n";
  header += short_lists ? "property list uchar int vertex_indices\n"
                        : "property list uint int vertex_indices\n";
  header += "end_header\n";

  CheckedFile file(path);
  file.write(header);
  for (std::size_t i = 0; i < xyz.size(); ++i) {
    const std::uint8_t* point = cloud.data.data() + i * cloud.point_step;
    for (const PlyColumn& column : columns)
      writePlyColumn(file, column, point, xyz[i], coordinates);
  }
  for (const pcl::Vertices& polygon : mesh.polygons) {
    if (short_lists)
      file.writeValue(static_cast<std::uint8_t>(polygon.vertices.size()));
    else
      file.writeValue(static_cast<std::uint32_t>(polygon.vertices.size()));
    for (const auto index : polygon.vertices)
      file.writeValue(static_cast<std::int32_t>(index));
  }
  return file.finish(reason);
}

bool
writeObjMesh(const std::string& path, const pcl::PolygonMesh& mesh, std::string& reason)
{
  Points xyz, normals;
  if (!extractXyz(mesh.cloud, xyz)) {
    reason = "the mesh cloud has no x, y and z fields";
    return false;
  }
  const char* const normal_names[3] = {"normal_x", "normal_y", "normal_z"};
  const bool with_normals = hasNormals(mesh.cloud) &&
                            extractTriples(mesh.cloud, normal_names, normals);
  // 9 significant digits give a float back exactly, 17 a double.
  const bool double_coordinates = coordinateDatatype(mesh.cloud) == pcl::PCLPointField::FLOAT64;
  CheckedFile file(path);
  file.write(line("# OBJ written by pcl_sgc: %zu vertices, %zu faces\n",
                  xyz.size(),
                  mesh.polygons.size()));
  for (const Eigen::Vector3d& p : xyz)
    if (double_coordinates)
      file.write(line("v %.17g %.17g %.17g\n", p.x(), p.y(), p.z()));
    else
      file.write(line("v %.9g %.9g %.9g\n",
                      static_cast<double>(static_cast<float>(p.x())),
                      static_cast<double>(static_cast<float>(p.y())),
                      static_cast<double>(static_cast<float>(p.z()))));
  if (with_normals)
    for (const Eigen::Vector3d& n : normals)
      file.write(line("vn %.9g %.9g %.9g\n",
                      static_cast<double>(static_cast<float>(n.x())),
                      static_cast<double>(static_cast<float>(n.y())),
                      static_cast<double>(static_cast<float>(n.z()))));
  for (const pcl::Vertices& polygon : mesh.polygons) {
    if (polygon.vertices.empty())
      continue;
    std::string face = "f";
    for (const auto index : polygon.vertices) {
      const unsigned long long one_based = static_cast<unsigned long long>(index) + 1;
      face += with_normals ? line(" %llu//%llu", one_based, one_based) : line(" %llu", one_based);
    }
    file.write(face + "\n");
  }
  return file.finish(reason);
}

bool
writeVtkMesh(const std::string& path, const pcl::PolygonMesh& mesh, std::string& reason)
{
  vtkSmartPointer<vtkPolyData> poly_data;
  if (!toVtkPolyData(mesh, poly_data)) {
    reason = "the mesh cloud has no x, y and z fields";
    return false;
  }
  auto writer = vtkSmartPointer<vtkPolyDataWriter>::New();
  writer->SetInputData(poly_data);
  writer->SetFileName(path.c_str());
  return runVtkWriter(*writer, path, reason);
}

bool
writeStlMesh(const std::string& path, const pcl::PolygonMesh& mesh, std::string& reason)
{
  vtkSmartPointer<vtkPolyData> poly_data;
  if (!toVtkPolyData(mesh, poly_data)) {
    reason = "the mesh cloud has no x, y and z fields";
    return false;
  }
  if (coordinateDatatype(mesh.cloud) == pcl::PCLPointField::FLOAT64) {
    Points xyz;
    extractXyz(mesh.cloud, xyz);
    for (const Eigen::Vector3d& p : xyz)
      if (roundedToFloat(p) != p) {
        PCL_WARN("[pcl::sgc::savePolygonMesh] STL stores float32 coordinates: the double "
                 "coordinates of the mesh lose precision (.ply, .vtk and .obj keep them)\n");
        break;
      }
  }
  auto writer = vtkSmartPointer<vtkSTLWriter>::New();
  writer->SetInputData(poly_data);
  writer->SetFileName(path.c_str());
  return runVtkWriter(*writer, path, reason);
}

} // namespace detail
} // namespace sgc
} // namespace pcl
