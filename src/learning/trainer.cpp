/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "learning/trainer.h"

#include "mesh/closest_point.h"
#include "topology/coalescing.h"
#include "refinement/discontinuity_vertices.h"
#include "topology/cut_out.h"
#include "util/huge_pages.h"
#include "util/morton.h"
#include "learning/seed_surface.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>


namespace pcl {
namespace sgc {
namespace {

using Clock = std::chrono::steady_clock;
constexpr float kPi = 3.14159265f;
constexpr float kSeedRadius = 0.05f; // initial tetrahedron or hexagon, in bounding-box units
constexpr float kLayerCell = 3.0f;   // layer test: cell side, in mean sample spacings
constexpr float kLayerGap = 4.0f;    // layer test: height gap between two layers, in spacings
constexpr double kMaxLayeredShare = 0.25; // below this share of layered cells: one sheet
constexpr float kMaxViewpointDistance = 100.0f; // farther viewpoints (bounding boxes) are ignored
constexpr float kViewpointTolerance = 1e-3f;    // cosine below which a viewpoint is in the plane
constexpr std::uint64_t kTimingStride = 32; // one step in 32 is timed by phase
constexpr float kSuspiciousDistance = 4.0f; // squared, in local edge lengths: (2 edges)^2
constexpr double kErrorMemory = 1e-4;       // weight of one step in the running error
// Granularity adaption: curvature is measured over the samples within the
// radius of a disc holding this many target vertices (about 3 edge lengths,
// the scale of the flat-to-curved metric), from at least kCurvatureMinSamples
// samples; dense inputs are thinned to about kCurvatureSamples per disc.
constexpr double kCurvatureVertices = 32.0;
constexpr unsigned kCurvatureMinSamples = 8;
constexpr double kCurvatureSamples = 128.0;
constexpr double kMaxDensityRatio = 8.0;     // curvature density within [1/8, 8] of the median
constexpr double kMaxVerticesPerSample = 1.2; // denser vertices starve: no sample left to win
constexpr int kDensityCapRounds = 8;          // rounds of the cap (each renormalises)
constexpr float kValenceFlipMaxAngleSum = 3.14159265f + 0.35f; // pi + 20 degrees
constexpr unsigned kFitSweepsPerRound = 4; // Gauss-Seidel sweeps per assignment of the samples
constexpr float kFitMaxMove = 0.25f; // largest normal move per fit round, in mean edge lengths
constexpr float kFitTangentialShare = 0.5f; // share of the tangential least-squares step taken
constexpr int kFeatureRounds = 2;            // snap, align and split rounds for sharp features
constexpr int kFeatureSamples = 128;         // samples that fit and confirm a feature point
constexpr std::size_t kMaxDuplicateFactor = 8; // nearest-sample queries grow at most 8-fold past duplicates
constexpr float kFitMinFaceCosine = 0.5f;    // fit moves keep faces within 60 degrees of the normal
constexpr double kFitSamplesPerVertex = 3.0; // the fit uses at most this many samples per vertex
// The fit's moves along the normal may differ between neighbours by about
// this share of an edge before the samples' noise pulls them together.
constexpr float kFitOffsetSpread = 0.02f;
// Samples of a smooth surface lie within about this share of their spacing of
// their local plane; scatter beyond it is noise.
constexpr float kSmoothScatter = 0.1f;
constexpr std::size_t kMinVerticesForCutOut = 16; // a tiny network is never cut
// During growth, a vertex beyond this reach spans empty space (a membrane).
constexpr Reach kGrowthReach{2.0f, 4.0f};
// After growth the mesh has converged: flaps left by cut membranes are pruned,
// and a boundary vertex (it wins samples from one side only, so it sits at
// the samples' edge) is pruned sooner: no tongue reaches into a hole.
constexpr Reach kFinalReach{1.0f, 4.0f};
constexpr Reach kFinalBoundaryReach{1.0f, 2.0f};
// The centroid of a face added by coalescing.
constexpr Reach kNewFaceReach{1.0f, 2.0f};
constexpr int kPruneRounds = 3; // final prune rounds (each can expose new flap vertices)
constexpr std::size_t kSpacingStride = 16; // samples per local-spacing block
constexpr int kAreaNeighbours = 8;         // area weight: radius of the 8 nearest samples
constexpr float kMaxAreaWeight = 32.0f;    // area weights within [1/32, 32] of the median
constexpr float kMaxSpacingRatio = 2.0f;    // local spacing at most this many mean spacings
constexpr double kUnsupportedCutShare = 0.1; // share of the target before support cut-outs
// A vertex whose normal stands more than about 73 degrees off the plane of
// the samples near it (a membrane across a gap between two sheets, a cap
// across a tube) is cut out, in a sweep each time the mesh grew by 20 %.
constexpr int kPlaneSamples = 16;          // samples whose plane is taken, per block
constexpr float kPlaneFlatness = 0.05f;    // their variance across over the smaller one along
constexpr float kAcrossMaxCosine = 0.3f;   // |cos| between vertex normal and samples' normal
constexpr double kAcrossSweepGrowth = 1.2; // growth factor between two sweeps
// Growth check: over every window of kStallWindowSplits splits the mesh must
// grow by kStallMinGrowth vertices per split, or topology learning is given up.
constexpr std::uint64_t kStallWindowSplits = 2000;
constexpr double kStallMinGrowth = 0.1;
constexpr std::size_t kStallSamplesPerVertex = 4; // (only while samples outnumber vertices 4:1)
constexpr unsigned kStallRestarts = 1; // fresh starts with topology learning before it is given up
constexpr std::size_t kSmallHoleEdges = 3; // supported holes up to this size are closed
constexpr int kFinalCoalescingSweeps = 8;
constexpr std::size_t kFinalHoleEdges = 12; // largest sampled hole filled at the end
// A hole of at most this many edges (about an edge length across) is below
// the mesh's resolution: it is filled at the end whether or not samples
// cover it (a gap between scans, not a feature the mesh could represent).
constexpr std::size_t kUnresolvedHoleEdges = 4;
constexpr std::uint64_t kCoalescingRounds = 4; // coalescing sweep at most every 4th collapse round
constexpr std::size_t kBoundaryPerRound = 16;  // and at most this many boundary vertices per round
constexpr std::uint64_t kSettleCoalescingChunks = 8;
constexpr double kShadowComponentShare = 0.1; // components below this share of the vertices are "small"
constexpr float kShadowEdges = 2.0f;          // "hugging": within this many mean edge lengths
constexpr std::uint64_t kGrowthBudget = 20; // growth steps allowed, in steps_per_split per target vertex
constexpr double kEqualizeGrowth = 1.1; // valence sweep each time the mesh grew by 10 %
constexpr double kReorderGrowth = 1.2;  // memory re-layout each time the mesh grew by 20 %

double
seconds(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

/** cot of the angle at c in triangle (a, b, c). */
float
cotAngle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c)
{
  const Eigen::Vector3f u = a - c;
  const Eigen::Vector3f v = b - c;
  const float cross = u.cross(v).norm();
  return u.dot(v) / std::max(cross, 1e-30f);
}

/** Angle at c in triangle (a, b, c), radians. */
float
angleAt(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c)
{
  const Eigen::Vector3f u = a - c;
  const Eigen::Vector3f v = b - c;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

int
valenceDeviation(int valence, bool boundary)
{
  const int d = valence - (boundary ? 4 : 6);
  return d * d;
}

} // namespace

Trainer::Trainer(const Parameters& parameters, std::uint64_t seed) : params_(parameters), rng_(seed)
{}

void
Trainer::setSamples(std::vector<Vec3> samples)
{
  next_sample_ = 0;
  sample_after_next_ = 0;
  stall_restarts_ = 0;
  samples_indexed_ = false;
  draws_.build({});
  samples_.clear();
  samples_.reserve(samples.size());
  adviseHugePages(samples_.data(), samples_.capacity() * sizeof(Sample));
  for (const Vec3& p : samples)
    samples_.push_back({p, ~std::uint64_t{0}});
}

void
Trainer::registerVertex(VertexId v, double counter)
{
  if (generation_.size() <= v.idx)
    generation_.resize(mesh_.vertexCapacity(), 0);
  ++generation_[v.idx];
  counters_.insert(v, counter);
}

std::vector<Trainer::Vec3>
Trainer::samplePositions() const
{
  std::vector<Vec3> points(samples_.size());
  for (std::size_t i = 0; i < samples_.size(); ++i)
    points[i] = samples_[i].position;
  return points;
}

void
Trainer::initialize()
{
  const std::vector<Vec3> points = samplePositions();
  const PrincipalPlane plane = principalPlane(points);
  seeded_sheet_ = startsAsSheet(points, plane);
  if (seeded_sheet_)
    initializeSheet(plane);
  else
    initializeTetrahedron(plane.centre);
  index_.rebuild(mesh_);
}

bool
Trainer::startsAsSheet(const std::vector<Vec3>& points, const PrincipalPlane& plane) const
{
  switch (params_.initial_surface) {
  case InitialSurface::closed:
    return false;
  case InitialSurface::sheet:
    return true;
  case InitialSurface::automatic:
    break;
  }
  if (!(mean_spacing_ > 0.0f))
    return false;
  return layeredShare(points, plane, kLayerCell * mean_spacing_, kLayerGap * mean_spacing_) <
         kMaxLayeredShare;
}

void
Trainer::initializeTetrahedron(const Vec3& centre)
{
  const float r = kSeedRadius;
  const std::array<Vec3, 4> corners{Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1),
                                    Vec3(-1, -1, 1)};
  std::array<VertexId, 4> v;
  for (int i = 0; i < 4; ++i) {
    v[i] = mesh_.addVertex(centre + r * corners[i]);
    registerVertex(v[i], 1.0);
  }
  const std::array<std::array<int, 3>, 4> faces{{{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}}};
  for (const auto& f : faces) {
    const Vec3& a = corners[f[0]];
    const Vec3 n = (corners[f[1]] - a).cross(corners[f[2]] - a);
    if (n.dot(a) > 0)
      mesh_.addTriangle(v[f[0]], v[f[1]], v[f[2]]);
    else
      mesh_.addTriangle(v[f[0]], v[f[2]], v[f[1]]);
  }
  PCL_SGC_ASSERT(mesh_.numFaces() == 4);
}

void
Trainer::initializeSheet(const PrincipalPlane& plane)
{
  // A regular hexagon in the best-fit plane, its faces towards the viewpoint;
  // boundary vertices pulled by samples beyond them spread it over the sheet.
  const Vec3 n = facesAway(plane.normal, plane.centre) ? Vec3(-plane.normal) : plane.normal;
  const Vec3& u = plane.u;
  const Vec3 v = n.cross(u); // u x v = n: the faces below face along n
  const VertexId centre = mesh_.addVertex(plane.centre);
  registerVertex(centre, 1.0);
  std::array<VertexId, 6> ring;
  for (int k = 0; k < 6; ++k) {
    const float a = static_cast<float>(k) * kPi / 3.0f;
    ring[k] = mesh_.addVertex(plane.centre + kSeedRadius * (std::cos(a) * u + std::sin(a) * v));
    registerVertex(ring[k], 1.0);
  }
  for (int k = 0; k < 6; ++k)
    mesh_.addTriangle(centre, ring[k], ring[(k + 1) % 6]);
  boundary_.assign(ring.begin(), ring.end());
  PCL_SGC_ASSERT(mesh_.numFaces() == 6);
}

bool
Trainer::facesAway(const Vec3& normal, const Vec3& centre) const
{
  // Towards a viewpoint near the data (a depth camera); else upwards (an
  // aerial scan, or a viewpoint in the sheet's plane).
  const Vec3 to_view = viewpoint_ - centre;
  const float along = normal.dot(to_view);
  if (to_view.norm() < kMaxViewpointDistance && std::abs(along) > kViewpointTolerance * to_view.norm())
    return along < 0.0f;
  return normal.z() < 0.0f;
}

void
Trainer::train(std::size_t target_vertices,
               const ProgressCallback& callback,
               std::uint64_t callback_interval,
               std::uint64_t winner_check_interval,
               Statistics& stats)
{
  PCL_SGC_ASSERT(!samples_.empty());
  indexSamples();
  if (mesh_.numVertices() == 0) {
    mesh_.reserve(target_vertices, adviseHugePages);
    initialize();
  }
  if (params_.topology_learning) {
    // A coarse mesh spans concavities it will later fit: it is not cut for
    // lack of support before it has a tenth of its vertices.
    unsupported_cut_vertices_ = static_cast<std::size_t>(
        kUnsupportedCutShare * static_cast<double>(target_vertices));
  }
  prepareGranularity(target_vertices);
  check_interval_ = winner_check_interval;
  callback_interval_ = std::max<std::uint64_t>(callback_interval, 1);
  next_callback_ = steps_ + callback_interval_;
  cancelled_ = false;
  const std::uint64_t steps_before = steps_;
  if (grow(target_vertices, callback, stats) && settle(target_vertices, callback, stats)) {
    if (params_.topology_learning) {
      pruneUnsupported(stats);
      closeRemainingHoles(stats);
      removeShadowComponents(stats);
    }
    // Vertices put onto sharp features stay there during the fit.
    std::vector<char> on_feature;
    std::vector<VertexId> features;
    if (params_.sharp_features) {
      features = sharpenFeatures(stats, {});
      on_feature.assign(mesh_.vertexCapacity(), 0);
      for (const VertexId v : features)
        on_feature[v.idx] = 1;
    }
    fitToSamples(on_feature, stats);
    restoreDelaunay(on_feature, stats);
    // The fit settles the faces next to the features: they may show more.
    if (!features.empty())
      sharpenFeatures(stats, features);
  }
  stats.steps += steps_ - steps_before;
  stats.sheet_seed = seeded_sheet_;
  stats.cancelled = cancelled_;
  stats.index_rebuilds = index_.rebuilds();
  stats.winner_error_rms = std::sqrt(error_ms_);
}

bool
Trainer::report(const ProgressCallback& cb, std::size_t target, bool settling, double fraction)
{
  if (steps_ < next_callback_)
    return true;
  next_callback_ = steps_ + callback_interval_;
  if (!cb)
    return true;
  Progress p;
  p.step = steps_;
  p.vertices = mesh_.numVertices();
  p.target_vertices = target;
  p.settling = settling;
  p.fraction = std::min(1.0, std::max(0.0, fraction));
  cancelled_ = !cb(p);
  return !cancelled_;
}

double
Trainer::settleShare() const
{
  return params_.settle_steps_per_vertex /
         (params_.settle_steps_per_vertex + params_.steps_per_split);
}

bool
Trainer::grow(std::size_t target, const ProgressCallback& cb, Statistics& s)
{
  const float eps_w = static_cast<float>(params_.epsilon_winner);
  const float eps_n = static_cast<float>(params_.epsilon_neighbour);
  const double settle_share = settleShare();
  // Collapses can outpace splits on degenerate inputs: growth ends after a
  // generous step budget whatever the vertex count.
  const std::uint64_t budget =
      steps_ + kGrowthBudget * params_.steps_per_split * static_cast<std::uint64_t>(target);
  std::uint32_t splits_since_collapse = 0;
  std::uint64_t window_splits = 0;
  std::size_t window_vertices = mesh_.numVertices();
  while (mesh_.numVertices() < target) {
    if (steps_ > budget) {
      s.growth_stalled = true;
      break;
    }
    for (std::uint32_t i = 0; i < params_.steps_per_split; ++i)
      step(eps_w, eps_n, s);
    splitBest(s);
    if (++window_splits == kStallWindowSplits) {
      if (isStalled(window_vertices))
        reactToStall(s);
      window_splits = 0;
      window_vertices = mesh_.numVertices();
    }
    if (++splits_since_collapse >= params_.splits_per_collapse) {
      splits_since_collapse = 0;
      collapseWorst(s);
    }
    if (static_cast<double>(mesh_.numVertices()) >
        kEqualizeGrowth * static_cast<double>(last_equalize_vertices_)) {
      if (params_.topology_learning && mesh_.numVertices() >= unsupported_cut_vertices_ &&
          static_cast<double>(mesh_.numVertices()) >
              kAcrossSweepGrowth * static_cast<double>(last_across_vertices_))
        cutOutAcrossSamples(s);
      equalizeValences(s);
    }
    if (static_cast<double>(mesh_.numVertices()) >
        kReorderGrowth * static_cast<double>(last_reorder_vertices_))
      reorderForLocality();
    if (params_.target_error > 0.0 && std::sqrt(error_ms_) < params_.target_error &&
        mesh_.numVertices() > 100)
      break;
    const double done = static_cast<double>(mesh_.numVertices()) / static_cast<double>(target);
    if (!report(cb, target, false, done * (1.0 - settle_share)))
      return false;
  }
  return true;
}

bool
Trainer::isStalled(std::size_t window_start_vertices) const
{
  // Cut-outs and collapses undoing most of the window's splits.
  const double grown = static_cast<double>(mesh_.numVertices()) -
                       static_cast<double>(window_start_vertices);
  return grown < kStallMinGrowth * static_cast<double>(kStallWindowSplits);
}

void
Trainer::reactToStall(Statistics& s)
{
  // On a closed network over a one-sided scan, or on noise larger than the
  // edges, topology learning can shatter the network into small pieces that
  // never grow: it is given up and training starts again. Otherwise (few dense
  // patches among far outliers, or vertices approaching the number of
  // samples) collapses are capped from now on.
  if (params_.topology_learning && mesh_.numVertices() * kStallSamplesPerVertex < samples_.size()) {
    // A closed network cycling between cut-outs and coalescing (a torus
    // whose hole never joins up) is often a matter of the random draws:
    // training first starts again with topology learning on. A sheet stalls
    // on depth noise larger than its edges, which a fresh start does not cure.
    if (!seeded_sheet_ && stall_restarts_ < kStallRestarts) {
      ++stall_restarts_;
      ++s.restarts;
      restart();
      return;
    }
    params_.topology_learning = false;
    s.topology_abandoned = true;
    restart();
    return;
  }
  cap_collapses_ = true;
}

bool
Trainer::settle(std::size_t target, const ProgressCallback& cb, Statistics& s)
{
  const auto total = static_cast<std::uint64_t>(
      params_.settle_steps_per_vertex * static_cast<double>(mesh_.numVertices()));
  if (total == 0)
    return true;
  const double settle_share = settleShare();
  const double log_decay = std::log(params_.settle_decay);
  constexpr std::uint64_t kChunk = 256;
  const std::uint64_t equalize_chunks = std::max<std::uint64_t>(1, total / kChunk / 5);
  for (std::uint64_t done = 0; done < total; done += kChunk) {
    const double t = static_cast<double>(done) / static_cast<double>(total);
    const double f = std::exp(log_decay * t);
    const auto eps_w = static_cast<float>(params_.epsilon_winner * f);
    const auto eps_n = static_cast<float>(params_.settle_smoothing * f);
    const std::uint64_t n = std::min(kChunk, total - done);
    if ((done / kChunk) % equalize_chunks == 0)
      equalizeValences(s);
    if (params_.topology_learning && (done / kChunk) % kSettleCoalescingChunks == 0)
      coalesce(s);
    for (std::uint64_t i = 0; i < n; ++i)
      step(eps_w, eps_n, s);
    s.settle_steps += n;
    if (!report(cb, target, true, 1.0 - settle_share + settle_share * t))
      return false;
  }
  return true;
}

void
Trainer::step(float eps_winner, float eps_neighbour, Statistics& s)
{
  const bool timed = (steps_ % kTimingStride) == 0;
  Clock::time_point t0, t1, t2, t3, t4;
  if (timed)
    t0 = Clock::now();
  // Samples are drawn two steps ahead: the one after next is prefetched, and
  // the remembered winner of the next one (its sample is in cache by now), so
  // their cache misses overlap with this step's work.
  const std::uint32_t si = next_sample_;
  next_sample_ = sample_after_next_;
  sample_after_next_ =
      draws_.empty() ? rng_.index(static_cast<std::uint32_t>(samples_.size())) : drawSample();
  detail::prefetch(&samples_[sample_after_next_]);
  prefetchRemembered(samples_[next_sample_].memory);
  const Vec3 sample = samples_[si].position;
  const VertexId w = findWinner(sample, si);
  counters_.prefetch(w);
  if (timed)
    t1 = Clock::now();
  if (check_interval_ != 0 && steps_ % check_interval_ == 0)
    checkWinner(w, sample, s);
  const float d2 = (mesh_.position(w) - sample).squaredNorm();
  error_ms_ += kErrorMemory * (d2 - error_ms_);
  adapt(w, sample, eps_winner, eps_neighbour);
  if (timed)
    t2 = Clock::now();
  const double n = static_cast<double>(mesh_.numVertices());
  counters_.decayAll(1.0 - 1.0 / (params_.counter_memory * n));
  counters_.add(w, params_.equalize_density ? area_weight_[si / kSpacingStride] : 1.0);
  samples_[si].memory = memoryKey(w);
  if (timed)
    t3 = Clock::now();
  if (params_.flip_interval != 0 && steps_ % params_.flip_interval == 0)
    flipAround(w, s);
  ++steps_;
  if (timed) {
    t4 = Clock::now();
    const double k = static_cast<double>(kTimingStride);
    s.seconds_lookup += k * seconds(t0, t1);
    s.seconds_adaption += k * seconds(t1, t2);
    s.seconds_counters += k * seconds(t2, t3);
    s.seconds_flips += k * seconds(t3, t4);
  }
}

std::size_t
Trainer::blockSamples(std::size_t b) const
{
  return std::min(kSpacingStride, samples_.size() - b * kSpacingStride);
}

std::uint32_t
Trainer::drawSample()
{
  const std::size_t block = draws_.draw(rng_);
  const auto count = static_cast<std::uint32_t>(blockSamples(block));
  return static_cast<std::uint32_t>(block * kSpacingStride) + rng_.index(count);
}

VertexId
Trainer::findWinner(const Vec3& sample, std::uint32_t sample_index)
{
  rings_.fit(mesh_);
  const std::uint64_t key = samples_[sample_index].memory;
  const VertexId remembered(static_cast<std::uint32_t>(key & 0xffffffffu));
  VertexId start = isRemembered(key) ? remembered : VertexId();
  // Samples are in spatial (Morton) order, so a neighbour's memory is a good
  // start for a sample drawn for the first time.
  if (!start.valid() && sample_index > 0 && isRemembered(samples_[sample_index - 1].memory))
    start = VertexId(static_cast<std::uint32_t>(samples_[sample_index - 1].memory & 0xffffffffu));
  if (!start.valid())
    return WinnerIndex::walk(mesh_, rings_, index_.candidate(sample, mesh_), sample);
  // The remembered winner may have drifted far since: a result much farther
  // from the sample than the local edge length is checked against the kd-tree.
  const VertexId w = WinnerIndex::walk(mesh_, rings_, start, sample);
  const float d2 = (mesh_.position(w) - sample).squaredNorm();
  // The walk has just read w's ring: its first edge is halfedge(w)'s.
  const RingCache::Ring* ring = rings_.get(mesh_, w);
  const float edge2 = ring != nullptr && ring->size > 0
                          ? (mesh_.position(ring->ids[0]) - mesh_.position(w)).squaredNorm()
                          : mesh_.edgeLengthSquared(mesh_.halfedge(w));
  if (d2 <= kSuspiciousDistance * edge2)
    return w;
  const VertexId other = WinnerIndex::walk(mesh_, rings_, index_.candidate(sample, mesh_), sample);
  return (mesh_.position(other) - sample).squaredNorm() < d2 ? other : w;
}

void
Trainer::prefetchRemembered(std::uint64_t key) const
{
  const auto v = static_cast<std::uint32_t>(key & 0xffffffffu);
  if (v >= mesh_.vertexCapacity())
    return;
  detail::prefetch(&generation_[v]);
  mesh_.prefetch(VertexId(v));
}

bool
Trainer::isRemembered(std::uint64_t key) const
{
  const VertexId v(static_cast<std::uint32_t>(key & 0xffffffffu));
  return v.idx < mesh_.vertexCapacity() && !mesh_.isDeleted(v) && memoryKey(v) == key;
}

void
Trainer::checkWinner(VertexId winner, const Vec3& sample, Statistics& s) const
{
  const VertexId exact = WinnerIndex::bruteForce(mesh_, sample);
  ++s.winner_checks;
  if ((mesh_.position(winner) - sample).squaredNorm() <=
      (mesh_.position(exact) - sample).squaredNorm())
    ++s.winner_exact;
}

void
Trainer::adapt(VertexId winner,
               const Vec3& sample,
               float eps_winner,
               float eps_neighbour)
{
  Vec3& p = mesh_.position(winner);
  p += eps_winner * (sample - p);
  if (eps_neighbour <= 0.0f)
    return;
  std::vector<VertexId> winner_scratch, scratch;
  const RingView ring = ringOf(winner, winner_scratch);
  for (unsigned i = 0; i < ring.size; ++i)
    rings_.prefetch(ring.ids[i]);
  for (unsigned i = 0; i < ring.size; ++i)
    smoothVertex(ring.ids[i], ringOf(ring.ids[i], scratch), eps_neighbour);
}

Trainer::RingView
Trainer::ringOf(VertexId v, std::vector<VertexId>& scratch)
{
  if (const RingCache::Ring* r = rings_.get(mesh_, v))
    return {r->ids.data(), r->size, r->boundary};
  scratch.clear();
  mesh_.forEachOutgoing(v, [&](HalfedgeId h) { scratch.push_back(mesh_.toVertex(h)); });
  return {scratch.data(), static_cast<unsigned>(scratch.size()), mesh_.isBoundary(v)};
}

Trainer::Vec3
Trainer::fanNormal(VertexId v, const RingView& ring) const
{
  if (ring.size == 0)
    return Vec3::Zero();
  const Vec3& p = mesh_.position(v);
  const Vec3 first = mesh_.position(ring.ids[0]) - p;
  Vec3 previous = first;
  Vec3 normal = Vec3::Zero();
  for (unsigned i = 1; i < ring.size; ++i) {
    const Vec3 q = mesh_.position(ring.ids[i]) - p;
    normal += q.cross(previous);
    previous = q;
  }
  // On a boundary the face of halfedge(v), (v, ids[0], ids[size-1]), is the gap.
  if (!ring.boundary)
    normal += first.cross(previous);
  return normal;
}

Trainer::Vec3
Trainer::vertexNormal(VertexId v)
{
  rings_.fit(mesh_);
  std::vector<VertexId> scratch;
  return fanNormal(v, ringOf(v, scratch));
}

void
Trainer::smoothVertex(VertexId v, const RingView& r, float eps)
{
  const VertexId* ring = r.ids;
  const unsigned n = r.size;
  if (n == 0)
    return;
  const Vec3 p = mesh_.position(v);
  if (r.boundary) {
    // Along the boundary only: pulling a boundary vertex towards its interior
    // neighbours would make every hole grow. Its two boundary neighbours are
    // the first and the last of its ring.
    const Vec3 mid = 0.5f * (mesh_.position(ring[0]) + mesh_.position(ring[n - 1]));
    mesh_.position(v) = p + eps * (mid - p);
    return;
  }
  Vec3 sum = Vec3::Zero();
  for (unsigned i = 0; i < n; ++i)
    sum += mesh_.position(ring[i]) - p;
  const Vec3 normal = fanNormal(v, r);
  // Tangential part only: the uniform Laplacian's normal part would shrink
  // the whole network towards its centre faster than winners pull it out.
  Vec3 laplacian = sum / static_cast<float>(n);
  const float len2 = normal.squaredNorm();
  if (len2 > 0.0f)
    laplacian -= normal * (normal.dot(laplacian) / len2);
  mesh_.position(v) = p + eps * laplacian;
}

void
Trainer::fitToSamples(const std::vector<char>& frozen, Statistics& s)
{
  // Least squares on the sample-to-mesh distances. Each round finds every
  // sample's closest point on the faces around its winner (its foot: a face
  // and barycentric weights) and then runs Gauss-Seidel sweeps with the feet
  // fixed: each vertex takes the move that best cancels the offsets of the
  // samples whose faces it spans, weighted by its barycentric weight
  // (fitSweep()).
  const auto t0 = Clock::now();
  const std::size_t cap = mesh_.vertexCapacity();
  std::vector<Vec3> normals(cap, Vec3::Zero());
  std::vector<float> reach(cap, 0.0f);
  // Dense inputs are thinned to about kFitSamplesPerVertex samples per vertex.
  const double rate =
      std::min(1.0, kFitSamplesPerVertex * static_cast<double>(mesh_.numVertices()) /
                        static_cast<double>(samples_.size()));
  // Noisy samples: the moves along the normal since the fit began (offset)
  // are kept close to the neighbours' by a stiffness of (noise / (spread x
  // edge))^2 per neighbour, so the mesh follows the samples, not their noise.
  std::vector<float> stiffness(cap, 0.0f);
  std::vector<float> offset(cap, 0.0f);
  std::vector<FitFoot> feet;
  for (std::uint32_t round = 0; round < params_.fit_iterations; ++round) {
    for (std::uint32_t i = 0; i < cap; ++i) {
      const VertexId v(i);
      if (mesh_.isDeleted(v) || mesh_.isIsolated(v))
        continue;
      normals[i] = vertexNormal(v).normalized();
      const float edge = mesh_.meanEdgeLength(v);
      reach[i] = kFitMaxMove * edge;
      const float spread = kFitOffsetSpread * edge;
      stiffness[i] = spread > 0.0f ? sample_noise_ * sample_noise_ / (spread * spread) : 0.0f;
    }
    findFeet(rate, feet);
    const FitIncidence incidence = fitIncidence(feet, cap);
    std::vector<float> moved(cap, 0.0f);
    for (unsigned sweep = 0; sweep < kFitSweepsPerRound; ++sweep)
      fitSweep(feet, incidence, normals, reach, frozen, stiffness, moved, offset);
  }
  s.seconds_fit += seconds(t0, Clock::now());
}

std::vector<VertexId>
Trainer::sharpenFeatures(Statistics& s, const std::vector<VertexId>& around)
{
  // Vertices onto the creases and corners their faces outline (everywhere,
  // or within two edges of `around`), then edges along them; a second round
  // catches vertices within two edges of those changed whose neighbourhood
  // only became planar then. Samples noisier than the planes' tolerance
  // confirm none: no search.
  if (sample_noise_ > kFeatureSampleFit * mean_edge_length_)
    return {};
  std::vector<std::size_t> indices;
  const NearSamples near = [&](const Vec3& p, std::vector<Vec3>& out) {
    nearestDistinctSamples(p, kFeatureSamples, indices, out);
  };
  std::vector<VertexId> all;
  std::vector<char> tested = around.empty() ? std::vector<char>() : twoRings(mesh_, around);
  for (int round = 0; round < kFeatureRounds; ++round) {
    std::vector<VertexId> merged;
    const std::vector<FeatureVertex> features =
        snapToFeatures(mesh_, featureCosine(), near, tested, merged);
    for (const VertexId v : merged)
      counters_.erase(v);
    s.collapses += merged.size();
    if (features.empty())
      break; // nothing moved or was added: another round would test nothing
    std::vector<VertexId> moved;
    for (const FeatureVertex& f : features)
      moved.push_back(f.vertex);
    s.feature_vertices += moved.size();
    s.flips += alignEdgesWithFeatures(mesh_, moved);
    const std::vector<VertexId> added = splitAcrossFeatures(mesh_, features);
    for (const VertexId v : added)
      registerVertex(v, counters_.mean());
    s.splits += added.size();
    std::vector<VertexId> changed = moved;
    changed.insert(changed.end(), added.begin(), added.end());
    all.insert(all.end(), changed.begin(), changed.end());
    if (round + 1 < kFeatureRounds)
      tested = twoRings(mesh_, changed);
  }
  // A later round may have merged a vertex an earlier one moved.
  all.erase(std::remove_if(all.begin(), all.end(), [&](VertexId v) { return mesh_.isDeleted(v); }),
            all.end());
  return all;
}

void
Trainer::nearestDistinctSamples(const Vec3& p,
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
    sample_index_.nearestK(p, static_cast<int>(wanted), indices);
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

float
Trainer::featureCosine() const
{
  return static_cast<float>(std::cos(params_.feature_angle * kPi / 180.0));
}

void
Trainer::restoreDelaunay(const std::vector<char>& on_feature, Statistics& s)
{
  // The fit's moves across the surface can leave a few edges non-Delaunay;
  // edges along sharp features stay.
  for (std::uint32_t e = 0; e < mesh_.halfedgeCapacity() / 2; ++e)
    if (!isFeatureEdge(EdgeId(e), on_feature) && flipIfNotDelaunay(EdgeId(e)))
      ++s.flips;
}

void
Trainer::findFeet(double rate, std::vector<FitFoot>& feet)
{
  // Each block of samples gives that share of its samples, evenly along the
  // Morton curve, and where granularity adaption makes the mesh finer than
  // without, that many times more: each vertex keeps its samples (a fine
  // mesh fitted to a subset strays from the samples left out). Fractions of
  // a sample carry over to the next block.
  feet.clear();
  FitFoot foot;
  double carry = 0.0;
  for (std::size_t b = 0; b < local_spacing_.size(); ++b) {
    const std::size_t count = blockSamples(b);
    const double share =
        fit_density_.empty() ? rate : std::min(1.0, rate * std::max(1.0, fit_density_[b]));
    carry += share * static_cast<double>(count);
    const auto taken = std::min(count, static_cast<std::size_t>(carry));
    carry -= static_cast<double>(taken);
    for (std::size_t j = 0; j < taken; ++j)
      if (findFoot(static_cast<std::uint32_t>(b * kSpacingStride + j * count / taken), foot))
        feet.push_back(foot);
  }
}

bool
Trainer::findFoot(std::uint32_t sample_index, FitFoot& foot)
{
  const Vec3& p = samples_[sample_index].position;
  const VertexId w = findWinner(p, sample_index);
  samples_[sample_index].memory = memoryKey(w);
  float best = std::numeric_limits<float>::infinity();
  mesh_.forEachOutgoing(w, [&](HalfedgeId h) {
    if (mesh_.isBoundary(h))
      return;
    const auto f = mesh_.faceVertices(mesh_.face(h));
    const Vec3& a = mesh_.position(f[0]);
    const Vec3& b = mesh_.position(f[1]);
    const Vec3& c = mesh_.position(f[2]);
    const Vec3 bary = closestPointBarycentric(p, a, b, c);
    const float d2 = (p - (bary.x() * a + bary.y() * b + bary.z() * c)).squaredNorm();
    if (d2 < best) {
      best = d2;
      foot.corners = f;
      foot.weights = bary;
    }
  });
  foot.sample = sample_index;
  return std::isfinite(best);
}

Trainer::FitIncidence
Trainer::fitIncidence(const std::vector<FitFoot>& feet, std::size_t vertex_capacity)
{
  // Compressed rows: the feet (times 3, plus the corner) each vertex spans.
  FitIncidence incidence;
  incidence.offsets.assign(vertex_capacity + 1, 0);
  for (const FitFoot& f : feet)
    for (const VertexId v : f.corners)
      ++incidence.offsets[v.idx + 1];
  for (std::size_t i = 0; i < vertex_capacity; ++i)
    incidence.offsets[i + 1] += incidence.offsets[i];
  incidence.entries.resize(incidence.offsets.back());
  std::vector<std::uint32_t> fill(incidence.offsets.begin(), incidence.offsets.end() - 1);
  for (std::uint32_t k = 0; k < feet.size(); ++k)
    for (std::uint32_t c = 0; c < 3; ++c)
      incidence.entries[fill[feet[k].corners[c].idx]++] = 3 * k + c;
  return incidence;
}

void
Trainer::fitSweep(const std::vector<FitFoot>& feet,
                  const FitIncidence& incidence,
                  const std::vector<Vec3>& normals,
                  const std::vector<float>& reach,
                  const std::vector<char>& frozen,
                  const std::vector<float>& stiffness,
                  std::vector<float>& moved,
                  std::vector<float>& offset)
{
  for (std::size_t i = 0; i + 1 < incidence.offsets.size(); ++i) {
    if (i < frozen.size() && frozen[i])
      continue;
    Vec3 weighted = Vec3::Zero();
    float weight = 0.0f;
    for (std::uint32_t e = incidence.offsets[i]; e < incidence.offsets[i + 1]; ++e) {
      const FitFoot& f = feet[incidence.entries[e] / 3];
      const float w = f.weights[static_cast<int>(incidence.entries[e] % 3)];
      const Vec3 closest = f.weights.x() * mesh_.position(f.corners[0]) +
                           f.weights.y() * mesh_.position(f.corners[1]) +
                           f.weights.z() * mesh_.position(f.corners[2]);
      weighted += w * (samples_[f.sample].position - closest);
      weight += w * w;
    }
    if (!(weight > 0.0f))
      continue;
    const Vec3 step = weighted / weight; // the least-squares move of this vertex alone
    const Vec3& n = normals[i];
    // Along the normal, the round's total move stays within reach of where it
    // started; across, a share of the step, within reach: it slides vertices
    // towards samples whose closest point is on an edge (creases, rims).
    const VertexId v(static_cast<std::uint32_t>(i));
    const FitMove move = fitMove(v, step, n, weight, stiffness[i], offset);
    const float along = std::clamp(moved[i] + move.along, -reach[i], reach[i]) - moved[i];
    Vec3 across = move.across;
    const float across_length = across.norm();
    if (across_length > reach[i])
      across *= reach[i] / across_length;
    const Vec3 p = mesh_.position(v);
    if (keepsFaceOrientation(v, p + along * n + across, n))
      mesh_.position(v) = p + along * n + across;
    else if (keepsFaceOrientation(v, p + along * n, n))
      mesh_.position(v) = p + along * n;
    else
      continue;
    moved[i] += along;
    offset[i] += along;
  }
}

Trainer::FitMove
Trainer::fitMove(VertexId v,
                 const Vec3& step,
                 const Vec3& n,
                 float weight,
                 float stiffness,
                 const std::vector<float>& offset) const
{
  // Along n, the d minimising weight (d - step.n)^2 + stiffness sum_j
  // (offset_v + d - offset_j)^2 over the neighbours j: the samples' pull, held
  // back by the neighbours'. Across, a share of the step, as far as the
  // samples are trusted there: weight / (weight + stiffness x neighbours).
  const float normal_step = step.dot(n);
  const Vec3 tangential = kFitTangentialShare * (step - normal_step * n);
  if (!(stiffness > 0.0f))
    return {normal_step, tangential};
  float difference = 0.0f;
  float degree = 0.0f;
  mesh_.forEachOutgoing(v, [&](HalfedgeId h) {
    difference += offset[v.idx] - offset[mesh_.toVertex(h).idx];
    degree += 1.0f;
  });
  const float total = weight + stiffness * degree;
  return {(weight * normal_step - stiffness * difference) / total, (weight / total) * tangential};
}

bool
Trainer::keepsFaceOrientation(VertexId v, const Vec3& target, const Vec3& normal) const
{
  // With v at target, every face of v stays within 60 degrees of v's normal:
  // the fit cannot fold faces over, not even bit by bit over many sweeps.
  return mesh_.allFacesAt(v, [&](VertexId a, VertexId b) {
    const Vec3 face = (mesh_.position(a) - target).cross(mesh_.position(b) - target);
    return face.dot(normal) > kFitMinFaceCosine * face.norm();
  });
}

bool
Trainer::isFeatureEdge(EdgeId e, const std::vector<char>& on_feature) const
{
  if (mesh_.isDeleted(e))
    return false;
  const HalfedgeId h = NeuralMesh::halfedge(e, 0);
  const auto on = [&](VertexId v) { return v.idx < on_feature.size() && on_feature[v.idx]; };
  return on(mesh_.fromVertex(h)) && on(mesh_.toVertex(h));
}

bool
Trainer::flipIfNotDelaunay(EdgeId e)
{
  if (mesh_.isDeleted(e) || mesh_.isBoundary(e))
    return false;
  const HalfedgeId h = NeuralMesh::halfedge(e, 0);
  const HalfedgeId o = NeuralMesh::halfedge(e, 1);
  const Vec3& a = mesh_.position(mesh_.fromVertex(h));
  const Vec3& b = mesh_.position(mesh_.toVertex(h));
  const Vec3& c = mesh_.position(mesh_.toVertex(mesh_.next(h)));
  const Vec3& d = mesh_.position(mesh_.toVertex(mesh_.next(o)));
  // Two acute opposite angles (the common case) keep the edge without the
  // cotangents' square roots.
  if ((a - c).dot(b - c) >= 0.0f && (b - d).dot(a - d) >= 0.0f)
    return false;
  if (cotAngle(a, b, c) + cotAngle(b, a, d) >= -1e-6f)
    return false;
  // The flipped pair must not fold over: both new faces agree with the old ones.
  const Vec3 n_old = (b - a).cross(c - a) + (a - b).cross(d - b);
  const Vec3 n1 = (c - d).cross(a - d);
  const Vec3 n2 = (d - c).cross(b - c);
  if (n1.dot(n_old) <= 0.0f || n2.dot(n_old) <= 0.0f || n1.dot(n2) <= 0.0f)
    return false;
  if (!mesh_.isFlipOk(e))
    return false;
  mesh_.flip(e);
  return true;
}

bool
Trainer::flipIfMoreRegular(EdgeId e)
{
  if (mesh_.isDeleted(e) || mesh_.isBoundary(e))
    return false;
  const HalfedgeId h = NeuralMesh::halfedge(e, 0);
  const HalfedgeId o = NeuralMesh::halfedge(e, 1);
  const VertexId va = mesh_.fromVertex(h);
  const VertexId vb = mesh_.toVertex(h);
  const VertexId vc = mesh_.toVertex(mesh_.next(h));
  const VertexId vd = mesh_.toVertex(mesh_.next(o));
  const std::array<VertexId, 4> v{va, vb, vc, vd};
  const std::array<int, 4> change{-1, -1, 1, 1};
  int before = 0;
  int after = 0;
  for (int i = 0; i < 4; ++i) {
    const int val = static_cast<int>(mesh_.valence(v[i]));
    const bool boundary = mesh_.isBoundary(v[i]);
    before += valenceDeviation(val, boundary);
    after += valenceDeviation(val + change[i], boundary);
  }
  if (after >= before)
    return false;
  const Vec3& a = mesh_.position(va);
  const Vec3& b = mesh_.position(vb);
  const Vec3& c = mesh_.position(vc);
  const Vec3& d = mesh_.position(vd);
  // The new edge c-d may be slightly non-Delaunay (smoothing then relaxes it),
  // but never a fold or a sliver pair.
  if (angleAt(c, d, a) + angleAt(d, c, b) > kValenceFlipMaxAngleSum)
    return false;
  const Vec3 n_old = (b - a).cross(c - a) + (a - b).cross(d - b);
  const Vec3 n1 = (c - d).cross(a - d);
  const Vec3 n2 = (d - c).cross(b - c);
  if (n1.dot(n_old) <= 0.0f || n2.dot(n_old) <= 0.0f || n1.dot(n2) <= 0.0f)
    return false;
  if (!mesh_.isFlipOk(e))
    return false;
  mesh_.flip(e);
  return true;
}

void
Trainer::reorderForLocality()
{
  std::vector<std::pair<std::uint64_t, VertexId>> keys;
  keys.reserve(mesh_.numVertices());
  for (std::uint32_t i = 0; i < mesh_.vertexCapacity(); ++i) {
    const VertexId v(i);
    if (!mesh_.isDeleted(v) && !mesh_.isIsolated(v))
      keys.emplace_back(mortonCode(mesh_.position(v)), v);
  }
  std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : a.second.idx < b.second.idx;
  });
  std::vector<VertexId> order(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i)
    order[i] = keys[i].second;

