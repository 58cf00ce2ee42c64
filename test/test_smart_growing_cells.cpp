/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Tests of the pcl::SmartGrowingCells facade: both reconstruct() overloads,
// output fields, point types, indices, non-finite input, failures, cancel.
#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/point_io.h>
#include <pcl_sgc/smart_growing_cells.h>
#include <pcl/conversions.h>
#include <pcl/search/kdtree.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include "procedural_shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

using pcl::sgc::test::sampleSphere;

constexpr std::size_t kSamples = 2000;
constexpr std::uint32_t kTarget = 500;

template <typename PointT>
typename pcl::PointCloud<PointT>::Ptr
sphereCloud(std::size_t n = kSamples, std::uint64_t seed = 7)
{
  typename pcl::PointCloud<PointT>::Ptr cloud(new pcl::PointCloud<PointT>);
  for (const Eigen::Vector3d& p : sampleSphere(n, 1.0, Eigen::Vector3d::Zero(), seed)) {
    PointT q;
    q.x = static_cast<float>(p.x());
    q.y = static_cast<float>(p.y());
    q.z = static_cast<float>(p.z());
    cloud->push_back(q);
  }
  return cloud;
}

const pcl::PCLPointField*
findField(const pcl::PCLPointCloud2& cloud, const std::string& name)
{
  for (const auto& f : cloud.fields)
    if (f.name == name)
      return &f;
  return nullptr;
}

/** The 4-byte field `name` of every point, as raw bits (memcpy into T). */
template <typename T>
std::vector<T>
fieldValues(const pcl::PCLPointCloud2& cloud, const std::string& name)
{
  static_assert(sizeof(T) == 4, "4-byte fields only");
  const pcl::PCLPointField* f = findField(cloud, name);
  std::vector<T> values;
  if (!f)
    return values;
  const std::size_t n = static_cast<std::size_t>(cloud.width) * cloud.height;
  values.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    std::memcpy(&values[i], cloud.data.data() + i * cloud.point_step + f->offset, 4);
  return values;
}

pcl::sgc::Points
vertexPositions(const pcl::PCLPointCloud2& cloud)
{
  const auto x = fieldValues<float>(cloud, "x");
  const auto y = fieldValues<float>(cloud, "y");
  const auto z = fieldValues<float>(cloud, "z");
  pcl::sgc::Points points;
  for (std::size_t i = 0; i < x.size(); ++i)
    points.emplace_back(x[i], y[i], z[i]);
  return points;
}

pcl::sgc::TriangleMesh
toMesh(const pcl::PolygonMesh& mesh)
{
  pcl::sgc::TriangleMesh out;
  std::string error;
  EXPECT_TRUE(pcl::sgc::toTriangleMesh(mesh, out, error)) << error;
  return out;
}

template <typename PointT>
void
configure(pcl::SmartGrowingCells<PointT>& sgc)
{
  sgc.setTargetVertices(kTarget);
  sgc.setSeed(3);
}

void
expectEmpty(const pcl::PolygonMesh& mesh)
{
  EXPECT_TRUE(mesh.polygons.empty());
  EXPECT_EQ(static_cast<std::size_t>(mesh.cloud.width) * mesh.cloud.height, 0u);
  EXPECT_TRUE(mesh.cloud.data.empty());
}

/** Every polygon a triangle with in-range, pairwise distinct indices. */
void
expectValidFaces(const std::vector<pcl::Vertices>& polygons, std::size_t n)
{
  for (const auto& p : polygons) {
    ASSERT_EQ(p.vertices.size(), 3u);
    for (const auto i : p.vertices) {
      ASSERT_GE(i, 0);
      ASSERT_LT(static_cast<std::size_t>(i), n);
    }
    EXPECT_NE(p.vertices[0], p.vertices[1]);
    EXPECT_NE(p.vertices[1], p.vertices[2]);
    EXPECT_NE(p.vertices[0], p.vertices[2]);
  }
}

} // namespace

TEST(SmartGrowingCells, ClassNameAndDefaults)
{
  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  EXPECT_EQ(sgc.getClassName(), "SmartGrowingCells");
  const pcl::sgc::Parameters defaults;
  EXPECT_EQ(sgc.getTargetVertices(), defaults.target_vertices);
  EXPECT_EQ(sgc.getEpsilonWinner(), defaults.epsilon_winner);
  EXPECT_EQ(sgc.getSeed(), defaults.seed);
}

