/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <gtest/gtest.h>

#include "learning/signal_counters.h"
#include "mesh/neural_mesh.h"
#include "mesh/ring_cache.h"
#include "mesh/vertex_generations.h"
#include "mesh_operations.h"
#include "neural_mesh_io.h"
#include "procedural_shapes.h"
#include "spatial/winner_index.h"
#include "topology/cut_out.h"
#include "util/random.h"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace sgc {
namespace {

using test::connectedVertices;
using test::randomOperation;
using test::ringsAreCurrent;
using test::toNeuralMesh;

/** Every call, with the mesh's validity and the vertex's liveness seen from
 * inside the hook. */
class Recorder : public MeshObserver {
public:
  std::vector<VertexId> added, removed;
  std::vector<EdgeId> flipped;
  std::vector<std::vector<std::uint32_t>> compactions;
  int clears = 0;
  bool always_valid = true; // validate() passed in every hook but onVertexRemoved
  bool removed_are_deleted = true;
  bool added_are_live = true;

  void
  onVertexAdded(VertexId v) override
  {
    added.push_back(v);
    added_are_live = added_are_live && !observed()->isDeleted(v);
    check();
  }
  void
  onVertexRemoved(VertexId v) override
  {
    removed.push_back(v);
    removed_are_deleted = removed_are_deleted && observed()->isDeleted(v);
  }
  void
  onFlip(EdgeId e) override
  {
    flipped.push_back(e);
    check();
  }
  void
  onCompact(const std::vector<std::uint32_t>& new_id) override
  {
    compactions.push_back(new_id);
    check();
  }
  void
  onClear() override
  {
    ++clears;
    always_valid = always_valid && observed()->numVertices() == 0;
  }

private:
  void
  check()
  {
    always_valid = always_valid && observed()->validate().empty();
  }
};

/** The first live edge of mesh. */
EdgeId
firstLiveEdge(const NeuralMesh& mesh)
{
  std::uint32_t e = 0;
  while (mesh.isDeleted(EdgeId(e)))
    ++e;
  return EdgeId(e);
}

TEST(VertexProperties, GrowWithAddVertexAndSplits)
{
  NeuralMesh mesh = toNeuralMesh(test::icosphere(1));
  VertexProperty<int> p = mesh.addVertexProperty<int>("p", -1);
  ASSERT_TRUE(p.valid());
  EXPECT_EQ(p.vector().size(), mesh.vertexCapacity());
  for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i)
    p[VertexId(i)] = static_cast<int>(i);

  const VertexId m = mesh.splitEdge(EdgeId(0), NeuralMesh::Position(0, 0, 0));
  EXPECT_EQ(p.vector().size(), mesh.vertexCapacity());
  EXPECT_EQ(p[m], -1);
  const VertexId lone = mesh.addVertex(NeuralMesh::Position(1, 1, 1));
  EXPECT_EQ(p.vector().size(), mesh.vertexCapacity());
  EXPECT_EQ(p[lone], -1);
  mesh.reserve(1000);
  EXPECT_EQ(p.vector().size(), mesh.vertexCapacity());
  EXPECT_GE(p.vector().capacity(), 1000u);
  for (std::uint32_t i = 0; i < m.idx; ++i)
    EXPECT_EQ(p[VertexId(i)], static_cast<int>(i));

  // A recycled slot keeps what its previous vertex left.
  p[m] = 42;
  ASSERT_TRUE(mesh.isCollapseOk(mesh.halfedge(m)));
  mesh.collapse(mesh.halfedge(m));
  ASSERT_TRUE(mesh.isDeleted(m));
  const VertexId again = mesh.splitEdge(firstLiveEdge(mesh), NeuralMesh::Position(0, 0, 0));
  ASSERT_EQ(again, m);
  EXPECT_EQ(p[again], 42);
  EXPECT_EQ(mesh.validate(), "");
}

