/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file mesh_readers.cpp
 * The mesh readers that are not PCL's own, and the header guards run before PCL's and VTK's
 * readers. OBJ is read here rather than with pcl::io::loadOBJFile, which reads coordinates
 * as float, takes a face index of 1e20 for a valid one and opens the material files the OBJ
 * names; a mesh needs only v, vn and f. */
#include "mesh_files.h"
#include "io_detail.h"

#include <pcl/common/io.h>
#include <pcl/io/vtk_lib_io.h>

#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace pcl {
namespace sgc {
namespace detail {

namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kHuge = std::uint64_t{1} << 62;

/** The words of line (separated by blanks, tabs and carriage returns) into words. */
void
splitWords(const std::string& line, std::vector<std::string>& words)
{
  words.clear();
  std::size_t start = 0;
  while (true) {
    start = line.find_first_not_of(" \t\r", start);
    if (start == std::string::npos)
      return;
    const std::size_t end = line.find_first_of(" \t\r", start);
    words.emplace_back(line, start, end == std::string::npos ? std::string::npos : end - start);
    if (end == std::string::npos)
      return;
    start = end;
  }
}

/** The whole of text as a finite or infinite number (strtod's syntax). */
bool
parseNumber(const std::string& text, double& value)
{
  if (text.empty())
    return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

/** Whether the float nearest to the number in token keeps every significant digit the token
 * gives ("0.1" yes, "0.1000000000" or "4200000.25" no). */
bool
floatHolds(const std::string& token)
{
  int digits = 0;
  bool leading = true;
  for (const char c : token) {
    if (c == 'e' || c == 'E')
      break;
    if (!std::isdigit(static_cast<unsigned char>(c)))
      continue;
    leading = leading && c == '0';
    digits += leading ? 0 : 1;
  }
  const double value = std::strtod(token.c_str(), nullptr);
  if (digits == 0 || !std::isfinite(value))
    return true;
  char text[40];
  std::snprintf(text,
                sizeof(text),
                "%.*g",
                std::min(digits, 17),
                static_cast<double>(std::strtof(token.c_str(), nullptr)));
  return std::strtod(text, nullptr) == value;
}

/** An OBJ face corner ("7", "7/2", "7//3", "-1/2/3"): the 0-based vertex index, negative
 * ones counted back from the vertices so far; false if it is no index or out of int32. */
bool
parseCorner(const std::string& corner, std::size_t vertices_so_far, std::int64_t& index)
{
  const std::string text = corner.substr(0, corner.find('/'));
  if (text.empty() || text.size() > 12)
    return false;
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (errno != 0 || end != text.c_str() + text.size() || value == 0 || value > INT_MAX ||
      value < -static_cast<long long>(INT_MAX))
    return false;
  index = value > 0 ? value - 1 : static_cast<std::int64_t>(vertices_so_far) + value;
  return true;
}

/** An FLOAT32 or FLOAT64 cloud of x, y, z (and the normals when given). */
pcl::PCLPointCloud2
objCloud(const Points& vertices, const Points* normals, std::uint8_t datatype)
{
  pcl::PCLPointCloud2 cloud = floatCloud(vertices, normals);
  return datatype == pcl::PCLPointField::FLOAT64 ? withCoordinates(cloud, vertices, datatype)
                                                 : cloud;
}

/** The leading integer of a header token as VTK's reader reads it (a negative number
 * counts as huge, no digits as 0), saturating. */
std::uint64_t
declaredCount(const std::string& token)
{
  std::size_t i = token.size() > 0 && (token[0] == '+' || token[0] == '-') ? 1 : 0;
  if (i == 1 && token[0] == '-')
    return kHuge;
  std::uint64_t value = 0;
  for (; i < token.size() && std::isdigit(static_cast<unsigned char>(token[i])); ++i)
    value = std::min(kHuge, value * 10 + static_cast<std::uint64_t>(token[i] - '0'));
  return value;
}

std::uint64_t
product(std::uint64_t a, std::uint64_t b)
{
  return (a != 0 && b > kHuge / a) ? kHuge : std::min(a * b, kHuge);
}

bool
isVtkType(const std::string& word)
{
  static const char* const types[] = {"bit", "unsigned_char", "char", "unsigned_short",
                                      "short", "unsigned_int", "int", "unsigned_long",
                                      "long", "float", "double", "vtkIdType",
                                      "vtktypeint64", "vtktypeuint64", "string",
                                      "utf8_string", "variant"};
  return std::find(std::begin(types), std::end(types), word) != std::end(types);
}

/** How many values the header line tokens declares (0 for a line that declares none);
 * tuples is the count of the last POINT_DATA or CELL_DATA. */
std::uint64_t
vtkDeclaredValues(const std::vector<std::string>& tokens, std::uint64_t& tuples)
{
  const auto count = [&tokens](std::size_t k) {
    return k < tokens.size() ? declaredCount(tokens[k]) : 0;
  };
  const std::string& key = tokens[0];
  if (key == "POINTS")
    return product(count(1), 3);
  if (key == "VERTICES" || key == "LINES" || key == "POLYGONS" || key == "TRIANGLE_STRIPS")
    return std::max(count(1), count(2));
  if (key == "POINT_DATA" || key == "CELL_DATA") {
    tuples = count(1);
    return tuples;
  }
  if (key == "NORMALS" || key == "VECTORS")
    return product(tuples, 3);
  if (key == "TENSORS")
    return product(tuples, 9);
  if (key == "SCALARS")
    return product(tuples, std::max<std::uint64_t>(count(3), 1));
  if (key == "COLOR_SCALARS" || key == "TEXTURE_COORDINATES")
    return product(tuples, count(2));
  if (key == "LOOKUP_TABLE")
    return product(count(2), 4);
  if (key == "FIELD")
    return count(2);
  // An array of a FIELD: NAME COMPONENTS TUPLES TYPE.
  if (tokens.size() == 4 && isVtkType(tokens[3]))
    return product(count(1), count(2));
  return 0;
}

} // namespace

pcl::PCLPointCloud2
withCoordinates(const pcl::PCLPointCloud2& cloud,
                const Points& coordinates,
                std::uint8_t datatype)
{
  pcl::PCLPointCloud2 result;
  result.header = cloud.header;
  result.is_bigendian = cloud.is_bigendian;
  result.is_dense = cloud.is_dense;
  const std::uint32_t size = pcl::getFieldSize(datatype);
  for (const char* name : {"x", "y", "z"})
    result.fields.push_back(
        scalarField(name, static_cast<std::uint32_t>(result.fields.size()) * size, datatype));
  std::uint32_t step = 3 * size;
  std::vector<const pcl::PCLPointField*> kept;
  for (const pcl::PCLPointField& field : cloud.fields) {
    if (field.name == "x" || field.name == "y" || field.name == "z")
      continue;
    pcl::PCLPointField copy = field;
    copy.offset = step;
    result.fields.push_back(copy);
    kept.push_back(&field);
    step += pcl::getFieldSize(field.datatype) * std::max(field.count, 1u);
  }
  result.point_step = step;
  const bool same_shape = pointCount(cloud) == coordinates.size();
  result.width = same_shape ? cloud.width : static_cast<std::uint32_t>(coordinates.size());
  result.height = same_shape ? cloud.height : 1;
  result.row_step = result.point_step * result.width;
  result.data.assign(std::size_t{result.point_step} * coordinates.size(), 0);
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    std::uint8_t* out = result.data.data() + i * result.point_step;
    for (int k = 0; k < 3; ++k) {
      if (datatype == pcl::PCLPointField::FLOAT64)
        std::memcpy(out + k * size, &coordinates[i][k], size);
      else {
        const float value = static_cast<float>(coordinates[i][k]);
        std::memcpy(out + k * size, &value, size);
      }
    }
    const std::size_t source = i * cloud.point_step;
    for (std::size_t f = 0; f < kept.size(); ++f) {
      const pcl::PCLPointField& from = *kept[f];
      const std::size_t bytes = pcl::getFieldSize(from.datatype) * std::max(from.count, 1u);
      if (same_shape && source + from.offset + bytes <= cloud.data.size())
        std::memcpy(out + result.fields[3 + f].offset, &cloud.data[source + from.offset], bytes);
    }
  }
  return result;
}

/** False when an OBJ face corner ("v/vt/vn" or "v//vn") names a normal other than the
 * normal of its own vertex number: the normals are then per corner, not per vertex. */
bool
cornerNormalIsVertexNormal(const std::string& corner, std::int64_t vertex, std::size_t normals)
{
  const std::size_t first = corner.find('/');
  const std::size_t second = first == std::string::npos ? first : corner.find('/', first + 1);
  if (second == std::string::npos || second + 1 >= corner.size())
    return true;
  const std::int64_t n = std::strtoll(corner.c_str() + second + 1, nullptr, 10);
  const std::int64_t normal = n > 0 ? n - 1 : static_cast<std::int64_t>(normals) + n;
  return normal == vertex;
}

bool
readObjMesh(const std::string& path, pcl::PolygonMesh& mesh, std::string& reason)
{
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    reason = "cannot open";
    return false;
  }
  Points vertices, normals;
  std::vector<pcl::Vertices> polygons;
  bool float_holds = true;
  bool vertex_normals = true; // every face corner uses the normal of its vertex's number
  std::string text;
  std::vector<std::string> tokens;
  for (std::size_t number = 1; std::getline(in, text); ++number) {
    splitWords(text, tokens);
    if (tokens.empty() || (tokens[0] != "v" && tokens[0] != "vn" && tokens[0] != "f"))
      continue;
    const std::string key = tokens[0];
    tokens.erase(tokens.begin());
    const std::string where = "line " + std::to_string(number) + ": ";
    if (key == "f") {
      pcl::Vertices polygon;
      for (const std::string& corner : tokens) {
        std::int64_t index = 0;
        if (!parseCorner(corner, vertices.size(), index) || index < 0) {
          reason = where + "invalid vertex index '" + corner + "'";
          return false;
        }
        polygon.vertices.push_back(static_cast<pcl::index_t>(index));
        vertex_normals = vertex_normals && cornerNormalIsVertexNormal(corner, index, normals.size());
      }
      polygons.push_back(polygon);
      continue;
    }
    Eigen::Vector3d p;
    if (tokens.size() < 3 || !parseNumber(tokens[0], p.x()) || !parseNumber(tokens[1], p.y()) ||
        !parseNumber(tokens[2], p.z())) {
      reason = where + "expected three numbers after '" + key + "'";
      return false;
    }
    if (key == "vn") {
      normals.push_back(p);
      continue;
    }
    vertices.push_back(p);
    for (int k = 0; k < 3 && float_holds; ++k)
      float_holds = floatHolds(tokens[static_cast<std::size_t>(k)]);
  }
  if (in.bad()) {
    reason = "read error";
    return false;
  }
  // Normals per corner (f 1//3 ...) have no place in a per-vertex cloud: left out.
  const bool with_normals =
      !normals.empty() && normals.size() == vertices.size() && vertex_normals;
  mesh.cloud = objCloud(vertices,
                        with_normals ? &normals : nullptr,
                        float_holds ? pcl::PCLPointField::FLOAT32 : pcl::PCLPointField::FLOAT64);
  mesh.polygons = std::move(polygons);
  return true;
}