TEST(SmartGrowingCells, SettersAndGettersRoundTrip)
{
  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  sgc.setTargetVertices(1234);
  sgc.setTargetError(0.01);
  sgc.setEpsilonWinner(0.2);
  sgc.setEpsilonNeighbour(0.05);
  sgc.setStepsPerSplit(50);
  sgc.setSplitsPerCollapse(7);
  sgc.setMinResource(0.25);
  sgc.setCounterMemory(30.0);
  sgc.setSettleStepsPerVertex(10.0);
  sgc.setSettleSmoothing(0.1);
  sgc.setSettleDecay(0.5);
  sgc.setFlipInterval(2);
  sgc.setFitIterations(3);
  sgc.setSeed(99);
  sgc.setInitialSurface(pcl::sgc::InitialSurface::sheet);
  sgc.setEqualizeDensity(false);
  sgc.setSharpFeatures(false);
  sgc.setFeatureAngle(50.0);
  EXPECT_EQ(sgc.getTargetVertices(), 1234u);
  EXPECT_EQ(sgc.getTargetError(), 0.01);
  EXPECT_EQ(sgc.getEpsilonWinner(), 0.2);
  EXPECT_EQ(sgc.getEpsilonNeighbour(), 0.05);
  EXPECT_EQ(sgc.getStepsPerSplit(), 50u);
  EXPECT_EQ(sgc.getSplitsPerCollapse(), 7u);
  EXPECT_EQ(sgc.getMinResource(), 0.25);
  EXPECT_EQ(sgc.getCounterMemory(), 30.0);
  EXPECT_EQ(sgc.getSettleStepsPerVertex(), 10.0);
  EXPECT_EQ(sgc.getSettleSmoothing(), 0.1);
  EXPECT_EQ(sgc.getSettleDecay(), 0.5);
  EXPECT_EQ(sgc.getFlipInterval(), 2u);
  EXPECT_EQ(sgc.getFitIterations(), 3u);
  EXPECT_EQ(sgc.getSeed(), 99u);
  EXPECT_EQ(sgc.getInitialSurface(), pcl::sgc::InitialSurface::sheet);
  EXPECT_FALSE(sgc.getEqualizeDensity());
  EXPECT_FALSE(sgc.getSharpFeatures());
  EXPECT_EQ(sgc.getFeatureAngle(), 50.0);
  EXPECT_EQ(sgc.getParameters().steps_per_split, 50u);
  pcl::sgc::Parameters p;
  p.target_vertices = 77;
  sgc.setParameters(p);
  EXPECT_EQ(sgc.getTargetVertices(), 77u);
}

/** The default sphere cloud reconstructed by sgc with configure()'s parameters. */
pcl::PolygonMesh
sphereMesh(pcl::SmartGrowingCells<pcl::PointXYZ>& sgc)
{
  configure(sgc);
  sgc.setInputCloud(sphereCloud<pcl::PointXYZ>());
  pcl::PolygonMesh mesh;
  sgc.reconstruct(mesh);
  return mesh;
}

