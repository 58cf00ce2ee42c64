/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "mesh/neural_mesh.h"

#include <cstddef>
#include <vector>

/** \file delaunay_flips.h
 * Edge flips that keep the network's triangles well shaped (this project's
 * addition to the paper, docs/algorithm.md): the local Delaunay property
 * around each winner, and a valence sweep as the mesh grows. */

namespace pcl {
namespace sgc {

/// flipAround() checks the edges of at most this many neighbours.
constexpr unsigned kMaxFlipRing = 64;

/** \brief Flips e when it is not locally Delaunay and the flip folds nothing. */
bool
flipIfNotDelaunay(NeuralMesh& mesh, EdgeId e);

/** \brief Flips e when that brings the four vertices' valences nearer to 6
 * (4 on a boundary) and makes neither a fold nor a sliver pair. */
bool
flipIfMoreRegular(NeuralMesh& mesh, EdgeId e);

/** \brief Restores the local Delaunay property on the edges of v's faces.
 * \return the number of flips. */
std::size_t
flipAround(NeuralMesh& mesh, VertexId v);

/** \brief One valence-equalizing sweep over every edge. \return the number of
 * flips; the mean edge length (over all edges) in mean_edge_length. */
std::size_t
equalizeValences(NeuralMesh& mesh, float& mean_edge_length);

/** \brief Delaunay flips over every edge but those between two vertices
 * marked in on_feature (indexed by vertex slot). \return the number of flips. */
std::size_t
restoreDelaunay(NeuralMesh& mesh, const std::vector<char>& on_feature);

} // namespace sgc
} // namespace pcl
