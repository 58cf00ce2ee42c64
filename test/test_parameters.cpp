/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_sgc/parameters.h>

#include <gtest/gtest.h>

#include <limits>

namespace pcl {
namespace sgc {
namespace {

TEST(Parameters, DefaultsAreValidAndThePapers)
{
  const Parameters p;
  EXPECT_EQ(p.validate(), "");
  EXPECT_DOUBLE_EQ(p.epsilon_winner, 0.1);
  EXPECT_DOUBLE_EQ(p.epsilon_neighbour, 0.08);
  EXPECT_DOUBLE_EQ(p.min_resource, 0.3);
  EXPECT_EQ(p.steps_per_split, 100u);
  EXPECT_EQ(p.splits_per_collapse, 5u);
}

TEST(Parameters, EachOutOfRangeValueIsNamed)
{
  const auto message = [](auto mutate) {
    Parameters p;
    mutate(p);
    return p.validate();
  };
  EXPECT_NE(message([](Parameters& p) { p.target_vertices = 3; }).find("target_vertices"),
            std::string::npos);
  EXPECT_NE(message([](Parameters& p) { p.epsilon_winner = 0.0; }).find("epsilon_winner"),
            std::string::npos);
  EXPECT_NE(message([](Parameters& p) { p.epsilon_winner = 1.5; }).find("(0, 1]"),
            std::string::npos);
  EXPECT_NE(message([](Parameters& p) {
              p.epsilon_neighbour = std::numeric_limits<double>::quiet_NaN();
            }).find("epsilon_neighbour"),
            std::string::npos);
  EXPECT_NE(message([](Parameters& p) { p.steps_per_split = 0; }).find("steps_per_split"),
            std::string::npos);
  EXPECT_NE(message([](Parameters& p) { p.splits_per_collapse = 0; }).find("splits_per_collapse"),
            std::string::npos);
  EXPECT_NE(message([](Parameters& p) { p.min_resource = 1.0; }).find("min_resource"),
            std::string::npos);
  EXPECT_NE(message([](Parameters& p) { p.counter_memory = 0.5; }).find("counter_memory"),
            std::string::npos);
  EXPECT_NE(message([](Parameters& p) { p.settle_steps_per_vertex = -1; }).find("settle_steps"),
            std::string::npos);
  EXPECT_NE(message([](Parameters& p) { p.settle_smoothing = 2; }).find("settle_smoothing"),
            std::string::npos);
  EXPECT_NE(message([](Parameters& p) { p.settle_decay = 0; }).find("settle_decay"),
            std::string::npos);
  EXPECT_NE(message([](Parameters& p) { p.target_error = 1; }).find("target_error"),
            std::string::npos);
  EXPECT_NE(message([](Parameters& p) { p.fit_iterations = 1000; }).find("fit_iterations"),
            std::string::npos);
  EXPECT_NE(message([](Parameters& p) { p.feature_angle = 0; }).find("feature_angle"),
            std::string::npos);
  EXPECT_NE(message([](Parameters& p) { p.feature_angle = 180; }).find("feature_angle"),
            std::string::npos);
}

} // namespace
} // namespace sgc
} // namespace pcl
