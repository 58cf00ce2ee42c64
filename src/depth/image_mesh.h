/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "depth_regions.h"

#include <pcl_sgc/types.h>

#include <cstddef>
#include <vector>

namespace pcl {
namespace sgc {
namespace depth {

/** \brief Unfolds a mesh trained over the image (vertices (u, v, 0)):
 * training moves vertices without checking their faces, so a face can turn
 * over in the image (a fold). Each corner of a face turned against the
 * majority moves to the mean of its neighbours, for up to 20 rounds (the
 * state with the fewest folds is kept); the faces at the corners of a fold
 * that remains are removed. \return the faces removed. */
std::size_t
unfoldImageMesh(TriangleMesh& mesh);

/** \brief Removes the faces of an image mesh, vertices (u, v, w) with w
 * their fitted inverse depth, that span a depth jump: an edge whose ends
 * rule sets apart over its length in the image (units: those of the pixels
 * at its ends). The fits are taken on each vertex's own side of a jump
 * (DepthFitter), and along a surface w changes by less than this per pixel
 * (else findRegions() would have cut it), so such an edge joins two
 * surfaces. \return the faces removed. */
std::size_t
cutAtJumps(const DepthField& field, const JumpRule& rule, TriangleMesh& mesh);

/** \brief Smooths the fitted inverse depths w (third coordinate) of an image
 * mesh where the fits are weak: each vertex's w becomes, over a few Jacobi
 * rounds, the weighted mean of its own fit (weight: the pixels it took) and
 * of its neighbours' w interpolated at it with cotangent weights in the image
 * (weight: prior_pixels), which reproduce a plane in inverse depth exactly,
 * so planes stay planes and mostly the noise goes (a curved surface is
 * flattened a little where its fits are weak: they took few pixels). A
 * Kinect's errors are correlated over many pixels, so a test of each fit's
 * offset against its standard error, to spare curved parts, read them as
 * curvature and left its walls rough (docs/algorithm.md). Vertices with
 * w = 0 (no fit) take no part; boundary vertices are smoothed along the
 * boundary only. */
void
smoothDepths(TriangleMesh& mesh, const std::vector<double>& pixels, double prior_pixels);

/** \brief Removes the faces of the components (faces joined through shared
 * vertices) with fewer than min_vertices vertices: the crumbs that cutting
 * at jumps leaves. \return the faces removed. */
std::size_t
removeSmallComponents(TriangleMesh& mesh, std::size_t min_vertices);

/** \brief Flips edges of a lifted region mesh to the Delaunay condition in
 * space (the two angles opposite an edge sum to at most 180 degrees), but
 * only where the two faces form a convex quadrilateral in the image, so the
 * mesh stays an embedding of the image and every face keeps facing the
 * sensor. mesh holds the points in space, image (same size) their (u, v).
 * Hand-written rather than src/mesh/delaunay_flips.cpp, which works on the
 * training network (NeuralMesh) and has no image to keep the embedding in.
 * \return the flips made. */
std::size_t
flipToDelaunay(TriangleMesh& mesh, const Points& image);

/** \brief Gives every vertex whose faces form several fans (after faces were
 * removed) one copy per fan, so that the mesh stays manifold; the fans then
 * still touch at one point, so each copy and the vertex move a fifth of the
 * way to the mean of their fan's other corners in the image (u, v; w is
 * kept). moved flags the vertices moved (copies included). \return the
 * copies made. */
std::size_t
splitFans(TriangleMesh& mesh, std::vector<char>& moved);

} // namespace depth
} // namespace sgc
} // namespace pcl
