/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/engine.h>
#include <pcl_sgc/parameters.h>
#include <pcl_sgc/types.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <string>

namespace pcl {
namespace sgc {

/** \brief One depth frame: the points of an organized cloud, row by row, a
 * non-finite point where the sensor saw nothing, and the sensor's pose (PCL's
 * sensor_origin_ and sensor_orientation_: camera frame to cloud frame). */
struct DepthImage {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  Points points; ///< width x height, row-major
  Eigen::Vector3d sensor_origin = Eigen::Vector3d::Zero();
  Eigen::Quaterniond sensor_orientation = Eigen::Quaterniond::Identity();
};

/** \brief Whether the frame's valid points lie on the pixel rays of one
 * pinhole camera at its sensor pose (to a tenth of a pixel, RMS), in front
 * of it: what meshDepthImage() needs. An organized cloud made otherwise (an
 * orthographic grid, a spinning LiDAR's rings) is not. \return false with
 * the reason in why. */
bool
isPinholeDepthImage(const DepthImage& image, std::string& why);

/** \brief Meshes a depth frame as the height field it is (docs/algorithm.md,
 * "Depth images"): the network is trained over the image, every vertex stays
 * on its pixel ray at the depth fitted to the pixels around it, so every
 * triangle faces the sensor and no two triangles can intersect; the network
 * is cut where neighbouring pixels jump in depth by more than the sensor's
 * noise allows (parameters' depth_noise_model and depth_noise), so shadows
 * stay open and separate objects separate.
 *
 * parameters.target_vertices counts the vertices of the whole frame (0 =
 * derived from the number of valid pixels as for any cloud); the topology,
 * sharp-feature and granularity switches do not apply. The callback, when
 * set, sees the progress of the whole frame and may cancel.
 * \return false with a reason in error when the frame is not a pinhole depth
 * image (its rays do not fit one camera), has too few valid pixels, or the
 * parameters are invalid; out is then empty. */
bool
meshDepthImage(const DepthImage& image,
               const Parameters& parameters,
               TriangleMesh& out,
               Statistics& statistics,
               std::string& error,
               const ProgressCallback& callback = ProgressCallback());

} // namespace sgc
} // namespace pcl