TEST(SmartGrowingCells, SpherePolygonMesh)
{
  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  const pcl::PolygonMesh mesh = sphereMesh(sgc);
  ASSERT_FALSE(mesh.polygons.empty());

  for (const char* name : {"x", "y", "z", "normal_x", "normal_y", "normal_z"}) {
    const pcl::PCLPointField* f = findField(mesh.cloud, name);
    ASSERT_NE(f, nullptr) << name;
    EXPECT_EQ(f->datatype, pcl::PCLPointField::FLOAT32);
  }
  EXPECT_EQ(findField(mesh.cloud, "rgb"), nullptr);
  EXPECT_EQ(mesh.cloud.height, 1u);
  EXPECT_EQ(mesh.cloud.data.size(),
            static_cast<std::size_t>(mesh.cloud.point_step) * mesh.cloud.width);
  // Roughly the target, and far from the input size (the cloud was replaced).
  EXPECT_GT(mesh.cloud.width, kTarget / 2);
  EXPECT_LT(mesh.cloud.width, 2 * kTarget);
  EXPECT_EQ(sgc.getStatistics().vertices, mesh.cloud.width);
  EXPECT_EQ(sgc.getStatistics().faces, mesh.polygons.size());

  const pcl::sgc::TriangleMesh tm = toMesh(mesh);
  ASSERT_EQ(tm.vertices.size(), mesh.cloud.width);
  const pcl::sgc::TopologyReport topo = pcl::sgc::computeTopology(tm);
  EXPECT_EQ(topo.components, 1u);
  EXPECT_EQ(topo.non_manifold_edges, 0u);
  EXPECT_EQ(topo.non_manifold_vertices, 0u);
  EXPECT_EQ(topo.boundary_loops, 0u);
  EXPECT_EQ(topo.euler_characteristic, 2);
  EXPECT_TRUE(topo.oriented);

  // Vertices on the sphere, unit normals pointing outwards.
  ASSERT_EQ(tm.normals.size(), tm.vertices.size());
  std::size_t outward = 0;
  for (std::size_t i = 0; i < tm.vertices.size(); ++i) {
    EXPECT_NEAR(tm.vertices[i].norm(), 1.0, 0.05);
    EXPECT_NEAR(tm.normals[i].norm(), 1.0, 1e-4);
    if (tm.normals[i].dot(tm.vertices[i].normalized()) > 0.8)
      ++outward;
  }
  EXPECT_GE(outward, tm.vertices.size() * 95 / 100);
  // The triangle mesh of the last run matches the output.
  EXPECT_EQ(sgc.getTriangleMesh().triangles.size(), mesh.polygons.size());
}

TEST(SmartGrowingCells, ReconstructWithoutInputGivesAnEmptyMesh)
{
  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  pcl::PolygonMesh mesh;
  sgc.reconstruct(mesh);
  expectEmpty(mesh);
  std::vector<pcl::Vertices> polygons;
  sgc.reconstruct(polygons);
  EXPECT_TRUE(polygons.empty());
}

// PCL objects live in containers and are handed around: the class moves,
// with its parameters and its trained network.
TEST(SmartGrowingCells, MovesWithItsParametersAndNetwork)
{
  static_assert(std::is_move_constructible<pcl::SmartGrowingCells<pcl::PointXYZ>>::value, "");
  static_assert(std::is_move_assignable<pcl::SmartGrowingCells<pcl::PointXYZ>>::value, "");
  const auto cloud = sphereCloud<pcl::PointXYZ>();
  std::vector<pcl::SmartGrowingCells<pcl::PointXYZ>> objects(1);
  configure(objects[0]);
  objects[0].setInputCloud(cloud);
  pcl::PolygonMesh first;
  objects[0].reconstruct(first);
  ASSERT_FALSE(first.polygons.empty());
  for (int i = 0; i < 8; ++i) // reallocations move the first object
    objects.emplace_back();
  EXPECT_EQ(objects[0].getTargetVertices(), kTarget);
  EXPECT_EQ(objects[0].getTriangleMesh().triangles.size(), first.polygons.size());
  pcl::SmartGrowingCells<pcl::PointXYZ> moved;
  moved = std::move(objects[0]);
  EXPECT_EQ(moved.getTargetVertices(), kTarget);
  pcl::PolygonMesh again;
  moved.reconstruct(again);
  EXPECT_FALSE(again.polygons.empty());
}

TEST(SmartGrowingCells, SphereInputIndexPolygons)
{
  const auto cloud = sphereCloud<pcl::PointXYZ>();
  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  configure(sgc);
  sgc.setInputCloud(cloud);
  std::vector<pcl::Vertices> polygons;
  sgc.reconstruct(polygons);
  ASSERT_FALSE(polygons.empty());
  expectValidFaces(polygons, cloud->size());
  // Snapping to the input may merge vertices, but most triangles survive.
  EXPECT_GT(polygons.size(), sgc.getStatistics().faces / 2);
  EXPECT_LE(polygons.size(), sgc.getStatistics().faces);
  std::set<std::array<pcl::index_t, 3>> unique;
  for (const auto& p : polygons) {
    std::array<pcl::index_t, 3> key{p.vertices[0], p.vertices[1], p.vertices[2]};
    std::sort(key.begin(), key.end());
    EXPECT_TRUE(unique.insert(key).second) << "duplicate triangle";
  }
}

