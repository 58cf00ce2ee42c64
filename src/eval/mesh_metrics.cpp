/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_sgc/mesh_metrics.h>
#include <pcl/console/print.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <numeric>
#include <sstream>
#include <utility>

namespace pcl {
namespace sgc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;
constexpr double kAngleTolerance = 1e-9;
// Radius, in mean edge lengths, of the surface patch the granularity metric
// measures each vertex's curvature over (QualityReport::flat_to_curved_edge_ratio).
constexpr double kCurvatureScale = 3.0;

// ---------------------------------------------------------------------------
// Shared combinatorial helpers.

/** Union-find with path halving and union by size. */
class DisjointSets {
public:
  explicit DisjointSets(std::size_t n) : parent_(n), size_(n, 1)
  {
    std::iota(parent_.begin(), parent_.end(), std::size_t{0});
  }

  std::size_t
  find(std::size_t x)
  {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }

  void
  unite(std::size_t a, std::size_t b)
  {
    a = find(a);
    b = find(b);
    if (a == b)
      return;
    if (size_[a] < size_[b])
      std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }

private:
  std::vector<std::size_t> parent_;
  std::vector<std::size_t> size_;
};

/** The faces whose three indices are in range; warns once about the others. */
std::vector<Triangle>
validFaces(const TriangleMesh& mesh)
{
  std::vector<Triangle> faces;
  faces.reserve(mesh.triangles.size());
  const std::size_t n = mesh.vertices.size();
  for (const Triangle& t : mesh.triangles)
    if (t[0] < n && t[1] < n && t[2] < n)
      faces.push_back(t);
  if (faces.size() != mesh.triangles.size())
    PCL_WARN("[pcl::sgc::mesh_metrics] ignoring %zu face(s) with out-of-range vertex indices\n",
             mesh.triangles.size() - faces.size());
  return faces;
}

/** One half-edge: slot k of face f runs from corner k to corner (k+1)%3. */
struct HalfEdge {
  std::uint64_t key;  ///< (min index << 32) | max index
  std::uint32_t face; ///< face index
  std::uint8_t slot;  ///< 0..2
  bool forward;       ///< traversed from the smaller to the larger index
};

/** Half-edges grouped by undirected edge: groups[i] = [begin, end) into half_edges. */
struct EdgeTable {
  std::vector<HalfEdge> half_edges;
  std::vector<std::pair<std::size_t, std::size_t>> groups;
};

std::uint32_t
edgeLow(const HalfEdge& h)
{
  return static_cast<std::uint32_t>(h.key >> 32);
}

std::uint32_t
edgeHigh(const HalfEdge& h)
{
  return static_cast<std::uint32_t>(h.key & 0xffffffffu);
}

/** Corner (3 * face + slot) of the half-edge's smaller / larger endpoint. */
std::size_t
cornerOfLow(const HalfEdge& h)
{
  const std::size_t start = 3 * std::size_t{h.face} + h.slot;
  const std::size_t end = 3 * std::size_t{h.face} + (h.slot + 1) % 3;
  return h.forward ? start : end;
}

std::size_t
cornerOfHigh(const HalfEdge& h)
{
  const std::size_t start = 3 * std::size_t{h.face} + h.slot;
  const std::size_t end = 3 * std::size_t{h.face} + (h.slot + 1) % 3;
  return h.forward ? end : start;
}

EdgeTable
buildEdgeTable(const std::vector<Triangle>& faces)
{
  EdgeTable table;
  table.half_edges.reserve(3 * faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    for (std::uint8_t k = 0; k < 3; ++k) {
      const std::uint32_t u = faces[f][k];
      const std::uint32_t v = faces[f][(k + 1) % 3];
      if (u == v)
        continue;
      const std::uint64_t key =
          (std::uint64_t{std::min(u, v)} << 32) | std::uint64_t{std::max(u, v)};
      table.half_edges.push_back({key, static_cast<std::uint32_t>(f), k, u < v});
    }
  }
  std::sort(
      table.half_edges.begin(), table.half_edges.end(), [](const HalfEdge& a, const HalfEdge& b) {
        return a.key != b.key ? a.key < b.key : a.face < b.face;
      });
  for (std::size_t begin = 0; begin < table.half_edges.size();) {
    std::size_t end = begin + 1;
    while (end < table.half_edges.size() &&
           table.half_edges[end].key == table.half_edges[begin].key)
      ++end;
    table.groups.emplace_back(begin, end);
    begin = end;
  }
  return table;
}

std::vector<bool>
referencedVertices(const std::vector<Triangle>& faces, std::size_t vertex_count)
{
  std::vector<bool> referenced(vertex_count, false);
  for (const Triangle& t : faces)
    for (const std::uint32_t v : t)
      referenced[v] = true;
  return referenced;
}

// ---------------------------------------------------------------------------
// Topology.

std::size_t
countNonManifoldVertices(const std::vector<Triangle>& faces, const EdgeTable& table)
{
  DisjointSets corners(3 * faces.size());
  for (const auto& [begin, end] : table.groups) {
    for (std::size_t i = begin + 1; i < end; ++i) {
      corners.unite(cornerOfLow(table.half_edges[begin]), cornerOfLow(table.half_edges[i]));
      corners.unite(cornerOfHigh(table.half_edges[begin]), cornerOfHigh(table.half_edges[i]));
    }
  }
  std::vector<std::pair<std::uint32_t, std::size_t>> vertex_fans;
  vertex_fans.reserve(3 * faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (std::size_t k = 0; k < 3; ++k)
      vertex_fans.emplace_back(faces[f][k], corners.find(3 * f + k));
  std::sort(vertex_fans.begin(), vertex_fans.end());
  vertex_fans.erase(std::unique(vertex_fans.begin(), vertex_fans.end()), vertex_fans.end());
  std::size_t non_manifold = 0;
  for (std::size_t i = 1; i < vertex_fans.size(); ++i)
    if (vertex_fans[i].first == vertex_fans[i - 1].first &&
        (i == 1 || vertex_fans[i - 2].first != vertex_fans[i].first))
      ++non_manifold;
  return non_manifold;
}

bool
isOriented(const EdgeTable& table)
{
  for (const auto& [begin, end] : table.groups)
    if (end - begin == 2 && table.half_edges[begin].forward == table.half_edges[begin + 1].forward)
      return false;
  return true;
}

/** Independent cycles (E - V + C) of the boundary-edge graph, attributed to the mesh
 * component (given by component_of_vertex) that contains each boundary-graph component. */
std::vector<std::size_t>
boundaryLoopsPerComponent(const EdgeTable& table,
                          std::size_t vertex_count,
                          const std::vector<std::size_t>& component_of_vertex,
                          std::size_t component_count)
{
  DisjointSets boundary(vertex_count);
  std::vector<bool> on_boundary(vertex_count, false);
  std::vector<std::uint32_t> boundary_edges;
  for (std::size_t g = 0; g < table.groups.size(); ++g) {
    const auto& [begin, end] = table.groups[g];
    if (end - begin != 1)
      continue;
    const HalfEdge& h = table.half_edges[begin];
    boundary.unite(edgeLow(h), edgeHigh(h));
    on_boundary[edgeLow(h)] = on_boundary[edgeHigh(h)] = true;
    boundary_edges.push_back(edgeLow(h));
  }
  // cycles = edges - vertices + graph components, accumulated per mesh component
  std::vector<long> cycles(component_count, 0);
  for (const std::uint32_t v : boundary_edges)
    ++cycles[component_of_vertex[v]];
  for (std::size_t v = 0; v < vertex_count; ++v) {
    if (!on_boundary[v])
      continue;
    --cycles[component_of_vertex[v]];
    if (boundary.find(v) == v)
      ++cycles[component_of_vertex[v]];
  }
  return {cycles.begin(), cycles.end()};
}

/** Per-component faces, vertices and edges; components given by component_of_vertex. */
std::vector<ComponentTopology>
componentCounts(const std::vector<Triangle>& faces,
                const EdgeTable& table,
                const std::vector<bool>& referenced,
                const std::vector<std::size_t>& component_of_vertex,
                std::size_t component_count)
{
  std::vector<ComponentTopology> components(component_count);
  std::vector<long> edges(component_count, 0);
  for (std::size_t v = 0; v < referenced.size(); ++v)
    if (referenced[v])
      ++components[component_of_vertex[v]].vertices;
  for (const Triangle& t : faces)
    ++components[component_of_vertex[t[0]]].faces;
  for (const auto& group : table.groups)
    ++edges[component_of_vertex[edgeLow(table.half_edges[group.first])]];
  for (std::size_t c = 0; c < component_count; ++c)
    components[c].euler = static_cast<long>(components[c].vertices) - edges[c] +
                          static_cast<long>(components[c].faces);
  return components;
}

// ---------------------------------------------------------------------------
// Quality.

/** Angle at a of the triangle (a, b, c), in radians; 0 for a zero-length side. */
double
angleAt(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d u = b - a;
  const Eigen::Vector3d v = c - a;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

std::array<double, 3>
faceAngles(const Points& vertices, const Triangle& t)
{
  const Eigen::Vector3d& a = vertices[t[0]];
  const Eigen::Vector3d& b = vertices[t[1]];
  const Eigen::Vector3d& c = vertices[t[2]];
  return {angleAt(a, b, c), angleAt(b, c, a), angleAt(c, a, b)};
}

bool
isDegenerate(const Points& vertices, const Triangle& t)
{
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
    return true;
  const Eigen::Vector3d& a = vertices[t[0]];
  const Eigen::Vector3d& b = vertices[t[1]];
  const Eigen::Vector3d& c = vertices[t[2]];
  const double longest =
      std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return !((b - a).cross(c - a).norm() > 1e-12 * longest);
}

std::size_t
countDuplicateFaces(const std::vector<Triangle>& faces)
{
  std::vector<Triangle> sorted = faces;
  for (Triangle& t : sorted)
    std::sort(t.begin(), t.end());
  std::sort(sorted.begin(), sorted.end());
  std::size_t duplicates = 0;
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i] == sorted[i - 1])
      ++duplicates;
  return duplicates;
}

/** Per face: true when not degenerate and every interior edge is locally Delaunay. */
std::vector<bool>
delaunayFaces(const std::vector<Triangle>& faces,
              const std::vector<std::array<double, 3>>& angles,
              const std::vector<bool>& degenerate,
              const EdgeTable& table)
{
  std::vector<bool> ok(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f)
    ok[f] = !degenerate[f];
  for (const auto& [begin, end] : table.groups) {
    if (end - begin != 2)
      continue;
    const HalfEdge& h0 = table.half_edges[begin];
    const HalfEdge& h1 = table.half_edges[begin + 1];
    const double opposite = angles[h0.face][(h0.slot + 2) % 3] + angles[h1.face][(h1.slot + 2) % 3];
    if (!(opposite <= kPi + kAngleTolerance))
      ok[h0.face] = ok[h1.face] = false;
  }
  return ok;
}

void
fillValenceStatistics(const EdgeTable& table,
                      const std::vector<bool>& referenced,
                      QualityReport& report)
{
  std::vector<std::size_t> valence(referenced.size(), 0);
  std::vector<bool> on_boundary(referenced.size(), false);
  for (const auto& [begin, end] : table.groups) {
    const HalfEdge& h = table.half_edges[begin];
    ++valence[edgeLow(h)];
    ++valence[edgeHigh(h)];
    if (end - begin == 1)
      on_boundary[edgeLow(h)] = on_boundary[edgeHigh(h)] = true;
  }
  std::size_t interior = 0, six = 0, outside = 0;
  for (std::size_t v = 0; v < referenced.size(); ++v) {
    if (!referenced[v])
      continue;
    if (report.valence_histogram.size() <= valence[v])
      report.valence_histogram.resize(valence[v] + 1, 0);
    ++report.valence_histogram[valence[v]];
    if (on_boundary[v])
      continue;
    ++interior;
    six += valence[v] == 6 ? 1 : 0;
    outside += (valence[v] < 5 || valence[v] > 7) ? 1 : 0;
  }
  report.valence6_fraction = interior ? static_cast<double>(six) / interior : kNaN;
  report.valence_outside_5_7_fraction = interior ? static_cast<double>(outside) / interior : kNaN;
}

double
meanEdgeLength(const Points& vertices, const EdgeTable& table)
{
  if (table.groups.empty())
    return kNaN;
  double sum = 0.0;
  for (const auto& group : table.groups) {
    const HalfEdge& h = table.half_edges[group.first];
    sum += (vertices[edgeLow(h)] - vertices[edgeHigh(h)]).norm();
  }
  return sum / static_cast<double>(table.groups.size());
}

double
fractionTrue(const std::vector<bool>& flags)
{
  if (flags.empty())
    return kNaN;
  return static_cast<double>(std::count(flags.begin(), flags.end(), true)) /
         static_cast<double>(flags.size());
}

// ---------------------------------------------------------------------------
// Distances.

Eigen::Vector3d
closestPointOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  if (!(length2 > 0.0))
    return a;
  const double t = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
  return a + t * ab;
}

