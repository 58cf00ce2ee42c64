/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcl_sgc_compare.cpp
 * Reconstructs one point cloud with three methods and compares the results:
 *  (a) Smart Growing Cells (pcl::SmartGrowingCells, default parameters or -vertices N),
 *  (b) PCL's greedy projection triangulation (pcl::GreedyProjectionTriangulation, "GP3"),
 *  (c) PCL's Poisson reconstruction (pcl::Poisson).
 *
 * GP3 and Poisson need normals; SGC does not. They are estimated with pcl::NormalEstimation
 * over a kd-tree with k = 16 neighbours, and their estimation time is part of those methods'
 * time. PCA normals have no sign; Poisson needs consistently outward ones, so every normal
 * is flipped to point away from the centroid of the cloud. This heuristic is exact for
 * star-shaped objects (sphere, bunny body) and wrong where the surface folds back towards
 * the centroid (deep concavities, thin parts seen from the wrong side), which then shows as
 * artefacts in the Poisson mesh. GP3 gets the same normals (it ignores their sign, normal
 * consistency being off).
 *
 * Parameters of GP3 and Poisson are derived from the cloud so they work without tuning,
 * with s = the mean distance from each point to its nearest other point (exact duplicates,
 * at distance 0, are left out of the mean):
 *  - GP3: search radius (longest edge) 4 s, mu 2.5 (an edge may be up to 2.5 times the
 *    local nearest-neighbour distance), at most 100 nearest neighbours, maximum surface
 *    angle 45 deg, triangle angles between 10 deg and 120 deg, normal consistency off.
 *  - Poisson: octree depth 8 for up to 100000 points, 9 above (a depth-d octree has about
 *    4^d cells on a surface filling its bounding cube: 65536 at depth 8, so deeper levels
 *    would hold less than one sample per cell below that size), 1.5 samples per node, the
 *    other settings PCL's defaults (scale 1.1, one thread, triangles out).
 *
 * Each method runs in a child process (fork), so its wall time and memory are its own:
 * "peak MB" is the child's peak resident set size (getrusage ru_maxrss) minus its resident
 * size when it started, i.e. the memory the method itself needed on top of the loaded cloud.
 * The child writes its mesh (DIR/sgc.ply, DIR/gp3.ply, DIR/poisson.ply, binary PLY) after
 * the measurements (an existing file of that name is removed first, so a failed method
 * leaves none); the parent then reloads each file and evaluates it against the input
 * points with pcl::sgc::evaluateMesh (what pcl_sgc_evaluate prints).
 *
 * Output: one table on stdout (or one JSON object with -json); progress and errors go to
 * stderr. Exit codes: 0 all three methods succeeded, 1 bad command line, unreadable input
 * or unwritable output directory, 3 at least one method failed (its row says why). */

#include "common/cloud_conversion.h"
#include "common/command_line.h"

#include <pcl_sgc/mesh_metrics.h>
#include <pcl_sgc/point_io.h>
#include <pcl_sgc/smart_growing_cells.h>
#include <pcl/common/centroid.h>
#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/conversions.h>
#include <pcl/features/normal_3d.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/gp3.h>
#include <pcl/surface/poisson.h>

#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace apps = pcl::sgc::apps;
using pcl::console::print_error;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

constexpr int kNormalNeighbours = 16;
constexpr double kGp3RadiusFactor = 4.0;
constexpr double kGp3Mu = 2.5;
constexpr int kGp3MaxNeighbours = 100;
constexpr std::size_t kPoissonDeepCloud = 100000;
constexpr float kPoissonSamplesPerNode = 1.5f;
constexpr int kExitMethodFailed = 3;

