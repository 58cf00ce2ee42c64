/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

/** \file smart_growing_cells.h
 * \brief pcl::SmartGrowingCells: surface reconstruction by a growing neural
 * mesh (Smart Growing Cells), as a pcl::MeshConstruction.
 *
 * The algorithm, as run by pcl::sgc::Engine (all lengths in a frame where the
 * bounding box of the samples has a longest edge of 1):
 *
 * \code
 * initialize:  a tetrahedron of 4 vertices around the samples, or, when
 *              startsAsSheet (an organized cloud, or layeredShare: the samples
 *              form one layer over their best-fit plane), initializeSheet: a
 *              flat hexagon in that plane facing the viewpoint
 * step:        (one training step, repeated)
 *   x      <- draw a random sample
 *   w      <- findWinner(x)          // nearest vertex: KdTreeFLANN snapshot of the
 *                                    // vertices, refined by a greedy walk on the
 *                                    // mesh, seeded from this sample's last winner
 *                                    // (per-sample memory)
 *   adapt:    w += epsilon_winner * (x - w)
 *             each neighbour n of w is smoothed tangentially (Laplacian step of
 *             strength epsilon_neighbour, projected onto the tangent plane);
 *             the rings come from a RingCache, walked again only when the
 *             mesh changed around a vertex (NeuralMesh::ringStamp)
 *   signal counters: counter[w] += the area x stands for (equalize_density;
 *             1 without), all counters decay (O(1) global decay, time
 *             constant counter_memory x vertex count steps)
 *   flipAround(w): flip the edges at w that violate the local Delaunay
 *             condition (every flip_interval steps)
 * growth:      while vertices < target_vertices (and the RMS winner error is
 *              above target_error):
 *   steps_per_split steps, then splitBest      (split the vertex with the highest
 *                                               counter, on its longest edge)
 *   every splits_per_collapse splits:           collapseWorst (collapse vertices
 *                                               whose counter is below
 *                                               min_resource x mean)
 *     with topology_learning, before each collapse:
 *       isDegenerateRegion(v) or isUnsupported(v) (farther than about two edge
 *       lengths from every sample: a membrane)  -> aggressiveCutOut(v): delete v
 *       and its faces, cureBoundaries (needle eye, which also removes the
 *       paper's bridges, spike, nasty vertex)
 *     and every few rounds coalesceBoundaries: closeSmallHole (triangular
 *       holes), isCoalescingCandidate (the sphere test) -> coalesce: corner face,
 *       or long side (two faces across cb-q, then zip along both boundaries)
 *   every 20 % of growth, with topology_learning: cutOutAcrossSamples (cut
 *     out vertices whose normal stands more than ~73 degrees off the plane of
 *     the samples near them: membranes over narrow gaps, caps over tubes)
 *   whenever the mesh has grown by a fixed factor: equalizeValences sweep
 *                                               (flips towards valence 6)
 * settle:      settle_steps_per_vertex x vertices more steps, learning rates
 *              decaying by settle_decay, neighbours smoothed tangentially with
 *              settle_smoothing, periodic equalizeValences (and coalescing),
 *              no splits or collapses
 * topology:    pruneUnsupported (stricter reach), closeRemainingHoles
 *              (coalescing sweeps, fillSampledHoles: small holes with samples
 *              inside), removeShadowComponents (small pieces hugging a large one)
 * features:    sharpenFeatures: snapToFeatures (findFeaturePoint: two or three
 *              planar face groups, confirmed by the samples -> crease line or
 *              corner), alignEdgesWithFeatures (flips that lower the bending);
 *              those vertices stay put in the fit, and again after it
 * fit:         fitToSamples: fit_iterations rounds of findFoot (each sample's
 *              closest point on the faces around its winner), then fitSweep
 *              Gauss-Seidel sweeps minimising the squared sample-to-mesh
 *              distances (along the normal, and half the step across it)
 * untangle:    findSelfIntersections, then push apart, relax, or delete the
 *              faces of each intersecting pair (refinement/untangle)
 * export:      the neural mesh mapped back to input units, outward-oriented, with
 *              area-weighted vertex normals
 * \endcode
 *
 * An organized cloud whose points lie on one pinhole camera's pixel rays is a
 * depth image, meshed by pcl::sgc::meshDepthImage (setDepthImage):
 *
 * \code
 * fitCamera -> makeDepthField (w = 1/z) -> estimateNoise -> findRegions (cut
 * where JumpRule sets neighbours apart) -> per region, in parallel:
 *   the engine above on the region's pixels as flat samples (u, v, 0)
 *   unfoldImageMesh -> DepthFitter::fit (a plane in w per vertex, window grown
 *   while the noise allows) -> cutAtJumps -> smoothDepths -> splitFans ->
 *   removeSmallComponents -> lift onto the pixel rays -> flipToDelaunay
 * \endcode
 *
 * Usage, like any PCL surface method:
 * \code
 * pcl::SmartGrowingCells<pcl::PointXYZ> sgc;
 * sgc.setInputCloud(cloud);
 * sgc.setTargetVertices(20000);
 * pcl::PolygonMesh mesh;
 * sgc.reconstruct(mesh);   // empty mesh on failure, with PCL_ERROR explaining why
 * \endcode
 *
 * Precompiled point types: pcl::PointXYZ, PointXYZI, PointXYZRGB, PointXYZRGBA,
 * PointNormal, PointXYZRGBNormal and PointXYZINormal. For any other point type
 * (it needs x, y, z) define PCL_NO_PRECOMPILE before including this header, or
 * include pcl_sgc/impl/smart_growing_cells.hpp yourself. */

