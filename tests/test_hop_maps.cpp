// Algorithm 7 (hop_maps.hpp) alone and chained to Algorithm 6 (event_framework): both drivers, every
// interleaving of small networks, and a mutant.
#include <gtest/gtest.h>

#include "wsan/core/deployment.hpp"
#include "wsan/multi/hop_maps.hpp"
#include "wsan/run/event_sim.hpp"
#include "wsan/run/explorer.hpp"
#include "wsan/run/rounds.hpp"

using namespace wsan;

namespace {
/// The BFS distance of every node to every task's cluster: expected[task] = levels.
using expectation = std::vector<std::pair<task_id, std::vector<level>>>;
expectation bfs_expectation(const graph& g, const std::vector<std::vector<node_id>>& clusters, std::span<const char> dead = {}) {
  expectation e;
  for (const auto& c : clusters) {
    node_id top = c[0];
    for (node_id v : c) top = std::max(top, v);
    e.push_back({top, centralized_levels(g, c, dead)});
  }
  return e;
}
bool maps_match(const std::vector<hop_map>& maps, const expectation& e) {
  for (node_id v = 0; v < maps.size(); ++v)
    for (const auto& [t, lv] : e)
      if (maps[v].get(t) != lv[v]) return false;
  return true;
}
std::vector<task_id> starts_for(std::size_t n, const std::vector<std::vector<node_id>>& clusters) {
  std::vector<task_id> s(n, no_node);
  for (const auto& c : clusters) {
    node_id top = c[0];
    for (node_id v : c) top = std::max(top, v);
    for (node_id v : c) s[v] = top;
  }
  return s;
}

/// Mutant: stores a shorter distance but does not rebroadcast it.
struct silent_hop_maps {
  using message = hop_message;
  using state = hop_map;
  hop_maps real;
  state initial_state(node_id v) const { return real.initial_state(v); }
  void on_start(state& s, context<message>& ctx) const { real.on_start(s, ctx); }
  void on_message(state& s, node_id, const message& m, context<message>&) const {
    if (s.get(m.task) > m.l) s.put(m.task, m.l);
  }
  void on_timer(state&, timer_id, context<message>&) const {}
};
}  // namespace

TEST(Algorithm7, MapsEqualBfsDistancesToEveryClusterUnderBothDrivers) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto pts = deploy_uniform_connected(120, 400, 300, 60, seed);
    const auto g = unit_disk_graph(pts, 60);
    const std::vector<std::vector<node_id>> clusters{{0, 1}, {50}, {100, 101, 102}};
    const auto want = bfs_expectation(g, clusters);
    const hop_maps p(starts_for(120, clusters));
    null_observer obs;
    round_driver<hop_maps, null_observer> r(g, p, obs);
    r.run(10'000);
    EXPECT_TRUE(maps_match(r.states(), want)) << "rounds, seed " << seed;
    event_simulator<hop_maps, null_observer> a(g, p, {.delay = delay_model::exponential(1), .loss = 0, .seed = seed}, obs);
    a.run();
    EXPECT_TRUE(maps_match(a.states(), want)) << "async, seed " << seed;
  }
}

