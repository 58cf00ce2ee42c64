/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "topology/coalescing.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace pcl {
namespace sgc {
namespace {

using Vec3 = Eigen::Vector3f;
// A new face may meet its neighbour at a crease, but not fold back onto it
// (dihedral angle change above about 120 degrees).
constexpr float kMaxFoldCosine = 0.5f;
// Zipping after a long-side join goes on while the new edges are at most this
// many mean edge lengths (at the join) long.
constexpr float kZipMaxEdges = 2.0f;

/** The boundary neighbours of boundary vertex v: v's outgoing boundary
 * half-edge v→next and the incoming one prev→v. */
struct BoundaryLinks {
  HalfedgeId out;
  HalfedgeId in;
  VertexId next;
  VertexId prev;
};

BoundaryLinks
boundaryLinks(const NeuralMesh& mesh, VertexId v)
{
  BoundaryLinks b;
  b.out = mesh.halfedge(v);
  b.in = mesh.prev(b.out);
  b.next = mesh.toVertex(b.out);
  b.prev = mesh.fromVertex(b.in);
  return b;
}

Vec3
triangleNormal(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return (b - a).cross(c - a);
}

/** Variance of the three edge lengths over their squared mean. */
float
edgeLengthSpread(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const std::array<float, 3> l{(b - a).norm(), (c - b).norm(), (a - c).norm()};
  const float mean = (l[0] + l[1] + l[2]) / 3.0f;
  if (!(mean > 0.0f))
    return std::numeric_limits<float>::infinity();
  float var = 0.0f;
  for (const float x : l)
    var += (x - mean) * (x - mean);
  return var / (3.0f * mean * mean);
}

/** The face on the other side of each existing edge of (a, b, c) must not
 * fold against the new face. */
bool
agreesWithNeighbours(const NeuralMesh& mesh, VertexId a, VertexId b, VertexId c)
{
  const std::array<VertexId, 3> v{a, b, c};
  const Vec3 n = triangleNormal(mesh.position(a), mesh.position(b), mesh.position(c));
  if (!(n.squaredNorm() > 0.0f))
    return false;
  for (int i = 0; i < 3; ++i) {
    const HalfedgeId h = mesh.findHalfedge(v[(i + 1) % 3], v[i]);
    if (!h.valid() || mesh.isBoundary(h))
      continue;
    const Vec3 m = mesh.faceNormal(mesh.face(h));
    if (n.dot(m) < -kMaxFoldCosine * n.norm() * m.norm())
      return false;
  }
  return true;
}

FaceId
addCheckedTriangle(NeuralMesh& mesh,
                   VertexId a,
                   VertexId b,
                   VertexId c,
                   bool allow_new_fan,
                   const SupportTest& supported,
                   bool allow_fold = false)
{
  // A face that closes a triangular hole is taken even across a fold: a
  // hole is worse than a crease, which training then irons out.
  const bool closes_hole = mesh.findHalfedge(b, a).valid() && mesh.findHalfedge(c, b).valid() &&
                           mesh.findHalfedge(a, c).valid();
  const Vec3 centroid = (mesh.position(a) + mesh.position(b) + mesh.position(c)) / 3.0f;
  if ((!closes_hole && !allow_fold && !agreesWithNeighbours(mesh, a, b, c)) || !supported(centroid))
    return FaceId();
  return mesh.addTriangle(a, b, c, allow_new_fan);
}

bool
addCorner(NeuralMesh& mesh,
          VertexId a,
          VertexId m,
          VertexId b,
          const SupportTest& supported,
          bool allow_fold = false)
{
  if (mesh.findHalfedge(a, b).valid() && !mesh.isBoundary(mesh.findHalfedge(b, a)))
    return false;
  return addCheckedTriangle(mesh, a, m, b, false, supported, allow_fold).valid();
}

/** The paper's "long side" (section 2.2.3) as a pair of faces joining two
 * boundaries across the new edge cb-q: the quad x0→x1→y0→y1 (x on cb's
 * boundary, y on q's) split by a diagonal. (Not the paper's "bridge" of
 * Fig. 11, which boundary curing removes: cut_out.h.) */
struct LongSidePair {
  std::array<VertexId, 3> first;
  std::array<VertexId, 3> second;
  std::array<VertexId, 4> quad;
  float spread;
};

bool
addLongSidePair(NeuralMesh& mesh, const LongSidePair& b, const SupportTest& supported)
{
  const FaceId f = addCheckedTriangle(mesh, b.first[0], b.first[1], b.first[2], true, supported);
  if (!f.valid())
    return false;
  if (addCheckedTriangle(mesh, b.second[0], b.second[1], b.second[2], false, supported).valid())
    return true;
  mesh.deleteFace(f);
  return false;
}

/** The boundary half-edge of edge u-w, if it has one. */
HalfedgeId
boundaryHalfedge(const NeuralMesh& mesh, VertexId u, VertexId w)
{
  const HalfedgeId h = mesh.findHalfedge(u, w);
  if (!h.valid())
    return h;
  if (mesh.isBoundary(h))
    return h;
  const HalfedgeId o = NeuralMesh::opposite(h);
  return mesh.isBoundary(o) ? o : HalfedgeId();
}

/** Zips the two boundaries that meet at the boundary half-edge a→b of a fresh
 * long-side pair: corner faces are added at a or at b, whichever makes the shorter new
 * edge, while that edge is at most max_length long. */
void
zip(NeuralMesh& mesh, HalfedgeId e, float max_length, const SupportTest& supported)
{
  while (e.valid() && mesh.isBoundary(e)) {
    const VertexId a = mesh.fromVertex(e);
    const VertexId b = mesh.toVertex(e);
    const VertexId before = mesh.fromVertex(mesh.prev(e)); // previous vertex on a's side
    const VertexId after = mesh.toVertex(mesh.next(e));    // next vertex on b's side
    if (before == after) {                                 // a triangular hole is left
      mesh.addTriangle(a, b, after);
      return;
    }
    const float at_a = (mesh.position(before) - mesh.position(b)).norm();
    const float at_b = (mesh.position(a) - mesh.position(after)).norm();
    if (std::min(at_a, at_b) > max_length)
      return;
    if (at_a <= at_b && addCorner(mesh, before, a, b, supported))
      e = mesh.findHalfedge(before, b);
    else if (at_b <= max_length && addCorner(mesh, a, b, after, supported))
      e = mesh.findHalfedge(a, after);
    else
      return;
  }
}

bool
addLongSide(NeuralMesh& mesh, VertexId cb, VertexId q, const SupportTest& supported)
{
  const BoundaryLinks c = boundaryLinks(mesh, cb);
  const BoundaryLinks o = boundaryLinks(mesh, q);
  // The two quads with cb-q as a side (cp→cb→q→qn and cb→cn→qp→q), each
  // with both diagonals.
  std::array<LongSidePair, 4> options{{
      {{c.prev, cb, o.next}, {cb, q, o.next}, {c.prev, cb, q, o.next}, 0.0f},
      {{cb, q, c.prev}, {q, o.next, c.prev}, {c.prev, cb, q, o.next}, 0.0f},
      {{cb, c.next, q}, {c.next, o.prev, q}, {cb, c.next, o.prev, q}, 0.0f},
      {{cb, c.next, o.prev}, {o.prev, q, cb}, {cb, c.next, o.prev, q}, 0.0f},
  }};
  for (LongSidePair& b : options) {
    const auto spread = [&](const std::array<VertexId, 3>& t) {
      return edgeLengthSpread(mesh.position(t[0]), mesh.position(t[1]), mesh.position(t[2]));
    };
    b.spread = spread(b.first) + spread(b.second);
  }
  std::sort(options.begin(), options.end(),
            [](const LongSidePair& x, const LongSidePair& y) { return x.spread < y.spread; });
  const float max_length = kZipMaxEdges * mesh.meanEdgeLength(cb);
  for (const LongSidePair& b : options)
    if (addLongSidePair(mesh, b, supported)) {
      // The quad's sides x1-y0 and y1-x0 now end the two pinched gaps.
      zip(mesh, boundaryHalfedge(mesh, b.quad[1], b.quad[2]), max_length, supported);
      zip(mesh, boundaryHalfedge(mesh, b.quad[3], b.quad[0]), max_length, supported);
      return true;
    }
  return false;
}

struct GridKey {
  std::int64_t x, y, z;
};

std::uint64_t
hashCell(const GridKey& k)
{
  return static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull ^
         static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full ^
         static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ull;
}

/** Boundary vertices bucketed by a hashed uniform grid (sorted by key). */
class BoundaryGrid {
public:
  BoundaryGrid(const NeuralMesh& mesh, const std::vector<VertexId>& vertices, float cell)
      : inv_cell_(1.0f / cell)
  {
    entries_.reserve(vertices.size());
    for (const VertexId v : vertices)
      entries_.emplace_back(hashCell(keyOf(mesh.position(v))), v);
    std::sort(entries_.begin(), entries_.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first < b.first : a.second.idx < b.second.idx;
    });
  }

