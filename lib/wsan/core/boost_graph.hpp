// wsan/core/boost_graph.hpp — wsan::graph as a Boost.Graph graph: a model of VertexListGraph, IncidenceGraph,
// AdjacencyGraph and EdgeListGraph (undirected), with an identity vertex_index map, so that every BGL
// algorithm (breadth_first_search, connected_components, ...) runs on it directly, without copying.
// Also: copies into boost::adjacency_list and boost::compressed_sparse_row_graph (for comparisons).
#pragma once

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/graph_traits.hpp>
#include <boost/graph/properties.hpp>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/iterator/iterator_facade.hpp>
#include <boost/property_map/property_map.hpp>
#include <utility>  // std::pair

#include "wsan/core/topology.hpp"

namespace wsan {

/// An undirected edge as BGL sees it: (source, target) plus its slot in the adjacency array.
struct bgl_edge {
  node_id u = no_node, v = no_node;
  std::uint32_t slot = 0;
  friend bool operator==(const bgl_edge& a, const bgl_edge& b) {
    return (a.u == b.u && a.v == b.v) || (a.u == b.v && a.v == b.u);
  }
  friend bool operator!=(const bgl_edge& a, const bgl_edge& b) { return !(a == b); }
};

namespace detail {

class bgl_out_edge_iterator
    : public boost::iterator_facade<bgl_out_edge_iterator, bgl_edge, std::random_access_iterator_tag, bgl_edge, std::ptrdiff_t> {
public:
  bgl_out_edge_iterator() = default;
  bgl_out_edge_iterator(const graph* g, node_id u, std::uint32_t k) : g_(g), u_(u), k_(k) {}

private:
  friend class boost::iterator_core_access;
  bgl_edge dereference() const { return {u_, g_->adjacency()[k_], k_}; }
  bool equal(const bgl_out_edge_iterator& o) const { return k_ == o.k_; }
  void increment() { ++k_; }
  void decrement() { --k_; }
  void advance(std::ptrdiff_t n) { k_ = static_cast<std::uint32_t>(std::ptrdiff_t(k_) + n); }
  std::ptrdiff_t distance_to(const bgl_out_edge_iterator& o) const { return std::ptrdiff_t(o.k_) - std::ptrdiff_t(k_); }
  const graph* g_ = nullptr;
  node_id u_ = 0;
  std::uint32_t k_ = 0;
};

/// Walks the adjacency array, yielding each undirected edge once (u < v).
class bgl_edge_iterator : public boost::iterator_facade<bgl_edge_iterator, bgl_edge, std::forward_iterator_tag, bgl_edge> {
public:
  bgl_edge_iterator() = default;
  bgl_edge_iterator(const graph* g, bool end) : g_(g) {
    if (end || g->num_nodes() == 0) { u_ = static_cast<node_id>(g->num_nodes()); k_ = static_cast<std::uint32_t>(g->adjacency().size()); }
    else settle();
  }

private:
  friend class boost::iterator_core_access;
  bgl_edge dereference() const { return {u_, g_->adjacency()[k_], k_}; }
  bool equal(const bgl_edge_iterator& o) const { return k_ == o.k_; }
  void increment() { ++k_; settle(); }
  void settle() {
    const auto& off = g_->offsets();
    const auto& adj = g_->adjacency();
    while (k_ < adj.size()) {
      while (k_ >= off[u_ + 1]) ++u_;
      if (adj[k_] > u_) return;
      ++k_;
    }
    u_ = static_cast<node_id>(g_->num_nodes());
  }
  const graph* g_ = nullptr;
  node_id u_ = 0;
  std::uint32_t k_ = 0;
};

struct bgl_traversal_category : boost::vertex_list_graph_tag, boost::incidence_graph_tag, boost::adjacency_graph_tag,
                                boost::edge_list_graph_tag {};

}  // namespace detail

// --- the BGL interface, found by ADL on wsan::graph ---
inline std::pair<boost::counting_iterator<node_id>, boost::counting_iterator<node_id>> vertices(const graph& g) {
  return {boost::counting_iterator<node_id>(0), boost::counting_iterator<node_id>(static_cast<node_id>(g.num_nodes()))};
}
inline std::size_t num_vertices(const graph& g) { return g.num_nodes(); }
inline std::pair<detail::bgl_out_edge_iterator, detail::bgl_out_edge_iterator> out_edges(node_id u, const graph& g) {
  return {{&g, u, g.offsets()[u]}, {&g, u, g.offsets()[u + 1]}};
}
inline std::size_t out_degree(node_id u, const graph& g) { return g.degree(u); }
inline std::size_t degree(node_id u, const graph& g) { return g.degree(u); }
inline node_id source(const bgl_edge& e, const graph&) { return e.u; }
inline node_id target(const bgl_edge& e, const graph&) { return e.v; }
inline std::pair<const node_id*, const node_id*> adjacent_vertices(node_id u, const graph& g) {
  auto nb = g.neighbours(u);
  return {nb.data(), nb.data() + nb.size()};
}
inline std::pair<detail::bgl_edge_iterator, detail::bgl_edge_iterator> edges(const graph& g) { return {{&g, false}, {&g, true}}; }
inline std::size_t num_edges(const graph& g) { return g.num_edges(); }
inline boost::typed_identity_property_map<node_id> get(boost::vertex_index_t, const graph&) { return {}; }

/// A boost::adjacency_list<vecS, vecS, undirectedS> copy of g.
using bgl_adjacency_list = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
inline bgl_adjacency_list to_adjacency_list(const graph& g) {
  bgl_adjacency_list out(g.num_nodes());
  for (node_id u = 0; u < g.num_nodes(); ++u)
    for (node_id v : g.neighbours(u))
      if (u < v) boost::add_edge(u, v, out);
  return out;
}

/// A boost::compressed_sparse_row_graph copy of g (directed CSR holding both orientations).
using bgl_csr_graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, boost::no_property,
                                                        boost::no_property, std::uint32_t, std::uint32_t>;
inline bgl_csr_graph to_csr_graph(const graph& g) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> e;
  e.reserve(g.adjacency().size());
  for (node_id u = 0; u < g.num_nodes(); ++u)
    for (node_id v : g.neighbours(u)) e.emplace_back(u, v);
  return bgl_csr_graph(boost::edges_are_sorted, e.begin(), e.end(), static_cast<std::uint32_t>(g.num_nodes()));
}

}  // namespace wsan

namespace boost {
template <>
struct graph_traits<wsan::graph> {
  using vertex_descriptor = wsan::node_id;
  using edge_descriptor = wsan::bgl_edge;
  using directed_category = undirected_tag;
  using edge_parallel_category = disallow_parallel_edge_tag;
  using traversal_category = wsan::detail::bgl_traversal_category;
  using vertex_iterator = counting_iterator<wsan::node_id>;
  using out_edge_iterator = wsan::detail::bgl_out_edge_iterator;
  using adjacency_iterator = const wsan::node_id*;
  using edge_iterator = wsan::detail::bgl_edge_iterator;
  using vertices_size_type = std::size_t;
  using edges_size_type = std::size_t;
  using degree_size_type = std::size_t;
  using in_edge_iterator = void;
  static vertex_descriptor null_vertex() { return wsan::no_node; }
};
template <>
struct property_map<wsan::graph, vertex_index_t> {
  using type = typed_identity_property_map<wsan::node_id>;
  using const_type = type;
};
}  // namespace boost
