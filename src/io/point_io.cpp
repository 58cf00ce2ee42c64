/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_sgc/point_io.h>
#include "io_detail.h"
#include "mesh_files.h"
#include <pcl_sgc/sample_budget.h>
#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace pcl {
namespace sgc {

namespace fs = std::filesystem;

std::string
lowerCaseExtension(const std::string& path)
{
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) {
    return static_cast<char>(std::tolower(c));
  });
  return extension;
}

namespace detail {

bool
fail(std::string& error, const std::string& path, const std::string& reason)
{
  error = path + ": " + reason;
  return false;
}

bool
checkReadableFile(const std::string& path, std::string& error)
{
  std::error_code ec;
  if (!fs::exists(path, ec))
    return fail(error, path, "no such file");
  if (!fs::is_regular_file(path, ec))
    return fail(error, path, "not a regular file");
  if (fs::file_size(path, ec) == 0 || ec)
    return fail(error, path, "empty file");
  return true;
}

bool
checkCloudSize(const std::string& path, const pcl::PCLPointCloud2& cloud, std::string& error)
{
  if (pointCount(cloud) == 0)
    return fail(error, path, "no points");
  const std::uint64_t expected = pointCount(cloud) * cloud.point_step;
  if (cloud.data.size() < expected)
    return fail(error,
                path,
                "header promises " + std::to_string(pointCount(cloud)) + " points (" +
                    std::to_string(expected) + " bytes) but only " +
                    std::to_string(cloud.data.size()) + " bytes were read");
  return true;
}

} // namespace detail

using namespace detail; // the helpers of io_detail.h

namespace {

/** The leading integer of a header token as PCL would read it into an unsigned field: a
 * negative number counts as huge (it would wrap), no digits as 0. Saturates at 2^62. */
std::uint64_t
headerNumber(const std::string& token)
{
  constexpr std::uint64_t kHuge = std::uint64_t{1} << 62;
  std::size_t i = 0;
  if (i < token.size() && (token[i] == '+' || token[i] == '-')) {
    if (token[i] == '-')
      return kHuge;
    ++i;
  }
  std::uint64_t value = 0;
  for (; i < token.size() && std::isdigit(static_cast<unsigned char>(token[i])); ++i) {
    value = value * 10 + static_cast<std::uint64_t>(token[i] - '0');
    if (value >= kHuge)
      return kHuge;
  }
  return value;
}

/** a * b, saturating at 2^62. */
std::uint64_t
saturatingProduct(std::uint64_t a, std::uint64_t b)
{
  constexpr std::uint64_t kHuge = std::uint64_t{1} << 62;
  if (a != 0 && b > kHuge / a)
    return kHuge;
  return std::min(a * b, kHuge);
}

bool
startsWith(const std::string& word, const char* prefix)
{
  return word.compare(0, std::strlen(prefix), prefix) == 0;
}

bool
startsWith(const std::string& word, const std::string& prefix)
{
  return word.compare(0, prefix.size(), prefix) == 0;
}

/** The first lines of a file (its header), at most 10000 lines and 1 MiB, ending after the
 * first line whose first word is end_word (or, with prefix_end, starts with it);
 * header_bytes is the offset just past it. */
std::vector<std::vector<std::string>>
headerLines(const std::string& path,
            const std::string& end_word,
            bool prefix_end,
            std::uint64_t& header_bytes,
            bool& found_end)
{
  std::vector<std::vector<std::string>> lines;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  header_bytes = 0;
  found_end = false;
  while (lines.size() < 10000 && header_bytes < (1u << 20) && std::getline(in, line)) {
    header_bytes += line.size() + 1;
    std::replace(line.begin(), line.end(), '\t', ' ');
    std::replace(line.begin(), line.end(), '\r', ' ');
    std::istringstream words(line);
    std::vector<std::string> tokens;
    for (std::string word; words >> word;)
      tokens.push_back(word);
    lines.push_back(tokens);
    const bool end =
        !tokens.empty() && (prefix_end ? startsWith(tokens[0], end_word) : tokens[0] == end_word);
    if (end) {
      found_end = true;
      break;
    }
  }
  return lines;
}

/** Before PCL parses a PCD header (it recognises keywords and the DATA kind by their
 * prefix, as done here, and allocates the whole point buffer from WIDTH, HEIGHT and POINTS,
 * so a few hundred bytes could make it allocate and clear gigabytes): the declared points
 * must fit in the file, at one byte per value for ascii, at their full size for binary, at
 * a compression ratio of at most 128 for binary_compressed. */
bool
checkPcdDeclaredSize(const std::string& path, std::string& error)
{
  std::uint64_t header_bytes = 0;
  bool found_data = false;
  const auto lines = headerLines(path, "DATA", true, header_bytes, found_data);
  std::uint64_t width = 0, height = 1, points = 0;
  std::vector<std::uint64_t> sizes, counts;
  std::vector<std::string> types;
  std::size_t fields = 0;
  std::string data = "ascii";
  for (const auto& tokens : lines) {
    if (tokens.empty())
      continue;
    const std::string& key = tokens[0];
    const std::string value = tokens.size() > 1 ? tokens[1] : std::string();
    if (startsWith(key, "WIDTH"))
      width = std::max(width, headerNumber(value));
    else if (startsWith(key, "HEIGHT"))
      height = std::max(height, headerNumber(value));
    else if (startsWith(key, "POINTS"))
      points = std::max(points, headerNumber(value));
    else if (startsWith(key, "FIELDS") || startsWith(key, "COLUMNS"))
      fields = std::max(fields, tokens.size() - 1);
    else if (startsWith(key, "SIZE"))
      for (std::size_t i = 1; i < tokens.size(); ++i)
        sizes.push_back(headerNumber(tokens[i]));
    else if (startsWith(key, "COUNT"))
      for (std::size_t i = 1; i < tokens.size(); ++i)
        counts.push_back(headerNumber(tokens[i]));
    else if (startsWith(key, "TYPE"))
      types.assign(tokens.begin() + 1, tokens.end());
    else if (startsWith(key, "DATA"))
      data = value;
  }
  // PCL lays the fields out by SIZE and COUNT but writes and reads each value at the size
  // its TYPE implies: a SIZE that disagrees with the TYPE (or is 0) makes its ASCII and
  // binary readers run past the end of the point buffer. Only consistent layouts pass.
  if (sizes.empty() || types.empty())
    return fail(error, path, "PCD header: SIZE and TYPE must both be given");
  if (sizes.size() != types.size() || (fields != 0 && sizes.size() != fields) ||
      (!counts.empty() && counts.size() != sizes.size()))
    return fail(error, path, "PCD header: FIELDS, SIZE, TYPE and COUNT differ in length");
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const std::uint64_t size = sizes[i];
    const char type =
        types[i].size() == 1
            ? static_cast<char>(std::toupper(static_cast<unsigned char>(types[i][0])))
            : '?';
    const bool integer = (type == 'I' || type == 'U') &&
                         (size == 1 || size == 2 || size == 4 || size == 8);
    const bool floating = type == 'F' && (size == 4 || size == 8);
    if (!integer && !floating)
      return fail(error,
                  path,
                  "PCD header: field " + std::to_string(i + 1) + " has SIZE " +
                      std::to_string(size) + " and TYPE '" + types[i] +
                      "', which do not go together");
    if (!counts.empty() && counts[i] == 0)
      return fail(error,
                  path,
                  "PCD header: field " + std::to_string(i + 1) + " has COUNT 0");
  }
  fields = std::max({fields, sizes.size(), counts.size(), std::size_t{1}});
  std::uint64_t values_per_point = 0, bytes_per_point = 0;
  for (std::size_t i = 0; i < fields; ++i) {
    const std::uint64_t count = i < counts.size() ? counts[i] : 1;
    const std::uint64_t size = i < sizes.size() ? std::max<std::uint64_t>(sizes[i], 1) : 1;
    values_per_point = std::min(values_per_point + count, std::uint64_t{1} << 62);
    bytes_per_point = std::min(bytes_per_point + saturatingProduct(size, count),
                               std::uint64_t{1} << 62);
  }
  const std::uint64_t declared = std::max(saturatingProduct(width, height), points);
  std::error_code ec;
  const std::uint64_t file_size = fs::file_size(path, ec);
  const std::uint64_t body = file_size > header_bytes ? file_size - header_bytes : 0;
  const std::uint64_t values = saturatingProduct(declared, values_per_point);
  const std::uint64_t bytes = saturatingProduct(declared, bytes_per_point);
  bool fits = true;
  if (startsWith(data, "binary_compressed"))
    fits = bytes <= saturatingProduct(body, 128);
  else if (startsWith(data, "binary"))
    fits = bytes <= body;
  else
    fits = values <= body && bytes <= saturatingProduct(body, 8);
  if (!fits)
    return fail(error,
                path,
                "header promises " + std::to_string(declared) + " points (" +
                    std::to_string(bytes) + " bytes) but the file holds only " +
                    std::to_string(body) + " bytes of data");
  return true;
}

