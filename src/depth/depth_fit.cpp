/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "depth_fit.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace sgc {
namespace depth {

namespace {

/** The channels of one pixel; coordinates relative to the image centre keep
 * the tables' sums well conditioned. */
void
pixelChannels(double x, double y, double w, double weight, double* c)
{
  c[0] = 1;
  c[1] = weight;
  c[2] = weight * x;
  c[3] = weight * y;
  c[4] = weight * x * x;
  c[5] = weight * x * y;
  c[6] = weight * y * y;
  c[7] = weight * w;
  c[8] = weight * x * w;
  c[9] = weight * y * w;
  c[10] = weight * w * w;
}

} // namespace

DepthFitter::DepthFitter(const DepthField& field,
                         const Regions& regions,
                         std::int32_t region,
                         double noise,
                         double fit_sigmas,
                         double grow_sigmas,
                         const JumpRule& rule)
: field_(field)
, regions_(regions)
, region_(region)
, rule_(rule)
, noise_(noise)
, fit_sigmas_(fit_sigmas)
, grow_sigmas_(grow_sigmas)
{
  int u_max = -1, v_max = -1;
  u_min_ = int(field.width);
  v_min_ = int(field.height);
  for (std::uint32_t v = 0; v < field.height; ++v)
    for (std::uint32_t u = 0; u < field.width; ++u)
      if (regions.label[field.index(u, v)] == region) {
        u_min_ = std::min(u_min_, int(u));
        u_max = std::max(u_max, int(u));
        v_min_ = std::min(v_min_, int(v));
        v_max = std::max(v_max, int(v));
      }
  if (u_max < 0)
    return;
  width_ = u_max - u_min_ + 1;
  height_ = v_max - v_min_ + 1;
  u_centre_ = u_min_ + 0.5 * width_;
  v_centre_ = v_min_ + 0.5 * height_;
  const std::size_t stride = std::size_t(width_) + 1;
  table_.assign(stride * (std::size_t(height_) + 1), {});
  for (int y = 0; y < height_; ++y) {
    std::array<double, kChannels> row{};
    for (int x = 0; x < width_; ++x) {
      const std::size_t i = field.index(std::uint32_t(x + u_min_), std::uint32_t(y + v_min_));
      if (regions.label[i] == region) {
        Sums one;
        addPixel(i, one);
        for (int k = 0; k < kChannels; ++k)
          row[k] += one.s[k];
      }
      const auto& above = table_[std::size_t(y) * stride + x + 1];
      auto& cell = table_[std::size_t(y + 1) * stride + x + 1];
      for (int k = 0; k < kChannels; ++k)
        cell[k] = above[k] + row[k];
    }
  }
}

DepthFitter::Sums
DepthFitter::boxSums(int u0, int v0, int u1, int v1) const
{
  // Image pixels u0..u1-1, v0..v1-1, clipped to the bounding box.
  u0 = std::clamp(u0 - u_min_, 0, width_);
  u1 = std::clamp(u1 - u_min_, 0, width_);
  v0 = std::clamp(v0 - v_min_, 0, height_);
  v1 = std::clamp(v1 - v_min_, 0, height_);
  const std::size_t stride = std::size_t(width_) + 1;
  const auto& a = table_[std::size_t(v1) * stride + u1];
  const auto& b = table_[std::size_t(v0) * stride + u1];
  const auto& c = table_[std::size_t(v1) * stride + u0];
  const auto& d = table_[std::size_t(v0) * stride + u0];
  Sums s;
  for (int k = 0; k < kChannels; ++k)
    s.s[k] = a[k] - b[k] - c[k] + d[k];
  return s;
}

bool
DepthFitter::solvePlane(const Sums& sums, double u, double v, double r, double& w, double& rms) const
{
  const auto& s = sums.s;
  const double n = std::round(s[0]);
  if (n < 6)
    return false;
  // Moments about (x0, y0), the query point relative to the box centre.
  const double x0 = u - u_centre_, y0 = v - v_centre_;
  const double sw = s[1];
  const double sx = s[2] - x0 * sw, sy = s[3] - y0 * sw;
  // The pixels must surround the query point, not lie off to one side:
  // a plane extrapolated from a strip is no fit.
  if (std::hypot(sx / sw, sy / sw) > 0.6 * r)
    return false;
  const double sxx = s[4] - 2 * x0 * s[2] + x0 * x0 * sw;
  const double sxy = s[5] - x0 * s[3] - y0 * s[2] + x0 * y0 * sw;
  const double syy = s[6] - 2 * y0 * s[3] + y0 * y0 * sw;
  const double sz = s[7], sxz = s[8] - x0 * s[7], syz = s[9] - y0 * s[7];
  Eigen::Matrix3d a;
  a << sw, sx, sy, sx, sxx, sxy, sy, sxy, syy;
  const Eigen::Vector3d b(sz, sxz, syz);
  Eigen::LDLT<Eigen::Matrix3d> ldlt(a);
  if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-9))
    return false;
  const Eigen::Vector3d p = ldlt.solve(b);
  const double ss = s[10] - 2 * p.dot(b) + p.dot(a * p); // weighted residual, in noise units^2
  w = p[0];
  rms = std::sqrt(std::max(0.0, ss) / (n - 3));
  return std::isfinite(w) && w > 0;
}