TEST(VertexProperties, AreFoundByNameAndTypeAndRemoved)
{
  NeuralMesh mesh = toNeuralMesh(test::icosphere(0));
  VertexProperty<float> f = mesh.addVertexProperty<float>("weight", 2.5f);
  EXPECT_FALSE(mesh.addVertexProperty<float>("weight").valid()); // name taken
  EXPECT_TRUE(mesh.hasVertexProperty("weight"));
  EXPECT_TRUE(mesh.getVertexProperty<float>("weight").valid());
  EXPECT_FALSE(mesh.getVertexProperty<int>("weight").valid()); // other type
  EXPECT_FALSE(mesh.getVertexProperty<float>("none").valid());
  EXPECT_EQ(mesh.getVertexProperty<float>("weight")[VertexId(3)], 2.5f);
  VertexProperty<bool> flag = mesh.addVertexProperty<bool>("flag", false);
  flag[VertexId(1)] = true;
  EXPECT_TRUE(flag[VertexId(1)]);
  EXPECT_FALSE(flag[VertexId(2)]);
  mesh.removeVertexProperty(f);
  EXPECT_FALSE(f.valid());
  EXPECT_FALSE(mesh.hasVertexProperty("weight"));
  EXPECT_TRUE(mesh.hasVertexProperty("flag"));
}

TEST(VertexProperties, SurviveCopiesAndClear)
{
  NeuralMesh mesh = toNeuralMesh(test::icosphere(1));
  VertexProperty<int> p = mesh.addVertexProperty<int>("p", 0);
  for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i)
    p[VertexId(i)] = static_cast<int>(3 * i);

  NeuralMesh copy = mesh;
  VertexProperty<int> q = copy.getVertexProperty<int>("p");
  ASSERT_TRUE(q.valid());
  EXPECT_EQ(q.vector(), p.vector());
  q[VertexId(0)] = -7; // the copy has arrays of its own
  EXPECT_EQ(p[VertexId(0)], 0);
  copy.splitEdge(EdgeId(1), NeuralMesh::Position(0, 0, 0));
  EXPECT_EQ(q.vector().size(), copy.vertexCapacity());
  EXPECT_EQ(p.vector().size(), mesh.vertexCapacity());

  NeuralMesh assigned;
  assigned = copy;
  EXPECT_EQ(assigned.getVertexProperty<int>("p").vector(), q.vector());

  mesh.clear();
  ASSERT_TRUE(p.valid()); // the handle outlives clear()
  EXPECT_TRUE(p.vector().empty());
  const VertexId v = mesh.addVertex(NeuralMesh::Position(0, 0, 0));
  EXPECT_EQ(p[v], 0);
}

TEST(VertexProperties, ArePermutedByCompactLikeThePositions)
{
  for (NeuralMesh mesh : {toNeuralMesh(test::icosphere(1)),
                          toNeuralMesh(test::gridPatch(6)),
                          toNeuralMesh(test::torusMesh(12, 8))}) {
    VertexProperty<NeuralMesh::Position> where =
        mesh.addVertexProperty<NeuralMesh::Position>("where", NeuralMesh::Position::Zero());
    VertexProperty<std::uint32_t> old_id = mesh.addVertexProperty<std::uint32_t>("old", 0);
    Random rng(17);
    for (int round = 0; round < 5; ++round) {
      for (int i = 0; i < 300; ++i)
        randomOperation(mesh, rng);
      for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i) {
        where[VertexId(i)] = mesh.position(VertexId(i));
        old_id[VertexId(i)] = i;
      }
      // Any permutation: the live vertices in reverse.
      std::vector<VertexId> order = connectedVertices(mesh);
      std::reverse(order.begin(), order.end());
      const std::vector<std::uint32_t> new_id = mesh.compact(order);
      ASSERT_EQ(mesh.validate(), "");
      ASSERT_EQ(where.vector().size(), mesh.vertexCapacity());
      ASSERT_EQ(old_id.vector().size(), mesh.vertexCapacity());
      for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i) {
        const VertexId v(i);
        ASSERT_EQ(where[v], mesh.position(v));
        ASSERT_EQ(old_id[v], order[i].idx);
        ASSERT_EQ(new_id[old_id[v]], i);
      }
    }
  }
}

