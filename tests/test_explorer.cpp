#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <string>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "wsan/core/deployment.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/run/explorer.hpp"
#include "wsan/run/rounds.hpp"

using namespace wsan;

namespace {

using edges = std::vector<std::pair<node_id, node_id>>;


using x_t = explorer<level_assignment_program>;

/// Algorithm 2's claim 2: at quiescence every node holds its BFS level.
x_t::property levels_are_bfs(const graph& g, const std::vector<node_id>& t) {
  auto ref = centralized_levels(g, t);
  return x_t::property::at_quiescence("levels==bfs", [ref](const global_state<level_assignment_program>& s) {
    for (node_id v = 0; v < s.nodes.size(); ++v)
      if (s.nodes[v].l != ref[v]) return false;
    return true;
  });
}

}  // namespace

TEST(Explorer, PathOfThreeHasTheHandCountedStateSpace) {
  // 0-1-2, target 0: init, after 0→1, then {1→0, 1→2} in either order, then 2→1 (see the comment in
  // proofs/explorer.md): 7 states, 8 transitions, 1 quiescent state, 4 deliveries deep.
  const auto g = path_graph(3);
  const std::vector<node_id> t{0};
  const level_assignment_program p(3, t);
  for (auto search : {search_order::bfs, search_order::dfs}) {
    x_t x(g, p, {.search = search});
    const auto r = x.run({levels_are_bfs(g, t)});
    EXPECT_EQ(r.verdict, explore_verdict::holds);
    EXPECT_EQ(r.states, 7u);
    EXPECT_EQ(r.transitions, 8u);
    EXPECT_EQ(r.quiescent_states, 1u);
    EXPECT_EQ(r.max_depth, 4u);
  }
}

namespace {

/// Algorithm 2 with one line changed, for the mutant tests.
template <int Variant>
struct alg2_mutant {
  using state = level_assignment_program::state;
  using message = level_message;
  std::vector<char> is_target;
  alg2_mutant(std::size_t n, const std::vector<node_id>& t) : is_target(n, 0) {
    for (auto v : t) is_target[v] = 1;
  }
  state initial_state(node_id) const { return {}; }
  void on_start(state& s, context<message>& ctx) const {
    if (is_target[ctx.self()]) { s.l = 0; ctx.broadcast({0}); }
  }
  void on_message(state& s, node_id, const message& m, context<message>& ctx) const {
    if (m.l == unreached) return;
    if constexpr (Variant == 0) {  // forgets to rebroadcast
      if (s.l > m.l + 1) s.l = m.l + 1;
    } else if constexpr (Variant == 1) {  // `>=` for `>`: re-broadcasts a level it already holds (it still ends)
      if (s.l >= m.l + 1) { s.l = m.l + 1; ctx.broadcast({s.l}); }
    } else {  // keeps the first level it hears (no improvement)
      if (s.l == unreached) { s.l = m.l + 1; ctx.broadcast({s.l}); }
    }
  }
  void on_timer(state&, timer_id, context<message>&) const {}
};

template <class P>
typename explorer<P>::property levels_prop(const graph& g, const std::vector<node_id>& t) {
  auto ref = centralized_levels(g, t);
  return explorer<P>::property::at_quiescence("levels==bfs", [ref](const global_state<P>& s) {
    for (node_id v = 0; v < s.nodes.size(); ++v)
      if (s.nodes[v].l != ref[v]) return false;
    return true;
  });
}

struct zoo_case {
  const char* name;
  graph g;
  std::vector<node_id> targets;
};

/// The 3×3 grid, nodes numbered row by row.
graph grid3x3() {
  edges e;
  for (node_id y = 0; y < 3; ++y)
    for (node_id x = 0; x < 3; ++x) {
      if (x + 1 < 3) e.emplace_back(y * 3 + x, y * 3 + x + 1);
      if (y + 1 < 3) e.emplace_back(y * 3 + x, (y + 1) * 3 + x);
    }
  return graph::from_edges(9, e);
}

std::vector<zoo_case> zoo() {
  std::vector<zoo_case> z;
  z.push_back({"path4", path_graph(4), {0}});
  z.push_back({"path4_two_targets", path_graph(4), {0, 3}});
  z.push_back({"cycle4", cycle_graph(4), {0}});
  z.push_back({"cycle5", cycle_graph(5), {0}});
  z.push_back({"star4", graph::from_edges(4, edges{{0, 1}, {0, 2}, {0, 3}}), {1}});
  z.push_back({"paw", graph::from_edges(4, edges{{0, 1}, {1, 2}, {2, 0}, {2, 3}}), {0}});
  z.push_back({"paw_tail_target", graph::from_edges(4, edges{{0, 1}, {1, 2}, {2, 0}, {2, 3}}), {3}});
  z.push_back({"disconnected", graph::from_edges(4, edges{{0, 1}, {2, 3}}), {0}});
  return z;
}

/// The zoo with K4 and a 6-cycle with two targets: for the reductions' equivalence tests.
std::vector<zoo_case> larger_zoo() {
  auto z = zoo();
  z.push_back({"k4", complete_graph(4), {0}});
  z.push_back({"cycle6_two_targets", cycle_graph(6), {0, 2}});
  return z;
}

}  // namespace

// Pinned state counts: any change in the explorer's semantics (or in Algorithm 2) shows up here.
// Columns: states, transitions, quiescent states, max depth; unordered then fifo.
TEST(Explorer, ZooStateCountsArePinnedAndAlgorithm2Holds) {
  struct pin { std::uint64_t states, transitions, quiescent, depth; };
  const std::map<std::string, std::pair<pin, pin>> pins = {
      {"path4", {{15, 24, 1, 6}, {15, 24, 1, 6}}},
      {"path4_two_targets", {{85, 220, 1, 7}, {57, 126, 1, 6}}},
      {"cycle4", {{193, 592, 1, 9}, {137, 376, 1, 8}}},
      {"cycle5", {{913, 3616, 1, 13}, {433, 1408, 1, 12}}},
      {"star4", {{19, 34, 1, 6}, {19, 34, 1, 6}}},
      {"paw", {{449, 1630, 1, 11}, {227, 663, 1, 10}}},
      {"paw_tail_target", {{171, 526, 1, 9}, {115, 310, 1, 8}}},
      {"disconnected", {{3, 2, 1, 2}, {3, 2, 1, 2}}},
  };
  for (const auto& c : zoo()) {
    SCOPED_TRACE(c.name);
    const level_assignment_program p(c.g.num_nodes(), c.targets);
    for (auto sem : {network_semantics::unordered, network_semantics::fifo}) {
      x_t x(c.g, p, {.semantics = sem});
      const auto r = x.run({levels_are_bfs(c.g, c.targets)});
      EXPECT_EQ(r.verdict, explore_verdict::holds) << r.violated;
      const pin& want = sem == network_semantics::unordered ? pins.at(c.name).first : pins.at(c.name).second;
      EXPECT_EQ(r.states, want.states) << to_string(sem);
      EXPECT_EQ(r.transitions, want.transitions) << to_string(sem);
      EXPECT_EQ(r.quiescent_states, want.quiescent) << to_string(sem);
      EXPECT_EQ(r.max_depth, want.depth) << to_string(sem);
      // Every interleaving ends in the same state: Algorithm 2's final state is unique.
      EXPECT_EQ(r.quiescent_states, 1u);
    }
  }
}

