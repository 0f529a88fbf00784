#include <gtest/gtest.h>

#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/connected_components.hpp>
#include <boost/graph/graph_concepts.hpp>

#include "wsan/core/boost_graph.hpp"
#include "wsan/core/deployment.hpp"
#include "wsan/levels/level_assignment.hpp"

using namespace wsan;

BOOST_CONCEPT_ASSERT((boost::VertexListGraphConcept<graph>));
BOOST_CONCEPT_ASSERT((boost::IncidenceGraphConcept<graph>));
BOOST_CONCEPT_ASSERT((boost::AdjacencyGraphConcept<graph>));
BOOST_CONCEPT_ASSERT((boost::EdgeListGraphConcept<graph>));

namespace {
template <class G>
std::vector<level> bgl_levels(const G& g, const std::vector<node_id>& targets) {
  using V = typename boost::graph_traits<G>::vertex_descriptor;
  const std::size_t n = num_vertices(g);
  std::vector<level> d(n, unreached);
  for (auto t : targets) d[t] = 0;
  std::vector<boost::default_color_type> color(n);
  auto cmap = boost::make_iterator_property_map(color.begin(), get(boost::vertex_index, g));
  boost::queue<V> q;
  std::vector<V> src(targets.begin(), targets.end());
  boost::breadth_first_search(g, src.begin(), src.end(), q,
                              boost::make_bfs_visitor(boost::record_distances(d.data(), boost::on_tree_edge())), cmap);
  return d;
}
}  // namespace

TEST(BoostGraph, BreadthFirstSearchOnAllThreeRepresentationsMatchesAlgorithm1) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto pts = deploy_uniform(2000, 500, 500, seed);
    const auto g = unit_disk_graph(pts, 20);
    const std::vector<node_id> t = choose_nodes(g.num_nodes(), 3, seed);
    const auto expect = centralized_levels(g, t);
    EXPECT_EQ(bgl_levels(g, t), expect);
    EXPECT_EQ(bgl_levels(to_adjacency_list(g), t), expect);
    EXPECT_EQ(bgl_levels(to_csr_graph(g), t), expect);
  }
}

TEST(BoostGraph, EdgesAndComponentsAgree) {
  const auto g = unit_disk_graph(deploy_uniform(800, 500, 500, 4), 18);
  std::size_t count = 0;
  auto [b, e] = edges(g);
  for (auto it = b; it != e; ++it) {
    EXPECT_LT(source(*it, g), target(*it, g));
    EXPECT_TRUE(g.adjacent(source(*it, g), target(*it, g)));
    ++count;
  }
  EXPECT_EQ(count, g.num_edges());
  std::vector<int> bc(g.num_nodes());
  const int kb = boost::connected_components(g, bc.data());
  std::vector<std::uint32_t> wc;
  EXPECT_EQ(std::size_t(kb), connected_components(g, wc));
  for (node_id v = 0; v < g.num_nodes(); ++v) EXPECT_EQ(std::uint32_t(bc[v]), wc[v]);
}
