/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "procedural_shapes.h"
#include "run_engine.h"

#include <pcl_sgc/engine.h>
#include <pcl_sgc/mesh_metrics.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>
#include <vector>

namespace pcl {
namespace sgc {
namespace {

/** Mean edge length of the faces whose centre lies beyond x = +0.3 (dense
 * side) over that of the faces beyond x = -0.3 (sparse side), sparse / dense. */
double
sparseToDenseEdgeRatio(const TriangleMesh& mesh)
{
  double length[2] = {0.0, 0.0};
  std::size_t count[2] = {0, 0};
  for (const Triangle& t : mesh.triangles) {
    const Eigen::Vector3d c = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0;
    if (std::abs(c.x()) < 0.3)
      continue;
    const int side = c.x() > 0.0 ? 0 : 1;
    for (int k = 0; k < 3; ++k) {
      length[side] += (mesh.vertices[t[k]] - mesh.vertices[t[(k + 1) % 3]]).norm();
      ++count[side];
    }
  }
  return (length[1] / static_cast<double>(count[1])) / (length[0] / static_cast<double>(count[0]));
}

TEST(Density, LopsidedSphereGetsEvenEdges)
{
  // 20 times as many samples per area on one side as on the other: the edges
  // follow the (constant) curvature, not the sampling.
  const Points samples = test::sampleLopsidedSphere(test::sized(60000, 20000), 20.0, 1);
  Parameters p;
  p.target_vertices = test::sized(2000, 800);
  const TriangleMesh mesh = test::runEngine(samples, p);
  const TopologyReport t = computeTopology(mesh);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler_characteristic, 2);
  const double ratio = sparseToDenseEdgeRatio(mesh);
  EXPECT_LT(ratio, 1.5);
  EXPECT_GT(ratio, 1.0 / 1.5);
  EXPECT_GT(evaluateMesh(samples, mesh).quality.delaunay_fraction, 0.95);

  // Granularity adaption measures curvature, the same everywhere: it does
  // not make either side finer.
  p.granularity_adaption = true;
  const TriangleMesh adapted = test::runEngine(samples, p);
  const double adapted_ratio = sparseToDenseEdgeRatio(adapted);
  std::printf("sparse/dense side edge ratio: adaption off %.3f, on %.3f\n", ratio, adapted_ratio);
  EXPECT_LT(adapted_ratio, 1.5);
  EXPECT_GT(adapted_ratio, 1.0 / 1.5);
  EXPECT_GT(evaluateMesh(samples, adapted).quality.delaunay_fraction, 0.95);
  p.granularity_adaption = false;