TEST(Explorer, BfsAndDfsAgreeOnEveryZooNetwork) {
  for (const auto& c : zoo()) {
    SCOPED_TRACE(c.name);
    const level_assignment_program p(c.g.num_nodes(), c.targets);
    for (auto sem : {network_semantics::unordered, network_semantics::fifo}) {
      const auto b = x_t(c.g, p, {.semantics = sem, .search = search_order::bfs}).run({levels_are_bfs(c.g, c.targets)});
      const auto d = x_t(c.g, p, {.semantics = sem, .search = search_order::dfs}).run({levels_are_bfs(c.g, c.targets)});
      EXPECT_EQ(b.states, d.states);
      EXPECT_EQ(b.transitions, d.transitions);
      EXPECT_EQ(b.quiescent_fingerprints, d.quiescent_fingerprints);
      EXPECT_TRUE(d.termination_checked);
    }
  }
}

TEST(Explorer, FifoNeverHasMoreStatesThanUnordered) {
  for (const auto& c : zoo()) {
    const level_assignment_program p(c.g.num_nodes(), c.targets);
    const auto u = x_t(c.g, p, {}).run({});
    const auto f = x_t(c.g, p, {.semantics = network_semantics::fifo}).run({});
    EXPECT_LE(f.states, u.states) << c.name;
  }
}

TEST(Explorer, WorstCaseBroadcastsAreWithinTheSeedBound) {
  for (const auto& c : zoo()) {
    SCOPED_TRACE(c.name);
    const level_assignment_program p(c.g.num_nodes(), c.targets);
    const auto r = x_t(c.g, p, {.search = search_order::dfs}).run({});
    ASSERT_TRUE(r.max_messages && r.min_messages);
    const std::uint64_t n = c.g.num_nodes(), k = c.targets.size();
    EXPECT_LE(*r.max_messages, level_assignment_broadcast_bound(n, k));
    EXPECT_LE(*r.max_messages, level_assignment_exact_broadcast_bound(n, k));  // Claim 5
    // The fewest is the synchronous count: one broadcast per reached node (Claim 4).
    const auto lv = centralized_levels(c.g, c.targets);
    EXPECT_EQ(*r.min_messages, std::uint64_t(std::count_if(lv.begin(), lv.end(), [](level l) { return l != unreached; })));
  }
}

TEST(Explorer, MutantsAreCaughtWithAShortestCounterexampleThatReplays) {
  const auto g = cycle_graph(5);
  const std::vector<node_id> t{0};
  {  // forgets to rebroadcast: levels stay unreached beyond the first ring
    using M = alg2_mutant<0>;
    const M p(5, t);
    explorer<M> x(g, p);
    const auto r = x.run({levels_prop<M>(g, t)});
    ASSERT_EQ(r.verdict, explore_verdict::violated);
    EXPECT_EQ(r.violated, "levels==bfs");
    EXPECT_EQ(r.counterexample.size(), 2u);  // both of node 0's copies delivered, nothing else to do
    const auto end = x.replay(r.counterexample);
    EXPECT_TRUE(end.quiescent());
    EXPECT_EQ(end.nodes[2].l, unreached);
  }
  {  // keeps the first level heard: wrong when the long way round arrives first
    using M = alg2_mutant<2>;
    const M p(5, t);
    explorer<M> x(g, p);
    const auto r = x.run({levels_prop<M>(g, t)});
    ASSERT_EQ(r.verdict, explore_verdict::violated);
    const auto end = x.replay(r.counterexample);
    EXPECT_TRUE(end.quiescent());
    EXPECT_NE(levels_of(end.nodes), centralized_levels(g, t));
  }
  {  // `>=` for `>`: levels stay right, but a node re-broadcasts a level it already sent
    using M = alg2_mutant<1>;
    const M p(4, t);
    const auto g4 = cycle_graph(4);
    using S = global_state<M>;
    // Claim 3's proof: a node's broadcasts carry strictly decreasing levels, so no link ever holds two
    // equal copies. The mutant breaks that invariant (a counterexample), and wastes messages in every run.
    auto no_equal_copies = explorer<M>::property::always("no link holds two equal copies", [](const S& s) {
      for (std::size_t i = 0; i < s.msgs.size(); ++i)
        for (std::size_t j = i + 1; j < s.msgs.size(); ++j)
          if (s.msgs[i] == s.msgs[j]) return false;
      return true;
    });
    no_equal_copies.reads_messages = true;
    explorer<M> x(g4, p);
    const auto r = x.run({levels_prop<M>(g4, t), no_equal_copies});
    ASSERT_EQ(r.verdict, explore_verdict::violated);
    EXPECT_EQ(r.violated, "no link holds two equal copies");
    EXPECT_FALSE(no_equal_copies.holds(x.replay(r.counterexample)));
    const auto d = explorer<M>(g4, p, {.search = search_order::dfs}).run({});
    ASSERT_TRUE(d.min_messages);
    EXPECT_GT(*d.min_messages, 4u);  // the real program's fewest is one per node
    // ... while the real program satisfies the same invariant.
    const level_assignment_program real(4, t);
    using R = global_state<level_assignment_program>;
    EXPECT_EQ(x_t(g4, real).run({x_t::property::always("no equal copies", [](const R& s) {
                for (std::size_t i = 0; i < s.msgs.size(); ++i)
                  for (std::size_t j = i + 1; j < s.msgs.size(); ++j)
                    if (s.msgs[i] == s.msgs[j]) return false;
                return true;
              })}).verdict,
              explore_verdict::holds);
  }
}

