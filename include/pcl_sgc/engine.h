/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/parameters.h>
#include <pcl_sgc/types.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief What a reconstruction did and what it cost. Times are wall-clock
 * seconds; the per-phase times are measured on one step in 32 and scaled. */
struct Statistics {
  std::uint64_t steps = 0;        ///< training steps (one sample each), growth and settling
  std::uint64_t settle_steps = 0; ///< of which in the settling phase
  std::uint64_t splits = 0;       ///< vertex splits
  std::uint64_t collapses = 0;    ///< edge collapses
  std::uint64_t flips = 0;        ///< Delaunay and valence edge flips
  std::uint64_t cut_outs = 0;     ///< aggressive cut-outs started
  std::uint64_t cut_vertices = 0; ///< vertices removed by cut-outs and curing
  std::uint64_t restarts = 0;     ///< times curing left no mesh, or growth stalled, and training restarted
  std::uint64_t coalescings = 0;  ///< boundary joins (corner, long side, triangular hole)
  std::uint64_t small_handles = 0; ///< handles a few edges across removed after training
  std::uint64_t feature_vertices = 0; ///< vertex moves onto sharp creases and corners
  /** \brief True when growth stalled under topology learning (cut-outs and collapses
   * undoing the splits, as on very noisy scans) twice, once after a fresh start with
   * it, and training restarted without it:
   * the mesh then has the topology of its seed (a closed genus-0 surface or a disc). */
  bool topology_abandoned = false;
  /** \brief True when training started from a flat sheet (the samples form one
   * layer over their best-fit plane, or Parameters::initial_surface says so). */
  bool sheet_seed = false;
  std::uint64_t index_rebuilds = 0; ///< kd-tree snapshot rebuilds
  std::size_t samples = 0;        ///< valid samples trained on
  /** \brief Finite input points before the sample budget (Parameters::max_samples)
   * reduced them to samples; set by pcl::SmartGrowingCells (0 from Engine::run()). */
  std::size_t input_samples = 0;
  /** \brief Samples left out as far outliers: farther from the box that holds
   * all but the outermost 0.1 % of the samples on each axis than that box's
   * longest edge (such points would set the frame and the initial size). */
  std::size_t far_outliers = 0;
  Eigen::Vector3d farthest_outlier = Eigen::Vector3d::Zero(); ///< the farthest of them
  /** \brief The vertex target asked for (or derived), before it was capped at
   * the number of distinct samples; equal to the target used when not capped. */
  std::size_t requested_vertices = 0;
  std::size_t target_vertices = 0; ///< the vertex target the run used
  std::size_t vertices = 0;       ///< vertices of the output mesh
  std::size_t faces = 0;          ///< triangles of the output mesh
  /** \brief Pairs of output faces that share no vertex and intersect, decided
   * exactly (findSelfIntersections()); a clean mesh has none. */
  std::size_t self_intersecting_pairs = 0;
  /** \brief Self-intersecting face pairs the final untangling phase found and
   * repaired (docs/algorithm.md, "Untangling"): by pushing the faces apart or
   * relaxing the vertices around them, else by deleting the larger face of a
   * pair (untangle_deleted_faces). */
  std::size_t untangled_pairs = 0;
  std::size_t untangle_deleted_faces = 0; ///< faces the untangling deleted
  double seconds_total = 0.0;     ///< whole run, including set-up and output
  double seconds_lookup = 0.0;    ///< winner lookup
  double seconds_adaption = 0.0;  ///< moving the winner and smoothing its neighbours
  double seconds_counters = 0.0;  ///< signal counter updates
  double seconds_flips = 0.0;     ///< local Delaunay flips
  double seconds_split = 0.0;     ///< vertex splits
  double seconds_collapse = 0.0;  ///< edge collapses
  double seconds_granularity = 0.0; ///< the samples' curvature for the granularity adaption
  double seconds_features = 0.0;  ///< the sharp-feature search and the moves onto the features
  double seconds_fit = 0.0;       ///< final fit of the vertices to the samples
  double seconds_untangle = 0.0;  ///< final untangling, its detection included
  double winner_error_rms = 0.0;  ///< running RMS winner-to-sample distance at the end, input units
  std::uint64_t winner_checks = 0; ///< steps whose winner was checked against brute force
  std::uint64_t winner_exact = 0;  ///< of which the winner was the exact nearest vertex
  bool cancelled = false;          ///< the progress callback stopped the run
  /** \brief Growth ended before the target vertex count because collapses
   * kept pace with splits (degenerate input) for 20 k_ins steps per target vertex. */
  bool growth_stalled = false;
  /** \brief The input was meshed as a depth image (meshDepthImage()). */
  bool depth_image = false;
  /** \brief Depth image: the noise coefficient used (Parameters::depth_noise,
   * or its estimate from the frame). */
  double depth_noise = 0.0;
  /** \brief Depth image: the area, in pixels, over which the frame's depth
   * errors are correlated (1: independent pixels), estimated from the frame;
   * a fit to n pixels counts as n / area independent ones. */
  double depth_noise_pixels = 1.0;
  std::size_t depth_regions = 0;        ///< depth image: pieces of surface meshed
  std::size_t depth_dropped_pixels = 0; ///< depth image: valid pixels in pieces too small to mesh
  std::size_t depth_dropped_regions = 0; ///< depth image: pieces too small to mesh
  /** \brief Depth image: faces dropped because a corner could not be fitted
   * or the face turned away from the sensor. */
  std::size_t depth_dropped_faces = 0;
};

