/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_sgc/mesh_metrics.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>
#include <utility>

namespace pcl {
namespace sgc {
namespace {

constexpr double kPi = 3.14159265358979323846;

using EdgeKey = std::pair<std::uint32_t, std::uint32_t>;

bool
isValid(const Triangle& t, std::size_t vertex_count)
{
  return t[0] < vertex_count && t[1] < vertex_count && t[2] < vertex_count;
}

/** The truth's sharp edges, each as a degenerate triangle (a, b, b), so that
 * distancesToMesh() measures the distance to the nearest of them. */
TriangleMesh
sharpEdges(const TriangleMesh& truth, double feature_angle_degrees)
{
  std::map<EdgeKey, std::vector<std::size_t>> faces_of_edge;
  for (std::size_t f = 0; f < truth.triangles.size(); ++f) {
    const Triangle& t = truth.triangles[f];
    if (!isValid(t, truth.vertices.size()))
      continue;
    for (int k = 0; k < 3; ++k)
      faces_of_edge[std::minmax(t[k], t[(k + 1) % 3])].push_back(f);
  }
  const auto normal = [&truth](std::size_t f) {
    const Triangle& t = truth.triangles[f];
    const Points& v = truth.vertices;
    return (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized().eval();
  };
  const double min_cosine = std::cos(feature_angle_degrees * kPi / 180.0);
  TriangleMesh edges;
  edges.vertices = truth.vertices;
  for (const auto& [key, faces] : faces_of_edge)
    if (faces.size() == 2 && normal(faces[0]).dot(normal(faces[1])) < min_cosine)
      edges.triangles.push_back({key.first, key.second, key.second});
  return edges;
}

/** The mesh's vertices, edge midpoints and face centroids, and its mean edge length. */
Points
meshPoints(const TriangleMesh& mesh, double& mean_edge_length)
{
  Points points(mesh.vertices.begin(), mesh.vertices.end());
  std::map<EdgeKey, bool> seen;
  double total = 0.0;
  for (const Triangle& t : mesh.triangles) {
    if (!isValid(t, mesh.vertices.size()))
      continue;
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]],
                          &c = mesh.vertices[t[2]];
    points.push_back((a + b + c) / 3.0);
    for (int k = 0; k < 3; ++k) {
      if (!seen.emplace(std::minmax(t[k], t[(k + 1) % 3]), true).second)
        continue;
      const Eigen::Vector3d& p = mesh.vertices[t[k]];
      const Eigen::Vector3d& q = mesh.vertices[t[(k + 1) % 3]];
      points.push_back(0.5 * (p + q));
      total += (p - q).norm();
    }
  }
  mean_edge_length = seen.empty() ? 0.0 : total / static_cast<double>(seen.size());
  return points;
}

/** Points as degenerate triangles (p, p, p), so that distancesToMesh()
 * measures the distance to the nearest of them. */
TriangleMesh
pointSet(const Points& points)
{
  TriangleMesh set;
  set.vertices = points;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto k = static_cast<std::uint32_t>(i);
    set.triangles.push_back({k, k, k});
  }
  return set;
}

/** The ends of the edges and points along them at most spacing apart. */
Points
pointsAlong(const TriangleMesh& edges, double spacing)
{
  Points points;
  for (const Triangle& e : edges.triangles) {
    const Eigen::Vector3d& a = edges.vertices[e[0]];
    const Eigen::Vector3d& b = edges.vertices[e[1]];
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int i = 0; i <= pieces; ++i)
      points.push_back(a + (b - a) * (static_cast<double>(i) / pieces));
  }
  return points;
}

/** Largest and RMS value; NaN for none. */
std::pair<double, double>
maxAndRms(const std::vector<double>& values)
{
  if (values.empty())
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  double max = 0.0, squares = 0.0;
  for (const double v : values) {
    max = std::max(max, v);
    squares += v * v;
  }
  return {max, std::sqrt(squares / static_cast<double>(values.size()))};
}

} // namespace

FeatureDistanceReport
computeFeatureDistances(const TriangleMesh& mesh,
                        const TriangleMesh& truth,
                        const Points& samples,
                        double feature_angle_degrees,
                        double band)
{
  FeatureDistanceReport r;
  const TriangleMesh edges = sharpEdges(truth, feature_angle_degrees);
  r.feature_edges = edges.triangles.size();
  for (const Triangle& e : edges.triangles)
    r.feature_length += (edges.vertices[e[0]] - edges.vertices[e[1]]).norm();
  const Points mesh_points = meshPoints(mesh, r.mean_edge_length);
  const std::vector<double> to_truth = distancesToMesh(mesh_points, truth);
  std::tie(r.max_mesh_to_truth, r.rms_mesh_to_truth) = maxAndRms(to_truth);
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  r.max_feature_to_mesh = r.rms_feature_to_mesh = kNaN;
  r.max_mesh_to_truth_near_features = r.rms_mesh_to_truth_near_features = kNaN;
  if (!(r.mean_edge_length > 0.0))
    return r;
  const double reach = band * r.mean_edge_length;
  const Points along = pointsAlong(edges, 0.25 * r.mean_edge_length);
  const std::vector<double> to_samples = distancesToMesh(along, pointSet(samples));
  Points seen;
  for (std::size_t i = 0; i < along.size(); ++i)
    if (to_samples[i] <= reach)
      seen.push_back(along[i]);
  r.seen_feature_points = seen.size();
  r.unseen_feature_points = along.size() - seen.size();
  if (seen.empty())
    return r;
  std::tie(r.max_feature_to_mesh, r.rms_feature_to_mesh) = maxAndRms(distancesToMesh(seen, mesh));
  const std::vector<double> to_seen = distancesToMesh(mesh_points, pointSet(seen));
  std::vector<double> near;
  for (std::size_t i = 0; i < mesh_points.size(); ++i)
    if (to_seen[i] <= reach)
      near.push_back(to_truth[i]);
  r.mesh_points_near_features = near.size();
  std::tie(r.max_mesh_to_truth_near_features, r.rms_mesh_to_truth_near_features) = maxAndRms(near);
  return r;
}

std::string
toText(const FeatureDistanceReport& r)
{
  const double h = r.mean_edge_length;
  std::ostringstream os;
  os << std::setprecision(4);
  os << "truth: " << r.feature_edges << " sharp edge(s), length " << r.feature_length << ", "
     << r.seen_feature_points << " point(s) along them seen, " << r.unseen_feature_points
     << " unseen; mean edge " << h << "\n";
  os << "  seen features->mesh max " << r.max_feature_to_mesh << " (" << r.max_feature_to_mesh / h
     << " edges), rms " << r.rms_feature_to_mesh << " (" << r.rms_feature_to_mesh / h
     << " edges); mesh->truth near them (" << r.mesh_points_near_features << " points) max "
     << r.max_mesh_to_truth_near_features << " (" << r.max_mesh_to_truth_near_features / h
     << " edges), rms " << r.rms_mesh_to_truth_near_features << " ("
     << r.rms_mesh_to_truth_near_features / h << " edges)\n";
  os << "  mesh->truth everywhere max " << r.max_mesh_to_truth << " (" << r.max_mesh_to_truth / h
     << " edges), rms " << r.rms_mesh_to_truth << " (" << r.rms_mesh_to_truth / h << " edges)\n";
  return os.str();
}

} // namespace sgc
} // namespace pcl
