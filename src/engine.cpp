/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "util/morton.h"
#include "learning/trainer.h"

#include <pcl_sgc/engine.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace pcl {
namespace sgc {
/** Maps input coordinates to the training frame: centred on the bounding box
 * and scaled so its longest edge is 1. Computed in double, so georeferenced
 * coordinates keep their precision. */
struct Frame {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double scale = 1.0; // training units per input unit

  Eigen::Vector3f
  toLocal(const Eigen::Vector3d& p) const
  {
    return ((p - center) * scale).cast<float>();
  }
  Eigen::Vector3d
  toInput(const Eigen::Vector3f& p) const
  {
    return p.cast<double>() / scale + center;
  }
};

namespace {

/** A run expected to need more training steps than this is refused: 57 times the steps of
 * the paper's largest run at the defaults (320K vertices, 110 steps per vertex), or 18
 * million vertices at the defaults. Issue 22 measured 4e9 steps (4,000 vertices with 1e6
 * settling steps each) at about 12 minutes. */
constexpr double kMaxExpectedSteps = 2e9;

/** "4e+09" and the like, for messages. */
std::string
shortNumber(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", value);
  return text;
}

bool
isFinite(const Eigen::Vector3d& p)
{
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

/** Frame of the finite points; false when they span no volume, area or length. */
bool
computeFrame(const Points& points, Frame& frame)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& p : points) {
    if (!isFinite(p))
      continue;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double extent = (hi - lo).maxCoeff();
  if (!(extent > 0.0) || !std::isfinite(extent))
    return false;
  frame.center = 0.5 * (lo + hi);
  frame.scale = 1.0 / extent;
  return true;
}

/** True when the finite points lie on one line, to within what the float
 * local frame resolves: the second principal variance is below
 * kCollinearVarianceRatio of the first. Such points span no surface. */
bool
isCollinear(const Points& points, const Frame& frame)
{
  constexpr double kCollinearVarianceRatio = 1e-12;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  for (const auto& p : points)
    if (isFinite(p)) {
      mean += (p - frame.center) * frame.scale;
      ++n;
    }
  mean /= static_cast<double>(n);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points)
    if (isFinite(p)) {
      const Eigen::Vector3d d = (p - frame.center) * frame.scale - mean;
      covariance += d * d.transpose();
    }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d variances = solver.eigenvalues(); // ascending
  return variances[1] <= kCollinearVarianceRatio * variances[2];
}

/** Value at fraction q of a subsample of one coordinate of the points (at most
 * kQuantileSamples of them, evenly spaced in input order, so it is deterministic and
 * costs little memory on very large inputs). */
double
coordinateQuantile(const Points& points, int axis, double q)
{
  constexpr std::size_t kQuantileSamples = 1u << 20;
  const std::size_t stride = points.size() / kQuantileSamples + 1;
  std::vector<double> values;
  values.reserve(points.size() / stride + 1);
  for (std::size_t i = 0; i < points.size(); i += stride)
    values.push_back(points[i][axis]);
  const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

/** Removes the far outliers from points (see Statistics::far_outliers); returns how many
 * and the farthest. The bounds that ignore the outermost 0.1 % per axis are not moved by a
 * few stray points, however far: the frame, the initial size and the spacing then follow
 * the bulk of the samples. */
std::size_t
removeFarOutliers(Points& points, Eigen::Vector3d& farthest)
{
  constexpr double kTail = 0.001;
  if (points.size() < 8)
    return 0;
  Eigen::Vector3d lo, hi;
  for (int k = 0; k < 3; ++k) {
    lo[k] = coordinateQuantile(points, k, kTail);
    hi[k] = coordinateQuantile(points, k, 1.0 - kTail);
  }
  const double reach = (hi - lo).maxCoeff();
  if (!(reach > 0.0))
    return 0;
  double farthest_distance = 0.0;
  const auto is_far = [&](const Eigen::Vector3d& p) {
    const double d = (p - p.cwiseMax(lo).cwiseMin(hi)).norm();
    if (d > reach && d > farthest_distance) {
      farthest_distance = d;
      farthest = p;
    }
    return d > reach;
  };
  const auto end = std::remove_if(points.begin(), points.end(), is_far);
  const auto removed = static_cast<std::size_t>(points.end() - end);
  points.erase(end, points.end());
  return removed;
}

/** Distinct points among local-frame samples sorted along the Morton curve: equal points
 * have equal codes, so only runs of one code are compared. */
std::size_t
countDistinct(const std::vector<Eigen::Vector3f>& sorted)
{
  std::size_t distinct = 0;
  std::vector<std::array<float, 3>> run;
  for (std::size_t i = 0; i < sorted.size();) {
    const std::uint64_t code = mortonCode(sorted[i]);
    run.clear();
    for (; i < sorted.size() && mortonCode(sorted[i]) == code; ++i)
      run.push_back({sorted[i].x(), sorted[i].y(), sorted[i].z()});
    std::sort(run.begin(), run.end());
    distinct += static_cast<std::size_t>(std::unique(run.begin(), run.end()) - run.begin());
  }
  return distinct;
}

/** Training steps a run to target vertices needs, about: growth costs steps_per_split per
 * vertex, settling settle_steps_per_vertex. */
double
expectedSteps(const Parameters& p, std::size_t target)
{
  return static_cast<double>(target) *
         (static_cast<double>(p.steps_per_split) + p.settle_steps_per_vertex);
}

/** Principal axis and mean of the points selected by take (in the frame). */
template <typename Take>
std::pair<Eigen::Vector3d, Eigen::Vector3d>
principalLine(const Points& points, const Frame& frame, Take take)
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (take(i)) {
      mean += (points[i] - frame.center) * frame.scale;
      ++n;
    }
  mean /= static_cast<double>(std::max<std::size_t>(n, 1));
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i)
    if (take(i)) {
      const Eigen::Vector3d d = (points[i] - frame.center) * frame.scale - mean;
      covariance += d * d.transpose();
    }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  return {mean, solver.eigenvectors().col(2)};
}