TEST(MeshObserver, HooksReportEveryOperatorOnce)
{
  NeuralMesh mesh = toNeuralMesh(test::icosphere(2));
  Recorder r;
  mesh.addObserver(r);
  EXPECT_EQ(r.observed(), &mesh);
  mesh.addObserver(r); // already attached: no second registration
  EXPECT_EQ(mesh.numObservers(), 1u);

  const VertexId lone = mesh.addVertex(NeuralMesh::Position(5, 5, 5));
  const VertexId m = mesh.splitEdge(EdgeId(7), NeuralMesh::Position(0, 0, 0));
  EXPECT_EQ(r.added, (std::vector<VertexId>{lone, m}));

  EdgeId flippable;
  for (std::uint32_t e = 0; e < mesh.halfedgeCapacity() / 2 && !flippable.valid(); ++e)
    if (mesh.isFlipOk(EdgeId(e)))
      flippable = EdgeId(e);
  ASSERT_TRUE(flippable.valid());
  mesh.flip(flippable);
  EXPECT_EQ(r.flipped, std::vector<EdgeId>{flippable});

  HalfedgeId h;
  for (std::uint32_t i = 0; i < mesh.halfedgeCapacity() && !h.valid(); ++i)
    if (mesh.isCollapseOk(HalfedgeId(i)))
      h = HalfedgeId(i);
  ASSERT_TRUE(h.valid());
  const VertexId gone = mesh.fromVertex(h);
  mesh.collapse(h);
  EXPECT_EQ(r.removed, std::vector<VertexId>{gone});

  r.removed.clear();
  std::vector<VertexId> removed;
  std::uint32_t interior = 0;
  while (mesh.isDeleted(VertexId(interior)) || mesh.isIsolated(VertexId(interior)))
    ++interior;
  mesh.deleteVertex(VertexId(interior), &removed);
  mesh.deleteVertex(lone, &removed);
  EXPECT_EQ(r.removed, removed);
  EXPECT_EQ(removed.back(), lone);

  const std::vector<std::uint32_t> new_id = mesh.compact(connectedVertices(mesh));
  ASSERT_EQ(r.compactions.size(), 1u);
  EXPECT_EQ(r.compactions[0], new_id);
  mesh.clear();
  EXPECT_EQ(r.clears, 1);
  EXPECT_EQ(r.observed(), &mesh); // clear() keeps the observers

  EXPECT_TRUE(r.always_valid);
  EXPECT_TRUE(r.removed_are_deleted);
  EXPECT_TRUE(r.added_are_live);
  EXPECT_EQ(r.added.size(), 2u); // nothing else added
}

TEST(MeshObserver, RemovalsFollowTheRemovedListThroughCutsAndCures)
{
  for (std::uint32_t start : {5u, 20u, 77u}) {
    NeuralMesh mesh = toNeuralMesh(test::icosphere(2));
    Recorder r;
    mesh.addObserver(r);
    Parameters p;
    std::vector<VertexId> removed;
    // A needle eye next to the cut: curing deletes faces and vertices too.
    std::vector<VertexId> ring;
    mesh.forEachOutgoing(VertexId(start), [&](HalfedgeId h) { ring.push_back(mesh.toVertex(h)); });
    mesh.deleteVertex(ring[0], &removed);
    aggressiveCutOut(mesh, VertexId(start), p, removed);
    cureBoundaries(mesh, ring, p, removed);
    EXPECT_EQ(mesh.validate(), "");
    EXPECT_GE(removed.size(), 2u);
    EXPECT_EQ(r.removed, removed);
    EXPECT_TRUE(r.removed_are_deleted);
    // Each vertex once.
    std::vector<VertexId> sorted = removed;
    std::sort(sorted.begin(), sorted.end(), [](VertexId a, VertexId b) { return a.idx < b.idx; });
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
  }
  // A lone triangle: all three corners, each once.
  NeuralMesh mesh;
  Recorder r;
  mesh.addObserver(r);
  const VertexId a = mesh.addVertex({0, 0, 0});
  const VertexId b = mesh.addVertex({1, 0, 0});
  const VertexId c = mesh.addVertex({0, 1, 0});
  std::vector<VertexId> removed;
  mesh.deleteFace(mesh.addTriangle(a, b, c), &removed);
  EXPECT_EQ(r.removed, removed);
  std::sort(removed.begin(), removed.end(), [](VertexId x, VertexId y) { return x.idx < y.idx; });
  EXPECT_EQ(removed, (std::vector<VertexId>{a, b, c}));
  EXPECT_EQ(mesh.numVertices(), 0u);
}

