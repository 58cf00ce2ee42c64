/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "mesh/neural_mesh.h"

#include <cstddef>
#include <functional>
#include <vector>

/** \file untangle.h
 * The last phase of every run (this project's addition, docs/algorithm.md):
 * faces that intersect each other are found with the exact detector and
 * repaired where they are, first by pushing them apart, then by relaxing the
 * vertices around them, and as a last resort by deleting the larger face of
 * each pair and closing the small holes so opened again. */

namespace pcl {
namespace sgc {

/** \brief How hard untangle() tries before it falls back to the next remedy. */
struct UntangleOptions {
  /** \brief Push-and-check rounds first: the faces of each pair are moved
   * apart along each other's normals, each onto the side of the other where
   * its own neighbourhood lies. A round that leaves as many pairs as before
   * is undone and ends the pushing. */
  unsigned push_rounds = 6;
  /** \brief Relax-and-check rounds; round r relaxes the corners of the faces
   * of the intersecting pairs and min(r, max_rings) rings of vertices around
   * them. A round that leaves more pairs than before is undone and ends the
   * relaxing. */
  unsigned relax_rounds = 6;
  unsigned max_rings = 2;
  /** \brief Jacobi sweeps per round, each moving a vertex relax_weight of the
   * way to the mean of its neighbours (along its boundary on a boundary). */
  unsigned relax_sweeps = 2;
  float relax_weight = 0.5f;
  /** \brief Holes of at most refill_edges edges that the deletions opened
   * in a component that was closed are closed again, first with a fan of
   * faces around a new vertex, then, pass after pass, with the fan from each
   * of the hole's corners in turn; a fan that intersects is taken out again,
   * and where a centre fan met only faces next to it among which a knot of
   * tiny faces (all edges under a tenth of the mean edge) its hole is widened
   * by the faces around it for the next pass. Up to refill_passes passes
   * (0 = the holes stay open); the passes end when no hole is left to try. */
  std::size_t refill_edges = 16;
  unsigned refill_passes = 8;
  /** \brief Threads the intersection checks run on (0 = every core); the
   * result is the same for any number. */
  unsigned threads = 0;
};

/** \brief Where the output puts a vertex of the mesh (e.g. the engine's
 * input frame); empty: where it is. */
using Placement = std::function<Eigen::Vector3d(const NeuralMesh::Position&)>;

/** \brief What untangle() did. */
struct UntangleReport {
  std::size_t pairs_before = 0;     ///< intersecting face pairs found at the start
  std::size_t pairs_after = 0;      ///< left at the end: always 0
  std::size_t pushed_vertices = 0;  ///< vertex moves pushing faces apart
  std::size_t relaxed_vertices = 0; ///< distinct vertices moved by relaxing
  std::size_t deleted_faces = 0;    ///< faces deleted as the last resort (needle eyes' included)
  std::size_t refilled_holes = 0;   ///< holes so opened and closed again (refill_edges)
};

/** \brief Removes every self-intersection of mesh (pairs of faces that share
 * no vertex and intersect, decided exactly by findSelfIntersections() with the
 * vertices where place() puts them, and again with those positions rounded to
 * float), keeping it a valid manifold mesh. Where nothing intersects the mesh
 * is left untouched and the cost is the detector's. Vertices left without
 * faces by deleted faces are appended to removed. */
UntangleReport
untangle(NeuralMesh& mesh,
         const UntangleOptions& options,
         const Placement& place,
         std::vector<VertexId>& removed);

} // namespace sgc
} // namespace pcl
