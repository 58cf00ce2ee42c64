/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * Downstream consumer: compiled against an installed pcl_sgc only. It checks that
 * the public headers are found and usable and that linking pcl_sgc::pcl_sgc works.
 */
#include <pcl_sgc/types.h>

#include <cstdio>

int
main()
{
  pcl::sgc::TriangleMesh mesh;
  mesh.vertices.emplace_back(0.0, 0.0, 0.0);
  mesh.vertices.emplace_back(1.0, 0.0, 0.0);
  mesh.vertices.emplace_back(0.0, 1.0, 0.0);
  mesh.triangles.push_back({0, 1, 2});

  const Eigen::Vector3d& a = mesh.vertices[mesh.triangles[0][0]];
  const Eigen::Vector3d& b = mesh.vertices[mesh.triangles[0][1]];
  const Eigen::Vector3d& c = mesh.vertices[mesh.triangles[0][2]];
  const Eigen::Vector3d normal = (b - a).cross(c - a);
  if (mesh.vertices.size() != 3 || mesh.triangles.size() != 1 || normal.z() <= 0.0) {
    std::fprintf(stderr, "pcl_sgc downstream: unexpected TriangleMesh contents\n");
    return 1;
  }
  std::printf("pcl_sgc downstream: TriangleMesh with %zu vertices, %zu triangle(s)\n",
              mesh.vertices.size(),
              mesh.triangles.size());
  return 0;
}
