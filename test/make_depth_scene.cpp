/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/* Writes the procedural depth frame (procedural_depth_scene.h) as a binary PCD, for
 * bench/depth_frames.sh. Not installed.
 * Usage: pcl_sgc_make_depth_scene OUT.pcd [SEED [WIDTH HEIGHT]] (defaults 1, 640 x 480) */
#include <pcl/io/pcd_io.h>

#include "procedural_depth_scene.h"

#include <cstdio>
#include <cstdlib>
#include <string>

int
main(int argc, char** argv)
{
  if (argc != 2 && argc != 3 && argc != 5) {
    std::fprintf(stderr, "Usage: %s OUT.pcd [SEED [WIDTH HEIGHT]]\n", argv[0]);
    return 1;
  }
  pcl::sgc::test::DepthSceneSettings settings;
  const unsigned long seed = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 1;
  if (argc == 5) {
    settings.width = std::atoi(argv[3]);
    settings.height = std::atoi(argv[4]);
  }
  if (settings.width < 2 || settings.height < 2) {
    std::fprintf(stderr, "Error: the image needs at least 2 x 2 pixels\n");
    return 1;
  }
  const pcl::sgc::test::DepthFrame frame =
      pcl::sgc::test::ProceduralDepthScene(settings).render(static_cast<std::uint32_t>(seed));
  if (pcl::io::savePCDFileBinary(argv[1], frame.cloud) != 0) {
    std::fprintf(stderr, "Error: cannot write %s\n", argv[1]);
    return 1;
  }
  return 0;
}
