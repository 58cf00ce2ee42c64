/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <cstdint>
#include <string>

namespace pcl {
namespace sgc {

/** \brief The surface the network grows from. */
enum class InitialSurface {
  /** A sheet when the samples form one layer over their best-fit plane (a
   * depth image, a terrain, an open patch), else a closed tetrahedron. */
  automatic,
  /** Always the paper's tetrahedron: open surfaces must then be cut open by
   * topology learning. */
  closed,
  /** Always a flat hexagon in the samples' best-fit plane, which grows
   * outwards over the samples: for surfaces seen from one side. A closed
   * object seeded so is covered by one folded sheet. */
  sheet
};

/** \brief The law by which a depth sensor's noise grows with depth; see
 * Parameters::depth_noise_model. */
enum class DepthNoiseModel {
  structured_light, ///< sigma = a z^2 (projected pattern, triangulated)
  stereo,           ///< sigma = a z^2 (two cameras, triangulated)
  time_of_flight    ///< sigma = a (phase or pulse timing)
};

/** \brief Every knob of the Smart Growing Cells engine, with working defaults.
 *
 * All lengths are relative to the size of the input (the longest edge of its
 * bounding box), so the defaults work for a 1 mm part and a 1 km terrain
 * alike. Defaults marked "paper" are the values of the paper's §3.
 * docs/algorithm.md says which phase each parameter drives. Call validate()
 * before use; the engine refuses invalid parameters. */
struct Parameters {
  /** \brief Number of neural vertices to grow to; 0 = derived from the input
   * size: min(0.8 n, max(30000, 0.1 n)) for n valid samples.
   * Range: 0 or >= 4. Default 0. More vertices = a finer mesh and a longer
   * run: growth costs about steps_per_split training steps per vertex. */
  std::uint32_t target_vertices = 0;

  /** \brief Growth stops early once the running RMS distance of the winners
   * to their samples, relative to the input size, falls below this.
   * Range [0, 1), default 0 = off (grow to target_vertices). Larger = an
   * earlier stop, a coarser mesh. */
  double target_error = 0.0;

  /** \brief ε_bm: fraction of the way the winner moves towards the sample.
   * Range (0, 1], default 0.1 (paper). Larger = vertices follow each sample
   * further: faster adaption, more noise in the positions. */
  double epsilon_winner = 0.1;

  /** \brief ε_nb: strength of the smoothing of the winner's neighbours
   * during growth. The smoothing is tangential: each neighbour moves towards
   * the mean of its own neighbours within its tangent plane (a boundary
   * vertex along the boundary only). Range [0, 1], default 0.08 (paper);
   * 0 = no smoothing. Larger = more regular triangles, less of the mesh
   * shaped by single samples. */
  double epsilon_neighbour = 0.08;

  /** \brief k_ins: training steps per vertex split. Range >= 1, default 100
   * (paper). Larger = the mesh is better converged at every size; the run
   * time grows in proportion. */
  std::uint32_t steps_per_split = 100;

  /** \brief k_del: vertex splits per edge-collapse pass. Range >= 1, default
   * 5 (paper). Smaller = starved vertices are removed sooner (and cut-outs
   * are tested more often). */
  std::uint32_t splits_per_collapse = 5;

  /** \brief r_min: in a collapse pass, a vertex whose signal counter is below
   * r_min times the mean counter is collapsed (or, with topology learning,
   * cut out). Range [0, 1), default 0.3 (paper). Larger = more vertices are
   * removed where few samples fall. */
  double min_resource = 0.3;

  /** \brief Memory of the signal counters, in mean wins per vertex: every
   * step all counters decay with a time constant of counter_memory x
   * (vertex count) steps. Range [1, 1e9], default 20. Larger = steadier
   * counters, slower reaction when the mesh must move. */
  double counter_memory = 20.0;

  /** \brief Length of the settling phase after growth, in training steps per
   * vertex: no splits or collapses, learning rates decaying.
   * Range [0, 1e6], default 10; 0 = no settling. Larger = vertices closer to
   * the samples and more regular triangles, a longer run. */
  double settle_steps_per_vertex = 10.0;

  /** \brief Strength of the tangential smoothing of the winner's neighbours
   * at the start of the settling phase (it decays like the learning rate).
   * Range [0, 1], default 0.2. Larger = more regular triangles and valences,
   * slightly less faithful to fine detail. */
  double settle_smoothing = 0.2;

  /** \brief Factor by which both learning rates decay over the settling
   * phase (exponentially, from their start value to that times this).
   * Range (0, 1], default 0.3; 1 = no decay. Smaller = a calmer end of
   * training. */
  double settle_decay = 0.3;

