/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/point_io.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/conversions.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include "procedural_shapes.h"
#include "scratch_directory.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>

namespace pcl {
namespace sgc {
namespace test {
namespace {

namespace fs = std::filesystem;

class PointIo : public ScratchDirectoryTest {};

pcl::PointCloud<pcl::PointXYZ>
floatCloud(const Points& points)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (const Eigen::Vector3d& p : points)
    cloud.push_back(pcl::PointXYZ(
        static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  return cloud;
}

void
expectSamePoints(const pcl::PointCloud<pcl::PointXYZ>& expected, const Points& actual, double tol)
{
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i)
    EXPECT_LT((actual[i] - expected[i].getVector3fMap().cast<double>()).norm(), tol) << i;
}

/** Every corner of every triangle sits at the same position in both meshes. */
void
expectSameTriangles(const TriangleMesh& expected, const TriangleMesh& actual)
{
  ASSERT_EQ(actual.triangles.size(), expected.triangles.size());
  for (std::size_t t = 0; t < actual.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      EXPECT_LT(
          (actual.vertices[actual.triangles[t][k]] - expected.vertices[expected.triangles[t][k]])
              .norm(),
          1e-6);
}

// ---------------------------------------------------------------------------
// Point clouds.

TEST_F(PointIo, PcdRoundTripsInEveryEncoding)
{
  const auto cloud = floatCloud(sampleSphere(200, 1.5, {1, 2, 3}, 1));
  ASSERT_EQ(pcl::io::savePCDFileASCII(path("a.pcd"), cloud), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("b.pcd"), cloud), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(path("c.PCD"), cloud), 0);
  for (const char* name : {"a.pcd", "b.pcd", "c.PCD"}) {
    Points points;
    std::string error;
    ASSERT_TRUE(loadPoints(path(name), points, error)) << error;
    expectSamePoints(cloud, points, 1e-6);
    pcl::PCLPointCloud2 blob;
    ASSERT_TRUE(loadPointCloud(path(name), blob, error)) << error;
    EXPECT_EQ(blob.width * blob.height, 200u);
  }
}

TEST_F(PointIo, NonFinitePointsAreSkipped)
{
  auto cloud = floatCloud(sampleSphere(10, 1.0, {0, 0, 0}, 2));
  cloud[3].x = std::numeric_limits<float>::quiet_NaN();
  cloud[7].z = std::numeric_limits<float>::infinity();
  cloud.is_dense = false;
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("nan.pcd"), cloud), 0);
  Points points;
  std::string error;
  ASSERT_TRUE(loadPoints(path("nan.pcd"), points, error)) << error;
  EXPECT_EQ(points.size(), 8u);
}

TEST_F(PointIo, PlyRoundTripsAsciiAndBinary)
{
  const auto cloud = floatCloud(sampleTorus(150, 1.0, 0.3, 3));
  ASSERT_EQ(pcl::io::savePLYFileASCII(path("a.ply"), cloud), 0);
  ASSERT_EQ(pcl::io::savePLYFileBinary(path("b.ply"), cloud), 0);
  for (const char* name : {"a.ply", "b.ply"}) {
    Points points;
    std::string error;
    ASSERT_TRUE(loadPoints(path(name), points, error)) << error;
    expectSamePoints(cloud, points, 1e-5);
  }
}

TEST_F(PointIo, MeshPlyLoadsItsVertices)
{
  const TriangleMesh mesh = icosphere(1);
  ASSERT_EQ(pcl::io::savePLYFile(path("mesh.ply"), toPolygonMesh(mesh)), 0);
  Points points;
  std::string error;
  ASSERT_TRUE(loadPoints(path("mesh.ply"), points, error)) << error;
  ASSERT_EQ(points.size(), mesh.vertices.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    EXPECT_LT((points[i] - mesh.vertices[i]).norm(), 1e-4);
}

TEST_F(PointIo, StanfordStylePlyWithExtraPropertiesAndFaces)
{
  writeText("bunny.ply",
            "ply\nformat ascii 1.0\ncomment zipper output\nelement vertex 4\n"
            "property float x\nproperty float y\nproperty float z\n"
            "property float confidence\nproperty float intensity\n"
            "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
            "0 0 0 1 0.5\n1 0 0 1 0.5\n1 1 0 1 0.5\n0 1 0 1 0.5\n"
            "3 0 1 2\n3 0 2 3\n");
  Points points;
  std::string error;
  ASSERT_TRUE(loadPoints(path("bunny.ply"), points, error)) << error;
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[2], Eigen::Vector3d(1, 1, 0));
  pcl::PolygonMesh polygon_mesh;
  ASSERT_TRUE(loadPolygonMesh(path("bunny.ply"), polygon_mesh, error)) << error;
  TriangleMesh mesh;
  ASSERT_TRUE(toTriangleMesh(polygon_mesh, mesh, error)) << error;
  EXPECT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(computeTopology(mesh).boundary_loops, 1u);
}

TEST_F(PointIo, XyzTextWithCommentsCommasAndExtraColumns)
{
  writeText("p.xyz", "# header comment\n\n1 2 3\n4,5,6\n  7\t8\t9 255 extra\r\n# end\n");
  Points points;
  std::string error;
  ASSERT_TRUE(loadPoints(path("p.xyz"), points, error)) << error;
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[0], Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(points[1], Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(points[2], Eigen::Vector3d(7, 8, 9));
  writeText("p.TXT", "0.1 0.2 0.3\n");
  pcl::PCLPointCloud2 cloud;
  ASSERT_TRUE(loadPointCloud(path("p.TXT"), cloud, error)) << error;
  EXPECT_EQ(cloud.width * cloud.height, 1u);
}

TEST_F(PointIo, XyzKeepsDoublePrecision)
{
  writeText("p.xyz", "1000000.123456789 -2.000000000001 3\n");
  Points points;
  std::string error;
  ASSERT_TRUE(loadPoints(path("p.xyz"), points, error)) << error;
  ASSERT_EQ(points.size(), 1u);
  EXPECT_DOUBLE_EQ(points[0].x(), 1000000.123456789);
  EXPECT_DOUBLE_EQ(points[0].y(), -2.000000000001);
}

TEST_F(PointIo, EveryScalarTypeOfCoordinatesLoadsInFullPrecision)
{
  // Open3D's default PLY (double), a double PCD, integer PCD and PLY coordinates.
  writeText("d.pcd",
            "VERSION 0.7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\n"
            "HEIGHT 1\nPOINTS 2\nDATA ascii\n10000000.125 4200000.0625 -1e-300\n1 2 3\n");
  writeText("i.pcd",
            "VERSION 0.7\nFIELDS x y z\nSIZE 4 2 1\nTYPE I U I\nCOUNT 1 1 1\nWIDTH 2\n"
            "HEIGHT 1\nPOINTS 2\nDATA ascii\n-2000000000 65535 -128\n1 2 3\n");
  writeText("d.ply",
            "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
            "property double z\nend_header\n10000000.125 4200000.0625 -1e-300\n1 2 3\n");
  writeText("u.ply",
            "ply\nformat ascii 1.0\nelement vertex 2\nproperty int x\nproperty uchar y\n"
            "property short z\nend_header\n-2000000000 255 -32768\n1 2 3\n");
  const Eigen::Vector3d fine(10000000.125, 4200000.0625, -1e-300);
  const struct {
    const char* name;
    Eigen::Vector3d first;
  } cases[] = {{"d.pcd", fine},
               {"d.ply", fine},
               {"i.pcd", {-2000000000.0, 65535.0, -128.0}},
               {"u.ply", {-2000000000.0, 255.0, -32768.0}}};
  for (const auto& c : cases) {
    Points points;
    std::string error;
    ASSERT_TRUE(loadPoints(path(c.name), points, error)) << c.name << ": " << error;
    ASSERT_EQ(points.size(), 2u) << c.name;
    EXPECT_EQ(points[0], c.first) << c.name;
    EXPECT_EQ(points[1], Eigen::Vector3d(1, 2, 3)) << c.name;
    pcl::PCLPointCloud2 cloud;
    ASSERT_TRUE(loadPointCloud(path(c.name), cloud, error)) << c.name << ": " << error;
    ASSERT_TRUE(getPoints(cloud, points)) << c.name;
    EXPECT_EQ(points[0], c.first) << c.name;
  }
}

TEST_F(PointIo, CoordinatesMustBeSingleUniqueFields)
{
  const std::string head = "VERSION 0.7\n";
  const std::string tail = "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n";
  writeText("count3.pcd",
            head + "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 3 1 1\n" + tail + "1 2 3 4 5\n");
  writeText("xxx.pcd", head + "FIELDS x x x\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n" + tail +
                           "1 2 3\n");
  writeText("noz.pcd", head + "FIELDS x y w\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n" + tail +
                           "1 2 3\n");
  const struct {
    const char* name;
    const char* message;
  } cases[] = {{"count3.pcd", "field 'x' has COUNT 3"},
               {"xxx.pcd", "field 'x' appears twice"},
               {"noz.pcd", "no field 'z'"}};
  for (const auto& c : cases) {
    Points points;
    pcl::PCLPointCloud2 cloud;
    std::string error;
    EXPECT_FALSE(loadPointCloud(path(c.name), cloud, error)) << c.name;
    EXPECT_NE(error.find(c.message), std::string::npos) << c.name << ": " << error;
    error.clear();
    EXPECT_FALSE(loadPoints(path(c.name), points, error)) << c.name;
    EXPECT_NE(error.find(c.message), std::string::npos) << c.name << ": " << error;
  }
}

TEST_F(PointIo, TextHeaderLinesAreSkipped)
{
  writeText("a.xyz", "x y z\n1 2 3\n4 5 6\n");
  writeText("b.txt", "//X,Y,Z,R,G,B\n1,2,3,4,5,6\n4,5,6,7,8,9\n");
  writeText("c.xyz", "# comment\n\nX Y Z Intensity\n1 2 3 9\n4 5 6 9\n");
  for (const char* name : {"a.xyz", "b.txt", "c.xyz"}) {
    Points points;
    std::string error;
    ASSERT_TRUE(loadPoints(path(name), points, error)) << name << ": " << error;
    ASSERT_EQ(points.size(), 2u) << name;
    EXPECT_EQ(points[1], Eigen::Vector3d(4, 5, 6)) << name;
  }
  // Only the first line can be a header.
  writeText("late.xyz", "1 2 3\nx y z\n");
  Points points;
  std::string error;
  EXPECT_FALSE(loadPoints(path("late.xyz"), points, error));
  EXPECT_NE(error.find("line 2"), std::string::npos) << error;
}

// A line of separators only (",,,") left the token list empty and was read at [0]
// (out of bounds; found in review). It counts as blank.
TEST_F(PointIo, SeparatorOnlyLinesAreBlank)
{
  writeText("commas.xyz", "1 2 3\n,,,\n4 5 6\n , \n");
  Points points;
  std::string error;
  ASSERT_TRUE(loadPoints(path("commas.xyz"), points, error)) << error;
  EXPECT_EQ(points.size(), 2u);
}

TEST_F(PointIo, TextCloudsLoadAsDoublesWithPtsIntensityAndColour)
{
  writeText("scan.PTS", "2\n500000.125 4200000.5 10 -200 255 128 0\n1 2 3 7 0 0 255\n"
                        "1\n4 5 6 8 1 2 3\n");
  pcl::PCLPointCloud2 cloud;
  std::string error;
  ASSERT_TRUE(loadPointCloud(path("scan.PTS"), cloud, error)) << error;
  ASSERT_EQ(cloud.width * cloud.height, 3u);
  for (const pcl::PCLPointField& f : cloud.fields) {
    if (f.name == "x" || f.name == "y" || f.name == "z") {
      EXPECT_EQ(f.datatype, pcl::PCLPointField::FLOAT64) << f.name;
    }
  }
  Points points;
  ASSERT_TRUE(getPoints(cloud, points));
  EXPECT_EQ(points[0], Eigen::Vector3d(500000.125, 4200000.5, 10));
  std::vector<double> intensity, rgb;
  ASSERT_TRUE(getFieldValues(cloud, "intensity", intensity));
  EXPECT_EQ(intensity, (std::vector<double>{-200, 7, 8}));
  pcl::PointCloud<pcl::PointXYZRGB> typed;
  pcl::fromPCLPointCloud2(cloud, typed);
  ASSERT_EQ(typed.size(), 3u);
  EXPECT_EQ(int{typed[0].r}, 255);
  EXPECT_EQ(int{typed[0].g}, 128);
  EXPECT_EQ(int{typed[1].b}, 255);
  EXPECT_EQ(int{typed[2].g}, 2);

  writeText("xyzi.pts", "1 2 3 4\n5 6 7 8\n");
  ASSERT_TRUE(loadPointCloud(path("xyzi.pts"), cloud, error)) << error;
  EXPECT_TRUE(getFieldValues(cloud, "intensity", intensity));
  EXPECT_FALSE(getFieldValues(cloud, "rgb", rgb));

  writeText("ragged.pts", "2\n1 2 3 4\n5 6 7\n");
  EXPECT_FALSE(loadPointCloud(path("ragged.pts"), cloud, error));
  EXPECT_NE(error.find("line 3"), std::string::npos) << error;
  writeText("five.pts", "1 2 3 4 5\n");
  EXPECT_FALSE(loadPoints(path("five.pts"), points, error));
  EXPECT_NE(error.find("line 1"), std::string::npos) << error;
}

TEST_F(PointIo, FieldValuesOfAnyType)
{
  writeText("u.pcd",
            "VERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 1\nTYPE F F F U\nCOUNT 1 1 1 1\n"
            "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3 200\n4 5 6 17\n");
  pcl::PCLPointCloud2 cloud;
  std::string error;
  ASSERT_TRUE(loadPointCloud(path("u.pcd"), cloud, error)) << error;
  std::vector<double> values;
  ASSERT_TRUE(getFieldValues(cloud, "intensity", values));
  EXPECT_EQ(values, (std::vector<double>{200, 17}));
  EXPECT_FALSE(getFieldValues(cloud, "rgb", values));
}

TEST_F(PointIo, FailureCases)
{
  writeText("empty.pcd", "");
  writeText("empty.xyz", "");
  writeText("garbage.xyz", "1 2 3\n# ok\n4 5 x\n7 8 9\n");
  writeText("short.xyz", "1 2 3\n4 5\n");
  writeText("comments.xyz", "# nothing\n\n");
  writeText("cloud.foo", "1 2 3\n");
  writeText("garbage.pts", "12\n1 2 x\n");
  const struct {
    const char* name;
    const char* message;
  } cases[] = {
      {"missing.pcd", "no such file"},
      {"empty.pcd", "empty"},
      {"empty.xyz", "empty"},
      {"garbage.xyz", "line 3"},
      {"short.xyz", "line 2"},
      {"comments.xyz", "no points"},
      {"cloud.foo", "unknown"},
      {"garbage.pts", "line 2"},
  };
  for (const auto& c : cases) {
    Points points;
    pcl::PCLPointCloud2 cloud;
    std::string error;
    EXPECT_FALSE(loadPoints(path(c.name), points, error)) << c.name;
    EXPECT_NE(error.find(c.message), std::string::npos) << c.name << ": " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    error.clear();
    EXPECT_FALSE(loadPointCloud(path(c.name), cloud, error)) << c.name;
    EXPECT_NE(error.find(c.message), std::string::npos) << c.name << ": " << error;
  }
}

TEST_F(PointIo, TruncatedBinaryPcdIsRejected)
{
  const auto cloud = floatCloud(sampleSphere(1000, 1.0, {0, 0, 0}, 4));
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("cut.pcd"), cloud), 0);
  fs::resize_file(path("cut.pcd"), fs::file_size(path("cut.pcd")) - 6000);
  Points points;
  std::string error;
  EXPECT_FALSE(loadPoints(path("cut.pcd"), points, error));
  EXPECT_NE(error.find("promises 1000 points"), std::string::npos) << error;
}

TEST_F(PointIo, TruncatedCompressedPcdIsRejected)
{
  const auto cloud = floatCloud(sampleSphere(1000, 1.0, {0, 0, 0}, 5));
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(path("cut.pcd"), cloud), 0);
  fs::resize_file(path("cut.pcd"), fs::file_size(path("cut.pcd")) - 100);
  Points points;
  std::string error;
  EXPECT_FALSE(loadPoints(path("cut.pcd"), points, error));
  EXPECT_FALSE(error.empty());
}

