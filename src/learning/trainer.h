/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "learning/network.h"
#include "refinement/granularity.h"
#include "refinement/untangle.h"
#include "spatial/sample_set.h"
#include "util/random.h"

#include <pcl_sgc/engine.h>
#include <pcl_sgc/parameters.h>

#include <utility>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief The training loop of the Smart Growing Cells network (the paper's
 * Fig. 4 and 19), in a normalised frame where the samples' bounding box has
 * a longest edge of 1. docs/algorithm.md maps every phase to its file;
 * [+] marks this project's additions to the paper.
 *
 *   train():
 *     seedNetwork()                              learning/seeding
 *     Granularity::prepare()                     refinement/granularity
 *     grow(): until the target vertex count
 *       steps_per_split x step():
 *         draw a sample (uniform or Granularity::draw())
 *         findWinner()                           learning/winner_search
 *         adapt()                                learning/adaption
 *         SignalCounters::decayAll() / add()     learning/signal_counters
 *         flipAround() [+]                       mesh/delaunay_flips
 *       splitBest()                              learning/vertex_split_collapse
 *       every splits_per_collapse: collapseWorst():
 *         cutOut() or collapseVertex()           topology/topology_learning,
 *                                                learning/vertex_split_collapse
 *         coalesceNetwork()                      topology/topology_learning
 *       each 10 % growth: cutOutAcrossSamples(), equalizeValences() [+]
 *       each 20 % growth: reorderForLocality() [+]
 *       a stalled window: reactToStall() [+]     restart, or topology learning off
 *     settle() [+]: steps with decaying rates at a fixed mesh size
 *     [+] pruneUnsupported()                     topology/cleanup
 *     [+] removeSmallHandles()                   topology/small_handles
 *     [+] closeRemainingHoles(), removeShadowComponents(),
 *     removeClosedFragments()                    topology/cleanup
 *     refine(): sharpenFeatures()                refinement/sharp_features
 *       LeastSquaresFit::run() [+]               refinement/least_squares_fit
 *       restoreDelaunay() [+]                    mesh/delaunay_flips
 *       sharpenFeatures() again near the features
 *     untangle() [+]: on every mesh, last         refinement/untangle
 */
class Trainer {
public:
  using Vec3 = Eigen::Vector3f;

  Trainer(const Parameters& parameters, std::uint64_t seed);

  /** \brief Replaces the training samples (normalised frame). Requires at
   * least one sample. Samples in spatially coherent order (e.g. Morton order)
   * make the first lookup of each sample cheaper. */
  void
  setSamples(std::vector<Vec3> samples);
  /** \brief As setSamples(std::vector<Vec3>), taking over samples without a copy. */
  void
  setSamples(std::vector<SampleSet::Sample> samples);
  /** \brief Gives the samples away (set new ones before training again). */
  std::vector<SampleSet::Sample>
  releaseSamples()
  {
    return samples_.release();
  }
  /** \brief Runs growth to target_vertices and the settling phase. */
  void
  train(std::size_t target_vertices,
        const ProgressCallback& callback,
        std::uint64_t callback_interval,
        std::uint64_t winner_check_interval,
        Statistics& stats);
  const NeuralMesh&
  mesh() const
  {
    return net_.mesh;
  }
  void
  setParameters(const Parameters& parameters)
  {
    params_ = parameters;
  }
  /** \brief Where the output puts a vertex: the untangling checks the mesh
   * there (default: the normalised frame as it is). */
  void
  setOutputPlacement(Placement place)
  {
    output_placement_ = std::move(place);
  }
  /** \brief Where a sheet-shaped seed faces (normalised frame): a depth
   * camera's position. Ignored when farther than 100 units; the seed then
   * faces +z. */
  /** \brief Whether train() ends with untangle() (default true). */
  void
  setUntangle(bool on)
  {
    untangle_ = on;
  }
  void
  setViewpoint(const Vec3& viewpoint)
  {
    viewpoint_ = viewpoint;
  }
  /** \brief True when the network started as a flat sheet (an open surface
   * sampled as one layer) rather than a closed tetrahedron. */
  bool
  seededSheet() const
  {
    return seeded_sheet_;
  }

private:
  void
  initialize();
  bool
  grow(std::size_t target, const ProgressCallback& cb, Statistics& s);
  bool
  settle(std::size_t target, const ProgressCallback& cb, Statistics& s);
  double
  settleShare() const;
  bool
  report(const ProgressCallback& cb, std::size_t target, bool settling, double fraction);
  void
  step(float eps_winner, float eps_neighbour, Statistics& s);
  /** \brief Discontinuity vertices, the final fit and Delaunay flips. */
  void
  refine(Statistics& s);
  /** \brief Repairs every self-intersection (refinement/untangle). */
  void
  untangleMesh(Statistics& s);
  void
  flipAround(VertexId v, Statistics& s);
  void
  equalizeValences(Statistics& s);
  void
  reorderForLocality();
  void
  collapseWorst(Statistics& s);
  bool
  isStalled(std::size_t window_start_vertices) const;
  void
  reactToStall(Statistics& s);
  void
  restart();

  Parameters params_;
  Random rng_;
  Network net_;
  SampleSet samples_;
  Granularity granularity_;
  std::uint32_t next_sample_ = 0;       // drawn ahead, for prefetching
  std::uint32_t sample_after_next_ = 0; // drawn ahead, for prefetching
  unsigned stall_restarts_ = 0;         // restarts after a stall, since setSamples()
  Vec3 viewpoint_ = Vec3::Zero();       // a sheet seed faces this point
  bool untangle_ = true;
  Placement output_placement_;          // where the output puts a vertex (untangle())
  bool seeded_sheet_ = false;           // the network started as a flat sheet
  std::uint64_t collapse_rounds_ = 0;
  std::size_t unsupported_cut_vertices_ = 0; // no support cut-outs below this size
  bool cap_collapses_ = false;               // set once growth stalled
  double error_ms_ = 0.0;                    // running mean squared winner distance
  std::uint64_t steps_ = 0;
  std::size_t last_equalize_vertices_ = 4;
  std::size_t last_across_vertices_ = 0; // mesh size at the last cutOutAcrossSamples()
  std::size_t last_reorder_vertices_ = 4;
  std::uint64_t check_interval_ = 0;
  std::uint64_t callback_interval_ = 0;
  std::uint64_t next_callback_ = 0;
  bool cancelled_ = false;
};

} // namespace sgc
} // namespace pcl
