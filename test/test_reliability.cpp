/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Reliability (issue 7): degenerate and hostile clouds through pcl::sgc::Engine and
// pcl::SmartGrowingCells, invariance to scale and position, bitwise repeatability, and
// memory that does not grow over many reconstructions.
#include "util/assert.h"
#include <pcl_sgc/engine.h>
#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/point_io.h>
#include <pcl_sgc/smart_growing_cells.h>
#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include "procedural_shapes.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace pcl {
namespace sgc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/** Parameters for a small run of about `vertices` vertices. With the expensive checks (the
 * sanitizer CI job), where every mesh operation validates the whole mesh and so a run costs
 * about vertices^2, meshes above 100 vertices are made 2.5 times smaller; the assertions
 * stay the same. */
Parameters
smallParameters(std::uint32_t vertices, std::uint64_t seed = 1)
{
  if (PCL_SGC_EXPENSIVE_CHECKS_ENABLED && vertices > 100)
    vertices = std::max<std::uint32_t>(100, vertices * 2 / 5);
  Parameters p;
  p.target_vertices = vertices;
  p.seed = seed;
  return p;
}

struct EngineResult {
  bool ok = false;
  std::string error;
  TriangleMesh mesh;
  Statistics statistics;
};

EngineResult
runEngine(const Points& samples, const Parameters& parameters)
{
  Engine engine;
  engine.setParameters(parameters);
  engine.setSamples(samples);
  EngineResult r;
  r.ok = engine.run(r.mesh, r.error);
  r.statistics = engine.getStatistics();
  return r;
}

PointCloud<PointXYZ>::Ptr
toCloud(const Points& points)
{
  PointCloud<PointXYZ>::Ptr cloud(new PointCloud<PointXYZ>);
  for (const Eigen::Vector3d& p : points)
    cloud->push_back(PointXYZ(
        static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  cloud->is_dense = true;
  for (const Eigen::Vector3d& p : points)
    cloud->is_dense = cloud->is_dense && p.allFinite();
  return cloud;
}

struct FacadeResult {
  PolygonMesh polygon_mesh;
  TriangleMesh mesh; ///< getTriangleMesh() after the run
  Statistics statistics;
};

FacadeResult
runFacade(const PointCloud<PointXYZ>::ConstPtr& cloud, const Parameters& parameters)
{
  SmartGrowingCells<PointXYZ> sgc;
  sgc.setParameters(parameters);
  sgc.setInputCloud(cloud);
  FacadeResult r;
  sgc.reconstruct(r.polygon_mesh);
  r.mesh = sgc.getTriangleMesh();
  r.statistics = sgc.getStatistics();
  return r;
}

/** Every index in range, every vertex used, finite; manifold and consistently oriented. */
void
expectValidManifold(const TriangleMesh& mesh)
{
  ASSERT_FALSE(mesh.triangles.empty());
  for (const Triangle& t : mesh.triangles)
    for (const std::uint32_t i : t)
      ASSERT_LT(i, mesh.vertices.size());
  for (const Eigen::Vector3d& v : mesh.vertices)
    ASSERT_TRUE(v.allFinite());
  const TopologyReport t = computeTopology(mesh);
  EXPECT_EQ(t.non_manifold_edges, 0u);
  EXPECT_EQ(t.non_manifold_vertices, 0u);
  EXPECT_EQ(t.unreferenced_vertices, 0u);
  EXPECT_TRUE(t.oriented);
}

/** The one closed genus-0 surface the engine makes with topology learning off. */
void
expectClosedGenus0(const TriangleMesh& mesh)
{
  expectValidManifold(mesh);
  const TopologyReport t = computeTopology(mesh);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.boundary_loops, 0u);
  EXPECT_EQ(t.euler_characteristic, 2);
}

/** The four corners of a regular tetrahedron around the origin. */
Points
tetrahedronCorners()
{
  return Points{Eigen::Vector3d(1, 1, 1),
                Eigen::Vector3d(1, -1, -1),
                Eigen::Vector3d(-1, 1, -1),
                Eigen::Vector3d(-1, -1, 1)};
}

Points
collinearPoints(std::size_t n)
{
  Points points;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n - 1);
    points.emplace_back(1.0 + t, 2.0 - 0.5 * t, 3.0 + 2.0 * t);
  }
  return points;
}

// Silences PCL_ERROR/PCL_WARN of the failure cases for the duration of one test.
class QuietPcl {
public:
  QuietPcl() : level_(console::getVerbosityLevel())
  {
    console::setVerbosityLevel(console::L_ALWAYS);
  }
  ~QuietPcl() { console::setVerbosityLevel(level_); }
  QuietPcl(const QuietPcl&) = delete;
  QuietPcl&
  operator=(const QuietPcl&) = delete;

private:
  console::VERBOSITY_LEVEL level_;
};

