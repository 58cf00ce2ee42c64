/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// readPointsSubsampled() and readCloudSubsampled(): the one-pass readers within a sample
// budget, and the budget as pcl::SmartGrowingCells applies it to a cloud in memory.
#include <pcl_sgc/point_io.h>
#include <pcl_sgc/sample_budget.h>
#include <pcl_sgc/smart_growing_cells.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include "procedural_shapes.h"
#include "scratch_directory.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

namespace pcl {
namespace sgc {
namespace test {
namespace {

namespace fs = std::filesystem;

class PointStream : public ScratchDirectoryTest {};

pcl::PointCloud<pcl::PointXYZ>
xyzCloud(const Points& points)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (const Eigen::Vector3d& p : points)
    cloud.push_back(pcl::PointXYZ(
        static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  return cloud;
}

/** 200 points of a sphere with two NaN points among them and an extra field. */
pcl::PointCloud<pcl::PointXYZI>
testCloud()
{
  pcl::PointCloud<pcl::PointXYZI> cloud;
  const Points sphere = sampleSphere(200, 1.5, Eigen::Vector3d(1, 2, 3), 7);
  for (std::size_t i = 0; i < sphere.size(); ++i) {
    pcl::PointXYZI p;
    p.getVector3fMap() = sphere[i].cast<float>();
    p.intensity = static_cast<float>(i);
    if (i == 10 || i == 150)
      p.y = std::numeric_limits<float>::quiet_NaN();
    cloud.push_back(p);
  }
  cloud.is_dense = false;
  return cloud;
}

void
writeTextCloud(const std::string& path, const Points& points, const char* line_end)
{
  std::ofstream out(path);
  out.precision(17);
  out << "x y z" << line_end;
  for (const Eigen::Vector3d& p : points)
    out << p.x() << ' ' << p.y() << ", " << p.z() << line_end;
}

/** A binary big-endian PLY of points (double x, y, z after a uchar), then one face. */
void
writeBigEndianPly(const std::string& path, const Points& points)
{
  std::ofstream out(path, std::ios::binary);
  out << "ply\nformat binary_big_endian 1.0\nelement vertex " << points.size()
      << "\nproperty uchar flag\nproperty double x\nproperty double y\nproperty double z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const auto put = [&out](double v) {
    unsigned char bytes[8];
    std::memcpy(bytes, &v, 8);
    std::reverse(bytes, bytes + 8);
    out.write(reinterpret_cast<const char*>(bytes), 8);
  };
  for (const Eigen::Vector3d& p : points) {
    out.put(1);
    put(p.x());
    put(p.y());
    put(p.z());
  }
  const unsigned char face[13] = {3, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 2};
  out.write(reinterpret_cast<const char*>(face), sizeof(face));
}

void
expectSameAsLoadPoints(const std::string& path)
{
  Points expected, actual;
  std::string error;
  ASSERT_TRUE(loadPoints(path, expected, error)) << error;
  PointFileStatistics statistics;
  for (const std::uint64_t budget : {std::uint64_t{0}, std::uint64_t{expected.size()}}) {
    ASSERT_TRUE(readPointsSubsampled(path, budget, 1, actual, statistics, error)) << path << error;
    ASSERT_EQ(actual.size(), expected.size()) << path;
    for (std::size_t i = 0; i < actual.size(); ++i)
      ASSERT_EQ(actual[i], expected[i]) << path << " point " << i;
    EXPECT_EQ(statistics.finite_points, expected.size()) << path;
  }
}

TEST_F(PointStream, AgreesWithLoadPointsOnEveryFormatUnderTheBudget)
{
  const pcl::PointCloud<pcl::PointXYZI> cloud = testCloud();
  ASSERT_EQ(pcl::io::savePCDFileASCII(path("ascii.pcd"), cloud), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("binary.pcd"), cloud), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(path("compressed.pcd"), cloud), 0);
  ASSERT_EQ(pcl::io::savePLYFile(path("ascii.ply"), cloud, false), 0);
  ASSERT_EQ(pcl::io::savePLYFile(path("binary.ply"), cloud, true), 0);
  const Points sphere = sampleSphere(300, 2.0, Eigen::Vector3d(-1, 0, 5), 3);
  writeBigEndianPly(path("big_endian.ply"), sphere);
  writeTextCloud(path("points.xyz"), sphere, "\n");
  writeTextCloud(path("points.txt"), sphere, "\r\n");
  writeTextCloud(path("points.pts"), sphere, "\n");
  // PCL's PCD reader keeps a line of too few values as the point (0, 0, 0).
  writeText("malformed_line.pcd",
            "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT "
            "1\nPOINTS 3\nDATA ascii\n1 2 3\n4 5\n\n7 8 9 10\n");
  for (const char* name : {"ascii.pcd", "binary.pcd", "compressed.pcd", "ascii.ply", "binary.ply",
                           "big_endian.ply", "points.xyz", "points.txt", "points.pts",
                           "malformed_line.pcd"})
    expectSameAsLoadPoints(path(name));

