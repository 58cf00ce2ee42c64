/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/* closestPointOnTriangle(), distancesToMesh() and computeDistances(): exact
 * point-to-surface distances and the two-sided sample/mesh distances. */
#include <pcl_sgc/mesh_metrics.h>

#include "eval/edge_table.h"
#include "eval/nearest_points.h"
#include "eval/statistics.h"
#include "mesh/closest_point.h"
#include "util/parallel.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>

namespace pcl {
namespace sgc {

using namespace eval;

namespace {

Eigen::Vector3d
closestPointOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  if (!(length2 > 0.0))
    return a;
  const double t = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
  return a + t * ab;
}

/** Bounding-volume hierarchy over triangles answering exact closest-surface-distance queries.
 *
 * Kept hand-written rather than VTK's vtkStaticCellLocator, which is 3-8
 * times slower here and rounds differently. Measured (same process, same
 * points, alternating): the 35,947 points of bun_zipper.ply against a
 * 59,914-face reconstruction of it, 98-118 ms for this tree against 352-390 ms
 * for BuildLocator() + FindClosestPoint() per point; against the 67,240
 * faces of happy_vrip_res3.ply, 284-361 ms against 2,404-3,192 ms. The
 * locator's vtkTriangle::EvaluatePosition changed 500 (bunny) and 2,474
 * (buddha) of the 35,947 distances, by up to 2.7e-17. */
class TriangleBvh {
public:
  TriangleBvh(const Points& vertices, const std::vector<Triangle>& faces)
  {
    corners_.reserve(faces.size());
    for (const Triangle& t : faces)
      corners_.push_back({vertices[t[0]], vertices[t[1]], vertices[t[2]]});
    order_.resize(faces.size());
    std::iota(order_.begin(), order_.end(), std::uint32_t{0});
    centroids_.reserve(faces.size());
    for (const auto& c : corners_)
      centroids_.push_back((c[0] + c[1] + c[2]) / 3.0);
    if (faces.empty())
      return;
    nodes_.reserve(2 * faces.size() / kLeafSize + 2);
    nodes_.resize(1);
    build(0, 0, faces.size());
  }

  /** Squared distance from p to the closest triangle (infinity without triangles). */
  double
  squaredDistance(const Eigen::Vector3d& p) const
  {
    double best = std::numeric_limits<double>::infinity();
    if (nodes_.empty())
      return best;
    std::array<std::uint32_t, 128> stack{};
    std::size_t top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      if (node.box.squaredExteriorDistance(p) >= best)
        continue;
      if (node.count > 0) {
        best = std::min(best, leafSquaredDistance(node, p));
        continue;
      }
      pushChildrenNearFirst(node, p, stack, top);
    }
    return best;
  }

private:
  struct Node {
    Eigen::AlignedBox3d box;
    std::uint32_t first = 0; ///< leaf: first index into order_; inner: left child
    std::uint32_t count = 0; ///< leaf: triangle count; inner: 0 (right child = first + 1)
  };
  static constexpr std::size_t kLeafSize = 4;

  /** Fills nodes_[slot] with the subtree over order_[begin, end). */
  void
  build(std::size_t slot, std::size_t begin, std::size_t end)
  {
    Eigen::AlignedBox3d box, centroid_box;
    for (std::size_t i = begin; i < end; ++i) {
      for (const Eigen::Vector3d& c : corners_[order_[i]])
        box.extend(c);
      centroid_box.extend(centroids_[order_[i]]);
    }
    nodes_[slot].box = box;
    if (end - begin <= kLeafSize) {
      nodes_[slot].first = static_cast<std::uint32_t>(begin);
      nodes_[slot].count = static_cast<std::uint32_t>(end - begin);
      return;
    }
    Eigen::Index axis = 0;
    centroid_box.sizes().maxCoeff(&axis);
    const std::size_t mid = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + begin,
                     order_.begin() + mid,
                     order_.begin() + end,
                     [&](std::uint32_t a, std::uint32_t b) {
                       return centroids_[a][axis] < centroids_[b][axis];
                     });
    const std::size_t left = nodes_.size();
    nodes_.resize(left + 2);
    nodes_[slot].first = static_cast<std::uint32_t>(left);
    build(left, begin, mid);
    build(left + 1, mid, end);
  }

