/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/* evaluateMesh() and the reports as JSON and text. */
#include <pcl_sgc/mesh_metrics.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <utility>

namespace pcl {
namespace sgc {
namespace {

void
writeNumber(std::ostream& os, double value)
{
  if (std::isfinite(value))
    os << value;
  else
    os << "null";
}

void
writeTopologyJson(std::ostream& os, const TopologyReport& t)
{
  os << "{\"components\":" << t.components << ",\"boundary_loops\":" << t.boundary_loops
     << ",\"non_manifold_edges\":" << t.non_manifold_edges
     << ",\"non_manifold_vertices\":" << t.non_manifold_vertices
     << ",\"unreferenced_vertices\":" << t.unreferenced_vertices
     << ",\"euler_characteristic\":" << t.euler_characteristic
     << ",\"oriented\":" << (t.oriented ? "true" : "false")
     << ",\"small_components\":" << t.small_components
     << ",\"largest_genus\":" << t.largest_genus << ",\"per_component\":[";
  for (std::size_t i = 0; i < t.per_component.size(); ++i) {
    const ComponentTopology& c = t.per_component[i];
    os << (i ? "," : "") << "{\"faces\":" << c.faces << ",\"vertices\":" << c.vertices
       << ",\"boundary_loops\":" << c.boundary_loops << ",\"euler\":" << c.euler
       << ",\"genus\":" << c.genus << "}";
  }
  os << "]}";
}

/** Writes "name":value for each field, comma-separated; a comma also before the
 * first field unless opening is set. */
void
writeNumberFields(std::ostream& os,
                  std::initializer_list<std::pair<const char*, double>> fields,
                  bool opening)
{
  for (const auto& [name, value] : fields) {
    os << (opening ? "" : ",") << "\"" << name << "\":";
    writeNumber(os, value);
    opening = false;
  }
}

void
writeQualityJson(std::ostream& os, const QualityReport& q)
{
  os << "{";
  writeNumberFields(os,
                    {{"delaunay_fraction", q.delaunay_fraction},
                     {"min_angle_30_fraction", q.min_angle_30_fraction}},
                    true);
  os << ",\"valence_histogram\":[";
  for (std::size_t i = 0; i < q.valence_histogram.size(); ++i)
    os << (i ? "," : "") << q.valence_histogram[i];
  os << "]";
  writeNumberFields(os,
                    {{"valence6_fraction", q.valence6_fraction},
                     {"valence_outside_5_7_fraction", q.valence_outside_5_7_fraction},
                     {"mean_edge_length", q.mean_edge_length},
                     {"flat_to_curved_edge_ratio", q.flat_to_curved_edge_ratio}},
                    false);
  os << ",\"degenerate_faces\":" << q.degenerate_faces
     << ",\"duplicate_faces\":" << q.duplicate_faces;
  writeNumberFields(os,
                    {{"dihedral_median_degrees", q.dihedral_median_degrees},
                     {"dihedral_p90_degrees", q.dihedral_p90_degrees}},
                    false);
  os << "}";
}

void
writeDistanceJson(std::ostream& os, const DistanceReport& d)
{
  os << "{";
  writeNumberFields(os,
                    {{"rms_samples_to_mesh", d.rms_samples_to_mesh},
                     {"max_samples_to_mesh", d.max_samples_to_mesh},
                     {"rms_mesh_to_samples", d.rms_mesh_to_samples},
                     {"max_mesh_to_samples", d.max_mesh_to_samples},
                     {"bbox_longest_edge", d.bbox_longest_edge},
                     {"mean_sample_spacing", d.mean_sample_spacing},
                     {"samples_within_tenth_spacing_fraction",
                      d.samples_within_tenth_spacing_fraction}},
                    true);
  os << "}";
}

void
writeSelfIntersectionsJson(std::ostream& os, const SelfIntersectionReport& r)
{
  os << "{\"face_pairs\":" << r.face_pairs << ",\"faces\":" << r.faces
     << ",\"skipped_faces\":" << r.skipped_faces << ",\"pairs\":[";
  for (std::size_t i = 0; i < r.pairs.size(); ++i)
    os << (i ? "," : "") << "[" << r.pairs[i][0] << "," << r.pairs[i][1] << "]";
  os << "]}";
}

void
writeViewJson(std::ostream& os, const ViewReport& v)
{
  os << "{\"sensor_origin\":[";
  writeNumber(os, v.sensor_origin.x());
  os << ",";
  writeNumber(os, v.sensor_origin.y());
  os << ",";
  writeNumber(os, v.sensor_origin.z());
  os << "],\"edge_on_faces\":" << v.edge_on_faces;
  writeNumberFields(os, {{"edge_on_area_fraction", v.edge_on_area_fraction}}, false);
  os << "}";
}

} // namespace

MeshEvaluation
evaluateMesh(const Points& samples, const TriangleMesh& mesh, const MetricsOptions& options)
{
  return {computeTopology(mesh),
          computeQuality(mesh, options),
          computeDistances(samples, mesh, options),
          findSelfIntersections(mesh, MeshEvaluation::kListedSelfIntersections, options.threads),
          std::nullopt};
}

MeshEvaluation
evaluateMesh(const Points& samples,
             const TriangleMesh& mesh,
             const Eigen::Vector3d& sensor_origin,
             const MetricsOptions& options)
{
  MeshEvaluation evaluation = evaluateMesh(samples, mesh, options);
  evaluation.view = computeView(mesh, sensor_origin);
  return evaluation;
}

std::string
toJson(const MeshEvaluation& evaluation)
{
  std::ostringstream os;
  os << std::setprecision(12);
  os << "{\"topology\":";
  writeTopologyJson(os, evaluation.topology);
  os << ",\"quality\":";
  writeQualityJson(os, evaluation.quality);
  os << ",\"distance\":";
  writeDistanceJson(os, evaluation.distance);
  os << ",\"self_intersections\":";
  writeSelfIntersectionsJson(os, evaluation.self_intersections);
  if (evaluation.view) {
    os << ",\"view\":";
    writeViewJson(os, *evaluation.view);
  }
  os << "}";
  return os.str();
}

std::string
toText(const MeshEvaluation& evaluation)
{
  const TopologyReport& t = evaluation.topology;
  const QualityReport& q = evaluation.quality;
  const DistanceReport& d = evaluation.distance;
  constexpr std::size_t kListedComponents = 5;
  std::ostringstream os;
  os << std::setprecision(6);
  os << "topology: " << t.components << " component(s), euler " << t.euler_characteristic << ", "
     << t.boundary_loops << " boundary loop(s), " << t.non_manifold_edges
     << " non-manifold edge(s), " << t.non_manifold_vertices << " non-manifold vertex(es), "
     << t.unreferenced_vertices << " unreferenced vertex(es), "
     << (t.oriented ? "oriented" : "NOT oriented") << ", " << t.small_components
     << " component(s) under 1 % of the faces, largest genus " << t.largest_genus << "\n";
  for (std::size_t i = 0; i < std::min(t.per_component.size(), kListedComponents); ++i) {
    const ComponentTopology& c = t.per_component[i];
    os << "  component " << i << ": " << c.faces << " faces, " << c.vertices << " vertices, "
       << c.boundary_loops << " boundary loop(s), euler " << c.euler << ", genus " << c.genus
       << "\n";
  }
  if (t.per_component.size() > kListedComponents)
    os << "  ... " << t.per_component.size() - kListedComponents << " more component(s)\n";
  os << "quality: delaunay " << q.delaunay_fraction << ", min angle >= 30deg "
     << q.min_angle_30_fraction << ", valence 6 " << q.valence6_fraction
     << ", valence outside [5,7] " << q.valence_outside_5_7_fraction << ", mean edge "
     << q.mean_edge_length << ", flat/curved edge " << q.flat_to_curved_edge_ratio
     << ", degenerate " << q.degenerate_faces << ", duplicate "
     << q.duplicate_faces << ", dihedral median " << q.dihedral_median_degrees << "deg p90 "
     << q.dihedral_p90_degrees << "deg\n";
  os << "distance: samples->mesh rms " << d.rms_samples_to_mesh << " max " << d.max_samples_to_mesh
     << "; mesh->samples rms " << d.rms_mesh_to_samples << " max " << d.max_mesh_to_samples << "\n";
  os << "  bbox longest edge " << d.bbox_longest_edge << ", mean sample spacing "
     << d.mean_sample_spacing << ", samples within 0.1 spacing "
     << d.samples_within_tenth_spacing_fraction << "\n";
  const SelfIntersectionReport& s = evaluation.self_intersections;
  os << "self-intersections: " << s.face_pairs << " face pair(s) over " << s.faces << " face(s), "
     << s.skipped_faces << " degenerate or invalid face(s) not tested";
  for (std::size_t i = 0; i < s.pairs.size(); ++i)
    os << (i ? " " : "; first ") << s.pairs[i][0] << "/" << s.pairs[i][1];
  os << "\n";
  if (evaluation.view) {
    const ViewReport& v = *evaluation.view;
    os << "view from " << v.sensor_origin.x() << "," << v.sensor_origin.y() << ","
       << v.sensor_origin.z() << ": " << v.edge_on_faces
       << " face(s) seen within 10deg of edge-on, area fraction " << v.edge_on_area_fraction
       << "\n";
  }
  return os.str();
}

std::string
toText(const FeatureDistanceReport& r)
{
  const double h = r.mean_edge_length;
  std::ostringstream os;
  os << std::setprecision(4);
  os << "truth: " << r.feature_edges << " sharp edge(s), length " << r.feature_length << ", "
     << r.seen_feature_points << " point(s) along them seen, " << r.unseen_feature_points
     << " unseen; mean edge " << h << "\n";
  os << "  seen features->mesh max " << r.max_feature_to_mesh << " (" << r.max_feature_to_mesh / h
     << " edges), rms " << r.rms_feature_to_mesh << " (" << r.rms_feature_to_mesh / h
     << " edges); mesh->truth near them (" << r.mesh_points_near_features << " points) max "
     << r.max_mesh_to_truth_near_features << " (" << r.max_mesh_to_truth_near_features / h
     << " edges), rms " << r.rms_mesh_to_truth_near_features << " ("
     << r.rms_mesh_to_truth_near_features / h << " edges)\n";
  os << "  mesh->truth everywhere max " << r.max_mesh_to_truth << " (" << r.max_mesh_to_truth / h
     << " edges), rms " << r.rms_mesh_to_truth << " (" << r.rms_mesh_to_truth / h << " edges)\n";
  return os.str();
}

} // namespace sgc
} // namespace pcl