bool
readVtkMesh(const std::string& path, pcl::PolygonMesh& mesh, std::string& reason)
{
  auto reader = vtkSmartPointer<vtkPolyDataReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> poly_data = reader->GetOutput();
  if (poly_data == nullptr || reader->GetErrorCode() != 0) {
    reason = "VTK's reader failed";
    return false;
  }
  pcl::io::vtk2mesh(poly_data, mesh);
  vtkPoints* points = poly_data->GetPoints();
  if (points == nullptr || points->GetDataType() != VTK_DOUBLE)
    return true;
  Points xyz(static_cast<std::size_t>(points->GetNumberOfPoints()));
  for (std::size_t i = 0; i < xyz.size(); ++i)
    points->GetPoint(static_cast<vtkIdType>(i), xyz[i].data());
  mesh.cloud = withCoordinates(mesh.cloud, xyz, pcl::PCLPointField::FLOAT64);
  return true;
}

bool
checkVtkDeclaredSize(const std::string& path, std::string& reason)
{
  std::error_code ec;
  const std::uint64_t file_size = fs::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  std::uint64_t tuples = 0;
  // Lines are read into a fixed buffer: binary data between the keywords can be a "line" of
  // any length, which is skipped.
  char buffer[512];
  for (std::size_t number = 1; in; ++number) {
    in.getline(buffer, sizeof(buffer));
    if (in.fail() && !in.eof() && !in.bad()) {
      in.clear();
      in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
      continue;
    }
    std::istringstream words(buffer);
    std::vector<std::string> tokens;
    for (std::string word; tokens.size() < 5 && words >> word;)
      tokens.push_back(word);
    if (tokens.empty())
      continue;
    const std::uint64_t values = vtkDeclaredValues(tokens, tuples);
    if (values > file_size) {
      reason = "VTK header line " + std::to_string(number) + " ('" + tokens[0] +
               " ...') declares " + std::to_string(values) + " values, more than the " +
               std::to_string(file_size) + " bytes of the file";
      return false;
    }
  }
  return true;
}

