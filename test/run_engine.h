/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "util/assert.h"
#include <pcl_sgc/engine.h>

#include <gtest/gtest.h>

#include <string>

namespace pcl {
namespace sgc {
namespace test {

/** \brief `full`, or `checked` in a build with the expensive checks, where
 * validate() after every operation makes large runs take minutes. */
inline std::uint32_t
sized(std::uint32_t full, std::uint32_t checked)
{
  return PCL_SGC_EXPENSIVE_CHECKS_ENABLED ? checked : full;
}

/** \brief Runs the engine with parameters p on samples seen from viewpoint; a failed
 * run is a test failure (and gives an empty mesh). The run's statistics go to stats
 * when given. */
inline TriangleMesh
runEngine(const Points& samples,
          const Parameters& p,
          Statistics* stats = nullptr,
          const Eigen::Vector3d& viewpoint = Eigen::Vector3d::Zero())
{
  Engine engine;
  engine.setParameters(p);
  engine.setViewpoint(viewpoint);
  engine.setSamples(samples);
  TriangleMesh mesh;
  std::string error;
  EXPECT_TRUE(engine.run(mesh, error)) << error;
  if (stats != nullptr)
    *stats = engine.getStatistics();
  return mesh;
}

} // namespace test
} // namespace sgc
} // namespace pcl
