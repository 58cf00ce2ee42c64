/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/types.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

/** \file procedural_shapes.h
 * Deterministic point samplers and mesh builders with known geometry and topology, for
 * tests. Every sampler is a pure function of its arguments (own splitmix64 generator, no
 * standard distributions), so results are identical on every platform. Distance functions
 * return the unsigned distance to the surface. */

namespace pcl {
namespace sgc {
namespace test {

/** \brief splitmix64 pseudo-random generator with a uniform [0, 1) double mapping. */
class SplitMix64 {
public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  /** \brief Next raw 64-bit value. */
  std::uint64_t
  next();

  /** \brief Uniform double in [0, 1) with 53 random bits. */
  double
  uniform();

  /** \brief Uniform double in [lo, hi). */
  double
  uniform(double lo, double hi);

private:
  std::uint64_t state_;
};

/** \brief The points moved by Gaussian noise of standard deviation sigma
 * along each axis (Box-Muller on SplitMix64). */
Points
withNoise(Points points, double sigma, std::uint64_t seed);

/** \brief n points uniform on the sphere of given radius and center. */
Points
sampleSphere(std::size_t n, double radius, const Eigen::Vector3d& center, std::uint64_t seed);

/** \brief n points uniform (by area, exact rejection sampling) on the origin-centred,
 * axis-aligned ellipsoid with semi-axes radii. */
Points
sampleEllipsoid(std::size_t n, const Eigen::Vector3d& radii, std::uint64_t seed);

/** \brief n points uniform (by area) on the torus around the z axis, centred at the origin,
 * with major radius R and tube radius r (R > r > 0). */
Points
sampleTorus(std::size_t n, double R, double r, std::uint64_t seed);

/** \brief About n points on a closed genus-2 surface: the union of two tori around the
 * z axis (major radius 1, tube radius 0.3) centred at x = -0.9 and x = +0.9, each
 * torus's points inside the other's tube dropped. */
Points
sampleDoubleTorus(std::size_t n, std::uint64_t seed);

/** \brief Points uniform by area on a closed genus-1 surface: the unit sphere at the origin
 * with a thin handle, the part outside the ball of a torus whose centre circle (radius 0.5,
 * in the x-z plane, centred at (1, 0, 0)) meets the sphere at x = 0.875, with tube radius
 * `tube` (< 0.2). n points are drawn on the whole sphere and torus at one density; sphere
 * points inside the tube and tube points inside the ball are dropped (n = 40,000 with tube
 * 0.1 keeps 37,540). The handle's centre arc outside the ball is about 1.82 long; the gap
 * between it and the sphere is 0.5 - tube. */
Points
sampleSphereWithHandle(std::size_t n, double tube, std::uint64_t seed);

/** \brief Three separate objects side by side along x: spheres of radius 0.5 at
 * x = -1.8 and x = 0 (n/4 points each) and a torus (major 0.6, tube 0.2) at x = 1.9
 * (n/2 points). Expected topology: components of genus 0, 0 and 1. */
Points
sampleSpheresAndTorus(std::size_t n, std::uint64_t seed);

/** \brief n points uniform on the surface of the origin-centred, axis-aligned cube. */
Points
sampleCube(std::size_t n, double edge, std::uint64_t seed);

/** \brief n points uniform on the square [-size/2, size/2]^2 in the plane z = 0. */
Points
samplePlanarPatch(std::size_t n, double size, std::uint64_t seed);

/** \brief Points on the unit sphere at the origin, `ratio` times as dense on the
 * side x > 0 as on the side x < 0: uniform points, those with x < 0 kept with
 * probability 1 / ratio, until n are kept. */
Points
sampleLopsidedSphere(std::size_t n, double ratio, std::uint64_t seed);

/** \brief A circular hole of sampleHoledPatch(), in its x-y coordinates. */
struct PatchHole {
  double x;
  double y;
  double radius;
};

/** \brief The three holes of sampleHoledPatch(), disjoint and inside the square. */
std::vector<PatchHole>
holedPatchHoles();

/** \brief Height of the wavy patch over (x, y): 0.1 sin(3x) cos(2y). */
double
wavyHeight(double x, double y);

/** \brief n points of an open wavy surface: (x, y) uniform on [-1, 1]^2 minus the
 * holes of holedPatchHoles(), z = wavyHeight(x, y). One component of genus 0 with
 * 4 boundary loops (the square's and the three holes'). */
Points
sampleHoledPatch(std::size_t n, std::uint64_t seed);

/** \brief Radius of the blob in the unit direction d: radius * (1 + low-order harmonics),
 * always within [0.6, 1.4] * radius, so the blob is star-shaped and closed (genus 0). */
double
blobRadius(const Eigen::Vector3d& direction, double radius);

/** \brief n points on the origin-centred blob: directions uniform on the sphere, each moved
 * to blobRadius(). NOT area-uniform (density varies by the local radius^2 and slope). */
Points
sampleBlob(std::size_t n, double radius, std::uint64_t seed);

/** \brief Exact distance to the sphere. */
double
sphereDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& center, double radius);

/** \brief Distance to the origin-centred ellipsoid, by bisection on the Lagrange multiplier
 * (converged to ~1e-12 relative; approximate only on the medial axis). */
double
ellipsoidDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& radii);

/** \brief Exact distance to the torus of sampleTorus(). */
double
torusDistance(const Eigen::Vector3d& p, double R, double r);

/** \brief Exact distance to the surface of the cube of sampleCube(). */
double
cubeDistance(const Eigen::Vector3d& p, double edge);

/** \brief Exact distance to the square of samplePlanarPatch(). */
double
planarPatchDistance(const Eigen::Vector3d& p, double size);

/** \brief Radial distance | |p| - blobRadius(p / |p|) | to the blob: an upper bound of the
 * true distance, close to it where the surface is nearly spherical. */
double
blobRadialDistance(const Eigen::Vector3d& p, double radius);

/** \brief Unit icosphere around the origin: 20 * 4^subdivisions outward-oriented faces,
 * unit normals. */
TriangleMesh
icosphere(int subdivisions);

/** \brief Open square grid on [0,1]^2 (z = 0) with n x n cells, each split along the same
 * diagonal; faces oriented towards +z; one boundary loop. */
TriangleMesh
gridPatch(int n);

/** \brief Torus around the z axis with nu x nv quads (each split in two), outward-oriented,
 * genus 1. */
TriangleMesh
torusMesh(int nu, int nv, double R = 1.0, double r = 0.35);

} // namespace test
} // namespace sgc
} // namespace pcl