// ---------------------------------------------------------------------------
// Degenerate clouds

TEST(Reliability, TooFewPointsAreRefusedByTheEngine)
{
  const Points all = tetrahedronCorners();
  for (std::size_t n = 0; n < 4; ++n) {
    const Points points(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n));
    const EngineResult r = runEngine(points, smallParameters(50));
    EXPECT_FALSE(r.ok) << n << " points";
    EXPECT_NE(r.error.find("at least 4"), std::string::npos) << r.error;
    EXPECT_TRUE(r.mesh.vertices.empty());
    EXPECT_TRUE(r.mesh.triangles.empty());
  }
}

TEST(Reliability, TooFewPointsGiveAnEmptyFacadeResult)
{
  QuietPcl quiet;
  const Points all = tetrahedronCorners();
  for (std::size_t n = 0; n < 4; ++n) {
    const Points points(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n));
    const FacadeResult r = runFacade(toCloud(points), smallParameters(50));
    EXPECT_TRUE(r.polygon_mesh.polygons.empty()) << n << " points";
    EXPECT_EQ(std::uint64_t{r.polygon_mesh.cloud.width} * r.polygon_mesh.cloud.height, 0u)
        << n << " points";
    EXPECT_TRUE(r.mesh.vertices.empty());

    SmartGrowingCells<PointXYZ> sgc;
    sgc.setParameters(smallParameters(50));
    sgc.setInputCloud(toCloud(points));
    std::vector<Vertices> polygons(1);
    sgc.reconstruct(polygons);
    EXPECT_TRUE(polygons.empty()) << n << " points";
  }
}

// Four points are enough for the engine: with the default target (0, which is 4 vertices
// for 4 samples) or 4 it gives a closed tetrahedron-like mesh around the corners.
TEST(Reliability, TetrahedronCornersGiveAClosedMesh)
{
  for (const std::uint32_t target : {0u, 4u}) {
    const EngineResult r = runEngine(tetrahedronCorners(), smallParameters(target));
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.statistics.samples, 4u);
    EXPECT_EQ(r.mesh.vertices.size(), 4u);
    expectClosedGenus0(r.mesh);

    const FacadeResult f = runFacade(toCloud(tetrahedronCorners()), smallParameters(target));
    expectClosedGenus0(f.mesh);
    EXPECT_EQ(f.polygon_mesh.polygons.size(), f.mesh.triangles.size());
  }
}

// Regression (found by this test, fixed by bounding the growth phase; since issue 22 the
// target is also capped at the distinct samples): with fewer distinct samples than the
// target asks for (here 4 samples, 40 vertices), every vertex that wins no sample is
// collapsed again, and Trainer::grow() used to loop until a random fluctuation got there
// (20 million steps left 9 to 17 vertices; the run took about 10 minutes). The run must end
// on its own, with a valid mesh of as many vertices as there are samples. A progress
// callback stops it after 5 million steps so that a regression fails the test instead of
// hanging it.
TEST(Reliability, FewDistinctSamplesCapTheTarget)
{
  Engine engine;
  engine.setParameters(smallParameters(40));
  engine.setSamples(tetrahedronCorners());
  engine.setProgressCallback([](const Progress& p) { return p.step < 5000000; }, 100000);
  TriangleMesh mesh;
  std::string error;
  const bool ok = engine.run(mesh, error);
  EXPECT_FALSE(engine.getStatistics().cancelled)
      << "still growing after " << engine.getStatistics().steps << " steps";
  ASSERT_TRUE(ok) << error;
  EXPECT_EQ(engine.getStatistics().requested_vertices, 40u);
  EXPECT_EQ(engine.getStatistics().target_vertices, 4u);
  EXPECT_EQ(mesh.vertices.size(), 4u);
  expectClosedGenus0(mesh);
}

/** A replayed fuzz input: the run either succeeds with a valid manifold mesh or
 * fails with a reason. Parameters decoded like fuzz/fuzz_reconstruct.cpp. */
template <std::size_t N>
void
expectFuzzInputHandled(const float (&raw)[N][3],
                       std::uint32_t vertices,
                       std::uint64_t seed,
                       std::uint32_t steps_per_split,
                       std::uint32_t fit_iterations)
{
  Points points;
  for (const auto& p : raw)
    points.emplace_back(p[0], p[1], p[2]);
  Parameters parameters = smallParameters(vertices, seed);
  parameters.steps_per_split = steps_per_split;
  parameters.topology_learning = true;
  parameters.fit_iterations = fit_iterations;
  parameters.settle_steps_per_vertex = 2.0;
  const EngineResult r = runEngine(points, parameters);
  if (r.ok)
    expectValidManifold(r.mesh);
  else
    EXPECT_FALSE(r.error.empty());
}

