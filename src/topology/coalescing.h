/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "mesh/neural_mesh.h"

#include <functional>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief Unit boundary normal at boundary vertex v (§2.2.3): in the tangent
 * plane, pointing away from v's faces into the open side. Zero when v has no
 * interior neighbour. */
Eigen::Vector3f
boundaryNormal(const NeuralMesh& mesh, VertexId v);

/** \brief The coalescing test of §2.2.3 at boundary vertex cb against
 * boundary vertex q: q lies in the sphere of radius r (mean edge length at cb)
 * centred at c + n r (c the midpoint of cb's two boundary neighbours, n the
 * boundary normal at cb), and the two boundary normals point against each
 * other. */
bool
isCoalescingCandidate(const NeuralMesh& mesh, VertexId cb, VertexId q);

/** \brief True when a point lies on the sampled surface (near a sample):
 * new faces are only added where samples are. */
using SupportTest = std::function<bool(const Eigen::Vector3f&)>;

/** \brief Joins the boundaries at cb and q with new faces (§2.2.3): the corner
 * face when cb and q are two steps apart along one boundary, else the "long
 * side" pair of faces across the new edge cb-q whose edge lengths vary least.
 * Refuses (mesh unchanged, returns false) when the faces would make the mesh
 * non-manifold, fold against their neighbours, or span unsupported space. */
bool
coalesce(NeuralMesh& mesh, VertexId cb, VertexId q, const SupportTest& supported);

/** \brief Closes the hole whose boundary passes through v when it has at most
 * max_edges edges, by repeatedly adding the corner face at the sharpest
 * corner; every new face must be supported, and unless allow_folds must not
 * fold back onto its neighbours (a hole on a thin sharp rim needs folds).
 * \return the faces added (the hole may be left partly closed when a face is
 * refused). */
std::size_t
closeSmallHole(NeuralMesh& mesh,
               VertexId v,
               std::size_t max_edges,
               const SupportTest& supported,
               bool allow_folds = false);

/** \brief One coalescing sweep over the given boundary vertices: closes
 * small supported holes (at most max_hole_edges edges) and runs the coalescing
 * test of every boundary vertex against the boundary vertices near it (a hash
 * grid over the list). \return the number of joins made. */
std::size_t
coalesceBoundaries(NeuralMesh& mesh,
                   const std::vector<VertexId>& boundary,
                   std::size_t max_hole_edges,
                   const SupportTest& supported);

} // namespace sgc
} // namespace pcl