bool
checkPlyGridSize(const std::string& path, std::string& reason)
{
  std::error_code ec;
  const std::uint64_t file_size = fs::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  // PCL's reader, line by line: "element vertex N" sets the cloud to N x 1 unless both
  // sides are set already, obj_info num_cols / num_rows set one side (with atoi(), i.e.
  // strtol cut to int as glibc does it, into the uint32 width and height).
  std::uint64_t width = 0, height = 0, widest = 0, tallest = 0;
  std::string text;
  for (std::size_t lines = 0; lines < 10000 && std::getline(in, text); ++lines) {
    std::replace(text.begin(), text.end(), '\t', ' ');
    std::istringstream words(text);
    std::string key, name, value;
    words >> key >> name >> value;
    if (key == "end_header")
      break;
    const auto number = static_cast<std::uint32_t>(
        static_cast<int>(std::strtol(value.c_str(), nullptr, 10)));
    if (key == "element" && name == "vertex" && (width == 0 || height == 0)) {
      width = declaredCount(value);
      height = 1;
    }
    else if (key == "obj_info" && name == "num_cols" && !value.empty())
      width = number;
    else if (key == "obj_info" && name == "num_rows" && !value.empty())
      height = number;
    // PCL skips obj_info lines without a value, and a later line may set the other side:
    // the largest grid any order of the lines could give must fit.
    widest = std::max(widest, width);
    tallest = std::max(tallest, height);
  }
  if (product(widest, tallest) > file_size) {
    width = widest;
    height = tallest;
    reason = "PLY header (obj_info, vertex element) declares a grid of " +
             std::to_string(width) + " x " + std::to_string(height) + " points, more than the " +
             std::to_string(file_size) + " bytes of the file";
    return false;
  }
  return true;
}

} // namespace detail
} // namespace sgc
} // namespace pcl
