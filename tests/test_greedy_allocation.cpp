// Algorithm 8 (greedy_allocation.hpp): one allocation round in every interleaving of small instances,
// on random networks under the event simulator, and a mutant that never resolves ties.
#include <gtest/gtest.h>

#include <iostream>

#include "wsan/core/deployment.hpp"
#include "wsan/multi/greedy_allocation.hpp"
#include "wsan/run/event_sim.hpp"
#include "wsan/run/explorer.hpp"
#include "wsan/run/rounds.hpp"

using namespace wsan;

namespace {
struct instance {
  graph net, full;  ///< the network, and the network plus one vertex per UGV
  std::vector<hop_map> maps;
  std::vector<node_id> ugv_node;
  std::vector<task_id> tasks;
};
instance make(graph net, std::vector<task_id> tasks, std::vector<node_id> ugv_node) {
  instance in{std::move(net), {}, {}, std::move(ugv_node), std::move(tasks)};
  const std::size_t n = in.net.num_nodes();
  in.maps.assign(n, {});
  for (task_id t : in.tasks) {
    const auto lv = centralized_levels(in.net, std::vector<node_id>{t});
    for (node_id v = 0; v < n; ++v)
      if (lv[v] != unreached) in.maps[v].put(t, lv[v]);
  }
  auto e = in.net.edge_list();
  for (std::size_t i = 0; i < in.ugv_node.size(); ++i) e.emplace_back(in.ugv_node[i], node_id(n + i));
  in.full = graph::from_edges(n + in.ugv_node.size(), e);
  return in;
}

/// At quiescence: no task is the target of two UGVs, and (M >= N) every UGV has a target.
template <class States>
bool allocation_ok(const States& nodes, std::size_t n, std::size_t ugvs, std::size_t tasks) {
  std::vector<task_id> held;
  for (std::size_t i = 0; i < ugvs; ++i) {
    const task_id t = nodes[n + i].target;
    if (t == no_node) { if (tasks >= ugvs) return false; continue; }
    for (task_id x : held)
      if (x == t) return false;
    held.push_back(t);
  }
  return true;
}

/// Mutant: ties are never forwarded to the task's cluster.
struct no_tie_resolution {
  using message = claim_message;
  using state = greedy_allocation::state;
  greedy_allocation real;
  state initial_state(node_id v) const { return real.initial_state(v); }
  void on_start(state& s, context<message>& ctx) const { real.on_start(s, ctx); }
  void on_timer(state&, timer_id, context<message>&) const {}
  void on_message(state& s, node_id from, const message& m, context<message>& ctx) const {
    std::vector<effect<message>> out;
    context<message> sub(ctx.self(), out);
    real.on_message(s, from, m, sub);
    std::erase_if(out, [](const effect<message>& e) { return e.kind == effect_kind::send && e.msg.what == claim_message::kind::tie; });
    forward_effects(out, ctx, [](const message& x) { return x; });
  }
};
}  // namespace

namespace {
struct small_case { const char* name; instance in; };
void allocation_holds_in_every_interleaving(const std::vector<small_case>& cases) {
  for (const auto& c : cases) {
    const std::size_t n = c.in.net.num_nodes(), N = c.in.ugv_node.size(), M = c.in.tasks.size();
    const greedy_allocation p(c.in.maps, c.in.ugv_node, c.in.tasks, c.in.net);
    using X = explorer<greedy_allocation>;
    const auto prop = X::property::at_quiescence("distinct targets, none idle", [&](const global_state<greedy_allocation>& s) {
      return allocation_ok(s.nodes, n, N, M);
    });
    const auto r = X(c.in.full, p, {.search = search_order::dfs, .max_states = 5'000'000}).run({prop});
    std::cout << "[ explorer ] " << c.name << ": states=" << r.states << " verdict=" << to_string(r.verdict)
              << " termination=" << (r.termination_checked ? "holds" : "unchecked") << "\n";
    EXPECT_EQ(r.verdict, explore_verdict::holds) << c.name << ": " << r.violated;
    EXPECT_TRUE(r.termination_checked) << c.name << ": no livelock";
  }
}
}  // namespace

TEST(Algorithm8Explorer, EveryInterleavingAllocatesDistinctTasksToEveryUgv) {
  allocation_holds_in_every_interleaving({
      // Two UGVs next to the middle of a path, tasks at both ends: two exact ties for the leader.
      {"3-path, tied UGVs", make(path_graph(3), {0, 2}, {1, 1})},
      // Both UGVs prefer task 0; the farther one must move on to task 3.
      {"4-path, one preferred task", make(path_graph(4), {0, 3}, {1, 2})},
      // Three tasks, two UGVs next to the same node.
      {"3-path, M > N", make(path_graph(3), {0, 1, 2}, {1, 1})},
      // Four tasks, two UGVs at the ends of a 4-path.
      {"4-path, 2 UGVs, 4 tasks", make(path_graph(4), {0, 1, 2, 3}, {0, 3})},
  });
}
// Larger: 4 516 753 and 419 497 states, both hold with termination; about 35 s.
TEST(Algorithm8Explorer, DISABLED_LargerInstances) {
  allocation_holds_in_every_interleaving({
      {"5-path, tied UGVs", make(path_graph(5), {0, 4}, {2, 2})},
      {"4-path, M > N", make(path_graph(4), {0, 2, 3}, {1, 1})},
  });
}

