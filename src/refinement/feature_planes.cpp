/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "refinement/feature_planes.h"

#include "learning/seed_surface.h"
#include "util/random.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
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
constexpr float kMaxCornerSnap = 0.75f;   // a corner within three quarters of one
constexpr float kMaxOffShare = 0.02f;     // but for 2 % of them (the edge of the set may reach a
                                          // corner's third plane, too few to fit)
constexpr std::size_t kMinPlaneSamples = 3; // ... and at least 3 on each plane
constexpr float kMinSpread = 0.04f;       // a plane's samples spread over 0.2 x its reach across
constexpr float kMaxTilt = 0.966f;        // their plane within 15 degrees of the faces' normal
constexpr int kRefineRounds = 3;          // plane refits to the samples
constexpr float kRoughFit = 0.2f;         // after the first, samples within 0.2 edge lengths
constexpr int kRansacDraws = 64;          // sample triples tried per plane
constexpr std::size_t kPreviewStride = 4; // RANSAC counts every 4th sample before all
constexpr float kMinRansacShare = 0.1f;   // a plane the samples alone show holds 10 % of them
constexpr int kBentRounds = 4;            // sample assignments and height-field fits of bent surfaces
constexpr std::size_t kMinBentSamples = 12; // samples a height field is fitted to at least
constexpr float kMaxBend = 1.0f;          // second-order coefficients within 1 / edge length
constexpr int kCreaseSteps = 8;           // Gauss-Newton steps onto two bent surfaces
constexpr int kProjectionSteps = 4;       // Newton steps onto one

/** How far samples may lie from the planes they confirm. */
struct Tolerance {
  float fine;  // the final test
  float rough; // the first test, after one refit
  float reach; // samples a plane is refitted to
};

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

/** True when v's one-ring and its neighbours' are smooth (isSmooth()): no
 * feature runs through its two-ring. A vertex on a bevel across a crease
 * has a smooth one-ring but not its neighbours on the crease. */
bool
isTwoRingSmooth(const NeuralMesh& mesh, VertexId v, float min_cosine)
{
  if (!isSmooth(mesh, v, min_cosine))
    return false;
  bool smooth = true;
  mesh.forEachOutgoing(v, [&](HalfedgeId h) {
    smooth = smooth && isSmooth(mesh, mesh.toVertex(h), min_cosine);
  });
  return smooth;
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

/** True when the unit normal c leaves the pencil of a and b (the normals
 * of faces that straddle their crease): by more than the feature angle. */
bool
leavesPencil(const Vec3& a, const Vec3& b, const Vec3& c, float min_cosine)
{
  const float sine = std::sqrt(std::max(0.0f, 1.0f - min_cosine * min_cosine));
  return std::abs(c.dot(a.cross(b).normalized())) > sine;
}

/** Three groups of face normals (3-means seeded by the two most different
 * normals and the normal farthest from both) pairwise more than the feature
 * angle apart, the third out of the first two's pencil: a corner. Empty
 * otherwise. */
std::vector<Vec3>
cornerGroups(const std::vector<RingFace>& faces, const Vec3& a, const Vec3& b, float min_cosine)
{
  const auto closeness = [&](const Vec3& n) { return std::max(n.dot(a), n.dot(b)); };
  const RingFace* third = &faces.front();
  for (const RingFace& f : faces)
    if (closeness(f.normal) < closeness(third->normal))
      third = &f;
  if (closeness(third->normal) >= min_cosine)
    return {};
  std::vector<Vec3> c{a, b, third->normal};
  for (int it = 0; it < 3; ++it)
    c = {groupMean(faces, c, 0), groupMean(faces, c, 1), groupMean(faces, c, 2)};
  if (c[0].dot(c[1]) > min_cosine || c[0].dot(c[2]) > min_cosine || c[1].dot(c[2]) > min_cosine ||
      !leavesPencil(c[0], c[1], c[2], min_cosine))
    return {};
  return c;
}

/** Two or three groups of face normals more than the feature angle apart:
 * the corner groups when there are three (cornerGroups()), else 2-means
 * seeded by the most different normals, then a third group of the faces
 * far from both. Empty when the faces are all alike. */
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
  const std::vector<Vec3> corner = cornerGroups(faces, centres[0], centres[1], min_cosine);
  if (!corner.empty())
    return corner;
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
    if (third.dot(centres[0]) < min_cosine && third.dot(centres[1]) < min_cosine &&
        leavesPencil(centres[0], centres[1], third, min_cosine))
      centres.push_back(third);
  }
  return centres;
}

