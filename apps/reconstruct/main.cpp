/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file main.cpp
 * pcl_sgc_reconstruct: reconstructs a triangle mesh from a point cloud (or a set of Stanford
 * range scans) with pcl::SmartGrowingCells, on the point type that carries the cloud's
 * colour, intensity and normals, in a local frame that keeps float32 coordinates precise.
 * The summary goes to stdout; the progress bar (only when stderr is a
 * terminal) and errors go to stderr. On any failure the tool prints a one-line
 * reason, exits with a non-zero code and writes no output file. */

#include "common/cloud_conversion.h"
#include "common/command_line.h"
#include "common/parameter_options.h"
#include "common/range_scans.h"
#include "common/sampled_input.h"
#include "reconstruction.h"

#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/parameters.h>
#include <pcl_sgc/point_io.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace apps = pcl::sgc::apps;

using pcl::console::print_error;
using pcl::console::print_info;

/** print_value() when informational output is enabled (print_value ignores -q). */
template <typename... Args>
void
print_value(const char* format, Args... args)
{
  if (pcl::console::isVerbosityLevelEnabled(pcl::console::L_INFO))
    pcl::console::print_value(format, args...);
}

/** The options with their help; the defaults shown are those of pcl::sgc::Parameters. */
apps::OptionTable
optionTable()
{
  const pcl::sgc::Parameters d;
  using apps::format;
  return {
      {"-vertices", 1, "N",
       format("vertices to grow to; 0 = from the input size (default %u)", d.target_vertices)},
      {"-seed", 1, "N",
       format("seed of the random sample order (default %llu)",
              static_cast<unsigned long long>(d.seed))},
      {"-threads", 1, "N", "threads to use; 0 = every core (default 0)"},
      {"-max_samples", 1, "N",
       "sample budget: a larger unorganized input is reduced to a\n"
       "uniform random subsample of N while it is read; 0 = automatic,\n"
       "16 per target vertex, at least 2,000,000 (default 0)"},
      {"-epsilon_winner", 1, "X",
       format("winner learning rate, (0, 1] (default %g)", d.epsilon_winner)},
      {"-epsilon_neighbour", 1, "X",
       format("neighbour smoothing, [0, 1] (default %g)", d.epsilon_neighbour)},
      {"-steps_per_split", 1, "N",
       format("training steps per vertex split, >= 1 (default %u)", d.steps_per_split)},
      {"-splits_per_collapse", 1, "N",
       format("splits per edge-collapse pass, >= 1 (default %u)", d.splits_per_collapse)},
      {"-min_resource", 1, "X",
       format("relative counter below which vertices go, [0, 1) (default %g)", d.min_resource)},
      {"-counter_memory", 1, "X",
       format("signal counter memory in wins per vertex, >= 1 (default %g)", d.counter_memory)},
      {"-settle_steps", 1, "X",
       format("settling steps per vertex, >= 0 (default %g)", d.settle_steps_per_vertex)},
      {"-settle_smoothing", 1, "X",
       format("settling tangential smoothing, [0, 1] (default %g)", d.settle_smoothing)},
      {"-settle_decay", 1, "X",
       format("learning-rate decay over settling, (0, 1] (default %g)", d.settle_decay)},
      {"-fit_iterations", 1, "N",
       format("rounds of the final fit, [0, 100] (default %u)", d.fit_iterations)},
      {"-flip_interval", 1, "N",
       format("steps between Delaunay flip checks, 0 = off (default %u)", d.flip_interval)},
      {"-granularity", 1, "0|1",
       format("curvature-driven granularity adaption (default %d)",
              d.granularity_adaption ? 1 : 0)},
      {"-granularity_strength", 1, "X",
       format("its strength, [0, 100] (default %g)", d.granularity_strength)},
      {"-surface", 1, "auto|closed|sheet",
       "initial surface; auto = a sheet for depth images and\n"
       "one-layer clouds, else closed (default auto)"},
      {"-depth_image", 1, "0|1",
       format("mesh an organized cloud as a depth image: vertices on the\n"
              "pixel rays, cut at depth jumps, never self-intersecting\n"
              "(default %d; -sor and -voxel make the cloud unorganized)",
              d.depth_image ? 1 : 0)},
      {"-depth_noise_model", 1, "structured_light|stereo|time_of_flight",
       "how a depth image's noise grows with depth z: sigma = A z^2\n"
       "(structured light, stereo) or A (time of flight)\n"
       "(default structured_light)"},
      {"-depth_noise", 1, "A",
       "its coefficient in input units, e.g. 1.4e-3 for a Kinect v1 in\n"
       "metres; 0 = estimated from the frame (default 0)"},
      {"-equalize_density", 1, "0|1",
       format("resolution independent of the sample density (default %d)",
              d.equalize_density ? 1 : 0)},
      {"-sharp_features", 1, "0|1",
       format("creases and corners kept sharp (default %d)", d.sharp_features ? 1 : 0)},
      {"-feature_angle", 1, "DEG",
       format("smallest crease angle, (0, 180) (default %g)", d.feature_angle)},
      {"-topology", 1, "0|1",
       format("topology learning (default %d)", d.topology_learning ? 1 : 0)},
      {"-epsilon_acute", 1, "X",
       format("acute-triangle threshold, (0, 1) (default %g)", d.epsilon_acute)},
      {"-degenerate_valence", 1, "N",
       format("n_degvalence, >= 3 (default %u)", d.degenerate_valence)},
      {"-degenerate_acute", 1, "N", format("n_degacute, >= 1 (default %u)", d.degenerate_acute)},
      {"-degenerate_neighbours", 1, "N",
       format("n_degnb, >= 0 (default %u)", d.degenerate_neighbours)},
      {"-nasty_acute", 1, "N", format("n_nastyacute, >= 1 (default %u)", d.nasty_acute)},
      {"-nasty_valence", 1, "N", format("n_nastyval, >= 2 (default %u)", d.nasty_valence)},
      {"-target_error", 1, "X",
       format("stop growing below this relative RMS error, 0 = off (default %g)", d.target_error)},
      {"-sor", 2, "K STDDEV", "statistical outlier removal first (K neighbours)"},
      {"-voxel", 1, "LEAF", "voxel-grid downsampling with this leaf size"},
      {"-offset", 1, "auto|none|X,Y,Z",
       "local frame: subtracted from the coordinates before they are\n"
       "rounded to float, added back in double on output; auto = the\n"
       "rounded bounding-box centre when float32 would round by more\n"
       "than 1/1000 of the point spacing (default auto)"},
      {"-q", 0, "", "quiet: errors only, no progress bar"}};
}