// Regression (found by fuzz/fuzz_reconstruct, fixed by restarting from a tetrahedron when
// curing leaves no mesh): with topology learning on, these five points (the float values
// exactly as the fuzzer produced them) crashed the engine with a segmentation fault in
// SignalCounters::maxSiftUp(), called from Trainer::step()'s counters_.add(winner, 1.0).
TEST(Reliability, TopologyLearningOnFiveExtremePointsDoesNotCrash)
{
  const float raw[5][3] = {
      {0x0p+0f, 0x1.c2p+89f, 0x1.e4decep+83f},
      {-0x1.bc80e8p+62f, -0x1.bdbdbcp+62f, -0x1.bdbdbcp+62f},
      {-0x1.6dbdbcp-18f, -0x1.6dbd6cp-18f, 0x1.929292p+19f},
      {0x1.ccp-54f, 0x1.00c362p+89f, -0x1.ffc7c6p+94f},
      {0x1.788032p-115f, -0x1.2f9bfcp-127f, -0x1.0101p+62f},
  };
  expectFuzzInputHandled(raw, 59, 127, 43, 0);
}

// Regression (found by fuzz_reconstruct): one point 1e19 away from a cluster of points
// a few 1e-41 apart made the layer test's grid cells so small that a cell index
// overflowed its integer (undefined behaviour, caught by UBSan). The far point must not
// make the run crash.
TEST(Reliability, DenormalClusterWithAFarPointDoesNotCrash)
{
  Points points;
  for (int i = 0; i < 40; ++i)
    points.emplace_back(0.0, (i % 7) * 2.2e-41, (i / 7) * 2.3e-41);
  for (int i = 0; i < 8; ++i)
    points.emplace_back(0.125 * i, 0.125 * (i % 3), 0.0);
  points.emplace_back(0.0, 8.7e-44, 3.7e19);
  const EngineResult r = runEngine(points, smallParameters(44));
  if (r.ok)
    expectValidManifold(r.mesh);
  else
    EXPECT_FALSE(r.error.empty());
}

// Regression (found by fuzz_reconstruct): coordinates from 1e-41 to 1e36 made the
// coalescing hash grid's cells so small that a cell index overflowed its integer
// (undefined behaviour, caught by UBSan). The fuzz input, decoded.
TEST(Reliability, ExtremeCoordinatesDoNotOverflowTheCoalescingGrid)
{
  const float raw[][3] = {
      {0x1.7459c80000000p-7f, 0.0f, 0x1.f777780000000p-1f},
      {-0x1.d789d40000000p-3f, 0x1.aff7c20000000p-3f, 0x1.e666660000000p-1f},
      {0x1.1e3a540000000p-5f, -0x1.97ad640000000p-2f, 0x1.d555560000000p-1f},
      {0x1.240c3a0000000p-2f, 0x1.7cecb20000000p-2f, 0x1.c444440000000p-1f},
      {-0x1.0996fc0000000p-1f, -0x1.77d52e0000000p-4f, 0x1.b333340000000p-1f},
      {0x1.f2a03a0000000p-2f, 0x1.8b2f5a0000000p-83f, 0x1.00017e0000000p+1f},
      {0x1.68f47e0000000p-48f, 0x1.f6f87e0000000p+106f, 0x1.eeee7c0000000p-17f},
      {0x1.88a87e0000000p-38f, -0x1.433f7e0000000p-98f, 0x1.ddde7c0000000p-34f},
      {-0x1.d34a7e0000000p-54f, 0x1.68a87c0000000p-31f, 0x1.cccd7e0000000p-51f},
      {0x1.841e7e0000000p+99f, 0x1.95967c0000000p+1f, 0x1.bbbc7e0000000p-68f},
      {0x1.cf3c7e0000000p-24f, -0x1.08b17e0000000p+34f, 0x1.aaab7c0000000p-85f},
      {0x1.a17a7e0000000p+34f, 0x1.42827e0000000p-16f, 0x1.999b7c0000000p-102f},
      {-0x1.3c767e0000000p+121f, 0x1.f5f0000000000p-136f, 0.0f},
      {0x1.f000000000000p-136f, 0x1.f000000000000p-136f, 0.0f},
      {0x1.f400000000000p-136f, 0x1.f000000000000p-136f, 0x1.1800000000000p-135f},
      {0x1.f600000000000p-136f, 0x1.f000000000000p-136f, 0.0f},
      {0x1.f800000000000p-136f, 0x1.f000000000000p-136f, 0.0f},
      {0x1.f900000000000p-136f, 0x1.f000000000000p-136f, 0.0f},
      {0x1.fa00000000000p-136f, 0x1.f000000000000p-136f, 0.0f},
      {0x1.fb00000000000p-136f, 0x1.f000000000000p-136f, 0.0f},
      {0.0f, 0x1.f400000000000p-136f, 0.0f},
      {0x1.f000000000000p-136f, 0x1.f400000000000p-136f, 0.0f},
      {0x1.f400000000000p-136f, 0x1.f400000000000p-136f, 0.0f},
      {0x1.f600000000000p-136f, 0x1.f400000000000p-136f, 0.0f},
      {0x1.f800000000000p-136f, 0x1.f400000000000p-136f, 0.0f},
      {0x1.f900000000000p-136f, 0x1.f400000000000p-136f, 0.0f},
      {0x1.fa00000000000p-136f, 0x1.f400000000000p-136f, 0.0f},
      {0x1.fb00000000000p-136f, 0x1.f400000000000p-136f, 0.0f},
      {0.0f, 0x1.fe79800000000p-120f, 0x1.7459c80000000p-3f},
  };
  expectFuzzInputHandled(raw, 64, 3, 73, 2);
}