TEST(Explorer, LossBreaksAlgorithm2AndTheCounterexampleDropsACopy) {
  const auto g = path_graph(3);
  const std::vector<node_id> t{0};
  const level_assignment_program p(3, t);
  x_t x(g, p, {.lossy = true});
  const auto r = x.run({levels_are_bfs(g, t)});
  ASSERT_EQ(r.verdict, explore_verdict::violated);
  ASSERT_EQ(r.counterexample.size(), 1u);  // shortest: drop node 0's only copy
  EXPECT_EQ(r.counterexample[0].what, x_t::action::kind::drop);
}

TEST(Explorer, CrashesAndDuplicatesAreBounded) {
  const auto g = path_graph(3);
  const std::vector<node_id> t{0};
  const level_assignment_program p(3, t);
  // A duplicate of a level message changes nothing at quiescence: Algorithm 2 tolerates duplication.
  const auto d = x_t(g, p, {.max_duplicates = 2}).run({levels_are_bfs(g, t)});
  EXPECT_EQ(d.verdict, explore_verdict::holds);
  EXPECT_GT(d.states, 7u);
  // A crash of node 1 cuts node 2 off: the quiescent levels are no longer the BFS of the full graph.
  const auto c = x_t(g, p, {.max_crashes = 1}).run({levels_are_bfs(g, t)});
  EXPECT_EQ(c.verdict, explore_verdict::violated);
  ASSERT_FALSE(c.counterexample.empty());
  EXPECT_EQ(c.counterexample.front().what, x_t::action::kind::crash);
}

TEST(Explorer, LimitsEndWithAnHonestPartialResult) {
  const auto g = cycle_graph(6);
  const std::vector<node_id> t{0};
  const level_assignment_program p(6, t);
  const auto full = x_t(g, p).run({});
  ASSERT_EQ(full.verdict, explore_verdict::holds);
  const auto cut = x_t(g, p, {.max_states = full.states / 2}).run({});
  EXPECT_EQ(cut.verdict, explore_verdict::bound);
  EXPECT_EQ(cut.bound_reason, "max_states=" + std::to_string(full.states / 2));
  EXPECT_LE(cut.states, full.states / 2);
  const auto shallow = x_t(g, p, {.max_depth = 3}).run({});
  EXPECT_EQ(shallow.verdict, explore_verdict::bound);
}

TEST(Explorer, SometimesAndAlwaysProperties) {
  const auto g = path_graph(3);
  const std::vector<node_id> t{0};
  const level_assignment_program p(3, t);
  using S = global_state<level_assignment_program>;
  const auto r = x_t(g, p).run({x_t::property::sometimes("node 2 reached", [](const S& s) { return s.nodes[2].l == 2; }),
                                x_t::property::always("levels never below bfs", [](const S& s) {
                                  return s.nodes[1].l >= 1 && s.nodes[2].l >= 2;
                                })});
  EXPECT_EQ(r.verdict, explore_verdict::holds);
  // The witness of "sometimes": a shortest path to a state where it holds (0->1, then 1->2).
  ASSERT_EQ(r.witnesses.size(), 1u);
  EXPECT_EQ(r.witnesses[0].first, "node 2 reached");
  EXPECT_EQ(r.witnesses[0].second.size(), 2u);
  EXPECT_EQ(x_t(g, p).replay(r.witnesses[0].second).nodes[2].l, 2u);
  const auto never = x_t(g, p).run({x_t::property::sometimes("node 2 at level 1", [](const S& s) { return s.nodes[2].l == 1; })});
  EXPECT_EQ(never.verdict, explore_verdict::violated);
  EXPECT_EQ(never.violated, "node 2 at level 1");
}

TEST(Explorer, FingerprintIgnoresTheStorageOrderOfTheMultiset) {
  const auto g = path_graph(3);
  const std::vector<node_id> t{0};
  const level_assignment_program p(3, t);
  x_t x(g, p);
  auto s = x.initial_state();
  s.msgs.push_back({2, 1, {5}});
  auto s2 = s;
  std::reverse(s2.msgs.begin(), s2.msgs.end());
  EXPECT_EQ(x.fingerprint(s), x.fingerprint(s2));
  x_t f(g, p, {.semantics = network_semantics::fifo});
  s.msgs.push_back({2, 1, {6}});
  auto s3 = s;
  std::swap(s3.msgs[1], s3.msgs[2]);  // same link, other order: a different fifo state
  EXPECT_NE(f.fingerprint(s), f.fingerprint(s3));
  EXPECT_EQ(x.fingerprint(s), x.fingerprint(s3));
}

TEST(Explorer, FingerprintsAreStableAcrossVersions) {
  // Counterexample files record the final state's fingerprint and replay compares it, so its value is a
  // file format: these are the values of the first implementation (before it was fused for speed).
  const graph g = grid_graph(3, 3);
  const std::vector<node_id> t{0};
  const std::pair<std::uint64_t, std::uint64_t> want[] = {{0x2a47ebe5f2e55722ull, 0x69149921f8c60092ull},
                                                          {0x2a47ebe5f2e55722ull, 0x69149921f8c60092ull},
                                                          {0x2b1057a8bf0f77a6ull, 0x520f59c1d625aaecull}};
  int i = 0;
  for (int bags = 0; bags < 2; ++bags)
    for (int fifo = 0; fifo < 2; ++fifo) {
      if (bags && fifo) continue;
      explore_options o;
      o.merge_senders = bags;
      o.semantics = fifo ? network_semantics::fifo : network_semantics::unordered;
      const x_t x(g, level_assignment_program(9, t), o);
      auto s = x.initial_state();
      for (int k = 0; k < 6; ++k) {
        const auto a = x.actions(s);
        if (a.empty()) break;
        s = x.apply(s, a[a.size() / 2]);
      }
      ASSERT_EQ(s.msgs.size(), 8u);
      EXPECT_EQ(x.fingerprint(s), want[i]) << "bags=" << bags << " fifo=" << fifo;
      ++i;
    }
}

TEST(Explorer, SynchronousScheduleReachesTheRoundDriversState) {
  // The explorer's transition function against the ordinary driver: delivering every message of round k
  // (in any order) before those of round k+1 must end in the round driver's final states and counts.
  for (const auto& c : zoo()) {
    SCOPED_TRACE(c.name);
    const level_assignment_program p(c.g.num_nodes(), c.targets);
    x_t x(c.g, p);
    auto s = x.initial_state();
    std::uint64_t delivered = 0;
    while (!s.quiescent()) {
      auto round = s.msgs;  // the messages of this round; deliveries add the next round's
      for (const auto& m : round) {
        s = x.apply(s, {x_t::action::kind::deliver, m.from, m.to, 0, 0, 0, m.msg});
        ++delivered;
      }
    }
    message_counter count(c.g.num_nodes());
    round_driver<level_assignment_program, message_counter> d(c.g, p, count);
    d.run(1000);
    EXPECT_EQ(s.nodes, d.states());
    EXPECT_EQ(delivered, count.deliveries);
  }
}