/** Bytes of one PLY scalar type (1 for an unknown name). */
std::uint64_t
plyTypeSize(const std::string& type)
{
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16")
    return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" ||
      type == "uint32" || type == "float32")
    return 4;
  if (type == "double" || type == "float64")
    return 8;
  return 1;
}

/** For binary and binary_compressed PCD files: the file is long enough for what the header
 * promises (PCL reads these through a memory map and must not run past the end). */
bool
checkPcdBodySize(const std::string& path, std::string& error)
{
  if (!checkPcdDeclaredSize(path, error))
    return false;
  pcl::PCDReader reader;
  pcl::PCLPointCloud2 header;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0, data_type = 0;
  unsigned int data_index = 0;
  if (!guardedRead([&] {
        return reader.readHeader(
                   path, header, origin, orientation, version, data_type, data_index) >= 0;
      }))
    return fail(error, path, "invalid PCD header");
  if (header.fields.empty() || pointCount(header) == 0 || header.point_step == 0)
    return fail(error, path, "PCD header declares no fields or no points");
  std::error_code ec;
  const std::uint64_t file_size = fs::file_size(path, ec);
  const std::uint64_t promised = pointCount(header) * header.point_step;
  if (data_type == 1 && file_size < data_index + promised)
    return fail(error,
                path,
                "header promises " + std::to_string(pointCount(header)) + " points (" +
                    std::to_string(promised) + " bytes) but the file holds only " +
                    std::to_string(file_size - std::min<std::uint64_t>(file_size, data_index)) +
                    " bytes of data");
  if (data_type == 2) {
    std::ifstream in(path, std::ios::binary);
    std::uint32_t sizes[2] = {0, 0};
    in.seekg(data_index);
    in.read(reinterpret_cast<char*>(sizes), sizeof(sizes));
    if (!in || file_size < data_index + sizeof(sizes) + sizes[0])
      return fail(error, path, "compressed PCD data is truncated");
    if (sizes[1] != promised)
      return fail(error,
                  path,
                  "header promises " + std::to_string(pointCount(header)) +
                      " points but the compressed block holds " + std::to_string(sizes[1]) +
                      " bytes");
  }
  return true;
}

bool
loadPcd(const std::string& path,
        pcl::PCLPointCloud2& cloud,
        Eigen::Vector3d& sensor_origin,
        std::string& error)
{
  if (!checkPcdBodySize(path, error))
    return false;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  if (!guardedRead([&] { return pcl::io::loadPCDFile(path, cloud, origin, orientation) >= 0; }))
    return fail(error, path, "PCD reader failed");
  sensor_origin = origin.head<3>().cast<double>();
  if (!sensor_origin.allFinite())
    sensor_origin.setZero();
  return true;
}

bool
loadPly(const std::string& path, pcl::PCLPointCloud2& cloud, std::string& error)
{
  std::string reason;
  if (!checkPlyDeclaredSize(path, error))
    return false;
  if (!checkPlyGridSize(path, reason))
    return fail(error, path, reason);
  pcl::PLYReader reader;
  if (!guardedRead([&] { return reader.read(path, cloud) >= 0; }))
    return fail(error, path, "PLY reader failed");
  return true;
}

/** The whole token is a number (strtod reads it to its end). */
bool
parseNumber(const std::string& token, double& value)
{
  char* end = nullptr;
  value = std::strtod(token.c_str(), &end);
  return end != token.c_str() && *end == '\0';
}

/** The words of a text line; commas count as blanks. */
std::vector<std::string>
textTokens(std::string line)
{
  std::replace(line.begin(), line.end(), ',', ' ');
  std::istringstream words(line);
  std::vector<std::string> tokens;
  for (std::string word; words >> word;)
    tokens.push_back(word);
  return tokens;
}

bool
isBlankOrComment(const std::string& line)
{
  const auto first = line.find_first_not_of(" \t\r\n");
  return first == std::string::npos || line[first] == '#';
}

/** A text cloud: coordinates, and the intensity and packed colour (0xRRGGBB) columns of a
 * .pts file when it has them (else empty). */
struct TextCloud {
  Points xyz;
  std::vector<float> intensity;
  std::vector<std::uint32_t> rgb;
};

/** The columns of a .pts line beyond x, y, z: 4 = intensity, 6 = r g b, 7 = intensity r g b
 * (Leica's order); any other count is an error. */
bool
ptsColumnsValid(std::size_t columns)
{
  return columns == 3 || columns == 4 || columns == 6 || columns == 7;
}

