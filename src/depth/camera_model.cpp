/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "camera_model.h"

#include <Eigen/Dense>

#include <cmath>
#include <sstream>

namespace pcl {
namespace sgc {
namespace depth {

namespace {

/** Least-squares line pixel = f * t + c over the pairs; the RMS residual in pixels. */
struct LineFit {
  double sum_t = 0, sum_tt = 0, sum_p = 0, sum_tp = 0, sum_pp = 0, n = 0;
  void
  add(double t, double p)
  {
    sum_t += t;
    sum_tt += t * t;
    sum_p += p;
    sum_tp += t * p;
    sum_pp += p * p;
    n += 1;
  }
  bool
  solve(double& f, double& c, double& rms) const
  {
    const double det = n * sum_tt - sum_t * sum_t;
    if (n < 3 || !(std::abs(det) > 0))
      return false;
    f = (n * sum_tp - sum_t * sum_p) / det;
    c = (sum_p - f * sum_t) / n;
    // Residual from the normal equations: sum (p - f t - c)^2.
    const double ss = sum_pp - 2 * f * sum_tp - 2 * c * sum_p + f * f * sum_tt +
                      2 * f * c * sum_t + c * c * n;
    rms = std::sqrt(std::max(0.0, ss) / n);
    return std::isfinite(f) && std::isfinite(c) && f != 0;
  }
};

} // namespace

bool
fitCamera(const DepthImage& image, CameraModel& camera, std::string& error)
{
  camera.origin = image.sensor_origin;
  camera.orientation = image.sensor_orientation.normalized();
  // Centred coordinates keep the sums well conditioned on 640x480 frames.
  const double u0 = 0.5 * image.width, v0 = 0.5 * image.height;
  LineFit fit_u, fit_v;
  std::size_t behind = 0, valid = 0;
  for (std::uint32_t v = 0; v < image.height; ++v)
    for (std::uint32_t u = 0; u < image.width; ++u) {
      const Eigen::Vector3d& p = image.points[std::size_t(v) * image.width + u];
      if (!p.allFinite())
        continue;
      ++valid;
      const Eigen::Vector3d c = camera.toCamera(p);
      if (!(c.z() > 0)) {
        ++behind;
        continue;
      }
      fit_u.add(c.x() / c.z(), u - u0);
      fit_v.add(c.y() / c.z(), v - v0);
    }
  if (behind > 0) {
    std::ostringstream s;
    s << behind << " of " << valid << " points lie behind the sensor (depth <= 0 along its view axis)";
    error = s.str();
    return false;
  }
  double rms_u = 0, rms_v = 0;
  if (!fit_u.solve(camera.fx, camera.cx, rms_u) || !fit_v.solve(camera.fy, camera.cy, rms_v)) {
    error = "the points do not spread over the image enough to fit a camera";
    return false;
  }
  camera.cx += u0;
  camera.cy += v0;
  if (rms_u > 0.1 || rms_v > 0.1) {
    std::ostringstream s;
    s << "the points lie off the pixel rays of a pinhole camera by " << std::max(rms_u, rms_v)
      << " pixels (RMS)";
    error = s.str();
    return false;
  }
  return true;
}

} // namespace depth
} // namespace sgc
} // namespace pcl
