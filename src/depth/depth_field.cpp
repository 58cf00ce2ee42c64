/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "depth_field.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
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

/** The median of measure(u0, v0, value) over the frame's size x size tiles
 * that give a value. \return false when none does. */
template <typename Measure>
bool
medianOverTiles(const DepthField& f, std::uint32_t size, const Measure& measure, double& median)
{
  std::vector<double> values;
  for (std::uint32_t v = 0; v + size <= f.height; v += size)
    for (std::uint32_t u = 0; u + size <= f.width; u += size) {
      double value = 0;
      if (measure(u, v, value))
        values.push_back(value);
    }
  if (values.empty())
    return false;
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  median = values[mid];
  return true;
}

} // namespace

double
estimateNoise(const DepthField& f)
{
  constexpr std::uint32_t tile = 9;
  double scatter = 0;
  const auto measure = [&](std::uint32_t u, std::uint32_t v, double& rms) {
    return tileScatter(f, u, v, tile, rms);
  };
  if (!medianOverTiles(f, tile, measure, scatter))
    return 0.0;
  // A frame without noise (rendered, or quantized to flat terraces) still
  // gets a positive noise: a millionth of its median inverse depth.
  std::vector<float> w;
  for (std::size_t i = 0; i < f.w.size(); i += 7)
    if (f.isValid(i))
      w.push_back(f.w[i] / f.unit[i]);
  std::nth_element(w.begin(), w.begin() + w.size() / 2, w.end());
  return std::max({scatter, quantizationStep(f) / 3.0, 1e-6 * double(w[w.size() / 2])});
}

namespace {

/** Block side, pixels. A Kinect's errors stay correlated beyond any block
 * tried (the office frame reads 13.1 pixels with 6 x 6 blocks, 19.4 with
 * 8 x 8, 30.3 with 12 x 12), so the estimate is a lower bound for the fits,
 * which mostly take windows of 20-180 pixels' side; 12 keeps enough whole
 * tiles on a frame with holes (docs/algorithm.md, Depth images). */
constexpr std::uint32_t kBlock = 12;
constexpr std::uint32_t kBlocksPerSide = 4; ///< a tile holds 4 x 4 blocks
constexpr double kMaxTileSigmas = 2.0;      ///< tiles scattered more are no noise sample

/** The correlation area of one tile (see estimateCorrelationArea()). */
bool
tileCorrelation(const DepthField& f, std::uint32_t u0, std::uint32_t v0, double noise, double& area)
{
  constexpr std::uint32_t size = kBlock * kBlocksPerSide;
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (std::uint32_t v = v0; v < v0 + size; ++v)
    for (std::uint32_t u = u0; u < u0 + size; ++u) {
      const std::size_t i = f.index(u, v);
      if (!f.isValid(i))
        return false; // whole tiles only: no block short of pixels
      const Eigen::Vector3d a(1.0, double(u) - u0, double(v) - v0);
      ata += a * a.transpose();
      atb += a * (f.w[i] / f.unit[i]);
    }
  const Eigen::Vector3d x = ata.ldlt().solve(atb);
  double pixel_ss = 0;
  std::array<double, kBlocksPerSide * kBlocksPerSide> block{};
  for (std::uint32_t v = v0; v < v0 + size; ++v)
    for (std::uint32_t u = u0; u < u0 + size; ++u) {
      const std::size_t i = f.index(u, v);
      const double plane = x[0] + x[1] * (double(u) - u0) + x[2] * (double(v) - v0);
      const double r = f.w[i] / f.unit[i] - plane;
      pixel_ss += r * r;
      const std::uint32_t b = ((v - v0) / kBlock) * kBlocksPerSide + (u - u0) / kBlock;
      block[b] += r / double(kBlock * kBlock);
    }
  double block_ss = 0;
  for (const double m : block)
    block_ss += m * m;
  // Variances with the plane's three degrees of freedom taken out.
  const double pixel_var = pixel_ss / double(size * size - 3);
  const double block_var = block_ss / double(block.size() - 3);
  // A flat terrace shows nothing; a tile over a jump or a curved surface
  // (residual beyond kMaxTileSigmas noise sigmas) shows the surface.
  if (!(pixel_var > 0) || pixel_var > std::pow(kMaxTileSigmas * noise, 2))
    return false;
  area = block_var * double(kBlock * kBlock) / pixel_var;
  return std::isfinite(area);
}

} // namespace

double
estimateCorrelationArea(const DepthField& f, double noise)
{
  double area = 1.0;
  const auto measure = [&](std::uint32_t u, std::uint32_t v, double& a) {
    return tileCorrelation(f, u, v, noise, a);
  };
  if (!medianOverTiles(f, kBlock * kBlocksPerSide, measure, area))
    return 1.0;
  return std::clamp(area, 1.0, double(kBlock * kBlock));
}

} // namespace depth
} // namespace sgc
} // namespace pcl
