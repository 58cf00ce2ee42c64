/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Long training runs (label "slow", own executable pcl_sgc_long_tests): at least
// 1,000,000 training steps on each of several shapes with the default parameters
// (topology learning on), then the final mesh must be oriented, manifold and of the
// shape's topology. Built with -DPCL_SGC_EXPENSIVE_CHECKS=ON, every split, collapse,
// flip, cut-out and coalescing of these runs validates the whole neural mesh: this is
// the proof that the mesh invariants hold under load.
#include <pcl_sgc/engine.h>
#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/point_io.h>

#include <gtest/gtest.h>

#include "procedural_shapes.h"

#include <cstdint>
#include <functional>
#include <iostream>
#include <string>

#ifndef PCL_SGC_DATA_DIR
#error "PCL_SGC_DATA_DIR must name the data directory (set by test/CMakeLists.txt)"
#endif

namespace pcl {
namespace sgc {
namespace {

constexpr std::uint64_t kMinSteps = 1000000;
// Growth costs steps_per_split steps per split and at least (vertices - 4) splits are
// needed, so this many vertices at this many steps per split make more than kMinSteps.
constexpr std::uint32_t kVertices = 2500;
constexpr std::uint32_t kStepsPerSplit = 400;
constexpr std::size_t kSamples = 30000;

using Distance = std::function<double(const Eigen::Vector3d&)>;

/** The topology a shape must come out with: one component of this genus, with at
 * most this many boundary loops. */
struct Expected {
  long genus;
  std::size_t max_boundary_loops;
};

/** Trains on samples and checks the final mesh; max_distance > 0 also bounds the mean
 * distance of the vertices to the analytic surface (input units). */
void
trainLong(const char* name, const Points& samples, const Expected& expected,
          const Distance& distance = {}, double max_mean_distance = 0.0)
{
  Parameters p;
  p.target_vertices = kVertices;
  p.steps_per_split = kStepsPerSplit;
  Engine engine;
  engine.setParameters(p);
  engine.setSamples(samples);
  std::uint64_t last_step = 0;
  bool monotone = true;
  engine.setProgressCallback(
      [&](const Progress& progress) {
        monotone = monotone && progress.step > last_step;
        last_step = progress.step;
        return true;
      },
      100000);
  TriangleMesh mesh;
  std::string error;
  ASSERT_TRUE(engine.run(mesh, error)) << error;
  const Statistics& s = engine.getStatistics();
  std::cout << "[ " << name << " ] " << s.steps << " steps (" << s.splits << " splits, "
            << s.collapses << " collapses, " << s.flips << " flips), " << mesh.vertices.size()
            << " vertices, " << s.seconds_total << " s\n";
  EXPECT_GE(s.steps, kMinSteps);
  EXPECT_TRUE(monotone);
  EXPECT_FALSE(s.cancelled);

  ASSERT_FALSE(mesh.triangles.empty());
  for (const Triangle& t : mesh.triangles)
    for (const std::uint32_t i : t)
      ASSERT_LT(i, mesh.vertices.size());
  const TopologyReport t = computeTopology(mesh);
  EXPECT_EQ(t.non_manifold_edges, 0u);
  EXPECT_EQ(t.non_manifold_vertices, 0u);
  EXPECT_EQ(t.unreferenced_vertices, 0u);
  EXPECT_TRUE(t.oriented);
  ASSERT_EQ(t.components, 1u);
  EXPECT_EQ(t.per_component[0].genus, expected.genus);
  EXPECT_LE(t.boundary_loops, expected.max_boundary_loops);
  const QualityReport q = computeQuality(mesh);
  EXPECT_EQ(q.duplicate_faces, 0u);
  EXPECT_GT(q.delaunay_fraction, 0.8);

  if (distance) {
    double sum = 0.0;
    for (const Eigen::Vector3d& v : mesh.vertices)
      sum += distance(v);
    EXPECT_LT(sum / static_cast<double>(mesh.vertices.size()), max_mean_distance);
  }
}

TEST(LongTraining, Sphere)
{
  const Eigen::Vector3d c(0.1, -0.2, 0.3);
  trainLong("sphere", test::sampleSphere(kSamples, 1.0, c, 31), {0, 0},
            [&](const Eigen::Vector3d& v) { return test::sphereDistance(v, c, 1.0); }, 0.005);
}

TEST(LongTraining, TorusSamples)
{
  trainLong("torus", test::sampleTorus(kSamples, 1.0, 0.35, 32), {1, 1},
            [](const Eigen::Vector3d& v) { return test::torusDistance(v, 1.0, 0.35); }, 0.01);
}

TEST(LongTraining, CubeSamples)
{
  trainLong("cube", test::sampleCube(kSamples, 2.0, 33), {0, 0},
            [](const Eigen::Vector3d& v) { return test::cubeDistance(v, 2.0); }, 0.02);
}

TEST(LongTraining, Bunny)
{
  Points samples;
  std::string error;
  ASSERT_TRUE(loadPoints(std::string(PCL_SGC_DATA_DIR) + "/bunny.pcd", samples, error)) << error;
  ASSERT_EQ(samples.size(), 35947u);
  // The zipper bunny has five holes in its base, which stay open.
  trainLong("bunny", samples, {0, 8});
}

} // namespace
} // namespace sgc
} // namespace pcl
