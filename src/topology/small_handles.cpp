/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "topology/small_handles.h"

#include "mesh/fan_fill.h"
#include "util/assert.h"

#include <pcl/console/print.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace pcl {
namespace sgc {
namespace {

using Vec3 = Eigen::Vector3f;

/** The faces whose corners are all within some number of edges of a vertex,
 * and the half-edges of their outline. */
struct Ball {
  std::vector<VertexId> vertices; ///< within the radius, breadth-first
  std::vector<FaceId> faces;
  std::vector<HalfedgeId> outline; ///< one loop, in order (when isSmallHandle())
};

/** Breadth-first balls over the mesh, with per-slot stamps so that a ball
 * costs its size, not the mesh's. */
class BallSearch {
public:
  explicit BallSearch(const NeuralMesh& mesh) : mesh_(mesh) {}

  void
  collect(VertexId centre, unsigned radius, Ball& ball)
  {
    grow();
    ++epoch_;
    ball.vertices.assign(1, centre);
    ball.faces.clear();
    mark(centre, 0);
    for (std::size_t i = 0; i < ball.vertices.size(); ++i) {
      const VertexId u = ball.vertices[i];
      if (depth_[u.idx] == radius)
        continue;
      mesh_.forEachOutgoing(u, [&](HalfedgeId h) {
        const VertexId w = mesh_.toVertex(h);
        if (!inBall(w)) {
          mark(w, depth_[u.idx] + 1);
          ball.vertices.push_back(w);
        }
      });
    }
    for (const VertexId u : ball.vertices)
      mesh_.forEachOutgoing(u, [&](HalfedgeId h) {
        const FaceId f = mesh_.face(h);
        if (!f.valid() || face_stamp_[f.idx] == epoch_)
          return;
        const std::array<VertexId, 3> corners = mesh_.faceVertices(f);
        if (inBall(corners[0]) && inBall(corners[1]) && inBall(corners[2])) {
          face_stamp_[f.idx] = epoch_;
          ball.faces.push_back(f);
        }
      });
  }
  bool
  inBall(VertexId v) const
  {
    return stamp_[v.idx] == epoch_;
  }
  bool
  inBall(FaceId f) const
  {
    return f.valid() && face_stamp_[f.idx] == epoch_;
  }
  /** The outline half-edge leaving v (set by isSmallHandle()). */
  HalfedgeId&
  outgoing(VertexId v)
  {
    return outgoing_[v.idx];
  }

private:
  void
  grow()
  {
    if (stamp_.size() < mesh_.vertexCapacity()) {
      stamp_.resize(mesh_.vertexCapacity(), 0);
      depth_.resize(mesh_.vertexCapacity(), 0);
      outgoing_.resize(mesh_.vertexCapacity());
    }
    if (face_stamp_.size() < mesh_.faceCapacity())
      face_stamp_.resize(mesh_.faceCapacity(), 0);
  }
  void
  mark(VertexId v, unsigned depth)
  {
    stamp_[v.idx] = epoch_;
    depth_[v.idx] = depth;
    outgoing_[v.idx] = HalfedgeId();
  }