/** Bounding-volume hierarchy over triangles answering exact closest-surface-distance queries. */
class TriangleBvh {
public:
  TriangleBvh(const Points& vertices, const std::vector<Triangle>& faces)
  {
    corners_.reserve(faces.size());
    for (const Triangle& t : faces)
      corners_.push_back({vertices[t[0]], vertices[t[1]], vertices[t[2]]});
    order_.resize(faces.size());
    std::iota(order_.begin(), order_.end(), std::uint32_t{0});
    centroids_.reserve(faces.size());
    for (const auto& c : corners_)
      centroids_.push_back((c[0] + c[1] + c[2]) / 3.0);
    if (faces.empty())
      return;
    nodes_.reserve(2 * faces.size() / kLeafSize + 2);
    nodes_.resize(1);
    build(0, 0, faces.size());
  }

  /** Squared distance from p to the closest triangle (infinity without triangles). */
  double
  squaredDistance(const Eigen::Vector3d& p) const
  {
    double best = std::numeric_limits<double>::infinity();
    if (nodes_.empty())
      return best;
    std::array<std::uint32_t, 128> stack{};
    std::size_t top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      if (node.box.squaredExteriorDistance(p) >= best)
        continue;
      if (node.count > 0) {
        best = std::min(best, leafSquaredDistance(node, p));
        continue;
      }
      pushChildrenNearFirst(node, p, stack, top);
    }
    return best;
  }

