/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcl_sgc_make_cloud.cpp
 * pcl_sgc_make_cloud: a large test input, a binary PCD of N points streamed to disk so that
 * no more than the source sits in memory, made either from registered range scans (the
 * scans' points in order, then repeated with Gaussian noise of a given number of sample
 * spacings) or from a triangle mesh (N points uniform over its area, with Gaussian noise of
 * a given number of the samples' spacing): one surface, whatever the number of points.
 * Deterministic per seed. bench/scale.sh makes its inputs with it. */

#include "common/command_line.h"
#include "common/range_scans.h"

#include <pcl_sgc/point_io.h>

#include <pcl/console/print.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace {

namespace apps = pcl::sgc::apps;
namespace fs = std::filesystem;

apps::OptionTable
optionTable()
{
  return {{"-conf", 1, "FILE", "registered range scans (Stanford .conf)"},
          {"-mesh", 1, "FILE",
           "instead: points uniform over this triangle mesh's area\n"
           "(.ply, .vtk, .obj or .stl)"},
          {"-points", 1, "N", "points to write (default: those of the scans;\n"
                              "with -mesh 1,000,000)"},
          {"-noise", 1, "X",
           "standard deviation of the noise on each axis of the repeated\n"
           "points, in sample spacings (median nearest-neighbour distance\n"
           "of the scans; with -mesh sqrt(area / points)); default 0.3"},
          {"-seed", 1, "N", "seed of the noise (default 1)"},
          {"-q", 0, "", "quiet: errors only"}};
}

void
printHelp(const char* program)
{
  pcl::console::print_info(
      "Make a large point cloud from registered range scans (their points, then\n"
      "repeated with Gaussian noise) or from a triangle mesh (points uniform over\n"
      "its area, with Gaussian noise), written as a binary PCD without holding it.\n"
      "Usage: %s (-conf FILE.conf | -mesh FILE) OUTPUT.pcd [options]\nOptions:\n%s",
      program,
      apps::helpRows(apps::helpRows(optionTable()), 16).c_str());
}

struct Options {
  std::string conf, mesh, output;
  std::uint64_t points = 0;
  double noise = 0.3;
  std::uint64_t seed = 1;
};

bool
parseOptions(int argc, char** argv, Options& options, std::string& error)
{
  apps::CommandLine line;
  if (!line.parse(argc, argv, optionTable(), {"OUTPUT"}, error))
    return false;
  options.output = line.positional()[0];
  line.readText("-conf", options.conf);
  line.readText("-mesh", options.mesh);
  if (options.conf.empty() == options.mesh.empty()) {
    error = "one of -conf FILE and -mesh FILE is needed";
    return false;
  }
  if (!apps::checkOutputPath(options.output, {".pcd"}, error) ||
      !line.readNumber("-points", options.points, error) ||
      !line.readNumber("-noise", options.noise, error) ||
      !line.readNumber("-seed", options.seed, error))
    return false;
  if (!std::isfinite(options.noise) || options.noise < 0.0) {
    error = "invalid value for -noise (X >= 0)";
    return false;
  }
  return true;
}

/** The median distance from a point to its nearest other point. */
double
sampleSpacing(const pcl::sgc::Points& points)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const Eigen::Vector3d& p : points)
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                   static_cast<float>(p.z())));
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  std::vector<double> nearest;
  nearest.reserve(cloud->size());
  pcl::Indices index(2);
  std::vector<float> distance(2);
  for (const pcl::PointXYZ& p : *cloud)
    if (tree.nearestKSearch(p, 2, index, distance) == 2)
      nearest.push_back(std::sqrt(static_cast<double>(distance[1])));
  if (nearest.empty())
    return 0.0;
  std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
  return nearest[nearest.size() / 2];
}

/** Gaussian numbers by the Box-Muller transform of std::mt19937_64, whose sequence the
 * standard fixes (std::normal_distribution's algorithm is each library's own): the same seed
 * gives the same cloud with every standard library. */
class Gaussian {
public:
  explicit Gaussian(std::uint64_t seed) : engine_(seed) {}

  double
  operator()()
  {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    constexpr double kTwoPi = 6.283185307179586;
    const double u = (static_cast<double>(engine_() >> 11) + 1.0) * (1.0 / 9007199254740992.0);
    const double v = static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0);
    const double r = std::sqrt(-2.0 * std::log(u));
    spare_ = r * std::sin(kTwoPi * v);
    has_spare_ = true;
    return r * std::cos(kTwoPi * v);
  }

private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/** Writes points points, the i-th of them pointAt(i), as a binary PCD to a temporary file
 * beside path, then renames it into place. The PCD is written by hand: PCL's writers take a
 * whole cloud in memory, which is what this tool is for not holding (200 million points are
 * 2.4 GB). */
