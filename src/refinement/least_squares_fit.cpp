/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "refinement/least_squares_fit.h"

#include "learning/adaption.h"
#include "learning/winner_search.h"
#include "mesh/closest_point.h"
#include "util/parallel.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl {
namespace sgc {
namespace {

constexpr unsigned kFitSweepsPerRound = 4;   // Gauss-Seidel sweeps per assignment of the samples
constexpr float kFitMaxMove = 0.25f;         // largest normal move per round, in mean edge lengths
constexpr float kFitTangentialShare = 0.5f;  // share of the tangential least-squares step taken
constexpr float kFitMinFaceCosine = 0.5f;    // moves keep faces within 60 degrees of the normal
constexpr double kFitSamplesPerVertex = 3.0; // the fit uses at most this many samples per vertex
// The moves along the normal may differ between neighbours by about this
// share of an edge before the samples' noise pulls them together.
constexpr float kFitOffsetSpread = 0.02f;
constexpr std::size_t kFitVerticesPerRange = 2048; // vertices or feet per range on several threads

} // namespace

LeastSquaresFit::LeastSquaresFit(Network& net,
                                 SampleSet& samples,
                                 const std::vector<double>& fit_density,
                                 unsigned threads)
: net_(net), mesh_(net.mesh), samples_(samples), fit_density_(fit_density), threads_(threads)
{}

void
LeastSquaresFit::run(std::uint32_t rounds, const std::vector<char>& frozen)
{
  const std::size_t cap = mesh_.vertexCapacity();
  RoundState state;
  state.normals.assign(cap, Vec3::Zero());
  state.reach.assign(cap, 0.0f);
  // The stiffness per neighbour is (noise / (spread x edge))^2.
  state.stiffness.assign(cap, 0.0f);
  offset_.assign(cap, 0.0f);
  // Dense inputs are thinned to about kFitSamplesPerVertex samples per vertex.
  const double rate =
      std::min(1.0, kFitSamplesPerVertex * static_cast<double>(mesh_.numVertices()) /
                        static_cast<double>(samples_.size()));
  const float noise = samples_.noise();
  std::vector<Foot> feet;
  for (std::uint32_t round = 0; round < rounds; ++round) {
    prepareRound(state, noise);
    findFeet(rate, feet);
    const Incidence rows = incidence(feet, cap);
    state.moved.assign(cap, 0.0f);
    for (unsigned s = 0; s < kFitSweepsPerRound; ++s)
      sweep(feet, rows, frozen, state);
  }
}

void
LeastSquaresFit::prepareRound(RoundState& state, float noise)
{
  // The normals read the ring cache: stored first, it is only read here.
  net_.rings.refresh(mesh_);
  parallelRanges(mesh_.vertexCapacity(), kFitVerticesPerRange, threads_,
                 [&](std::size_t begin, std::size_t end) {
                   for (std::size_t i = begin; i < end; ++i) {
                     const VertexId v(static_cast<std::uint32_t>(i));
                     if (mesh_.isDeleted(v) || mesh_.isIsolated(v))
                       continue;
                     state.normals[i] = vertexNormal(net_, v).normalized();
                     const float edge = mesh_.meanEdgeLength(v);
                     state.reach[i] = kFitMaxMove * edge;
                     const float spread = kFitOffsetSpread * edge;
                     state.stiffness[i] = spread > 0.0f ? noise * noise / (spread * spread) : 0.0f;
                   }
                 });
}

std::vector<std::uint32_t>
LeastSquaresFit::fitSamples(double rate) const
{
  // Each block of samples gives that share of its samples, evenly along the
  // Morton curve, and where granularity adaption makes the mesh finer than
  // without, that many times more: each vertex keeps its samples (a fine
  // mesh fitted to a subset strays from the samples left out). Fractions of
  // a sample carry over to the next block.
  std::vector<std::uint32_t> taken_samples;
  double carry = 0.0;
  for (std::size_t b = 0; b < samples_.numBlocks(); ++b) {
    const std::size_t count = samples_.blockSamples(b);
    const double share =
        fit_density_.empty() ? rate : std::min(1.0, rate * std::max(1.0, fit_density_[b]));
    carry += share * static_cast<double>(count);
    const auto taken = std::min(count, static_cast<std::size_t>(carry));
    carry -= static_cast<double>(taken);
    for (std::size_t j = 0; j < taken; ++j)
      taken_samples.push_back(static_cast<std::uint32_t>(b * SampleSet::kBlock + j * count / taken));
  }
  return taken_samples;
}

void
LeastSquaresFit::findFeet(double rate, std::vector<Foot>& feet)
{
  const std::vector<std::uint32_t> taken = fitSamples(rate);
  std::vector<VertexId> winners;
  findWinners(net_, samples_, taken, threads_, winners);
  std::vector<Foot> found(taken.size());
  std::vector<char> ok(taken.size(), 0);
  parallelRanges(taken.size(), kFitVerticesPerRange, threads_, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k)
      ok[k] = findFoot(taken[k], winners[k], found[k]);
  });
  feet.clear();
  for (std::size_t k = 0; k < taken.size(); ++k)
    if (ok[k])
      feet.push_back(found[k]);
}

