/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "cloud_conversion.h"

#include <pcl_sgc/point_io.h>
#include <pcl/common/io.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace pcl {
namespace sgc {
namespace apps {

LocalFrame
automaticFrame(const Points& points)
{
  Eigen::AlignedBox3d box;
  std::size_t finite = 0;
  for (const Eigen::Vector3d& p : points)
    if (p.allFinite()) {
      box.extend(p);
      ++finite;
    }
  LocalFrame frame;
  if (finite == 0)
    return frame;
  const double extent = box.sizes().maxCoeff();
  const double largest = std::max(box.min().cwiseAbs().maxCoeff(), box.max().cwiseAbs().maxCoeff());
  if (!(extent > 0.0) || !std::isfinite(extent))
    return frame;
  // The float32 step at the largest magnitude (24-bit mantissa; 2^-149 below the normal range).
  const double float_step = std::max(std::ldexp(1.0, std::ilogb(largest) - 23), std::ldexp(1.0, -149));
  const double spacing = extent / std::sqrt(static_cast<double>(finite));
  if (float_step > spacing / 1000.0) {
    const double unit = std::pow(10.0, std::floor(std::log10(extent)));
    frame.offset = (box.center() / unit).array().round().matrix() * unit;
    frame.offset += Eigen::Vector3d::Zero(); // -0 + 0 = +0: no "-0" in the summary
  }
  if (extent < std::ldexp(1.0, -40) || extent > std::ldexp(1.0, 40))
    frame.scale = std::ldexp(1.0, -std::ilogb(extent));
  return frame;
}

namespace {

bool
hasField(const pcl::PCLPointCloud2& cloud, const char* name)
{
  return std::any_of(cloud.fields.begin(), cloud.fields.end(), [name](const pcl::PCLPointField& f) {
    return f.name == name;
  });
}

const pcl::PCLPointField*
findField(const pcl::PCLPointCloud2& cloud, const char* name)
{
  for (const pcl::PCLPointField& field : cloud.fields)
    if (field.name == name)
      return &field;
  return nullptr;
}

bool
isFloating(std::uint8_t datatype)
{
  return datatype == pcl::PCLPointField::FLOAT32 || datatype == pcl::PCLPointField::FLOAT64;
}

/** One colour channel of every point as 0-255: integer values clamped, floating values
 * scaled by 255 when none exceeds 1 (colours stored as fractions), else clamped. Absent:
 * fill for every point. */
std::vector<std::uint32_t>
channel(const pcl::PCLPointCloud2& cloud, const char* name, std::uint32_t fill)
{
  std::vector<double> values;
  const pcl::PCLPointField* field = findField(cloud, name);
  if (!field || !getFieldValues(cloud, name, values))
    return std::vector<std::uint32_t>(static_cast<std::size_t>(cloud.width) * cloud.height, fill);
  double largest = 0.0;
  for (double v : values)
    largest = std::isfinite(v) ? std::max(largest, v) : largest;
  const double factor = isFloating(field->datatype) && largest <= 1.0 ? 255.0 : 1.0;
  std::vector<std::uint32_t> result(values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    result[i] = std::isfinite(values[i])
                    ? static_cast<std::uint32_t>(std::clamp(std::lround(values[i] * factor), 0L, 255L))
                    : 0u;
  return result;
}

/** The colour of every point packed as PCL packs it (0xAARRGGBB): the bits of a 4-byte
 * rgb/rgba field (PCL's layout), or the value of another type; else red, green, blue and
 * alpha (see channel()). Empty when the cloud has no colour. */
std::vector<std::uint32_t>
packedColours(const pcl::PCLPointCloud2& cloud)
{
  const std::size_t n = static_cast<std::size_t>(cloud.width) * cloud.height;
  for (const char* name : {"rgba", "rgb"}) {
    const pcl::PCLPointField* field = findField(cloud, name);
    if (!field)
      continue;
    std::vector<std::uint32_t> packed(n, 0);
    if (pcl::getFieldSize(field->datatype) == 4 &&
        std::uint64_t{field->offset} + 4 <= cloud.point_step && cloud.data.size() >= n * cloud.point_step) {
      for (std::size_t i = 0; i < n; ++i)
        std::memcpy(&packed[i], &cloud.data[i * cloud.point_step + field->offset], 4);
    }
    else {
      std::vector<double> values;
      if (getFieldValues(cloud, name, values))
        for (std::size_t i = 0; i < n; ++i)
          packed[i] = std::isfinite(values[i]) && values[i] >= 0.0 && values[i] < 4294967296.0
                          ? static_cast<std::uint32_t>(values[i])
                          : 0u;
    }
    return packed;
  }
  if (!hasField(cloud, "red") || !hasField(cloud, "green") || !hasField(cloud, "blue"))
    return {};
  const auto r = channel(cloud, "red", 0), g = channel(cloud, "green", 0),
             b = channel(cloud, "blue", 0), a = channel(cloud, "alpha", 255);
  std::vector<std::uint32_t> packed(n);
  for (std::size_t i = 0; i < n; ++i)
    packed[i] = a[i] << 24 | r[i] << 16 | g[i] << 8 | b[i];
  return packed;
}

/** The float value of field name (see toPointCloud()) at one byte offset of PointT. */
struct FloatSource {
  std::uint32_t offset;
  std::vector<double> values; ///< empty: the field is absent, 0
};

} // namespace

CloudFields
cloudFields(const pcl::PCLPointCloud2& cloud)
{
  CloudFields fields;
  fields.normals =
      hasField(cloud, "normal_x") && hasField(cloud, "normal_y") && hasField(cloud, "normal_z");
  const bool channels = hasField(cloud, "red") && hasField(cloud, "green") && hasField(cloud, "blue");
  fields.colour = hasField(cloud, "rgb") || hasField(cloud, "rgba") || channels;
  fields.alpha = hasField(cloud, "rgba") || (channels && hasField(cloud, "alpha"));
  fields.intensity = hasField(cloud, "intensity");
  return fields;
}

PointKind
pointKind(const CloudFields& fields)
{
  if (fields.normals)
    return fields.colour      ? PointKind::xyzrgb_normal
           : fields.intensity ? PointKind::xyzi_normal
                              : PointKind::normal;
  if (fields.colour)
    return fields.alpha ? PointKind::xyzrgba : PointKind::xyzrgb;
  return fields.intensity ? PointKind::xyzi : PointKind::xyz;
}

std::string
carriedFields(PointKind kind)
{
  switch (kind) {
  case PointKind::xyzi:
    return "intensity";
  case PointKind::xyzrgb:
    return "rgb";
  case PointKind::xyzrgba:
    return "rgba";
  case PointKind::normal:
    return "normals";
  case PointKind::xyzrgb_normal:
    return "rgb, normals";
  case PointKind::xyzi_normal:
    return "intensity, normals";
  case PointKind::xyz:
    break;
  }
  return "";
}

std::string
droppedFields(const CloudFields& fields, PointKind kind)
{
  const std::string carried = carriedFields(kind);
  std::string dropped;
  const auto drop = [&dropped](const char* name) {
    dropped += (dropped.empty() ? "" : ", ") + std::string(name);
  };
  if (fields.intensity && carried.find("intensity") == std::string::npos)
    drop("intensity");
  if (fields.alpha && carried.find("rgba") == std::string::npos)
    drop("alpha");
  return dropped;
}

template <typename PointT>
bool
toPointCloud(const pcl::PCLPointCloud2& blob,
             const LocalFrame& frame,
             pcl::PointCloud<PointT>& cloud,
             std::string& error,
             bool keep_organized)
{
  Points xyz;
  if (!getPoints(blob, xyz)) {
    error = "the cloud has no x, y and z fields inside its point records";
    return false;
  }
  std::vector<FloatSource> floats;
  std::vector<std::uint32_t> colours;
  std::uint32_t colour_offset = 0;
  for (const pcl::PCLPointField& field : pcl::getFields<PointT>()) {
    if (field.name == "x" || field.name == "y" || field.name == "z")
      continue;
    if (field.name == "rgb" || field.name == "rgba") {
      colours = packedColours(blob);
      colour_offset = field.offset;
      continue;
    }
    floats.push_back({field.offset, {}});
    if (!getFieldValues(blob, field.name, floats.back().values))
      floats.back().values.clear();
  }
  cloud.clear();
  cloud.reserve(xyz.size());
  const bool organized = keep_organized && blob.height > 1;
  for (std::size_t i = 0; i < xyz.size(); ++i) {
    if (!xyz[i].allFinite()) {
      if (organized) {
        PointT hole;
        hole.x = hole.y = hole.z = std::numeric_limits<float>::quiet_NaN();
        cloud.push_back(hole);
      }
      continue;
    }
    PointT point;
    const Eigen::Vector3f local = frame.toLocal(xyz[i]).cast<float>();
    point.x = local.x();
    point.y = local.y();
    point.z = local.z();
    auto* bytes = reinterpret_cast<std::uint8_t*>(&point);
    for (const FloatSource& source : floats) {
      const float value = source.values.empty() ? 0.0f : static_cast<float>(source.values[i]);
      std::memcpy(bytes + source.offset, &value, sizeof(value));
    }
    if (!colours.empty())
      std::memcpy(bytes + colour_offset, &colours[i], sizeof(std::uint32_t));
    cloud.push_back(point);
  }
  cloud.header = blob.header;
  cloud.width = organized ? blob.width : static_cast<std::uint32_t>(cloud.size());
  cloud.height = organized ? blob.height : 1;
  cloud.is_dense = !organized || cloud.size() == static_cast<std::size_t>(std::count_if(
                                                    xyz.begin(), xyz.end(), [](const Eigen::Vector3d& p) { return p.allFinite(); }));
  const Eigen::Vector3f origin = frame.toLocal(Eigen::Vector3d::Zero()).cast<float>();
  cloud.sensor_origin_ = Eigen::Vector4f(origin.x(), origin.y(), origin.z(), 0.0f);
  return true;
}

#define PCL_SGC_INSTANTIATE_TO_POINT_CLOUD(T)                                                      \
  template bool toPointCloud<T>(                                                                   \
      const pcl::PCLPointCloud2&, const LocalFrame&, pcl::PointCloud<T>&, std::string&, bool);
PCL_SGC_INSTANTIATE_TO_POINT_CLOUD(pcl::PointXYZ)
PCL_SGC_INSTANTIATE_TO_POINT_CLOUD(pcl::PointXYZI)
PCL_SGC_INSTANTIATE_TO_POINT_CLOUD(pcl::PointXYZRGB)
PCL_SGC_INSTANTIATE_TO_POINT_CLOUD(pcl::PointXYZRGBA)
PCL_SGC_INSTANTIATE_TO_POINT_CLOUD(pcl::PointNormal)
PCL_SGC_INSTANTIATE_TO_POINT_CLOUD(pcl::PointXYZRGBNormal)
PCL_SGC_INSTANTIATE_TO_POINT_CLOUD(pcl::PointXYZINormal)
#undef PCL_SGC_INSTANTIATE_TO_POINT_CLOUD

} // namespace apps
} // namespace sgc
} // namespace pcl