  Points points;
  PointFileStatistics statistics;
  std::string error;
  ASSERT_TRUE(readPointsSubsampled(path("binary.pcd"), 0, 1, points, statistics, error));
  EXPECT_EQ(statistics.points, 200u);
  EXPECT_EQ(statistics.finite_points, 198u);
  EXPECT_TRUE(statistics.streamed);
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : points)
    box.extend(p);
  EXPECT_EQ(statistics.bounds.min(), box.min());
  EXPECT_EQ(statistics.bounds.max(), box.max());
  ASSERT_TRUE(readPointsSubsampled(path("compressed.pcd"), 0, 1, points, statistics, error));
  EXPECT_FALSE(statistics.streamed);
  EXPECT_EQ(statistics.points, 200u);
}

/** Every file of the fuzz corpus, under each extension: the reader succeeds exactly where
 * loadPoints() does, with the same points, and fails with an error elsewhere. */
TEST_F(PointStream, AgreesWithLoadPointsOnTheFuzzCorpus)
{
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(PCL_SGC_FUZZ_CORPUS_DIR "/point_file")) {
    ++files;
    for (const char* extension : {".pcd", ".ply", ".xyz"}) {
      const std::string copy = path(std::string("input") + extension);
      fs::copy_file(entry.path(), copy, fs::copy_options::overwrite_existing);
      Points expected, actual;
      PointFileStatistics statistics;
      std::string expected_error, error;
      const bool loaded = loadPoints(copy, expected, expected_error);
      const bool read = readPointsSubsampled(copy, 0, 1, actual, statistics, error);
      ASSERT_EQ(read, loaded) << entry.path() << " as " << extension << ": " << expected_error
                              << " / " << error;
      if (!read) {
        EXPECT_FALSE(error.empty());
        continue;
      }
      ASSERT_EQ(actual.size(), expected.size()) << entry.path() << extension;
      for (std::size_t i = 0; i < actual.size(); ++i)
        ASSERT_EQ(actual[i], expected[i]) << entry.path() << extension << " point " << i;
    }
  }
  EXPECT_GT(files, 5u);
}

TEST_F(PointStream, FailsOnTruncatedBodiesAndHostileHeaders)
{
  const pcl::PointCloud<pcl::PointXYZ> cloud = xyzCloud(sampleSphere(100, 1.0, {0, 0, 0}, 1));
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("whole.pcd"), cloud), 0);
  ASSERT_EQ(pcl::io::savePCDFileASCII(path("whole_ascii.pcd"), cloud), 0);
  ASSERT_EQ(pcl::io::savePLYFile(path("whole.ply"), cloud, true), 0);
  for (const char* name : {"whole.pcd", "whole_ascii.pcd", "whole.ply"}) {
    const std::string bytes = fileBytes(name);
    writeText(std::string("cut_") + name, bytes.substr(0, bytes.size() - 200));
  }
  writeText("huge.pcd",
            "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH "
            "4000000000\nHEIGHT 1\nPOINTS 4000000000\nDATA binary\n0123456789");
  writeText("ascii_short.pcd",
            "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT "
            "1\nPOINTS 3\nDATA ascii\n1 2 3\n4 5 6\n");
  writeText("no_z.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                        "property float y\nend_header\n1 2\n");
  for (const char* name : {"cut_whole.pcd", "cut_whole_ascii.pcd", "cut_whole.ply", "huge.pcd",
                           "ascii_short.pcd", "no_z.ply"}) {
    Points points;
    PointFileStatistics statistics;
    std::string error;
    EXPECT_FALSE(readPointsSubsampled(path(name), 10, 1, points, statistics, error)) << name;
    EXPECT_EQ(error.rfind(path(name), 0), 0u) << name << ": " << error;
    EXPECT_FALSE(loadPoints(path(name), points, error)) << name;
  }
}