const apps::OptionTable&
optionTable()
{
  static const apps::OptionTable table{
      {"-outdir", 1, "DIR", "where sgc.ply, gp3.ply and poisson.ply are written (default .)"},
      {"-vertices", 1, "N", "SGC vertices to grow to; 0 = from the input size (default 0)"},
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
      "Usage: %s INPUT [-outdir DIR] [-vertices N] [-json]\n"
      "%s"
      "GP3 and Poisson get PCA normals (k = %d) flipped away from the centroid, and\n"
      "parameters derived from the mean nearest-neighbour distance s: GP3 radius %g s,\n"
      "mu %g; Poisson depth 8 (9 above %zu points), %g samples per node.\n"
      "Each method runs in its own process; time and peak memory are that process's.\n",
      program,
      apps::helpRows(rows, 12).c_str(),
      kNormalNeighbours,
      kGp3RadiusFactor,
      kGp3Mu,
      kPoissonDeepCloud,
      static_cast<double>(kPoissonSamplesPerNode));
}

/** What the command line asks for. */
struct Options {
  std::string input_path;
  std::string outdir = ".";
  std::uint32_t target_vertices = 0; ///< 0: from the input size
  bool json = false;
};

/** Parses and checks the command line, the output directory included. */
bool
parseOptions(int argc, char** argv, Options& options, std::string& error)
{
  apps::CommandLine line;
  if (!line.parse(argc, argv, optionTable(), {"INPUT"}, error))
    return false;
  options.input_path = line.positional().front();
  options.json = line.has("-json");
  line.readText("-outdir", options.outdir);
  if (line.has("-vertices") &&
      (!line.readNumber("-vertices", options.target_vertices, error) ||
       (options.target_vertices != 0 && options.target_vertices < 4))) {
    error = "invalid value '" + line.values("-vertices").front() + "' for -vertices (0 or >= 4)";
    return false;
  }
  if (!apps::checkWritableDirectory(options.outdir, error)) {
    error = "output " + error;
    return false;
  }
  return true;
}

/** What a child process reports back through its pipe (plain data). */
struct ChildReport {
  int ok = 0;                 ///< 1 when the mesh was built and written
  double seconds = 0.0;       ///< wall time of the method (normals included)
  double normal_seconds = 0.0; ///< of which normal estimation
  long rss_start_kb = 0;      ///< ru_maxrss when the child started
  long rss_peak_kb = 0;       ///< ru_maxrss after the method, before writing
  char message[512] = {};     ///< the reason when ok == 0
};

/** Everything known about one method after its run and evaluation. */
struct MethodResult {
  std::string name;       ///< "sgc", "gp3", "poisson"
  std::string parameters; ///< human-readable settings
  std::string parameters_json;
  std::string mesh_path;
  ChildReport report;
  bool evaluated = false;
  std::string error; ///< why it failed (run or evaluation)
  pcl::sgc::MeshEvaluation evaluation;
  std::size_t vertices = 0; ///< referenced vertices
  std::size_t faces = 0;
};

long
maxRssKb()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

double
secondsSince(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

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

/** PCA normals (k neighbours), flipped to point away from the centroid; points whose normal
 * could not be estimated (NaN) are dropped. */
pcl::PointCloud<pcl::PointNormal>::Ptr
orientedNormals(const Cloud::ConstPtr& cloud)
{
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  estimation.setInputCloud(cloud);
  estimation.setSearchMethod(tree);
  estimation.setKSearch(kNormalNeighbours);
  pcl::PointCloud<pcl::Normal> normals;
  estimation.compute(normals);

  Eigen::Vector4f centroid;
  pcl::compute3DCentroid(*cloud, centroid);
  pcl::PointCloud<pcl::PointNormal>::Ptr out(new pcl::PointCloud<pcl::PointNormal>);
  out->reserve(cloud->size());
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    const pcl::PointXYZ& p = (*cloud)[i];
    const pcl::Normal& n = normals[i];
    if (!std::isfinite(n.normal_x) || !std::isfinite(n.normal_y) || !std::isfinite(n.normal_z))
      continue;
    pcl::PointNormal q;
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    const Eigen::Vector3f outward = p.getVector3fMap() - centroid.head<3>();
    const float sign = n.getNormalVector3fMap().dot(outward) < 0.0f ? -1.0f : 1.0f;
    q.normal_x = sign * n.normal_x;
    q.normal_y = sign * n.normal_y;
    q.normal_z = sign * n.normal_z;
    q.curvature = n.curvature;
    out->push_back(q);
  }
  out->width = static_cast<std::uint32_t>(out->size());
  out->height = 1;
  out->is_dense = true;
  return out;
}