TEST(Explorer, ExactWorstCaseBroadcastsOnK4) {
  // K4, target 0: the last node can hear 3 (via 0→1→2), then 2, then 1, broadcasting each — so the worst
  // run has 1 + 1 + 2 + 3 = 7 broadcasts (below the seed's bound k + (n−k)² = 10, and the per-node
  // bound n−k−d+1 = 3 of proofs/level_assignment.md is reached by that node); the best has 4.
  const auto g = complete_graph(4);
  const std::vector<node_id> t{0};
  const level_assignment_program p(4, t);
  const auto r = x_t(g, p, {.semantics = network_semantics::fifo, .search = search_order::dfs}).run({levels_are_bfs(g, t)});
  EXPECT_EQ(r.verdict, explore_verdict::holds);
  EXPECT_EQ(r.states, 39693u);
  ASSERT_TRUE(r.max_messages);
  EXPECT_EQ(*r.max_messages, 7u);
  EXPECT_EQ(*r.min_messages, 4u);
}

namespace {
/// Node 0 pings node 1 and arms a timeout of `wait`; node 1 answers. A timeout before the answer is the
/// failure a timing assumption (here wait > 2·Δ, a round trip) must rule out.
struct ping_program {
  struct message {
    bool pong = false;
    friend bool operator==(const message&, const message&) = default;
    friend std::uint64_t hash_value(const message& m) { return m.pong; }
  };
  struct state {
    bool answered = false, timed_out = false;
    friend bool operator==(const state&, const state&) = default;
    friend std::uint64_t hash_value(const state& s) { return hash_mix(s.answered, s.timed_out); }
  };
  double wait = 1;
  state initial_state(node_id) const { return {}; }
  void on_start(state&, context<message>& ctx) const {
    if (ctx.self() != 0) return;
    ctx.send(1, {false});
    ctx.set_timer(1, wait);
  }
  void on_message(state& s, node_id from, const message& m, context<message>& ctx) const {
    if (!m.pong) ctx.send(from, {true});
    else { s.answered = true; ctx.cancel_timer(1); }
  }
  void on_timer(state& s, timer_id, context<message>&) const {
    if (!s.answered) s.timed_out = true;
  }
};
}  // namespace

TEST(ExplorerTimed, ATimeoutIsSafeExactlyWhenItExceedsTheRoundTrip) {
  const auto g = path_graph(2);
  using X = explorer<ping_program>;
  using S = global_state<ping_program>;
  const auto never_times_out = X::property::always("no timeout", [](const S& s) { return !s.nodes[0].timed_out; });
  for (std::uint32_t delta : {1u, 2u, 3u}) {
    SCOPED_TRACE("delta=" + std::to_string(delta));
    for (double wait = 1; wait <= 2 * delta + 2; ++wait) {
      const ping_program p{wait};
      const auto r = X(g, p, {.timed = true, .delta = delta}).run({never_times_out});
      const bool safe = wait > 2.0 * delta;  // the answer arrives by tick 2Δ; a timer at tick 2Δ may fire first
      EXPECT_EQ(r.verdict, safe ? explore_verdict::holds : explore_verdict::violated) << "wait=" << wait;
      if (!safe) {  // the counterexample is a real schedule: replay it
        EXPECT_TRUE(X(g, p, {.timed = true, .delta = delta}).replay(r.counterexample).nodes[0].timed_out);
      }
    }
  }
  // Untimed, a timer races with every message: even a huge timeout can fire first.
  const auto r = X(g, ping_program{1000}).run({never_times_out});
  EXPECT_EQ(r.verdict, explore_verdict::violated);
  // Timers at quiescence (SPIN's `timeout`): the timer fires only once nothing is in flight, i.e. after the
  // answer, so even the shortest timeout is safe; and the mode is refused where it would be unsound.
  for (auto search : {search_order::bfs, search_order::dfs}) {
    explore_options o{.search = search};
    o.timers_at_quiescence = true;
    EXPECT_EQ(X(g, ping_program{1}, o).run({never_times_out}).verdict, explore_verdict::holds);
  }
  explore_options bad{.search = search_order::dfs, .reduction = explore_reduction::dpor};
  bad.timers_at_quiescence = true;
  EXPECT_THROW(X(g, ping_program{1}, bad), std::invalid_argument);
  explore_options timed{.timed = true};
  timed.timers_at_quiescence = true;
  EXPECT_THROW(X(g, ping_program{1}, timed), std::invalid_argument);
}

TEST(ExplorerTimed, Algorithm2HoldsAndCountsArePinned) {
  const auto g = cycle_graph(4);
  const std::vector<node_id> t{0};
  const level_assignment_program p(4, t);
  const auto d1 = x_t(g, p, {.timed = true, .delta = 1}).run({levels_are_bfs(g, t)});
  EXPECT_EQ(d1.verdict, explore_verdict::holds);
  const auto d2 = x_t(g, p, {.timed = true, .delta = 2}).run({levels_are_bfs(g, t)});
  EXPECT_EQ(d2.verdict, explore_verdict::holds);
  EXPECT_GT(d2.states, d1.states);
  // Δ = 1 is the synchronous model: every copy is delivered in the tick after its send, so the fewest and
  // the most broadcasts coincide at one per node (Claim 4 of proofs/level_assignment.md).
  const auto s1 = x_t(g, p, {.search = search_order::dfs, .timed = true, .delta = 1}).run({});
  ASSERT_TRUE(s1.max_messages);
  EXPECT_EQ(*s1.max_messages, 4u);
  EXPECT_EQ(*s1.min_messages, 4u);
  EXPECT_EQ(d1.states, 25u);  // pinned
  EXPECT_EQ(d2.states, 190u);
}