/** Offset of the plane with unit normal n through the vertices of the faces
 * within 20 degrees of n (v excluded): their median height. False for fewer
 * than kMinGroupFaces such faces, and unless most of those vertices
 * (kMinInlierShare) lie within tolerance of it; where it fails, the samples
 * give the offset (densestHeight()), and the samples' fit (refinePlanes())
 * places the plane either way. */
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

/** The offset of the plane with unit normal n that most samples lie within
 * `tolerance` of: the centre of the densest window of their heights. The
 * samples place a plane where the faces are too uneven to (planeOffset()). */
float
densestHeight(const std::vector<Vec3>& samples, const Vec3& n, float tolerance)
{
  std::vector<float> h;
  h.reserve(samples.size());
  for (const Vec3& s : samples)
    h.push_back(n.dot(s));
  std::sort(h.begin(), h.end());
  std::size_t best_first = 0;
  std::size_t best_count = 0;
  for (std::size_t first = 0, last = 0; first < h.size(); ++first) {
    while (last < h.size() && h[last] <= h[first] + 2.0f * tolerance)
      ++last;
    if (last - first > best_count) {
      best_count = last - first;
      best_first = first;
    }
  }
  return h.empty() ? 0.0f : 0.5f * (h[best_first] + h[best_first + best_count - 1]);
}

/** Distance from a sample to the feature's surface k. */
using SurfaceDistance = std::function<float(std::size_t, const Vec3&)>;

SurfaceDistance
planesDistance(const std::vector<Vec3>& normals, const std::vector<float>& offsets)
{
  return [&normals, &offsets](std::size_t k, const Vec3& s) { return std::abs(normals[k].dot(s) - offsets[k]); };
}

/** True when the samples lie on the feature's `surfaces` surfaces: each
 * (all but kMaxOffShare of them) within tolerance of one of them, and every
 * surface nearest to at least kMinPlaneSamples of them. */
bool
samplesConfirm(const std::vector<Vec3>& samples,
               std::size_t surfaces,
               const SurfaceDistance& distance,
               float tolerance)
{
  const auto max_off = static_cast<std::size_t>(kMaxOffShare * static_cast<float>(samples.size()));
  std::size_t off = 0;
  std::array<std::size_t, 3> on_plane{0, 0, 0};
  for (const Vec3& s : samples) {
    std::size_t best = 0;
    float best_distance = std::numeric_limits<float>::infinity();
    for (std::size_t k = 0; k < surfaces; ++k) {
      const float d = distance(k, s);
      if (d < best_distance) {
        best_distance = d;
        best = k;
      }
    }
    if (best_distance > tolerance) {
      if (++off > max_off)
        return false;
      continue;
    }
    ++on_plane[best];
  }
  for (std::size_t k = 0; k < surfaces; ++k)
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

/** Adds a third plane (a corner's) to the two of a crease when the samples
 * off both within tolerance lie on one plane within tolerance, more than
 * the feature angle from both and out of their pencil. */
bool
addCornerPlane(const std::vector<Vec3>& samples,
               float min_cosine,
               float tolerance,
               std::vector<Vec3>& normals,
               std::vector<float>& offsets)
{
  std::vector<Vec3> off;
  for (const Vec3& s : samples)
    if (std::abs(normals[0].dot(s) - offsets[0]) > tolerance &&
        std::abs(normals[1].dot(s) - offsets[1]) > tolerance)
      off.push_back(s);
  if (off.size() < kMinPlaneSamples)
    return false;
  const Vec3 n = principalPlane(off).normal;
  if (std::abs(n.dot(normals[0])) > min_cosine || std::abs(n.dot(normals[1])) > min_cosine ||
      !leavesPencil(normals[0], normals[1], n, min_cosine))
    return false;
  std::vector<float> h;
  h.reserve(off.size());
  for (const Vec3& s : off)
    h.push_back(n.dot(s));
  std::nth_element(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(h.size() / 2), h.end());
  const float offset = h[h.size() / 2];
  for (const float x : h)
    if (std::abs(x - offset) > tolerance)
      return false;
  normals.push_back(n);
  offsets.push_back(offset);
  return true;
}

/** The point where three planes meet. */
Vec3
cornerPoint(const FeaturePlanes& planes)
{
  Eigen::Matrix3f m;
  m << planes.normals[0].transpose(), planes.normals[1].transpose(), planes.normals[2].transpose();
  return m.colPivHouseholderQr().solve(Vec3(planes.offsets[0], planes.offsets[1], planes.offsets[2]));
}


/** The directions in which the three creases of a corner leave it: along
 * the line of planes i and j (pairs (0, 1), (0, 2), (1, 2)), towards the
 * samples on those two planes. */
std::vector<Vec3>
creaseRays(const std::vector<Vec3>& samples, const FeaturePlanes& planes)
{
  const Vec3& corner = planes.corner;
  std::array<Vec3, 3> mean{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  for (const Vec3& s : samples) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < 3; ++k)
      if (std::abs(planes.normals[k].dot(s) - planes.offsets[k]) <
          std::abs(planes.normals[best].dot(s) - planes.offsets[best]))
        best = k;
    mean[best] += s - corner;
  }
  std::vector<Vec3> rays;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i + 1; j < 3; ++j) {
      const Vec3 u = planes.normals[i].cross(planes.normals[j]).normalized();
      rays.push_back(u.dot(mean[i] + mean[j]) < 0.0f ? Vec3(-u) : u);
    }
  return rays;
}

