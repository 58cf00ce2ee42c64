/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "learning/alias_table.h"
#include "util/random.h"
#include "learning/signal_counters.h"

#include <gtest/gtest.h>

#include <map>
#include <vector>

namespace pcl {
namespace sgc {
namespace {

/** Random operations on the counters against a plain map as reference. */
TEST(SignalCounters, AgreeWithBruteForce)
{
  SignalCounters counters;
  std::map<std::uint32_t, double> reference;
  Random rng(3);
  std::uint32_t next_id = 0;
  for (int i = 0; i < 20000; ++i) {
    const std::uint32_t op = rng.index(10);
    if (op == 0 || reference.size() < 3) {
      const double value = rng.uniform() * 5.0;
      counters.insert(VertexId(next_id), value);
      reference[next_id++] = value;
    }
    else if (op == 1) {
      auto it = reference.begin();
      std::advance(it, rng.index(static_cast<std::uint32_t>(reference.size())));
      counters.erase(VertexId(it->first));
      reference.erase(it);
    }
    else if (op == 2) {
      const double factor = 0.9 + 0.1 * rng.uniform();
      counters.decayAll(factor);
      for (auto& kv : reference)
        kv.second *= factor;
    }
    else if (op == 3) {
      auto it = reference.begin();
      std::advance(it, rng.index(static_cast<std::uint32_t>(reference.size())));
      const double half = 0.5 * it->second;
      counters.set(VertexId(it->first), half);
      it->second = half;
    }
    else {
      auto it = reference.begin();
      std::advance(it, rng.index(static_cast<std::uint32_t>(reference.size())));
      counters.add(VertexId(it->first), 1.0);
      it->second += 1.0;
    }
    ASSERT_TRUE(counters.isConsistent());
    double lo = 1e300, hi = -1e300, sum = 0.0;
    for (const auto& kv : reference) {
      lo = std::min(lo, kv.second);
      hi = std::max(hi, kv.second);
      sum += kv.second;
      ASSERT_GE(counters.value(VertexId(kv.first)), 0.0);
    }
    ASSERT_NEAR(counters.value(counters.best()), hi, 1e-9 * (1.0 + hi));
    ASSERT_NEAR(counters.value(counters.worst()), lo, 1e-9 * (1.0 + hi));
    ASSERT_NEAR(counters.mean(), sum / static_cast<double>(reference.size()), 1e-6 * (1.0 + hi));
  }
}

TEST(SignalCounters, SplitSharingConservesTheTotal)
{
  SignalCounters counters;
  counters.insert(VertexId(0), 4.0);
  counters.insert(VertexId(1), 2.0);
  const double total = 2.0 * counters.mean();
  const double half = 0.5 * counters.value(VertexId(0));
  counters.set(VertexId(0), half);
  counters.insert(VertexId(2), half);
  EXPECT_NEAR(3.0 * counters.mean(), total, 1e-12);
}

TEST(SignalCounters, LongDecayRenormalisesWithoutLosingOrder)
{
  SignalCounters counters;
  counters.insert(VertexId(0), 1.0);
  counters.insert(VertexId(1), 2.0);
  for (int i = 0; i < 100000; ++i)
    counters.decayAll(0.99);
  EXPECT_TRUE(counters.isConsistent());
  EXPECT_EQ(counters.best(), VertexId(1));
  EXPECT_EQ(counters.worst(), VertexId(0));
  counters.add(VertexId(0), 1.0);
  EXPECT_NEAR(counters.value(VertexId(0)), 1.0, 1e-9);
  EXPECT_EQ(counters.best(), VertexId(0));
}

} // namespace
} // namespace sgc
} // namespace pcl

namespace pcl {
namespace sgc {
namespace {

TEST(AliasTable, DrawsInProportionToTheWeights)
{
  const std::vector<double> weights{1.0, 0.0, 3.0, 6.0, 0.5};
  AliasTable table;
  table.build(weights);
  ASSERT_FALSE(table.empty());
  Random rng(7);
  constexpr int kDraws = 200000;
  std::vector<int> count(weights.size(), 0);
  for (int i = 0; i < kDraws; ++i)
    ++count[table.draw(rng)];
  EXPECT_EQ(count[1], 0);
  for (std::size_t i = 0; i < weights.size(); ++i)
    EXPECT_NEAR(static_cast<double>(count[i]) / kDraws, weights[i] / 10.5, 0.005) << i;
  table.build({});
  EXPECT_TRUE(table.empty());
}

} // namespace
} // namespace sgc
} // namespace pcl
