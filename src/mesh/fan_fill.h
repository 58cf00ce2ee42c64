/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "mesh/neural_mesh.h"

#include <vector>

/** \file fan_fill.h
 * A hole closed by a fan of faces around a new vertex: how the untangling
 * refills the holes its deletions opened and how a small handle's ball is
 * replaced (topology/small_handles). */

namespace pcl {
namespace sgc {

/** \brief A fan closing a hole: its new centre vertex (invalid for a fan from
 * one of the hole's corners) and faces. */
struct Fill {
  VertexId centre;
  std::vector<FaceId> faces;
};

/** \brief Takes fill out of the mesh again (the centre vertex goes to removed). */
void
removeFill(NeuralMesh& mesh, const Fill& fill, std::vector<VertexId>& removed);

/** \brief Closes the hole whose boundary half-edges are loop, in order, with a
 * fan of faces around a new vertex at the mean of its corners.
 * \return false, mesh unchanged, when a face is refused. */
bool
fillWithFan(NeuralMesh& mesh,
            const std::vector<HalfedgeId>& loop,
            Fill& fill,
            std::vector<VertexId>& removed);

} // namespace sgc
} // namespace pcl
