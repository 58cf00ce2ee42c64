/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/PolygonMesh.h>

#include <string>

/** \file advancing_front.h
 * CGAL's advancing-front surface reconstruction (Cohen-Steiner and Da, "A greedy Delaunay-
 * based surface reconstruction algorithm", The Visual Computer 2004), pcl_sgc_compare's
 * "afront" method. Built only when CMake finds CGAL (PCL_SGC_HAVE_CGAL); this translation
 * unit alone includes CGAL's headers. */

namespace pcl {
namespace sgc {
namespace apps {

/** The two parameters of CGAL::advancing_front_surface_reconstruction(), at CGAL's
 * documented defaults. */
struct AdvancingFrontOptions {
  /** Candidate triangles on the boundary are discarded when the ratio of their radius to
   * that of the surface triangle they would join exceeds this. */
  double radius_ratio_bound = 5.0;
  /** Half the angle (radians) of the wedge in which only a candidate's radius counts for
   * its plausibility. */
  double beta = 0.52;
};

/** Meshes the points with CGAL::advancing_front_surface_reconstruction on CGAL's
 * Exact_predicates_inexact_constructions_kernel (no normals needed). The mesh's vertices
 * are the input points in their order (duplicates unreferenced), its triangles CGAL's index
 * triples as CGAL orients them. False with the reason when CGAL fails or makes no
 * triangle. */
bool
advancingFrontMesh(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                   const AdvancingFrontOptions& options,
                   pcl::PolygonMesh& mesh,
                   std::string& error);

} // namespace apps
} // namespace sgc
} // namespace pcl
