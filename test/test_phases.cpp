/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Unit truths for the phases the training loop calls: the Delaunay flips,
// the sample set's statistics, the cleanup's component labels, and the
// network's state following the mesh through its hooks.
#include "learning/network.h"
#include "mesh/delaunay_flips.h"
#include "mesh/predicates.h"
#include "procedural_shapes.h"
#include "spatial/sample_set.h"
#include "mesh_truths.h"
#include "neural_mesh_io.h"
#include "topology/cleanup.h"
#include "topology/small_handles.h"
#include "topology/topology_learning.h"
#include "util/random.h"

#include <pcl_sgc/mesh_metrics.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

namespace pcl {
namespace sgc {
namespace {

using Vec3 = Eigen::Vector3f;

/** Builds m into mesh (vertex i of m becomes slot offset + i), each vertex
 * counted by net's counters when net is given. */
void
addTriangleMesh(NeuralMesh& mesh, const TriangleMesh& m, Network* net = nullptr)
{
  const auto offset = static_cast<std::uint32_t>(mesh.vertexCapacity());
  for (const Eigen::Vector3d& p : m.vertices) {
    const VertexId v = mesh.addVertex(p.cast<float>());
    if (net != nullptr)
      net->addVertex(v, 1.0);
  }
  for (const Triangle& t : m.triangles)
    ASSERT_TRUE(mesh.addTriangle(VertexId(offset + t[0]), VertexId(offset + t[1]),
                                 VertexId(offset + t[2]), true)
                    .valid());
}

bool
isLocallyDelaunay(const NeuralMesh& mesh, EdgeId e)
{
  if (mesh.isDeleted(e) || mesh.isBoundary(e))
    return true;
  const EdgeDiamond q = edgeDiamond(mesh, e);
  const Vec3& a = mesh.position(q.a);
  const Vec3& b = mesh.position(q.b);
  return cotAngle(a, b, mesh.position(q.c)) + cotAngle(b, a, mesh.position(q.d)) >= -1e-4f;
}

/** A 10 x 10 grid patch whose interior vertices are jittered in its plane by
 * up to 0.2 cell sides: some of its diagonals are then not Delaunay. */
void
jitteredGrid(NeuralMesh& mesh)
{
  addTriangleMesh(mesh, test::gridPatch(10));
  Random rng(7);
  const auto jitter = [&] { return 0.04f * (static_cast<float>(rng.index(1000)) / 1000.0f - 0.5f); };
  for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i)
    if (!mesh.isBoundary(VertexId(i)))
      mesh.position(VertexId(i)) += Vec3(jitter(), jitter(), 0.0f);
}

std::size_t
nonDelaunayEdges(const NeuralMesh& mesh)
{
  std::size_t count = 0;
  for (std::uint32_t e = 0; e < mesh.halfedgeCapacity() / 2; ++e)
    count += isLocallyDelaunay(mesh, EdgeId(e)) ? 0 : 1;
  return count;
}

TEST(DelaunayFlips, RestoringAJitteredGridLeavesOnlyEdgesTheKernelMayNotFlip)
{
  NeuralMesh mesh;
  jitteredGrid(mesh);
  const std::size_t before = nonDelaunayEdges(mesh);
  ASSERT_GT(before, 0u);
  const std::size_t faces = mesh.numFaces();
  const std::size_t vertices = mesh.numVertices();
  std::size_t passes = 0;
  while (restoreDelaunay(mesh, {}) > 0)
    ASSERT_LT(++passes, 100u);
  EXPECT_LT(nonDelaunayEdges(mesh), before);
  // A flat mesh: no flip folds, so only the kernel's valence guard
  // (isFlipOk: both ends keep more than three edges) leaves an edge.
  for (std::uint32_t e = 0; e < mesh.halfedgeCapacity() / 2; ++e) {
    if (!isLocallyDelaunay(mesh, EdgeId(e))) {
      EXPECT_FALSE(mesh.isFlipOk(EdgeId(e))) << "edge " << e;
    }
  }
  EXPECT_EQ(mesh.numFaces(), faces);
  EXPECT_EQ(mesh.numVertices(), vertices);
  EXPECT_EQ(mesh.validate(), "");
}

TEST(DelaunayFlips, EdgesBetweenFeatureVerticesStay)
{
  NeuralMesh mesh;
  jitteredGrid(mesh);
  const std::size_t before = nonDelaunayEdges(mesh);
  ASSERT_GT(before, 0u);
  const std::vector<char> all(mesh.vertexCapacity(), 1);
  EXPECT_EQ(restoreDelaunay(mesh, all), 0u);
  EXPECT_EQ(nonDelaunayEdges(mesh), before);
  EXPECT_GT(restoreDelaunay(mesh, {}), 0u);
}

TEST(SampleSet, AFlatGridHasItsSpacingNoNoiseAndItsPlane)
{
  constexpr int kSide = 60;
  constexpr float kSpacing = 0.01f;
  std::vector<Vec3> points;
  for (int i = 0; i < kSide; ++i)
    for (int j = 0; j < kSide; ++j)
      points.emplace_back(kSpacing * static_cast<float>(i), kSpacing * static_cast<float>(j), 0.3f);
  SampleSet samples;
  samples.assign(points);
  samples.index();
  EXPECT_EQ(samples.size(), points.size());
  EXPECT_EQ(samples.numBlocks(), (points.size() + SampleSet::kBlock - 1) / SampleSet::kBlock);
  EXPECT_NEAR(samples.meanSpacing(), kSpacing, 1e-4f);
  EXPECT_LT(samples.noise(), 1e-4f);
  const SampleSet::Plane& plane = samples.blockPlane(samples.numBlocks() / 2);
  EXPECT_NEAR(std::abs(plane.normal.z()), 1.0f, 1e-3f);
  EXPECT_NEAR(std::abs(plane.offset), 0.3f, 1e-3f);
  // Area: the grid's square, within the estimate's discretisation.
  const double side = kSpacing * kSide;
  EXPECT_NEAR(samples.surfaceArea(), side * side, 0.25 * side * side);
  const Reach reach{1.0f, 2.0f};
  const Vec3 centre(0.3f, 0.3f, 0.3f);
  EXPECT_TRUE(samples.isSupported(centre + Vec3(0, 0, 1.5f * kSpacing), kSpacing, 0.0f, reach));
  EXPECT_FALSE(samples.isSupported(centre + Vec3(0, 0, 3.0f * kSpacing), kSpacing, 0.0f, reach));
  // The global edge length caps a long local one.
  EXPECT_FALSE(samples.isSupported(centre + Vec3(0, 0, 3.0f * kSpacing), 10.0f * kSpacing, kSpacing, reach));
}

TEST(SampleSet, DuplicatesDoNotCountAsNearSamples)
{
  std::vector<Vec3> points;
  for (int i = 0; i < 20; ++i)
    for (int copy = 0; copy < 3; ++copy)
      points.emplace_back(0.01f * static_cast<float>(i), 0.0f, 0.0f);
  SampleSet samples;
  samples.assign(points);
  samples.index();
  std::vector<std::size_t> scratch;
  std::vector<Vec3> near;
  samples.nearestDistinct(Vec3::Zero(), 10, scratch, near);
  ASSERT_EQ(near.size(), 10u);
  const std::set<float> xs = [&] {
    std::set<float> s;
    for (const Vec3& p : near)
      s.insert(p.x());
    return s;
  }();
  EXPECT_EQ(xs.size(), 10u);
}

TEST(Cleanup, ComponentLabelsSeparateDisjointShells)
{
  NeuralMesh mesh;
  TriangleMesh second = test::icosphere(1);
  for (Eigen::Vector3d& p : second.vertices)
    p.x() += 3.0;
  addTriangleMesh(mesh, test::icosphere(1));
  const std::uint32_t first_size = static_cast<std::uint32_t>(mesh.vertexCapacity());
  addTriangleMesh(mesh, second);
  const std::vector<std::uint32_t> label = componentLabels(mesh);
  ASSERT_EQ(label.size(), mesh.vertexCapacity());
  for (std::uint32_t i = 1; i < label.size(); ++i)
    EXPECT_EQ(label[i] == label[0], i < first_size) << "vertex " << i;
}

TEST(Network, ACutOutLeavesNoCounterBehind)
{
  Network net;
  net.reseed = [] { FAIL() << "a sphere of 162 vertices needs no reseed"; };
  addTriangleMesh(net.mesh, test::icosphere(2), &net);
  ASSERT_EQ(net.counters.size(), net.mesh.numVertices());
  Parameters parameters;
  Statistics stats;
  cutOut(net, VertexId(0), parameters, stats);
  EXPECT_GT(stats.cut_vertices, 0u);
  EXPECT_EQ(net.counters.size(), net.mesh.numVertices());
  for (std::uint32_t i = 0; i < net.mesh.vertexCapacity(); ++i)
    EXPECT_EQ(net.counters.contains(VertexId(i)), !net.mesh.isDeleted(VertexId(i))) << "vertex " << i;
  EXPECT_TRUE(net.counters.isConsistent());
  EXPECT_EQ(net.mesh.validate(), "");
}

TEST(Network, AReusedSlotForgetsItsMemories)
{
  Network net;
  addTriangleMesh(net.mesh, test::icosphere(1), &net);
  const VertexId v(5);
  const std::uint64_t key = net.memoryKey(v);
  EXPECT_TRUE(net.isRemembered(key));
  std::vector<VertexId> removed;
  net.mesh.deleteVertex(v, &removed);
  EXPECT_FALSE(net.isRemembered(key));
  const VertexId reused = net.mesh.addVertex(Vec3::Zero());
  ASSERT_EQ(reused, v);
  EXPECT_FALSE(net.isRemembered(key));
  EXPECT_TRUE(net.isRemembered(net.memoryKey(reused)));
}


/** A torus around the z axis as a grid of `around` x `along` quads, each cut
 * into two triangles: a tube `around` edges in circumference. */
TriangleMesh
gridTorus(std::uint32_t around, std::uint32_t along, double tube)
{
  TriangleMesh torus;
  const double two_pi = 6.283185307179586;
  for (std::uint32_t j = 0; j < along; ++j)
    for (std::uint32_t i = 0; i < around; ++i) {
      const double u = two_pi * j / along, v = two_pi * i / around;
      const double r = 1.0 + tube * std::cos(v);
      torus.vertices.emplace_back(r * std::cos(u), r * std::sin(u), tube * std::sin(v));
    }
  const auto id = [&](std::uint32_t i, std::uint32_t j) { return (j % along) * around + i % around; };
  for (std::uint32_t j = 0; j < along; ++j)
    for (std::uint32_t i = 0; i < around; ++i) {
      torus.triangles.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
      torus.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
    }
  return torus;
}

/** The icosphere of 3 subdivisions with a tube of six faces inside it from
 * face 0 to the nearest face two edges away: a closed surface of genus 1
 * whose handle is a couple of edges long. */
TriangleMesh
sphereWithTinyHandle()
{
  TriangleMesh mesh = test::icosphere(3);
  const Triangle f1 = mesh.triangles[0];
  // f2 must share no corner with f1 and no corner of f2 may be a neighbour of one of f1's
  // (the tube's sides would double edges of the sphere).
  std::set<std::uint32_t> near_f1(f1.begin(), f1.end());
  for (const Triangle& t : mesh.triangles)
    for (const std::uint32_t u : t)
      if (std::find(f1.begin(), f1.end(), u) != f1.end())
        near_f1.insert(t.begin(), t.end());
  const auto apart = [&](const Triangle& t) {
    return std::none_of(t.begin(), t.end(), [&](std::uint32_t u) { return near_f1.count(u) > 0; });
  };
  std::size_t second = 0;
  double nearest = 1e9;
  for (std::size_t k = 1; k < mesh.triangles.size(); ++k) {
    const Triangle& t = mesh.triangles[k];
    const double d = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]] -
                      mesh.vertices[f1[0]] - mesh.vertices[f1[1]] - mesh.vertices[f1[2]]).norm();
    if (apart(t) && d < nearest) {
      nearest = d;
      second = k;
    }
  }
  const Triangle f2 = mesh.triangles[second];
  // Corner i of f1 joins the corner of f2 that keeps the tube's sides shortest.
  int best_shift = 0;
  double best_length = 1e9;
  for (int shift = 0; shift < 3; ++shift) {
    double length = 0.0;
    for (int i = 0; i < 3; ++i)
      length += (mesh.vertices[f1[i]] - mesh.vertices[f2[(3 + shift - i) % 3]]).norm();
    if (length < best_length) {
      best_length = length;
      best_shift = shift;
    }
  }
  const auto partner = [&](int i) { return f2[(3 + best_shift - i) % 3]; };
  mesh.triangles.erase(mesh.triangles.begin() + static_cast<std::ptrdiff_t>(second));
  mesh.triangles.erase(mesh.triangles.begin());
  for (int i = 0; i < 3; ++i) {
    // The side on edge f1[i] -> f1[i + 1], which the tube runs along as f1 did.
    const std::uint32_t a = f1[i], b = f1[(i + 1) % 3];
    mesh.triangles.push_back({a, b, partner((i + 1) % 3)});
    mesh.triangles.push_back({a, partner((i + 1) % 3), partner(i)});
  }
  return mesh;
}

