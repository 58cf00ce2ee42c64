/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "mesh/neural_mesh.h"

#include <algorithm>

/** \file mesh_observer.cpp
 * The bookkeeping that ties observers and meshes to each other (the hooks
 * themselves are called from the operators in neural_mesh.cpp). */

namespace pcl {
namespace sgc {

MeshObserver::~MeshObserver() { detach(); }

void
MeshObserver::detach()
{
  if (observed_)
    observed_->removeObserver(*this);
}

void
NeuralMesh::Observers::detachAll()
{
  for (MeshObserver* o : list)
    setObserved(*o, nullptr);
  list.clear();
}

void
NeuralMesh::addObserver(MeshObserver& o)
{
  if (o.observed_ == this)
    return;
  o.detach();
  observers_.list.push_back(&o);
  o.observed_ = this;
}

void
NeuralMesh::removeObserver(MeshObserver& o)
{
  auto& list = observers_.list;
  const auto it = std::find(list.begin(), list.end(), &o);
  if (it == list.end())
    return;
  list.erase(it);
  o.observed_ = nullptr;
}

} // namespace sgc
} // namespace pcl
