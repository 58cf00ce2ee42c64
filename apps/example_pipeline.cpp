/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file example_pipeline.cpp
 * A complete, minimal PCL pipeline around pcl::SmartGrowingCells:
 *   load a PCD -> remove outliers -> downsample -> reconstruct -> save a PLY.
 * Usage: pcl_sgc_example_pipeline INPUT.pcd OUTPUT.ply */

#include <pcl_sgc/smart_growing_cells.h>
#include <pcl/common/common.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>

int
main(int argc, char** argv)
{
  if (argc != 3) {
    std::fprintf(stderr, "Usage: %s INPUT.pcd OUTPUT.ply\n", argv[0]);
    return 1;
  }
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  // 1. Load the point cloud (any PCD encoding: ascii, binary, binary_compressed).
  Cloud::Ptr cloud(new Cloud);
  if (pcl::io::loadPCDFile(argv[1], *cloud) != 0 || cloud->empty()) {
    std::fprintf(stderr, "Cannot load %s\n", argv[1]);
    return 1;
  }

  // 2. Drop isolated points: a point whose mean distance to its 16 nearest neighbours is
  //    more than 2 standard deviations above the cloud's average is removed.
  Cloud::Ptr inliers(new Cloud);
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> outliers;
  outliers.setInputCloud(cloud);
  outliers.setMeanK(16);
  outliers.setStddevMulThresh(2.0);
  outliers.filter(*inliers);

  // 3. Even out the density: one point (the centroid) per cubic voxel. The leaf size is
  //    absolute; here 1/100 of the bounding box's longest edge.
  pcl::PointXYZ lo, hi;
  pcl::getMinMax3D(*inliers, lo, hi);
  const float leaf = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}) / 100.0f;
  Cloud::Ptr downsampled(new Cloud);
  pcl::VoxelGrid<pcl::PointXYZ> voxels;
  voxels.setInputCloud(inliers);
  voxels.setLeafSize(leaf, leaf, leaf);
  voxels.filter(*downsampled);

  // 4. Reconstruct. No normals are needed; the target vertex count (here half the samples)
  //    sets the mesh resolution. Every other parameter keeps its default.
  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  sgc.setInputCloud(downsampled);
  const std::size_t target = std::max<std::size_t>(4, downsampled->size() / 2);
  sgc.setTargetVertices(static_cast<std::uint32_t>(target));
  pcl::PolygonMesh mesh;
  sgc.reconstruct(mesh); // on failure the mesh is empty and PCL_ERROR says why
  if (mesh.polygons.empty())
    return 1;

  // 5. Save as binary PLY: vertices with normals, and the triangles.
  if (pcl::io::savePLYFileBinary(argv[2], mesh) != 0) {
    std::fprintf(stderr, "Cannot write %s\n", argv[2]);
    return 1;
  }
  std::printf("%zu points -> %zu after outlier removal -> %zu after voxel grid -> "
              "%zu vertices, %zu triangles in %.2f s\n",
              cloud->size(),
              inliers->size(),
              downsampled->size(),
              sgc.getStatistics().vertices,
              sgc.getStatistics().faces,
              sgc.getStatistics().seconds_total);
  return 0;
}