std::set<std::tuple<double, double, double>>
asSet(const Points& points)
{
  std::set<std::tuple<double, double, double>> set;
  for (const Eigen::Vector3d& p : points)
    set.emplace(p.x(), p.y(), p.z());
  return set;
}

TEST_F(PointStream, SubsampleHasTheBudgetsSizeFromTheInputTheSameForTheSameSeed)
{
  const Points sphere = sampleSphere(20000, 1.0, {0, 0, 0}, 5);
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("sphere.pcd"), xyzCloud(sphere)), 0);
  Points all, first, again, other;
  PointFileStatistics statistics;
  std::string error;
  ASSERT_TRUE(readPointsSubsampled(path("sphere.pcd"), 0, 1, all, statistics, error));
  ASSERT_TRUE(readPointsSubsampled(path("sphere.pcd"), 1000, 1, first, statistics, error));
  ASSERT_TRUE(readPointsSubsampled(path("sphere.pcd"), 1000, 1, again, statistics, error));
  ASSERT_TRUE(readPointsSubsampled(path("sphere.pcd"), 1000, 2, other, statistics, error));
  ASSERT_EQ(first.size(), 1000u);
  ASSERT_EQ(other.size(), 1000u);
  EXPECT_EQ(statistics.points, 20000u);
  EXPECT_EQ(statistics.finite_points, 20000u);
  const auto input = asSet(all);
  const auto kept = asSet(first);
  EXPECT_EQ(kept.size(), 1000u); // no point twice
  for (const auto& p : kept)
    EXPECT_TRUE(input.count(p)) << "a kept point is not in the input";
  EXPECT_TRUE(first == again);
  std::size_t shared = 0;
  for (const auto& p : asSet(other))
    shared += kept.count(p);
  EXPECT_LT(shared, 200u); // two uniform 5 % subsets share about 50 points
}

/** The farthest any input point lies from its nearest kept point. */
double
largestGap(const Points& input, const Points& kept)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>(xyzCloud(kept)));
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  pcl::Indices index(1);
  std::vector<float> distance(1);
  double gap = 0.0;
  for (const Eigen::Vector3d& p : input) {
    tree.nearestKSearch(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                      static_cast<float>(p.z())),
                        1, index, distance);
    gap = std::max(gap, std::sqrt(static_cast<double>(distance[0])));
  }
  return gap;
}

/** The subsample covers the surface as well as uniform random subsets drawn another way,
 * also of a file in scan order (sorted by height), where keeping a prefix would leave most
 * of the surface bare. */
TEST_F(PointStream, SubsampleKeepsTheSurfacesCoverage)
{
  Points sphere = sampleSphere(40000, 1.0, {0, 0, 0}, 11);
  std::sort(sphere.begin(), sphere.end(),
            [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.z() < b.z(); });
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("sorted.pcd"), xyzCloud(sphere)), 0);
  constexpr std::size_t kKept = 2000;
  double reference = 0.0;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    Points shuffled = sphere;
    std::mt19937 engine(seed);
    std::shuffle(shuffled.begin(), shuffled.end(), engine);
    shuffled.resize(kKept);
    reference += largestGap(sphere, shuffled) / 4.0;
  }
  // Uniform points on the unit sphere leave a largest gap of about
  // sqrt(4 log(k) / k) = 0.12 for k = 2000.
  EXPECT_GT(reference, 0.06);
  EXPECT_LT(reference, 0.2);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Points kept;
    PointFileStatistics statistics;
    std::string error;
    ASSERT_TRUE(readPointsSubsampled(path("sorted.pcd"), kKept, seed, kept, statistics, error));
    const double gap = largestGap(sphere, kept);
    EXPECT_LT(gap, 1.5 * reference) << "seed " << seed;
    EXPECT_GT(gap, 0.6 * reference) << "seed " << seed;
  }
  const Points prefix(sphere.begin(), sphere.begin() + kKept);
  EXPECT_GT(largestGap(sphere, prefix), 10.0 * reference);
}

