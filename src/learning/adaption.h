/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "learning/network.h"

#include <vector>

/** \file adaption.h
 * The paper's adaption step (Fig. 4): the winner moves towards the sample,
 * its neighbours are smoothed (tangentially only: docs/algorithm.md). */

namespace pcl {
namespace sgc {

/** \brief A vertex's ring: its neighbours in nextOutgoing() order from
 * halfedge(v) (the face of v->ids[i] is (v, ids[i], ids[i-1])) and whether
 * v is on a boundary. */
struct RingView {
  const VertexId* ids;
  unsigned size;
  bool boundary;
};

/** \brief v's ring from the ring cache (fitted to the mesh), or collected into
 * scratch when too large to store there (valid until scratch or the cache change). */
RingView
ringOf(Network& net, VertexId v, std::vector<VertexId>& scratch);

/** \brief Sum of the (unnormalised) normals of v's faces. */
Eigen::Vector3f
fanNormal(const NeuralMesh& mesh, VertexId v, const RingView& ring);

/** \brief v's fan normal (from the ring cache, which the mesh keeps fitted). */
Eigen::Vector3f
vertexNormal(Network& net, VertexId v);

/** \brief Moves the winner by eps_winner towards the sample and smooths its
 * neighbours by eps_neighbour. */
void
adapt(Network& net, VertexId winner, const Eigen::Vector3f& sample, float eps_winner, float eps_neighbour);

} // namespace sgc
} // namespace pcl