TEST(ExplorerReduction, NoopKeepsQuiescentStatesVerdictsAndMessageCounts) {
  const auto cases = larger_zoo();
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const level_assignment_program p(c.g.num_nodes(), c.targets);
    for (auto sem : {network_semantics::unordered, network_semantics::fifo})
      for (bool timed : {false, true}) {
        explore_options o{.semantics = sem, .search = search_order::dfs, .timed = timed, .delta = 2};
        const auto full = x_t(c.g, p, o).run({levels_are_bfs(c.g, c.targets)});
        o.reduction = explore_reduction::noop;
        const auto red = x_t(c.g, p, o).run({levels_are_bfs(c.g, c.targets)});
        EXPECT_EQ(full.verdict, red.verdict);
        EXPECT_EQ(full.quiescent_fingerprints, red.quiescent_fingerprints);
        EXPECT_EQ(full.max_messages, red.max_messages);
        EXPECT_EQ(full.min_messages, red.min_messages);
        EXPECT_LE(red.states, full.states);
        // With loss the verdict flips (Algorithm 2 needs reliable links) in both searches alike.
        explore_options l = o;
        l.lossy = true;
        l.reduction = explore_reduction::none;
        const auto lf = x_t(c.g, p, l).run({levels_are_bfs(c.g, c.targets)});
        l.reduction = explore_reduction::noop;
        const auto lr = x_t(c.g, p, l).run({levels_are_bfs(c.g, c.targets)});
        EXPECT_EQ(lf.verdict, lr.verdict);
      }
  }
}

namespace {
/// These mutants only ever lower a level (or set it once), so their ignored messages stay ignored too.
template <int V>
struct declared_mutant : alg2_mutant<V> {
  using alg2_mutant<V>::alg2_mutant;
  static constexpr bool ignored_messages_stay_ignored = true;
};
}  // namespace

TEST(ExplorerReduction, NoopStillCatchesTheLevelMutantsAndRefusesWhatItCannotPreserve) {
  const auto g = cycle_graph(5);
  const std::vector<node_id> t{0};
  {
    using N = declared_mutant<0>;
    const N p(5, t);
    const auto r = explorer<N>(g, p, {.reduction = explore_reduction::noop}).run({levels_prop<N>(g, t)});
    EXPECT_EQ(r.verdict, explore_verdict::violated);
  }
  {
    using N = declared_mutant<2>;
    const N p(5, t);
    const auto r = explorer<N>(g, p, {.reduction = explore_reduction::noop}).run({levels_prop<N>(g, t)});
    EXPECT_EQ(r.verdict, explore_verdict::violated);
  }
  // A program that does not declare the assumption, duplicates, and message-reading properties are refused.
  using M = alg2_mutant<0>;
  const M p(5, t);
  EXPECT_THROW(explorer<M>(g, p, {.reduction = explore_reduction::noop}), std::invalid_argument);
  const level_assignment_program real(5, t);
  EXPECT_THROW(x_t(g, real, {.reduction = explore_reduction::noop, .max_duplicates = 1}), std::invalid_argument);
  auto reads = levels_are_bfs(g, t);
  reads.reads_messages = true;
  EXPECT_THROW(x_t(g, real, {.reduction = explore_reduction::noop}).run({reads}), std::invalid_argument);
}

TEST(ExplorerReduction, ProvesAlgorithm2OnTheThreeByThreeGrid) {
  const auto g = grid3x3();
  const std::vector<node_id> t{0};
  const level_assignment_program p(9, t);
  const auto r = x_t(g, p, {.reduction = explore_reduction::noop}).run({levels_are_bfs(g, t)});
  EXPECT_EQ(r.verdict, explore_verdict::holds);
  EXPECT_EQ(r.states, 15222u);  // pinned; without the reduction the space passes 9·10⁶ states
  EXPECT_EQ(r.quiescent_states, 1u);
}

TEST(ExplorerSymmetry, KeepsVerdictsAndExactMessageCountsAndShrinksSymmetricSpaces) {
  auto cases = zoo();
  cases.push_back({"k4", complete_graph(4), {0}});
  cases.push_back({"cycle6_opposite_targets", cycle_graph(6), {0, 3}});
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const level_assignment_program p(c.g.num_nodes(), c.targets);
    for (auto red : {explore_reduction::none, explore_reduction::noop})
      for (auto sem : {network_semantics::unordered, network_semantics::fifo}) {
        explore_options o{.semantics = sem, .search = search_order::dfs, .reduction = red};
        const auto plain = x_t(c.g, p, o).run({levels_are_bfs(c.g, c.targets)});
        o.symmetry = true;
        const x_t xs(c.g, p, o);
        const auto sym = xs.run({levels_are_bfs(c.g, c.targets)});
        EXPECT_EQ(plain.verdict, sym.verdict);
        EXPECT_EQ(plain.max_messages, sym.max_messages);
        EXPECT_EQ(plain.min_messages, sym.min_messages);
        EXPECT_EQ(sym.quiescent_states, 1u);
        EXPECT_LE(sym.states, plain.states);
        if (!xs.symmetries().empty() && red == explore_reduction::none && std::string(c.name) != "disconnected") {
          EXPECT_LT(sym.states, plain.states);
        }
      }
  }
}

TEST(ExplorerSymmetry, StillFindsCounterexamplesAndRefusesWhatItCannotHandle) {
  const auto g = cycle_graph(5);
  const std::vector<node_id> t{0};
  const level_assignment_program p(5, t);
  const auto r = x_t(g, p, {.lossy = true, .symmetry = true}).run({levels_are_bfs(g, t)});
  ASSERT_EQ(r.verdict, explore_verdict::violated);
  EXPECT_FALSE(levels_are_bfs(g, t).holds(x_t(g, p, {.lossy = true}).replay(r.counterexample)));  // a real path
  using M = alg2_mutant<0>;  // declares no symmetry
  EXPECT_THROW(explorer<M>(g, M(5, t), {.symmetry = true}), std::invalid_argument);
  const auto big = cycle_graph(10);
  EXPECT_THROW(x_t(big, level_assignment_program(10, t), {.symmetry = true}), std::invalid_argument);
}

TEST(ExplorerReplay, CounterexamplesReplayThroughTheEventSimulatorToTheSameState) {
  const auto g = cycle_graph(5);
  const std::vector<node_id> t{0};
  const level_assignment_program p(5, t);
  // Loss, crashes and plain interleavings: the simulator, scripted by the path, ends where the explorer does.
  for (const explore_options& o : {explore_options{.lossy = true}, explore_options{.max_crashes = 1}}) {
    x_t x(g, p, o);
    const auto r = x.run({levels_are_bfs(g, t)});
    ASSERT_EQ(r.verdict, explore_verdict::violated);
    const auto via_sim = replay_through_simulator(g, p, {}, std::span<const x_t::action>(r.counterexample));
    EXPECT_EQ(via_sim, x.replay(r.counterexample).nodes);
  }
  {  // a mutant's counterexample
    using M = alg2_mutant<2>;
    const M mp(5, t);
    explorer<M> x(g, mp);
    const auto r = x.run({levels_prop<M>(g, t)});
    ASSERT_EQ(r.verdict, explore_verdict::violated);
    EXPECT_EQ(replay_through_simulator(g, mp, {}, std::span<const explorer<M>::action>(r.counterexample)), x.replay(r.counterexample).nodes);
  }
  // Every quiescent path of a small network: replay a DFS-style random walk to quiescence too.
  x_t x(g, p);
  rng r(7);
  for (int walk = 0; walk < 20; ++walk) {
    auto s = x.initial_state();
    std::vector<x_t::action> path;
    while (!s.quiescent()) {
      const auto acts = x.actions(s);
      path.push_back(acts[r.below(acts.size())]);
      s = x.apply(s, path.back());
    }
    EXPECT_EQ(replay_through_simulator(g, p, {}, std::span<const x_t::action>(path)), s.nodes) << "walk " << walk;
  }
}

