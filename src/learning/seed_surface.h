/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief The best-fit plane of a point set: its centroid, two in-plane axes
 * and the normal (the direction of least variance), right-handed. */
struct PrincipalPlane {
  Eigen::Vector3f centre;
  Eigen::Vector3f u;
  Eigen::Vector3f v;
  Eigen::Vector3f normal;
  /// Variance of the points (squared length) along normal, v and u: ascending.
  Eigen::Vector3f variance;
};

/** \brief Principal plane of points (at least one).
 *
 * Hand-written rather than pcl::computeMeanAndCovarianceMatrix +
 * pcl::eigen33: the callers hold small patches as Eigen vectors (a
 * pcl::PointCloud would be a copy per patch, once per block of samples and
 * per feature test), and the two-pass double-precision covariance here is
 * what every mesh so far was made with: PCL's one-pass covariance rounds
 * differently, which changes the seed and the crease planes' last bits and
 * so the meshes. */
PrincipalPlane
principalPlane(const std::vector<Eigen::Vector3f>& points);

/** \brief Point i of a set that is not held as a vector (the training samples). */
using PointAt = std::function<Eigen::Vector3f(std::size_t)>;

/** \brief principalPlane() of the count points point(0), ..., point(count - 1). */
PrincipalPlane
principalPlane(std::size_t count, const PointAt& point);

/** \brief How much of the point set lies in two or more layers above its
 * principal plane: the share of the square cells of side `cell` over the
 * plane, among those holding at least four points, whose points' heights
 * above the plane leave a gap wider than `gap` when sorted.
 *
 * About 0 for a height field over the plane (a depth image, a terrain, an
 * open wavy patch: one sheet of surface), close to 1 for a closed surface
 * (every cell sees a near and a far side); 1 when fewer than 16 cells hold
 * four points (too few to tell) or when cell is not a positive normal
 * float. cell and gap are in the points' units. */
double
layeredShare(const std::vector<Eigen::Vector3f>& points,
             const PrincipalPlane& plane,
             float cell,
             float gap);

/** \brief layeredShare() of the count points point(0), ..., point(count - 1),
 * with about 8 bytes a point beside them. */
double
layeredShare(std::size_t count,
             const PointAt& point,
             const PrincipalPlane& plane,
             float cell,
             float gap);

} // namespace sgc
} // namespace pcl
