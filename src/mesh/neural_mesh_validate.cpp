/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file neural_mesh_validate.cpp
 * NeuralMesh::validate(): every invariant of the half-edge structure, checked
 * after each operator in the expensive-checks build (PCL_SGC_EXPENSIVE_CHECKS). */
#include "mesh/neural_mesh.h"

#include <string>
#include <vector>

namespace pcl {
namespace sgc {

std::string
NeuralMesh::validateHalfedge(HalfedgeId h) const
{
  std::ostringstream s;
  const std::size_t nh = halfedgeCapacity();
  const HalfedgeId n = next(h);
  const HalfedgeId p = prev(h);
  if (!n.valid() || !p.valid() || n.idx >= nh || p.idx >= nh)
    s << "half-edge " << h.idx << " has an invalid next or prev";
  else if (isDeleted(edge(n)) || isDeleted(edge(p)))
    s << "half-edge " << h.idx << " links to a deleted half-edge";
  else if (prev(n) != h || next(p) != h)
    s << "half-edge " << h.idx << ": next and prev are not inverse";
  else if (fromVertex(n) != toVertex(h))
    s << "half-edge " << h.idx << ": next does not start where it ends";
  else if (!toVertex(h).valid() || toVertex(h).idx >= vertexCapacity() || isDeleted(toVertex(h)))
    s << "half-edge " << h.idx << " points to a missing vertex";
  else if (toVertex(h) == fromVertex(h))
    s << "half-edge " << h.idx << " is a loop";
  else if (face(h).valid() && (face(h).idx >= faceCapacity() || isDeleted(face(h))))
    s << "half-edge " << h.idx << " belongs to a deleted face";
  else if (face(n) != face(h))
    s << "half-edge " << h.idx << " and its next belong to different faces";
  else if (isBoundary(h) && isBoundary(opposite(h)))
    s << "edge " << edge(h).idx << " has no face";
  return s.str();
}

std::string
NeuralMesh::validateVertex(VertexId v) const
{
  std::ostringstream s;
  const HalfedgeId start = halfedge(v);
  if (!start.valid())
    return {}; // isolated vertices are allowed (e.g. while a mesh is being built)
  if (start.idx >= halfedgeCapacity() || isDeleted(edge(start)) || fromVertex(start) != v) {
    s << "vertex " << v.idx << " has a half-edge that does not leave it";
    return s.str();
  }
  unsigned boundary = 0;
  unsigned count = 0;
  HalfedgeId h = start;
  do {
    if (fromVertex(h) != v) {
      s << "vertex " << v.idx << ": ring circulation leaves the vertex";
      return s.str();
    }
    boundary += isBoundary(h) ? 1u : 0u;
    if (++count > halfedgeCapacity()) {
      s << "vertex " << v.idx << ": ring circulation does not close";
      return s.str();
    }
    h = nextOutgoing(h);
  } while (h != start);
  if (boundary > 1)
    s << "vertex " << v.idx << " is not manifold: " << boundary << " boundary gaps";
  else if (boundary == 1 && !isBoundary(start))
    s << "boundary vertex " << v.idx << " does not store its boundary half-edge";
  return s.str();
}

std::string
NeuralMesh::validateFace(FaceId f) const
{
  std::ostringstream s;
  const HalfedgeId h = halfedge(f);
  if (!h.valid() || h.idx >= halfedgeCapacity() || isDeleted(edge(h)) || face(h) != f) {
    s << "face " << f.idx << " has a half-edge that is not its own";
    return s.str();
  }
  if (next(next(next(h))) != h)
    s << "face " << f.idx << " is not a triangle";
  else {
    const auto v = faceVertices(f);
    if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0])
      s << "face " << f.idx << " repeats a vertex";
  }
  return s.str();
}

std::string
NeuralMesh::validate() const
{
  std::size_t edges = 0, faces = 0, vertices = 0;
  std::vector<unsigned> outgoing(vertexCapacity(), 0);
  std::vector<std::uint64_t> directed; // from << 32 | to, checked for repeats below
  directed.reserve(halfedgeCapacity());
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
      directed.push_back((std::uint64_t{fromVertex(h).idx} << 32) | toVertex(h).idx);
    }
  }
  std::sort(directed.begin(), directed.end());
  const auto repeat = std::adjacent_find(directed.begin(), directed.end());
  if (repeat != directed.end())
    return "duplicate edge between vertices " + std::to_string(*repeat >> 32) + " and " +
           std::to_string(*repeat & 0xffffffffu);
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
