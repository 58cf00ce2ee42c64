/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/* Sharp features on curved creases (issue 21): machined parts whose curved
 * faces meet planar ones (test/procedural_parts.h), scored against their
 * exact creases. bench/creases.sh prints the same figures over sizes and
 * seeds. */
#include <pcl_sgc/engine.h>
#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/self_intersections.h>

#include <gtest/gtest.h>

#include "procedural_parts.h"
#include "run_engine.h"

#include <cstdio>

namespace pcl {
namespace sgc {
namespace test {
namespace {

TriangleMesh
meshPart(Part part, bool sharp_features)
{
  Parameters p;
  p.target_vertices = sized(2000, 800);
  p.sharp_features = sharp_features;
  return runEngine(samplePart(part, sized(20000, 8000), 1), p);
}

/** A closed, clean surface of genus 0 that follows the part's creases
 * (in the expensive-checks build, where a smaller mesh is checked, only that):
 * within half an edge length of them, and with an edge bent by the crease's
 * angle (within 15 degrees) at nearly every point along them, where sharp
 * features off leave many times as many points rounded off. */
void
expectCreasesFollowed(Part part)
{
  const TriangleMesh mesh = meshPart(part, true);
  const TopologyReport t = computeTopology(mesh);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.boundary_loops, 0u);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_EQ(t.non_manifold_edges, 0u);
  EXPECT_EQ(findSelfIntersections(mesh, 0).face_pairs, 0u);
  if (PCL_SGC_EXPENSIVE_CHECKS_ENABLED)
    return; // the operations checked on a small mesh; the figures need 2,000 vertices
  const CreaseScore on = scoreCreases(part, mesh);
  const CreaseScore off = scoreCreases(part, meshPart(part, false));
  std::printf("sharp features on:  %s\nsharp features off: %s\n", toText(on).c_str(), toText(off).c_str());
  EXPECT_LE(on.max_crease_to_mesh, 0.5);
  EXPECT_LE(on.max_mesh_to_truth_near_creases, 0.5);
  EXPECT_LE(on.points_off_by_15_degrees, on.crease_points / 20);
  EXPECT_GT(off.points_off_by_15_degrees, 3 * on.points_off_by_15_degrees);
}

TEST(Creases, ACappedCylinderKeepsItsRims)
{
  expectCreasesFollowed(Part::capped_cylinder);
}

TEST(Creases, ACylinderThroughAPlateKeepsItsCircles)
{
  expectCreasesFollowed(Part::cylinder_through_plate);
}

TEST(Creases, AFilletStaysRoundBetweenSharpEdges)
{
  expectCreasesFollowed(Part::filleted_box);
  if (PCL_SGC_EXPENSIVE_CHECKS_ENABLED)
    return;
  // Its edges bend by about an edge length over the fillet's radius (17
  // degrees at 2,000 vertices); a sharpened fillet would have one bent by
  // more than the feature angle (35).
  const CreaseScore score = scoreCreases(Part::filleted_box, meshPart(Part::filleted_box, true));
  EXPECT_LT(score.fillet_max_dihedral, 25.0);
  EXPECT_LT(score.fillet_max_distance, 0.1);
}

} // namespace
} // namespace test
} // namespace sgc
} // namespace pcl
