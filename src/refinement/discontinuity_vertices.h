/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "mesh/neural_mesh.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief How near a plane, in mean edge lengths, the samples near a
 * feature must lie to confirm it (findFeaturePlanes()): samples whose noise
 * exceeds this confirm no feature. */
constexpr float kFeatureSampleFit = 0.05f;

/** \brief Writes the samples nearest to a point (about a hundred). */
using NearSamples = std::function<void(const NeuralMesh::Position&, std::vector<NeuralMesh::Position>&)>;

/** \brief The planes of a sharp feature: two (a crease) or three (a corner). */
struct FeaturePlanes {
  std::vector<NeuralMesh::Position> normals; ///< unit normals n_k
  std::vector<float> offsets;                ///< the planes are n_k . x = offsets[k]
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
 * confirmed the same way. A vertex is tested when a feature runs through
 * its one-ring or a neighbour's. reach is half a mean edge length.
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

/** \brief A vertex put onto a sharp feature, and the feature's planes. */
struct FeatureVertex {
  VertexId vertex;
  FeaturePlanes planes;
};

/** \brief Moves every vertex with feature planes onto the first of its
 * feature targets (computed on the mesh as it was) that folds none of its
 * faces over and leaves none with an angle below 5 degrees that had none; a
 * corner goes to the vertex of its one-ring nearest to it. A vertex that no
 * target fits is merged into its neighbour within 0.2 edge lengths of its
 * first target, if any (collapsing their edge flips no face): it would
 * flatten a face with that neighbour.
 * \param tested per vertex slot, 1 where to look; empty = everywhere
 * \param merged the vertices merged away are appended
 * \return the vertices moved, with their planes. */
std::vector<FeatureVertex>
snapToFeatures(NeuralMesh& mesh,
               float min_cosine,
               const NearSamples& near,
               const std::vector<char>& tested,
               std::vector<VertexId>& merged);

/** \brief Per vertex slot, 1 for the given vertices and those within two
 * edges of them. */
std::vector<char>
twoRings(const NeuralMesh& mesh, const std::vector<VertexId>& vertices);

/** \brief Splits the edges of the faces at the given feature vertices that
 * cut across a crease of their planes (their ends on two planes within 0.1
 * edge lengths, their midpoint on neither) at the crease point nearest to
 * their midpoint, within the planes' reach: a face whose corners lie on
 * both sides of a crease with no edge along it would cut the crease off.
 * An edge is not split when that would fold one of its faces or put the
 * new vertex within 0.2 edge lengths of their corners.
 * \return the vertices added (on the creases). */
std::vector<VertexId>
splitAcrossFeatures(NeuralMesh& mesh, const std::vector<FeatureVertex>& features);

/** \brief Flips the edges at the given vertices that cut across a sharp
 * feature, so that edges run along it: an edge is flipped when that lowers
 * the sum of the angles between the normals of adjacent faces over it and
 * its four neighbouring edges (a data-dependent triangulation) by more than
 * 10 degrees, or, when one of its faces has an angle below 10 degrees (a
 * sliver, whose normal is noise), adds no more than 10 degrees to it; never
 * folding a face or making an angle below 10 degrees.
 * \return the number of flips. */
std::size_t
alignEdgesWithFeatures(NeuralMesh& mesh, const std::vector<VertexId>& vertices);

} // namespace sgc
} // namespace pcl