std::uint32_t
packRgb(const double* rgb)
{
  std::uint32_t packed = 0;
  for (int k = 0; k < 3; ++k)
    packed = (packed << 8) | static_cast<std::uint32_t>(std::clamp(std::lround(rgb[k]), 0L, 255L));
  return packed;
}

/** Called with the numbers of each point line of a text cloud and how many there are
 * (columns); returning false stops the reading. */
using TextPointVisitor = std::function<bool(const double* values, std::size_t columns)>;

/** Reads the point lines of a text cloud. Blank lines and lines starting with '#' are
 * skipped, and so is the first other line when its first word is not a number (a header
 * such as "x y z" or "//X Y Z"). .xyz/.txt: the first three numbers of each line. .pts (pts
 * true): a line holding a single integer is a point count (Leica PTS; one before each scan)
 * and skipped; the first point line sets the columns (see ptsColumnsValid()), which every
 * line must have. every_lines lines, position is called with the bytes read so far. */
bool
forEachTextPoint(const std::string& path,
                 bool pts,
                 const TextPointVisitor& visit,
                 const std::function<bool(std::uint64_t bytes)>& position,
                 std::string& error)
{
  constexpr std::size_t every_lines = 65536;
  std::ifstream in(path);
  if (!in)
    return fail(error, path, "cannot open");
  std::size_t columns = pts ? 0 : 3;
  bool header_possible = true;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (number % every_lines == 0 && position && !position(static_cast<std::uint64_t>(in.tellg())))
      return fail(error, path, "reading cancelled");
    if (isBlankOrComment(line))
      continue;
    const std::vector<std::string> tokens = textTokens(line);
    if (tokens.empty()) // only separators, e.g. ",,,"
      continue;
    double value[7];
    const bool first_is_number = parseNumber(tokens[0], value[0]);
    if (header_possible && !first_is_number) {
      header_possible = false;
      continue;
    }
    header_possible = false;
    if (pts && tokens.size() == 1 && first_is_number && value[0] == std::floor(value[0]))
      continue;
    if (columns == 0) {
      columns = tokens.size();
      if (!ptsColumnsValid(columns))
        return fail(error,
                    path,
                    "line " + std::to_string(number) + ": expected 3, 4, 6 or 7 numbers (x y z "
                    "[intensity] [r g b]), found " + std::to_string(columns) + " columns");
    }
    bool numbers = tokens.size() >= columns;
    for (std::size_t k = 0; numbers && k < columns; ++k)
      numbers = parseNumber(tokens[k], value[k]);
    if (!numbers)
      return fail(error,
                  path,
                  "line " + std::to_string(number) + ": expected " + std::to_string(columns) +
                      " numbers");
    if (!visit(value, columns))
      return fail(error, path, "reading cancelled");
  }
  if (in.bad())
    return fail(error, path, "read error");
  return true;
}

/** Reads a text cloud (see forEachTextPoint()). */
bool
readTextCloud(const std::string& path, bool pts, TextCloud& cloud, std::string& error)
{
  cloud = TextCloud();
  const auto visit = [&cloud](const double* value, std::size_t columns) {
    cloud.xyz.emplace_back(value[0], value[1], value[2]);
    if (columns == 4 || columns == 7)
      cloud.intensity.push_back(static_cast<float>(value[3]));
    if (columns >= 6)
      cloud.rgb.push_back(packRgb(value + columns - 3));
    return true;
  };
  if (!forEachTextPoint(path, pts, visit, {}, error))
    return false;
  if (cloud.xyz.empty())
    return fail(error, path, "no points");
  // PCLPointCloud2 counts its bytes in 32 bits (row_step): at most 32 bytes per point here.
  if (cloud.xyz.size() > std::numeric_limits<std::uint32_t>::max() / 32)
    return fail(error,
                path,
                std::to_string(cloud.xyz.size()) +
                    " points are more than a PCL point cloud can hold; split the file");
  return true;
}

bool
failUnknownExtension(std::string& error, const std::string& path, const std::string& extension)
{
  return fail(error,
              path,
              "unknown point cloud extension '" + extension +
                  "' (expected .pcd, .ply, .xyz, .txt or .pts)");
}

bool
isTextExtension(const std::string& extension)
{
  return extension == ".xyz" || extension == ".txt" || extension == ".pts";
}

/** A text cloud as an unorganized cloud: FLOAT64 x, y, z (the precision of the file), then
 * FLOAT32 intensity and rgb (PCL's packed colour) when the file has them. */
pcl::PCLPointCloud2
textToPclCloud(const TextCloud& text)
{
  pcl::PCLPointCloud2 cloud;
  std::uint32_t step = 0;
  for (const char* name : {"x", "y", "z"}) {
    cloud.fields.push_back(scalarField(name, step, pcl::PCLPointField::FLOAT64));
    step += 8;
  }
  const std::size_t intensity_offset = step;
  if (!text.intensity.empty()) {
    cloud.fields.push_back(scalarField("intensity", step, pcl::PCLPointField::FLOAT32));
    step += 4;
  }
  const std::size_t rgb_offset = step;
  if (!text.rgb.empty()) {
    cloud.fields.push_back(scalarField("rgb", step, pcl::PCLPointField::FLOAT32));
    step += 4;
  }
  cloud.height = 1;
  cloud.width = static_cast<std::uint32_t>(text.xyz.size());
  cloud.point_step = step;
  cloud.row_step = step * cloud.width;
  cloud.is_bigendian = false;
  cloud.is_dense = true;
  cloud.data.resize(std::size_t{step} * text.xyz.size());
  for (std::size_t i = 0; i < text.xyz.size(); ++i) {
    std::uint8_t* point = &cloud.data[i * step];
    std::memcpy(point, text.xyz[i].data(), 3 * sizeof(double));
    if (!text.intensity.empty())
      std::memcpy(point + intensity_offset, &text.intensity[i], sizeof(float));
    if (!text.rgb.empty())
      std::memcpy(point + rgb_offset, &text.rgb[i], sizeof(std::uint32_t));
    cloud.is_dense = cloud.is_dense && text.xyz[i].allFinite();
  }
  return cloud;
}

/** The cloud has x, y and z, each a single value of a known type, and no field name twice
 * (PCL's padding fields "_" aside): PCL's readers accept "FIELDS x x x" and "COUNT 3" on x,
 * which would give a cloud whose y and z are not what they say. */
