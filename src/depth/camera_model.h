/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/depth_image.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

namespace pcl {
namespace sgc {
namespace depth {

/** \brief The pinhole camera a depth frame was taken with, fitted to its
 * points: pixel (u, v) = (column, row) sees the ray through
 * ((u - cx) / fx, (v - cy) / fy, 1) in the camera frame. */
struct CameraModel {
  double fx = 1.0, fy = 1.0, cx = 0.0, cy = 0.0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

  /** \brief A cloud point in the camera frame. */
  Eigen::Vector3d
  toCamera(const Eigen::Vector3d& p) const
  {
    return orientation.conjugate() * (p - origin);
  }
  /** \brief The cloud point at depth z (camera frame) on the ray of (u, v). */
  Eigen::Vector3d
  pointAt(double u, double v, double z) const
  {
    const Eigen::Vector3d c((u - cx) / fx * z, (v - cy) / fy * z, z);
    return orientation * c + origin;
  }
  /** \brief Lateral size of one pixel at depth z, input units. */
  double
  pixelSize(double z) const
  {
    return z / std::sqrt(std::abs(fx * fy));
  }
};

/** \brief Fits the camera to the frame's valid points (linear least squares
 * of u on x/z and of v on y/z in the sensor's frame). \return false with the
 * reason in error when the points lie behind the sensor or off the pixel rays
 * of any pinhole camera by more than a tenth of a pixel (RMS): then the cloud
 * is not one depth image. */
bool
fitCamera(const DepthImage& image, CameraModel& camera, std::string& error);

} // namespace depth
} // namespace sgc
} // namespace pcl
