/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/* The procedural depth frame itself: its truth is exact, its noise and
 * quantization are the documented ones. */
#include <gtest/gtest.h>

#include "procedural_depth_scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace pcl {
namespace sgc {
namespace test {
namespace {

/** Pixels per object label. */
std::array<std::size_t, kSceneObjects>
labelCounts(const DepthFrame& frame)
{
  std::array<std::size_t, kSceneObjects> counts{};
  for (const SceneObject object : frame.label)
    ++counts[static_cast<int>(object)];
  return counts;
}

TEST(ProceduralDepthScene, CameraIsPclsPinhole)
{
  const ProceduralDepthScene scene;
  EXPECT_EQ(scene.focalLength(), 525.0);
  EXPECT_EQ(scene.principalPoint(), Eigen::Vector2d(319.5, 239.5));
  // y grows downwards in the image and in the camera frame
  EXPECT_GT(scene.ray(320, 479).y(), 0.0);
  EXPECT_LT(scene.ray(0, 240).x(), 0.0);
  const ProceduralDepthScene small({320, 240});
  EXPECT_EQ(small.focalLength(), 262.5);
  EXPECT_EQ(small.principalPoint(), Eigen::Vector2d(159.5, 119.5));
  const DepthFrame frame = small.render(1);
  EXPECT_EQ(frame.cloud.width, 320u);
  EXPECT_EQ(frame.cloud.height, 240u);
  EXPECT_TRUE(frame.cloud.isOrganized());
  EXPECT_EQ(frame.cloud.sensor_origin_, Eigen::Vector4f::Zero());
}

TEST(ProceduralDepthScene, EveryObjectIsSeenAndTheGapsAreEmpty)
{
  const ProceduralDepthScene scene;
  const DepthFrame frame = scene.render(1);
  const auto counts = labelCounts(frame);
  for (const SceneObject object :
       {SceneObject::floor, SceneObject::wall, SceneObject::box, SceneObject::sphere})
    EXPECT_GT(counts[static_cast<int>(object)], 5000u) << static_cast<int>(object);
  // rays between the far edge of the floor and the foot of the wall hit nothing
  EXPECT_GT(counts[0], 10000u);
  for (std::size_t i = 0; i < frame.cloud.size(); ++i)
    if (frame.label[i] == SceneObject::none) {
      EXPECT_TRUE(std::isnan(frame.cloud[i].z)) << i;
    }
}

TEST(ProceduralDepthScene, TruePointsLieOnTheirObjectAndRay)
{
  const ProceduralDepthScene scene;
  const DepthFrame frame = scene.render(3);
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * 640 + u;
      if (frame.label[i] == SceneObject::none)
        continue;
      const Eigen::Vector3d& t = frame.truth[i];
      SceneObject nearest = SceneObject::none;
      ASSERT_LT(ProceduralDepthScene::distance(t, &nearest), 1e-12) << u << "," << v;
      ASSERT_EQ(nearest, frame.label[i]) << u << "," << v;
      ASSERT_LT((t / t.z() - scene.ray(u, v)).norm(), 1e-12);
      // the measured point stays on the ray too
      const pcl::PointXYZ& p = frame.cloud[i];
      if (std::isfinite(p.z)) {
        const Eigen::Vector3d measured(p.x, p.y, p.z);
        ASSERT_LT((measured / measured.z() - scene.ray(u, v)).norm(), 1e-6);
      }
    }
}

TEST(ProceduralDepthScene, DistanceToTheSurfaces)
{
  SceneObject nearest = SceneObject::none;
  // 2 cm above the middle of the floor (y down: above is smaller y)
  EXPECT_NEAR(ProceduralDepthScene::distance({0.0, 0.98, 1.5}, &nearest), 0.02, 1e-12);
  EXPECT_EQ(nearest, SceneObject::floor);
  // beyond the floor's near edge: to the edge line
  EXPECT_NEAR(ProceduralDepthScene::distance({0.0, 0.97, 0.76}, &nearest), 0.05, 1e-12);
  EXPECT_NEAR(ProceduralDepthScene::distance({0.0, 0.0, 3.9}, &nearest), 0.1, 1e-12);
  EXPECT_EQ(nearest, SceneObject::wall);
  // inside the box, 0.05 below its top face; outside it, off a corner
  EXPECT_NEAR(ProceduralDepthScene::distance({-0.7, 0.35, 2.6}, &nearest), 0.05, 1e-12);
  EXPECT_EQ(nearest, SceneObject::box);
  EXPECT_NEAR(ProceduralDepthScene::distance({-0.37, 0.26, 2.4}, &nearest), 0.05, 1e-12);
  EXPECT_EQ(nearest, SceneObject::box);
  // inside and outside the sphere
  EXPECT_NEAR(ProceduralDepthScene::distance({0.7, 0.55, 2.5}, &nearest), 0.15, 1e-12);
  EXPECT_EQ(nearest, SceneObject::sphere);
  EXPECT_NEAR(ProceduralDepthScene::distance({0.7, 0.55, 2.3}, &nearest), 0.05, 1e-12);
  EXPECT_EQ(nearest, SceneObject::sphere);
}

TEST(ProceduralDepthScene, NoiseMatchesSigma)
{
  // without quantization (z - z_true) / sigma(z_true) is standard normal
  const ProceduralDepthScene scene({640, 480, 1.0, false});
  const DepthFrame frame = scene.render(7);
  double sum = 0.0, sum2 = 0.0, sum4 = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < frame.cloud.size(); ++i) {
    if (!std::isfinite(frame.cloud[i].z))
      continue;
    const double z = frame.truth[i].z();
    const double e = (frame.cloud[i].z - z) / scene.noiseSigma(z);
    sum += e;
    sum2 += e * e;
    sum4 += e * e * e * e;
    ++n;
  }
  ASSERT_GT(n, 200000u);
  const double mean = sum / n, variance = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(variance), 1.0, 0.01);
  EXPECT_NEAR(sum4 / n / (variance * variance), 3.0, 0.05); // kurtosis of a normal
  EXPECT_DOUBLE_EQ(scene.noiseSigma(2.0), 1.4e-3 * 4.0);
}

