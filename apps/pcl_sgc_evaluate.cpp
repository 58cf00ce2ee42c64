/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcl_sgc_evaluate.cpp
 * Evaluates a triangle mesh against the point cloud it was reconstructed from: topology,
 * triangle quality and two-sided distances (see pcl_sgc/mesh_metrics.h) and, given the true
 * surface, the distance to it along its sharp edges. The report goes to stdout; progress and
 * errors go to stderr, so `-json` output can be piped as is. */

#include "common/command_line.h"

#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/point_io.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

namespace apps = pcl::sgc::apps;

const apps::OptionTable&
optionTable()
{
  static const apps::OptionTable table{
      {"-json", 0, "", "print the report as one JSON object instead of text"},
      {"-truth", 1, "TRUTH",
       "also the distance from MESH to the true surface TRUTH (a\n"
       "mesh) near its sharp edges and everywhere (text only)"},
      {"-feature_angle", 1, "DEG",
       "angle between face normals from which an edge of\n"
       "TRUTH is sharp, (0, 180) (default 30)"}};
  return table;
}

void
printHelp(const char* program)
{
  std::vector<apps::HelpRow> rows{{"POINTS", "samples: .pcd, .ply, .xyz or .txt"},
                                  {"MESH", "triangle mesh: .ply, .vtk, .obj or .stl"}};
  for (const apps::HelpRow& row : apps::helpRows(optionTable()))
    rows.push_back(row);
  pcl::console::print_info("Evaluate a mesh against the point samples it should represent.\n"
                           "Usage: %s POINTS MESH [-json] [-truth TRUTH [-feature_angle DEG]]\n"
                           "%s",
                           program,
                           apps::helpRows(rows, 7).c_str());
}

/** What the command line asks for. */
struct Options {
  std::string points_path;
  std::string mesh_path;
  bool json = false;
  std::string truth_path; ///< empty: no true surface
  double feature_angle = 30.0;
};

/** Parses and checks the command line; false after printing the reason. */
bool
parseOptions(int argc, char** argv, Options& options)
{
  apps::CommandLine line;
  std::string error;
  if (!line.parse(argc, argv, optionTable(), {"POINTS", "MESH"}, error) ||
      !line.readNumber("-feature_angle", options.feature_angle, error)) {
    pcl::console::print_error("Error: %s\n", error.c_str());
    return false;
  }
  options.points_path = line.positional()[0];
  options.mesh_path = line.positional()[1];
  options.json = line.has("-json");
  line.readText("-truth", options.truth_path);
  if (options.json && !options.truth_path.empty()) {
    pcl::console::print_error("-truth prints text only; leave out -json (see -h).\n");
    return false;
  }
  if (!(options.feature_angle > 0.0 && options.feature_angle < 180.0)) {
    pcl::console::print_error("-feature_angle must lie in (0, 180) (see -h).\n");
    return false;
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

/** Prints the evaluation of mesh against the samples and, given the true surface, the
 * distances near its sharp edges. */
void
printReport(const Options& options,
            const pcl::sgc::Points& samples,
            const pcl::sgc::TriangleMesh& mesh,
            const pcl::sgc::TriangleMesh& truth)
{
  pcl::console::TicToc timer;
  timer.tic();
  const pcl::sgc::MeshEvaluation evaluation = pcl::sgc::evaluateMesh(samples, mesh);
  pcl::console::print_info(stderr, "Evaluated in %.0f ms\n", timer.toc());
  const std::string report =
      options.json ? pcl::sgc::toJson(evaluation) + "\n" : pcl::sgc::toText(evaluation);
  std::fputs(report.c_str(), stdout);
  if (!options.truth_path.empty()) {
    const std::string features = pcl::sgc::toText(
        pcl::sgc::computeFeatureDistances(mesh, truth, samples, options.feature_angle));
    std::fputs(features.c_str(), stdout);
  }
}

} // namespace

int
main(int argc, char** argv)
{
  if (apps::answeredInfoOption(argc, argv, printHelp))
    return 0;
  Options options;
  if (!parseOptions(argc, argv, options))
    return 1;
  pcl::sgc::Points samples;
  pcl::sgc::TriangleMesh mesh;
  pcl::sgc::TriangleMesh truth;
  if (!loadTruth(options.truth_path, truth) ||
      !loadInputs(options.points_path, options.mesh_path, samples, mesh))
    return 1;
  if (mesh.triangles.empty()) {
    pcl::console::print_error("Cannot evaluate: the mesh has no triangles.\n");
    return 1;
  }
  printReport(options, samples, mesh, truth);
  return 0;
}
