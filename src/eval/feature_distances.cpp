/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/* computeFeatureDistances(): the mesh against a ground truth along its sharp edges. */
#include <pcl_sgc/mesh_metrics.h>

#include "eval/edge_table.h"
#include "eval/nearest_points.h"
#include "eval/statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace pcl {
namespace sgc {

using namespace eval;

namespace {

/** The sharp edges of truth: shared by two faces whose normals differ by
 * more than the feature angle (ends as pairs of vertex indices). */
std::vector<std::pair<std::uint32_t, std::uint32_t>>
sharpEdges(const TriangleMesh& truth, double feature_angle_degrees)
{
  const std::vector<Triangle> faces = validFaces(truth);
  const EdgeTable table = buildEdgeTable(faces);
  const auto normal = [&](std::uint32_t f) {
    const Points& v = truth.vertices;
    const Triangle& t = faces[f];
    return (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized().eval();
  };
  const double min_cosine = std::cos(feature_angle_degrees * kPi / 180.0);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const auto& [begin, end] : table.groups) {
    const HalfEdge& a = table.half_edges[begin];
    if (end - begin == 2 && normal(a.face).dot(normal(table.half_edges[begin + 1].face)) < min_cosine)
      edges.emplace_back(edgeLow(a), edgeHigh(a));
  }
  return edges;
}

/** The mesh's vertices, face centroids and edge midpoints. */
Points
meshPoints(const TriangleMesh& mesh, const std::vector<Triangle>& faces, const EdgeTable& table)
{
  Points points(mesh.vertices.begin(), mesh.vertices.end());
  for (const Triangle& t : faces)
    points.push_back((mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0);
  for (const auto& group : table.groups) {
    const HalfEdge& h = table.half_edges[group.first];
    points.push_back(0.5 * (mesh.vertices[edgeLow(h)] + mesh.vertices[edgeHigh(h)]));
  }
  return points;
}

/** The ends of the edges and points along them at most spacing apart. */
Points
pointsAlong(const Points& vertices,
            const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges,
            double spacing)
{
  Points points;
  for (const auto& [i, j] : edges) {
    const Eigen::Vector3d& a = vertices[i];
    const Eigen::Vector3d& b = vertices[j];
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int k = 0; k <= pieces; ++k)
      points.push_back(a + (b - a) * (static_cast<double>(k) / pieces));
  }
  return points;
}

} // namespace

FeatureDistanceReport
computeFeatureDistances(const TriangleMesh& mesh,
                        const TriangleMesh& truth,
                        const Points& samples,
                        double feature_angle_degrees,
                        double band,
                        const MetricsOptions& options)
{
  const unsigned threads = options.threads;
  FeatureDistanceReport r;
  const auto edges = sharpEdges(truth, feature_angle_degrees);
  r.feature_edges = edges.size();
  for (const auto& [i, j] : edges)
    r.feature_length += (truth.vertices[i] - truth.vertices[j]).norm();
  const std::vector<Triangle> faces = validFaces(mesh);
  const EdgeTable table = buildEdgeTable(faces);
  r.mean_edge_length = meanEdgeLength(mesh.vertices, table);
  const Points mesh_points = meshPoints(mesh, faces, table);
  const std::vector<double> to_truth = distancesToMesh(mesh_points, truth, threads);
  r.max_mesh_to_truth = maximum(to_truth);
  r.rms_mesh_to_truth = rootMeanSquare(to_truth);
  r.max_feature_to_mesh = r.rms_feature_to_mesh = kNaN;
  r.max_mesh_to_truth_near_features = r.rms_mesh_to_truth_near_features = kNaN;
  if (!(r.mean_edge_length > 0.0))
    return r;
  const double reach = band * r.mean_edge_length;
  const Points along = pointsAlong(truth.vertices, edges, 0.25 * r.mean_edge_length);
  const std::vector<double> to_samples = distancesToNearest(samples, along, threads);
  Points seen;
  for (std::size_t i = 0; i < along.size(); ++i)
    if (to_samples[i] <= reach)
      seen.push_back(along[i]);
  r.seen_feature_points = seen.size();
  r.unseen_feature_points = along.size() - seen.size();
  if (seen.empty())
    return r;
  const std::vector<double> to_mesh = distancesToMesh(seen, mesh, threads);
  r.max_feature_to_mesh = maximum(to_mesh);
  r.rms_feature_to_mesh = rootMeanSquare(to_mesh);
  const std::vector<double> to_seen = distancesToNearest(seen, mesh_points, threads);
  std::vector<double> near;
  for (std::size_t i = 0; i < mesh_points.size(); ++i)
    if (to_seen[i] <= reach)
      near.push_back(to_truth[i]);
  r.mesh_points_near_features = near.size();
  r.max_mesh_to_truth_near_features = maximum(near);
  r.rms_mesh_to_truth_near_features = rootMeanSquare(near);
  return r;
}

} // namespace sgc
} // namespace pcl