TEST(SmartGrowingCells, ResetGivesTheSameMeshAgain)
{
  const auto cloud = sphereCloud<pcl::PointXYZ>();
  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  configure(sgc);
  sgc.setInputCloud(cloud);
  pcl::PolygonMesh first, second;
  sgc.reconstruct(first);
  sgc.reset();
  sgc.reconstruct(second);
  ASSERT_FALSE(first.polygons.empty());
  EXPECT_EQ(first.cloud.data, second.cloud.data);
  ASSERT_EQ(first.polygons.size(), second.polygons.size());
  for (std::size_t i = 0; i < first.polygons.size(); ++i)
    EXPECT_EQ(first.polygons[i].vertices, second.polygons[i].vertices);
}

TEST(SmartGrowingCells, ReconstructAgainGivesTheSameMesh)
{
  const auto cloud = sphereCloud<pcl::PointXYZ>();
  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  configure(sgc);
  sgc.setInputCloud(cloud);
  pcl::PolygonMesh first, second;
  sgc.reconstruct(first);
  sgc.reconstruct(second);
  ASSERT_FALSE(first.polygons.empty());
  EXPECT_EQ(first.cloud.data, second.cloud.data);
  ASSERT_EQ(first.polygons.size(), second.polygons.size());
}

// The PCL loop: one object, setInputCloud() and reconstruct() per cloud. A new cloud starts
// a new network, so a cloud moved by 10 comes out where it is, as a fresh object makes it.
TEST(SmartGrowingCells, ReusedOnANewCloudStartsANewNetwork)
{
  const auto cloud = sphereCloud<pcl::PointXYZ>();
  pcl::PointCloud<pcl::PointXYZ>::Ptr moved(new pcl::PointCloud<pcl::PointXYZ>(*cloud));
  for (auto& p : *moved)
    p.x += 10.0f;
  pcl::SmartGrowingCells<pcl::PointXYZ> reused;
  configure(reused);
  pcl::PolygonMesh first, second;
  reused.setInputCloud(cloud);
  reused.reconstruct(first);
  reused.setInputCloud(moved);
  reused.reconstruct(second);
  ASSERT_FALSE(second.polygons.empty());
  for (const Eigen::Vector3d& v : vertexPositions(second.cloud))
    ASSERT_NEAR((v - Eigen::Vector3d(10, 0, 0)).norm(), 1.0, 0.05) << "vertex of the old cloud";

  pcl::SmartGrowingCells<pcl::PointXYZ> fresh;
  configure(fresh);
  fresh.setInputCloud(moved);
  pcl::PolygonMesh expected;
  fresh.reconstruct(expected);
  EXPECT_EQ(second.cloud.data, expected.cloud.data);
}

TEST(SmartGrowingCells, IncrementalContinuesTheNetwork)
{
  const auto cloud = sphereCloud<pcl::PointXYZ>();
  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  configure(sgc);
  EXPECT_FALSE(sgc.getIncremental());
  sgc.setIncremental(true);
  sgc.setInputCloud(cloud);
  pcl::PolygonMesh first, second;
  sgc.reconstruct(first);
  const std::uint64_t first_steps = sgc.getStatistics().steps;
  sgc.reconstruct(second);
  ASSERT_FALSE(second.polygons.empty());
  // Already at its target, the network only settles again: far fewer steps than growing.
  EXPECT_LT(sgc.getStatistics().steps, first_steps / 2);
}

// PCL's PointNormal has a curvature field: without one in the output, every
// fromPCLPointCloud2(mesh.cloud, PointNormal) warns "Failed to find match for field".
TEST(SmartGrowingCells, OutputHasPclCurvature)
{
  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  const pcl::PolygonMesh mesh = sphereMesh(sgc);
  ASSERT_FALSE(mesh.polygons.empty());
  const pcl::PCLPointField* f = findField(mesh.cloud, "curvature");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->datatype, pcl::PCLPointField::FLOAT32);
  // Surface variation of a one-ring of edge length h on a unit sphere: about h^2 / 16.
  double sum = 0.0;
  const auto curvature = fieldValues<float>(mesh.cloud, "curvature");
  for (const float c : curvature) {
    ASSERT_GE(c, 0.0f);
    ASSERT_LE(c, 1.0f / 3.0f + 1e-6f);
    sum += c;
  }
  const double mean = sum / static_cast<double>(curvature.size());
  EXPECT_GT(mean, 0.0);
  EXPECT_LT(mean, 0.02);
  pcl::PointCloud<pcl::PointNormal> converted;
  pcl::fromPCLPointCloud2(mesh.cloud, converted);
  EXPECT_FLOAT_EQ(converted[0].curvature, curvature[0]);
}

