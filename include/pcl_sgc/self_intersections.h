/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/types.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

/** \file self_intersections.h
 * Self-intersections of a triangle mesh, decided exactly.
 *
 * Two faces intersect when their closed triangles share a point: a crossing,
 * a touch at a point or along a segment, and an overlap of coplanar faces all
 * count. The decision is exact for the double coordinates as they are (every
 * double is a dyadic rational): orientation signs are computed in floating
 * point with a Shewchuk-style error bound and, when the bound cannot decide,
 * again in integer arithmetic of unbounded size. */

namespace pcl {
namespace sgc {

/** \brief What findSelfIntersections() found. */
struct SelfIntersectionReport {
  /** \brief Pairs of faces that share no vertex index and whose triangles
   * intersect. Faces that share a vertex (neighbours in a fan or across an
   * edge) are never counted, even when they fold onto each other. */
  std::size_t face_pairs = 0;
  std::size_t faces = 0; ///< faces in at least one such pair
  /** \brief Faces left out of the test: an index out of range, a repeated
   * index, a corner that is not finite, or three exactly collinear corners
   * (no interior: such faces are counted as degenerate by computeQuality()). */
  std::size_t skipped_faces = 0;
  /** \brief The first intersecting pairs in lexicographic order, each as
   * (smaller face index, larger face index), at most the number asked for. */
  std::vector<std::array<std::uint32_t, 2>> pairs;
};

/** \brief Counts the pairs of faces of mesh that intersect (see the file
 * comment), pairs sharing a vertex index excluded.
 *
 * Candidates come from a uniform grid over the faces' bounding boxes (each
 * overlapping pair of boxes is tested exactly once); each candidate is decided
 * by the exact triangle-triangle test of trianglesIntersect(). The result does
 * not depend on the order of the faces beyond their indices.
 * Cost O(faces + candidate pairs); about 1 s for a million faces.
 * \param max_pairs_listed how many of the intersecting pairs to list in
 *        SelfIntersectionReport::pairs (the smallest ones)
 * \param threads threads the tests run on (0 = every core); the report is
 *        the same for any number */
SelfIntersectionReport
findSelfIntersections(const TriangleMesh& mesh,
                      std::size_t max_pairs_listed = 10,
                      unsigned threads = 0);

/** \brief True when the closed triangles (a0, a1, a2) and (b0, b1, b2) share a
 * point, decided exactly (Guigue and Devillers' test on exact orientation
 * signs; coplanar triangles by exact 2D orientations in a projection). A
 * triangle with exactly collinear corners has no interior and intersects
 * nothing, nor does one with a corner that is not finite. */
bool
trianglesIntersect(const Eigen::Vector3d& a0,
                   const Eigen::Vector3d& a1,
                   const Eigen::Vector3d& a2,
                   const Eigen::Vector3d& b0,
                   const Eigen::Vector3d& b1,
                   const Eigen::Vector3d& b2);

/** \brief Sign (-1, 0 or +1) of the exact determinant
 * ((b - a) x (c - a)) . (d - a): +1 when d lies on the side of the plane of
 * (a, b, c) that its normal (right-hand rule) points to. */
int
orient3dSign(const Eigen::Vector3d& a,
             const Eigen::Vector3d& b,
             const Eigen::Vector3d& c,
             const Eigen::Vector3d& d);

} // namespace sgc
} // namespace pcl
