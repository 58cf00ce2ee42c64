/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcl_sgc_reconstruct.cpp
 * Reconstructs a triangle mesh from a point cloud with pcl::SmartGrowingCells.
 * The summary goes to stdout; the progress bar (only when stderr is a
 * terminal) and errors go to stderr. On any failure the tool prints a one-line
 * reason, exits with a non-zero code and writes no output file. */

#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/parameters.h>
#include <pcl_sgc/point_io.h>
#include <pcl_sgc/smart_growing_cells.h>
#include <pcl/common/io.h>
#include <pcl/console/parse.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/conversions.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

namespace {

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

void
printHelp(const char* program)
{
  const pcl::sgc::Parameters d;
  print_info("Reconstruct a triangle mesh from a point cloud with Smart Growing Cells.\n"
             "Usage: %s INPUT OUTPUT [options]\n"
             "  INPUT   point cloud: .pcd, .ply, .xyz or .txt\n"
             "  OUTPUT  triangle mesh: .ply, .vtk, .obj or .stl\n"
             "Options:\n",
             program);
  print_info(
      "  -vertices N             vertices to grow to; 0 = from the input size (default %u)\n",
      d.target_vertices);
  print_info("  -seed N                 seed of the random sample order (default %llu)\n",
             static_cast<unsigned long long>(d.seed));
  print_info("  -epsilon_winner X       winner learning rate, (0, 1] (default %g)\n",
             d.epsilon_winner);
  print_info("  -epsilon_neighbour X    neighbour smoothing, [0, 1] (default %g)\n",
             d.epsilon_neighbour);
  print_info("  -steps_per_split N      training steps per vertex split, >= 1 (default %u)\n",
             d.steps_per_split);
  print_info("  -splits_per_collapse N  splits per edge-collapse pass, >= 1 (default %u)\n",
             d.splits_per_collapse);
  print_info("  -min_resource X         relative counter below which vertices go, [0, 1) "
             "(default %g)\n",
             d.min_resource);
  print_info("  -counter_memory X       signal counter memory in wins per vertex, >= 1 "
             "(default %g)\n",
             d.counter_memory);
  print_info("  -settle_steps X         settling steps per vertex, >= 0 (default %g)\n",
             d.settle_steps_per_vertex);
  print_info("  -settle_smoothing X     settling tangential smoothing, [0, 1] (default %g)\n",
             d.settle_smoothing);
  print_info("  -settle_decay X         learning-rate decay over settling, (0, 1] (default %g)\n",
             d.settle_decay);
  print_info("  -fit_iterations N       rounds of the final fit, [0, 100] (default %u)\n",
             d.fit_iterations);
  print_info("  -flip_interval N        steps between Delaunay flip checks, 0 = off "
             "(default %u)\n",
             d.flip_interval);
  print_info("  -granularity 0|1        curvature-driven granularity adaption (default %d)\n",
             d.granularity_adaption ? 1 : 0);
  print_info("  -granularity_strength X its strength, [0, 100] (default %g)\n",
             d.granularity_strength);
  print_info("  -surface auto|closed|sheet  initial surface; auto = a sheet for depth images and\n"
             "                          one-layer clouds, else closed (default auto)\n");
  print_info("  -equalize_density 0|1   resolution independent of the sample density (default %d)\n",
             d.equalize_density ? 1 : 0);
  print_info("  -sharp_features 0|1     creases and corners kept sharp (default %d)\n",
             d.sharp_features ? 1 : 0);
  print_info("  -feature_angle DEG      smallest crease angle, (0, 180) (default %g)\n",
             d.feature_angle);
  print_info("  -topology 0|1           topology learning (default %d)\n",
             d.topology_learning ? 1 : 0);
  print_info("  -epsilon_acute X        acute-triangle threshold, (0, 1) (default %g)\n",
             d.epsilon_acute);
  print_info("  -degenerate_valence N   n_degvalence, >= 3 (default %u)\n", d.degenerate_valence);
  print_info("  -degenerate_acute N     n_degacute, >= 1 (default %u)\n", d.degenerate_acute);
  print_info("  -degenerate_neighbours N n_degnb, >= 0 (default %u)\n", d.degenerate_neighbours);
  print_info("  -nasty_acute N          n_nastyacute, >= 1 (default %u)\n", d.nasty_acute);
  print_info("  -nasty_valence N        n_nastyval, >= 2 (default %u)\n", d.nasty_valence);
  print_info("  -target_error X         stop growing below this relative RMS error, 0 = off "
             "(default %g)\n",
             d.target_error);
  print_info("  -sor K STDDEV           statistical outlier removal first (K neighbours)\n"
             "  -voxel LEAF             voxel-grid downsampling with this leaf size\n"
             "  -q                      quiet: errors only, no progress bar\n"
             "  -h                      print this help and exit\n");
}

/** Number of values each option takes. */
const std::map<std::string, int>&
optionArity()
{
  static const std::map<std::string, int> arity{{"-vertices", 1},
                                                {"-seed", 1},
                                                {"-epsilon_winner", 1},
                                                {"-epsilon_neighbour", 1},
                                                {"-steps_per_split", 1},
                                                {"-splits_per_collapse", 1},
                                                {"-min_resource", 1},
                                                {"-counter_memory", 1},
                                                {"-settle_steps", 1},
                                                {"-settle_smoothing", 1},
                                                {"-settle_decay", 1},
                                                {"-fit_iterations", 1},
                                                {"-flip_interval", 1},
                                                {"-target_error", 1},
                                                {"-topology", 1},
                                                {"-surface", 1},
                                                {"-granularity", 1},
                                                {"-equalize_density", 1},
                                                {"-sharp_features", 1},
                                                {"-feature_angle", 1},
                                                {"-granularity_strength", 1},
                                                {"-epsilon_acute", 1},
                                                {"-degenerate_valence", 1},
                                                {"-degenerate_acute", 1},
                                                {"-degenerate_neighbours", 1},
                                                {"-nasty_acute", 1},
                                                {"-nasty_valence", 1},
                                                {"-sor", 2},
                                                {"-voxel", 1},
                                                {"-q", 0},
                                                {"-h", 0},
                                                {"--help", 0}};
  return arity;
}

/** The parsed command line. */
struct Options {
  std::vector<std::string> positional;
  std::map<std::string, std::vector<std::string>> values; // option -> its values (last wins)
};

bool
parseCommandLine(int argc, char** argv, Options& options, std::string& error)
{
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument.size() < 2 || argument[0] != '-') {
      options.positional.push_back(argument);
      continue;
    }
    const auto it = optionArity().find(argument);
    if (it == optionArity().end()) {
      error = "unknown option " + argument + " (see -h)";
      return false;
    }
    if (i + it->second >= argc) {
      error = "option " + argument + " needs " + std::to_string(it->second) + " value(s)";
      return false;
    }
    std::vector<std::string> values;
    for (int k = 0; k < it->second; ++k)
      values.emplace_back(argv[++i]);
    options.values[argument] = values;
  }
  return true;
}

