/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/types.h>
#include <pcl/PCLPointCloud2.h>

#include <cstdint>
#include <string>

/** \file io_detail.h
 * What the point-cloud (point_io.cpp) and mesh (mesh_io.cpp) files of pcl_sgc::io share:
 * failure messages, file and cloud-size checks, and the conversion between PCL clouds and
 * coordinate triples. Not installed. */

namespace pcl {
namespace sgc {
namespace detail {

/** Sets error to "path: reason" and returns false. */
bool
fail(std::string& error, const std::string& path, const std::string& reason);

/** The file exists, is a regular file and is not empty. */
bool
checkReadableFile(const std::string& path, std::string& error);

/** Runs a call into one of PCL's readers, which throw on some malformed input (e.g.
 * std::out_of_range from PCDReader::readHeader on a header line without a value, or
 * std::bad_alloc on absurd element counts): an exception becomes a failure. */
template <typename Read>
bool
guardedRead(Read read)
{
  try {
    return read();
  }
  catch (...) {
    return false;
  }
}

inline std::uint64_t
pointCount(const pcl::PCLPointCloud2& cloud)
{
  return std::uint64_t{cloud.width} * cloud.height;
}

/** The cloud has points and its data buffer holds all of them. */
bool
checkCloudSize(const std::string& path, const pcl::PCLPointCloud2& cloud, std::string& error);

/** Before PCL parses a PLY header (it allocates the vertex buffer from the element count):
 * every element's declared instances must fit in the file, at one byte per property for
 * ascii and at their fixed size (a list at least its count) for binary. */
bool
checkPlyDeclaredSize(const std::string& path, std::string& error);

/** A field of one value of datatype at offset. */
pcl::PCLPointField
scalarField(const std::string& name, std::uint32_t offset, std::uint8_t datatype);

/** An unorganized FLOAT32 cloud with x, y, z (and the three normal fields when given). */
pcl::PCLPointCloud2
floatCloud(const Points& points, const Points* normals);

/** Extracts the three named fields of every point; false if one is missing. */
bool
extractTriples(const pcl::PCLPointCloud2& cloud, const char* const names[3], Points& triples);

/** Extracts x, y and z of every point; false if one is missing. */
bool
extractXyz(const pcl::PCLPointCloud2& cloud, Points& points);

} // namespace detail
} // namespace sgc
} // namespace pcl