TEST(MeshObserver, LifetimesOnBothSides)
{
  auto mesh = std::make_unique<NeuralMesh>(toNeuralMesh(test::icosphere(0)));
  {
    Recorder r;
    mesh->addObserver(r);
    EXPECT_EQ(mesh->numObservers(), 1u);
  } // destroyed first: detached
  EXPECT_EQ(mesh->numObservers(), 0u);
  mesh->splitEdge(EdgeId(0), NeuralMesh::Position(0, 0, 0));

  Recorder r, s;
  mesh->addObserver(r);
  const NeuralMesh copy = *mesh;
  EXPECT_EQ(copy.numObservers(), 0u); // observers stay with their object
  const Recorder r2 = r;
  EXPECT_EQ(r2.observed(), nullptr);

  NeuralMesh other = toNeuralMesh(test::icosphere(0));
  other.addObserver(r); // moves over
  EXPECT_EQ(r.observed(), &other);
  EXPECT_EQ(mesh->numObservers(), 0u);
  mesh->addObserver(s);
  *mesh = other; // contents replaced: the target's observers are detached
  EXPECT_EQ(s.observed(), nullptr);
  EXPECT_EQ(r.observed(), &other);
  mesh->addObserver(s);
  mesh.reset(); // destroyed first: the observer is told
  EXPECT_EQ(s.observed(), nullptr);
  s.detach();
}

/** Random splits, collapses, flips, cuts and compactions on a mesh whose
 * counters follow it through the hooks, beside counters kept by hand the way
 * the trainer keeps them: the two must agree bit for bit, and with a plain
 * per-vertex reference. */
