/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/PolygonMesh.h>

#include <functional>
#include <string>

/** \file child_process.h
 * One reconstruction method run the way a user's program would run it, in a process of its
 * own (fork): load the input, build the mesh, write it. */

namespace pcl {
namespace sgc {
namespace apps {

/** What a child process reports back through its pipe (plain data). */
struct ChildReport {
  int ok = 0;                  ///< 1 when the mesh was built and written
  double total_seconds = 0.0;  ///< wall time from the fork to the mesh written
  double load_seconds = 0.0;   ///< of which loading the input
  double seconds = 0.0;        ///< of which the method (normals included)
  double normal_seconds = 0.0; ///< of which normal estimation and orientation
  long rss_start_kb = 0;       ///< resident size after loading, when the method started
  long rss_peak_kb = 0;        ///< peak resident size during the method
  char message[512] = {};      ///< the reason when ok == 0
};

/** Loads the input in the child; false with a reason on failure. */
using LoadStep = std::function<bool(std::string& error)>;
/** Builds the mesh from what load loaded, setting the seconds spent on normals; false with
 * a reason on failure. */
using BuildStep =
    std::function<bool(pcl::PolygonMesh& mesh, double& normal_seconds, std::string& error)>;

/** Forks a child that runs load, then build, then writes the mesh to mesh_path (binary PLY,
 * atomically), and waits for it. Anything the child prints to stdout goes to stderr, so
 * stdout keeps only the parent's report. The peak memory is the child's peak resident size
 * during build, above its resident size when build starts (Linux's /proc/self/clear_refs
 * resets the peak after loading; where it cannot, the peak of loading counts too). A mesh
 * file left by an earlier run is removed first, so a failed method leaves none. */
ChildReport
runInChild(const std::string& mesh_path, const LoadStep& load, const BuildStep& build);

} // namespace apps
} // namespace sgc
} // namespace pcl