#include <pcl_sgc/depth_image.h>
#include <pcl_sgc/engine.h>
#include <pcl_sgc/parameters.h>
#include <pcl_sgc/types.h>
#include <pcl/surface/reconstruction.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace pcl {

/** \brief Surface reconstruction with Smart Growing Cells: a neural triangle
 * mesh grown from a tetrahedron by competitive learning on the input points.
 *
 * The result is a closed or open, oriented, manifold triangle mesh whose
 * vertices are new points (not input points), with a number of vertices
 * chosen by setTargetVertices(); see the file documentation for the algorithm.
 *
 * - reconstruct(pcl::PolygonMesh&): output.cloud is replaced by the neural
 *   vertices with fields x, y, z, normal_x, normal_y, normal_z, curvature
 *   (PCL's surface variation over each vertex's one-ring, so the cloud converts
 *   to pcl::PointNormal without a warning), plus rgb, rgba and/or intensity
 *   when PointInT has them, taken from the nearest input sample (same name and
 *   data type as in PointInT).
 * - A PointInT with normals (PointNormal, PointXYZRGBNormal, ...) orients the
 *   result: each connected component faces the way the input normals of its
 *   vertices' nearest samples point, on the whole. Without them a closed
 *   surface faces outward and an open sheet faces sensor_origin_.
 * - reconstruct(std::vector<pcl::Vertices>&): triangles over indices of the
 *   INPUT cloud: each neural vertex is snapped to its nearest input point
 *   (among those selected by setIndices()); triangles whose snapped corners
 *   repeat an index, and repeats of an earlier triangle, are dropped, so the
 *   result is coarser than the neural mesh and need not be manifold.
 *
 * Points with a non-finite coordinate are skipped whatever is_dense says, and
 * so are far outliers (farther from the bulk of the points than its size; a
 * PCL_WARN names them). The vertex target is capped at the number of distinct
 * points (with a PCL_WARN). Failures (invalid parameters, fewer than 4
 * distinct valid points, a run that would need more than 2e9 training steps)
 * are reported with PCL_ERROR and give an empty result; nothing throws.
 *
 * Large coordinates: with the float point types the input is already rounded
 * to float32 (a step of 0.5 at 4.2e6) and so are the FLOAT32 x, y, z of the
 * output cloud, so move such a cloud near the origin first (subtract an offset
 * in double, as pcl_sgc_reconstruct -offset does) and add it back to
 * getTriangleMesh(), which is in double.
 *
 * Each reconstruct() starts a new network, so the object can be reused in the
 * usual PCL loop (setInputCloud(), reconstruct(), next cloud): the same input
 * and parameters give the same mesh. With setIncremental(true), a
 * reconstruct() after the first continues training the current mesh on the
 * (possibly changed) input instead, the paper's incremental adaption, in the
 * coordinate frame of the first input; reset() then starts from scratch.
 *
 * The engine keeps its own kd-tree over the neural vertices: a search method
 * given with setSearchMethod() is accepted and ignored.
 *
 * \ingroup surface */
