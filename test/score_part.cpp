/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/* Scores a mesh of a procedural part against its exact creases
 * (procedural_parts.h, scoreCreases()), for bench/creases.sh. Not installed.
 * Prints one line of text.
 * Usage: pcl_sgc_score_part capped_cylinder|cylinder_through_plate|filleted_box MESH */
#include <pcl_sgc/point_io.h>

#include "procedural_parts.h"

#include <cstdio>
#include <string>

int
main(int argc, char** argv)
{
  namespace t = pcl::sgc::test;
  t::Part part;
  if (argc != 3 || !t::partFromName(argv[1], part)) {
    std::fprintf(stderr, "Usage: %s capped_cylinder|cylinder_through_plate|filleted_box MESH\n", argv[0]);
    return 1;
  }
  pcl::sgc::TriangleMesh mesh;
  std::string error;
  if (!pcl::sgc::loadTriangleMesh(argv[2], mesh, error)) {
    std::fprintf(stderr, "Error: %s\n", error.c_str());
    return 1;
  }
  std::printf("%s\n", t::toText(t::scoreCreases(part, mesh)).c_str());
  return 0;
}