/** Samples on one line, to within kLineTolerance of the frame: the line is fitted to all
 * samples, then again to the half nearest to it, so a few points off a line do not tilt it.
 * A line with a point or a few beside it spans no surface either (issue 22: such inputs
 * gave meshes of degenerate faces). */
std::size_t
samplesOnOneLine(const Points& points, const Frame& frame)
{
  constexpr double kLineTolerance = 1e-6;
  const auto distances = [&](const std::pair<Eigen::Vector3d, Eigen::Vector3d>& line) {
    std::vector<double> d(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3d q = (points[i] - frame.center) * frame.scale - line.first;
      d[i] = (q - q.dot(line.second) * line.second).norm();
    }
    return d;
  };
  std::vector<double> d = distances(principalLine(points, frame, [](std::size_t) { return true; }));
  std::vector<double> sorted = d;
  const auto half = static_cast<std::ptrdiff_t>(sorted.size() / 2);
  std::nth_element(sorted.begin(), sorted.begin() + half, sorted.end());
  const double median = sorted[static_cast<std::size_t>(half)];
  d = distances(principalLine(points, frame, [&](std::size_t i) { return d[i] <= median; }));
  return static_cast<std::size_t>(
      std::count_if(d.begin(), d.end(), [](double x) { return x <= kLineTolerance; }));
}

/** Sorts local-frame samples along the Morton curve (ties keep input order). */
void
sortSpatially(std::vector<Eigen::Vector3f>& samples)
{
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys(samples.size());
  for (std::uint32_t i = 0; i < samples.size(); ++i)
    keys[i] = {mortonCode(samples[i]), i};
  std::sort(keys.begin(), keys.end());
  std::vector<Eigen::Vector3f> sorted(samples.size());
  for (std::size_t i = 0; i < keys.size(); ++i)
    sorted[i] = samples[keys[i].second];
  samples.swap(sorted);
}

void
exportMesh(const NeuralMesh& mesh, const Frame& frame, bool keep_orientation, TriangleMesh& out)
{
  const std::vector<std::uint32_t> index = mesh.compactVertexIndex();
  out = TriangleMesh();
  std::vector<Eigen::Vector3d> normals;
  for (std::uint32_t i = 0; i < index.size(); ++i) {
    if (index[i] == VertexId::kInvalid)
      continue;
    out.vertices.push_back(frame.toInput(mesh.position(VertexId(i))));
  }
  out.normals.assign(out.vertices.size(), Eigen::Vector3d::Zero());
  double volume = 0.0;
  for (std::uint32_t f = 0; f < mesh.faceCapacity(); ++f) {
    if (mesh.isDeleted(FaceId(f)))
      continue;
    const auto v = mesh.faceVertices(FaceId(f));
    const Triangle t{index[v[0].idx], index[v[1].idx], index[v[2].idx]};
    out.triangles.push_back(t);
    const Eigen::Vector3d n = mesh.faceNormal(FaceId(f)).cast<double>();
    for (const std::uint32_t k : t)
      out.normals[k] += n;
    volume += mesh.position(v[0]).cast<double>().dot(n);
  }
  // Growth from an outward tetrahedron keeps the orientation outward; a mesh
  // that turned inside out anyway (negative volume) is flipped back. A sheet
  // keeps the side its seed faced.
  const double sign = volume < 0.0 && !keep_orientation ? -1.0 : 1.0;
  if (sign < 0.0)
    for (Triangle& t : out.triangles)
      std::swap(t[1], t[2]);
  for (auto& n : out.normals) {
    const double len = n.norm();
    n = len > 0.0 ? Eigen::Vector3d(sign * n / len) : Eigen::Vector3d::UnitZ();
  }
}

} // namespace