template <typename PointInT>
class SmartGrowingCells : public MeshConstruction<PointInT> {
public:
  using Ptr = shared_ptr<SmartGrowingCells<PointInT>>;
  using ConstPtr = shared_ptr<const SmartGrowingCells<PointInT>>;

  using PointCloudIn = pcl::PointCloud<PointInT>;
  using PointCloudInPtr = typename PointCloudIn::Ptr;

  /** \brief Grows the mesh (see the class documentation) into output; an
   * empty mesh and a PCL_ERROR on failure, also when no input cloud was set
   * (PCL's base class would dereference the missing cloud). */
  void
  reconstruct(pcl::PolygonMesh& output);
  /** \brief Triangles over the input cloud's indices; empty (and a
   * PCL_ERROR) on failure, also without an input cloud. */
  void
  reconstruct(std::vector<pcl::Vertices>& polygons);

  SmartGrowingCells() { this->check_tree_ = false; }
  ~SmartGrowingCells() override = default;

  SmartGrowingCells(const SmartGrowingCells&) = delete;
  SmartGrowingCells&
  operator=(const SmartGrowingCells&) = delete;
  /** \brief Moves the input, the parameters and the trained network (PCL's
   * base classes are copied: they hold shared pointers only), so the class
   * can live in standard containers. */
  SmartGrowingCells(SmartGrowingCells&&) = default;
  SmartGrowingCells&
  operator=(SmartGrowingCells&&) = default;

  /** \brief All parameters at once (checked when reconstruct() runs). */
  void
  setParameters(const sgc::Parameters& parameters)
  {
    parameters_ = parameters;
  }
  /** \brief All parameters. */
  const sgc::Parameters&
  getParameters() const
  {
    return parameters_;
  }

  /** \brief Vertices to grow to; 0 = derived from the input size (see sgc::Parameters). */
  void
  setTargetVertices(std::uint32_t n)
  {
    parameters_.target_vertices = n;
  }
  std::uint32_t
  getTargetVertices() const
  {
    return parameters_.target_vertices;
  }

  /** \brief Sample budget: an unorganized input with more finite points is reduced
   * to a uniform random subsample of this many (the same for the same seed, and the
   * same points sgc::readPointsSubsampled() keeps of a file with them in that order);
   * 0 = automatic (default, sgc::sampleBudget()). Depth images are never reduced. */
  void
  setMaxSamples(std::uint64_t n)
  {
    parameters_.max_samples = n;
  }
  std::uint64_t
  getMaxSamples() const
  {
    return parameters_.max_samples;
  }

  /** \brief Stop growing below this relative RMS winner error; 0 = off. */
  void
  setTargetError(double e)
  {
    parameters_.target_error = e;
  }
  double
  getTargetError() const
  {
    return parameters_.target_error;
  }

  /** \brief Learning rate of the winner, (0, 1]. */
  void
  setEpsilonWinner(double e)
  {
    parameters_.epsilon_winner = e;
  }
  double
  getEpsilonWinner() const
  {
    return parameters_.epsilon_winner;
  }

  /** \brief Smoothing strength of the winner's neighbours, [0, 1]. */
  void
  setEpsilonNeighbour(double e)
  {
    parameters_.epsilon_neighbour = e;
  }
  double
  getEpsilonNeighbour() const
  {
    return parameters_.epsilon_neighbour;
  }

  /** \brief Training steps per vertex split, >= 1. */
  void
  setStepsPerSplit(std::uint32_t n)
  {
    parameters_.steps_per_split = n;
  }
  std::uint32_t
  getStepsPerSplit() const
  {
    return parameters_.steps_per_split;
  }

  /** \brief Vertex splits per edge-collapse pass, >= 1. */
  void
  setSplitsPerCollapse(std::uint32_t n)
  {
    parameters_.splits_per_collapse = n;
  }
  std::uint32_t
  getSplitsPerCollapse() const
  {
    return parameters_.splits_per_collapse;
  }