template <class PointAt>
bool
writeCloud(const std::string& path, std::uint64_t points, PointAt pointAt, std::string& error)
{
  const fs::path target(path);
  const fs::path temporary = target.parent_path() / (target.filename().string() + ".partial");
  std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
  out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\n"
         "SIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH "
      << points << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << points
      << "\nDATA binary\n";
  std::vector<float> buffer;
  constexpr std::size_t kChunk = 1 << 18;
  buffer.reserve(3 * kChunk);
  for (std::uint64_t i = 0; i < points && out; ++i) {
    const Eigen::Vector3d p = pointAt(i);
    for (int k = 0; k < 3; ++k)
      buffer.push_back(static_cast<float>(p[k]));
    if (buffer.size() == buffer.capacity() || i + 1 == points) {
      out.write(reinterpret_cast<const char*>(buffer.data()),
                static_cast<std::streamsize>(buffer.size() * sizeof(float)));
      buffer.clear();
    }
  }
  out.close();
  std::error_code ec;
  if (!out || (fs::rename(temporary, target, ec), ec)) {
    fs::remove(temporary, ec);
    error = "cannot write " + path;
    return false;
  }
  return true;
}

/** The scans' points in order, then repeated with noise of sigma on each axis. */
bool
writeFromScans(const Options& options, std::string& error)
{
  pcl::sgc::Points scans;
  if (!apps::loadRangeScans(options.conf, scans, error))
    return false;
  const std::uint64_t points = options.points == 0 ? scans.size() : options.points;
  const double spacing = sampleSpacing(scans);
  const double sigma = options.noise * spacing;
  Gaussian noise(options.seed);
  const auto pointAt = [&](std::uint64_t i) {
    Eigen::Vector3d p = scans[static_cast<std::size_t>(i % scans.size())];
    if (i >= scans.size())
      for (int k = 0; k < 3; ++k)
        p[k] += sigma * noise();
    return p;
  };
  if (!writeCloud(options.output, points, pointAt, error))
    return false;
  pcl::console::print_info("Wrote %llu points (%zu scan points, then repeated with noise of "
                           "%g x the spacing %g) to %s\n",
                           static_cast<unsigned long long>(points), scans.size(), options.noise,
                           spacing, options.output.c_str());
  return true;
}

/** Points uniform over the mesh's area: a triangle by binary search of its cumulative area,
 * a point on it by the square-root map of two uniform numbers, then noise of sigma on each
 * axis. The uniform numbers are the top 53 bits of std::mt19937_64 (its sequence is fixed by
 * the standard, std::uniform_real_distribution's algorithm is not). */
bool
writeFromMesh(const Options& options, std::string& error)
{
  pcl::sgc::TriangleMesh mesh;
  if (!pcl::sgc::loadTriangleMesh(options.mesh, mesh, error))
    return false;
  std::vector<double> cumulative;
  cumulative.reserve(mesh.triangles.size());
  double area = 0.0;
  for (const pcl::sgc::Triangle& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    area += 0.5 * (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).norm();
    cumulative.push_back(area);
  }
  if (!(area > 0.0)) {
    error = options.mesh + " has no triangle of positive area";
    return false;
  }
  const std::uint64_t points = options.points == 0 ? 1000000 : options.points;
  const double spacing = std::sqrt(area / static_cast<double>(points));
  const double sigma = options.noise * spacing;
  std::mt19937_64 engine(options.seed);
  const auto uniform = [&engine] {
    return static_cast<double>(engine() >> 11) * (1.0 / 9007199254740992.0);
  };
  Gaussian noise(options.seed ^ 0x9e3779b97f4a7c15ull);
  const auto pointAt = [&](std::uint64_t) {
    const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), uniform() * area);
    const pcl::sgc::Triangle& t =
        mesh.triangles[std::min<std::size_t>(static_cast<std::size_t>(it - cumulative.begin()),
                                              mesh.triangles.size() - 1)];
    const double r = std::sqrt(uniform());
    const double s = uniform();
    Eigen::Vector3d p = (1.0 - r) * mesh.vertices[t[0]] + r * (1.0 - s) * mesh.vertices[t[1]] +
                        r * s * mesh.vertices[t[2]];
    for (int k = 0; k < 3; ++k)
      p[k] += sigma * noise();
    return p;
  };
  if (!writeCloud(options.output, points, pointAt, error))
    return false;
  pcl::console::print_info("Wrote %llu points uniform over %zu triangles (area %g, spacing %g, "
                           "noise %g x the spacing) to %s\n",
                           static_cast<unsigned long long>(points), mesh.triangles.size(), area,
                           spacing, options.noise, options.output.c_str());
  return true;
}

} // namespace

int
main(int argc, char** argv)
{
  if (apps::answeredInfoOption(argc, argv, printHelp))
    return 0;
  Options options;
  std::string error;
  const bool written =
      parseOptions(argc, argv, options, error) &&
      (options.mesh.empty() ? writeFromScans(options, error) : writeFromMesh(options, error));
  if (!written) {
    pcl::console::print_error("Error: %s\n", error.c_str());
    return 1;
  }
  return 0;
}