void
printHelp(const char* program)
{
  print_info("Reconstruct a triangle mesh from a point cloud with Smart Growing Cells.\n"
             "Usage: %s INPUT OUTPUT [options]\n"
             "  INPUT   point cloud: .pcd, .ply, .xyz, .txt or .pts, or a .conf\n"
             "          file listing registered Stanford range scans\n"
             "  OUTPUT  triangle mesh: .ply, .vtk, .obj or .stl\n"
             "Options:\n%s",
             program,
             apps::helpRows(apps::helpRows(optionTable()), 23).c_str());
}

/** What the command line asks for. */
struct Options {
  std::string input_path;
  std::string output_path;
  pcl::sgc::Parameters parameters;
  bool quiet = false;
  std::uint64_t sor_neighbours = 0; ///< 0: no outlier removal
  double sor_stddev = 0.0;
  double voxel_leaf = 0.0; ///< 0: no voxel grid
  enum class Offset { automatic, none, given } offset = Offset::automatic;
  Eigen::Vector3d given_offset = Eigen::Vector3d::Zero(); ///< with Offset::given
  Eigen::Vector3d sensor_origin = Eigen::Vector3d::Zero(); ///< a PCD's VIEWPOINT, input units
};

/** The input as loaded: the cloud, and how many points the file had when it was read in
 * one pass and subsampled (streamed). */
struct Input {
  pcl::PCLPointCloud2 blob;
  bool streamed = false;
  pcl::sgc::PointFileStatistics statistics; ///< with streamed
};

