/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "reconstruction.h"

#include "common/voxel_leaf.h"

#include <pcl_sgc/smart_growing_cells.h>
#include <pcl/common/common.h>
#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstring>
#include <utility>

namespace pcl {
namespace sgc {
namespace apps {

namespace {

void
printFilterResult(const char* name, std::size_t before, std::size_t after)
{
  // print_value() ignores the verbosity level (-q).
  if (!pcl::console::isVerbosityLevelEnabled(pcl::console::L_INFO))
    return;
  pcl::console::print_info("%s: ", name);
  pcl::console::print_value("%zu", before);
  pcl::console::print_info(" -> ");
  pcl::console::print_value("%zu", after);
  pcl::console::print_info(" points\n");
}

/** Statistical outlier removal and voxel grid, as requested (the leaf in the local frame);
 * false when the leaf is too small for PCL's voxel grid (checkVoxelLeaf()). */
template <typename PointT>
bool
preFilter(const ReconstructionSettings& settings,
          const LocalFrame& frame,
          typename pcl::PointCloud<PointT>::Ptr& cloud,
          std::string& error)
{
  if (settings.sor_neighbours > 0) {
    pcl::StatisticalOutlierRemoval<PointT> filter;
    filter.setInputCloud(cloud);
    filter.setMeanK(static_cast<int>(settings.sor_neighbours));
    filter.setStddevMulThresh(settings.sor_stddev);
    typename pcl::PointCloud<PointT>::Ptr filtered(new pcl::PointCloud<PointT>);
    filter.filter(*filtered);
    printFilterResult("Outlier removal", cloud->size(), filtered->size());
    cloud = filtered;
  }
  if (settings.voxel_leaf > 0.0 && !cloud->empty()) {
    const auto l = static_cast<float>(settings.voxel_leaf * frame.scale);
    PointT lo, hi;
    pcl::getMinMax3D(*cloud, lo, hi);
    if (!checkVoxelLeaf(lo.getVector3fMap().template cast<double>() / frame.scale,
                        hi.getVector3fMap().template cast<double>() / frame.scale,
                        settings.voxel_leaf,
                        error))
      return false;
    pcl::VoxelGrid<PointT> filter;
    filter.setInputCloud(cloud);
    filter.setLeafSize(l, l, l);
    typename pcl::PointCloud<PointT>::Ptr filtered(new pcl::PointCloud<PointT>);
    filter.filter(*filtered);
    printFilterResult("Voxel grid", cloud->size(), filtered->size());
    cloud = filtered;
  }
  return true;
}

/** The parameters in the local frame: a depth noise coefficient given in input units scales
 * with it (sigma = a z^2 in 1 / unit, or a in units). */
Parameters
localParameters(Parameters parameters, const LocalFrame& frame)
{
  if (parameters.depth_noise_model == DepthNoiseModel::time_of_flight)
    parameters.depth_noise *= frame.scale;
  else
    parameters.depth_noise /= frame.scale;
  return parameters;
}

template <typename PointT>
bool
reconstructAs(pcl::PCLPointCloud2&& blob,
              const LocalFrame& frame,
              const ReconstructionSettings& settings,
              ReconstructionResult& result,
              std::string& error)
{
  typename pcl::PointCloud<PointT>::Ptr cloud(new pcl::PointCloud<PointT>);
  // A depth frame stays a frame unless a filter is asked for (filters unorganize it).
  const bool depth_frame = settings.parameters.depth_image && settings.sor_neighbours == 0 &&
                           settings.voxel_leaf == 0.0;
  if (!toPointCloud(blob, frame, *cloud, error, depth_frame))
    return false;
  const Eigen::Vector3f sensor = frame.toLocal(settings.sensor_origin).cast<float>();
  cloud->sensor_origin_ = Eigen::Vector4f(sensor.x(), sensor.y(), sensor.z(), 0.0f);
  blob = pcl::PCLPointCloud2(); // converted: not needed during the reconstruction
  if (!preFilter<PointT>(settings, frame, cloud, error))
    return false;
  if (cloud->size() < 4) {
    error = "need at least 4 finite points, have " + std::to_string(cloud->size());
    return false;
  }
  pcl::SmartGrowingCells<PointT> sgc;
  sgc.setParameters(localParameters(settings.parameters, frame));
  sgc.setInputCloud(cloud);
  if (settings.progress)
    sgc.setProgressCallback(settings.progress, settings.progress_interval);
  pcl::PolygonMesh local;
  sgc.reconstruct(local);
  if (local.polygons.empty()) {
    error = "the reconstruction produced no mesh (reason above)";
    return false;
  }
  if (!toInputCoordinates(local, sgc.getTriangleMesh(), frame, result.mesh)) {
    error = "the reconstruction's mesh and vertex cloud differ in size";
    return false;
  }
  result.triangle_mesh = sgc.getTriangleMesh();
  for (Eigen::Vector3d& v : result.triangle_mesh.vertices)
    v = frame.toInput(v);
  result.statistics = sgc.getStatistics();
  result.samples = static_cast<std::size_t>(std::count_if(cloud->begin(), cloud->end(), [](const PointT& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  }));
  return true;
}

} // namespace

bool
reconstructCloud(PointKind kind,
                 pcl::PCLPointCloud2&& blob,
                 const LocalFrame& frame,
                 const ReconstructionSettings& settings,
                 ReconstructionResult& result,
                 std::string& error)
{
  switch (kind) {
  case PointKind::xyzi:
    return reconstructAs<pcl::PointXYZI>(std::move(blob), frame, settings, result, error);
  case PointKind::xyzrgb:
    return reconstructAs<pcl::PointXYZRGB>(std::move(blob), frame, settings, result, error);
  case PointKind::xyzrgba:
    return reconstructAs<pcl::PointXYZRGBA>(std::move(blob), frame, settings, result, error);
  case PointKind::normal:
    return reconstructAs<pcl::PointNormal>(std::move(blob), frame, settings, result, error);
  case PointKind::xyzrgb_normal:
    return reconstructAs<pcl::PointXYZRGBNormal>(std::move(blob), frame, settings, result, error);
  case PointKind::xyzi_normal:
    return reconstructAs<pcl::PointXYZINormal>(std::move(blob), frame, settings, result, error);
  case PointKind::xyz:
    break;
  }
  return reconstructAs<pcl::PointXYZ>(std::move(blob), frame, settings, result, error);
}

bool
toInputCoordinates(const pcl::PolygonMesh& local,
                   const TriangleMesh& mesh,
                   const LocalFrame& frame,
                   pcl::PolygonMesh& output)
{
  const pcl::PCLPointCloud2& in = local.cloud;
  const std::size_t n = static_cast<std::size_t>(in.width) * in.height;
  if (n != mesh.vertices.size() || in.data.size() < n * in.point_step)
    return false;
  if (frame.isIdentity()) {
    output = local;
    return true;
  }
  pcl::PCLPointCloud2 out;
  out.header = in.header;
  out.height = 1;
  out.width = static_cast<std::uint32_t>(n);
  out.is_bigendian = false;
  out.is_dense = in.is_dense;
  std::uint32_t step = 0;
  for (const char* name : {"x", "y", "z"}) {
    pcl::PCLPointField field;
    field.name = name;
    field.offset = step;
    field.datatype = pcl::PCLPointField::FLOAT64;
    field.count = 1;
    out.fields.push_back(field);
    step += 8;
  }
  struct Copied {
    std::uint32_t from, to, size;
  };
  std::vector<Copied> copied;
  for (const pcl::PCLPointField& field : in.fields) {
    if (field.name == "x" || field.name == "y" || field.name == "z")
      continue;
    const auto size = static_cast<std::uint32_t>(pcl::getFieldSize(field.datatype) * field.count);
    pcl::PCLPointField moved = field;
    moved.offset = step;
    out.fields.push_back(moved);
    copied.push_back({field.offset, step, size});
    step += size;
  }
  out.point_step = (step + 7u) & ~7u;
  out.row_step = out.point_step * out.width;
  out.data.assign(std::size_t{out.row_step}, 0);
  for (std::size_t v = 0; v < n; ++v) {
    std::uint8_t* point = &out.data[v * out.point_step];
    const Eigen::Vector3d p = frame.toInput(mesh.vertices[v]);
    std::memcpy(point, p.data(), 3 * sizeof(double));
    for (const Copied& c : copied)
      std::memcpy(point + c.to, &in.data[v * in.point_step + c.from], c.size);
  }
  output.header = local.header;
  output.cloud = std::move(out);
  output.polygons = local.polygons;
  return true;
}

} // namespace apps
} // namespace sgc
} // namespace pcl
