/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/types.h>
#include <pcl/PCLPointCloud2.h>
#include <pcl/point_cloud.h>

#include <Eigen/Core>

#include <string>

/** \file cloud_conversion.h
 * A loaded cloud (pcl::sgc::loadPointCloud: fields of any scalar type) as a
 * pcl::PointCloud<PointT> of one of the precompiled point types, in a local frame that keeps
 * float32 coordinates precise. */

namespace pcl {
namespace sgc {
namespace apps {

/** A change of coordinates: local = (input - offset) * scale, scale a power of two (exact in
 * binary floating point, so scaling loses nothing). */
struct LocalFrame {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  double scale = 1.0;

  bool
  isIdentity() const
  {
    return offset.isZero() && scale == 1.0;
  }
  Eigen::Vector3d
  toLocal(const Eigen::Vector3d& p) const
  {
    return (p - offset) * scale;
  }
  Eigen::Vector3d
  toInput(const Eigen::Vector3d& q) const
  {
    return q / scale + offset;
  }
};

/** The automatic local frame of points (finite ones only count):
 *  - offset: the centre of the bounding box, rounded to a multiple of the power of ten
 *    below its longest edge E, applied only when float32 would round the coordinates by
 *    more than a thousandth of the point spacing, estimated as E / sqrt(points): when the
 *    float32 step at the largest coordinate magnitude exceeds E / (1000 sqrt(points));
 *  - scale: a power of two bringing E into [1, 2), applied only when E is outside
 *    [2^-40, 2^40], where float32 squared distances underflow or overflow.
 * Clouds of everyday sizes near the origin get the identity. */
LocalFrame
automaticFrame(const Points& points);

/** The fields of a loaded cloud that the precompiled point types can carry, and which one
 * fits: normals (normal_x, normal_y, normal_z) first, then colour (rgb, rgba, or
 * red/green/blue [alpha] of any type), then intensity. */
struct CloudFields {
  bool normals = false;
  bool colour = false;
  bool alpha = false;
  bool intensity = false;
};

CloudFields
cloudFields(const pcl::PCLPointCloud2& cloud);

/** The precompiled point type for fields, by which fields it carries. */
enum class PointKind {
  xyz,
  xyzi,
  xyzrgb,
  xyzrgba,
  normal,
  xyzrgb_normal,
  xyzi_normal
};

/** The kind of point that carries most of fields: normals with colour (alpha dropped) or
 * with intensity, colour with or without alpha, intensity, else xyz; colour wins over
 * intensity (no precompiled type has both). */
PointKind
pointKind(const CloudFields& fields);

/** The fields of fields that kind does not carry, comma-separated ("" when none). */
std::string
droppedFields(const CloudFields& fields, PointKind kind);

/** The fields kind carries besides x, y, z, comma-separated ("" for xyz). */
std::string
carriedFields(PointKind kind);

/** Converts blob (any scalar types, see pcl::sgc::loadPointCloud) to PointT: x, y, z read in
 * double and moved into frame before they are rounded to float; the points with a
 * non-finite coordinate left out (the others keep their order; the result is unorganized and
 * dense), or, with keep_organized and an organized blob, kept as NaN points in the blob's
 * width x height grid; normal_x/y/z, curvature and intensity converted to float (0 when absent); colour
 * from a packed rgb/rgba field (its bits) or from red, green, blue [alpha] fields (integer
 * values clamped to 0-255, floating values in [0, 1] scaled by 255; alpha 255 when absent).
 * The sensor origin is the input origin in the local frame. pcl::fromPCLPointCloud2 does
 * not do this: it matches fields by name and exact type, and leaves a double x at 0.
 * Instantiated for the seven precompiled point types of pcl::SmartGrowingCells. */
template <typename PointT>
bool
toPointCloud(const pcl::PCLPointCloud2& blob,
             const LocalFrame& frame,
             pcl::PointCloud<PointT>& cloud,
             std::string& error,
             bool keep_organized = false);

} // namespace apps
} // namespace sgc
} // namespace pcl
