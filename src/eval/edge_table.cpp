/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/* Valid faces and the half-edge table shared by the metrics. */
#include "eval/edge_table.h"

#include <pcl/console/print.h>

#include <Eigen/Geometry>

#include <algorithm>

namespace pcl {
namespace sgc {
namespace eval {

std::vector<Triangle>
validFaces(const TriangleMesh& mesh)
{
  std::vector<Triangle> faces;
  faces.reserve(mesh.triangles.size());
  const std::size_t n = mesh.vertices.size();
  for (const Triangle& t : mesh.triangles)
    if (t[0] < n && t[1] < n && t[2] < n)
      faces.push_back(t);
  if (faces.size() != mesh.triangles.size())
    PCL_WARN("[pcl::sgc::mesh_metrics] ignoring %zu face(s) with out-of-range vertex indices\n",
             mesh.triangles.size() - faces.size());
  return faces;
}

bool
isDegenerate(const Points& vertices, const Triangle& t)
{
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
    return true;
  const Eigen::Vector3d& a = vertices[t[0]];
  const Eigen::Vector3d& b = vertices[t[1]];
  const Eigen::Vector3d& c = vertices[t[2]];
  const double longest =
      std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return !((b - a).cross(c - a).norm() > 1e-12 * longest);
}

std::size_t
cornerOfLow(const HalfEdge& h)
{
  const std::size_t start = 3 * std::size_t{h.face} + h.slot;
  const std::size_t end = 3 * std::size_t{h.face} + (h.slot + 1) % 3;
  return h.forward ? start : end;
}

std::size_t
cornerOfHigh(const HalfEdge& h)
{
  const std::size_t start = 3 * std::size_t{h.face} + h.slot;
  const std::size_t end = 3 * std::size_t{h.face} + (h.slot + 1) % 3;
  return h.forward ? end : start;
}

EdgeTable
buildEdgeTable(const std::vector<Triangle>& faces)
{
  EdgeTable table;
  table.half_edges.reserve(3 * faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    for (std::uint8_t k = 0; k < 3; ++k) {
      const std::uint32_t u = faces[f][k];
      const std::uint32_t v = faces[f][(k + 1) % 3];
      if (u == v)
        continue;
      const std::uint64_t key =
          (std::uint64_t{std::min(u, v)} << 32) | std::uint64_t{std::max(u, v)};
      table.half_edges.push_back({key, static_cast<std::uint32_t>(f), k, u < v});
    }
  }
  std::sort(
      table.half_edges.begin(), table.half_edges.end(), [](const HalfEdge& a, const HalfEdge& b) {
        return a.key != b.key ? a.key < b.key : a.face < b.face;
      });
  for (std::size_t begin = 0; begin < table.half_edges.size();) {
    std::size_t end = begin + 1;
    while (end < table.half_edges.size() &&
           table.half_edges[end].key == table.half_edges[begin].key)
      ++end;
    table.groups.emplace_back(begin, end);
    begin = end;
  }
  return table;
}

std::vector<bool>
referencedVertices(const std::vector<Triangle>& faces, std::size_t vertex_count)
{
  std::vector<bool> referenced(vertex_count, false);
  for (const Triangle& t : faces)
    for (const std::uint32_t v : t)
      referenced[v] = true;
  return referenced;
}

double
meanEdgeLength(const Points& vertices, const EdgeTable& table)
{
  if (table.groups.empty())
    return kNaN;
  double sum = 0.0;
  for (const auto& group : table.groups) {
    const HalfEdge& h = table.half_edges[group.first];
    sum += (vertices[edgeLow(h)] - vertices[edgeHigh(h)]).norm();
  }
  return sum / static_cast<double>(table.groups.size());
}

} // namespace eval
} // namespace sgc
} // namespace pcl