bool
toDouble(const std::string& text, double& value)
{
  errno = 0;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0' && errno == 0 && std::isfinite(value);
}

bool
toUnsigned(const std::string& text, std::uint64_t max, std::uint64_t& value)
{
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0])))
    return false;
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (!end || *end != '\0' || errno != 0 || v > max)
    return false;
  value = v;
  return true;
}

/** Reads option name, if given, as a number into target; false with a reason on bad input. */
template <typename T>
bool
readNumber(const Options& options, const std::string& name, T& target, std::string& error)
{
  const auto it = options.values.find(name);
  if (it == options.values.end())
    return true;
  const std::string& text = it->second.front();
  bool ok = false;
  if constexpr (std::is_floating_point<T>::value) {
    double v = 0.0;
    ok = toDouble(text, v);
    if (ok)
      target = static_cast<T>(v);
  }
  else {
    std::uint64_t v = 0;
    ok = toUnsigned(text, static_cast<std::uint64_t>(std::numeric_limits<T>::max()), v);
    if (ok)
      target = static_cast<T>(v);
  }
  if (!ok)
    error = "invalid value '" + text + "' for " + name;
  return ok;
}

std::string
lowerExtension(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return {};
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) {
    return static_cast<char>(std::tolower(c));
  });
  return ext;
}

