/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file pcl_sgc_make_cloud.cpp
 * pcl_sgc_make_cloud: a large test input made from registered range scans: a binary PCD of
 * N points, the scans' points in order, then repeated with Gaussian noise of a given number
 * of sample spacings (deterministic per seed), streamed to disk so that no more than the
 * scans sit in memory. bench/scale.sh makes its inputs with it. */

#include "common/command_line.h"
#include "common/range_scans.h"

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
          {"-points", 1, "N", "points to write (default: those of the scans)"},
          {"-noise", 1, "X",
           "standard deviation of the noise on each axis of the repeated\n"
           "points, in sample spacings (median nearest-neighbour distance\n"
           "of the scans; default 0.3)"},
          {"-seed", 1, "N", "seed of the noise (default 1)"},
          {"-q", 0, "", "quiet: errors only"}};
}

void
printHelp(const char* program)
{
  pcl::console::print_info(
      "Make a large point cloud from registered range scans: their points, then\n"
      "repeated with Gaussian noise, written as a binary PCD without holding it.\n"
      "Usage: %s -conf FILE.conf OUTPUT.pcd [options]\nOptions:\n%s",
      program,
      apps::helpRows(apps::helpRows(optionTable()), 16).c_str());
}

struct Options {
  std::string conf, output;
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
  if (options.conf.empty()) {
    error = "-conf FILE is needed";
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

/** Writes the cloud to a temporary file beside path, then renames it into place. The PCD
 * is written by hand: PCL's writers take a whole cloud in memory, which is what this tool
 * is for not holding (200 million points are 2.4 GB). */
bool
writeCloud(const Options& options,
           const pcl::sgc::Points& scans,
           double sigma,
           std::string& error)
{
  const fs::path target(options.output);
  const fs::path temporary = target.parent_path() / (target.filename().string() + ".partial");
  std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
  out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\n"
         "SIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH "
      << options.points << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << options.points
      << "\nDATA binary\n";
  Gaussian noise(options.seed);
  std::vector<float> buffer;
  constexpr std::size_t kChunk = 1 << 18;
  buffer.reserve(3 * kChunk);
  for (std::uint64_t i = 0; i < options.points && out; ++i) {
    Eigen::Vector3d p = scans[static_cast<std::size_t>(i % scans.size())];
    if (i >= scans.size())
      for (int k = 0; k < 3; ++k)
        p[k] += sigma * noise();
    for (int k = 0; k < 3; ++k)
      buffer.push_back(static_cast<float>(p[k]));
    if (buffer.size() == buffer.capacity() || i + 1 == options.points) {
      out.write(reinterpret_cast<const char*>(buffer.data()),
                static_cast<std::streamsize>(buffer.size() * sizeof(float)));
      buffer.clear();
    }
  }
  out.close();
  std::error_code ec;
  if (!out || (fs::rename(temporary, target, ec), ec)) {
    fs::remove(temporary, ec);
    error = "cannot write " + options.output;
    return false;
  }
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
  pcl::sgc::Points scans;
  if (!parseOptions(argc, argv, options, error) ||
      !apps::loadRangeScans(options.conf, scans, error)) {
    pcl::console::print_error("Error: %s\n", error.c_str());
    return 1;
  }
  if (options.points == 0)
    options.points = scans.size();
  const double spacing = sampleSpacing(scans);
  if (!writeCloud(options, scans, options.noise * spacing, error)) {
    pcl::console::print_error("Error: %s\n", error.c_str());
    return 1;
  }
  pcl::console::print_info("Wrote %llu points (%zu scan points, then repeated with noise of "
                           "%g x the spacing %g) to %s\n",
                           static_cast<unsigned long long>(options.points),
                           scans.size(),
                           options.noise,
                           spacing,
                           options.output.c_str());
  return 0;
}