TEST(ProceduralDepthScene, DepthsAreEighthPixelDisparities)
{
  const ProceduralDepthScene scene;
  const DepthFrame frame = scene.render(5);
  const double fb = 525.0 * 0.075;
  std::size_t n = 0;
  for (std::size_t i = 0; i < frame.cloud.size(); ++i) {
    if (!std::isfinite(frame.cloud[i].z))
      continue;
    const double steps = 8.0 * fb / frame.cloud[i].z; // disparity in eighths of a pixel
    ASSERT_NEAR(steps, std::round(steps), 2e-3) << i;
    ++n;
  }
  EXPECT_GT(n, 200000u);
  // noise free, the depth is the true one quantized: steps of z^2 / (8 f b) at depth z
  EXPECT_DOUBLE_EQ(scene.quantizedDepth(fb / 100.0), fb / 100.0);
  EXPECT_DOUBLE_EQ(scene.quantizedDepth(fb / 100.04), fb / 100.0);
  EXPECT_DOUBLE_EQ(scene.quantizedDepth(fb / 100.1), fb / 100.125);
  const ProceduralDepthScene exact({640, 480, 0.0, true});
  const DepthFrame clean = exact.render(5);
  for (std::size_t i = 0; i < clean.cloud.size(); ++i)
    if (clean.label[i] != SceneObject::none) {
      ASSERT_FLOAT_EQ(clean.cloud[i].z,
                      static_cast<float>(exact.quantizedDepth(clean.truth[i].z())));
    }
}

TEST(ProceduralDepthScene, DeterministicPerSeed)
{
  const ProceduralDepthScene scene({160, 120});
  const DepthFrame a = scene.render(11), b = scene.render(11), c = scene.render(12);
  std::size_t same_ab = 0, same_ac = 0, valid = 0;
  for (std::size_t i = 0; i < a.cloud.size(); ++i) {
    if (!std::isfinite(a.cloud[i].z))
      continue;
    ++valid;
    same_ab += a.cloud[i].z == b.cloud[i].z ? 1 : 0;
    same_ac += a.cloud[i].z == c.cloud[i].z ? 1 : 0;
  }
  EXPECT_EQ(same_ab, valid);
  EXPECT_LT(same_ac, valid);
  EXPECT_GT(valid, 10000u);
  // std::mt19937's output is fixed by the standard and Box-Muller is ours, so the
  // frame is the same with any standard library: pixel (0, 0) sees the wall at z = 4
  const DepthFrame raw = ProceduralDepthScene({160, 120, 1.0, false}).render(11);
  EXPECT_EQ(raw.label[0], SceneObject::wall);
  EXPECT_NEAR(raw.cloud[0].z, 4.037704, 1e-6);
}

