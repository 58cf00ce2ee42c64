/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcl_sgc_evaluate.cpp
 * Evaluates a triangle mesh against the point cloud it was reconstructed from: topology,
 * triangle quality and two-sided distances (see pcl_sgc/mesh_metrics.h) and, given the true
 * surface, the distance to it along its sharp edges, and, given the sensor's position, the
 * share of the area the sensor sees edge-on. The report goes to stdout; progress and errors
 * go to stderr, so `-json` output can be piped as is. */

#include "common/command_line.h"

#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/point_io.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace apps = pcl::sgc::apps;

constexpr unsigned kMaxThreads = 1024; // as Parameters::num_threads

const apps::OptionTable&
optionTable()
{
  static const apps::OptionTable table{
      {"-json", 0, "", "print the report as one JSON object instead of text"},
      {"-sensor", 1, "S",
       "sensor position for the faces seen edge-on: auto (a\n"
       "PCD's VIEWPOINT, else the origin), none or X,Y,Z\n"
       "(default auto for an organized PCD, else none)"},
      {"-truth", 1, "TRUTH",
       "also the distance from MESH to the true surface TRUTH (a\n"
       "mesh) near its sharp edges and everywhere (text only)"},
      {"-feature_angle", 1, "DEG",
       "angle between face normals from which an edge of\n"
       "TRUTH is sharp, (0, 180) (default 30)"},
      {"-threads", 1, "N",
       "threads to use, [0, 1024]; 0 = every core (default 0);\n"
       "the report is the same for any number"}};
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
                           "Usage: %s POINTS MESH [-json] [-sensor S] [-truth TRUTH [-feature_angle DEG]]\n"
                           "       [-threads N]\n"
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
  pcl::sgc::MetricsOptions metrics;
  /** -sensor as given: auto, none or X,Y,Z; empty when not given. */
  std::string sensor;
};

/** X,Y,Z as three finite numbers; false otherwise. */
bool
parsePosition(const std::string& text, Eigen::Vector3d& position)
{
  std::istringstream in(text);
  std::string part;
  int count = 0;
  while (std::getline(in, part, ',')) {
    double value = 0.0;
    if (count == 3 || !apps::toDouble(part, value))
      return false;
    position[count++] = value;
  }
  return count == 3 && text.back() != ',';
}

