/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "depth_field.h"

#include <cstdint>
#include <vector>

namespace pcl {
namespace sgc {
namespace depth {

/** \brief The frame cut into pieces of surface: pixels joined where their
 * inverse depths differ by at most jump_sigmas noise sigmas. */
struct Regions {
  std::vector<std::int32_t> label; ///< per pixel: region, or -1 (no depth, or dropped)
  std::vector<std::size_t> pixels; ///< per region, pixel count, largest first
  std::size_t dropped_pixels = 0;  ///< pixels of the regions smaller than min_pixels
  std::size_t dropped_regions = 0; ///< regions smaller than min_pixels
};

/** \brief When two points of a depth image, pixels apart in the image, lie on
 * two surfaces: their inverse depths differ both by more than the noise
 * allows (noise_limit x unit per pixel: jump sigmas times the noise
 * coefficient) and by more than a surface seen at up to 75 degrees from
 * head-on can change (the segment between them within 15 degrees of the
 * line of sight: |dw| > cot(15 deg) x w / f per pixel, f the focal length in
 * pixels), as OrganizedFastMesh's shadow test asks. The noise term keeps a
 * noisy surface whole; the angle term cuts jumps in frames with little
 * noise, and keeps steep but real slopes there. */
struct JumpRule {
  double noise_limit = 0; ///< jump sigmas x noise coefficient
  double edge_slope = 0;  ///< cot(15 deg) / focal length in pixels

  bool
  apart(double wa, double unit_a, double wb, double unit_b, double pixels) const
  {
    const double d = wa > wb ? wa - wb : wb - wa;
    const double unit = unit_a > unit_b ? unit_a : unit_b;
    const double w = wa > wb ? wa : wb;
    return d > noise_limit * unit * pixels && d > edge_slope * w * pixels;
  }
};

/** \brief Whether neighbouring pixels a and b lie on one piece of surface: b
 * has a depth and rule does not set them apart. */
inline bool
joined(const DepthField& f, std::size_t a, std::size_t b, const JumpRule& rule)
{
  return f.isValid(b) && !rule.apart(f.w[a], f.unit[a], f.w[b], f.unit[b], 1.0);
}

/** \brief Labels the connected pieces of the frame (4-neighbourhood), the
 * largest first, and drops those with fewer than min_pixels pixels: flying
 * pixels between foreground and background, and specks too small to carry a
 * triangle. Neighbours are joined unless rule sets them apart. */
Regions
findRegions(const DepthField& field, const JumpRule& rule, std::size_t min_pixels);

} // namespace depth
} // namespace sgc
} // namespace pcl
