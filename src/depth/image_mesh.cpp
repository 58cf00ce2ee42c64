/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "image_mesh.h"
#include "mesh/triangle_components.h"

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>
#include <vector>

namespace pcl {
namespace sgc {
namespace depth {

namespace {

/** An undirected edge as one key: the smaller vertex in the high half. */
std::uint64_t
edgeKey(std::uint32_t a, std::uint32_t b)
{
  return a < b ? (std::uint64_t(a) << 32) | b : (std::uint64_t(b) << 32) | a;
}

/** Twice the signed area of a face in the image. */
double
imageArea(const Points& v, const Triangle& t)
{
  const Eigen::Vector3d a = v[t[1]] - v[t[0]], b = v[t[2]] - v[t[0]];
  return a.x() * b.y() - a.y() * b.x();
}

/** Whether the edge between image mesh vertices a and b (u, v, w) spans a
 * depth jump (see cutAtJumps()). */
bool
edgeCrossesJump(const DepthField& f, const JumpRule& rule, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const double length = std::hypot(b.x() - a.x(), b.y() - a.y());
  const auto unit = [&](const Eigen::Vector3d& p) {
    const long u = std::clamp(std::lround(p.x()), 0l, long(f.width) - 1);
    const long v = std::clamp(std::lround(p.y()), 0l, long(f.height) - 1);
    return double(f.unit[f.index(std::uint32_t(u), std::uint32_t(v))]);
  };
  return rule.apart(a.z(), unit(a), b.z(), unit(b), std::max(1.0, length));
}

} // namespace

std::size_t
unfoldImageMesh(TriangleMesh& mesh)
{
  std::vector<std::vector<std::uint32_t>> neighbours(mesh.vertices.size());
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      neighbours[t[k]].push_back(t[(k + 1) % 3]);
      neighbours[t[k]].push_back(t[(k + 2) % 3]);
    }
  std::size_t positive = 0;
  for (const Triangle& t : mesh.triangles)
    positive += imageArea(mesh.vertices, t) > 0 ? 1 : 0;
  const double sense = 2 * positive >= mesh.triangles.size() ? 1.0 : -1.0;
  auto foldedCorners = [&]() {
    std::vector<std::uint32_t> corners;
    for (const Triangle& t : mesh.triangles)
      if (!(sense * imageArea(mesh.vertices, t) > 0))
        corners.insert(corners.end(), t.begin(), t.end());
    return corners;
  };
  // Relaxing a fold's corners usually opens it; it can also fold a
  // neighbour, so the best state seen is kept.
  std::vector<std::uint32_t> folded = foldedCorners();
  Points best = mesh.vertices;
  std::size_t best_folds = folded.size();
  for (int round = 0; round < 20 && !folded.empty(); ++round) {
    for (const std::uint32_t v : folded) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const std::uint32_t n : neighbours[v])
        mean += mesh.vertices[n];
      mesh.vertices[v] = mean / double(neighbours[v].size());
    }
    folded = foldedCorners();
    if (folded.size() < best_folds) {
      best = mesh.vertices;
      best_folds = folded.size();
    }
  }
  mesh.vertices.swap(best);
  folded = foldedCorners();
  if (folded.empty())
    return 0;
  // What stays folded goes with every face at its corners: a small hole
  // instead of faces lying over each other.
  std::vector<char> at_fold(mesh.vertices.size(), 0);
  for (const std::uint32_t v : folded)
    at_fold[v] = 1;
  const std::size_t before = mesh.triangles.size();
  mesh.triangles.erase(std::remove_if(mesh.triangles.begin(), mesh.triangles.end(),
                                      [&](const Triangle& t) { return at_fold[t[0]] || at_fold[t[1]] || at_fold[t[2]]; }),
                       mesh.triangles.end());
  return before - mesh.triangles.size();
}

std::size_t
cutAtJumps(const DepthField& field, const JumpRule& rule, TriangleMesh& mesh)
{
  auto edgeCrosses = [&](std::uint32_t a, std::uint32_t b) {
    return edgeCrossesJump(field, rule, mesh.vertices[a], mesh.vertices[b]);
  };
  const std::size_t before = mesh.triangles.size();
  mesh.triangles.erase(std::remove_if(mesh.triangles.begin(), mesh.triangles.end(),
                                      [&](const Triangle& t) {
                                        return edgeCrosses(t[0], t[1]) || edgeCrosses(t[1], t[2]) ||
                                               edgeCrosses(t[2], t[0]);
                                      }),
                       mesh.triangles.end());
  return before - mesh.triangles.size();
}