/** Signed volume of a polygon mesh: positive when its triangles face outward. */
double
signedVolume(const pcl::PolygonMesh& mesh)
{
  const auto p = vertexPositions(mesh.cloud);
  double volume = 0.0;
  for (const auto& t : mesh.polygons)
    volume += p[t.vertices[0]].dot(p[t.vertices[1]].cross(p[t.vertices[2]])) / 6.0;
  return volume;
}

// Input normals orient the result: a sphere whose given normals point inward (the inside
// of a dome or a room, say) comes out facing inward, its vertex normals too.
TEST(SmartGrowingCells, InputNormalsOrientTheResult)
{
  for (const float sign : {1.0f, -1.0f}) {
    auto cloud = sphereCloud<pcl::PointNormal>();
    for (auto& p : *cloud) {
      p.normal_x = sign * p.x;
      p.normal_y = sign * p.y;
      p.normal_z = sign * p.z;
    }
    pcl::SmartGrowingCells<pcl::PointNormal> sgc;
    configure(sgc);
    sgc.setInputCloud(cloud);
    pcl::PolygonMesh mesh;
    sgc.reconstruct(mesh);
    ASSERT_FALSE(mesh.polygons.empty());
    EXPECT_GT(sign * signedVolume(mesh), 4.0) << "sign " << sign; // 4/3 pi = 4.19
    const auto positions = vertexPositions(mesh.cloud);
    const auto nx = fieldValues<float>(mesh.cloud, "normal_x");
    const auto ny = fieldValues<float>(mesh.cloud, "normal_y");
    const auto nz = fieldValues<float>(mesh.cloud, "normal_z");
    for (std::size_t v = 0; v < positions.size(); ++v)
      ASSERT_GT(sign * positions[v].dot(Eigen::Vector3d(nx[v], ny[v], nz[v])), 0.5) << v;
  }
}

TEST(SmartGrowingCells, SearchMethodIsIgnored)
{
  const auto cloud = sphereCloud<pcl::PointXYZ>();
  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  configure(sgc);
  sgc.setSearchMethod(
      pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  sgc.setInputCloud(cloud);
  pcl::PolygonMesh mesh;
  sgc.reconstruct(mesh);
  EXPECT_FALSE(mesh.polygons.empty());
}

TEST(SmartGrowingCells, UniformColourIsKept)
{
  auto cloud = sphereCloud<pcl::PointXYZRGB>();
  for (auto& p : *cloud) {
    p.r = 200;
    p.g = 30;
    p.b = 90;
  }
  std::uint32_t expected = 0;
  std::memcpy(&expected, &(*cloud)[0].rgb, 4);
  pcl::SmartGrowingCells<pcl::PointXYZRGB> sgc;
  configure(sgc);
  sgc.setInputCloud(cloud);
  pcl::PolygonMesh mesh;
  sgc.reconstruct(mesh);
  ASSERT_FALSE(mesh.polygons.empty());
  const pcl::PCLPointField* f = findField(mesh.cloud, "rgb");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->datatype, pcl::PCLPointField::FLOAT32);
  ASSERT_NE(findField(mesh.cloud, "normal_z"), nullptr);
  const auto rgb = fieldValues<std::uint32_t>(mesh.cloud, "rgb");
  ASSERT_EQ(rgb.size(), mesh.cloud.width);
  for (const std::uint32_t c : rgb)
    ASSERT_EQ(c, expected);
}

TEST(SmartGrowingCells, RgbaAndNormalTypesKeepTheirColourField)
{
  auto cloud = sphereCloud<pcl::PointXYZRGBA>();
  for (auto& p : *cloud) {
    p.r = 1;
    p.g = 2;
    p.b = 3;
    p.a = 255;
  }
  pcl::SmartGrowingCells<pcl::PointXYZRGBA> sgc;
  configure(sgc);
  sgc.setInputCloud(cloud);
  pcl::PolygonMesh mesh;
  sgc.reconstruct(mesh);
  ASSERT_FALSE(mesh.polygons.empty());
  const pcl::PCLPointField* f = findField(mesh.cloud, "rgba");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->datatype, pcl::PCLPointField::UINT32);
  for (const std::uint32_t c : fieldValues<std::uint32_t>(mesh.cloud, "rgba"))
    ASSERT_EQ(c, (*cloud)[0].rgba);
}

