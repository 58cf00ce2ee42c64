/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "learning/network.h"
#include "spatial/sample_set.h"

#include <pcl_sgc/parameters.h>

#include <vector>

namespace pcl {
namespace sgc {

/** \brief Discontinuity vertices after training (this project's form of the
 * paper's section 2.2.5, docs/algorithm.md): puts vertices onto the creases
 * and corners the samples confirm (snapToFeatures(), then
 * alignEdgesWithFeatures() and splitAcrossFeatures()), searching everywhere
 * when around is empty, else within two edges of the vertices in around.
 * The search runs on parameters.num_threads threads and finds the same on
 * any number.
 * \return the vertices put on features, moved or added. */
std::vector<VertexId>
sharpenFeatures(Network& net,
                const SampleSet& samples,
                const Parameters& parameters,
                Statistics& s,
                const std::vector<VertexId>& around);

} // namespace sgc
} // namespace pcl
