/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "learning/network.h"
#include "spatial/sample_set.h"

#include <pcl_sgc/parameters.h>

#include <functional>
#include <vector>

/** \file topology_learning.h
 * The training loop's topology steps on the whole network (the paper's
 * section 2.2): cut-outs with boundary curing, coalescing of the boundary
 * list, and this project's cut-out of vertices that stand across the samples. */

namespace pcl {
namespace sgc {

// During growth, a vertex beyond this reach spans empty space (a membrane).
constexpr Reach kGrowthReach{2.0f, 4.0f};

/** \brief Aggressive cut-out of v (the paper's Fig. 13) with boundary curing. */
void
cutOut(Network& net, VertexId v, const Parameters& parameters, Statistics& s);

/** \brief Cures the boundaries around candidates and their neighbours. */
void
cure(Network& net, std::vector<VertexId> candidates, const Parameters& parameters, Statistics& s);

/** \brief True when v lies beyond reach of every sample. */
bool
isUnsupported(const Network& net, const SampleSet& samples, VertexId v, const Reach& reach);

/** \brief Coalescing (the paper's section 2.2.3) over the boundary list:
 * joins close boundaries and closes small supported holes. */
void
coalesceNetwork(Network& net, const SampleSet& samples, Statistics& s);

/** \brief Cuts out every interior vertex whose normal (normal_of) stands
 * more than about 73 degrees off the plane of the samples near it: a
 * membrane over a gap or a cap over a tube (this project's addition). */
void
cutOutAcrossSamples(Network& net,
                    const SampleSet& samples,
                    const Parameters& parameters,
                    const std::function<Eigen::Vector3f(VertexId)>& normal_of,
                    Statistics& s);

} // namespace sgc
} // namespace pcl
