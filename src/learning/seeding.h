/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "learning/network.h"
#include "spatial/sample_set.h"

#include <pcl_sgc/parameters.h>

namespace pcl {
namespace sgc {

/** \brief Seeds an empty network in the samples' principal plane: the
 * paper's small closed tetrahedron, or (this project's addition) a flat
 * hexagon for an open surface sampled as one layer (a depth image, a
 * terrain), its faces towards viewpoint when that lies within 100 units
 * and off the plane, else upwards. Indexes the seed for winner lookup.
 * \return true when the seed is a sheet. */
bool
seedNetwork(Network& net,
            const SampleSet& samples,
            const Parameters& parameters,
            const Eigen::Vector3f& viewpoint);

} // namespace sgc
} // namespace pcl
