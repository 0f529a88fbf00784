#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "wsan/core/deployment.hpp"
#include "wsan/core/graph6.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/core/random.hpp"
#include "wsan/core/topology.hpp"

using namespace wsan;

TEST(UnitDiskGraph, EqualsAllPairsOnRandomDeployments) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    rng r(seed);
    const std::size_t n = 1 + r.below(300);
    const double rc = r.uniform(1, 120);
    const auto pts = deploy_uniform(n, 400, 300, seed, seed % 2 == 0);
    SCOPED_TRACE("seed=" + std::to_string(seed) + " n=" + std::to_string(n) + " rc=" + std::to_string(rc));
    EXPECT_EQ(unit_disk_graph(pts, rc), unit_disk_graph_all_pairs(pts, rc));
  }
}

TEST(UnitDiskGraph, DistanceExactlyRcIsAnEdge) {
  std::vector<point> pts{{0, 0}, {3, 4}, {3, 4.0000001}};
  const auto g = unit_disk_graph(pts, 5.0);
  EXPECT_TRUE(g.adjacent(0, 1));
  EXPECT_FALSE(g.adjacent(0, 2));
  EXPECT_TRUE(g.adjacent(1, 2));
}

TEST(UnitDiskGraph, CoincidentPointsAndSparseBoxes) {
  std::vector<point> pts{{0, 0}, {0, 0}, {1e6, 1e6}, {1e6 + 1, 1e6}};
  const auto g = unit_disk_graph(pts, 2.0);  // huge box, tiny radius: cell side is enlarged, result unchanged
  EXPECT_EQ(g, unit_disk_graph_all_pairs(pts, 2.0));
  EXPECT_EQ(g.num_edges(), 2u);
}

TEST(UnitDiskGraph, RejectsBadInput) {
  std::vector<point> pts{{0, 0}, {1, 1}};
  EXPECT_THROW(unit_disk_graph(pts, 0), std::invalid_argument);
  EXPECT_THROW(unit_disk_graph(pts, -1), std::invalid_argument);
  pts[1].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(unit_disk_graph(pts, 1), std::invalid_argument);
  EXPECT_EQ(unit_disk_graph(std::vector<point>{}, 1.0).num_nodes(), 0u);
}

TEST(Graph, FromEdgesMergesDuplicatesAndValidates) {
  std::vector<std::pair<node_id, node_id>> e{{0, 1}, {1, 0}, {1, 2}, {0, 1}};
  const auto g = graph::from_edges(4, e);
  EXPECT_EQ(g.num_edges(), 2u);
  EXPECT_EQ(g.degree(1), 2u);
  EXPECT_EQ(g.degree(3), 0u);
  EXPECT_EQ(g.edge_list(), (std::vector<std::pair<node_id, node_id>>{{0, 1}, {1, 2}}));
  std::vector<std::pair<node_id, node_id>> loop{{2, 2}}, out{{0, 4}};
  EXPECT_THROW(graph::from_edges(4, loop), std::invalid_argument);
  EXPECT_THROW(graph::from_edges(4, out), std::invalid_argument);
}

TEST(Graph, SpatialOrderIsAPermutation) {
  const auto pts = deploy_uniform(1000, 100, 100, 3, false);
  auto perm = spatial_order(pts, 10);
  ASSERT_EQ(perm.size(), pts.size());
  std::sort(perm.begin(), perm.end());
  for (node_id i = 0; i < perm.size(); ++i) EXPECT_EQ(perm[i], i);
}

