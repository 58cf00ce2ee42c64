/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "util/assert.h"
#include "mesh/property_registry.h"
#include "util/prefetch.h"
#include <pcl_sgc/types.h>

#include <Eigen/Core>

#include <atomic>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief A strongly typed index: vertex, half-edge, edge and face ids cannot
 * be mixed up. The default-constructed id is invalid. */
template <class Tag>
struct Id {
  static constexpr std::uint32_t kInvalid = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t idx = kInvalid;

  constexpr Id() = default;
  constexpr explicit Id(std::uint32_t i) : idx(i) {}
  constexpr bool
  valid() const
  {
    return idx != kInvalid;
  }
  constexpr bool
  operator==(Id o) const
  {
    return idx == o.idx;
  }
  constexpr bool
  operator!=(Id o) const
  {
    return idx != o.idx;
  }
};

struct VertexTag;
struct HalfedgeTag;
struct EdgeTag;
struct FaceTag;
using VertexId = Id<VertexTag>;
using HalfedgeId = Id<HalfedgeTag>;
using EdgeId = Id<EdgeTag>;
using FaceId = Id<FaceTag>;

/** \brief A typed per-vertex value, see NeuralMesh::addVertexProperty(). */
template <class T>
using VertexProperty = Property<VertexId, T>;

class NeuralMesh;

/** \brief Told by a NeuralMesh about the changes to its vertices, so that
 * state kept per vertex beside the mesh follows it (NeuralMesh::addObserver()).
 *
 * Every hook is called after the change it reports is complete: the mesh is
 * valid again (as far as the operator keeps it valid: deleteFace() may leave
 * needle eyes) and the mesh's vertex properties are already grown or
 * permuted. A hook may read the mesh but must not change it (no operator,
 * no position write, no property added or removed) and must not add or
 * remove observers. The default hooks do nothing.
 *
 * An observer watches at most one mesh. It is detached when it is destroyed,
 * when the mesh is destroyed, and when the mesh is assigned to (its contents
 * replaced wholesale); a copy of an observer, like a copy of a mesh, starts
 * detached. */
class MeshObserver {
public:
  MeshObserver() = default;
  MeshObserver(const MeshObserver&) {}
  MeshObserver&
  operator=(const MeshObserver&)
  {
    return *this;
  }
  virtual ~MeshObserver();

  /** \brief The mesh this observer is attached to, or nullptr. */
  NeuralMesh*
  observed() const
  {
    return observed_;
  }
  /** \brief Stops watching (no-op when detached). */
  void
  detach();

  /** \brief v was added: by addVertex() (before it returns, v isolated), or
   * by splitEdge() (after the whole split, v linked in). v may be a recycled
   * slot of a removed vertex. */
  virtual void
  onVertexAdded(VertexId /*v*/)
  {}
  /** \brief v was removed (isDeleted(v) holds, its slot is free): by
   * collapse() (its from-vertex, at the end of the collapse), by deleteFace()
   * (each corner left isolated, in the order the corners are appended to the
   * removed list, after the face deletion is complete) and by deleteVertex()
   * (through each deleteFace() it makes, then v itself if still live): once
   * per vertex, in exactly the order of the removed list. */
  virtual void
  onVertexRemoved(VertexId /*v*/)
  {}
  /** \brief Edge e was flipped (after the flip). */
  virtual void
  onFlip(EdgeId /*e*/)
  {}
  /** \brief The mesh was compacted; new_id is what compact() returns (the new
   * id of every old vertex id, Id::kInvalid for the dropped ones). Called
   * after the mesh and its vertex properties were renumbered, before
   * compact() returns. */
  virtual void
  onCompact(const std::vector<std::uint32_t>& /*new_id*/)
  {}
  /** \brief The mesh was cleared (it is empty; its vertex properties remain
   * registered, with no values). */
  virtual void
  onClear()
  {}

private:
  friend class NeuralMesh;
  NeuralMesh* observed_ = nullptr;
};