  /** \brief Relative signal counter below which a vertex is removed, [0, 1). */
  void
  setMinResource(double r)
  {
    parameters_.min_resource = r;
  }
  double
  getMinResource() const
  {
    return parameters_.min_resource;
  }

  /** \brief Memory of the signal counters in mean wins per vertex, >= 1. */
  void
  setCounterMemory(double m)
  {
    parameters_.counter_memory = m;
  }
  double
  getCounterMemory() const
  {
    return parameters_.counter_memory;
  }

  /** \brief Settling steps per vertex after growth, >= 0. */
  void
  setSettleStepsPerVertex(double s)
  {
    parameters_.settle_steps_per_vertex = s;
  }
  double
  getSettleStepsPerVertex() const
  {
    return parameters_.settle_steps_per_vertex;
  }

  /** \brief Initial tangential smoothing strength of the settling phase, [0, 1]. */
  void
  setSettleSmoothing(double s)
  {
    parameters_.settle_smoothing = s;
  }
  double
  getSettleSmoothing() const
  {
    return parameters_.settle_smoothing;
  }

  /** \brief Decay factor of the learning rates over the settling phase, (0, 1]. */
  void
  setSettleDecay(double d)
  {
    parameters_.settle_decay = d;
  }
  double
  getSettleDecay() const
  {
    return parameters_.settle_decay;
  }

  /** \brief Rounds of the final fit of the vertices to the samples, [0, 100]; 0 = off. */
  void
  setFitIterations(std::uint32_t n)
  {
    parameters_.fit_iterations = n;
  }
  std::uint32_t
  getFitIterations() const
  {
    return parameters_.fit_iterations;
  }

  /** \brief Resolution independent of the sample density (a win counts by the
   * area its sample stands for), default on. */
  void
  setEqualizeDensity(bool on)
  {
    parameters_.equalize_density = on;
  }
  bool
  getEqualizeDensity() const
  {
    return parameters_.equalize_density;
  }

  /** \brief Sharp features: vertices onto creases and corners confirmed by the
   * samples, edges along them (default on). */
  void
  setSharpFeatures(bool on)
  {
    parameters_.sharp_features = on;
  }
  bool
  getSharpFeatures() const
  {
    return parameters_.sharp_features;
  }

  /** \brief Smallest angle between the planes of a crease, degrees, (0, 180). */
  void
  setFeatureAngle(double degrees)
  {
    parameters_.feature_angle = degrees;
  }
  double
  getFeatureAngle() const
  {
    return parameters_.feature_angle;
  }

  /** \brief Curvature-driven granularity adaption (§2.2.4), default off. */
  void
  setGranularityAdaption(bool on)
  {
    parameters_.granularity_adaption = on;
  }
  bool
  getGranularityAdaption() const
  {
    return parameters_.granularity_adaption;
  }

  /** \brief Exponent of the granularity adaption, [0, 100], default 0.6
   * (Parameters::granularity_strength). */
  void
  setGranularityStrength(double value)
  {
    parameters_.granularity_strength = value;
  }
  double
  getGranularityStrength() const
  {
    return parameters_.granularity_strength;
  }

  /** \brief Topology learning: cut-out, curing and coalescing (default on). */
  void
  setTopologyLearning(bool on)
  {
    parameters_.topology_learning = on;
  }
  bool
  getTopologyLearning() const
  {
    return parameters_.topology_learning;
  }

  /** \brief The surface training starts from (default automatic: a sheet
   * for an organized cloud, a depth image, and for samples that form one
   * layer over their best-fit plane; else closed). An
   * open sheet faces the input cloud's sensor_origin_ when that lies near
   * the samples, else +z. */
  void
  setInitialSurface(sgc::InitialSurface surface)
  {
    parameters_.initial_surface = surface;
  }
  sgc::InitialSurface
  getInitialSurface() const
  {
    return parameters_.initial_surface;
  }