TEST(Graph, HilbertIndexIsABijectionWithUnitSteps) {
  for (unsigned bits : {1u, 2u, 3u, 5u}) {
    const std::uint32_t side = 1u << bits;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> at(std::size_t(side) * side, {side, side});
    for (std::uint32_t x = 0; x < side; ++x)
      for (std::uint32_t y = 0; y < side; ++y) {
        const auto d = detail::hilbert_index(x, y, bits);
        ASSERT_LT(d, at.size());
        ASSERT_EQ(at[d].first, side) << "index " << d << " hit twice";
        at[d] = {x, y};
      }
    for (std::size_t d = 1; d < at.size(); ++d) {  // consecutive cells along the curve share a side
      const auto dx = std::abs(int(at[d].first) - int(at[d - 1].first)), dy = std::abs(int(at[d].second) - int(at[d - 1].second));
      EXPECT_EQ(dx + dy, 1) << "bits=" << bits << " d=" << d;
    }
  }
}

TEST(Graph, ConnectedComponents) {
  std::vector<std::pair<node_id, node_id>> e{{0, 1}, {2, 3}, {3, 4}};
  std::vector<std::uint32_t> c;
  EXPECT_EQ(connected_components(graph::from_edges(6, e), c), 3u);
  EXPECT_EQ(c, (std::vector<std::uint32_t>{0, 0, 1, 1, 1, 2}));
}

TEST(Graph6, ParsesGengOutputAndRejectsGarbage) {
  // 'B' = 3 nodes; 'w' = 63 + 0b111000: bits x01, x02, x12 all set (K3).
  const auto k3 = parse_graph6("Bw");
  EXPECT_EQ(k3.num_edges(), 3u);
  const auto p3 = parse_graph6("Bg");  // 'g' = 63 + 0b101000: x01 and x12 set, x02 clear: the path 0-1-2
  EXPECT_EQ(p3.edge_list(), (std::vector<std::pair<node_id, node_id>>{{0, 1}, {1, 2}}));
  EXPECT_EQ(parse_graph6("C~").num_edges(), 6u);  // K4
  EXPECT_THROW(parse_graph6(""), std::invalid_argument);
  EXPECT_THROW(parse_graph6("C~~"), std::invalid_argument);
  EXPECT_THROW(parse_graph6("C\x01"), std::invalid_argument);
}

TEST(Graph6, AutomorphismsAndTargetSetsUpToSymmetry) {
  const auto k4 = parse_graph6("C~");
  EXPECT_EQ(automorphisms(k4).size(), 24u);
  // K4: one orbit per subset size.
  EXPECT_EQ(subsets_up_to_symmetry(4, automorphisms(k4)).size(), 4u);
  const auto p3 = parse_graph6("Bg");
  EXPECT_EQ(automorphisms(p3).size(), 2u);
  // Path 0-1-2: {0}~{2}, {1}, {0,1}~{1,2}, {0,2}, {0,1,2}.
  EXPECT_EQ(subsets_up_to_symmetry(3, automorphisms(p3)), (std::vector<std::uint32_t>{1, 2, 3, 5, 7}));
}

TEST(Graph6, AutomorphismsByBacktrackingEqualTheBruteForce) {
  // The backtracking search against every one of the n! permutations, list for list (same order), on
  // random graphs of 1..8 nodes of every density (seed 2026), K8 (8! automorphisms) and the empty graph.
  auto brute = [](const graph& g) {
    std::vector<node_id> p(g.num_nodes());
    std::iota(p.begin(), p.end(), node_id{0});
    std::vector<std::vector<node_id>> out;
    const auto edges = g.edge_list();
    do {
      if (std::all_of(edges.begin(), edges.end(), [&](const auto& uv) { return g.adjacent(p[uv.first], p[uv.second]); })) out.push_back(p);
    } while (std::next_permutation(p.begin(), p.end()));
    return out;
  };
  std::vector<graph> gs = {complete_graph(8), graph::from_edges(7, std::vector<std::pair<node_id, node_id>>{})};
  rng r(2026);
  for (int i = 0; i < 120; ++i) {
    const std::size_t n = 1 + i % 8;
    std::vector<std::pair<node_id, node_id>> e;
    const double density = double(i % 5) / 4.0;
    for (node_id u = 0; u < n; ++u)
      for (node_id v = u + 1; v < n; ++v)
        if (r.uniform01() < density) e.emplace_back(u, v);
    gs.push_back(graph::from_edges(n, e));
  }
  std::size_t nontrivial = 0;
  for (const auto& g : gs) {
    const auto a = automorphisms(g);
    ASSERT_EQ(a, brute(g)) << g.num_nodes() << " nodes, " << g.num_edges() << " edges";
    nontrivial += a.size() > 1;
  }
  EXPECT_EQ(automorphisms(complete_graph(8)).size(), 40320u);
  EXPECT_GT(nontrivial, 60u);
}