/** Runs build in a child process: build fills the mesh (or a reason) and the time spent on
 * normals; the child writes the mesh to path and reports through a pipe. */
ChildReport
runInChild(const std::string& path,
           const std::function<bool(pcl::PolygonMesh&, double&, std::string&)>& build)
{
  ChildReport report;
  // A mesh left by an earlier run must not pass for this run's result if the method fails.
  std::remove(path.c_str());
  int fds[2];
  if (::pipe(fds) != 0) {
    std::snprintf(report.message, sizeof(report.message), "pipe failed: %s", std::strerror(errno));
    return report;
  }
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    std::snprintf(report.message, sizeof(report.message), "fork failed: %s", std::strerror(errno));
    ::close(fds[0]);
    ::close(fds[1]);
    return report;
  }
  if (pid == 0) {
    ::close(fds[0]);
    // Stdout carries only the parent's table or JSON: anything a method prints (PCL's
    // Poisson writes diagnostics to stdout) goes to stderr.
    ::dup2(STDERR_FILENO, STDOUT_FILENO);
    ChildReport r;
    r.rss_start_kb = maxRssKb();
    pcl::PolygonMesh mesh;
    std::string error;
    const auto t0 = std::chrono::steady_clock::now();
    bool ok = build(mesh, r.normal_seconds, error);
    r.seconds = secondsSince(t0);
    r.rss_peak_kb = maxRssKb();
    if (ok && mesh.polygons.empty()) {
      ok = false;
      error = "the method produced no triangles";
    }
    if (ok && !pcl::sgc::savePolygonMesh(path, mesh, error))
      ok = false;
    r.ok = ok ? 1 : 0;
    if (!ok)
      std::snprintf(r.message, sizeof(r.message), "%s", error.c_str());
    const char* bytes = reinterpret_cast<const char*>(&r);
    std::size_t done = 0;
    while (done < sizeof(r)) {
      const ssize_t w = ::write(fds[1], bytes + done, sizeof(r) - done);
      if (w <= 0)
        break;
      done += static_cast<std::size_t>(w);
    }
    ::close(fds[1]);
    std::fflush(nullptr);
    ::_exit(ok ? 0 : 1);
  }
  ::close(fds[1]);
  char* bytes = reinterpret_cast<char*>(&report);
  std::size_t done = 0;
  while (done < sizeof(report)) {
    const ssize_t r = ::read(fds[0], bytes + done, sizeof(report) - done);
    if (r < 0 && errno == EINTR)
      continue;
    if (r <= 0)
      break;
    done += static_cast<std::size_t>(r);
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (done != sizeof(report)) {
    report = ChildReport();
    if (WIFSIGNALED(status))
      std::snprintf(report.message,
                    sizeof(report.message),
                    "the process died of signal %d (%s)",
                    WTERMSIG(status),
                    strsignal(WTERMSIG(status)));
    else
      std::snprintf(report.message, sizeof(report.message), "the process reported nothing");
  }
  report.message[sizeof(report.message) - 1] = '\0';
  return report;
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
evaluate(const pcl::sgc::Points& samples, MethodResult& result)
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
  result.evaluation = pcl::sgc::evaluateMesh(samples, mesh);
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
peakMb(const ChildReport& r)
{
  return static_cast<double>(std::max(0L, r.rss_peak_kb - r.rss_start_kb)) / 1024.0;
}

long
largestGenus(const pcl::sgc::TopologyReport& topology)
{
  return topology.per_component.empty() ? 0 : topology.per_component.front().genus;
}

void
printJson(const std::string& input,
          std::size_t points,
          double spacing,
          const std::vector<MethodResult>& results)
{
  std::ostringstream out;
  out << "{\"input\":" << jsonString(input) << ",\"points\":" << points
      << ",\"mean_spacing\":" << jsonNumber(spacing) << ",\"methods\":[";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const MethodResult& r = results[i];
    out << (i ? "," : "") << "{\"method\":" << jsonString(r.name)
        << ",\"ok\":" << (r.evaluated ? "true" : "false")
        << ",\"parameters\":" << r.parameters_json << ",\"mesh\":" << jsonString(r.mesh_path);
    if (r.evaluated) {
      out << ",\"seconds\":" << jsonNumber(r.report.seconds)
          << ",\"normal_seconds\":" << jsonNumber(r.report.normal_seconds)
          << ",\"peak_mb\":" << jsonNumber(peakMb(r.report))
          << ",\"vertices\":" << r.vertices << ",\"faces\":" << r.faces
          << ",\"evaluation\":" << pcl::sgc::toJson(r.evaluation);
    }
    else
      out << ",\"error\":" << jsonString(r.error);
    out << "}";
  }
  out << "]}\n";
  std::fputs(out.str().c_str(), stdout);
}

