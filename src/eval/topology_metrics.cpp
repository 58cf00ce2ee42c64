/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/* computeTopology(): components, boundary loops, manifoldness, orientation, Euler characteristic. */
#include <pcl_sgc/mesh_metrics.h>

#include "eval/edge_table.h"

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <cstdint>
#include <utility>

namespace pcl {
namespace sgc {

using namespace eval;

namespace {

using UnionFind = boost::disjoint_sets_with_storage<>;

std::size_t
countNonManifoldVertices(const std::vector<Triangle>& faces, const EdgeTable& table)
{
  UnionFind corners(3 * faces.size());
  for (const auto& [begin, end] : table.groups) {
    for (std::size_t i = begin + 1; i < end; ++i) {
      corners.union_set(cornerOfLow(table.half_edges[begin]), cornerOfLow(table.half_edges[i]));
      corners.union_set(cornerOfHigh(table.half_edges[begin]), cornerOfHigh(table.half_edges[i]));
    }
  }
  std::vector<std::pair<std::uint32_t, std::size_t>> vertex_fans;
  vertex_fans.reserve(3 * faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (std::size_t k = 0; k < 3; ++k)
      vertex_fans.emplace_back(faces[f][k], corners.find_set(3 * f + k));
  std::sort(vertex_fans.begin(), vertex_fans.end());
  vertex_fans.erase(std::unique(vertex_fans.begin(), vertex_fans.end()), vertex_fans.end());
  std::size_t non_manifold = 0;
  for (std::size_t i = 1; i < vertex_fans.size(); ++i)
    if (vertex_fans[i].first == vertex_fans[i - 1].first &&
        (i == 1 || vertex_fans[i - 2].first != vertex_fans[i].first))
      ++non_manifold;
  return non_manifold;
}

bool
isOriented(const EdgeTable& table)
{
  for (const auto& [begin, end] : table.groups)
    if (end - begin == 2 && table.half_edges[begin].forward == table.half_edges[begin + 1].forward)
      return false;
  return true;
}

/** Independent cycles (E - V + C) of the boundary-edge graph, attributed to the mesh
 * component (given by component_of_vertex) that contains each boundary-graph component. */
std::vector<std::size_t>
boundaryLoopsPerComponent(const EdgeTable& table,
                          std::size_t vertex_count,
                          const std::vector<std::size_t>& component_of_vertex,
                          std::size_t component_count)
{
  UnionFind boundary(vertex_count);
  std::vector<bool> on_boundary(vertex_count, false);
  std::vector<std::uint32_t> boundary_edges;
  for (std::size_t g = 0; g < table.groups.size(); ++g) {
    const auto& [begin, end] = table.groups[g];
    if (end - begin != 1)
      continue;
    const HalfEdge& h = table.half_edges[begin];
    boundary.union_set(edgeLow(h), edgeHigh(h));
    on_boundary[edgeLow(h)] = on_boundary[edgeHigh(h)] = true;
    boundary_edges.push_back(edgeLow(h));
  }
  // cycles = edges - vertices + graph components, accumulated per mesh component
  std::vector<long> cycles(component_count, 0);
  for (const std::uint32_t v : boundary_edges)
    ++cycles[component_of_vertex[v]];
  for (std::size_t v = 0; v < vertex_count; ++v) {
    if (!on_boundary[v])
      continue;
    --cycles[component_of_vertex[v]];
    if (boundary.find_set(v) == v)
      ++cycles[component_of_vertex[v]];
  }
  return {cycles.begin(), cycles.end()};
}

/** Per-component faces, vertices and edges; components given by component_of_vertex. */
std::vector<ComponentTopology>
componentCounts(const std::vector<Triangle>& faces,
                const EdgeTable& table,
                const std::vector<bool>& referenced,
                const std::vector<std::size_t>& component_of_vertex,
                std::size_t component_count)
{
  std::vector<ComponentTopology> components(component_count);
  std::vector<long> edges(component_count, 0);
  for (std::size_t v = 0; v < referenced.size(); ++v)
    if (referenced[v])
      ++components[component_of_vertex[v]].vertices;
  for (const Triangle& t : faces)
    ++components[component_of_vertex[t[0]]].faces;
  for (const auto& group : table.groups)
    ++edges[component_of_vertex[edgeLow(table.half_edges[group.first])]];
  for (std::size_t c = 0; c < component_count; ++c)
    components[c].euler = static_cast<long>(components[c].vertices) - edges[c] +
                          static_cast<long>(components[c].faces);
  return components;
}

} // namespace

TopologyReport
computeTopology(const TriangleMesh& mesh)
{
  TopologyReport report;
  const std::vector<Triangle> faces = validFaces(mesh);
  const std::size_t n = mesh.vertices.size();
  const EdgeTable table = buildEdgeTable(faces);
  const std::vector<bool> referenced = referencedVertices(faces, n);

  UnionFind connectivity(n);
  for (const Triangle& t : faces) {
    connectivity.union_set(t[0], t[1]);
    connectivity.union_set(t[0], t[2]);
  }
  std::vector<std::size_t> component_of_vertex(n, 0);
  std::vector<std::size_t> component_of_root(n, n);
  std::size_t component_count = 0;
  for (std::size_t v = 0; v < n; ++v) {
    if (!referenced[v]) {
      ++report.unreferenced_vertices;
      continue;
    }
    std::size_t& id = component_of_root[connectivity.find_set(v)];
    if (id == n)
      id = component_count++;
    component_of_vertex[v] = id;
  }

  report.components = component_count;
  report.per_component =
      componentCounts(faces, table, referenced, component_of_vertex, component_count);
  const std::vector<std::size_t> loops =
      boundaryLoopsPerComponent(table, n, component_of_vertex, component_count);
  for (std::size_t c = 0; c < component_count; ++c) {
    ComponentTopology& component = report.per_component[c];
    component.boundary_loops = loops[c];
    component.genus = (2 - component.euler - static_cast<long>(component.boundary_loops)) / 2;
    report.boundary_loops += component.boundary_loops;
    report.euler_characteristic += component.euler;
    report.largest_genus =
        c == 0 ? component.genus : std::max(report.largest_genus, component.genus);
    // under 1 % of the faces, in integers: 100 * faces < all faces
    report.small_components += 100 * component.faces < faces.size() ? 1 : 0;
  }
  std::stable_sort(
      report.per_component.begin(),
      report.per_component.end(),
      [](const ComponentTopology& a, const ComponentTopology& b) { return a.faces > b.faces; });
  for (const auto& [begin, end] : table.groups)
    report.non_manifold_edges += end - begin > 2 ? 1 : 0;
  report.non_manifold_vertices = countNonManifoldVertices(faces, table);
  report.oriented = isOriented(table);
  return report;
}

} // namespace sgc
} // namespace pcl
