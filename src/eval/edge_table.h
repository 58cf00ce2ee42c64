/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/types.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

/** \file edge_table.h
 * The combinatorics every metric starts from: the valid faces of a mesh and
 * its half-edges grouped by undirected edge (conventions of mesh_metrics.h). */

namespace pcl {
namespace sgc {
namespace eval {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;

/** The faces whose three indices are in range; warns once about the others. */
std::vector<Triangle>
validFaces(const TriangleMesh& mesh);

/** Faces with a repeated index or (numerically) collinear corners:
 * |cross| <= 1e-12 * longest_edge^2 (QualityReport::degenerate_faces). */
bool
isDegenerate(const Points& vertices, const Triangle& t);

/** One half-edge: slot k of face f runs from corner k to corner (k+1)%3. */
struct HalfEdge {
  std::uint64_t key;  ///< (min index << 32) | max index
  std::uint32_t face; ///< face index
  std::uint8_t slot;  ///< 0..2
  bool forward;       ///< traversed from the smaller to the larger index
};

/** Half-edges grouped by undirected edge: groups[i] = [begin, end) into half_edges. */
struct EdgeTable {
  std::vector<HalfEdge> half_edges;
  std::vector<std::pair<std::size_t, std::size_t>> groups;
};

/** The half-edges of faces (loops of a repeated index left out), sorted by
 * edge and then by face. */
EdgeTable
buildEdgeTable(const std::vector<Triangle>& faces);

/** The smaller / larger vertex index of the half-edge's edge. */
inline std::uint32_t
edgeLow(const HalfEdge& h)
{
  return static_cast<std::uint32_t>(h.key >> 32);
}

inline std::uint32_t
edgeHigh(const HalfEdge& h)
{
  return static_cast<std::uint32_t>(h.key & 0xffffffffu);
}

/** Corner (3 * face + slot) of the half-edge's smaller / larger endpoint. */
std::size_t
cornerOfLow(const HalfEdge& h);

std::size_t
cornerOfHigh(const HalfEdge& h);

/** Per vertex: used by one of faces. */
std::vector<bool>
referencedVertices(const std::vector<Triangle>& faces, std::size_t vertex_count);

/** Mean length of the distinct edges; NaN without edges. */
double
meanEdgeLength(const Points& vertices, const EdgeTable& table);

} // namespace eval
} // namespace sgc
} // namespace pcl
