/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// libFuzzer target: arbitrary points through pcl::sgc::Engine.
//
// Input layout: byte 0 chooses the target vertex count (4..64), byte 1 the
// steps per split and whether topology learning is on, byte 2 the seed; the
// rest is read as little-endian float triples (at most 200 points), used as
// they come: NaN, infinities, denormals, duplicates and extremes included.
// The run must either fail with an error sentence or give a mesh whose indices
// are all in range and whose topology has no non-manifold edge or vertex.
// PCL_SGC_FUZZ_TOPOLOGY=0 in the environment keeps topology learning off (the
// engine's default) whatever byte 1 says.
#include <pcl_sgc/engine.h>
#include <pcl_sgc/mesh_metrics.h>
#include <pcl/console/print.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

constexpr std::size_t kHeader = 3;
constexpr std::size_t kMaxPoints = 200;

[[noreturn]] void
die(const char* what, const std::string& detail)
{
  std::fprintf(stderr, "fuzz_reconstruct: %s %s\n", what, detail.c_str());
  std::abort();
}

} // namespace

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const bool topology_allowed = [] {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    const char* value = std::getenv("PCL_SGC_FUZZ_TOPOLOGY");
    return value == nullptr || std::string(value) != "0";
  }();
  if (size < kHeader)
    return 0;

  pcl::sgc::Parameters parameters;
  parameters.target_vertices = 4u + data[0] % 61u;
  parameters.steps_per_split = 10u + (data[1] & 0x3fu);
  parameters.topology_learning = topology_allowed && (data[1] & 0x40u) != 0;
  parameters.fit_iterations = (data[1] & 0x80u) != 0 ? 2u : 0u;
  parameters.settle_steps_per_vertex = 2.0;
  parameters.seed = data[2];

  pcl::sgc::Points points;
  for (std::size_t offset = kHeader; offset + 12 <= size && points.size() < kMaxPoints;
       offset += 12) {
    float xyz[3];
    std::memcpy(xyz, data + offset, sizeof(xyz));
    points.emplace_back(xyz[0], xyz[1], xyz[2]);
  }

  pcl::sgc::Engine engine;
  engine.setParameters(parameters);
  engine.setSamples(points);
  pcl::sgc::TriangleMesh mesh;
  std::string error;
  if (!engine.run(mesh, error)) {
    if (error.empty())
      die("run() failed without an error message", "");
    if (!mesh.vertices.empty() || !mesh.triangles.empty())
      die("run() failed but left a mesh:", error);
    return 0;
  }
  if (mesh.triangles.empty())
    die("run() succeeded with an empty mesh", "");
  for (const pcl::sgc::Triangle& t : mesh.triangles)
    for (const std::uint32_t index : t)
      if (index >= mesh.vertices.size())
        die("triangle index out of range:", std::to_string(index));
  if (!mesh.normals.empty() && mesh.normals.size() != mesh.vertices.size())
    die("normals and vertices differ in number", "");
  for (const Eigen::Vector3d& v : mesh.vertices)
    if (!v.allFinite())
      die("non-finite vertex", "");
  const pcl::sgc::TopologyReport topology = pcl::sgc::computeTopology(mesh);
  if (topology.non_manifold_edges != 0)
    die("non-manifold edges:", std::to_string(topology.non_manifold_edges));
  if (topology.non_manifold_vertices != 0)
    die("non-manifold vertices:", std::to_string(topology.non_manifold_vertices));
  if (topology.unreferenced_vertices != 0)
    die("unreferenced vertices:", std::to_string(topology.unreferenced_vertices));
  return 0;
}
