/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * pcl_sgc_benchmark: measures the engine (Release, one thread) on a point file
 * or on a set of registered range scans (a Stanford .conf file), printing wall
 * time, peak memory, the time per training step split by phase, the winner
 * lookup's agreement with brute force, and the quality figures of the mesh.
 */
#include <pcl_sgc/engine.h>
#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/point_io.h>

#include <pcl/console/parse.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <sys/resource.h>

#include <chrono>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

void
printUsage(const char* program)
{
  pcl::console::print_info(
      "Usage: %s (-points FILE | -conf FILE.conf) [options]\n"
      "  -points FILE     samples from a .pcd/.ply/.xyz file\n"
      "  -conf FILE       Stanford range scans: 'bmesh FILE tx ty tz qi qj qk qr' lines,\n"
      "                   each scan mapped by p' = R(q)^T p + t\n"
      "  -vertices N      target vertex count (default 30000)\n"
      "  -check N         compare the winner with brute force every N steps (default 997)\n"
      "  -repeat N        timed runs; the one with the median wall time is reported (default 3)\n"
      "  -seed N          random seed (default 1)\n"
      "  -flip_interval N steps between local Delaunay checks (default: the library's)\n"
      "  -granularity 0|1 curvature-driven granularity adaption (default 0)\n"
      "  -topology 0|1   topology learning (default: the library's)\n"
      "  -equalize_density 0|1  resolution independent of sample density (default: the library's)\n"
      "  -sharp_features 0|1    creases and corners kept sharp (default: the library's)\n"
      "  -granularity_strength X  its strength (default: the library's)\n"
      "  -label TEXT      name of the input in the report\n"
      "  -report FILE     append a Markdown table row to FILE\n"
      "  -truth MESH      also score the mesh against the true surface MESH along its sharp\n"
      "                   edges (pcl_sgc::computeFeatureDistances, 30 degrees, band 1)\n"
      "  -feature_report FILE  with -truth: append a Markdown row of those scores to FILE\n"
      "  -save_samples F  also write the loaded samples to F (binary .pcd), e.g. the merged scans\n"
      "  -save_mesh F     also write the mesh of the timed run to F (.ply, .vtk, .obj or .stl)\n",
      program);
}

long
peakRssMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;
}

bool
loadRegisteredScans(const std::string& conf, pcl::sgc::Points& points, std::string& error)
{
  std::ifstream in(conf);
  if (!in) {
    error = "cannot open " + conf;
    return false;
  }
  const std::string dir = conf.substr(0, conf.find_last_of('/') + 1);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string kind, file;
    double tx, ty, tz, qi, qj, qk, qr;
    if (!(words >> kind >> file >> tx >> ty >> tz >> qi >> qj >> qk >> qr) || kind != "bmesh")
      continue;
    pcl::sgc::Points scan;
    if (!pcl::sgc::loadPoints(dir + file, scan, error))
      return false;
    const Eigen::Matrix3d r = Eigen::Quaterniond(qr, qi, qj, qk).normalized().toRotationMatrix();
    const Eigen::Vector3d t(tx, ty, tz);
    for (const auto& p : scan)
      points.push_back(r.transpose() * p + t);
  }
  if (points.empty()) {
    error = "no scans listed in " + conf;
    return false;
  }
  return true;
}

/** Prints (and appends to report_file, unless empty) the distances between
 * mesh and the true surface in truth_file along its sharp edges. */
bool
scoreAgainstTruth(const pcl::sgc::TriangleMesh& mesh,
                  const pcl::sgc::Points& samples,
                  const std::string& truth_file,
                  const std::string& label,
                  const pcl::sgc::Statistics& stats,
                  const std::string& report_file)
{
  std::string error;
  pcl::sgc::TriangleMesh truth;
  if (!pcl::sgc::loadTriangleMesh(truth_file, truth, error)) {
    pcl::console::print_error("cannot load the true surface: %s\n", error.c_str());
    return false;
  }
  const pcl::sgc::FeatureDistanceReport r =
      pcl::sgc::computeFeatureDistances(mesh, truth, samples);
  std::printf("%s", pcl::sgc::toText(r).c_str());
  if (report_file.empty())
    return true;
  const double h = r.mean_edge_length;
  char row[512];
  std::snprintf(row, sizeof(row), "| %s | %zu | %.3g | %.2f | %.2f | %.2f | %.3f | %.2f |\n",
                label.c_str(), stats.vertices, h, r.max_mesh_to_truth_near_features / h,
                r.max_feature_to_mesh / h, r.rms_feature_to_mesh / h, r.rms_mesh_to_truth / h,
                stats.seconds_total);
  std::ofstream(report_file, std::ios::app) << row;
  return true;
}

} // namespace

