/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * pcl_sgc_benchmark: measures the engine (Release, one thread) on a point file
 * or on a set of registered range scans (a Stanford .conf file), printing wall
 * time, peak memory, the time per training step split by phase, the winner
 * lookup's agreement with brute force, and the quality figures of the mesh.
 */
#include "common/command_line.h"
#include "common/organized_fast_mesh.h"
#include "common/parameter_options.h"
#include "common/range_scans.h"
#include "common/sampled_input.h"

#include <pcl_sgc/engine.h>
#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/point_io.h>

#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace apps = pcl::sgc::apps;

const apps::OptionTable&
optionTable()
{
  static const apps::OptionTable table{
      {"-points", 1, "FILE",
       "samples from a .pcd/.ply/.xyz file; an organized one is meshed as\n"
       "a depth image (pcl::sgc::meshDepthImage)"},
      {"-conf", 1, "FILE",
       "Stanford range scans: 'bmesh FILE tx ty tz qi qj qk qr' lines,\n"
       "each scan mapped by p' = R(q)^T p + t"},
      {"-vertices", 1, "N", "target vertex count (default 30000)"},
      {"-check", 1, "N", "compare the winner with brute force every N steps (default 997)"},
      {"-repeat", 1, "N",
       "timed runs; the one with the median wall time is reported (default 3)"},
      {"-seed", 1, "N", "random seed (default 1)"},
      {"-threads", 1, "N", "threads to use; 0 = every core (default 0)"},
      {"-max_samples", 1, "N",
       "sample budget: a larger unorganized input is reduced to a uniform\n"
       "random subsample of N while it is read; 0 = automatic (default 0)"},
      {"-flip_interval", 1, "N", "steps between local Delaunay checks (default: the library's)"},
      {"-granularity", 1, "0|1", "curvature-driven granularity adaption (default 0)"},
      {"-topology", 1, "0|1", "topology learning (default: the library's)"},
      {"-equalize_density", 1, "0|1",
       "resolution independent of sample density (default: the library's)"},
      {"-sharp_features", 1, "0|1", "creases and corners kept sharp (default: the library's)"},
      {"-granularity_strength", 1, "X", "its strength (default: the library's)"},
      {"-depth_image", 1, "0|1",
       "mesh an organized -points file as a depth image (default: the library's)"},
      {"-label", 1, "TEXT", "name of the input in the report"},
      {"-report", 1, "FILE", "append a Markdown table row to FILE"},
      {"-truth", 1, "MESH",
       "also score the mesh against the true surface MESH along its sharp\n"
       "edges (pcl_sgc::computeFeatureDistances, 30 degrees, band 1)"},
      {"-feature_report", 1, "FILE", "with -truth: append a Markdown row of those scores to FILE"},
      {"-save_samples", 1, "F",
       "also write the loaded samples to F (binary .pcd), e.g. the merged scans"},
      {"-save_mesh", 1, "F",
       "also write the mesh of the timed run to F (.ply, .vtk, .obj or .stl)"},
      {"-save_ofm", 1, "F",
       "with a depth image: also write pcl::OrganizedFastMesh's mesh of it to F"}};
  return table;
}

void
printUsage(const char* program)
{
  pcl::console::print_info("Usage: %s (-points FILE | -conf FILE.conf) [options]\n%s",
                           program,
                           apps::helpRows(apps::helpRows(optionTable()), 16).c_str());
}

/** What the command line asks for. */
struct Options {
  std::string points_file, conf_file, label, report, save_samples, save_mesh, truth_file,
      feature_report, save_ofm;
  std::uint32_t repeat = 3;
  std::uint64_t check = 997;
  pcl::sgc::Parameters parameters;
};

/** Parses the command line; the engine's parameters start from the library's defaults, with
 * 30000 vertices, seed 1 and no granularity adaption unless asked for. */
bool
parseOptions(int argc, char** argv, Options& options, std::string& error)
{
  apps::CommandLine line;
  if (!line.parse(argc, argv, optionTable(), {}, error))
    return false;
  for (const auto& [name, target] :
       {std::pair<const char*, std::string*>{"-points", &options.points_file},
        {"-conf", &options.conf_file},
        {"-label", &options.label},
        {"-report", &options.report},
        {"-save_samples", &options.save_samples},
        {"-save_mesh", &options.save_mesh},
        {"-save_ofm", &options.save_ofm},
        {"-truth", &options.truth_file},
        {"-feature_report", &options.feature_report}})
    line.readText(name, *target);
  pcl::sgc::Parameters& p = options.parameters;
  p.target_vertices = 30000;
  p.seed = 1;
  p.granularity_adaption = false;
  return line.readNumber("-check", options.check, error) &&
         line.readNumber("-repeat", options.repeat, error) &&
         apps::readParameters(line, p, error);
}

