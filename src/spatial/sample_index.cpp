/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "spatial/sample_index.h"

#include "util/parallel.h"

#include <flann/algorithms/dist.h>
#include <flann/algorithms/kdtree_single_index.h>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace sgc {
namespace {

using Tree = flann::KDTreeSingleIndex<flann::L2_Simple<float>>;

// pcl::KdTreeFLANN's tree: at most 15 points per leaf, exact searches; the
// k-nearest come sorted, radius searches unsorted (KdTreeFLANN(false)).
constexpr int kLeafSize = 15;
const flann::SearchParams kNearestParams(-1, 0.0f);
const flann::SearchParams kRadiusParams(-1, 0.0f, false);

// Entries of spacings() and neighbourRadii() per parallel range.
constexpr std::size_t kEntriesPerRange = 4096;

/** Per-thread result buffers, so the const queries allocate nothing and can
 * run concurrently. */
struct Scratch {
  std::vector<std::size_t> indices;
  std::vector<float> distances;
  std::vector<std::vector<std::size_t>> radius_indices{1};
  std::vector<std::vector<float>> radius_distances{1};
};

Scratch&
scratch()
{
  thread_local Scratch s;
  return s;
}

} // namespace

struct SampleIndex::Impl {
  const float* first = nullptr;
  std::size_t count = 0;
  std::size_t stride = 0;
  std::unique_ptr<Tree> tree;

  /** The k nearest into s (k clamped to the points, at least 1), as
   * pcl::KdTreeFLANN::nearestKSearch() finds them. */
  std::size_t
  knn(const Eigen::Vector3f& p, std::size_t k, Scratch& s) const
  {
    k = std::min(k, count);
    s.indices.resize(k);
    s.distances.resize(k);
    float query[3] = {p.x(), p.y(), p.z()};
    flann::Matrix<float> query_matrix(query, 1, 3);
    flann::Matrix<std::size_t> index_matrix(s.indices.data(), 1, k);
    flann::Matrix<float> distance_matrix(s.distances.data(), 1, k);
    tree->knnSearch(query_matrix, index_matrix, distance_matrix, k, kNearestParams);
    return k;
  }
};

SampleIndex::SampleIndex() : impl_(std::make_unique<Impl>()) {}
SampleIndex::~SampleIndex() = default;

void
SampleIndex::build(const std::vector<Eigen::Vector3f>& points)
{
  build(points.empty() ? nullptr : points.front().data(), points.size(), sizeof(Eigen::Vector3f));
}

void
SampleIndex::build(const float* first, std::size_t count, std::size_t stride)
{
  impl_->tree.reset();
  impl_->first = first;
  impl_->count = first != nullptr ? count : 0;
  impl_->stride = stride;
  if (impl_->count == 0)
    return;
  // No reordering: the tree keeps FLANN's table of point addresses and its
  // index permutation, but no copy of the points.
  const flann::Matrix<float> points(const_cast<float*>(first), count, 3, stride);
  impl_->tree = std::make_unique<Tree>(points, flann::KDTreeSingleIndexParams(kLeafSize, false));
  impl_->tree->buildIndex();
}

std::size_t
SampleIndex::size() const
{
  return impl_->count;
}

Eigen::Vector3f
SampleIndex::point(std::size_t i) const
{
  const auto* bytes = reinterpret_cast<const unsigned char*>(impl_->first) + i * impl_->stride;
  return Eigen::Map<const Eigen::Vector3f>(reinterpret_cast<const float*>(bytes));
}

std::size_t
SampleIndex::bytes() const
{
  if (!impl_->tree)
    return 0;
  // usedMemory() counts the nodes and the permutation, not the address table.
  return static_cast<std::size_t>(impl_->tree->usedMemory()) + impl_->count * sizeof(float*);
}

float
SampleIndex::nearestSquaredDistance(const Eigen::Vector3f& p) const
{
  float d2 = 0.0f;
  nearest(p, d2);
  return d2;
}

