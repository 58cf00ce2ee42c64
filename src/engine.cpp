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
#include <chrono>
#include <cmath>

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

std::size_t
defaultTarget(std::size_t n)
{
  const double a = 0.8 * static_cast<double>(n);
  const double b = std::max(30000.0, 0.1 * static_cast<double>(n));
  return static_cast<std::size_t>(std::max(4.0, std::min(a, b)));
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

bool
Engine::run(TriangleMesh& out, std::string& error)
{
  const auto t0 = std::chrono::steady_clock::now();
  out = TriangleMesh();
  statistics_ = Statistics();
  error = parameters_.validate();
  if (!error.empty())
    return false;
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
  if (!trainer_) {
    trainer_ = std::make_unique<Trainer>(parameters_, parameters_.seed);
    frame_ = std::make_unique<Frame>(frame);
  }
  trainer_->setParameters(parameters_);
  trainer_->setViewpoint(frame_->toLocal(viewpoint_));
  std::vector<Eigen::Vector3f> local;
  local.reserve(samples_.size());
  for (const auto& p : samples_)
    local.push_back(frame_->toLocal(p));
  sortSpatially(local);
  trainer_->setSamples(std::move(local));

  const std::size_t target = parameters_.target_vertices != 0 ? parameters_.target_vertices
                                                               : defaultTarget(samples_.size());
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
