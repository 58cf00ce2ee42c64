/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcl_sgc_compare.cpp
 * Reconstructs one point cloud with three to five methods and compares the results:
 *  (a) Smart Growing Cells (pcl::SmartGrowingCells, default parameters or -vertices N),
 *  (b) PCL's greedy projection triangulation (pcl::GreedyProjectionTriangulation, "GP3"),
 *  (c) PCL's Poisson reconstruction (pcl::Poisson),
 *  (d) on an organized PCD (a depth image), pcl::OrganizedFastMesh ("ofm"),
 *  (e) when built with CGAL (PCL_SGC_HAVE_CGAL), CGAL's advancing-front surface
 *      reconstruction ("afront", compare/advancing_front.h) at CGAL's defaults: no normals.
 *
 * Each method gets its best standard set-up. GP3 and Poisson need normals; SGC does not.
 * They are PCA normals (pcl::NormalEstimation, k nearest neighbours) oriented consistently
 * (compare/normals.h): towards the sensor for one view (an organized PCD, or one whose
 * VIEWPOINT is off the origin), else along a minimum spanning tree of the k-NN graph
 * (Hoppe 1992). GP3 is told that they are consistent (setNormalConsistency) and orders
 * its triangles' corners consistently (setConsistentVertexOrdering), as PCL's documentation
 * asks for oriented normals.
 *
 * Parameters of GP3 and Poisson are derived from the cloud unless given, with s = the mean
 * distance from each point to its nearest other point (exact duplicates, at distance 0, are
 * left out of the mean):
 *  - GP3: search radius (longest edge) 4 s, mu 2.5 (an edge may be up to 2.5 times the
 *    local nearest-neighbour distance), at most 100 nearest neighbours, maximum surface
 *    angle 45 deg, triangle angles between 10 deg and 120 deg (PCL's tutorial values);
 *  - Poisson: octree depth 8 for up to 100000 points, 9 above (a depth-d octree has about
 *    4^d cells on a surface filling its bounding cube: 65536 at depth 8, so deeper levels
 *    would hold less than one sample per cell below that size), 1.5 samples per node, the
 *    other settings PCL's defaults (scale 1.1, manifold, triangles out).
 *
 * Each method runs in a child process (compare/child_process.h) that loads the input,
 * builds the mesh and writes it (DIR/NAME.ply, NAME: sgc, gp3, poisson, ofm, afront; binary
 * PLY), as a user's program would: "total" is its whole wall time, "method" the time of the
 * reconstruction (normals included), "peak MB" the memory the method needed on top of the
 * loaded cloud. The parent then reloads each mesh and evaluates it against the input points
 * with pcl::sgc::evaluateMesh (what pcl_sgc_evaluate prints), and measures the distance
 * from the mesh's faces to the samples (compare/surface_distance.h).
 *
 * Output: one table on stdout (or one JSON object with -json), ending with sgc's whole-
 * process time over each other method's; progress and errors go to stderr. Exit codes: 0
 * every method succeeded, 1 bad command line, unreadable input or output directory that
 * cannot be created, 3 at least one method failed (its row says why). */

#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/point_io.h>
#include <pcl_sgc/smart_growing_cells.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/gp3.h>
#include <pcl/surface/poisson.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "common/command_line.h"
#include "common/organized_fast_mesh.h"
#include "compare/child_process.h"
#ifdef PCL_SGC_HAVE_CGAL
#include "compare/advancing_front.h"
#endif
#include "compare/normals.h"
#include "compare/surface_distance.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace {

namespace apps = pcl::sgc::apps;
using pcl::console::print_error;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

constexpr unsigned kNormalNeighbours = 16;
constexpr double kGp3RadiusFactor = 4.0;
constexpr double kGp3Mu = 2.5;
constexpr unsigned kGp3MaxNeighbours = 100;
constexpr std::size_t kPoissonDeepCloud = 100000;
constexpr double kPoissonSamplesPerNode = 1.5;
constexpr unsigned kPoissonMaxDepth = 14;
constexpr double kFarSpacings = 2.0;
constexpr int kExitMethodFailed = 3;
#ifdef PCL_SGC_HAVE_CGAL
constexpr bool kHaveAdvancingFront = true;
#else
constexpr bool kHaveAdvancingFront = false;
#endif

const apps::OptionTable&
optionTable()
{
  static const apps::OptionTable table{
      {"-outdir",
       1,
       "DIR",
       "where sgc.ply, gp3.ply, poisson.ply (ofm.ply, afront.ply) are\n"
       "written; created when missing (default .)"},
      {"-vertices", 1, "N", "SGC vertices to grow to; 0 = from the input size (default 0)"},
      {"-threads",
       1,
       "N",
       "threads of SGC and of the evaluation, [0, 1024]; 0 = every core\n"
       "(default 0)"},
      {"-normal_k",
       1,
       "K",
       apps::format("neighbours of the PCA normals of GP3 and Poisson, >= 3 (default %u)",
                    kNormalNeighbours)},
      {"-orientation",
       1,
       "MODE",
       "sign of those normals: sensor (towards the PCD's VIEWPOINT, the\n"
       "origin for other files), tree (minimum spanning tree of the k-NN\n"
       "graph, Hoppe 1992) or auto: sensor for an organized PCD or one\n"
       "whose VIEWPOINT is off the origin, else tree (default auto)"},
      {"-gp3_radius",
       1,
       "R",
       apps::format("GP3 search radius, input units, > 0 (default %g s)", kGp3RadiusFactor)},
      {"-gp3_mu",
       1,
       "MU",
       apps::format("GP3 edge length over the local spacing, > 0 (default %g)", kGp3Mu)},
      {"-gp3_max_neighbours",
       1,
       "N",
       apps::format("GP3 neighbours searched, >= 3 (default %u)", kGp3MaxNeighbours)},
      {"-poisson_depth",
       1,
       "D",
       apps::format("Poisson octree depth, 2..%u (default 8, 9 above %zu points)",
                    kPoissonMaxDepth,
                    kPoissonDeepCloud)},
      {"-poisson_samples_per_node",
       1,
       "X",
       apps::format("Poisson samples per octree node, > 0 (default %g)", kPoissonSamplesPerNode)},
      {"-json", 0, "", "print the comparison as one JSON object instead of a table"}};
  return table;
}

void
printHelp(const char* program)
{
  std::vector<apps::HelpRow> rows{{"INPUT", "point cloud: .pcd, .ply, .xyz or .txt"}};
  for (const apps::HelpRow& row : apps::helpRows(optionTable()))
    rows.push_back(row);
  pcl::console::print_info(
      "Reconstruct a point cloud with Smart Growing Cells, PCL's greedy projection\n"
      "triangulation (GP3) and PCL's Poisson reconstruction, and compare the meshes.\n"
      "Usage: %s INPUT [options]\n"
      "%s"
      "s is the mean nearest-neighbour distance of the input. Each method runs in its own\n"
      "process, which loads the input, builds the mesh and writes it.\n"
      "%s\n",
      program,
      apps::helpRows(rows, 28).c_str(),
      kHaveAdvancingFront
          ? "CGAL's advancing-front reconstruction (afront, CGAL's defaults) runs too."
          : "CGAL's advancing front (afront) is unavailable: built without CGAL\n"
            "(apt-get install libcgal-dev, then configure and build again).");
}

/** How GP3 and Poisson get their normals. */
struct NormalSettings {
  unsigned k = kNormalNeighbours;
  std::string mode = "auto"; ///< as given: auto, tree or sensor
  apps::NormalOrientation orientation = apps::NormalOrientation::tree;
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();
};

/** What the command line asks for; 0 for a derived parameter: derived from the cloud. */
struct Options {
  std::string input_path;
  std::string outdir = ".";
  std::uint32_t target_vertices = 0;
  unsigned threads = 0;
  NormalSettings normals;
  double gp3_radius = 0.0;
  double gp3_mu = kGp3Mu;
  unsigned gp3_max_neighbours = kGp3MaxNeighbours;
  unsigned poisson_depth = 0;
  double poisson_samples_per_node = kPoissonSamplesPerNode;
  bool json = false;
};

/** Reads option name as a number and checks it with valid; false with the reason (which
 * names the accepted range) otherwise. */
template <typename T, typename Valid>
bool
readChecked(const apps::CommandLine& line,
            const std::string& name,
            const char* range,
            Valid valid,
            T& target,
            std::string& error)
{
  if (!line.has(name))
    return true;
  T value = target;
  if (!line.readNumber(name, value, error) || !valid(value)) {
    error = "invalid value '" + line.values(name).front() + "' for " + name + " (" + range + ")";
    return false;
  }
  target = value;
  return true;
}

/** Parses and checks the command line. */
bool
parseOptions(int argc, char** argv, Options& options, std::string& error)
{
  apps::CommandLine line;
  if (!line.parse(argc, argv, optionTable(), {"INPUT"}, error))
    return false;
  options.input_path = line.positional().front();
  options.json = line.has("-json");
  line.readText("-outdir", options.outdir);
  line.readText("-orientation", options.normals.mode);
  const std::string& mode = options.normals.mode;
  if (mode != "auto" && mode != "tree" && mode != "sensor") {
    error = "invalid value '" + mode + "' for -orientation (auto, tree or sensor)";
    return false;
  }
  const auto positive = [](double v) { return v > 0.0; };
  const auto atLeast3 = [](unsigned v) { return v >= 3; };
  return readChecked(
             line,
             "-vertices",
             "0 or >= 4",
             [](std::uint32_t v) { return v == 0 || v >= 4; },
             options.target_vertices,
             error) &&
         readChecked(
             line,
             "-threads",
             "0..1024",
             [](unsigned v) { return v <= 1024; },
             options.threads,
             error) &&
         readChecked(line, "-normal_k", ">= 3", atLeast3, options.normals.k, error) &&
         readChecked(line, "-gp3_radius", "> 0", positive, options.gp3_radius, error) &&
         readChecked(line, "-gp3_mu", "> 0", positive, options.gp3_mu, error) &&
         readChecked(
             line, "-gp3_max_neighbours", ">= 3", atLeast3, options.gp3_max_neighbours, error) &&
         readChecked(
             line,
             "-poisson_depth",
             apps::format("2..%u", kPoissonMaxDepth).c_str(),
             [](unsigned v) { return v >= 2 && v <= kPoissonMaxDepth; },
             options.poisson_depth,
             error) &&
         readChecked(line,
                     "-poisson_samples_per_node",
                     "> 0",
                     positive,
                     options.poisson_samples_per_node,
                     error);
}

/** Creates dir (and its parents) when missing; fails unless it then is a writable
 * directory. */
bool
prepareOutputDirectory(const std::string& dir, std::string& error)
{
  std::error_code status;
  std::filesystem::create_directories(dir, status);
  if (status) {
    error = "cannot create the output directory '" + dir + "': " + status.message();
    return false;
  }
  if (!apps::checkWritableDirectory(dir, error)) {
    error = "output " + error;
    return false;
  }
  return true;
}

/** Everything known about one method after its run and evaluation. */
struct MethodResult {
  std::string name;          ///< "sgc", "gp3", "poisson", "ofm", "afront"
  std::string parameters;    ///< human-readable settings
  bool uses_normals = false; ///< GP3 and Poisson: their normals' time is reported
  std::string parameters_json;
  std::string mesh_path;
  apps::ChildReport report;
  bool evaluated = false;
  std::string error; ///< why it failed (run or evaluation)
  pcl::sgc::MeshEvaluation evaluation;
  apps::SurfaceToSamples surface;
  std::size_t vertices = 0; ///< referenced vertices
  std::size_t faces = 0;
};

/** The input points: doubles (any scalar type of the file, through the library's loader)
 * and the same as PointXYZ for the methods. */
bool
loadCloud(const std::string& path, pcl::sgc::Points& samples, Cloud& cloud, std::string& error)
{
  if (!pcl::sgc::loadPoints(path, samples, error)) {
    error = "cannot load " + error;
    return false;
  }
  cloud.clear();
  cloud.reserve(samples.size());
  for (const Eigen::Vector3d& p : samples)
    cloud.push_back(pcl::PointXYZ(
        static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  return true;
}

/** What the parent knows of the input before the methods run. */
struct Input {
  pcl::sgc::Points samples; ///< for the evaluation
  std::size_t points = 0;
  double spacing = 0.0; ///< mean nearest-neighbour distance
  bool single_view = false;
  bool organized = false; ///< a PCD with height > 1: pcl::OrganizedFastMesh runs too
  Eigen::Vector3f sensor_origin = Eigen::Vector3f::Zero();
};

/** Mean distance from each point to its nearest other point, duplicates left out; 0 when
 * every point is a duplicate. */
double
meanSpacing(const Cloud::ConstPtr& cloud)
{
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  pcl::Indices indices;
  std::vector<float> squared;
  double sum = 0.0;
  std::size_t count = 0;
  // Ask for a few neighbours so that a point with a duplicate still finds a distinct one.
  const int k = static_cast<int>(std::min<std::size_t>(cloud->size(), 4));
  for (const auto& p : cloud->points) {
    if (tree.nearestKSearch(p, k, indices, squared) <= 0)
      continue;
    for (const float d2 : squared)
      if (d2 > 0.0f) {
        sum += std::sqrt(static_cast<double>(d2));
        ++count;
        break;
      }
  }
  return count == 0 ? 0.0 : sum / static_cast<double>(count);
}

/** A PCD's header tells whether the cloud is one view: organized (height > 1), or with a
 * VIEWPOINT off the origin; that VIEWPOINT is the sensor's position. */
void
readSensor(const std::string& path, Input& input)
{
  if (pcl::sgc::lowerCaseExtension(path) != ".pcd")
    return;
  pcl::PCLPointCloud2 header;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  int type = 0;
  unsigned int data_index = 0;
  if (pcl::PCDReader().readHeader(path, header, origin, orientation, version, type, data_index) < 0)
    return;
  input.sensor_origin = origin.head<3>();
  input.organized = header.height > 1;
  input.single_view = input.organized || !input.sensor_origin.isZero();
}

/** Loads the input once in the parent (for the evaluation and the derived parameters). */
bool
loadInput(const Options& options, Input& input, std::string& error)
{
  const std::string& path = options.input_path;
  Cloud::Ptr cloud(new Cloud);
  if (!loadCloud(path, input.samples, *cloud, error))
    return false;
  input.points = cloud->size();
  if (input.points < std::max<std::size_t>(options.normals.k, kNormalNeighbours)) {
    error = path + " has " + std::to_string(input.points) +
            " finite points; the comparison needs at least " +
            std::to_string(std::max(options.normals.k, kNormalNeighbours));
    return false;
  }
  input.spacing = meanSpacing(cloud);
  if (!(input.spacing > 0.0)) {
    error = path + ": all points coincide";
    return false;
  }
  readSensor(path, input);
  return true;
}

/** The normal orientation -orientation asks for, on this input. */
NormalSettings
resolveNormals(NormalSettings normals, const Input& input)
{
  const bool sensor = normals.mode == "sensor" || (normals.mode == "auto" && input.single_view);
  normals.orientation = sensor ? apps::NormalOrientation::sensor : apps::NormalOrientation::tree;
  normals.viewpoint = input.sensor_origin;
  return normals;
}

std::string
joinPath(const std::string& dir, const std::string& file)
{
  if (dir.empty())
    return file;
  return dir.back() == '/' ? dir + file : dir + "/" + file;
}

/** Reloads the written mesh and evaluates it against the samples. */
void
evaluate(const Input& input, const pcl::sgc::MetricsOptions& metrics, MethodResult& result)
{
  if (!result.report.ok) {
    result.error = result.report.message;
    return;
  }
  pcl::sgc::TriangleMesh mesh;
  std::string error;
  if (!pcl::sgc::loadTriangleMesh(result.mesh_path, mesh, error)) {
    result.error = "cannot reload the mesh: " + error;
    return;
  }
  result.evaluation = pcl::sgc::evaluateMesh(input.samples, mesh, metrics);
  result.surface =
      apps::surfaceToSamples(mesh, input.samples, input.spacing, kFarSpacings * input.spacing);
  result.vertices = mesh.vertices.size() - result.evaluation.topology.unreferenced_vertices;
  result.faces = mesh.triangles.size();
  result.evaluated = true;
}

std::string
jsonString(const std::string& text)
{
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    }
    else if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof(buffer), "\\u%04x", static_cast<unsigned>(c));
      out += buffer;
    }
    else
      out += c;
  }
  return out + "\"";
}