/** A text progress bar on stderr, redrawn when the percentage changes. */
class ProgressBar {
public:
  bool
  update(const pcl::sgc::Progress& progress)
  {
    const std::string text = std::to_string(progress.vertices) + " / " +
                             std::to_string(progress.target_vertices) + " vertices" +
                             (progress.settling ? " (settling)" : "           ");
    draw(progress.fraction, text);
    return true;
  }
  /** The bar of reading the input file. */
  bool
  reading(double fraction)
  {
    draw(fraction, "reading");
    return true;
  }
  void
  finish()
  {
    if (drawn_)
      std::fputc('\n', stderr);
    drawn_ = false;
    last_percent_ = -1;
  }

private:
  void
  draw(double fraction, const std::string& text)
  {
    const int percent = static_cast<int>(std::floor(100.0 * std::clamp(fraction, 0.0, 1.0)));
    if (percent == last_percent_)
      return;
    last_percent_ = percent;
    constexpr int kWidth = 40;
    const int filled = percent * kWidth / 100;
    std::fprintf(stderr,
                 "\r[%s%s] %3d%%  %s",
                 std::string(filled, '#').c_str(),
                 std::string(kWidth - filled, '.').c_str(),
                 percent,
                 text.c_str());
    std::fflush(stderr);
    drawn_ = true;
  }

  int last_percent_ = -1;
  bool drawn_ = false;
};

/** The values of -sor and -voxel. */
bool
readFilters(const apps::CommandLine& line, Options& options, std::string& error)
{
  if (line.has("-sor")) {
    const std::vector<std::string>& values = line.values("-sor");
    if (!apps::toUnsigned(values[0], 100000, options.sor_neighbours) ||
        options.sor_neighbours < 1 || !apps::toDouble(values[1], options.sor_stddev) ||
        options.sor_stddev < 0.0) {
      error = "invalid values for -sor (K >= 1, STDDEV >= 0)";
      return false;
    }
  }
  if (line.has("-voxel") &&
      (!apps::toDouble(line.values("-voxel").front(), options.voxel_leaf) ||
       !(options.voxel_leaf > 0.0))) {
    error = "invalid value for -voxel (LEAF > 0)";
    return false;
  }
  return true;
}

/** The value of -offset: auto, none or X,Y,Z. */
bool
readOffset(const apps::CommandLine& line, Options& options, std::string& error)
{
  if (!line.has("-offset"))
    return true;
  const std::string& value = line.values("-offset").front();
  if (value == "auto" || value == "none") {
    options.offset = value == "auto" ? Options::Offset::automatic : Options::Offset::none;
    return true;
  }
  std::string rest = value + ",";
  for (int k = 0; k < 3; ++k) {
    const std::size_t comma = rest.find(',');
    if (comma == std::string::npos ||
        !apps::toDouble(rest.substr(0, comma), options.given_offset[k]) ||
        !std::isfinite(options.given_offset[k])) {
      error = "invalid value for -offset (auto, none or X,Y,Z)";
      return false;
    }
    rest.erase(0, comma + 1);
  }
  if (!rest.empty()) {
    error = "invalid value for -offset (auto, none or X,Y,Z)";
    return false;
  }
  options.offset = Options::Offset::given;
  return true;
}

/** Parses and checks the whole command line before anything is loaded. */
bool
parseOptions(int argc, char** argv, Options& options, std::string& error)
{
  apps::CommandLine line;
  if (!line.parse(argc, argv, optionTable(), {"INPUT", "OUTPUT"}, error))
    return false;
  options.input_path = line.positional()[0];
  options.output_path = line.positional()[1];
  options.quiet = line.has("-q"); // the verbosity itself is set by parse()
  if (!apps::checkOutputPath(options.output_path, {".ply", ".vtk", ".obj", ".stl"}, error) ||
      !apps::readParameters(line, options.parameters, error))
    return false;
  error = options.parameters.validate();
  return error.empty() && readFilters(line, options, error) && readOffset(line, options, error);
}

bool
endsWithConf(const std::string& path)
{
  return path.size() > 5 && pcl::sgc::lowerCaseExtension(path) == ".conf";
}