private:
  struct Node {
    Eigen::AlignedBox3d box;
    std::uint32_t first = 0; ///< leaf: first index into order_; inner: left child
    std::uint32_t count = 0; ///< leaf: triangle count; inner: 0 (right child = first + 1)
  };
  static constexpr std::size_t kLeafSize = 4;

  /** Fills nodes_[slot] with the subtree over order_[begin, end). */
  void
  build(std::size_t slot, std::size_t begin, std::size_t end)
  {
    Eigen::AlignedBox3d box, centroid_box;
    for (std::size_t i = begin; i < end; ++i) {
      for (const Eigen::Vector3d& c : corners_[order_[i]])
        box.extend(c);
      centroid_box.extend(centroids_[order_[i]]);
    }
    nodes_[slot].box = box;
    if (end - begin <= kLeafSize) {
      nodes_[slot].first = static_cast<std::uint32_t>(begin);
      nodes_[slot].count = static_cast<std::uint32_t>(end - begin);
      return;
    }
    Eigen::Index axis = 0;
    centroid_box.sizes().maxCoeff(&axis);
    const std::size_t mid = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + begin,
                     order_.begin() + mid,
                     order_.begin() + end,
                     [&](std::uint32_t a, std::uint32_t b) {
                       return centroids_[a][axis] < centroids_[b][axis];
                     });
    const std::size_t left = nodes_.size();
    nodes_.resize(left + 2);
    nodes_[slot].first = static_cast<std::uint32_t>(left);
    build(left, begin, mid);
    build(left + 1, mid, end);
  }

  double
  leafSquaredDistance(const Node& node, const Eigen::Vector3d& p) const
  {
    double best = std::numeric_limits<double>::infinity();
    for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
      const auto& c = corners_[order_[i]];
      best = std::min(best, (closestPointOnTriangle(p, c[0], c[1], c[2]) - p).squaredNorm());
    }
    return best;
  }

  void
  pushChildrenNearFirst(const Node& node,
                        const Eigen::Vector3d& p,
                        std::array<std::uint32_t, 128>& stack,
                        std::size_t& top) const
  {
    const std::uint32_t left = node.first;
    const std::uint32_t right = node.first + 1;
    const bool left_nearer =
        nodes_[left].box.squaredExteriorDistance(p) <= nodes_[right].box.squaredExteriorDistance(p);
    stack[top++] = left_nearer ? right : left;
    stack[top++] = left_nearer ? left : right;
  }

  std::vector<std::array<Eigen::Vector3d, 3>> corners_;
  std::vector<Eigen::Vector3d> centroids_;
  std::vector<std::uint32_t> order_;
  std::vector<Node> nodes_;
};

