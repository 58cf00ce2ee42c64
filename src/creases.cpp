/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "creases.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace pcl {
namespace sgc {
namespace {

using Vec3 = Eigen::Vector3f;

constexpr std::size_t kMaxFaces = 64;     // two-ring faces considered at most
constexpr std::size_t kMinGroupFaces = 2; // faces a plane is fitted to at least
constexpr float kMemberCosine = 0.94f;    // a face within 20 degrees of its group's normal
constexpr float kPlanarity = 0.1f;        // group vertices within 0.1 edge lengths of the plane
constexpr float kMinInlierShare = 0.7f;   // ... at least 70 % of them
constexpr float kMaxSnap = 0.5f;          // feature point within half an edge length
constexpr float kSampleFit = 0.05f;       // samples near it within 0.05 edge lengths of a plane
constexpr std::size_t kMinPlaneSamples = 3; // ... and at least 3 on each plane
constexpr float kMinGain = 0.1745f;       // flips must save 10 degrees of bending
constexpr float kMinFlipAngle = 0.1745f;  // and leave no angle below 10 degrees
constexpr int kFlipPasses = 4;

struct RingFace {
  FaceId face;
  Vec3 normal; // unit
  float area;
};

/** The faces of v's two-ring (faces at v or at one of its neighbours). */
std::vector<RingFace>
twoRingFaces(const NeuralMesh& mesh, VertexId v)
{
  std::vector<FaceId> faces;
  const auto collect = [&](VertexId u) {
    mesh.forEachOutgoing(u, [&](HalfedgeId h) {
      if (!mesh.isBoundary(h) && faces.size() < kMaxFaces)
        faces.push_back(mesh.face(h));
    });
  };
  collect(v);
  mesh.forEachOutgoing(v, [&](HalfedgeId h) { collect(mesh.toVertex(h)); });
  std::sort(faces.begin(), faces.end(), [](FaceId a, FaceId b) { return a.idx < b.idx; });
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  std::vector<RingFace> out;
  for (const FaceId f : faces) {
    const Vec3 n = mesh.faceNormal(f);
    const float len = n.norm();
    if (len > 0.0f)
      out.push_back({f, n / len, 0.5f * len});
  }
  return out;
}

/** True when every face at v is within half the feature angle of their
 * mean normal: no feature runs through v's one-ring (the cheap test that
 * spares most vertices the two-ring analysis). */
bool
isSmooth(const NeuralMesh& mesh, VertexId v, float min_cosine)
{
  std::array<Vec3, 32> normals;
  std::size_t n = 0;
  Vec3 mean = Vec3::Zero();
  mesh.forEachOutgoing(v, [&](HalfedgeId h) {
    if (mesh.isBoundary(h) || n == normals.size())
      return;
    normals[n] = mesh.faceNormal(mesh.face(h)).normalized();
    mean += normals[n++];
  });
  if (n == 0 || !(mean.norm() > 0.0f))
    return true;
  mean.normalize();
  const float half = std::cos(0.5f * std::acos(std::clamp(min_cosine, -1.0f, 1.0f)));
  for (std::size_t i = 0; i < n; ++i)
    if (normals[i].dot(mean) < half)
      return false;
  return true;
}

/** Area-weighted unit mean of the normals closest to `centre` among centres. */
Vec3
groupMean(const std::vector<RingFace>& faces, const std::vector<Vec3>& centres, std::size_t k)
{
  Vec3 sum = Vec3::Zero();
  for (const RingFace& f : faces) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < centres.size(); ++i)
      if (f.normal.dot(centres[i]) > f.normal.dot(centres[best]))
        best = i;
    if (best == k)
      sum += f.area * f.normal;
  }
  const float len = sum.norm();
  return len > 0.0f ? Vec3(sum / len) : centres[k];
}

/** Two or three groups of face normals more than the feature angle apart
 * (2-means seeded by the most different normals, then a third group of the
 * faces far from both). Empty when the faces are all alike. */