Engine::Engine() = default;
Engine::~Engine() = default;
Engine::Engine(Engine&&) noexcept = default;
Engine&
Engine::operator=(Engine&&) noexcept = default;

void
Engine::setProgressCallback(ProgressCallback callback, std::uint64_t interval)
{
  callback_ = std::move(callback);
  callback_interval_ = std::max<std::uint64_t>(interval, 1);
}

void
Engine::setSamples(const Points& samples)
{
  samples_.clear();
  samples_.reserve(samples.size());
  for (const auto& p : samples)
    if (isFinite(p))
      samples_.push_back(p);
}

void
Engine::reset()
{
  trainer_.reset();
  frame_.reset();
}

std::size_t
defaultVertexTarget(std::size_t n)
{
  const double a = 0.8 * static_cast<double>(n);
  const double b = std::max(30000.0, 0.1 * static_cast<double>(n));
  return static_cast<std::size_t>(std::max(4.0, std::min(a, b)));
}

bool
Engine::run(TriangleMesh& out, std::string& error)
{
  const auto t0 = std::chrono::steady_clock::now();
  out = TriangleMesh();
  statistics_ = Statistics();
  error = parameters_.validate();
  if (!error.empty())
    return false;
  statistics_.far_outliers = removeFarOutliers(samples_, statistics_.farthest_outlier);
  Frame frame;
  if (samples_.size() < 4 || !computeFrame(samples_, frame)) {
    error = "need at least 4 valid samples that are not all identical, got " +
            std::to_string(samples_.size()) + " valid samples";
    return false;
  }
  if (isCollinear(samples_, frame)) {
    error = "the " + std::to_string(samples_.size()) +
            " valid samples lie on one line: they span no surface";
    return false;
  }
  // Refused: a line with fewer than 4 points beside it, or with under 1 % of the samples.
  const std::size_t on_line = samplesOnOneLine(samples_, frame);
  const std::size_t off_line = samples_.size() - on_line;
  if ((off_line < 4 && on_line > off_line) || off_line < samples_.size() / 100) {
    error = std::to_string(on_line) + " of the " + std::to_string(samples_.size()) +
            " valid samples lie on one line, and the other " + std::to_string(off_line) +
            " are too few to span a surface";
    return false;
  }
  if (!trainer_) {
    trainer_ = std::make_unique<Trainer>(parameters_, parameters_.seed);
    frame_ = std::make_unique<Frame>(frame);
  }
  trainer_->setParameters(parameters_);
  trainer_->setViewpoint(frame_->toLocal(viewpoint_));
  trainer_->setUntangle(untangle_);
  trainer_->setOutputPlacement([frame = *frame_](const Eigen::Vector3f& p) { return frame.toInput(p); });
  std::vector<Eigen::Vector3f> local;
  local.reserve(samples_.size());
  for (const auto& p : samples_)
    local.push_back(frame_->toLocal(p));
  sortSpatially(local);
  const std::size_t distinct = countDistinct(local);
  if (distinct < 4) {
    error = "need at least 4 distinct samples, got " + std::to_string(distinct);
    return false;
  }
  statistics_.requested_vertices = parameters_.target_vertices != 0
                                       ? parameters_.target_vertices
                                       : defaultVertexTarget(samples_.size());
  // More vertices than distinct samples have nothing to learn from: they pile up into
  // degenerate, self-intersecting faces.
  const std::size_t target = std::min(statistics_.requested_vertices, distinct);
  statistics_.target_vertices = target;
  if (expectedSteps(parameters_, target) > kMaxExpectedSteps) {
    error = "the run would need about " + shortNumber(expectedSteps(parameters_, target)) +
            " training steps (vertices x (steps_per_split + settle_steps_per_vertex)), more than "
            "the limit of " +
            shortNumber(kMaxExpectedSteps) +
            "; lower the vertex target, steps_per_split or settle_steps_per_vertex";
    return false;
  }
  trainer_->setSamples(std::move(local));
  statistics_.samples = samples_.size();
  trainer_->train(target, callback_, callback_interval_, winner_check_interval_, statistics_);
  exportMesh(trainer_->mesh(), *frame_, trainer_->seededSheet(), out);
  statistics_.winner_error_rms /= frame_->scale;
  statistics_.vertices = out.vertices.size();
  statistics_.faces = out.triangles.size();
  statistics_.seconds_total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

} // namespace sgc
} // namespace pcl
