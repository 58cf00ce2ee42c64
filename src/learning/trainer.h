/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "learning/alias_table.h"
#include "util/random.h"
#include "mesh/ring_cache.h"
#include "spatial/sample_index.h"
#include "learning/seed_surface.h"
#include "learning/signal_counters.h"
#include "spatial/winner_index.h"

#include <pcl_sgc/engine.h>
#include "mesh/neural_mesh.h"
#include <pcl_sgc/parameters.h>

#include <array>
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

/** \brief The training loop of the Smart Growing Cells network (the paper's
 * Fig. 4 and 19), in a normalised frame where the samples' bounding box has
 * a longest edge of 1.
 *
 * One step: draw a sample (step(); uniformly, or with granularity adaption
 * in proportion to the vertex density wanted there, prepareGranularity()),
 * find its winner (findWinner()), move the winner towards it and smooth the
 * winner's neighbours (adapt()), count the
 * win and decay every other counter (SignalCounters), restore the local
 * Delaunay property around the winner (flipAround()). Every k_ins steps the
 * best vertex is split (splitBest()); every k_del splits the vertices whose
 * counter fell below r_min of the mean are collapsed (collapseWorst()), or,
 * with topology learning, cut out when they sit in a degenerate region or off
 * the samples (cutOut()); boundaries are coalesced every few rounds
 * (coalesce()); each time the mesh grew by 20 %, vertices whose normal stands
 * across the plane of the samples near them (membranes over narrow gaps, caps
 * over tubes) are cut out (cutOutAcrossSamples()). After growth, settle() trains with decaying rates and a fixed
 * mesh size; pruneUnsupported(), closeRemainingHoles() and
 * removeShadowComponents() then tidy the topology before the final fit. */
class Trainer {
public:
  using Vec3 = Eigen::Vector3f;

  Trainer(const Parameters& parameters, std::uint64_t seed);