bool
checkFields(const std::string& path, const pcl::PCLPointCloud2& cloud, std::string& error)
{
  for (std::size_t i = 0; i < cloud.fields.size(); ++i) {
    const std::string& name = cloud.fields[i].name;
    for (std::size_t j = 0; j < i && name != "_"; ++j)
      if (cloud.fields[j].name == name)
        return fail(error, path, "field '" + name + "' appears twice");
  }
  for (const char* name : {"x", "y", "z"}) {
    const auto field = std::find_if(cloud.fields.begin(),
                                    cloud.fields.end(),
                                    [name](const pcl::PCLPointField& f) { return f.name == name; });
    if (field == cloud.fields.end())
      return fail(error, path, std::string("no field '") + name + "' (x, y and z are needed)");
    if (field->count != 1)
      return fail(error,
                  path,
                  std::string("field '") + name + "' has COUNT " + std::to_string(field->count) +
                      "; a coordinate must be a single value");
    if (pcl::getFieldSize(field->datatype) == 0)
      return fail(error, path, std::string("field '") + name + "' has an unknown type");
  }
  return true;
}

/** Reads one scalar of any PCL datatype as double (NaN for an unknown datatype). */
double
readScalar(const std::uint8_t* data, std::uint8_t datatype)
{
  const auto read = [data](auto value) {
    std::memcpy(&value, data, sizeof(value));
    return static_cast<double>(value);
  };
  switch (datatype) {
  case pcl::PCLPointField::INT8:
    return read(std::int8_t{});
  case pcl::PCLPointField::UINT8:
    return read(std::uint8_t{});
  case pcl::PCLPointField::INT16:
    return read(std::int16_t{});
  case pcl::PCLPointField::UINT16:
    return read(std::uint16_t{});
  case pcl::PCLPointField::INT32:
    return read(std::int32_t{});
  case pcl::PCLPointField::UINT32:
    return read(std::uint32_t{});
  case pcl::PCLPointField::FLOAT32:
    return read(float{});
  case pcl::PCLPointField::FLOAT64:
    return read(double{});
  default:
    return std::nan("");
  }
}

const pcl::PCLPointField*
findField(const pcl::PCLPointCloud2& cloud, const std::string& name)
{
  for (const pcl::PCLPointField& field : cloud.fields)
    if (field.name == name && field.count >= 1)
      return &field;
  return nullptr;
}

void
removeNonFinite(Points& points)
{
  points.erase(std::remove_if(points.begin(),
                              points.end(),
                              [](const Eigen::Vector3d& p) { return !p.allFinite(); }),
               points.end());
}

} // namespace

namespace detail {

pcl::PCLPointField
scalarField(const std::string& name, std::uint32_t offset, std::uint8_t datatype)
{
  pcl::PCLPointField field;
  field.name = name;
  field.offset = offset;
  field.datatype = datatype;
  field.count = 1;
  return field;
}

bool
checkPlyDeclaredSize(const std::string& path, std::string& error)
{
  std::uint64_t header_bytes = 0;
  bool found_end = false;
  const auto lines = headerLines(path, "end_header", false, header_bytes, found_end);
  // PCL's PLY parser reads uninitialised memory on some files that are not PLY at all
  // (e.g. a single byte): only a file that starts with the magic line and has a complete
  // header is handed to it.
  if (lines.empty() || lines[0] != std::vector<std::string>{"ply"})
    return fail(error, path, "not a PLY file (the first line is not 'ply')");
  if (!found_end)
    return fail(error, path, "PLY header without end_header");
  bool binary = false;
  struct Element {
    std::uint64_t count = 0;
    std::uint64_t properties = 0;
    std::uint64_t bytes = 0;
    bool vertex = false;
  };
  std::vector<Element> elements;
  for (const auto& tokens : lines) {
    if (tokens.empty())
      continue;
    if (tokens[0] == "format" && tokens.size() > 1)
      binary = tokens[1].rfind("binary", 0) == 0;
    else if (tokens[0] == "element") {
      elements.emplace_back();
      elements.back().count = tokens.size() > 2 ? headerNumber(tokens[2]) : 0;
      elements.back().vertex = tokens.size() > 1 && tokens[1] == "vertex";
    }
    else if (tokens[0] == "property" && !elements.empty() && tokens.size() > 1) {
      Element& e = elements.back();
      // PCL's reader asserts (aborts) on malformed list contents in the vertex
      // element; a point cloud's vertices need none.
      if (e.vertex && tokens[1] == "list")
        return fail(error, path, "PLY vertex element with a list property is not supported");
      ++e.properties;
      e.bytes += plyTypeSize(tokens[1] == "list" && tokens.size() > 2 ? tokens[2] : tokens[1]);
    }
  }
  std::error_code ec;
  const std::uint64_t file_size = fs::file_size(path, ec);
  const std::uint64_t body = file_size > header_bytes ? file_size - header_bytes : 0;
  std::uint64_t needed = 0;
  for (const Element& e : elements) {
    const std::uint64_t per_instance = binary ? std::max<std::uint64_t>(e.bytes, 1)
                                              : std::max<std::uint64_t>(e.properties, 1);
    needed = std::min(needed + saturatingProduct(e.count, per_instance), std::uint64_t{1} << 62);
  }
  if (needed > body)
    return fail(error,
                path,
                "PLY header declares elements of at least " + std::to_string(needed) +
                    " bytes, more than the " + std::to_string(body) + " bytes of data");
  return true;
}

pcl::PCLPointCloud2
floatCloud(const Points& points, const Points* normals)
{
  pcl::PCLPointCloud2 cloud;
  const char* names[] = {"x", "y", "z", "normal_x", "normal_y", "normal_z"};
  const std::uint32_t field_count = normals ? 6 : 3;
  for (std::uint32_t i = 0; i < field_count; ++i)
    cloud.fields.push_back(scalarField(names[i], 4 * i, pcl::PCLPointField::FLOAT32));
  cloud.height = 1;
  cloud.width = static_cast<std::uint32_t>(points.size());
  cloud.point_step = 4 * field_count;
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.is_bigendian = false;
  cloud.is_dense = true;
  cloud.data.resize(std::size_t{cloud.point_step} * points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    float values[6];
    for (int k = 0; k < 3; ++k) {
      values[k] = static_cast<float>(points[i][k]);
      if (normals)
        values[3 + k] = static_cast<float>((*normals)[i][k]);
    }
    cloud.is_dense = cloud.is_dense && points[i].allFinite();
    std::memcpy(&cloud.data[i * cloud.point_step], values, cloud.point_step);
  }
  return cloud;
}

bool
extractTriples(const pcl::PCLPointCloud2& cloud, const char* const names[3], Points& triples)
{
  std::vector<double> values[3];
  for (int k = 0; k < 3; ++k)
    if (!getFieldValues(cloud, names[k], values[k]))
      return false;
  triples.resize(values[0].size());
  for (std::size_t i = 0; i < triples.size(); ++i)
    triples[i] = Eigen::Vector3d(values[0][i], values[1][i], values[2][i]);
  return true;
}

bool
extractXyz(const pcl::PCLPointCloud2& cloud, Points& points)
{
  const char* const names[3] = {"x", "y", "z"};
  return extractTriples(cloud, names, points);
}

} // namespace detail

