/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/* Exact self-intersection test of a triangle mesh.
 *
 * Hand-written because the stack has no exact one: PCL has no
 * triangle-triangle test, VTK's vtkIntersectionPolyDataFilter and
 * vtkTriangle::TrianglesIntersect decide in floating point with tolerances (and
 * the filter builds the intersection curves, far more than a count needs),
 * Eigen has none, and CGAL (which has one) is not a dependency. The exact
 * arithmetic is Boost.Multiprecision's. */
#include <pcl_sgc/self_intersections.h>

#include "util/parallel.h"

#include <boost/multiprecision/cpp_int.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <queue>
#include <vector>

namespace pcl {
namespace sgc {
namespace {

using boost::multiprecision::cpp_int;

constexpr double kEpsilon = 0x1p-53; // half an ulp of 1: the rounding unit of a double
// Shewchuk's first error bounds of orient2d and orient3d ("Adaptive Precision
// Floating-Point Arithmetic and Fast Robust Geometric Predicates", 1997).
constexpr double kOrient2dBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;
constexpr double kOrient3dBound = (7.0 + 56.0 * kEpsilon) * kEpsilon;
// The bounds ignore underflow: below this permanent the exact path decides.
constexpr double kSmallestFilteredPermanent = 1e-280;

int
sign(const cpp_int& value)
{
  return value.sign();
}

/** The doubles as integers with one common power of two: values[i] =
 * out[i] * 2^e for one e (every double is m * 2^k with an integer m). */
template <std::size_t N>
std::array<cpp_int, N>
commonScaleIntegers(const std::array<double, N>& values)
{
  std::array<std::int64_t, N> mantissa{};
  std::array<int, N> exponent{};
  int lowest = INT_MAX;
  for (std::size_t i = 0; i < N; ++i) {
    if (values[i] == 0.0)
      continue;
    int e = 0;
    const double fraction = std::frexp(values[i], &e); // |fraction| in [0.5, 1)
    mantissa[i] = static_cast<std::int64_t>(std::ldexp(fraction, 53));
    exponent[i] = e - 53;
    lowest = std::min(lowest, exponent[i]);
  }
  std::array<cpp_int, N> out;
  for (std::size_t i = 0; i < N; ++i) {
    out[i] = mantissa[i];
    if (mantissa[i] != 0)
      out[i] <<= static_cast<unsigned>(exponent[i] - lowest);
  }
  return out;
}

int
orient2dExact(double ax, double ay, double bx, double by, double cx, double cy)
{
  const auto v = commonScaleIntegers<6>({ax, ay, bx, by, cx, cy});
  const cpp_int det = (v[2] - v[0]) * (v[5] - v[1]) - (v[3] - v[1]) * (v[4] - v[0]);
  return sign(det);
}

/** Sign of (b - a) x (c - a) in the plane: +1 when a, b, c turn counter-clockwise. */
int
orient2d(double ax, double ay, double bx, double by, double cx, double cy)
{
  const double left = (bx - ax) * (cy - ay);
  const double right = (by - ay) * (cx - ax);
  const double det = left - right;
  const double permanent = std::abs(left) + std::abs(right);
  if (permanent > kSmallestFilteredPermanent && std::isfinite(permanent) &&
      std::abs(det) > kOrient2dBound * permanent)
    return det > 0.0 ? 1 : -1;
  return orient2dExact(ax, ay, bx, by, cx, cy);
}

int
orient3dExact(const Eigen::Vector3d& a,
              const Eigen::Vector3d& b,
              const Eigen::Vector3d& c,
              const Eigen::Vector3d& d)
{
  const auto v = commonScaleIntegers<12>(
      {a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), c.x(), c.y(), c.z(), d.x(), d.y(), d.z()});
  const cpp_int ux = v[3] - v[0], uy = v[4] - v[1], uz = v[5] - v[2];
  const cpp_int vx = v[6] - v[0], vy = v[7] - v[1], vz = v[8] - v[2];
  const cpp_int wx = v[9] - v[0], wy = v[10] - v[1], wz = v[11] - v[2];
  const cpp_int det =
      ux * (vy * wz - vz * wy) + uy * (vz * wx - vx * wz) + uz * (vx * wy - vy * wx);
  return sign(det);
}

/** A corner projected on the coordinate plane that leaves out one axis. */
struct Point2 {
  double x, y;
};

Point2
project(const Eigen::Vector3d& p, int dropped_axis)
{
  return {p[(dropped_axis + 1) % 3], p[(dropped_axis + 2) % 3]};
}

int
orient2d(const Point2& a, const Point2& b, const Point2& c)
{
  return orient2d(a.x, a.y, b.x, b.y, c.x, c.y);
}

/** Sign of the normal's component along the dropped axis of the face's projection. */
int
projectedOrientation(const Eigen::Vector3d& a,
                     const Eigen::Vector3d& b,
                     const Eigen::Vector3d& c,
                     int dropped_axis)
{
  return orient2d(project(a, dropped_axis), project(b, dropped_axis), project(c, dropped_axis));
}

/** An axis whose normal component is exactly non-zero, the largest in floating
 * point among those; -1 when the corners are exactly collinear or one is not
 * finite. Projecting along it maps the face's plane one to one onto a
 * coordinate plane. */
int
projectionAxis(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  if (!a.allFinite() || !b.allFinite() || !c.allFinite())
    return -1;
  const Eigen::Vector3d n = (b - a).cross(c - a);
  int best = -1;
  for (int axis = 0; axis < 3; ++axis)
    if (projectedOrientation(a, b, c, axis) != 0 &&
        (best < 0 || std::abs(n[axis]) > std::abs(n[best])))
      best = axis;
  return best;
}

bool
lexicographicLess(const Point2& a, const Point2& b)
{
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

/** The closed segments pq and rs share a point. */
bool
segmentsIntersect(const Point2& p, const Point2& q, const Point2& r, const Point2& s)
{
  const int o1 = orient2d(p, q, r);
  const int o2 = orient2d(p, q, s);
  const int o3 = orient2d(r, s, p);
  const int o4 = orient2d(r, s, q);
  if (o1 * o2 > 0 || o3 * o4 > 0)
    return false;
  if (o1 != 0 || o2 != 0 || o3 != 0 || o4 != 0)
    return true;
  // All four on one line: the segments overlap as intervals along it.
  const auto [p_lo, p_hi] = std::minmax(p, q, lexicographicLess);
  const auto [r_lo, r_hi] = std::minmax(r, s, lexicographicLess);
  return !lexicographicLess(p_hi, r_lo) && !lexicographicLess(r_hi, p_lo);
}

/** p lies in the closed, non-degenerate triangle abc (either orientation). */
bool
insideTriangle(const Point2& p, const Point2& a, const Point2& b, const Point2& c)
{
  const int s1 = orient2d(a, b, p);
  const int s2 = orient2d(b, c, p);
  const int s3 = orient2d(c, a, p);
  const bool negative = s1 < 0 || s2 < 0 || s3 < 0;
  const bool positive = s1 > 0 || s2 > 0 || s3 > 0;
  return !(negative && positive);
}

/** Two closed coplanar triangles share a point: an edge of one crosses or
 * touches an edge of the other, or one holds a corner of the other. */
bool
coplanarTrianglesIntersect(const std::array<const Eigen::Vector3d*, 3>& a,
                           const std::array<const Eigen::Vector3d*, 3>& b,
                           int dropped_axis)
{
  std::array<Point2, 3> pa, pb;
  for (int i = 0; i < 3; ++i) {
    pa[i] = project(*a[i], dropped_axis);
    pb[i] = project(*b[i], dropped_axis);
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (segmentsIntersect(pa[i], pa[(i + 1) % 3], pb[j], pb[(j + 1) % 3]))
        return true;
  return insideTriangle(pa[0], pb[0], pb[1], pb[2]) || insideTriangle(pb[0], pa[0], pa[1], pa[2]);
}

/** Guigue and Devillers, "Fast and robust triangle-triangle overlap test using
 * orientation predicates" (J. Graphics Tools 8(1), 2003), on exact signs: the
 * triangles are brought into a canonical form in which p1 and p2 are alone on
 * their side of the other's plane, and two more orientations decide whether
 * the intervals the planes cut from the triangles overlap. */
class TriangleTriangleTest {
public:
  using Corners = std::array<const Eigen::Vector3d*, 3>;

  TriangleTriangleTest(const Corners& a, const Corners& b, int a_axis)
  : a_(a), b_(b), a_axis_(a_axis)
  {}

  bool
  intersect() const
  {
    const Eigen::Vector3d &p1 = *a_[0], &q1 = *a_[1], &r1 = *a_[2];
    const Eigen::Vector3d &p2 = *b_[0], &q2 = *b_[1], &r2 = *b_[2];
    const int dp1 = orient3dSign(p2, q2, r2, p1);
    const int dq1 = orient3dSign(p2, q2, r2, q1);
    const int dr1 = orient3dSign(p2, q2, r2, r1);
    if (dp1 != 0 && dp1 == dq1 && dp1 == dr1)
      return false;
    const int dp2 = orient3dSign(p1, q1, r1, p2);
    const int dq2 = orient3dSign(p1, q1, r1, q2);
    const int dr2 = orient3dSign(p1, q1, r1, r2);
    if (dp2 != 0 && dp2 == dq2 && dp2 == dr2)
      return false;
    if (dp1 > 0) {
      if (dq1 > 0)
        return canonicalT2(r1, p1, q1, p2, r2, q2, dp2, dr2, dq2);
      if (dr1 > 0)
        return canonicalT2(q1, r1, p1, p2, r2, q2, dp2, dr2, dq2);
      return canonicalT2(p1, q1, r1, p2, q2, r2, dp2, dq2, dr2);
    }
    if (dp1 < 0) {
      if (dq1 < 0)
        return canonicalT2(r1, p1, q1, p2, q2, r2, dp2, dq2, dr2);
      if (dr1 < 0)
        return canonicalT2(q1, r1, p1, p2, q2, r2, dp2, dq2, dr2);
      return canonicalT2(p1, q1, r1, p2, r2, q2, dp2, dr2, dq2);
    }
    if (dq1 < 0) {
      if (dr1 >= 0)
        return canonicalT2(q1, r1, p1, p2, r2, q2, dp2, dr2, dq2);
      return canonicalT2(p1, q1, r1, p2, q2, r2, dp2, dq2, dr2);
    }
    if (dq1 > 0) {
      if (dr1 > 0)
        return canonicalT2(p1, q1, r1, p2, r2, q2, dp2, dr2, dq2);
      return canonicalT2(q1, r1, p1, p2, q2, r2, dp2, dq2, dr2);
    }
    if (dr1 > 0)
      return canonicalT2(r1, p1, q1, p2, q2, r2, dp2, dq2, dr2);
    if (dr1 < 0)
      return canonicalT2(r1, p1, q1, p2, r2, q2, dp2, dr2, dq2);
    return coplanarTrianglesIntersect(a_, b_, a_axis_);
  }

private:
  using V = Eigen::Vector3d;

  /** Permutes T2 into its canonical form (the paper's TRI_TRI_3D). */
  bool
  canonicalT2(const V& p1,
              const V& q1,
              const V& r1,
              const V& p2,
              const V& q2,
              const V& r2,
              int dp2,
              int dq2,
              int dr2) const
  {
    if (dp2 > 0) {
      if (dq2 > 0)
        return intervalsOverlap(p1, r1, q1, r2, p2, q2);
      if (dr2 > 0)
        return intervalsOverlap(p1, r1, q1, q2, r2, p2);
      return intervalsOverlap(p1, q1, r1, p2, q2, r2);
    }
    if (dp2 < 0) {
      if (dq2 < 0)
        return intervalsOverlap(p1, q1, r1, r2, p2, q2);
      if (dr2 < 0)
        return intervalsOverlap(p1, q1, r1, q2, r2, p2);
      return intervalsOverlap(p1, r1, q1, p2, q2, r2);
    }
    if (dq2 < 0) {
      if (dr2 >= 0)
        return intervalsOverlap(p1, r1, q1, q2, r2, p2);
      return intervalsOverlap(p1, q1, r1, p2, q2, r2);
    }
    if (dq2 > 0) {
      if (dr2 > 0)
        return intervalsOverlap(p1, r1, q1, p2, q2, r2);
      return intervalsOverlap(p1, q1, r1, q2, r2, p2);
    }
    if (dr2 > 0)
      return intervalsOverlap(p1, q1, r1, r2, p2, q2);
    if (dr2 < 0)
      return intervalsOverlap(p1, r1, q1, r2, p2, q2);
    return coplanarTrianglesIntersect(a_, b_, a_axis_);
  }

  /** The paper's CHECK_MIN_MAX. */
  static bool
  intervalsOverlap(const V& p1, const V& q1, const V& r1, const V& p2, const V& q2, const V& r2)
  {
    return orient3dSign(p2, p1, q1, q2) <= 0 && orient3dSign(p2, r1, p1, r2) <= 0;
  }

  Corners a_, b_;
  int a_axis_;
};

/** A face that takes part in the test. */
struct TestedFace {
  std::uint32_t index;
  int axis; // projectionAxis() of its corners
  Eigen::Vector3d lo, hi;
};

bool
boxesOverlap(const TestedFace& a, const TestedFace& b)
{
  return (a.lo.array() <= b.hi.array()).all() && (b.lo.array() <= a.hi.array()).all();
}

bool
shareVertex(const Triangle& a, const Triangle& b)
{
  for (const std::uint32_t u : a)
    for (const std::uint32_t v : b)
      if (u == v)
        return true;
  return false;
}

/** The uniform grid of the broad phase. A cell's coordinates are monotone in
 * the point's (floor of a rounded (x - origin) / size, and subtraction,
 * division and floor are monotone in IEEE arithmetic), so a box covers the
 * cells from its low corner's to its high corner's, and the low corner of the
 * overlap of two boxes lies in a cell both cover: each overlapping pair is
 * taken in that one cell. No tolerance is needed. */
class FaceGrid {
public:
  static constexpr int kBitsPerAxis = 21;
  static constexpr std::int64_t kCellsPerAxis = std::int64_t(1) << kBitsPerAxis;

  FaceGrid(const Eigen::Vector3d& origin, const Eigen::Vector3d& extent, double cell_size)
  : origin_(origin), size_(cell_size)
  {
    // Never more cells along an axis than a key holds.
    size_ = std::max(size_, extent.maxCoeff() / static_cast<double>(kCellsPerAxis - 2));
  }

  Eigen::Array<std::int64_t, 3, 1>
  cell(const Eigen::Vector3d& p) const
  {
    Eigen::Array<std::int64_t, 3, 1> c;
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp(static_cast<std::int64_t>(std::floor((p[k] - origin_[k]) / size_)),
                        std::int64_t(0),
                        kCellsPerAxis - 1);
    return c;
  }

  static std::uint64_t
  key(const Eigen::Array<std::int64_t, 3, 1>& c)
  {
    return (static_cast<std::uint64_t>(c[0]) << (2 * kBitsPerAxis)) |
           (static_cast<std::uint64_t>(c[1]) << kBitsPerAxis) | static_cast<std::uint64_t>(c[2]);
  }

private:
  Eigen::Vector3d origin_;
  double size_;
};

struct CellEntry {
  std::uint64_t key;
  std::uint32_t face; // index into the tested faces
  bool
  operator<(const CellEntry& other) const
  {
    return key < other.key || (key == other.key && face < other.face);
  }
};

/** Collects the result: the count, the faces hit and the smallest pairs. */
class PairCollector {
public:
  PairCollector(std::size_t faces, std::size_t listed) : hit_(faces, 0), listed_(listed) {}

  void
  add(std::uint32_t a, std::uint32_t b)
  {
    ++pairs_;
    hit_[a] = hit_[b] = 1;
    if (listed_ == 0)
      return;
    const std::array<std::uint32_t, 2> pair{std::min(a, b), std::max(a, b)};
    if (smallest_.size() < listed_)
      smallest_.push(pair);
    else if (pair < smallest_.top()) {
      smallest_.pop();
      smallest_.push(pair);
    }
  }

  void
  fill(SelfIntersectionReport& report)
  {
    report.face_pairs = pairs_;
    report.faces = static_cast<std::size_t>(std::count(hit_.begin(), hit_.end(), 1));
    report.pairs.resize(smallest_.size());
    for (std::size_t i = smallest_.size(); i-- > 0; smallest_.pop())
      report.pairs[i] = smallest_.top();
  }

private:
  std::vector<char> hit_;
  std::size_t listed_;
  std::size_t pairs_ = 0;
  std::priority_queue<std::array<std::uint32_t, 2>> smallest_; // largest on top
};

// Faces whose box covers more grid cells than this are tested against every
// face instead of being entered in the grid (a few huge faces would fill it).
constexpr double kMaxCellsPerFace = 512;

} // namespace

int
orient3dSign(const Eigen::Vector3d& a,
             const Eigen::Vector3d& b,
             const Eigen::Vector3d& c,
             const Eigen::Vector3d& d)
{
  const double ux = b.x() - a.x(), uy = b.y() - a.y(), uz = b.z() - a.z();
  const double vx = c.x() - a.x(), vy = c.y() - a.y(), vz = c.z() - a.z();
  const double wx = d.x() - a.x(), wy = d.y() - a.y(), wz = d.z() - a.z();
  const double vywz = vy * wz, vzwy = vz * wy;
  const double vzwx = vz * wx, vxwz = vx * wz;
  const double vxwy = vx * wy, vywx = vy * wx;
  const double det = ux * (vywz - vzwy) + uy * (vzwx - vxwz) + uz * (vxwy - vywx);
  const double permanent = (std::abs(vywz) + std::abs(vzwy)) * std::abs(ux) +
                           (std::abs(vzwx) + std::abs(vxwz)) * std::abs(uy) +
                           (std::abs(vxwy) + std::abs(vywx)) * std::abs(uz);
  if (permanent > kSmallestFilteredPermanent && std::isfinite(permanent) &&
      std::abs(det) > kOrient3dBound * permanent)
    return det > 0.0 ? 1 : -1;
  return orient3dExact(a, b, c, d);
}

bool
trianglesIntersect(const Eigen::Vector3d& a0,
                   const Eigen::Vector3d& a1,
                   const Eigen::Vector3d& a2,
                   const Eigen::Vector3d& b0,
                   const Eigen::Vector3d& b1,
                   const Eigen::Vector3d& b2)
{
  const int a_axis = projectionAxis(a0, a1, a2);
  if (a_axis < 0 || projectionAxis(b0, b1, b2) < 0)
    return false;
  return TriangleTriangleTest({&a0, &a1, &a2}, {&b0, &b1, &b2}, a_axis).intersect();
}

namespace {

/** Faces per range of the per-face pass, cell groups per range of the pair
 * tests: enough work per range to pay for handing it out. */
constexpr std::size_t kFacesPerRange = 4096;
constexpr std::size_t kCellsPerRange = 1024;

/** The faces that take part, in face order, with their boxes and projection
 * axes (computed on threads threads); the others are counted in skipped. */
std::vector<TestedFace>
testedFaces(const TriangleMesh& mesh, unsigned threads, std::size_t& skipped)
{
  const Points& v = mesh.vertices;
  const std::size_t n = v.size();
  std::vector<TestedFace> all(mesh.triangles.size());
  parallelRanges(all.size(), kFacesPerRange, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t f = begin; f < end; ++f) {
      const Triangle& t = mesh.triangles[f];
      all[f].index = static_cast<std::uint32_t>(f);
      all[f].axis = -1;
      if (t[0] >= n || t[1] >= n || t[2] >= n || t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
        continue;
      all[f].axis = projectionAxis(v[t[0]], v[t[1]], v[t[2]]);
      all[f].lo = v[t[0]].cwiseMin(v[t[1]]).cwiseMin(v[t[2]]);
      all[f].hi = v[t[0]].cwiseMax(v[t[1]]).cwiseMax(v[t[2]]);
    }
  });
  std::vector<TestedFace> faces;
  faces.reserve(all.size());
  for (const TestedFace& f : all)
    if (f.axis >= 0)
      faces.push_back(f);
  skipped = all.size() - faces.size();
  return faces;
}

} // namespace

SelfIntersectionReport
findSelfIntersections(const TriangleMesh& mesh, std::size_t max_pairs_listed, unsigned threads)
{
  SelfIntersectionReport report;
  const Points& v = mesh.vertices;
  const std::vector<TestedFace> faces = testedFaces(mesh, threads, report.skipped_faces);
  PairCollector collector(mesh.triangles.size(), max_pairs_listed);
  if (faces.size() < 2) {
    collector.fill(report);
    return report;
  }

  using Pairs = std::vector<std::array<std::uint32_t, 2>>;
  const auto test = [&](const TestedFace& a, const TestedFace& b, Pairs& found) {
    const Triangle& ta = mesh.triangles[a.index];
    const Triangle& tb = mesh.triangles[b.index];
    if (shareVertex(ta, tb))
      return;
    if (TriangleTriangleTest(
            {&v[ta[0]], &v[ta[1]], &v[ta[2]]}, {&v[tb[0]], &v[tb[1]], &v[tb[2]]}, a.axis)
            .intersect())
      found.push_back({a.index, b.index});
  };

  // The cell edge: twice the mean of the boxes' longest sides, so that a
  // typical face covers one or two cells along each axis.
  Eigen::Vector3d lo = faces[0].lo, hi = faces[0].hi;
  double mean_side = 0.0;
  for (const TestedFace& f : faces) {
    lo = lo.cwiseMin(f.lo);
    hi = hi.cwiseMax(f.hi);
    mean_side += (f.hi - f.lo).maxCoeff();
  }
  mean_side /= static_cast<double>(faces.size());
  const FaceGrid grid(lo, hi - lo, 2.0 * mean_side);

  std::vector<CellEntry> entries;
  entries.reserve(faces.size() * 4);
  std::vector<std::uint32_t> oversized;
  for (std::uint32_t i = 0; i < faces.size(); ++i) {
    const auto c0 = grid.cell(faces[i].lo);
    const auto c1 = grid.cell(faces[i].hi);
    if ((c1 - c0 + 1).cast<double>().prod() > kMaxCellsPerFace) { // no int64 overflow
      oversized.push_back(i);
      continue;
    }
    Eigen::Array<std::int64_t, 3, 1> c;
    for (c[0] = c0[0]; c[0] <= c1[0]; ++c[0])
      for (c[1] = c0[1]; c[1] <= c1[1]; ++c[1])
        for (c[2] = c0[2]; c[2] <= c1[2]; ++c[2])
          entries.push_back({FaceGrid::key(c), i});
  }
  std::sort(entries.begin(), entries.end());
  std::vector<std::size_t> cell_start;
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (i == 0 || entries[i].key != entries[i - 1].key)
      cell_start.push_back(i);
  cell_start.push_back(entries.size());

  // Each range of cells, and each oversized face, lists its pairs in its own
  // slot; the collector takes them in slot order (its result depends on the
  // set of pairs only).
  const std::size_t cells = cell_start.size() - 1;
  const std::size_t cell_ranges = (cells + kCellsPerRange - 1) / kCellsPerRange;
  std::vector<Pairs> found(cell_ranges + oversized.size());
  parallelRanges(cells, kCellsPerRange, threads, [&](std::size_t first, std::size_t last) {
    Pairs& out = found[first / kCellsPerRange];
    for (std::size_t cell = first; cell < last; ++cell) {
      const std::size_t begin = cell_start[cell], end = cell_start[cell + 1];
      for (std::size_t i = begin; i < end; ++i) {
        const TestedFace& a = faces[entries[i].face];
        for (std::size_t j = i + 1; j < end; ++j) {
          const TestedFace& b = faces[entries[j].face];
          if (boxesOverlap(a, b) &&
              FaceGrid::key(grid.cell(a.lo.cwiseMax(b.lo))) == entries[begin].key)
            test(a, b, out);
        }
      }
    }
  });
  // Oversized faces against all others (and each other once).
  std::vector<char> is_oversized(faces.size(), 0);
  for (const std::uint32_t i : oversized)
    is_oversized[i] = 1;
  parallelFor(oversized.size(), threads, [&](std::size_t k) {
    const std::uint32_t i = oversized[k];
    for (std::uint32_t j = 0; j < faces.size(); ++j)
      if (j != i && (!is_oversized[j] || j > i) && boxesOverlap(faces[i], faces[j]))
        test(faces[i], faces[j], found[cell_ranges + k]);
  });
  for (const Pairs& pairs : found)
    for (const auto& pair : pairs)
      collector.add(pair[0], pair[1]);

  collector.fill(report);
  return report;
}

} // namespace sgc
} // namespace pcl