/** Two triangles per 2 x 2 block of pixels that see the same object, corners at the
 * measured points (the true ones with truth set); every pixel is a vertex. */
TriangleMesh
gridMesh(const DepthFrame& frame, bool truth)
{
  const auto w = static_cast<std::uint32_t>(frame.cloud.width);
  const auto h = static_cast<std::uint32_t>(frame.cloud.height);
  TriangleMesh mesh;
  for (std::size_t i = 0; i < frame.cloud.size(); ++i)
    mesh.vertices.push_back(
        truth ? frame.truth[i]
              : Eigen::Vector3d(frame.cloud[i].x, frame.cloud[i].y, frame.cloud[i].z));
  for (std::uint32_t v = 0; v + 1 < h; ++v)
    for (std::uint32_t u = 0; u + 1 < w; ++u) {
      const std::uint32_t a = v * w + u, b = a + 1, c = a + w, d = c + 1;
      const SceneObject object = frame.label[a];
      if (object == SceneObject::none || frame.label[b] != object || frame.label[c] != object ||
          frame.label[d] != object ||
          !(mesh.vertices[a].allFinite() && mesh.vertices[b].allFinite() &&
            mesh.vertices[c].allFinite() && mesh.vertices[d].allFinite()))
        continue;
      mesh.triangles.push_back({a, c, b});
      mesh.triangles.push_back({b, c, d});
    }
  return mesh;
}

TEST(ProceduralDepthScene, ScoreOfTheTrueGrid)
{
  const ProceduralDepthScene scene({320, 240});
  const DepthFrame frame = scene.render(2);
  TriangleMesh mesh = gridMesh(frame, true);
  DepthSceneScore score = scene.score(mesh);
  EXPECT_EQ(score.faces_joining_objects, 0u);
  EXPECT_EQ(score.components_per_object, (std::array<std::size_t, kSceneObjects>{0, 1, 1, 1, 1}));
  EXPECT_LT(score.rms_distance_over_sigma, 1e-9);
  // one face from the floor to the wall joins them
  const auto pixel = [&frame](SceneObject object) {
    return static_cast<std::uint32_t>(std::find(frame.label.begin(), frame.label.end(), object) -
                                      frame.label.begin());
  };
  const std::uint32_t floor = pixel(SceneObject::floor), wall = pixel(SceneObject::wall);
  mesh.triangles.push_back({floor, wall, wall + 1});
  score = scene.score(mesh);
  EXPECT_EQ(score.faces_joining_objects, 1u);
  EXPECT_EQ(score.components_per_object, (std::array<std::size_t, kSceneObjects>{0, 1, 1, 1, 1}));
  // a stray face of three wall pixels far from the rest is a second wall component
  const std::uint32_t stray = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const double x : {0.0, 0.01, 0.02})
    mesh.vertices.emplace_back(x, -1.0, 4.0);
  mesh.triangles.push_back({stray, stray + 1, stray + 2});
  EXPECT_EQ(scene.score(mesh).components_per_object[static_cast<int>(SceneObject::wall)], 2u);
  EXPECT_TRUE(std::isnan(scene.score(TriangleMesh{}).rms_distance_over_sigma));
}

TEST(ProceduralDepthScene, ScoreOfTheMeasuredGridIsAtMostTheNoise)
{
  // unquantized: a pixel moves along its ray by the depth noise, so its distance to
  // its surface is at most that (equal on the wall, which faces the camera)
  const ProceduralDepthScene scene({320, 240, 1.0, false});
  const DepthSceneScore score = scene.score(gridMesh(scene.render(4), false));
  EXPECT_GT(score.rms_distance_over_sigma, 0.5);
  EXPECT_LT(score.rms_distance_over_sigma, 1.02);
}

} // namespace
} // namespace test
} // namespace sgc
} // namespace pcl