void
smoothDepths(TriangleMesh& mesh, const std::vector<double>& pixels, double prior_pixels)
{
  // Cotangent weight of each edge (half the sum of the cotangents of the
  // angles opposite it in the image; not clamped, which would lose the exact
  // plane). A boundary vertex is smoothed along the boundary only, towards
  // the mean of its two boundary neighbours: its one-sided ring would pull it
  // inwards, off a plane.
  std::vector<std::vector<std::pair<std::uint32_t, double>>> ring(mesh.vertices.size());
  std::unordered_map<std::uint64_t, int> uses;
  uses.reserve(2 * mesh.triangles.size());
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      ++uses[edgeKey(t[k], t[(k + 1) % 3])];
      const Eigen::Vector2d o = mesh.vertices[t[k]].head<2>();
      const Eigen::Vector2d a = mesh.vertices[t[(k + 1) % 3]].head<2>() - o;
      const Eigen::Vector2d b = mesh.vertices[t[(k + 2) % 3]].head<2>() - o;
      const double cross = std::abs(a.x() * b.y() - a.y() * b.x());
      if (!(cross > 0))
        continue;
      const double cot = 0.5 * a.dot(b) / cross;
      ring[t[(k + 1) % 3]].emplace_back(t[(k + 2) % 3], cot);
      ring[t[(k + 2) % 3]].emplace_back(t[(k + 1) % 3], cot);
    }
  std::vector<std::vector<std::pair<std::uint32_t, double>>> along(mesh.vertices.size());
  for (const auto& [key, count] : uses)
    if (count == 1) {
      const auto a = std::uint32_t(key >> 32), b = std::uint32_t(key & 0xffffffffu);
      along[a].emplace_back(b, 1.0);
      along[b].emplace_back(a, 1.0);
    }
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (!along[v].empty())
      ring[v].swap(along[v]);
  std::vector<double> fitted(mesh.vertices.size()), next(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    fitted[v] = mesh.vertices[v].z();
  for (int round = 0; round < 12; ++round) {
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
      next[v] = mesh.vertices[v].z();
      if (!(fitted[v] > 0))
        continue;
      double sum = 0, weight = 0;
      for (const auto& [n, c] : ring[v])
        if (mesh.vertices[n].z() > 0) {
          sum += c * mesh.vertices[n].z();
          weight += c;
        }
      if (!(weight > 0))
        continue;
      const double data = pixels[v];
      const double smoothed = (data * fitted[v] + prior_pixels * (sum / weight)) / (data + prior_pixels);
      if (smoothed > 0)
        next[v] = smoothed;
    }
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
      mesh.vertices[v].z() = next[v];
  }
}

std::size_t
removeSmallComponents(TriangleMesh& mesh, std::size_t min_vertices)
{
  const std::size_t n = mesh.vertices.size();
  const std::vector<std::size_t> component = vertexComponents(mesh);
  std::vector<char> used(n, 0);
  for (const Triangle& t : mesh.triangles)
    for (const std::uint32_t v : t)
      used[v] = 1;
  std::vector<std::size_t> size(n, 0);
  for (std::size_t v = 0; v < n; ++v)
    if (used[v])
      ++size[component[v]];
  const std::size_t before = mesh.triangles.size();
  mesh.triangles.erase(std::remove_if(mesh.triangles.begin(), mesh.triangles.end(),
                                      [&](const Triangle& t) { return size[component[t[0]]] < min_vertices; }),
                       mesh.triangles.end());
  return before - mesh.triangles.size();
}