bool
getPoints(const pcl::PCLPointCloud2& cloud, Points& points)
{
  return extractXyz(cloud, points);
}

bool
getFieldValues(const pcl::PCLPointCloud2& cloud,
               const std::string& name,
               std::vector<double>& values)
{
  const pcl::PCLPointField* field = findField(cloud, name);
  // The field must lie inside the point record, and the records inside the data (a reader
  // can produce a layout that promises otherwise from a malformed header).
  if (!field ||
      std::uint64_t{field->offset} + pcl::getFieldSize(field->datatype) > cloud.point_step)
    return false;
  const std::size_t n = static_cast<std::size_t>(pointCount(cloud));
  if (n != 0 && (cloud.point_step == 0 || cloud.data.size() < pointCount(cloud) * cloud.point_step))
    return false;
  values.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    values[i] = readScalar(&cloud.data[i * cloud.point_step + field->offset], field->datatype);
  return true;
}

bool
loadDepthImage(const std::string& path, DepthImage& image, bool& organized, std::string& error)
{
  organized = false;
  image = DepthImage();
  pcl::PCLPointCloud2 cloud;
  if (!loadPointCloud(path, cloud, image.sensor_origin, error))
    return false;
  if (cloud.height <= 1 || cloud.width <= 1) {
    error = path + " is not organized (height " + std::to_string(cloud.height) + ")";
    return false;
  }
  if (!getPoints(cloud, image.points)) {
    error = path + " has no x, y and z fields";
    return false;
  }
  organized = true;
  image.width = cloud.width;
  image.height = cloud.height;
  return true;
}

bool
loadPointCloud(const std::string& path, pcl::PCLPointCloud2& cloud, std::string& error)
{
  Eigen::Vector3d sensor_origin;
  return loadPointCloud(path, cloud, sensor_origin, error);
}

bool
loadPointCloud(const std::string& path,
               pcl::PCLPointCloud2& cloud,
               Eigen::Vector3d& sensor_origin,
               std::string& error)
{
  sensor_origin.setZero();
  if (!checkReadableFile(path, error))
    return false;
  const std::string extension = lowerCaseExtension(path);
  if (extension == ".pcd") {
    if (!loadPcd(path, cloud, sensor_origin, error))
      return false;
  }
  else if (extension == ".ply") {
    if (!loadPly(path, cloud, error))
      return false;
  }
  else if (isTextExtension(extension)) {
    TextCloud text;
    if (!readTextCloud(path, extension == ".pts", text, error))
      return false;
    cloud = textToPclCloud(text);
  }
  else {
    return failUnknownExtension(error, path, extension);
  }
  return checkCloudSize(path, cloud, error) && checkFields(path, cloud, error);
}

bool
loadPoints(const std::string& path, Points& points, std::string& error)
{
  const std::string extension = lowerCaseExtension(path);
  if (isTextExtension(extension)) {
    TextCloud text;
    if (!checkReadableFile(path, error) ||
        !readTextCloud(path, extension == ".pts", text, error))
      return false;
    points = std::move(text.xyz);
  }
  else {
    pcl::PCLPointCloud2 cloud;
    if (!loadPointCloud(path, cloud, error))
      return false;
    if (!extractXyz(cloud, points))
      return fail(error,
                  path,
                  "the cloud has no x, y and z fields inside its point records");
  }
  removeNonFinite(points);
  if (points.empty())
    return fail(error, path, "no finite points");
  return true;
}

// ---------------------------------------------------------------------------
// The streaming, subsampling reader. PCL's readers load the whole file into a
// PCLPointCloud2 first (and loadPoints() copies x, y, z out of it): two to three copies of
// a 2.4 GB file. The readers below parse the bodies themselves, one buffer at a time, after
// the same header checks loadPointCloud() makes (checkPcdBodySize(), checkPlyDeclaredSize(),
// checkPlyGridSize()), and keep only the sample budget's points.

namespace {

/** Reports the bytes read as a fraction of the file, at most every 1/1000 of it. */
class ByteProgress {
public:
  ByteProgress(const ReadProgressCallback& callback, std::uint64_t total)
  : callback_(callback), total_(std::max<std::uint64_t>(total, 1))
  {}

  /** false: cancelled. */
  bool
  report(std::uint64_t bytes)
  {
    if (!callback_ || bytes < next_)
      return true;
    next_ = bytes + total_ / 1000 + 1;
    return callback_(std::min(1.0, static_cast<double>(bytes) / static_cast<double>(total_)));
  }

  bool
  finish()
  {
    return !callback_ || callback_(1.0);
  }

private:
  const ReadProgressCallback& callback_;
  std::uint64_t total_;
  std::uint64_t next_ = 0;
};

/** Counts every point of a file and offers the finite ones to the reservoir. */
class PointCounter {
public:
  PointCounter(std::uint64_t max_samples, std::uint64_t seed, PointFileStatistics& statistics)
  : sampler_(max_samples, seed), statistics_(statistics)
  {
    statistics_ = PointFileStatistics();
  }

  /** The reservoir slot of the point at p (ReservoirSampler::offer()), kDrop when it is
   * not kept or not finite. */
  std::uint64_t
  offer(const Eigen::Vector3d& p)
  {
    ++statistics_.points;
    if (!p.allFinite())
      return ReservoirSampler::kDrop;
    ++statistics_.finite_points;
    statistics_.bounds.extend(p);
    return sampler_.offer();
  }

private:
  ReservoirSampler sampler_;
  PointFileStatistics& statistics_;
};

/** Takes every point of a file: counts it, and keeps the finite ones in the reservoir. */
class PointSink {
public:
  PointSink(std::uint64_t max_samples,
            std::uint64_t seed,
            Points& points,
            PointFileStatistics& statistics)
  : counter_(max_samples, seed, statistics), points_(points)
  {
    points_.clear();
  }

  void
  add(const Eigen::Vector3d& p)
  {
    const std::uint64_t slot = counter_.offer(p);
    if (slot == points_.size())
      points_.push_back(p);
    else if (slot != ReservoirSampler::kDrop)
      points_[static_cast<std::size_t>(slot)] = p;
  }

  /** For streamBinaryRecords(): the record is not kept. */
  void
  add(const Eigen::Vector3d& p, const std::uint8_t*)
  {
    add(p);
  }

private:
  PointCounter counter_;
  Points& points_;
};

/** The same, keeping the whole binary record (step bytes) of each kept point. */
class RecordSink {
public:
  RecordSink(std::uint64_t max_samples,
             std::uint64_t seed,
             std::vector<std::uint8_t>& records,
             PointFileStatistics& statistics)
  : counter_(max_samples, seed, statistics), records_(records)
  {
    records_.clear();
  }