pcl::PointCloud<pcl::PointXYZ>::Ptr
toFloatCloud(const Points& points)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  for (const Eigen::Vector3d& p : points)
    cloud->push_back(pcl::PointXYZ(
        static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  return cloud;
}

/** Exact (double) distance from each query to its k-th nearest sample (k = 1 or 2), the
 * neighbour being found in the float kd-tree. NaN when there are fewer than k samples. */
std::vector<double>
distancesToKthNearest(const pcl::KdTreeFLANN<pcl::PointXYZ>& tree,
                      const Points& samples,
                      const Points& queries,
                      int k)
{
  std::vector<double> distances(queries.size(), kNaN);
  if (samples.size() < static_cast<std::size_t>(k))
    return distances;
  pcl::Indices indices(k);
  std::vector<float> squared(k);
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const Eigen::Vector3d& q = queries[i];
    const pcl::PointXYZ query(
        static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()));
    if (tree.nearestKSearch(query, k, indices, squared) == k)
      distances[i] = (samples[indices[k - 1]] - q).norm();
  }
  return distances;
}

double
rootMeanSquare(const std::vector<double>& values)
{
  if (values.empty())
    return kNaN;
  double sum = 0.0;
  for (const double v : values)
    sum += v * v;
  return std::sqrt(sum / static_cast<double>(values.size()));
}

double
maximum(const std::vector<double>& values)
{
  if (values.empty())
    return kNaN;
  double result = values.front();
  for (const double v : values)
    result = (v > result || std::isnan(v)) ? v : result;
  return result;
}

double
mean(const std::vector<double>& values)
{
  if (values.empty())
    return kNaN;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double
longestBoundingBoxEdge(const Points& samples)
{
  if (samples.empty())
    return kNaN;
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : samples)
    box.extend(p);
  return box.sizes().maxCoeff();
}

double
fractionAtMost(const std::vector<double>& values, double threshold)
{
  if (values.empty() || std::isnan(threshold))
    return kNaN;
  const auto within =
      std::count_if(values.begin(), values.end(), [threshold](double v) { return v <= threshold; });
  return static_cast<double>(within) / static_cast<double>(values.size());
}

// ---------------------------------------------------------------------------
// Output.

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
     << ",\"oriented\":" << (t.oriented ? "true" : "false") << ",\"per_component\":[";
  for (std::size_t i = 0; i < t.per_component.size(); ++i) {
    const ComponentTopology& c = t.per_component[i];
    os << (i ? "," : "") << "{\"faces\":" << c.faces << ",\"vertices\":" << c.vertices
       << ",\"boundary_loops\":" << c.boundary_loops << ",\"euler\":" << c.euler
       << ",\"genus\":" << c.genus << "}";
  }
  os << "]}";
}