/** Refits the planes (initially `normals` and `offsets`, from groups of
 * faces with normals faces_normals) to the samples and confirms them
 * (samplesConfirm()), first within kRoughFit edge lengths, then within
 * kFeatureSampleFit; a corner's third plane is added when the samples show it
 * (addCornerPlane()). */
bool
confirmPlanes(const std::vector<Vec3>& samples,
              float min_cosine,
              const Tolerance& tol,
              std::vector<Vec3> faces_normals,
              std::vector<Vec3>& normals,
              std::vector<float>& offsets)
{
  // Samples far off every plane after the first fit (a curved or noisy
  // surface) would not come within the fine tolerance after the others.
  const std::array<float, 2> tolerance{tol.rough, tol.fine};
  const std::array<int, 2> rounds{1, kRefineRounds - 1};
  for (std::size_t stage = 0; stage < tolerance.size(); ++stage) {
    for (int round = 0; round < rounds[stage]; ++round)
      refinePlanes(samples, faces_normals, normals, offsets, tol.reach, tol.fine);
    if (samplesConfirm(samples, normals.size(), planesDistance(normals, offsets), tolerance[stage]))
      continue;
    // Near a corner, the faces may show two of its planes and the samples three.
    if (normals.size() == 3 ||
        !addCornerPlane(samples, min_cosine, tolerance[stage], normals, offsets))
      return false;
    faces_normals.push_back(normals.back());
    for (int round = 0; round < kRefineRounds - 1; ++round)
      refinePlanes(samples, faces_normals, normals, offsets, tol.reach, tol.fine);
    if (!samplesConfirm(samples, normals.size(), planesDistance(normals, offsets), tolerance[stage]))
      return false;
  }
  return true;
}

/** The offsets of the planes with the given normals through the faces of
 * v's two-ring near them (planeOffset()), or where those are too uneven,
 * through the most samples (densestHeight()). */
std::vector<float>
facesOffsets(const NeuralMesh& mesh,
             VertexId v,
             const std::vector<RingFace>& faces,
             const std::vector<Vec3>& normals,
             const Tolerance& tol,
             const std::vector<Vec3>& samples)
{
  const float edge = mesh.meanEdgeLength(v);
  std::vector<float> offsets(normals.size());
  for (std::size_t k = 0; k < normals.size(); ++k)
    if (!planeOffset(mesh, v, faces, normals[k], kPlanarity * edge, offsets[k]))
      offsets[k] = densestHeight(samples, normals[k], tol.rough);
  return offsets;
}

