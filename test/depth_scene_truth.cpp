/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/* Scores a mesh of the procedural depth frame against the scene's exact truth
 * (ProceduralDepthScene::score()), for bench/depth_frames.sh. Not installed.
 * Prints one JSON object: faces_joining_objects, components_per_object (floor, wall,
 * box, sphere) and rms_distance_over_sigma.
 * Usage: pcl_sgc_depth_scene_truth MESH */
#include <pcl_sgc/point_io.h>

#include "procedural_depth_scene.h"

#include <cmath>
#include <cstdio>
#include <string>

int
main(int argc, char** argv)
{
  if (argc != 2) {
    std::fprintf(stderr, "Usage: %s MESH\n", argv[0]);
    return 1;
  }
  pcl::sgc::TriangleMesh mesh;
  std::string error;
  if (!pcl::sgc::loadTriangleMesh(argv[1], mesh, error)) {
    std::fprintf(stderr, "Error: %s\n", error.c_str());
    return 1;
  }
  using pcl::sgc::test::SceneObject;
  const pcl::sgc::test::DepthSceneScore s = pcl::sgc::test::ProceduralDepthScene().score(mesh);
  const auto components = [&s](SceneObject object) {
    return s.components_per_object[static_cast<int>(object)];
  };
  char rms[32] = "null"; // JSON has no NaN
  if (std::isfinite(s.rms_distance_over_sigma))
    std::snprintf(rms, sizeof(rms), "%.4g", s.rms_distance_over_sigma);
  std::printf("{\"faces_joining_objects\":%zu,\"components_per_object\":{\"floor\":%zu,"
              "\"wall\":%zu,\"box\":%zu,\"sphere\":%zu},\"rms_distance_over_sigma\":%s}\n",
              s.faces_joining_objects,
              components(SceneObject::floor),
              components(SceneObject::wall),
              components(SceneObject::box),
              components(SceneObject::sphere),
              rms);
  return 0;
}