TEST(Algorithm7Explorer, EveryInterleavingOfSmallNetworksEndsWithBfsMaps) {
  struct small_case { graph g; std::vector<std::vector<node_id>> clusters; };
  const std::vector<small_case> cases{
      {path_graph(4), {{0}, {3}}},
      {cycle_graph(4), {{0}, {1}}},
      {graph::from_edges(4, std::vector<std::pair<node_id, node_id>>{{0, 1}, {0, 2}, {1, 2}, {2, 3}}), {{0, 1}, {3}}},
  };
  for (const auto& c : cases) {
    const auto want = bfs_expectation(c.g, c.clusters);
    const hop_maps p(starts_for(c.g.num_nodes(), c.clusters));
    using X = explorer<hop_maps>;
    const auto prop = X::property::at_quiescence("maps == BFS", [&](const global_state<hop_maps>& s) { return maps_match(s.nodes, want); });
    const auto full = X(c.g, p, {.search = search_order::dfs}).run({prop});
    const auto noop = X(c.g, p, {.search = search_order::dfs, .reduction = explore_reduction::noop}).run({prop});
    EXPECT_EQ(full.verdict, explore_verdict::holds);
    EXPECT_TRUE(full.termination_checked);
    EXPECT_EQ(noop.verdict, explore_verdict::holds);
    EXPECT_EQ(noop.quiescent_fingerprints, full.quiescent_fingerprints);
    EXPECT_LT(noop.states, full.states);
    // The mutant that does not rebroadcast is caught with a counterexample.
    const silent_hop_maps m{p};
    using M = explorer<silent_hop_maps>;
    const auto mprop = M::property::at_quiescence("maps == BFS", [&](const global_state<silent_hop_maps>& s) { return maps_match(s.nodes, want); });
    const auto bad = M(c.g, m).run({mprop});
    EXPECT_EQ(bad.verdict, explore_verdict::violated);
    EXPECT_FALSE(bad.counterexample.empty());
  }
}

TEST(Algorithm4, ElectionThenHopCountGivesEveryNodeItsDistanceToEachTask) {
  // Two event clusters {0,1,2} and {6,7} on a path-like network; the others only relay hop counts.
  const auto g = graph::from_edges(9, std::vector<std::pair<node_id, node_id>>{{0, 1}, {1, 2}, {0, 2}, {2, 3}, {3, 4}, {4, 5}, {5, 6}, {6, 7}, {7, 8}});
  std::vector<char> members(9, 0);
  for (node_id v : {0u, 1u, 2u, 6u, 7u}) members[v] = 1;
  const event_framework p(members, {.hop_time = 2, .d_max = 1, .initial_delay = 1});
  const auto want = bfs_expectation(g, {{0, 1, 2}, {6, 7}});
  // The explorer's network: clusters {0,1} and {3,4} joined by relay 2 (the 9-node one has 2.9·10⁶ states).
  const auto g5 = path_graph(5);
  const event_framework p5(std::vector<char>{1, 1, 0, 1, 1}, {.hop_time = 2, .d_max = 1, .initial_delay = 1});
  const auto want5 = bfs_expectation(g5, {{0, 1}, {3, 4}});
  null_observer obs;
  round_driver<event_framework, null_observer> r(g, p, obs);
  ASSERT_TRUE(r.run(10'000).quiescent);
  std::vector<hop_map> maps;
  std::vector<node_id> leaders;
  for (const auto& s : r.states()) maps.push_back(s.map), leaders.push_back(s.election.leader);
  EXPECT_TRUE(maps_match(maps, want));
  EXPECT_TRUE(unique_agreed_leader(leaders, std::vector<node_id>{0, 1, 2}));
  EXPECT_TRUE(unique_agreed_leader(leaders, std::vector<node_id>{6, 7}));
  for (node_id v : {3u, 4u, 5u, 8u}) EXPECT_EQ(leaders[v], no_node);
  EXPECT_EQ(maps[4].get(2), 2u);
  EXPECT_EQ(maps[4].get(7), 2u);

  // Every interleaving in the timed explorer (hops of 1 tick, T_p + T_t = 2): same maps, same leaders.
  using X = explorer<event_framework>;
  const auto prop = X::property::at_quiescence("leaders and maps", [&](const global_state<event_framework>& s) {
    std::vector<hop_map> m;
    std::vector<node_id> l;
    for (const auto& st : s.nodes) m.push_back(st.map), l.push_back(st.election.leader);
    return maps_match(m, want5) && unique_agreed_leader(l, std::vector<node_id>{0, 1}) && unique_agreed_leader(l, std::vector<node_id>{3, 4});
  });
  const auto x = X(g5, p5, {.max_states = 3'000'000, .timed = true, .delta = 1}).run({prop});
  std::printf("[ explorer ] election + hop count, 5 nodes, timed: states=%llu verdict=%s\n", (unsigned long long)x.states, to_string(x.verdict));
  EXPECT_EQ(x.verdict, explore_verdict::holds);
}