/** \brief The dynamic triangle mesh of the Smart Growing Cells network: its
 * vertices are the neural vertices, its edges the links between them.
 *
 * A half-edge structure (each edge is a pair of opposite half-edges 2e and
 * 2e+1; boundary half-edges have no face and are linked into boundary loops).
 * Every operator that changes connectivity comes with a predicate
 * (isCollapseOk()/collapse(), isFlipOk()/flip(), addTriangle() refusing by
 * returning an invalid id) and keeps the mesh edge- and vertex-manifold and
 * consistently oriented. Deleted elements are only marked, and their slots
 * are recycled; ids of live elements never change until the mesh is exported.
 * validate() checks every invariant.
 *
 * State kept per vertex can live on the mesh (addVertexProperty(): grown with
 * the vertices, permuted by compact(), copied with the mesh) or beside it,
 * kept in step through a MeshObserver (addObserver()). With no observer
 * registered a hook costs one empty-loop test. */
class NeuralMesh {
public:
  using Position = Eigen::Vector3f;

  /// \name Size and liveness
  ///@{
  /** \brief Removes every element. Registered vertex properties stay
   * registered (emptied), observers stay attached and are told onClear(). */
  void
  clear();
  /** \brief Reserves room for about `vertices` vertices of a closed mesh (and
   * its edges and faces); advise(data, bytes), when given, is called on each
   * newly reserved array before it is touched. */
  void
  reserve(std::size_t vertices, void (*advise)(void*, std::size_t) = nullptr);
  std::size_t
  vertexCapacity() const
  {
    return v_.size();
  }
  std::size_t
  halfedgeCapacity() const
  {
    return he_.size();
  }
  std::size_t
  faceCapacity() const
  {
    return f_halfedge_.size();
  }
  std::size_t
  numVertices() const
  {
    return num_vertices_;
  }
  std::size_t
  numEdges() const
  {
    return num_edges_;
  }
  std::size_t
  numFaces() const
  {
    return num_faces_;
  }
  bool
  isDeleted(VertexId v) const
  {
    return v_deleted_[v.idx] != 0;
  }
  /** \brief Cache hint: starts loading v's position, outgoing half-edge and
   * liveness flag (v < vertexCapacity()). */
  void
  prefetch(VertexId v) const
  {
    detail::prefetch(&v_[v.idx]);
    detail::prefetch(&v_deleted_[v.idx]);
  }
  bool
  isDeleted(EdgeId e) const
  {
    return e_deleted_[e.idx] != 0;
  }
  bool
  isDeleted(FaceId f) const
  {
    return f_deleted_[f.idx] != 0;
  }
  ///@}

  /// \name Connectivity queries
  ///@{
  HalfedgeId
  halfedge(VertexId v) const
  {
    return v_[v.idx].halfedge;
  }
  HalfedgeId
  halfedge(FaceId f) const
  {
    return f_halfedge_[f.idx];
  }
  static HalfedgeId
  halfedge(EdgeId e, int i)
  {
    return HalfedgeId(2 * e.idx + static_cast<std::uint32_t>(i));
  }
  static HalfedgeId
  opposite(HalfedgeId h)
  {
    return HalfedgeId(h.idx ^ 1u);
  }
  static EdgeId
  edge(HalfedgeId h)
  {
    return EdgeId(h.idx >> 1);
  }
  VertexId
  toVertex(HalfedgeId h) const
  {
    return he_[h.idx].to;
  }
  VertexId
  fromVertex(HalfedgeId h) const
  {
    return he_[opposite(h).idx].to;
  }
  HalfedgeId
  next(HalfedgeId h) const
  {
    return he_[h.idx].next;
  }
  HalfedgeId
  prev(HalfedgeId h) const
  {
    return hs_[h.idx].prev;
  }
  FaceId
  face(HalfedgeId h) const
  {
    return hs_[h.idx].face;
  }
  bool
  isBoundary(HalfedgeId h) const
  {
    return !hs_[h.idx].face.valid();
  }
  bool
  isBoundary(EdgeId e) const
  {
    return isBoundary(halfedge(e, 0)) || isBoundary(halfedge(e, 1));
  }
  /** \brief True for a vertex on a boundary (and for an isolated vertex). */
  bool
  isBoundary(VertexId v) const
  {
    const HalfedgeId h = v_[v.idx].halfedge;
    return !h.valid() || isBoundary(h);
  }
  bool
  isIsolated(VertexId v) const
  {
    return !v_[v.idx].halfedge.valid();
  }
  /** \brief A value that changes whenever v's ring may have changed: its
   * neighbours, their order from halfedge(v), or whether v is on a boundary.
   * Stamps come from one clock for all meshes of the process, so a value is
   * never handed out twice (also across compact(), clear() and copies), and
   * a copy of a ring stored with its stamp is current while the two agree. */
  std::uint64_t
  ringStamp(VertexId v) const
  {
    return ring_stamp_[v.idx];
  }
  /** \brief Next outgoing half-edge around the origin of \a h. */
  HalfedgeId
  nextOutgoing(HalfedgeId h) const
  {
    return he_[opposite(h).idx].next;
  }
  /** \brief Calls f(h) for every outgoing half-edge h of v. */
  template <class F>
  void
  forEachOutgoing(VertexId v, F&& f) const
  {
    const HalfedgeId start = v_[v.idx].halfedge;
    if (!start.valid())
      return;
    HalfedgeId h = start;
    do {
      f(h);
      h = nextOutgoing(h);
    } while (h != start);
  }
  /** \brief Calls f(a, b) for every face (v, a, b) at v, its other two
   * corners in orientation order, until a call returns false.
   * \return false when a call returned false. */
  template <class F>
  bool
  allFacesAt(VertexId v, F&& f) const
  {
    const HalfedgeId start = v_[v.idx].halfedge;
    if (!start.valid())
      return true;
    HalfedgeId h = start;
    do {
      if (!isBoundary(h) && !f(toVertex(h), toVertex(next(h))))
        return false;
      h = nextOutgoing(h);
    } while (h != start);
    return true;
  }
  /** \brief Number of edges at v. */
  unsigned
  valence(VertexId v) const;
  /** \brief The half-edge from a to b, or an invalid id. */
  HalfedgeId
  findHalfedge(VertexId a, VertexId b) const;
  /** \brief The three vertices of face f in orientation order. */
  std::array<VertexId, 3>
  faceVertices(FaceId f) const;
  ///@}

