/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "spatial/sample_set.h"

#include "learning/seed_surface.h"
#include "util/huge_pages.h"
#include "util/parallel.h"

#include <algorithm>
#include <cmath>

namespace pcl {
namespace sgc {
namespace {

constexpr float kPi = 3.14159265f;
constexpr int kAreaNeighbours = 8;      // area weight: radius of the 8 nearest samples
constexpr float kMaxAreaWeight = 32.0f; // area weights within [1/32, 32] of the median
constexpr float kMaxSpacingRatio = 2.0f; // local spacing at most this many mean spacings
constexpr int kPlaneSamples = 16;        // samples whose plane is taken, per block
constexpr float kPlaneFlatness = 0.05f;  // their variance across over the smaller one along
// Samples of a smooth surface lie within about this share of their spacing of
// their local plane; scatter beyond it is noise.
constexpr float kSmoothScatter = 0.1f;
// Nearest-sample queries grow at most 8-fold past duplicates.
constexpr std::size_t kMaxDuplicateFactor = 8;
// Blocks per parallel range of the block planes.
constexpr std::size_t kBlocksPerRange = 1024;

} // namespace

std::vector<SampleSet::Sample>
SampleSet::fromPositions(const std::vector<Vec3>& positions)
{
  std::vector<Sample> samples;
  samples.reserve(positions.size());
  adviseHugePages(samples.data(), samples.capacity() * sizeof(Sample));
  for (const Vec3& p : positions)
    samples.push_back({p, kNoMemory});
  return samples;
}

void
SampleSet::assign(const std::vector<Vec3>& positions)
{
  assign(fromPositions(positions));
}

void
SampleSet::assign(std::vector<Sample> samples)
{
  indexed_ = false;
  samples_ = std::move(samples);
  for (Sample& s : samples_)
    s.memory = kNoMemory;
}

std::vector<SampleSet::Sample>
SampleSet::release()
{
  indexed_ = false;
  index_.build(nullptr, 0, sizeof(Sample));
  return std::move(samples_);
}

std::size_t
SampleSet::blockSamples(std::size_t b) const
{
  return std::min(kBlock, samples_.size() - b * kBlock);
}

void
SampleSet::index(unsigned threads)
{
  if (indexed_)
    return;
  index_.build(samples_.empty() ? nullptr : samples_.front().position.data(), samples_.size(),
               sizeof(Sample));
  // Local spacing per block along the Morton order.
  const std::vector<float> raw = index_.spacings(kBlock, threads);
  double sum = 0.0;
  std::size_t positive = 0;
  for (const float x : raw)
    if (x > 0.0f) {
      sum += x;
      ++positive;
    }
  mean_spacing_ = positive == 0 ? 0.0f : static_cast<float>(sum / static_cast<double>(positive));
  // Between the mean and twice the mean: sparser than average regions get
  // more reach, a single isolated sample does not make a block sparse.
  local_spacing_.resize(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i)
    local_spacing_[i] = std::clamp(raw[i], mean_spacing_, kMaxSpacingRatio * mean_spacing_);
  const std::vector<float> radii = index_.neighbourRadii(kBlock, kAreaNeighbours, threads);
  surface_area_ = surfaceAreaFromRadii(radii, samples_.size());
  area_weight_ = areaWeightsFromRadii(radii);
  std::vector<float> scatter;
  block_planes_ = blockPlanes(scatter, threads);
  noise_ = noiseFromScatter(scatter);
  indexed_ = true;
}

std::vector<float>
SampleSet::areaWeightsFromRadii(std::vector<float> radii)
{
  // The surface area a sample stands for grows with the square of the
  // radius holding its k nearest samples; relative to the median.
  std::vector<float> sorted(radii);
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  const float median = sorted.empty() ? 0.0f : sorted[sorted.size() / 2];
  for (float& r : radii) {
    const float ratio = median > 0.0f ? r / median : 1.0f;
    r = std::clamp(ratio * ratio, 1.0f / kMaxAreaWeight, kMaxAreaWeight);
  }
  return radii;
}

double
SampleSet::surfaceAreaFromRadii(const std::vector<float>& radii, std::size_t sample_count)
{
  // A sample stands for a share of the disc holding its k nearest samples.
  double area = 0.0;
  for (std::size_t b = 0; b < radii.size(); ++b) {
    const std::size_t count = std::min(kBlock, sample_count - b * kBlock);
    area += static_cast<double>(count) * kPi * radii[b] * radii[b] / kAreaNeighbours;
  }
  return area;
}

std::vector<SampleSet::Plane>
SampleSet::blockPlanes(std::vector<float>& scatter, unsigned threads) const
{
  // Per block, around its first sample: the plane of the kPlaneSamples
  // nearest samples, none where they are not flat (an edge, a thin tube,
  // noise) and nothing can be told.
  std::vector<Plane> planes(local_spacing_.size());
  scatter.assign(planes.size(), -1.0f);
  parallelRanges(planes.size(), kBlocksPerRange, threads, [&](std::size_t begin, std::size_t end) {
    std::vector<std::size_t> nearest;
    std::vector<Vec3> patch;
    for (std::size_t b = begin; b < end; ++b) {
      index_.nearestK(samples_[b * kBlock].position, kPlaneSamples, nearest);
      if (nearest.size() < static_cast<std::size_t>(kPlaneSamples))
        continue;
      patch.clear();
      for (const std::size_t i : nearest)
        patch.push_back(samples_[i].position);
      const PrincipalPlane plane = principalPlane(patch);
      scatter[b] = plane.variance[0];
      if (plane.variance[0] <= kPlaneFlatness * plane.variance[1])
        planes[b] = {plane.normal, plane.normal.dot(plane.centre)};
    }
  });
  return planes;
}

float
SampleSet::noiseFromScatter(const std::vector<float>& scatter) const
{
  std::vector<float> excess;
  for (std::size_t b = 0; b < scatter.size(); ++b)
    if (scatter[b] >= 0.0f) {
      const float smooth = kSmoothScatter * local_spacing_[b];
      excess.push_back(scatter[b] - smooth * smooth);
    }
  if (excess.empty())
    return 0.0f;
  const auto middle = excess.begin() + static_cast<std::ptrdiff_t>(excess.size() / 2);
  std::nth_element(excess.begin(), middle, excess.end());
  return std::sqrt(std::max(0.0f, *middle));
}

bool
SampleSet::isSupported(const Vec3& p, float local_edge, float global_edge, const Reach& reach) const
{
  // The smaller of the local and the global edge length: a membrane that
  // collapses leaves a few long edges, which must not make it look supported.
  const float edge = global_edge > 0.0f ? std::min(local_edge, global_edge) : local_edge;
  float d2 = 0.0f;
  const std::size_t nearest = index_.nearest(p, d2);
  const float spacing = local_spacing_.empty() ? 0.0f : local_spacing_[nearest / kBlock];
  const float r = std::max(reach.edges * edge, reach.spacings * spacing);
  return d2 <= r * r;
}

void
SampleSet::nearestDistinct(const Vec3& p,
                           std::size_t k,
                           std::vector<std::size_t>& indices,
                           std::vector<Vec3>& out) const
{
  // Exact duplicates tell nothing more: with them, the k nearest samples
  // would cover a smaller patch, where a curved surface passes for planes.
  // The samples come nearest first, so a duplicate lies within the run of
  // samples at its distance that starts at run_start in out.
  out.clear();
  for (std::size_t wanted = k; out.size() < k; wanted *= 2) {
    index_.nearestK(p, static_cast<int>(wanted), indices);
    out.clear();
    std::size_t run_start = 0;
    float run_d2 = -1.0f;
    for (std::size_t j = 0; j < indices.size() && out.size() < k; ++j) {
      const Vec3& q = samples_[indices[j]].position;
      const float d2 = (q - p).squaredNorm();
      if (d2 != run_d2) {
        run_start = out.size();
        run_d2 = d2;
      }
      if (std::find(out.begin() + static_cast<std::ptrdiff_t>(run_start), out.end(), q) == out.end())
        out.push_back(q);
    }
    if (indices.size() < wanted || wanted >= kMaxDuplicateFactor * k)
      break;
  }
}

} // namespace sgc
} // namespace pcl