std::string
jsonNumber(double value)
{
  if (!std::isfinite(value))
    return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.9g", value);
  return buffer;
}

double
peakMb(const apps::ChildReport& r)
{
  return static_cast<double>(std::max(0L, r.rss_peak_kb - r.rss_start_kb)) / 1024.0;
}

long
largestGenus(const pcl::sgc::TopologyReport& topology)
{
  return topology.per_component.empty() ? 0 : topology.per_component.front().genus;
}

/** sgc's whole-process time over each other method's, for every pair that was evaluated. */
std::vector<std::pair<std::string, double>>
timeRatios(const std::vector<MethodResult>& results)
{
  std::vector<std::pair<std::string, double>> ratios;
  const auto sgc = std::find_if(
      results.begin(), results.end(), [](const MethodResult& r) { return r.name == "sgc"; });
  if (sgc == results.end() || !sgc->evaluated)
    return ratios;
  for (const MethodResult& r : results)
    if (&r != &*sgc && r.evaluated && r.report.total_seconds > 0.0)
      ratios.emplace_back(r.name, sgc->report.total_seconds / r.report.total_seconds);
  return ratios;
}

void
printJson(const std::string& input_path,
          const Input& input,
          const std::vector<MethodResult>& results)
{
  std::ostringstream out;
  out << "{\"input\":" << jsonString(input_path) << ",\"points\":" << input.points
      << ",\"mean_spacing\":" << jsonNumber(input.spacing)
      << ",\"afront_available\":" << (kHaveAdvancingFront ? "true" : "false")
      << ",\"sgc_time_ratios\":{";
  const std::vector<std::pair<std::string, double>> ratios = timeRatios(results);
  for (std::size_t i = 0; i < ratios.size(); ++i)
    out << (i ? "," : "") << jsonString(ratios[i].first) << ":" << jsonNumber(ratios[i].second);
  out << "},\"methods\":[";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const MethodResult& r = results[i];
    out << (i ? "," : "") << "{\"method\":" << jsonString(r.name)
        << ",\"ok\":" << (r.evaluated ? "true" : "false") << ",\"parameters\":" << r.parameters_json
        << ",\"mesh\":" << jsonString(r.mesh_path);
    if (r.evaluated) {
      out << ",\"total_seconds\":" << jsonNumber(r.report.total_seconds)
          << ",\"load_seconds\":" << jsonNumber(r.report.load_seconds)
          << ",\"seconds\":" << jsonNumber(r.report.seconds)
          << ",\"normal_seconds\":" << jsonNumber(r.report.normal_seconds)
          << ",\"peak_mb\":" << jsonNumber(peakMb(r.report)) << ",\"vertices\":" << r.vertices
          << ",\"faces\":" << r.faces
          << ",\"surface_to_samples\":{\"rms\":" << jsonNumber(r.surface.rms)
          << ",\"max\":" << jsonNumber(r.surface.max)
          << ",\"far_area_fraction\":" << jsonNumber(r.surface.far_area_fraction)
          << ",\"points\":" << r.surface.points
          << "},\"evaluation\":" << pcl::sgc::toJson(r.evaluation);
    }
    else
      out << ",\"error\":" << jsonString(r.error);
    out << "}";
  }
  out << "]}\n";
  std::fputs(out.str().c_str(), stdout);
}