  // Without equalization the vertex density follows the sample density.
  p.equalize_density = false;
  EXPECT_GT(sparseToDenseEdgeRatio(test::runEngine(samples, p)), 2.0);
}

/** RMS distance of the points to the sphere of the given radius at the origin. */
double
sphereRms(const Points& points, double radius)
{
  double squares = 0.0;
  for (const Eigen::Vector3d& p : points)
    squares += std::pow(test::sphereDistance(p, Eigen::Vector3d::Zero(), radius), 2);
  return std::sqrt(squares / static_cast<double>(points.size()));
}

TEST(Noise, TheMeshOfNoisySamplesLiesCloserToTheSurfaceThanTheSamples)
{
  // 20 samples per vertex, noise 0.16 mean edge lengths: the mesh averages
  // it out (measured 0.30; the fit, unchecked, followed the noise: 1.65).
  const Points samples =
      test::withNoise(test::sampleSphere(test::sized(20000, 8000), 1.0, Eigen::Vector3d::Zero(), 4),
                      0.02, 5);
  Parameters p;
  p.target_vertices = test::sized(1000, 400);
  const TriangleMesh mesh = test::runEngine(samples, p);
  EXPECT_EQ(computeTopology(mesh).euler_characteristic, 2);
  EXPECT_LT(sphereRms(mesh.vertices, 1.0), 0.5 * sphereRms(samples, 1.0));
}

constexpr double kPi = 3.14159265358979323846;

/** Distance from p to the nearest edge line of the unit cube at the origin. */
double
cubeEdgeDistance(const Eigen::Vector3d& p)
{
  std::array<double, 3> a{std::abs(p.x()), std::abs(p.y()), std::abs(p.z())};
  std::sort(a.begin(), a.end());
  return std::hypot(0.5 - a[1], 0.5 - a[2]);
}

struct CreaseReport {
  double length = 0.0;             // total length of the mesh edges along cube edges
  double largest_bend_error = 0.0; // largest |angle between their face normals - 90|, degrees
};

/** The mesh edges along a cube edge: their two ends and their midpoint lie
 * within a twentieth of the mean edge length of one (an edge between two
 * cube edges at a corner lies in a face, and its midpoint does not). */
CreaseReport
creaseReport(const TriangleMesh& mesh, double mean_edge)
{
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<Eigen::Vector3d>> normals;
  for (const Triangle& t : mesh.triangles) {
    const Eigen::Vector3d n =
        (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    for (int k = 0; k < 3; ++k)
      normals[std::minmax(t[k], t[(k + 1) % 3])].push_back(n.normalized());
  }
  CreaseReport r;
  const double near = 0.05 * mean_edge;
  for (const auto& [e, n] : normals) {
    const Eigen::Vector3d& a = mesh.vertices[e.first];
    const Eigen::Vector3d& b = mesh.vertices[e.second];
    if (n.size() != 2 || cubeEdgeDistance(a) > near || cubeEdgeDistance(b) > near ||
        cubeEdgeDistance(0.5 * (a + b)) > near)
      continue;
    r.length += (a - b).norm();
    const double bend = std::acos(std::clamp(n[0].dot(n[1]), -1.0, 1.0)) * 180.0 / kPi;
    r.largest_bend_error = std::max(r.largest_bend_error, std::abs(bend - 90.0));
  }
  return r;
}

/** Largest distance to the unit cube over the vertices, edge midpoints and
 * face centroids of mesh. */
double
largestCubeDistance(const TriangleMesh& mesh)
{
  double worst = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d centroid =
        (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0;
    worst = std::max(worst, test::cubeDistance(centroid, 1.0));
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& a = mesh.vertices[t[k]];
      const Eigen::Vector3d& b = mesh.vertices[t[(k + 1) % 3]];
      worst = std::max({worst, test::cubeDistance(a, 1.0), test::cubeDistance(0.5 * (a + b), 1.0)});
    }
  }
  return worst;
}

TEST(SharpFeatures, CubeEdgesBecomeCreases)
{
  const Points samples = test::sampleCube(test::sized(60000, 20000), 1.0, 1);
  Parameters p;
  p.target_vertices = test::sized(5000, 1500);
  Statistics stats;
  const TriangleMesh sharp = test::runEngine(samples, p, &stats);
  EXPECT_GT(stats.feature_vertices, 0u);
  const MeshEvaluation on = evaluateMesh(samples, sharp);
  EXPECT_EQ(on.topology.euler_characteristic, 2);
  EXPECT_EQ(on.topology.non_manifold_edges, 0u);
  EXPECT_TRUE(on.topology.oriented);
  // The smaller run of the expensive-checks build checks validity only: how
  // well 1,500 vertices trace the edges varies too much from run to run.
  if (PCL_SGC_EXPENSIVE_CHECKS_ENABLED)
    return;
  EXPECT_GT(on.quality.delaunay_fraction, 0.95);
  // The twelve unit edges are (mostly: not at the corners) traced by mesh
  // edges, each bent by 90 degrees, give or take 15.
  const CreaseReport crease_on = creaseReport(sharp, on.quality.mean_edge_length);
  std::printf("along the cube edges: %.2f long, bent by 90 +- %.1f degrees\n", crease_on.length,
              crease_on.largest_bend_error);
  EXPECT_GT(crease_on.length, 0.7 * 12.0);
  EXPECT_LT(crease_on.largest_bend_error, 15.0);
  // Along the edges and at the corners too, the mesh stays within half an
  // edge length of the cube.
  const double worst_on = largestCubeDistance(sharp);
  EXPECT_LT(worst_on, 0.5 * on.quality.mean_edge_length);

  p.sharp_features = false;
  const TriangleMesh round = test::runEngine(samples, p);
  const MeshEvaluation off = evaluateMesh(samples, round);
  const double relative_on = worst_on / on.quality.mean_edge_length;
  const double relative_off = largestCubeDistance(round) / off.quality.mean_edge_length;
  std::printf("largest distance to the cube in mean edge lengths: %.3f sharp, %.3f rounded\n",
              relative_on, relative_off);
  EXPECT_LT(relative_on, 0.5 * relative_off);
  EXPECT_LT(creaseReport(round, off.quality.mean_edge_length).length, 0.2 * 12.0);
  EXPECT_LT(on.distance.rms_samples_to_mesh, 0.7 * off.distance.rms_samples_to_mesh);
}

TEST(SharpFeatures, CubeEdgesBendByNinetyDegreesWhateverTheSeed)
{
  // Seed 3 left, before vertices that could not reach the crease were merged
  // into the crease vertex next to them, one edge by a corner bent by 127
  // degrees.
  if (PCL_SGC_EXPENSIVE_CHECKS_ENABLED)
    return;
  const Points samples = test::sampleCube(60000, 1.0, 1);
  for (const std::uint64_t seed : {2, 3, 4}) {
    Parameters p;
    p.target_vertices = 5000;
    p.seed = seed;
    const TriangleMesh mesh = test::runEngine(samples, p);
    const double mean_edge = evaluateMesh(samples, mesh).quality.mean_edge_length;
    const CreaseReport crease = creaseReport(mesh, mean_edge);
    EXPECT_GT(crease.length, 0.7 * 12.0) << "seed " << seed;
    EXPECT_LT(crease.largest_bend_error, 15.0) << "seed " << seed;
  }
}

TEST(SharpFeatures, ASparselySampledCubeHasNoDents)
{
  // Six samples per vertex: before the winner lookup checked where a reused
  // vertex slot is now, a few samples won a vertex on the opposite face and
  // pulled it through the cube, leaving dents of almost an edge length.
  const Points samples = test::sampleCube(test::sized(60000, 12000), 1.0, 1);
  Parameters p;
  p.target_vertices = test::sized(10000, 2000);
  const TriangleMesh mesh = test::runEngine(samples, p);
  const MeshEvaluation e = evaluateMesh(samples, mesh);
  EXPECT_EQ(e.topology.euler_characteristic, 2);
  EXPECT_EQ(e.topology.boundary_loops, 0u);
  // The smaller run of the expensive-checks build checks validity only.
  if (PCL_SGC_EXPENSIVE_CHECKS_ENABLED)
    return;
  const double worst = largestCubeDistance(mesh) / e.quality.mean_edge_length;
  std::printf("largest distance to the cube: %.3f mean edge lengths\n", worst);
  EXPECT_LT(worst, 0.5);
}

TEST(SharpFeatures, SmoothSurfacesHaveNone)
{
  Parameters p;
  p.target_vertices = test::sized(3000, 800);
  const std::uint32_t n = test::sized(20000, 8000);
  for (const Points& samples : {test::sampleSphere(n, 1.0, Eigen::Vector3d::Zero(), 4),
                                test::sampleTorus(n, 1.0, 0.35, 4), test::sampleBlob(n, 1.0, 4)}) {
    Statistics stats;
    test::runEngine(samples, p, &stats);
    EXPECT_EQ(stats.feature_vertices, 0u);
  }
}

} // namespace
} // namespace sgc
} // namespace pcl
