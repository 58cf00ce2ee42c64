/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "depth_field.h"
#include "depth_regions.h"

#include <array>
#include <vector>

namespace pcl {
namespace sgc {
namespace depth {

/** \brief The inverse depth of the surface at any image position, fitted to
 * the pixels around it with the largest window the noise allows.
 *
 * At (u, v) a plane in inverse depth (exact for a plane in space) is fitted
 * by least squares to the valid pixels of a square window of half-width r,
 * r = r0, 2 r0, 4 r0, ...: the window grows while the fit's RMS residual
 * stays within fit_sigmas noise sigmas, so flat parts average thousands of
 * pixels and curved parts few. The sums come from summed-area tables, so a
 * window costs the same at any size. Where even the smallest window spans a
 * depth jump, the fit takes only the pixels of the vertex's own region. */
class DepthFitter {
public:
  DepthFitter(const DepthField& field,
              const Regions& regions,
              std::int32_t region,
              double noise,
              double fit_sigmas,
              double grow_sigmas,
              const JumpRule& rule);

  /** \brief Fitted inverse depth at (u, v) (pixel coordinates), smallest
   * window half-width r0 pixels; 0 when no window up to 64 r0 holds enough of
   * the region's pixels around (u, v). pixels, when given, receives the
   * number of pixels the fit took (its weight: the fit's variance is about
   * noise^2 / pixels). */
  double
  fit(double u, double v, double r0, double* pixels = nullptr) const;

private:
  static constexpr int kChannels = 11; // count, sum of weights, u, v, uu, uv, vv, w, uw, vw, ww
  struct Sums {
    std::array<double, kChannels> s{};
  };
  Sums
  boxSums(int u0, int v0, int u1, int v1) const;
  bool
  solvePlane(const Sums& sums, double u, double v, double r, double& w, double& rms) const;
  /** The sums of the pixels reachable from seed within the window of half-width r. */
  Sums
  sideSums(std::size_t seed, double u, double v, double r) const;
  /** The region's pixel nearest (u, v) within max_r pixels, or SIZE_MAX. */
  std::size_t
  nearestPixel(double u, double v, double max_r) const;
  void
  addPixel(std::size_t i, Sums& sums) const;
  Sums
  windowSums(double u, double v, double r) const;

  const DepthField& field_;
  const Regions& regions_;
  std::int32_t region_;
  JumpRule rule_;
  double noise_;
  double fit_sigmas_;
  double grow_sigmas_;
  int u_min_ = 0, v_min_ = 0, width_ = 0, height_ = 0; ///< the region's bounding box
  double u_centre_ = 0, v_centre_ = 0;
  std::vector<std::array<double, kChannels>> table_; ///< (width_ + 1) x (height_ + 1)
};

} // namespace depth
} // namespace sgc
} // namespace pcl