TEST(Graph, WithIsolatedVerticesKeepsEveryEdge) {
  const auto g = graph::from_edges(4, std::vector<std::pair<node_id, node_id>>{{0, 1}, {1, 2}, {2, 3}, {3, 0}});
  const auto h = g.with_isolated_vertices(2);
  ASSERT_EQ(h.num_nodes(), 6u);
  EXPECT_EQ(h.edge_list(), g.edge_list());
  EXPECT_EQ(h.degree(4), 0u);
  EXPECT_EQ(h.degree(5), 0u);
  EXPECT_TRUE(h.adjacent(3, 0));
  EXPECT_EQ(h, graph::from_edges(6, g.edge_list()));
}

TEST(Graph, NamedSmallGraphsAndHopDiameter) {
  EXPECT_EQ(path_graph(5).num_edges(), 4u);
  EXPECT_EQ(cycle_graph(5).num_edges(), 5u);
  EXPECT_EQ(complete_graph(5).num_edges(), 10u);
  EXPECT_THROW(cycle_graph(2), std::invalid_argument);
  EXPECT_EQ(hop_diameter(path_graph(6)), 5u);
  EXPECT_EQ(hop_diameter(cycle_graph(7)), 3u);
  EXPECT_EQ(hop_diameter(complete_graph(4)), 1u);
  EXPECT_EQ(hop_diameter(path_graph(1)), 0u);
  // Induced by members: {0,1,2} and {4,5} of a 6-path with node 3 left out.
  EXPECT_EQ(hop_diameter(path_graph(6), std::vector<char>{1, 1, 1, 0, 1, 1}), 2u);
  // Against one BFS per node (Algorithm 1) on random unit-disk graphs.
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto g = unit_disk_graph(deploy_uniform_connected(60, 300, 300, 70, seed), 70);
    std::uint32_t ref = 0;
    for (node_id v = 0; v < g.num_nodes(); ++v)
      for (level l : centralized_levels(g, std::vector<node_id>{v})) ref = std::max<std::uint32_t>(ref, l);
    EXPECT_EQ(hop_diameter(g), ref) << "seed " << seed;
  }
}

TEST(Topology, MemberComponentsAreTheInducedSubgraphsComponents) {
  // Path 0-1-2-3-4 with members {0, 1, 3, 4}: node 2 is not a member, so two clusters.
  const auto g = path_graph(5);
  const std::vector<char> m{1, 1, 0, 1, 1};
  EXPECT_EQ(member_components(g, m), (std::vector<std::vector<node_id>>{{0, 1}, {3, 4}}));
  const std::vector<char> all(5, 1);
  EXPECT_EQ(member_components(g, all).size(), 1u);
  EXPECT_TRUE(member_components(g, std::vector<char>(5, 0)).empty());
}

namespace {
/// Whether h is g renamed: h's node k is g's node old_id[k] (old_id a permutation), same edges.
bool is_renaming(const graph& g, const graph& h, const std::vector<node_id>& old_id) {
  if (g.num_nodes() != h.num_nodes() || g.num_edges() != h.num_edges() || old_id.size() != g.num_nodes()) return false;
  std::vector<char> seen(old_id.size(), 0);
  for (node_id o : old_id) {
    if (o >= seen.size() || seen[o]) return false;
    seen[o] = 1;
  }
  for (node_id u = 0; u < h.num_nodes(); ++u) {
    const auto nb = h.neighbours(u);
    if (!std::is_sorted(nb.begin(), nb.end())) return false;
    for (node_id v : nb)
      if (!g.adjacent(old_id[u], old_id[v])) return false;
  }
  return true;
}
}  // namespace

