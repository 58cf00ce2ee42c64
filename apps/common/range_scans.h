/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/types.h>

#include <string>

namespace pcl {
namespace sgc {
namespace apps {

/** Loads a set of registered range scans listed in a Stanford .conf file (as in the Stanford
 * 3D Scanning Repository: lines "bmesh FILE tx ty tz qi qj qk qr", FILE relative to the
 * .conf file, other lines such as "camera ..." ignored) and merges them, in double
 * precision: each point p of a scan becomes R(q)^T p + t. The scans are read with
 * pcl::sgc::loadPoints (any point-cloud format). Fails, setting a one-line error, when the
 * file cannot be opened, a scan cannot be loaded or no scan is listed. */
bool
loadRangeScans(const std::string& conf_path, Points& points, std::string& error);

} // namespace apps
} // namespace sgc
} // namespace pcl