std::vector<Vec3>
normalGroups(const std::vector<RingFace>& faces, float min_cosine)
{
  Vec3 mean = Vec3::Zero();
  for (const RingFace& f : faces)
    mean += f.area * f.normal;
  const auto farthest = [&faces](const Vec3& from) {
    const RingFace* best = &faces.front();
    for (const RingFace& f : faces)
      if (f.normal.dot(from) < best->normal.dot(from))
        best = &f;
    return best->normal;
  };
  std::vector<Vec3> centres{farthest(mean.normalized())};
  centres.push_back(farthest(centres[0]));
  if (centres[0].dot(centres[1]) > min_cosine)
    return {};
  for (int it = 0; it < 3; ++it)
    centres = {groupMean(faces, centres, 0), groupMean(faces, centres, 1)};
  if (centres[0].dot(centres[1]) > min_cosine)
    return {};
  Vec3 third = Vec3::Zero();
  std::size_t n_third = 0;
  for (const RingFace& f : faces)
    if (f.normal.dot(centres[0]) < min_cosine && f.normal.dot(centres[1]) < min_cosine) {
      third += f.area * f.normal;
      ++n_third;
    }
  if (n_third >= kMinGroupFaces && third.norm() > 0.0f) {
    // A corner's third plane leaves the pencil of the first two; faces that
    // straddle the crease (normals between the two) do not.
    third.normalize();
    const Vec3 axis = centres[0].cross(centres[1]).normalized();
    const float sine = std::sqrt(std::max(0.0f, 1.0f - min_cosine * min_cosine));
    if (third.dot(centres[0]) < min_cosine && third.dot(centres[1]) < min_cosine &&
        std::abs(third.dot(axis)) > sine)
      centres.push_back(third);
  }
  return centres;
}

/** Offset of the plane with unit normal n through the vertices of the faces
 * within 20 degrees of n (v excluded): the mean of the heights within
 * tolerance of their median; false unless those are most of them (the
 * faces are planar). */
bool
fitPlane(const NeuralMesh& mesh,
         VertexId v,
         const std::vector<RingFace>& faces,
         const Vec3& n,
         float tolerance,
         float& offset)
{
  std::vector<float> heights;
  std::size_t members = 0;
  for (const RingFace& f : faces) {
    if (f.normal.dot(n) < kMemberCosine)
      continue;
    ++members;
    for (const VertexId u : mesh.faceVertices(f.face))
      if (u != v)
        heights.push_back(n.dot(mesh.position(u)));
  }
  if (members < kMinGroupFaces)
    return false;
  std::vector<float> sorted(heights);
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  const float median = sorted[sorted.size() / 2];
  double sum = 0.0;
  std::size_t inliers = 0;
  for (const float h : heights)
    if (std::abs(h - median) <= tolerance) {
      sum += h;
      ++inliers;
    }
  offset = static_cast<float>(sum / static_cast<double>(std::max<std::size_t>(inliers, 1)));
  return static_cast<float>(inliers) >= kMinInlierShare * static_cast<float>(heights.size());
}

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
  const Vec3& a = mesh.position(mesh.fromVertex(h));
  const Vec3& b = mesh.position(mesh.toVertex(h));
  const Vec3& c = mesh.position(mesh.toVertex(mesh.next(h)));
  const Vec3& d = mesh.position(mesh.toVertex(mesh.next(o)));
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
  if (after > before - kMinGain)
    return false;
  // No fold: each new face agrees with the old pair.
  const Vec3 old = f1 + f2;
  if (g1.dot(old) <= 0.0f || g2.dot(old) <= 0.0f)
    return false;
  if (smallestAngle(d, c, a) < kMinFlipAngle || smallestAngle(c, d, b) < kMinFlipAngle)
    return false;
  if (!mesh.isFlipOk(e))
    return false;
  mesh.flip(e);
  return true;
}

/** True when moving v to p turns none of its faces by more than 90 degrees. */
bool
keepsFaces(const NeuralMesh& mesh, VertexId v, const Vec3& p)
{
  const Vec3& q = mesh.position(v);
  return mesh.allFacesAt(v, [&](VertexId ia, VertexId ib) {
    const Vec3& a = mesh.position(ia);
    const Vec3& b = mesh.position(ib);
    return (a - q).cross(b - q).dot((a - p).cross(b - p)) > 0.0f;
  });
}

/** True when the samples near p lie on the planes (n_k, offset_k): each
 * within tolerance of one of them, and every plane nearest to at least
 * kMinPlaneSamples of them. */