/** Parses and checks the command line; false after printing the reason. */
bool
parseOptions(int argc, char** argv, Options& options)
{
  apps::CommandLine line;
  std::string error;
  if (!line.parse(argc, argv, optionTable(), {"POINTS", "MESH"}, error) ||
      !line.readNumber("-feature_angle", options.feature_angle, error) ||
      !line.readNumber("-threads", options.metrics.threads, error)) {
    pcl::console::print_error("Error: %s\n", error.c_str());
    return false;
  }
  options.points_path = line.positional()[0];
  options.mesh_path = line.positional()[1];
  options.json = line.has("-json");
  line.readText("-truth", options.truth_path);
  line.readText("-sensor", options.sensor);
  Eigen::Vector3d position;
  if (!options.sensor.empty() && options.sensor != "auto" && options.sensor != "none" &&
      !parsePosition(options.sensor, position)) {
    pcl::console::print_error(
        "Error: invalid value '%s' for -sensor (auto, none or X,Y,Z)\n", options.sensor.c_str());
    return false;
  }
  if (options.json && !options.truth_path.empty()) {
    pcl::console::print_error("-truth prints text only; leave out -json (see -h).\n");
    return false;
  }
  if (!(options.feature_angle > 0.0 && options.feature_angle < 180.0)) {
    pcl::console::print_error("-feature_angle must lie in (0, 180) (see -h).\n");
    return false;
  }
  if (options.metrics.threads > kMaxThreads) {
    pcl::console::print_error("Error: -threads must lie in [0, %u]\n", kMaxThreads);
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

/** Where the sensor stood, from -sensor and the loaded cloud: nothing for none (and by
 * default for a cloud that is not an organized PCD), the PCD's VIEWPOINT (the origin for
 * other formats) for auto. */
std::optional<Eigen::Vector3d>
sensorPosition(const std::string& sensor,
               const pcl::PCLPointCloud2& cloud,
               const Eigen::Vector3d& viewpoint)
{
  Eigen::Vector3d position = viewpoint;
  if (sensor == "none" || (sensor.empty() && cloud.height <= 1))
    return std::nullopt;
  if (sensor.empty() || sensor == "auto" || parsePosition(sensor, position))
    return position;
  return std::nullopt;
}

/** The finite points of cloud. */
pcl::sgc::Points
finitePoints(const pcl::PCLPointCloud2& cloud)
{
  pcl::sgc::Points all;
  pcl::sgc::getPoints(cloud, all);
  pcl::sgc::Points finite;
  finite.reserve(all.size());
  for (const Eigen::Vector3d& p : all)
    if (p.allFinite())
      finite.push_back(p);
  return finite;
}

/** The loaded samples and mesh, and where the sensor stood (if it is wanted). */
struct Inputs {
  pcl::sgc::Points samples;
  pcl::sgc::TriangleMesh mesh;
  std::optional<Eigen::Vector3d> sensor;
};

bool
loadInputs(const Options& options, Inputs& inputs)
{
  std::string error;
  pcl::console::TicToc timer;
  timer.tic();
  pcl::PCLPointCloud2 cloud;
  Eigen::Vector3d viewpoint;
  if (!pcl::sgc::loadPointCloud(options.points_path, cloud, viewpoint, error)) {
    pcl::console::print_error("Cannot load points: %s\n", error.c_str());
    return false;
  }
  inputs.samples = finitePoints(cloud);
  if (inputs.samples.empty()) {
    pcl::console::print_error("Cannot load points: %s: no finite points\n",
                              options.points_path.c_str());
    return false;
  }
  inputs.sensor = sensorPosition(options.sensor, cloud, viewpoint);
  if (!pcl::sgc::loadTriangleMesh(options.mesh_path, inputs.mesh, error)) {
    pcl::console::print_error("Cannot load mesh: %s\n", error.c_str());
    return false;
  }
  pcl::console::print_info(stderr,
                           "Loaded %zu samples, %zu vertices, %zu triangles in %.0f ms\n",
                           inputs.samples.size(),
                           inputs.mesh.vertices.size(),
                           inputs.mesh.triangles.size(),
                           timer.toc());
  return true;
}

/** Prints the evaluation of mesh against the samples and, given the true surface, the
 * distances near its sharp edges. */
void
printReport(const Options& options, const Inputs& inputs, const pcl::sgc::TriangleMesh& truth)
{
  const pcl::sgc::Points& samples = inputs.samples;
  const pcl::sgc::TriangleMesh& mesh = inputs.mesh;
  pcl::console::TicToc timer;
  timer.tic();
  const pcl::sgc::MeshEvaluation evaluation =
      inputs.sensor ? pcl::sgc::evaluateMesh(samples, mesh, *inputs.sensor, options.metrics)
                    : pcl::sgc::evaluateMesh(samples, mesh, options.metrics);
  pcl::console::print_info(stderr, "Evaluated in %.0f ms\n", timer.toc());
  const std::string report =
      options.json ? pcl::sgc::toJson(evaluation) + "\n" : pcl::sgc::toText(evaluation);
  std::fputs(report.c_str(), stdout);
  if (!options.truth_path.empty()) {
    const std::string features = pcl::sgc::toText(
        pcl::sgc::computeFeatureDistances(
        mesh, truth, samples, options.feature_angle, 1.0, options.metrics));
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
  Inputs inputs;
  pcl::sgc::TriangleMesh truth;
  if (!loadTruth(options.truth_path, truth) || !loadInputs(options, inputs))
    return 1;
  if (inputs.mesh.triangles.empty()) {
    pcl::console::print_error("Cannot evaluate: the mesh has no triangles.\n");
    return 1;
  }
  printReport(options, inputs, truth);
  return 0;
}
