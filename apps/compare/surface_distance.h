/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/types.h>

#include <cstddef>

/** \file surface_distance.h
 * How far a mesh's surface, not only its vertices, strays from the samples. */

namespace pcl {
namespace sgc {
namespace apps {

/** Distances from points spread over the faces of a mesh to their nearest sample. */
struct SurfaceToSamples {
  double rms = 0.0; ///< area-weighted root mean square, input units
  double max = 0.0; ///< largest, input units
  /** Share (0..1) of the mesh's area farther than far from every sample: surface the
   * method made where the samples show none. */
  double far_area_fraction = 0.0;
  std::size_t points = 0; ///< how many points were measured
};

/** Each face is cut into m x m equal triangles, m = ceil(longest edge / spacing) (at most
 * 256), and the distance from each one's centroid to the nearest sample is weighted by its
 * area. A face bridging a gap in the samples thus counts with the gap's width, which the
 * distance from the mesh's vertices (pcl::sgc::DistanceReport) does not see when the
 * vertices are samples. Even a mesh through the samples is about half the spacing from
 * them between samples, which sets the floor of the RMS. NaN when the mesh has no face of
 * non-zero area. */
SurfaceToSamples
surfaceToSamples(const TriangleMesh& mesh, const Points& samples, double spacing, double far);

} // namespace apps
} // namespace sgc
} // namespace pcl