TEST(SmallHandles, ATinyTubeBetweenTwoNearbyFacesIsRemoved)
{
  const TriangleMesh handled = sphereWithTinyHandle();
  test::expectClosedSurface(handled, 1);
  Network net;
  addTriangleMesh(net.mesh, handled, &net);
  Statistics stats;
  EXPECT_EQ(removeSmallHandles(net, SmallHandleOptions(), stats), 1u);
  EXPECT_EQ(stats.small_handles, 1u);
  EXPECT_EQ(net.mesh.validate(), "");
  EXPECT_TRUE(net.counters.isConsistent());
  EXPECT_EQ(net.counters.size(), net.mesh.numVertices());
  test::expectClosedSurface(test::toTriangleMesh(net.mesh), 0);
}

TEST(SmallHandles, TubesSixAndEightEdgesAroundAreKept)
{
  // A thin handle of the shape (a tube 2-3 edge lengths across) is not held
  // by any ball of up to max_radius edges: it reaches too far along the tube.
  for (const std::uint32_t around : {6u, 8u}) {
    Network net;
    addTriangleMesh(net.mesh, gridTorus(around, 24, 0.2), &net);
    Statistics stats;
    EXPECT_EQ(removeSmallHandles(net, SmallHandleOptions(), stats), 0u) << around << " around";
    const TopologyReport topology = computeTopology(test::toTriangleMesh(net.mesh));
    EXPECT_EQ(topology.largest_genus, 1) << around << " around";
    EXPECT_EQ(topology.boundary_loops, 0u) << around << " around";
  }
}

} // namespace
} // namespace sgc
} // namespace pcl