/** Merged range scans as an unorganized cloud of FLOAT64 x, y, z. */
pcl::PCLPointCloud2
xyzCloud(const pcl::sgc::Points& points)
{
  pcl::PCLPointCloud2 cloud;
  for (const char* name : {"x", "y", "z"}) {
    pcl::PCLPointField field;
    field.name = name;
    field.offset = static_cast<std::uint32_t>(8 * cloud.fields.size());
    field.datatype = pcl::PCLPointField::FLOAT64;
    field.count = 1;
    cloud.fields.push_back(field);
  }
  cloud.height = 1;
  cloud.width = static_cast<std::uint32_t>(points.size());
  cloud.point_step = 24;
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.data.resize(std::size_t{cloud.row_step});
  for (std::size_t i = 0; i < points.size(); ++i)
    std::memcpy(&cloud.data[24 * i], points[i].data(), 24);
  return cloud;
}

/** Whether the input file is read within the sample budget instead of whole: an
 * unorganized cloud, no -sor (it needs every point's neighbours: the budget is applied after
 * it, by pcl::SmartGrowingCells), and either a text file or more points declared than the
 * budget (a smaller PCD or PLY is loaded as before, so its mesh stays the same byte for
 * byte). */
bool
streamsInput(const Options& options, const pcl::sgc::PointFileHeader& header)
{
  if (options.sor_neighbours > 0 || header.height > 1 || header.fields.empty())
    return false;
  return header.points == 0 ||
         header.points > apps::fileSampleBudget(options.parameters, options.input_path, header);
}

/** True when the file's points have x, y and z only: they are read as doubles, without
 * their records. */
bool
xyzOnly(const pcl::sgc::PointFileHeader& header)
{
  for (const std::string& field : header.fields)
    if (field != "x" && field != "y" && field != "z" && field != "_")
      return false;
  return true;
}

/** Loads the input: a point cloud with its fields as the file gives them (and a PCD's
 * VIEWPOINT as the sensor origin), or the range scans a .conf file lists, or the sample
 * budget's subsample of a file streamsInput() reads in one pass. An organized cloud (a
 * depth image) makes the automatic initial surface a sheet. */
bool
loadInput(Options& options,
          const pcl::sgc::ReadProgressCallback& progress,
          Input& input,
          std::string& error)
{
  if (endsWithConf(options.input_path)) {
    pcl::sgc::Points points;
    if (!apps::loadRangeScans(options.input_path, points, error)) {
      error = "cannot load the range scans: " + error;
      return false;
    }
    input.blob = xyzCloud(points);
    return true;
  }
  pcl::sgc::PointFileHeader header;
  if (pcl::sgc::readPointFileHeader(options.input_path, header, error) &&
      streamsInput(options, header)) {
    pcl::sgc::Points points;
    const bool read = xyzOnly(header) ? apps::readSampledPoints(options.input_path,
                                                                 header,
                                                                 options.parameters,
                                                                 points,
                                                                 input.statistics,
                                                                 error,
                                                                 progress)
                                      : apps::readSampledCloud(options.input_path,
                                                               header,
                                                               options.parameters,
                                                               input.blob,
                                                               input.statistics,
                                                               error,
                                                               progress);
    if (!read) {
      error = "cannot load " + error;
      return false;
    }
    if (xyzOnly(header))
      input.blob = xyzCloud(points);
    input.streamed = true;
    options.sensor_origin = header.sensor_origin;
    return true;
  }
  if (!pcl::sgc::loadPointCloud(options.input_path, input.blob, options.sensor_origin, error)) {
    error = "cannot load " + error;
    return false;
  }
  if (input.blob.height > 1 &&
      options.parameters.initial_surface == pcl::sgc::InitialSurface::automatic)
    options.parameters.initial_surface = pcl::sgc::InitialSurface::sheet;
  return true;
}

/** The local frame -offset asks for (see pcl::sgc::apps::automaticFrame for auto); counts
 * the finite points on the way. */
apps::LocalFrame
chooseFrame(const Options& options, const pcl::sgc::Points& points)
{
  apps::LocalFrame frame;
  if (options.offset == Options::Offset::automatic)
    frame = apps::automaticFrame(points);
  else if (options.offset == Options::Offset::given)
    frame.offset = options.given_offset;
  return frame;
}