TEST(SmartGrowingCells, IntensityComesFromTheNearestSample)
{
  auto cloud = sphereCloud<pcl::PointXYZI>();
  for (auto& p : *cloud)
    p.intensity = 10.0f * p.z;
  pcl::SmartGrowingCells<pcl::PointXYZI> sgc;
  configure(sgc);
  sgc.setInputCloud(cloud);
  pcl::PolygonMesh mesh;
  sgc.reconstruct(mesh);
  ASSERT_FALSE(mesh.polygons.empty());
  ASSERT_NE(findField(mesh.cloud, "intensity"), nullptr);
  const auto intensity = fieldValues<float>(mesh.cloud, "intensity");
  const auto z = fieldValues<float>(mesh.cloud, "z");
  ASSERT_EQ(intensity.size(), z.size());
  std::set<float> input_values;
  for (const auto& p : *cloud)
    input_values.insert(p.intensity);
  for (std::size_t i = 0; i < z.size(); ++i) {
    EXPECT_EQ(input_values.count(intensity[i]), 1u) << "not an input value";
    // The nearest sample is within a mesh edge or so of the vertex.
    EXPECT_NEAR(intensity[i], 10.0f * z[i], 1.5f);
  }
}

template <typename PointT>
class SmartGrowingCellsTyped : public ::testing::Test {};

using PrecompiledTypes = ::testing::Types<pcl::PointXYZ,
                                          pcl::PointXYZI,
                                          pcl::PointXYZRGB,
                                          pcl::PointXYZRGBA,
                                          pcl::PointNormal,
                                          pcl::PointXYZRGBNormal,
                                          pcl::PointXYZINormal>;
TYPED_TEST_SUITE(SmartGrowingCellsTyped, PrecompiledTypes);

TYPED_TEST(SmartGrowingCellsTyped, ReconstructsBothWays)
{
  const auto cloud = sphereCloud<TypeParam>(1000);
  typename pcl::SmartGrowingCells<TypeParam>::Ptr sgc(new pcl::SmartGrowingCells<TypeParam>);
  sgc->setTargetVertices(200);
  sgc->setInputCloud(cloud);
  pcl::PolygonMesh mesh;
  sgc->reconstruct(mesh);
  ASSERT_FALSE(mesh.polygons.empty());
  EXPECT_NE(findField(mesh.cloud, "normal_x"), nullptr);
  const std::size_t n = mesh.cloud.width;
  for (const auto& p : mesh.polygons)
    for (const auto i : p.vertices)
      ASSERT_LT(static_cast<std::size_t>(i), n);
  EXPECT_EQ(pcl::sgc::computeTopology(toMesh(mesh)).non_manifold_edges, 0u);

  sgc->reset();
  std::vector<pcl::Vertices> polygons;
  sgc->reconstruct(polygons);
  EXPECT_FALSE(polygons.empty());
  expectValidFaces(polygons, cloud->size());
}

TEST(SmartGrowingCells, IndicesAreHonoured)
{
  // Two unit spheres, interleaved in the cloud; only the one at the origin is indexed.
  const auto first = sphereCloud<pcl::PointXYZ>(kSamples, 7);
  const auto second = sphereCloud<pcl::PointXYZ>(kSamples, 8);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::IndicesPtr indexed(new pcl::Indices);
  for (std::size_t i = 0; i < kSamples; ++i) {
    indexed->push_back(static_cast<pcl::index_t>(cloud->size()));
    cloud->push_back((*first)[i]);
    pcl::PointXYZ far = (*second)[i];
    far.x += 5.0f;
    cloud->push_back(far);
  }

  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  configure(sgc);
  sgc.setInputCloud(cloud);
  sgc.setIndices(indexed);
  pcl::PolygonMesh mesh;
  sgc.reconstruct(mesh);
  ASSERT_FALSE(mesh.polygons.empty());
  EXPECT_EQ(sgc.getStatistics().samples, indexed->size());
  for (const Eigen::Vector3d& v : vertexPositions(mesh.cloud))
    EXPECT_NEAR(v.norm(), 1.0, 0.05) << "vertex far from the indexed sphere";
  EXPECT_EQ(pcl::sgc::computeTopology(toMesh(mesh)).components, 1u);

  sgc.reset();
  std::vector<pcl::Vertices> polygons;
  sgc.reconstruct(polygons);
  ASSERT_FALSE(polygons.empty());
  const std::set<pcl::index_t> allowed(indexed->begin(), indexed->end());
  for (const auto& p : polygons)
    for (const auto i : p.vertices)
      ASSERT_EQ(allowed.count(i), 1u) << "index outside setIndices()";
}

