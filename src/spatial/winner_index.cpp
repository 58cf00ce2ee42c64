/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "spatial/winner_index.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <limits>

namespace pcl {
namespace sgc {
namespace {
constexpr double kRebuildFactor = 1.25;
constexpr int kCandidates = 8;

/** The live vertex among id(0) .. id(count - 1) nearest to p; invalid when
 * all are deleted. */
template <class Id>
VertexId
nearestLive(const NeuralMesh& mesh, const Eigen::Vector3f& p, std::size_t count, Id id)
{
  VertexId best;
  float best_d2 = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < count; ++i) {
    const VertexId v = id(i);
    if (mesh.isDeleted(v))
      continue;
    const float d2 = (mesh.position(v) - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = v;
    }
  }
  return best;
}
} // namespace

struct WinnerIndex::Impl {
  pcl::KdTreeFLANN<pcl::PointXYZ> tree{true};
  std::vector<VertexId> ids;
  std::vector<int> found_idx;
  std::vector<float> found_dist;
  bool built = false;
};

WinnerIndex::WinnerIndex() : impl_(std::make_unique<Impl>()) {}
WinnerIndex::~WinnerIndex() = default;

void
WinnerIndex::rebuild(const NeuralMesh& mesh)
{
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(mesh.numVertices());
  impl_->ids.clear();
  for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i) {
    const VertexId v(i);
    if (mesh.isDeleted(v))
      continue;
    const auto& p = mesh.position(v);
    cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    impl_->ids.push_back(v);
  }
  impl_->built = !cloud->empty();
  if (impl_->built)
    impl_->tree.setInputCloud(cloud);
  built_count_ = mesh.numVertices();
  ++rebuilds_;
}

void
WinnerIndex::onCompact(const std::vector<std::uint32_t>& /*new_id*/)
{
  impl_->built = false;
}

void
WinnerIndex::onClear()
{
  impl_->built = false;
}

bool
WinnerIndex::isStale(const NeuralMesh& mesh) const
{
  const double n = static_cast<double>(mesh.numVertices());
  const double b = static_cast<double>(built_count_);
  return !impl_->built || n > b * kRebuildFactor || n * kRebuildFactor < b;
}

VertexId
WinnerIndex::candidate(const Eigen::Vector3f& p, const NeuralMesh& mesh)
{
  if (isStale(mesh))
    rebuild(mesh);
  const pcl::PointXYZ q(p.x(), p.y(), p.z());
  std::vector<int>& idx = impl_->found_idx;
  std::vector<float>& dist = impl_->found_dist;
  // The live candidate nearest to p where it is now: a slot freed by a
  // collapse may since hold a vertex anywhere on the mesh, and a greedy walk
  // from the far side of an object ends at a local minimum there.
  const int found = impl_->tree.nearestKSearch(q, kCandidates, idx, dist);
  const VertexId best =
      nearestLive(mesh, p, static_cast<std::size_t>(std::max(found, 0)), [&](std::size_t i) {
        return impl_->ids[static_cast<std::size_t>(idx[i])];
      });
  if (best.valid())
    return best;
  rebuild(mesh);
  impl_->tree.nearestKSearch(q, 1, idx, dist);
  return impl_->ids[static_cast<std::size_t>(idx[0])];
}

VertexId
WinnerIndex::walk(const NeuralMesh& mesh,
                  RingCache& rings,
                  VertexId start,
                  const Eigen::Vector3f& p)
{
  float best = (mesh.position(start) - p).squaredNorm();
  for (VertexId current = start;;) {
    VertexId next = current;
    const auto consider = [&](VertexId w) {
      const float d = (mesh.position(w) - p).squaredNorm();
      if (d < best) {
        best = d;
        next = w;
      }
    };
    if (const RingCache::Ring* ring = rings.get(mesh, current))
      for (unsigned i = 0; i < ring->size; ++i)
        consider(ring->ids[i]);
    else
      mesh.forEachOutgoing(current, [&](HalfedgeId h) { consider(mesh.toVertex(h)); });
    if (next == current)
      return current;
    current = next;
  }
}

VertexId
WinnerIndex::bruteForce(const NeuralMesh& mesh, const Eigen::Vector3f& p)
{
  return nearestLive(mesh, p, mesh.vertexCapacity(), [](std::size_t i) {
    return VertexId(static_cast<std::uint32_t>(i));
  });
}

} // namespace sgc
} // namespace pcl
