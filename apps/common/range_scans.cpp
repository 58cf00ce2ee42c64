/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "range_scans.h"

#include <pcl_sgc/point_io.h>

#include <Eigen/Geometry>

#include <fstream>
#include <sstream>

namespace pcl {
namespace sgc {
namespace apps {

bool
loadRangeScans(const std::string& conf_path, Points& points, std::string& error)
{
  std::ifstream in(conf_path);
  if (!in) {
    error = "cannot open " + conf_path;
    return false;
  }
  points.clear();
  const std::string dir = conf_path.substr(0, conf_path.find_last_of('/') + 1);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string kind, file;
    double tx, ty, tz, qi, qj, qk, qr;
    if (!(words >> kind >> file >> tx >> ty >> tz >> qi >> qj >> qk >> qr) || kind != "bmesh")
      continue;
    Points scan;
    if (!loadPoints(dir + file, scan, error))
      return false;
    const Eigen::Matrix3d r = Eigen::Quaterniond(qr, qi, qj, qk).normalized().toRotationMatrix();
    const Eigen::Vector3d t(tx, ty, tz);
    for (const auto& p : scan)
      points.push_back(r.transpose() * p + t);
  }
  if (points.empty()) {
    error = "no scans listed in " + conf_path;
    return false;
  }
  return true;
}

} // namespace apps
} // namespace sgc
} // namespace pcl
