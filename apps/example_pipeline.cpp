/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file example_pipeline.cpp
 * A complete, minimal PCL pipeline around pcl::SmartGrowingCells:
 *   load a PCD -> remove outliers -> downsample -> reconstruct -> save a PLY.
 * Usage: pcl_sgc_example_pipeline INPUT.pcd OUTPUT.ply */

#include "common/command_line.h"

#include <pcl_sgc/smart_growing_cells.h>
#include <pcl/common/common.h>
#include <pcl/console/print.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace {

namespace apps = pcl::sgc::apps;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

/** Drops isolated points: a point whose mean distance to its 16 nearest neighbours is more
 * than 2 standard deviations above the cloud's average is removed. */
Cloud::Ptr
removeOutliers(const Cloud::Ptr& cloud)
{
  Cloud::Ptr inliers(new Cloud);
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> outliers;
  outliers.setInputCloud(cloud);
  outliers.setMeanK(16);
  outliers.setStddevMulThresh(2.0);
  outliers.filter(*inliers);
  return inliers;
}

/** Evens out the density: one point (the centroid) per cubic voxel. The leaf size is
 * absolute; here 1/100 of the bounding box's longest edge. */
Cloud::Ptr
downsample(const Cloud::Ptr& cloud)
{
  pcl::PointXYZ lo, hi;
  pcl::getMinMax3D(*cloud, lo, hi);
  const float leaf = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}) / 100.0f;
  Cloud::Ptr downsampled(new Cloud);
  pcl::VoxelGrid<pcl::PointXYZ> voxels;
  voxels.setInputCloud(cloud);
  voxels.setLeafSize(leaf, leaf, leaf);
  voxels.filter(*downsampled);
  return downsampled;
}

/** Reconstructs. No normals are needed; the target vertex count (here half the samples)
 * sets the mesh resolution. Every other parameter keeps its default. On failure the mesh
 * is empty and PCL_ERROR says why. */
void
reconstruct(const Cloud::Ptr& cloud,
            pcl::SmartGrowingCells<pcl::PointXYZ>& sgc,
            pcl::PolygonMesh& mesh)
{
  sgc.setInputCloud(cloud);
  const std::size_t target = std::max<std::size_t>(4, cloud->size() / 2);
  sgc.setTargetVertices(static_cast<std::uint32_t>(target));
  sgc.reconstruct(mesh);
}

} // namespace

int
main(int argc, char** argv)
{
  const std::string usage = std::string("Usage: ") + argv[0] + " INPUT.pcd OUTPUT.ply\n";
  if (apps::helpRequested(argc, argv)) {
    pcl::console::print_info("%s", usage.c_str());
    return 0;
  }
  apps::CommandLine line;
  std::string error;
  if (!line.parse(argc, argv, {}, {"INPUT", "OUTPUT"}, error)) {
    pcl::console::print_error("%s", usage.c_str());
    return 1;
  }
  const std::string& input = line.positional()[0];
  const std::string& output = line.positional()[1];

  // 1. Load the point cloud (any PCD encoding: ascii, binary, binary_compressed).
  Cloud::Ptr cloud(new Cloud);
  if (pcl::io::loadPCDFile(input, *cloud) != 0 || cloud->empty()) {
    pcl::console::print_error("Cannot load %s\n", input.c_str());
    return 1;
  }
  // 2. and 3. Clean and thin the cloud, 4. reconstruct.
  const Cloud::Ptr inliers = removeOutliers(cloud);
  const Cloud::Ptr downsampled = downsample(inliers);
  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  pcl::PolygonMesh mesh;
  reconstruct(downsampled, sgc, mesh);
  if (mesh.polygons.empty())
    return 1;

  // 5. Save as binary PLY: vertices with normals, and the triangles.
  if (pcl::io::savePLYFileBinary(output, mesh) != 0) {
    pcl::console::print_error("Cannot write %s\n", output.c_str());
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