void
printLoaded(const Options& options,
            std::size_t input_points,
            std::size_t finite_points,
            double milliseconds)
{
  print_info("Loaded ");
  print_value("%zu", input_points);
  print_info(" points (");
  print_value("%zu", finite_points);
  print_info(" finite) from ");
  print_value("%s", options.input_path.c_str());
  print_info(" in ");
  print_value("%.0f", milliseconds);
  print_info(" ms\n");
}

/** What the sample budget kept of a streamed input. */
void
printSampled(std::uint64_t finite_points, std::size_t kept)
{
  if (kept >= finite_points)
    return;
  print_info("Sample budget: kept a uniform random subsample of ");
  print_value("%zu", kept);
  print_info(" of the ");
  print_value("%llu", static_cast<unsigned long long>(finite_points));
  print_info(" finite points\n");
}

/** Which fields reach the mesh, and the local frame when there is one. */
void
printCarried(const apps::CloudFields& fields, apps::PointKind kind, const apps::LocalFrame& frame)
{
  const std::string carried = apps::carriedFields(kind);
  print_info("Point fields carried to the mesh: ");
  print_value("%s", carried.empty() ? "none besides x, y, z" : carried.c_str());
  print_info("\n");
  const std::string dropped = apps::droppedFields(fields, kind);
  if (!dropped.empty())
    pcl::console::print_warn("Warning: not carried (no precompiled point type has them with the "
                             "others): %s\n",
                             dropped.c_str());
  if (frame.isIdentity())
    return;
  print_info("Local frame: offset ");
  print_value("%.17g, %.17g, %.17g", frame.offset.x(), frame.offset.y(), frame.offset.z());
  if (frame.scale != 1.0) {
    print_info(", scale ");
    print_value("2^%d", std::ilogb(frame.scale));
  }
  print_info("; the mesh is written with double coordinates\n");
}

bool
saveMesh(const std::string& path, const pcl::PolygonMesh& mesh, std::string& error)
{
  if (!pcl::sgc::savePolygonMesh(path, mesh, error)) {
    error = "cannot save " + error;
    return false;
  }
  print_info("Saved ");
  print_value("%s", path.c_str());
  print_info("\n");
  return true;
}

/** The depth image's noise correlation and pieces, the dropped ones counted. */
void
printDepthSummary(const pcl::sgc::Statistics& statistics)
{
  print_info("Depth image: noise correlated over ");
  print_value("%.1f", statistics.depth_noise_pixels);
  print_info(" pixels, pieces meshed ");
  print_value("%zu", statistics.depth_regions);
  print_info(", dropped as too small ");
  print_value("%zu", statistics.depth_dropped_regions);
  print_info(" (");
  print_value("%zu", statistics.depth_dropped_pixels);
  print_info(" pixels)\n");
}

void
printSummary(double seconds,
             std::size_t input_points,
             std::size_t samples,
             const pcl::sgc::TriangleMesh& mesh,
             const pcl::sgc::Statistics& statistics,
             unsigned threads)
{
  const pcl::sgc::TopologyReport topology = pcl::sgc::computeTopology(mesh);
  pcl::sgc::MetricsOptions metrics;
  metrics.threads = threads;
  const pcl::sgc::QualityReport quality = pcl::sgc::computeQuality(mesh, metrics);
  long genus = 0;
  for (const auto& c : topology.per_component)
    genus += c.genus;
  print_info("Time: ");
  print_value("%.2f", seconds);
  print_info(" s, input points: ");
  print_value("%zu", input_points);
  print_info(", samples: ");
  print_value("%zu", samples);
  print_info(", vertices: ");
  print_value("%zu", mesh.vertices.size());
  print_info(", faces: ");
  print_value("%zu", mesh.triangles.size());
  print_info("%s\n", statistics.cancelled ? " (cancelled)" : "");
  print_info("Topology: components ");
  print_value("%zu", topology.components);
  print_info(", boundary loops ");
  print_value("%zu", topology.boundary_loops);
  print_info(", genus ");
  print_value("%ld", genus);
  print_info(", non-manifold edges ");
  print_value("%zu", topology.non_manifold_edges);
  print_info(", self-intersecting face pairs ");
  print_value("%zu", statistics.self_intersecting_pairs);
  print_info(", oriented ");
  print_value("%s", topology.oriented ? "yes" : "no");
  // The project's "clean": no non-manifold edge and no self-intersection.
  const bool clean = topology.non_manifold_edges == 0 && statistics.self_intersecting_pairs == 0;
  print_info(", clean ");
  print_value("%s", clean ? "yes" : "no");
  print_info("\nQuality: Delaunay ");
  print_value("%.1f%%", 100.0 * quality.delaunay_fraction);
  print_info(", angles >= 30 deg ");
  print_value("%.1f%%", 100.0 * quality.min_angle_30_fraction);
  print_info(", valence 6 ");
  print_value("%.1f%%", 100.0 * quality.valence6_fraction);
  print_info(", valence outside 5-7 ");
  print_value("%.1f%%", 100.0 * quality.valence_outside_5_7_fraction);
  print_info(", mean edge ");
  print_value("%g", quality.mean_edge_length);
  print_info(", degenerate faces ");
  print_value("%zu", quality.degenerate_faces);
  print_info("\n");
  if (statistics.depth_image)
    printDepthSummary(statistics);
}

} // namespace

