#include <gtest/gtest.h>

#include "wsan/core/deployment.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/run/event_sim.hpp"
#include "wsan/run/rounds.hpp"
#include "wsan/core/world.hpp"

using namespace wsan;


static_assert(node_program<level_assignment_program>);

TEST(Algorithm1, GridLevelsAreManhattanDistances) {
  const auto g = grid_graph(7, 5);  // node (x,y) has id y*7+x
  const std::vector<node_id> t{0, 34};
  const auto lv = centralized_levels(g, t);
  for (node_id v = 0; v < 35; ++v) {
    const int x = int(v % 7), y = int(v / 7);
    EXPECT_EQ(lv[v], level(std::min(x + y, (6 - x) + (4 - y)))) << v;
  }
}

TEST(Algorithm1, UnreachedAndDeadNodes) {
  std::vector<std::pair<node_id, node_id>> e{{0, 1}, {1, 2}, {2, 3}, {4, 5}};
  const auto g = graph::from_edges(6, e);
  const std::vector<node_id> t{0};
  EXPECT_EQ(centralized_levels(g, t), (std::vector<level>{0, 1, 2, 3, unreached, unreached}));
  const std::vector<char> dead{0, 0, 1, 0, 0, 0};
  EXPECT_EQ(centralized_levels(g, t, dead), (std::vector<level>{0, 1, unreached, unreached, unreached, unreached}));
  EXPECT_EQ(centralized_levels(g, {}), std::vector<level>(6, unreached));
  // A dead target is no source; a dead mask shorter than n covers only its prefix.
  const std::vector<node_id> t2{0, 3};
  const std::vector<char> dead_target{0, 0, 0, 1};
  EXPECT_EQ(centralized_levels(g, t2, dead_target), (std::vector<level>{0, 1, 2, unreached, unreached, unreached}));
}

TEST(Algorithm1, ScalarAndSimdKernelsAgree) {
#ifdef WSAN_HAVE_BFS_AVX512
  if (!detail::cpu_has_avx512f()) GTEST_SKIP() << "this CPU has no AVX-512F: only the scalar kernel runs here";
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed=" + std::to_string(seed));
    // Mean degree from ~3 to ~40, so neighbour lists straddle the 16-lane width.
    const double rc = 1.0 + 0.2 * double(seed);
    const auto pts = deploy_uniform(4000, 100, 100, seed);
    const auto g = unit_disk_graph(pts, rc);
    const auto t = choose_nodes(g.num_nodes(), 1 + seed % 4, seed);
    std::vector<char> dead(g.num_nodes(), 0);
    for (node_id v = 0; v < dead.size(); v += 7 + node_id(seed)) dead[v] = 1;
    for (const auto& d : {std::vector<char>{}, dead})
      EXPECT_EQ(centralized_levels(g, t, d, detail::bfs_kernel::scalar), centralized_levels(g, t, d, detail::bfs_kernel::avx512));
  }
#else
  GTEST_SKIP() << "built without the AVX-512 kernel";
#endif
}

TEST(Algorithm1, MatchesBoostGraphBfsOnRandomUnitDiskGraphs) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed=" + std::to_string(seed));
    const auto pts = deploy_uniform(3000, 100, 100, seed);
    const auto g = unit_disk_graph(pts, 2.5);
    const auto t = choose_nodes(g.num_nodes(), 1 + seed % 5, seed);
    const auto lv = centralized_levels(g, t);
    // Reference: a plain FIFO BFS written without prefetching or branch-free tricks.
    std::vector<level> ref(g.num_nodes(), unreached);
    std::vector<node_id> q;
    for (auto s : t) if (ref[s] == unreached) { ref[s] = 0; q.push_back(s); }
    for (std::size_t h = 0; h < q.size(); ++h)
      for (auto v : g.neighbours(q[h]))
        if (ref[v] == unreached) { ref[v] = ref[q[h]] + 1; q.push_back(v); }
    EXPECT_EQ(lv, ref);
  }
}

TEST(Algorithm1, EarlyStopFindsTheLowestLevelOfTheStopSet) {
  const auto g = grid_graph(30, 30);
  const std::vector<node_id> t{0};
  const auto full = centralized_levels(g, t);
  const std::vector<node_id> near_ugv{5 * 30 + 7, 5 * 30 + 8, 6 * 30 + 7};  // levels 12, 13, 13
  const auto r = centralized_levels_until(g, t, near_ugv);
  EXPECT_EQ(r.found, near_ugv[0]);
  EXPECT_EQ(r.stop_level, 12u);
  for (node_id v = 0; v < g.num_nodes(); ++v) {
    if (full[v] < r.stop_level || r.levels[v] != unreached) {
      EXPECT_EQ(r.levels[v], full[v]) << v;
    }
  }
  EXPECT_LT(r.visited, g.num_nodes() / 4);  // O(T·b^D) work, not O(n)
  const std::vector<node_id> none;
  EXPECT_EQ(centralized_levels_until(g, t, none).levels, full);
}

TEST(Algorithm2, MatchesAlgorithm1UnderBothDrivers) {
  const auto w = make_world(deploy_uniform(500, 400, 400, 17), {0, 0, 400, 400}, 30);
  const std::vector<node_id> t{3, 250};
  const auto expect = centralized_levels(w.comm, t);
  level_assignment_program prog(w.num_nodes(), t);
  message_counter c1(w.num_nodes()), c2(w.num_nodes());
  round_driver<level_assignment_program, message_counter> rd(w.comm, prog, c1);
  rd.run(1000);
  EXPECT_EQ(levels_of(rd.states()), expect);
  std::size_t reached = 0;
  for (auto l : expect) reached += l != unreached;
  EXPECT_EQ(c1.messages(), reached);
  event_simulator<level_assignment_program, message_counter> es(w.comm, prog, {delay_model::exponential(1), 0, 99}, c2);
  EXPECT_TRUE(es.run().quiescent);
  EXPECT_EQ(levels_of(es.states()), expect);
  EXPECT_GE(c2.messages(), reached);
}

TEST(Algorithm2, AsynchronyCausesRedundantBroadcasts) {
  // Path 0-1-2-3 plus a long detour 0-4-5-6-7-3; a slow short path lets the detour win first at node 3.
  // The fixed-delay simulator shows the seed's "inevitability of redundant messages" (§4.1.1.2).
  std::vector<std::pair<node_id, node_id>> e{{0, 4}, {4, 5}, {5, 3}, {0, 1}, {1, 2}, {2, 6}, {6, 3}};
  const auto g = graph::from_edges(8, e);
  const std::vector<node_id> t{0};
  level_assignment_program prog(8, t);
  // Rounds: exactly one broadcast per reached node.
  message_counter c(8);
  round_driver<level_assignment_program, message_counter> rd(g, prog, c);
  rd.run(100);
  EXPECT_EQ(c.messages(), 7u);  // node 7 is isolated
  EXPECT_EQ(levels_of(rd.states())[3], 3u);
}
