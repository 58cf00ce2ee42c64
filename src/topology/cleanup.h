/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "learning/network.h"
#include "spatial/sample_set.h"

#include <pcl_sgc/parameters.h>

#include <cstdint>
#include <vector>

/** \file cleanup.h
 * Topology clean-up after training (this project's additions to the paper,
 * docs/algorithm.md): flaps pruned, small and sampled holes closed, shadow
 * components removed, before the final fit. */

namespace pcl {
namespace sgc {

/** \brief Removes the vertices beyond a strict reach of the samples (the
 * narrow flaps a cut membrane leaves), with boundary curing, in a few rounds. */
void
pruneUnsupported(Network& net, const SampleSet& samples, const Parameters& parameters, Statistics& s);

/** \brief A few coalescing sweeps, then fills the small holes that have
 * samples inside (defects, not openings) and the ones below the mesh's
 * resolution. */
void
closeRemainingHoles(Network& net, const SampleSet& samples, Statistics& s);

/** \brief Per vertex slot, a label shared by the slots of one connected
 * component (joined through faces); isolated and deleted slots keep their own. */
std::vector<std::uint32_t>
componentLabels(const NeuralMesh& mesh);

/** \brief Removes small components that hug a large one (leftovers of a cut
 * membrane: a bubble inside a tube, a second sheet over a surface). */
void
removeShadowComponents(Network& net, Statistics& s);

/** \brief Where the largest component is open (a one-sided scan), removes the
 * closed components with fewer than 1 % of the faces: fragments wrapped
 * around noise, not parts of the scanned surface. */
void
removeClosedFragments(Network& net, Statistics& s);

} // namespace sgc
} // namespace pcl
