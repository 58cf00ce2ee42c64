/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "learning/seed_surface.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace pcl {
namespace sgc {
namespace {

constexpr std::size_t kMinCellPoints = 4;
constexpr std::size_t kMinCells = 16; // fewer cells of kMinCellPoints tell nothing
constexpr double kMaxIndex = 1 << 30;  // cell indices are clamped to +-2^30

/** Cell key of in-plane coordinates: two 32-bit cell indices, offset so
 * that negative indices sort before positive ones, clamped to 2^30 cells on
 * either side of the centre. */
std::uint64_t
cellKey(float a, float b, float cell)
{
  const auto index = [cell](float x) {
    const double i = std::clamp(std::floor(static_cast<double>(x) / cell), -kMaxIndex, kMaxIndex);
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(i) + (std::int64_t{1} << 31));
  };
  return (index(a) << 32) | index(b);
}

/** True when sorted heights leave a gap wider than `gap`. */
bool
hasGap(const std::vector<std::pair<std::uint64_t, float>>& keyed,
       std::size_t begin,
       std::size_t end,
       float gap)
{
  for (std::size_t i = begin + 1; i < end; ++i)
    if (keyed[i].second - keyed[i - 1].second > gap)
      return true;
  return false;
}

/** Share of the cells (of at least kMinCellPoints) with a height gap. */
double
layeredShare(std::vector<std::pair<std::uint64_t, float>> keyed, float gap)
{
  std::sort(keyed.begin(), keyed.end());
  std::size_t cells = 0;
  std::size_t layered = 0;
  for (std::size_t begin = 0; begin < keyed.size();) {
    std::size_t end = begin + 1;
    while (end < keyed.size() && keyed[end].first == keyed[begin].first)
      ++end;
    if (end - begin >= kMinCellPoints) {
      ++cells;
      if (hasGap(keyed, begin, end, gap))
        ++layered;
    }
    begin = end;
  }
  if (cells < kMinCells)
    return 1.0;
  return static_cast<double>(layered) / static_cast<double>(cells);
}

} // namespace

PrincipalPlane
principalPlane(const std::vector<Eigen::Vector3f>& points)
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points)
    mean += p.cast<double>();
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d d = p.cast<double>() - mean;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  const Eigen::Matrix3d axes = solver.eigenvectors(); // columns by ascending variance
  PrincipalPlane plane;
  plane.centre = mean.cast<float>();
  plane.u = axes.col(2).cast<float>();
  plane.v = axes.col(1).cast<float>();
  plane.normal = plane.u.cross(plane.v).normalized();
  plane.variance = (solver.eigenvalues() / static_cast<double>(points.size())).cast<float>();
  return plane;
}

double
layeredShare(const std::vector<Eigen::Vector3f>& points,
             const PrincipalPlane& plane,
             float cell,
             float gap)
{
  if (!(cell >= std::numeric_limits<float>::min()) || !std::isfinite(cell))
    return 1.0;
  std::vector<std::pair<std::uint64_t, float>> keyed;
  keyed.reserve(points.size());
  for (const auto& p : points) {
    const Eigen::Vector3f d = p - plane.centre;
    keyed.emplace_back(cellKey(d.dot(plane.u), d.dot(plane.v), cell), d.dot(plane.normal));
  }
  return layeredShare(std::move(keyed), gap);
}

} // namespace sgc
} // namespace pcl
