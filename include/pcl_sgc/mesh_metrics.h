/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_sgc/self_intersections.h>
#include <pcl_sgc/types.h>

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

/** \file mesh_metrics.h
 * Evaluation of a reconstructed triangle mesh: topology (components, boundary
 * loops, manifoldness, orientation, genus), triangle quality (Delaunay
 * criterion, angles, valences) and geometric fidelity to the input samples
 * (exact point-to-triangle distances in both directions), and how the mesh
 * looks from the sensor that scanned it (faces seen edge-on).
 *
 * Conventions shared by all functions:
 *  - A face whose index is out of range (>= vertices.size()) is ignored and
 *    reported once with PCL_WARN.
 *  - An "edge" is an unordered pair of distinct vertex indices used by a face;
 *    a face with a repeated index contributes only its non-loop edges.
 *  - An edge with exactly one face is a boundary edge, with exactly two faces an
 *    interior edge, with more than two faces a non-manifold edge.
 *  - Undefined values (e.g. a mean over an empty set) are quiet NaN; toJson()
 *    writes them as null. */

namespace pcl {
namespace sgc {

/** \brief Topology of one connected component (faces connected through shared vertices). */
struct ComponentTopology {
  std::size_t faces = 0;          ///< number of faces in the component
  std::size_t vertices = 0;       ///< number of distinct vertices referenced by those faces
  std::size_t boundary_loops = 0; ///< independent cycles of the component's boundary-edge graph
  long euler = 0;                 ///< Euler characteristic V - E + F of the component
  /** \brief (2 - euler - boundary_loops) / 2; the genus when the component is an
   * orientable manifold, otherwise only indicative. */
  long genus = 0;
};

/** \brief Whole-mesh topology summary. */
struct TopologyReport {
  /** \brief Connected components, two faces being connected when they share a vertex. */
  std::size_t components = 0;
  /** \brief Independent cycles of the boundary-edge graph (E_b - V_b + C_b): the number of
   * boundary loops for a manifold boundary; two loops touching at a vertex count as two. */
  std::size_t boundary_loops = 0;
  std::size_t non_manifold_edges = 0; ///< edges shared by more than two faces
  /** \brief Vertices whose incident faces form more than one fan, a fan being a group of
   * incident faces connected through edges that contain the vertex. */
  std::size_t non_manifold_vertices = 0;
  std::size_t unreferenced_vertices = 0; ///< vertices used by no (valid) face
  /** \brief V - E + F over the whole mesh, V counting referenced vertices only. */
  long euler_characteristic = 0;
  /** \brief One entry per component, sorted by decreasing face count. */
  std::vector<ComponentTopology> per_component;
  /** \brief Components holding under 1 % of the (valid) faces: fragments and lace. */
  std::size_t small_components = 0;
  /** \brief The largest ComponentTopology::genus over the components; 0 without faces. */
  long largest_genus = 0;
  /** \brief True when every interior edge is traversed in opposite directions by its two
   * faces (boundary and non-manifold edges are not considered). */
  bool oriented = true;
};

/** \brief Triangle-quality summary. */
struct QualityReport {
  /** \brief Fraction of faces (0..1) whose interior edges all have opposite angles summing
   * to at most 180 degrees (+1e-9 rad); boundary and non-manifold edges count as satisfied,
   * degenerate faces as not satisfied. */
  double delaunay_fraction = 0.0;
  /** \brief Fraction of faces (0..1) whose three angles are all >= 30 degrees (-1e-9 rad). */
  double min_angle_30_fraction = 0.0;
  /** \brief valence_histogram[k] = number of referenced vertices (boundary ones included)
   * with k distinct edge neighbours. */
  std::vector<std::size_t> valence_histogram;
  /** \brief Fraction (0..1) of interior vertices (on no boundary edge) with valence 6. */
  double valence6_fraction = 0.0;
  /** \brief Fraction (0..1) of interior vertices (on no boundary edge) with valence < 5 or > 7. */
  double valence_outside_5_7_fraction = 0.0;
  double mean_edge_length = 0.0; ///< mean length of the distinct edges, input units
  /** \brief Granularity: how much longer the edges are where the surface is
   * flat than where it is curved. Dimensionless, > 0; 1 = the same resolution
   * everywhere, 2 = edges twice as long in the flattest quarter of the surface
   * as in the most curved quarter.
   *
   * Curvature is measured at a fixed geometric scale, so that refining a
   * region does not change how curved it looks: with h the mean edge length
   * above and R = 3 h, a vertex's curvature is 1 - |sum a_f n_f| / sum a_f
   * over the faces f (area a_f, unit normal n_f) reached by a breadth-first
   * walk over faces from the vertex that keeps to faces whose centroid lies
   * within the Euclidean distance R of it (its own faces always count). It is
   * 0 on a plane and (1 - cos(R/rho)) / 2, about (R/rho)^2 / 4, on a sphere of
   * radius rho. The vertices with at least one edge and non-zero area are
   * ranked by it (ties in index order) and each carries a third of its
   * incident faces' area; the flattest and the most curved quarter of the
   * total area are taken from the two ends of the ranking (the vertex that
   * crosses a quarter counts with the fitting part of its area). The value is
   * the area-weighted mean, over the flattest quarter, of each vertex's mean
   * incident edge length, divided by the same over the most curved quarter.
   * Cost O(vertices x faces within R). NaN for fewer than 8 such vertices or
   * no edge of non-zero length. */
  double flat_to_curved_edge_ratio = 0.0;
  /** \brief Faces with a repeated index or (numerically) collinear corners:
   * |cross| <= 1e-12 * longest_edge^2. */
  std::size_t degenerate_faces = 0;
  /** \brief Faces using the same three vertices as an earlier face (any order or orientation). */
  std::size_t duplicate_faces = 0;
  /** \brief Median of dihedralAngles(), degrees: 0 on a smooth fine mesh, tens of
   * degrees on a crumpled one; NaN without interior edge. */
  double dihedral_median_degrees = 0.0;
  /** \brief 90th percentile of dihedralAngles(), degrees (linear interpolation
   * between order statistics, as the median); NaN without interior edge. */
  double dihedral_p90_degrees = 0.0;
};

/** \brief How the mesh looks from the sensor that scanned it (computeView()). */
struct ViewReport {
  Eigen::Vector3d sensor_origin = Eigen::Vector3d::Zero(); ///< where the sensor stands
  /** \brief Faces seen within 10 degrees of edge-on: the angle between the face's
   * normal line and the ray from the sensor to its centroid exceeds 80 degrees.
   * On a depth frame these are the shards spanning depth jumps. Degenerate
   * faces are not counted. */
  std::size_t edge_on_faces = 0;
  /** \brief Fraction (0..1) of the mesh area in those faces; NaN for zero area. */
  double edge_on_area_fraction = 0.0;
};

/** \brief Geometric fidelity between the input samples and the mesh. */
struct DistanceReport {
  /** \brief Root mean square of the exact distance from each sample to the closest point of
   * the mesh surface, input units. */
  double rms_samples_to_mesh = 0.0;
  double max_samples_to_mesh = 0.0; ///< largest sample-to-surface distance, input units
  /** \brief Root mean square of the distance from each mesh vertex to its nearest sample,
   * input units. */
  double rms_mesh_to_samples = 0.0;
  double max_mesh_to_samples = 0.0; ///< largest vertex-to-nearest-sample distance, input units
  double bbox_longest_edge = 0.0;   ///< longest edge of the samples' axis-aligned bounding box
  /** \brief Mean distance from each sample to its nearest other sample, input units. */
  double mean_sample_spacing = 0.0;
  /** \brief Fraction (0..1) of samples whose distance to the mesh is <= 0.1 * mean_sample_spacing.
   */
  double samples_within_tenth_spacing_fraction = 0.0;
};

/** \brief How closely a mesh follows the sharp edges and corners of a
 * ground-truth surface (computeFeatureDistances()). Distances in input units. */
struct FeatureDistanceReport {
  /** \brief Edges of the truth shared by two faces whose normals differ by
   * more than the feature angle. */
  std::size_t feature_edges = 0;
  double feature_length = 0.0;   ///< total length of those edges
  double mean_edge_length = 0.0; ///< of the mesh's distinct edges
  /** \brief Points along the feature edges (their ends and points at most a
   * quarter of the mesh's mean edge length apart) with a sample within band
   * mean edge lengths: the scan saw them. */
  std::size_t seen_feature_points = 0;
  std::size_t unseen_feature_points = 0; ///< the other points along the feature edges
  /** \brief Largest distance from a seen feature point to the mesh: how far
   * the mesh rounds off or misses an edge or corner; NaN when none is seen. */
  double max_feature_to_mesh = 0.0;
  double rms_feature_to_mesh = 0.0; ///< RMS of the same distances
  /** \brief Points of the mesh (its vertices, edge midpoints and face
   * centroids) within band mean edge lengths of a seen feature point. */
  std::size_t mesh_points_near_features = 0;
  /** \brief Largest distance from those mesh points to the truth surface:
   * how far the mesh stands off the truth along its edges and corners; NaN
   * when there are none. It cannot exceed band mean edge lengths (the feature
   * points lie on the truth), so it tells only values below that apart. */
  double max_mesh_to_truth_near_features = 0.0;
  double rms_mesh_to_truth_near_features = 0.0; ///< RMS of the same distances
  /** \brief Largest distance from any mesh point (as above) to the truth surface. */
  double max_mesh_to_truth = 0.0;
  double rms_mesh_to_truth = 0.0; ///< RMS of the same distances
};

/** \brief Everything evaluateMesh() measures. A mesh is clean when it has
 * no non-manifold edge (topology) and no self-intersecting face pair
 * (self_intersections). */
struct MeshEvaluation {
  TopologyReport topology; ///< combinatorial topology
  QualityReport quality;   ///< triangle and valence quality
  DistanceReport distance; ///< two-sided distances to the samples
  /** \brief Exact self-intersections (findSelfIntersections()), the first
   * kListedSelfIntersections pairs listed. */
  SelfIntersectionReport self_intersections;
  /** \brief Set when a sensor origin is given to evaluateMesh(). */
  std::optional<ViewReport> view;
  static constexpr std::size_t kListedSelfIntersections = 10;
};

/** \brief How the metrics are computed; the results do not depend on it. */
struct MetricsOptions {
  /** \brief Threads the loops over samples, vertices and faces run on
   * (0 = every core, PCL's *OMP convention). Each point or face writes its
   * own result and every sum is taken afterwards in index order, so any
   * number gives the same report, bit for bit. */
  unsigned threads = 0;
};

/** \brief Closest point of the (solid) triangle abc to p. A degenerate triangle is handled
 * as the union of its three edges. */
Eigen::Vector3d
closestPointOnTriangle(const Eigen::Vector3d& p,
                       const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b,
                       const Eigen::Vector3d& c);

/** \brief Exact distance from each query point to the surface of mesh (an AABB tree over the
 * triangles is built once), the queries shared out over threads threads (0 = every core;
 * the distances are the same for any number). All distances are NaN when the mesh has no
 * valid face. */
std::vector<double>
distancesToMesh(const Points& queries, const TriangleMesh& mesh, unsigned threads = 0);

/** \brief Components, boundary loops, manifoldness, orientation and Euler characteristic. */
TopologyReport
computeTopology(const TriangleMesh& mesh);

/** \brief Delaunay and angle criteria, valences, edge length, degenerate and duplicate
 * faces, dihedral angle percentiles. */
QualityReport
computeQuality(const TriangleMesh& mesh, const MetricsOptions& options = MetricsOptions());

/** \brief The angle between the normals of the two faces of each interior edge,
 * degrees in [0, 180], one per edge in edge order. Only edges with exactly two
 * faces, neither degenerate, count; the angle is taken with the two faces
 * oriented alike across the edge (so an inconsistently oriented pair gives the
 * same angle as a consistent one): 0 on a plane, 90 across a cube's edge. */
std::vector<double>
dihedralAngles(const TriangleMesh& mesh);

/** \brief Faces seen (nearly) edge-on from the sensor at sensor_origin. */
ViewReport
computeView(const TriangleMesh& mesh, const Eigen::Vector3d& sensor_origin);

/** \brief Two-sided distances between samples and mesh, and sample-spacing statistics. */
DistanceReport
computeDistances(const Points& samples,
                 const TriangleMesh& mesh,
                 const MetricsOptions& options = MetricsOptions());

/** \brief computeTopology(), computeQuality(), computeDistances() and
 * findSelfIntersections() together. */
MeshEvaluation
evaluateMesh(const Points& samples,
             const TriangleMesh& mesh,
             const MetricsOptions& options = MetricsOptions());

/** \brief evaluateMesh() and computeView() from sensor_origin. */
MeshEvaluation
evaluateMesh(const Points& samples,
             const TriangleMesh& mesh,
             const Eigen::Vector3d& sensor_origin,
             const MetricsOptions& options = MetricsOptions());

/** \brief Distances between the mesh and a ground-truth surface along the
 * truth's sharp edges and corners, where the scan saw them, and everywhere: a
 * mesh that rounds a crease off stands away from the truth along it.
 * \param mesh the mesh to score
 * \param truth the true surface (oriented faces: a face's normal follows
 *        its corners' order)
 * \param samples the points the mesh was made from: a feature point with no
 *        sample near it is not scored (the scanner did not see it)
 * \param feature_angle_degrees smallest angle between the normals of a truth
 *        edge's two faces for the edge to count as sharp, in (0, 180); 30 is
 *        usual
 * \param band how near a feature point a sample must be to see it, and a
 *        mesh point to count as near it, in mean edge lengths of the mesh,
 *        > 0; 1 is usual
 * The defaults, 30 degrees and a band of 1, are what pcl_sgc_evaluate and
 * pcl_sgc_benchmark use. Cost O((mesh points + feature points) log(truth faces + samples)). */
FeatureDistanceReport
computeFeatureDistances(const TriangleMesh& mesh,
                        const TriangleMesh& truth,
                        const Points& samples,
                        double feature_angle_degrees = 30.0,
                        double band = 1.0,
                        const MetricsOptions& options = MetricsOptions());

/** \brief The feature report as three lines of text; distances also in mean
 * edge lengths of the mesh. */
std::string
toText(const FeatureDistanceReport& report);

/** \brief The evaluation as one JSON object (non-finite numbers written as null). */
std::string
toJson(const MeshEvaluation& evaluation);

/** \brief The evaluation as a compact human-readable block (several lines). */
std::string
toText(const MeshEvaluation& evaluation);

} // namespace sgc
} // namespace pcl