void
writeQualityJson(std::ostream& os, const QualityReport& q)
{
  os << "{\"delaunay_fraction\":";
  writeNumber(os, q.delaunay_fraction);
  os << ",\"min_angle_30_fraction\":";
  writeNumber(os, q.min_angle_30_fraction);
  os << ",\"valence_histogram\":[";
  for (std::size_t i = 0; i < q.valence_histogram.size(); ++i)
    os << (i ? "," : "") << q.valence_histogram[i];
  os << "],\"valence6_fraction\":";
  writeNumber(os, q.valence6_fraction);
  os << ",\"valence_outside_5_7_fraction\":";
  writeNumber(os, q.valence_outside_5_7_fraction);
  os << ",\"mean_edge_length\":";
  writeNumber(os, q.mean_edge_length);
  os << ",\"flat_to_curved_edge_ratio\":";
  writeNumber(os, q.flat_to_curved_edge_ratio);
  os << ",\"degenerate_faces\":" << q.degenerate_faces
     << ",\"duplicate_faces\":" << q.duplicate_faces << "}";
}

void
writeDistanceJson(std::ostream& os, const DistanceReport& d)
{
  const std::pair<const char*, double> fields[] = {
      {"rms_samples_to_mesh", d.rms_samples_to_mesh},
      {"max_samples_to_mesh", d.max_samples_to_mesh},
      {"rms_mesh_to_samples", d.rms_mesh_to_samples},
      {"max_mesh_to_samples", d.max_mesh_to_samples},
      {"bbox_longest_edge", d.bbox_longest_edge},
      {"mean_sample_spacing", d.mean_sample_spacing},
      {"samples_within_tenth_spacing_fraction", d.samples_within_tenth_spacing_fraction}};
  os << "{";
  bool first = true;
  for (const auto& [name, value] : fields) {
    os << (first ? "" : ",") << "\"" << name << "\":";
    writeNumber(os, value);
    first = false;
  }
  os << "}";
}

} // namespace

Eigen::Vector3d
closestPointOnTriangle(const Eigen::Vector3d& p,
                       const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b,
                       const Eigen::Vector3d& c)
{
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double n2 = n.squaredNorm();
  if (n2 > 1e-20 * (b - a).squaredNorm() * (c - a).squaredNorm()) {
    const Eigen::Vector3d q = p - n * (n.dot(p - a) / n2);
    if (n.dot((b - a).cross(q - a)) >= 0.0 && n.dot((c - b).cross(q - b)) >= 0.0 &&
        n.dot((a - c).cross(q - c)) >= 0.0)
      return q;
  }
  // Outside the triangle (or degenerate): the closest point lies on the boundary.
  const Eigen::Vector3d candidates[] = {closestPointOnSegment(p, a, b),
                                        closestPointOnSegment(p, b, c),
                                        closestPointOnSegment(p, c, a)};
  const Eigen::Vector3d* best = &candidates[0];
  for (const Eigen::Vector3d& candidate : candidates)
    if ((candidate - p).squaredNorm() < (*best - p).squaredNorm())
      best = &candidate;
  return *best;
}

std::vector<double>
distancesToMesh(const Points& queries, const TriangleMesh& mesh)
{
  const std::vector<Triangle> faces = validFaces(mesh);
  std::vector<double> distances(queries.size(), kNaN);
  if (faces.empty())
    return distances;
  const TriangleBvh bvh(mesh.vertices, faces);
  for (std::size_t i = 0; i < queries.size(); ++i)
    distances[i] = std::sqrt(bvh.squaredDistance(queries[i]));
  return distances;
}

TopologyReport
computeTopology(const TriangleMesh& mesh)
{
  TopologyReport report;
  const std::vector<Triangle> faces = validFaces(mesh);
  const std::size_t n = mesh.vertices.size();
  const EdgeTable table = buildEdgeTable(faces);
  const std::vector<bool> referenced = referencedVertices(faces, n);

  DisjointSets connectivity(n);
  for (const Triangle& t : faces) {
    connectivity.unite(t[0], t[1]);
    connectivity.unite(t[0], t[2]);
  }
  std::vector<std::size_t> component_of_vertex(n, 0);
  std::vector<std::size_t> component_of_root(n, n);
  std::size_t component_count = 0;
  for (std::size_t v = 0; v < n; ++v) {
    if (!referenced[v]) {
      ++report.unreferenced_vertices;
      continue;
    }
    std::size_t& id = component_of_root[connectivity.find(v)];
    if (id == n)
      id = component_count++;
    component_of_vertex[v] = id;
  }

  report.components = component_count;
  report.per_component =
      componentCounts(faces, table, referenced, component_of_vertex, component_count);
  const std::vector<std::size_t> loops =
      boundaryLoopsPerComponent(table, n, component_of_vertex, component_count);
  for (std::size_t c = 0; c < component_count; ++c) {
    ComponentTopology& component = report.per_component[c];
    component.boundary_loops = loops[c];
    component.genus = (2 - component.euler - static_cast<long>(component.boundary_loops)) / 2;
    report.boundary_loops += component.boundary_loops;
    report.euler_characteristic += component.euler;
  }
  std::stable_sort(
      report.per_component.begin(),
      report.per_component.end(),
      [](const ComponentTopology& a, const ComponentTopology& b) { return a.faces > b.faces; });
  for (const auto& [begin, end] : table.groups)
    report.non_manifold_edges += end - begin > 2 ? 1 : 0;
  report.non_manifold_vertices = countNonManifoldVertices(faces, table);
  report.oriented = isOriented(table);
  return report;
}

