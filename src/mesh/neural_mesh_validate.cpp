/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file neural_mesh_validate.cpp
 * NeuralMesh::validate(): every invariant of the half-edge structure, checked
 * after each operator in the expensive-checks build (PCL_SGC_EXPENSIVE_CHECKS). */
#include "mesh/neural_mesh.h"

#include <algorithm>
#include <string>
#include <vector>

namespace pcl {
namespace sgc {

namespace {

/** "<what> <id><rest>": a failed check's message, built only on failure
 * (an ostringstream per element, even unused, made validate() spend half
 * its time constructing locales). */
std::string
issue(const char* what, std::uint32_t id, const char* rest)
{
  return std::string(what) + " " + std::to_string(id) + rest;
}

} // namespace

std::string
NeuralMesh::validateHalfedge(HalfedgeId h) const
{
  const std::size_t nh = halfedgeCapacity();
  const HalfedgeId n = next(h);
  const HalfedgeId p = prev(h);
  if (!n.valid() || !p.valid() || n.idx >= nh || p.idx >= nh)
    return issue("half-edge", h.idx, " has an invalid next or prev");
  if (isDeleted(edge(n)) || isDeleted(edge(p)))
    return issue("half-edge", h.idx, " links to a deleted half-edge");
  if (prev(n) != h || next(p) != h)
    return issue("half-edge", h.idx, ": next and prev are not inverse");
  if (fromVertex(n) != toVertex(h))
    return issue("half-edge", h.idx, ": next does not start where it ends");
  if (!toVertex(h).valid() || toVertex(h).idx >= vertexCapacity() || isDeleted(toVertex(h)))
    return issue("half-edge", h.idx, " points to a missing vertex");
  if (toVertex(h) == fromVertex(h))
    return issue("half-edge", h.idx, " is a loop");
  if (face(h).valid() && (face(h).idx >= faceCapacity() || isDeleted(face(h))))
    return issue("half-edge", h.idx, " belongs to a deleted face");
  if (face(n) != face(h))
    return issue("half-edge", h.idx, " and its next belong to different faces");
  if (isBoundary(h) && isBoundary(opposite(h)))
    return issue("edge", edge(h).idx, " has no face");
  return {};
}

std::string
NeuralMesh::validateVertex(VertexId v) const
{
  const HalfedgeId start = halfedge(v);
  if (!start.valid())
    return {}; // isolated vertices are allowed (e.g. while a mesh is being built)
  if (start.idx >= halfedgeCapacity() || isDeleted(edge(start)) || fromVertex(start) != v)
    return issue("vertex", v.idx, " has a half-edge that does not leave it");
  unsigned boundary = 0;
  unsigned count = 0;
  HalfedgeId h = start;
  do {
    if (fromVertex(h) != v)
      return issue("vertex", v.idx, ": ring circulation leaves the vertex");
    boundary += isBoundary(h) ? 1u : 0u;
    if (++count > halfedgeCapacity())
      return issue("vertex", v.idx, ": ring circulation does not close");
    h = nextOutgoing(h);
  } while (h != start);
  if (boundary > 1)
    return issue("vertex", v.idx, (" is not manifold: " + std::to_string(boundary) + " boundary gaps").c_str());
  if (boundary == 1 && !isBoundary(start))
    return issue("boundary vertex", v.idx, " does not store its boundary half-edge");
  return {};
}

std::string
NeuralMesh::validateFace(FaceId f) const
{
  const HalfedgeId h = halfedge(f);
  if (!h.valid() || h.idx >= halfedgeCapacity() || isDeleted(edge(h)) || face(h) != f)
    return issue("face", f.idx, " has a half-edge that is not its own");
  if (next(next(next(h))) != h)
    return issue("face", f.idx, " is not a triangle");
  const auto v = faceVertices(f);
  if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0])
    return issue("face", f.idx, " repeats a vertex");
  return {};
}

std::string
NeuralMesh::validate() const
{
  std::size_t edges = 0, faces = 0, vertices = 0;
  std::vector<unsigned> outgoing(vertexCapacity(), 0);
  for (std::uint32_t e = 0; e < e_deleted_.size(); ++e) {
    if (e_deleted_[e])
      continue;
    ++edges;
    for (int i = 0; i < 2; ++i) {
      const HalfedgeId h = halfedge(EdgeId(e), i);
      std::string err = validateHalfedge(h);
      if (!err.empty())
        return err;
      ++outgoing[fromVertex(h).idx];
    }
  }
  // Repeated edges: the half-edges' targets bucketed by their source, each
  // bucket (a vertex's valence) sorted on its own.
  std::vector<std::size_t> first(vertexCapacity() + 1, 0);
  for (std::size_t v = 0; v < outgoing.size(); ++v)
    first[v + 1] = first[v] + outgoing[v];
  std::vector<std::uint32_t> targets(first.back());
  std::vector<std::size_t> fill(first.begin(), first.end() - 1);
  for (std::uint32_t e = 0; e < e_deleted_.size(); ++e)
    if (!e_deleted_[e])
      for (int i = 0; i < 2; ++i) {
        const HalfedgeId h = halfedge(EdgeId(e), i);
        targets[fill[fromVertex(h).idx]++] = toVertex(h).idx;
      }
  for (std::size_t v = 0; v < outgoing.size(); ++v) {
    const auto begin = targets.begin() + static_cast<std::ptrdiff_t>(first[v]);
    const auto end = targets.begin() + static_cast<std::ptrdiff_t>(first[v + 1]);
    std::sort(begin, end);
    const auto repeat = std::adjacent_find(begin, end);
    if (repeat != end)
      return "duplicate edge between vertices " + std::to_string(v) + " and " + std::to_string(*repeat);
  }
  for (std::uint32_t f = 0; f < f_deleted_.size(); ++f) {
    if (f_deleted_[f])
      continue;
    ++faces;
    std::string err = validateFace(FaceId(f));
    if (!err.empty())
      return err;
  }
  for (std::uint32_t v = 0; v < v_deleted_.size(); ++v) {
    if (v_deleted_[v])
      continue;
    ++vertices;
    std::string err = validateVertex(VertexId(v));
    if (!err.empty())
      return err;
    if (valence(VertexId(v)) != outgoing[v])
      return "vertex " + std::to_string(v) + " has edges outside its ring (non-manifold fan)";
  }
  if (edges != num_edges_ || faces != num_faces_ || vertices != num_vertices_)
    return "element counts do not match the live elements";
  return {};
}

} // namespace sgc
} // namespace pcl