long
peakRssMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;
}

/** Prints (and appends to report_file, unless empty) the distances between
 * mesh and the true surface in truth_file along its sharp edges. */
bool
scoreAgainstTruth(const pcl::sgc::TriangleMesh& mesh,
                  const pcl::sgc::Points& samples,
                  const std::string& truth_file,
                  const std::string& label,
                  const pcl::sgc::Statistics& stats,
                  const pcl::sgc::MetricsOptions& metrics,
                  const std::string& report_file)
{
  std::string error;
  pcl::sgc::TriangleMesh truth;
  if (!pcl::sgc::loadTriangleMesh(truth_file, truth, error)) {
    pcl::console::print_error("cannot load the true surface: %s\n", error.c_str());
    return false;
  }
  const pcl::sgc::FeatureDistanceReport r =
      pcl::sgc::computeFeatureDistances(mesh, truth, samples, 30.0, 1.0, metrics); // the defaults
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

/** The samples of -points or, when given, of the scans listed in -conf, within the sample
 * budget (an unorganized -points file read in one pass); also written to -save_samples
 * (binary .pcd) when asked for. */
bool
loadSamples(Options& options,
            pcl::sgc::Points& samples,
            pcl::sgc::DepthImage& depth,
            std::string& error)
{
  bool organized = false;
  pcl::sgc::PointFileHeader header;
  if (options.conf_file.empty() &&
      !pcl::sgc::readPointFileHeader(options.points_file, header, error))
    return false;
  if (options.conf_file.empty() && options.parameters.depth_image && header.height > 1 &&
      pcl::sgc::loadDepthImage(options.points_file, depth, organized, error)) {
    for (const Eigen::Vector3d& p : depth.points)
      if (p.allFinite())
        samples.push_back(p);
  }
  else if (organized)
    return false;
  else if (!options.conf_file.empty()) {
    if (!apps::loadRangeScans(options.conf_file, samples, error))
      return false;
    apps::applySampleBudget(samples, options.parameters);
  }
  else if (header.height > 1) { // an organized frame is never subsampled
    if (!pcl::sgc::loadPoints(options.points_file, samples, error))
      return false;
  }
  else {
    pcl::sgc::PointFileStatistics statistics;
    if (!apps::readSampledPoints(
            options.points_file, header, options.parameters, samples, statistics, error))
      return false;
  }
  if (options.parameters.target_vertices < 4) {
    error = "invalid -vertices or -check";
    return false;
  }
  if (options.save_samples.empty())
    return true;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (const auto& p : samples)
    cloud.push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                  static_cast<float>(p.z())));
  if (pcl::io::savePCDFileBinary(options.save_samples, cloud) < 0) {
    error = "cannot write " + options.save_samples;
    return false;
  }
  return true;
}

/** Run 1: timing, repeated; the run with the median wall time is reported (this machine's
 * timings vary by 10 % and more from run to run). timed holds every run's statistics,
 * fastest first. */
bool
timedRuns(const Options& options,
          const pcl::sgc::Points& samples,
          const pcl::sgc::DepthImage& depth,
          pcl::sgc::TriangleMesh& mesh,
          std::vector<pcl::sgc::Statistics>& timed,
          std::string& error)
{
  for (std::uint32_t r = 0; r < std::max<std::uint32_t>(options.repeat, 1); ++r) {
    if (depth.width > 0) {
      timed.emplace_back();
      if (!pcl::sgc::meshDepthImage(depth, options.parameters, mesh, timed.back(), error))
        return false;
      continue;
    }
    pcl::sgc::Engine engine;
    engine.setParameters(options.parameters);
    engine.setSamples(samples);
    if (!engine.run(mesh, error))
      return false;
    timed.push_back(engine.getStatistics());
  }
  std::sort(timed.begin(), timed.end(), [](const auto& a, const auto& b) {
    return a.seconds_total < b.seconds_total;
  });
  return true;
}

/** Run 2: same seed, with the winner lookup checked against brute force (none when
 * options.check is 0). */