/** Area-weighted mean of the values of the vertices order[i] taken from one
 * end of order until their weights add up to share; the vertex that crosses
 * share counts with the part of its weight that fits. */
double
weightedMeanOfShare(const std::vector<std::uint32_t>& order,
                    const std::vector<double>& weight,
                    const std::vector<double>& value,
                    double share,
                    bool from_back)
{
  double taken = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < order.size() && taken < share; ++i) {
    const std::uint32_t v = order[from_back ? order.size() - 1 - i : i];
    const double w = std::min(weight[v], share - taken);
    taken += w;
    sum += w * value[v];
  }
  return taken > 0.0 ? sum / taken : kNaN;
}

/** Each vertex's incident faces (compressed rows: faces first[v] to
 * first[v + 1] of incident), and per face its area vector, area and centroid;
 * per vertex a third of its faces' area. */
struct FaceIncidence {
  std::vector<std::size_t> first;
  std::vector<std::uint32_t> incident;
  std::vector<Eigen::Vector3d> area_vector, centroid;
  std::vector<double> area, vertex_area;
};

FaceIncidence
faceIncidence(const Points& vertices, const std::vector<Triangle>& faces)
{
  const std::size_t n = vertices.size();
  FaceIncidence fi;
  fi.first.assign(n + 1, 0);
  for (const Triangle& t : faces)
    for (const std::uint32_t v : t)
      ++fi.first[v + 1];
  std::partial_sum(fi.first.begin(), fi.first.end(), fi.first.begin());
  fi.incident.resize(fi.first.back());
  std::vector<std::size_t> fill(fi.first.begin(), fi.first.end() - 1);
  fi.area_vector.resize(faces.size());
  fi.centroid.resize(faces.size());
  fi.area.resize(faces.size());
  fi.vertex_area.assign(n, 0.0);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Triangle& t = faces[f];
    const Eigen::Vector3d& a = vertices[t[0]];
    fi.area_vector[f] = 0.5 * (vertices[t[1]] - a).cross(vertices[t[2]] - a);
    fi.area[f] = fi.area_vector[f].norm();
    fi.centroid[f] = (a + vertices[t[1]] + vertices[t[2]]) / 3.0;
    for (const std::uint32_t v : t) {
      fi.incident[fill[v]++] = static_cast<std::uint32_t>(f);
      fi.vertex_area[v] += fi.area[f] / 3.0;
    }
  }
  return fi;
}

/** Mean length of the distinct edges at each vertex; NaN for a vertex
 * without edges. */
std::vector<double>
meanIncidentEdgeLengths(const Points& vertices, const EdgeTable& table)
{
  std::vector<double> sum(vertices.size(), 0.0);
  std::vector<std::size_t> count(vertices.size(), 0);
  for (const auto& group : table.groups) {
    const HalfEdge& h = table.half_edges[group.first];
    const double length = (vertices[edgeLow(h)] - vertices[edgeHigh(h)]).norm();
    for (const std::uint32_t v : {edgeLow(h), edgeHigh(h)}) {
      sum[v] += length;
      ++count[v];
    }
  }
  for (std::size_t v = 0; v < sum.size(); ++v)
    sum[v] = count[v] > 0 ? sum[v] / static_cast<double>(count[v]) : kNaN;
  return sum;
}

/** 1 - |sum of area vectors| / sum of areas over the faces a breadth-first
 * walk from v reaches while their centroids lie within radius of v (v's own
 * faces always): 0 on a plane, whatever the mesh resolution. The stamps
 * (sized like the faces and vertices, reused across calls) mark what the walk
 * from v has seen. */
double
fixedScaleCurvature(const Points& vertices,
                    const std::vector<Triangle>& faces,
                    const FaceIncidence& fi,
                    std::uint32_t v,
                    double radius,
                    std::vector<std::size_t>& face_stamp,
                    std::vector<std::size_t>& vertex_stamp,
                    std::vector<std::uint32_t>& queue)
{
  Eigen::Vector3d sum_vector = Eigen::Vector3d::Zero();
  double sum_area = 0.0;
  queue.assign(1, v);
  vertex_stamp[v] = v;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t u = queue[head];
    for (std::size_t i = fi.first[u]; i < fi.first[u + 1]; ++i) {
      const std::uint32_t f = fi.incident[i];
      if (face_stamp[f] == v)
        continue;
      face_stamp[f] = v;
      if (u != v && (fi.centroid[f] - vertices[v]).norm() > radius)
        continue;
      sum_vector += fi.area_vector[f];
      sum_area += fi.area[f];
      for (const std::uint32_t corner : faces[f])
        if (vertex_stamp[corner] != v) {
          vertex_stamp[corner] = v;
          queue.push_back(corner);
        }
    }
  }
  return 1.0 - sum_vector.norm() / sum_area;
}

