/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "creases.h"

#include "seed_surface.h"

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
constexpr float kPlanarity = 0.25f;       // group vertices within 0.25 edge lengths of the plane
constexpr float kMinInlierShare = 0.7f;   // ... at least 70 % of them
constexpr float kMaxSnap = 0.5f;          // feature point within half an edge length
constexpr float kSampleFit = 0.05f;       // samples near it within 0.05 edge lengths of a plane
constexpr std::size_t kMinPlaneSamples = 3; // ... and at least 3 on each plane
constexpr float kMinSpread = 0.04f;       // a plane's samples spread over 0.2 x its reach across
constexpr float kMaxTilt = 0.966f;        // their plane within 15 degrees of the faces' normal
constexpr int kRefineRounds = 3;          // plane refits to the samples
constexpr float kRoughFit = 0.2f;         // after the first, samples within 0.2 edge lengths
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
 * within 20 degrees of n (v excluded): their median height. False for fewer
 * than kMinGroupFaces such faces, and unless most of those vertices
 * (kMinInlierShare) lie within tolerance of it: the cheap test that spares
 * the vertices of noisy or curved regions the samples' fit (refinePlanes()),
 * which places the plane. */
bool
planeOffset(const NeuralMesh& mesh,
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
  const auto middle = heights.begin() + static_cast<std::ptrdiff_t>(heights.size() / 2);
  std::nth_element(heights.begin(), middle, heights.end());
  offset = *middle;
  const auto inliers = std::count_if(heights.begin(), heights.end(),
                                     [&](float h) { return std::abs(h - offset) <= tolerance; });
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

/** True when the samples lie on the planes (n_k, offset_k): each within
 * tolerance of one of them, and every plane nearest to at least
 * kMinPlaneSamples of them. */
bool
samplesConfirm(const std::vector<Vec3>& samples,
               const std::vector<Vec3>& normals,
               const std::vector<float>& offsets,
               float tolerance)
{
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

/** Refits each plane to the samples that lie closer to it than to the
 * other planes (within `reach`, and not within `band` of another one):
 * its normal to their principal plane when they spread over it (kMinSpread)
 * and it stays within kMaxTilt of the faces' normal (faces_normals[k]),
 * its offset to their median height. The samples place a crease more
 * exactly than the faces that cut it. */
void
refinePlanes(const std::vector<Vec3>& samples,
             const std::vector<Vec3>& faces_normals,
             std::vector<Vec3>& normals,
             std::vector<float>& offsets,
             float reach,
             float band)
{
  std::vector<std::vector<Vec3>> members(normals.size());
  for (const Vec3& s : samples) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < normals.size(); ++k)
      if (std::abs(normals[k].dot(s) - offsets[k]) < std::abs(normals[best].dot(s) - offsets[best]))
        best = k;
    // A sample on another plane as well (near the crease) would tilt the fit.
    bool shared = false;
    for (std::size_t k = 0; k < normals.size(); ++k)
      shared |= k != best && std::abs(normals[k].dot(s) - offsets[k]) <= band;
    if (!shared && std::abs(normals[best].dot(s) - offsets[best]) <= reach)
      members[best].push_back(s);
  }
  for (std::size_t k = 0; k < normals.size(); ++k) {
    const std::vector<Vec3>& m = members[k];
    if (m.size() < kMinPlaneSamples)
      continue;
    const PrincipalPlane plane = principalPlane(m);
    const Vec3 n = plane.normal.dot(faces_normals[k]) < 0.0f ? Vec3(-plane.normal) : plane.normal;
    if (plane.variance[1] >= kMinSpread * reach * reach && n.dot(faces_normals[k]) >= kMaxTilt)
      normals[k] = n;
    std::vector<float> h;
    h.reserve(m.size());
    for (const Vec3& s : m)
      h.push_back(normals[k].dot(s));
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
  const std::vector<Vec3> faces_normals = normalGroups(faces, min_cosine);
  if (faces_normals.empty())
    return false;
  std::vector<Vec3> normals = faces_normals;
  const float edge = mesh.meanEdgeLength(v);
  std::vector<float> offsets(normals.size());
  for (std::size_t k = 0; k < normals.size(); ++k)
    if (!planeOffset(mesh, v, faces, normals[k], kPlanarity * edge, offsets[k]))
      return false;
  const Vec3& p = mesh.position(v);
  std::vector<Vec3> samples;
  near(p, samples);
  for (int round = 0; round < kRefineRounds; ++round) {
    refinePlanes(samples, faces_normals, normals, offsets, kMaxSnap * edge, kSampleFit * edge);
    // Samples far off every plane after the first fit (a curved or noisy
    // surface) would not come within tolerance in the next rounds.
    if (round == 0 && !samplesConfirm(samples, normals, offsets, kRoughFit * edge))
      return false;
  }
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
  return samplesConfirm(samples, normals, offsets, kSampleFit * edge);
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