  /** \brief Replaces the training samples (normalised frame). Requires at
   * least one sample. Samples in spatially coherent order (e.g. Morton order)
   * make the first lookup of each sample cheaper. */
  void
  setSamples(std::vector<Vec3> samples);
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
    return mesh_;
  }
  void
  setParameters(const Parameters& parameters)
  {
    params_ = parameters;
  }
  /** \brief Where a sheet-shaped seed faces (normalised frame): a depth
   * camera's position. Ignored when farther than 100 units; the seed then
   * faces +z. */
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
  std::vector<Vec3>
  samplePositions() const;
  static std::vector<float>
  areaWeights(std::vector<float> radii);
  static double
  surfaceArea(const std::vector<float>& radii, std::size_t sample_count);
  /** \brief Granularity adaption (§2.2.4): draws_ for the given target, or
   * none when the adaption is off. */
  void
  prepareGranularity(std::size_t target_vertices);
  /** \brief Per block of samples, the samples' surface variation within
   * radius (smallest over total principal variance); -1 where too few. The
   * samples are thinned to about kCurvatureSamples per disc holding
   * kCurvatureVertices of the target_vertices. */
  std::vector<float>
  surfaceVariations(float radius, std::size_t target_vertices) const;
  /** \brief Relative vertex density per block from its surface variation. */
  static std::vector<double>
  curvatureDensity(const std::vector<float>& variation, double strength);
  /** \brief Lowers the densities where they would put more vertices than
   * samples (each win's counter gain per block given). */
  void
  capVerticesPerSample(std::vector<double>& density,
                       const std::vector<double>& gain,
                       std::size_t target_vertices) const;
  /** \brief Per block, the vertices per sample that density and gain give
   * over those the gain alone gives (no adaption), at equal vertex count. */
  std::vector<double>
  relativeVertexDensity(const std::vector<double>& density, const std::vector<double>& gain) const;
  void
  indexSamples();
  /** \brief A plane n . x = offset of the samples; a zero normal = none. */
  struct SamplePlane {
    Vec3 normal = Vec3::Zero();
    float offset = 0.0f;
  };
  /** \brief Per block of samples, the plane of the samples around it, none
   * where they are not flat; scatter[b] = their variance across it (-1 where
   * there are too few samples). */
  std::vector<SamplePlane>
  blockPlanes(const std::vector<Vec3>& points, std::vector<float>& scatter) const;
  /** \brief The samples' noise: the median, over the blocks, of the RMS
   * distance of the samples from their plane beyond what a smooth surface
   * sampled at that spacing shows; 0 for clean samples. Internal units. */
  float
  sampleNoise(const std::vector<float>& scatter) const;
  void
  initialize();
  bool
  startsAsSheet(const std::vector<Vec3>& points, const PrincipalPlane& plane) const;
  void
  initializeTetrahedron(const Vec3& centre);
  void
  initializeSheet(const PrincipalPlane& plane);
  bool
  facesAway(const Vec3& normal, const Vec3& centre) const;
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
  /** \brief Number of samples in block b of kSpacingStride samples (the last may be short). */
  std::size_t
  blockSamples(std::size_t b) const;
  /** \brief A sample index drawn by the granularity density (draws_). */
  std::uint32_t
  drawSample();
  VertexId
  findWinner(const Vec3& sample, std::uint32_t sample_index);
  bool
  isRemembered(std::uint64_t memory_key) const;
  /** \brief Cache hint for the vertex a memory key names, valid or not. */
  void
  prefetchRemembered(std::uint64_t memory_key) const;
  void
  checkWinner(VertexId winner, const Vec3& sample, Statistics& s) const;
  void
  adapt(VertexId winner, const Vec3& sample, float eps_winner, float eps_neighbour);
  /// flipAround() checks the edges of at most this many neighbours.
  static constexpr unsigned kMaxRing = 64;
  /** \brief A vertex's ring: its neighbours in nextOutgoing() order from
   * halfedge(v) (the face of v->ids[i] is (v, ids[i], ids[i-1])) and whether
   * v is on a boundary. */
  struct RingView {
    const VertexId* ids;
    unsigned size;
    bool boundary;
  };
  /** \brief v's ring from the ring cache (fitted to the mesh), or collected
   * into scratch when too large to store there (valid until scratch or the
   * cache change). */
  RingView
  ringOf(VertexId v, std::vector<VertexId>& scratch);
  /** \brief Smooths v given its ring. */
  void
  smoothVertex(VertexId v, const RingView& ring, float eps);
  /** \brief Sum of the (unnormalised) normals of v's faces. */
  Vec3
  fanNormal(VertexId v, const RingView& ring) const;
  Vec3
  vertexNormal(VertexId v);
  void
  flipAround(VertexId v, Statistics& s);
  void
  fitToSamples(const std::vector<char>& frozen, Statistics& s);
  void
  restoreDelaunay(const std::vector<char>& on_feature, Statistics& s);
  /** \brief Puts vertices onto the sharp features the samples confirm
   * (snapToFeatures(), then alignEdgesWithFeatures() and
   * splitAcrossFeatures()), searching everywhere when around is empty, else
   * within two edges of the vertices in around. \return the vertices put on
   * features, moved or added. */
  std::vector<VertexId>
  sharpenFeatures(Statistics& s, const std::vector<VertexId>& around);
  /** \brief Into out, the k samples nearest to p with distinct positions
   * (fewer where the samples run out); indices is scratch. */
  void
  nearestDistinctSamples(const Vec3& p,
                         std::size_t k,
                         std::vector<std::size_t>& indices,
                         std::vector<Vec3>& out) const;
  float
  featureCosine() const;
  bool
  isFeatureEdge(EdgeId e, const std::vector<char>& on_feature) const;
  /** A sample's closest point on the mesh: a face's corners and barycentric weights. */
  struct FitFoot {
    std::uint32_t sample;
    std::array<VertexId, 3> corners;
    Vec3 weights;
  };
  /** Per vertex (compressed rows), the feet it spans: 3 * foot + corner. */
  struct FitIncidence {
    std::vector<std::uint32_t> offsets;
    std::vector<std::uint32_t> entries;
  };
  /** \brief The feet of the fit's samples: per block of samples, the share
   * rate (0..1] of them, times the block's fit_density_ where that is above
   * 1 (at most all of them). */
  void
  findFeet(double rate, std::vector<FitFoot>& feet);
  bool
  findFoot(std::uint32_t sample_index, FitFoot& foot);
  static FitIncidence
  fitIncidence(const std::vector<FitFoot>& feet, std::size_t vertex_capacity);
  void
  fitSweep(const std::vector<FitFoot>& feet,
           const FitIncidence& incidence,
           const std::vector<Vec3>& normals,
           const std::vector<float>& reach,
           const std::vector<char>& frozen,
           const std::vector<float>& stiffness,
           std::vector<float>& moved,
           std::vector<float>& offset);
  /** \brief A fit move: along the vertex normal, and across it (fitMove()). */
  struct FitMove {
    float along;
    Vec3 across;
  };
  /** \brief The fit's move of v for its least-squares step (internal
   * units) along its unit normal n, where weight (> 0) is the sum of its
   * samples' squared barycentric weights and stiffness (>= 0, in the same
   * units, per neighbour; 0 for clean samples) holds its offset (its normal
   * moves since the fit began) close to its neighbours'. */
  FitMove
  fitMove(VertexId v,
          const Vec3& step,
          const Vec3& n,
          float weight,
          float stiffness,
          const std::vector<float>& offset) const;
  bool
  keepsFaceOrientation(VertexId v, const Vec3& target, const Vec3& normal) const;
  bool
  flipIfNotDelaunay(EdgeId e);
  bool
  flipIfMoreRegular(EdgeId e);
  void
  equalizeValences(Statistics& s);
  void
  reorderForLocality();
  void
  splitBest(Statistics& s);
  void
  collapseWorst(Statistics& s);
  bool
  collapseVertex(VertexId v, Statistics& s);
  void
  cutOut(VertexId v, Statistics& s);
  bool
  isUnsupported(VertexId v, const Reach& reach) const;
  bool
  isSupported(const Vec3& p, float local_edge, const Reach& reach) const;
  /** \brief True when v's normal stands more than about 73 degrees off the
   * plane of the samples nearest to it (where they are flat): v lies across
   * the sampled surface, on a membrane over a gap or a cap over a tube. */
  bool
  standsAcrossSamples(VertexId v);
  /** \brief Cuts out every interior vertex that stands across the samples. */
  void
  cutOutAcrossSamples(Statistics& s);
  void
  coalesce(Statistics& s);
  void
  pruneUnsupported(Statistics& s);
  bool
  pruneUnsupportedOnce(const Reach& reach, const Reach& boundary_reach, Statistics& s);
  void
  closeRemainingHoles(Statistics& s);
  bool
  isStalled(std::size_t window_start_vertices) const;
  void
  reactToStall(Statistics& s);
  void
  restart();
  void
  fillSampledHoles(Statistics& s);
  std::vector<std::uint32_t>
  componentLabels() const;
  void
  removeShadowComponents(Statistics& s);
  void
  cure(std::vector<VertexId> candidates, Statistics& s);
  void
  forget(const std::vector<VertexId>& removed, Statistics& s);
  std::vector<VertexId>
  liveVertices() const;
  bool
  isCollapseGeometryOk(HalfedgeId h) const;
  int
  collapseIrregularity(HalfedgeId h) const;
  void
  registerVertex(VertexId v, double counter);
  std::uint64_t
  memoryKey(VertexId v) const
  {
    return (static_cast<std::uint64_t>(generation_[v.idx]) << 32) | v.idx;
  }

  Parameters params_;
  Random rng_;
  NeuralMesh mesh_;
  RingCache rings_; ///< the rings adapt() and findWinner() read
  SignalCounters counters_;
  WinnerIndex index_;
  /** A training sample with the memory of its last winner, side by side so a
   * step touches one cache line for both. */
  struct Sample {
    Vec3 position;
    std::uint64_t memory; // generation << 32 | last winner; ~0 = none
  };
  std::vector<Sample> samples_;
  std::uint32_t next_sample_ = 0;       // drawn ahead, for prefetching
  std::uint32_t sample_after_next_ = 0; // drawn ahead, for prefetching
  unsigned stall_restarts_ = 0;         // restarts after a stall, since setSamples()
  std::vector<std::uint32_t> generation_; // per vertex slot, bumped on every reuse
  SampleIndex sample_index_;              // nearest-sample queries
  bool samples_indexed_ = false;          // sample_index_ and spacings describe samples_
  std::vector<float> local_spacing_;      // nearest-neighbour distance per block of samples
  float mean_spacing_ = 0.0f;             // mean of the positive block spacings
  std::vector<float> area_weight_;        // per block of samples: the area one sample stands for
  std::vector<SamplePlane> block_planes_; // per block of samples: their plane, if flat
  float sample_noise_ = 0.0f;             // sampleNoise(), internal units
  double surface_area_ = 0.0;             // estimated area of the sampled surface
  AliasTable draws_;                      // granularity: blocks of samples by density; empty = uniform
  std::vector<double> fit_density_;       // granularity: per block, relative vertex density; empty = 1
  Vec3 viewpoint_ = Vec3::Zero();         // a sheet seed faces this point
  bool seeded_sheet_ = false;             // the network started as a flat sheet
  float mean_edge_length_ = 0.0f;         // over all edges, at the last valence sweep
  std::vector<VertexId> boundary_;        // boundary vertices, rebuilt when dirty
  bool boundary_dirty_ = false;           // boundary_ must be rebuilt from scratch
  std::uint64_t collapse_rounds_ = 0;
  std::size_t unsupported_cut_vertices_ = 0; // no support cut-outs below this size
  bool cap_collapses_ = false;               // set once growth stalled
  double error_ms_ = 0.0;                 // running mean squared winner distance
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
