/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "topology/cut_out.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace sgc {
namespace {

std::vector<VertexId>
ringOf(const NeuralMesh& mesh, VertexId v)
{
  std::vector<VertexId> ring;
  mesh.forEachOutgoing(v, [&](HalfedgeId h) { ring.push_back(mesh.toVertex(h)); });
  return ring;
}

bool
meetsDegenerateCondition(const NeuralMesh& mesh, VertexId v, const Parameters& p)
{
  return mesh.valence(v) > p.degenerate_valence ||
         acuteTriangleCount(mesh, v, static_cast<float>(p.epsilon_acute)) >= p.degenerate_acute;
}

bool
isSpike(const NeuralMesh& mesh, VertexId v)
{
  return mesh.isBoundary(v) && mesh.valence(v) <= 2;
}

bool
isNasty(const NeuralMesh& mesh, VertexId v, const Parameters& p)
{
  return mesh.isBoundary(v) && mesh.valence(v) > p.nasty_valence &&
         acuteTriangleCount(mesh, v, static_cast<float>(p.epsilon_acute)) >= p.nasty_acute;
}

/** The faces of every fan of a needle eye except the largest. */
std::vector<FaceId>
facesOfSmallerFans(const NeuralMesh& mesh, VertexId v)
{
  // A vertex with faces and gaps stores a boundary half-edge: each boundary
  // half-edge met in ring order opens the next fan.
  const HalfedgeId start = mesh.halfedge(v);
  PCL_SGC_ASSERT(mesh.isBoundary(start));
  std::vector<std::vector<FaceId>> fans;
  HalfedgeId h = start;
  do {
    if (mesh.isBoundary(h))
      fans.emplace_back();
    else
      fans.back().push_back(mesh.face(h));
    h = mesh.nextOutgoing(h);
  } while (h != start);
  std::size_t largest = 0;
  for (std::size_t i = 1; i < fans.size(); ++i)
    if (fans[i].size() > fans[largest].size())
      largest = i;
  std::vector<FaceId> faces;
  for (std::size_t i = 0; i < fans.size(); ++i)
    if (i != largest)
      faces.insert(faces.end(), fans[i].begin(), fans[i].end());
  return faces;
}

} // namespace



bool
isAcuteTriangle(const NeuralMesh& mesh, FaceId f, float epsilon_acute)
{
  const auto v = mesh.faceVertices(f);
  const Eigen::Vector3f& a = mesh.position(v[0]);
  const Eigen::Vector3f& b = mesh.position(v[1]);
  const Eigen::Vector3f& c = mesh.position(v[2]);
  const float longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  const float area = 0.5f * (b - a).cross(c - a).norm();
  const float equilateral = 0.25f * std::sqrt(3.0f) * longest2;
  return area < epsilon_acute * equilateral;
}

unsigned
acuteTriangleCount(const NeuralMesh& mesh, VertexId v, float epsilon_acute)
{
  unsigned n = 0;
  mesh.forEachOutgoing(v, [&](HalfedgeId h) {
    if (!mesh.isBoundary(h) && isAcuteTriangle(mesh, mesh.face(h), epsilon_acute))
      ++n;
  });
  return n;
}

bool
isDegenerateRegion(const NeuralMesh& mesh, VertexId v, const Parameters& p)
{
  if (mesh.valence(v) <= p.degenerate_valence ||
      acuteTriangleCount(mesh, v, static_cast<float>(p.epsilon_acute)) < p.degenerate_acute)
    return false;
  unsigned suspicious = 0;
  mesh.forEachOutgoing(v, [&](HalfedgeId h) {
    if (meetsDegenerateCondition(mesh, mesh.toVertex(h), p))
      ++suspicious;
  });
  return suspicious > p.degenerate_neighbours;
}

void
aggressiveCutOut(NeuralMesh& mesh, VertexId v, const Parameters& p, std::vector<VertexId>& removed)
{
  std::vector<VertexId> ring = ringOf(mesh, v);
  mesh.deleteVertex(v, &removed);
  cureBoundaries(mesh, std::move(ring), p, removed);
}

void
deleteSmallerFans(NeuralMesh& mesh,
                  VertexId v,
                  std::vector<VertexId>& corners,
                  std::vector<VertexId>& removed)
{
  for (const FaceId f : facesOfSmallerFans(mesh, v)) {
    if (mesh.isDeleted(f))
      continue;
    for (const VertexId w : mesh.faceVertices(f))
      corners.push_back(w);
    mesh.deleteFace(f, &removed);
  }
}

void
cureBoundaries(NeuralMesh& mesh,
               std::vector<VertexId> candidates,
               const Parameters& p,
               std::vector<VertexId>& removed)
{
  // Bounded by the number of vertices: each round deletes at least one face.
  while (!candidates.empty()) {
    const VertexId u = candidates.back();
    candidates.pop_back();
    if (mesh.isDeleted(u))
      continue;
    if (mesh.fanCount(u) > 1) {
      deleteSmallerFans(mesh, u, candidates, removed);
      candidates.push_back(u);
      continue;
    }
    if (isSpike(mesh, u) || isNasty(mesh, u, p)) {
      const std::vector<VertexId> ring = ringOf(mesh, u);
      candidates.insert(candidates.end(), ring.begin(), ring.end());
      mesh.deleteVertex(u, &removed);
    }
  }
}

} // namespace sgc
} // namespace pcl