pcl::sgc::Statistics
checkedRun(const Options& options, const pcl::sgc::Points& samples)
{
  if (options.check == 0)
    return {};
  pcl::sgc::Engine engine;
  engine.setParameters(options.parameters);
  engine.setSamples(samples);
  engine.setWinnerCheckInterval(options.check);
  pcl::sgc::TriangleMesh unused;
  std::string error;
  engine.run(unused, error);
  return engine.getStatistics();
}

/** The median wall time of pcl::OrganizedFastMesh on the depth image, run as
 * pcl_sgc_compare runs it, repeat times in this process: the peer of the depth-image mode
 * measured beside it. */
double
organizedFastMeshSeconds(const pcl::sgc::DepthImage& depth, std::uint32_t repeat, pcl::PolygonMesh& mesh)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>(depth.width, depth.height));
  for (std::size_t i = 0; i < depth.points.size(); ++i)
    (*cloud)[i].getVector3fMap() = depth.points[i].cast<float>();
  cloud->is_dense = false;
  std::vector<double> seconds;
  for (std::uint32_t r = 0; r < std::max<std::uint32_t>(repeat, 1); ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    mesh = apps::organizedFastMesh(cloud);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds[seconds.size() / 2];
}

/** The measurements behind a report. */
struct Measurements {
  std::string label;
  std::vector<pcl::sgc::Statistics> timed; ///< fastest first
  pcl::sgc::Statistics stats;              ///< of the median run
  pcl::sgc::Statistics checked;            ///< of the checked run
  long peak_mb = 0;
  pcl::sgc::MeshEvaluation eval;
  double exact = 0.0;   ///< fraction of checked steps whose winner was exact
  double rel_rms = 0.0; ///< RMS sample-to-mesh distance over the longest bounding-box edge
};

void
printMeasurements(const Measurements& m)
{
  const pcl::sgc::Statistics& stats = m.stats;
  const double us = 1e6 / static_cast<double>(std::max<std::uint64_t>(stats.steps, 1));
  std::printf("input            %s (%zu samples)\n", m.label.c_str(), stats.samples);
  std::printf("vertices/faces   %zu / %zu\n", stats.vertices, stats.faces);
  std::printf("wall time        %.3f s (train+output; median of %zu runs, %.3f to %.3f s), peak "
              "RSS %ld MB\n",
              stats.seconds_total, m.timed.size(), m.timed.front().seconds_total,
              m.timed.back().seconds_total, m.peak_mb);
  std::printf("steps            %llu (%llu settling), %llu splits, %llu collapses, %llu flips, "
              "%llu kd rebuilds\n",
              static_cast<unsigned long long>(stats.steps),
              static_cast<unsigned long long>(stats.settle_steps),
              static_cast<unsigned long long>(stats.splits),
              static_cast<unsigned long long>(stats.collapses),
              static_cast<unsigned long long>(stats.flips),
              static_cast<unsigned long long>(stats.index_rebuilds));
  std::printf("topology         %llu cut-outs (%llu vertices removed), %llu coalescings, %llu "
              "small handles removed, %llu restarts%s\n",
              static_cast<unsigned long long>(stats.cut_outs),
              static_cast<unsigned long long>(stats.cut_vertices),
              static_cast<unsigned long long>(stats.coalescings),
              static_cast<unsigned long long>(stats.small_handles),
              static_cast<unsigned long long>(stats.restarts),
              stats.topology_abandoned ? ", abandoned (growth stalled)" : "");
  std::printf("per step (us)    lookup %.3f, adaption %.3f, counters %.3f, flips %.3f, split %.3f, "
              "collapse %.3f; granularity %.3f s, features %.3f s, final fit %.3f s, untangle "
              "%.3f s\n",
              stats.seconds_lookup * us, stats.seconds_adaption * us, stats.seconds_counters * us,
              stats.seconds_flips * us, stats.seconds_split * us, stats.seconds_collapse * us,
              stats.seconds_granularity, stats.seconds_features, stats.seconds_fit,
              stats.seconds_untangle);
  std::printf("winner exact     %.4f (%llu of %llu checked steps)\n", m.exact,
              static_cast<unsigned long long>(m.checked.winner_exact),
              static_cast<unsigned long long>(m.checked.winner_checks));
  std::printf("%s", pcl::sgc::toText(m.eval).c_str());
  std::printf("RMS/size         %.3g\n", m.rel_rms);
}