  /// \name Geometry
  ///@{
  Position&
  position(VertexId v)
  {
    return v_[v.idx].position;
  }
  const Position&
  position(VertexId v) const
  {
    return v_[v.idx].position;
  }
  /** \brief Unnormalised face normal (twice the area, times the unit normal). */
  Eigen::Vector3f
  faceNormal(FaceId f) const;
  float
  edgeLengthSquared(HalfedgeId h) const
  {
    return (position(toVertex(h)) - position(fromVertex(h))).squaredNorm();
  }
  /** \brief Mean length of the edges at v; 0 for an isolated vertex. */
  float
  meanEdgeLength(VertexId v) const;
  ///@}

  /// \name Construction and topological operators
  ///@{
  /** \brief Adds an isolated vertex at p. */
  VertexId
  addVertex(const Position& p);
  /** \brief Adds triangle (a, b, c), oriented a→b→c. Refuses (returns an
   * invalid id, mesh unchanged) when the result would not be manifold: an
   * interior vertex, an edge already carrying a face on that side, or a
   * second fan at a vertex (a face meeting the mesh only at a corner).
   * With allow_new_fan, a second fan is accepted, as needed while a mesh is
   * built from a triangle list in arbitrary order; validate() reports such a
   * vertex until later faces join its fans. */
  FaceId
  addTriangle(VertexId a, VertexId b, VertexId c, bool allow_new_fan = false);
  /** \brief Splits edge e at p: one new vertex, three new edges and two new
   * faces (one edge and one face on a boundary edge). \return the new vertex. */
  VertexId
  splitEdge(EdgeId e, const Position& p);
  /** \brief True when collapsing h (removing fromVertex(h), merging it into
   * toVertex(h)) keeps the mesh manifold: the link condition, no boundary
   * vertices joined through the interior, no ear faces, no tetrahedron. */
  bool
  isCollapseOk(HalfedgeId h) const;
  /** \brief Collapses h: fromVertex(h) is removed with its edge to
   * toVertex(h), the (up to) two faces at that edge, and one more edge per
   * face. Requires isCollapseOk(h). */
  void
  collapse(HalfedgeId h);
  /** \brief True when the interior edge e can be flipped to connect the two
   * opposite vertices without creating a duplicate edge or a valence below 3. */
  bool
  isFlipOk(EdgeId e) const;
  /** \brief Flips edge e. Requires isFlipOk(e). */
  void
  flip(EdgeId e);
  /** \brief Deletes face f; edges left without faces and vertices left
   * without edges are deleted with it (and appended to *removed when given).
   * Deleting faces may leave a vertex with several fans (a needle eye):
   * the structure represents it, validate() reports it, and the caller is
   * expected to cure it (pcl::sgc::cureBoundaries()). */
  void
  deleteFace(FaceId f, std::vector<VertexId>* removed = nullptr);
  /** \brief Deletes vertex v with all its faces (see deleteFace()). */
  void
  deleteVertex(VertexId v, std::vector<VertexId>* removed = nullptr);
  /** \brief Number of fans (edge-connected groups of faces) around v: 1 for
   * a manifold vertex, more for a needle eye, 0 when isolated. */
  unsigned
  fanCount(VertexId v) const;
  ///@}

