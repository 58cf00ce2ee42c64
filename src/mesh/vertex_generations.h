/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "mesh/neural_mesh.h"

#include <algorithm>
#include <cstdint>
#include <string>

namespace pcl {
namespace sgc {

/** \brief A counter per vertex slot of a mesh, bumped whenever the mesh puts
 * a vertex into the slot (addVertex(), splitEdge()), so that (id, generation)
 * names one vertex even after its slot was recycled. compact() renumbers the
 * vertices and restarts every generation at 0. The counters are a vertex
 * property of the mesh (registered under name, removed again on destruction
 * while the mesh lives); a slot that never held a vertex is at 0. */
class VertexGenerations : private MeshObserver {
public:
  explicit VertexGenerations(NeuralMesh& mesh, const std::string& name = "v:generation")
  : generation_(mesh.addVertexProperty<std::uint32_t>(name, 0))
  {
    PCL_SGC_ASSERT(generation_.valid());
    mesh.addObserver(*this);
  }
  VertexGenerations(const VertexGenerations&) = delete;
  VertexGenerations&
  operator=(const VertexGenerations&) = delete;
  ~VertexGenerations() override
  {
    if (NeuralMesh* mesh = observed())
      mesh->removeVertexProperty(generation_);
  }

  std::uint32_t
  operator[](VertexId v) const
  {
    return generation_[v];
  }
  /** \brief Where v's counter is stored (for cache hints). */
  const std::uint32_t*
  address(VertexId v) const
  {
    return &generation_.vector()[v.idx];
  }
  /** \brief False once the mesh was destroyed or assigned to. */
  bool
  attached() const
  {
    return observed() != nullptr;
  }

private:
  void
  onVertexAdded(VertexId v) override
  {
    ++generation_[v];
  }
  void
  onCompact(const std::vector<std::uint32_t>& /*new_id*/) override
  {
    std::fill(generation_.vector().begin(), generation_.vector().end(), 0u);
  }

  VertexProperty<std::uint32_t> generation_;
};

} // namespace sgc
} // namespace pcl
