/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "learning/trainer.h"

#include "learning/adaption.h"
#include "learning/seeding.h"
#include "learning/vertex_split_collapse.h"
#include "learning/winner_search.h"
#include "mesh/delaunay_flips.h"
#include "refinement/least_squares_fit.h"
#include "refinement/sharp_features.h"
#include "topology/cleanup.h"
#include "topology/cut_out.h"
#include "topology/small_handles.h"
#include "topology/topology_learning.h"
#include "util/huge_pages.h"
#include "util/morton.h"

#include <pcl/console/print.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>

namespace pcl {
namespace sgc {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::uint64_t kTimingStride = 32; // one step in 32 is timed by phase
constexpr double kErrorMemory = 1e-4;       // weight of one step in the running error
constexpr std::size_t kMinVerticesForCutOut = 16; // a tiny network is never cut
constexpr std::size_t kTinyNetwork = 64; // below this, collapses never outnumber splits
constexpr double kUnsupportedCutShare = 0.1; // share of the target before support cut-outs
constexpr double kAcrossSweepGrowth = 1.2;   // growth factor between two across-samples sweeps
// Growth check: over every window of kStallWindowSplits splits the mesh must
// grow by kStallMinGrowth vertices per split, or topology learning is given up.
constexpr std::uint64_t kStallWindowSplits = 2000;
constexpr double kStallMinGrowth = 0.1;
constexpr std::size_t kStallSamplesPerVertex = 4; // (only while samples outnumber vertices 4:1)
constexpr unsigned kStallRestarts = 1; // fresh starts with topology learning before it is given up
constexpr std::uint64_t kCoalescingRounds = 4; // coalescing sweep at most every 4th collapse round
constexpr std::size_t kBoundaryPerRound = 16;  // and at most this many boundary vertices per round
constexpr std::uint64_t kSettleCoalescingChunks = 8;
constexpr std::uint64_t kGrowthBudget = 20; // growth steps allowed, in steps_per_split per target vertex
constexpr double kEqualizeGrowth = 1.1; // valence sweep each time the mesh grew by 10 %
constexpr double kReorderGrowth = 1.2;  // memory re-layout each time the mesh grew by 20 %

double
seconds(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

} // namespace

Trainer::Trainer(const Parameters& parameters, std::uint64_t seed) : params_(parameters), rng_(seed)
{
  net_.reseed = [this] { restart(); };
}

void
Trainer::setSamples(std::vector<Vec3> samples)
{
  setSamples(SampleSet::fromPositions(samples));
}

void
Trainer::setSamples(std::vector<SampleSet::Sample> samples)
{
  next_sample_ = 0;
  sample_after_next_ = 0;
  stall_restarts_ = 0;
  granularity_.clear();
  samples_.assign(std::move(samples));
}

void
Trainer::initialize()
{
  seeded_sheet_ = seedNetwork(net_, samples_, params_, viewpoint_);
}

void
Trainer::train(std::size_t target_vertices,
               const ProgressCallback& callback,
               std::uint64_t callback_interval,
               std::uint64_t winner_check_interval,
               Statistics& stats)
{
  PCL_SGC_ASSERT(!samples_.empty());
  samples_.index(params_.num_threads);
  if (net_.mesh.numVertices() == 0) {
    net_.mesh.reserve(target_vertices, adviseHugePages);
    initialize();
  }
  if (params_.topology_learning) {
    // A coarse mesh spans concavities it will later fit: it is not cut for
    // lack of support before it has a tenth of its vertices.
    unsupported_cut_vertices_ = static_cast<std::size_t>(
        kUnsupportedCutShare * static_cast<double>(target_vertices));
  }
  const auto t0 = Clock::now();
  granularity_.prepare(samples_, params_, target_vertices);
  stats.seconds_granularity += seconds(t0, Clock::now());
  check_interval_ = winner_check_interval;
  callback_interval_ = std::max<std::uint64_t>(callback_interval, 1);
  next_callback_ = steps_ + callback_interval_;
  cancelled_ = false;
  const std::uint64_t steps_before = steps_;
  if (grow(target_vertices, callback, stats) && settle(target_vertices, callback, stats)) {
    if (params_.topology_learning) {
      pruneUnsupported(net_, samples_, params_, stats);
      removeSmallHandles(net_, SmallHandleOptions(), stats);
      closeRemainingHoles(net_, samples_, stats);
      removeShadowComponents(net_, stats);
      removeClosedFragments(net_, stats);
    }
    refine(stats);
  }
  if (untangle_)
    untangleMesh(stats);
  stats.steps += steps_ - steps_before;
  stats.sheet_seed = seeded_sheet_;
  stats.cancelled = cancelled_;
  stats.index_rebuilds = net_.index.rebuilds();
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
  p.vertices = net_.mesh.numVertices();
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
  std::size_t window_vertices = net_.mesh.numVertices();
  while (net_.mesh.numVertices() < target) {
    if (steps_ > budget) {
      s.growth_stalled = true;
      break;
    }
    for (std::uint32_t i = 0; i < params_.steps_per_split; ++i)
      step(eps_w, eps_n, s);
    splitBest(net_, s);
    if (++window_splits == kStallWindowSplits) {
      if (isStalled(window_vertices))
        reactToStall(s);
      window_splits = 0;
      window_vertices = net_.mesh.numVertices();
    }
    if (++splits_since_collapse >= params_.splits_per_collapse) {
      splits_since_collapse = 0;
      collapseWorst(s);
    }
    if (static_cast<double>(net_.mesh.numVertices()) >
        kEqualizeGrowth * static_cast<double>(last_equalize_vertices_)) {
      if (params_.topology_learning && net_.mesh.numVertices() >= unsupported_cut_vertices_ &&
          static_cast<double>(net_.mesh.numVertices()) >
              kAcrossSweepGrowth * static_cast<double>(last_across_vertices_))
      {
        last_across_vertices_ = net_.mesh.numVertices();
        cutOutAcrossSamples(net_, samples_, params_,
                            [this](VertexId v) { return vertexNormal(net_, v); }, s);
      }
      equalizeValences(s);
    }
    if (static_cast<double>(net_.mesh.numVertices()) >
        kReorderGrowth * static_cast<double>(last_reorder_vertices_))
      reorderForLocality();
    if (params_.target_error > 0.0 && std::sqrt(error_ms_) < params_.target_error &&
        net_.mesh.numVertices() > 100)
      break;
    const double done = static_cast<double>(net_.mesh.numVertices()) / static_cast<double>(target);
    if (!report(cb, target, false, done * (1.0 - settle_share)))
      return false;
  }
  return true;
}

bool
Trainer::isStalled(std::size_t window_start_vertices) const
{
  // Cut-outs and collapses undoing most of the window's splits.
  const double grown = static_cast<double>(net_.mesh.numVertices()) -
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
  if (params_.topology_learning && net_.mesh.numVertices() * kStallSamplesPerVertex < samples_.size()) {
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
      params_.settle_steps_per_vertex * static_cast<double>(net_.mesh.numVertices()));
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
      coalesceNetwork(net_, samples_, s);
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
      granularity_.empty() ? rng_.index(static_cast<std::uint32_t>(samples_.size()))
                           : granularity_.draw(samples_, rng_);
  detail::prefetch(&samples_[sample_after_next_]);
  prefetchRemembered(net_, samples_[next_sample_].memory);
  const Vec3 sample = samples_[si].position;
  const VertexId w = findWinner(net_, samples_, sample, si);
  net_.counters.prefetch(w);
  if (timed)
    t1 = Clock::now();
  if (check_interval_ != 0 && steps_ % check_interval_ == 0)
    checkWinner(net_, w, sample, s);
  const float d2 = (net_.mesh.position(w) - sample).squaredNorm();
  error_ms_ += kErrorMemory * (d2 - error_ms_);
  adapt(net_, w, sample, eps_winner, eps_neighbour);
  if (timed)
    t2 = Clock::now();
  const double n = static_cast<double>(net_.mesh.numVertices());
  net_.counters.decayAll(1.0 - 1.0 / (params_.counter_memory * n));
  net_.counters.add(w, params_.equalize_density ? samples_.areaWeights()[si / SampleSet::kBlock] : 1.0);
  samples_[si].memory = net_.memoryKey(w);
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

void
Trainer::refine(Statistics& s)
{
  // Vertices put onto sharp features stay there during the fit.
  std::vector<char> on_feature;
  std::vector<VertexId> features;
  if (params_.sharp_features) {
    const auto t0 = Clock::now();
    features = sharpenFeatures(net_, samples_, params_, s, {});
    s.seconds_features += seconds(t0, Clock::now());
    on_feature.assign(net_.mesh.vertexCapacity(), 0);
    for (const VertexId v : features)
      on_feature[v.idx] = 1;
  }
  const auto t1 = Clock::now();
  LeastSquaresFit fit(net_, samples_, granularity_.fitDensity(), params_.num_threads);
  fit.run(params_.fit_iterations, on_feature);
  const auto t2 = Clock::now();
  s.seconds_fit += seconds(t1, t2);
  s.flips += restoreDelaunay(net_.mesh, on_feature);
  // The fit settles the faces next to the features: they may show more.
  if (!features.empty()) {
    const auto t3 = Clock::now();
    sharpenFeatures(net_, samples_, params_, s, features);
    s.seconds_features += seconds(t3, Clock::now());
  }
}

void
Trainer::untangleMesh(Statistics& s)
{
  const auto t0 = Clock::now();
  std::vector<VertexId> removed;
  UntangleOptions options;
  options.threads = params_.num_threads;
  const UntangleReport report = untangle(net_.mesh, options, output_placement_, removed);
  s.untangled_pairs += report.pairs_before;
  s.self_intersecting_pairs = report.pairs_after;
  s.untangle_deleted_faces += report.deleted_faces;
  if (!removed.empty())
    net_.forget(removed, s);
  const double spent = seconds(t0, Clock::now());
  s.seconds_untangle += spent;
  if (report.pairs_before != 0)
    PCL_DEBUG("[pcl::sgc::untangle] %zu self-intersecting face pairs: %zu vertex moves pushing "
              "faces apart, %zu vertices relaxed, %zu faces deleted, %zu holes so opened closed "
              "again, in %.2f s\n",
              report.pairs_before, report.pushed_vertices, report.relaxed_vertices,
              report.deleted_faces, report.refilled_holes, spent);
}

void
Trainer::flipAround(VertexId v, Statistics& s)
{
  s.flips += sgc::flipAround(net_.mesh, v);
}

void
Trainer::equalizeValences(Statistics& s)
{
  s.flips += sgc::equalizeValences(net_.mesh, net_.mean_edge_length);
  last_equalize_vertices_ = net_.mesh.numVertices();
}

void
Trainer::reorderForLocality()
{
  std::vector<std::pair<std::uint64_t, VertexId>> keys;
  keys.reserve(net_.mesh.numVertices());
  for (std::uint32_t i = 0; i < net_.mesh.vertexCapacity(); ++i) {
    const VertexId v(i);
    if (!net_.mesh.isDeleted(v) && !net_.mesh.isIsolated(v))
      keys.emplace_back(mortonCode(net_.mesh.position(v)), v);
  }
  std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : a.second.idx < b.second.idx;
  });
  std::vector<VertexId> order(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i)
    order[i] = keys[i].second;