std::size_t
SampleIndex::nearest(const Eigen::Vector3f& p, float& squared_distance) const
{
  squared_distance = 0.0f;
  if (!impl_->tree)
    return 0;
  Scratch& s = scratch();
  impl_->knn(p, 1, s);
  squared_distance = s.distances[0];
  return s.indices[0];
}

void
SampleIndex::nearestK(const Eigen::Vector3f& p, int k, std::vector<std::size_t>& indices) const
{
  indices.clear();
  if (!impl_->tree || k < 1)
    return;
  Scratch& s = scratch();
  const std::size_t found = impl_->knn(p, static_cast<std::size_t>(k), s);
  indices.assign(s.indices.begin(), s.indices.begin() + static_cast<std::ptrdiff_t>(found));
}

void
SampleIndex::nearestK(const Eigen::Vector3f& p,
                      int k,
                      std::vector<std::size_t>& indices,
                      std::vector<float>& squared_distances) const
{
  indices.clear();
  squared_distances.clear();
  if (!impl_->tree || k < 1)
    return;
  Scratch& s = scratch();
  const std::size_t found = impl_->knn(p, static_cast<std::size_t>(k), s);
  indices.assign(s.indices.begin(), s.indices.begin() + static_cast<std::ptrdiff_t>(found));
  squared_distances.assign(s.distances.begin(),
                           s.distances.begin() + static_cast<std::ptrdiff_t>(found));
}

void
SampleIndex::withinRadius(const Eigen::Vector3f& p,
                          float radius,
                          unsigned max_count,
                          std::vector<std::size_t>& indices) const
{
  indices.clear();
  if (!impl_->tree || !(radius > 0.0f) || max_count == 0)
    return;
  Scratch& s = scratch();
  // As pcl::KdTreeFLANN::radiusSearch(): the squared radius from double, no
  // limit when the limit holds every point.
  flann::SearchParams params = kRadiusParams;
  params.max_neighbors = max_count >= impl_->count ? -1 : static_cast<int>(max_count);
  float query[3] = {p.x(), p.y(), p.z()};
  const flann::Matrix<float> query_matrix(query, 1, 3);
  impl_->tree->radiusSearch(query_matrix, s.radius_indices, s.radius_distances,
                            static_cast<float>(static_cast<double>(radius) * radius), params);
  indices.assign(s.radius_indices[0].begin(), s.radius_indices[0].end());
}

std::vector<float>
SampleIndex::spacings(std::size_t stride, unsigned threads) const
{
  std::vector<float> out;
  if (!impl_->tree || stride == 0)
    return out;
  out.resize((impl_->count + stride - 1) / stride);
  parallelRanges(out.size(), kEntriesPerRange, threads, [&](std::size_t begin, std::size_t end) {
    Scratch& s = scratch();
    for (std::size_t e = begin; e < end; ++e) {
      // Exact duplicates do not tell the spacing: the first neighbour at a
      // positive distance among the closest few is used.
      const std::size_t found = impl_->knn(point(e * stride), 4, s);
      float spacing = 0.0f;
      for (std::size_t k = 0; k < found && spacing == 0.0f; ++k)
        if (s.distances[k] > 0.0f)
          spacing = std::sqrt(s.distances[k]);
      out[e] = spacing;
    }
  });
  return out;
}

std::vector<float>
SampleIndex::neighbourRadii(std::size_t stride, int k, unsigned threads) const
{
  std::vector<float> out;
  if (!impl_->tree || stride == 0 || k < 1)
    return out;
  out.resize((impl_->count + stride - 1) / stride);
  parallelRanges(out.size(), kEntriesPerRange, threads, [&](std::size_t begin, std::size_t end) {
    Scratch& s = scratch();
    for (std::size_t e = begin; e < end; ++e) {
      const std::size_t found = impl_->knn(point(e * stride), static_cast<std::size_t>(k), s);
      out[e] = std::sqrt(s.distances[found - 1]);
    }
  });
  return out;
}

} // namespace sgc
} // namespace pcl
