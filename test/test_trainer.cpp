/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "procedural_shapes.h"
#include "run_engine.h"
#include "learning/trainer.h"

#include <pcl_sgc/engine.h>
#include <pcl_sgc/mesh_metrics.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

namespace pcl {
namespace sgc {
namespace {

using DistanceFunction = std::function<double(const Eigen::Vector3d&)>;

TriangleMesh
reconstruct(const Points& samples, std::uint32_t vertices, std::uint64_t seed = 1)
{
  Parameters p;
  p.target_vertices = vertices;
  p.seed = seed;
  return test::runEngine(samples, p);
}

/** Closed genus-0 output, outward, vertices close to the analytic surface. */
void
expectClosedSphereLike(const TriangleMesh& mesh, const DistanceFunction& distance)
{
  const TopologyReport t = computeTopology(mesh);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_EQ(t.boundary_loops, 0u);
  EXPECT_EQ(t.non_manifold_edges, 0u);
  EXPECT_EQ(t.non_manifold_vertices, 0u);
  EXPECT_EQ(t.unreferenced_vertices, 0u);
  EXPECT_TRUE(t.oriented);
  const QualityReport q = computeQuality(mesh);
  EXPECT_EQ(q.degenerate_faces, 0u);
  EXPECT_EQ(q.duplicate_faces, 0u);
  EXPECT_GT(q.delaunay_fraction, 0.9);

  double sum = 0.0, worst = 0.0, volume = 0.0;
  for (const auto& v : mesh.vertices) {
    const double d = std::abs(distance(v));
    sum += d;
    worst = std::max(worst, d);
  }
  for (const auto& f : mesh.triangles)
    volume += mesh.vertices[f[0]].dot(mesh.vertices[f[1]].cross(mesh.vertices[f[2]]));
  EXPECT_GT(volume, 0.0) << "faces must be oriented outwards";
  const double mean = sum / static_cast<double>(mesh.vertices.size());
  EXPECT_LT(mean, 0.05 * q.mean_edge_length);
  EXPECT_LT(worst, 0.5 * q.mean_edge_length);
}

TEST(Trainer, SphereBecomesAClosedGenus0Mesh)
{
  const Eigen::Vector3d c(0.3, -0.2, 0.1);
  const TriangleMesh mesh = reconstruct(test::sampleSphere(8000, 1.0, c, 1), 800);
  EXPECT_NEAR(static_cast<double>(mesh.vertices.size()), 800.0, 1.0);
  expectClosedSphereLike(mesh, [&](const Eigen::Vector3d& p) {
    return test::sphereDistance(p, c, 1.0);
  });
}

TEST(Trainer, EllipsoidBecomesAClosedGenus0Mesh)
{
  const Eigen::Vector3d radii(2.0, 1.0, 0.6);
  const TriangleMesh mesh = reconstruct(test::sampleEllipsoid(10000, radii, 2), 1000);
  expectClosedSphereLike(mesh, [&](const Eigen::Vector3d& p) {
    return test::ellipsoidDistance(p, radii);
  });
}

TEST(Trainer, BlobBecomesAClosedGenus0Mesh)
{
  const TriangleMesh mesh = reconstruct(test::sampleBlob(10000, 1.0, 3), 1000);
  expectClosedSphereLike(mesh, [&](const Eigen::Vector3d& p) {
    return test::blobRadialDistance(p, 1.0);
  });
}

TEST(Trainer, MeshIsValidThroughoutTraining)
{
  Parameters p;
  Trainer trainer(p, 4);
  std::vector<Eigen::Vector3f> samples;
  for (const auto& s : test::sampleBlob(4000, 0.4, 4))
    samples.push_back(s.cast<float>());
  trainer.setSamples(samples);
  int checks = 0;
  const ProgressCallback check = [&](const Progress&) {
    EXPECT_EQ(trainer.mesh().validate(), "");
    ++checks;
    return true;
  };
  Statistics stats;
  trainer.train(600, check, 2000, 0, stats);
  EXPECT_GT(checks, 20);
  EXPECT_EQ(trainer.mesh().validate(), "");
  EXPECT_GT(stats.splits, 596u);
}

TEST(Trainer, WinnerLookupAgreesWithBruteForce)
{
  Engine engine;
  Parameters p;
  p.target_vertices = 1500;
  engine.setParameters(p);
  engine.setSamples(test::sampleBlob(15000, 1.0, 5));
  engine.setWinnerCheckInterval(13);
  TriangleMesh mesh;
  std::string error;
  ASSERT_TRUE(engine.run(mesh, error));
  const Statistics& s = engine.getStatistics();
  ASSERT_GT(s.winner_checks, 10000u);
  EXPECT_GE(static_cast<double>(s.winner_exact), 0.995 * static_cast<double>(s.winner_checks));
}

TEST(Trainer, SameSeedSameMeshOtherSeedOtherMesh)
{
  const Points samples = test::sampleEllipsoid(5000, Eigen::Vector3d(1.0, 0.7, 0.5), 6);
  const TriangleMesh a = reconstruct(samples, 400, 42);
  const TriangleMesh b = reconstruct(samples, 400, 42);
  const TriangleMesh c = reconstruct(samples, 400, 43);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  EXPECT_EQ(a.triangles, b.triangles);
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
    EXPECT_EQ(a.vertices[i], b.vertices[i]);
  EXPECT_NE(a.triangles, c.triangles);
}

TEST(Trainer, CancelLeavesAValidMesh)
{
  Engine engine;
  Parameters p;
  p.target_vertices = 5000;
  engine.setParameters(p);
  engine.setSamples(test::sampleSphere(5000, 1.0, Eigen::Vector3d::Zero(), 7));
  int calls = 0;
  engine.setProgressCallback([&](const Progress& progress) {
    EXPECT_GE(progress.fraction, 0.0);
    EXPECT_LE(progress.fraction, 1.0);
    return ++calls < 5;
  }, 1000);
  TriangleMesh mesh;
  std::string error;
  ASSERT_TRUE(engine.run(mesh, error));
  EXPECT_TRUE(engine.getStatistics().cancelled);
  EXPECT_EQ(calls, 5);
  EXPECT_LT(mesh.vertices.size(), 5000u);
  const TopologyReport t = computeTopology(mesh);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_EQ(t.non_manifold_edges + t.non_manifold_vertices, 0u);
}

TEST(Trainer, TooFewOrDegenerateSamplesAreRefused)
{
  Engine engine;
  TriangleMesh mesh;
  std::string error;
  engine.setSamples(Points{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0)});
  EXPECT_FALSE(engine.run(mesh, error));
  EXPECT_NE(error.find("at least 4"), std::string::npos);
  engine.setSamples(Points(10, Eigen::Vector3d(1, 2, 3)));
  EXPECT_FALSE(engine.run(mesh, error));
  EXPECT_TRUE(mesh.vertices.empty());
  Parameters bad;
  bad.epsilon_winner = 2.0;
  engine.setParameters(bad);
  engine.setSamples(test::sampleSphere(100, 1.0, Eigen::Vector3d::Zero(), 1));
  EXPECT_FALSE(engine.run(mesh, error));
  EXPECT_NE(error.find("epsilon_winner"), std::string::npos);
}

TEST(Trainer, NonFiniteSamplesAreSkipped)
{
  Points samples = test::sampleSphere(3000, 1.0, Eigen::Vector3d::Zero(), 8);
  for (std::size_t i = 0; i < samples.size(); i += 10)
    samples[i] = Eigen::Vector3d(std::nan(""), 0.0, std::numeric_limits<double>::infinity());
  Engine engine;
  Parameters p;
  p.target_vertices = 300;
  engine.setParameters(p);
  engine.setSamples(samples);
  TriangleMesh mesh;
  std::string error;
  ASSERT_TRUE(engine.run(mesh, error));
  EXPECT_EQ(engine.getStatistics().samples, 2700u);
  for (const auto& v : mesh.vertices)
    EXPECT_NEAR(v.norm(), 1.0, 0.05);
}

} // namespace
} // namespace sgc
} // namespace pcl