TEST(Reliability, IdenticalPointsAreRefused)
{
  QuietPcl quiet;
  const Points same(500, Eigen::Vector3d(0.25, -3.0, 1e3));
  const EngineResult r = runEngine(same, smallParameters(50));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("identical"), std::string::npos) << r.error;
  EXPECT_TRUE(r.mesh.triangles.empty());

  const FacadeResult f = runFacade(toCloud(same), smallParameters(50));
  EXPECT_TRUE(f.polygon_mesh.polygons.empty());
  EXPECT_TRUE(f.mesh.triangles.empty());
}

// Collinear points span a length but no area: a clear error from the engine, an empty
// mesh and a PCL_ERROR from the facade.
TEST(Reliability, CollinearPointsAreRefused)
{
  const Points points = collinearPoints(200);
  const EngineResult r = runEngine(points, smallParameters(60));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("lie on one line"), std::string::npos) << r.error;
  EXPECT_TRUE(r.mesh.triangles.empty());

  const QuietPcl quiet;
  const FacadeResult f = runFacade(toCloud(points), smallParameters(60));
  EXPECT_TRUE(f.mesh.triangles.empty());
  EXPECT_TRUE(f.polygon_mesh.polygons.empty());
}

// Nearly collinear points (a thin strip 1e-3 wide along a line of length 1.7) still span
// a surface: they are reconstructed.
TEST(Reliability, ThinStripIsNotCollinear)
{
  Points points = collinearPoints(400);
  for (std::size_t i = 0; i < points.size(); i += 2)
    points[i] += Eigen::Vector3d(1e-3, 0.0, 0.0);
  const EngineResult r = runEngine(points, smallParameters(60));
  ASSERT_TRUE(r.ok) << r.error;
  expectValidManifold(r.mesh);
}

struct Summary {
  double delaunay = 0.0;
  long euler = 0;
  std::size_t components = 0;
  std::size_t boundary_loops = 0;
};

Summary
summarize(const TriangleMesh& mesh)
{
  const TopologyReport t = computeTopology(mesh);
  return {computeQuality(mesh).delaunay_fraction, t.euler_characteristic, t.components,
          t.boundary_loops};
}

void
expectSameSummary(const Summary& a, const Summary& b, double delaunay_tolerance)
{
  EXPECT_NEAR(a.delaunay, b.delaunay, delaunay_tolerance);
  EXPECT_EQ(a.euler, b.euler);
  EXPECT_EQ(a.components, b.components);
  EXPECT_EQ(a.boundary_loops, b.boundary_loops);
}

TEST(Reliability, ExactDuplicatesDoNoHarm)
{
  const Points once = test::sampleBlob(3000, 0.5, 21);
  Points twice = once;
  twice.insert(twice.end(), once.begin(), once.end());
  const EngineResult a = runEngine(once, smallParameters(400));
  const EngineResult b = runEngine(twice, smallParameters(400));
  ASSERT_TRUE(a.ok && b.ok) << a.error << b.error;
  EXPECT_EQ(b.statistics.samples, 6000u);
  expectClosedGenus0(b.mesh);
  std::cout << "[ duplicates ] Delaunay " << summarize(b.mesh).delaunay << " (without: "
            << summarize(a.mesh).delaunay << ")\n";
  expectSameSummary(summarize(a.mesh), summarize(b.mesh), 0.02);

  const FacadeResult fa = runFacade(toCloud(once), smallParameters(400));
  const FacadeResult fb = runFacade(toCloud(twice), smallParameters(400));
  expectClosedGenus0(fb.mesh);
  expectSameSummary(summarize(fa.mesh), summarize(fb.mesh), 0.02);
}

