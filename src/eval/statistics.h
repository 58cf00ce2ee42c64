/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <vector>

/** \file statistics.h
 * Summaries of a list of distances; each is NaN for an empty list. */

namespace pcl {
namespace sgc {
namespace eval {

double
rootMeanSquare(const std::vector<double>& values);

/** The largest value; NaN when any value is NaN. */
double
maximum(const std::vector<double>& values);

double
mean(const std::vector<double>& values);

/** Fraction (0..1) of the values <= threshold; NaN for a NaN threshold. */
double
fractionAtMost(const std::vector<double>& values, double threshold);

/** The p-quantile (p in [0, 1]) by linear interpolation between the order
 * statistics: rank p * (n - 1) of the sorted values (0.5: the median). */
double
percentile(std::vector<double> values, double p);

} // namespace eval
} // namespace sgc
} // namespace pcl
