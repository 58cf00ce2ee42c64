/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The paper's incremental adaption through pcl::SmartGrowingCells: a network trained on a
// first, partial "scan" continues training on the complete scan (setIncremental(true),
// setInputCloud() again) and reaches the quality of a fresh reconstruction in far fewer steps.
#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/smart_growing_cells.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include "procedural_shapes.h"

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace {

constexpr std::size_t kSamples = 12000;
constexpr std::uint32_t kTarget = 1000;
constexpr double kRadius = 1.0;

pcl::PointCloud<pcl::PointXYZ>::Ptr
toCloud(const pcl::sgc::Points& points)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const Eigen::Vector3d& p : points)
    cloud->push_back(pcl::PointXYZ(
        static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  return cloud;
}

/** Mean distance of the mesh vertices to the analytic blob (radial distance). */
double
meanSurfaceDistance(const pcl::sgc::TriangleMesh& mesh)
{
  double sum = 0.0;
  for (const Eigen::Vector3d& v : mesh.vertices)
    sum += pcl::sgc::test::blobRadialDistance(v, kRadius);
  return mesh.vertices.empty() ? NAN : sum / static_cast<double>(mesh.vertices.size());
}

TEST(IncrementalAdaption, SecondScanNeedsFarFewerStepsForTheSameQuality)
{
  const pcl::sgc::Points full = pcl::sgc::test::sampleBlob(kSamples, kRadius, 11);
  // First scan: everything above z = -0.2, and the part below at a tenth of the density.
  pcl::sgc::Points first;
  for (std::size_t i = 0; i < full.size(); ++i)
    if (full[i].z() > -0.2 * kRadius || i % 10 == 0)
      first.push_back(full[i]);
  ASSERT_LT(first.size(), full.size() * 9 / 10);
  const auto full_cloud = toCloud(full);

  // Incremental: train on the first scan, then continue on the complete one.
  pcl::SmartGrowingCells<pcl::PointXYZ> incremental;
  incremental.setTargetVertices(kTarget);
  incremental.setIncremental(true);
  incremental.setInputCloud(toCloud(first));
  pcl::PolygonMesh first_mesh;
  incremental.reconstruct(first_mesh);
  ASSERT_FALSE(first_mesh.polygons.empty());
  incremental.setInputCloud(full_cloud);
  pcl::PolygonMesh adapted_mesh;
  incremental.reconstruct(adapted_mesh);
  ASSERT_FALSE(adapted_mesh.polygons.empty());
  const pcl::sgc::Statistics adapted_stats = incremental.getStatistics();
  const pcl::sgc::TriangleMesh adapted = incremental.getTriangleMesh();

  // Fresh: the complete scan from a tetrahedron, same target.
  pcl::SmartGrowingCells<pcl::PointXYZ> fresh;
  fresh.setTargetVertices(kTarget);
  fresh.setInputCloud(full_cloud);
  pcl::PolygonMesh fresh_mesh;
  fresh.reconstruct(fresh_mesh);
  ASSERT_FALSE(fresh_mesh.polygons.empty());
  const pcl::sgc::Statistics fresh_stats = fresh.getStatistics();
  const pcl::sgc::TriangleMesh& scratch = fresh.getTriangleMesh();

  // Far fewer training steps: the adaption only settles the grown network on the new data.
  EXPECT_GT(adapted_stats.steps, 0u);
  EXPECT_LT(adapted_stats.steps * 4, fresh_stats.steps)
      << "adapted " << adapted_stats.steps << " steps, fresh " << fresh_stats.steps;

  // Same topology and the same quality.
  const pcl::sgc::TopologyReport adapted_topology = pcl::sgc::computeTopology(adapted);
  EXPECT_EQ(adapted_topology.components, 1u);
  EXPECT_EQ(adapted_topology.boundary_loops, 0u);
  EXPECT_EQ(adapted_topology.non_manifold_edges, 0u);
  ASSERT_EQ(adapted_topology.per_component.size(), 1u);
  EXPECT_EQ(adapted_topology.per_component.front().genus, 0);
  EXPECT_GE(adapted.vertices.size(), kTarget * 9 / 10);

  const double adapted_delaunay = pcl::sgc::computeQuality(adapted).delaunay_fraction;
  const double fresh_delaunay = pcl::sgc::computeQuality(scratch).delaunay_fraction;
  EXPECT_NEAR(adapted_delaunay, fresh_delaunay, 0.02);

  const double adapted_distance = meanSurfaceDistance(adapted);
  const double fresh_distance = meanSurfaceDistance(scratch);
  EXPECT_NEAR(adapted_distance, fresh_distance, 0.2 * fresh_distance)
      << "mean vertex distance to the blob: adapted " << adapted_distance << ", fresh "
      << fresh_distance;
}

} // namespace
