/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "neural_mesh_io.h"

namespace pcl {
namespace sgc {
namespace test {

NeuralMesh
toNeuralMesh(const TriangleMesh& m)
{
  NeuralMesh mesh;
  for (const auto& p : m.vertices)
    mesh.addVertex(p.cast<float>());
  for (const auto& t : m.triangles)
    mesh.addTriangle(VertexId(t[0]), VertexId(t[1]), VertexId(t[2]), true);
  return mesh;
}

TriangleMesh
toTriangleMesh(const NeuralMesh& mesh)
{
  TriangleMesh out;
  const auto index = mesh.compactVertexIndex();
  for (std::uint32_t i = 0; i < index.size(); ++i)
    if (index[i] != VertexId::kInvalid)
      out.vertices.push_back(mesh.position(VertexId(i)).cast<double>());
  for (std::uint32_t f = 0; f < mesh.faceCapacity(); ++f) {
    if (mesh.isDeleted(FaceId(f)))
      continue;
    const auto v = mesh.faceVertices(FaceId(f));
    out.triangles.push_back({index[v[0].idx], index[v[1].idx], index[v[2].idx]});
  }
  return out;
}

} // namespace test
} // namespace sgc
} // namespace pcl