  /** \brief Mesh organized clouds (depth images) as the height field they
   * are (default on; see sgc::Parameters::depth_image and
   * sgc::meshDepthImage()): every vertex on its pixel's ray, every triangle
   * facing the sensor, none intersecting, cut at depth jumps. Uses the
   * cloud's sensor_origin_ and sensor_orientation_; not incremental. */
  void
  setDepthImage(bool on)
  {
    parameters_.depth_image = on;
  }
  bool
  getDepthImage() const
  {
    return parameters_.depth_image;
  }

  /** \brief How a depth image's noise grows with depth (default structured
   * light: sigma = a z^2). */
  void
  setDepthNoiseModel(sgc::DepthNoiseModel model)
  {
    parameters_.depth_noise_model = model;
  }
  sgc::DepthNoiseModel
  getDepthNoiseModel() const
  {
    return parameters_.depth_noise_model;
  }

  /** \brief The depth noise coefficient a, input units (e.g. 1.4e-3 for a
   * Kinect v1 in metres); 0 = estimated from each frame (default). */
  void
  setDepthNoise(double a)
  {
    parameters_.depth_noise = a;
  }
  double
  getDepthNoise() const
  {
    return parameters_.depth_noise;
  }

  /** \brief epsilon_acute of the acute-triangle test, (0, 1). */
  void
  setEpsilonAcute(double value)
  {
    parameters_.epsilon_acute = value;
  }
  double
  getEpsilonAcute() const
  {
    return parameters_.epsilon_acute;
  }

  /** \brief n_degvalence of the degenerate-region test, >= 3. */
  void
  setDegenerateValence(std::uint32_t value)
  {
    parameters_.degenerate_valence = value;
  }
  std::uint32_t
  getDegenerateValence() const
  {
    return parameters_.degenerate_valence;
  }

  /** \brief n_degacute of the degenerate-region test, >= 1. */
  void
  setDegenerateAcute(std::uint32_t value)
  {
    parameters_.degenerate_acute = value;
  }
  std::uint32_t
  getDegenerateAcute() const
  {
    return parameters_.degenerate_acute;
  }

  /** \brief n_degnb of the degenerate-region test, >= 0. */
  void
  setDegenerateNeighbours(std::uint32_t value)
  {
    parameters_.degenerate_neighbours = value;
  }
  std::uint32_t
  getDegenerateNeighbours() const
  {
    return parameters_.degenerate_neighbours;
  }

  /** \brief n_nastyacute of boundary curing, >= 1. */
  void
  setNastyAcute(std::uint32_t value)
  {
    parameters_.nasty_acute = value;
  }
  std::uint32_t
  getNastyAcute() const
  {
    return parameters_.nasty_acute;
  }

  /** \brief n_nastyval of boundary curing, >= 2. */
  void
  setNastyValence(std::uint32_t value)
  {
    parameters_.nasty_valence = value;
  }
  std::uint32_t
  getNastyValence() const
  {
    return parameters_.nasty_valence;
  }

  /** \brief Steps between local Delaunay flip checks; 0 = no flips. */
  void
  setFlipInterval(std::uint32_t n)
  {
    parameters_.flip_interval = n;
  }
  std::uint32_t
  getFlipInterval() const
  {
    return parameters_.flip_interval;
  }

  /** \brief Seed of the random sample order (same seed and input, same mesh). */
  void
  setSeed(std::uint64_t seed)
  {
    parameters_.seed = seed;
  }
  std::uint64_t
  getSeed() const
  {
    return parameters_.seed;
  }

  /** \brief Threads reconstruct() may use (PCL's *OMP convention): 0 = every core
   * (default), 1 = the calling thread alone. The same seed, input and thread count
   * give the same mesh. */
  void
  setNumberOfThreads(unsigned threads)
  {
    parameters_.num_threads = threads;
  }
  unsigned
  getNumberOfThreads() const
  {
    return parameters_.num_threads;
  }

  /** \brief Calls callback every interval steps (>= 1) during reconstruct();
   * returning false stops the run, which still outputs a valid mesh. The
   * callback runs on the calling thread and must not throw. */
  void
  setProgressCallback(sgc::ProgressCallback callback, std::uint64_t interval = 100000)
  {
    progress_callback_ = callback;
    engine_.setProgressCallback(std::move(callback), interval);
  }

