/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "mesh/neural_mesh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>

namespace pcl {
namespace sgc {

std::atomic<std::uint64_t> NeuralMesh::stamp_clock_{0};

void
NeuralMesh::clear()
{
  std::vector<MeshObserver*> observers;
  observers.swap(observers_.list);
  PropertyRegistry properties = std::move(vertex_properties_);
  *this = NeuralMesh();
  observers_.list.swap(observers);
  vertex_properties_ = std::move(properties);
  vertex_properties_.resize(0);
  notify(&MeshObserver::onClear);
}

void
NeuralMesh::reserve(std::size_t vertices, void (*advise)(void*, std::size_t))
{
  const auto grow = [advise](auto& array, std::size_t n) {
    if (array.capacity() >= n)
      return;
    array.reserve(n);
    if (advise)
      advise(array.data(), array.capacity() * sizeof(array[0]));
  };
  // A closed triangle mesh has about 3 edges and 2 faces per vertex.
  const std::size_t v = vertices + vertices / 16 + 16;
  grow(v_, v);
  grow(v_deleted_, v);
  grow(ring_stamp_, v);
  grow(he_, 6 * v);
  grow(hs_, 6 * v);
  grow(e_deleted_, 3 * v);
  grow(f_halfedge_, 2 * v);
  grow(f_deleted_, 2 * v);
  vertex_properties_.reserve(v);
}

unsigned
NeuralMesh::valence(VertexId v) const
{
  unsigned n = 0;
  forEachOutgoing(v, [&n](HalfedgeId) { ++n; });
  return n;
}

float
NeuralMesh::meanEdgeLength(VertexId v) const
{
  float sum = 0.0f;
  unsigned n = 0;
  forEachOutgoing(v, [&](HalfedgeId h) {
    sum += std::sqrt(edgeLengthSquared(h));
    ++n;
  });
  return n == 0 ? 0.0f : sum / static_cast<float>(n);
}

unsigned
NeuralMesh::fanCount(VertexId v) const
{
  unsigned gaps = 0;
  bool any_face = false;
  forEachOutgoing(v, [&](HalfedgeId h) {
    gaps += isBoundary(h) ? 1u : 0u;
    any_face = any_face || !isBoundary(h);
  });
  if (!any_face)
    return 0;
  return gaps == 0 ? 1 : gaps;
}

HalfedgeId
NeuralMesh::findHalfedge(VertexId a, VertexId b) const
{
  HalfedgeId found;
  const HalfedgeId start = v_[a.idx].halfedge;
  if (!start.valid())
    return found;
  HalfedgeId h = start;
  do {
    if (toVertex(h) == b)
      return h;
    h = nextOutgoing(h);
  } while (h != start);
  return found;
}

std::array<VertexId, 3>
NeuralMesh::faceVertices(FaceId f) const
{
  const HalfedgeId h = f_halfedge_[f.idx];
  const HalfedgeId n = next(h);
  return {fromVertex(h), toVertex(h), toVertex(n)};
}

Eigen::Vector3f
NeuralMesh::faceNormal(FaceId f) const
{
  const auto v = faceVertices(f);
  const Position& a = position(v[0]);
  return (position(v[1]) - a).cross(position(v[2]) - a);
}

VertexId
NeuralMesh::addVertex(const Position& p)
{
  const VertexId v = newVertex(p);
  notify(&MeshObserver::onVertexAdded, v);
  return v;
}

VertexId
NeuralMesh::newVertex(const Position& p)
{
  VertexId v;
  if (!free_vertices_.empty()) {
    v = free_vertices_.back();
    free_vertices_.pop_back();
    setOutgoing(v, HalfedgeId());
    v_[v.idx].position = p;
    v_deleted_[v.idx] = 0;
  }
  else {
    v = VertexId(static_cast<std::uint32_t>(v_.size()));
    v_.push_back({p, HalfedgeId()});
    v_deleted_.push_back(0);
    ring_stamp_.push_back(0);
    touch(v);
    vertex_properties_.resize(v_.size());
  }
  ++num_vertices_;
  return v;
}

HalfedgeId
NeuralMesh::newEdge(VertexId from, VertexId to)
{
  EdgeId e;
  if (!free_edges_.empty()) {
    e = free_edges_.back();
    free_edges_.pop_back();
    e_deleted_[e.idx] = 0;
  }
  else {
    e = EdgeId(static_cast<std::uint32_t>(e_deleted_.size()));
    e_deleted_.push_back(0);
    he_.resize(he_.size() + 2);
    hs_.resize(hs_.size() + 2);
  }
  const HalfedgeId h = halfedge(e, 0);
  const HalfedgeId o = halfedge(e, 1);
  // Direct writes: a fresh slot has no ends to touch yet.
  he_[h.idx].to = to;
  he_[o.idx].to = from;
  touch(to);
  touch(from);
  he_[h.idx].next = he_[o.idx].next = HalfedgeId();
  hs_[h.idx] = hs_[o.idx] = {HalfedgeId(), FaceId()};
  ++num_edges_;
  return h;
}

FaceId
NeuralMesh::newFace()
{
  FaceId f;
  if (!free_faces_.empty()) {
    f = free_faces_.back();
    free_faces_.pop_back();
    f_deleted_[f.idx] = 0;
  }
  else {
    f = FaceId(static_cast<std::uint32_t>(f_halfedge_.size()));
    f_halfedge_.emplace_back();
    f_deleted_.push_back(0);
  }
  ++num_faces_;
  return f;
}

void
NeuralMesh::removeEdge(EdgeId e)
{
  PCL_SGC_ASSERT(!e_deleted_[e.idx]);
  e_deleted_[e.idx] = 1;
  free_edges_.push_back(e);
  --num_edges_;
}

void
NeuralMesh::removeFace(FaceId f)
{
  PCL_SGC_ASSERT(!f_deleted_[f.idx]);
  f_deleted_[f.idx] = 1;
  free_faces_.push_back(f);
  --num_faces_;
}

void
NeuralMesh::removeVertex(VertexId v)
{
  PCL_SGC_ASSERT(!v_deleted_[v.idx]);
  v_deleted_[v.idx] = 1;
  setOutgoing(v, HalfedgeId());
  free_vertices_.push_back(v);
  --num_vertices_;
}

void
NeuralMesh::adjustOutgoingHalfedge(VertexId v)
{
  const HalfedgeId start = v_[v.idx].halfedge;
  if (!start.valid())
    return;
  HalfedgeId h = start;
  do {
    if (isBoundary(h)) {
      setOutgoing(v, h);
      return;
    }
    h = nextOutgoing(h);
  } while (h != start);
}

bool
NeuralMesh::relinkFans(const std::array<HalfedgeId, 3>& h,
                       std::vector<std::pair<HalfedgeId, HalfedgeId>>& links) const
{
  // Two existing boundary half-edges of the new face around a vertex that are
  // not consecutive: the fans between them move to another boundary gap of
  // that vertex (only a vertex with several fans has one).
  for (int i = 0; i < 3; ++i) {
    const HalfedgeId inner_prev = h[i];
    const HalfedgeId inner_next = h[(i + 1) % 3];
    if (!inner_prev.valid() || !inner_next.valid() || next(inner_prev) == inner_next)
      continue;
    HalfedgeId boundary_prev = opposite(inner_next);
    do {
      boundary_prev = opposite(next(boundary_prev));
    } while (!isBoundary(boundary_prev) || boundary_prev == inner_prev);
    const HalfedgeId boundary_next = next(boundary_prev);
    if (boundary_next == inner_next)
      return false;
    links.emplace_back(boundary_prev, next(inner_prev));
    links.emplace_back(prev(inner_next), boundary_next);
    links.emplace_back(inner_prev, inner_next);
  }
  return true;
}

FaceId
NeuralMesh::addTriangle(VertexId a, VertexId b, VertexId c, bool allow_new_fan)
{
  const std::array<VertexId, 3> v{a, b, c};
  if (a == b || b == c || c == a)
    return FaceId();
  std::array<HalfedgeId, 3> h;
  for (int i = 0; i < 3; ++i) {
    if (!isBoundary(v[i]))
      return FaceId();
    h[i] = findHalfedge(v[i], v[(i + 1) % 3]);
    if (h[i].valid() && !isBoundary(h[i]))
      return FaceId();
  }
  // A face touching a non-isolated vertex through two new edges gives it a
  // second fan (a non-manifold vertex).
  for (int i = 0; i < 3; ++i)
    if (!allow_new_fan && !h[i].valid() && !h[(i + 2) % 3].valid() && !isIsolated(v[i]))
      return FaceId();
  std::vector<std::pair<HalfedgeId, HalfedgeId>> links;
  if (!relinkFans(h, links))
    return FaceId();

  std::array<bool, 3> is_new{};
  for (int i = 0; i < 3; ++i) {
    is_new[i] = !h[i].valid();
    if (is_new[i])
      h[i] = newEdge(v[i], v[(i + 1) % 3]);
  }
  const FaceId f = newFace();
  f_halfedge_[f.idx] = h[2];

  std::array<bool, 3> needs_adjust{};
  for (int i = 0; i < 3; ++i) {
    const int ii = (i + 1) % 3;
    const VertexId vv = v[ii];
    const HalfedgeId inner_prev = h[i];
    const HalfedgeId inner_next = h[ii];
    const HalfedgeId outer_prev = opposite(inner_next);
    const HalfedgeId outer_next = opposite(inner_prev);
    if (is_new[i] && !is_new[ii]) {
      links.emplace_back(prev(inner_next), outer_next);
      setOutgoing(vv, outer_next);
    }
    else if (!is_new[i] && is_new[ii]) {
      const HalfedgeId boundary_next = next(inner_prev);
      links.emplace_back(outer_prev, boundary_next);
      setOutgoing(vv, boundary_next);
    }
    else if (is_new[i] && is_new[ii]) {
      if (isIsolated(vv)) {
        setOutgoing(vv, outer_next);
        links.emplace_back(outer_prev, outer_next);
      }
      else { // a new fan at vv, inserted before its boundary half-edge
        const HalfedgeId boundary_next = v_[vv.idx].halfedge;
        links.emplace_back(prev(boundary_next), outer_next);
        links.emplace_back(outer_prev, boundary_next);
      }
    }
    else {
      needs_adjust[ii] = v_[vv.idx].halfedge == inner_next;
    }
    if (is_new[i] || is_new[ii])
      links.emplace_back(inner_prev, inner_next);
    setFace(h[i], f);
  }
  for (const auto& l : links)
    link(l.first, l.second);
  for (int i = 0; i < 3; ++i)
    if (needs_adjust[i])
      adjustOutgoingHalfedge(v[i]);
  if (!allow_new_fan)
    PCL_SGC_EXPENSIVE_VALIDATE(*this);
  return f;
}

VertexId
NeuralMesh::splitEdge(EdgeId e, const Position& p)
{
  const HalfedgeId h0 = halfedge(e, 0); // a -> b, becomes a -> m
  const HalfedgeId o0 = halfedge(e, 1); // b -> a, becomes m -> a
  const VertexId b = toVertex(h0);
  const VertexId m = newVertex(p);
  const HalfedgeId hn = newEdge(m, b); // m -> b
  const HalfedgeId on = opposite(hn);  // b -> m
  setTo(h0, m);

  if (!isBoundary(h0)) {
    const FaceId f0 = face(h0);
    const HalfedgeId n0 = next(h0); // b -> c
    const HalfedgeId p0 = prev(h0); // c -> a
    const VertexId c = toVertex(n0);
    const HalfedgeId x1 = newEdge(m, c); // m -> c
    const HalfedgeId x2 = opposite(x1);  // c -> m
    const FaceId f1 = newFace();
    link(h0, x1);
    link(x1, p0);
    link(hn, n0);
    link(n0, x2);
    link(x2, hn);
    setFace(x1, f0);
    setFace(hn, f1);
    setFace(n0, f1);
    setFace(x2, f1);
    f_halfedge_[f0.idx] = h0;
    f_halfedge_[f1.idx] = hn;
  }
  else {
    const HalfedgeId nb = next(h0);
    link(hn, nb);
    link(h0, hn);
  }

  if (!isBoundary(o0)) {
    const FaceId g0 = face(o0);
    const HalfedgeId q0 = next(o0); // a -> d
    const HalfedgeId r0 = prev(o0); // d -> b
    const VertexId d = toVertex(q0);
    const HalfedgeId y1 = newEdge(m, d); // m -> d
    const HalfedgeId y2 = opposite(y1);  // d -> m
    const FaceId g1 = newFace();
    link(q0, y2);
    link(y2, o0);
    link(on, y1);
    link(y1, r0);
    link(r0, on);
    setFace(y2, g0);
    setFace(on, g1);
    setFace(y1, g1);
    setFace(r0, g1);
    f_halfedge_[g0.idx] = o0;
    f_halfedge_[g1.idx] = on;
  }
  else {
    const HalfedgeId pb = prev(o0);
    link(pb, on);
    link(on, o0);
  }

  if (v_[b.idx].halfedge == o0)
    setOutgoing(b, on);
  setOutgoing(m, isBoundary(o0) ? o0 : hn);
  PCL_SGC_EXPENSIVE_VALIDATE(*this);
  notify(&MeshObserver::onVertexAdded, m);
  return m;
}

bool
NeuralMesh::isCollapseOk(HalfedgeId h) const
{
  if (isDeleted(edge(h)))
    return false;
  const HalfedgeId o = opposite(h);
  const VertexId v0 = toVertex(o);
  const VertexId v1 = toVertex(h);
  VertexId vl, vr;
  if (!isBoundary(h)) {
    vl = toVertex(next(h));
    if (isBoundary(opposite(next(h))) && isBoundary(opposite(prev(h))))
      return false;
  }
  if (!isBoundary(o)) {
    vr = toVertex(next(o));
    if (isBoundary(opposite(next(o))) && isBoundary(opposite(prev(o))))
      return false;
  }
  if (vl.valid() && vl == vr)
    return false;
  if (isBoundary(v0) && isBoundary(v1) && !isBoundary(h) && !isBoundary(o))
    return false;

  // Link condition: the only common neighbours of v0 and v1 are vl and vr.
  bool ok = true;
  forEachOutgoing(v0, [&](HalfedgeId g) {
    const VertexId w = toVertex(g);
    if (!ok || w == v1 || w == vl || w == vr)
      return;
    if (findHalfedge(w, v1).valid())
      ok = false;
  });
  if (!ok)
    return false;
  // A tetrahedron cannot shrink further.
  if (vl.valid() && vr.valid() && valence(v0) == 3 && valence(v1) == 3 && valence(vl) == 3 &&
      valence(vr) == 3)
    return false;
  return true;
}

void
NeuralMesh::takeOverHalfedge(HalfedgeId keep, HalfedgeId gone)
{
  // 'keep' replaces 'gone' in gone's face (or boundary loop).
  const FaceId f = face(gone);
  setFace(keep, f);
  link(prev(gone), keep);
  link(keep, next(gone));
  if (f.valid() && f_halfedge_[f.idx] == gone)
    f_halfedge_[f.idx] = keep;
}

void
NeuralMesh::collapse(HalfedgeId h)
{
  PCL_SGC_ASSERT(isCollapseOk(h));
  const HalfedgeId o = opposite(h);
  const VertexId v0 = toVertex(o);
  const VertexId v1 = toVertex(h);
  const FaceId fh = face(h);
  const FaceId fo = face(o);

  forEachOutgoing(v0, [&](HalfedgeId g) { setTo(opposite(g), v1); });

  HalfedgeId v1_out;
  if (fh.valid()) {
    const HalfedgeId hn = next(h);     // v1 -> vl
    const HalfedgeId hp = prev(h);     // vl -> v0
    const HalfedgeId x = opposite(hp); // v0 -> vl, replaced by hn
    const VertexId vl = toVertex(hn);
    takeOverHalfedge(hn, x);
    if (v_[vl.idx].halfedge == hp)
      setOutgoing(vl, opposite(hn));
    removeEdge(edge(hp));
    removeFace(fh);
    v1_out = hn;
  }
  else {
    link(prev(h), next(h));
  }
  if (fo.valid()) {
    const HalfedgeId on = next(o);     // v0 -> vr
    const HalfedgeId op = prev(o);     // vr -> v1
    const HalfedgeId x = opposite(on); // vr -> v0, replaced by op
    const VertexId vr = toVertex(on);
    takeOverHalfedge(op, x);
    if (v_[vr.idx].halfedge == x)
      setOutgoing(vr, op);
    removeEdge(edge(on));
    removeFace(fo);
    if (!v1_out.valid())
      v1_out = opposite(op);
  }
  else {
    link(prev(o), next(o));
  }
  setOutgoing(v1, v1_out);
  adjustOutgoingHalfedge(v1);
  removeEdge(edge(h));
  removeVertex(v0);
  PCL_SGC_EXPENSIVE_VALIDATE(*this);
  notify(&MeshObserver::onVertexRemoved, v0);
}

bool
NeuralMesh::isFlipOk(EdgeId e) const
{
  if (isDeleted(e) || isBoundary(e))
    return false;
  const HalfedgeId h = halfedge(e, 0);
  const HalfedgeId o = halfedge(e, 1);
  const VertexId c = toVertex(next(h));
  const VertexId d = toVertex(next(o));
  if (c == d || findHalfedge(c, d).valid())
    return false;
  return valence(toVertex(h)) > 3 && valence(toVertex(o)) > 3;
}

void
NeuralMesh::flip(EdgeId e)
{
  PCL_SGC_ASSERT(isFlipOk(e));
  const HalfedgeId h0 = halfedge(e, 0); // a -> b
  const HalfedgeId o0 = halfedge(e, 1); // b -> a
  const HalfedgeId h1 = next(h0);       // b -> c
  const HalfedgeId h2 = next(h1);       // c -> a
  const HalfedgeId o1 = next(o0);       // a -> d
  const HalfedgeId o2 = next(o1);       // d -> b
  const VertexId a = toVertex(o0);
  const VertexId b = toVertex(h0);
  const VertexId c = toVertex(h1);
  const VertexId d = toVertex(o1);
  const FaceId fa = face(h0);
  const FaceId fb = face(o0);

  setTo(h0, c); // d -> c
  setTo(o0, d); // c -> d
  link(h0, h2);
  link(h2, o1);
  link(o1, h0);
  link(o0, o2);
  link(o2, h1);
  link(h1, o0);
  setFace(o1, fa);
  setFace(h1, fb);
  f_halfedge_[fa.idx] = h0;
  f_halfedge_[fb.idx] = o0;
  if (v_[a.idx].halfedge == h0)
    setOutgoing(a, o1);
  if (v_[b.idx].halfedge == o0)
    setOutgoing(b, h1);
  PCL_SGC_EXPENSIVE_VALIDATE(*this);
  notify(&MeshObserver::onFlip, e);
}

void
NeuralMesh::deleteFace(FaceId f, std::vector<VertexId>* removed)
{
  PCL_SGC_ASSERT(!isDeleted(f));
  std::array<HalfedgeId, 3> hs{};
  std::array<VertexId, 3> vs{};
  HalfedgeId h = f_halfedge_[f.idx];
  for (int i = 0; i < 3; ++i) {
    hs[i] = h;
    vs[i] = toVertex(h);
    setFace(h, FaceId());
    h = next(h);
  }
  for (const HalfedgeId g : hs) {
    const HalfedgeId go = opposite(g);
    if (!isBoundary(go))
      continue;
    // Both sides are boundary now: unlink the edge.
    const VertexId v0 = toVertex(g);
    const VertexId v1 = toVertex(go);
    const HalfedgeId next0 = next(g);
    const HalfedgeId prev0 = prev(g);
    const HalfedgeId next1 = next(go);
    const HalfedgeId prev1 = prev(go);
    link(prev0, next1);
    link(prev1, next0);
    if (v_[v0.idx].halfedge == go)
      setOutgoing(v0, next0 == go ? HalfedgeId() : next0);
    if (v_[v1.idx].halfedge == g)
      setOutgoing(v1, next1 == g ? HalfedgeId() : next1);
    removeEdge(edge(g));
  }
  removeFace(f);
  std::array<VertexId, 3> gone;
  std::size_t num_gone = 0;
  for (const VertexId v : vs) {
    if (!isIsolated(v)) {
      adjustOutgoingHalfedge(v);
      continue;
    }
    removeVertex(v);
    if (removed)
      removed->push_back(v);
    gone[num_gone++] = v;
  }
  for (std::size_t i = 0; i < num_gone; ++i)
    notify(&MeshObserver::onVertexRemoved, gone[i]);
}

void
NeuralMesh::deleteVertex(VertexId v, std::vector<VertexId>* removed)
{
  std::vector<FaceId> faces;
  forEachOutgoing(v, [&](HalfedgeId h) {
    if (!isBoundary(h))
      faces.push_back(face(h));
  });
  for (const FaceId f : faces)
    deleteFace(f, removed);
  if (!isDeleted(v)) {
    removeVertex(v);
    if (removed)
      removed->push_back(v);
    notify(&MeshObserver::onVertexRemoved, v);
  }
}

std::vector<std::uint32_t>
NeuralMesh::compact(const std::vector<VertexId>& vertex_order)
{
  constexpr std::uint32_t kNone = VertexId::kInvalid;
  std::vector<std::uint32_t> vmap(vertexCapacity(), kNone);
  for (std::uint32_t i = 0; i < vertex_order.size(); ++i) {
    PCL_SGC_ASSERT(!isDeleted(vertex_order[i]) && vmap[vertex_order[i].idx] == kNone);
    vmap[vertex_order[i].idx] = i;
  }
#ifndef NDEBUG
  for (std::uint32_t i = 0; i < vertexCapacity(); ++i)
    PCL_SGC_ASSERT(isDeleted(VertexId(i)) || isIsolated(VertexId(i)) || vmap[i] != kNone);
#endif
  // Edges and faces sorted by the new id of a vertex of theirs.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> order;
  order.reserve(e_deleted_.size());
  for (std::uint32_t e = 0; e < e_deleted_.size(); ++e)
    if (!e_deleted_[e])
      order.emplace_back(vmap[fromVertex(halfedge(EdgeId(e), 0)).idx], e);
  std::sort(order.begin(), order.end());
  std::vector<std::uint32_t> hmap(halfedgeCapacity(), kNone);
  for (std::uint32_t i = 0; i < order.size(); ++i) {
    hmap[2 * order[i].second] = 2 * i;
    hmap[2 * order[i].second + 1] = 2 * i + 1;
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> face_order;
  for (std::uint32_t f = 0; f < f_deleted_.size(); ++f)
    if (!f_deleted_[f])
      face_order.emplace_back(vmap[toVertex(f_halfedge_[f]).idx], f);
  std::sort(face_order.begin(), face_order.end());
  std::vector<std::uint32_t> fmap(faceCapacity(), kNone);
  for (std::uint32_t i = 0; i < face_order.size(); ++i)
    fmap[face_order[i].second] = i;

  const auto mapH = [&](HalfedgeId h) { return h.valid() ? HalfedgeId(hmap[h.idx]) : h; };
  const auto mapF = [&](FaceId f) { return f.valid() ? FaceId(fmap[f.idx]) : f; };
  std::vector<Vertex> v(vertex_order.size());
  for (std::uint32_t i = 0; i < vertex_order.size(); ++i)
    v[i] = {v_[vertex_order[i].idx].position, mapH(v_[vertex_order[i].idx].halfedge)};
  std::vector<Halfedge> he(2 * order.size());
  std::vector<HalfedgeSide> hs(he.size());
  for (std::uint32_t h = 0; h < hmap.size(); ++h) {
    if (hmap[h] == kNone)
      continue;
    he[hmap[h]] = {VertexId(vmap[he_[h].to.idx]), mapH(he_[h].next)};
    hs[hmap[h]] = {mapH(hs_[h].prev), mapF(hs_[h].face)};
  }
  std::vector<HalfedgeId> fh(face_order.size());
  for (std::uint32_t i = 0; i < face_order.size(); ++i)
    fh[i] = mapH(f_halfedge_[face_order[i].second]);

  // assign() keeps the reserved (and possibly huge-page backed) storage.
  v_.assign(v.begin(), v.end());
  he_.assign(he.begin(), he.end());
  hs_.assign(hs.begin(), hs.end());
  f_halfedge_.assign(fh.begin(), fh.end());
  v_deleted_.assign(v_.size(), 0);
  ring_stamp_.assign(v_.size(), nextStamp());
  e_deleted_.assign(he_.size() / 2, 0);
  f_deleted_.assign(f_halfedge_.size(), 0);
  free_vertices_.clear();
  free_edges_.clear();
  free_faces_.clear();
  num_vertices_ = v_.size();
  num_edges_ = e_deleted_.size();
  num_faces_ = f_halfedge_.size();
  vertex_properties_.permute(vmap, v_.size());
  PCL_SGC_EXPENSIVE_VALIDATE(*this);
  notify(&MeshObserver::onCompact, vmap);
  return vmap;
}

std::vector<std::uint32_t>
NeuralMesh::compactVertexIndex() const
{
  std::vector<std::uint32_t> index(vertexCapacity(), VertexId::kInvalid);
  std::uint32_t next_index = 0;
  for (std::uint32_t i = 0; i < vertexCapacity(); ++i)
    if (!v_deleted_[i] && v_[i].halfedge.valid())
      index[i] = next_index++;
  return index;
}

} // namespace sgc
} // namespace pcl
