/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <Eigen/Core>

namespace pcl {
namespace sgc {

/** \brief x rounded to the nearest float (as float32 files and pcl::PointXYZ
 * store it), returned as a double. Not p.cast<float>().cast<double>(): g++ 12.2
 * at -O2 and above (its SLP vectorizer) drops a vectorized double -> float ->
 * double round trip, so that expression on an Eigen::Vector3d, and even three
 * scalar casts side by side, came back unrounded in x and y (measured with the
 * Debian 12 compiler). The volatile float keeps the rounding. */
inline double
roundedToFloat(double x)
{
  volatile float rounded = static_cast<float>(x);
  return static_cast<double>(rounded);
}

/** \brief Each coordinate of p rounded to the nearest float (see above). */
inline Eigen::Vector3d
roundedToFloat(const Eigen::Vector3d& p)
{
  return {roundedToFloat(p.x()), roundedToFloat(p.y()), roundedToFloat(p.z())};
}

} // namespace sgc
} // namespace pcl
