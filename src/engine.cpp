/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "util/huge_pages.h"
#include "util/morton.h"
#include "util/parallel.h"
#include "learning/trainer.h"

#include <pcl_sgc/engine.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <boost/sort/parallel_stable_sort/parallel_stable_sort.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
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

/** The largest valid Parameters::num_threads. */
constexpr unsigned kMaxThreads = 1024;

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

// Input points per parallel range of the set-up passes. The ranges do not
// depend on the thread count, and sums over them are added in range order,
// so the set-up is the same for any thread count.
constexpr std::size_t kPointsPerRange = std::size_t{1} << 16;

/** The input points that are finite and not far outliers, read through a
 * PointSource in parallel passes: the set-up works on them where it
 * worked on a copy in double precision (24 bytes a point). */
class InputPoints {
public:
  using Source = Engine::PointSource;

  InputPoints(std::size_t count, const Source& source, unsigned threads)
      : count_(count), source_(source), threads_(threads),
        ranges_((count + kPointsPerRange - 1) / kPointsPerRange)
  {}

  /** Counts the finite points per range; returns their number. */
  std::size_t
  countFinite()
  {
    finite_before_.assign(ranges_ + 1, 0);
    forRanges([&](std::size_t r, std::size_t begin, std::size_t end) {
      std::size_t n = 0;
      for (std::size_t i = begin; i < end; ++i)
        n += isFinite(source_(i)) ? 1 : 0;
      finite_before_[r + 1] = n;
    });
    for (std::size_t r = 0; r < ranges_; ++r)
      finite_before_[r + 1] += finite_before_[r];
    return finite_before_.back();
  }

  /** Every stride-th finite point's coordinates (in the order of the finite
   * points), per axis. Requires countFinite(). */
  std::array<std::vector<double>, 3>
  finiteSubsample(std::size_t stride) const
  {
    std::array<std::vector<double>, 3> values;
    const std::size_t taken = (finite_before_.back() + stride - 1) / stride;
    for (auto& v : values)
      v.resize(taken);
    forRanges([&](std::size_t r, std::size_t begin, std::size_t end) {
      std::size_t k = finite_before_[r];
      for (std::size_t i = begin; i < end; ++i) {
        const Eigen::Vector3d p = source_(i);
        if (!isFinite(p))
          continue;
        if (k % stride == 0)
          for (int a = 0; a < 3; ++a)
            values[a][k / stride] = p[a];
        ++k;
      }
    });
    return values;
  }

  /** From now on, a finite point farther than reach from the box [lo, hi] is
   * a far outlier and left out; returns how many there are and the farthest
   * (the first of the farthest, in input order), and takes the bounds of the
   * points kept. Requires countFinite(). */
  std::size_t
  excludeFarFrom(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double reach,
                 Eigen::Vector3d& farthest)
  {
    lo_ = lo;
    hi_ = hi;
    reach_ = reach;
    struct Part {
      std::size_t kept = 0;
      double farthest_distance = 0.0;
      Eigen::Vector3d farthest = Eigen::Vector3d::Zero();
      Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
      Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
    };
    std::vector<Part> parts(ranges_);
    forRanges([&](std::size_t r, std::size_t begin, std::size_t end) {
      Part& part = parts[r];
      for (std::size_t i = begin; i < end; ++i) {
        const Eigen::Vector3d p = source_(i);
        if (!isFinite(p))
          continue;
        const double d = outlierDistance(p);
        if (d > reach_) {
          if (d > part.farthest_distance) {
            part.farthest_distance = d;
            part.farthest = p;
          }
          continue;
        }
        ++part.kept;
        part.lo = part.lo.cwiseMin(p);
        part.hi = part.hi.cwiseMax(p);
      }
    });
    kept_before_.assign(ranges_ + 1, 0);
    double farthest_distance = 0.0;
    bounds_lo_ = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    bounds_hi_ = -bounds_lo_;
    for (std::size_t r = 0; r < ranges_; ++r) {
      const Part& part = parts[r];
      kept_before_[r + 1] = kept_before_[r] + part.kept;
      if (part.farthest_distance > farthest_distance) {
        farthest_distance = part.farthest_distance;
        farthest = part.farthest;
      }
      bounds_lo_ = bounds_lo_.cwiseMin(part.lo);
      bounds_hi_ = bounds_hi_.cwiseMax(part.hi);
    }
    return finite_before_.back() - kept_before_.back();
  }

