/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "learning/network.h"

#include <pcl_sgc/engine.h>

#include <cstddef>

/** \file small_handles.h
 * Handles a few edges across, removed after training (this project's
 * addition, docs/algorithm.md D16): where two sheets of the surface meet at an
 * acute angle (a concave crease, a flap against a body), coalescing can join
 * them into a tiny tube that lies along the surface. Such a handle fits in a
 * small geodesic ball; a real handle of the shape (a tube a few edges thick)
 * does not, because the ball would have to reach around the handle both
 * ways. */

namespace pcl {
namespace sgc {

struct SmallHandleOptions {
  /** \brief Largest ball searched, in edges from its centre: a handle is
   * small when the faces within this many edges of one vertex hold it.
   * Balls of 1, 2, ... edges are tried in turn. A tube of circumference c
   * edges is only held by a ball that also reaches along it, so 3 keeps
   * tubes of 3 edge lengths across (the thin-handle rows of
   * bench/topology_seeds.sh). */
  unsigned max_radius = 3;
  /** \brief A spoke of the fan that replaces a ball longer than this many
   * times the mean edge of the ball's outline is split at its middle. */
  float split_spokes_over = 1.5f;
};

/** \brief Finds every ball (the faces within r edges of a vertex, r =
 * 1..max_radius) of a closed part of the mesh that is a surface of genus > 0
 * with one boundary loop, and replaces its faces with a fan around a new
 * vertex (its long spokes split): the handle goes, the outline stays.
 * \return the handles removed. */
std::size_t
removeSmallHandles(Network& net, const SmallHandleOptions& options, Statistics& s);

} // namespace sgc
} // namespace pcl