class SmartGrowingCellsNaN : public ::testing::TestWithParam<bool> {};

TEST_P(SmartGrowingCellsNaN, NonFinitePointsAreSkipped)
{
  auto cloud = sphereCloud<pcl::PointXYZ>();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  std::set<pcl::index_t> bad;
  for (std::size_t i = 0; i < cloud->size(); i += 10) {
    (*cloud)[i].x = (i % 20 == 0) ? nan : inf;
    bad.insert(static_cast<pcl::index_t>(i));
  }
  cloud->is_dense = GetParam();

  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  configure(sgc);
  sgc.setInputCloud(cloud);
  pcl::PolygonMesh mesh;
  sgc.reconstruct(mesh);
  ASSERT_FALSE(mesh.polygons.empty());
  EXPECT_EQ(sgc.getStatistics().samples, cloud->size() - bad.size());
  EXPECT_TRUE(mesh.cloud.is_dense);
  for (const char* name : {"x", "y", "z", "normal_x", "normal_y", "normal_z"})
    for (const float value : fieldValues<float>(mesh.cloud, name))
      ASSERT_TRUE(std::isfinite(value)) << name;
  for (const Eigen::Vector3d& v : vertexPositions(mesh.cloud))
    EXPECT_NEAR(v.norm(), 1.0, 0.05);

  sgc.reset();
  std::vector<pcl::Vertices> polygons;
  sgc.reconstruct(polygons);
  ASSERT_FALSE(polygons.empty());
  for (const auto& p : polygons)
    for (const auto i : p.vertices)
      ASSERT_EQ(bad.count(i), 0u) << "face uses a non-finite point";
}

INSTANTIATE_TEST_SUITE_P(IsDense, SmartGrowingCellsNaN, ::testing::Bool());

TEST(SmartGrowingCells, TooSmallInputGivesAnEmptyMesh)
{
  std::vector<pcl::PointCloud<pcl::PointXYZ>::Ptr> inputs;
  inputs.emplace_back(new pcl::PointCloud<pcl::PointXYZ>); // empty
  inputs.emplace_back(new pcl::PointCloud<pcl::PointXYZ>); // 3 points
  inputs.back()->push_back(pcl::PointXYZ(0, 0, 0));
  inputs.back()->push_back(pcl::PointXYZ(1, 0, 0));
  inputs.back()->push_back(pcl::PointXYZ(0, 1, 0));
  inputs.emplace_back(new pcl::PointCloud<pcl::PointXYZ>); // 10 identical points
  for (int i = 0; i < 10; ++i)
    inputs.back()->push_back(pcl::PointXYZ(1, 2, 3));
  inputs.emplace_back(new pcl::PointCloud<pcl::PointXYZ>); // only NaN
  for (int i = 0; i < 10; ++i)
    inputs.back()->push_back(pcl::PointXYZ(std::numeric_limits<float>::quiet_NaN(), 0, 0));
  inputs.back()->is_dense = false;

  for (const auto& cloud : inputs) {
    pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
    configure(sgc);
    sgc.setInputCloud(cloud);
    pcl::PolygonMesh mesh;
    sgc.reconstruct(mesh);
    expectEmpty(mesh);
    std::vector<pcl::Vertices> polygons(1);
    sgc.reconstruct(polygons);
    EXPECT_TRUE(polygons.empty());
  }
}

TEST(SmartGrowingCells, InvalidParameterGivesAnEmptyMesh)
{
  const auto cloud = sphereCloud<pcl::PointXYZ>();
  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  configure(sgc);
  sgc.setEpsilonWinner(0.0);
  sgc.setInputCloud(cloud);
  pcl::PolygonMesh mesh;
  sgc.reconstruct(mesh);
  expectEmpty(mesh);
  std::vector<pcl::Vertices> polygons(1);
  sgc.reconstruct(polygons);
  EXPECT_TRUE(polygons.empty());

  // Fixing the parameter makes the same object work.
  sgc.setEpsilonWinner(0.1);
  sgc.reconstruct(mesh);
  EXPECT_FALSE(mesh.polygons.empty());
}

