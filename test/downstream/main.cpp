/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * Downstream consumer: compiled against an installed pcl_sgc only. It checks that
 * the public headers are found and usable, that linking pcl_sgc::pcl_sgc works,
 * and that pcl::SmartGrowingCells reconstructs a closed mesh from a sphere.
 */
#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/point_io.h>
#include <pcl_sgc/smart_growing_cells.h>
#include <pcl_sgc/version.h>

#include <cmath>
#include <cstdio>

static_assert(PCL_SGC_VERSION_AT_LEAST(0, 1, 0), "pcl_sgc/version.h is installed and current");

int
main()
{
  std::printf("pcl_sgc downstream: built against pcl_sgc %s\n", PCL_SGC_VERSION_STRING);
  // Points on a unit sphere, on a Fibonacci lattice.
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  const int n = 3000;
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double r = std::sqrt(1.0 - z * z);
    const double phi = 2.399963229728653 * i;
    cloud->push_back(pcl::PointXYZ(static_cast<float>(r * std::cos(phi)),
                                   static_cast<float>(r * std::sin(phi)),
                                   static_cast<float>(z)));
  }
  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  sgc.setInputCloud(cloud);
  sgc.setTargetVertices(300);
  pcl::PolygonMesh mesh;
  sgc.reconstruct(mesh);

  pcl::sgc::TriangleMesh triangles;
  std::string error;
  if (!pcl::sgc::toTriangleMesh(mesh, triangles, error)) {
    std::fprintf(stderr, "pcl_sgc downstream: %s\n", error.c_str());
    return 1;
  }
  const pcl::sgc::TopologyReport t = pcl::sgc::computeTopology(triangles);
  if (triangles.vertices.size() != 300 || t.euler_characteristic != 2 || t.components != 1) {
    std::fprintf(stderr, "pcl_sgc downstream: unexpected mesh (%zu vertices, Euler %ld)\n",
                 triangles.vertices.size(), t.euler_characteristic);
    return 1;
  }
  std::printf("pcl_sgc downstream: sphere -> %zu vertices, %zu triangles, Euler %ld\n",
              triangles.vertices.size(), triangles.triangles.size(), t.euler_characteristic);
  return 0;
}