  /** Bytes per record; set before the first add(). */
  void
  setStep(std::size_t step)
  {
    step_ = step;
  }

  void
  add(const Eigen::Vector3d& p, const std::uint8_t* record)
  {
    const std::uint64_t slot = counter_.offer(p);
    if (slot == ReservoirSampler::kDrop)
      return;
    const auto at = static_cast<std::size_t>(slot) * step_;
    if (at == records_.size())
      records_.insert(records_.end(), record, record + step_);
    else
      std::memcpy(&records_[at], record, step_);
  }

private:
  PointCounter counter_;
  std::vector<std::uint8_t>& records_;
  std::size_t step_ = 0;
};

/** Where x, y and z lie in a point record: byte offsets and PCL datatypes (binary), token
 * columns (ascii). */
struct XyzLayout {
  std::array<std::uint64_t, 3> offset{};
  std::array<std::uint8_t, 3> datatype{};
  std::array<std::uint64_t, 3> column{};
  std::uint64_t columns = 0;  ///< tokens per ascii record
  std::uint64_t step = 0;     ///< bytes per binary record
  bool big_endian = false;
};

/** One value of a binary record, byte-swapped first when the file is big-endian. */
double
readValue(const std::uint8_t* data, std::uint8_t datatype, bool big_endian)
{
  if (!big_endian)
    return readScalar(data, datatype);
  std::uint8_t swapped[8];
  const std::size_t size = pcl::getFieldSize(datatype);
  std::reverse_copy(data, data + size, swapped);
  return readScalar(swapped, datatype);
}

/** One ascii value, parsed as its datatype would be (floats rounded once, as PCL's and the
 * PLY parser's stream extraction rounds them); 0 when it is not a number, as PCL's PCD
 * reader falls back to atof(). */
double
parseValue(const std::string& token, std::uint8_t datatype)
{
  const char* begin = token.c_str();
  double value = 0.0;
  if (datatype == pcl::PCLPointField::FLOAT32)
    value = std::strtof(begin, nullptr);
  else if (datatype == pcl::PCLPointField::FLOAT64)
    value = std::strtod(begin, nullptr);
  else
    value = static_cast<double>(std::strtoll(begin, nullptr, 10));
  return value;
}

/** The words of a body line, split at blanks, tabs and carriage returns. */
void
splitWords(const std::string& line, std::vector<std::string>& words)
{
  words.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
      ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r')
      ++i;
    if (i > start)
      words.push_back(line.substr(start, i - start));
  }
}

/** count binary records of layout from offset begin of path into sink (a PointSink or a
 * RecordSink). */
template <typename Sink>
bool
streamBinaryRecords(const std::string& path,
                    std::uint64_t begin,
                    std::uint64_t count,
                    const XyzLayout& layout,
                    Sink& sink,
                    ByteProgress& progress,
                    std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(begin));
  const std::uint64_t chunk = std::max<std::uint64_t>(1, (std::uint64_t{1} << 20) / layout.step);
  std::vector<std::uint8_t> buffer(static_cast<std::size_t>(chunk * layout.step));
  for (std::uint64_t done = 0; done < count;) {
    const std::uint64_t records = std::min(chunk, count - done);
    in.read(reinterpret_cast<char*>(buffer.data()),
            static_cast<std::streamsize>(records * layout.step));
    if (!in)
      return fail(error,
                  path,
                  "header promises " + std::to_string(count) + " points but the file ends after " +
                      std::to_string(done) + " whole ones");
    for (std::uint64_t r = 0; r < records; ++r) {
      const std::uint8_t* record = &buffer[static_cast<std::size_t>(r * layout.step)];
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k)
        p[k] = readValue(record + layout.offset[k], layout.datatype[k], layout.big_endian);
      sink.add(p, record);
    }
    done += records;
    if (!progress.report(begin + done * layout.step))
      return fail(error, path, "reading cancelled");
  }
  return true;
}

/** count ascii records (one a line, blank lines skipped) of layout into sink, from in. A
 * record with another number of values than the layout's is an error, or, with
 * malformed_as_zero, the point (0, 0, 0): what PCL's PCD reader makes of it (it warns and
 * leaves the point's values as they were allocated, zero). */
bool
streamAsciiRecords(const std::string& path,
                   std::istream& in,
                   std::uint64_t count,
                   const XyzLayout& layout,
                   bool malformed_as_zero,
                   PointSink& sink,
                   ByteProgress& progress,
                   std::string& error)
{
  std::string line;
  std::vector<std::string> words;
  for (std::uint64_t done = 0; done < count;) {
    if (!std::getline(in, line))
      return fail(error,
                  path,
                  "header promises " + std::to_string(count) + " points but the file holds " +
                      std::to_string(done));
    splitWords(line, words);
    if (words.empty())
      continue;
    const bool malformed = words.size() != layout.columns;
    if (malformed && !(malformed_as_zero || words.size() > layout.columns))
      return fail(error,
                  path,
                  "point " + std::to_string(done + 1) + " has " + std::to_string(words.size()) +
                      " values, the header says " + std::to_string(layout.columns));
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3 && !(malformed && malformed_as_zero); ++k)
      p[k] = parseValue(words[static_cast<std::size_t>(layout.column[k])], layout.datatype[k]);
    sink.add(p);
    if (++done % 4096 == 0 && !progress.report(static_cast<std::uint64_t>(in.tellg())))
      return fail(error, path, "reading cancelled");
  }
  return true;
}

/** The layout of x, y and z in a PCD record, from the fields PCL's header reader gives. */
XyzLayout
pcdLayout(const pcl::PCLPointCloud2& header)
{
  XyzLayout layout;
  layout.step = header.point_step;
  for (const pcl::PCLPointField& field : header.fields) {
    for (int k = 0; k < 3; ++k)
      if (field.name == std::string(1, static_cast<char>('x' + k))) {
        layout.offset[k] = field.offset;
        layout.datatype[k] = field.datatype;
        layout.column[k] = layout.columns;
      }
    layout.columns += std::max<std::uint32_t>(field.count, 1);
  }
  return layout;
}

/** A PCD file's header as PCL reads it, after checkPcdBodySize(). */
bool
readPcdHeader(const std::string& path,
              pcl::PCLPointCloud2& header,
              int& data_type,
              unsigned int& data_index,
              Eigen::Vector4f& origin,
              std::string& error)
{
  if (!checkPcdBodySize(path, error))
    return false;
  pcl::PCDReader reader;
  Eigen::Quaternionf orientation;
  int version = 0;
  if (!guardedRead([&] {
        return reader.readHeader(
                   path, header, origin, orientation, version, data_type, data_index) >= 0;
      }))
    return fail(error, path, "invalid PCD header");
  return checkFields(path, header, error);
}