/** Fails fast on an output path that cannot be written. */
bool
checkOutputPath(const std::string& path, std::string& error)
{
  const std::string ext = lowerExtension(path);
  if (ext != ".ply" && ext != ".vtk" && ext != ".obj" && ext != ".stl") {
    error = path + ": unsupported output extension '" + ext + "' (use .ply, .vtk, .obj or .stl)";
    return false;
  }
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos
                              ? std::string(".")
                              : path.substr(0, std::max<std::size_t>(slash, 1));
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    error = path + ": directory '" + dir + "' does not exist or is not writable";
    return false;
  }
  return true;
}

bool
hasXyz(const pcl::PCLPointCloud2& cloud)
{
  int found = 0;
  for (const auto& f : cloud.fields)
    if (f.name == "x" || f.name == "y" || f.name == "z")
      ++found;
  return found == 3;
}

/** A text progress bar on stderr, redrawn when the percentage changes. */
class ProgressBar {
public:
  bool
  update(const pcl::sgc::Progress& progress)
  {
    const int percent =
        static_cast<int>(std::floor(100.0 * std::clamp(progress.fraction, 0.0, 1.0)));
    if (percent == last_percent_)
      return true;
    last_percent_ = percent;
    constexpr int kWidth = 40;
    const int filled = percent * kWidth / 100;
    std::fprintf(stderr,
                 "\r[%s%s] %3d%%  %zu / %zu vertices%s",
                 std::string(filled, '#').c_str(),
                 std::string(kWidth - filled, '.').c_str(),
                 percent,
                 progress.vertices,
                 progress.target_vertices,
                 progress.settling ? " (settling)" : "           ");
    std::fflush(stderr);
    drawn_ = true;
    return true;
  }
  void
  finish()
  {
    if (drawn_)
      std::fputc('\n', stderr);
    drawn_ = false;
  }

private:
  int last_percent_ = -1;
  bool drawn_ = false;
};

bool
readSurface(const Options& options, pcl::sgc::InitialSurface& surface, std::string& error)
{
  const auto it = options.values.find("-surface");
  if (it == options.values.end())
    return true;
  const std::string& text = it->second.front();
  if (text == "auto")
    surface = pcl::sgc::InitialSurface::automatic;
  else if (text == "closed")
    surface = pcl::sgc::InitialSurface::closed;
  else if (text == "sheet")
    surface = pcl::sgc::InitialSurface::sheet;
  else {
    error = "invalid value '" + text + "' for -surface (use auto, closed or sheet)";
    return false;
  }
  return true;
}