  /** \brief Granularity adaption (§2.2.4, in this project's form): more
   * vertices where the surface is curved, fewer where it is flat. The
   * curvature is measured once, from the samples, at a fixed scale (the
   * surface variation of the samples within about 3 target edge lengths,
   * thinned to about 128 per disc on dense inputs), not from the mesh's
   * one-ring as in the paper. Samples are then drawn in proportion to the
   * vertex density wanted there (see granularity_strength), nowhere more
   * than about 1.2 vertices per sample, and the final fit uses
   * correspondingly more samples where the mesh is finer. Default off:
   * uniform resolution (or following the samples, see equalize_density).
   * On = finer curved regions and coarser flat ones; where the flattest
   * parts are not flat at the scale of the edges, the RMS distance to the
   * samples can grow (docs/algorithm.md, §2.2.4). */
  bool granularity_adaption = false;

  /** \brief The mesh resolution follows the surface, not the sampling: a
   * win counts in proportion to the surface area its sample stands for (the
   * squared radius of its 8 nearest samples, relative to the median, within
   * [1/32, 32]), so a region sampled 20 times as densely does not get 20
   * times as many vertices. Default on. Off = vertex density follows sample
   * density (the paper). */
  bool equalize_density = true;

  /** \brief Exponent of the granularity adaption: the relative vertex
   * density is (surface variation / its median)^strength, within [1/8, 8],
   * i.e. about curvature^(2 strength), edge lengths about
   * curvature^-strength. Range [0, 100], default 0.6; 0 = uniform; above
   * about 3 the [1/8, 8] range only saturates. Larger = finer curved and
   * coarser flat regions, a larger RMS distance to the samples in the flat
   * ones. Used only with granularity_adaption. */
  double granularity_strength = 0.6;

  /** \brief Topology learning (§2.2.2, §2.2.3, and this project's additions
   * listed in docs/algorithm.md): before a collapse, a vertex in a
   * degenerate region, or farther from every sample than about two edge
   * lengths (a membrane over empty space), is cut out and the boundary cured
   * (needle eye, spike, nasty vertex); boundaries that meet are coalesced
   * (sphere test, corner, long side, triangular holes); each time the mesh
   * grew by 20 %, vertices whose normal stands across the plane of the
   * samples near them (membranes over narrow gaps, caps over tubes) are cut
   * out. After growth, vertices off the samples are pruned, small holes are
   * filled and small components hugging a large one are removed. Default
   * on: the mesh opens real holes, grows handles and splits into separate
   * parts. Off = one closed genus-0 surface (or one sheet), a membrane
   * spanning every opening; a little faster. */
  bool topology_learning = true;

  /** \brief The surface training starts from. Default automatic: a flat sheet
   * when, over a grid of cells three sample spacings wide on the samples'
   * best-fit plane, fewer than 25 % of the cells hold samples at two heights
   * more than four spacings apart (one layer: a depth image, a terrain, an
   * open patch), else the paper's closed tetrahedron. A closed net on a
   * one-sided scan first becomes a flat double sheet that topology learning
   * must cut apart; a sheet grows straight into the open surface with its
   * real boundary. pcl::SmartGrowingCells also starts organized clouds
   * (depth images) as a sheet. See InitialSurface. */
  InitialSurface initial_surface = InitialSurface::automatic;

  /** \brief Organized clouds (depth images) are meshed as the height field
   * they are: the network is trained over the image, every vertex stays on
   * its pixel ray at the depth fitted to the pixels around it, so every
   * triangle faces the sensor and no two intersect, and the network is cut
   * where neighbouring pixels jump in depth by more than the sensor's noise
   * allows (see depth_noise_model, depth_noise; meshDepthImage()).
   * Default on; used by pcl::SmartGrowingCells for clouds with height > 1.
   * Off = an organized cloud is meshed as any cloud, starting as a sheet. */
  bool depth_image = true;

  /** \brief How the depth noise sigma grows with the depth z of a depth
   * image: structured light (Kinect, PrimeSense, RealSense SR300) and stereo
   * triangulate, so sigma = depth_noise x z^2; time of flight (Kinect v2,
   * Azure Kinect, PMD) measures the path, so sigma = depth_noise. Default
   * structured light. */
  DepthNoiseModel depth_noise_model = DepthNoiseModel::structured_light;

  /** \brief The coefficient of depth_noise_model, in input units (1/unit for
   * structured light and stereo, units for time of flight): e.g. 1.4e-3 for a
   * Kinect v1 in metres (Khoshelham and Elberink 2012 report sigma of about
   * 1.4 mm at 1 m and 3.5 cm at 5 m). Range [0, 1e6], default 0 = estimated
   * from the frame (the scatter of the inverse depth about local planes, at
   * least the depth quantization step). Larger = more averaging: flatter,
   * smoother surfaces, and the network cut only at larger depth jumps. */
  double depth_noise = 0.0;

