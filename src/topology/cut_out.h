/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "mesh/neural_mesh.h"
#include <pcl_sgc/parameters.h>

#include <vector>

namespace pcl {
namespace sgc {

/** \brief Footnote 1 of the paper: a triangle is acute-angled when its area
 * over the area of the equilateral triangle on its longest edge is below
 * epsilon_acute. */
bool
isAcuteTriangle(const NeuralMesh& mesh, FaceId f, float epsilon_acute);

/** \brief Number of acute-angled triangles at v. */
unsigned
acuteTriangleCount(const NeuralMesh& mesh, VertexId v, float epsilon_acute);

/** \brief The degenerate-region criterion of §2.2.2: v's valence is above
 * degenerate_valence, v has at least degenerate_acute acute triangles, and
 * more than degenerate_neighbours of its neighbours meet one of the two. */
bool
isDegenerateRegion(const NeuralMesh& mesh, VertexId v, const Parameters& p);

/** \brief Aggressive cut-out: deletes v with all its faces, then cures the
 * boundary left behind. Every vertex removed on the way is appended to
 * removed. The mesh is manifold again afterwards. */
void
aggressiveCutOut(NeuralMesh& mesh, VertexId v, const Parameters& p, std::vector<VertexId>& removed);

/** \brief Boundary curing (§2.2.2) from the given vertices outwards: needle
 * eyes keep their largest fan, spikes (boundary vertices of valence 2) and
 * nasty vertices (at least nasty_acute acute triangles and valence above
 * nasty_valence, on the boundary) are deleted, and the vertices around every
 * deletion are examined in turn (the multiple boundary search-through). The
 * paper's bridge (Fig. 11: a face with one edge on a 3-vertex hole and another
 * on a second boundary) is a needle eye at the corner those two edges share,
 * whose smallest fan is the bridge face alone: it is deleted here, and
 * coalescing closes the merged hole. */
/** \brief Deletes the faces of every fan of needle eye v (fanCount(v) > 1)
 * except the largest, appending their corners to corners and the vertices
 * left without faces to removed. */
void
deleteSmallerFans(NeuralMesh& mesh,
                  VertexId v,
                  std::vector<VertexId>& corners,
                  std::vector<VertexId>& removed);

void
cureBoundaries(NeuralMesh& mesh,
               std::vector<VertexId> candidates,
               const Parameters& p,
               std::vector<VertexId>& removed);

} // namespace sgc
} // namespace pcl
