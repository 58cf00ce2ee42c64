/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "learning/network.h"

#include <pcl_sgc/engine.h>
#include <pcl_sgc/parameters.h>

/** \file vertex_split_collapse.h
 * The paper's growth and shrink operators on the network (Fig. 4, 19):
 * vertex split at the best counter, edge collapse of a starving vertex. */

namespace pcl {
namespace sgc {

/** \brief Vertex split: the vertex with the highest counter gets a new
 * neighbour at the middle of its longest edge; the two share its counter. */
void
splitBest(Network& net, Statistics& s);

/** \brief Edge collapse of v into the neighbour that keeps the valences most
 * regular and turns no remaining face over; a collapse along a boundary is
 * cured. \return false when no edge of v can collapse. */
bool
collapseVertex(Network& net, VertexId v, const Parameters& parameters, Statistics& s);

} // namespace sgc
} // namespace pcl
