/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief Nearest-point queries over fixed points that stay where the caller
 * keeps them: a FLANN kd-tree (the one pcl::KdTreeFLANN builds, with the same
 * parameters, so it answers alike) over the caller's memory, without a copy.
 *
 * Hand-built on FLANN rather than through pcl::KdTreeFLANN: that one takes a
 * pcl::PointCloud (a 16-byte copy per point, kept alive by the tree), copies
 * it again into a float array with an index map, and has FLANN reorder a
 * third copy; over millions of training samples those copies were most of
 * the memory of a run (docs/algorithm.md, "Memory per sample").
 *
 * The queries are const and safe to run from several threads at once. */
class SampleIndex {
public:
  SampleIndex();
  ~SampleIndex();
  SampleIndex(const SampleIndex&) = delete;
  SampleIndex&
  operator=(const SampleIndex&) = delete;

  /** \brief Indexes points, which must stay in place (and unchanged) while
   * the index is used; none = an empty index. */
  void
  build(const std::vector<Eigen::Vector3f>& points);
  /** \brief Indexes count points whose three float coordinates start at
   * first and follow every stride bytes; the memory must stay in place (and
   * unchanged) while the index is used. */
  void
  build(const float* first, std::size_t count, std::size_t stride);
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
  /** \brief As nearestK(), with the squared distances (nearest first). */
  void
  nearestK(const Eigen::Vector3f& p,
           int k,
           std::vector<std::size_t>& indices,
           std::vector<float>& squared_distances) const;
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
   * neighbours. Zero where no distinct neighbour is among the closest few.
   * Runs on threads threads (0 = every core); the result does not depend on
   * them. */
  std::vector<float>
  spacings(std::size_t stride, unsigned threads) const;

  /** \brief Distance from a point to its k-th nearest indexed point (itself
   * counted, duplicates too), for every stride-th indexed point, grouped like
   * spacings(). k >= 1. */
  std::vector<float>
  neighbourRadii(std::size_t stride, int k, unsigned threads) const;

  /** \brief Number of indexed points. */
  std::size_t
  size() const;
  /** \brief Indexed point i. */
  Eigen::Vector3f
  point(std::size_t i) const;
  /** \brief Bytes the index allocated (its tree and tables, not the points). */
  std::size_t
  bytes() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace sgc
} // namespace pcl
