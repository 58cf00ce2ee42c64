/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "refinement/untangle.h"

#include "mesh/fan_fill.h"
#include "topology/cleanup.h"
#include "topology/cut_out.h"
#include "util/float_rounding.h"

#include <pcl_sgc/self_intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

namespace pcl {
namespace sgc {
namespace {

using Vec3 = NeuralMesh::Position;
using FacePairs = std::vector<std::array<FaceId, 2>>;

/** The pairs of the mesh's faces (listed in face order as copy's triangles)
 * that intersect in copy. */
FacePairs
pairsIn(const TriangleMesh& copy, const std::vector<FaceId>& face_of, unsigned threads)
{
  const SelfIntersectionReport report =
      findSelfIntersections(copy, std::numeric_limits<std::size_t>::max(), threads);
  FacePairs pairs;
  pairs.reserve(report.pairs.size());
  for (const auto& p : report.pairs)
    pairs.push_back({face_of[p[0]], face_of[p[1]]});
  return pairs;
}

/** Every pair of live faces that share no vertex and intersect, decided by
 * findSelfIntersections() where place() puts the vertices (one vertex per
 * slot: deleted slots are simply not referenced); when there are none, where
 * rounding those positions to float (as most files and pcl::PointXYZ store
 * them) puts them, where a pair apart by less than the rounding may touch. */
FacePairs
intersectingPairs(const NeuralMesh& mesh, const Placement& place, unsigned threads)
{
  TriangleMesh copy;
  copy.vertices.resize(mesh.vertexCapacity());
  for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i) {
    const Vec3& p = mesh.position(VertexId(i));
    if (place)
      copy.vertices[i] = place(p);
    else
      copy.vertices[i] = p.cast<double>();
  }
  std::vector<FaceId> face_of;
  face_of.reserve(mesh.numFaces());
  copy.triangles.reserve(mesh.numFaces());
  for (std::uint32_t f = 0; f < mesh.faceCapacity(); ++f) {
    if (mesh.isDeleted(FaceId(f)))
      continue;
    const auto v = mesh.faceVertices(FaceId(f));
    copy.triangles.push_back({v[0].idx, v[1].idx, v[2].idx});
    face_of.push_back(FaceId(f));
  }
  FacePairs pairs = pairsIn(copy, face_of, threads);
  if (!pairs.empty())
    return pairs;
  bool rounded = false;
  for (Eigen::Vector3d& p : copy.vertices) {
    const Eigen::Vector3d q = roundedToFloat(p);
    rounded = rounded || q != p;
    p = q;
  }
  return rounded ? pairsIn(copy, face_of, threads) : pairs;
}

/** The live faces of the pairs, each once. */
std::vector<FaceId>
facesOf(const NeuralMesh& mesh, const FacePairs& pairs)
{
  std::vector<FaceId> faces;
  for (const auto& p : pairs)
    for (const FaceId f : p)
      if (!mesh.isDeleted(f))
        faces.push_back(f);
  std::sort(faces.begin(), faces.end(), [](FaceId a, FaceId b) { return a.idx < b.idx; });
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  return faces;
}

/** The corners of the faces and the vertices within rings edges of them. */
std::vector<VertexId>
regionAround(const NeuralMesh& mesh, const std::vector<FaceId>& faces, unsigned rings)
{
  std::vector<char> in(mesh.vertexCapacity(), 0);
  std::vector<VertexId> region;
  for (const FaceId f : faces)
    for (const VertexId v : mesh.faceVertices(f))
      if (!in[v.idx]) {
        in[v.idx] = 1;
        region.push_back(v);
      }
  std::size_t ring_start = 0;
  for (unsigned r = 0; r < rings; ++r) {
    const std::size_t ring_end = region.size();
    for (std::size_t i = ring_start; i < ring_end; ++i)
      mesh.forEachOutgoing(region[i], [&](HalfedgeId h) {
        const VertexId w = mesh.toVertex(h);
        if (!in[w.idx]) {
          in[w.idx] = 1;
          region.push_back(w);
        }
      });
    ring_start = ring_end;
  }
  return region;
}

/** Mean of v's neighbours: all of them inside, its two boundary neighbours on
 * a boundary (so a boundary only straightens along itself). */
Vec3
neighbourMean(const NeuralMesh& mesh, VertexId v)
{
  const bool on_boundary = mesh.isBoundary(v);
  Vec3 sum = Vec3::Zero();
  int n = 0;
  mesh.forEachOutgoing(v, [&](HalfedgeId h) {
    if (on_boundary && !mesh.isBoundary(h) && !mesh.isBoundary(mesh.opposite(h)))
      return;
    sum += mesh.position(mesh.toVertex(h));
    ++n;
  });
  return n == 0 ? mesh.position(v) : Vec3(sum / static_cast<float>(n));
}

/** Uniform Laplacian sweeps over region (Jacobi: every move from the same
 * positions), along the tangent and the normal alike. pcl::MeshSmoothingLaplacianVTK
 * smooths a whole pcl::PolygonMesh; here only a few vertices of the half-edge
 * mesh move, and the rest must stay exactly where it is. */
void
relax(NeuralMesh& mesh, const std::vector<VertexId>& region, const UntangleOptions& options)
{
  std::vector<Vec3> moved(region.size());
  for (unsigned sweep = 0; sweep < options.relax_sweeps; ++sweep) {
    for (std::size_t i = 0; i < region.size(); ++i) {
      const Vec3& p = mesh.position(region[i]);
      moved[i] = p + options.relax_weight * (neighbourMean(mesh, region[i]) - p);
    }
    for (std::size_t i = 0; i < region.size(); ++i)
      mesh.position(region[i]) = moved[i];
  }
}

/** The side (+1 or -1) of the plane of face `of` on which the vertices
 * around the corners of face f mostly lie; 0 when they balance. */
int
sideOfNeighbourhood(const NeuralMesh& mesh, FaceId f, FaceId of, const Vec3& normal)
{
  const Vec3 origin = mesh.position(mesh.faceVertices(of)[0]);
  float sum = 0.0f;
  for (const VertexId c : mesh.faceVertices(f))
    mesh.forEachOutgoing(c, [&](HalfedgeId h) {
      sum += normal.dot(mesh.position(mesh.toVertex(h)) - origin);
    });
  return sum > 0.0f ? 1 : (sum < 0.0f ? -1 : 0);
}

/** Moves the faces of each pair apart along each other's normals: the
 * corners of one face that lie on the other's plane, or on the side away from
 * their own neighbourhood, go kSeparation of the other face's size onto that
 * side. A vertex of several faces takes the mean of its moves. */
void
pushApart(NeuralMesh& mesh, const FacePairs& pairs)
{
  constexpr float kSeparation = 0.05f;
  std::vector<VertexId> moved;
  std::vector<Vec3> sum(mesh.vertexCapacity(), Vec3::Zero());
  std::vector<int> count(mesh.vertexCapacity(), 0);
  for (const auto& p : pairs)
    for (int k = 0; k < 2; ++k) {
      const FaceId f = p[k], other = p[1 - k];
      const Vec3 n = mesh.faceNormal(other);
      const float twice_area = n.norm();
      if (!(twice_area > 0.0f))
        continue;
      const Vec3 unit = n / twice_area;
      const int side = sideOfNeighbourhood(mesh, f, other, unit);
      if (side == 0)
        continue;
      const float margin = kSeparation * std::sqrt(twice_area);
      const Vec3 origin = mesh.position(mesh.faceVertices(other)[0]);
      for (const VertexId c : mesh.faceVertices(f)) {
        const float d = static_cast<float>(side) * unit.dot(mesh.position(c) - origin);
        if (d >= margin)
          continue;
        if (count[c.idx]++ == 0)
          moved.push_back(c);
        sum[c.idx] += static_cast<float>(side) * (margin - d) * unit;
      }
    }
  for (const VertexId v : moved)
    mesh.position(v) += sum[v.idx] / static_cast<float>(count[v.idx]);
}

/** Deletes the smaller fans of every needle eye among candidates and among
 * the corners of the faces so deleted. cureBoundaries() would also delete spikes
 * and badly shaped vertices, which on a torn noisy mesh cascades through
 * thousands of faces; a needle eye is all that makes the mesh invalid. */
void
cureNeedleEyes(NeuralMesh& mesh, std::vector<VertexId> candidates, std::vector<VertexId>& removed)
{
  while (!candidates.empty()) {
    const VertexId u = candidates.back();
    candidates.pop_back();
    if (!mesh.isDeleted(u) && mesh.fanCount(u) > 1)
      deleteSmallerFans(mesh, u, candidates, removed);
  }
}

/** The last resort: deletes the larger face of each pair whose faces are
 * both still there (on noisy scans the large faces are the membranes that
 * span across the samples), and cures the needle eyes left. \return the
 * number of faces deleted, the needle eyes' included. */
std::size_t
deleteLargerFaces(NeuralMesh& mesh, const FacePairs& pairs, std::vector<VertexId>& removed)
{
  const std::size_t before = mesh.numFaces();
  std::vector<VertexId> corners;
  for (const auto& p : pairs) {
    if (mesh.isDeleted(p[0]) || mesh.isDeleted(p[1]))
      continue;
    const bool first = mesh.faceNormal(p[0]).squaredNorm() >= mesh.faceNormal(p[1]).squaredNorm();
    const FaceId f = first ? p[0] : p[1];
    for (const VertexId v : mesh.faceVertices(f))
      corners.push_back(v);
    mesh.deleteFace(f, &removed);
  }
  cureNeedleEyes(mesh, std::move(corners), removed);
  return before - mesh.numFaces();
}

/** Rounds of relaxing the faces of pairs and the rings around them (see
 * UntangleOptions::relax_rounds); pairs is updated. The distinct vertices
 * moved are counted in report. */
void
relaxRounds(NeuralMesh& mesh,
            FacePairs& pairs,
            const UntangleOptions& options,
            const Placement& place,
            UntangleReport& report)
{
  std::vector<char> relaxed(mesh.vertexCapacity(), 0);
  for (unsigned round = 0; round < options.relax_rounds && !pairs.empty(); ++round) {
    const std::vector<VertexId> region =
        regionAround(mesh, facesOf(mesh, pairs), std::min(round, options.max_rings));
    std::vector<Vec3> before(region.size());
    for (std::size_t i = 0; i < region.size(); ++i)
      before[i] = mesh.position(region[i]);
    relax(mesh, region, options);
    FacePairs relaxed_pairs = intersectingPairs(mesh, place, options.threads);
    if (relaxed_pairs.size() > pairs.size()) {
      // Relaxing made it no better here: the moves are undone.
      for (std::size_t i = 0; i < region.size(); ++i)
        mesh.position(region[i]) = before[i];
      return;
    }
    for (const VertexId v : region)
      if (!relaxed[v.idx]) {
        relaxed[v.idx] = 1;
        ++report.relaxed_vertices;
      }
    pairs = std::move(relaxed_pairs);
  }
}

/** Deletes faces until nothing intersects (deleting faces cannot make new
 * intersections, so this ends with none). \return the faces deleted. */
std::size_t
deleteUntilClean(NeuralMesh& mesh,
                 FacePairs& pairs,
                 const UntangleOptions& options,
                 const Placement& place,
                 std::vector<VertexId>& removed)
{
  std::size_t deleted = 0;
  while (!pairs.empty()) {
    deleted += deleteLargerFaces(mesh, pairs, removed);
    pairs = intersectingPairs(mesh, place, options.threads);
  }
  return deleted;
}

/** Per vertex slot, 1 where the vertex is in a closed component (label:
 * the components). */
std::vector<char>
inClosedComponents(const NeuralMesh& mesh, const std::vector<std::uint32_t>& label)
{
  std::vector<char> open(label.size(), 0);
  for (std::uint32_t i = 0; i < label.size(); ++i) {
    const VertexId v(i);
    if (!mesh.isDeleted(v) && !mesh.isIsolated(v) && mesh.isBoundary(v))
      open[label[i]] = 1;
  }
  std::vector<char> closed(label.size(), 0);
  for (std::uint32_t i = 0; i < label.size(); ++i)
    closed[i] = !open[label[i]];
  return closed;
}

/** The holes (boundary loops, as their half-edges in order) of at most
 * max_edges edges in components that were closed (was_closed, per vertex
 * slot then): where deletions opened a closed surface. */
std::vector<std::vector<HalfedgeId>>
openedHoles(const NeuralMesh& mesh, const std::vector<char>& was_closed, std::size_t max_edges)
{
  std::vector<std::vector<HalfedgeId>> holes;
  std::vector<char> seen(mesh.vertexCapacity(), 0);
  for (std::uint32_t i = 0; i < was_closed.size(); ++i) {
    const VertexId v(i);
    if (seen[i] || !was_closed[i] || mesh.isDeleted(v) || mesh.isIsolated(v) || !mesh.isBoundary(v))
      continue;
    std::vector<HalfedgeId> loop;
    const HalfedgeId start = mesh.halfedge(v);
    HalfedgeId h = start;
    do {
      loop.push_back(h);
      const VertexId w = mesh.toVertex(h);
      seen[w.idx] = 1;
      h = mesh.next(h);
    } while (h != start && loop.size() <= max_edges);
    if (h == start && loop.size() <= max_edges)
      holes.push_back(std::move(loop));
  }
  return holes;
}

/** Closes the hole with the fan from its corner corner (the loop's first
 * half-edge leaves corner 0): no new vertex, the other corners' diagonals.
 * \return false, mesh unchanged, when a face is refused (a diagonal that is
 * an edge of the mesh already). */
bool
fillFromCorner(NeuralMesh& mesh,
               const std::vector<HalfedgeId>& loop,
               std::size_t corner,
               Fill& fill,
               std::vector<VertexId>& removed)
{
  const std::size_t n = loop.size();
  const VertexId apex = mesh.fromVertex(loop[corner]);
  fill.centre = VertexId();
  fill.faces.clear();
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const HalfedgeId h = loop[(corner + i) % n];
    const FaceId f = mesh.addTriangle(mesh.fromVertex(h), mesh.toVertex(h), apex);
    if (!f.valid()) {
      removeFill(mesh, fill, removed);
      return false;
    }
    fill.faces.push_back(f);
  }
  return true;
}

/** The hole's corners, sorted: what names a hole from one pass to the next. */
std::vector<std::uint32_t>
holeKey(const NeuralMesh& mesh, const std::vector<HalfedgeId>& loop)
{
  std::vector<std::uint32_t> key;
  for (const HalfedgeId h : loop)
    key.push_back(mesh.fromVertex(h).idx);
  std::sort(key.begin(), key.end());
  return key;
}

/** Attempts made on each hole so far (holeKey()): attempt 0 is the fan
 * around a new centre vertex, attempt a > 0 the fan from corner a - 1. */
using HoleAttempts = std::map<std::vector<std::uint32_t>, std::size_t>;

/** The next untried fill of the hole (attempts: see HoleAttempts); only the
 * centre fan unless corners. False when none is left or every one left is
 * refused. */
bool
fillNext(NeuralMesh& mesh,
         const std::vector<HalfedgeId>& loop,
         bool corners,
         std::size_t& attempt,
         Fill& fill,
         std::vector<VertexId>& removed)
{
  // A hole of three edges has no other triangulation than one face.
  const std::size_t attempts = corners && loop.size() > 3 ? loop.size() + 1 : 1;
  for (; attempt < attempts; ++attempt) {
    const bool filled = attempt == 0 ? fillWithFan(mesh, loop, fill, removed)
                                     : fillFromCorner(mesh, loop, attempt - 1, fill, removed);
    if (filled) {
      ++attempt;
      return true;
    }
  }
  return false;
}

/// A piece the untangling cut off, with under this share of the faces of the
/// largest piece of its component, is small (removeCutLoosePieces()).
constexpr double kLooseShare = 0.01;

/** Mean length of the edges of the live faces (each interior edge twice). */
float
meanFaceEdge(const NeuralMesh& mesh)
{
  double sum = 0.0;
  std::size_t count = 0;
  for (std::uint32_t f = 0; f < mesh.faceCapacity(); ++f) {
    if (mesh.isDeleted(FaceId(f)))
      continue;
    const auto v = mesh.faceVertices(FaceId(f));
    for (int k = 0; k < 3; ++k)
      sum += (mesh.position(v[k]) - mesh.position(v[(k + 1) % 3])).norm();
    count += 3;
  }
  return count == 0 ? 0.0f : static_cast<float>(sum / static_cast<double>(count));
}

/** True when every face that fill's faces intersect (pairs) has a corner
 * within two rings of the fill, and one of them is a knot face (all its
 * edges shorter than knot_edge): a knot of tiny faces next to the hole, which
 * a larger hole takes in, not regular surface passing through (widening
 * there cuts through the surface). */
bool
meetsOnlyANearKnot(const NeuralMesh& mesh,
                   const Fill& fill,
                   const FacePairs& pairs,
                   float knot_edge)
{
  const auto in_fill = [&](FaceId f) {
    return std::find(fill.faces.begin(), fill.faces.end(), f) != fill.faces.end();
  };
  std::vector<char> near(mesh.vertexCapacity(), 0);
  for (const VertexId v : regionAround(mesh, fill.faces, 2))
    near[v.idx] = 1;
  bool knot = false;
  for (const auto& p : pairs)
    for (int k = 0; k < 2; ++k) {
      if (!in_fill(p[k]) || mesh.isDeleted(p[1 - k]))
        continue;
      const auto corners = mesh.faceVertices(p[1 - k]);
      if (!std::any_of(
              corners.begin(), corners.end(), [&](VertexId c) { return near[c.idx] != 0; }))
        return false;
      bool tiny = true;
      for (int e = 0; e < 3; ++e)
        tiny = tiny &&
               (mesh.position(corners[e]) - mesh.position(corners[(e + 1) % 3])).norm() < knot_edge;
      knot = knot || tiny;
    }
  return knot;
}

/** Takes fill out and widens its hole by the faces around the hole's
 * corners; the corners of the faces deleted are appended to touched.
 * \return the faces deleted (the fill's not counted). */
std::size_t
widenHole(NeuralMesh& mesh,
          const Fill& fill,
          std::vector<VertexId>& touched,
          std::vector<VertexId>& removed)
{
  std::vector<VertexId> corners;
  for (const FaceId f : fill.faces)
    for (const VertexId v : mesh.faceVertices(f))
      if (v != fill.centre)
        corners.push_back(v);
  removeFill(mesh, fill, removed);
  std::vector<FaceId> ring;
  for (const VertexId v : corners)
    if (!mesh.isDeleted(v))
      mesh.forEachOutgoing(v, [&](HalfedgeId h) {
        if (!mesh.isBoundary(h))
          ring.push_back(mesh.face(h));
      });
  std::sort(ring.begin(), ring.end(), [](FaceId a, FaceId b) { return a.idx < b.idx; });
  ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
  for (const FaceId f : ring) {
    for (const VertexId v : mesh.faceVertices(f))
      touched.push_back(v);
    mesh.deleteFace(f, &removed);
  }
  return ring.size();
}

/** Per vertex slot: whether the piece of the mesh it is in now (now: the
 * components now) has under kLooseShare of the faces of the largest piece of
 * its component before (label: the components then); false for a vertex of
 * no face. */
std::vector<char>
inSmallPieces(const NeuralMesh& mesh,
              const std::vector<std::uint32_t>& label,
              const std::vector<std::uint32_t>& now)
{
  std::vector<std::size_t> faces(now.size(), 0);
  std::vector<std::uint32_t> was(now.size(), VertexId::kInvalid); // piece -> component before
  for (std::uint32_t f = 0; f < mesh.faceCapacity(); ++f) {
    if (mesh.isDeleted(FaceId(f)))
      continue;
    for (const VertexId v : mesh.faceVertices(FaceId(f)))
      if (v.idx < label.size())
        was[now[v.idx]] = label[v.idx];
    ++faces[now[mesh.faceVertices(FaceId(f))[0].idx]];
  }
  std::vector<std::size_t> largest(label.size(), 0); // per component before: its largest piece
  for (std::uint32_t i = 0; i < now.size(); ++i)
    if (was[i] != VertexId::kInvalid)
      largest[was[i]] = std::max(largest[was[i]], faces[i]);
  std::vector<char> small(now.size(), 0);
  for (std::uint32_t i = 0; i < now.size(); ++i) {
    const VertexId v(i);
    const std::uint32_t piece = now[i];
    small[i] = !mesh.isDeleted(v) && !mesh.isIsolated(v) && was[piece] != VertexId::kInvalid &&
               static_cast<double>(faces[piece]) <
                   kLooseShare * static_cast<double>(largest[was[piece]]);
  }
  return small;
}

/** Closes again the holes the deletions opened in closed components
 * (label: the components before them; was_closed: per vertex slot, whether
 * its component was closed), each with its next untried fan (fillNext();
 * the fans from the corners only in a piece that is not small, since a small
 * piece so closed is deleted as cut loose while, open, it covers samples). A
 * fan that intersects is taken out; where a centre fan met only a knot of
 * tiny faces next to it, its hole is widened for the next pass. No vertex
 * moves, so the mesh is left without intersections (checked).
 * \return the holes closed; tried: whether any fan was tried. */
std::size_t
refillOpenedHoles(NeuralMesh& mesh,
                  const std::vector<std::uint32_t>& label,
                  const std::vector<char>& was_closed,
                  const UntangleOptions& options,
                  const Placement& place,
                  HoleAttempts& attempts,
                  UntangleReport& report,
                  std::vector<VertexId>& removed,
                  bool& tried)
{
  std::vector<Fill> fills;
  const std::vector<std::vector<HalfedgeId>> holes = openedHoles(mesh, was_closed, options.refill_edges);
  const std::vector<char> small =
      holes.empty() ? std::vector<char>() : inSmallPieces(mesh, label, componentLabels(mesh));
  for (const std::vector<HalfedgeId>& loop : holes) {
    Fill fill;
    const bool corners = !small[mesh.fromVertex(loop.front()).idx];
    if (fillNext(mesh, loop, corners, attempts[holeKey(mesh, loop)], fill, removed))
      fills.push_back(std::move(fill));
  }
  tried = !fills.empty();
  if (fills.empty())
    return 0;
  FacePairs pairs = intersectingPairs(mesh, place, options.threads);
  std::vector<char> intersecting(mesh.faceCapacity(), 0);
  for (const auto& p : pairs)
    intersecting[p[0].idx] = intersecting[p[1].idx] = 1;
  // A knot face: all edges under a tenth of the mean edge.
  const float knot_edge = 0.1f * meanFaceEdge(mesh);
  std::size_t kept = 0;
  std::vector<VertexId> touched;
  for (const Fill& fill : fills) {
    const auto hit = [&](FaceId f) { return intersecting[f.idx] != 0 || mesh.isDeleted(f); };
    const bool meets = std::any_of(fill.faces.begin(), fill.faces.end(), hit);
    const auto gone = [&](FaceId f) { return mesh.isDeleted(f); };
    if (!meets)
      ++kept;
    else if (fill.centre.valid() && std::none_of(fill.faces.begin(), fill.faces.end(), gone) &&
             meetsOnlyANearKnot(mesh, fill, pairs, knot_edge))
      report.deleted_faces += widenHole(mesh, fill, touched, removed);
    else
      removeFill(mesh, fill, removed);
  }
  const std::size_t before = mesh.numFaces();
  cureNeedleEyes(mesh, std::move(touched), removed);
  report.deleted_faces += before - mesh.numFaces();
  pairs = intersectingPairs(mesh, place, options.threads);
  report.deleted_faces += deleteUntilClean(mesh, pairs, options, place, removed);
  return kept;
}

/** Deletes the closed pieces the untangling cut loose: where a component of
 * the mesh before it (label: its components then) is now in several, the
 * closed ones with under kLooseShare of the largest one's faces (knots of
 * tiny faces cut off and closed by their fans). Open pieces are kept: on a
 * scan they still cover samples. */
void
removeCutLoosePieces(NeuralMesh& mesh,
                     const std::vector<std::uint32_t>& label,
                     std::vector<VertexId>& removed)
{
  const std::vector<std::uint32_t> now = componentLabels(mesh);
  const std::vector<char> small = inSmallPieces(mesh, label, now);
  const std::vector<char> closed = inClosedComponents(mesh, now);
  for (std::uint32_t i = 0; i < now.size(); ++i)
    if (small[i] && closed[i])
      mesh.deleteVertex(VertexId(i), &removed);
}

} // namespace