  for (Sample& s : samples_) // decode memories while the old ids are valid
    s.memory = isRemembered(s.memory) ? (s.memory & 0xffffffffu) : ~std::uint64_t{0};
  const std::vector<std::uint32_t> new_id = mesh_.compact(order);
  std::vector<std::uint32_t> generation(order.size(), 0);
  for (Sample& s : samples_) {
    if (s.memory == ~std::uint64_t{0})
      continue;
    const std::uint32_t v = new_id[s.memory];
    s.memory = v == VertexId::kInvalid ? ~std::uint64_t{0} : v;
  }
  generation_.swap(generation);
  counters_.renumber(new_id);
  boundary_dirty_ = true;
  index_.rebuild(mesh_);
  last_reorder_vertices_ = mesh_.numVertices();
}

void
Trainer::equalizeValences(Statistics& s)
{
  double length = 0.0;
  std::size_t edges = 0;
  for (std::uint32_t e = 0; e < mesh_.halfedgeCapacity() / 2; ++e) {
    if (flipIfMoreRegular(EdgeId(e)))
      ++s.flips;
    if (!mesh_.isDeleted(EdgeId(e))) {
      length += std::sqrt(mesh_.edgeLengthSquared(NeuralMesh::halfedge(EdgeId(e), 0)));
      ++edges;
    }
  }
  mean_edge_length_ = edges == 0 ? 0.0f : static_cast<float>(length / static_cast<double>(edges));
  last_equalize_vertices_ = mesh_.numVertices();
}

void
Trainer::flipAround(VertexId v, Statistics& s)
{
  std::array<EdgeId, 2 * kMaxRing> edges;
  unsigned n = 0;
  mesh_.forEachOutgoing(v, [&](HalfedgeId h) {
    if (n + 2 > edges.size())
      return;
    edges[n++] = NeuralMesh::edge(h);
    if (!mesh_.isBoundary(h))
      edges[n++] = NeuralMesh::edge(mesh_.next(h));
  });
  for (unsigned i = 0; i < n; ++i)
    if (flipIfNotDelaunay(edges[i]))
      ++s.flips;
}

void
Trainer::splitBest(Statistics& s)
{
  const auto t0 = Clock::now();
  const VertexId v = counters_.best();
  HalfedgeId longest;
  float longest_len = -1.0f;
  mesh_.forEachOutgoing(v, [&](HalfedgeId h) {
    const float len = mesh_.edgeLengthSquared(h);
    if (len > longest_len) {
      longest_len = len;
      longest = h;
    }
  });
  const Vec3 mid = 0.5f * (mesh_.position(v) + mesh_.position(mesh_.toVertex(longest)));
  const bool on_boundary = mesh_.isBoundary(NeuralMesh::edge(longest));
  const VertexId m = mesh_.splitEdge(NeuralMesh::edge(longest), mid);
  if (on_boundary)
    boundary_.push_back(m);
  const double half = 0.5 * counters_.value(v);
  counters_.set(v, half);
  registerVertex(m, half);
  flipAround(m, s);
  ++s.splits;
  s.seconds_split += seconds(t0, Clock::now());
}

void
Trainer::collapseWorst(Statistics& s)
{
  const auto t0 = Clock::now();
  const double threshold = params_.min_resource * counters_.mean();
  // After a stall, at most half as many collapses as splits per round: where
  // most vertices starve collapses would otherwise undo every split.
  const std::uint32_t max_collapses = cap_collapses_ ? std::max(1u, params_.splits_per_collapse / 2)
                                                     : 2 * params_.splits_per_collapse;
  std::uint32_t collapses = 0;
  for (std::uint32_t i = 0; i < 2 * params_.splits_per_collapse && mesh_.numVertices() > 4; ++i) {
    const VertexId v = counters_.worst();
    if (counters_.value(v) >= threshold)
      break;
    if (params_.topology_learning && mesh_.numVertices() > kMinVerticesForCutOut &&
        (isDegenerateRegion(mesh_, v, params_) ||
         (mesh_.numVertices() >= unsupported_cut_vertices_ && isUnsupported(v, kGrowthReach))))
      cutOut(v, s);
    else if (collapses == max_collapses)
      break;
    else if (collapseVertex(v, s))
      ++collapses;
    else
      counters_.set(v, counters_.mean());
  }
  // The sweep costs about one test per boundary vertex: long boundaries (real
  // openings) are swept less often, so the cost per step stays bounded.
  const std::uint64_t interval =
      std::max<std::uint64_t>(kCoalescingRounds, boundary_.size() / kBoundaryPerRound);
  if (params_.topology_learning && ++collapse_rounds_ % interval == 0)
    coalesce(s);
  s.seconds_collapse += seconds(t0, Clock::now());
}

void
Trainer::cutOut(VertexId v, Statistics& s)
{
  std::vector<VertexId> removed;
  aggressiveCutOut(mesh_, v, params_, removed);
  forget(removed, s);
  ++s.cut_outs;
}

std::vector<float>
Trainer::areaWeights(std::vector<float> radii)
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

void
Trainer::indexSamples()
{
  if (samples_indexed_)
    return;
  const std::vector<Vec3> points = samplePositions();
  sample_index_.build(points);
  // Local spacing per block of kSpacingStride samples along the Morton order.
  const std::vector<float> raw = sample_index_.spacings(points, kSpacingStride);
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
  const std::vector<float> radii = sample_index_.neighbourRadii(points, kSpacingStride, kAreaNeighbours);
  surface_area_ = surfaceArea(radii, points.size());
  area_weight_ = areaWeights(radii);
  std::vector<float> scatter;
  block_planes_ = blockPlanes(points, scatter);
  sample_noise_ = sampleNoise(scatter);
  samples_indexed_ = true;
}

std::vector<Trainer::SamplePlane>
Trainer::blockPlanes(const std::vector<Vec3>& points, std::vector<float>& scatter) const
{
  // Per block of samples, around its first one: the plane of the
  // kPlaneSamples nearest samples, none where they are not flat (an edge, a
  // thin tube, noise) and nothing can be told.
  std::vector<SamplePlane> planes(local_spacing_.size());
  scatter.assign(planes.size(), -1.0f);
  std::vector<std::size_t> nearest;
  std::vector<Vec3> patch;
  for (std::size_t b = 0; b < planes.size(); ++b) {
    sample_index_.nearestK(points[b * kSpacingStride], kPlaneSamples, nearest);
    if (nearest.size() < static_cast<std::size_t>(kPlaneSamples))
      continue;
    patch.clear();
    for (const std::size_t i : nearest)
      patch.push_back(points[i]);
    const PrincipalPlane plane = principalPlane(patch);
    scatter[b] = plane.variance[0];
    if (plane.variance[0] <= kPlaneFlatness * plane.variance[1])
      planes[b] = {plane.normal, plane.normal.dot(plane.centre)};
  }
  return planes;
}

float
Trainer::sampleNoise(const std::vector<float>& scatter) const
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

double
Trainer::surfaceArea(const std::vector<float>& radii, std::size_t sample_count)
{
  // A sample stands for a share of the disc holding its k nearest samples.
  double area = 0.0;
  for (std::size_t b = 0; b < radii.size(); ++b) {
    const std::size_t count = std::min(kSpacingStride, sample_count - b * kSpacingStride);
    area += static_cast<double>(count) * kPi * radii[b] * radii[b] / kAreaNeighbours;
  }
  return area;
}

void
Trainer::prepareGranularity(std::size_t target_vertices)
{
  if (!params_.granularity_adaption || target_vertices == 0) {
    draws_.build({});
    fit_density_.clear();
    return;
  }
  const double radius =
      std::sqrt(surface_area_ * kCurvatureVertices / (kPi * static_cast<double>(target_vertices)));
  std::vector<double> density =
      curvatureDensity(surfaceVariations(static_cast<float>(radius), target_vertices),
                       params_.granularity_strength);
  // The counters equalize, per vertex, the wins times their gain.
  std::vector<double> gain(density.size(), 1.0);
  if (params_.equalize_density)
    gain.assign(area_weight_.begin(), area_weight_.end());
  capVerticesPerSample(density, gain, target_vertices);
  fit_density_ = relativeVertexDensity(density, gain);
  // A block is drawn in proportion to its density times its sample count.
  for (std::size_t b = 0; b < density.size(); ++b)
    density[b] *= static_cast<double>(blockSamples(b));
  draws_.build(density);
}

std::vector<double>
Trainer::relativeVertexDensity(const std::vector<double>& density,
                               const std::vector<double>& gain) const
{
  // Vertices per sample go with density times gain, and without adaption
  // with the gain alone: their ratio, at the same number of vertices.
  double adapted = 0.0;
  double uniform = 0.0;
  for (std::size_t b = 0; b < density.size(); ++b) {
    const auto count = static_cast<double>(blockSamples(b));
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
Trainer::surfaceVariations(float radius, std::size_t target_vertices) const
{
  // Per block of samples, around its first one: the variance across the
  // samples' principal plane over their total variance, about (curvature x
  // radius)^2 / 4 on a smooth surface, whatever the sampling and the mesh.
  // All samples within the radius count: the nearest few of them would make
  // a smaller disc where the sampling is dense, which looks flatter. Dense
  // inputs are thinned evenly along the Morton curve first.
  const double per_disc = static_cast<double>(samples_.size()) * kCurvatureVertices /
                          static_cast<double>(target_vertices);
  const auto stride = static_cast<std::size_t>(std::max(1.0, per_disc / kCurvatureSamples));
  std::vector<Vec3> thinned;
  SampleIndex thinned_index;
  const SampleIndex* index = &sample_index_; // unthinned: the samples' own index
  if (stride > 1) {
    thinned.reserve(samples_.size() / stride + 1);
    for (std::size_t i = 0; i < samples_.size(); i += stride)
      thinned.push_back(samples_[i].position);
    thinned_index.build(thinned);
    index = &thinned_index;
  }
  const auto position = [&](std::size_t i) -> const Vec3& {
    return stride > 1 ? thinned[i] : samples_[i].position;
  };
  std::vector<float> variation(area_weight_.size(), -1.0f);
  std::vector<std::size_t> near;
  std::vector<Vec3> patch;
  for (std::size_t b = 0; b < variation.size(); ++b) {
    index->withinRadius(samples_[b * kSpacingStride].position, radius,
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
  return variation;
}

std::vector<double>
Trainer::curvatureDensity(const std::vector<float>& variation, double strength)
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
Trainer::capVerticesPerSample(std::vector<double>& density,
                              const std::vector<double>& gain,
                              std::size_t target_vertices) const
{
  // Block b's share of the vertices is its draws times their gain over the
  // total; a block given more vertices than kMaxVerticesPerSample times its
  // samples is lowered to that, and the shares are renormalised.
  const auto target = static_cast<double>(target_vertices);
  for (int round = 0; round < kDensityCapRounds; ++round) {
    double total = 0.0;
    for (std::size_t b = 0; b < density.size(); ++b)
      total += density[b] * gain[b] *
               static_cast<double>(blockSamples(b));
    for (std::size_t b = 0; b < density.size(); ++b)
      density[b] = std::min(density[b], kMaxVerticesPerSample * total / (target * gain[b]));
  }
}

bool
Trainer::isUnsupported(VertexId v, const Reach& reach) const
{
  if (mesh_.isIsolated(v))
    return false;
  return !isSupported(mesh_.position(v), mesh_.meanEdgeLength(v), reach);
}

bool
Trainer::isSupported(const Vec3& p, float local_edge, const Reach& reach) const
{
  // The smaller of the local and the global edge length: a membrane that
  // collapses leaves a few long edges, which must not make it look supported.
  const float edge = mean_edge_length_ > 0.0f ? std::min(local_edge, mean_edge_length_) : local_edge;
  float d2 = 0.0f;
  const std::size_t nearest = sample_index_.nearest(p, d2);
  const float spacing = local_spacing_.empty() ? 0.0f : local_spacing_[nearest / kSpacingStride];
  const float r = std::max(reach.edges * edge, reach.spacings * spacing);
  return d2 <= r * r;
}

bool
Trainer::standsAcrossSamples(VertexId v)
{
  // The plane of the nearest sample's block, if that sample lies on it (a
  // block may reach over an edge onto another face).
  float d2 = 0.0f;
  const std::size_t nearest = sample_index_.nearest(mesh_.position(v), d2);
  const SamplePlane& plane = block_planes_[nearest / kSpacingStride];
  const Vec3& m = plane.normal;
  if (!(m.squaredNorm() > 0.0f) ||
      std::abs(m.dot(samples_[nearest].position) - plane.offset) > local_spacing_[nearest / kSpacingStride])
    return false;
  const Vec3 n = vertexNormal(v);
  const float len = n.norm();
  return len > 0.0f && std::abs(m.dot(n)) < kAcrossMaxCosine * len;
}

void
Trainer::cutOutAcrossSamples(Statistics& s)
{
  last_across_vertices_ = mesh_.numVertices();
  std::vector<VertexId> across;
  for (std::uint32_t i = 0; i < mesh_.vertexCapacity(); ++i) {
    const VertexId v(i);
    if (!mesh_.isDeleted(v) && !mesh_.isIsolated(v) && !mesh_.isBoundary(v) && standsAcrossSamples(v))
      across.push_back(v);
  }
  const std::uint64_t restarts = s.restarts;
  for (const VertexId v : across) {
    // A restart (the network cured away) reuses the slots: stop there.
    if (s.restarts != restarts)
      return;
    if (!mesh_.isDeleted(v) && !mesh_.isIsolated(v))
      cutOut(v, s);
  }
}

void
Trainer::coalesce(Statistics& s)
{
  if (boundary_dirty_) {
    boundary_.clear();
    for (std::uint32_t i = 0; i < mesh_.vertexCapacity(); ++i) {
      const VertexId v(i);
      if (!mesh_.isDeleted(v) && !mesh_.isIsolated(v) && mesh_.isBoundary(v))
        boundary_.push_back(v);
    }
    boundary_dirty_ = false;
  }
  else {
    // Splits and collapses append; drop what left the boundary and repeats.
    boundary_.erase(std::remove_if(boundary_.begin(), boundary_.end(),
                                   [&](VertexId v) {
                                     return mesh_.isDeleted(v) || mesh_.isIsolated(v) ||
                                            !mesh_.isBoundary(v);
                                   }),
                    boundary_.end());
    std::sort(boundary_.begin(), boundary_.end(),
              [](VertexId a, VertexId b) { return a.idx < b.idx; });
    boundary_.erase(std::unique(boundary_.begin(), boundary_.end()), boundary_.end());
  }
  if (boundary_.empty())
    return;
  const float inf = std::numeric_limits<float>::infinity();
  const std::size_t joins = coalesceBoundaries(
      mesh_, boundary_, kSmallHoleEdges, [&](const Vec3& p) { return isSupported(p, inf, kNewFaceReach); });
  if (joins == 0)
    return;
  s.coalescings += joins; // joins only turn boundary vertices into interior ones
  PCL_SGC_EXPENSIVE_VALIDATE(mesh_);
}

void
Trainer::pruneUnsupported(Statistics& s)
{
  // After growth the mesh has converged onto the samples: a stricter reach
  // than during growth also removes the narrow flaps a cut membrane leaves.
  for (int round = 0; round < kPruneRounds; ++round)
    if (!pruneUnsupportedOnce(kFinalReach, kFinalBoundaryReach, s))
      return;
}

bool
Trainer::pruneUnsupportedOnce(const Reach& reach, const Reach& boundary_reach, Statistics& s)
{
  std::vector<VertexId> unsupported;
  for (std::uint32_t i = 0; i < mesh_.vertexCapacity(); ++i) {
    const VertexId v(i);
    if (!mesh_.isDeleted(v) && !mesh_.isIsolated(v) &&
        isUnsupported(v, mesh_.isBoundary(v) ? boundary_reach : reach))
      unsupported.push_back(v);
  }
  if (unsupported.empty() || unsupported.size() * 2 > mesh_.numVertices())
    return false;
  std::vector<VertexId> ring;
  std::vector<VertexId> removed;
  for (const VertexId v : unsupported) {
    if (mesh_.isDeleted(v))
      continue;
    mesh_.forEachOutgoing(v, [&](HalfedgeId h) { ring.push_back(mesh_.toVertex(h)); });
    mesh_.deleteVertex(v, &removed);
  }
  cureBoundaries(mesh_, std::move(ring), params_, removed);
  forget(removed, s);
  return true;
}

void
Trainer::closeRemainingHoles(Statistics& s)
{
  // Holes opened late in growth had no time to close by coalescing: a few
  // sweeps close the small and the narrow ones (each refuses unsupported faces).
  for (int sweep = 0; sweep < kFinalCoalescingSweeps; ++sweep) {
    const std::uint64_t before = s.coalescings;
    coalesce(s);
    if (s.coalescings == before)
      break;
  }
  fillSampledHoles(s);
}

void
Trainer::fillSampledHoles(Statistics& s)
{
  // A small hole with samples inside is a defect: the sample nearest to the
  // hole's centre is much closer than the hole's radius. Over a real opening
  // (or around a tube's cross-section) it is about as far as the radius. The
  // smallest holes are filled regardless (kUnresolvedHoleEdges).
  boundary_dirty_ = true;
  coalesce(s);
  const std::vector<VertexId> boundary = boundary_;
  for (const VertexId v : boundary) {
    if (mesh_.isDeleted(v) || !mesh_.isBoundary(v) || mesh_.isIsolated(v))
      continue;
    std::vector<VertexId> loop;
    const HalfedgeId start = mesh_.halfedge(v);
    HalfedgeId h = start;
    do {
      loop.push_back(mesh_.toVertex(h));
      h = mesh_.next(h);
    } while (h != start && loop.size() <= kFinalHoleEdges);
    if (loop.size() > kFinalHoleEdges)
      continue;
    Vec3 centre = Vec3::Zero();
    for (const VertexId u : loop)
      centre += mesh_.position(u);
    centre /= static_cast<float>(loop.size());
    float radius = 0.0f;
    for (const VertexId u : loop)
      radius += (mesh_.position(u) - centre).norm();
    radius /= static_cast<float>(loop.size());
    // A hole no wider than the samples' spacing there is below the
    // sampling's resolution: the centre test cannot tell it from a gap.
    float d2 = 0.0f;
    const float spacing = local_spacing_[sample_index_.nearest(centre, d2) / kSpacingStride];
    if (loop.size() > kUnresolvedHoleEdges && d2 > std::max(0.25f * radius * radius, spacing * spacing))
      continue;
    const std::size_t faces =
        closeSmallHole(mesh_, v, kFinalHoleEdges, [](const Vec3&) { return true; }, true);
    s.coalescings += faces;
  }
  boundary_dirty_ = true;
  PCL_SGC_EXPENSIVE_VALIDATE(mesh_);
}

std::vector<std::uint32_t>
Trainer::componentLabels() const
{
  // Union-find over vertex slots, joined through faces; isolated and deleted
  // slots keep their own label.
  std::vector<std::uint32_t> parent(mesh_.vertexCapacity());
  for (std::uint32_t i = 0; i < parent.size(); ++i)
    parent[i] = i;
  const auto find = [&](std::uint32_t x) {
    while (parent[x] != x) {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  };
  for (std::uint32_t f = 0; f < mesh_.faceCapacity(); ++f) {
    if (mesh_.isDeleted(FaceId(f)))
      continue;
    const auto v = mesh_.faceVertices(FaceId(f));
    parent[find(v[1].idx)] = find(v[0].idx);
    parent[find(v[2].idx)] = find(v[0].idx);
  }
  for (std::uint32_t i = 0; i < parent.size(); ++i)
    parent[i] = find(i);
  return parent;
}

void
Trainer::removeShadowComponents(Statistics& s)
{
  // A small component that hugs a large one is a leftover of a cut-out
  // membrane (a bubble inside a tube, a second sheet over a surface), not a
  // separate part of the object: most of its vertices lie within two edge
  // lengths of the large components.
  const std::vector<std::uint32_t> label = componentLabels();
  std::vector<std::uint32_t> size(label.size(), 0);
  for (std::uint32_t i = 0; i < label.size(); ++i)
    if (!mesh_.isDeleted(VertexId(i)) && !mesh_.isIsolated(VertexId(i)))
      ++size[label[i]];
  const auto large = [&](std::uint32_t i) {
    return static_cast<double>(size[label[i]]) >=
           kShadowComponentShare * static_cast<double>(mesh_.numVertices());
  };
  std::vector<Vec3> anchors;
  bool any_small = false;
  for (std::uint32_t i = 0; i < label.size(); ++i) {
    if (mesh_.isDeleted(VertexId(i)) || mesh_.isIsolated(VertexId(i)))
      continue;
    if (large(i))
      anchors.push_back(mesh_.position(VertexId(i)));
    else
      any_small = true;
  }
  if (!any_small || anchors.empty())
    return;
  SampleIndex index;
  index.build(anchors);
  const float reach = kShadowEdges * mean_edge_length_;
  std::vector<std::uint32_t> hugging(label.size(), 0);
  for (std::uint32_t i = 0; i < label.size(); ++i)
    if (!mesh_.isDeleted(VertexId(i)) && !mesh_.isIsolated(VertexId(i)) && !large(i) &&
        index.nearestSquaredDistance(mesh_.position(VertexId(i))) <= reach * reach)
      ++hugging[label[i]];
  std::vector<VertexId> removed;
  for (std::uint32_t i = 0; i < label.size(); ++i) {
    const VertexId v(i);
    if (!mesh_.isDeleted(v) && !mesh_.isIsolated(v) && !large(i) &&
        2 * hugging[label[i]] >= size[label[i]])
      mesh_.deleteVertex(v, &removed);
  }
  if (!removed.empty())
    forget(removed, s);
}

void
Trainer::cure(std::vector<VertexId> candidates, Statistics& s)
{
  std::vector<VertexId> ring;
  for (const VertexId c : candidates)
    mesh_.forEachOutgoing(c, [&](HalfedgeId h) { ring.push_back(mesh_.toVertex(h)); });
  candidates.insert(candidates.end(), ring.begin(), ring.end());
  std::vector<VertexId> removed;
  cureBoundaries(mesh_, std::move(candidates), params_, removed);
  forget(removed, s);
}

void
Trainer::forget(const std::vector<VertexId>& removed, Statistics& s)
{
  for (const VertexId r : removed)
    if (counters_.contains(r))
      counters_.erase(r);
  s.cut_vertices += removed.size();
  boundary_dirty_ = boundary_dirty_ || !removed.empty();
  PCL_SGC_EXPENSIVE_VALIDATE(mesh_);
  // Curing can cascade through a small or badly shaped network until nothing
  // is left; training then starts again from a new tetrahedron.
  if (mesh_.numFaces() < 4) {
    restart();
    ++s.restarts;
  }
}

void
Trainer::restart()
{
  for (const VertexId v : liveVertices()) {
    mesh_.deleteVertex(v);
    if (counters_.contains(v))
      counters_.erase(v);
  }
  boundary_.clear();
  boundary_dirty_ = false;
  last_across_vertices_ = 0;
  initialize();
}

std::vector<VertexId>
Trainer::liveVertices() const
{
  std::vector<VertexId> live;
  for (std::uint32_t i = 0; i < mesh_.vertexCapacity(); ++i)
    if (!mesh_.isDeleted(VertexId(i)))
      live.push_back(VertexId(i));
  return live;
}

bool
Trainer::isCollapseGeometryOk(HalfedgeId h) const
{
  // Moving fromVertex(h) onto toVertex(h) must not flip any remaining face.
  const VertexId v0 = mesh_.fromVertex(h);
  const VertexId v1 = mesh_.toVertex(h);
  const Vec3& p0 = mesh_.position(v0);
  const Vec3& p1 = mesh_.position(v1);
  return mesh_.allFacesAt(v0, [&](VertexId a, VertexId b) {
    if (a == v1 || b == v1)
      return true;
    const Vec3& pa = mesh_.position(a);
    const Vec3& pb = mesh_.position(b);
    const Vec3 before = (pa - p0).cross(pb - p0);
    const Vec3 after = (pa - p1).cross(pb - p1);
    return before.dot(after) > 0.25f * before.norm() * after.norm();
  });
}

int
Trainer::collapseIrregularity(HalfedgeId h) const
{
  // Valence deviation from 6 at the vertices whose valence the collapse changes.
  const VertexId v0 = mesh_.fromVertex(h);
  const VertexId v1 = mesh_.toVertex(h);
  const int merged = static_cast<int>(mesh_.valence(v0) + mesh_.valence(v1)) - 4;
  int score = (merged - 6) * (merged - 6);
  const HalfedgeId o = NeuralMesh::opposite(h);
  for (const HalfedgeId side : {h, o}) {
    if (mesh_.isBoundary(side))
      continue;
    const int val = static_cast<int>(mesh_.valence(mesh_.toVertex(mesh_.next(side)))) - 1;
    score += (val - 6) * (val - 6);
  }
  return score;
}

bool
Trainer::collapseVertex(VertexId v, Statistics& s)
{
  HalfedgeId best;
  int best_score = 0;
  mesh_.forEachOutgoing(v, [&](HalfedgeId h) {
    if (!mesh_.isCollapseOk(h) || !isCollapseGeometryOk(h))
      return;
    const int score = collapseIrregularity(h);
    if (!best.valid() || score < best_score) {
      best = h;
      best_score = score;
    }
  });
  if (!best.valid())
    return false;
  const VertexId keep = mesh_.toVertex(best);
  counters_.erase(v);
  mesh_.collapse(best);
  if (mesh_.isBoundary(keep)) {
    boundary_.push_back(keep); // listed already unless v was the boundary vertex
    cure({keep}, s);           // a collapse along a boundary can leave a spike
  }
  if (!mesh_.isDeleted(keep))
    flipAround(keep, s);
  ++s.collapses;
  return true;
}

} // namespace sgc
} // namespace pcl
