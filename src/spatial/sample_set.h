/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "spatial/sample_index.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief How far from the samples a point may lie and still be on the sampled
 * surface: the larger of `edges` mean edge lengths and `spacings` local sample
 * spacings. */
struct Reach {
  float edges;
  float spacings;
};

/** \brief The training samples (normalised frame, Morton order) with what
 * every phase asks of them: nearest-sample queries and per-block statistics
 * (local spacing, the area a sample stands for, the samples' plane and
 * noise), taken once by index(). A block is kBlock consecutive samples.
 *
 * Each sample also remembers its last winner (a memory key, see
 * WinnerSearch), side by side with its position so a training step touches
 * one cache line for both. */
class SampleSet {
public:
  using Vec3 = Eigen::Vector3f;
  static constexpr std::size_t kBlock = 16; ///< samples per statistics block

  static constexpr std::uint64_t kNoMemory = ~std::uint64_t{0};

  /** \brief A 64-bit memory key in two 32-bit halves: a 64-bit member would
   * align a sample to 8 bytes and make it 24 bytes, not 20. */
  class Memory {
  public:
    // Implicit both ways: a Memory reads and writes like the key it holds.
    Memory(std::uint64_t key = kNoMemory)
        : low_(static_cast<std::uint32_t>(key)), high_(static_cast<std::uint32_t>(key >> 32))
    {}
    operator std::uint64_t() const
    {
      return (std::uint64_t{high_} << 32) | low_;
    }

  private:
    std::uint32_t low_;
    std::uint32_t high_;
  };

  struct Sample {
    Vec3 position;
    Memory memory; ///< generation << 32 | last winner; kNoMemory = none
  };
  static_assert(sizeof(Sample) == 20, "a sample is its position and its memory, unpadded");

  /** \brief A plane n . x = offset of the samples; a zero normal = none. */
  struct Plane {
    Vec3 normal = Vec3::Zero();
    float offset = 0.0f;
  };

  /** \brief Samples at positions, without memories, in memory advised for huge pages. */
  static std::vector<Sample>
  fromPositions(const std::vector<Vec3>& positions);
  /** \brief Replaces the samples (their memories cleared); index() must run again. */
  void
  assign(const std::vector<Vec3>& positions);
  /** \brief Takes over samples (their memories cleared), without a copy;
   * index() must run again. */
  void
  assign(std::vector<Sample> samples);
  /** \brief Gives the samples away (the set is then empty). */
  std::vector<Sample>
  release();
  /** \brief Builds the nearest-sample index and the block statistics, once per
   * assign(), on threads threads (0 = every core); they do not depend on the
   * thread count. */
  void
  index(unsigned threads = 0);

  std::size_t
  size() const
  {
    return samples_.size();
  }
  bool
  empty() const
  {
    return samples_.empty();
  }
  Sample&
  operator[](std::size_t i)
  {
    return samples_[i];
  }
  const Sample&
  operator[](std::size_t i) const
  {
    return samples_[i];
  }
  std::vector<Sample>&
  samples()
  {
    return samples_;
  }

  std::size_t
  numBlocks() const
  {
    return local_spacing_.size();
  }
  /** \brief Number of samples in block b (the last may be short). */
  std::size_t
  blockSamples(std::size_t b) const;
  /** \brief Mean of the positive block spacings (nearest-neighbour distances). */
  float
  meanSpacing() const
  {
    return mean_spacing_;
  }
  /** \brief Block b's spacing, within [1, kMaxSpacingRatio] mean spacings. */
  float
  localSpacing(std::size_t b) const
  {
    return local_spacing_[b];
  }
  /** \brief Per block: the area one sample stands for, relative to the median. */
  const std::vector<float>&
  areaWeights() const
  {
    return area_weight_;
  }
  /** \brief Block b's plane (through the kPlaneSamples samples nearest to its
   * first one), none where they are not flat. */
  const Plane&
  blockPlane(std::size_t b) const
  {
    return block_planes_[b];
  }
  /** \brief The samples' noise: the median, over the blocks, of the RMS
   * distance of the samples from their plane beyond what a smooth surface
   * sampled at that spacing shows; 0 for clean samples. */
  float
  noise() const
  {
    return noise_;
  }
  /** \brief Estimated area of the sampled surface. */
  double
  surfaceArea() const
  {
    return surface_area_;
  }
  const SampleIndex&
  searchIndex() const
  {
    return index_;
  }

  /** \brief True when p lies within reach of a sample; edge: the mean edge
   * length near p (the smaller of local_edge and global_edge when the latter
   * is positive). */
  bool
  isSupported(const Vec3& p, float local_edge, float global_edge, const Reach& reach) const;
  /** \brief Into out, the k samples nearest to p with distinct positions
   * (fewer where the samples run out); indices is scratch. */
  void
  nearestDistinct(const Vec3& p,
                  std::size_t k,
                  std::vector<std::size_t>& indices,
                  std::vector<Vec3>& out) const;

private:
  static std::vector<float>
  areaWeightsFromRadii(std::vector<float> radii);
  static double
  surfaceAreaFromRadii(const std::vector<float>& radii, std::size_t sample_count);
  std::vector<Plane>
  blockPlanes(std::vector<float>& scatter, unsigned threads) const;
  float
  noiseFromScatter(const std::vector<float>& scatter) const;

  std::vector<Sample> samples_;
  SampleIndex index_;
  bool indexed_ = false;
  std::vector<float> local_spacing_;
  float mean_spacing_ = 0.0f;
  std::vector<float> area_weight_;
  std::vector<Plane> block_planes_;
  float noise_ = 0.0f;
  double surface_area_ = 0.0;
};

} // namespace sgc
} // namespace pcl
