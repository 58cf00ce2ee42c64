/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/* The granularity metric (QualityReport::flat_to_curved_edge_ratio): edge length where the
 * surface is flat over edge length where it is curved, curvature at a fixed scale. */
#include "eval/granularity.h"

#include "util/parallel.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>

namespace pcl {
namespace sgc {
namespace eval {
namespace {

// Radius, in mean edge lengths, of the surface patch the granularity metric
// measures each vertex's curvature over (QualityReport::flat_to_curved_edge_ratio).
constexpr double kCurvatureScale = 3.0;

/** Area-weighted mean of the values of the vertices order[i] taken from one
 * end of order until their weights add up to share; the vertex that crosses
 * share counts with the part of its weight that fits. */
double
weightedMeanOfShare(const std::vector<std::uint32_t>& order,
                    const std::vector<double>& weight,
                    const std::vector<double>& value,
                    double share,
                    bool from_back)
{
  double taken = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < order.size() && taken < share; ++i) {
    const std::uint32_t v = order[from_back ? order.size() - 1 - i : i];
    const double w = std::min(weight[v], share - taken);
    taken += w;
    sum += w * value[v];
  }
  return taken > 0.0 ? sum / taken : kNaN;
}

/** Each vertex's incident faces (compressed rows: faces first[v] to
 * first[v + 1] of incident), and per face its area vector, area and centroid;
 * per vertex a third of its faces' area. */
struct FaceIncidence {
  std::vector<std::size_t> first;
  std::vector<std::uint32_t> incident;
  std::vector<Eigen::Vector3d> area_vector, centroid;
  std::vector<double> area, vertex_area;
};

FaceIncidence
faceIncidence(const Points& vertices, const std::vector<Triangle>& faces)
{
  const std::size_t n = vertices.size();
  FaceIncidence fi;
  fi.first.assign(n + 1, 0);
  for (const Triangle& t : faces)
    for (const std::uint32_t v : t)
      ++fi.first[v + 1];
  std::partial_sum(fi.first.begin(), fi.first.end(), fi.first.begin());
  fi.incident.resize(fi.first.back());
  std::vector<std::size_t> fill(fi.first.begin(), fi.first.end() - 1);
  fi.area_vector.resize(faces.size());
  fi.centroid.resize(faces.size());
  fi.area.resize(faces.size());
  fi.vertex_area.assign(n, 0.0);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Triangle& t = faces[f];
    const Eigen::Vector3d& a = vertices[t[0]];
    fi.area_vector[f] = 0.5 * (vertices[t[1]] - a).cross(vertices[t[2]] - a);
    fi.area[f] = fi.area_vector[f].norm();
    fi.centroid[f] = (a + vertices[t[1]] + vertices[t[2]]) / 3.0;
    for (const std::uint32_t v : t) {
      fi.incident[fill[v]++] = static_cast<std::uint32_t>(f);
      fi.vertex_area[v] += fi.area[f] / 3.0;
    }
  }
  return fi;
}

/** Mean length of the distinct edges at each vertex; NaN for a vertex
 * without edges. */
std::vector<double>
meanIncidentEdgeLengths(const Points& vertices, const EdgeTable& table)
{
  std::vector<double> sum(vertices.size(), 0.0);
  std::vector<std::size_t> count(vertices.size(), 0);
  for (const auto& group : table.groups) {
    const HalfEdge& h = table.half_edges[group.first];
    const double length = (vertices[edgeLow(h)] - vertices[edgeHigh(h)]).norm();
    for (const std::uint32_t v : {edgeLow(h), edgeHigh(h)}) {
      sum[v] += length;
      ++count[v];
    }
  }
  for (std::size_t v = 0; v < sum.size(); ++v)
    sum[v] = count[v] > 0 ? sum[v] / static_cast<double>(count[v]) : kNaN;
  return sum;
}

/** 1 - |sum of area vectors| / sum of areas over the faces a breadth-first
 * walk from v reaches while their centroids lie within radius of v (v's own
 * faces always): 0 on a plane, whatever the mesh resolution. The stamps
 * (sized like the faces and vertices, reused across calls) mark what the walk
 * from v has seen. */
double
fixedScaleCurvature(const Points& vertices,
                    const std::vector<Triangle>& faces,
                    const FaceIncidence& fi,
                    std::uint32_t v,
                    double radius,
                    std::vector<std::size_t>& face_stamp,
                    std::vector<std::size_t>& vertex_stamp,
                    std::vector<std::uint32_t>& queue)
{
  Eigen::Vector3d sum_vector = Eigen::Vector3d::Zero();
  double sum_area = 0.0;
  queue.assign(1, v);
  vertex_stamp[v] = v;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t u = queue[head];
    for (std::size_t i = fi.first[u]; i < fi.first[u + 1]; ++i) {
      const std::uint32_t f = fi.incident[i];
      if (face_stamp[f] == v)
        continue;
      face_stamp[f] = v;
      if (u != v && (fi.centroid[f] - vertices[v]).norm() > radius)
        continue;
      sum_vector += fi.area_vector[f];
      sum_area += fi.area[f];
      for (const std::uint32_t corner : faces[f])
        if (vertex_stamp[corner] != v) {
          vertex_stamp[corner] = v;
          queue.push_back(corner);
        }
    }
  }
  return 1.0 - sum_vector.norm() / sum_area;
}

} // namespace

double
flatToCurvedEdgeRatio(const Points& vertices,
                      const std::vector<Triangle>& faces,
                      const EdgeTable& table,
                      double mean_edge_length,
                      unsigned threads)
{
  const std::size_t n = vertices.size();
  if (!(mean_edge_length > 0.0))
    return kNaN;
  const FaceIncidence fi = faceIncidence(vertices, faces);
  const std::vector<double> edge_length = meanIncidentEdgeLengths(vertices, table);
  const auto measured = [&](std::size_t v) {
    return !std::isnan(edge_length[v]) && fi.vertex_area[v] > 0.0;
  };
  // One range of vertices per thread, each with its own stamps (sized like
  // the mesh); a vertex's curvature does not depend on the range it is in.
  std::vector<double> curvature(n, kNaN);
  const std::size_t workers = resolveThreads(threads);
  parallelRanges(n, (n + workers - 1) / workers, workers, [&](std::size_t begin, std::size_t end) {
    std::vector<std::size_t> face_stamp(faces.size(), n), vertex_stamp(n, n);
    std::vector<std::uint32_t> queue;
    for (std::size_t v = begin; v < end; ++v)
      if (measured(v))
        curvature[v] =
            fixedScaleCurvature(vertices, faces, fi, static_cast<std::uint32_t>(v),
                                kCurvatureScale * mean_edge_length, face_stamp, vertex_stamp, queue);
  });
  std::vector<std::uint32_t> order;
  for (std::uint32_t v = 0; v < n; ++v)
    if (measured(v))
      order.push_back(v);
  if (order.size() < 8)
    return kNaN;
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return curvature[a] < curvature[b];
  });
  double total_area = 0.0;
  for (const std::uint32_t v : order)
    total_area += fi.vertex_area[v];
  const double quarter = 0.25 * total_area;
  const double flat = weightedMeanOfShare(order, fi.vertex_area, edge_length, quarter, false);
  const double curved = weightedMeanOfShare(order, fi.vertex_area, edge_length, quarter, true);
  return curved > 0.0 ? flat / curved : kNaN;
}

} // namespace eval
} // namespace sgc
} // namespace pcl
