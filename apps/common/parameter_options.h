/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "command_line.h"

#include <pcl_sgc/parameters.h>

#include <string>

namespace pcl {
namespace sgc {
namespace apps {

/** Sets the fields of p that the command line gives: -vertices, -seed, -epsilon_winner,
 * -epsilon_neighbour, -steps_per_split, -splits_per_collapse, -min_resource,
 * -counter_memory, -settle_steps, -settle_smoothing, -settle_decay, -fit_iterations,
 * -flip_interval, -target_error, -topology, -granularity, -equalize_density,
 * -sharp_features, -feature_angle, -granularity_strength, -epsilon_acute,
 * -degenerate_valence, -degenerate_acute, -degenerate_neighbours, -nasty_acute,
 * -nasty_valence and -surface (auto, closed or sheet); false with a reason on a bad value.
 * A tool offers those of them that its option table lists; p is not validated. */
bool
readParameters(const CommandLine& line, Parameters& p, std::string& error);

} // namespace apps
} // namespace sgc
} // namespace pcl
