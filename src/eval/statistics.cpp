/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/* Summaries of distance lists. */
#include "eval/statistics.h"

#include "eval/edge_table.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pcl {
namespace sgc {
namespace eval {

double
rootMeanSquare(const std::vector<double>& values)
{
  if (values.empty())
    return kNaN;
  double sum = 0.0;
  for (const double v : values)
    sum += v * v;
  return std::sqrt(sum / static_cast<double>(values.size()));
}

double
maximum(const std::vector<double>& values)
{
  if (values.empty())
    return kNaN;
  double result = values.front();
  for (const double v : values)
    result = (v > result || std::isnan(v)) ? v : result;
  return result;
}

double
mean(const std::vector<double>& values)
{
  if (values.empty())
    return kNaN;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double
fractionAtMost(const std::vector<double>& values, double threshold)
{
  if (values.empty() || std::isnan(threshold))
    return kNaN;
  const auto within =
      std::count_if(values.begin(), values.end(), [threshold](double v) { return v <= threshold; });
  return static_cast<double>(within) / static_cast<double>(values.size());
}

double
percentile(std::vector<double> values, double p)
{
  if (values.empty() || std::isnan(p))
    return kNaN;
  const double rank = p * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  std::nth_element(values.begin(), values.begin() + below, values.end());
  const double low = values[below];
  const double high =
      above == below ? low : *std::min_element(values.begin() + above, values.end());
  return low + (rank - static_cast<double>(below)) * (high - low);
}

} // namespace eval
} // namespace sgc
} // namespace pcl