TEST_F(PointIo, AsciiPcdWithMissingLinesIsRejected)
{
  writeText("short.pcd",
            "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
            "COUNT 1 1 1\nWIDTH 5\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 5\n"
            "DATA ascii\n1 2 3\n4 5 6\n");
  Points points;
  std::string error;
  EXPECT_FALSE(loadPoints(path("short.pcd"), points, error));
  EXPECT_FALSE(error.empty());
}

// ---------------------------------------------------------------------------
// Meshes.

TEST_F(PointIo, MeshRoundTripsInEveryFormat)
{
  const TriangleMesh mesh = icosphere(2);
  for (const char* name : {"m.ply", "m.vtk", "m.obj", "m.stl"}) {
    std::string error;
    ASSERT_TRUE(savePolygonMesh(path(name), toPolygonMesh(mesh), error)) << name << ": " << error;
    const bool vtk_reader = std::string(name) == "m.vtk" || std::string(name) == "m.stl";
    if (vtk_reader && !kVtkReadersUsable) {
      EXPECT_GT(fs::file_size(path(name)), 0u) << name;
      continue;
    }
    TriangleMesh back;
    ASSERT_TRUE(loadTriangleMesh(path(name), back, error)) << name << ": " << error;
    expectSameTriangles(mesh, back);
    const TopologyReport t = computeTopology(back);
    EXPECT_TRUE(t.oriented) << name;
    if (std::string(name) != "m.stl") { // STL stores triangle soup
      EXPECT_EQ(back.vertices.size(), mesh.vertices.size()) << name;
      EXPECT_EQ(t.euler_characteristic, 2) << name;
    }
  }
  EXPECT_EQ(entryCount(), 4u); // no temporary file left behind
}