  /** Number of points kept. Requires excludeFarFrom(). */
  std::size_t
  size() const
  {
    return kept_before_.back();
  }
  const Eigen::Vector3d&
  lo() const
  {
    return bounds_lo_;
  }
  const Eigen::Vector3d&
  hi() const
  {
    return bounds_hi_;
  }

  /** job(k, p) for every kept point p, k its rank among them; ranges of
   * points run in parallel. */
  template <typename Job>
  void
  forEachKept(Job job) const
  {
    forRanges([&](std::size_t r, std::size_t begin, std::size_t end) {
      std::size_t k = kept_before_[r];
      for (std::size_t i = begin; i < end; ++i) {
        const Eigen::Vector3d p = source_(i);
        if (isKept(p))
          job(k++, p);
      }
    });
  }

  /** The sum of value(p) over the kept points: per range in input order, the
   * ranges' sums in range order. */
  template <typename T, typename Value>
  T
  sum(const T& zero, Value value) const
  {
    std::vector<T, Eigen::aligned_allocator<T>> parts(ranges_, zero);
    forRanges([&](std::size_t r, std::size_t begin, std::size_t end) {
      T part = zero;
      for (std::size_t i = begin; i < end; ++i) {
        const Eigen::Vector3d p = source_(i);
        if (isKept(p))
          part += value(p);
      }
      parts[r] = part;
    });
    T total = zero;
    for (const T& part : parts)
      total += part;
    return total;
  }

private:
  double
  outlierDistance(const Eigen::Vector3d& p) const
  {
    return (p - p.cwiseMax(lo_).cwiseMin(hi_)).norm();
  }
  bool
  isKept(const Eigen::Vector3d& p) const
  {
    return isFinite(p) && !(outlierDistance(p) > reach_);
  }
  template <typename Job>
  void
  forRanges(Job job) const
  {
    parallelFor(ranges_, threads_, [&](std::size_t r) {
      job(r, r * kPointsPerRange, std::min(count_, (r + 1) * kPointsPerRange));
    });
  }

  std::size_t count_;
  const Source& source_;
  unsigned threads_;
  std::size_t ranges_;
  std::vector<std::size_t> finite_before_; // finite points before each range
  std::vector<std::size_t> kept_before_;   // kept points before each range
  Eigen::Vector3d lo_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d hi_ = Eigen::Vector3d::Zero();
  double reach_ = std::numeric_limits<double>::infinity(); // no outliers
  Eigen::Vector3d bounds_lo_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d bounds_hi_ = Eigen::Vector3d::Zero();
};

/** Value at fraction q of values (reordered). */
double
quantile(std::vector<double>& values, double q)
{
  const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

/** Leaves the far outliers out of points (see Statistics::far_outliers); returns how many
 * and the farthest. The bounds that ignore the outermost 0.1 % per axis, taken on a
 * subsample of at most kQuantileSamples finite points evenly spaced in input order (so it
 * is deterministic and costs little memory on very large inputs), are not moved by a few
 * stray points, however far: the frame, the initial size and the spacing then follow the
 * bulk of the samples. */
std::size_t
excludeFarOutliers(InputPoints& points, Eigen::Vector3d& farthest)
{
  constexpr double kTail = 0.001;
  constexpr std::size_t kQuantileSamples = 1u << 20;
  const std::size_t finite = points.countFinite();
  const double none = std::numeric_limits<double>::infinity();
  if (finite < 8)
    return points.excludeFarFrom(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), none, farthest);
  std::array<std::vector<double>, 3> values = points.finiteSubsample(finite / kQuantileSamples + 1);
  Eigen::Vector3d lo, hi;
  for (int k = 0; k < 3; ++k) {
    lo[k] = quantile(values[k], kTail);
    hi[k] = quantile(values[k], 1.0 - kTail);
  }
  values = {};
  const double reach = (hi - lo).maxCoeff();
  return points.excludeFarFrom(lo, hi, reach > 0.0 ? reach : none, farthest);
}