void
printTable(const std::string& input_path,
           const Input& input,
           const std::vector<MethodResult>& results)
{
  std::printf("Input %s: %zu points, mean nearest-neighbour spacing s = %g\n",
              input_path.c_str(),
              input.points,
              input.spacing);
  std::printf("%-8s %7s %7s %7s %7s %8s %6s %6s %8s %8s %8s %8s %6s %6s %5s %6s %6s %5s\n",
              "method",
              "total s",
              "meth s",
              "peak MB",
              "verts",
              "faces",
              "Del %",
              ">=30 %",
              "s>m rms",
              "s>m max",
              "m>s rms",
              "m>s max",
              "far %",
              "bloops",
              "comps",
              "nm e+v",
              "self x",
              "genus");
  for (const MethodResult& r : results) {
    if (!r.evaluated) {
      std::printf("%-8s failed: %s\n", r.name.c_str(), r.error.c_str());
      continue;
    }
    const pcl::sgc::TopologyReport& t = r.evaluation.topology;
    const pcl::sgc::QualityReport& q = r.evaluation.quality;
    const pcl::sgc::DistanceReport& d = r.evaluation.distance;
    const double size =
        d.bbox_longest_edge > 0.0 ? d.bbox_longest_edge : std::numeric_limits<double>::quiet_NaN();
    std::printf("%-8s %7.2f %7.2f %7.1f %7zu %8zu %6.1f %6.1f %8.2e %8.2e %8.2e %8.2e %6.2f %6zu "
                "%5zu %6zu %6zu %5ld\n",
                r.name.c_str(),
                r.report.total_seconds,
                r.report.seconds,
                peakMb(r.report),
                r.vertices,
                r.faces,
                100.0 * q.delaunay_fraction,
                100.0 * q.min_angle_30_fraction,
                d.rms_samples_to_mesh / size,
                d.max_samples_to_mesh / size,
                r.surface.rms / size,
                r.surface.max / size,
                100.0 * r.surface.far_area_fraction,
                t.boundary_loops,
                t.components,
                t.non_manifold_edges + t.non_manifold_vertices,
                r.evaluation.self_intersections.face_pairs,
                largestGenus(t));
  }
  std::string normal_times;
  for (const MethodResult& r : results)
    if (r.evaluated && r.uses_normals)
      normal_times += apps::format(
          "%s%s %.2f s", normal_times.empty() ? "" : ", ", r.name.c_str(), r.report.normal_seconds);
  std::printf(
      "total: wall seconds of the method's process, fork to mesh written (loading included);\n"
      "meth: of which the reconstruction, normals included (%s);\n"
      "peak MB: peak resident memory of the reconstruction above the loaded input;\n"
      "s>m: from each sample to the mesh surface; m>s: from points spread over the faces (at\n"
      "most s apart, area-weighted) to their nearest sample; both over the longest bounding-\n"
      "box edge; far: share of the mesh area farther than %g s from every sample; bloops:\n"
      "boundary loops; comps: components; nm e+v: non-manifold edges + vertices; self x:\n"
      "self-intersecting face pairs (exact; faces sharing a vertex not counted); genus: of\n"
      "the largest component.\n",
      normal_times.c_str(),
      kFarSpacings);
  for (const MethodResult& r : results)
    std::printf("%-8s %s -> %s\n", r.name.c_str(), r.parameters.c_str(), r.mesh_path.c_str());
  if (!kHaveAdvancingFront)
    std::printf("afront   unavailable: built without CGAL\n");
  std::string ratio_text;
  for (const auto& [name, ratio] : timeRatios(results))
    ratio_text +=
        apps::format("%ssgc/%s %.2f", ratio_text.empty() ? "" : ", ", name.c_str(), ratio);
  if (!ratio_text.empty())
    std::printf("total time ratios: %s\n", ratio_text.c_str());
}

