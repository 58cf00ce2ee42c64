/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/types.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

/** \file procedural_depth_scene.h
 * A depth frame with exact truth, for tests and benchmarks: a pinhole camera at
 * the origin looking along +z (PCL's camera convention: x to the right, y down)
 * renders a floor, a back wall, a box and a sphere with Kinect-like noise.
 *
 * The scene, in metres (y down, so the floor lies below the camera at y = 1):
 *  - floor: the rectangle y = 1, x in [-2.5, 2.5], z in [0.8, 3.3];
 *  - wall: the rectangle z = 4, x in [-2.5, 2.5], y in [-3, 1]; between the far
 *    edge of the floor and the foot of the wall the rays hit nothing, so the two
 *    are apart in the image too;
 *  - box: the solid x in [-1, -0.4], y in [0.3, 0.9], z in [2.4, 2.9], 0.1 above
 *    the floor (its front, top and right faces are seen; it shadows the floor
 *    and the wall);
 *  - sphere: centre (0.7, 0.55, 2.7), radius 0.35, also 0.1 above the floor,
 *    apart from the box in the image.
 * No two objects touch, so a face joining two of them spans a depth jump.
 *
 * Noise: sigma = 1.4e-3 m x z^2 (Khoshelham and Elberink 2012) added to the
 * true depth z, then the depth quantized to 1/8 pixel of disparity d = f b / z
 * (f = fx, baseline b = 0.075 m): d rounded to a multiple of 1/8, z = f b / d.
 * Each point stays on its pixel's ray. Pixels hitting nothing or farther than
 * 5 m are NaN. The noise comes from std::mt19937 and Box-Muller, so a seed gives
 * the same frame with any standard library. */

namespace pcl {
namespace sgc {
namespace test {

/** \brief What a pixel sees. */
enum class SceneObject : std::uint8_t { none = 0, floor, wall, box, sphere };

constexpr int kSceneObjects = 5; ///< none and the four objects

/** \brief The camera and the noise model. */
struct DepthSceneSettings {
  int width = 640;  ///< image columns
  int height = 480; ///< image rows
  /** \brief Scale of the noise sigma (1: the Kinect model, 0: none). */
  double noise_scale = 1.0;
  bool quantize = true; ///< quantize the disparity to 1/8 pixel
};

/** \brief One rendered frame: per pixel (row-major, index v * width + u). */
struct DepthFrame {
  /** \brief Organized width x height cloud, NaN where nothing is seen, sensor_origin_ 0. */
  pcl::PointCloud<pcl::PointXYZ> cloud;
  std::vector<SceneObject> label; ///< the object the pixel's ray hits first
  Points truth;                   ///< that hit point (NaN for none)
};

/** \brief A mesh of the scene scored against its truth (ProceduralDepthScene::score()). */
struct DepthSceneScore {
  /** \brief Faces whose corners are nearest to different objects. */
  std::size_t faces_joining_objects = 0;
  /** \brief Per object (indexed by SceneObject), the connected components (faces
   * sharing a vertex) holding a vertex nearest to it: with no face joining objects,
   * 1 for each object the mesh covers. */
  std::array<std::size_t, kSceneObjects> components_per_object{};
  /** \brief RMS over the vertices used by a face of the distance to the nearest
   * surface divided by the noise sigma at the vertex's depth; NaN without face. */
  double rms_distance_over_sigma = 0.0;
};

/** \brief The procedural scene and its camera. */
class ProceduralDepthScene {
public:
  explicit ProceduralDepthScene(const DepthSceneSettings& settings = {});

  /** \brief Focal length in pixels: 525 x width / 640 (fx = fy). */
  double
  focalLength() const;

  /** \brief The principal point, the centre of the pixel grid ((width - 1) / 2, (height - 1) / 2).
   */
  Eigen::Vector2d
  principalPoint() const;

  /** \brief The ray of pixel (u, v), scaled to z = 1. */
  Eigen::Vector3d
  ray(int u, int v) const;

  /** \brief The frame with the noise drawn from seed. */
  DepthFrame
  render(std::uint32_t seed) const;

  /** \brief Standard deviation of the depth noise at depth z, metres (before quantization). */
  double
  noiseSigma(double z) const;

  /** \brief The depth after quantizing its disparity to 1/8 pixel. */
  double
  quantizedDepth(double z) const;

  /** \brief The distance of p to the nearest surface of the scene; nearest, when
   * given, receives that surface's object. */
  static double
  distance(const Eigen::Vector3d& p, SceneObject* nearest = nullptr);

  /** \brief The mesh scored against the scene's surfaces. */
  DepthSceneScore
  score(const TriangleMesh& mesh) const;

  /** \brief The first object along the ray r from the origin and the depth (z) of the hit;
   * SceneObject::none and NaN when it hits nothing. */
  static SceneObject
  trace(const Eigen::Vector3d& r, double& z);

  static constexpr double kBaseline = 0.075;      ///< metres
  static constexpr double kSigmaPerZ2 = 1.4e-3;   ///< sigma / z^2, 1 / metres
  static constexpr double kDisparityStep = 0.125; ///< pixels
  static constexpr double kMaxDepth = 5.0;        ///< metres

private:
  DepthSceneSettings settings_;
};

} // namespace test
} // namespace sgc
} // namespace pcl
