/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <gtest/gtest.h>

#include "mesh/neural_mesh.h"
#include "mesh/ring_cache.h"
#include "util/random.h"

#include <vector>

namespace pcl {
namespace sgc {
namespace test {

/** \brief The vertices that are neither deleted nor isolated, in id order
 * (an order compact() accepts). */
std::vector<VertexId>
connectedVertices(const NeuralMesh& mesh);

/** \brief One random operator on a random edge: a split at its midpoint, a
 * collapse or a flip (nothing when the edge is deleted or the operator
 * refuses). \return the vertex a split added, else an invalid id. */
VertexId
randomOperation(NeuralMesh& mesh, Random& rng);

/** \brief Whether the cache's ring of every live vertex is the one a walk
 * gives now (fitting the cache to mesh first). */
::testing::AssertionResult
ringsAreCurrent(const NeuralMesh& mesh, RingCache& cache);

} // namespace test
} // namespace sgc
} // namespace pcl