  const NeuralMesh& mesh_;
  std::uint32_t epoch_ = 0;
  std::vector<std::uint32_t> stamp_, face_stamp_;
  std::vector<unsigned> depth_;
  std::vector<HalfedgeId> outgoing_;
};

/** The three half-edges of f. */
std::array<HalfedgeId, 3>
halfedgesOf(const NeuralMesh& mesh, FaceId f)
{
  const HalfedgeId h = mesh.halfedge(f);
  return {h, mesh.next(h), mesh.next(mesh.next(h))};
}

/** True when the ball's faces are all connected through its edges. */
bool
isConnected(const NeuralMesh& mesh, const BallSearch& search, const Ball& ball, std::vector<FaceId>& queue)
{
  queue.assign(1, ball.faces.front());
  // Balls hold some dozens of faces and this runs only where the screen found
  // a candidate: a linear search of the queue is cheap enough.
  for (std::size_t i = 0; i < queue.size(); ++i)
    for (const HalfedgeId h : halfedgesOf(mesh, queue[i])) {
      const FaceId g = mesh.face(NeuralMesh::opposite(h));
      if (search.inBall(g) && std::find(queue.begin(), queue.end(), g) == queue.end())
        queue.push_back(g);
    }
  return queue.size() == ball.faces.size();
}

/** Stores the ball's outline in ball.outline when it is one simple loop of
 * half-edges inside the mesh (no corner on a boundary of the mesh).
 * \return false otherwise. */
bool
findOutline(const NeuralMesh& mesh, BallSearch& search, Ball& ball)
{
  std::size_t outline_edges = 0;
  HalfedgeId first;
  for (const FaceId f : ball.faces)
    for (const HalfedgeId h : halfedgesOf(mesh, f)) {
      const VertexId from = mesh.fromVertex(h);
      if (mesh.isBoundary(from))
        return false;
      if (search.inBall(mesh.face(NeuralMesh::opposite(h))))
        continue;
      if (search.outgoing(from).valid())
        return false; // the outline passes twice through from
      search.outgoing(from) = h;
      first = h;
      ++outline_edges;
    }
  ball.outline.clear();
  if (!first.valid())
    return false;
  HalfedgeId h = first;
  do {
    ball.outline.push_back(h);
    h = search.outgoing(mesh.toVertex(h));
  } while (h.valid() && h != first && ball.outline.size() <= outline_edges);
  return ball.outline.size() == outline_edges; // else more than one loop
}

/** V - E + F of the ball's faces (V: the corners of its faces). */
long
eulerCharacteristic(const NeuralMesh& mesh, const BallSearch& search, const Ball& ball)
{
  long outline_edges = 0;
  for (const FaceId f : ball.faces)
    for (const HalfedgeId h : halfedgesOf(mesh, f))
      outline_edges += search.inBall(mesh.face(NeuralMesh::opposite(h))) ? 0 : 1;
  long vertices = 0;
  for (const VertexId u : ball.vertices) {
    bool corner = false;
    mesh.forEachOutgoing(u, [&](HalfedgeId h) { corner = corner || search.inBall(mesh.face(h)); });
    vertices += corner ? 1 : 0;
  }
  const auto faces = static_cast<long>(ball.faces.size());
  return vertices - (3 * faces + outline_edges) / 2 + faces;
}

/** True when the ball's faces are one connected surface of genus > 0 with
 * one simple outline inside the mesh (stored in ball.outline). */
bool
isSmallHandle(const NeuralMesh& mesh, BallSearch& search, Ball& ball, std::vector<FaceId>& scratch)
{
  // One boundary loop: Euler characteristic 1 - 2 genus.
  return ball.faces.size() >= 3 && eulerCharacteristic(mesh, search, ball) < 1 &&
         findOutline(mesh, search, ball) && isConnected(mesh, search, ball, scratch);
}

/** Vertices such that every live vertex is one of them or next to one (in id
 * order, greedily): a ball of r + 1 edges around them holds every ball of r
 * edges. */
std::vector<VertexId>
dominatingVertices(const NeuralMesh& mesh)
{
  std::vector<char> covered(mesh.vertexCapacity(), 0);
  std::vector<VertexId> centres;
  for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i) {
    const VertexId v(i);
    if (covered[i] || mesh.isDeleted(v) || mesh.isIsolated(v))
      continue;
    centres.push_back(v);
    covered[i] = 1;
    mesh.forEachOutgoing(v, [&](HalfedgeId h) { covered[mesh.toVertex(h).idx] = 1; });
  }
  return centres;
}

/** Mean signal counter of the outline's corners: what the new vertices start from. */
double
meanCounter(const Network& net, const std::vector<HalfedgeId>& outline)
{
  double sum = 0.0;
  for (const HalfedgeId h : outline)
    sum += net.counters.value(net.mesh.fromVertex(h));
  return sum / static_cast<double>(outline.size());
}

/** Replaces the ball's faces with a fan around a new vertex at the mean of
 * its outline, and splits the fan's long spokes at their middles. */
void
replaceBall(Network& net, const Ball& ball, const SmallHandleOptions& options, Statistics& s)
{
  NeuralMesh& mesh = net.mesh;
  const double counter = meanCounter(net, ball.outline);
  float outline_length = 0.0f;
  for (const HalfedgeId h : ball.outline)
    outline_length += std::sqrt(mesh.edgeLengthSquared(h));
  const float mean_edge = outline_length / static_cast<float>(ball.outline.size());
  std::vector<VertexId> removed;
  for (const FaceId f : ball.faces)
    mesh.deleteFace(f, &removed);
  Fill fan;
  const bool filled = fillWithFan(mesh, ball.outline, fan, removed);
  PCL_SGC_ASSERT(filled); // the new vertex's faces meet the mesh only along the outline
  (void)filled;
  const VertexId c = fan.centre;
  const Vec3 centre = mesh.position(c);
  net.addVertex(c, counter);
  const float split2 = options.split_spokes_over * options.split_spokes_over * mean_edge * mean_edge;
  for (const HalfedgeId h : ball.outline) {
    const VertexId u = mesh.fromVertex(h);
    const HalfedgeId spoke = mesh.findHalfedge(c, u);
    if (spoke.valid() && mesh.edgeLengthSquared(spoke) > split2)
      net.addVertex(mesh.splitEdge(NeuralMesh::edge(spoke), 0.5f * (centre + mesh.position(u))), counter);
  }
  PCL_DEBUG("[pcl::sgc::removeSmallHandles] a handle of %zu faces removed around (%g, %g, %g) (training frame)\n",
            ball.faces.size(), centre.x(), centre.y(), centre.z());
  net.forget(removed, s);
  ++s.small_handles;
}

} // namespace

std::size_t
removeSmallHandles(Network& net, const SmallHandleOptions& options, Statistics& s)
{
  // A ball of max_radius edges around each centre screens for handles (its
  // Euler characteristic); around a centre that may hold one, the balls of
  // 1, 2, ... edges at it and its neighbours are tried for the smallest.
  NeuralMesh& mesh = net.mesh;
  BallSearch search(mesh);
  Ball ball;
  std::vector<FaceId> scratch;
  std::vector<VertexId> near;
  std::size_t removed = 0;
  for (const VertexId centre : dominatingVertices(mesh)) {
    if (mesh.isDeleted(centre) || mesh.isIsolated(centre))
      continue;
    search.collect(centre, options.max_radius, ball);
    if (eulerCharacteristic(mesh, search, ball) >= 1)
      continue;
    near.assign(1, centre);
    mesh.forEachOutgoing(centre, [&](HalfedgeId h) { near.push_back(mesh.toVertex(h)); });
    bool replaced = false;
    for (unsigned radius = 1; radius <= options.max_radius && !replaced; ++radius)
      for (const VertexId v : near) {
        if (mesh.isBoundary(v))
          continue;
        search.collect(v, radius, ball);
        if (isSmallHandle(mesh, search, ball, scratch)) {
          replaceBall(net, ball, options, s);
          replaced = true;
          ++removed;
          break;
        }
      }
  }
  PCL_SGC_EXPENSIVE_VALIDATE(mesh);
  return removed;
}

} // namespace sgc
} // namespace pcl
