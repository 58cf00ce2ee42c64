/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/* computeQuality(): Delaunay and angle criteria, valences, degenerate and duplicate faces. */
#include <pcl_sgc/mesh_metrics.h>

#include "eval/edge_table.h"
#include "eval/granularity.h"
#include "eval/statistics.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace pcl {
namespace sgc {

using namespace eval;

namespace {

constexpr double kAngleTolerance = 1e-9;

/** Angle at a of the triangle (a, b, c), in radians; 0 for a zero-length side. */
double
angleAt(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d u = b - a;
  const Eigen::Vector3d v = c - a;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

std::array<double, 3>
faceAngles(const Points& vertices, const Triangle& t)
{
  const Eigen::Vector3d& a = vertices[t[0]];
  const Eigen::Vector3d& b = vertices[t[1]];
  const Eigen::Vector3d& c = vertices[t[2]];
  return {angleAt(a, b, c), angleAt(b, c, a), angleAt(c, a, b)};
}

std::size_t
countDuplicateFaces(const std::vector<Triangle>& faces)
{
  std::vector<Triangle> sorted = faces;
  for (Triangle& t : sorted)
    std::sort(t.begin(), t.end());
  std::sort(sorted.begin(), sorted.end());
  std::size_t duplicates = 0;
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i] == sorted[i - 1])
      ++duplicates;
  return duplicates;
}

/** Per face: true when not degenerate and every interior edge is locally Delaunay. */
std::vector<bool>
delaunayFaces(const std::vector<Triangle>& faces,
              const std::vector<std::array<double, 3>>& angles,
              const std::vector<bool>& degenerate,
              const EdgeTable& table)
{
  std::vector<bool> ok(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f)
    ok[f] = !degenerate[f];
  for (const auto& [begin, end] : table.groups) {
    if (end - begin != 2)
      continue;
    const HalfEdge& h0 = table.half_edges[begin];
    const HalfEdge& h1 = table.half_edges[begin + 1];
    const double opposite = angles[h0.face][(h0.slot + 2) % 3] + angles[h1.face][(h1.slot + 2) % 3];
    if (!(opposite <= kPi + kAngleTolerance))
      ok[h0.face] = ok[h1.face] = false;
  }
  return ok;
}

void
fillValenceStatistics(const EdgeTable& table,
                      const std::vector<bool>& referenced,
                      QualityReport& report)
{
  std::vector<std::size_t> valence(referenced.size(), 0);
  std::vector<bool> on_boundary(referenced.size(), false);
  for (const auto& [begin, end] : table.groups) {
    const HalfEdge& h = table.half_edges[begin];
    ++valence[edgeLow(h)];
    ++valence[edgeHigh(h)];
    if (end - begin == 1)
      on_boundary[edgeLow(h)] = on_boundary[edgeHigh(h)] = true;
  }
  std::size_t interior = 0, six = 0, outside = 0;
  for (std::size_t v = 0; v < referenced.size(); ++v) {
    if (!referenced[v])
      continue;
    if (report.valence_histogram.size() <= valence[v])
      report.valence_histogram.resize(valence[v] + 1, 0);
    ++report.valence_histogram[valence[v]];
    if (on_boundary[v])
      continue;
    ++interior;
    six += valence[v] == 6 ? 1 : 0;
    outside += (valence[v] < 5 || valence[v] > 7) ? 1 : 0;
  }
  report.valence6_fraction = interior ? static_cast<double>(six) / interior : kNaN;
  report.valence_outside_5_7_fraction = interior ? static_cast<double>(outside) / interior : kNaN;
}

double
fractionTrue(const std::vector<bool>& flags)
{
  if (flags.empty())
    return kNaN;
  return static_cast<double>(std::count(flags.begin(), flags.end(), true)) /
         static_cast<double>(flags.size());
}

} // namespace

QualityReport
computeQuality(const TriangleMesh& mesh, const MetricsOptions& options)
{
  QualityReport report;
  const std::vector<Triangle> faces = validFaces(mesh);
  const EdgeTable table = buildEdgeTable(faces);

  std::vector<std::array<double, 3>> angles(faces.size());
  std::vector<bool> degenerate(faces.size());
  std::vector<bool> wide_angles(faces.size());
  const double min_angle = 30.0 * kPi / 180.0 - kAngleTolerance;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    angles[f] = faceAngles(mesh.vertices, faces[f]);
    degenerate[f] = isDegenerate(mesh.vertices, faces[f]);
    wide_angles[f] =
        !degenerate[f] && *std::min_element(angles[f].begin(), angles[f].end()) >= min_angle;
  }
  report.delaunay_fraction = fractionTrue(delaunayFaces(faces, angles, degenerate, table));
  report.min_angle_30_fraction = fractionTrue(wide_angles);
  fillValenceStatistics(table, referencedVertices(faces, mesh.vertices.size()), report);
  report.mean_edge_length = meanEdgeLength(mesh.vertices, table);
  report.flat_to_curved_edge_ratio =
      flatToCurvedEdgeRatio(mesh.vertices, faces, table, report.mean_edge_length, options.threads);
  report.degenerate_faces =
      static_cast<std::size_t>(std::count(degenerate.begin(), degenerate.end(), true));
  report.duplicate_faces = countDuplicateFaces(faces);
  const std::vector<double> dihedral = dihedralAngles(mesh);
  report.dihedral_median_degrees = percentile(dihedral, 0.5);
  report.dihedral_p90_degrees = percentile(dihedral, 0.9);
  return report;
}

} // namespace sgc
} // namespace pcl