  double
  leafSquaredDistance(const Node& node, const Eigen::Vector3d& p) const
  {
    double best = std::numeric_limits<double>::infinity();
    for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
      const auto& c = corners_[order_[i]];
      best = std::min(best, (closestPointOnTriangle(p, c[0], c[1], c[2]) - p).squaredNorm());
    }
    return best;
  }

  void
  pushChildrenNearFirst(const Node& node,
                        const Eigen::Vector3d& p,
                        std::array<std::uint32_t, 128>& stack,
                        std::size_t& top) const
  {
    const std::uint32_t left = node.first;
    const std::uint32_t right = node.first + 1;
    const bool left_nearer =
        nodes_[left].box.squaredExteriorDistance(p) <= nodes_[right].box.squaredExteriorDistance(p);
    stack[top++] = left_nearer ? right : left;
    stack[top++] = left_nearer ? left : right;
  }

  std::vector<std::array<Eigen::Vector3d, 3>> corners_;
  std::vector<Eigen::Vector3d> centroids_;
  std::vector<std::uint32_t> order_;
  std::vector<Node> nodes_;
};

double
longestBoundingBoxEdge(const Points& samples)
{
  if (samples.empty())
    return kNaN;
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : samples)
    box.extend(p);
  return box.sizes().maxCoeff();
}

} // namespace

Eigen::Vector3d
closestPointOnTriangle(const Eigen::Vector3d& p,
                       const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b,
                       const Eigen::Vector3d& c)
{
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double n2 = n.squaredNorm();
  if (n2 > 1e-20 * (b - a).squaredNorm() * (c - a).squaredNorm()) {
    const Eigen::Vector3d w = closestPointBarycentric(p, a, b, c);
    // In the face's own region the point is p's projection onto the plane: computed
    // from the weights it would lose precision as 1 / sin^2 of the smallest angle
    // (2.7e-10 instead of 1.5e-14 for points on a sliver of the ABC truth mesh).
    if ((w.array() > 0.0).all())
      return p - n * (n.dot(p - a) / n2);
    return a + w.y() * (b - a) + w.z() * (c - a);
  }
  // Degenerate: closestPointBarycentric() may fall back to a corner there (enough for
  // the engine's fit), but a distance must be exact, so take the nearest of the edges.
  const Eigen::Vector3d candidates[] = {closestPointOnSegment(p, a, b),
                                        closestPointOnSegment(p, b, c),
                                        closestPointOnSegment(p, c, a)};
  const Eigen::Vector3d* best = &candidates[0];
  for (const Eigen::Vector3d& candidate : candidates)
    if ((candidate - p).squaredNorm() < (*best - p).squaredNorm())
      best = &candidate;
  return *best;
}

std::vector<double>
distancesToMesh(const Points& queries, const TriangleMesh& mesh, unsigned threads)
{
  const std::vector<Triangle> faces = validFaces(mesh);
  std::vector<double> distances(queries.size(), kNaN);
  if (faces.empty())
    return distances;
  const TriangleBvh bvh(mesh.vertices, faces);
  parallelRanges(queries.size(), kQueriesPerRange, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      distances[i] = std::sqrt(bvh.squaredDistance(queries[i]));
  });
  return distances;
}

DistanceReport
computeDistances(const Points& samples, const TriangleMesh& mesh, const MetricsOptions& options)
{
  DistanceReport report;
  const std::vector<double> to_mesh = distancesToMesh(samples, mesh, options.threads);
  report.rms_samples_to_mesh = rootMeanSquare(to_mesh);
  report.max_samples_to_mesh = maximum(to_mesh);
  report.bbox_longest_edge = longestBoundingBoxEdge(samples);

  std::vector<double> to_samples(mesh.vertices.size(), kNaN);
  std::vector<double> spacing(samples.size(), kNaN);
  if (!samples.empty()) {
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud(toFloatCloud(samples));
    to_samples = distancesToKthNearest(tree, samples, mesh.vertices, 1, options.threads);
    spacing = distancesToKthNearest(tree, samples, samples, 2, options.threads);
  }
  report.rms_mesh_to_samples = rootMeanSquare(to_samples);
  report.max_mesh_to_samples = maximum(to_samples);
  report.mean_sample_spacing = mean(spacing);
  report.samples_within_tenth_spacing_fraction =
      fractionAtMost(to_mesh, 0.1 * report.mean_sample_spacing);
  return report;
}

} // namespace sgc
} // namespace pcl