/** The samples not taken, of every stride-th one, within tolerance of the
 * plane n . x = d. */
std::size_t
countOnPlane(const std::vector<Vec3>& samples,
             const std::vector<char>& taken,
             const Vec3& n,
             float d,
             float tolerance,
             std::size_t stride)
{
  std::size_t count = 0;
  for (std::size_t m = 0; m < samples.size(); m += stride)
    count += !taken[m] && std::abs(n.dot(samples[m]) - d) <= tolerance;
  return count;
}

/** The plane through three of the samples (drawn kRansacDraws times) that
 * the most samples not yet `taken` lie within tolerance of. False when no
 * plane holds kMinRansacShare of the samples (any three samples span a
 * plane). */
bool
dominantPlane(const std::vector<Vec3>& samples,
              const std::vector<char>& taken,
              float tolerance,
              Random& random,
              Vec3& normal,
              float& offset)
{
  const auto count_of_samples = static_cast<std::uint32_t>(samples.size());
  std::size_t best = 0;
  for (int draw = 0; draw < kRansacDraws; ++draw) {
    const std::uint32_t i = random.index(count_of_samples);
    const std::uint32_t j = random.index(count_of_samples);
    const std::uint32_t k = random.index(count_of_samples);
    if (taken[i] || taken[j] || taken[k])
      continue;
    const Vec3 cross = (samples[j] - samples[i]).cross(samples[k] - samples[i]);
    if (!(cross.squaredNorm() > 0.0f)) // a sample drawn twice
      continue;
    const Vec3 n = cross.normalized();
    const float d = n.dot(samples[i]);
    // Every kPreviewStride-th sample first: most planes through three
    // samples hold too few of them to be worth counting in full.
    const std::size_t preview = kPreviewStride * countOnPlane(samples, taken, n, d, tolerance, kPreviewStride);
    if (static_cast<float>(preview) < kMinRansacShare * static_cast<float>(samples.size()))
      continue;
    const std::size_t count = countOnPlane(samples, taken, n, d, tolerance, 1);
    if (count > best) {
      best = count;
      normal = n;
      offset = d;
    }
  }
  return static_cast<float>(best) >= kMinRansacShare * static_cast<float>(samples.size());
}

/** The feature planes the samples alone show where the faces outline none
 * (they round the feature off): the two planes (RANSAC) that hold the most
 * samples, more than the feature angle apart, confirmed by the samples,
 * their crease within tol.reach of p. */
bool
samplesPlanes(const std::vector<Vec3>& samples,
              const Vec3& p,
              float min_cosine,
              const Tolerance& tol,
              std::uint32_t seed,
              std::vector<Vec3>& normals,
              std::vector<float>& offsets)
{
  if (samples.size() < 2 * kMinPlaneSamples)
    return false;
  Random random(seed + 1);
  std::vector<char> taken(samples.size(), 0);
  normals.assign(2, Vec3::Zero());
  offsets.assign(2, 0.0f);
  const float tolerance = tol.fine;
  for (std::size_t k = 0; k < 2; ++k) {
    if (!dominantPlane(samples, taken, tolerance, random, normals[k], offsets[k]))
      return false;
    for (std::size_t m = 0; m < samples.size(); ++m)
      taken[m] |= std::abs(normals[k].dot(samples[m]) - offsets[k]) <= tolerance;
  }
  if (std::abs(normals[0].dot(normals[1])) > min_cosine)
    return false;
  if (!confirmPlanes(samples, min_cosine, tol, normals, normals, offsets))
    return false;
  FeaturePlanes planes;
  planes.normals = {normals[0], normals[1]};
  planes.offsets = {offsets[0], offsets[1]};
  return (creasePoint(planes, p) - p).norm() <= tol.reach;
}

/** Distance from x to the bent surface, to first order. */
float
bentDistance(const BentSurface& b, const Vec3& x)
{
  const float g = b.gradient(x).norm();
  const float f = std::abs(b.value(x));
  return g > 0.0f ? f / g : f;
}