TEST(SmartGrowingCells, CancelGivesAValidMesh)
{
  const auto cloud = sphereCloud<pcl::PointXYZ>();
  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  configure(sgc);
  int calls = 0;
  sgc.setProgressCallback(
      [&calls](const pcl::sgc::Progress& progress) {
        EXPECT_GE(progress.fraction, 0.0);
        EXPECT_LE(progress.fraction, 1.0);
        return ++calls < 20;
      },
      100);
  sgc.setInputCloud(cloud);
  pcl::PolygonMesh mesh;
  sgc.reconstruct(mesh);
  EXPECT_EQ(calls, 20);
  EXPECT_TRUE(sgc.getStatistics().cancelled);
  ASSERT_FALSE(mesh.polygons.empty());
  EXPECT_LT(mesh.cloud.width, kTarget);
  const pcl::sgc::TopologyReport topo = pcl::sgc::computeTopology(toMesh(mesh));
  EXPECT_EQ(topo.non_manifold_edges, 0u);
  EXPECT_EQ(topo.non_manifold_vertices, 0u);
  EXPECT_EQ(topo.unreferenced_vertices, 0u);
}

TEST(SmartGrowingCells, OrganizedCloudStartsAsASheet)
{
  // An organized cloud is taken for a depth image, whatever its points.
  const auto cloud = sphereCloud<pcl::PointXYZ>();
  const auto startsAsSheet = [&cloud](pcl::sgc::InitialSurface surface) {
    pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
    configure(sgc);
    sgc.setInitialSurface(surface);
    sgc.setInputCloud(cloud);
    pcl::PolygonMesh mesh;
    sgc.reconstruct(mesh);
    EXPECT_FALSE(mesh.polygons.empty());
    return sgc.getStatistics().sheet_seed;
  };
  EXPECT_FALSE(startsAsSheet(pcl::sgc::InitialSurface::automatic));
  cloud->width = 50;
  cloud->height = static_cast<std::uint32_t>(kSamples / 50);
  EXPECT_TRUE(startsAsSheet(pcl::sgc::InitialSurface::automatic));
  EXPECT_FALSE(startsAsSheet(pcl::sgc::InitialSurface::closed));
}

TEST(SmartGrowingCells, DepthImageFacesTheSensor)
{
  // A 100 x 80 pinhole depth image of the plane z = 2 + 0.2 x seen from the
  // sensor at (0.5, 0, -1), its first rows invalid (no return).
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>(100, 80));
  const Eigen::Vector3f sensor(0.5f, 0.0f, -1.0f);
  for (std::uint32_t row = 0; row < cloud->height; ++row)
    for (std::uint32_t col = 0; col < cloud->width; ++col) {
      pcl::PointXYZ& p = cloud->at(col, row);
      if (row < 5) {
        p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
        continue;
      }
      const Eigen::Vector3f ray((col - 50.0f) / 80.0f, (row - 40.0f) / 80.0f, 1.0f);
      // sensor + t ray on z = 2 + 0.2 x
      const float t = (2.0f + 0.2f * sensor.x() - sensor.z()) / (ray.z() - 0.2f * ray.x());
      const Eigen::Vector3f q = sensor + t * ray;
      p.x = q.x();
      p.y = q.y();
      p.z = q.z();
    }
  cloud->is_dense = false;
  cloud->sensor_origin_ = Eigen::Vector4f(sensor.x(), sensor.y(), sensor.z(), 0.0f);
  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  configure(sgc);
  sgc.setInputCloud(cloud);
  pcl::PolygonMesh mesh;
  sgc.reconstruct(mesh);
  EXPECT_TRUE(sgc.getStatistics().sheet_seed);
  const pcl::sgc::TriangleMesh tm = toMesh(mesh);
  const pcl::sgc::TopologyReport topo = pcl::sgc::computeTopology(tm);
  EXPECT_EQ(topo.components, 1u);
  EXPECT_EQ(topo.boundary_loops, 1u);
  EXPECT_TRUE(topo.oriented);
  for (const pcl::sgc::Triangle& t : tm.triangles) {
    const Eigen::Vector3d& a = tm.vertices[t[0]];
    const Eigen::Vector3d n = (tm.vertices[t[1]] - a).cross(tm.vertices[t[2]] - a);
    EXPECT_GT(n.dot(sensor.cast<double>() - a), 0.0);
  }
}
