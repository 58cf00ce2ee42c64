/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "camera_model.h"

#include <pcl_sgc/parameters.h>

#include <cstdint>
#include <vector>

namespace pcl {
namespace sgc {
namespace depth {

/** \brief A depth frame as inverse depth w = 1 / z over the pixel grid (z
 * along the camera's view axis). Inverse depth is what a triangulating
 * sensor measures (it is proportional to disparity): its noise is the same
 * at every depth there, and a plane is linear in it, so local fits are
 * linear least squares. */
struct DepthField {
  std::uint32_t width = 0, height = 0;
  std::vector<float> w;       ///< inverse depth per pixel, 0 where invalid
  std::vector<float> unit;    ///< the noise model's sigma of w per pixel, over its coefficient
  std::size_t valid = 0;      ///< pixels with a depth

  std::size_t
  index(std::uint32_t u, std::uint32_t v) const
  {
    return std::size_t(v) * width + u;
  }
  bool
  isValid(std::size_t i) const
  {
    return w[i] > 0;
  }
};

/** \brief The inverse depth of every pixel whose point is finite and in front
 * of the camera, and each pixel's noise unit under the model. */
DepthField
makeDepthField(const DepthImage& image, const CameraModel& camera, DepthNoiseModel model);

/** \brief The noise of the frame's inverse depth, as the coefficient a of the
 * model (sigma_w = a x unit): the median, over 9 x 9 pixel tiles with at
 * least 60 valid pixels, of the RMS scatter of w about the tile's best plane
 * (in units), but at least a third of the depth quantization step seen in
 * the frame (the smallest common non-zero difference of w between
 * neighbouring pixels): Kinect-like sensors quantize disparity, and their
 * depth correlates over neighbouring pixels, so flat tiles can show no
 * scatter at all; and at least a millionth of the median inverse depth (in
 * units). \return 0 when no tile qualifies. */
double
estimateNoise(const DepthField& field);

/** \brief The area, in pixels, over which the frame's depth errors are
 * correlated: a fit to n pixels averages about n / area independent errors.
 * 1 for independent pixels (a rendered frame with white noise); a Kinect
 * matches its speckle pattern over a window of pixels and quantizes
 * disparity into terraces, so its errors are shared by neighbouring pixels.
 * Measured as the median, over whole 48 x 48 pixel tiles whose RMS scatter
 * about their best plane is within 2 noise sigmas (noise: the coefficient of
 * estimateNoise(); tiles over jumps or curved surfaces show the surface, not
 * the noise), of the variance
 * of the mean residual of 12 x 12 blocks about the tile's best plane, times
 * the block's pixels, over the variance of one pixel's residual (1 for
 * independent errors, 144 for errors shared by a whole block), clamped to
 * [1, 144]. \return 1 when no tile qualifies. */
double
estimateCorrelationArea(const DepthField& field, double noise);

} // namespace depth
} // namespace sgc
} // namespace pcl
