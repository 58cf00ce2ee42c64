/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "learning/seeding.h"

#include "learning/seed_surface.h"

#include "util/assert.h"

#include <Eigen/Geometry>

#include <array>
#include <cmath>

namespace pcl {
namespace sgc {
namespace {

using Vec3 = Eigen::Vector3f;

constexpr float kPi = 3.14159265f;
constexpr float kSeedRadius = 0.05f; // initial tetrahedron or hexagon, in bounding-box units
constexpr float kLayerCell = 3.0f;   // layer test: cell side, in mean sample spacings
constexpr float kLayerGap = 4.0f;    // layer test: height gap between two layers, in spacings
constexpr double kMaxLayeredShare = 0.25; // below this share of layered cells: one sheet
constexpr float kMaxViewpointDistance = 100.0f; // farther viewpoints (bounding boxes) are ignored
constexpr float kViewpointTolerance = 1e-3f;    // cosine below which a viewpoint is in the plane

bool
startsAsSheet(const SampleSet& samples,
              const PointAt& point,
              const PrincipalPlane& plane,
              InitialSurface surface)
{
  switch (surface) {
  case InitialSurface::closed:
    return false;
  case InitialSurface::sheet:
    return true;
  case InitialSurface::automatic:
    break;
  }
  const float spacing = samples.meanSpacing();
  if (!(spacing > 0.0f))
    return false;
  return layeredShare(samples.size(), point, plane, kLayerCell * spacing, kLayerGap * spacing) <
         kMaxLayeredShare;
}

void
seedTetrahedron(Network& net, const Vec3& centre)
{
  const float r = kSeedRadius;
  const std::array<Vec3, 4> corners{Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1),
                                    Vec3(-1, -1, 1)};
  std::array<VertexId, 4> v;
  for (int i = 0; i < 4; ++i) {
    v[i] = net.mesh.addVertex(centre + r * corners[i]);
    net.addVertex(v[i], 1.0);
  }
  const std::array<std::array<int, 3>, 4> faces{{{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}}};
  for (const auto& f : faces) {
    const Vec3& a = corners[f[0]];
    const Vec3 n = (corners[f[1]] - a).cross(corners[f[2]] - a);
    if (n.dot(a) > 0)
      net.mesh.addTriangle(v[f[0]], v[f[1]], v[f[2]]);
    else
      net.mesh.addTriangle(v[f[0]], v[f[2]], v[f[1]]);
  }
  PCL_SGC_ASSERT(net.mesh.numFaces() == 4);
}

/** True when a sheet with this normal faces away from the viewpoint: towards
 * a viewpoint near the data (a depth camera); else upwards (an aerial scan,
 * or a viewpoint in the sheet's plane). */
bool
facesAway(const Vec3& normal, const Vec3& centre, const Vec3& viewpoint)
{
  const Vec3 to_view = viewpoint - centre;
  const float along = normal.dot(to_view);
  if (to_view.norm() < kMaxViewpointDistance && std::abs(along) > kViewpointTolerance * to_view.norm())
    return along < 0.0f;
  return normal.z() < 0.0f;
}

void
seedSheet(Network& net, const PrincipalPlane& plane, const Vec3& viewpoint)
{
  // A regular hexagon in the best-fit plane, its faces towards the viewpoint;
  // boundary vertices pulled by samples beyond them spread it over the sheet.
  const Vec3 n = facesAway(plane.normal, plane.centre, viewpoint) ? Vec3(-plane.normal) : plane.normal;
  const Vec3& u = plane.u;
  const Vec3 v = n.cross(u); // u x v = n: the faces below face along n
  const VertexId centre = net.mesh.addVertex(plane.centre);
  net.addVertex(centre, 1.0);
  std::array<VertexId, 6> ring;
  for (int k = 0; k < 6; ++k) {
    const float a = static_cast<float>(k) * kPi / 3.0f;
    ring[k] = net.mesh.addVertex(plane.centre + kSeedRadius * (std::cos(a) * u + std::sin(a) * v));
    net.addVertex(ring[k], 1.0);
  }
  for (int k = 0; k < 6; ++k)
    net.mesh.addTriangle(centre, ring[k], ring[(k + 1) % 6]);
  net.boundary.assign(ring.begin(), ring.end());
  PCL_SGC_ASSERT(net.mesh.numFaces() == 6);
}

} // namespace

bool
seedNetwork(Network& net, const SampleSet& samples, const Parameters& parameters, const Vec3& viewpoint)
{
  // The samples' positions are read where they are: a copy would be 12 bytes a sample.
  const PointAt point = [&samples](std::size_t i) { return samples[i].position; };
  const PrincipalPlane plane = principalPlane(samples.size(), point);
  const bool sheet = startsAsSheet(samples, point, plane, parameters.initial_surface);
  if (sheet)
    seedSheet(net, plane, viewpoint);
  else
    seedTetrahedron(net, plane.centre);
  net.index.rebuild(net.mesh);
  return sheet;
}

} // namespace sgc
} // namespace pcl