/** Frame of the kept points; false when they span no volume, area or length. */
bool
computeFrame(const InputPoints& points, Frame& frame)
{
  if (points.size() == 0)
    return false;
  const double extent = (points.hi() - points.lo()).maxCoeff();
  if (!(extent > 0.0) || !std::isfinite(extent))
    return false;
  frame.center = 0.5 * (points.lo() + points.hi());
  frame.scale = 1.0 / extent;
  return true;
}

/** A sum of points and their number. */
struct Moment {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t count = 0;

  Moment&
  operator+=(const Moment& other)
  {
    sum += other.sum;
    count += other.count;
    return *this;
  }
};

/** Mean and principal axis (of largest variance) of the kept points selected by take
 * (in the frame); the principal variances, ascending, in variances. */
template <typename Take>
std::pair<Eigen::Vector3d, Eigen::Vector3d>
principalLine(const InputPoints& points, const Frame& frame, Take take, Eigen::Vector3d& variances)
{
  const Moment sum = points.sum(Moment(), [&](const Eigen::Vector3d& p) {
    return take(p) ? Moment{(p - frame.center) * frame.scale, 1} : Moment();
  });
  const Eigen::Vector3d mean = sum.sum / static_cast<double>(std::max<std::size_t>(sum.count, 1));
  const Eigen::Matrix3d covariance =
      points.sum(Eigen::Matrix3d(Eigen::Matrix3d::Zero()), [&](const Eigen::Vector3d& p) {
        if (!take(p))
          return Eigen::Matrix3d(Eigen::Matrix3d::Zero());
        const Eigen::Vector3d d = (p - frame.center) * frame.scale - mean;
        return Eigen::Matrix3d(d * d.transpose());
      });
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  variances = solver.eigenvalues();
  return {mean, solver.eigenvectors().col(2)};
}

/** True when the kept points lie on one line, to within what the float local frame
 * resolves: the second principal variance is below kCollinearVarianceRatio of the first.
 * Such points span no surface. */
bool
isCollinear(const InputPoints& points, const Frame& frame)
{
  constexpr double kCollinearVarianceRatio = 1e-12;
  Eigen::Vector3d variances;
  principalLine(points, frame, [](const Eigen::Vector3d&) { return true; }, variances);
  return variances[1] <= kCollinearVarianceRatio * variances[2];
}

/** Samples on one line, to within kLineTolerance of the frame: the line is fitted to all
 * samples, then again to the half nearest to it, so a few points off a line do not tilt it.
 * A line with a point or a few beside it spans no surface either (issue 22: such inputs
 * gave meshes of degenerate faces). */
std::size_t
samplesOnOneLine(const InputPoints& points, const Frame& frame)
{
  constexpr double kLineTolerance = 1e-6;
  using Line = std::pair<Eigen::Vector3d, Eigen::Vector3d>;
  const auto distance = [&](const Line& line, const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = (p - frame.center) * frame.scale - line.first;
    return (q - q.dot(line.second) * line.second).norm();
  };
  Eigen::Vector3d variances;
  const Line first = principalLine(points, frame, [](const Eigen::Vector3d&) { return true; }, variances);
  double median = 0.0;
  {
    std::vector<double> d(points.size());
    points.forEachKept([&](std::size_t k, const Eigen::Vector3d& p) { d[k] = distance(first, p); });
    const auto half = d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2);
    std::nth_element(d.begin(), half, d.end());
    median = *half;
  }
  const Line second = principalLine(
      points, frame, [&](const Eigen::Vector3d& p) { return distance(first, p) <= median; },
      variances);
  return points.sum(std::size_t{0}, [&](const Eigen::Vector3d& p) {
    return distance(second, p) <= kLineTolerance ? std::size_t{1} : std::size_t{0};
  });
}