/** A method's result before its run: its name and where its mesh goes (DIR/NAME.ply). */
MethodResult
namedResult(const std::string& name, const std::string& outdir)
{
  MethodResult r;
  r.name = name;
  r.mesh_path = joinPath(outdir, name + ".ply");
  return r;
}

/** Runs build in a child that first loads the input into a PointXYZ cloud. */
apps::ChildReport
runMethod(const std::string& input_path,
          const std::string& mesh_path,
          const std::function<bool(const Cloud::ConstPtr&, pcl::PolygonMesh&, double&)>& build)
{
  Cloud::Ptr cloud(new Cloud);
  return apps::runInChild(
      mesh_path,
      [&](std::string& error) {
        pcl::sgc::Points points;
        return loadCloud(input_path, points, *cloud, error);
      },
      [&](pcl::PolygonMesh& mesh, double& normal_seconds, std::string& error) {
        if (build(cloud, mesh, normal_seconds))
          return true;
        error = "the method made no mesh (reason above)";
        return false;
      });
}

/** orientedNormals(), with the seconds it took. */
pcl::PointCloud<pcl::PointNormal>::Ptr
timedNormals(const Cloud::ConstPtr& cloud, const NormalSettings& settings, double& seconds)
{
  const auto t0 = std::chrono::steady_clock::now();
  const pcl::PointCloud<pcl::PointNormal>::Ptr with_normals = apps::orientedNormals(
      cloud, static_cast<int>(settings.k), settings.orientation, settings.viewpoint);
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return with_normals;
}