TEST_F(PointStream, ProgressReachesOneAndCancelStops)
{
  const Points sphere = sampleSphere(300000, 1.0, {0, 0, 0}, 2);
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("big.pcd"), xyzCloud(sphere)), 0);
  writeTextCloud(path("big.xyz"), Points(sphere.begin(), sphere.begin() + 150000), "\n");
  for (const char* name : {"big.pcd", "big.xyz"}) {
    std::vector<double> fractions;
    Points points;
    PointFileStatistics statistics;
    std::string error;
    ASSERT_TRUE(readPointsSubsampled(path(name), 1000, 1, points, statistics, error,
                                     [&fractions](double f) {
                                       fractions.push_back(f);
                                       return true;
                                     }))
        << error;
    ASSERT_GT(fractions.size(), 2u) << name;
    EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end())) << name;
    EXPECT_EQ(fractions.back(), 1.0) << name;
    EXPECT_LT(fractions.front(), 0.5) << name;

    std::size_t calls = 0;
    EXPECT_FALSE(readPointsSubsampled(path(name), 1000, 1, points, statistics, error,
                                      [&calls](double) { return ++calls < 2; }));
    EXPECT_EQ(calls, 2u) << name;
    EXPECT_NE(error.find("cancelled"), std::string::npos) << error;
    EXPECT_LT(statistics.points, sphere.size()) << name;
  }
}

TEST(SampleBudget, AutomaticBudgetFollowsTheVertexTargetAndTheMemory)
{
  Parameters parameters;
  parameters.target_vertices = 100000;
  const std::uint64_t cap = physicalMemoryBytes() / 2 / 256;
  EXPECT_EQ(sampleBudget(parameters, 1000),
            std::min<std::uint64_t>(std::max<std::uint64_t>(samplesPerVertexBudget() * 100000,
                                                            kMinSampleBudget),
                                    cap));
  parameters.target_vertices = 1000;
  EXPECT_EQ(sampleBudget(parameters, 1000), std::min<std::uint64_t>(kMinSampleBudget, cap));
  parameters.max_samples = 5000;
  EXPECT_EQ(sampleBudget(parameters, 1000), 5000u);
  parameters.max_samples = 3;
  EXPECT_FALSE(parameters.validate().empty());
}

TEST(SampleBudget, SmartGrowingCellsReducesALargerCloudButNotADepthImage)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(
      new pcl::PointCloud<pcl::PointXYZ>(xyzCloud(sampleSphere(6000, 1.0, {0, 0, 0}, 4))));
  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  sgc.setInputCloud(cloud);
  sgc.setTargetVertices(200);
  sgc.setMaxSamples(1500);
  EXPECT_EQ(sgc.getMaxSamples(), 1500u);
  pcl::PolygonMesh mesh;
  sgc.reconstruct(mesh);
  ASSERT_FALSE(mesh.polygons.empty());
  EXPECT_EQ(sgc.getStatistics().input_samples, 6000u);
  EXPECT_EQ(sgc.getStatistics().samples, 1500u);

  sgc.setMaxSamples(0);
  sgc.reconstruct(mesh);
  EXPECT_EQ(sgc.getStatistics().samples, 6000u);

  // An organized cloud (here not a pinhole image, meshed as an unorganized one) keeps
  // every point.
  pcl::PointCloud<pcl::PointXYZ>::Ptr grid(new pcl::PointCloud<pcl::PointXYZ>(*cloud));
  grid->width = 60;
  grid->height = 100;
  sgc.setInputCloud(grid);
  sgc.setMaxSamples(1500);
  sgc.reconstruct(mesh);
  EXPECT_NE(sgc.getStatistics().samples, 1500u);
}