namespace {

/** The angle at c in the triangle (a, b, c), radians. */
double
angleAt(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d u = a - c, v = b - c;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

/** Which side of the image line (p, q) the point r lies on: the sign of the cross product. */
double
side(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r)
{
  return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
}

/** The corner of face t that is neither a nor b. */
std::uint32_t
opposite(const Triangle& t, std::uint32_t a, std::uint32_t b)
{
  for (const std::uint32_t v : t)
    if (v != a && v != b)
      return v;
  return t[0];
}

} // namespace

std::size_t
flipToDelaunay(TriangleMesh& mesh, const Points& image)
{
  // Per edge its faces; a removed edge keeps an empty entry.
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> faces_of;
  faces_of.reserve(2 * mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k)
      faces_of[edgeKey(mesh.triangles[f][k], mesh.triangles[f][(k + 1) % 3])].push_back(f);
  std::vector<std::uint64_t> edges;
  edges.reserve(faces_of.size());
  for (const auto& entry : faces_of)
    if (entry.second.size() == 2)
      edges.push_back(entry.first);
  std::sort(edges.begin(), edges.end()); // a fixed order, whatever the hash table's
  const double pi = std::acos(-1.0);
  std::size_t flips = 0;
  for (int round = 0; round < 8; ++round) {
    std::size_t flipped = 0;
    for (std::size_t e = 0; e < edges.size(); ++e) {
      std::vector<std::size_t>& faces = faces_of[edges[e]];
      if (faces.size() != 2)
        continue;
      const auto a = std::uint32_t(edges[e] >> 32), b = std::uint32_t(edges[e] & 0xffffffffu);
      const std::size_t f = faces[0], g = faces[1];
      const std::uint32_t c = opposite(mesh.triangles[f], a, b), d = opposite(mesh.triangles[g], a, b);
      const auto existing = faces_of.find(edgeKey(c, d));
      if (c == d || (existing != faces_of.end() && !existing->second.empty()))
        continue;
      const auto& p = mesh.vertices;
      if (angleAt(p[a], p[b], p[c]) + angleAt(p[a], p[b], p[d]) <= pi + 1e-9)
        continue;
      // Convex in the image: a and b on either side of (c, d), c and d of (a, b).
      if (!(side(image[c], image[d], image[a]) * side(image[c], image[d], image[b]) < 0) ||
          !(side(image[a], image[b], image[c]) * side(image[a], image[b], image[d]) < 0))
        continue;
      // Keep the turning sense: (a, b, c) becomes (c, d, b)'s partner pair.
      const Triangle old_f = mesh.triangles[f];
      int k = 0;
      while (old_f[k] != c)
        ++k;
      // old_f is (c, x, y) in its order with {x, y} = {a, b}: the new faces
      // (c, x, d) and (c, d, y) turn the same way.
      const std::uint32_t x = old_f[(k + 1) % 3], y = old_f[(k + 2) % 3];
      mesh.triangles[f] = {c, x, d};
      mesh.triangles[g] = {c, d, y};
      auto replace = [&](std::uint32_t u, std::uint32_t v, std::size_t from, std::size_t to) {
        for (std::size_t& h : faces_of[edgeKey(u, v)])
          if (h == from)
            h = to;
      };
      // Edge (x, d) moves from g to f, edge (c, y) from f to g.
      replace(x, d, g, f);
      replace(c, y, f, g);
      faces_of[edgeKey(c, d)] = {f, g};
      faces_of[edges[e]].clear();
      edges[e] = edgeKey(c, d); // the new edge takes the old one's place in the order
      ++flipped;
    }
    flips += flipped;
    if (flipped == 0)
      break;
  }
  return flips;
}

std::size_t
splitFans(TriangleMesh& mesh, std::vector<char>& moved)
{
  // Faces around one vertex are one fan when they share an edge through it:
  // union-find over (vertex, face) corners joined across each interior edge.
  const std::size_t corners = 3 * mesh.triangles.size();
  std::vector<std::size_t> rank(corners), parent(corners);
  boost::disjoint_sets<std::size_t*, std::size_t*> fans(rank.data(), parent.data());
  for (std::size_t c = 0; c < corners; ++c)
    fans.make_set(c);
  std::unordered_map<std::uint64_t, std::size_t> first_face;
  first_face.reserve(2 * mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
      const std::uint64_t key = edgeKey(a, b);
      const auto found = first_face.find(key);
      if (found == first_face.end()) {
        first_face.emplace(key, f);
        continue;
      }
      const std::size_t g = found->second;
      for (int j = 0; j < 3; ++j) {
        if (mesh.triangles[g][j] == a)
          fans.union_set(3 * f + k, 3 * g + j);
        if (mesh.triangles[g][j] == b)
          fans.union_set(3 * f + (k + 1) % 3, 3 * g + j);
      }
    }
  // The first fan of a vertex keeps it; every other fan gets a copy.
  std::vector<std::size_t> owner(mesh.vertices.size(), SIZE_MAX);
  std::vector<char> split(mesh.vertices.size(), 0);
  std::unordered_map<std::size_t, std::uint32_t> copy_of_fan;
  std::size_t copies = 0;
  for (std::size_t c = 0; c < corners; ++c) {
    std::uint32_t& v = mesh.triangles[c / 3][c % 3];
    const std::size_t fan = fans.find_set(c);
    if (owner[v] == SIZE_MAX || owner[v] == fan) {
      owner[v] = fan;
      continue;
    }
    split[v] = 1;
    auto found = copy_of_fan.find(fan);
    if (found == copy_of_fan.end()) {
      found = copy_of_fan.emplace(fan, static_cast<std::uint32_t>(mesh.vertices.size())).first;
      mesh.vertices.push_back(mesh.vertices[v]);
      if (!mesh.normals.empty())
        mesh.normals.push_back(mesh.normals[v]);
      owner.push_back(fan);
      ++copies;
    }
    v = found->second;
  }
  // Fans that met at one point would still touch there: each vertex of a
  // split one moves a fifth of the way to the mean of its fan's other corners.
  split.resize(mesh.vertices.size(), 1);
  std::vector<Eigen::Vector3d, Eigen::aligned_allocator<Eigen::Vector3d>> sum(
      mesh.vertices.size(), Eigen::Vector3d::Zero());
  std::vector<int> count(mesh.vertices.size(), 0);
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      if (split[t[k]]) {
        sum[t[k]] += mesh.vertices[t[(k + 1) % 3]] + mesh.vertices[t[(k + 2) % 3]];
        count[t[k]] += 2;
      }
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (split[v] && count[v] > 0)
      mesh.vertices[v].head<2>() += 0.2 * (sum[v].head<2>() / count[v] - mesh.vertices[v].head<2>());
  moved.swap(split);
  return copies;
}

} // namespace depth
} // namespace sgc
} // namespace pcl