/** Mean incident edge length of the flattest over the most curved quarter of
 * the surface area, curvature measured at a fixed scale (see
 * QualityReport::flat_to_curved_edge_ratio). */
double
flatToCurvedEdgeRatio(const Points& vertices,
                      const std::vector<Triangle>& faces,
                      const EdgeTable& table,
                      double mean_edge_length)
{
  const std::size_t n = vertices.size();
  if (!(mean_edge_length > 0.0))
    return kNaN;
  const FaceIncidence fi = faceIncidence(vertices, faces);
  const std::vector<double> edge_length = meanIncidentEdgeLengths(vertices, table);
  std::vector<double> curvature(n, kNaN);
  std::vector<std::uint32_t> order;
  std::vector<std::size_t> face_stamp(faces.size(), n), vertex_stamp(n, n);
  std::vector<std::uint32_t> queue;
  for (std::uint32_t v = 0; v < n; ++v) {
    if (std::isnan(edge_length[v]) || !(fi.vertex_area[v] > 0.0))
      continue;
    curvature[v] = fixedScaleCurvature(vertices, faces, fi, v, kCurvatureScale * mean_edge_length,
                                       face_stamp, vertex_stamp, queue);
    order.push_back(v);
  }
  if (order.size() < 8)
    return kNaN;
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return curvature[a] < curvature[b];
  });
  double total_area = 0.0;
  for (const std::uint32_t v : order)
    total_area += fi.vertex_area[v];
  const double quarter = 0.25 * total_area;
  const double flat = weightedMeanOfShare(order, fi.vertex_area, edge_length, quarter, false);
  const double curved = weightedMeanOfShare(order, fi.vertex_area, edge_length, quarter, true);
  return curved > 0.0 ? flat / curved : kNaN;
}

QualityReport
computeQuality(const TriangleMesh& mesh)
{
  QualityReport report;
  const std::vector<Triangle> faces = validFaces(mesh);
  const EdgeTable table = buildEdgeTable(faces);

  std::vector<std::array<double, 3>> angles(faces.size());
  std::vector<bool> degenerate(faces.size());
  std::vector<bool> wide_angles(faces.size());
  const double min_angle = 30.0 * kPi / 180.0 - kAngleTolerance;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    angles[f] = faceAngles(mesh.vertices, faces[f]);
    degenerate[f] = isDegenerate(mesh.vertices, faces[f]);
    wide_angles[f] =
        !degenerate[f] && *std::min_element(angles[f].begin(), angles[f].end()) >= min_angle;
  }
  report.delaunay_fraction = fractionTrue(delaunayFaces(faces, angles, degenerate, table));
  report.min_angle_30_fraction = fractionTrue(wide_angles);
  fillValenceStatistics(table, referencedVertices(faces, mesh.vertices.size()), report);
  report.mean_edge_length = meanEdgeLength(mesh.vertices, table);
  report.flat_to_curved_edge_ratio =
      flatToCurvedEdgeRatio(mesh.vertices, faces, table, report.mean_edge_length);
  report.degenerate_faces =
      static_cast<std::size_t>(std::count(degenerate.begin(), degenerate.end(), true));
  report.duplicate_faces = countDuplicateFaces(faces);
  return report;
}

DistanceReport
computeDistances(const Points& samples, const TriangleMesh& mesh)
{
  DistanceReport report;
  const std::vector<double> to_mesh = distancesToMesh(samples, mesh);
  report.rms_samples_to_mesh = rootMeanSquare(to_mesh);
  report.max_samples_to_mesh = maximum(to_mesh);
  report.bbox_longest_edge = longestBoundingBoxEdge(samples);

  std::vector<double> to_samples(mesh.vertices.size(), kNaN);
  std::vector<double> spacing(samples.size(), kNaN);
  if (!samples.empty()) {
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud(toFloatCloud(samples));
    to_samples = distancesToKthNearest(tree, samples, mesh.vertices, 1);
    spacing = distancesToKthNearest(tree, samples, samples, 2);
  }
  report.rms_mesh_to_samples = rootMeanSquare(to_samples);
  report.max_mesh_to_samples = maximum(to_samples);
  report.mean_sample_spacing = mean(spacing);
  report.samples_within_tenth_spacing_fraction =
      fractionAtMost(to_mesh, 0.1 * report.mean_sample_spacing);
  return report;
}