std::string
normalsText(const NormalSettings& normals)
{
  return apps::format("k=%u normals oriented %s",
                      normals.k,
                      normals.orientation == apps::NormalOrientation::sensor
                          ? "towards the sensor"
                          : "along a spanning tree");
}

std::string
normalsJson(const NormalSettings& normals)
{
  std::string json =
      "\"normal_k\":" + std::to_string(normals.k) + ",\"orientation\":" +
      jsonString(normals.orientation == apps::NormalOrientation::sensor ? "sensor" : "tree");
  if (normals.orientation == apps::NormalOrientation::sensor)
    json += apps::format(",\"viewpoint\":[%s,%s,%s]",
                         jsonNumber(normals.viewpoint.x()).c_str(),
                         jsonNumber(normals.viewpoint.y()).c_str(),
                         jsonNumber(normals.viewpoint.z()).c_str());
  return json;
}

/** (a) Smart Growing Cells: no normals, default parameters. */
MethodResult
runSgc(const Options& options)
{
  MethodResult r = namedResult("sgc", options.outdir);
  const std::uint32_t target = options.target_vertices;
  r.parameters =
      "defaults, target vertices " + (target ? std::to_string(target) : std::string("auto"));
  r.parameters_json = "{\"target_vertices\":" + std::to_string(target) + "}";
  r.report = runMethod(options.input_path,
                       r.mesh_path,
                       [&](const Cloud::ConstPtr& cloud, pcl::PolygonMesh& mesh, double&) {
                         pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
                         sgc.setInputCloud(cloud);
                         if (target)
                           sgc.setTargetVertices(target);
                         sgc.setNumberOfThreads(options.threads);
                         sgc.reconstruct(mesh);
                         return !mesh.polygons.empty();
                       });
  return r;
}

