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

/** \brief Every knob of the Smart Growing Cells engine, with working defaults.
 *
 * All lengths are relative to the size of the input (the longest edge of its
 * bounding box), so the defaults work for a 1 mm part and a 1 km terrain
 * alike. The defaults of the learning rates and counters are the paper's (§3).
 * Call validate() before use; the engine refuses invalid parameters. */
struct Parameters {
  /** \brief Number of neural vertices to grow to; 0 = derived from the input
   * size: min(0.8 n, max(30000, 0.1 n)) for n valid samples.
   * Range: 0 or >= 4. Trade-off: more vertices = finer mesh, longer run
   * (the training costs about k_ins steps per vertex). */
  std::uint32_t target_vertices = 0;

  /** \brief Stop growing once the running RMS distance of winners to their
   * samples, relative to the input size, falls below this. 0 = off.
   * Range [0, 1). */
  double target_error = 0.0;

  /** \brief ε_bm: fraction of the way the winner moves towards the sample.
   * Range (0, 1], default 0.1 (paper). Larger = faster, noisier fit. */
  double epsilon_winner = 0.1;

  /** \brief ε_nb: strength of the Laplacian smoothing applied to the winner's
   * neighbours. Range [0, 1], default 0.08 (paper). Larger = smoother, more
   * regular triangles, more shrinkage in curved regions. */
  double epsilon_neighbour = 0.08;

  /** \brief k_ins: training steps per vertex split. Range >= 1, default 100
   * (paper). Larger = better converged, proportionally slower. */
  std::uint32_t steps_per_split = 100;

  /** \brief k_del: vertex splits per edge-collapse pass. Range >= 1, default
   * 5 (paper). */
  std::uint32_t splits_per_collapse = 5;

  /** \brief r_min: a vertex whose signal counter falls below r_min times the
   * mean counter is removed by an edge collapse. Range [0, 1), default 0.3
   * (paper). Larger = more aggressive removal of vertices in empty regions. */
  double min_resource = 0.3;

  /** \brief Memory of the signal counters, in mean wins per vertex: the
   * counters decay with a time constant of counter_memory × (vertex count)
   * steps. Range >= 1, default 20. Larger = steadier counters, slower
   * reaction when the mesh must move. */
  double counter_memory = 20.0;

  /** \brief Settling phase length, in training steps per vertex, run after
   * growth with decaying learning rates and no splits or collapses.
   * Range >= 0, default 10. Larger = vertices closer to the samples. */
  double settle_steps_per_vertex = 10.0;

  /** \brief Strength of the tangential smoothing of the winner's neighbours
   * at the start of the settling phase (it decays like the learning rate).
   * Range [0, 1], default 0.2. Larger = more regular triangles and valences,
   * slightly less faithful to fine detail. */
  double settle_smoothing = 0.2;

  /** \brief Factor by which both learning rates decay over the settling
   * phase. Range (0, 1], default 0.3. */
  double settle_decay = 0.3;

  /** \brief Granularity adaption (§2.2.4): the mesh gets more vertices where
   * the surface is curved and fewer where it is flat. The curvature is
   * measured once, from the samples, at a fixed scale (the surface
   * variation of the samples within about 3 target edge lengths, thinned to
   * about 128 per disc on dense inputs), not from
   * the mesh's one-ring as in the paper: a one-ring curvature shrinks as its
   * region is refined and so undoes its own effect. Samples are then drawn in
   * proportion to the vertex density wanted there (see granularity_strength),
   * nowhere more than about 1.2 vertices per sample (a vertex without a
   * sample to win starves), and the final fit uses that many more samples
   * where the mesh is finer. Off = uniform resolution (or following the
   * samples, see equalize_density). Default off: where the flattest parts
   * are not flat at the scale of the edges (the zipper bunny), their longer
   * edges cost more RMS distance to the samples than the curved parts'
   * shorter ones gain (README, Limitations). */
  bool granularity_adaption = false;

  /** \brief The mesh resolution follows the surface, not the sampling: a
   * win counts in proportion to the surface area its sample stands for (the
   * squared radius of its 8 nearest samples, relative to the median, within
   * [1/32, 32]), so a region sampled 20 times as densely does not get 20
   * times as many vertices. Off = vertex density follows sample density (the
   * paper). Default on. */
  bool equalize_density = true;