namespace {

/** The sharp edges of truth: shared by two faces whose normals differ by
 * more than the feature angle (ends as pairs of vertex indices). */
std::vector<std::pair<std::uint32_t, std::uint32_t>>
sharpEdges(const TriangleMesh& truth, double feature_angle_degrees)
{
  const std::vector<Triangle> faces = validFaces(truth);
  const EdgeTable table = buildEdgeTable(faces);
  const auto normal = [&](std::uint32_t f) {
    const Points& v = truth.vertices;
    const Triangle& t = faces[f];
    return (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized().eval();
  };
  const double min_cosine = std::cos(feature_angle_degrees * kPi / 180.0);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const auto& [begin, end] : table.groups) {
    const HalfEdge& a = table.half_edges[begin];
    if (end - begin == 2 && normal(a.face).dot(normal(table.half_edges[begin + 1].face)) < min_cosine)
      edges.emplace_back(edgeLow(a), edgeHigh(a));
  }
  return edges;
}

/** The mesh's vertices, face centroids and edge midpoints. */
Points
meshPoints(const TriangleMesh& mesh, const std::vector<Triangle>& faces, const EdgeTable& table)
{
  Points points(mesh.vertices.begin(), mesh.vertices.end());
  for (const Triangle& t : faces)
    points.push_back((mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0);
  for (const auto& group : table.groups) {
    const HalfEdge& h = table.half_edges[group.first];
    points.push_back(0.5 * (mesh.vertices[edgeLow(h)] + mesh.vertices[edgeHigh(h)]));
  }
  return points;
}

/** The ends of the edges and points along them at most spacing apart. */
Points
pointsAlong(const Points& vertices,
            const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges,
            double spacing)
{
  Points points;
  for (const auto& [i, j] : edges) {
    const Eigen::Vector3d& a = vertices[i];
    const Eigen::Vector3d& b = vertices[j];
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int k = 0; k <= pieces; ++k)
      points.push_back(a + (b - a) * (static_cast<double>(k) / pieces));
  }
  return points;
}

/** Distance from each query to its nearest point. */
std::vector<double>
distancesToNearest(const Points& points, const Points& queries)
{
  if (points.empty())
    return std::vector<double>(queries.size(), kNaN);
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(toFloatCloud(points));
  return distancesToKthNearest(tree, points, queries, 1);
}

} // namespace

FeatureDistanceReport
computeFeatureDistances(const TriangleMesh& mesh,
                        const TriangleMesh& truth,
                        const Points& samples,
                        double feature_angle_degrees,
                        double band)
{
  FeatureDistanceReport r;
  const auto edges = sharpEdges(truth, feature_angle_degrees);
  r.feature_edges = edges.size();
  for (const auto& [i, j] : edges)
    r.feature_length += (truth.vertices[i] - truth.vertices[j]).norm();
  const std::vector<Triangle> faces = validFaces(mesh);
  const EdgeTable table = buildEdgeTable(faces);
  r.mean_edge_length = meanEdgeLength(mesh.vertices, table);
  const Points mesh_points = meshPoints(mesh, faces, table);
  const std::vector<double> to_truth = distancesToMesh(mesh_points, truth);
  r.max_mesh_to_truth = maximum(to_truth);
  r.rms_mesh_to_truth = rootMeanSquare(to_truth);
  r.max_feature_to_mesh = r.rms_feature_to_mesh = kNaN;
  r.max_mesh_to_truth_near_features = r.rms_mesh_to_truth_near_features = kNaN;
  if (!(r.mean_edge_length > 0.0))
    return r;
  const double reach = band * r.mean_edge_length;
  const Points along = pointsAlong(truth.vertices, edges, 0.25 * r.mean_edge_length);
  const std::vector<double> to_samples = distancesToNearest(samples, along);
  Points seen;
  for (std::size_t i = 0; i < along.size(); ++i)
    if (to_samples[i] <= reach)
      seen.push_back(along[i]);
  r.seen_feature_points = seen.size();
  r.unseen_feature_points = along.size() - seen.size();
  if (seen.empty())
    return r;
  const std::vector<double> to_mesh = distancesToMesh(seen, mesh);
  r.max_feature_to_mesh = maximum(to_mesh);
  r.rms_feature_to_mesh = rootMeanSquare(to_mesh);
  const std::vector<double> to_seen = distancesToNearest(seen, mesh_points);
  std::vector<double> near;
  for (std::size_t i = 0; i < mesh_points.size(); ++i)
    if (to_seen[i] <= reach)
      near.push_back(to_truth[i]);
  r.mesh_points_near_features = near.size();
  r.max_mesh_to_truth_near_features = maximum(near);
  r.rms_mesh_to_truth_near_features = rootMeanSquare(near);
  return r;
}

MeshEvaluation
evaluateMesh(const Points& samples, const TriangleMesh& mesh)
{
  return {computeTopology(mesh), computeQuality(mesh), computeDistances(samples, mesh)};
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
     << (t.oriented ? "oriented" : "NOT oriented") << "\n";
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
     << q.duplicate_faces << "\n";
  os << "distance: samples->mesh rms " << d.rms_samples_to_mesh << " max " << d.max_samples_to_mesh
     << "; mesh->samples rms " << d.rms_mesh_to_samples << " max " << d.max_mesh_to_samples << "\n";
  os << "  bbox longest edge " << d.bbox_longest_edge << ", mean sample spacing "
     << d.mean_sample_spacing << ", samples within 0.1 spacing "
     << d.samples_within_tenth_spacing_fraction << "\n";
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
