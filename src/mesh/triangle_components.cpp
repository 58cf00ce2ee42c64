/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "mesh/triangle_components.h"

#include <boost/pending/disjoint_sets.hpp>

namespace pcl {
namespace sgc {

std::vector<std::size_t>
vertexComponents(const TriangleMesh& mesh)
{
  const std::size_t n = mesh.vertices.size();
  std::vector<std::size_t> rank(n, 0), parent(n);
  boost::disjoint_sets<std::size_t*, std::size_t*> sets(rank.data(), parent.data());
  for (std::size_t v = 0; v < n; ++v)
    sets.make_set(v);
  for (const Triangle& t : mesh.triangles) {
    sets.union_set(t[0], t[1]);
    sets.union_set(t[0], t[2]);
  }
  std::vector<std::size_t> component(n);
  for (std::size_t v = 0; v < n; ++v)
    component[v] = sets.find_set(v);
  return component;
}

} // namespace sgc
} // namespace pcl