  /** \brief ε_acute: a triangle whose area is below this fraction of the
   * area of the equilateral triangle on its longest edge is acute-angled.
   * Range (0, 1), default 0.5 (paper). Larger = more triangles count as
   * acute: cut-outs and curing trigger earlier. */
  double epsilon_acute = 0.5;

  /** \brief n_degvalence: valence above which a vertex counts towards a
   * degenerate region. Range >= 3, default 8 (the paper gives no value).
   * Smaller = cut-outs trigger earlier. */
  std::uint32_t degenerate_valence = 8;

  /** \brief n_degacute: acute triangles at a vertex that count towards a
   * degenerate region. Range >= 1, default 4 (paper). Smaller = cut-outs
   * trigger earlier. */
  std::uint32_t degenerate_acute = 4;

  /** \brief n_degnb: a vertex starts a cut-out when more than this many of
   * its neighbours are suspicious too. Range >= 0, default 1 (paper).
   * Smaller = cut-outs trigger earlier. */
  std::uint32_t degenerate_neighbours = 1;

  /** \brief n_nastyacute: acute triangles that make a boundary vertex nasty
   * (deleted by curing). Range >= 1, default 4 (paper). Smaller = curing
   * deletes more boundary vertices. */
  std::uint32_t nasty_acute = 4;

  /** \brief n_nastyval: valence above which a boundary vertex with
   * nasty_acute acute triangles is nasty. Range >= 2, default 3 (paper).
   * Smaller = curing deletes more boundary vertices. */
  std::uint32_t nasty_valence = 3;

  /** \brief Rounds of the final least-squares fit, which moves the vertices
   * to reduce the squared distances from the samples to the mesh: each
   * round finds every sample's closest point on the mesh (dense inputs are
   * thinned to about 3 samples per vertex), then runs four Gauss-Seidel
   * sweeps moving each vertex along its normal (at most a quarter of an
   * edge per round) and by half its least-squares step across it, never
   * turning a face more than 60 degrees from the vertex normal. On noisy
   * samples (scattered about their local planes by more than a tenth of
   * their spacing) the moves along the normal are held close to the
   * neighbours' moves, in proportion to the noise, and the moves across it
   * shrink alike, so the mesh averages the noise instead of following it.
   * Range [0, 100], default 6; 0 = no fit. Larger = vertices closer to the
   * samples, up to convergence; each round costs about one pass over the
   * fitted samples. */
  std::uint32_t fit_iterations = 6;

  /** \brief Steps between two checks of the local Delaunay condition at the
   * winner's edges (edge flips keep the triangles well shaped).
   * Range >= 0, default 5; 0 = no flips during training. Smaller = more
   * checks per step, more time per step. */
  std::uint32_t flip_interval = 5;

  /** \brief Discontinuity vertices (§2.2.5, in this project's form: a step
   * after training, not a rule during it): a vertex whose two-ring faces
   * (or, where those round the feature off, the samples near it) show two or
   * three planes more than feature_angle apart, confirmed by the samples
   * near it, moves onto the crease line or corner; edges across a crease
   * are split at it and edges are flipped to run along it. Skipped where
   * the samples' noise exceeds the planes' tolerance. Default on. Off =
   * creases are rounded over about an edge length. */
  bool sharp_features = true;

  /** \brief Smallest angle between the planes of a crease, degrees. Range
   * (0, 180), default 35. Smaller = more creases found, and more risk of
   * sharpening a tightly curved smooth surface. */
  double feature_angle = 35.0;

  /** \brief Seed of the random sample order. Any value, default 1. The same
   * seed and input give the same mesh on every platform; another seed gives
   * another, equally valid, mesh. */
  std::uint64_t seed = 1;

  /** \brief Threads the parts that can share out their work use. 0 = every core
   * of the machine (default), 1 = the calling thread alone; range [0, 1024].
   * The same seed, input and thread count give the same mesh, byte for byte. */
  unsigned num_threads = 0;

  /** \brief Sample budget: an unorganized input with more finite points than
   * this is reduced to a uniform random subsample of this many (the same for
   * the same seed; see sampleBudget() and docs/scale.md). 0 = automatic
   * (default): samplesPerVertexBudget() samples per target vertex, at least
   * kMinSampleBudget, at most what fits in half the machine's memory.
   * Range 0 or >= 4. Organized clouds (depth images) are never reduced. */
  std::uint64_t max_samples = 0;

  /** \brief Checks every field. \return an empty string when valid, else one
   * sentence naming the first offending parameter and its valid range. */
  std::string
  validate() const;
};

} // namespace sgc
} // namespace pcl
