/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "camera_model.h"
#include "depth_field.h"
#include "depth_fit.h"
#include "depth_regions.h"
#include "image_mesh.h"
#include "util/parallel.h"
#include "util/random.h"

#include <pcl_sgc/depth_image.h>
#include <pcl_sgc/self_intersections.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

namespace pcl {
namespace sgc {

namespace {

/** Neighbouring pixels more than this many noise sigmas apart in inverse
 * depth, and seen within kEdgeOnDegrees of edge-on, lie on two surfaces. */
constexpr double kJumpSigmas = 6.0;
constexpr double kEdgeOnDegrees = 15.0;
/** A fit window grows while its RMS residual stays within kFitSigmas sigmas
 * and its fitted depth moves by at most kGrowSigmas sigmas. */
constexpr double kFitSigmas = 3.0;
constexpr double kGrowSigmas = 2.0;
/** Pieces holding fewer pixels than this many vertices' worth, or than this
 * many independent depth errors (correlation areas), are dropped. */
constexpr double kMinVerticesPerRegion = 24.0;
/** Strength of the smoothing of the fitted depths, in vertices' worth of
 * independent pixels (a correlation area of the frame's noise counts as one). */
constexpr double kPriorVertices = 16.0;
/** Pixels the network trains on per vertex. */
constexpr double kSamplesPerVertex = 4.0;

/** One piece of surface meshed over the image. */
struct RegionMesh {
  TriangleMesh mesh; ///< vertices in the cloud's frame
  Statistics statistics;
  std::size_t dropped_faces = 0;
  std::string error;
  bool ok = false;
};

/** The pixels of one region as samples (u, v, 0): the network is trained in
 * the image. At most kSamplesPerVertex per vertex are kept (a seeded random
 * choice): the network only needs their spread, the depths are fitted to
 * all pixels afterwards. */
Points
regionSamples(const depth::DepthField& field, const depth::Regions& regions, std::int32_t region,
              std::size_t target, std::uint64_t seed)
{
  const double keep = std::min(1.0, kSamplesPerVertex * double(target) / double(regions.pixels[region]));
  Random random(seed);
  Points samples;
  samples.reserve(static_cast<std::size_t>(keep * double(regions.pixels[region])) + 16);
  for (std::uint32_t v = 0; v < field.height; ++v)
    for (std::uint32_t u = 0; u < field.width; ++u)
      if (regions.label[field.index(u, v)] == region && random.uniform() < keep)
        samples.emplace_back(u, v, 0.0);
  return samples;
}

Parameters
imageParameters(const Parameters& user, std::size_t target, std::int32_t region)
{
  Parameters p = user;
  p.target_vertices = static_cast<std::uint32_t>(std::max<std::size_t>(4, target));
  p.initial_surface = InitialSurface::sheet;
  p.equalize_density = false; // the pixel grid is uniform: one vertex per so many pixels
  p.granularity_adaption = false;
  p.sharp_features = false;
  p.target_error = 0.0;
  // A flat domain settles in fewer steps: the same results from 15 % of them
  // (docs/algorithm.md, "Depth images").
  p.steps_per_split = std::max<std::uint32_t>(1, user.steps_per_split * 15 / 100);
  // The pixels lie in the network's plane: the fit to them has nothing to do
  // (the depths are fitted by DepthFitter).
  p.fit_iterations = 0;
  p.seed = user.seed + static_cast<std::uint64_t>(region);
  p.num_threads = 1; // the regions already share out the cores
  return p;
}

/** Fits the inverse depth of the image mesh's vertices (all, or those
 * flagged): it becomes their third coordinate, 0 where no fit was found. */
std::vector<double>
fitDepths(const depth::DepthFitter& fitter, double r0, TriangleMesh& image_mesh,
          const std::vector<char>& only = {})
{
  std::vector<double> pixels(image_mesh.vertices.size(), 0.0);
  for (std::size_t i = 0; i < image_mesh.vertices.size(); ++i)
    if (only.empty() || (i < only.size() && only[i])) {
      Eigen::Vector3d& q = image_mesh.vertices[i];
      q.z() = fitter.fit(q.x(), q.y(), r0, &pixels[i]);
    }
  return pixels;
}

/** The cloud point of an image mesh vertex (u, v, w). */
Eigen::Vector3d
liftVertex(const depth::CameraModel& camera, const Eigen::Vector3d& q)
{
  return camera.pointAt(q.x(), q.y(), 1.0 / q.z());
}

/** Whether the lifted face turns its front (right-hand rule) to the sensor. */
bool
facesSensor(const depth::CameraModel& camera, const TriangleMesh& image_mesh, const Triangle& t)
{
  const Eigen::Vector3d a = liftVertex(camera, image_mesh.vertices[t[0]]);
  const Eigen::Vector3d n = (liftVertex(camera, image_mesh.vertices[t[1]]) - a)
                                .cross(liftVertex(camera, image_mesh.vertices[t[2]]) - a);
  return n.dot(camera.origin - a) > 0;
}

/** Orients the faces of the image mesh to face the sensor (the lift keeps or
 * reverses every face's turning sense alike, so the majority decides) and
 * removes those with an unfitted corner or turned away (folded). \return the
 * faces removed. */
std::size_t
orientAndDropFolds(const depth::CameraModel& camera, TriangleMesh& image_mesh)
{
  const std::size_t before = image_mesh.triangles.size();
  auto& faces = image_mesh.triangles;
  faces.erase(std::remove_if(faces.begin(), faces.end(),
                             [&](const Triangle& t) {
                               return !(image_mesh.vertices[t[0]].z() > 0 && image_mesh.vertices[t[1]].z() > 0 &&
                                        image_mesh.vertices[t[2]].z() > 0);
                             }),
              faces.end());
  std::size_t facing = 0;
  for (const Triangle& t : faces)
    facing += facesSensor(camera, image_mesh, t) ? 1 : 0;
  if (2 * facing < faces.size())
    for (Triangle& t : faces)
      std::swap(t[1], t[2]);
  faces.erase(std::remove_if(faces.begin(), faces.end(),
                             [&](const Triangle& t) { return !facesSensor(camera, image_mesh, t); }),
              faces.end());
  return before - faces.size();
}

/** What every region's fit shares: the frame's noise and the jump rule. */
struct FitSettings {
  double noise = 0;       ///< noise coefficient of w
  double correlation = 1; ///< pixels per independent depth error
  depth::JumpRule rule;
  double r0 = 1; ///< smallest fit window half-width, pixels
};

/** One region: train the network over its pixels, unfold it, fit the depths,
 * cut it at depth jumps, keep it manifold, lift it onto the pixel rays. */
void
meshRegion(const depth::DepthField& field, const depth::Regions& regions, const depth::CameraModel& camera,
           const Parameters& parameters, const FitSettings& fit, std::int32_t region, std::size_t target,
           const ProgressCallback& callback, RegionMesh& out)
{
  Engine engine;
  engine.setUntangle(false); // the image mesh is flat; unfoldImageMesh() keeps it an embedding
  const Parameters image_parameters = imageParameters(parameters, target, region);
  engine.setParameters(image_parameters);
  const Points samples = regionSamples(field, regions, region, target, image_parameters.seed);
  engine.setSamples(samples);
  engine.setViewpoint(samples.front() + Eigen::Vector3d(0, 0, -double(field.width)));
  if (callback)
    engine.setProgressCallback(callback, 20000);
  TriangleMesh image_mesh;
  out.ok = engine.run(image_mesh, out.error);
  out.statistics = engine.getStatistics();
  if (!out.ok)
    return;
  out.dropped_faces += depth::unfoldImageMesh(image_mesh);
  const depth::DepthFitter fitter(field, regions, region, fit.noise, kFitSigmas, kGrowSigmas, fit.rule);
  const std::vector<double> pixels = fitDepths(fitter, fit.r0, image_mesh);
  out.dropped_faces += depth::cutAtJumps(field, fit.rule, image_mesh);
  // A fit to n pixels weighs n / correlation independent ones against the prior.
  depth::smoothDepths(image_mesh, pixels, kPriorVertices * 4.0 * fit.r0 * fit.r0 * fit.correlation);
  out.dropped_faces += orientAndDropFolds(camera, image_mesh);
  std::vector<char> moved;
  depth::splitFans(image_mesh, moved);
  fitDepths(fitter, fit.r0, image_mesh, moved);
  out.dropped_faces += orientAndDropFolds(camera, image_mesh);
  out.dropped_faces += depth::removeSmallComponents(image_mesh, std::size_t(kMinVerticesPerRegion / 2));
  out.mesh.triangles = image_mesh.triangles;
  out.mesh.vertices.reserve(image_mesh.vertices.size());
  for (const Eigen::Vector3d& q : image_mesh.vertices)
    out.mesh.vertices.push_back(q.z() > 0 ? liftVertex(camera, q) : Eigen::Vector3d::Zero());
  depth::flipToDelaunay(out.mesh, image_mesh.vertices);
}

/** Area-weighted vertex normals, facing the sensor. */
void
computeNormals(TriangleMesh& mesh)
{
  mesh.normals.assign(mesh.vertices.size(), Eigen::Vector3d::Zero());
  for (const Triangle& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d n = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
    for (const std::uint32_t v : t)
      mesh.normals[v] += n;
  }
  for (Eigen::Vector3d& n : mesh.normals)
    if (n.norm() > 0)
      n.normalize();
}

/** Drops vertices no face uses, renumbering the faces. */
void
dropUnusedVertices(TriangleMesh& mesh)
{
  std::vector<std::int64_t> index(mesh.vertices.size(), -1);
  for (const Triangle& t : mesh.triangles)
    for (const std::uint32_t v : t)
      index[v] = 0;
  Points kept;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (index[i] == 0) {
      index[i] = static_cast<std::int64_t>(kept.size());
      kept.push_back(mesh.vertices[i]);
    }
  for (Triangle& t : mesh.triangles)
    for (std::uint32_t& v : t)
      v = static_cast<std::uint32_t>(index[v]);
  mesh.vertices.swap(kept);
}

void
addStatistics(const Statistics& s, Statistics& total)
{
  total.steps += s.steps;
  total.settle_steps += s.settle_steps;
  total.splits += s.splits;
  total.collapses += s.collapses;
  total.flips += s.flips;
  total.cut_outs += s.cut_outs;
  total.cut_vertices += s.cut_vertices;
  total.restarts += s.restarts;
  total.coalescings += s.coalescings;
  total.index_rebuilds += s.index_rebuilds;
  total.seconds_lookup += s.seconds_lookup;
  total.seconds_adaption += s.seconds_adaption;
  total.seconds_counters += s.seconds_counters;
  total.seconds_flips += s.seconds_flips;
  total.seconds_split += s.seconds_split;
  total.seconds_collapse += s.seconds_collapse;
  total.seconds_granularity += s.seconds_granularity;
  total.seconds_features += s.seconds_features;
  total.seconds_fit += s.seconds_fit;
  total.topology_abandoned = total.topology_abandoned || s.topology_abandoned;
  total.growth_stalled = total.growth_stalled || s.growth_stalled;
  total.cancelled = total.cancelled || s.cancelled;
}

} // namespace

bool
isPinholeDepthImage(const DepthImage& image, std::string& why)
{
  depth::CameraModel camera;
  return image.width >= 2 && image.height >= 2 &&
         image.points.size() == std::size_t(image.width) * image.height &&
         depth::fitCamera(image, camera, why);
}

bool
meshDepthImage(const DepthImage& image,
               const Parameters& parameters,
               TriangleMesh& out,
               Statistics& statistics,
               std::string& error,
               const ProgressCallback& callback)
{
  const auto t0 = std::chrono::steady_clock::now();
  out = TriangleMesh();
  statistics = Statistics();
  statistics.depth_image = true;
  statistics.sheet_seed = true; // every network grows from a sheet over its piece of image
  error = parameters.validate();
  if (!error.empty())
    return false;
  if (image.width < 2 || image.height < 2 ||
      image.points.size() != std::size_t(image.width) * image.height) {
    error = "a depth image needs width x height points, width and height >= 2";
    return false;
  }
  depth::CameraModel camera;
  if (!depth::fitCamera(image, camera, error))
    return false;
  const depth::DepthField field = depth::makeDepthField(image, camera, parameters.depth_noise_model);
  statistics.samples = field.valid;
  FitSettings fit;
  fit.noise = parameters.depth_noise > 0 ? parameters.depth_noise : depth::estimateNoise(field);
  if (!(fit.noise > 0)) {
    error = "the frame has too few valid pixels to estimate its depth noise; set depth_noise";
    return false;
  }
  statistics.depth_noise = fit.noise;
  fit.correlation = depth::estimateCorrelationArea(field, fit.noise);
  statistics.depth_noise_pixels = fit.correlation;
  statistics.requested_vertices =
      parameters.target_vertices != 0 ? parameters.target_vertices : defaultVertexTarget(field.valid);
  const std::size_t target = std::min(statistics.requested_vertices, field.valid);
  statistics.target_vertices = target;
  const double pixels_per_vertex = double(field.valid) / double(target);
  fit.rule.noise_limit = kJumpSigmas * fit.noise;
  fit.rule.edge_slope =
      1.0 / std::tan(kEdgeOnDegrees * M_PI / 180.0) / std::sqrt(std::abs(camera.fx * camera.fy));
  // A piece needs kMinVerticesPerRegion vertices' worth of pixels, and as many
  // independent depth errors: fewer cannot place its vertices above the noise.
  const double min_pixels = kMinVerticesPerRegion * std::max(pixels_per_vertex, fit.correlation);
  const depth::Regions regions =
      depth::findRegions(field, fit.rule, static_cast<std::size_t>(std::ceil(min_pixels)));
  statistics.depth_regions = regions.pixels.size();
  statistics.depth_dropped_pixels = regions.dropped_pixels;
  statistics.depth_dropped_regions = regions.dropped_regions;
  if (regions.pixels.empty()) {
    error = "no piece of the frame is large enough to mesh at this vertex count";
    return false;
  }
  fit.r0 = 0.5 * std::sqrt(pixels_per_vertex);

  std::vector<RegionMesh> meshes(regions.pixels.size());
  std::mutex progress_mutex;
  std::atomic<bool> cancelled{false};
  std::vector<double> done(regions.pixels.size(), 0.0);
  parallelFor(meshes.size(), parameters.num_threads, [&](std::size_t r) {
    const auto region = static_cast<std::int32_t>(r);
    const std::size_t region_target =
        static_cast<std::size_t>(std::llround(double(regions.pixels[r]) / pixels_per_vertex));
    ProgressCallback region_callback;
    if (callback)
      region_callback = [&, r](const Progress& p) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        done[r] = p.fraction * double(regions.pixels[r]);
        Progress all = p;
        all.fraction = 0;
        for (const double d : done)
          all.fraction += d / double(field.valid - regions.dropped_pixels);
        all.target_vertices = target;
        if (cancelled || !callback(all))
          cancelled = true;
        return !cancelled;
      };
    meshRegion(field, regions, camera, parameters, fit, region, region_target, region_callback, meshes[r]);
  });