bool
LeastSquaresFit::findFoot(std::uint32_t sample_index, VertexId w, Foot& foot) const
{
  const Vec3& p = samples_[sample_index].position;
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

LeastSquaresFit::Incidence
LeastSquaresFit::incidence(const std::vector<Foot>& feet, std::size_t vertex_capacity)
{
  // Compressed rows: the feet (times 3, plus the corner) each vertex spans.
  Incidence rows;
  rows.offsets.assign(vertex_capacity + 1, 0);
  for (const Foot& f : feet)
    for (const VertexId v : f.corners)
      ++rows.offsets[v.idx + 1];
  for (std::size_t i = 0; i < vertex_capacity; ++i)
    rows.offsets[i + 1] += rows.offsets[i];
  rows.entries.resize(rows.offsets.back());
  std::vector<std::uint32_t> fill(rows.offsets.begin(), rows.offsets.end() - 1);
  for (std::uint32_t k = 0; k < feet.size(); ++k)
    for (std::uint32_t c = 0; c < 3; ++c)
      rows.entries[fill[feet[k].corners[c].idx]++] = 3 * k + c;
  return rows;
}

void
LeastSquaresFit::sweep(const std::vector<Foot>& feet,
                       const Incidence& rows,
                       const std::vector<char>& frozen,
                       RoundState& state)
{
  for (std::size_t i = 0; i + 1 < rows.offsets.size(); ++i) {
    if (i < frozen.size() && frozen[i])
      continue;
    Vec3 weighted = Vec3::Zero();
    float weight = 0.0f;
    for (std::uint32_t e = rows.offsets[i]; e < rows.offsets[i + 1]; ++e) {
      const Foot& f = feet[rows.entries[e] / 3];
      const float w = f.weights[static_cast<int>(rows.entries[e] % 3)];
      const Vec3 closest = f.weights.x() * mesh_.position(f.corners[0]) +
                           f.weights.y() * mesh_.position(f.corners[1]) +
                           f.weights.z() * mesh_.position(f.corners[2]);
      weighted += w * (samples_[f.sample].position - closest);
      weight += w * w;
    }
    if (!(weight > 0.0f))
      continue;
    const Vec3 step = weighted / weight; // the least-squares move of this vertex alone
    const Vec3& n = state.normals[i];
    const float reach = state.reach[i];
    // Along the normal, the round's total move stays within reach of where it
    // started; across, a share of the step, within reach: it slides vertices
    // towards samples whose closest point is on an edge (creases, rims).
    const VertexId v(static_cast<std::uint32_t>(i));
    const Move m = move(v, step, n, weight, state.stiffness[i]);
    const float along = std::clamp(state.moved[i] + m.along, -reach, reach) - state.moved[i];
    Vec3 across = m.across;
    const float across_length = across.norm();
    if (across_length > reach)
      across *= reach / across_length;
    const Vec3 p = mesh_.position(v);
    if (keepsFaceOrientation(v, p + along * n + across, n))
      mesh_.position(v) = p + along * n + across;
    else if (keepsFaceOrientation(v, p + along * n, n))
      mesh_.position(v) = p + along * n;
    else
      continue;
    state.moved[i] += along;
    offset_[i] += along;
  }
}

LeastSquaresFit::Move
LeastSquaresFit::move(VertexId v, const Vec3& step, const Vec3& n, float weight, float stiffness) const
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
    difference += offset_[v.idx] - offset_[mesh_.toVertex(h).idx];
    degree += 1.0f;
  });
  const float total = weight + stiffness * degree;
  return {(weight * normal_step - stiffness * difference) / total, (weight / total) * tangential};
}

bool
LeastSquaresFit::keepsFaceOrientation(VertexId v, const Vec3& target, const Vec3& normal) const
{
  // With v at target, every face of v stays within 60 degrees of v's normal:
  // the fit cannot fold faces over, not even bit by bit over many sweeps.
  return mesh_.allFacesAt(v, [&](VertexId a, VertexId b) {
    const Vec3 face = (mesh_.position(a) - target).cross(mesh_.position(b) - target);
    return face.dot(normal) > kFitMinFaceCosine * face.norm();
  });
}

} // namespace sgc
} // namespace pcl
