/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "mesh/triangle_components.h"

#include <pcl_sgc/engine.h>
#include <pcl/features/normal_3d.h>


#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace pcl {
namespace sgc {

namespace {

/** The distinct neighbours of each vertex over the triangles' edges. */
std::vector<std::vector<std::uint32_t>>
oneRings(const TriangleMesh& mesh)
{
  std::vector<std::vector<std::uint32_t>> rings(mesh.vertices.size());
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      rings[t[k]].push_back(t[(k + 1) % 3]);
      rings[t[k]].push_back(t[(k + 2) % 3]);
    }
  for (auto& ring : rings) {
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
  }
  return rings;
}

} // namespace

std::vector<float>
vertexCurvatures(const TriangleMesh& mesh)
{
  const auto rings = oneRings(mesh);
  std::vector<float> curvature(mesh.vertices.size(), 0.0f);
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (rings[v].size() < 2)
      continue;
    // Centred on the vertex itself: the neighbourhood is small and nearly symmetric.
    const Eigen::Vector3d& c = mesh.vertices[v];
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const std::uint32_t u : rings[v]) {
      const Eigen::Vector3d d = mesh.vertices[u] - c;
      mean += d;
      covariance += d * d.transpose();
    }
    const double count = static_cast<double>(rings[v].size() + 1);
    mean /= count;
    covariance = covariance / count - mean * mean.transpose();
    float nx = 0.0f, ny = 0.0f, nz = 0.0f;
    pcl::solvePlaneParameters(covariance.cast<float>(), nx, ny, nz, curvature[v]);
    if (!std::isfinite(curvature[v]))
      curvature[v] = 0.0f;
  }
  return curvature;
}

std::size_t
orientComponentsLike(TriangleMesh& mesh, const Points& reference)
{
  const std::size_t n = mesh.vertices.size();
  if (reference.size() != n || mesh.normals.size() != n)
    return 0;
  const std::vector<std::size_t> component = vertexComponents(mesh);
  std::vector<double> agreement(n, 0.0); // indexed by the component's representative
  for (std::size_t v = 0; v < n; ++v)
    if (reference[v].allFinite())
      agreement[component[v]] += mesh.normals[v].dot(reference[v]);
  std::size_t flipped = 0;
  for (std::size_t v = 0; v < n; ++v)
    flipped += component[v] == v && agreement[v] < 0.0;
  if (flipped == 0)
    return 0;
  for (Triangle& t : mesh.triangles)
    if (agreement[component[t[0]]] < 0.0)
      std::swap(t[1], t[2]);
  for (std::size_t v = 0; v < n; ++v)
    if (agreement[component[v]] < 0.0)
      mesh.normals[v] = -mesh.normals[v];
  return flipped;
}

} // namespace sgc
} // namespace pcl
