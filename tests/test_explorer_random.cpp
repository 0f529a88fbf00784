// Tests of the sampled searches (wsan/run/explorer_random.hpp): random walks and PCT find the buggy echo
// and an interleaving-dependent mutant of Algorithm 2 on the 4x4 grid and K6, reproducibly from the seed; they never claim `holds`; PCT meets its probability
// bound on a race of known depth, and the scheduler with fixed priorities does not.
#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "examples/echo/echo.hpp"
#include "support/explorer_props.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/run/explorer.hpp"
#include "wsan/core/value_hash.hpp"

using namespace wsan;
using wsan::testing::decides_after_everyone;
using wsan::testing::levels_match;

namespace {

explore_options sampled(search_order s, std::uint64_t runs, std::uint64_t seed) {
  explore_options o;
  o.search = s;
  o.runs = runs;
  o.seed = seed;
  return o;
}

template <class P>
std::string path_text(const std::vector<explore_action<typename P::message>>& path) {
  std::string t;
  for (const auto& a : path) t += std::to_string(int(a.what)) + ":" + std::to_string(a.from) + ">" + std::to_string(a.to) + " ";
  return t;
}

/// Algorithm 2 with an interleaving-dependent bug: a node keeps the first level it hears (plus one) and
/// ignores every later one. Right whenever the copies happen to arrive in BFS order.
struct first_level_wins {
  using state = level_assignment_program::state;
  using message = level_message;
  std::vector<char> target;
  state initial_state(node_id) const { return {}; }
  void on_start(state& s, context<message>& ctx) const {
    if (target[ctx.self()]) { s.l = 0; ctx.broadcast({0}); }
  }
  void on_message(state& s, node_id, const message& m, context<message>& ctx) const {
    if (s.l == unreached) { s.l = m.l + 1; ctx.broadcast({s.l}); }
  }
  void on_timer(state&, timer_id, context<message>&) const {}
};

/// Every node but 0 sends one message to node 0 at start; node 0 remembers who came first. Each copy is
/// an event of its sender, PCT's thread, with one event each, so "node 1's message is delivered first"
/// is a bug of depth 1: PCT finds it in one run with probability at least 1/n.
struct race_to_zero {
  struct state {
    node_id first = no_node;
    friend bool operator==(const state&, const state&) = default;
    friend std::uint64_t hash_value(const state& s) { return hash_fields(s); }
  };
  struct message {
    friend bool operator==(const message&, const message&) = default;
    friend std::uint64_t hash_value(const message&) { return 7; }
  };
  state initial_state(node_id) const { return {}; }
  void on_start(state&, context<message>& ctx) const {
    if (ctx.self() != 0) ctx.send(0, {});
  }
  void on_message(state& s, node_id from, const message&, context<message>&) const {
    if (s.first == no_node) s.first = from;
  }
  void on_timer(state&, timer_id, context<message>&) const {}
};

}  // namespace