void
DepthFitter::addPixel(std::size_t i, Sums& sums) const
{
  double c[kChannels];
  const double unit = field_.unit[i];
  const double x = double(i % field_.width) - u_centre_, y = double(i / field_.width) - v_centre_;
  pixelChannels(x, y, field_.w[i], 1.0 / (unit * unit), c);
  for (int k = 0; k < kChannels; ++k)
    sums.s[k] += c[k];
}

DepthFitter::Sums
DepthFitter::windowSums(double u, double v, double r) const
{
  return boxSums(int(std::floor(u - r + 0.5)),
                 int(std::floor(v - r + 0.5)),
                 int(std::floor(u + r + 0.5)) + 1,
                 int(std::floor(v + r + 0.5)) + 1);
}

std::size_t
DepthFitter::nearestPixel(double u, double v, double max_r) const
{
  const int cu = int(std::lround(u)), cv = int(std::lround(v));
  std::size_t best = SIZE_MAX;
  double best_d = max_r * max_r;
  const int reach = int(std::ceil(max_r));
  for (int y = std::max(cv - reach, v_min_); y <= std::min(cv + reach, v_min_ + height_ - 1); ++y)
    for (int x = std::max(cu - reach, u_min_); x <= std::min(cu + reach, u_min_ + width_ - 1); ++x) {
      const std::size_t i = field_.index(std::uint32_t(x), std::uint32_t(y));
      const double d = (x - u) * (x - u) + (y - v) * (y - v);
      if (regions_.label[i] == region_ && d <= best_d) {
        if (d == best_d && best != SIZE_MAX && i > best)
          continue; // ties: the first pixel in row order
        best = i;
        best_d = d;
      }
    }
  return best;
}

DepthFitter::Sums
DepthFitter::sideSums(std::size_t seed, double u, double v, double r) const
{
  const int u0 = std::max(int(std::floor(u - r + 0.5)), 0), u1 = std::min(int(std::floor(u + r + 0.5)), int(field_.width) - 1);
  const int v0 = std::max(int(std::floor(v - r + 0.5)), 0), v1 = std::min(int(std::floor(v + r + 0.5)), int(field_.height) - 1);
  const int w = u1 - u0 + 1;
  Sums sums;
  if (w <= 0 || v1 < v0)
    return sums;
  std::vector<char> seen(std::size_t(w) * (v1 - v0 + 1), 0);
  auto local = [&](std::size_t i) { return std::size_t(int(i / field_.width) - v0) * w + (int(i % field_.width) - u0); };
  std::vector<std::size_t> stack(1, seed);
  seen[local(seed)] = 1;
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    addPixel(i, sums);
    const int x = int(i % field_.width), y = int(i / field_.width);
    const std::size_t next[4] = {x > u0 ? i - 1 : i, x < u1 ? i + 1 : i,
                                 y > v0 ? i - field_.width : i, y < v1 ? i + field_.width : i};
    for (const std::size_t j : next)
      if (j != i && !seen[local(j)] && regions_.label[j] == region_ && joined(field_, i, j, rule_)) {
        seen[local(j)] = 1;
        stack.push_back(j);
      }
  }
  return sums;
}

double
DepthFitter::fit(double u, double v, double r0, double* pixels) const
{
  if (table_.empty())
    return 0;
  const double first = std::max(r0, 1.5);
  const std::size_t seed = nearestPixel(u, v, 8 * first);
  if (seed == SIZE_MAX)
    return 0;
  // The first window: the seed's side of any jump, grown until it holds enough pixels.
  double w0 = 0, rms = 0, r = first;
  Sums sums;
  const double seed_r = std::hypot(double(seed % field_.width) - u, double(seed / field_.width) - v);
  r = std::max(r, seed_r + 1.0);
  for (int grow = 0; grow < 4 && w0 == 0; ++grow, r *= 2) {
    sums = sideSums(seed, u, v, r);
    solvePlane(sums, u, v, 2 * r, w0, rms);
  }
  if (w0 == 0)
    return 0;
  double count = sums.s[0];
  // Larger windows while the surface stays a plane within the noise: the
  // residual within fit_sigmas sigmas, and the fitted depth within
  // grow_sigmas sigmas of the smaller window's (a curved surface moves it).
  const double limit = fit_sigmas_ * noise_;
  const double unit = sums.s[1] > 0 ? std::sqrt(sums.s[0] / sums.s[1]) : 1.0; // RMS unit of the pixels
  double best = w0;
  for (; r <= 2.0 * std::max(width_, height_); r *= 2) {
    double w = 0;
    sums = windowSums(u, v, r);
    if (!solvePlane(sums, u, v, r, w, rms) || rms > limit || std::abs(w - best) > grow_sigmas_ * noise_ * unit)
      break;
    best = w;
    count = sums.s[0];
  }
  if (pixels)
    *pixels = count;
  return best;
}

} // namespace depth
} // namespace sgc
} // namespace pcl
