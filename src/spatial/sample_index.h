/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief Nearest-sample distance queries over the fixed training samples (a
 * pcl::KdTreeFLANN built once), used by topology learning to tell a vertex
 * that represents samples from one that only spans empty space. */
class SampleIndex {
public:
  SampleIndex();
  ~SampleIndex();
  SampleIndex(const SampleIndex&) = delete;
  SampleIndex&
  operator=(const SampleIndex&) = delete;

  /** \brief Indexes points (at least one). */
  void
  build(const std::vector<Eigen::Vector3f>& points);
  /** \brief Squared distance from p to the nearest indexed point. */
  float
  nearestSquaredDistance(const Eigen::Vector3f& p) const;
  /** \brief Index of the indexed point nearest to p; its squared distance in
   * squared_distance. */
  std::size_t
  nearest(const Eigen::Vector3f& p, float& squared_distance) const;
  /** \brief Indices of the (at most) k indexed points nearest to p, nearest
   * first. */
  void
  nearestK(const Eigen::Vector3f& p, int k, std::vector<std::size_t>& indices) const;
  /** \brief Indices of the indexed points within radius of p (at most
   * max_count of them, in no particular order). */
  void
  withinRadius(const Eigen::Vector3f& p,
               float radius,
               unsigned max_count,
               std::vector<std::size_t>& indices) const;
  /** \brief Distance from a point to its nearest other (distinct) point, for
   * every stride-th indexed point: entry i describes points i * stride to
   * (i + 1) * stride - 1, which in spatially coherent (Morton) order are
   * neighbours. Zero where no distinct neighbour is among the closest few. */
  std::vector<float>
  spacings(const std::vector<Eigen::Vector3f>& points, std::size_t stride) const;

  /** \brief Distance from a point to its k-th nearest indexed point (itself
   * counted, duplicates too), for every stride-th indexed point, grouped like
   * spacings(). k >= 1. */
  std::vector<float>
  neighbourRadii(const std::vector<Eigen::Vector3f>& points, std::size_t stride, int k) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace sgc
} // namespace pcl
