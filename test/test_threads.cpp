/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/* The phases that run on several threads give the same result for any
 * number of them (docs/algorithm.md, "Threads"). */
#include "learning/network.h"
#include "learning/winner_search.h"
#include "refinement/granularity.h"
#include "refinement/least_squares_fit.h"
#include "refinement/untangle.h"
#include "spatial/sample_set.h"
#include "util/random.h"

#include <pcl_sgc/engine.h>
#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/self_intersections.h>

#include <gtest/gtest.h>

#include "neural_mesh_io.h"
#include "procedural_shapes.h"
#include "run_engine.h"

#include <algorithm>
#include <vector>

namespace pcl {
namespace sgc {
namespace test {
namespace {

const std::vector<unsigned> kThreadCounts{1, 2, 3};

/** Two unit spheres of 5,120 faces each, their centres 0.5 apart: they cut
 * each other along a circle. */
TriangleMesh
overlappingSpheres()
{
  TriangleMesh mesh = icosphere(4);
  const TriangleMesh second = icosphere(4);
  const auto offset = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const Eigen::Vector3d& p : second.vertices)
    mesh.vertices.push_back(p + Eigen::Vector3d(0.5, 0.01, 0.02));
  for (const Triangle& t : second.triangles)
    mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return mesh;
}

/** Positions and memories after the final fit of a unit sphere's mesh to
 * noisy samples of a slightly larger sphere, on the given threads. */
struct FitResult {
  std::vector<NeuralMesh::Position> positions;
  std::vector<std::uint64_t> memories;
};

FitResult
fitSphere(unsigned threads)
{
  Network net;
  const TriangleMesh sphere = icosphere(4);
  for (const Eigen::Vector3d& p : sphere.vertices)
    net.addVertex(net.mesh.addVertex(p.cast<float>()), 1.0);
  for (const Triangle& t : sphere.triangles)
    EXPECT_TRUE(net.mesh.addTriangle(VertexId(t[0]), VertexId(t[1]), VertexId(t[2]), true).valid());
  std::vector<Eigen::Vector3f> positions;
  for (const Eigen::Vector3d& p : withNoise(sampleSphere(20000, 1.05, Eigen::Vector3d::Zero(), 3), 0.01, 4))
    positions.push_back(p.cast<float>());
  SampleSet samples;
  samples.assign(positions);
  samples.index();
  LeastSquaresFit(net, samples, {}, threads).run(3, {});
  FitResult result;
  for (std::uint32_t i = 0; i < net.mesh.vertexCapacity(); ++i)
    result.positions.push_back(net.mesh.position(VertexId(i)));
  for (std::size_t i = 0; i < samples.size(); ++i)
    result.memories.push_back(samples[i].memory);
  return result;
}

TEST(Threads, TheFinalFitIsTheSameOnAnyNumberOfThreads)
{
  const FitResult one = fitSphere(1);
  const NeuralMesh::Position before = icosphere(4).vertices[0].cast<float>();
  EXPECT_GT((one.positions[0] - before).norm(), 0.01f); // the fit moved the mesh out
  for (const unsigned threads : kThreadCounts) {
    SCOPED_TRACE(threads);
    const FitResult other = fitSphere(threads);
    EXPECT_TRUE(other.positions == one.positions);
    EXPECT_TRUE(other.memories == one.memories);
  }
}

TEST(Threads, UntanglingIsTheSameOnAnyNumberOfThreads)
{
  const TriangleMesh tangled = overlappingSpheres();
  std::vector<TriangleMesh> results;
  for (const unsigned threads : kThreadCounts) {
    NeuralMesh mesh = toNeuralMesh(tangled);
    UntangleOptions options;
    options.threads = threads;
    std::vector<VertexId> removed;
    const UntangleReport report = untangle(mesh, options, {}, removed);
    EXPECT_GT(report.pairs_before, 100u);
    EXPECT_EQ(report.pairs_after, 0u);
    results.push_back(toTriangleMesh(mesh));
  }
  for (std::size_t i = 1; i < results.size(); ++i) {
    EXPECT_TRUE(results[i].vertices == results[0].vertices) << kThreadCounts[i];
    EXPECT_TRUE(results[i].triangles == results[0].triangles) << kThreadCounts[i];
  }
}

TEST(Threads, SelfIntersectionsAreTheSameOnAnyNumberOfThreads)
{
  TriangleMesh mesh = overlappingSpheres();
  mesh.triangles.push_back({0, 0, 1}); // skipped: a repeated index
  // One face across both spheres: its box covers too many cells for the grid.
  mesh.vertices.emplace_back(-1.2, -0.1, 0.0);
  mesh.vertices.emplace_back(1.7, 0.1, 0.0);
  mesh.vertices.emplace_back(0.2, 0.0, 0.3);
  const auto n = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.triangles.push_back({n - 3, n - 2, n - 1});
  const SelfIntersectionReport one = findSelfIntersections(mesh, 1u << 20, 1);
  EXPECT_GT(one.face_pairs, 100u);
  EXPECT_EQ(one.skipped_faces, 1u);
  for (const unsigned threads : kThreadCounts) {
    SCOPED_TRACE(threads);
    const SelfIntersectionReport other = findSelfIntersections(mesh, 1u << 20, threads);
    EXPECT_EQ(other.face_pairs, one.face_pairs);
    EXPECT_EQ(other.faces, one.faces);
    EXPECT_EQ(other.skipped_faces, one.skipped_faces);
    EXPECT_TRUE(other.pairs == one.pairs);
  }
}

TEST(Threads, TheMeshMetricsAreTheSameOnAnyNumberOfThreads)
{
  const TriangleMesh mesh = overlappingSpheres();
  const Points samples = withNoise(sampleSphere(30000, 1.0, Eigen::Vector3d::Zero(), 5), 0.01, 6);
  MetricsOptions options;
  options.threads = 1;
  const std::string one = toJson(evaluateMesh(samples, mesh, Eigen::Vector3d(3, 0, 0), options));
  const std::string one_features =
      toText(computeFeatureDistances(mesh, icosphere(2), samples, 10.0, 1.0, options));
  for (const unsigned threads : kThreadCounts) {
    SCOPED_TRACE(threads);
    options.threads = threads;
    EXPECT_EQ(toJson(evaluateMesh(samples, mesh, Eigen::Vector3d(3, 0, 0), options)), one);
    EXPECT_EQ(toText(computeFeatureDistances(mesh, icosphere(2), samples, 10.0, 1.0, options)),
              one_features);
  }
}

/** A whole reconstruction on the given threads. */
TriangleMesh
reconstruct(const Points& samples, std::uint32_t vertices, unsigned threads)
{
  Parameters p;
  p.target_vertices = vertices;
  p.num_threads = threads;
  return runEngine(samples, p);
}

TEST(Threads, AReconstructionIsTheSameOnAnyNumberOfThreads)
{
  // A torus (the fit, the untangling) and a cube (the sharp features too).
  const std::vector<Points> inputs{withNoise(sampleTorus(20000, 1.0, 0.35, 7), 0.005, 8),
                                   sampleCube(20000, 1.0, 9)};
  for (const Points& samples : inputs) {
    const TriangleMesh one = reconstruct(samples, sized(3000, 800), 1);
    ASSERT_FALSE(one.triangles.empty());
    for (const unsigned threads : {2u, 3u}) {
      SCOPED_TRACE(threads);
      const TriangleMesh other = reconstruct(samples, sized(3000, 800), threads);
      EXPECT_TRUE(other.vertices == one.vertices);
      EXPECT_TRUE(other.triangles == one.triangles);
    }
  }
}

/** The granularity adaption's draws and fit densities for samples, on the given threads. */
struct GranularityResult {
  std::vector<double> fit_density;
  std::vector<std::uint32_t> draws;
};

GranularityResult
granularity(const SampleSet& samples, std::size_t target_vertices, unsigned threads)
{
  Parameters p;
  p.granularity_adaption = true;
  p.num_threads = threads;
  Granularity g;
  g.prepare(samples, p, target_vertices);
  GranularityResult result;
  result.fit_density = g.fitDensity();
  Random rng(11);
  for (int i = 0; !g.empty() && i < 1000; ++i)
    result.draws.push_back(g.draw(samples, rng));
  return result;
}

TEST(Threads, TheGranularityIsTheSameOnAnyNumberOfThreads)
{
  // A torus: the curvature, and so the density, differs inside and outside the hole.
  std::vector<Eigen::Vector3f> positions;
  for (const Eigen::Vector3d& p : sampleTorus(20000, 1.0, 0.35, 12))
    positions.push_back(p.cast<float>());
  SampleSet samples;
  samples.assign(positions);
  samples.index();
  const GranularityResult one = granularity(samples, 2000, 1);
  ASSERT_EQ(one.draws.size(), 1000u);
  const auto [low, high] = std::minmax_element(one.fit_density.begin(), one.fit_density.end());
  EXPECT_GT(*high, 1.2 * *low); // the density is adapted
  for (const unsigned threads : kThreadCounts) {
    SCOPED_TRACE(threads);
    const GranularityResult other = granularity(samples, 2000, threads);
    EXPECT_TRUE(other.fit_density == one.fit_density);
    EXPECT_TRUE(other.draws == one.draws);
  }
}

TEST(Threads, AReconstructionWithFeaturesOrGranularityIsTheSameOnAnyNumberOfThreads)
{
  // A cube, the sharp features on (they move vertices onto its edges and
  // corners), and a torus with the granularity adaption.
  struct Input {
    Points samples;
    bool granularity;
  };
  const std::vector<Input> inputs{{sampleCube(10000, 1.0, 13), false},
                                  {sampleTorus(10000, 1.0, 0.35, 14), true}};
  for (const Input& input : inputs) {
    Parameters p;
    p.target_vertices = sized(1500, 500);
    p.sharp_features = !input.granularity;
    p.granularity_adaption = input.granularity;
    p.num_threads = 1;
    Statistics stats;
    const TriangleMesh one = runEngine(input.samples, p, &stats);
    ASSERT_FALSE(one.triangles.empty());
    if (p.sharp_features) {
      EXPECT_GT(stats.feature_vertices, 0u);
    }
    for (const unsigned threads : {2u, 3u}) {
      SCOPED_TRACE(threads);
      p.num_threads = threads;
      const TriangleMesh other = runEngine(input.samples, p);
      EXPECT_TRUE(other.vertices == one.vertices);
      EXPECT_TRUE(other.triangles == one.triangles);
    }
  }
}

} // namespace
} // namespace test
} // namespace sgc
} // namespace pcl