// ---- Reduction dpor ----------------------------------------------------------------------------------

namespace {

/// A racy program with timers and many quiescent states: every node arms a timer; when it fires, a node
/// that has not adopted anyone yet claims itself and broadcasts its id; a node adopts the first claim it
/// hears and passes it on once. `Declares`: whether it declares that ignored messages stay ignored (true
/// here: a node ignores a claim exactly when it already has an owner, which it keeps).
template <bool Declares>
struct first_claim {
  struct state {
    std::uint32_t owner = ~0u;
    bool fired = false;
    friend bool operator==(const state&, const state&) = default;
    friend std::uint64_t hash_value(const state& s) { return hash_mix(s.owner, s.fired); }
  };
  using message = level_message;
  static constexpr bool ignored_messages_stay_ignored = Declares;
  state initial_state(node_id) const { return {}; }
  void on_start(state&, context<message>& ctx) const { ctx.set_timer(0, 1.0); }
  void on_timer(state& s, timer_id, context<message>& ctx) const {
    s.fired = true;
    if (s.owner == ~0u) {
      s.owner = ctx.self();
      ctx.broadcast({ctx.self()});
    }
  }
  void on_message(state& s, node_id, const message& m, context<message>& ctx) const {
    if (s.owner != ~0u) return;
    s.owner = m.l;
    ctx.broadcast({m.l});
  }
};

template <class P>
typename explorer<P>::property one_owner() {
  return explorer<P>::property::at_quiescence("one owner", [](const global_state<P>& s) {
    for (const auto& x : s.nodes)
      if (x.owner != s.nodes[0].owner) return false;
    return true;
  });
}

/// A connected graph on n nodes: a random spanning tree plus `extra` random edges (seeded).
graph random_connected(std::size_t n, std::size_t extra, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  edges e;
  for (node_id v = 1; v < n; ++v) e.emplace_back(node_id(rng() % v), v);
  for (std::size_t i = 0; i < extra; ++i) {
    const node_id a = node_id(rng() % n), b = node_id(rng() % n);
    if (a != b) e.emplace_back(a, b);
  }
  std::sort(e.begin(), e.end(), [](auto x, auto y) { return std::minmax(x.first, x.second) < std::minmax(y.first, y.second); });
  e.erase(std::unique(e.begin(), e.end(), [](auto x, auto y) { return std::minmax(x.first, x.second) == std::minmax(y.first, y.second); }), e.end());
  return graph::from_edges(n, e);
}

/// Runs none (DFS), stateful dpor and stateless dpor; they must agree on everything dpor preserves.
template <class P>
void expect_dpor_agrees(const graph& g, const P& p, const std::vector<typename explorer<P>::property>& props) {
  const auto full = explorer<P>(g, p, {.search = search_order::dfs, .check_termination = true}).run(props);
  for (bool caching : {true, false}) {
    SCOPED_TRACE(caching ? "stateful" : "stateless");
    if (!caching && full.states > 20'000) continue;  // the stateless search explores a tree: small spaces only
    explore_options o{.search = search_order::dfs, .reduction = explore_reduction::dpor};
    o.dpor_state_caching = caching;
    const auto red = explorer<P>(g, p, o).run(props);
    EXPECT_EQ(full.verdict, red.verdict);
    EXPECT_EQ(full.violated, red.violated);
    if (full.verdict == explore_verdict::holds) {
      EXPECT_EQ(full.quiescent_fingerprints, red.quiescent_fingerprints);
      EXPECT_EQ(full.max_messages, red.max_messages);
      EXPECT_EQ(full.min_messages, red.min_messages);
      EXPECT_TRUE(red.termination_checked);
      if (caching) {
        EXPECT_LE(red.distinct_states, full.states);
      }
    } else if (red.verdict == explore_verdict::violated && red.violated != "termination") {
      // The counterexample is a real run that ends in a violating quiescent state.
      const explorer<P> x(g, p, o);
      const auto end = x.replay(red.counterexample);
      EXPECT_TRUE(end.quiescent());
      bool some_fails = false;
      for (const auto& pr : props) some_fails = some_fails || !pr.holds(end);
      EXPECT_TRUE(some_fails);
    }
  }
}

}  // namespace

TEST(ExplorerDpor, KeepsVerdictsQuiescentStatesAndExactMessageCountsOfAlgorithm2AndItsMutants) {
  const auto cases = larger_zoo();
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    expect_dpor_agrees(c.g, level_assignment_program(c.g.num_nodes(), c.targets), {levels_are_bfs(c.g, c.targets)});
    // The mutants: forgets to rebroadcast, keeps the first level heard (declared), and the undeclared
    // `>=` mutant, which wastes messages (so the exact counts differ from Algorithm 2's).
    using M0 = declared_mutant<0>;
    using M2 = declared_mutant<2>;
    using M1 = alg2_mutant<1>;
    expect_dpor_agrees(c.g, M0(c.g.num_nodes(), c.targets), {levels_prop<M0>(c.g, c.targets)});
    expect_dpor_agrees(c.g, M2(c.g.num_nodes(), c.targets), {levels_prop<M2>(c.g, c.targets)});
    expect_dpor_agrees(c.g, M1(c.g.num_nodes(), c.targets), {levels_prop<M1>(c.g, c.targets)});
  }
}

namespace {
/// A token that bounces between two neighbours for ever: the state repeats every two deliveries.
struct ping_pong {
  struct state {
    friend bool operator==(const state&, const state&) = default;
    friend std::uint64_t hash_value(const state&) { return 0; }
  };
  using message = level_message;
  state initial_state(node_id) const { return {}; }
  void on_start(state&, context<message>& ctx) const {
    if (ctx.self() == 0) ctx.send(1, {0});
  }
  void on_message(state&, node_id from, const message& m, context<message>& ctx) const { ctx.send(from, m); }
  void on_timer(state&, timer_id, context<message>&) const {}
};
}  // namespace