  /** \brief Statistics of the last reconstruct(). */
  const sgc::Statistics&
  getStatistics() const
  {
    return depth_statistics_.depth_image ? depth_statistics_ : statistics_;
  }

  /** \brief The last neural mesh in double precision, input units (empty
   * after a failure). */
  const sgc::TriangleMesh&
  getTriangleMesh() const
  {
    return mesh_;
  }

  /** \brief Whether reconstruct() continues training the network of the
   * previous call (the paper's incremental adaption, for scans that grow or
   * change a little) instead of starting a new one; default false. */
  void
  setIncremental(bool incremental)
  {
    incremental_ = incremental;
  }
  bool
  getIncremental() const
  {
    return incremental_;
  }

  /** \brief Forgets the network: the next reconstruct() starts from a tetrahedron. */
  void
  reset()
  {
    engine_.reset();
    mesh_ = sgc::TriangleMesh();
  }

  /** \brief "SmartGrowingCells". */
  std::string
  getClassName() const override
  {
    return "SmartGrowingCells";
  }

protected:
  using MeshConstruction<PointInT>::input_;
  using MeshConstruction<PointInT>::indices_;

  /** \brief Grows the mesh; output.cloud is replaced by the neural vertices. */
  void
  performReconstruction(pcl::PolygonMesh& output) override;

  /** \brief Grows the mesh and snaps it to the input points (see the class
   * documentation). */
  void
  performReconstruction(std::vector<pcl::Vertices>& polygons) override;

private:
  /** \brief True when an input cloud is set; else logs why not. */
  bool
  hasInput() const;

  /** \brief Runs the engine on the finite points of input_ selected by
   * indices_ (read from input_, not copied) into mesh_. \return false (error
   * logged) on failure. */
  bool
  grow();

  /** \brief Gathers the finite points of input_ selected by indices_ into
   * samples (input units) and their input indices into sample_indices. */
  void
  gatherSamples(sgc::Points& samples, pcl::Indices& sample_indices) const;

  /** \brief The organized input_ as a depth image; pixels outside indices_
   * count as invalid. */
  sgc::DepthImage
  depthImage() const;

  /** \brief Meshes image with sgc::meshDepthImage() into mesh_. \return
   * false (error logged) on failure. */
  bool
  growDepthImage(const sgc::DepthImage& image);

  /** \brief PCL_WARN about far outliers left out and a capped vertex target. */
  void
  warnAboutInput(const sgc::Statistics& statistics) const;

  /** \brief Flips the components of mesh_ that face against the input normals
   * of their vertices' nearest samples (point types with normals only). */
  void
  orientLikeInputNormals();

  /** \brief For each vertex of mesh_, the position in samples of its nearest sample. */
  std::vector<std::size_t>
  nearestSamples(const sgc::Points& samples) const;

  /** \brief The input indices of a uniform subsample of the finite points indices_
   * selects, of the sample budget's size, when they are more and input_ is
   * unorganized (parameters then keep the vertex target of the whole input); empty
   * otherwise. input_samples: how many finite points indices_ selects. */
  pcl::Indices
  budgetIndices(sgc::Parameters& parameters, std::size_t& input_samples) const;

  sgc::Parameters parameters_;
  bool incremental_ = false;
  sgc::Engine engine_;
  sgc::ProgressCallback progress_callback_;
  sgc::Statistics depth_statistics_; ///< of the last run, when it meshed a depth image
  sgc::Statistics statistics_;       ///< of the last run of engine_, with input_samples
  sgc::TriangleMesh mesh_;
};

} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl_sgc/impl/smart_growing_cells.hpp>
#else
extern template class pcl::SmartGrowingCells<pcl::PointXYZ>;
extern template class pcl::SmartGrowingCells<pcl::PointXYZI>;
extern template class pcl::SmartGrowingCells<pcl::PointXYZRGB>;
extern template class pcl::SmartGrowingCells<pcl::PointXYZRGBA>;
extern template class pcl::SmartGrowingCells<pcl::PointNormal>;
extern template class pcl::SmartGrowingCells<pcl::PointXYZRGBNormal>;
extern template class pcl::SmartGrowingCells<pcl::PointXYZINormal>;
#endif