  /** Calls f(v) for every entry in the cells within one cell of p. */
  template <typename F>
  void
  forEachNear(const Vec3& p, F&& f) const
  {
    const GridKey k = keyOf(p);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const std::uint64_t h = hashCell({k.x + dx, k.y + dy, k.z + dz});
          auto it = std::lower_bound(entries_.begin(), entries_.end(), h,
                                     [](const auto& e, std::uint64_t key) { return e.first < key; });
          for (; it != entries_.end() && it->first == h; ++it)
            f(it->second);
        }
  }

private:
  GridKey
  keyOf(const Vec3& p) const
  {
    return {cellIndex(p.x()), cellIndex(p.y()), cellIndex(p.z())};
  }
  /** Cell index of a coordinate, clamped to +-2^40 cells (a degenerate,
   * tiny cell size must not overflow the integer). */
  std::int64_t
  cellIndex(float x) const
  {
    constexpr double kMaxIndex = 1099511627776.0; // 2^40
    const double i = std::floor(static_cast<double>(x) * static_cast<double>(inv_cell_));
    return std::isfinite(i) ? static_cast<std::int64_t>(std::clamp(i, -kMaxIndex, kMaxIndex)) : 0;
  }

  float inv_cell_;
  std::vector<std::pair<std::uint64_t, VertexId>> entries_;
};

