/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_sgc/point_io.h>
#include "io_detail.h"
#include "mesh_files.h"
#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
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

/** Reads a text cloud. Blank lines and lines starting with '#' are skipped, and so is the
 * first other line when its first word is not a number (a header such as "x y z" or
 * "//X Y Z"). .xyz/.txt: the first three numbers of each line. .pts (pts true): a line
 * holding a single integer is a point count (Leica PTS; one before each scan) and skipped;
 * the first point line sets the columns (see ptsColumnsValid()), which every line must have. */
bool
readTextCloud(const std::string& path, bool pts, TextCloud& cloud, std::string& error)
{
  std::ifstream in(path);
  if (!in)
    return fail(error, path, "cannot open");
  cloud = TextCloud();
  std::size_t columns = pts ? 0 : 3;
  bool header_possible = true;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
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
    cloud.xyz.emplace_back(value[0], value[1], value[2]);
    if (columns == 4 || columns == 7)
      cloud.intensity.push_back(static_cast<float>(value[3]));
    if (columns >= 6)
      cloud.rgb.push_back(packRgb(value + columns - 3));
  }
  if (in.bad())
    return fail(error, path, "read error");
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
    return fail(error,
                path,
                "unknown point cloud extension '" + extension +
                    "' (expected .pcd, .ply, .xyz, .txt or .pts)");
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

} // namespace sgc
} // namespace pcl
