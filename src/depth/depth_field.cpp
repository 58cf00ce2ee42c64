/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "depth_field.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace sgc {
namespace depth {

DepthField
makeDepthField(const DepthImage& image, const CameraModel& camera, DepthNoiseModel model)
{
  DepthField f;
  f.width = image.width;
  f.height = image.height;
  f.w.assign(image.points.size(), 0.0f);
  f.unit.assign(image.points.size(), 0.0f);
  for (std::size_t i = 0; i < image.points.size(); ++i) {
    const Eigen::Vector3d& p = image.points[i];
    if (!p.allFinite())
      continue;
    const double z = camera.toCamera(p).z();
    if (!(z > 0))
      continue;
    f.w[i] = static_cast<float>(1.0 / z);
    // sigma_z = a z^2 gives sigma_w = a; sigma_z = a gives sigma_w = a / z^2.
    f.unit[i] = model == DepthNoiseModel::time_of_flight ? static_cast<float>(1.0 / (z * z)) : 1.0f;
    ++f.valid;
  }
  return f;
}

namespace {

/** RMS of the tile's w about its least-squares plane in (u, v), in noise units. */
bool
tileScatter(const DepthField& f, std::uint32_t u0, std::uint32_t v0, std::uint32_t size, double& rms)
{
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  double btb = 0, n = 0, unit = 0;
  for (std::uint32_t v = v0; v < v0 + size; ++v)
    for (std::uint32_t u = u0; u < u0 + size; ++u) {
      const std::size_t i = f.index(u, v);
      if (!f.isValid(i))
        continue;
      const Eigen::Vector3d a(1.0, double(u) - u0, double(v) - v0);
      ata += a * a.transpose();
      atb += a * f.w[i];
      btb += double(f.w[i]) * f.w[i];
      unit += f.unit[i];
      n += 1;
    }
  if (n < 60)
    return false;
  const Eigen::Vector3d x = ata.ldlt().solve(atb);
  const double ss = btb - 2 * x.dot(atb) + x.dot(ata * x);
  rms = std::sqrt(std::max(0.0, ss) / (n - 3)) / (unit / n);
  return std::isfinite(rms);
}

/** The depth quantization step in w: the median of the non-zero differences
 * of w between horizontal neighbours that are below the 25th percentile of
 * all non-zero differences (steps of one level, not slopes or jumps). */
double
quantizationStep(const DepthField& f)
{
  std::vector<float> steps;
  for (std::uint32_t v = 0; v < f.height; v += 2)
    for (std::uint32_t u = 0; u + 1 < f.width; ++u) {
      const std::size_t i = f.index(u, v);
      if (!f.isValid(i) || !f.isValid(i + 1))
        continue;
      const float d = std::abs(f.w[i + 1] - f.w[i]) / f.unit[i];
      if (d > 0)
        steps.push_back(d);
    }
  // Too few steps to be quantization (a frame with no noise, whose only
  // differences are its jumps).
  if (steps.size() < 100 || steps.size() < f.valid / 200)
    return 0.0;
  const std::size_t q = steps.size() / 4;
  std::nth_element(steps.begin(), steps.begin() + q, steps.end());
  steps.resize(q + 1);
  std::nth_element(steps.begin(), steps.begin() + q / 2, steps.end());
  return steps[q / 2];
}

} // namespace

double
estimateNoise(const DepthField& f)
{
  constexpr std::uint32_t tile = 9;
  std::vector<double> scatter;
  for (std::uint32_t v = 0; v + tile <= f.height; v += tile)
    for (std::uint32_t u = 0; u + tile <= f.width; u += tile) {
      double rms = 0;
      if (tileScatter(f, u, v, tile, rms))
        scatter.push_back(rms);
    }
  if (scatter.empty())
    return 0.0;
  const std::size_t mid = scatter.size() / 2;
  std::nth_element(scatter.begin(), scatter.begin() + mid, scatter.end());
  // A frame without noise (rendered, or quantized to flat terraces) still
  // gets a positive noise: a millionth of its median inverse depth.
  std::vector<float> w;
  for (std::size_t i = 0; i < f.w.size(); i += 7)
    if (f.isValid(i))
      w.push_back(f.w[i] / f.unit[i]);
  std::nth_element(w.begin(), w.begin() + w.size() / 2, w.end());
  return std::max({scatter[mid], quantizationStep(f) / 3.0, 1e-6 * double(w[w.size() / 2])});
}

} // namespace depth
} // namespace sgc
} // namespace pcl
