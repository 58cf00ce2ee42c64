/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "compare/child_process.h"

#include <pcl_sgc/point_io.h>

#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace pcl {
namespace sgc {
namespace apps {

namespace {

double
secondsSince(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/** A "Vm...:" line of /proc/self/status in kB (VmRSS: now, VmHWM: peak), 0 if unreadable. */
long
statusKb(const std::string& key)
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.compare(0, key.size(), key) == 0) {
      std::istringstream value(line.substr(key.size()));
      long kb = 0;
      value >> kb;
      return kb;
    }
  return 0;
}

/** Resets the peak resident size to the current one (Linux >= 4.0). */
void
resetPeakRss()
{
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
}

/** Writes all of r to fd (the pipe to the parent). */
void
writeReport(int fd, const ChildReport& r)
{
  const char* bytes = reinterpret_cast<const char*>(&r);
  std::size_t done = 0;
  while (done < sizeof(r)) {
    const ssize_t w = ::write(fd, bytes + done, sizeof(r) - done);
    if (w < 0 && errno == EINTR)
      continue;
    if (w <= 0)
      break;
    done += static_cast<std::size_t>(w);
  }
}

/** The child's side: never returns. */
[[noreturn]] void
runChild(int fd, const std::string& mesh_path, const LoadStep& load, const BuildStep& build)
{
  const auto t0 = std::chrono::steady_clock::now();
  // Stdout carries only the parent's table or JSON: anything a method prints (PCL's
  // Poisson writes diagnostics to stdout) goes to stderr.
  ::dup2(STDERR_FILENO, STDOUT_FILENO);
  ChildReport r;
  std::string error;
  bool ok = load(error);
  r.load_seconds = secondsSince(t0);
  pcl::PolygonMesh mesh;
  if (ok) {
    resetPeakRss();
    r.rss_start_kb = statusKb("VmRSS:");
    const auto t1 = std::chrono::steady_clock::now();
    ok = build(mesh, r.normal_seconds, error);
    r.seconds = secondsSince(t1);
    r.rss_peak_kb = statusKb("VmHWM:");
  }
  if (ok && mesh.polygons.empty()) {
    ok = false;
    error = "the method produced no triangles";
  }
  if (ok && !pcl::sgc::savePolygonMesh(mesh_path, mesh, error))
    ok = false;
  r.total_seconds = secondsSince(t0);
  r.ok = ok ? 1 : 0;
  if (!ok)
    std::snprintf(r.message, sizeof(r.message), "%s", error.c_str());
  writeReport(fd, r);
  ::close(fd);
  std::fflush(nullptr);
  ::_exit(ok ? 0 : 1);
}

} // namespace

ChildReport
runInChild(const std::string& mesh_path, const LoadStep& load, const BuildStep& build)
{
  ChildReport report;
  std::remove(mesh_path.c_str());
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
    runChild(fds[1], mesh_path, load, build);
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

} // namespace apps
} // namespace sgc
} // namespace pcl