void
printTable(const std::string& input,
           std::size_t points,
           double spacing,
           const std::vector<MethodResult>& results)
{
  std::printf("Input %s: %zu points, mean nearest-neighbour spacing %g\n",
              input.c_str(),
              points,
              spacing);
  std::printf("%-8s %8s %8s %8s %8s %7s %7s %7s %9s %9s %6s %5s %7s %5s\n",
              "method",
              "time s",
              "peak MB",
              "verts",
              "faces",
              "Del %",
              ">=30 %",
              "val6 %",
              "RMS/size",
              "max/size",
              "bloops",
              "comps",
              "nm e+v",
              "genus");
  for (const MethodResult& r : results) {
    if (!r.evaluated) {
      std::printf("%-8s failed: %s\n", r.name.c_str(), r.error.c_str());
      continue;
    }
    const pcl::sgc::TopologyReport& t = r.evaluation.topology;
    const pcl::sgc::QualityReport& q = r.evaluation.quality;
    const pcl::sgc::DistanceReport& d = r.evaluation.distance;
    const double size = d.bbox_longest_edge > 0.0 ? d.bbox_longest_edge
                                                  : std::numeric_limits<double>::quiet_NaN();
    std::printf("%-8s %8.2f %8.1f %8zu %8zu %7.1f %7.1f %7.1f %9.2e %9.2e %6zu %5zu %7zu %5ld\n",
                r.name.c_str(),
                r.report.seconds,
                peakMb(r.report),
                r.vertices,
                r.faces,
                100.0 * q.delaunay_fraction,
                100.0 * q.min_angle_30_fraction,
                100.0 * q.valence6_fraction,
                d.rms_samples_to_mesh / size,
                d.max_mesh_to_samples / size,
                t.boundary_loops,
                t.components,
                t.non_manifold_edges + t.non_manifold_vertices,
                largestGenus(t));
  }
  std::printf("time: wall seconds of the method (GP3 and Poisson include normal estimation:");
  for (const MethodResult& r : results)
    if (r.evaluated && r.name != "sgc")
      std::printf(" %s %.2f s", r.name.c_str(), r.report.normal_seconds);
  std::printf(")\n"
              "peak MB: peak resident memory of the method's process above its start;\n"
              "RMS/size: RMS sample-to-mesh distance, max/size: largest mesh-vertex-to-"
              "nearest-sample\ndistance, both over the longest bounding-box edge; bloops: "
              "boundary loops; comps:\ncomponents; nm e+v: non-manifold edges + vertices; "
              "genus: of the largest component.\n");
  for (const MethodResult& r : results)
    std::printf("%-8s %s -> %s\n", r.name.c_str(), r.parameters.c_str(), r.mesh_path.c_str());
}