UntangleReport
untangle(NeuralMesh& mesh,
         const UntangleOptions& options,
         const Placement& place,
         std::vector<VertexId>& removed)
{
  UntangleReport report;
  FacePairs pairs = intersectingPairs(mesh, place, options.threads);
  report.pairs_before = pairs.size();
  for (unsigned round = 0; round < options.push_rounds && !pairs.empty(); ++round) {
    const std::vector<VertexId> corners = regionAround(mesh, facesOf(mesh, pairs), 0);
    std::vector<Vec3> before(corners.size());
    for (std::size_t i = 0; i < corners.size(); ++i)
      before[i] = mesh.position(corners[i]);
    pushApart(mesh, pairs);
    FacePairs pushed_pairs = intersectingPairs(mesh, place, options.threads);
    if (pushed_pairs.size() >= pairs.size()) {
      for (std::size_t i = 0; i < corners.size(); ++i)
        mesh.position(corners[i]) = before[i];
      break;
    }
    report.pushed_vertices += corners.size();
    pairs = std::move(pushed_pairs);
  }
  relaxRounds(mesh, pairs, options, place, report);
  if (!pairs.empty()) {
    const std::vector<std::uint32_t> label = componentLabels(mesh);
    const std::vector<char> was_closed = inClosedComponents(mesh, label);
    report.deleted_faces += deleteUntilClean(mesh, pairs, options, place, removed);
    HoleAttempts attempts;
    bool tried = true;
    for (unsigned pass = 0; pass < options.refill_passes && tried; ++pass)
      report.refilled_holes +=
          refillOpenedHoles(mesh, label, was_closed, options, place, attempts, report, removed, tried);
    removeCutLoosePieces(mesh, label, removed);
  }
  report.pairs_after = pairs.size();
  return report;
}

} // namespace sgc
} // namespace pcl
