/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "mesh/fan_fill.h"

namespace pcl {
namespace sgc {

void
removeFill(NeuralMesh& mesh, const Fill& fill, std::vector<VertexId>& removed)
{
  for (const FaceId f : fill.faces)
    if (!mesh.isDeleted(f)) // a neighbouring hole's widening may have taken it
      mesh.deleteFace(f, &removed);
  if (fill.centre.valid() && !mesh.isDeleted(fill.centre))
    mesh.deleteVertex(fill.centre, &removed);
}

bool
fillWithFan(NeuralMesh& mesh,
            const std::vector<HalfedgeId>& loop,
            Fill& fill,
            std::vector<VertexId>& removed)
{
  NeuralMesh::Position centre = NeuralMesh::Position::Zero();
  for (const HalfedgeId h : loop)
    centre += mesh.position(mesh.fromVertex(h));
  fill.centre = mesh.addVertex(centre / static_cast<float>(loop.size()));
  fill.faces.clear();
  for (const HalfedgeId h : loop) {
    const FaceId f = mesh.addTriangle(mesh.fromVertex(h), mesh.toVertex(h), fill.centre);
    if (!f.valid()) {
      removeFill(mesh, fill, removed);
      return false;
    }
    fill.faces.push_back(f);
  }
  return true;
}

} // namespace sgc
} // namespace pcl