  /// \name Vertex properties
  ///@{
  /** \brief Registers a per-vertex array named name, one value per vertex
   * slot (vertexCapacity()), each default_value. The array grows with the
   * vertex slots (addVertex(), splitEdge()), is reserved by reserve(),
   * permuted by compact() like the positions, emptied by clear() and copied
   * with the mesh. A recycled slot keeps the value its previous vertex left
   * (an observer's onVertexAdded() may reset it); a new slot holds
   * default_value. \return an invalid handle when the name is taken. */
  template <class T>
  VertexProperty<T>
  addVertexProperty(const std::string& name, T default_value = T())
  {
    return VertexProperty<T>(vertex_properties_.add<T>(name, std::move(default_value)));
  }
  /** \brief The array named name, or an invalid handle when there is none
   * holding values of type T. */
  template <class T>
  VertexProperty<T>
  getVertexProperty(const std::string& name) const
  {
    return VertexProperty<T>(vertex_properties_.get<T>(name));
  }
  bool
  hasVertexProperty(const std::string& name) const
  {
    return vertex_properties_.contains(name);
  }
  /** \brief Unregisters p's array and invalidates p. */
  template <class T>
  void
  removeVertexProperty(VertexProperty<T>& p)
  {
    vertex_properties_.remove(p.array());
    p = VertexProperty<T>();
  }
  ///@}

  /// \name Observers
  ///@{
  /** \brief Starts telling o about every change (detaching it from another
   * mesh first; a no-op when o watches this one already). Observers are
   * called in the order they were added. o is not owned. */
  void
  addObserver(MeshObserver& o);
  /** \brief Stops telling o (no-op when o does not watch this mesh). */
  void
  removeObserver(MeshObserver& o);
  std::size_t
  numObservers() const
  {
    return observers_.list.size();
  }
  ///@}