TEST(ExplorerRandom, FindsTheBuggyEchoOnTheGridAndK6Reproducibly) {
  // (A depth-first search with a 20 000-state budget finds this bug too; it is shallow. The point here is
  // that the sampled searches find it, replay it and reproduce it from the seed.)
  using E = echo::echo_wave<true>;
  const graph grid = grid_graph(4, 4), k6 = complete_graph(6);
  for (const graph* g : {&grid, &k6}) {
    const E p(*g, 0);
    explore_options dfs{.search = search_order::dfs, .max_states = 20'000};
    const auto exhaustive = explorer<E>(*g, p, dfs).run({decides_after_everyone<true>()});
    for (search_order s : {search_order::random, search_order::pct}) {
      const explorer<E> x(*g, p, sampled(s, 2'000, 11));
      const auto r = x.run({decides_after_everyone<true>()});
      ASSERT_EQ(r.verdict, explore_verdict::violated) << to_string(s) << " on " << g->num_nodes() << " nodes";
      ASSERT_TRUE(r.failing_run.has_value());
      EXPECT_FALSE(decides_after_everyone<true>().holds(x.replay(r.counterexample)));  // a real run to a real violation
      const auto again = x.run({decides_after_everyone<true>()});  // reproducible from the seed
      EXPECT_EQ(again.failing_run, r.failing_run);
      EXPECT_EQ(path_text<E>(again.counterexample), path_text<E>(r.counterexample));
      std::cout << "buggy echo, " << g->num_nodes() << " nodes: " << to_string(s) << " finds it in run " << *r.failing_run << " (" << r.counterexample.size()
                << " steps); dfs with 20 000 states: " << to_string(exhaustive.verdict) << "\n";
    }
  }
}

TEST(ExplorerRandom, FindsTheFirstLevelWinsMutantAndNeverProvesTheRealProgram) {
  const graph grid = grid_graph(4, 4), k6 = complete_graph(6);
  const std::vector<node_id> targets{0};
  for (const graph* g : {&grid, &k6}) {
    first_level_wins bad{std::vector<char>(g->num_nodes(), 0)};
    bad.target[0] = 1;
    const level_assignment_program good(g->num_nodes(), targets);
    for (search_order s : {search_order::random, search_order::pct}) {
      const auto r = explorer<first_level_wins>(*g, bad, sampled(s, 2'000, 5)).run({levels_match<first_level_wins>(*g, targets)});
      EXPECT_EQ(r.verdict, explore_verdict::violated) << to_string(s);
      auto o = sampled(s, 200, 5);
      const auto ok = explorer<level_assignment_program>(*g, good, o).run({levels_match<level_assignment_program>(*g, targets)});
      EXPECT_EQ(ok.verdict, explore_verdict::bound);  // sampling is never a proof
      EXPECT_EQ(ok.bound_reason, "sampled");
      EXPECT_EQ(ok.runs, 200u);
      EXPECT_EQ(ok.unfinished_runs, 0u);
      EXPECT_GT(ok.states, 0u);
      if (s == search_order::pct) {
        ASSERT_TRUE(ok.pct_bound.has_value());
        EXPECT_GT(*ok.pct_bound, 0.0);
      }
      std::cout << "first-level-wins, " << g->num_nodes() << " nodes: " << to_string(s) << " finds it in run " << r.failing_run.value_or(~0ull) << "; the real program: "
                << ok.runs << " runs, " << ok.states << " distinct states, " << ok.quiescent_states << " quiescent\n";
    }
  }
}

TEST(ExplorerRandom, PctMeetsItsBoundOnARaceOfDepthOneAndFixedPrioritiesDoNot) {
  // Per run, the chance that node n-1 wins the race must be at least 1/n (PCT, d = 1); counted over 3 000
  // runs (seed 1). With priorities in id order the highest node always goes first, so "node 1 first"
  // never happens.
  const std::size_t n = 6;
  const graph g = star_graph(n);
  const race_to_zero p;
  auto first_is = [](node_id w) {
    return explore_property<race_to_zero>::always("node " + std::to_string(w) + " is not first", [w](const global_state<race_to_zero>& s) { return s.nodes[0].first != w; });
  };
  auto rate = [&](node_id w, bool fixed) {
    std::uint64_t hits = 0;
    const std::uint64_t runs = 3'000;
    for (std::uint64_t seed = 0; seed < runs; ++seed) {
      auto o = sampled(search_order::pct, 1, 1'000 + seed);
      o.pct_depth = 1;
      o.testing_pct_fixed_priorities = fixed;
      hits += explorer<race_to_zero>(g, p, o).run({first_is(w)}).verdict == explore_verdict::violated;
    }
    return double(hits) / double(runs);
  };
  const double good = rate(1, false), broken = rate(1, true);
  std::cout << "race of depth 1 on the 6-star: node 1 first in " << good << " of PCT's runs (bound " << 1.0 / double(n) << "); with fixed priorities " << broken << "\n";
  EXPECT_GE(good, 1.0 / double(n));
  EXPECT_LT(broken, 1.0 / double(n));
}

TEST(ExplorerRandom, RefusesWhatItCannotSample) {
  const graph g = path_graph(3);
  const level_assignment_program p(3, std::vector<node_id>{0});
  auto o = sampled(search_order::random, 0, 1);
  EXPECT_THROW((void)explorer<level_assignment_program>(g, p, o).run({}), std::invalid_argument);
  auto live = sampled(search_order::random, 10, 1);
  EXPECT_THROW((void)explorer<level_assignment_program>(g, p, live).run({explore_property<level_assignment_program>::eventually("x", [](const auto&) { return true; })}),
               std::invalid_argument);
}