/** \brief Passed to the progress callback. */
struct Progress {
  std::uint64_t step = 0;        ///< steps done so far
  std::size_t vertices = 0;      ///< current number of neural vertices
  std::size_t target_vertices = 0; ///< vertices to grow to
  bool settling = false;         ///< growth is over, vertices are converging
  double fraction = 0.0;         ///< estimated fraction of the whole run done, [0, 1]
};

/** \brief Return false to stop the run; the mesh is then output as it is,
 * which is always a valid mesh. */
using ProgressCallback = std::function<bool(const Progress&)>;

class Trainer;
struct Frame;
struct PreparedSamples;

/** \brief The Smart Growing Cells engine on plain points (no PCL types): the
 * non-template core behind pcl::SmartGrowingCells.
 *
 * The network persists between runs: setSamples() with new or more samples
 * and run() again continues training from the current mesh (the paper's
 * incremental adaption) unless reset() is called. */
class Engine {
public:
  Engine();
  ~Engine();
  Engine(const Engine&) = delete;
  Engine&
  operator=(const Engine&) = delete;
  /** \brief Moves the parameters, the samples and the trained network. */
  Engine(Engine&&) noexcept;
  Engine&
  operator=(Engine&&) noexcept;

  void
  setParameters(const Parameters& parameters)
  {
    parameters_ = parameters;
  }
  const Parameters&
  getParameters() const
  {
    return parameters_;
  }
  /** \brief Calls callback every interval steps (interval >= 1). */
  void
  setProgressCallback(ProgressCallback callback, std::uint64_t interval = 100000);
  /** \brief A point source: point i of a set, read by index, several times
   * over and from up to Parameters::num_threads threads at once (so it must
   * be safe to call concurrently). */
  using PointSource = std::function<Eigen::Vector3d(std::size_t)>;
  /** \brief Sets the training samples; non-finite points are skipped. The
   * engine keeps them in floats (24 bytes a sample), not a copy of samples,
   * and checks them here: run() reports what makes them unusable. Runs on
   * Parameters::num_threads threads (set the parameters first). */
  void
  setSamples(const Points& samples);
  /** \brief As setSamples(const Points&), reading the count points from
   * point: for inputs held in another form (a point cloud), without a copy
   * in double precision. */
  void
  setSamples(std::size_t count, const PointSource& point);
  /** \brief Where the samples were seen from (input units), e.g. a depth
   * camera's position; default the origin. An open sheet's triangles face it
   * when it lies within 100 bounding boxes of the samples, else they face +z.
   * Closed surfaces always face outwards. */
  void
  setViewpoint(const Eigen::Vector3d& viewpoint)
  {
    viewpoint_ = viewpoint;
  }
  /** \brief Forgets the network: the next run starts from scratch. */
  void
  reset();
  /** \brief Forgets the network and the samples (the statistics of the last
   * run stay): frees their memory. */
  void
  clear();
  /** \brief Trains (or continues training) and writes the mesh.
   * \return false with a one-sentence reason in error when the parameters are
   * invalid or there are fewer than 4 distinct valid samples; out is then empty. */
  bool
  run(TriangleMesh& out, std::string& error);
  /** \brief Statistics of the last run. */
  const Statistics&
  getStatistics() const
  {
    return statistics_;
  }
  /** \brief Whether run() ends by repairing every self-intersection of the
   * mesh (default true; Statistics::self_intersecting_pairs is then the count
   * after it). Off for a network trained over a flat domain whose caller
   * keeps the embedding itself (meshDepthImage()); the count is then 0. */
  void
  setUntangle(bool on)
  {
    untangle_ = on;
  }
  /** \brief Check the winner lookup against brute force on one step in
   * `every` (0 = never). Costs O(vertices) per checked step. */
  void
  setWinnerCheckInterval(std::uint64_t every)
  {
    winner_check_interval_ = every;
  }

private:
  /** \brief Hands the samples to the trainer, in the training frame. */
  void
  handOverSamples();

  Parameters parameters_;
  std::unique_ptr<PreparedSamples> samples_; ///< the samples, while the trainer does not hold them
  Eigen::Vector3d viewpoint_ = Eigen::Vector3d::Zero();
  std::unique_ptr<Trainer> trainer_;
  std::unique_ptr<Frame> frame_;
  ProgressCallback callback_;
  std::uint64_t callback_interval_ = 100000;
  std::uint64_t winner_check_interval_ = 0;
  bool untangle_ = true;
  Statistics statistics_;
};

/** \brief The vertex target used when Parameters::target_vertices is 0, for
 * n valid samples: min(0.8 n, max(30000, 0.1 n)), at least 4. */
std::size_t
defaultVertexTarget(std::size_t n);

/** \brief PCL's curvature of each vertex: the surface variation
 * lambda_0 / (lambda_0 + lambda_1 + lambda_2) of the covariance of the vertex
 * and its one-ring neighbours (what pcl::NormalEstimation stores as
 * curvature; 0 on a plane, at most 1/3), as pcl::solvePlaneParameters()
 * computes it. A vertex with fewer than two neighbours gets 0. */
std::vector<float>
vertexCurvatures(const TriangleMesh& mesh);

/** \brief Orients mesh like reference normals (one per vertex; a zero or
 * non-finite one counts for nothing): every connected component whose vertex
 * normals point against them, summed over the component, has its triangles
 * and normals flipped. \return the number of components flipped. */
std::size_t
orientComponentsLike(TriangleMesh& mesh, const Points& reference);

} // namespace sgc
} // namespace pcl
