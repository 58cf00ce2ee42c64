/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "procedural_shapes.h"
#include "run_engine.h"

#include <pcl_sgc/engine.h>
#include <pcl_sgc/mesh_metrics.h>

#include <gtest/gtest.h>

namespace pcl {
namespace sgc {
namespace {

/** Mean edge length of the faces whose centre lies beyond x = +0.3 (dense
 * side) over that of the faces beyond x = -0.3 (sparse side), sparse / dense. */
double
sparseToDenseEdgeRatio(const TriangleMesh& mesh)
{
  double length[2] = {0.0, 0.0};
  std::size_t count[2] = {0, 0};
  for (const Triangle& t : mesh.triangles) {
    const Eigen::Vector3d c = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0;
    if (std::abs(c.x()) < 0.3)
      continue;
    const int side = c.x() > 0.0 ? 0 : 1;
    for (int k = 0; k < 3; ++k) {
      length[side] += (mesh.vertices[t[k]] - mesh.vertices[t[(k + 1) % 3]]).norm();
      ++count[side];
    }
  }
  return (length[1] / static_cast<double>(count[1])) / (length[0] / static_cast<double>(count[0]));
}

TEST(Density, LopsidedSphereGetsEvenEdges)
{
  // 20 times as many samples per area on one side as on the other: the edges
  // follow the (constant) curvature, not the sampling.
  const Points samples = test::sampleLopsidedSphere(60000, 20.0, 1);
  Parameters p;
  p.target_vertices = 2000;
  const TriangleMesh mesh = test::runEngine(samples, p);
  const TopologyReport t = computeTopology(mesh);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler_characteristic, 2);
  const double ratio = sparseToDenseEdgeRatio(mesh);
  EXPECT_LT(ratio, 1.5);
  EXPECT_GT(ratio, 1.0 / 1.5);
  EXPECT_GT(evaluateMesh(samples, mesh).quality.delaunay_fraction, 0.95);

  // Without equalization the vertex density follows the sample density.
  p.equalize_density = false;
  EXPECT_GT(sparseToDenseEdgeRatio(test::runEngine(samples, p)), 2.0);
}

} // namespace
} // namespace sgc
} // namespace pcl