/** Streams an ascii or binary PCD; sets streamed false for binary_compressed (not read). */
bool
streamPcd(const std::string& path,
          PointSink& sink,
          ByteProgress& progress,
          bool& streamed,
          std::string& error)
{
  pcl::PCLPointCloud2 header;
  int data_type = 0;
  unsigned int data_index = 0;
  Eigen::Vector4f origin;
  if (!readPcdHeader(path, header, data_type, data_index, origin, error))
    return false;
  streamed = data_type != 2;
  if (!streamed)
    return true;
  const XyzLayout layout = pcdLayout(header);
  if (data_type == 1)
    return streamBinaryRecords(path, data_index, pointCount(header), layout, sink, progress, error);
  std::ifstream in(path, std::ios::binary);
  in.seekg(data_index);
  return streamAsciiRecords(path, in, pointCount(header), layout, true, sink, progress, error);
}

/** A PLY header: its format, elements and properties, and where its body starts. */
struct PlyHeader {
  struct Property {
    std::string name;
    std::string type; ///< of a list: "list"
  };
  struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
  };
  std::string format;
  std::vector<Element> elements;
  std::uint64_t body = 0; ///< offset just past end_header
  std::uint64_t rows = 1; ///< obj_info num_rows (an organized cloud)
};

/** The PCL datatype of a PLY scalar type name; 0 for an unknown one. */
std::uint8_t
plyDatatype(const std::string& type)
{
  static const std::pair<const char*, std::uint8_t> kTypes[] = {
      {"char", pcl::PCLPointField::INT8},     {"int8", pcl::PCLPointField::INT8},
      {"uchar", pcl::PCLPointField::UINT8},   {"uint8", pcl::PCLPointField::UINT8},
      {"short", pcl::PCLPointField::INT16},   {"int16", pcl::PCLPointField::INT16},
      {"ushort", pcl::PCLPointField::UINT16}, {"uint16", pcl::PCLPointField::UINT16},
      {"int", pcl::PCLPointField::INT32},     {"int32", pcl::PCLPointField::INT32},
      {"uint", pcl::PCLPointField::UINT32},   {"uint32", pcl::PCLPointField::UINT32},
      {"float", pcl::PCLPointField::FLOAT32}, {"float32", pcl::PCLPointField::FLOAT32},
      {"double", pcl::PCLPointField::FLOAT64}, {"float64", pcl::PCLPointField::FLOAT64}};
  for (const auto& t : kTypes)
    if (type == t.first)
      return t.second;
  return 0;
}

/** The PLY header, after the checks loadPly() makes before PCL's reader. */
bool
readPlyHeader(const std::string& path, PlyHeader& header, std::string& error)
{
  std::string reason;
  if (!checkPlyDeclaredSize(path, error))
    return false;
  if (!checkPlyGridSize(path, reason))
    return fail(error, path, reason);
  bool found_end = false;
  const auto lines = headerLines(path, "end_header", false, header.body, found_end);
  for (const auto& tokens : lines) {
    if (tokens.size() >= 2 && tokens[0] == "format")
      header.format = tokens[1];
    else if (tokens.size() >= 3 && tokens[0] == "element")
      header.elements.push_back({tokens[1], headerNumber(tokens[2]), {}});
    else if (tokens.size() >= 3 && tokens[0] == "property" && !header.elements.empty())
      header.elements.back().properties.push_back(
          {tokens.back(), tokens[1] == "list" ? std::string("list") : tokens[1]});
    else if (tokens.size() >= 3 && tokens[0] == "obj_info" && tokens[1] == "num_rows")
      header.rows = headerNumber(tokens[2]);
  }
  if (header.format != "ascii" && header.format != "binary_little_endian" &&
      header.format != "binary_big_endian")
    return fail(error, path, "PLY reader failed (format '" + header.format + "')");
  return true;
}

/** The layout of x, y, z in the vertex element; false with the reason when one is missing,
 * given twice or of an unknown type. */
bool
plyLayout(const std::string& path,
          const PlyHeader::Element& vertex,
          bool big_endian,
          XyzLayout& layout,
          std::string& error)
{
  layout = XyzLayout();
  layout.big_endian = big_endian;
  std::array<bool, 3> found{};
  for (std::size_t i = 0; i < vertex.properties.size(); ++i) {
    const PlyHeader::Property& property = vertex.properties[i];
    for (std::size_t j = 0; j < i; ++j)
      if (vertex.properties[j].name == property.name)
        return fail(error, path, "field '" + property.name + "' appears twice");
    const std::uint8_t datatype = plyDatatype(property.type);
    if (datatype == 0)
      return fail(error, path, "PLY reader failed (property type '" + property.type + "')");
    for (int k = 0; k < 3; ++k)
      if (property.name == std::string(1, static_cast<char>('x' + k))) {
        found[k] = true;
        layout.offset[k] = layout.step;
        layout.datatype[k] = datatype;
        layout.column[k] = i;
      }
    layout.step += pcl::getFieldSize(datatype);
  }
  layout.columns = vertex.properties.size();
  for (int k = 0; k < 3; ++k)
    if (!found[k])
      return fail(error,
                  path,
                  std::string("no field '") + static_cast<char>('x' + k) +
                      "' (x, y and z are needed)");
  return true;
}

/** Bytes of an element of fixed-size properties; false when it has a list. */
bool
fixedElementSize(const PlyHeader::Element& element, std::uint64_t& bytes)
{
  bytes = 0;
  for (const PlyHeader::Property& property : element.properties) {
    if (property.type == "list")
      return false;
    bytes += plyTypeSize(property.type);
  }
  return true;
}

/** Streams the vertex element of a PLY; sets streamed false (not read) when an element
 * with a list property comes before it. */
bool
streamPly(const std::string& path,
          PointSink& sink,
          ByteProgress& progress,
          bool& streamed,
          std::string& error)
{
  PlyHeader header;
  if (!readPlyHeader(path, header, error))
    return false;
  const bool ascii = header.format == "ascii";
  std::uint64_t skipped_bytes = 0, skipped_lines = 0;
  for (const PlyHeader::Element& element : header.elements) {
    if (element.name == "vertex") {
      XyzLayout layout;
      if (!plyLayout(path, element, header.format == "binary_big_endian", layout, error))
        return false;
      if (element.count == 0)
        return fail(error, path, "no points");
      if (!ascii)
        return streamBinaryRecords(
            path, header.body + skipped_bytes, element.count, layout, sink, progress, error);
      std::ifstream in(path, std::ios::binary);
      in.seekg(static_cast<std::streamoff>(header.body));
      std::string line;
      for (std::uint64_t i = 0; i < skipped_lines && std::getline(in, line);)
        i += line.find_first_not_of(" \t\r") != std::string::npos ? 1 : 0;
      return streamAsciiRecords(path, in, element.count, layout, false, sink, progress, error);
    }
    std::uint64_t bytes = 0;
    if (!fixedElementSize(element, bytes)) {
      streamed = false;
      return true;
    }
    skipped_bytes += saturatingProduct(element.count, bytes);
    skipped_lines += element.count;
  }
  return fail(error, path, "no points");
}

