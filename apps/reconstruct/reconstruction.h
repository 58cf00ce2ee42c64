/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "common/cloud_conversion.h"

#include <pcl_sgc/engine.h>
#include <pcl_sgc/parameters.h>
#include <pcl_sgc/types.h>
#include <pcl/PCLPointCloud2.h>
#include <pcl/PolygonMesh.h>

#include <cstdint>
#include <string>

/** \file reconstruction.h
 * pcl_sgc_reconstruct's pipeline for a loaded cloud: conversion to the point type that
 * carries its fields, the -sor and -voxel filters, pcl::SmartGrowingCells, and the mesh in
 * the input's coordinates. The templates are instantiated in reconstruction.cpp only. */

namespace pcl {
namespace sgc {
namespace apps {

/** What the pipeline runs with. */
struct ReconstructionSettings {
  Parameters parameters;
  std::uint64_t sor_neighbours = 0; ///< 0: no outlier removal
  double sor_stddev = 0.0;
  double voxel_leaf = 0.0; ///< input units; 0: no voxel grid
  Eigen::Vector3d sensor_origin = Eigen::Vector3d::Zero(); ///< input units: a sheet faces it
  ProgressCallback progress; ///< empty: none
  std::uint64_t progress_interval = 10000;
};

/** What it gives. */
struct ReconstructionResult {
  /** The mesh to save: pcl::SmartGrowingCells' output, with FLOAT64 x, y, z in input
   * coordinates in place of its FLOAT32 ones when the local frame is not the identity. */
  pcl::PolygonMesh mesh;
  TriangleMesh triangle_mesh; ///< the same mesh in double precision, input coordinates
  Statistics statistics;
  std::size_t samples = 0; ///< points given to the reconstruction (after the filters)
};

/** Converts blob (see toPointCloud(); it is released then) to the point type of kind in
 * frame, filters it and reconstructs it. Fails, with a one-line error, when fewer than 4
 * points are left or the reconstruction gives no mesh (pcl::SmartGrowingCells logged why). */
bool
reconstructCloud(PointKind kind,
                 pcl::PCLPointCloud2&& blob,
                 const LocalFrame& frame,
                 const ReconstructionSettings& settings,
                 ReconstructionResult& result,
                 std::string& error);

/** The output of pcl::SmartGrowingCells (vertices in the local frame) in input coordinates:
 * its FLOAT32 x, y, z replaced by FLOAT64 ones from mesh (the same vertices in double
 * precision and the same order, local frame), mapped back by frame; its other fields
 * (normals, rgb, rgba, intensity) kept as they are. A copy of local when frame is the
 * identity. \return false when mesh and the cloud disagree in their vertex count. */
bool
toInputCoordinates(const pcl::PolygonMesh& local,
                   const TriangleMesh& mesh,
                   const LocalFrame& frame,
                   pcl::PolygonMesh& output);

} // namespace apps
} // namespace sgc
} // namespace pcl
