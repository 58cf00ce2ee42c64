/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "mesh/neural_mesh.h"
#include <pcl_sgc/types.h>

namespace pcl {
namespace sgc {
namespace test {

/** \brief A NeuralMesh with the vertices and triangles of m (same ids). */
NeuralMesh
toNeuralMesh(const TriangleMesh& m);

/** \brief The live part of mesh as a compact indexed triangle mesh. */
TriangleMesh
toTriangleMesh(const NeuralMesh& mesh);

} // namespace test
} // namespace sgc
} // namespace pcl