bool
buildParameters(const Options& options, pcl::sgc::Parameters& p, std::string& error)
{
  return readNumber(options, "-vertices", p.target_vertices, error) &&
         readNumber(options, "-seed", p.seed, error) &&
         readNumber(options, "-epsilon_winner", p.epsilon_winner, error) &&
         readNumber(options, "-epsilon_neighbour", p.epsilon_neighbour, error) &&
         readNumber(options, "-steps_per_split", p.steps_per_split, error) &&
         readNumber(options, "-splits_per_collapse", p.splits_per_collapse, error) &&
         readNumber(options, "-min_resource", p.min_resource, error) &&
         readNumber(options, "-counter_memory", p.counter_memory, error) &&
         readNumber(options, "-settle_steps", p.settle_steps_per_vertex, error) &&
         readNumber(options, "-settle_smoothing", p.settle_smoothing, error) &&
         readNumber(options, "-settle_decay", p.settle_decay, error) &&
         readNumber(options, "-fit_iterations", p.fit_iterations, error) &&
         readNumber(options, "-flip_interval", p.flip_interval, error) &&
         readNumber(options, "-target_error", p.target_error, error) &&
         readNumber(options, "-topology", p.topology_learning, error) &&
         readNumber(options, "-granularity", p.granularity_adaption, error) &&
         readNumber(options, "-equalize_density", p.equalize_density, error) &&
         readNumber(options, "-sharp_features", p.sharp_features, error) &&
         readNumber(options, "-feature_angle", p.feature_angle, error) &&
         readNumber(options, "-granularity_strength", p.granularity_strength, error) &&
         readNumber(options, "-epsilon_acute", p.epsilon_acute, error) &&
         readNumber(options, "-degenerate_valence", p.degenerate_valence, error) &&
         readNumber(options, "-degenerate_acute", p.degenerate_acute, error) &&
         readNumber(options, "-degenerate_neighbours", p.degenerate_neighbours, error) &&
         readNumber(options, "-nasty_acute", p.nasty_acute, error) &&
         readNumber(options, "-nasty_valence", p.nasty_valence, error) &&
         readSurface(options, p.initial_surface, error);
}

/** Statistical outlier removal and voxel grid, as requested. */
bool
preFilter(const Options& options, pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud, std::string& error)
{
  const auto sor = options.values.find("-sor");
  if (sor != options.values.end()) {
    std::uint64_t k = 0;
    double stddev = 0.0;
    if (!toUnsigned(sor->second[0], 100000, k) || k < 1 || !toDouble(sor->second[1], stddev) ||
        stddev < 0.0) {
      error = "invalid values for -sor (K >= 1, STDDEV >= 0)";
      return false;
    }
    pcl::StatisticalOutlierRemoval<pcl::PointXYZ> filter;
    filter.setInputCloud(cloud);
    filter.setMeanK(static_cast<int>(k));
    filter.setStddevMulThresh(stddev);
    pcl::PointCloud<pcl::PointXYZ>::Ptr filtered(new pcl::PointCloud<pcl::PointXYZ>);
    filter.filter(*filtered);
    print_info("Outlier removal: ");
    print_value("%zu", cloud->size());
    print_info(" -> ");
    print_value("%zu", filtered->size());
    print_info(" points\n");
    cloud = filtered;
  }
  const auto voxel = options.values.find("-voxel");
  if (voxel != options.values.end()) {
    double leaf = 0.0;
    if (!toDouble(voxel->second[0], leaf) || !(leaf > 0.0)) {
      error = "invalid value for -voxel (LEAF > 0)";
      return false;
    }
    pcl::VoxelGrid<pcl::PointXYZ> filter;
    filter.setInputCloud(cloud);
    const auto l = static_cast<float>(leaf);
    filter.setLeafSize(l, l, l);
    pcl::PointCloud<pcl::PointXYZ>::Ptr filtered(new pcl::PointCloud<pcl::PointXYZ>);
    filter.filter(*filtered);
    print_info("Voxel grid: ");
    print_value("%zu", cloud->size());
    print_info(" -> ");
    print_value("%zu", filtered->size());
    print_info(" points\n");
    cloud = filtered;
  }
  return true;
}

