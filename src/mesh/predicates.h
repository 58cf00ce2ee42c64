/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "mesh/neural_mesh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

/** \file predicates.h
 * The geometric checks that the mesh operators' callers share: one copy of
 * each, so a flip, a collapse, a snap and a fit move agree on what "folds" means. */

namespace pcl {
namespace sgc {

/** \brief cot of the angle at c in triangle (a, b, c). */
inline float
cotAngle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c)
{
  const Eigen::Vector3f u = a - c;
  const Eigen::Vector3f v = b - c;
  const float cross = u.cross(v).norm();
  return u.dot(v) / std::max(cross, 1e-30f);
}

/** \brief Angle at c in triangle (a, b, c), radians. */
inline float
angleAt(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c)
{
  const Eigen::Vector3f u = a - c;
  const Eigen::Vector3f v = b - c;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

/** \brief The four corners of the faces at an interior edge e: a -> b is
 * halfedge(e, 0), c the corner of its face opposite the edge, d that of the
 * other face; a flip turns a-b into c-d. */
struct EdgeDiamond {
  VertexId a, b, c, d;
};

inline EdgeDiamond
edgeDiamond(const NeuralMesh& mesh, EdgeId e)
{
  const HalfedgeId h = NeuralMesh::halfedge(e, 0);
  const HalfedgeId o = NeuralMesh::halfedge(e, 1);
  return {mesh.fromVertex(h), mesh.toVertex(h), mesh.toVertex(mesh.next(h)),
          mesh.toVertex(mesh.next(o))};
}

/** \brief Flipping the edge between faces with normals f1 and f2 into faces
 * with normals g1 and g2 folds nothing over: each new face agrees with the
 * old pair (the normals may be unnormalised: area weighted). */
inline bool
flipKeepsFacing(const Eigen::Vector3f& f1,
                const Eigen::Vector3f& f2,
                const Eigen::Vector3f& g1,
                const Eigen::Vector3f& g2)
{
  const Eigen::Vector3f old = f1 + f2;
  return !(g1.dot(old) <= 0.0f || g2.dot(old) <= 0.0f);
}

/** \brief With v moved from `from` to `to`, every face of v (but those at
 * `except`) turns by less than acos(min_cosine); f(a, b, to) may add a test
 * of its own for the face (v, a, b). */
template <typename Extra>
bool
moveKeepsFaces(const NeuralMesh& mesh,
               VertexId v,
               const Eigen::Vector3f& from,
               const Eigen::Vector3f& to,
               float min_cosine,
               VertexId except,
               Extra&& extra)
{
  return mesh.allFacesAt(v, [&](VertexId ia, VertexId ib) {
    if (ia == except || ib == except)
      return true;
    const Eigen::Vector3f& a = mesh.position(ia);
    const Eigen::Vector3f& b = mesh.position(ib);
    const Eigen::Vector3f before = (a - from).cross(b - from);
    const Eigen::Vector3f after = (a - to).cross(b - to);
    return before.dot(after) > min_cosine * before.norm() * after.norm() && extra(a, b);
  });
}

/** \brief moveKeepsFaces without an extra test. */
inline bool
moveKeepsFaces(const NeuralMesh& mesh,
               VertexId v,
               const Eigen::Vector3f& from,
               const Eigen::Vector3f& to,
               float min_cosine,
               VertexId except = VertexId())
{
  return moveKeepsFaces(mesh, v, from, to, min_cosine, except,
                        [](const Eigen::Vector3f&, const Eigen::Vector3f&) { return true; });
}

} // namespace sgc
} // namespace pcl
