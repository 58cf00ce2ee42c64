/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The samples' index and statistics: exact against brute force, the same for
// any thread count, and within their memory budget (issue 18).
#include "procedural_shapes.h"
#include "run_engine.h"
#include "spatial/sample_set.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace pcl {
namespace sgc {
namespace {

using Vec3 = Eigen::Vector3f;

/** Squared distance as FLANN's L2_Simple adds it up. */
float
squaredDistance(const Vec3& a, const Vec3& b)
{
  float sum = 0.0f;
  for (int k = 0; k < 3; ++k) {
    const float d = a[k] - b[k];
    sum += d * d;
  }
  return sum;
}

/** Random points in the unit cube, and the same with every point four times
 * over and on a coarse grid (many equal distances). */
std::vector<std::vector<Vec3>>
pointSets()
{
  test::SplitMix64 rng(11);
  std::vector<Vec3> random;
  for (int i = 0; i < 3000; ++i)
    random.emplace_back(static_cast<float>(rng.uniform(0.0, 1.0)),
                        static_cast<float>(rng.uniform(0.0, 1.0)),
                        static_cast<float>(rng.uniform(0.0, 1.0)));
  std::vector<Vec3> duplicates;
  for (int i = 0; i < 800; ++i) {
    const Vec3 p(static_cast<float>(static_cast<int>(rng.uniform(0.0, 8.0))) / 8.0f,
                 static_cast<float>(static_cast<int>(rng.uniform(0.0, 8.0))) / 8.0f,
                 static_cast<float>(static_cast<int>(rng.uniform(0.0, 2.0))) / 8.0f);
    for (int copy = 0; copy < 4; ++copy)
      duplicates.push_back(p);
  }
  return {random, duplicates};
}

std::vector<Vec3>
queries()
{
  test::SplitMix64 rng(12);
  std::vector<Vec3> q;
  for (int i = 0; i < 200; ++i)
    q.emplace_back(static_cast<float>(rng.uniform(-0.1, 1.1)),
                   static_cast<float>(rng.uniform(-0.1, 1.1)),
                   static_cast<float>(rng.uniform(-0.1, 1.1)));
  q.emplace_back(0.25f, 0.5f, 0.125f); // on a duplicated grid point
  return q;
}

void
expectAgreesWithBruteForce(const SampleIndex& index, const std::vector<Vec3>& points)
{
  std::vector<std::size_t> found;
  std::vector<float> distances;
  for (const Vec3& q : queries()) {
    std::vector<float> all(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      all[i] = squaredDistance(q, points[i]);
    std::vector<float> sorted = all;
    std::sort(sorted.begin(), sorted.end());
    // Nearest: the smallest distance, at a point that has it.
    float d2 = -1.0f;
    const std::size_t nearest = index.nearest(q, d2);
    EXPECT_EQ(d2, sorted[0]);
    EXPECT_EQ(all[nearest], sorted[0]);
    // k nearest: distinct points, nearest first, the k smallest distances.
    for (const int k : {1, 5, 16, 40}) {
      index.nearestK(q, k, found, distances);
      ASSERT_EQ(found.size(), static_cast<std::size_t>(k));
      EXPECT_EQ(std::set<std::size_t>(found.begin(), found.end()).size(), found.size());
      for (int j = 0; j < k; ++j) {
        EXPECT_EQ(distances[j], sorted[j]) << "k " << k << ", neighbour " << j;
        EXPECT_EQ(all[found[j]], distances[j]);
      }
    }
    // Radius: every point closer than the radius, and only those.
    for (const float r : {0.05f, 0.13f, 0.3f}) {
      index.withinRadius(q, r, ~0u, found);
      const auto r2 = static_cast<float>(static_cast<double>(r) * r);
      std::set<std::size_t> expected;
      for (std::size_t i = 0; i < points.size(); ++i)
        if (all[i] < r2)
          expected.insert(i);
      EXPECT_EQ(std::set<std::size_t>(found.begin(), found.end()), expected) << "radius " << r;
      index.withinRadius(q, r, 3, found);
      EXPECT_EQ(found.size(), std::min<std::size_t>(3, expected.size()));
      for (const std::size_t i : found)
        EXPECT_TRUE(expected.count(i) == 1);
    }
  }
}

TEST(SampleIndex, AgreesWithBruteForceOnRandomAndDuplicatePoints)
{
  for (const std::vector<Vec3>& points : pointSets()) {
    SampleIndex index;
    index.build(points);
    ASSERT_EQ(index.size(), points.size());
    expectAgreesWithBruteForce(index, points);
  }
}

TEST(SampleIndex, IndexesSamplesWhereTheyAreWithoutACopy)
{
  for (const std::vector<Vec3>& points : pointSets()) {
    SampleSet samples;
    samples.assign(points);
    samples.index(2);
    const SampleIndex& index = samples.searchIndex();
    ASSERT_EQ(index.size(), points.size());
    EXPECT_EQ(index.point(7), points[7]);
    expectAgreesWithBruteForce(index, points);
    // The tree and its tables, without the points: under 24 bytes a sample.
    EXPECT_LT(index.bytes(), 24 * points.size());
  }
}

/** The statistics of samples indexed on threads threads, side by side. */
struct BlockStatistics {
  std::vector<float> spacing;
  std::vector<float> area_weight;
  std::vector<float> plane;
  float mean_spacing = 0.0f;
  float noise = 0.0f;
  double area = 0.0;
};

BlockStatistics
statisticsOn(const std::vector<Vec3>& points, unsigned threads)
{
  SampleSet samples;
  samples.assign(points);
  samples.index(threads);
  BlockStatistics s;
  for (std::size_t b = 0; b < samples.numBlocks(); ++b) {
    s.spacing.push_back(samples.localSpacing(b));
    const SampleSet::Plane& plane = samples.blockPlane(b);
    s.plane.insert(s.plane.end(), {plane.normal.x(), plane.normal.y(), plane.normal.z(), plane.offset});
  }
  s.area_weight = samples.areaWeights();
  s.mean_spacing = samples.meanSpacing();
  s.noise = samples.noise();
  s.area = samples.surfaceArea();
  return s;
}

TEST(SampleSet, StatisticsAreTheSameOnOneAndTwoThreads)
{
  // Enough samples for several parallel ranges of every statistic.
  const Points sphere = test::withNoise(test::sampleSphere(150000, 0.4, Eigen::Vector3d::Zero(), 3), 0.002, 4);
  std::vector<Vec3> points;
  for (const Eigen::Vector3d& p : sphere)
    points.push_back(p.cast<float>());
  const BlockStatistics one = statisticsOn(points, 1);
  const BlockStatistics two = statisticsOn(points, 2);
  EXPECT_EQ(one.spacing, two.spacing);
  EXPECT_EQ(one.area_weight, two.area_weight);
  EXPECT_EQ(one.plane, two.plane);
  EXPECT_EQ(one.mean_spacing, two.mean_spacing);
  EXPECT_EQ(one.noise, two.noise);
  EXPECT_EQ(one.area, two.area);
  EXPECT_GT(one.noise, 0.0f);
}

TEST(Engine, MeshIsTheSameOnOneAndTwoThreads)
{
  // More samples than one parallel range of the set-up holds, a far outlier among them.
  Points samples = test::sampleTorus(140000, 1.0, 0.35, 5);
  samples.emplace_back(40.0, 0.0, 0.0);
  Parameters p;
  p.target_vertices = 1500;
  p.num_threads = 1;
  Statistics one_stats;
  const TriangleMesh one = test::runEngine(samples, p, &one_stats);
  p.num_threads = 2;
  Statistics two_stats;
  const TriangleMesh two = test::runEngine(samples, p, &two_stats);
  ASSERT_FALSE(one.triangles.empty());
  EXPECT_EQ(one_stats.far_outliers, 1u);
  EXPECT_EQ(two_stats.far_outliers, 1u);
  EXPECT_EQ(one.vertices, two.vertices);
  EXPECT_EQ(one.triangles, two.triangles);
}

/** Peak resident memory (VmHWM) in bytes, after resetting it; 0 where Linux does not tell. */
std::size_t
peakResidentBytes(bool reset)
{
  if (reset) {
    std::ofstream clear("/proc/self/clear_refs");
    clear << "5";
  }
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0)
      return std::stoul(line.substr(6)) * 1024;
  return 0;
}

/** Peak resident bytes a run of the engine on n samples adds to what the process holds. */
std::size_t
enginePeakBytes(std::size_t n)
{
  const Points samples = test::sampleSphere(n, 0.4, Eigen::Vector3d::Zero(), 6);
  Parameters p;
  p.target_vertices = 500; // a small mesh: the samples' state is what counts
  p.num_threads = 2;
  const std::size_t before = peakResidentBytes(true);
  Engine engine;
  engine.setParameters(p);
  engine.setSamples(samples);
  TriangleMesh mesh;
  std::string error;
  EXPECT_TRUE(engine.run(mesh, error)) << error;
  return peakResidentBytes(false) - before;
}

TEST(Engine, MemoryPerSampleStaysWithinItsBudget)
{
#if defined(__SANITIZE_ADDRESS__) || PCL_SGC_EXPENSIVE_CHECKS_ENABLED
  GTEST_SKIP() << "the address sanitizer and the expensive checks change the memory use";
#endif
  // Issue 18: at most 40 bytes a sample beside its 12 bytes of coordinates, for the
  // engine's whole life: the peak grows by at most 52 bytes per added sample (what any
  // run needs once, code pages and the second thread's heap, cancels out).
  if (peakResidentBytes(false) == 0)
    GTEST_SKIP() << "no peak resident memory to read";
  constexpr std::size_t kSmall = 300000;
  constexpr std::size_t kLarge = 900000;
  const std::size_t small = enginePeakBytes(kSmall);
  const std::size_t large = enginePeakBytes(kLarge);
  const double per_sample =
      (static_cast<double>(large) - static_cast<double>(small)) / static_cast<double>(kLarge - kSmall);
  EXPECT_LE(per_sample, 52.0);
  RecordProperty("bytes_per_sample", std::to_string(per_sample));
}

} // namespace
} // namespace sgc
} // namespace pcl