TEST(SignalCounters, AttachedCountersAgreeWithCountersKeptByHand)
{
  for (NeuralMesh mesh :
       {toNeuralMesh(test::icosphere(2)), toNeuralMesh(test::torusMesh(16, 10))}) {
    SignalCounters attached, by_hand;
    attached.attach(mesh);
    EXPECT_EQ(attached.attachedMesh(), &mesh);
    std::vector<double> reference(mesh.vertexCapacity(), 1.0);
    for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i) {
      attached.insert(VertexId(i), 1.0);
      by_hand.insert(VertexId(i), 1.0);
    }
    Random rng(29);
    Parameters p;
    std::size_t collapses = 0, cut_vertices = 0, compactions = 0;
    for (int i = 0; i < 6000; ++i) {
      const auto e = EdgeId(rng.index(static_cast<std::uint32_t>(mesh.halfedgeCapacity() / 2)));
      const HalfedgeId h = NeuralMesh::halfedge(e, static_cast<int>(rng.index(2)));
      const std::uint32_t op = rng.index(20);
      if (i % 250 == 249) {
        const std::vector<std::uint32_t> new_id = mesh.compact(connectedVertices(mesh));
        by_hand.renumber(new_id);
        ++compactions;
        std::vector<double> renumbered(mesh.vertexCapacity());
        for (std::uint32_t v = 0; v < new_id.size(); ++v)
          if (new_id[v] != VertexId::kInvalid)
            renumbered[new_id[v]] = reference[v];
        reference.swap(renumbered);
      }
      else if (mesh.isDeleted(e)) {
        continue;
      }
      else if (op < 7) { // a split sharing the counter, as the trainer's
        const VertexId v = mesh.fromVertex(h);
        const VertexId m =
            mesh.splitEdge(e, 0.5f * (mesh.position(v) + mesh.position(mesh.toVertex(h))));
        const double half = 0.5 * by_hand.value(v);
        for (SignalCounters* c : {&attached, &by_hand}) {
          c->set(v, half);
          c->insert(m, half);
        }
        reference.resize(mesh.vertexCapacity());
        reference[v.idx] = reference[m.idx] = 0.5 * reference[v.idx];
      }
      else if (op < 10 && mesh.isCollapseOk(h)) {
        by_hand.erase(mesh.fromVertex(h));
        mesh.collapse(h);
        ++collapses;
      }
      else if (op < 11 && rng.index(4) == 0 && mesh.numVertices() > 300) {
        std::vector<VertexId> removed;
        aggressiveCutOut(mesh, mesh.fromVertex(h), p, removed);
        cut_vertices += removed.size();
        for (const VertexId r : removed)
          if (by_hand.contains(r))
            by_hand.erase(r);
      }
      else if (op < 13 && mesh.isFlipOk(e)) {
        mesh.flip(e);
      }
      else if (op < 15) {
        const double factor = 0.95 + 0.05 * rng.uniform();
        attached.decayAll(factor);
        by_hand.decayAll(factor);
        for (double& x : reference)
          x *= factor;
      }
      else {
        const VertexId v = mesh.fromVertex(h);
        attached.add(v, 1.0);
        by_hand.add(v, 1.0);
        reference[v.idx] += 1.0;
      }
      ASSERT_TRUE(attached.isConsistent());
      ASSERT_EQ(attached.size(), by_hand.size());
      ASSERT_EQ(attached.size(), mesh.numVertices());
      ASSERT_EQ(attached.best(), by_hand.best());
      ASSERT_EQ(attached.worst(), by_hand.worst());
      ASSERT_EQ(attached.mean(), by_hand.mean());
      for (std::uint32_t v = 0; v < mesh.vertexCapacity(); ++v) {
        const VertexId id(v);
        ASSERT_EQ(attached.contains(id), !mesh.isDeleted(id));
        ASSERT_EQ(by_hand.contains(id), attached.contains(id));
        if (attached.contains(id)) {
          ASSERT_EQ(attached.value(id), by_hand.value(id));
          ASSERT_NEAR(attached.value(id), reference[v], 1e-9 * (1.0 + reference[v]));
        }
      }
    }
    ASSERT_EQ(mesh.validate(), "");
    EXPECT_GT(mesh.numVertices(), 150u);
    EXPECT_GT(collapses, 50u);
    EXPECT_GT(cut_vertices, 10u);
    EXPECT_GT(compactions, 10u);
    attached.detach();
    EXPECT_EQ(attached.attachedMesh(), nullptr);
  }
}

TEST(SignalCounters, AttachedCountersDropWhatCompactDropsAndFollowClear)
{
  NeuralMesh mesh = toNeuralMesh(test::icosphere(0));
  SignalCounters counters;
  counters.attach(mesh);
  for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i)
    counters.insert(VertexId(i), 1.0 + i);
  const VertexId lone = mesh.addVertex(NeuralMesh::Position(3, 3, 3));
  counters.insert(lone, 100.0);
  std::vector<VertexId> order = connectedVertices(mesh);
  std::reverse(order.begin(), order.end());
  mesh.compact(order); // drops the isolated vertex
  EXPECT_TRUE(counters.isConsistent());
  EXPECT_EQ(counters.size(), order.size());
  for (std::uint32_t i = 0; i < order.size(); ++i)
    EXPECT_EQ(counters.value(VertexId(i)), 1.0 + order[i].idx);
  mesh.clear();
  EXPECT_EQ(counters.size(), 0u);
  EXPECT_EQ(counters.attachedMesh(), &mesh);
}