TEST_F(PointIo, MeshHeadersAreCheckedBeforeTheReaders)
{
  const pcl::PolygonMesh mesh = toPolygonMesh(icosphere(1));
  std::string error;
  ASSERT_TRUE(savePolygonMesh(path("m.stl"), mesh, error)) << error;
  ASSERT_TRUE(savePolygonMesh(path("m.ply"), mesh, error)) << error;
  const auto readBytes = [&](const std::string& name) {
    std::ifstream in(path(name), std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  // A binary STL that ends three triangles in, a PLY that ends 10 bytes after its header,
  // and a file that is not PLY at all.
  writeText("short.stl", readBytes("m.stl").substr(0, 84 + 50 * 3));
  const std::string ply = readBytes("m.ply");
  const std::size_t body = ply.find("end_header\n") + std::string("end_header\n").size();
  writeText("short.ply", ply.substr(0, body + 10));
  writeText("not_ply.ply", "garbage\n");
  for (const char* name : {"short.stl", "short.ply", "not_ply.ply"}) {
    pcl::PolygonMesh back;
    EXPECT_FALSE(loadPolygonMesh(path(name), back, error)) << name;
    EXPECT_EQ(error.rfind(path(name) + ": ", 0), 0u) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

TEST(PointIoNames, LowerCaseExtension)
{
  EXPECT_EQ(lowerCaseExtension("dir/Mesh.PLY"), ".ply");
  EXPECT_EQ(lowerCaseExtension("cloud.xyz"), ".xyz");
  EXPECT_EQ(lowerCaseExtension("dir.d/mesh"), "");
  EXPECT_EQ(lowerCaseExtension("dir/.ply"), ""); // a hidden file's name, no extension
}

TEST_F(PointIo, SaveFailuresLeaveNothingBehind)
{
  const pcl::PolygonMesh mesh = toPolygonMesh(icosphere(1));
  writeText("plain_file", "x");
  const std::string cases[] = {path("m.xyz"),
                               path("m"),
                               path("missing_dir/m.ply"),
                               path("plain_file/m.ply"),
                               dir_.string() + "/"};
  for (const std::string& target : cases) {
    std::string error;
    EXPECT_FALSE(savePolygonMesh(target, mesh, error)) << target;
    EXPECT_FALSE(error.empty()) << target;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
  EXPECT_EQ(entryCount(), 1u); // only plain_file
}

TEST_F(PointIo, SaveIntoReadOnlyDirectoryFails)
{
  const fs::path locked = dir_ / "locked";
  fs::create_directory(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  if (std::ofstream((locked / "probe").string())) {
    fs::remove(locked / "probe");
    GTEST_SKIP() << "running with privileges that ignore directory permissions";
  }
  std::string error;
  EXPECT_FALSE(savePolygonMesh((locked / "m.ply").string(), toPolygonMesh(icosphere(1)), error));
  EXPECT_FALSE(error.empty());
  EXPECT_TRUE(fs::is_empty(locked));
}

TEST_F(PointIo, FailedSaveKeepsTheExistingFile)
{
  writeText("m.ply", "previous content");
  std::string error;
  EXPECT_FALSE(savePolygonMesh(path("m.ply"), pcl::PolygonMesh(), error));
  std::ifstream in(path("m.ply"));
  std::stringstream content;
  content << in.rdbuf();
  EXPECT_EQ(content.str(), "previous content");
  EXPECT_EQ(entryCount(), 1u);
}

TEST_F(PointIo, LoadMeshFailures)
{
  writeText("empty.ply", "");
  writeText("m.xyz", "1 2 3\n");
  writeText("junk.ply", "this is not a ply file\n");
  for (const char* name : {"missing.ply", "empty.ply", "m.xyz", "junk.ply"}) {
    pcl::PolygonMesh mesh;
    std::string error;
    EXPECT_FALSE(loadPolygonMesh(path(name), mesh, error)) << name;
    EXPECT_FALSE(error.empty()) << name;
    TriangleMesh triangles;
    std::string triangles_error;
    EXPECT_FALSE(loadTriangleMesh(path(name), triangles, triangles_error)) << name;
    EXPECT_FALSE(triangles_error.empty()) << name;
  }
}

TEST(PolygonMeshConversion, FanTriangulationAndIndexChecks)
{
  TriangleMesh square;
  square.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  pcl::PolygonMesh polygon_mesh = toPolygonMesh(square);
  pcl::Vertices quad;
  quad.vertices = {0, 1, 2, 3};
  polygon_mesh.polygons.push_back(quad);
  TriangleMesh mesh;
  std::string error;
  ASSERT_TRUE(toTriangleMesh(polygon_mesh, mesh, error)) << error;
  ASSERT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(mesh.triangles[1], (Triangle{0, 2, 3}));
  EXPECT_TRUE(mesh.normals.empty());

  polygon_mesh.polygons[0].vertices[2] = 4;
  EXPECT_FALSE(toTriangleMesh(polygon_mesh, mesh, error));
  EXPECT_NE(error.find("out of range"), std::string::npos) << error;
}

TEST(PolygonMeshConversion, NormalsAreCarriedWhenPresent)
{
  const TriangleMesh with_normals = icosphere(0);
  const pcl::PolygonMesh polygon_mesh = toPolygonMesh(with_normals);
  ASSERT_EQ(polygon_mesh.cloud.fields.size(), 6u);
  EXPECT_EQ(polygon_mesh.cloud.fields[3].name, "normal_x");
  TriangleMesh back;
  std::string error;
  ASSERT_TRUE(toTriangleMesh(polygon_mesh, back, error)) << error;
  ASSERT_EQ(back.normals.size(), with_normals.normals.size());
  for (std::size_t i = 0; i < back.normals.size(); ++i)
    EXPECT_LT((back.normals[i] - with_normals.normals[i]).norm(), 1e-6);

  TriangleMesh without = with_normals;
  without.normals.clear();
  EXPECT_EQ(toPolygonMesh(without).cloud.fields.size(), 3u);
}

} // namespace
} // namespace test
} // namespace sgc
} // namespace pcl