/** (b) Greedy projection triangulation on the oriented normals. */
MethodResult
runGp3(const Options& options, const Input& input, const NormalSettings& normals)
{
  const double radius =
      options.gp3_radius > 0.0 ? options.gp3_radius : kGp3RadiusFactor * input.spacing;
  const double mu = options.gp3_mu;
  const unsigned neighbours = options.gp3_max_neighbours;
  MethodResult r = namedResult("gp3", options.outdir);
  r.uses_normals = true;
  r.parameters =
      normalsText(normals) + apps::format(", radius %g (%g s), mu %g, max neighbours %u, angles "
                                          "45/10/120 deg, consistent normals and vertex ordering",
                                          radius,
                                          radius / input.spacing,
                                          mu,
                                          neighbours);
  r.parameters_json = "{" + normalsJson(normals) + ",\"search_radius\":" + jsonNumber(radius) +
                      ",\"mu\":" + jsonNumber(mu) +
                      ",\"max_nearest_neighbors\":" + std::to_string(neighbours) +
                      ",\"max_surface_angle_deg\":45,\"min_angle_deg\":10,"
                      "\"max_angle_deg\":120,\"normal_consistency\":true,"
                      "\"consistent_vertex_ordering\":true}";
  r.report = runMethod(
      options.input_path,
      r.mesh_path,
      [&](const Cloud::ConstPtr& cloud, pcl::PolygonMesh& mesh, double& normal_seconds) {
        const pcl::PointCloud<pcl::PointNormal>::Ptr with_normals =
            timedNormals(cloud, normals, normal_seconds);
        pcl::search::KdTree<pcl::PointNormal>::Ptr tree(new pcl::search::KdTree<pcl::PointNormal>);
        tree->setInputCloud(with_normals);
        pcl::GreedyProjectionTriangulation<pcl::PointNormal> gp3;
        gp3.setSearchRadius(radius);
        gp3.setMu(mu);
        gp3.setMaximumNearestNeighbors(static_cast<int>(neighbours));
        gp3.setMaximumSurfaceAngle(M_PI / 4.0);
        gp3.setMinimumAngle(M_PI / 18.0);
        gp3.setMaximumAngle(2.0 * M_PI / 3.0);
        gp3.setNormalConsistency(true);
        gp3.setConsistentVertexOrdering(true);
        gp3.setInputCloud(with_normals);
        gp3.setSearchMethod(tree);
        gp3.reconstruct(mesh);
        return !mesh.polygons.empty();
      });
  return r;
}