/** Sorts samples along the Morton curve, whose codes their memories hold (ties keep
 * input order), on threads threads. boost::sort::parallel_stable_sort: stable, so the
 * order does not depend on the thread count, and it needs half the samples' memory
 * beside them where sorting (code, index) keys and gathering needed three times it. */
void
sortSpatially(std::vector<SampleSet::Sample>& samples, unsigned threads)
{
  boost::sort::parallel_stable_sort(
      samples.begin(), samples.end(),
      [](const SampleSet::Sample& a, const SampleSet::Sample& b) { return a.memory < b.memory; },
      resolveThreads(threads));
}

/** Distinct points among samples sorted along the Morton curve, whose codes their
 * memories hold: equal points have equal codes, so only runs of one code are compared. */
std::size_t
countDistinct(const std::vector<SampleSet::Sample>& sorted)
{
  std::size_t distinct = 0;
  std::vector<std::array<float, 3>> run;
  for (std::size_t i = 0; i < sorted.size();) {
    const std::uint64_t code = sorted[i].memory;
    run.clear();
    for (; i < sorted.size() && sorted[i].memory == code; ++i)
      run.push_back({sorted[i].position.x(), sorted[i].position.y(), sorted[i].position.z()});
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

/** The samples between setSamples() and run(): in floats, in the frame they were
 * converted in, in Morton order; and what the set-up found. */
struct PreparedSamples {
  std::vector<SampleSet::Sample> samples; ///< empty while the trainer holds them
  Frame own;                  ///< the frame of the samples themselves
  Frame converted;            ///< the frame samples are in
  std::size_t count = 0;      ///< valid samples (finite, not far outliers)
  std::size_t distinct = 0;   ///< of which distinct, in the frame converted
  std::size_t far_outliers = 0;
  Eigen::Vector3d farthest_outlier = Eigen::Vector3d::Zero();
  std::string error;          ///< why they cannot be trained on; empty = they can
};

namespace {

bool
sameFrame(const Frame& a, const Frame& b)
{
  return a.center == b.center && a.scale == b.scale;
}

/** The kept points of points in frame, Morton-sorted, their codes in their memories. */
std::vector<SampleSet::Sample>
toSamples(const InputPoints& points, const Frame& frame, unsigned threads)
{
  std::vector<SampleSet::Sample> samples;
  samples.reserve(points.size());
  adviseHugePages(samples.data(), samples.capacity() * sizeof(SampleSet::Sample));
  samples.resize(points.size());
  points.forEachKept([&](std::size_t k, const Eigen::Vector3d& p) {
    const Eigen::Vector3f local = frame.toLocal(p);
    samples[k] = {local, mortonCode(local)};
  });
  sortSpatially(samples, threads);
  return samples;
}

/** Moves samples from frame `from` to frame `to` and sorts them again. */
void
reframe(std::vector<SampleSet::Sample>& samples, const Frame& from, const Frame& to, unsigned threads)
{
  parallelRanges(samples.size(), kPointsPerRange, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      samples[i].position = to.toLocal(from.toInput(samples[i].position));
      samples[i].memory = mortonCode(samples[i].position);
    }
  });
  sortSpatially(samples, threads);
}

/** The set-up of count points read from source: validity checks, far outliers, frame
 * (converted: `frame`, else the points' own), samples. */
PreparedSamples
prepare(std::size_t count, const Engine::PointSource& source, const Frame* frame, unsigned threads)
{
  PreparedSamples prepared;
  InputPoints points(count, source, threads);
  prepared.far_outliers = excludeFarOutliers(points, prepared.farthest_outlier);
  prepared.count = points.size();
  if (points.size() < 4 || !computeFrame(points, prepared.own)) {
    prepared.error = "need at least 4 valid samples that are not all identical, got " +
                     std::to_string(points.size()) + " valid samples";
    return prepared;
  }
  if (isCollinear(points, prepared.own)) {
    prepared.error = "the " + std::to_string(points.size()) +
                     " valid samples lie on one line: they span no surface";
    return prepared;
  }
  // Refused: a line with fewer than 4 points beside it, or with under 1 % of the samples.
  const std::size_t on_line = samplesOnOneLine(points, prepared.own);
  const std::size_t off_line = points.size() - on_line;
  if ((off_line < 4 && on_line > off_line) || off_line < points.size() / 100) {
    prepared.error = std::to_string(on_line) + " of the " + std::to_string(points.size()) +
                     " valid samples lie on one line, and the other " +
                     std::to_string(off_line) + " are too few to span a surface";
    return prepared;
  }
  prepared.converted = frame != nullptr ? *frame : prepared.own;
  prepared.samples = toSamples(points, prepared.converted, threads);
  prepared.distinct = countDistinct(prepared.samples);
  return prepared;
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
  setSamples(samples.size(), [&samples](std::size_t i) { return samples[i]; });
}

void
Engine::setSamples(std::size_t count, const PointSource& point)
{
  samples_.reset(); // its memory is free for the new samples
  // Parameters are validated by run(): an invalid thread count gets the largest valid one.
  const unsigned threads = std::min(parameters_.num_threads, kMaxThreads);
  samples_ = std::make_unique<PreparedSamples>(prepare(count, point, frame_.get(), threads));
}

void
Engine::reset()
{
  if (trainer_ && samples_ && samples_->samples.empty())
    samples_->samples = trainer_->releaseSamples();
  trainer_.reset();
  frame_.reset();
}

void
Engine::clear()
{
  trainer_.reset();
  frame_.reset();
  samples_.reset();
}

void
Engine::handOverSamples()
{
  PreparedSamples& prepared = *samples_;
  if (prepared.samples.empty()) { // the trainer holds them: their memories are cleared
    trainer_->setSamples(trainer_->releaseSamples());
    return;
  }
  if (!sameFrame(prepared.converted, *frame_)) {
    reframe(prepared.samples, prepared.converted, *frame_, parameters_.num_threads);
    prepared.converted = *frame_;
    prepared.distinct = countDistinct(prepared.samples);
  }
  trainer_->setSamples(std::move(prepared.samples));
  prepared.samples = {};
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
  if (!samples_)
    setSamples(Points());
  statistics_.far_outliers = samples_->far_outliers;
  statistics_.farthest_outlier = samples_->farthest_outlier;
  if (!samples_->error.empty()) {
    error = samples_->error;
    return false;
  }
  if (!trainer_) {
    trainer_ = std::make_unique<Trainer>(parameters_, parameters_.seed);
    frame_ = std::make_unique<Frame>(samples_->own);
  }
  trainer_->setParameters(parameters_);
  trainer_->setViewpoint(frame_->toLocal(viewpoint_));
  trainer_->setUntangle(untangle_);
  trainer_->setOutputPlacement([frame = *frame_](const Eigen::Vector3f& p) { return frame.toInput(p); });
  handOverSamples();
  const std::size_t distinct = samples_->distinct;
  if (distinct < 4) {
    error = "need at least 4 distinct samples, got " + std::to_string(distinct);
    return false;
  }
  statistics_.requested_vertices = parameters_.target_vertices != 0
                                       ? parameters_.target_vertices
                                       : defaultVertexTarget(samples_->count);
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
  statistics_.samples = samples_->count;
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