// A round after a served task: UGVs already travelling claim their own task first (`prefer`). Every
// interleaving still ends with distinct targets and no idle UGV, including when a nearer free UGV takes a
// travelling UGV's task (4-path: UGV at node 3 travels to task 0, a free UGV at node 1 is nearer).
TEST(Algorithm8Explorer, PreferredTasksOfTravellingUgvs) {
  struct pc { const char* name; instance in; std::vector<task_id> prefer; };
  for (const auto& c : {pc{"4-path, displaced traveller", make(path_graph(4), {0, 3}, {3, 1}), {0, no_node}},
                        pc{"4-path, traveller keeps its task", make(path_graph(4), {0, 3}, {1, 3}), {0, no_node}},
                        pc{"3-path, both travelling, swapped", make(path_graph(3), {0, 2}, {0, 2}), {2, 0}}}) {
    const greedy_allocation p(c.in.maps, c.in.ugv_node, c.in.tasks, c.in.net, c.prefer);
    using X = explorer<greedy_allocation>;
    const std::size_t n = c.in.net.num_nodes();
    const auto prop = X::property::at_quiescence("distinct targets, none idle", [&](const global_state<greedy_allocation>& s) {
      return allocation_ok(s.nodes, n, 2, 2);
    });
    const auto r = X(c.in.full, p, {.search = search_order::dfs, .max_states = 2'000'000}).run({prop});
    std::cout << "[ explorer ] " << c.name << ": states=" << r.states << " verdict=" << to_string(r.verdict) << "\n";
    EXPECT_EQ(r.verdict, explore_verdict::holds) << c.name << ": " << r.violated;
    EXPECT_TRUE(r.termination_checked) << c.name;
  }
  // Rounds: the displaced traveller moves on to the other task; the one nearer keeps its own.
  const auto in = make(path_graph(4), {0, 3}, {3, 1});
  const greedy_allocation p(in.maps, in.ugv_node, in.tasks, in.net, {0, no_node});
  null_observer obs;
  round_driver<greedy_allocation, null_observer> d(in.full, p, obs);
  ASSERT_TRUE(d.run(1000).quiescent);
  EXPECT_EQ(d.states()[4].target, 3u);
  EXPECT_EQ(d.states()[5].target, 0u);
  EXPECT_THROW(greedy_allocation(in.maps, in.ugv_node, in.tasks, in.net, {0}), std::invalid_argument);
}

// Three UGVs, two tied at one end of a 3-path, three tasks: 3 727 815 states, holds with termination
// (about a minute; the sanitizer pass of CI skips it). Two tied at the middle, three UGVs on a triangle,
// or four tasks on a star with both UGVs at the hub: over 5·10⁶ states.
TEST(Algorithm8ExplorerSlow, ThreeUgvsThreeTasks) {
  allocation_holds_in_every_interleaving({{"3-path, 3 UGVs, 3 tasks", make(path_graph(3), {0, 1, 2}, {0, 0, 2})}});
}

TEST(Algorithm8Explorer, WithoutTieResolutionTwoUgvsHoldTheSameTask) {
  const auto in = make(path_graph(5), {0, 4}, {2, 2});
  const no_tie_resolution m{greedy_allocation(in.maps, in.ugv_node, in.tasks, in.net)};
  using X = explorer<no_tie_resolution>;
  const auto prop = X::property::at_quiescence("distinct targets, none idle",
                                               [&](const global_state<no_tie_resolution>& s) { return allocation_ok(s.nodes, 5, 2, 2); });
  const auto r = X(in.full, m).run({prop});
  EXPECT_EQ(r.verdict, explore_verdict::violated);
  EXPECT_FALSE(r.counterexample.empty());
}

TEST(Algorithm8, RandomNetworksUnderTheEventSimulator) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto pts = deploy_uniform_connected(80, 400, 300, 70, seed);
    const auto g = unit_disk_graph(pts, 70);
    const auto tasks = choose_nodes(80, 5, seed + 100);
    const auto ugvs = choose_nodes(80, 3, seed + 200);
    const auto in = make(g, tasks, ugvs);
    const greedy_allocation p(in.maps, in.ugv_node, in.tasks, in.net);
    null_observer obs;
    event_simulator<greedy_allocation, null_observer> d(in.full, p, {.delay = delay_model::exponential(1), .loss = 0, .seed = seed}, obs);
    ASSERT_TRUE(d.run().quiescent);
    EXPECT_TRUE(allocation_ok(d.states(), 80, 3, 5)) << "seed " << seed;
  }
}
