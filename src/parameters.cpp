/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_sgc/parameters.h>

#include <cmath>
#include <sstream>

namespace pcl {
namespace sgc {
namespace {

bool
inRange(double v, double lo, double hi, bool lo_open, bool hi_open)
{
  if (!std::isfinite(v))
    return false;
  const bool lo_ok = lo_open ? v > lo : v >= lo;
  const bool hi_ok = hi_open ? v < hi : v <= hi;
  return lo_ok && hi_ok;
}

std::string
rangeError(const char* name, double value, const char* range)
{
  std::ostringstream s;
  s << "parameter " << name << " = " << value << " is out of range; valid: " << range;
  return s.str();
}

} // namespace

std::string
Parameters::validate() const
{
  if (target_vertices != 0 && target_vertices < 4)
    return rangeError("target_vertices", target_vertices, "0 (automatic) or >= 4");
  if (!inRange(target_error, 0.0, 1.0, false, true))
    return rangeError("target_error", target_error, "[0, 1)");
  if (!inRange(epsilon_winner, 0.0, 1.0, true, false))
    return rangeError("epsilon_winner", epsilon_winner, "(0, 1]");
  if (!inRange(epsilon_neighbour, 0.0, 1.0, false, false))
    return rangeError("epsilon_neighbour", epsilon_neighbour, "[0, 1]");
  if (steps_per_split < 1)
    return rangeError("steps_per_split", steps_per_split, ">= 1");
  if (splits_per_collapse < 1)
    return rangeError("splits_per_collapse", splits_per_collapse, ">= 1");
  if (!inRange(min_resource, 0.0, 1.0, false, true))
    return rangeError("min_resource", min_resource, "[0, 1)");
  if (!inRange(counter_memory, 1.0, 1e9, false, false))
    return rangeError("counter_memory", counter_memory, "[1, 1e9]");
  if (!inRange(settle_steps_per_vertex, 0.0, 1e6, false, false))
    return rangeError("settle_steps_per_vertex", settle_steps_per_vertex, "[0, 1e6]");
  if (!inRange(settle_smoothing, 0.0, 1.0, false, false))
    return rangeError("settle_smoothing", settle_smoothing, "[0, 1]");
  if (!inRange(settle_decay, 0.0, 1.0, true, false))
    return rangeError("settle_decay", settle_decay, "(0, 1]");
  if (!inRange(granularity_strength, 0.0, 100.0, false, false))
    return rangeError("granularity_strength", granularity_strength, "[0, 100]");
  if (!inRange(epsilon_acute, 0.0, 1.0, true, true))
    return rangeError("epsilon_acute", epsilon_acute, "(0, 1)");
  if (degenerate_valence < 3)
    return rangeError("degenerate_valence", degenerate_valence, ">= 3");
  if (degenerate_acute < 1)
    return rangeError("degenerate_acute", degenerate_acute, ">= 1");
  if (nasty_acute < 1)
    return rangeError("nasty_acute", nasty_acute, ">= 1");
  if (nasty_valence < 2)
    return rangeError("nasty_valence", nasty_valence, ">= 2");
  if (!inRange(feature_angle, 0.0, 180.0, true, true))
    return rangeError("feature_angle", feature_angle, "(0, 180)");
  if (!inRange(depth_noise, 0.0, 1e6, false, false))
    return rangeError("depth_noise", depth_noise, "[0, 1e6]");
  if (fit_iterations > 100)
    return rangeError("fit_iterations", fit_iterations, "[0, 100]");
  if (num_threads > 1024)
    return rangeError("num_threads", num_threads, "[0, 1024]");
  if (max_samples != 0 && max_samples < 4)
    return rangeError("max_samples", max_samples, "0 (automatic) or >= 4");
  return {};
}

} // namespace sgc
} // namespace pcl