/** The class keeps of a cloud in memory what the reader keeps of the same cloud in a file:
 * training on the reader's points gives the same mesh. */
TEST_F(PointStream, ClassAndReaderKeepTheSameSubsample)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(
      new pcl::PointCloud<pcl::PointXYZ>(xyzCloud(sampleSphere(4000, 1.0, {0, 0, 0}, 9))));
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("sphere.pcd"), *cloud), 0);
  Points kept;
  PointFileStatistics statistics;
  std::string error;
  ASSERT_TRUE(readPointsSubsampled(path("sphere.pcd"), 1200, 3, kept, statistics, error));
  pcl::PointCloud<pcl::PointXYZ>::Ptr streamed(new pcl::PointCloud<pcl::PointXYZ>(xyzCloud(kept)));

  pcl::SmartGrowingCells<pcl::PointXYZ> in_memory, from_file;
  for (auto* sgc : {&in_memory, &from_file}) {
    sgc->setTargetVertices(150);
    sgc->setSeed(3);
    sgc->setNumberOfThreads(1);
  }
  in_memory.setInputCloud(cloud);
  in_memory.setMaxSamples(1200);
  from_file.setInputCloud(streamed);
  pcl::PolygonMesh a, b;
  in_memory.reconstruct(a);
  from_file.reconstruct(b);
  ASSERT_FALSE(a.polygons.empty());
  EXPECT_EQ(in_memory.getStatistics().samples, 1200u);
  EXPECT_EQ(from_file.getStatistics().samples, 1200u);
  EXPECT_EQ(a.cloud.data, b.cloud.data);
}

TEST_F(PointStream, CloudSubsampleKeepsEveryFieldOfTheKeptPoints)
{
  // The intensity is the point's index in the file: each kept record must be
  // the whole record of one point, the same points readPointsSubsampled() keeps.
  const pcl::PointCloud<pcl::PointXYZI> original = testCloud();
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("binary.pcd"), original), 0);
  ASSERT_EQ(pcl::io::savePCDFileASCII(path("ascii.pcd"), original), 0);
  ASSERT_EQ(pcl::io::savePLYFile(path("binary.ply"), original, true), 0);
  const std::vector<std::pair<std::string, bool>> files{
      {"binary.pcd", true}, {"ascii.pcd", false}, {"binary.ply", false}};
  for (const auto& [name, streamed] : files) {
    for (const std::uint64_t budget : {50u, 0u}) {
      SCOPED_TRACE(name + " " + std::to_string(budget));
      pcl::PCLPointCloud2 blob;
      PointFileStatistics statistics;
      std::string error;
      ASSERT_TRUE(readCloudSubsampled(path(name), budget, 5, blob, statistics, error)) << error;
      EXPECT_EQ(statistics.streamed, streamed);
      EXPECT_EQ(statistics.points, 200u);
      EXPECT_EQ(statistics.finite_points, 198u);
      Points expected;
      PointFileStatistics ignored;
      ASSERT_TRUE(readPointsSubsampled(path(name), budget, 5, expected, ignored, error));
      pcl::PointCloud<pcl::PointXYZI> kept;
      pcl::fromPCLPointCloud2(blob, kept);
      ASSERT_EQ(kept.size(), budget == 0 ? 198u : budget);
      ASSERT_EQ(kept.size(), expected.size());
      for (std::size_t i = 0; i < kept.size(); ++i) {
        EXPECT_TRUE(kept[i].getVector3fMap().cast<double>() == expected[i]) << i;
        const auto index = static_cast<std::size_t>(kept[i].intensity);
        ASSERT_LT(index, original.size());
        EXPECT_LT((kept[i].getVector3fMap() - original[index].getVector3fMap()).norm(), 1e-5f);
      }
    }
  }
}

} // namespace
} // namespace test
} // namespace sgc
} // namespace pcl
