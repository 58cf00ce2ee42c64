/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "mesh/delaunay_flips.h"

#include "mesh/predicates.h"

#include <array>
#include <cmath>

namespace pcl {
namespace sgc {
namespace {

using Vec3 = Eigen::Vector3f;

constexpr float kValenceFlipMaxAngleSum = 3.14159265f + 0.35f; // pi + 20 degrees

int
valenceDeviation(int valence, bool boundary)
{
  const int d = valence - (boundary ? 4 : 6);
  return d * d;
}

/** The flip of the edge a-b (faces (a, b, c) and (b, a, d)) into c-d folds
 * nothing over, and the two new faces agree with each other. */
bool
flipKeepsPairFacing(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const Vec3 n1 = (c - d).cross(a - d);
  const Vec3 n2 = (d - c).cross(b - c);
  return flipKeepsFacing((b - a).cross(c - a), (a - b).cross(d - b), n1, n2) && !(n1.dot(n2) <= 0.0f);
}

bool
isFeatureEdge(const NeuralMesh& mesh, EdgeId e, const std::vector<char>& on_feature)
{
  if (mesh.isDeleted(e))
    return false;
  const HalfedgeId h = NeuralMesh::halfedge(e, 0);
  const auto on = [&](VertexId v) { return v.idx < on_feature.size() && on_feature[v.idx]; };
  return on(mesh.fromVertex(h)) && on(mesh.toVertex(h));
}

} // namespace

bool
flipIfNotDelaunay(NeuralMesh& mesh, EdgeId e)
{
  if (mesh.isDeleted(e) || mesh.isBoundary(e))
    return false;
  const EdgeDiamond q = edgeDiamond(mesh, e);
  const Vec3& a = mesh.position(q.a);
  const Vec3& b = mesh.position(q.b);
  const Vec3& c = mesh.position(q.c);
  const Vec3& d = mesh.position(q.d);
  // Two acute opposite angles (the common case) keep the edge without the
  // cotangents' square roots.
  if ((a - c).dot(b - c) >= 0.0f && (b - d).dot(a - d) >= 0.0f)
    return false;
  if (cotAngle(a, b, c) + cotAngle(b, a, d) >= -1e-6f)
    return false;
  if (!flipKeepsPairFacing(a, b, c, d) || !mesh.isFlipOk(e))
    return false;
  mesh.flip(e);
  return true;
}

bool
flipIfMoreRegular(NeuralMesh& mesh, EdgeId e)
{
  if (mesh.isDeleted(e) || mesh.isBoundary(e))
    return false;
  const EdgeDiamond q = edgeDiamond(mesh, e);
  const std::array<VertexId, 4> v{q.a, q.b, q.c, q.d};
  const std::array<int, 4> change{-1, -1, 1, 1};
  int before = 0;
  int after = 0;
  for (int i = 0; i < 4; ++i) {
    const int val = static_cast<int>(mesh.valence(v[i]));
    const bool boundary = mesh.isBoundary(v[i]);
    before += valenceDeviation(val, boundary);
    after += valenceDeviation(val + change[i], boundary);
  }
  if (after >= before)
    return false;
  const Vec3& a = mesh.position(v[0]);
  const Vec3& b = mesh.position(v[1]);
  const Vec3& c = mesh.position(v[2]);
  const Vec3& d = mesh.position(v[3]);
  // The new edge c-d may be slightly non-Delaunay (smoothing then relaxes it),
  // but never a fold or a sliver pair.
  if (angleAt(c, d, a) + angleAt(d, c, b) > kValenceFlipMaxAngleSum)
    return false;
  if (!flipKeepsPairFacing(a, b, c, d) || !mesh.isFlipOk(e))
    return false;
  mesh.flip(e);
  return true;
}

std::size_t
flipAround(NeuralMesh& mesh, VertexId v)
{
  std::array<EdgeId, 2 * kMaxFlipRing> edges;
  unsigned n = 0;
  mesh.forEachOutgoing(v, [&](HalfedgeId h) {
    if (n + 2 > edges.size())
      return;
    edges[n++] = NeuralMesh::edge(h);
    if (!mesh.isBoundary(h))
      edges[n++] = NeuralMesh::edge(mesh.next(h));
  });
  std::size_t flips = 0;
  for (unsigned i = 0; i < n; ++i)
    if (flipIfNotDelaunay(mesh, edges[i]))
      ++flips;
  return flips;
}

std::size_t
equalizeValences(NeuralMesh& mesh, float& mean_edge_length)
{
  double length = 0.0;
  std::size_t edges = 0;
  std::size_t flips = 0;
  for (std::uint32_t e = 0; e < mesh.halfedgeCapacity() / 2; ++e) {
    if (flipIfMoreRegular(mesh, EdgeId(e)))
      ++flips;
    if (!mesh.isDeleted(EdgeId(e))) {
      length += std::sqrt(mesh.edgeLengthSquared(NeuralMesh::halfedge(EdgeId(e), 0)));
      ++edges;
    }
  }
  mean_edge_length = edges == 0 ? 0.0f : static_cast<float>(length / static_cast<double>(edges));
  return flips;
}

std::size_t
restoreDelaunay(NeuralMesh& mesh, const std::vector<char>& on_feature)
{
  std::size_t flips = 0;
  for (std::uint32_t e = 0; e < mesh.halfedgeCapacity() / 2; ++e)
    if (!isFeatureEdge(mesh, EdgeId(e), on_feature) && flipIfNotDelaunay(mesh, EdgeId(e)))
      ++flips;
  return flips;
}

} // namespace sgc
} // namespace pcl