bool
isLiveBoundary(const NeuralMesh& mesh, VertexId v)
{
  return !mesh.isDeleted(v) && !mesh.isIsolated(v) && mesh.isBoundary(v) && mesh.fanCount(v) == 1;
}

} // namespace

Eigen::Vector3f
boundaryNormal(const NeuralMesh& mesh, VertexId v)
{
  const BoundaryLinks b = boundaryLinks(mesh, v);
  const Vec3 c = 0.5f * (mesh.position(b.prev) + mesh.position(b.next));
  Vec3 inward = Vec3::Zero();
  unsigned n = 0;
  mesh.forEachOutgoing(v, [&](HalfedgeId h) {
    const VertexId w = mesh.toVertex(h);
    if (w != b.prev && w != b.next) {
      inward += mesh.position(w) - c;
      ++n;
    }
  });
  if (n == 0)
    return Vec3::Zero();
  // Away from the faces, in the plane of v's boundary edges' faces.
  Vec3 normal = Vec3::Zero();
  mesh.forEachOutgoing(v, [&](HalfedgeId h) {
    if (!mesh.isBoundary(h))
      normal += mesh.faceNormal(mesh.face(h));
  });
  Vec3 out = -inward / static_cast<float>(n);
  const float len2 = normal.squaredNorm();
  if (len2 > 0.0f)
    out -= normal * (normal.dot(out) / len2);
  const float len = out.norm();
  return len > 0.0f ? Vec3(out / len) : Vec3::Zero();
}

bool
isCoalescingCandidate(const NeuralMesh& mesh, VertexId cb, VertexId q)
{
  const Vec3 n_cb = boundaryNormal(mesh, cb);
  const Vec3 n_q = boundaryNormal(mesh, q);
  if (!(n_cb.squaredNorm() > 0.0f) || !(n_q.squaredNorm() > 0.0f) || n_cb.dot(n_q) >= 0.0f)
    return false;
  const BoundaryLinks b = boundaryLinks(mesh, cb);
  const Vec3 c = 0.5f * (mesh.position(b.prev) + mesh.position(b.next));
  const float r = mesh.meanEdgeLength(cb);
  return (mesh.position(q) - (c + r * n_cb)).squaredNorm() < r * r;
}

