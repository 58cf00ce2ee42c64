/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/neural_mesh.h>

#include <cstddef>
#include <functional>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief Writes the samples nearest to a point (about a hundred). */
using NearSamples = std::function<void(const NeuralMesh::Position&, std::vector<NeuralMesh::Position>&)>;

/** \brief Where an interior vertex should sit if it lies on a sharp feature:
 * the faces of its two-ring fall into two (a crease) or three (a corner)
 * groups of faces whose normals differ by more than the feature angle, the
 * groups' planes are fitted to the samples near v that lie on one of them
 * only, and target is the point of the crease line nearest to v, or the
 * corner point. False for a smooth neighbourhood, when the target lies
 * farther than half a mean edge length from v, and unless the samples near
 * v confirm the planes: each lies within 0.05 edge lengths of one of them,
 * and each plane holds some of them (a curved or noisy surface
 * leaves some samples off every plane when there are enough of them: the
 * trainer passes about a hundred).
 * \param min_cosine cosine of the feature angle, in (-1, 1). */
bool
findFeaturePoint(const NeuralMesh& mesh,
                 VertexId v,
                 float min_cosine,
                 const NearSamples& near,
                 NeuralMesh::Position& target);

/** \brief Moves every vertex with a feature point onto it (targets computed
 * on the mesh as it was), unless that would fold one of its faces over.
 * \return the vertices moved. */
std::vector<VertexId>
snapToFeatures(NeuralMesh& mesh, float min_cosine, const NearSamples& near);

/** \brief Flips the edges at the given vertices that cut across a sharp
 * feature, so that edges run along it: an edge is flipped when that lowers
 * the sum of the angles between the normals of adjacent faces over it and
 * its four neighbouring edges (a data-dependent triangulation) by more than
 * 10 degrees, without folding a face or making an angle below 10 degrees.
 * \return the number of flips. */
std::size_t
alignEdgesWithFeatures(NeuralMesh& mesh, const std::vector<VertexId>& vertices);

} // namespace sgc
} // namespace pcl
