/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/types.h>

namespace pcl {
namespace sgc {
namespace test {

/** \brief Checks (EXPECT) that mesh is one closed, oriented, manifold surface
 * of the given genus without self-intersecting faces. */
void
expectClosedSurface(const TriangleMesh& mesh, long genus);

} // namespace test
} // namespace sgc
} // namespace pcl