/** (c) Poisson on the oriented normals. */
MethodResult
runPoisson(const Options& options, const Input& input, const NormalSettings& normals)
{
  const int depth = options.poisson_depth ? static_cast<int>(options.poisson_depth)
                                          : (input.points > kPoissonDeepCloud ? 9 : 8);
  const double samples_per_node = options.poisson_samples_per_node;
  MethodResult r = namedResult("poisson", options.outdir);
  r.uses_normals = true;
  r.parameters = normalsText(normals) +
                 apps::format(", depth %d, samples per node %g", depth, samples_per_node);
  r.parameters_json = "{" + normalsJson(normals) + ",\"depth\":" + std::to_string(depth) +
                      ",\"samples_per_node\":" + jsonNumber(samples_per_node) + "}";
  r.report =
      runMethod(options.input_path,
                r.mesh_path,
                [&](const Cloud::ConstPtr& cloud, pcl::PolygonMesh& mesh, double& normal_seconds) {
                  const pcl::PointCloud<pcl::PointNormal>::Ptr with_normals =
                      timedNormals(cloud, normals, normal_seconds);
                  pcl::Poisson<pcl::PointNormal> poisson;
                  poisson.setDepth(depth);
                  poisson.setSamplesPerNode(static_cast<float>(samples_per_node));
                  poisson.setInputCloud(with_normals);
                  poisson.reconstruct(mesh);
                  return !mesh.polygons.empty();
                });
  return r;
}

/** The organized cloud of an organized file, any field type, invalid pixels kept as NaN
 * (pcl::OrganizedFastMesh works on the image grid). */