  /// \name Checks and export
  ///@{
  /** \brief Checks every invariant of the structure. \return an empty string
   * when valid, else a description of the first violation found. */
  std::string
  validate() const;
  /** \brief Mark-then-compact: drops every deleted element and renumbers the
   * live ones, vertices in the given order (a permutation of the live,
   * non-isolated vertex ids; isolated vertices are dropped), edges and faces
   * in the order of their first vertex, so that neighbours in the mesh are
   * neighbours in memory. \return the new id of every old vertex id
   * (Id::kInvalid for dropped ones). */
  std::vector<std::uint32_t>
  compact(const std::vector<VertexId>& vertex_order);
  /** \brief Index of every live vertex in a compacted vertex array (deleted
   * and isolated vertices map to Id::kInvalid), in increasing id order. */
  std::vector<std::uint32_t>
  compactVertexIndex() const;
  ///@}

private:
  /** The observers of one mesh object: a copied or moved mesh starts with
   * none, and assignment detaches the target's. */
  struct Observers {
    Observers() = default;
    Observers(const Observers&) {}
    Observers&
    operator=(const Observers&)
    {
      detachAll();
      return *this;
    }
    ~Observers() { detachAll(); }
    void
    detachAll();
    std::vector<MeshObserver*> list;
  };
  static void
  setObserved(MeshObserver& o, NeuralMesh* mesh)
  {
    o.observed_ = mesh;
  }
  /// Calls (o->*hook)(args...) on every observer o.
  template <class Hook, class... Args>
  void
  notify(Hook hook, const Args&... args) const
  {
    for (MeshObserver* o : observers_.list)
      (o->*hook)(args...);
  }
  /// A vertex slot for addVertex() and splitEdge(), without notification.
  VertexId
  newVertex(const Position& p);
  HalfedgeId
  newEdge(VertexId from, VertexId to);
  FaceId
  newFace();
  /// Every connectivity write goes through the four setters below, which
  /// renew the ring stamps of the vertices whose rings the write may change.
  void
  link(HalfedgeId a, HalfedgeId b)
  {
    touch(he_[a.idx].to);
    he_[a.idx].next = b;
    hs_[b.idx].prev = a;
  }
  void
  setTo(HalfedgeId h, VertexId v)
  {
    touch(he_[h.idx].to);
    touch(he_[opposite(h).idx].to);
    touch(v);
    he_[h.idx].to = v;
  }
  void
  setFace(HalfedgeId h, FaceId f)
  {
    touch(he_[opposite(h).idx].to);
    hs_[h.idx].face = f;
  }
  void
  setOutgoing(VertexId v, HalfedgeId h)
  {
    touch(v);
    v_[v.idx].halfedge = h;
  }
  /// Renews v's ring stamp.
  void
  touch(VertexId v)
  {
    ring_stamp_[v.idx] = nextStamp();
  }
  static std::uint64_t
  nextStamp()
  {
    return stamp_clock_.fetch_add(1, std::memory_order_relaxed) + 1;
  }
  void
  adjustOutgoingHalfedge(VertexId v);
  void
  removeEdge(EdgeId e);
  void
  removeFace(FaceId f);
  void
  removeVertex(VertexId v);
  void
  takeOverHalfedge(HalfedgeId keep, HalfedgeId gone);
  bool
  relinkFans(const std::array<HalfedgeId, 3>& h,
             std::vector<std::pair<HalfedgeId, HalfedgeId>>& links) const;
  std::string
  validateHalfedge(HalfedgeId h) const;
  std::string
  validateVertex(VertexId v) const;
  std::string
  validateFace(FaceId f) const;

  /** A vertex's position beside its outgoing half-edge (one cache line per
   * ring step). */
  struct Vertex {
    Position position;
    HalfedgeId halfedge; // outgoing; the boundary one on a boundary vertex
  };
  /** The part of a half-edge a walk around a vertex reads (nextOutgoing()
   * and toVertex()); the two of an edge are adjacent, four edges to a cache
   * line. */
  struct Halfedge {
    VertexId to;
    HalfedgeId next;
  };
  /** The rest of a half-edge, in an array of its own. */
  struct HalfedgeSide {
    HalfedgeId prev;
    FaceId face; // invalid on a boundary half-edge
  };
  std::vector<Vertex> v_;
  std::vector<std::uint8_t> v_deleted_;
  std::vector<std::uint64_t> ring_stamp_;
  static std::atomic<std::uint64_t> stamp_clock_;
  std::vector<Halfedge> he_;
  std::vector<HalfedgeSide> hs_;
  std::vector<std::uint8_t> e_deleted_;
  std::vector<HalfedgeId> f_halfedge_;
  std::vector<std::uint8_t> f_deleted_;
  std::vector<VertexId> free_vertices_;
  std::vector<EdgeId> free_edges_;
  std::vector<FaceId> free_faces_;
  std::size_t num_vertices_ = 0;
  std::size_t num_edges_ = 0;
  std::size_t num_faces_ = 0;
  PropertyRegistry vertex_properties_; // size() == v_.size()
  Observers observers_;
};

/** \brief The base of a structure that follows a mesh through the hooks
 * (SignalCounters, RingCache, WinnerIndex): its users attach and detach it,
 * it overrides the hooks it needs (privately). */
class MeshSubscriber : protected MeshObserver {
public:
  /** \brief Follows mesh from now on (detached from another mesh first). */
  void
  attach(NeuralMesh& mesh)
  {
    mesh.addObserver(*this);
  }
  /** \brief Stops following the mesh (no-op when not attached). */
  void
  detach()
  {
    MeshObserver::detach();
  }
  /** \brief The mesh followed, or nullptr. */
  const NeuralMesh*
  attachedMesh() const
  {
    return observed();
  }
};

} // namespace sgc
} // namespace pcl
