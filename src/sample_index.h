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
  bool
  empty() const;
  /** \brief Squared distance from p to the nearest indexed point. */
  float
  nearestSquaredDistance(const Eigen::Vector3f& p) const;
  /** \brief Mean distance from a sample to its nearest other sample, over an
   * evenly spaced subset of at most max_queries samples. */
  float
  meanSpacing(const std::vector<Eigen::Vector3f>& points, std::size_t max_queries) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace sgc
} // namespace pcl
