/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/* dihedralAngles() and computeView(): how crumpled a mesh is and which of its
 * faces its sensor sees edge-on. */
#include <pcl_sgc/mesh_metrics.h>

#include <Eigen/Geometry>

#include "eval/edge_table.h"

#include <cmath>

namespace pcl {
namespace sgc {

using namespace eval;

namespace {

/** Cosine of the angle from which a face counts as seen edge-on (80 degrees). */
const double kEdgeOnCosine = std::cos(80.0 * kPi / 180.0);

/** Twice the area vector of face t (its normal times twice its area). */
Eigen::Vector3d
areaVector(const Points& vertices, const Triangle& t)
{
  const Eigen::Vector3d& a = vertices[t[0]];
  return (vertices[t[1]] - a).cross(vertices[t[2]] - a);
}

} // namespace

std::vector<double>
dihedralAngles(const TriangleMesh& mesh)
{
  const std::vector<Triangle> faces = validFaces(mesh);
  const EdgeTable table = buildEdgeTable(faces);
  std::vector<double> angles;
  angles.reserve(table.groups.size());
  for (const auto& [begin, end] : table.groups) {
    if (end - begin != 2)
      continue;
    const HalfEdge& first = table.half_edges[begin];
    const HalfEdge& second = table.half_edges[begin + 1];
    if (isDegenerate(mesh.vertices, faces[first.face]) ||
        isDegenerate(mesh.vertices, faces[second.face]))
      continue;
    const Eigen::Vector3d n1 = areaVector(mesh.vertices, faces[first.face]);
    // Consistently oriented neighbours traverse the edge in opposite directions.
    const double sign = first.forward == second.forward ? -1.0 : 1.0;
    const Eigen::Vector3d n2 = sign * areaVector(mesh.vertices, faces[second.face]);
    angles.push_back(std::atan2(n1.cross(n2).norm(), n1.dot(n2)) * 180.0 / kPi);
  }
  return angles;
}

ViewReport
computeView(const TriangleMesh& mesh, const Eigen::Vector3d& sensor_origin)
{
  ViewReport report;
  report.sensor_origin = sensor_origin;
  double total_area = 0.0;
  double edge_on_area = 0.0;
  for (const Triangle& t : validFaces(mesh)) {
    if (isDegenerate(mesh.vertices, t))
      continue;
    const Eigen::Vector3d n = areaVector(mesh.vertices, t);
    const Eigen::Vector3d centroid =
        (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0;
    const Eigen::Vector3d ray = centroid - sensor_origin;
    const double area = 0.5 * n.norm();
    total_area += area;
    if (std::abs(n.dot(ray)) < kEdgeOnCosine * n.norm() * ray.norm()) {
      edge_on_area += area;
      ++report.edge_on_faces;
    }
  }
  report.edge_on_area_fraction = total_area > 0.0 ? edge_on_area / total_area : kNaN;
  return report;
}

} // namespace sgc
} // namespace pcl