int
main(int argc, char** argv)
{
  if (pcl::console::find_switch(argc, argv, "-h") || argc < 2) {
    printUsage(argv[0]);
    return argc < 2 ? 1 : 0;
  }
  std::string points_file, conf_file, label, report, save_samples, save_mesh, truth_file,
      feature_report;
  int vertices = 30000, check = 997, seed = 1, flip_interval = -1, granularity = 0, topology = -1,
      equalize = -1, sharp = -1, repeat = 3;
  double strength = -1.0;
  pcl::console::parse_argument(argc, argv, "-points", points_file);
  pcl::console::parse_argument(argc, argv, "-conf", conf_file);
  pcl::console::parse_argument(argc, argv, "-vertices", vertices);
  pcl::console::parse_argument(argc, argv, "-check", check);
  pcl::console::parse_argument(argc, argv, "-seed", seed);
  pcl::console::parse_argument(argc, argv, "-flip_interval", flip_interval);
  pcl::console::parse_argument(argc, argv, "-granularity", granularity);
  pcl::console::parse_argument(argc, argv, "-topology", topology);
  pcl::console::parse_argument(argc, argv, "-equalize_density", equalize);
  pcl::console::parse_argument(argc, argv, "-sharp_features", sharp);
  pcl::console::parse_argument(argc, argv, "-repeat", repeat);
  pcl::console::parse_argument(argc, argv, "-granularity_strength", strength);
  pcl::console::parse_argument(argc, argv, "-label", label);
  pcl::console::parse_argument(argc, argv, "-report", report);
  pcl::console::parse_argument(argc, argv, "-save_samples", save_samples);
  pcl::console::parse_argument(argc, argv, "-save_mesh", save_mesh);
  pcl::console::parse_argument(argc, argv, "-truth", truth_file);
  pcl::console::parse_argument(argc, argv, "-feature_report", feature_report);

  pcl::sgc::Points samples;
  std::string error;
  const bool loaded = conf_file.empty() ? pcl::sgc::loadPoints(points_file, samples, error)
                                        : loadRegisteredScans(conf_file, samples, error);
  if (!loaded || vertices < 4 || check < 0) {
    pcl::console::print_error("%s\n", loaded ? "invalid -vertices or -check" : error.c_str());
    return 1;
  }
  if (!save_samples.empty()) {
    pcl::PointCloud<pcl::PointXYZ> cloud;
    for (const auto& p : samples)
      cloud.push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                    static_cast<float>(p.z())));
    if (pcl::io::savePCDFileBinary(save_samples, cloud) < 0) {
      pcl::console::print_error("cannot write %s\n", save_samples.c_str());
      return 1;
    }
  }
  if (label.empty())
    label = conf_file.empty() ? points_file : conf_file;

  pcl::sgc::Parameters parameters;
  parameters.target_vertices = static_cast<std::uint32_t>(vertices);
  parameters.seed = static_cast<std::uint64_t>(seed);
  parameters.granularity_adaption = granularity != 0;
  if (topology >= 0)
    parameters.topology_learning = topology != 0;
  if (equalize >= 0)
    parameters.equalize_density = equalize != 0;
  if (sharp >= 0)
    parameters.sharp_features = sharp != 0;
  if (strength >= 0.0)
    parameters.granularity_strength = strength;
  if (flip_interval >= 0)
    parameters.flip_interval = static_cast<std::uint32_t>(flip_interval);
  // Run 1: timing, repeated; the run with the median wall time is reported
  // (this machine's timings vary by 10 % and more from run to run).
  pcl::sgc::TriangleMesh mesh;
  pcl::sgc::Statistics stats;
  std::vector<pcl::sgc::Statistics> timed;
  for (int r = 0; r < std::max(repeat, 1); ++r) {
    pcl::sgc::Engine engine;
    engine.setParameters(parameters);
    engine.setSamples(samples);
    if (!engine.run(mesh, error)) {
      pcl::console::print_error("%s\n", error.c_str());
      return 1;
    }
    timed.push_back(engine.getStatistics());
  }
  std::sort(timed.begin(), timed.end(), [](const auto& a, const auto& b) {
    return a.seconds_total < b.seconds_total;
  });
  stats = timed[timed.size() / 2];
  const long peak_mb = peakRssMegabytes();
  if (!save_mesh.empty() &&
      !pcl::sgc::savePolygonMesh(save_mesh, pcl::sgc::toPolygonMesh(mesh), error)) {
    pcl::console::print_error("%s\n", error.c_str());
    return 1;
  }

  // Run 2: same seed, with the winner lookup checked against brute force.
  pcl::sgc::Statistics checked;
  if (check > 0) {
    pcl::sgc::Engine engine;
    engine.setParameters(parameters);
    engine.setSamples(samples);
    engine.setWinnerCheckInterval(static_cast<std::uint64_t>(check));
    pcl::sgc::TriangleMesh unused;
    engine.run(unused, error);
    checked = engine.getStatistics();
  }
  const pcl::sgc::MeshEvaluation eval = pcl::sgc::evaluateMesh(samples, mesh);
  const double exact = checked.winner_checks > 0 ? static_cast<double>(checked.winner_exact) /
                                                       static_cast<double>(checked.winner_checks)
                                                 : 0.0;
  const double us = 1e6 / static_cast<double>(std::max<std::uint64_t>(stats.steps, 1));
  const double rel_rms = eval.distance.rms_samples_to_mesh / eval.distance.bbox_longest_edge;

  std::printf("input            %s (%zu samples)\n", label.c_str(), stats.samples);
  std::printf("vertices/faces   %zu / %zu\n", stats.vertices, stats.faces);
  std::printf("wall time        %.3f s (train+output; median of %zu runs, %.3f to %.3f s), peak "
              "RSS %ld MB\n",
              stats.seconds_total, timed.size(), timed.front().seconds_total,
              timed.back().seconds_total, peak_mb);
  std::printf("steps            %llu (%llu settling), %llu splits, %llu collapses, %llu flips, "
              "%llu kd rebuilds\n",
              static_cast<unsigned long long>(stats.steps),
              static_cast<unsigned long long>(stats.settle_steps),
              static_cast<unsigned long long>(stats.splits),
              static_cast<unsigned long long>(stats.collapses),
              static_cast<unsigned long long>(stats.flips),
              static_cast<unsigned long long>(stats.index_rebuilds));
  std::printf("topology         %llu cut-outs (%llu vertices removed), %llu coalescings, %llu "
              "restarts%s\n",
              static_cast<unsigned long long>(stats.cut_outs),
              static_cast<unsigned long long>(stats.cut_vertices),
              static_cast<unsigned long long>(stats.coalescings),
              static_cast<unsigned long long>(stats.restarts),
              stats.topology_abandoned ? ", abandoned (growth stalled)" : "");
  std::printf("per step (us)    lookup %.3f, adaption %.3f, counters %.3f, flips %.3f, split %.3f, "
              "collapse %.3f; final fit %.3f s\n",
              stats.seconds_lookup * us, stats.seconds_adaption * us, stats.seconds_counters * us,
              stats.seconds_flips * us, stats.seconds_split * us, stats.seconds_collapse * us,
              stats.seconds_fit);
  std::printf("winner exact     %.4f (%llu of %llu checked steps)\n", exact,
              static_cast<unsigned long long>(checked.winner_exact),
              static_cast<unsigned long long>(checked.winner_checks));
  std::printf("%s", pcl::sgc::toText(eval).c_str());
  std::printf("RMS/size         %.3g\n", rel_rms);

  if (!truth_file.empty() &&
      !scoreAgainstTruth(mesh, samples, truth_file, label, stats, feature_report))
    return 1;
  if (!report.empty()) {
    std::ofstream out(report, std::ios::app);
    std::string genera;
    for (std::size_t c = 0; c < eval.topology.per_component.size() && c < 4; ++c)
      genera += (c == 0 ? "" : ", ") + std::to_string(eval.topology.per_component[c].genus);
    if (eval.topology.per_component.size() > 4)
      genera += ", …";
    char row[1024];
    std::snprintf(row, sizeof(row),
                  "| %s | %zu | %zu | %.2f | %ld | %.1f %% | %.1f %% | %.1f %% | %.1f %% | %.2e | "
                  "%.2f | %.1f %% | %.2f %% | %zu | %s | %zu |\n",
                  label.c_str(), stats.samples, stats.vertices, stats.seconds_total, peak_mb,
                  100.0 * eval.quality.delaunay_fraction,
                  100.0 * eval.quality.min_angle_30_fraction,
                  100.0 * eval.quality.valence6_fraction,
                  100.0 * eval.quality.valence_outside_5_7_fraction, rel_rms,
                  eval.quality.flat_to_curved_edge_ratio,
                  100.0 * eval.distance.samples_within_tenth_spacing_fraction, 100.0 * exact,
                  eval.topology.components, genera.c_str(), eval.topology.boundary_loops);
    out << row;
  }
  return 0;
}
