/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcl_sgc_evaluate.cpp
 * Evaluates a triangle mesh against the point cloud it was reconstructed from: topology,
 * triangle quality and two-sided distances (see pcl_sgc/mesh_metrics.h) and, given the true
 * surface, the distance to it along its sharp edges. The report goes to stdout; progress and
 * errors go to stderr, so `-json` output can be piped as is. */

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
                           "Usage: %s POINTS MESH [-json] [-truth TRUTH [-feature_angle DEG]]\n"
                           "  POINTS  samples: .pcd, .ply, .xyz or .txt\n"
                           "  MESH    triangle mesh: .ply, .vtk, .obj or .stl\n"
                           "  -json   print the report as one JSON object instead of text\n"
                           "  -truth TRUTH  also the distance from MESH to the true surface TRUTH (a\n"
                           "          mesh) near its sharp edges and everywhere (text only)\n"
                           "  -feature_angle DEG  angle between face normals from which an edge of\n"
                           "          TRUTH is sharp, (0, 180) (default 30)\n"
                           "  -h      print this help and exit\n",
                           program);
}

bool
takesValue(const std::string& option)
{
  return option == "-truth" || option == "-feature_angle";
}

/** The arguments that are neither options nor option values; false on an unknown option. */
bool
positionalArguments(int argc, char** argv, std::vector<std::string>& positional)
{
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument[0] != '-') {
      positional.push_back(argument);
    }
    else if (takesValue(argument)) {
      ++i;
    }
    else if (argument != "-json") {
      pcl::console::print_error("Unknown option %s (see -h).\n", argument.c_str());
      return false;
    }
  }
  return true;
}

/** Loads the true surface, unless no path is given. */
bool
loadTruth(const std::string& truth_path, pcl::sgc::TriangleMesh& truth)
{
  std::string error;
  if (truth_path.empty() || pcl::sgc::loadTriangleMesh(truth_path, truth, error))
    return true;
  pcl::console::print_error("Cannot load the true surface: %s\n", error.c_str());
  return false;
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
  if (!pcl::sgc::loadTriangleMesh(mesh_path, mesh, error)) {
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
  std::vector<std::string> positional;
  if (!positionalArguments(argc, argv, positional))
    return 1;
  if (positional.size() != 2) {
    pcl::console::print_error("Expected exactly two arguments, POINTS and MESH (see -h).\n");
    return 1;
  }
  const bool json = pcl::console::find_switch(argc, argv, "-json");
  std::string truth_path;
  double feature_angle = 30.0;
  pcl::console::parse_argument(argc, argv, "-truth", truth_path);
  pcl::console::parse_argument(argc, argv, "-feature_angle", feature_angle);
  if (json && !truth_path.empty()) {
    pcl::console::print_error("-truth prints text only; leave out -json (see -h).\n");
    return 1;
  }
  if (!(feature_angle > 0.0 && feature_angle < 180.0)) {
    pcl::console::print_error("-feature_angle must lie in (0, 180) (see -h).\n");
    return 1;
  }

  pcl::sgc::Points samples;
  pcl::sgc::TriangleMesh mesh;
  pcl::sgc::TriangleMesh truth;
  if (!loadTruth(truth_path, truth) || !loadInputs(positional[0], positional[1], samples, mesh))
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
  if (!truth_path.empty()) {
    const std::string features =
        pcl::sgc::toText(pcl::sgc::computeFeatureDistances(mesh, truth, samples, feature_angle));
    std::fputs(features.c_str(), stdout);
  }
  return 0;
}
