/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief A point set in double precision (input samples, or mesh vertices). */
using Points = std::vector<Eigen::Vector3d, Eigen::aligned_allocator<Eigen::Vector3d>>;

/** \brief A triangle as three indices into a vertex array, counter-clockwise
 * seen from outside (right-hand rule gives the outward normal). */
using Triangle = std::array<std::uint32_t, 3>;

/** \brief A compact, indexed triangle mesh: the engine's output and the input
 * of the evaluation functions. Every vertex is referenced by a triangle. */
struct TriangleMesh {
  Points vertices;                 ///< vertex positions, input units
  Points normals;                  ///< unit vertex normals (same size as vertices, or empty)
  std::vector<Triangle> triangles; ///< oriented triangles
};

} // namespace sgc
} // namespace pcl
