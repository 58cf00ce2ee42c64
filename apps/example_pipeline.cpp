/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file example_pipeline.cpp
 * A complete, minimal PCL pipeline around pcl::SmartGrowingCells:
 *   load a point cloud -> remove outliers -> downsample -> reconstruct -> save a mesh.
 * Usage: pcl_sgc_example_pipeline INPUT OUTPUT (the formats of pcl_sgc_reconstruct). */

#include "common/command_line.h"
#include "common/voxel_leaf.h"

#include <pcl_sgc/point_io.h>
#include <pcl_sgc/smart_growing_cells.h>
#include <pcl/common/common.h>
#include <pcl/console/print.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace {

namespace apps = pcl::sgc::apps;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

/** Loads any point cloud the tools read (.pcd, .ply, .xyz, .txt; every field type) through
 * pcl_sgc's guarded loader, which rejects malformed files with a reason instead of letting
 * PCL's readers crash on them; points with a non-finite coordinate are left out. */
bool
load(const std::string& path, Cloud& cloud, std::string& error)
{
  pcl::sgc::Points points;
  if (!pcl::sgc::loadPoints(path, points, error))
    return false;
  cloud.clear();
  cloud.reserve(points.size());
  for (const Eigen::Vector3d& p : points)
    cloud.push_back(pcl::PointXYZ(
        static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  return true;
}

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
 * absolute; here 1/100 of the bounding box's longest edge. A leaf too small for PCL's voxel
 * numbering is an error (PCL would only warn and pass the cloud through). */
Cloud::Ptr
downsample(const Cloud::Ptr& cloud, std::string& error)
{
  pcl::PointXYZ lo, hi;
  pcl::getMinMax3D(*cloud, lo, hi);
  const float leaf = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}) / 100.0f;
  if (!pcl::sgc::apps::checkVoxelLeaf(lo.getVector3fMap().cast<double>(),
                                      hi.getVector3fMap().cast<double>(),
                                      leaf,
                                      error))
    return nullptr;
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

void
printHelp(const char* program)
{
  pcl::console::print_info(
      "A PCL pipeline: load -> StatisticalOutlierRemoval -> VoxelGrid -> SmartGrowingCells "
      "-> save.\n"
      "Usage: %s INPUT OUTPUT\n"
      "  INPUT   point cloud: .pcd, .ply, .xyz or .txt\n"
      "  OUTPUT  triangle mesh: .ply, .vtk, .obj or .stl\n"
      "Options:\n%s",
      program,
      apps::helpRows(apps::helpRows(apps::OptionTable{}), 14).c_str());
}

} // namespace

int
main(int argc, char** argv)
{
  if (apps::answeredInfoOption(argc, argv, printHelp))
    return 0;
  const auto fail = [](const std::string& error) {
    pcl::console::print_error("Error: %s\n", error.c_str());
    return 1;
  };
  apps::CommandLine line;
  std::string error;
  if (!line.parse(argc, argv, {}, {"INPUT", "OUTPUT"}, error))
    return fail(error);
  const std::string& input = line.positional()[0];
  const std::string& output = line.positional()[1];
  if (!apps::checkOutputPath(output, {".ply", ".vtk", ".obj", ".stl"}, error))
    return fail(error);

  // 1. Load the point cloud.
  Cloud::Ptr cloud(new Cloud);
  if (!load(input, *cloud, error))
    return fail("cannot load " + error);
  // 2. and 3. Clean and thin the cloud, 4. reconstruct.
  const Cloud::Ptr inliers = removeOutliers(cloud);
  if (inliers->size() < 4)
    return fail("fewer than 4 points are left after outlier removal");
  const Cloud::Ptr downsampled = downsample(inliers, error);
  if (!downsampled)
    return fail(error);
  pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
  pcl::PolygonMesh mesh;
  reconstruct(downsampled, sgc, mesh);
  if (mesh.polygons.empty())
    return fail("the reconstruction produced no mesh (reason above)");

  // 5. Save: vertices with normals, and the triangles (atomically: no partial file).
  if (!pcl::sgc::savePolygonMesh(output, mesh, error))
    return fail("cannot save " + error);
  pcl::console::print_info("%zu points -> %zu after outlier removal -> %zu after voxel grid -> "
                           "%zu vertices, %zu triangles in %.2f s\n",
                           cloud->size(),
                           inliers->size(),
                           downsampled->size(),
                           sgc.getStatistics().vertices,
                           sgc.getStatistics().faces,
                           sgc.getStatistics().seconds_total);
  return 0;
}
