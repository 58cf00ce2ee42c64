/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/types.h>

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

/** \file procedural_parts.h
 * Machined parts whose creases are curved (issue 21): a capped cylinder, a
 * cylinder through a plate and a box with one filleted edge, with exact
 * samplers, distance functions, their creases and a score of how a mesh
 * follows them. Units: the parts fit in [-1.5, 1.5]^3. */

namespace pcl {
namespace sgc {
namespace test {

enum class Part {
  capped_cylinder,        ///< radius 1, z in [-1, 1]
  cylinder_through_plate, ///< plate [-1.5, 1.5]^2 x [-0.25, 0.25], cylinder radius 0.5, z in [-1, 1]
  filleted_box            ///< [-1, 1]^3, the edge y = z = 1 rounded with radius 0.4
};

/** \brief The part named name ("capped_cylinder", ...); false when there is none. */
bool
partFromName(const std::string& name, Part& part);

/** \brief n points uniformly (by area) on the part's surface. */
Points
samplePart(Part part, std::size_t n, std::uint64_t seed);

/** \brief Distance from p to the part's surface: exact outside the solid and
 * inside the capped cylinder and the box; inside the plate and cylinder
 * where both overlap, a lower bound. */
double
partDistance(Part part, const Eigen::Vector3d& p);

/** \brief A point on a crease and the angle between the normals of the two
 * faces that meet there, in degrees. */
struct CreasePoint {
  Eigen::Vector3d position;
  double angle_degrees;
};

/** \brief Points along every crease of the part at most spacing apart,
 * none within margin of a corner (where three faces meet). */
std::vector<CreasePoint>
partCreases(Part part, double spacing, double margin);

/** \brief How a mesh follows the part's creases, lengths in mean edge lengths
 * of the mesh. */
struct CreaseScore {
  double mean_edge_length = 0.0;
  std::size_t crease_points = 0;
  /** \brief Largest distance from a crease point to the mesh. */
  double max_crease_to_mesh = 0.0;
  /** \brief Largest distance to the surface of a mesh vertex within one
   * mean edge length of a crease point. */
  double max_mesh_to_truth_near_creases = 0.0;
  /** \brief Over the crease points, the largest difference in degrees
   * between the crease's angle and the largest dihedral angle of the mesh
   * edges that pass within 0.35 mean edge lengths of it. */
  double max_dihedral_error = 0.0;
  Eigen::Vector3d worst_dihedral_point = Eigen::Vector3d::Zero(); ///< where it is largest
  /** \brief Crease points where that difference exceeds 15 degrees. */
  std::size_t points_off_by_15_degrees = 0;
  /** \brief The filleted box only: the largest dihedral angle of the mesh
   * edges on the middle of the fillet (away from its ends and its tangent
   * lines) and the largest distance of a vertex there from the surface;
   * 0 for the other parts. */
  double fillet_max_dihedral = 0.0;
  double fillet_max_distance = 0.0;
};

CreaseScore
scoreCreases(Part part, const TriangleMesh& mesh);

/** \brief The score as one line of text. */
std::string
toText(const CreaseScore& score);

} // namespace test
} // namespace sgc
} // namespace pcl
