/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/* Writes a procedural shape's samples (procedural_shapes.h, procedural_parts.h)
 * as x y z text, for bench/topology_seeds.sh and bench/creases.sh. Not installed.
 * Usage: pcl_sgc_make_shape SHAPE N SEED OUT.xyz
 *   SHAPE: double_torus | lopsided_sphere (20:1 between halves) | torus | thin_torus (tube
 *          radius 0.1) | sphere_with_handle (tube radius 0.1) | sphere | cube |
 *          capped_cylinder | cylinder_through_plate | filleted_box */
#include "procedural_parts.h"
#include "procedural_shapes.h"

#include <cstdio>
#include <cstdlib>
#include <string>

int
main(int argc, char** argv)
{
  if (argc != 5) {
    std::fprintf(stderr,
                 "Usage: %s double_torus|lopsided_sphere|torus|thin_torus|sphere_with_handle|sphere|cube|"
                 "capped_cylinder|"
                 "cylinder_through_plate|filleted_box N SEED OUT.xyz\n",
                 argv[0]);
    return 1;
  }
  namespace t = pcl::sgc::test;
  const std::string shape = argv[1];
  const std::size_t n = std::strtoul(argv[2], nullptr, 10);
  const std::uint64_t seed = std::strtoull(argv[3], nullptr, 10);
  pcl::sgc::Points points;
  t::Part part;
  if (t::partFromName(shape, part))
    points = t::samplePart(part, n, seed);
  else if (shape == "double_torus")
    points = t::sampleDoubleTorus(n, seed);
  else if (shape == "lopsided_sphere")
    points = t::sampleLopsidedSphere(n, 20.0, seed);
  else if (shape == "torus")
    points = t::sampleTorus(n, 1.0, 0.35, seed);
  else if (shape == "thin_torus")
    points = t::sampleTorus(n, 1.0, 0.1, seed);
  else if (shape == "sphere_with_handle")
    points = t::sampleSphereWithHandle(n, 0.1, seed);
  else if (shape == "sphere")
    points = t::sampleSphere(n, 1.0, Eigen::Vector3d::Zero(), seed);
  else if (shape == "cube")
    points = t::sampleCube(n, 1.0, seed);
  else {
    std::fprintf(stderr, "Error: unknown shape '%s'\n", argv[1]);
    return 1;
  }
  std::FILE* out = std::fopen(argv[4], "w");
  if (out == nullptr) {
    std::fprintf(stderr, "Error: cannot write %s\n", argv[4]);
    return 1;
  }
  for (const Eigen::Vector3d& p : points)
    std::fprintf(out, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
  return std::fclose(out) == 0 ? 0 : 1;
}
