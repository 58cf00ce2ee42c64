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
#include <unordered_map>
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

/** True when the heights, sorted, leave a gap wider than `gap`. */
bool
hasGap(std::vector<float>::iterator begin, std::vector<float>::iterator end, float gap)
{
  std::sort(begin, end);
  for (auto h = begin + 1; h < end; ++h)
    if (*h - *(h - 1) > gap)
      return true;
  return false;
}

} // namespace

PrincipalPlane
principalPlane(const std::vector<Eigen::Vector3f>& points)
{
  return principalPlane(points.size(), [&points](std::size_t i) { return points[i]; });
}

PrincipalPlane
principalPlane(std::size_t count, const PointAt& point)
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < count; ++i)
    mean += point(i).cast<double>();
  mean /= static_cast<double>(count);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d d = point(i).cast<double>() - mean;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  const Eigen::Matrix3d axes = solver.eigenvectors(); // columns by ascending variance
  PrincipalPlane plane;
  plane.centre = mean.cast<float>();
  plane.u = axes.col(2).cast<float>();
  plane.v = axes.col(1).cast<float>();
  plane.normal = plane.u.cross(plane.v).normalized();
  plane.variance = (solver.eigenvalues() / static_cast<double>(count)).cast<float>();
  return plane;
}

double
layeredShare(const std::vector<Eigen::Vector3f>& points,
             const PrincipalPlane& plane,
             float cell,
             float gap)
{
  return layeredShare(points.size(), [&points](std::size_t i) { return points[i]; }, plane, cell,
                      gap);
}

double
layeredShare(std::size_t count,
             const PointAt& point,
             const PrincipalPlane& plane,
             float cell,
             float gap)
{
  if (!(cell >= std::numeric_limits<float>::min()) || !std::isfinite(cell))
    return 1.0;
  // The heights grouped by cell without a (cell key, height) pair per point:
  // the points are counted per cell, then the heights of the cells of at
  // least kMinCellPoints are placed into one array, cell after cell.
  struct Cell {
    std::uint32_t count = 0;
    std::uint32_t next = 0; // where its next height goes
  };
  const auto key = [&](std::size_t i, float& height) {
    const Eigen::Vector3f d = point(i) - plane.centre;
    height = d.dot(plane.normal);
    return cellKey(d.dot(plane.u), d.dot(plane.v), cell);
  };
  std::unordered_map<std::uint64_t, Cell> cells;
  float height = 0.0f;
  for (std::size_t i = 0; i < count; ++i)
    ++cells[key(i, height)].count;
  std::size_t counted = 0;
  std::vector<std::uint32_t> starts;
  std::uint32_t placed = 0;
  for (auto& entry : cells)
    if (entry.second.count >= kMinCellPoints) {
      ++counted;
      entry.second.next = placed;
      starts.push_back(placed);
      placed += entry.second.count;
    }
  if (counted < kMinCells)
    return 1.0;
  std::vector<float> heights(placed);
  for (std::size_t i = 0; i < count; ++i) {
    Cell& c = cells[key(i, height)];
    if (c.count >= kMinCellPoints)
      heights[c.next++] = height;
  }
  cells = {};
  starts.push_back(placed);
  std::size_t layered = 0;
  for (std::size_t c = 0; c + 1 < starts.size(); ++c)
    if (hasGap(heights.begin() + starts[c], heights.begin() + starts[c + 1], gap))
      ++layered;
  return static_cast<double>(layered) / static_cast<double>(counted);
}

} // namespace sgc
} // namespace pcl
