/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "learning/network.h"
#include "spatial/sample_set.h"

#include <array>
#include <cstdint>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief The final least-squares fit of the trained mesh to the samples
 * (this project's addition, docs/algorithm.md): each round finds every
 * sample's closest point on the faces around its winner (its foot: a face
 * and barycentric weights), then runs Gauss-Seidel sweeps with the feet
 * fixed, each vertex taking the move that best cancels the offsets of the
 * samples whose faces it spans. Noisy samples hold each vertex's move along
 * its normal close to its neighbours' (a stiffness from the samples' noise),
 * so the mesh follows the samples, not their noise.
 *
 * The normals and the feet (the winners included, findWinners()) are found
 * on threads threads, each vertex or foot in its own slot; the sweeps move
 * one vertex after another, in slot order, each seeing the moves before it,
 * as on one thread. The result does not depend on the number of threads. */
class LeastSquaresFit {
public:
  using Vec3 = Eigen::Vector3f;

  /** \brief Fits net's mesh to samples (whose memories follow the winners
   * found) on threads threads (0 = every core). */
  LeastSquaresFit(Network& net,
                  SampleSet& samples,
                  const std::vector<double>& fit_density,
                  unsigned threads);
  /** \brief Runs the given number of rounds; vertices marked in frozen
   * (indexed by slot) stay where they are. */
  void
  run(std::uint32_t rounds, const std::vector<char>& frozen);

private:
  /** A sample's closest point on the mesh: a face's corners and barycentric weights. */
  struct Foot {
    std::uint32_t sample;
    std::array<VertexId, 3> corners;
    Vec3 weights;
  };
  /** Per vertex (compressed rows), the feet it spans: 3 * foot + corner. */
  struct Incidence {
    std::vector<std::uint32_t> offsets;
    std::vector<std::uint32_t> entries;
  };
  /** The per-vertex state of one round. */
  struct RoundState {
    std::vector<Vec3> normals;
    std::vector<float> reach;
    std::vector<float> stiffness;
    std::vector<float> moved;
  };
  /** A fit move: along the vertex normal, and across it. */
  struct Move {
    float along;
    Vec3 across;
  };

  void
  prepareRound(RoundState& state, float noise);
  void
  findFeet(double rate, std::vector<Foot>& feet);
  std::vector<std::uint32_t>
  fitSamples(double rate) const;
  bool
  findFoot(std::uint32_t sample_index, VertexId winner, Foot& foot) const;
  static Incidence
  incidence(const std::vector<Foot>& feet, std::size_t vertex_capacity);
  void
  sweep(const std::vector<Foot>& feet,
        const Incidence& incidence,
        const std::vector<char>& frozen,
        RoundState& round);
  Move
  move(VertexId v, const Vec3& step, const Vec3& n, float weight, float stiffness) const;
  bool
  keepsFaceOrientation(VertexId v, const Vec3& target, const Vec3& normal) const;

  Network& net_;
  NeuralMesh& mesh_;
  SampleSet& samples_;
  const std::vector<double>& fit_density_;
  unsigned threads_;
  std::vector<float> offset_; ///< per vertex, its normal moves since the fit began
};

} // namespace sgc
} // namespace pcl