/** Streams the records of a binary PCD into sink, header taking the file's header (its
 * fields and point step); sets streamed false for another layout (not read). */
bool
streamPcdRecords(const std::string& path,
                 RecordSink& sink,
                 ByteProgress& progress,
                 pcl::PCLPointCloud2& header,
                 bool& streamed,
                 std::string& error)
{
  int data_type = 0;
  unsigned int data_index = 0;
  Eigen::Vector4f origin;
  if (!readPcdHeader(path, header, data_type, data_index, origin, error))
    return false;
  streamed = data_type == 1;
  if (!streamed)
    return true;
  sink.setStep(header.point_step);
  return streamBinaryRecords(
      path, data_index, pointCount(header), pcdLayout(header), sink, progress, error);
}

/** The end of a subsampled read: fails when no point was finite or the reading is
 * cancelled at the last report. */
bool
finishSubsampledRead(const std::string& path,
                     bool streamed,
                     PointFileStatistics& statistics,
                     ByteProgress& progress,
                     std::string& error)
{
  statistics.streamed = streamed;
  if (statistics.finite_points == 0)
    return fail(error, path, "no finite points");
  if (!progress.finish())
    return fail(error, path, "reading cancelled");
  return true;
}

} // namespace

bool
readPointFileHeader(const std::string& path, PointFileHeader& header, std::string& error)
{
  header = PointFileHeader();
  if (!checkReadableFile(path, error))
    return false;
  const std::string extension = lowerCaseExtension(path);
  if (extension == ".pcd") {
    pcl::PCLPointCloud2 cloud;
    int data_type = 0;
    unsigned int data_index = 0;
    Eigen::Vector4f origin = Eigen::Vector4f::Zero();
    if (!readPcdHeader(path, cloud, data_type, data_index, origin, error))
      return false;
    if (origin.head<3>().allFinite())
      header.sensor_origin = origin.head<3>().cast<double>();
    header.points = pointCount(cloud);
    header.height = cloud.height;
    for (const pcl::PCLPointField& field : cloud.fields)
      header.fields.push_back(field.name);
    return true;
  }
  if (extension == ".ply") {
    PlyHeader ply;
    if (!readPlyHeader(path, ply, error))
      return false;
    for (const PlyHeader::Element& element : ply.elements)
      if (element.name == "vertex") {
        header.points = element.count;
        for (const PlyHeader::Property& property : element.properties)
          header.fields.push_back(property.name);
      }
    header.height = static_cast<std::uint32_t>(
        std::min<std::uint64_t>(std::max<std::uint64_t>(ply.rows, 1), 0xffffffffu));
    return true;
  }
  if (extension == ".xyz" || extension == ".txt") {
    header.fields = {"x", "y", "z"};
    return true;
  }
  if (extension == ".pts")
    return true;
  return failUnknownExtension(error, path, extension);
}

bool
readPointsSubsampled(const std::string& path,
                     std::uint64_t max_samples,
                     std::uint64_t seed,
                     Points& points,
                     PointFileStatistics& statistics,
                     std::string& error,
                     const ReadProgressCallback& progress)
{
  PointSink sink(max_samples, seed, points, statistics);
  if (!checkReadableFile(path, error))
    return false;
  std::error_code ec;
  ByteProgress bytes(progress, fs::file_size(path, ec));
  const std::string extension = lowerCaseExtension(path);
  bool streamed = true;
  bool ok = false;
  if (extension == ".pcd")
    ok = streamPcd(path, sink, bytes, streamed, error);
  else if (extension == ".ply")
    ok = streamPly(path, sink, bytes, streamed, error);
  else if (isTextExtension(extension)) {
    const auto visit = [&sink](const double* value, std::size_t) {
      sink.add(Eigen::Vector3d(value[0], value[1], value[2]));
      return true;
    };
    const auto position = [&bytes](std::uint64_t read) { return bytes.report(read); };
    ok = forEachTextPoint(path, extension == ".pts", visit, position, error);
    if (ok && statistics.points == 0)
      return fail(error, path, "no points");
  }
  else
    return failUnknownExtension(error, path, extension);
  if (!ok)
    return false;
  if (!streamed) {
    pcl::PCLPointCloud2 cloud;
    Points all;
    if (!loadPointCloud(path, cloud, error))
      return false;
    if (!extractXyz(cloud, all))
      return fail(error, path, "the cloud has no x, y and z fields inside its point records");
    cloud = pcl::PCLPointCloud2();
    for (const Eigen::Vector3d& p : all)
      sink.add(p);
  }
  return finishSubsampledRead(path, streamed, statistics, bytes, error);
}

bool
readCloudSubsampled(const std::string& path,
                    std::uint64_t max_samples,
                    std::uint64_t seed,
                    pcl::PCLPointCloud2& cloud,
                    PointFileStatistics& statistics,
                    std::string& error,
                    const ReadProgressCallback& progress)
{
  cloud = pcl::PCLPointCloud2();
  RecordSink sink(max_samples, seed, cloud.data, statistics);
  if (!checkReadableFile(path, error))
    return false;
  std::error_code ec;
  ByteProgress bytes(progress, fs::file_size(path, ec));
  bool streamed = false;
  pcl::PCLPointCloud2 source; // the header, or the whole cloud when not streamed
  if (lowerCaseExtension(path) == ".pcd" &&
      !streamPcdRecords(path, sink, bytes, source, streamed, error))
    return false;
  if (!streamed) {
    // Loaded whole, then its records are offered as a file's would be.
    if (!loadPointCloud(path, source, error))
      return false;
    const XyzLayout layout = pcdLayout(source);
    sink.setStep(source.point_step);
    for (std::size_t i = 0; i < pointCount(source); ++i) {
      const std::uint8_t* record = &source.data[i * source.point_step];
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k)
        p[k] = readScalar(record + layout.offset[k], layout.datatype[k]);
      sink.add(p, record);
    }
  }
  cloud.fields = source.fields;
  cloud.point_step = source.point_step;
  cloud.height = 1;
  cloud.width = static_cast<std::uint32_t>(cloud.data.size() / std::max(cloud.point_step, 1u));
  cloud.row_step = cloud.point_step * cloud.width;
  return finishSubsampledRead(path, streamed, statistics, bytes, error);
}

} // namespace sgc
} // namespace pcl