/** The blob with every 7th point replaced by a NaN/Inf point of some kind. */
Points
blobWithNonFinite(std::size_t n, std::size_t& finite)
{
  Points points = test::sampleBlob(n, 0.5, 22);
  const Eigen::Vector3d bad[] = {Eigen::Vector3d(kNaN, 0, 0), Eigen::Vector3d(0, kInf, 0),
                                 Eigen::Vector3d(0, 0, -kInf), Eigen::Vector3d(kNaN, kNaN, kNaN),
                                 Eigen::Vector3d(kInf, -kInf, kNaN)};
  finite = n;
  for (std::size_t i = 3, k = 0; i < n; i += 7, ++k) {
    points[i] = bad[k % 5];
    --finite;
  }
  return points;
}

/** The polygon-index overload of reconstruct() refers to input points, never to
 * non-finite ones. */
void
expectPolygonsUseFinitePoints(const PointCloud<PointXYZ>::Ptr& cloud, const Parameters& parameters)
{
  SmartGrowingCells<PointXYZ> sgc;
  sgc.setParameters(parameters);
  sgc.setInputCloud(cloud);
  std::vector<Vertices> polygons;
  sgc.reconstruct(polygons);
  ASSERT_FALSE(polygons.empty());
  for (const Vertices& polygon : polygons)
    for (const auto i : polygon.vertices) {
      ASSERT_LT(static_cast<std::size_t>(i), cloud->size());
      const PointXYZ& p = (*cloud)[i];
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
          << "polygon uses the non-finite input point " << i;
    }
}

void
expectNearBlob(const TriangleMesh& mesh, double radius, double tolerance)
{
  for (const Eigen::Vector3d& v : mesh.vertices)
    ASSERT_LT(test::blobRadialDistance(v, radius), tolerance) << v.transpose();
}

TEST(Reliability, NonFinitePointsAreSkippedWhateverIsDenseSays)
{
  std::size_t finite = 0;
  const Points points = blobWithNonFinite(3000, finite);
  const EngineResult r = runEngine(points, smallParameters(300));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.statistics.samples, finite);
  expectClosedGenus0(r.mesh);
  expectNearBlob(r.mesh, 0.5, 0.05);

  for (const bool dense : {false, true}) {
    PointCloud<PointXYZ>::Ptr cloud = toCloud(points);
    ASSERT_FALSE(cloud->is_dense);
    cloud->is_dense = dense; // true is a lie the facade must not believe
    const FacadeResult f = runFacade(cloud, smallParameters(300));
    EXPECT_EQ(f.statistics.samples, finite) << "is_dense " << dense;
    expectClosedGenus0(f.mesh);
    expectNearBlob(f.mesh, 0.5, 0.05);
    EXPECT_EQ(f.polygon_mesh.polygons.size(), f.mesh.triangles.size());

    expectPolygonsUseFinitePoints(cloud, smallParameters(300));
  }
}

// A depth image of the front half of a sphere: 80 x 60 pixels, NaN where the ray misses
// and in a dead band of pixels, as organized sensors deliver it.
TEST(Reliability, OrganizedCloudWithInvalidPixels)
{
  constexpr std::uint32_t kWidth = 80, kHeight = 60;
  PointCloud<PointXYZ>::Ptr cloud(new PointCloud<PointXYZ>(kWidth, kHeight));
  cloud->is_dense = false;
  std::size_t valid = 0;
  for (std::uint32_t row = 0; row < kHeight; ++row)
    for (std::uint32_t col = 0; col < kWidth; ++col) {
      const double x = (col + 0.5) / kWidth * 2.4 - 1.2;
      const double y = (row + 0.5) / kHeight * 1.8 - 0.9;
      PointXYZ& p = cloud->at(col, row);
      const double rr = x * x + y * y;
      if (rr >= 1.0 || (col >= 30 && col < 34)) {
        p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
        continue;
      }
      p = PointXYZ(static_cast<float>(x), static_cast<float>(y),
                   static_cast<float>(3.0 - std::sqrt(1.0 - rr)));
      ++valid;
    }
  ASSERT_TRUE(cloud->isOrganized());
  const FacadeResult f = runFacade(cloud, smallParameters(300));
  EXPECT_EQ(f.statistics.samples, valid);
  expectValidManifold(f.mesh);
  for (const Eigen::Vector3d& v : f.mesh.vertices)
    ASSERT_TRUE(v.allFinite());
  EXPECT_EQ(std::uint64_t{f.polygon_mesh.cloud.width} * f.polygon_mesh.cloud.height,
            f.mesh.vertices.size());

  expectPolygonsUseFinitePoints(cloud, smallParameters(300));
}

