/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * pcl::SmartGrowingCells with a user-defined point type, compiled the PCL way
 * (PCL_NO_PRECOMPILE: the template implementation is included and instantiated
 * here, not taken from the library).
 */
#define PCL_NO_PRECOMPILE
#include "procedural_shapes.h"

#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/point_io.h>
#include <pcl_sgc/smart_growing_cells.h>

#include <pcl/point_cloud.h>
#include <pcl/register_point_struct.h>

#include <gtest/gtest.h>

namespace sgc_test {
struct EIGEN_ALIGN16 ScanPoint {
  PCL_ADD_POINT4D;
  float quality;
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};
} // namespace sgc_test

POINT_CLOUD_REGISTER_POINT_STRUCT(sgc_test::ScanPoint,
                                  (float, x, x)(float, y, y)(float, z, z)(float, quality, quality))

namespace pcl {
namespace sgc {
namespace {

TEST(NoPrecompile, CustomPointTypeReconstructs)
{
  auto cloud = std::make_shared<pcl::PointCloud<sgc_test::ScanPoint>>();
  for (const auto& p : test::sampleSphere(3000, 1.0, Eigen::Vector3d::Zero(), 12)) {
    sgc_test::ScanPoint q;
    q.x = static_cast<float>(p.x());
    q.y = static_cast<float>(p.y());
    q.z = static_cast<float>(p.z());
    q.quality = 1.0f;
    cloud->push_back(q);
  }
  pcl::SmartGrowingCells<sgc_test::ScanPoint> sgc;
  sgc.setInputCloud(cloud);
  sgc.setTargetVertices(300);
  pcl::PolygonMesh mesh;
  sgc.reconstruct(mesh);
  TriangleMesh triangles;
  std::string error;
  ASSERT_TRUE(toTriangleMesh(mesh, triangles, error)) << error;
  EXPECT_EQ(triangles.vertices.size(), 300u);
  EXPECT_EQ(computeTopology(triangles).euler_characteristic, 2);
}

} // namespace
} // namespace sgc
} // namespace pcl
