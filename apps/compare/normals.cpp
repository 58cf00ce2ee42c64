/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "compare/normals.h"

#include <pcl/features/normal_3d.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/search/kdtree.h>

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/prim_minimum_spanning_tree.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace pcl {
namespace sgc {
namespace apps {

namespace {

struct EdgeCost {
  float cost = 0.0f;
};

using Graph = boost::compressed_sparse_row_graph<boost::directedS,
                                                 boost::no_property,
                                                 EdgeCost,
                                                 boost::no_property,
                                                 std::uint32_t,
                                                 std::size_t>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;

/** The part Hoppe's method adds to the minimum spanning tree: when Prim's algorithm takes a
 * point into the tree (examine_vertex: its predecessor is final then), the point takes the
 * sign of its predecessor's normal, or points up when it is a seed. */
class OrientWhenReached : public boost::default_dijkstra_visitor {
public:
  OrientWhenReached(pcl::PointCloud<pcl::PointNormal>& cloud,
                    const std::vector<Vertex>& predecessor,
                    Vertex root)
  : cloud_(&cloud), predecessor_(&predecessor), root_(root)
  {}

  void
  examine_vertex(Vertex u, const Graph&) const
  {
    if (u == root_)
      return;
    Eigen::Map<Eigen::Vector3f> normal = (*cloud_)[u].getNormalVector3fMap();
    const Vertex parent = (*predecessor_)[u];
    const float agreement =
        parent == root_ ? normal.z() : normal.dot((*cloud_)[parent].getNormalVector3fMap());
    if (agreement < 0.0f)
      normal = -normal;
  }

private:
  pcl::PointCloud<pcl::PointNormal>* cloud_;
  const std::vector<Vertex>* predecessor_;
  Vertex root_;
};

} // namespace

pcl::PointCloud<pcl::PointNormal>::Ptr
orientedNormals(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud,
                int k,
                NormalOrientation orientation,
                const Eigen::Vector3f& viewpoint)
{
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(cloud);
  estimation.setSearchMethod(
      pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  estimation.setKSearch(k);
  // Also for the tree: its propagation starts from these signs and flips what disagrees.
  estimation.setViewPoint(viewpoint.x(), viewpoint.y(), viewpoint.z());
  pcl::PointCloud<pcl::Normal> normals;
  estimation.compute(normals);

  pcl::PointCloud<pcl::PointNormal>::Ptr out(new pcl::PointCloud<pcl::PointNormal>);
  out->reserve(cloud->size());
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    const pcl::Normal& n = normals[i];
    if (!std::isfinite(n.normal_x) || !std::isfinite(n.normal_y) || !std::isfinite(n.normal_z))
      continue;
    pcl::PointNormal q;
    q.getVector3fMap() = (*cloud)[i].getVector3fMap();
    q.getNormalVector3fMap() = n.getNormalVector3fMap();
    q.curvature = n.curvature;
    out->push_back(q);
  }
  out->width = static_cast<std::uint32_t>(out->size());
  out->height = 1;
  out->is_dense = true;
  if (orientation == NormalOrientation::tree)
    orientAlongSpanningTree(*out, k);
  return out;
}

// PCL orients normals only towards a viewpoint; the propagation is written here on Boost
// Graph's Prim. One extra vertex, the root, joins every point at a cost above any real
// edge's (2 plus the point's depth below the highest point, over the height range): Prim's
// algorithm then finishes a connected part of the graph before it takes another root edge,
// and takes the one to the highest point not reached yet, which is the highest point of an
// untouched part. So one run orients every part from its own seed.
void
orientAlongSpanningTree(pcl::PointCloud<pcl::PointNormal>& cloud, int k)
{
  const std::size_t n = cloud.size();
  if (n == 0)
    return;
  const int neighbours =
      static_cast<int>(std::min<std::size_t>(n, static_cast<std::size_t>(k) + 1));
  pcl::KdTreeFLANN<pcl::PointNormal> tree;
  tree.setInputCloud(cloud.makeShared());

  // The edges from each point to its k nearest neighbours, in the order of their sources as
  // the graph stores them, then the root's edges (the root is the last vertex).
  std::vector<std::pair<Vertex, Vertex>> edges;
  std::vector<EdgeCost> costs;
  edges.reserve(n * static_cast<std::size_t>(neighbours));
  costs.reserve(edges.capacity());
  pcl::Indices indices;
  std::vector<float> squared;
  float z_min = std::numeric_limits<float>::max();
  float z_max = std::numeric_limits<float>::lowest();
  for (std::size_t i = 0; i < n; ++i) {
    const pcl::PointNormal& p = cloud[i];
    z_min = std::min(z_min, p.z);
    z_max = std::max(z_max, p.z);
    tree.nearestKSearch(p, neighbours, indices, squared);
    for (const pcl::index_t j : indices) {
      if (static_cast<std::size_t>(j) == i)
        continue;
      const float alignment =
          std::abs(p.getNormalVector3fMap().dot(cloud[j].getNormalVector3fMap()));
      edges.emplace_back(static_cast<Vertex>(i), static_cast<Vertex>(j));
      costs.push_back(EdgeCost{std::max(0.0f, 1.0f - alignment)});
    }
  }
  const auto root = static_cast<Vertex>(n);
  const float height = z_max > z_min ? z_max - z_min : 1.0f;
  for (std::size_t i = 0; i < n; ++i) {
    edges.emplace_back(root, static_cast<Vertex>(i));
    costs.push_back(EdgeCost{2.0f + (z_max - cloud[i].z) / height});
  }
  const Graph graph(boost::edges_are_sorted, edges.begin(), edges.end(), costs.begin(), n + 1);
  edges = {};
  costs = {};
  std::vector<Vertex> predecessor(n + 1);
  boost::prim_minimum_spanning_tree(graph,
                                    predecessor.data(),
                                    boost::root_vertex(root)
                                        .weight_map(boost::get(&EdgeCost::cost, graph))
                                        .visitor(OrientWhenReached(cloud, predecessor, root)));
}

} // namespace apps
} // namespace sgc
} // namespace pcl