// ---------------------------------------------------------------------------
// Scale and position

struct ScaleCase {
  const char* name;
  double size;            ///< the blob's nominal radius is 0.5 * size
  Eigen::Vector3d offset; ///< where its centre is
};

struct Measured {
  Summary summary;
  double relative_distance = 0.0; ///< mean vertex distance to the blob / size
};

Measured
measure(const TriangleMesh& mesh, const ScaleCase& c)
{
  Measured m;
  m.summary = summarize(mesh);
  double sum = 0.0;
  for (const Eigen::Vector3d& v : mesh.vertices)
    sum += test::blobRadialDistance((v - c.offset) / c.size, 0.5);
  m.relative_distance = sum / static_cast<double>(mesh.vertices.size());
  return m;
}

Points
placedBlob(const ScaleCase& c)
{
  Points points = test::sampleBlob(4000, 0.5, 23);
  for (Eigen::Vector3d& p : points)
    p = p * c.size + c.offset;
  return points;
}

void
expectSameAsReference(const Measured& m, const Measured& reference, const char* name)
{
  SCOPED_TRACE(name);
  std::cout << "[ scale ] " << name << ": Delaunay " << m.summary.delaunay << " (reference "
            << reference.summary.delaunay << "), mean distance / size "
            << m.relative_distance << " (reference " << reference.relative_distance << ")\n";
  expectSameSummary(m.summary, reference.summary, 0.01);
  EXPECT_NEAR(m.relative_distance, reference.relative_distance,
              0.1 * reference.relative_distance);
}

TEST(Reliability, ScaleAndPositionDoNotMatter)
{
  const ScaleCase reference{"size 1 at the origin", 1.0, Eigen::Vector3d::Zero()};
  const ScaleCase cases[] = {
      {"size 1e-6", 1e-6, Eigen::Vector3d::Zero()},
      {"size 1e6", 1e6, Eigen::Vector3d::Zero()},
      {"size 10 at x = 5e5, y = 4.2e6", 10.0, Eigen::Vector3d(5e5, 4.2e6, 0.0)},
  };
  const Parameters parameters = smallParameters(500);

  const EngineResult ref = runEngine(placedBlob(reference), parameters);
  ASSERT_TRUE(ref.ok) << ref.error;
  expectClosedGenus0(ref.mesh);
  const Measured engine_reference = measure(ref.mesh, reference);
  EXPECT_LT(engine_reference.relative_distance, 0.01);
  for (const ScaleCase& c : cases) {
    // The Engine takes double input (pcl::sgc::Points), so even the georeferenced blob keeps
    // its full precision.
    const EngineResult r = runEngine(placedBlob(c), parameters);
    ASSERT_TRUE(r.ok) << c.name << ": " << r.error;
    expectSameAsReference(measure(r.mesh, c), engine_reference, c.name);
  }

  // The PCL facade takes pcl::PointXYZ, whose float coordinates cannot hold a 10-unit object
  // at y = 4.2e6 (float spacing 0.5 there): the georeferenced case is for the Engine only.
  const FacadeResult fref = runFacade(toCloud(placedBlob(reference)), parameters);
  expectClosedGenus0(fref.mesh);
  const Measured facade_reference = measure(fref.mesh, reference);
  for (const ScaleCase& c : {cases[0], cases[1]}) {
    const FacadeResult f = runFacade(toCloud(placedBlob(c)), parameters);
    ASSERT_FALSE(f.mesh.triangles.empty()) << c.name;
    expectSameAsReference(measure(f.mesh, c), facade_reference, c.name);
  }
}

// ---------------------------------------------------------------------------
// Repeatability

std::string
readFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void
expectBitwiseEqual(const Points& a, const Points& b)
{
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    ASSERT_EQ(std::memcmp(a[i].data(), b[i].data(), 3 * sizeof(double)), 0) << "index " << i;
}

