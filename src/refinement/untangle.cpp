/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "refinement/untangle.h"

#include "topology/cut_out.h"

#include <pcl_sgc/self_intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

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
    const Eigen::Vector3d q = p.cast<float>().cast<double>();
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
      break;
    }
    for (const VertexId v : region)
      if (!relaxed[v.idx]) {
        relaxed[v.idx] = 1;
        ++report.relaxed_vertices;
      }
    pairs = std::move(relaxed_pairs);
  }
  // Deleting faces cannot make new intersections: this ends with none.
  while (!pairs.empty()) {
    report.deleted_faces += deleteLargerFaces(mesh, pairs, removed);
    pairs = intersectingPairs(mesh, place, options.threads);
  }
  report.pairs_after = pairs.size();
  return report;
}

} // namespace sgc
} // namespace pcl
