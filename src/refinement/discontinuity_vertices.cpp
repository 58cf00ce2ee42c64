/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "refinement/discontinuity_vertices.h"

#include "mesh/predicates.h"
#include "util/parallel.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>

namespace pcl {
namespace sgc {
namespace {

using Vec3 = Eigen::Vector3f;

constexpr float kMinGain = 0.1745f;       // flips must save 10 degrees of bending
constexpr float kMinFlipAngle = 0.1745f;  // and leave no angle below 10 degrees
constexpr int kFlipPasses = 4;
constexpr float kMinSnapAngle = 0.0873f;  // a snap leaves no angle below 5 degrees
constexpr float kOnPlane = 0.1f;          // a vertex within 0.1 edge lengths of a plane lies on it
constexpr float kMinSplitGap = 0.2f;      // a crease vertex no nearer than 0.2 edge lengths to others
constexpr std::size_t kVerticesPerRange = 256; // vertices per parallel range of the search


/** Angle between the unit normals of two faces, radians. */
float
bend(const Vec3& a, const Vec3& b)
{
  return std::acos(std::clamp(a.dot(b), -1.0f, 1.0f));
}

/** Unit normal of the face across half-edge h, or zero at a boundary. */
Vec3
faceAcross(const NeuralMesh& mesh, HalfedgeId h)
{
  const HalfedgeId o = NeuralMesh::opposite(h);
  if (mesh.isBoundary(o))
    return Vec3::Zero();
  return mesh.faceNormal(mesh.face(o)).normalized();
}

/** bend(a, b), or 0 when b is zero (no face across a boundary edge). */
float
bendOrZero(const Vec3& a, const Vec3& b)
{
  return b.squaredNorm() > 0.0f ? bend(a, b) : 0.0f;
}

float
smallestAngle(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const std::array<Vec3, 3> p{a, b, c};
  float smallest = 3.2f;
  for (int i = 0; i < 3; ++i) {
    const Vec3 u = (p[(i + 1) % 3] - p[i]).normalized();
    const Vec3 w = (p[(i + 2) % 3] - p[i]).normalized();
    smallest = std::min(smallest, std::acos(std::clamp(u.dot(w), -1.0f, 1.0f)));
  }
  return smallest;
}

/** Flips e when that lowers the bending over it and its four neighbours. */
bool
flipIfLessBent(NeuralMesh& mesh, EdgeId e)
{
  if (mesh.isDeleted(e) || mesh.isBoundary(e))
    return false;
  const HalfedgeId h = NeuralMesh::halfedge(e, 0);
  const HalfedgeId o = NeuralMesh::halfedge(e, 1);
  const EdgeDiamond q = edgeDiamond(mesh, e);
  const Vec3& a = mesh.position(q.a);
  const Vec3& b = mesh.position(q.b);
  const Vec3& c = mesh.position(q.c);
  const Vec3& d = mesh.position(q.d);
  const Vec3 f1 = (b - a).cross(c - a).normalized();
  const Vec3 f2 = (a - b).cross(d - b).normalized();
  const Vec3 g1 = (c - d).cross(a - d).normalized(); // (d, c, a)
  const Vec3 g2 = (d - c).cross(b - c).normalized(); // (c, d, b)
  if (!f1.allFinite() || !f2.allFinite() || !g1.allFinite() || !g2.allFinite())
    return false;
  const Vec3 m_bc = faceAcross(mesh, mesh.next(h));
  const Vec3 m_ca = faceAcross(mesh, mesh.prev(h));
  const Vec3 m_ad = faceAcross(mesh, mesh.next(o));
  const Vec3 m_db = faceAcross(mesh, mesh.prev(o));
  const float before = bend(f1, f2) + bendOrZero(f1, m_bc) + bendOrZero(f1, m_ca) +
                       bendOrZero(f2, m_ad) + bendOrZero(f2, m_db);
  const float after = bend(g1, g2) + bendOrZero(g1, m_ca) + bendOrZero(g1, m_ad) +
                      bendOrZero(g2, m_bc) + bendOrZero(g2, m_db);
  // A sliver's normal, and so the bending it shows, is noise: it is flipped
  // away unless that bends the faces by kMinGain more.
  const bool sliver =
      smallestAngle(a, b, c) < kMinFlipAngle || smallestAngle(b, a, d) < kMinFlipAngle;
  if (after > before + (sliver ? kMinGain : -kMinGain))
    return false;
  if (!flipKeepsFacing(f1, f2, g1, g2))
    return false;
  if (smallestAngle(d, c, a) < kMinFlipAngle || smallestAngle(c, d, b) < kMinFlipAngle)
    return false;
  if (!mesh.isFlipOk(e))
    return false;
  mesh.flip(e);
  return true;
}

/** True when moving v to p turns none of its faces by more than 90 degrees
 * and leaves none with an angle below kMinSnapAngle that had none: a vertex
 * moved onto the crease that two corners of its face lie on would flatten
 * the face to a line, whose normal is noise. Faces at `except` (a vertex v
 * is merged into) are not checked. */
bool
keepsFaces(const NeuralMesh& mesh, VertexId v, const Vec3& p, VertexId except = VertexId())
{
  const Vec3& q = mesh.position(v);
  return moveKeepsFaces(mesh, v, q, p, 0.0f, except, [&](const Vec3& a, const Vec3& b) {
    const float angle = smallestAngle(p, a, b);
    return angle >= kMinSnapAngle || angle >= smallestAngle(q, a, b);
  });
}

/** Merges v into the neighbour that lies where v should go (within
 * kMinSplitGap edge lengths of target): a vertex that cannot move onto its
 * crease because a face would flatten there sits next to a crease vertex. */
bool
mergeIntoNeighbourAt(NeuralMesh& mesh, VertexId v, const Vec3& target)
{
  const float gap = kMinSplitGap * mesh.meanEdgeLength(v);
  HalfedgeId merge;
  mesh.forEachOutgoing(v, [&](HalfedgeId h) {
    const VertexId b = mesh.toVertex(h);
    if (!merge.valid() && (mesh.position(b) - target).norm() < gap && mesh.isCollapseOk(h) &&
        keepsFaces(mesh, v, mesh.position(b), b))
      merge = h;
  });
  if (!merge.valid())
    return false;
  mesh.collapse(merge);
  return true;
}

/** True when no neighbour of v lies closer to the corner than v. */
bool
nearestToCorner(const NeuralMesh& mesh, VertexId v, const Vec3& corner)
{
  const float d = (mesh.position(v) - corner).squaredNorm();
  bool nearest = true;
  mesh.forEachOutgoing(v, [&](HalfedgeId h) {
    nearest &= (mesh.position(mesh.toVertex(h)) - corner).squaredNorm() >= d;
  });
  return nearest;
}

/** The plane nearest to p. */
std::size_t
nearestPlane(const FeaturePlanes& planes, const Vec3& p)
{
  std::size_t best = 0;
  for (std::size_t k = 1; k < planes.normals.size(); ++k)
    if (featureDistance(planes, k, p) < featureDistance(planes, best, p))
      best = k;
  return best;
}

/** The point of the crease of planes i < j nearest to p: at a corner, of
 * the ray in which that crease leaves it. */
Vec3
featureLinePoint(const FeaturePlanes& planes, std::size_t i, std::size_t j, const Vec3& p)
{
  if (planes.normals.size() < 3)
    return creasePoint(planes, p);
  return pointOnRay(planes.corner, planes.rays[i + j - 1], p); // pairs (0, 1), (0, 2), (1, 2)
}

/** True when the edge (a, b) cuts across a crease of the planes: a and b
 * lie on different planes (within tolerance) and its midpoint on none, with
 * the crease within planes.reach of the midpoint; `point` is where the edge
 * should bend, the crease point nearest to the midpoint. */
bool
cutsAcross(const FeaturePlanes& planes, const Vec3& a, const Vec3& b, float tolerance, Vec3& point)
{
  std::size_t i = nearestPlane(planes, a);
  std::size_t j = nearestPlane(planes, b);
  if (i == j || featureDistance(planes, i, a) > tolerance || featureDistance(planes, j, b) > tolerance)
    return false;
  const Vec3 mid = 0.5f * (a + b);
  for (std::size_t k = 0; k < planes.normals.size(); ++k)
    if (featureDistance(planes, k, mid) <= tolerance)
      return false;
  if (i > j)
    std::swap(i, j);
  point = featureLinePoint(planes, i, j, mid);
  return point.allFinite() && (point - mid).norm() <= planes.reach;
}

/** True when putting a vertex at p on the edge of half-edge h turns none of
 * the faces it splits by more than 90 degrees and comes no nearer than
 * kMinSplitGap edge lengths to their corners. */
bool
isSplitOk(const NeuralMesh& mesh, HalfedgeId h, const Vec3& p, float edge)
{
  for (const HalfedgeId side : {h, NeuralMesh::opposite(h)}) {
    if (mesh.isBoundary(side))
      return false;
    const Vec3& a = mesh.position(mesh.fromVertex(side));
    const Vec3& b = mesh.position(mesh.toVertex(side));
    const Vec3& c = mesh.position(mesh.toVertex(mesh.next(side)));
    const Vec3 n = (b - a).cross(c - a);
    if ((p - a).cross(c - a).dot(n) <= 0.0f || (b - p).cross(c - p).dot(n) <= 0.0f)
      return false;
    for (const Vec3* q : {&a, &b, &c})
      if ((*q - p).norm() < kMinSplitGap * edge)
        return false;
  }
  return true;
}

/** An edge (a, b) to split at point; edge is the local edge length. */
struct Split {
  VertexId a, b;
  Vec3 point;
  float edge;
};

/** When no vertex lies at the corner of f's planes and f's vertex is the
 * nearest to it, puts one there: splits the edge of f's faces nearest to
 * the corner, within the planes' reach, whose split isSplitOk().
 * \return the vertex added, or an invalid id. */
VertexId
splitAtCorner(NeuralMesh& mesh, const FeatureVertex& f)
{
  const Vec3& corner = f.planes.corner;
  if (mesh.isDeleted(f.vertex))
    return VertexId();
  const float edge = mesh.meanEdgeLength(f.vertex);
  if (!nearestToCorner(mesh, f.vertex, corner) ||
      (mesh.position(f.vertex) - corner).norm() < kMinSplitGap * edge)
    return VertexId();
  std::vector<std::pair<float, HalfedgeId>> edges;
  mesh.forEachOutgoing(f.vertex, [&](HalfedgeId h) {
    for (const HalfedgeId e : {h, mesh.next(h)}) {
      const Vec3 mid = 0.5f * (mesh.position(mesh.fromVertex(e)) + mesh.position(mesh.toVertex(e)));
      const float d = (mid - corner).norm();
      if (d <= f.planes.reach)
        edges.emplace_back(d, e);
    }
  });
  std::sort(edges.begin(), edges.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [d, h] : edges)
    if (isSplitOk(mesh, h, corner, edge))
      return mesh.splitEdge(NeuralMesh::edge(h), corner);
  return VertexId();
}

/** A vertex on a feature, with where it may go, best first. */
struct Candidate {
  FeatureVertex feature;
  std::vector<NeuralMesh::Position> targets;
};

/** The vertices to test (all when tested is empty) that lie on a feature and
 * have somewhere to go on it, in index order. The mesh is only read: each
 * range of vertices fills its own list, on threads threads, and the lists
 * are joined in order, so any number of threads finds the same. */
std::vector<Candidate>
featureCandidates(const NeuralMesh& mesh,
                  float min_cosine,
                  const NearSamples& near,
                  const std::vector<char>& tested,
                  unsigned threads)
{
  const std::size_t n = mesh.vertexCapacity();
  std::vector<std::vector<Candidate>> ranges((n + kVerticesPerRange - 1) / kVerticesPerRange);
  parallelRanges(n, kVerticesPerRange, threads, [&](std::size_t begin, std::size_t end) {
    std::vector<Candidate>& found = ranges[begin / kVerticesPerRange];
    FeaturePlanes planes;
    for (std::size_t i = begin; i < end; ++i) {
      const VertexId v(static_cast<std::uint32_t>(i));
      if ((!tested.empty() && (i >= tested.size() || !tested[i])) ||
          !findFeaturePlanes(mesh, v, min_cosine, near, planes))
        continue;
      // One vertex per corner: the one nearest to it.
      const bool with_corner =
          planes.normals.size() == 3 && nearestToCorner(mesh, v, planes.corner);
      std::vector<NeuralMesh::Position> t = featureTargets(planes, mesh.position(v), with_corner);
      if (!t.empty())
        found.push_back({{v, planes}, std::move(t)});
    }
  });
  std::vector<Candidate> candidates;
  for (std::vector<Candidate>& found : ranges)
    std::move(found.begin(), found.end(), std::back_inserter(candidates));
  return candidates;
}

} // namespace

std::vector<char>
twoRings(const NeuralMesh& mesh, const std::vector<VertexId>& vertices)
{
  std::vector<char> mark(mesh.vertexCapacity(), 0);
  std::vector<VertexId> ring = vertices;
  for (const VertexId v : ring)
    mark[v.idx] = 1;
  for (int step = 0; step < 2; ++step) {
    std::vector<VertexId> next;
    for (const VertexId v : ring)
      mesh.forEachOutgoing(v, [&](HalfedgeId h) {
        const VertexId u = mesh.toVertex(h);
        if (!mark[u.idx]) {
          mark[u.idx] = 1;
          next.push_back(u);
        }
      });
    ring.swap(next);
  }
  return mark;
}

std::vector<FeatureVertex>
snapToFeatures(NeuralMesh& mesh,
               float min_cosine,
               const NearSamples& near,
               const std::vector<char>& tested,
               unsigned threads,
               std::vector<VertexId>& merged)
{
  std::vector<Candidate> candidates = featureCandidates(mesh, min_cosine, near, tested, threads);
  std::vector<FeatureVertex> moved;
  for (Candidate& c : candidates) {
    const VertexId v = c.feature.vertex;
    if (mesh.isDeleted(v))
      continue;
    const auto fits = [&](const NeuralMesh::Position& t) { return keepsFaces(mesh, v, t); };
    const auto t = std::find_if(c.targets.begin(), c.targets.end(), fits);
    if (t != c.targets.end()) {
      mesh.position(v) = *t;
      moved.push_back(std::move(c.feature));
    } else if (mergeIntoNeighbourAt(mesh, v, c.targets.front())) {
      merged.push_back(v);
    }
  }
  return moved;
}

std::vector<VertexId>
splitAcrossFeatures(NeuralMesh& mesh, const std::vector<FeatureVertex>& features)
{
  std::vector<Split> splits;
  for (const FeatureVertex& f : features) {
    const float edge = mesh.meanEdgeLength(f.vertex);
    mesh.forEachOutgoing(f.vertex, [&](HalfedgeId h) {
      if (mesh.isBoundary(h))
        return;
      // The face's three edges: v's two and the one opposite v.
      for (const HalfedgeId e : {h, mesh.next(h), mesh.prev(h)}) {
        const VertexId a = mesh.fromVertex(e);
        const VertexId b = mesh.toVertex(e);
        Vec3 point;
        if (a.idx < b.idx &&
            cutsAcross(f.planes, mesh.position(a), mesh.position(b), kOnPlane * edge, point))
          splits.push_back({a, b, point, edge});
      }
    });
  }
  std::vector<VertexId> added;
  for (const Split& s : splits) {
    const HalfedgeId h = mesh.findHalfedge(s.a, s.b);
    if (!h.valid() || !isSplitOk(mesh, h, s.point, s.edge))
      continue;
    added.push_back(mesh.splitEdge(NeuralMesh::edge(h), s.point));
  }
  for (const FeatureVertex& f : features)
    if (f.planes.normals.size() == 3) {
      const VertexId corner = splitAtCorner(mesh, f);
      if (corner.valid())
        added.push_back(corner);
    }
  return added;
}

std::size_t
alignEdgesWithFeatures(NeuralMesh& mesh, const std::vector<VertexId>& vertices)
{
  std::size_t flips = 0;
  for (int pass = 0; pass < kFlipPasses; ++pass) {
    std::vector<EdgeId> edges;
    for (const VertexId v : vertices)
      mesh.forEachOutgoing(v, [&](HalfedgeId h) {
        edges.push_back(NeuralMesh::edge(h));
        edges.push_back(NeuralMesh::edge(mesh.next(h)));
      });
    std::size_t pass_flips = 0;
    for (const EdgeId e : edges)
      if (flipIfLessBent(mesh, e))
        ++pass_flips;
    flips += pass_flips;
    if (pass_flips == 0)
      break;
  }
  return flips;
}

} // namespace sgc
} // namespace pcl
