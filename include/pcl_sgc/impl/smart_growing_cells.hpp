/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/smart_growing_cells.h>
#include <pcl_sgc/depth_image.h>
#include <pcl_sgc/sample_budget.h>
#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/PCLPointField.h>
#include <pcl/type_traits.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <exception>
#include <set>

namespace pcl {
namespace sgc {
namespace detail {

/** \brief A field of PointInT copied verbatim from the nearest sample to the output. */
struct CopiedField {
  std::uint32_t input_offset;  ///< byte offset in PointInT
  std::uint32_t output_offset; ///< byte offset in the output point
  std::uint32_t size;          ///< bytes
};

inline void
addFloatField(pcl::PCLPointCloud2& cloud, const char* name)
{
  pcl::PCLPointField field;
  field.name = name;
  field.offset = static_cast<std::uint32_t>(cloud.point_step);
  field.datatype = pcl::PCLPointField::FLOAT32;
  field.count = 1;
  cloud.fields.push_back(field);
  cloud.point_step += 4;
}

} // namespace detail
} // namespace sgc

template <typename PointInT>
void
SmartGrowingCells<PointInT>::gatherSamples(sgc::Points& samples, pcl::Indices& sample_indices) const
{
  samples.clear();
  sample_indices.clear();
  samples.reserve(indices_->size());
  sample_indices.reserve(indices_->size());
  const auto n = static_cast<pcl::index_t>(input_->size());
  for (const pcl::index_t i : *indices_) {
    if (i < 0 || i >= n)
      continue;
    const PointInT& p = (*input_)[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      continue;
    samples.emplace_back(p.x, p.y, p.z);
    sample_indices.push_back(i);
  }
}

template <typename PointInT>
bool
SmartGrowingCells<PointInT>::grow()
{
  mesh_ = sgc::TriangleMesh();
  if (!input_ || !indices_) {
    PCL_ERROR("[pcl::%s::performReconstruction] No input cloud.\n", getClassName().c_str());
    return false;
  }
  depth_statistics_ = sgc::Statistics();
  statistics_ = sgc::Statistics();
  if (parameters_.depth_image && input_->isOrganized() && input_->width > 1) {
    sgc::DepthImage image = depthImage();
    std::string why;
    if (sgc::isPinholeDepthImage(image, why)) {
      if (!growDepthImage(image))
        return false;
      orientLikeInputNormals();
      return true;
    }
    PCL_DEBUG("[pcl::%s::performReconstruction] The organized cloud is meshed as an unorganized "
              "one, not as a depth image: %s.\n",
              getClassName().c_str(),
              why.c_str());
  }
  // An organized cloud is a depth image: one sheet seen from the sensor.
  sgc::Parameters parameters = parameters_;
  if (parameters.initial_surface == sgc::InitialSurface::automatic && input_->isOrganized())
    parameters.initial_surface = sgc::InitialSurface::sheet;
  // Over the sample budget, the engine reads a uniform subsample of the finite
  // points; otherwise every point indices_ selects.
  std::size_t input_samples = 0;
  const pcl::Indices kept = budgetIndices(parameters, input_samples);
  const pcl::Indices& indices = kept.empty() ? *indices_ : kept;
  if (!incremental_)
    engine_.reset();
  engine_.setParameters(parameters);
  engine_.setViewpoint(input_->sensor_origin_.template head<3>().template cast<double>());
  // The engine reads the points from the cloud: no copy of them in double precision.
  const PointCloud<PointInT>& cloud = *input_;
  const auto n = static_cast<pcl::index_t>(cloud.size());
  engine_.setSamples(indices.size(), [&cloud, &indices, n](std::size_t k) -> Eigen::Vector3d {
    const pcl::index_t i = indices[k];
    if (i < 0 || i >= n)
      return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    return Eigen::Vector3d(cloud[i].x, cloud[i].y, cloud[i].z);
  });
  std::string error;
  const bool ran = engine_.run(mesh_, error);
  statistics_ = engine_.getStatistics();
  statistics_.input_samples = input_samples;
  if (!ran) {
    PCL_ERROR("[pcl::%s::performReconstruction] %s.\n", getClassName().c_str(), error.c_str());
    mesh_ = sgc::TriangleMesh();
    return false;
  }
  if (mesh_.triangles.empty()) {
    PCL_ERROR("[pcl::%s::performReconstruction] The reconstruction produced no triangle.\n",
              getClassName().c_str());
    return false;
  }
  warnAboutInput(statistics_);
  // The samples' memory is free for the output attributes, unless the next run continues.
  if (!incremental_)
    engine_.clear();
  orientLikeInputNormals();
  if (statistics_.topology_abandoned)
    PCL_WARN("[pcl::%s::performReconstruction] Topology learning stalled growth and was "
             "switched off: holes, handles and separate parts were not learnt.\n",
             getClassName().c_str());
  return true;
}

template <typename PointInT>
pcl::Indices
SmartGrowingCells<PointInT>::budgetIndices(sgc::Parameters& parameters, std::size_t& input_samples) const
{
  const auto n = static_cast<pcl::index_t>(input_->size());
  auto finite = [&](pcl::index_t i) {
    if (i < 0 || i >= n)
      return false;
    const PointInT& p = (*input_)[i];
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  };
  input_samples = static_cast<std::size_t>(std::count_if(indices_->begin(), indices_->end(), finite));
  // The finite points are sampled in order, as readPointsSubsampled() samples a file's.
  pcl::Indices kept;
  if (input_->isOrganized() ||
      !sgc::subsampleWithinBudget(parameters, input_samples, *indices_, finite, kept))
    return {};
  PCL_DEBUG("[pcl::%s::performReconstruction] %zu samples are more than the budget of %zu: "
            "training on a uniform random subsample of them.\n",
            getClassName().c_str(),
            input_samples,
            kept.size());
  return kept;
}

template <typename PointInT>
sgc::DepthImage
SmartGrowingCells<PointInT>::depthImage() const
{
  sgc::DepthImage image;
  image.width = input_->width;
  image.height = input_->height;
  image.points.assign(input_->size(), Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
  const auto n = static_cast<pcl::index_t>(input_->size());
  for (const pcl::index_t i : *indices_) {
    if (i < 0 || i >= n)
      continue;
    const PointInT& p = (*input_)[i];
    image.points[i] = Eigen::Vector3d(p.x, p.y, p.z);
  }
  image.sensor_origin = input_->sensor_origin_.template head<3>().template cast<double>();
  image.sensor_orientation = input_->sensor_orientation_.template cast<double>();
  return image;
}

template <typename PointInT>
bool
SmartGrowingCells<PointInT>::growDepthImage(const sgc::DepthImage& image)
{
  std::string error;
  if (!sgc::meshDepthImage(image, parameters_, mesh_, depth_statistics_, error, progress_callback_)) {
    PCL_ERROR("[pcl::%s::performReconstruction] %s.\n", getClassName().c_str(), error.c_str());
    mesh_ = sgc::TriangleMesh();
    return false;
  }
  return true;
}

template <typename PointInT>
void
SmartGrowingCells<PointInT>::warnAboutInput(const sgc::Statistics& s) const
{
  if (s.far_outliers > 0)
    PCL_WARN("[pcl::%s::performReconstruction] Left out %zu far outlier(s), farther from the "
             "bulk of the points than its size (the farthest at %g %g %g); remove them "
             "first, e.g. with pcl::StatisticalOutlierRemoval.\n",
             getClassName().c_str(),
             s.far_outliers,
             s.farthest_outlier.x(),
             s.farthest_outlier.y(),
             s.farthest_outlier.z());
  if (s.target_vertices < s.requested_vertices)
    PCL_WARN("[pcl::%s::performReconstruction] %zu vertices asked for, but the input has only "
             "%zu distinct points: grew %zu.\n",
             getClassName().c_str(),
             s.requested_vertices,
             s.target_vertices,
             s.target_vertices);
}

template <typename PointInT>
void
SmartGrowingCells<PointInT>::orientLikeInputNormals()
{
  // Explicit instantiation compiles every member for every point type: the body is
  // discarded for point types without normals.
  if constexpr (pcl::traits::has_normal_v<PointInT>) {
    sgc::Points samples;
    pcl::Indices sample_indices;
    gatherSamples(samples, sample_indices);
    const std::vector<std::size_t> nearest = nearestSamples(samples);
    sgc::Points reference(mesh_.vertices.size());
    for (std::size_t v = 0; v < nearest.size(); ++v) {
      const PointInT& p = (*input_)[sample_indices[nearest[v]]];
      reference[v] = Eigen::Vector3d(p.normal_x, p.normal_y, p.normal_z);
    }
    const std::size_t flipped = sgc::orientComponentsLike(mesh_, reference);
    if (flipped > 0)
      PCL_DEBUG("[pcl::%s::performReconstruction] %zu component(s) flipped to face like the "
                "input normals.\n",
                getClassName().c_str(),
                flipped);
  }
}

template <typename PointInT>
std::vector<std::size_t>
SmartGrowingCells<PointInT>::nearestSamples(const sgc::Points& samples) const
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(samples.size());
  for (const auto& p : samples)
    cloud->push_back(pcl::PointXYZ(
        static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  pcl::KdTreeFLANN<pcl::PointXYZ> tree(false);
  tree.setInputCloud(cloud);
  std::vector<std::size_t> nearest(mesh_.vertices.size(), 0);
  pcl::Indices k_index(1);
  std::vector<float> k_distance(1);
  for (std::size_t v = 0; v < mesh_.vertices.size(); ++v) {
    const Eigen::Vector3d& q = mesh_.vertices[v];
    const pcl::PointXYZ query(
        static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()));
    if (tree.nearestKSearch(query, 1, k_index, k_distance) == 1)
      nearest[v] = static_cast<std::size_t>(k_index[0]);
  }
  return nearest;
}

template <typename PointInT>
bool
SmartGrowingCells<PointInT>::hasInput() const
{
  if (input_)
    return true;
  PCL_ERROR("[pcl::%s::reconstruct] No input cloud: call setInputCloud() first.\n",
            getClassName().c_str());
  return false;
}

template <typename PointInT>
void
SmartGrowingCells<PointInT>::reconstruct(pcl::PolygonMesh& output)
{
  if (hasInput())
    MeshConstruction<PointInT>::reconstruct(output);
  else
    output = pcl::PolygonMesh();
}

template <typename PointInT>
void
SmartGrowingCells<PointInT>::reconstruct(std::vector<pcl::Vertices>& polygons)
{
  if (hasInput())
    MeshConstruction<PointInT>::reconstruct(polygons);
  else
    polygons.clear();
}

template <typename PointInT>
void
SmartGrowingCells<PointInT>::performReconstruction(pcl::PolygonMesh& output)
{
  // The base class copied the input into output.cloud: replace it.
  pcl::PCLPointCloud2 cloud;
  if (input_)
    cloud.header = input_->header;
  cloud.height = 1;
  cloud.width = 0;
  cloud.is_bigendian = false;
  cloud.is_dense = true;
  cloud.point_step = 0;
  for (const char* name : {"x", "y", "z", "normal_x", "normal_y", "normal_z", "curvature"})
    sgc::detail::addFloatField(cloud, name);

  // Fields taken verbatim from the nearest input sample.
  std::vector<sgc::detail::CopiedField> copied;
  for (const pcl::PCLPointField& field : pcl::getFields<PointInT>()) {
    if (field.name != "rgb" && field.name != "rgba" && field.name != "intensity")
      continue;
    const auto size =
        static_cast<std::uint32_t>(pcl::getFieldSize(field.datatype) * std::max(field.count, 1u));
    pcl::PCLPointField out = field;
    out.offset = cloud.point_step;
    cloud.fields.push_back(out);
    copied.push_back({field.offset, out.offset, size});
    cloud.point_step += size;
  }
  // Keep the points 4-byte aligned like PCL's own clouds.
  cloud.point_step = (cloud.point_step + 3u) & ~3u;

  output.polygons.clear();
  output.cloud = cloud;
  try {
    if (!grow())
      return;

    pcl::Indices sample_indices;
    std::vector<std::size_t> nearest;
    if (!copied.empty()) {
      sgc::Points samples;
      gatherSamples(samples, sample_indices);
      nearest = nearestSamples(samples);
    }

    const std::size_t nv = mesh_.vertices.size();
    const bool have_normals = mesh_.normals.size() == nv;
    const std::vector<float> curvature = sgc::vertexCurvatures(mesh_);
    cloud.width = static_cast<std::uint32_t>(nv);
    cloud.row_step = cloud.point_step * cloud.width;
    cloud.data.assign(static_cast<std::size_t>(cloud.row_step), 0);
    for (std::size_t v = 0; v < nv; ++v) {
      std::uint8_t* out = cloud.data.data() + v * cloud.point_step;
      const Eigen::Vector3d& p = mesh_.vertices[v];
      const Eigen::Vector3d n = have_normals ? mesh_.normals[v] : Eigen::Vector3d::Zero();
      const std::array<float, 7> values{static_cast<float>(p.x()),
                                        static_cast<float>(p.y()),
                                        static_cast<float>(p.z()),
                                        static_cast<float>(n.x()),
                                        static_cast<float>(n.y()),
                                        static_cast<float>(n.z()),
                                        curvature[v]};
      std::memcpy(out, values.data(), sizeof(values));
      if (!copied.empty()) {
        const auto* in =
            reinterpret_cast<const std::uint8_t*>(&(*input_)[sample_indices[nearest[v]]]);
        for (const auto& f : copied)
          std::memcpy(out + f.output_offset, in + f.input_offset, f.size);
      }
    }

    output.polygons.resize(mesh_.triangles.size());
    for (std::size_t f = 0; f < mesh_.triangles.size(); ++f) {
      const sgc::Triangle& t = mesh_.triangles[f];
      output.polygons[f].vertices.assign(t.begin(), t.end());
    }
    output.cloud = std::move(cloud);
  }
  catch (const std::exception& e) {
    PCL_ERROR("[pcl::%s::performReconstruction] %s\n", getClassName().c_str(), e.what());
    mesh_ = sgc::TriangleMesh();
    output.polygons.clear();
    output.cloud.data.clear();
    output.cloud.width = 0;
    output.cloud.row_step = 0;
  }
  catch (...) {
    PCL_ERROR("[pcl::%s::performReconstruction] Unknown error.\n", getClassName().c_str());
    mesh_ = sgc::TriangleMesh();
    output.polygons.clear();
    output.cloud.data.clear();
    output.cloud.width = 0;
    output.cloud.row_step = 0;
  }
}

template <typename PointInT>
void
SmartGrowingCells<PointInT>::performReconstruction(std::vector<pcl::Vertices>& polygons)
{
  polygons.clear();
  try {
    if (!grow())
      return;
    sgc::Points samples;
    pcl::Indices sample_indices;
    gatherSamples(samples, sample_indices);
    const std::vector<std::size_t> nearest = nearestSamples(samples);
    std::set<std::array<pcl::index_t, 3>> seen;
    polygons.reserve(mesh_.triangles.size());
    for (const sgc::Triangle& t : mesh_.triangles) {
      const std::array<pcl::index_t, 3> snapped{sample_indices[nearest[t[0]]],
                                                sample_indices[nearest[t[1]]],
                                                sample_indices[nearest[t[2]]]};
      if (snapped[0] == snapped[1] || snapped[1] == snapped[2] || snapped[0] == snapped[2])
        continue;
      std::array<pcl::index_t, 3> key = snapped;
      std::sort(key.begin(), key.end());
      if (!seen.insert(key).second)
        continue;
      pcl::Vertices face;
      face.vertices.assign(snapped.begin(), snapped.end());
      polygons.push_back(std::move(face));
    }
  }
  catch (const std::exception& e) {
    PCL_ERROR("[pcl::%s::performReconstruction] %s\n", getClassName().c_str(), e.what());
    mesh_ = sgc::TriangleMesh();
    polygons.clear();
  }
  catch (...) {
    PCL_ERROR("[pcl::%s::performReconstruction] Unknown error.\n", getClassName().c_str());
    mesh_ = sgc::TriangleMesh();
    polygons.clear();
  }
}

} // namespace pcl

#define PCL_INSTANTIATE_SmartGrowingCells(T) template class pcl::SmartGrowingCells<T>;