  for (SampleSet::Sample& s : samples_.samples()) // decode memories while the old ids are valid
    s.memory = net_.isRemembered(s.memory) ? (s.memory & 0xffffffffu) : ~std::uint64_t{0};
  // compact() renumbers the counters, the generations (to 0) and the ring cache.
  const std::vector<std::uint32_t> new_id = net_.mesh.compact(order);
  for (SampleSet::Sample& s : samples_.samples()) {
    if (s.memory == ~std::uint64_t{0})
      continue;
    const std::uint32_t v = new_id[s.memory];
    s.memory = v == VertexId::kInvalid ? ~std::uint64_t{0} : v;
  }
  net_.boundary_dirty = true;
  net_.index.rebuild(net_.mesh);
  last_reorder_vertices_ = net_.mesh.numVertices();
}

void
Trainer::collapseWorst(Statistics& s)
{
  const auto t0 = Clock::now();
  const double threshold = params_.min_resource * net_.counters.mean();
  // After a stall, at most half as many collapses as splits per round: where
  // most vertices starve collapses would otherwise undo every split.
  // A tiny network, fewer collapses than splits: a coarse closed network
  // over a thin ring starves where it spans the hole, and its collapses
  // would undo every split until the stall guard gave topology learning up.
  const std::uint32_t max_collapses =
      cap_collapses_ ? std::max(1u, params_.splits_per_collapse / 2)
      : net_.mesh.numVertices() < kTinyNetwork ? params_.splits_per_collapse - 1
                                               : 2 * params_.splits_per_collapse;
  std::uint32_t collapses = 0;
  for (std::uint32_t i = 0; i < 2 * params_.splits_per_collapse && net_.mesh.numVertices() > 4; ++i) {
    const VertexId v = net_.counters.worst();
    if (net_.counters.value(v) >= threshold)
      break;
    if (params_.topology_learning && net_.mesh.numVertices() > kMinVerticesForCutOut &&
        (isDegenerateRegion(net_.mesh, v, params_) ||
         (net_.mesh.numVertices() >= unsupported_cut_vertices_ && isUnsupported(net_, samples_, v, kGrowthReach))))
      cutOut(net_, v, params_, s);
    else if (collapses == max_collapses)
      break;
    else if (collapseVertex(net_, v, params_, s))
      ++collapses;
    else
      net_.counters.set(v, net_.counters.mean());
  }
  // The sweep costs about one test per boundary vertex: long boundaries (real
  // openings) are swept less often, so the cost per step stays bounded.
  const std::uint64_t interval =
      std::max<std::uint64_t>(kCoalescingRounds, net_.boundary.size() / kBoundaryPerRound);
  if (params_.topology_learning && ++collapse_rounds_ % interval == 0)
    coalesceNetwork(net_, samples_, s);
  s.seconds_collapse += seconds(t0, Clock::now());
}


void
Trainer::restart()
{
  // The counters go in slot order before the mesh: deleting a vertex
  // removes the neighbours it leaves isolated at once, and the counters'
  // running total rounds by the order of the erasures.
  const std::vector<VertexId> live = net_.liveVertices();
  for (const VertexId v : live)
    if (net_.counters.contains(v))
      net_.counters.erase(v);
  for (const VertexId v : live)
    net_.mesh.deleteVertex(v);
  net_.boundary.clear();
  net_.boundary_dirty = false;
  last_across_vertices_ = 0;
  initialize();
}

} // namespace sgc
} // namespace pcl
