/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "learning/network.h"
#include "spatial/sample_set.h"

#include <pcl_sgc/engine.h>

#include <cstdint>
#include <vector>

/** \file winner_search.h
 * The winner of a sample (the paper's step 2, Fig. 4): the vertex nearest to
 * it, found by a greedy walk over the mesh from the sample's remembered
 * winner, or, for a first draw or a remembered winner that drifted far, from
 * the winner index's kd-tree candidate (this project's form of the lookup,
 * docs/algorithm.md). */

namespace pcl {
namespace sgc {

/** \brief The winner of sample sample_index at position sample. The caller stores it as the sample's
 * memory (Network::memoryKey()). */
VertexId
findWinner(Network& net, const SampleSet& samples, const Eigen::Vector3f& sample, std::uint32_t sample_index);

/** \brief findWinner() of every sample in indices, into winners (same order),
 * on threads threads (0 = every core); the samples' memories are set to
 * them at the end. Each lookup starts from the memories as they were before
 * the call (findWinner() one sample after another would start a sample
 * without memory from its predecessor's memory as just updated), so the
 * winners are the same for any number of threads. */
void
findWinners(Network& net,
            SampleSet& samples,
            const std::vector<std::uint32_t>& indices,
            unsigned threads,
            std::vector<VertexId>& winners);

/** \brief Cache hint for the vertex a memory key names, valid or not. */
void
prefetchRemembered(const Network& net, std::uint64_t memory_key);

/** \brief Counts in s whether winner is the brute-force nearest vertex. */
void
checkWinner(const Network& net, VertexId winner, const Eigen::Vector3f& sample, Statistics& s);

} // namespace sgc
} // namespace pcl
