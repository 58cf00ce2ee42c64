/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <gtest/gtest.h>

#include "mesh/neural_mesh.h"
#include "neural_mesh_io.h"
#include "procedural_shapes.h"
#include "topology/cut_out.h"
#include "util/random.h"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace sgc {
namespace {

using test::toNeuralMesh;

std::vector<VertexId>
connectedVertices(const NeuralMesh& mesh)
{
  std::vector<VertexId> live;
  for (std::uint32_t i = 0; i < mesh.vertexCapacity(); ++i)
    if (!mesh.isDeleted(VertexId(i)) && !mesh.isIsolated(VertexId(i)))
      live.push_back(VertexId(i));
  return live;
}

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

/** A random split, collapse or flip (the operator, or nothing when the drawn
 * edge is deleted or refuses). \return the vertex a split added. */
VertexId
randomOperation(NeuralMesh& mesh, Random& rng)
{
  const auto e = EdgeId(rng.index(static_cast<std::uint32_t>(mesh.halfedgeCapacity() / 2)));
  if (mesh.isDeleted(e))
    return VertexId();
  const HalfedgeId h = NeuralMesh::halfedge(e, static_cast<int>(rng.index(2)));
  switch (rng.index(3)) {
  case 0:
    return mesh.splitEdge(
        e, 0.5f * (mesh.position(mesh.fromVertex(h)) + mesh.position(mesh.toVertex(h))));
  case 1:
    if (mesh.isCollapseOk(h))
      mesh.collapse(h);
    break;
  default:
    if (mesh.isFlipOk(e))
      mesh.flip(e);
  }
  return VertexId();
}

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

} // namespace
} // namespace sgc
} // namespace pcl
