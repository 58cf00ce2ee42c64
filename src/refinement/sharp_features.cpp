/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "refinement/sharp_features.h"

#include "refinement/discontinuity_vertices.h"

#include <algorithm>
#include <cmath>

namespace pcl {
namespace sgc {
namespace {

constexpr int kFeatureRounds = 2;    // snap, align and split rounds for sharp features
constexpr int kFeatureSamples = 128; // samples that fit and confirm a feature point

} // namespace

std::vector<VertexId>
sharpenFeatures(Network& net,
                const SampleSet& samples,
                const Parameters& parameters,
                Statistics& s,
                const std::vector<VertexId>& around)
{
  // Vertices onto the creases and corners their faces outline (everywhere,
  // or within two edges of `around`), then edges along them; a second round
  // catches vertices within two edges of those changed whose neighbourhood
  // only became planar then. Samples noisier than the planes' tolerance
  // confirm none: no search.
  if (samples.noise() > kFeatureSampleFit * net.mean_edge_length)
    return {};
  NeuralMesh& mesh = net.mesh;
  const auto cosine = static_cast<float>(std::cos(parameters.feature_angle * 3.14159265f / 180.0));
  // Called from several threads at once: its scratch is its own.
  const NearSamples near = [&](const Eigen::Vector3f& p, std::vector<Eigen::Vector3f>& out) {
    std::vector<std::size_t> indices;
    samples.nearestDistinct(p, kFeatureSamples, indices, out);
  };
  std::vector<VertexId> all;
  std::vector<char> tested = around.empty() ? std::vector<char>() : twoRings(mesh, around);
  for (int round = 0; round < kFeatureRounds; ++round) {
    std::vector<VertexId> merged;
    const std::vector<FeatureVertex> features =
        snapToFeatures(mesh, cosine, near, tested, parameters.num_threads, merged);
    s.collapses += merged.size();
    if (features.empty())
      break; // nothing moved or was added: another round would test nothing
    std::vector<VertexId> moved;
    for (const FeatureVertex& f : features)
      moved.push_back(f.vertex);
    s.feature_vertices += moved.size();
    s.flips += alignEdgesWithFeatures(mesh, moved);
    const std::vector<VertexId> added = splitAcrossFeatures(mesh, features);
    for (const VertexId v : added)
      net.addVertex(v, net.counters.mean());
    s.splits += added.size();
    std::vector<VertexId> changed = moved;
    changed.insert(changed.end(), added.begin(), added.end());
    all.insert(all.end(), changed.begin(), changed.end());
    if (round + 1 < kFeatureRounds)
      tested = twoRings(mesh, changed);
  }
  // A later round may have merged a vertex an earlier one moved.
  all.erase(std::remove_if(all.begin(), all.end(), [&](VertexId v) { return mesh.isDeleted(v); }),
            all.end());
  return all;
}

} // namespace sgc
} // namespace pcl