TEST(VertexGenerations, BumpOnEveryReuseAndRestartOnCompact)
{
  NeuralMesh mesh = toNeuralMesh(test::icosphere(1));
  VertexGenerations generations(mesh);
  EXPECT_TRUE(mesh.hasVertexProperty("v:generation"));
  // The trainer's bookkeeping: a vector per slot, bumped on registration.
  std::vector<std::uint32_t> by_hand(mesh.vertexCapacity(), 0);
  Random rng(41);
  std::size_t recycled = 0;
  for (int i = 0; i < 4000; ++i) {
    if (i % 500 == 499) {
      mesh.compact(connectedVertices(mesh));
      by_hand.assign(mesh.vertexCapacity(), 0);
    }
    else {
      const std::size_t capacity = mesh.vertexCapacity();
      const VertexId m = randomOperation(mesh, rng);
      by_hand.resize(mesh.vertexCapacity(), 0);
      if (m.valid()) {
        ++by_hand[m.idx];
        recycled += mesh.vertexCapacity() == capacity ? 1 : 0;
      }
    }
    ASSERT_EQ(mesh.getVertexProperty<std::uint32_t>("v:generation").vector(), by_hand);
  }
  EXPECT_GT(recycled, 100u);
}

TEST(VertexGenerations, RemoveTheirPropertyWhenDestroyed)
{
  NeuralMesh mesh = toNeuralMesh(test::icosphere(0));
  {
    VertexGenerations generations(mesh, "gen");
    EXPECT_TRUE(mesh.hasVertexProperty("gen"));
    EXPECT_TRUE(generations.attached());
    EXPECT_EQ(generations[VertexId(0)], 0u);
  }
  EXPECT_FALSE(mesh.hasVertexProperty("gen"));
  EXPECT_EQ(mesh.numObservers(), 0u);
}

TEST(RingCache, AttachedCacheFitsItselfAndStaysCurrent)
{
  NeuralMesh mesh = toNeuralMesh(test::torusMesh(12, 8));
  RingCache cache;
  cache.attach(mesh);
  Random rng(43);
  for (int i = 0; i < 3000; ++i) {
    if (i % 400 == 399)
      mesh.compact(connectedVertices(mesh));
    else
      randomOperation(mesh, rng);
    ASSERT_EQ(cache.size(), mesh.vertexCapacity()); // no fit() needed
    ASSERT_TRUE(ringsAreCurrent(mesh, cache)) << "after operation " << i;
  }
  mesh.clear();
  EXPECT_EQ(cache.size(), 0u);
}

TEST(WinnerIndex, AttachedIndexRebuildsOnceAfterACompact)
{
  NeuralMesh mesh = toNeuralMesh(test::icosphere(2));
  WinnerIndex index;
  index.attach(mesh);
  index.rebuild(mesh);
  const std::size_t built = index.rebuilds();
  const Eigen::Vector3f p(0.3f, 0.2f, 0.9f);
  EXPECT_EQ(index.candidate(p, mesh), WinnerIndex::bruteForce(mesh, p));
  EXPECT_EQ(index.rebuilds(), built);

  // Every second vertex first in the new order: ids change, positions do not.
  std::vector<VertexId> order = connectedVertices(mesh);
  std::stable_partition(order.begin(), order.end(), [](VertexId v) { return v.idx % 2 == 0; });
  mesh.compact(order);
  EXPECT_EQ(index.candidate(p, mesh), WinnerIndex::bruteForce(mesh, p));
  EXPECT_EQ(index.rebuilds(), built + 1);
  EXPECT_EQ(index.candidate(p, mesh), WinnerIndex::bruteForce(mesh, p));
  EXPECT_EQ(index.rebuilds(), built + 1);

  // An explicit rebuild right after compact(): no second one.
  mesh.compact(connectedVertices(mesh));
  index.rebuild(mesh);
  EXPECT_EQ(index.candidate(p, mesh), WinnerIndex::bruteForce(mesh, p));
  EXPECT_EQ(index.rebuilds(), built + 2);
}

} // namespace
} // namespace sgc
} // namespace pcl