  /** \brief Exponent of the granularity adaption: the relative vertex
   * density is (surface variation / its median)^strength, within [1/8, 8],
   * i.e. about curvature^(2 strength), edges about curvature^-strength.
   * Range [0, 100], default 0.6; 0 = uniform, values above about 3 only
   * saturate the [1/8, 8] range. Larger = finer curved and coarser flat
   * regions, a larger RMS distance to the samples in the flat ones. The
   * smallest RMS is near 1/3 (error-optimal density goes with
   * curvature^(2/3)), where the flattest quarter's edges are only about
   * 1.5 times as long as the most curved quarter's; 0.6 gives about 2 times
   * (README, Limitations, has the measurements). */
  double granularity_strength = 0.6;

  /** \brief Topology learning (§2.2.2, §2.2.3): before a collapse, a vertex
   * in a degenerate region or farther from every sample than about two edge
   * lengths (a membrane over empty space) is cut out and the boundary cured
   * (spike, nasty vertex, needle eye); boundaries that meet are coalesced
   * (sphere test, corner, long side with zipping, triangular holes); each
   * time the mesh grew by 20 %, vertices whose normal stands across the plane
   * of the samples near them (membranes over narrow gaps, caps over tubes)
   * are cut out. The mesh then opens real holes, grows handles and splits
   * into separate parts. After growth, vertices off the samples are pruned
   * and small holes with samples inside are filled. Default on; off gives one
   * closed genus-0 surface (a membrane spans every opening). Costs about
   * 10 % of the time (bench/RESULTS.md: zipper bunny 2.00 s on, 1.79 s
   * off; raw scans 2.87 s, 2.61 s) and a kd-tree over the samples (about 60
   * bytes per sample). */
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

  /** \brief ε_acute: a triangle whose area is below this fraction of the
   * area of the equilateral triangle on its longest edge is acute-angled.
   * Range (0, 1), default 0.5 (paper). Larger = cut-out triggers earlier. */
  double epsilon_acute = 0.5;

  /** \brief n_degvalence: valence above which a vertex counts towards a
   * degenerate region. Range >= 3, default 8 (the paper gives no value). */
  std::uint32_t degenerate_valence = 8;

  /** \brief n_degacute: acute triangles at a vertex that count towards a
   * degenerate region. Range >= 1, default 4 (paper). */
  std::uint32_t degenerate_acute = 4;

  /** \brief n_degnb: a vertex starts a cut-out when more than this many of
   * its neighbours are suspicious too. Range >= 0, default 1 (paper). */
  std::uint32_t degenerate_neighbours = 1;

  /** \brief n_nastyacute: acute triangles that make a boundary vertex nasty
   * (deleted by curing). Range >= 1, default 4 (paper). */
  std::uint32_t nasty_acute = 4;

  /** \brief n_nastyval: valence above which a boundary vertex with
   * nasty_acute acute triangles is nasty. Range >= 2, default 3 (paper). */
  std::uint32_t nasty_valence = 3;

  /** \brief Rounds of the final fit, which moves the vertices to minimise the
   * squared distances from the samples to the mesh: each round finds every
   * sample's closest point on the mesh, then runs four Gauss-Seidel sweeps
   * moving each vertex along its normal (at most a quarter of an edge per
   * round) and by half its least-squares step across it. On noisy samples
   * (scattered about their local planes by more than a tenth of their
   * spacing) the moves along the normal are kept close to the neighbours'
   * moves, in proportion to the noise, and the moves across it shrink alike,
   * so the mesh averages the noise out instead of following it; clean
   * samples are fitted as they are. Range
   * [0, 100], default 6; 0 = off. Each round costs about one pass over the
   * samples (thinned to 3 per vertex). */
  std::uint32_t fit_iterations = 6;

  /** \brief Steps between two checks of the local Delaunay condition at the
   * winner's edges (edge flips keep triangles well shaped). 0 = no flips.
   * Range >= 0, default 5. Smaller costs more time per step and, measured on
   * the bunny, gives no better triangles (flips then undo the valence sweeps). */
  std::uint32_t flip_interval = 5;

  /** \brief Sharp features (§2.2.5, done after training): a vertex whose
   * two-ring faces form two or three planar groups whose normals differ by
   * more than feature_angle moves onto their crease line or corner, and
   * edges that cut across the crease are flipped to run along it. Off =
   * creases are rounded over about an edge length. Default on. */
  bool sharp_features = true;

  /** \brief Smallest angle between the planes of a crease, degrees. Range
   * (0, 180), default 35. Smaller = more creases found, and more risk of
   * sharpening a tightly curved smooth surface. */
  double feature_angle = 35.0;

  /** \brief Seed of the random sample order. The same seed and input give
   * the same mesh on every platform. */
  std::uint64_t seed = 1;

  /** \brief Checks every field. \return an empty string when valid, else one
   * sentence naming the first offending parameter and its valid range. */
  std::string
  validate() const;
};

} // namespace sgc
} // namespace pcl