int
main(int argc, char** argv)
{
  if (apps::answeredInfoOption(argc, argv, printHelp))
    return 0;
  const auto fail = [](const std::string& error) {
    print_error("Error: %s\n", error.c_str());
    return 1;
  };
  Options options;
  std::string error;
  if (!parseOptions(argc, argv, options, error))
    return fail(error);

  pcl::console::TicToc total;
  total.tic();
  ProgressBar bar;
  const bool show_progress = !options.quiet && ::isatty(STDERR_FILENO) == 1;
  pcl::sgc::ReadProgressCallback reading;
  if (show_progress)
    reading = [&bar](double fraction) { return bar.reading(fraction); };
  Input input;
  const bool loaded = loadInput(options, reading, input, error);
  bar.finish();
  if (!loaded)
    return fail(error);
  pcl::PCLPointCloud2& blob = input.blob;
  apps::LocalFrame frame;
  std::size_t input_points = static_cast<std::size_t>(blob.width) * blob.height;
  {
    pcl::sgc::Points points;
    if (!pcl::sgc::getPoints(blob, points))
      return fail(options.input_path + ": the cloud has no x, y and z fields inside its records");
    frame = chooseFrame(options, points);
    const auto finite = static_cast<std::size_t>(std::count_if(
        points.begin(), points.end(), [](const Eigen::Vector3d& p) { return p.allFinite(); }));
    if (input.streamed) {
      input_points = static_cast<std::size_t>(input.statistics.points);
      printLoaded(options,
                  input_points,
                  static_cast<std::size_t>(input.statistics.finite_points),
                  total.toc());
      printSampled(input.statistics.finite_points, finite);
    }
    else
      printLoaded(options, points.size(), finite, total.toc());
  }
  const apps::CloudFields fields = apps::cloudFields(blob);
  const apps::PointKind kind = apps::pointKind(fields);
  printCarried(fields, kind, frame);

  apps::ReconstructionSettings settings;
  settings.parameters = options.parameters;
  settings.sor_neighbours = options.sor_neighbours;
  settings.sor_stddev = options.sor_stddev;
  settings.voxel_leaf = options.voxel_leaf;
  settings.sensor_origin = options.sensor_origin;
  if (show_progress)
    settings.progress = [&bar](const pcl::sgc::Progress& p) { return bar.update(p); };
  apps::ReconstructionResult result;
  const bool reconstructed =
      apps::reconstructCloud(kind, std::move(blob), frame, settings, result, error);
  bar.finish();
  if (!reconstructed || !saveMesh(options.output_path, result.mesh, error))
    return fail(error);
  // The samples trained on: fewer than given when pcl::SmartGrowingCells applied the budget.
  const std::size_t samples =
      result.statistics.samples != 0 ? result.statistics.samples : result.samples;
  printSummary(total.toc() / 1000.0,
               input_points,
               samples,
               result.triangle_mesh,
               result.statistics,
               options.parameters.num_threads);
  return 0;
}
