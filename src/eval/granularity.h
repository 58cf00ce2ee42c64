/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/types.h>

#include "eval/edge_table.h"

#include <vector>

namespace pcl {
namespace sgc {
namespace eval {

/** Mean incident edge length of the flattest over the most curved quarter of
 * the surface area, curvature measured at a fixed scale (see
 * QualityReport::flat_to_curved_edge_ratio), the curvatures computed on
 * threads threads (0 = every core; the result is the same for any number). */
double
flatToCurvedEdgeRatio(const Points& vertices,
                      const std::vector<Triangle>& faces,
                      const EdgeTable& table,
                      double mean_edge_length,
                      unsigned threads);

} // namespace eval
} // namespace sgc
} // namespace pcl