void
printSummary(double seconds,
             std::size_t input_points,
             std::size_t samples,
             const pcl::sgc::TriangleMesh& mesh,
             const pcl::sgc::Statistics& statistics)
{
  const pcl::sgc::TopologyReport topology = pcl::sgc::computeTopology(mesh);
  const pcl::sgc::QualityReport quality = pcl::sgc::computeQuality(mesh);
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
  print_info(", oriented ");
  print_value("%s", topology.oriented ? "yes" : "no");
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
  Options options;
  std::string error;
  if (!parseCommandLine(argc, argv, options, error)) {
    print_error("Error: %s\n", error.c_str());
    return 1;
  }
  if (options.positional.size() != 2) {
    print_error("Error: expected exactly two arguments, INPUT and OUTPUT (see -h).\n");
    return 1;
  }
  const std::string& input_path = options.positional[0];
  const std::string& output_path = options.positional[1];
  const bool quiet = options.values.count("-q") != 0;
  if (quiet)
    pcl::console::setVerbosityLevel(pcl::console::L_ERROR);

  if (!checkOutputPath(output_path, error)) {
    print_error("Error: %s\n", error.c_str());
    return 1;
  }
  pcl::sgc::Parameters parameters;
  if (!buildParameters(options, parameters, error)) {
    print_error("Error: %s\n", error.c_str());
    return 1;
  }
  error = parameters.validate();
  if (!error.empty()) {
    print_error("Error: %s\n", error.c_str());
    return 1;
  }

  pcl::console::TicToc total;
  total.tic();
  pcl::PCLPointCloud2 blob;
  if (!pcl::sgc::loadPointCloud(input_path, blob, error)) {
    print_error("Error: cannot load %s\n", error.c_str());
    return 1;
  }
  if (!hasXyz(blob)) {
    print_error("Error: %s has no x, y and z fields\n", input_path.c_str());
    return 1;
  }
  // An organized cloud is a depth image (one sheet); removing its invalid
  // pixels below loses the organization, so it is noted here.
  if (blob.height > 1 && parameters.initial_surface == pcl::sgc::InitialSurface::automatic)
    parameters.initial_surface = pcl::sgc::InitialSurface::sheet;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::fromPCLPointCloud2(blob, *cloud);
  const std::size_t input_points = cloud->size();
  // The reconstruction skips non-finite points anyway; removing them first
  // keeps the filters' neighbourhoods meaningful.
  cloud->erase(std::remove_if(cloud->begin(),
                              cloud->end(),
                              [](const pcl::PointXYZ& p) {
                                return !std::isfinite(p.x) || !std::isfinite(p.y) ||
                                       !std::isfinite(p.z);
                              }),
               cloud->end());
  cloud->is_dense = true;
  print_info("Loaded ");
  print_value("%zu", input_points);
  print_info(" points (");
  print_value("%zu", cloud->size());
  print_info(" finite) from ");
  print_value("%s", input_path.c_str());
  print_info(" in ");
  print_value("%.0f", total.toc());
  print_info(" ms\n");

  if (!preFilter(options, cloud, error)) {
    print_error("Error: %s\n", error.c_str());
    return 1;
  }
  if (cloud->size() < 4) {
    print_error("Error: need at least 4 finite points, have %zu\n", cloud->size());
    return 1;
  }

  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  sgc.setParameters(parameters);
  sgc.setInputCloud(cloud);
  ProgressBar bar;
  const bool show_progress = !quiet && ::isatty(STDERR_FILENO) == 1;
  if (show_progress)
    sgc.setProgressCallback([&bar](const pcl::sgc::Progress& p) { return bar.update(p); }, 10000);
  pcl::PolygonMesh mesh;
  sgc.reconstruct(mesh);
  if (show_progress)
    bar.finish();
  if (mesh.polygons.empty()) {
    print_error("Error: the reconstruction produced no mesh (reason above)\n");
    return 1;
  }
  if (!pcl::sgc::savePolygonMesh(output_path, mesh, error)) {
    print_error("Error: cannot save %s\n", error.c_str());
    return 1;
  }
  print_info("Saved ");
  print_value("%s", output_path.c_str());
  print_info("\n");
  printSummary(total.toc() / 1000.0,
               input_points,
               cloud->size(),
               sgc.getTriangleMesh(),
               sgc.getStatistics());
  return 0;
}
