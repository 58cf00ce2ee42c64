/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "mesh_truths.h"

#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/self_intersections.h>

#include <gtest/gtest.h>

namespace pcl {
namespace sgc {
namespace test {

void
expectClosedSurface(const TriangleMesh& mesh, long genus)
{
  EXPECT_EQ(findSelfIntersections(mesh, 0).face_pairs, 0u);
  const TopologyReport topology = computeTopology(mesh);
  EXPECT_EQ(topology.components, 1u);
  EXPECT_EQ(topology.boundary_loops, 0u);
  EXPECT_EQ(topology.euler_characteristic, 2 - 2 * genus);
  EXPECT_EQ(topology.non_manifold_edges, 0u);
  EXPECT_EQ(topology.non_manifold_vertices, 0u);
  EXPECT_TRUE(topology.oriented);
}

} // namespace test
} // namespace sgc
} // namespace pcl