bool
samplesConfirm(const NearSamples& near,
               const Vec3& p,
               const std::vector<Vec3>& normals,
               const std::vector<float>& offsets,
               float tolerance)
{
  std::vector<Vec3> samples;
  near(p, samples);
  std::array<std::size_t, 3> on_plane{0, 0, 0};
  for (const Vec3& s : samples) {
    std::size_t best = 0;
    float best_distance = std::numeric_limits<float>::infinity();
    for (std::size_t k = 0; k < normals.size(); ++k) {
      const float d = std::abs(normals[k].dot(s) - offsets[k]);
      if (d < best_distance) {
        best_distance = d;
        best = k;
      }
    }
    if (best_distance > tolerance)
      return false;
    ++on_plane[best];
  }
  for (std::size_t k = 0; k < normals.size(); ++k)
    if (on_plane[k] < kMinPlaneSamples)
      return false;
  return true;
}

/** Replaces each plane's offset by the median height of the samples near p
 * that lie closer to it than to the other planes (within `reach`): the
 * samples place a crease more exactly than the vertices that cut it. */
void
refineOffsets(const NearSamples& near,
              const Vec3& p,
              const std::vector<Vec3>& normals,
              std::vector<float>& offsets,
              float reach)
{
  std::vector<Vec3> samples;
  near(p, samples);
  std::vector<std::vector<float>> heights(normals.size());
  for (const Vec3& s : samples) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < normals.size(); ++k)
      if (std::abs(normals[k].dot(s) - offsets[k]) < std::abs(normals[best].dot(s) - offsets[best]))
        best = k;
    if (std::abs(normals[best].dot(s) - offsets[best]) <= reach)
      heights[best].push_back(normals[best].dot(s));
  }
  for (std::size_t k = 0; k < normals.size(); ++k) {
    std::vector<float>& h = heights[k];
    if (h.size() < kMinPlaneSamples)
      continue;
    std::nth_element(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(h.size() / 2), h.end());
    offsets[k] = h[h.size() / 2];
  }
}

} // namespace

bool
findFeaturePoint(const NeuralMesh& mesh,
                 VertexId v,
                 float min_cosine,
                 const NearSamples& near,
                 NeuralMesh::Position& target)
{
  if (mesh.isDeleted(v) || mesh.isBoundary(v) || isSmooth(mesh, v, min_cosine))
    return false;
  const std::vector<RingFace> faces = twoRingFaces(mesh, v);
  if (faces.size() < 2 * kMinGroupFaces)
    return false;
  const std::vector<Vec3> normals = normalGroups(faces, min_cosine);
  if (normals.empty())
    return false;
  const float edge = mesh.meanEdgeLength(v);
  std::vector<float> offsets(normals.size());
  for (std::size_t k = 0; k < normals.size(); ++k)
    if (!fitPlane(mesh, v, faces, normals[k], kPlanarity * edge, offsets[k]))
      return false;
  const Vec3& p = mesh.position(v);
  refineOffsets(near, p, normals, offsets, kMaxSnap * edge);
  if (normals.size() == 3) {
    Eigen::Matrix3f m;
    m << normals[0].transpose(), normals[1].transpose(), normals[2].transpose();
    target = m.colPivHouseholderQr().solve(Vec3(offsets[0], offsets[1], offsets[2]));
  }
  else {
    // The point of both planes nearest to p: p + l0 n0 + l1 n1.
    const float g = normals[0].dot(normals[1]);
    Eigen::Matrix2f m;
    m << 1.0f, g, g, 1.0f;
    const Eigen::Vector2f l = m.inverse() * Eigen::Vector2f(offsets[0] - normals[0].dot(p),
                                                            offsets[1] - normals[1].dot(p));
    target = p + l[0] * normals[0] + l[1] * normals[1];
  }
  if (!target.allFinite() || (target - p).norm() > kMaxSnap * edge)
    return false;
  return samplesConfirm(near, target, normals, offsets, kSampleFit * edge);
}

std::vector<VertexId>
snapToFeatures(NeuralMesh& mesh, float min_cosine, const NearSamples& near)
{
  std::vector<std::pair<VertexId, NeuralMesh::Position>> targets;
  NeuralMesh::Position target;
  for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i)
    if (findFeaturePoint(mesh, VertexId(i), min_cosine, near, target))
      targets.emplace_back(VertexId(i), target);
  std::vector<VertexId> moved;
  for (const auto& [v, p] : targets)
    if (keepsFaces(mesh, v, p)) {
      mesh.position(v) = p;
      moved.push_back(v);
    }
  return moved;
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