/** Appends the Markdown row of the measurements to report_file. */
void
appendReportRow(const Measurements& m, const std::string& report_file)
{
  const pcl::sgc::MeshEvaluation& eval = m.eval;
  std::ofstream out(report_file, std::ios::app);
  std::string genera;
  for (std::size_t c = 0; c < eval.topology.per_component.size() && c < 4; ++c)
    genera += (c == 0 ? "" : ", ") + std::to_string(eval.topology.per_component[c].genus);
  if (eval.topology.per_component.size() > 4)
    genera += ", …";
  char row[1024];
  std::snprintf(row, sizeof(row),
                "| %s | %zu | %zu | %.2f | %ld | %.1f %% | %.1f %% | %.1f %% | %.1f %% | %.2e | "
                "%.2f | %.1f %% | %.2f %% | %zu | %s | %zu |\n",
                m.label.c_str(), m.stats.samples, m.stats.vertices, m.stats.seconds_total,
                m.peak_mb, 100.0 * eval.quality.delaunay_fraction,
                100.0 * eval.quality.min_angle_30_fraction,
                100.0 * eval.quality.valence6_fraction,
                100.0 * eval.quality.valence_outside_5_7_fraction, m.rel_rms,
                eval.quality.flat_to_curved_edge_ratio,
                100.0 * eval.distance.samples_within_tenth_spacing_fraction, 100.0 * m.exact,
                eval.topology.components, genera.c_str(), eval.topology.boundary_loops);
  out << row;
}

} // namespace

int
main(int argc, char** argv)
{
  if (apps::answeredInfoOption(argc, argv, printUsage))
    return 0;
  if (argc < 2) {
    printUsage(argv[0]);
    return 1;
  }
  Options options;
  pcl::sgc::Points samples;
  pcl::sgc::DepthImage depth; // an organized input, meshed as a depth image
  pcl::sgc::TriangleMesh mesh;
  Measurements m;
  std::string error;
  if (!parseOptions(argc, argv, options, error) || !loadSamples(options, samples, depth, error) ||
      !timedRuns(options, samples, depth, mesh, m.timed, error)) {
    pcl::console::print_error("%s\n", error.c_str());
    return 1;
  }
  m.label = !options.label.empty()       ? options.label
            : options.conf_file.empty() ? options.points_file
                                        : options.conf_file;
  m.stats = m.timed[m.timed.size() / 2];
  m.peak_mb = peakRssMegabytes();
  if (!options.save_mesh.empty() &&
      !pcl::sgc::savePolygonMesh(options.save_mesh, pcl::sgc::toPolygonMesh(mesh), error)) {
    pcl::console::print_error("%s\n", error.c_str());
    return 1;
  }
  if (depth.width == 0) // a depth image's networks train over the image: nothing to check in space
    m.checked = checkedRun(options, samples);
  pcl::sgc::MetricsOptions metrics;
  metrics.threads = options.parameters.num_threads;
  m.eval = pcl::sgc::evaluateMesh(samples, mesh, metrics);
  m.exact = m.checked.winner_checks > 0 ? static_cast<double>(m.checked.winner_exact) /
                                              static_cast<double>(m.checked.winner_checks)
                                        : 0.0;
  m.rel_rms = m.eval.distance.rms_samples_to_mesh / m.eval.distance.bbox_longest_edge;
  printMeasurements(m);
  if (depth.width > 0) {
    pcl::PolygonMesh ofm_mesh;
    const double ofm = organizedFastMeshSeconds(depth, options.repeat, ofm_mesh);
    std::printf("OrganizedFastMesh %.3f s (median of %u runs in this process, %zu vertices); "
                "depth image / OrganizedFastMesh %.1f\n",
                ofm, std::max<std::uint32_t>(options.repeat, 1),
                std::size_t(ofm_mesh.cloud.width) * ofm_mesh.cloud.height, m.stats.seconds_total / ofm);
    if (!options.save_ofm.empty() && !pcl::sgc::savePolygonMesh(options.save_ofm, ofm_mesh, error)) {
      pcl::console::print_error("%s\n", error.c_str());
      return 1;
    }
  }
  if (!options.truth_file.empty() &&
      !scoreAgainstTruth(mesh, samples, options.truth_file, m.label, m.stats, metrics,
                         options.feature_report))
    return 1;
  if (!options.report.empty())
    appendReportRow(m, options.report);
  return 0;
}