  statistics.depth_regions = 0;
  for (std::size_t r = 0; r < meshes.size(); ++r) {
    const RegionMesh& m = meshes[r];
    if (!m.ok) { // a strip of pixels the engine refused (e.g. on one line)
      statistics.depth_dropped_pixels += regions.pixels[r];
      ++statistics.depth_dropped_regions;
      continue;
    }
    ++statistics.depth_regions;
    addStatistics(m.statistics, statistics);
    statistics.depth_dropped_faces += m.dropped_faces;
    const auto offset = static_cast<std::uint32_t>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), m.mesh.vertices.begin(), m.mesh.vertices.end());
    for (Triangle t : m.mesh.triangles) {
      for (std::uint32_t& v : t)
        v += offset;
      out.triangles.push_back(t);
    }
  }
  dropUnusedVertices(out);
  computeNormals(out);
  statistics.cancelled = statistics.cancelled || cancelled;
  statistics.vertices = out.vertices.size();
  statistics.faces = out.triangles.size();
  statistics.self_intersecting_pairs = findSelfIntersections(out, 0).face_pairs;
  statistics.seconds_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (out.triangles.empty()) {
    error = "no piece of the frame gave a triangle";
    return false;
  }
  return true;
}

} // namespace sgc
} // namespace pcl