std::size_t
closeSmallHole(NeuralMesh& mesh,
               VertexId v,
               std::size_t max_edges,
               const SupportTest& supported,
               bool allow_folds)
{
  std::vector<HalfedgeId> loop;
  const HalfedgeId start = mesh.halfedge(v);
  HalfedgeId h = start;
  do {
    loop.push_back(h);
    if (loop.size() > max_edges)
      return 0;
    h = mesh.next(h);
  } while (h != start);
  std::size_t added = 0;
  while (loop.size() >= 3) {
    if (loop.size() == 3) {
      const VertexId a = mesh.fromVertex(loop[0]);
      const VertexId b = mesh.fromVertex(loop[1]);
      const VertexId c = mesh.fromVertex(loop[2]);
      return added + (addCheckedTriangle(mesh, a, b, c, false, supported).valid() ? 1 : 0);
    }
    // Corners from the sharpest (largest cosine between the two boundary
    // edges) on; a corner whose face would not lie on the open side (a
    // reflex corner) is not a candidate.
    std::vector<std::pair<float, std::size_t>> corners;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const HalfedgeId in = loop[i];
      const HalfedgeId out = loop[(i + 1) % loop.size()];
      const VertexId m = mesh.toVertex(in);
      const Vec3& pm = mesh.position(m);
      const Vec3& pa = mesh.position(mesh.fromVertex(in));
      const Vec3& pb = mesh.position(mesh.toVertex(out));
      if ((0.5f * (pa + pb) - pm).dot(boundaryNormal(mesh, m)) <= 0.0f)
        continue;
      corners.emplace_back(-(pa - pm).normalized().dot((pb - pm).normalized()), i);
    }
    std::sort(corners.begin(), corners.end());
    bool closed_one = false;
    for (const auto& corner : corners) {
      const HalfedgeId in = loop[corner.second];
      const HalfedgeId out = loop[(corner.second + 1) % loop.size()];
      if (!addCorner(mesh, mesh.fromVertex(in), mesh.toVertex(in), mesh.toVertex(out), supported,
                     allow_folds))
        continue;
      ++added;
      const HalfedgeId closing = mesh.findHalfedge(mesh.fromVertex(in), mesh.toVertex(out));
      PCL_SGC_ASSERT(closing.valid() && mesh.isBoundary(closing));
      loop[corner.second] = closing;
      loop.erase(loop.begin() + static_cast<std::ptrdiff_t>((corner.second + 1) % loop.size()));
      closed_one = true;
      break;
    }
    if (!closed_one)
      return added;
  }
  return added;
}

bool
coalesce(NeuralMesh& mesh, VertexId cb, VertexId q, const SupportTest& supported)
{
  if (cb == q || !isLiveBoundary(mesh, cb) || !isLiveBoundary(mesh, q) ||
      mesh.findHalfedge(cb, q).valid())
    return false;
  const BoundaryLinks c = boundaryLinks(mesh, cb);
  if (mesh.toVertex(mesh.next(c.out)) == q)
    return addCorner(mesh, cb, c.next, q, supported);
  if (mesh.fromVertex(mesh.prev(c.in)) == q)
    return addCorner(mesh, q, c.prev, cb, supported);
  return addLongSide(mesh, cb, q, supported);
}

std::size_t
coalesceBoundaries(NeuralMesh& mesh,
                   const std::vector<VertexId>& boundary,
                   std::size_t max_hole_edges,
                   const SupportTest& supported)
{
  if (boundary.empty())
    return 0;
  float sum = 0.0f;
  for (const VertexId v : boundary)
    sum += mesh.meanEdgeLength(v);
  const float cell = 2.0f * sum / static_cast<float>(boundary.size());
  if (!(cell > 0.0f))
    return 0;
  const BoundaryGrid grid(mesh, boundary, cell);
  std::size_t joins = 0;
  for (const VertexId cb : boundary) {
    if (!isLiveBoundary(mesh, cb))
      continue;
    if (const std::size_t faces = closeSmallHole(mesh, cb, max_hole_edges, supported, false)) {
      joins += faces;
      continue;
    }
    VertexId best;
    float best_d2 = std::numeric_limits<float>::infinity();
    const Vec3& p = mesh.position(cb);
    grid.forEachNear(p, [&](VertexId q) {
      if (q == cb || !isLiveBoundary(mesh, q))
        return;
      const float d2 = (mesh.position(q) - p).squaredNorm();
      if (d2 < best_d2 && !mesh.findHalfedge(cb, q).valid() && isCoalescingCandidate(mesh, cb, q)) {
        best_d2 = d2;
        best = q;
      }
    });
    if (best.valid() && coalesce(mesh, cb, best, supported))
      ++joins;
  }
  return joins;
}

} // namespace sgc
} // namespace pcl