TEST(Reliability, SameSeedGivesTheSameMeshAndTheSameFile)
{
  const Points samples = test::sampleBlob(4000, 0.5, 24);
  const EngineResult a = runEngine(samples, smallParameters(500, 99));
  const EngineResult b = runEngine(samples, smallParameters(500, 99));
  ASSERT_TRUE(a.ok && b.ok);
  expectBitwiseEqual(a.mesh.vertices, b.mesh.vertices);
  expectBitwiseEqual(a.mesh.normals, b.mesh.normals);
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);

  const FacadeResult fa = runFacade(toCloud(samples), smallParameters(500, 99));
  const FacadeResult fb = runFacade(toCloud(samples), smallParameters(500, 99));
  expectBitwiseEqual(fa.mesh.vertices, fb.mesh.vertices);
  EXPECT_EQ(fa.mesh.triangles, fb.mesh.triangles);
  EXPECT_EQ(fa.polygon_mesh.cloud.data, fb.polygon_mesh.cloud.data);

  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("pcl_sgc_reliability_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string first = (dir / "first.ply").string();
  const std::string second = (dir / "second.ply").string();
  std::string error;
  ASSERT_TRUE(savePolygonMesh(first, toPolygonMesh(a.mesh), error)) << error;
  ASSERT_TRUE(savePolygonMesh(second, toPolygonMesh(b.mesh), error)) << error;
  const std::string bytes = readFile(first);
  EXPECT_GT(bytes.size(), 500u * 12u);
  EXPECT_TRUE(bytes == readFile(second)) << "the two .ply files differ";
  // The facade's PolygonMesh too (its cloud has normals and a different layout).
  ASSERT_TRUE(savePolygonMesh(first, fa.polygon_mesh, error)) << error;
  ASSERT_TRUE(savePolygonMesh(second, fb.polygon_mesh, error)) << error;
  EXPECT_TRUE(readFile(first) == readFile(second)) << "the two facade .ply files differ";
  std::filesystem::remove_all(dir);
}

// ---------------------------------------------------------------------------
// Memory

/** Resident set size now, in bytes (second field of /proc/self/statm). */
std::size_t
residentBytes()
{
  std::ifstream statm("/proc/self/statm");
  std::size_t total = 0, resident = 0;
  statm >> total >> resident;
  return resident * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

#if defined(__SANITIZE_ADDRESS__)
#define PCL_SGC_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PCL_SGC_TEST_ASAN 1
#endif
#endif

TEST(Reliability, HundredReconstructionsDoNotGrowMemory)
{
#ifdef PCL_SGC_TEST_ASAN
  GTEST_SKIP() << "AddressSanitizer keeps freed memory in quarantine, so the resident size "
                  "grows by design; LeakSanitizer checks for leaks instead";
#endif
  if (!std::ifstream("/proc/self/statm"))
    GTEST_SKIP() << "no /proc/self/statm";
  const Points samples = test::sampleBlob(2000, 0.5, 25);
  const PointCloud<PointXYZ>::Ptr cloud = toCloud(samples);
  std::size_t rss10 = 0, rss100 = 0;
  for (int run = 1; run <= 100; ++run) {
    // Alternate the Engine and the facade; a fresh object each time.
    if (run % 2 == 0) {
      const EngineResult r = runEngine(samples, smallParameters(300, run));
      ASSERT_TRUE(r.ok) << r.error;
    }
    else {
      const FacadeResult f = runFacade(cloud, smallParameters(300, run));
      ASSERT_FALSE(f.polygon_mesh.polygons.empty());
    }
    if (run == 10)
      rss10 = residentBytes();
    if (run == 100)
      rss100 = residentBytes();
  }
  ASSERT_GT(rss10, 0u);
  std::cout << "[ memory ] resident after run 10: " << rss10 / 1024 << " KiB, after run 100: "
            << rss100 / 1024 << " KiB\n";
  EXPECT_LE(static_cast<double>(rss100), 1.05 * static_cast<double>(rss10));
}


// ---------------------------------------------------------------------------
// Issue 22: far outliers, targets the samples cannot carry, endless runs

/** Largest distance of a vertex from the unit sphere around the origin. */
double
largestSphereError(const TriangleMesh& mesh)
{
  double worst = 0.0;
  for (const Eigen::Vector3d& v : mesh.vertices)
    worst = std::max(worst, std::abs(v.norm() - 1.0));
  return worst;
}

// One stray point set the frame, the initial size and the spacing: a 5,000-point sphere plus
// one point at 1e7 gave 15,844 self-intersecting face pairs, at 1e2 to 1e6 holes and 1.6 to
// 50 times the error, from 1e8 a false "lying on one line". It is left out and reported.
TEST(Reliability, AFarOutlierIsLeftOutAndReported)
{
  const Points sphere = test::sampleSphere(5000, 1.0, Eigen::Vector3d::Zero(), 3);
  const EngineResult clean = runEngine(sphere, smallParameters(1500));
  ASSERT_TRUE(clean.ok) << clean.error;
  for (const double far : {1e2, 1e4, 1e7, 1e8, 1e12}) {
    Points points = sphere;
    points.insert(points.begin() + 100, Eigen::Vector3d(far, 0.5 * far, 0.0));
    const EngineResult r = runEngine(points, smallParameters(1500));
    ASSERT_TRUE(r.ok) << far << ": " << r.error;
    EXPECT_EQ(r.statistics.far_outliers, 1u) << far;
    EXPECT_EQ(r.statistics.farthest_outlier, Eigen::Vector3d(far, 0.5 * far, 0.0));
    EXPECT_EQ(r.statistics.samples, sphere.size());
    expectClosedGenus0(r.mesh);
    // The same samples in the same order as without the outlier: the same mesh.
    EXPECT_EQ(r.mesh.vertices, clean.mesh.vertices) << far;
    EXPECT_LT(largestSphereError(r.mesh), 0.1) << far;
  }
}

// The bulk's own extremes are no outliers: a sphere keeps all its points.
TEST(Reliability, NoOutliersOnACleanCloud)
{
  const Points sphere = test::sampleSphere(5000, 1.0, Eigen::Vector3d::Zero(), 3);
  const EngineResult r = runEngine(sphere, smallParameters(500));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.statistics.far_outliers, 0u);
  EXPECT_EQ(r.statistics.samples, sphere.size());
}

