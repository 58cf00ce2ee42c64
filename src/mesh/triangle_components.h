/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/types.h>

#include <cstddef>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief Per vertex of mesh, a representative vertex shared by every vertex of its
 * connected component (two vertices are connected through a face); a vertex in no face
 * is its own. */
std::vector<std::size_t>
vertexComponents(const TriangleMesh& mesh);

} // namespace sgc
} // namespace pcl