/** Distance from a sample to bent surface k (bentDistance()). */
SurfaceDistance
bentSurfacesDistance(const std::vector<BentSurface>& bent)
{
  return [&bent](std::size_t k, const Vec3& s) { return bentDistance(bent[k], s); };
}

/** Fits the surface's height field to the points by least squares (its
 * frame kept), by the normal equations in coordinates divided by `scale`
 * (about an edge length, so that they are well conditioned); false for
 * fewer than kMinBentSamples points or when they do not determine it. */
bool
fitHeightField(const std::vector<Vec3>& points, float scale, BentSurface& surface)
{
  if (points.size() < kMinBentSamples)
    return false;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
  Vec6 ath = Vec6::Zero();
  for (const Vec3& point : points) {
    const Vec3 d = (point - surface.origin) / scale;
    const double u = d.dot(surface.u_axis);
    const double v = d.dot(surface.v_axis);
    Vec6 row;
    row << 1.0, u, v, u * u, u * v, v * v;
    ata.selfadjointView<Eigen::Lower>().rankUpdate(row);
    ath += row * static_cast<double>(d.dot(surface.normal));
  }
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(ata.selfadjointView<Eigen::Lower>());
  const Vec6 pivots = ldlt.vectorD().cwiseAbs();
  if (ldlt.info() != Eigen::Success || !(pivots.minCoeff() > 1e-9 * pivots.maxCoeff()))
    return false;
  const Vec6 c = ldlt.solve(ath);
  if (!c.allFinite())
    return false;
  // Back to input units: h = scale * (c0 + c1 u' + ... ) with u' = u / scale.
  const std::array<double, 6> unit{scale, 1.0, 1.0, 1.0 / scale, 1.0 / scale, 1.0 / scale};
  for (std::size_t k = 0; k < 6; ++k)
    surface.c[k] = static_cast<float>(c(static_cast<Eigen::Index>(k)) * unit[k]);
  return true;
}

/** The two bent surfaces the samples near p lie on, starting from the
 * planes of the faces' two groups: kBentRounds times, every sample goes to
 * the surface nearer to it (within reach the first time, within the rough
 * tolerance after; none within the fine tolerance of both, which would bend
 * the fits towards each other) and each surface is fitted to its samples
 * (fitHeightField()). False when a fit fails or bends more than kMaxBend. */
bool
fitBentSurfaces(const std::vector<Vec3>& samples,
                const Vec3& p,
                const std::vector<Vec3>& normals,
                const std::vector<float>& offsets,
                const Tolerance& tol,
                float edge,
                std::vector<BentSurface>& bent)
{
  bent.assign(2, BentSurface());
  for (std::size_t k = 0; k < 2; ++k) {
    bent[k].normal = normals[k];
    bent[k].origin = p + (offsets[k] - normals[k].dot(p)) * normals[k];
    bent[k].u_axis = normals[k].unitOrthogonal();
    bent[k].v_axis = normals[k].cross(bent[k].u_axis);
  }
  const SurfaceDistance distance = bentSurfacesDistance(bent);
  for (int round = 0; round < kBentRounds; ++round) {
    const float reach = round == 0 ? tol.reach : tol.rough;
    std::array<std::vector<Vec3>, 2> members;
    for (const Vec3& s : samples) {
      const float d0 = bentDistance(bent[0], s);
      const float d1 = bentDistance(bent[1], s);
      if (std::max(d0, d1) > tol.fine && std::min(d0, d1) <= reach)
        members[d0 <= d1 ? 0 : 1].push_back(s);
    }
    for (std::size_t k = 0; k < 2; ++k)
      if (!fitHeightField(members[k], edge, bent[k]))
        return false;
    // Samples that the first fits leave far off both (a smooth bend, noise)
    // would not come within the fine tolerance after the others.
    if (round == 0 && !samplesConfirm(samples, 2, distance, tol.rough))
      return false;
  }
  for (const BentSurface& b : bent)
    for (std::size_t k = 3; k < 6; ++k)
      if (std::abs(b.c[k]) * edge > kMaxBend)
        return false;
  return true;
}