bool
loadOrganized(const std::string& path, Cloud& cloud, std::string& error)
{
  pcl::PCLPointCloud2 blob;
  pcl::sgc::Points points;
  if (!pcl::sgc::loadPointCloud(path, blob, error))
    return false;
  if (blob.height < 2 || !pcl::sgc::getPoints(blob, points)) {
    error = path + ": not an organized cloud with x, y and z";
    return false;
  }
  cloud.resize(blob.width, blob.height);
  for (std::size_t i = 0; i < points.size(); ++i)
    cloud[i] = pcl::PointXYZ(static_cast<float>(points[i].x()),
                             static_cast<float>(points[i].y()),
                             static_cast<float>(points[i].z()));
  cloud.is_dense = false;
  cloud.sensor_origin_.head<3>() = Eigen::Vector3f::Zero();
  return true;
}

/** (d) On organized input only: pcl::OrganizedFastMesh (apps::organizedFastMesh()). */
MethodResult
runOrganizedFastMesh(const Options& options)
{
  MethodResult r = namedResult("ofm", options.outdir);
  r.parameters = apps::kOrganizedFastMeshSetup;
  r.parameters_json = "{\"triangle_pixel_size\":1,\"triangulation\":\"adaptive_cut\","
                      "\"store_shadowed_faces\":false}";
  Cloud::Ptr cloud(new Cloud);
  r.report = apps::runInChild(
      r.mesh_path,
      [&](std::string& error) { return loadOrganized(options.input_path, *cloud, error); },
      [&](pcl::PolygonMesh& mesh, double&, std::string& error) {
        mesh = apps::organizedFastMesh(cloud);
        if (!mesh.polygons.empty())
          return true;
        error = "the method made no mesh";
        return false;
      });
  return r;
}

#ifdef PCL_SGC_HAVE_CGAL
/** (e) CGAL's advancing-front reconstruction at CGAL's defaults, on the points alone. */
MethodResult
runAdvancingFront(const Options& options)
{
  const apps::AdvancingFrontOptions afront;
  MethodResult r = namedResult("afront", options.outdir);
  r.parameters = apps::format("CGAL's defaults: radius ratio bound %g, beta %g rad, no normals",
                              afront.radius_ratio_bound,
                              afront.beta);
  r.parameters_json = "{\"radius_ratio_bound\":" + jsonNumber(afront.radius_ratio_bound) +
                      ",\"beta\":" + jsonNumber(afront.beta) + "}";
  r.report = runMethod(options.input_path,
                       r.mesh_path,
                       [&](const Cloud::ConstPtr& cloud, pcl::PolygonMesh& mesh, double&) {
                         std::string error;
                         if (apps::advancingFrontMesh(*cloud, afront, mesh, error))
                           return true;
                         print_error("%s\n", error.c_str());
                         return false;
                       });
  return r;
}
#endif

/** Evaluates every method's mesh, in the parent, after every child has finished; true when
 * all of them succeeded. */
bool
evaluateAll(const Input& input, unsigned threads, std::vector<MethodResult>& results)
{
  pcl::sgc::MetricsOptions metrics;
  metrics.threads = threads;
  bool all_ok = true;
  for (MethodResult& r : results) {
    pcl::console::print_info(stderr, "Evaluating %s\n", r.name.c_str());
    evaluate(input, metrics, r);
    all_ok = all_ok && r.evaluated;
  }
  return all_ok;
}

} // namespace

int
main(int argc, char** argv)
{
  if (apps::answeredInfoOption(argc, argv, printHelp))
    return 0;
  Options options;
  Input input;
  std::string error;
  if (!parseOptions(argc, argv, options, error) || !loadInput(options, input, error) ||
      !prepareOutputDirectory(options.outdir, error)) {
    print_error("Error: %s\n", error.c_str());
    return 1;
  }
  pcl::console::print_info(
      stderr, "Loaded %zu points, mean spacing %g\n", input.points, input.spacing);
  const NormalSettings normals = resolveNormals(options.normals, input);

  // The methods run one after the other, each in its own child process.
  std::vector<MethodResult> results;
  results.push_back(runSgc(options));
  results.push_back(runGp3(options, input, normals));
  results.push_back(runPoisson(options, input, normals));
  if (input.organized)
    results.push_back(runOrganizedFastMesh(options));
#ifdef PCL_SGC_HAVE_CGAL
  results.push_back(runAdvancingFront(options));
#endif
  const bool all_ok = evaluateAll(input, options.threads, results);
  if (options.json)
    printJson(options.input_path, input, results);
  else
    printTable(options.input_path, input, results);
  return all_ok ? 0 : kExitMethodFailed;
}