TEST(ExplorerDpor, FindsARunThatNeverEnds) {
  const auto g = path_graph(3);
  for (auto red : {explore_reduction::none, explore_reduction::dpor, explore_reduction::sleep})
    for (bool caching : {true, false}) {
      SCOPED_TRACE(std::string(to_string(red)) + (caching ? " stateful" : " stateless"));
      explore_options o{.search = search_order::dfs, .reduction = red};
      o.dpor_state_caching = caching;
      const explorer<ping_pong> x(g, {}, o);
      const auto r = x.run({});
      EXPECT_EQ(r.verdict, explore_verdict::violated);
      EXPECT_EQ(r.violated, "termination");
      EXPECT_FALSE(r.termination_checked);
      EXPECT_FALSE(r.counterexample.empty());
      EXPECT_FALSE(x.replay(r.counterexample).quiescent());
    }
}

TEST(ExplorerDpor, KeepsEveryQuiescentStateOfARacyTimerProgramOnRandomGraphs) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const std::size_t n = 3 + seed % 3;  // 3..5 nodes
    const auto g = random_connected(n, seed % 4, seed);
    SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::to_string(n) + " nodes, " + std::to_string(g.num_edges()) + " edges");
    using D = first_claim<true>;
    using U = first_claim<false>;
    auto any = [](const auto&) { return true; };
    expect_dpor_agrees(g, D{}, {explorer<D>::property::at_quiescence("quiescent", any)});
    expect_dpor_agrees(g, U{}, {explorer<U>::property::at_quiescence("quiescent", any)});
    // A property that fails in some runs only: two claims race.
    expect_dpor_agrees(g, D{}, {one_owner<D>()});
  }
  // The racy program really has many quiescent states, and dpor visits fewer states than the full search.
  const auto g = cycle_graph(5);
  const auto full = explorer<first_claim<true>>(g, {}, {.search = search_order::dfs}).run({});
  const auto red = explorer<first_claim<true>>(g, {}, {.search = search_order::dfs, .reduction = explore_reduction::dpor}).run({});
  EXPECT_GT(full.quiescent_states, 5u);
  EXPECT_EQ(full.quiescent_fingerprints, red.quiescent_fingerprints);
  EXPECT_LT(red.states, full.states);
}

TEST(ExplorerDpor, ABrokenDporIsCaught) {
  // Without race detection, or without the summaries of cached states, the search misses quiescent
  // states of the racy program on some random graph: the comparison above would fail.
  bool missed_without_races = false, missed_without_summaries = false;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const auto g = random_connected(3 + seed % 3, seed % 4, seed);
    using D = first_claim<true>;
    const auto full = explorer<D>(g, {}, {.search = search_order::dfs}).run({});
    explore_options o{.search = search_order::dfs, .reduction = explore_reduction::dpor};
    o.dpor_detect_races = false;
    missed_without_races = missed_without_races || explorer<D>(g, {}, o).run({}).quiescent_fingerprints != full.quiescent_fingerprints;
    o.dpor_detect_races = true;
    o.dpor_use_summaries = false;
    missed_without_summaries = missed_without_summaries || explorer<D>(g, {}, o).run({}).quiescent_fingerprints != full.quiescent_fingerprints;
  }
  EXPECT_TRUE(missed_without_races);
  EXPECT_TRUE(missed_without_summaries);
}

TEST(ExplorerDpor, PinnedOnTheGridAndRefusesWhatItCannotPreserve) {
  const auto g = grid3x3();
  const std::vector<node_id> t{0};
  const level_assignment_program p(9, t);
  const explore_options o{.search = search_order::dfs, .reduction = explore_reduction::dpor};
  const auto r = x_t(g, p, o).run({levels_are_bfs(g, t)});
  EXPECT_EQ(r.verdict, explore_verdict::holds);
  EXPECT_EQ(r.distinct_states, 5673u);  // pinned; noop alone visits 15 222
  EXPECT_EQ(r.max_messages, 18u);
  // Timed, fifo, faults, symmetry and BFS are refused, and so are properties that read in-flight copies
  // and liveness properties (global invariants go through the visibility dependence: ExplorerDporVisibility).
  EXPECT_THROW(x_t(g, p, {.search = search_order::dfs, .reduction = explore_reduction::dpor, .timed = true}), std::invalid_argument);
  EXPECT_THROW(x_t(g, p, {.semantics = network_semantics::fifo, .search = search_order::dfs, .reduction = explore_reduction::dpor}), std::invalid_argument);
  EXPECT_THROW(x_t(g, p, {.search = search_order::dfs, .reduction = explore_reduction::dpor, .lossy = true}), std::invalid_argument);
  EXPECT_THROW(x_t(g, p, {.search = search_order::dfs, .reduction = explore_reduction::dpor, .max_crashes = 1}), std::invalid_argument);
  EXPECT_THROW(x_t(g, p, {.search = search_order::dfs, .reduction = explore_reduction::dpor, .symmetry = true}), std::invalid_argument);
  EXPECT_THROW(x_t(g, p, {.reduction = explore_reduction::dpor}), std::invalid_argument);  // bfs
  using S = global_state<level_assignment_program>;
  auto reads = x_t::property::always("no copy in flight", [](const S& s) { return s.msgs.empty(); });
  reads.reads_messages = true;
  EXPECT_THROW(x_t(g, p, o).run({reads}), std::invalid_argument);
  EXPECT_THROW(x_t(g, p, o).run({x_t::property::eventually("anything", [](const S&) { return true; })}), std::invalid_argument);
  EXPECT_EQ(x_t(g, p, o).run({x_t::property::always("anything", [](const S&) { return true; })}).verdict, explore_verdict::holds);
}

TEST(ExplorerDpor, AgreesWithNoopOnAlgorithm2OnLargerRandomGraphs) {
  // Against `noop` (itself checked against no reduction above): the exact message counts on 7-node graphs.
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const auto g = random_connected(7, 3 + seed % 6, 100 + seed);
    SCOPED_TRACE("seed " + std::to_string(100 + seed) + ", " + std::to_string(g.num_edges()) + " edges");
    const std::vector<node_id> t{node_id(seed % 7)};
    const level_assignment_program p(7, t);
    const auto a = x_t(g, p, {.search = search_order::dfs, .reduction = explore_reduction::noop}).run({levels_are_bfs(g, t)});
    const auto b = x_t(g, p, {.search = search_order::dfs, .reduction = explore_reduction::dpor}).run({levels_are_bfs(g, t)});
    EXPECT_EQ(a.verdict, explore_verdict::holds);
    EXPECT_EQ(b.verdict, explore_verdict::holds);
    EXPECT_EQ(a.max_messages, b.max_messages);
    EXPECT_EQ(a.min_messages, b.min_messages);
    EXPECT_EQ(a.quiescent_fingerprints, b.quiescent_fingerprints);
  }
}