namespace pcl {
namespace sgc {
namespace {

TEST(Trainer, GranularityAdaptionPutsShorterEdgesWhereCurved)
{
  const Points samples = test::sampleEllipsoid(20000, Eigen::Vector3d(2.0, 1.0, 0.4), 9);
  const auto ratio = [&](bool adaption) {
    Engine engine;
    Parameters p;
    p.target_vertices = 2000;
    p.granularity_adaption = adaption;
    engine.setParameters(p);
    engine.setSamples(samples);
    TriangleMesh mesh;
    std::string error;
    EXPECT_TRUE(engine.run(mesh, error)) << error;
    const QualityReport q = computeQuality(mesh);
    EXPECT_GT(q.delaunay_fraction, 0.95);
    return q.flat_to_curved_edge_ratio;
  };
  const double off = ratio(false);
  const double on = ratio(true);
  std::printf("flat/curved edge ratio: adaption off %.3f, on %.3f\n", off, on);
  EXPECT_GT(on, off + 0.05);
}

TEST(Trainer, GranularityAdaptionFitsTheCurvedPartsCloser)
{
  // 10 samples per vertex: the fit uses a share of them, and where adaption
  // makes the mesh finer a larger one, so its finer edges bring it closer to
  // the samples there (the most curved quarter of them, by the ellipsoid's
  // Gaussian curvature 1 / (a b c)^2 / (x^2/a^4 + y^2/b^4 + z^2/c^4)^2).
  const Eigen::Vector3d radii(2.0, 1.0, 0.4);
  const Points samples = test::sampleEllipsoid(20000, radii, 9);
  std::vector<std::pair<double, std::size_t>> ranked;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Eigen::Vector3d q = samples[i].cwiseQuotient(radii.cwiseProduct(radii));
    ranked.emplace_back(-1.0 / q.squaredNorm(), i); // ascending = more curved first
  }
  std::sort(ranked.begin(), ranked.end());
  Points curved;
  for (std::size_t k = 0; k < ranked.size() / 4; ++k)
    curved.push_back(samples[ranked[k].second]);
  const auto curvedRms = [&](bool adaption) {
    Parameters p;
    p.target_vertices = 2000;
    p.granularity_adaption = adaption;
    const std::vector<double> d = distancesToMesh(curved, test::runEngine(samples, p));
    double sum = 0.0;
    for (const double x : d)
      sum += x * x;
    return std::sqrt(sum / static_cast<double>(d.size()));
  };
  const double off = curvedRms(false);
  const double on = curvedRms(true);
  std::printf("RMS distance of the most curved quarter of the samples: adaption off %.3g, on %.3g\n",
              off, on);
  EXPECT_LT(on, 0.8 * off);
}

} // namespace
} // namespace sgc
} // namespace pcl