TEST(SpatialUnitDiskGraph, IsTheUnitDiskGraphRenamedAlongTheHilbertCurve) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    rng r(seed);
    const std::size_t n = 1 + r.below(400);
    const double rc = r.uniform(1, 120);
    SCOPED_TRACE("seed=" + std::to_string(seed) + " n=" + std::to_string(n) + " rc=" + std::to_string(rc));
    auto pts = deploy_uniform(n, 400, 300, seed, false);
    if (seed % 5 == 0) pts.insert(pts.end(), pts.begin(), pts.begin() + std::ptrdiff_t(n / 3));  // coincident points
    const spatial_graph sg = spatial_unit_disk_graph(pts, rc);
    const graph g = unit_disk_graph(pts, rc);
    ASSERT_TRUE(is_renaming(g, sg.g, sg.old_id));
    for (node_id k = 0; k < sg.positions.size(); ++k) ASSERT_EQ(sg.positions[k], pts[sg.old_id[k]]);
    // the numbering: cells of side r_c (over the points' bounding box) in Hilbert order, ties by input index
    double x0 = pts[0].x(), y0 = pts[0].y(), x1 = x0, y1 = y0;
    for (const auto& p : pts) x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y()), x1 = std::max(x1, p.x()), y1 = std::max(y1, p.y());
    double side = rc;
    while ((std::floor((x1 - x0) / side) + 1) * (std::floor((y1 - y0) / side) + 1) > 2.0 * double(pts.size()) + 16.0) side *= 1.5;
    const auto nx = std::int64_t(std::floor((x1 - x0) / side)) + 1, ny = std::int64_t(std::floor((y1 - y0) / side)) + 1;
    unsigned bits = 0;
    while ((std::int64_t{1} << bits) < std::max(nx, ny)) ++bits;
    auto key = [&](node_id k) {
      const point& p = sg.positions[k];
      const auto cx = std::min<std::int64_t>(nx - 1, std::int64_t((p.x() - x0) / side)), cy = std::min<std::int64_t>(ny - 1, std::int64_t((p.y() - y0) / side));
      return std::pair(detail::hilbert_index(std::uint32_t(cx), std::uint32_t(cy), bits), sg.old_id[k]);
    };
    for (node_id k = 1; k < sg.positions.size(); ++k) ASSERT_LT(key(k - 1), key(k)) << "ids " << k - 1 << ", " << k;
  }
}

TEST(SpatialUnitDiskGraph, TheRenamingCheckCatchesAMissingEdgeAndABadPermutation) {
  const auto pts = deploy_uniform(200, 100, 100, 3, false);
  const graph g = unit_disk_graph(pts, 15);
  spatial_graph sg = spatial_unit_disk_graph(pts, 15);
  ASSERT_TRUE(is_renaming(g, sg.g, sg.old_id));
  auto edges = sg.g.edge_list();
  edges.pop_back();
  EXPECT_FALSE(is_renaming(g, graph::from_edges(sg.g.num_nodes(), edges), sg.old_id));
  std::swap(sg.old_id[0], sg.old_id[1]);
  EXPECT_FALSE(is_renaming(g, sg.g, sg.old_id));
}

TEST(SpatialUnitDiskGraph, EmptyInputAndBadInput) {
  EXPECT_EQ(spatial_unit_disk_graph({}, 1).g.num_nodes(), 0u);
  const std::vector<point> pts{{0, 0}, {1, std::nan("")}};
  try {
    spatial_unit_disk_graph(pts, 1);
    FAIL() << "a NaN coordinate was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("spatial_unit_disk_graph: node 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(spatial_unit_disk_graph(pts, 0), std::invalid_argument);
  EXPECT_THROW(spatial_unit_disk_graph(pts, std::numeric_limits<double>::infinity()), std::invalid_argument);
}