TEST(ExplorerSleep, VisitsEveryStateWithFewerTransitionsAndKeepsEveryProperty) {
  auto cases = zoo();
  cases.push_back({"k4", complete_graph(4), {0}});
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const level_assignment_program p(c.g.num_nodes(), c.targets);
    const auto full = x_t(c.g, p, {.search = search_order::dfs}).run({levels_are_bfs(c.g, c.targets)});
    const auto red = x_t(c.g, p, {.search = search_order::dfs, .reduction = explore_reduction::sleep}).run({levels_are_bfs(c.g, c.targets)});
    EXPECT_EQ(full.verdict, red.verdict);
    EXPECT_EQ(red.distinct_states, full.states);  // sleep sets prune transitions, never states
    EXPECT_LE(red.transitions, full.transitions);
    EXPECT_EQ(full.quiescent_fingerprints, red.quiescent_fingerprints);
    EXPECT_EQ(full.max_messages, red.max_messages);
    EXPECT_EQ(full.min_messages, red.min_messages);
    if (std::string(c.name) == "k4") {
      EXPECT_LT(2 * red.transitions, full.transitions);  // the orders of independent deliveries dominate
    }
  }
  // A wrong independence relation (events at one node commute) loses states, and the check above sees it.
  {
    const auto c5 = cycle_graph(5);
    const std::vector<node_id> t{0};
    const level_assignment_program p(5, t);
    explore_options o{.search = search_order::dfs, .reduction = explore_reduction::sleep};
    o.testing_wrong_independence = true;
    EXPECT_LT(x_t(c5, p, o).run({}).distinct_states, x_t(c5, p, {.search = search_order::dfs}).run({}).states);
  }
  const std::vector<node_id> t0{0};
  // Every state is visited, so invariants that read the in-flight copies still work: the `>=` mutant breaks
  // "no link holds two equal copies", and the racy timer program's "sometimes" and "always" verdicts match.
  using M = alg2_mutant<1>;
  const auto g4 = cycle_graph(4);
  const M m(4, t0);
  auto no_equal_copies = explorer<M>::property::always("no equal copies", [](const global_state<M>& s) {
    for (std::size_t i = 0; i < s.msgs.size(); ++i)
      for (std::size_t j = i + 1; j < s.msgs.size(); ++j)
        if (s.msgs[i] == s.msgs[j]) return false;
    return true;
  });
  no_equal_copies.reads_messages = true;
  const auto rm = explorer<M>(g4, m, {.search = search_order::dfs, .reduction = explore_reduction::sleep}).run({no_equal_copies});
  ASSERT_EQ(rm.verdict, explore_verdict::violated);
  EXPECT_FALSE(no_equal_copies.holds(explorer<M>(g4, m).replay(rm.counterexample)));
  using D = first_claim<false>;
  const auto g = random_connected(5, 2, 7);
  using DS = global_state<D>;
  const std::vector<explorer<D>::property> props{
      explorer<D>::property::sometimes("node 4 owns node 0", [](const DS& s) { return s.nodes[0].owner == 4; }),
      explorer<D>::property::always("no node owns itself before its timer", [](const DS& s) {
        for (node_id v = 0; v < s.nodes.size(); ++v)
          if (s.nodes[v].owner == v && !s.nodes[v].fired) return false;
        return true;
      })};
  const auto a = explorer<D>(g, {}, {.search = search_order::dfs}).run(props);
  const auto b = explorer<D>(g, {}, {.search = search_order::dfs, .reduction = explore_reduction::sleep}).run(props);
  EXPECT_EQ(a.verdict, b.verdict);
  EXPECT_EQ(a.states, b.distinct_states);
  EXPECT_EQ(a.violated, b.violated);
}

// --max-memory-mib bounds the peak, not only what the tables hold after they grew (issue #20, item 8: a
// 300 MiB limit peaked at 486 MB under dpor and 1.77× under sleep, because doubling the visited table holds
// the old and the new arrays at once). Each search runs in a child process until its bound; its peak
// resident set, less what it inherited, must stay within the limit.
TEST(ExplorerMemory, TheMemoryLimitBoundsThePeakOfEverySearch) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's shadow memory and quarantine are part of the resident set";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  GTEST_SKIP() << "AddressSanitizer's shadow memory and quarantine are part of the resident set";
#endif
#endif
  const graph g = complete_graph(9);  // explodes: 48 MiB is reached within seconds by every search
  const std::vector<node_id> targets{0};
  const level_assignment_program p(9, targets);
  const std::uint64_t limit_mib = 48;
  struct run {
    const char* name;
    explore_options o;
  };
  for (const run& c : {run{"bfs", {.search = search_order::bfs}}, run{"dfs", {.search = search_order::dfs}},
                       run{"dpor", {.search = search_order::dfs, .reduction = explore_reduction::dpor}},
                       run{"sleep", {.search = search_order::dfs, .reduction = explore_reduction::sleep}}}) {
    long pages = 0, resident = 0;
    {
      std::ifstream statm("/proc/self/statm");
      statm >> pages >> resident;
    }
    const double inherited_mib = double(resident) * double(::sysconf(_SC_PAGE_SIZE)) / 1048576.0;
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      explore_options o = c.o;
      o.max_memory_mib = limit_mib;
      o.max_seconds = 60;
      const auto r = x_t(g, p, o).run({levels_prop<level_assignment_program>(g, targets)});
      ::_exit(r.verdict == explore_verdict::bound && r.bound_reason == "max_memory_mib=48" ? 0 : 1);
    }
    int status = 0;
    rusage ru{};
    ASSERT_EQ(::wait4(pid, &status, 0, &ru), pid);
    ASSERT_TRUE(WIFEXITED(status)) << c.name;
    EXPECT_EQ(WEXITSTATUS(status), 0) << c.name << ": did not stop at the memory bound";
    const double peak_mib = double(ru.ru_maxrss) / 1024.0;  // KiB on Linux
    EXPECT_LE(peak_mib - inherited_mib, double(limit_mib)) << c.name << ": peak " << peak_mib << " MiB, " << inherited_mib << " MiB inherited";
    std::printf("[ memory   ] %-5s peak %.1f MiB, inherited %.1f MiB, limit %llu MiB\n", c.name, peak_mib, inherited_mib, (unsigned long long)limit_mib);
  }
}