/** The crease between two curved surfaces the samples show where the faces'
 * two groups outline one (fitBentSurfaces()), confirmed by the samples as
 * planes are, within tol.reach of p, the surfaces' normals there more than
 * the feature angle apart. */
bool
bentPlanes(const std::vector<Vec3>& samples,
           const Vec3& p,
           const std::vector<Vec3>& faces_normals,
           const std::vector<float>& offsets,
           float min_cosine,
           const Tolerance& tol,
           float edge,
           FeaturePlanes& planes)
{
  if (faces_normals.size() != 2)
    return false;
  std::vector<BentSurface> bent;
  if (!fitBentSurfaces(samples, p, faces_normals, offsets, tol, edge, bent))
    return false;
  const SurfaceDistance distance = bentSurfacesDistance(bent);
  if (!samplesConfirm(samples, 2, distance, tol.fine))
    return false;
  planes.bent = bent;
  const Vec3 crease = creasePoint(planes, p);
  if (!crease.allFinite() || (crease - p).norm() > tol.reach)
    return false;
  const Vec3 n0 = bent[0].gradient(crease).normalized();
  const Vec3 n1 = bent[1].gradient(crease).normalized();
  if (!(n0.dot(n1) < min_cosine))
    return false;
  planes.normals = {n0, n1};
  planes.offsets = {n0.dot(crease), n1.dot(crease)};
  return true;
}

/** Gauss-Newton steps from p onto the curve where two bent surfaces meet:
 * each the shortest move that zeroes both values to first order. Not
 * finite when the surfaces' gradients are (nearly) parallel there. */
Vec3
bentCrease(const std::vector<BentSurface>& bent, const Vec3& p)
{
  Vec3 x = p;
  for (int step = 0; step < kCreaseSteps; ++step) {
    const Vec3 g0 = bent[0].gradient(x);
    const Vec3 g1 = bent[1].gradient(x);
    Eigen::Matrix2f m;
    m << g0.dot(g0), g0.dot(g1), g0.dot(g1), g1.dot(g1);
    if (!(m.determinant() > 1e-6f * m(0, 0) * m(1, 1)))
      return Vec3::Constant(std::numeric_limits<float>::quiet_NaN());
    const Eigen::Vector2f l = m.inverse() * Eigen::Vector2f(bent[0].value(x), bent[1].value(x));
    x -= l[0] * g0 + l[1] * g1;
  }
  return x;
}

} // namespace

/** The point of the ray from origin in unit direction ray nearest to p. */
NeuralMesh::Position
pointOnRay(const Vec3& origin, const Vec3& ray, const Vec3& p)
{
  return origin + std::max(0.0f, (p - origin).dot(ray)) * ray;
}

float
BentSurface::value(const Vec3& x) const
{
  const Vec3 d = x - origin;
  const float u = d.dot(u_axis);
  const float v = d.dot(v_axis);
  return d.dot(normal) - (c[0] + c[1] * u + c[2] * v + c[3] * u * u + c[4] * u * v + c[5] * v * v);
}

Vec3
BentSurface::gradient(const Vec3& x) const
{
  const Vec3 d = x - origin;
  const float u = d.dot(u_axis);
  const float v = d.dot(v_axis);
  return normal - (c[1] + 2.0f * c[3] * u + c[4] * v) * u_axis - (c[2] + c[4] * u + 2.0f * c[5] * v) * v_axis;
}

float
featureDistance(const FeaturePlanes& planes, std::size_t k, const Vec3& p)
{
  if (!planes.bent.empty())
    return bentDistance(planes.bent[k], p);
  return std::abs(planes.normals[k].dot(p) - planes.offsets[k]);
}

NeuralMesh::Position
projectOnto(const FeaturePlanes& planes, std::size_t k, const Vec3& p)
{
  if (planes.bent.empty())
    return p + (planes.offsets[k] - planes.normals[k].dot(p)) * planes.normals[k];
  const BentSurface& b = planes.bent[k];
  Vec3 x = p;
  for (int step = 0; step < kProjectionSteps; ++step) {
    const Vec3 g = b.gradient(x);
    const float g2 = g.squaredNorm();
    if (!(g2 > 0.0f))
      break;
    x -= (b.value(x) / g2) * g;
  }
  return x;
}

