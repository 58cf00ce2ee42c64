/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "mesh/neural_mesh.h"

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

/** \file feature_planes.h
 * The planes of a sharp feature at a vertex, found from the faces around it
 * and confirmed by the samples near it: the detection half of the
 * discontinuity-vertex pass (discontinuity_vertices.h moves the vertices). */

namespace pcl {
namespace sgc {

/** \brief How near a plane, in mean edge lengths, the samples near a
 * feature must lie to confirm it (findFeaturePlanes()): samples whose noise
 * exceeds this confirm no feature. */
constexpr float kFeatureSampleFit = 0.05f;

/** \brief Writes the samples nearest to a point (about a hundred). */
using NearSamples = std::function<void(const NeuralMesh::Position&, std::vector<NeuralMesh::Position>&)>;

/** \brief One side of a crease between curved surfaces (a cylinder meeting
 * a plane, two cylinders): the height field h(u, v) = c0 + c1 u + c2 v +
 * c3 u^2 + c4 u v + c5 v^2 over the plane through origin with unit normal
 * `normal`, u and v along the unit tangents u_axis and v_axis. */
struct BentSurface {
  NeuralMesh::Position origin = NeuralMesh::Position::Zero();
  NeuralMesh::Position normal = NeuralMesh::Position::UnitZ();
  NeuralMesh::Position u_axis = NeuralMesh::Position::UnitX();
  NeuralMesh::Position v_axis = NeuralMesh::Position::UnitY();
  std::array<float, 6> c{};

  /** \brief (x - origin) . normal - h(u, v): 0 on the surface. */
  float
  value(const NeuralMesh::Position& x) const;

  /** \brief The gradient of value() at x (its length is about 1 near origin). */
  NeuralMesh::Position
  gradient(const NeuralMesh::Position& x) const;
};

/** \brief The planes of a sharp feature: two (a crease) or three (a corner). */
struct FeaturePlanes {
  std::vector<NeuralMesh::Position> normals; ///< unit normals n_k
  std::vector<float> offsets;                ///< the planes are n_k . x = offsets[k]
  /** \brief A crease between curved surfaces: its two surfaces, with normals
   * and offsets their tangent planes where the crease passes the vertex;
   * empty for a crease or corner of planes. */
  std::vector<BentSurface> bent;
  /** \brief At a corner, the unit directions in which the creases of planes
   * (0, 1), (0, 2) and (1, 2) leave it; empty for a crease. */
  std::vector<NeuralMesh::Position> rays;
  NeuralMesh::Position corner = NeuralMesh::Position::Zero(); ///< where three planes meet
  float reach = 0.0f; ///< how far a vertex may move onto them
};

/** \brief Whether an interior vertex lies on a sharp feature, and its planes:
 * the faces of its two-ring fall into two (a crease) or three (a corner)
 * groups of faces whose normals differ by more than the feature angle, the
 * groups' planes are fitted to the samples near v that lie on one of them
 * only (a third plane is added when the samples off two lie on one), and
 * the samples near v confirm the planes: all but 2 % of them lie within 0.05
 * edge lengths of one of them, and each plane holds some of them (a curved or
 * noisy surface leaves some samples off every plane when there are enough
 * of them: the trainer passes about a hundred). Where the faces round the
 * feature off too much for that, the two planes that hold the most samples
 * (RANSAC, each a tenth of them, their crease within reach of v) are
 * confirmed the same way. Where neither holds and the faces show two
 * groups, the samples may lie on two curved surfaces (a cylinder meeting a
 * plane): each side is fitted a quadratic height field (BentSurface) and
 * confirmed the same way, provided their normals where they meet near v
 * still differ by more than the feature angle. A vertex is tested when a
 * feature runs through its one-ring or a neighbour's. reach is half a mean
 * edge length.
 * \param min_cosine cosine of the feature angle, in (-1, 1). */
bool
findFeaturePlanes(const NeuralMesh& mesh,
                  VertexId v,
                  float min_cosine,
                  const NearSamples& near,
                  FeaturePlanes& planes);

/** \brief Where a vertex at p on the feature may go, best first: the corner
 * (when with_corner), the points of the creases nearest to p (at a corner, of
 * the crease rays), then the projections of p onto the planes, nearest
 * first; only those within planes.reach of p (the corner: within 1.5 x
 * planes.reach). */
std::vector<NeuralMesh::Position>
featureTargets(const FeaturePlanes& planes, const NeuralMesh::Position& p, bool with_corner);

/** \brief The point of the ray from origin in unit direction ray nearest to p. */
NeuralMesh::Position
pointOnRay(const NeuralMesh::Position& origin, const NeuralMesh::Position& ray, const NeuralMesh::Position& p);

/** \brief A point where the first two planes (or bent surfaces) meet near p:
 * for planes the nearest, for bent surfaces the one Gauss-Newton steps
 * from p reach (not finite when they do not converge). */
NeuralMesh::Position
creasePoint(const FeaturePlanes& planes, const NeuralMesh::Position& p);

/** \brief Distance from p to plane (or bent surface) k. */
float
featureDistance(const FeaturePlanes& planes, std::size_t k, const NeuralMesh::Position& p);

/** \brief The point of plane (or bent surface) k nearest to p. */
NeuralMesh::Position
projectOnto(const FeaturePlanes& planes, std::size_t k, const NeuralMesh::Position& p);

} // namespace sgc
} // namespace pcl
