/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <Eigen/Core>

namespace pcl {
namespace sgc {

/** \brief Barycentric coordinates (wa, wb, wc) of the point of triangle
 * (a, b, c) closest to p, found by the Voronoi regions of the vertices, edges
 * and face. Works for any scalar type. */
template <class Scalar>
Eigen::Matrix<Scalar, 3, 1>
closestPointBarycentric(const Eigen::Matrix<Scalar, 3, 1>& p,
                        const Eigen::Matrix<Scalar, 3, 1>& a,
                        const Eigen::Matrix<Scalar, 3, 1>& b,
                        const Eigen::Matrix<Scalar, 3, 1>& c)
{
  using V = Eigen::Matrix<Scalar, 3, 1>;
  const V ab = b - a;
  const V ac = c - a;
  const V ap = p - a;
  const Scalar d1 = ab.dot(ap);
  const Scalar d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
    return V(1, 0, 0);
  const V bp = p - b;
  const Scalar d3 = ab.dot(bp);
  const Scalar d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
    return V(0, 1, 0);
  const Scalar vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const Scalar t = d1 / (d1 - d3);
    return V(1 - t, t, 0);
  }
  const V cp = p - c;
  const Scalar d5 = ab.dot(cp);
  const Scalar d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
    return V(0, 0, 1);
  const Scalar vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const Scalar t = d2 / (d2 - d6);
    return V(1 - t, 0, t);
  }
  const Scalar va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const Scalar t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return V(0, 1 - t, t);
  }
  const Scalar denom = va + vb + vc;
  if (!(denom > 0))
    return V(1, 0, 0); // degenerate triangle: fall back to a vertex
  const Scalar v = vb / denom;
  const Scalar w = vc / denom;
  return V(1 - v - w, v, w);
}

} // namespace sgc
} // namespace pcl
