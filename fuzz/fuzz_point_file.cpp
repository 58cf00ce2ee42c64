/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// libFuzzer target: arbitrary bytes as a point cloud file. The input is written
// to a temporary file with each of the extensions .pcd, .ply and .xyz in turn,
// and read with pcl::sgc::loadPointCloud and pcl::sgc::loadPoints. Both must
// return true or false (with an error on false), never crash, hang or throw.
#include <pcl_sgc/point_io.h>
#include <pcl/console/print.h>
#include <pcl/PCLPointCloud2.h>

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

/** A private directory for this process's temporary files, removed at exit. */
const std::filesystem::path&
workDirectory()
{
  static const std::filesystem::path dir = [] {
    std::filesystem::path d = std::filesystem::temp_directory_path() /
                              ("pcl_sgc_fuzz_point_file." + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(workDirectory(), ec);
    });
    return d;
  }();
  return dir;
}

void
check(bool ok, const std::string& error, const char* what, const std::string& path)
{
  if (!ok && error.empty()) {
    std::fprintf(stderr, "fuzz_point_file: %s failed without an error on %s\n", what,
                 path.c_str());
    std::abort();
  }
}

} // namespace

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const bool quiet = [] {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    return true;
  }();
  (void)quiet;
  for (const char* extension : {".pcd", ".ply", ".xyz"}) {
    const std::string path = (workDirectory() / (std::string("input") + extension)).string();
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
      if (!out) {
        std::fprintf(stderr, "fuzz_point_file: cannot write %s\n", path.c_str());
        std::abort();
      }
    }
    pcl::PCLPointCloud2 cloud;
    std::string error;
    check(pcl::sgc::loadPointCloud(path, cloud, error), error, "loadPointCloud", path);
    pcl::sgc::Points points;
    error.clear();
    const bool ok = pcl::sgc::loadPoints(path, points, error);
    check(ok, error, "loadPoints", path);
    if (ok && points.empty()) {
      std::fprintf(stderr, "fuzz_point_file: loadPoints succeeded with no points\n");
      std::abort();
    }
  }
  return 0;
}
