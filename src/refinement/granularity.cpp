/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "refinement/granularity.h"

#include "learning/seed_surface.h"

#include "util/assert.h"
#include "util/parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl {
namespace sgc {
namespace {

using Vec3 = Eigen::Vector3f;

constexpr double kPi = 3.14159265f;
// Curvature is measured over the samples within the radius of a disc holding
// this many target vertices (about 3 edge lengths, the scale of the
// flat-to-curved metric), from at least kCurvatureMinSamples samples; dense
// inputs are thinned to about kCurvatureSamples per disc.
constexpr double kCurvatureVertices = 32.0;
constexpr unsigned kCurvatureMinSamples = 8;
constexpr double kCurvatureSamples = 128.0;
constexpr double kMaxDensityRatio = 8.0;      // curvature density within [1/8, 8] of the median
constexpr double kMaxVerticesPerSample = 1.2; // denser vertices starve: no sample left to win
constexpr int kDensityCapRounds = 8;          // rounds of the cap (each renormalises)
constexpr std::size_t kBlocksPerRange = 64;   // blocks per parallel range of the curvature

} // namespace

void
Granularity::clear()
{
  draws_.build({});
  fit_density_.clear();
}

void
Granularity::prepare(const SampleSet& samples, const Parameters& parameters, std::size_t target_vertices)
{
  if (!parameters.granularity_adaption || target_vertices == 0) {
    clear();
    return;
  }
  const double radius = std::sqrt(samples.surfaceArea() * kCurvatureVertices /
                                  (kPi * static_cast<double>(target_vertices)));
  const std::vector<float> variation = surfaceVariations(
      samples, static_cast<float>(radius), target_vertices, parameters.num_threads);
  std::vector<double> density = curvatureDensity(variation, parameters.granularity_strength);
  // The counters equalize, per vertex, the wins times their gain.
  std::vector<double> gain(density.size(), 1.0);
  if (parameters.equalize_density)
    gain.assign(samples.areaWeights().begin(), samples.areaWeights().end());
  capVerticesPerSample(samples, density, gain, target_vertices);
  fit_density_ = relativeVertexDensity(samples, density, gain);
  // A block is drawn in proportion to its density times its sample count.
  for (std::size_t b = 0; b < density.size(); ++b)
    density[b] *= static_cast<double>(samples.blockSamples(b));
  draws_.build(density);
}

std::uint32_t
Granularity::draw(const SampleSet& samples, Random& rng) const
{
  const std::size_t block = draws_.draw(rng);
  const auto count = static_cast<std::uint32_t>(samples.blockSamples(block));
  return static_cast<std::uint32_t>(block * SampleSet::kBlock) + rng.index(count);
}

std::vector<double>
Granularity::relativeVertexDensity(const SampleSet& samples,
                                   const std::vector<double>& density,
                                   const std::vector<double>& gain)
{
  // Vertices per sample go with density times gain, and without adaption
  // with the gain alone: their ratio, at the same number of vertices.
  double adapted = 0.0;
  double uniform = 0.0;
  for (std::size_t b = 0; b < density.size(); ++b) {
    const auto count = static_cast<double>(samples.blockSamples(b));
    adapted += count * density[b] * gain[b];
    uniform += count * gain[b];
  }
  PCL_SGC_ASSERT(adapted > 0.0 && uniform > 0.0);
  std::vector<double> relative(density.size());
  for (std::size_t b = 0; b < density.size(); ++b)
    relative[b] = density[b] * uniform / adapted;
  return relative;
}

std::vector<float>
Granularity::surfaceVariations(const SampleSet& samples,
                               float radius,
                               std::size_t target_vertices,
                               unsigned threads)
{
  // Per block of samples, around its first one: the variance across the
  // samples' principal plane over their total variance, about (curvature x
  // radius)^2 / 4 on a smooth surface, whatever the sampling and the mesh.
  // All samples within the radius count: the nearest few of them would make
  // a smaller disc where the sampling is dense, which looks flatter. Dense
  // inputs are thinned evenly along the Morton curve first. Each block
  // writes its own entry: the same for any number of threads.
  const double per_disc = static_cast<double>(samples.size()) * kCurvatureVertices /
                          static_cast<double>(target_vertices);
  const auto stride = static_cast<std::size_t>(std::max(1.0, per_disc / kCurvatureSamples));
  std::vector<Vec3> thinned;
  SampleIndex thinned_index;
  const SampleIndex* index = &samples.searchIndex(); // unthinned: the samples' own index
  if (stride > 1) {
    thinned.reserve(samples.size() / stride + 1);
    for (std::size_t i = 0; i < samples.size(); i += stride)
      thinned.push_back(samples[i].position);
    thinned_index.build(thinned);
    index = &thinned_index;
  }
  const auto position = [&](std::size_t i) -> const Vec3& {
    return stride > 1 ? thinned[i] : samples[i].position;
  };
  std::vector<float> variation(samples.areaWeights().size(), -1.0f);
  parallelRanges(variation.size(), kBlocksPerRange, threads, [&](std::size_t from, std::size_t to) {
    std::vector<std::size_t> near;
    std::vector<Vec3> patch;
    for (std::size_t b = from; b < to; ++b) {
      index->withinRadius(samples[b * SampleSet::kBlock].position, radius,
                          std::numeric_limits<unsigned>::max(), near);
      if (near.size() < kCurvatureMinSamples)
        continue;
      patch.clear();
      for (const std::size_t i : near)
        patch.push_back(position(i));
      const Vec3 variance = principalPlane(patch).variance;
      const float total = variance.sum();
      if (total > 0.0f)
        variation[b] = variance[0] / total;
    }
  });
  return variation;
}

std::vector<double>
Granularity::curvatureDensity(const std::vector<float>& variation, double strength)
{
  // Relative vertex density (variation / median)^strength, within
  // [1/kMaxDensityRatio, kMaxDensityRatio]; 1 where the variation is unknown.
  std::vector<float> known;
  for (const float v : variation)
    if (v >= 0.0f)
      known.push_back(v);
  std::vector<double> density(variation.size(), 1.0);
  if (known.empty())
    return density;
  std::nth_element(known.begin(), known.begin() + static_cast<std::ptrdiff_t>(known.size() / 2),
                   known.end());
  const double median = known[known.size() / 2];
  if (!(median > 0.0))
    return density;
  for (std::size_t b = 0; b < variation.size(); ++b)
    if (variation[b] >= 0.0f)
      density[b] = std::clamp(std::pow(variation[b] / median, strength), 1.0 / kMaxDensityRatio,
                              kMaxDensityRatio);
  return density;
}

void
Granularity::capVerticesPerSample(const SampleSet& samples,
                                  std::vector<double>& density,
                                  const std::vector<double>& gain,
                                  std::size_t target_vertices)
{
  // Block b's share of the vertices is its draws times their gain over the
  // total; a block given more vertices than kMaxVerticesPerSample times its
  // samples is lowered to that, and the shares are renormalised.
  const auto target = static_cast<double>(target_vertices);
  for (int round = 0; round < kDensityCapRounds; ++round) {
    double total = 0.0;
    for (std::size_t b = 0; b < density.size(); ++b)
      total += density[b] * gain[b] * static_cast<double>(samples.blockSamples(b));
    for (std::size_t b = 0; b < density.size(); ++b)
      density[b] = std::min(density[b], kMaxVerticesPerSample * total / (target * gain[b]));
  }
}

} // namespace sgc
} // namespace pcl