// 30 points and 5,000 vertices asked for gave a mesh of nearly all degenerate faces.
TEST(Reliability, TheTargetIsCappedAtTheDistinctSamples)
{
  const Points sphere = test::sampleSphere(30, 1.0, Eigen::Vector3d::Zero(), 5);
  Points repeated;
  for (int copy = 0; copy < 10; ++copy)
    repeated.insert(repeated.end(), sphere.begin(), sphere.end());
  const Parameters parameters = smallParameters(5000);
  const EngineResult r = runEngine(repeated, parameters);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.statistics.requested_vertices, parameters.target_vertices);
  EXPECT_EQ(r.statistics.target_vertices, 30u);
  EXPECT_LE(r.mesh.vertices.size(), 30u);
  expectValidManifold(r.mesh);
}

TEST(Reliability, ThreeDistinctPointsRepeatedAreRefused)
{
  Points points;
  for (int copy = 0; copy < 100; ++copy) {
    points.emplace_back(0.0, 0.0, 0.0);
    points.emplace_back(1.0, 0.0, 0.0);
    points.emplace_back(0.0, 1.0, 0.0);
  }
  const EngineResult r = runEngine(points, smallParameters(100));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("4 distinct"), std::string::npos) << r.error;
}

// A line plus a point or two gave meshes of nearly all degenerate faces; it spans no surface.
TEST(Reliability, ALineWithAFewPointsBesideItIsRefused)
{
  for (const std::size_t beside : {1u, 3u}) {
    Points points;
    for (int i = 0; i < 1000; ++i)
      points.emplace_back(0.001 * i, 0.5 * 0.001 * i, 0.0);
    for (std::size_t k = 0; k < beside; ++k)
      points.emplace_back(0.3 + 0.1 * static_cast<double>(k), 0.9, 0.2);
    const EngineResult r = runEngine(points, smallParameters(200));
    EXPECT_FALSE(r.ok) << beside;
    EXPECT_NE(r.error.find("lie on one line"), std::string::npos) << r.error;
  }
  // A sphere with a third of its samples on a line through it still spans a surface.
  Points sphere = test::sampleSphere(2000, 1.0, Eigen::Vector3d::Zero(), 4);
  for (int i = 0; i < 1000; ++i)
    sphere.emplace_back(-1.0 + 0.002 * i, 0.0, 0.0);
  EXPECT_TRUE(runEngine(sphere, smallParameters(200)).ok);
}

// -steps_per_split 4294967295 or -settle_steps 1e6 ran for hours: such runs are refused
// before training starts.
TEST(Reliability, PracticallyEndlessRunsAreRefused)
{
  const Points sphere = test::sampleSphere(5000, 1.0, Eigen::Vector3d::Zero(), 3);
  // Not smallParameters(): refused before training, these targets cost nothing.
  Parameters many_steps;
  many_steps.target_vertices = 1000;
  many_steps.steps_per_split = 4294967295u;
  Parameters long_settling;
  long_settling.target_vertices = 4000;
  long_settling.settle_steps_per_vertex = 1e6;
  for (const Parameters& p : {many_steps, long_settling}) {
    const EngineResult r = runEngine(sphere, p);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("training steps"), std::string::npos) << r.error;
    EXPECT_EQ(r.statistics.steps, 0u);
  }
}

} // namespace
} // namespace sgc
} // namespace pcl