/** The point of the line where the two planes meet nearest to p. */
NeuralMesh::Position
creasePoint(const FeaturePlanes& planes, const Vec3& p)
{
  if (!planes.bent.empty())
    return bentCrease(planes.bent, p);
  // p + l0 n0 + l1 n1 on both planes.
  const Vec3& n0 = planes.normals[0];
  const Vec3& n1 = planes.normals[1];
  const float d0 = planes.offsets[0];
  const float d1 = planes.offsets[1];
  const float g = n0.dot(n1);
  Eigen::Matrix2f m;
  m << 1.0f, g, g, 1.0f;
  const Eigen::Vector2f l = m.inverse() * Eigen::Vector2f(d0 - n0.dot(p), d1 - n1.dot(p));
  return p + l[0] * n0 + l[1] * n1;
}

bool
findFeaturePlanes(const NeuralMesh& mesh,
                  VertexId v,
                  float min_cosine,
                  const NearSamples& near,
                  FeaturePlanes& planes)
{
  if (mesh.isDeleted(v) || mesh.isBoundary(v) || isTwoRingSmooth(mesh, v, min_cosine))
    return false;
  const std::vector<RingFace> faces = twoRingFaces(mesh, v);
  if (faces.size() < 2 * kMinGroupFaces)
    return false;
  const std::vector<Vec3> faces_normals = normalGroups(faces, min_cosine);
  if (faces_normals.empty())
    return false;
  const float edge = mesh.meanEdgeLength(v);
  const Tolerance tol{kFeatureSampleFit * edge, kRoughFit * edge, kMaxSnap * edge};
  std::vector<Vec3> samples;
  near(mesh.position(v), samples);
  std::vector<Vec3> normals;
  std::vector<float> offsets;
  planes.bent.clear();
  planes.rays.clear();
  planes.reach = kMaxSnap * edge;
  // The planes the groups of faces outline, confirmed by the samples; else
  // those the samples alone show; else two bent surfaces from the faces' planes.
  const std::vector<float> faces_offsets = facesOffsets(mesh, v, faces, faces_normals, tol, samples);
  normals = faces_normals;
  offsets = faces_offsets;
  if (!confirmPlanes(samples, min_cosine, tol, faces_normals, normals, offsets) &&
      !samplesPlanes(samples, mesh.position(v), min_cosine, tol, v.idx, normals, offsets))
    return bentPlanes(samples, mesh.position(v), faces_normals, faces_offsets, min_cosine, tol, edge, planes);
  planes.normals = normals;
  planes.offsets = offsets;
  if (normals.size() == 3) {
    planes.corner = cornerPoint(planes);
    planes.rays = creaseRays(samples, planes);
  }
  return true;
}

std::vector<NeuralMesh::Position>
featureTargets(const FeaturePlanes& planes, const NeuralMesh::Position& p, bool with_corner)
{
  std::vector<Vec3> targets;
  const auto keep = [&](const Vec3& t, float reach) {
    if (t.allFinite() && (t - p).norm() <= reach)
      targets.push_back(t);
  };
  const auto nearest_first = [&p](const Vec3& a, const Vec3& b) {
    return (a - p).squaredNorm() < (b - p).squaredNorm();
  };
  std::vector<Vec3> creases;
  if (planes.normals.size() == 3) {
    const Vec3& corner = planes.corner;
    if (with_corner)
      keep(corner, kMaxCornerSnap / kMaxSnap * planes.reach);
    for (const Vec3& ray : planes.rays)
      creases.push_back(pointOnRay(corner, ray, p));
  }
  else
    creases.push_back(creasePoint(planes, p));
  std::vector<Vec3> projections;
  for (std::size_t k = 0; k < planes.normals.size(); ++k)
    projections.push_back(projectOnto(planes, k, p));
  std::sort(creases.begin(), creases.end(), nearest_first);
  std::sort(projections.begin(), projections.end(), nearest_first);
  for (const Vec3& t : creases)
    keep(t, planes.reach);
  for (const Vec3& t : projections)
    keep(t, planes.reach);
  return targets;
}

} // namespace sgc
} // namespace pcl
