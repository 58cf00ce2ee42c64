/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcl_sgc_evaluate.cpp
 * Evaluates a triangle mesh against the point cloud it was reconstructed from: topology,
 * triangle quality and two-sided distances (see pcl_sgc/mesh_metrics.h). The report goes to
 * stdout; progress and errors go to stderr, so `-json` output can be piped as is. */

#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/point_io.h>
#include <pcl/console/parse.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

void
printHelp(const char* program)
{
  pcl::console::print_info("Evaluate a mesh against the point samples it should represent.\n"
                           "Usage: %s POINTS MESH [-json]\n"
                           "  POINTS  samples: .pcd, .ply, .xyz or .txt\n"
                           "  MESH    triangle mesh: .ply, .vtk, .obj or .stl\n"
                           "  -json   print the report as one JSON object instead of text\n"
                           "  -h      print this help and exit\n",
                           program);
}

/** The arguments that are neither switches nor switch values (this tool has no valued option). */
std::vector<std::string>
positionalArguments(int argc, char** argv)
{
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i)
    if (argv[i][0] != '-')
      positional.emplace_back(argv[i]);
  return positional;
}

bool
loadInputs(const std::string& points_path,
           const std::string& mesh_path,
           pcl::sgc::Points& samples,
           pcl::sgc::TriangleMesh& mesh)
{
  std::string error;
  pcl::console::TicToc timer;
  timer.tic();
  if (!pcl::sgc::loadPoints(points_path, samples, error)) {
    pcl::console::print_error("Cannot load points: %s\n", error.c_str());
    return false;
  }
  pcl::PolygonMesh polygon_mesh;
  if (!pcl::sgc::loadPolygonMesh(mesh_path, polygon_mesh, error) ||
      !pcl::sgc::toTriangleMesh(polygon_mesh, mesh, error)) {
    pcl::console::print_error("Cannot load mesh: %s\n", error.c_str());
    return false;
  }
  pcl::console::print_info(stderr,
                           "Loaded %zu samples, %zu vertices, %zu triangles in %.0f ms\n",
                           samples.size(),
                           mesh.vertices.size(),
                           mesh.triangles.size(),
                           timer.toc());
  return true;
}

} // namespace

int
main(int argc, char** argv)
{
  if (pcl::console::find_switch(argc, argv, "-h") ||
      pcl::console::find_switch(argc, argv, "--help")) {
    printHelp(argv[0]);
    return 0;
  }
  const std::vector<std::string> positional = positionalArguments(argc, argv);
  if (positional.size() != 2) {
    pcl::console::print_error("Expected exactly two arguments, POINTS and MESH (see -h).\n");
    return 1;
  }
  const bool json = pcl::console::find_switch(argc, argv, "-json");
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument[0] == '-' && argument != "-json") {
      pcl::console::print_error("Unknown option %s (see -h).\n", argument.c_str());
      return 1;
    }
  }

  pcl::sgc::Points samples;
  pcl::sgc::TriangleMesh mesh;
  if (!loadInputs(positional[0], positional[1], samples, mesh))
    return 1;
  if (mesh.triangles.empty()) {
    pcl::console::print_error("Cannot evaluate: the mesh has no triangles.\n");
    return 1;
  }

  pcl::console::TicToc timer;
  timer.tic();
  const pcl::sgc::MeshEvaluation evaluation = pcl::sgc::evaluateMesh(samples, mesh);
  pcl::console::print_info(stderr, "Evaluated in %.0f ms\n", timer.toc());
  const std::string report =
      json ? pcl::sgc::toJson(evaluation) + "\n" : pcl::sgc::toText(evaluation);
  std::fputs(report.c_str(), stdout);
  return 0;
}