/** The input, loaded once before the children are forked (so loading is in no method's
 * time or memory): finite PointXYZ points for the methods, doubles for the evaluation, and
 * the mean nearest-neighbour spacing the methods' parameters derive from. */
bool
loadInput(const std::string& path,
          Cloud::Ptr& cloud,
          pcl::sgc::Points& samples,
          double& spacing,
          std::string& error)
{
  pcl::PCLPointCloud2 blob;
  if (!pcl::sgc::loadPointCloud(path, blob, error) ||
      !pcl::sgc::loadPoints(path, samples, error)) {
    error = "cannot load " + error;
    return false;
  }
  cloud.reset(new Cloud);
  if (!apps::toPointCloud(blob, apps::LocalFrame{}, *cloud, error)) {
    error = path + ": " + error;
    return false;
  }
  if (cloud->size() < static_cast<std::size_t>(kNormalNeighbours)) {
    error = path + " has " + std::to_string(cloud->size()) +
            " finite points; the comparison needs at least " + std::to_string(kNormalNeighbours);
    return false;
  }
  blob = pcl::PCLPointCloud2(); // not needed any more: keep the children's baseline small
  spacing = meanSpacing(cloud);
  if (!(spacing > 0.0)) {
    error = path + ": all points coincide";
    return false;
  }
  return true;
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

/** orientedNormals(), with the seconds it took. */
pcl::PointCloud<pcl::PointNormal>::Ptr
timedNormals(const Cloud::ConstPtr& cloud, double& seconds)
{
  const auto t0 = std::chrono::steady_clock::now();
  const pcl::PointCloud<pcl::PointNormal>::Ptr with_normals = orientedNormals(cloud);
  seconds = secondsSince(t0);
  return with_normals;
}

/** (a) Smart Growing Cells: no normals, default parameters. */
MethodResult
runSgc(const Cloud::ConstPtr& cloud, std::uint32_t target_vertices, const std::string& outdir)
{
  MethodResult r = namedResult("sgc", outdir);
  r.parameters = "defaults, target vertices " +
                 (target_vertices ? std::to_string(target_vertices) : std::string("auto"));
  r.parameters_json = "{\"target_vertices\":" + std::to_string(target_vertices) + "}";
  r.report = runInChild(r.mesh_path, [&](pcl::PolygonMesh& mesh, double&, std::string& e) {
    pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
    sgc.setInputCloud(cloud);
    if (target_vertices)
      sgc.setTargetVertices(target_vertices);
    sgc.reconstruct(mesh);
    e = "pcl::SmartGrowingCells failed (reason above)";
    return !mesh.polygons.empty();
  });
  return r;
}

/** (b) Greedy projection triangulation on the oriented PCA normals. */
MethodResult
runGp3(const Cloud::ConstPtr& cloud, double spacing, const std::string& outdir)
{
  const double gp3_radius = kGp3RadiusFactor * spacing;
  MethodResult r = namedResult("gp3", outdir);
  char text[256];
  std::snprintf(text,
                sizeof(text),
                "k=%d normals, radius %g (%g s), mu %g, max neighbours %d, angles 45/10/120 deg",
                kNormalNeighbours,
                gp3_radius,
                kGp3RadiusFactor,
                kGp3Mu,
                kGp3MaxNeighbours);
  r.parameters = text;
  r.parameters_json = "{\"normal_k\":" + std::to_string(kNormalNeighbours) +
                      ",\"search_radius\":" + jsonNumber(gp3_radius) +
                      ",\"mu\":" + jsonNumber(kGp3Mu) +
                      ",\"max_nearest_neighbors\":" + std::to_string(kGp3MaxNeighbours) +
                      ",\"max_surface_angle_deg\":45,\"min_angle_deg\":10,"
                      "\"max_angle_deg\":120}";
  r.report = runInChild(r.mesh_path, [&](pcl::PolygonMesh& mesh, double& normal_seconds,
                                         std::string& e) {
    const pcl::PointCloud<pcl::PointNormal>::Ptr with_normals =
        timedNormals(cloud, normal_seconds);
    pcl::search::KdTree<pcl::PointNormal>::Ptr tree(new pcl::search::KdTree<pcl::PointNormal>);
    tree->setInputCloud(with_normals);
    pcl::GreedyProjectionTriangulation<pcl::PointNormal> gp3;
    gp3.setSearchRadius(gp3_radius);
    gp3.setMu(kGp3Mu);
    gp3.setMaximumNearestNeighbors(kGp3MaxNeighbours);
    gp3.setMaximumSurfaceAngle(M_PI / 4.0);
    gp3.setMinimumAngle(M_PI / 18.0);
    gp3.setMaximumAngle(2.0 * M_PI / 3.0);
    gp3.setNormalConsistency(false);
    gp3.setInputCloud(with_normals);
    gp3.setSearchMethod(tree);
    gp3.reconstruct(mesh);
    e = "pcl::GreedyProjectionTriangulation failed (reason above)";
    return !mesh.polygons.empty();
  });
  return r;
}

/** (c) Poisson on the oriented PCA normals. */
MethodResult
runPoisson(const Cloud::ConstPtr& cloud, const std::string& outdir)
{
  const int depth = cloud->size() > kPoissonDeepCloud ? 9 : 8;
  MethodResult r = namedResult("poisson", outdir);
  char text[256];
  std::snprintf(text,
                sizeof(text),
                "k=%d normals flipped away from the centroid, depth %d, samples per node %g",
                kNormalNeighbours,
                depth,
                static_cast<double>(kPoissonSamplesPerNode));
  r.parameters = text;
  r.parameters_json = "{\"normal_k\":" + std::to_string(kNormalNeighbours) +
                      ",\"depth\":" + std::to_string(depth) + ",\"samples_per_node\":" +
                      jsonNumber(static_cast<double>(kPoissonSamplesPerNode)) + "}";
  r.report = runInChild(r.mesh_path, [&](pcl::PolygonMesh& mesh, double& normal_seconds,
                                         std::string& e) {
    const pcl::PointCloud<pcl::PointNormal>::Ptr with_normals =
        timedNormals(cloud, normal_seconds);
    pcl::Poisson<pcl::PointNormal> poisson;
    poisson.setDepth(depth);
    poisson.setSamplesPerNode(kPoissonSamplesPerNode);
    poisson.setInputCloud(with_normals);
    poisson.reconstruct(mesh);
    e = "pcl::Poisson failed (reason above)";
    return !mesh.polygons.empty();
  });
  return r;
}

/** Evaluates every method's mesh, in the parent, after every child has finished; true when
 * all of them succeeded. */
bool
evaluateAll(const pcl::sgc::Points& samples, std::vector<MethodResult>& results)
{
  bool all_ok = true;
  for (MethodResult& r : results) {
    pcl::console::print_info(stderr, "Evaluating %s\n", r.name.c_str());
    evaluate(samples, r);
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
  Cloud::Ptr cloud;
  pcl::sgc::Points samples;
  double spacing = 0.0;
  std::string error;
  if (!parseOptions(argc, argv, options, error) ||
      !loadInput(options.input_path, cloud, samples, spacing, error)) {
    print_error("Error: %s\n", error.c_str());
    return 1;
  }
  const std::size_t points = cloud->size();
  pcl::console::print_info(stderr, "Loaded %zu points, mean spacing %g\n", points, spacing);

  // The methods run one after the other, each in its own child process.
  std::vector<MethodResult> results;
  results.push_back(runSgc(cloud, options.target_vertices, options.outdir));
  results.push_back(runGp3(cloud, spacing, options.outdir));
  results.push_back(runPoisson(cloud, options.outdir));
  const bool all_ok = evaluateAll(samples, results);
  if (options.json)
    printJson(options.input_path, points, spacing, results);
  else
    printTable(options.input_path, points, spacing, results);
  return all_ok ? 0 : kExitMethodFailed;
}
