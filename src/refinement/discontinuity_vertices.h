/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "mesh/neural_mesh.h"
#include "refinement/feature_planes.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace pcl {
namespace sgc {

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
 * The search for the planes runs on threads threads (0 = every core; near
 * must then be safe to call from several at once) and finds the same for
 * any number; the moves and merges follow in vertex order.
 * \param tested per vertex slot, 1 where to look; empty = everywhere
 * \param merged the vertices merged away are appended
 * \return the vertices moved, with their planes. */
std::vector<FeatureVertex>
snapToFeatures(NeuralMesh& mesh,
               float min_cosine,
               const NearSamples& near,
               const std::vector<char>& tested,
               unsigned threads,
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
