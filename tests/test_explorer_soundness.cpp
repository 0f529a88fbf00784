// The explorer's soundness: symmetry with node names in states, dpor with disabling events, fingerprints
// checked in full, values hashed from their members, and the differential campaign of every reduction
// against the unreduced search on random programs over every small connected graph
// (proofs/explorer.md, "Soundness audit" and "Differential campaign").
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <type_traits>

#include "examples/echo/echo.hpp"
#include "support/explorer_props.hpp"
#include "support/random_program.hpp"
#include "support/small_graphs.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/run/event_sim.hpp"
#include "wsan/run/explorer.hpp"
#include "wsan/run/nauty_labeller.hpp"
#include "wsan/run/tbb_executor.hpp"
#include "wsan/run/rounds.hpp"
#include "wsan/core/value_hash.hpp"

using namespace wsan;
using wsan::testing::decides_after_everyone;
using wsan::testing::graph_name;
using wsan::testing::levels_match;
using wsan::testing::connected_graphs;
using wsan::testing::is_connected;

TEST(ExplorerSoundness, TheGraphEnumerationHasTheKnownCounts) {
  // OEIS A001349: connected graphs on 1..6 nodes.
  EXPECT_EQ(connected_graphs(1).size(), 1u);
  EXPECT_EQ(connected_graphs(2).size(), 1u);
  EXPECT_EQ(connected_graphs(3).size(), 2u);
  EXPECT_EQ(connected_graphs(4).size(), 6u);
  EXPECT_EQ(connected_graphs(5).size(), 21u);
}

// ---- hash_fields -------------------------------------------------------------------------------------

namespace {
struct inner {
  int a = 0;
  double b = 0;
  friend bool operator==(const inner&, const inner&) = default;
};
struct many {
  std::uint8_t x = 0;
  node_id who = no_node;
  std::vector<int> list;
  std::array<std::uint16_t, 3> arr{};
  std::optional<int> maybe;
  inner in;
  std::pair<int, bool> pr;
  bool flag = false;
  friend bool operator==(const many&, const many&) = default;
};
}  // namespace

TEST(ValueHash, EveryMemberCountsAndEqualValuesHashAlike) {
  static_assert(detail::member_count<inner>() == 2);
  static_assert(detail::member_count<many>() == 8);
  const many base;
  EXPECT_EQ(hash_fields(base), hash_fields(many{}));
  // Changing any one member changes the hash.
  std::vector<many> variants(8, base);
  variants[0].x = 1;
  variants[1].who = 3;
  variants[2].list = {1};
  variants[3].arr[2] = 1;
  variants[4].maybe = 0;
  variants[5].in.b = 0.5;
  variants[6].pr.second = true;
  variants[7].flag = true;
  std::set<std::uint64_t> hashes{hash_fields(base)};
  for (const auto& v : variants) {
    EXPECT_FALSE(v == base);
    hashes.insert(hash_fields(v));
  }
  EXPECT_EQ(hashes.size(), 9u);
  // +0 and -0 compare equal and hash alike.
  inner pz{1, 0.0}, nz{1, -0.0};
  EXPECT_TRUE(pz == nz);
  EXPECT_EQ(hash_fields(pz), hash_fields(nz));
}

// ---- The explorer owns what it needs: no explorer or driver of a temporary ----------------------------

TEST(ExplorerSoundness, NoExplorerOrDriverOfATemporaryCompiles) {
  using P = level_assignment_program;
  static_assert(!std::is_constructible_v<explorer<P>, graph, P>, "an explorer of a temporary graph must not compile");
  static_assert(std::is_constructible_v<explorer<P>, const graph&, P>);
  static_assert(!std::is_constructible_v<round_driver<P>, graph, const P&, null_observer&>);
  static_assert(!std::is_constructible_v<round_driver<P>, const graph&, P, null_observer&>);
  static_assert(std::is_constructible_v<round_driver<P>, const graph&, const P&, null_observer&>);
  static_assert(!std::is_constructible_v<event_simulator<P>, graph, const P&, const async_options&, null_observer&>);
  static_assert(!std::is_constructible_v<event_simulator<P>, const graph&, P, const async_options&, null_observer&>);
  // The explorer copies the program: a temporary program is fine and stays alive.
  const auto g = cycle_graph(5);
  const std::vector<node_id> t{0};
  explorer<P> x(g, P(5, t));
  EXPECT_EQ(x.run({}).verdict, explore_verdict::holds);
}

// ---- dpor and disabling events -------------------------------------------------------------------------

namespace {
/// The outside audit's program: each node arms timer 0 at start; a node whose timer fires, if not yet
/// done, broadcasts and is done; the first message a node receives makes it done and cancels its timer.
/// "Both fire" is reachable (both timers fire before either message arrives).
struct cancel_race {
  struct state {
    bool done = false, fired = false;
    friend bool operator==(const state&, const state&) = default;
    friend std::uint64_t hash_value(const state& s) { return hash_fields(s); }
  };
  struct message {
    friend bool operator==(const message&, const message&) = default;
    friend std::uint64_t hash_value(const message&) { return 1; }
  };
  state initial_state(node_id) const { return {}; }
  void on_start(state&, context<message>& ctx) const { ctx.set_timer(0, 1); }
  void on_timer(state& s, timer_id, context<message>& ctx) const {
    if (s.done) return;
    s.done = s.fired = true;
    ctx.broadcast({});
  }
  void on_message(state& s, node_id, const message&, context<message>& ctx) const {
    if (s.done) return;
    s.done = true;
    ctx.cancel_timer(0);
  }
};
explorer<cancel_race>::property at_most_one_fired() {
  return explorer<cancel_race>::property::at_quiescence("at most one node fired", [](const global_state<cancel_race>& s) {
    return std::count_if(s.nodes.begin(), s.nodes.end(), [](const auto& x) { return x.fired; }) <= 1;
  });
}
}  // namespace

TEST(ExplorerDporDisabling, ACancelledTimerRacesWithTheEventThatCancelsIt) {
  const auto g = path_graph(2);
  const auto full = explorer<cancel_race>(g, {}, {.search = search_order::dfs}).run({at_most_one_fired()});
  ASSERT_EQ(full.verdict, explore_verdict::violated);
  for (bool caching : {true, false}) {
    SCOPED_TRACE(caching ? "stateful" : "stateless");
    explore_options o{.search = search_order::dfs, .reduction = explore_reduction::dpor};
    o.dpor_state_caching = caching;
    const explorer<cancel_race> x(g, {}, o);
    const auto r = x.run({at_most_one_fired()});
    EXPECT_EQ(r.verdict, explore_verdict::violated);
    ASSERT_TRUE(r.violating_state.has_value());
    EXPECT_TRUE(r.violating_state->nodes[0].fired && r.violating_state->nodes[1].fired);
    EXPECT_TRUE(x.same_state(x.replay(r.counterexample), *r.violating_state));
    // The broken variant (the code before the fix) says "holds": the test can fail.
    o.testing_ignore_disabling = true;
    EXPECT_EQ(explorer<cancel_race>(g, {}, o).run({at_most_one_fired()}).verdict, explore_verdict::holds);
  }
}

namespace {
/// Every connected graph with min_n..max_n nodes: the quiescent states and counts of dpor equal those of
/// the full search for the cancel race.
void expect_cancel_race_agrees(std::size_t min_n, std::size_t max_n) {
  for (std::size_t n = min_n; n <= max_n; ++n)
    for (const auto& h : connected_graphs(n)) {
      SCOPED_TRACE(graph_name(h));
      const auto a = explorer<cancel_race>(h, {}, {.search = search_order::dfs}).run({});
      const auto b = explorer<cancel_race>(h, {}, {.search = search_order::dfs, .reduction = explore_reduction::dpor}).run({});
      EXPECT_EQ(a.quiescent_fingerprints, b.quiescent_fingerprints);
      EXPECT_EQ(a.max_messages, b.max_messages);
      EXPECT_EQ(a.min_messages, b.min_messages);
    }
}
}  // namespace

TEST(ExplorerDporDisabling, TheCancelRaceAgreesWithTheFullSearchOnEveryGraphUpToFourNodes) { expect_cancel_race_agrees(2, 4); }

TEST(ExplorerDporDisablingSlow, TheCancelRaceAgreesWithTheFullSearchOnEveryGraphWithFiveNodes) { expect_cancel_race_agrees(5, 5); }

// ---- dpor and global invariants: the visibility dependence ---------------------------------------------

namespace {
/// Node 0 broadcasts at start; a leaf that hears it enters phase 1 and arms a timer, whose firing moves it
/// to phase 2. "No leaf in phase 2 while another is in phase 0" fails only if a leaf's firing comes before
/// another leaf's delivery. The events of different leaves are independent, and the search tries the
/// deliveries first, so dpor without the visibility dependence explores that one order and never meets the
/// violation.
struct two_phase {
  struct state {
    std::uint8_t phase = 0;
    std::uint8_t noise = 0;  ///< changes at the firing too, but the property does not read it
    friend bool operator==(const state&, const state&) = default;
    friend std::uint64_t hash_value(const state& s) { return hash_fields(s); }
  };
  struct message {
    friend bool operator==(const message&, const message&) = default;
    friend std::uint64_t hash_value(const message&) { return 3; }
  };
  state initial_state(node_id) const { return {}; }
  void on_start(state&, context<message>& ctx) const {
    if (ctx.self() == 0) ctx.broadcast({});
  }
  void on_message(state& s, node_id, const message&, context<message>& ctx) const {
    if (s.phase != 0) return;
    s.phase = 1;
    ctx.set_timer(0, 1);
  }
  void on_timer(state& s, timer_id, context<message>&) const { s.phase = 2, s.noise = 1; }
};
using two_phase_x = explorer<two_phase>;
two_phase_x::property leaf_ahead_of_a_silent_leaf() {
  return two_phase_x::property::always("no leaf in phase 2 while another is in phase 0", [](const global_state<two_phase>& s) {
    const auto leaves = std::span(s.nodes).subspan(1);
    return std::none_of(leaves.begin(), leaves.end(), [](const auto& x) { return x.phase == 2; }) ||
           std::none_of(leaves.begin(), leaves.end(), [](const auto& x) { return x.phase == 0; });
  });
}
}  // namespace

TEST(ExplorerDporVisibility, AGlobalInvariantIsViolatedUnderDporAsWithoutReduction) {
  const auto g = star_graph(4);  // centre 0 and three leaves
  ASSERT_EQ(two_phase_x(g, {}, {.search = search_order::dfs}).run({leaf_ahead_of_a_silent_leaf()}).verdict, explore_verdict::violated);
  // The same invariant over the phases only: visible events are the phase changes (right by construction).
  const auto projected = two_phase_x::property::always_observing(
      "no leaf in phase 2 while another is in phase 0 (observing phases)", [](node_id, const two_phase::state& x) { return std::uint64_t(x.phase); },
      [](std::span<const std::uint64_t> ph) {
        const auto leaves = ph.subspan(1);
        return std::find(leaves.begin(), leaves.end(), 2) == leaves.end() || std::find(leaves.begin(), leaves.end(), 0) == leaves.end();
      });
  for (bool caching : {true, false})
    for (const auto& pr : {leaf_ahead_of_a_silent_leaf(), projected}) {
      SCOPED_TRACE(std::string(caching ? "stateful" : "stateless") + (pr.observes ? ", observes phase" : ", default projection"));
      explore_options o{.search = search_order::dfs, .reduction = explore_reduction::dpor};
      o.dpor_state_caching = caching;
      const two_phase_x x(g, {}, o);
      const auto r = x.run({pr});
      EXPECT_EQ(r.verdict, explore_verdict::violated);
      ASSERT_TRUE(r.violating_state.has_value());
      EXPECT_FALSE(pr.holds(x.replay(r.counterexample)));
      // The broken variant (visible events independent, as before this dependence) says "holds".
      o.testing_ignore_visibility = true;
      EXPECT_EQ(two_phase_x(g, {}, o).run({pr}).verdict, explore_verdict::holds);
    }
  // Reachability under dpor: a witness run that replays.
  const auto some = two_phase_x::property::sometimes("a leaf in phase 2 and another in phase 0", [](const global_state<two_phase>& s) {
    return !leaf_ahead_of_a_silent_leaf().holds(s);
  });
  const two_phase_x d(g, {}, {.search = search_order::dfs, .reduction = explore_reduction::dpor});
  const auto r = d.run({some});
  EXPECT_EQ(r.verdict, explore_verdict::holds);
  ASSERT_EQ(r.witnesses.size(), 1u);
  EXPECT_TRUE(some.holds(d.replay(r.witnesses[0].second)));
}

TEST(ExplorerDporVisibility, AProjectionThatHidesWhatThePropertyReadsIsReportedWhenTheSearchMeetsIt) {
  // A hand-set projection that hides everything: the first firing changes the property on the explored
  // run while nothing it declares to read changes. (A hand-set projection is a promise the search can only
  // spot-check on the events it explores; always_observing makes it true by construction.)
  auto wrong = two_phase_x::property::always("no leaf in phase 2", [](const global_state<two_phase>& s) {
    return std::none_of(s.nodes.begin(), s.nodes.end(), [](const auto& x) { return x.phase == 2; });
  });
  wrong.observes = [](node_id, const two_phase::state&) { return std::uint64_t{0}; };
  const auto g = star_graph(4);
  const two_phase_x d(g, {}, {.search = search_order::dfs, .reduction = explore_reduction::dpor});
  try {
    (void)d.run({wrong});
    FAIL() << "an incomplete projection was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no leaf in phase 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("observes"), std::string::npos) << e.what();
  }
}

namespace {
template <class P>
using prop_t = typename explorer<P>::property;

/// The explicit reachable state graph of the unreduced system (a plain BFS over the explorer's own
/// actions): states, successor indices, and whether it is complete (false when `limit` was reached).
template <class P>
struct state_graph {
  std::vector<global_state<P>> states;
  std::vector<std::vector<std::size_t>> succ;
  bool complete = true;
};
template <class P>
state_graph<P> explicit_graph(const explorer<P>& x, std::size_t limit) {
  std::map<std::pair<std::uint64_t, std::uint64_t>, std::size_t> seen;
  state_graph<P> sg;
  sg.states.push_back(x.initial_state());
  seen[x.fingerprint(sg.states[0])] = 0;
  for (std::size_t i = 0; i < sg.states.size(); ++i) {
    if (sg.states.size() >= limit) { sg.complete = false; break; }
    sg.succ.emplace_back();
    for (const auto& a : x.actions(sg.states[i])) {
      auto t = x.apply(sg.states[i], a);
      const auto [it, fresh] = seen.emplace(x.fingerprint(t), sg.states.size());
      if (fresh) sg.states.push_back(std::move(t));
      sg.succ[i].push_back(it->second);
    }
  }
  return sg;
}
template <class P>
std::vector<global_state<P>> all_states(const explorer<P>& x, std::size_t limit = 2'000'000) {
  return explicit_graph(x, limit).states;
}

/// The states from which some maximal run never meets q, computed independently of the explorer's
/// liveness search: the greatest fixpoint of B = {s : not q(s), and s is terminal or has a successor in B}.
template <class P, class Q>
std::vector<char> avoids_forever(const state_graph<P>& sg, Q q) {
  const std::size_t n = sg.states.size();
  std::vector<char> in(n);
  for (std::size_t i = 0; i < n; ++i) in[i] = !q(sg.states[i]);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!in[i] || sg.succ[i].empty()) continue;
      if (std::none_of(sg.succ[i].begin(), sg.succ[i].end(), [&](std::size_t j) { return in[j] != 0; })) in[i] = 0, changed = true;
    }
  }
  return in;
}

/// The states a symmetric BFS under x's visit key expands (the first representative of each key), as
/// the explorer's BFS does.
template <class P>
std::vector<global_state<P>> states_visited_by_key(const explorer<P>& x, std::size_t limit = 2'000'000) {
  std::set<std::pair<std::uint64_t, std::uint64_t>> seen;
  std::vector<global_state<P>> out{x.initial_state()};
  seen.insert(x.visit_key(out[0]));
  for (std::size_t i = 0; i < out.size() && out.size() < limit; ++i)
    for (const auto& a : x.actions(out[i])) {
      auto t = x.apply(out[i], a);
      if (seen.insert(x.visit_key(t)).second) out.push_back(std::move(t));
    }
  return out;
}

/// The number of orbits among `states` under x's automorphisms, by the key x computes.
template <class P>
std::size_t orbits(const explorer<P>& x, const std::vector<global_state<P>>& states) {
  std::set<std::pair<std::uint64_t, std::uint64_t>> keys;
  for (const auto& s : states) keys.insert(x.visit_key(s));
  return keys.size();
}

}  // namespace

namespace {
struct named_graph {
  std::string name;
  graph g;
};
void expect_every_orbit_covered(const std::vector<named_graph>& nets) {
  using E = echo::echo_wave<false>;
  for (const auto& [name, g] : nets) {
    SCOPED_TRACE(name);
    const E p(g, 0);
    const explorer<E> plain(g, p);
    const explorer<E> sym(g, p, {.symmetry = true});
    const auto states = all_states(plain);
    const std::size_t true_orbits = orbits(sym, states);
    const auto r = sym.run({decides_after_everyone<false>()});
    EXPECT_EQ(r.verdict, explore_verdict::holds);
    EXPECT_EQ(r.states, true_orbits) << "the symmetric search must visit exactly one state per reachable orbit";
    // The old key (node states hashed unrenamed) is not an orbit invariant: it merges states of
    // different orbits (and splits others), and the search under it never reaches some orbits.
    explore_options broken{.symmetry = true};
    broken.testing_symmetry_without_renaming = true;
    const explorer<E> bx(g, p, broken);
    const std::size_t covered = orbits(sym, states_visited_by_key(bx));
    std::cout << name << ": " << states.size() << " states, " << true_orbits << " orbits; the unrenamed key reaches " << covered << " of them\n";
    if (name == "K4" || name == "K5") {
      EXPECT_LT(covered, true_orbits);
    }
    EXPECT_LE(covered, true_orbits);
  }
}
}  // namespace

TEST(ExplorerDporVisibility, AFinerProjectionVisitsFewerStatesWithTheSameVerdict) {
  // The echo wave's global invariant on the 3x3 grid: without reduction, under dpor with the default
  // projection (every change of a node is visible) and with the projection the property really reads.
  const auto g = grid_graph(3, 3);
  using E = echo::echo_wave<false>;
  auto pr = decides_after_everyone<false>();
  const auto full = explorer<E>(g, E(g, 0), {.search = search_order::dfs}).run({pr});
  const auto dflt = explorer<E>(g, E(g, 0), {.search = search_order::dfs, .reduction = explore_reduction::dpor}).run({pr});
  pr.observes = [](node_id, const E::state& x) { return std::uint64_t(x.done) * 4 + std::uint64_t(x.reached) * 2 + std::uint64_t(x.parent == no_node); };
  const auto fine = explorer<E>(g, E(g, 0), {.search = search_order::dfs, .reduction = explore_reduction::dpor}).run({pr});
  const auto none = explorer<E>(g, E(g, 0), {.search = search_order::dfs, .reduction = explore_reduction::dpor}).run({});
  std::cout << "echo on the 3x3 grid, \"" << pr.name << "\": full " << full.states << " states; dpor default projection " << dflt.distinct_states
            << ", observes (done, reached, root) " << fine.distinct_states << ", without the property " << none.distinct_states << "\n";
  for (const auto* r : {&full, &dflt, &fine}) EXPECT_EQ(r->verdict, explore_verdict::holds);
  EXPECT_LE(fine.distinct_states, dflt.distinct_states);
  EXPECT_LE(dflt.distinct_states, full.states);
  EXPECT_LE(none.distinct_states, fine.distinct_states);
  // The buggy twin (echoes before its last neighbour answers) is caught under dpor with the projection.
  using B = echo::echo_wave<true>;
  auto bug = decides_after_everyone<true>();
  bug.observes = [](node_id, const B::state& x) { return std::uint64_t(x.done) * 4 + std::uint64_t(x.reached) * 2 + std::uint64_t(x.parent == no_node); };
  const explorer<B> bx(g, B(g, 0), {.search = search_order::dfs, .reduction = explore_reduction::dpor});
  const auto br = bx.run({bug});
  EXPECT_EQ(br.verdict, explore_verdict::violated);
  EXPECT_FALSE(bug.holds(bx.replay(br.counterexample)));
}

// ---- Symmetry with node names in the state --------------------------------------------------------------

TEST(ExplorerSymmetry, EveryTrueOrbitOfTheEchoWaveIsCovered) {
  // K4: 1 689 states, 299 orbits (the outside audit's count); the unrenamed key reaches 291.
  expect_every_orbit_covered({{"K4", complete_graph(4)}, {"C6", cycle_graph(6)}, {"star5", star_graph(5)}});
}

TEST(ExplorerSymmetrySlow, EveryTrueOrbitOfTheEchoWaveOnK5IsCovered) {
  // K5: 676 262 states, 28 678 orbits; the unrenamed key reaches 28 462.
  expect_every_orbit_covered({{"K5", complete_graph(5)}});
}

TEST(ExplorerSymmetry, ShortcutKeyOfProgramsWithoutNodeNamesEqualsTheRenamedFingerprint) {
  // For a program that declares values_hold_no_node_ids the explorer permutes cached hashes instead of
  // renaming whole states; on every state of K5 and of the 3x3 grid the two keys agree.
  // With merge_senders too (each node's bag of copies is folded into its lanes there). The key must also
  // split the states exactly as the orbits do: a bijection with the least plain fingerprint over the
  // renamed states (an independent orbit invariant). A key that forgets the bags merges orbits.
  using P = level_assignment_program;
  using key = std::pair<std::uint64_t, std::uint64_t>;
  for (const graph& g : {complete_graph(5), grid_graph(3, 3)})
    for (bool bags : {false, true})
      for (bool broken : {false, true}) {
        if (broken && !bags) continue;
        SCOPED_TRACE(std::string(bags ? "bags" : "links") + (broken ? ", key without bags" : ""));
        const std::vector<node_id> t{0};
        explore_options o{.symmetry = true};
        o.merge_senders = bags;
        o.testing_key_without_bags = broken;
        const explorer<P> x(g, P(g.num_nodes(), t), o);
        ASSERT_FALSE(x.symmetries().empty());
        std::size_t checked = 0;
        std::map<key, key> orbit_of_key, key_of_orbit;
        bool bijection = true;
        for (const auto& s : all_states(x, 20'000)) {
          auto slow = x.symmetric_fingerprint(s), orbit = x.fingerprint(s);
          for (const auto& perm : x.symmetries()) {
            slow = std::min(slow, x.symmetric_fingerprint(x.permuted(s, perm)));
            orbit = std::min(orbit, x.fingerprint(x.permuted(s, perm)));
          }
          const key k = x.visit_key(s);
          ASSERT_EQ(k, slow);
          bijection &= orbit_of_key.emplace(k, orbit).first->second == orbit;
          bijection &= key_of_orbit.emplace(orbit, k).first->second == k;
          ++checked;
        }
        EXPECT_GT(checked, 100u);
        EXPECT_EQ(bijection, !broken) << orbit_of_key.size() << " keys, " << key_of_orbit.size() << " orbits";
      }
}

TEST(ExplorerSymmetry, TheBuggyEchoIsCaughtWithAndWithoutSymmetry) {
  using B = echo::echo_wave<true>;
  const auto g = grid_graph(3, 3);
  const B p(g, 0);
  for (bool sym : {false, true}) {
    const explorer<B> x(g, p, {.symmetry = sym});
    const auto r = x.run({decides_after_everyone<true>()});
    EXPECT_EQ(r.verdict, explore_verdict::violated) << (sym ? "symmetric" : "plain");
    ASSERT_TRUE(r.violating_state.has_value());
    EXPECT_TRUE(x.same_state(x.replay(r.counterexample), *r.violating_state));
  }
}

namespace soundness_fixtures {  // named, not anonymous: only the concepts below use its members
/// A program that declares symmetry and holds a node name but gives no renaming must not compile; the
/// check is a static_assert in explorer<P>, so here we can only test the concepts that drive it.
struct forgets_renaming {
  struct state {
    node_id parent = no_node;
    friend bool operator==(const state&, const state&) = default;
    friend std::uint64_t hash_value(const state& s) { return hash_fields(s); }
  };
  using message = level_message;
  static constexpr bool symmetric_under_automorphisms = true;
  std::uint64_t node_class(node_id) const { return 0; }
  state initial_state(node_id) const { return {}; }
  void on_start(state&, context<message>&) const {}
  void on_message(state&, node_id, const message&, context<message>&) const {}
  void on_timer(state&, timer_id, context<message>&) const {}
};
}  // namespace soundness_fixtures
using soundness_fixtures::forgets_renaming;

TEST(ExplorerSymmetry, ADeclarationWithoutRenamingIsRefused) {
  static_assert(declares_symmetry_flag<forgets_renaming>);
  static_assert(!declares_symmetric<forgets_renaming>);
  static_assert(declares_symmetric<echo::echo_wave<false>>);
  static_assert(declares_symmetric<level_assignment_program>);
}

// ---- Fingerprints checked in full -----------------------------------------------------------------------

namespace {
/// The echo wave with a hand-written hash that forgets `parent`.
struct forgetful_echo : echo::echo_wave<false> {
  using base = echo::echo_wave<false>;
  using base::base;
  struct state : base::state {
    friend std::uint64_t hash_value(const state& s) { return hash_mix(hash_mix(s.heard, s.reached), s.done); }
  };
  using message = base::message;
  state initial_state(node_id v) const { return {base::initial_state(v)}; }
  void on_start(state& s, context<message>& ctx) const { base::on_start(s, ctx); }
  void on_message(state& s, node_id f, const message& m, context<message>& ctx) const { base::on_message(s, f, m, ctx); }
  void on_timer(state& s, timer_id t, context<message>& ctx) const { base::on_timer(s, t, ctx); }
  state rename(const state& s, std::span<const node_id> perm) const { return {base::rename(s, perm)}; }
  message rename(const message& m, std::span<const node_id> perm) const { return base::rename(m, perm); }
};
}  // namespace

TEST(ExplorerFingerprints, AHashThatForgetsAMemberShrinksTheSpaceAndTheCheckingModeSaysSo) {
  // This test needs runs *without* the check: lift the suite-wide switch for its duration.
  struct env_guard {
    std::string saved;
    bool had = false;
    env_guard() {
      if (const char* e = std::getenv("WSAN_EXPLORE_CHECK_FINGERPRINTS")) had = true, saved = e;
      ::unsetenv("WSAN_EXPLORE_CHECK_FINGERPRINTS");
    }
    ~env_guard() {
      if (had) ::setenv("WSAN_EXPLORE_CHECK_FINGERPRINTS", saved.c_str(), 1);
    }
  } guard;
  const auto g = complete_graph(4);
  const auto good = explorer<echo::echo_wave<false>>(g, echo::echo_wave<false>(g, 0)).run({});
  const auto bad = explorer<forgetful_echo>(g, forgetful_echo(g, 0)).run({});
  std::cout << "K4 echo: " << good.states << " states; with a hash that forgets `parent`: " << bad.states << "\n";
  EXPECT_LT(bad.states, good.states);
  for (auto search : {search_order::bfs, search_order::dfs}) {
    explore_options o{.search = search};
    o.check_fingerprints = true;
    try {
      (void)explorer<forgetful_echo>(g, forgetful_echo(g, 0), o).run({});
      ADD_FAILURE() << "the checking mode did not report the collision";
    } catch (const std::logic_error& e) {
      EXPECT_NE(std::string(e.what()).find("two different states with one hash_value"), std::string::npos) << e.what();
    }
    // The correct program passes the check, with every hit compared.
    const auto ok = explorer<echo::echo_wave<false>>(g, echo::echo_wave<false>(g, 0), o).run({});
    EXPECT_EQ(ok.states, good.states);
    EXPECT_GT(ok.fingerprint_checks, 0u);
  }
  // Under dpor and with symmetry too.
  explore_options d{.search = search_order::dfs, .reduction = explore_reduction::dpor};
  d.check_fingerprints = true;
  EXPECT_THROW((void)explorer<forgetful_echo>(g, forgetful_echo(g, 0), d).run({}), std::logic_error);
  explore_options s{.symmetry = true};
  s.check_fingerprints = true;
  EXPECT_THROW((void)explorer<forgetful_echo>(g, forgetful_echo(g, 0), s).run({}), std::logic_error);
  EXPECT_NO_THROW((void)explorer<echo::echo_wave<false>>(g, echo::echo_wave<false>(g, 0), s).run({}));
}

// ---- The differential campaign: every reduction against the unreduced search on random programs ----------

namespace {
using wsan::testing::random_program;
using wsan::testing::random_program_spec;

/// A deliberately broken reduction, to show that the campaign catches it (all false: the real ones).
struct mutation {
  bool ignore_disabling = false, symmetry_without_renaming = false, wrong_independence = false, no_races = false, liveness_without_cycles = false,
       ignore_visibility = false, merge_undeclared = false, labeller_without_classes = false, dpor_absorb = false,
       key_without_bags = false, parallel_by_arrival = false;
  std::string name() const {
    return ignore_disabling ? "dpor ignores disabling" : symmetry_without_renaming ? "symmetry without renaming" : wrong_independence ? "wrong independence"
         : no_races ? "dpor without races" : liveness_without_cycles ? "liveness without cycles" : ignore_visibility ? "dpor ignores visibility"
         : merge_undeclared ? "bags for a program that reads its sender" : labeller_without_classes ? "canonical labelling without classes"
         : dpor_absorb ? "absorb with dpor" : key_without_bags ? "symmetric key without the bags"
         : parallel_by_arrival ? "2-thread bfs settling keys by arrival" : "none";
  }
};

struct campaign {
  bool stop_at_first = false;  ///< for the broken reductions: one disagreement is enough
  std::uint64_t cases = 0, skipped = 0, comparisons = 0, violated_props = 0, nonterminating = 0, property_checks = 0, property_bounds = 0;
  std::vector<std::string> disagreements;
  void disagree(const std::string& s) {
    if (disagreements.size() < 12) disagreements.push_back(s);
    else if (disagreements.size() == 12) disagreements.push_back("...");
  }
  std::size_t count = 0;
};

constexpr std::uint64_t campaign_max_states = 40'000;

explore_options mutated(explore_options o, const mutation& m) {
  o.testing_ignore_disabling = m.ignore_disabling;
  o.testing_symmetry_without_renaming = m.symmetry_without_renaming;
  o.testing_wrong_independence = m.wrong_independence;
  o.dpor_detect_races = !m.no_races;
  o.testing_liveness_without_cycles = m.liveness_without_cycles;
  o.testing_ignore_visibility = m.ignore_visibility;
  o.testing_merge_senders_undeclared = m.merge_undeclared;
  o.testing_labeller_without_classes = m.labeller_without_classes;
  o.testing_key_without_bags = m.key_without_bags;
  o.testing_parallel_skip_recheck = m.parallel_by_arrival;  // acts on the "bfs (2 threads)" variant only
  o.max_states = campaign_max_states;
  return o;
}

template <class P>
struct variant {
  std::string name;
  explore_options opt;
  bool counts = true;         ///< compares exact message counts and termination
  bool always_props = true;   ///< preserves always properties
  bool symmetric = false;     ///< quiescent sets compared up to symmetry
};

/// The variants added by issue #21: absorbed dead copies (alone, breadth-first, with dpor), per-destination
/// bags, and symmetry by canonical labelling (nauty), alone and combined.
template <class P>
void add_absorb_bag_nauty_variants(std::vector<variant<P>>& v, const mutation& m, bool tq) {
  using S = search_order;
  using R = explore_reduction;
  auto with = [&](explore_options o, bool absorb, bool bags, bool nauty) {
    o.absorb = absorb;
    o.merge_senders = bags;
    if (nauty) o.symmetry = true, o.labeller = nauty_labeller(), o.enumerate_group_up_to = 0;  // every state labelled
    return o;
  };
  constexpr bool stays = declares_ignored_messages_stay_ignored<P>;
  constexpr bool ignores_sender = declares_handler_ignores_sender<P>;
  constexpr bool nauty_ok = declares_symmetric<P> && declares_no_node_ids<P>;
  if constexpr (stays) {
    v.push_back({"absorb", with(mutated({.search = S::dfs}, m), true, false, false)});
    v.push_back({"absorb (bfs)", with(mutated({.search = S::bfs}, m), true, false, false), false, true, false});
    if (!tq && m.dpor_absorb) {  // refused without the testing flag: the campaign must catch it
      auto o = with(mutated({.search = S::dfs, .reduction = R::dpor}, m), true, false, false);
      o.testing_dpor_absorb = true;
      v.push_back({"absorb+dpor", o});
    }
  }
  if (ignores_sender || m.merge_undeclared) {
    v.push_back({"bags", with(mutated({.search = S::dfs}, m), false, true, false)});
    if constexpr (stays) v.push_back({"bags+absorb", with(mutated({.search = S::dfs}, m), true, true, false)});
    // Symmetry over the enumerated group (no labeller) keys states by per-node lanes, which under bags fold
    // in each node's bag: the n = 8 campaign's configuration (`wsan prove --absorb --bags`).
    if constexpr (declares_symmetric<P>) {
      v.push_back({"symmetry+bags", with(mutated({.search = S::dfs, .symmetry = true}, m), false, true, false), true, true, true});
      if constexpr (stays) v.push_back({"symmetry+absorb+bags", with(mutated({.search = S::dfs, .symmetry = true}, m), true, true, false), true, true, true});
    }
  }
  if constexpr (nauty_ok) {
    v.push_back({"symmetry (nauty)", with(mutated({.search = S::dfs}, m), false, false, true), true, true, true});
    auto group = with(mutated({.search = S::dfs}, m), false, false, true);
    group.enumerate_group_up_to = 1'000'000;  // keys over the group enumerated from nauty's generators
    v.push_back({"symmetry (nauty group)", group, true, true, true});
    if constexpr (stays) v.push_back({"symmetry (nauty)+absorb", with(mutated({.search = S::dfs}, m), true, false, true), true, true, true});
    if constexpr (stays && ignores_sender) v.push_back({"symmetry (nauty)+absorb+bags", with(mutated({.search = S::dfs}, m), true, true, true), true, true, true});
  }
  if (tq)
    for (auto& x : v)
      if (!x.opt.timers_at_quiescence) x.opt.timers_at_quiescence = true, x.name += " (timers at quiescence)";
}

template <class P>
std::vector<variant<P>> variants_for(const graph&, const mutation& m, std::uint64_t ref_states, bool tq) {
  using S = search_order;
  using R = explore_reduction;
  std::vector<variant<P>> v;
  if (tq) {  // timers at quiescence: dpor and sleep refuse it; the rest must agree with the full search
    v.push_back({"bfs", mutated({.search = S::bfs}, m), false, true, false});
    if constexpr (declares_ignored_messages_stay_ignored<P>) v.push_back({"noop", mutated({.search = S::dfs, .reduction = R::noop}, m)});
    if constexpr (declares_symmetric<P>) v.push_back({"symmetry", mutated({.search = S::dfs, .symmetry = true}, m), true, true, true});
    for (auto& x : v) x.opt.timers_at_quiescence = true, x.name += " (timers at quiescence)";
    add_absorb_bag_nauty_variants<P>(v, m, true);
    return v;
  }
  v.push_back({"bfs", mutated({.search = S::bfs}, m), false, true, false});
  {
    auto o = mutated({.search = S::bfs}, m);
    o.threads = 2, o.executor = tbb_executor(2);
    v.push_back({"bfs (2 threads)", o, false, true, false});
  }
  if constexpr (declares_ignored_messages_stay_ignored<P>) v.push_back({"noop", mutated({.search = S::dfs, .reduction = R::noop}, m)});
  v.push_back({"sleep", mutated({.search = S::dfs, .reduction = R::sleep}, m)});
  v.push_back({"dpor", mutated({.search = S::dfs, .reduction = R::dpor}, m), true, true, false});
  if (ref_states <= 3000) {
    auto o = mutated({.search = S::dfs, .reduction = R::dpor}, m);
    o.dpor_state_caching = false;
    v.push_back({"dpor-stateless", o, true, true, false});
  }
  if constexpr (declares_symmetric<P>) {
    v.push_back({"symmetry", mutated({.search = S::dfs, .symmetry = true}, m), true, true, true});
    if constexpr (declares_ignored_messages_stay_ignored<P>)
      v.push_back({"symmetry+noop", mutated({.search = S::dfs, .reduction = R::noop, .symmetry = true}, m), true, true, true});
  }
  add_absorb_bag_nauty_variants<P>(v, m, false);
  return v;
}

template <class P>
std::set<std::uint64_t> fps(const explore_result<P>& r) {
  return {r.quiescent_fingerprints.begin(), r.quiescent_fingerprints.end()};
}

/// Liveness against the independent fixpoint: "eventually node 0 at level a" and "some other node at
/// level b leads to node 0 at level a", on spaces small enough to build explicitly (finite or infinite runs).
template <class P>
void check_liveness(const graph& g, const P& p, const mutation& mut, campaign& c, const std::string& where, bool tq) {
  using X = explorer<P>;
  using S = global_state<P>;
  explore_options o = mutated({}, mut);
  o.timers_at_quiescence = tq;
  const X x(g, p, o);
  const auto sg = explicit_graph(x, 5000);
  if (!sg.complete) return;
  const std::uint8_t a = std::uint8_t(g.num_edges() % 2), b = std::uint8_t(1 + g.num_nodes() % 2);
  auto q = [a](const S& s) { return s.nodes[0].s == a; };
  auto trig = [b](const S& s) { return std::any_of(s.nodes.begin() + 1, s.nodes.end(), [b](const auto& n) { return n.s == b; }); };
  const auto bad = avoids_forever(sg, q);
  bool leads_fails = false;
  for (std::size_t i = 0; i < sg.states.size(); ++i) leads_fails = leads_fails || (trig(sg.states[i]) && bad[i]);
  const std::pair<typename X::property, bool> checks[] = {{X::property::eventually("eventually s0==a", q), bad[0] != 0},
                                                          {X::property::leads_to("s_v==b leads to s0==a", trig, q), leads_fails}};
  for (const auto& [pr, fails] : checks) {
    ++c.comparisons;
    try {
      const auto r = x.run({pr});
      if ((r.verdict == explore_verdict::violated) != fails) {
        c.disagree(where + " [" + pr.name + "]: " + to_string(r.verdict) + ", the fixpoint says " + (fails ? "violated" : "holds"));
        continue;
      }
      if (fails) {
        ++c.violated_props;
        // The counterexample never meets q; a lasso's cycle returns to where it starts.
        std::vector<typename X::action> path(r.counterexample.begin(), r.counterexample.end());
        if (r.lasso_start && !x.same_state(x.replay(std::span(path).first(*r.lasso_start)), x.replay(path)))
          c.disagree(where + " [" + pr.name + "]: the lasso's cycle does not close");
      }
    } catch (const std::exception& e) {
      c.disagree(where + " [" + pr.name + "]: throws: " + e.what());
    }
  }
}

/// Compares every reduction with the unreduced depth-first search on one program and graph.
template <class P>
void compare_program(const graph& g, const P& p, const random_program_spec& spec, const mutation& mut, campaign& c, bool tq = false) {
  using X = explorer<P>;
  using prop = typename X::property;
  const std::string where = spec.describe() + (tq ? " timers at quiescence" : "") + " on " + graph_name(g);
  explore_options ro{.search = search_order::dfs, .max_states = campaign_max_states, .check_termination = true};
  ro.keep_quiescent_states = true;
  ro.timers_at_quiescence = tq;
  const auto ref = X(g, p, ro).run({});
  if (ref.verdict == explore_verdict::bound) { ++c.skipped; return; }
  ++c.cases;
  const bool terminates = ref.verdict == explore_verdict::holds;
  if (!terminates) ++c.nonterminating;
  // Random properties, invariant under the automorphisms that fix node 0 (node 0's class is its own).
  std::mt19937_64 rng(spec.seed * 31 + g.num_edges());
  const std::uint8_t a = std::uint8_t(rng() % spec.levels), b = std::uint8_t(rng() % spec.levels);
  const std::size_t k = rng() % (g.num_nodes() + 1);
  const prop q = prop::at_quiescence("count(s==a) != k", [a, k](const global_state<P>& s) {
    return std::size_t(std::count_if(s.nodes.begin(), s.nodes.end(), [a](const auto& x) { return x.s == a; })) != k;
  });
  const prop al = prop::always("not (s0==a and some other s==b)", [a, b](const global_state<P>& s) {
    if (s.nodes[0].s != a) return true;
    return std::none_of(s.nodes.begin() + 1, s.nodes.end(), [b](const auto& x) { return x.s == b; });
  });
  prop local = prop::always("no node but 0 at level b", [b](const global_state<P>& s) {
    return std::none_of(s.nodes.begin() + 1, s.nodes.end(), [b](const auto& x) { return x.s == b; });
  });
  local.node_local = true;  // a conjunction of per-node predicates (node 0's is "true")
  // The same global invariant declaring what it reads (each node's level), and a reachability property:
  // under dpor both go through the visibility dependence, the projected one with fewer visible events.
  prop al_obs = al;
  al_obs.name += " (observes s)";
  al_obs.observes = [](node_id, const typename P::state& x) { return std::uint64_t(x.s); };
  // A node far ahead of another that has not moved: violated only in orders that let one node run ahead
  // (the two_phase pattern), over the observed levels by construction.
  const std::uint8_t hi = std::uint8_t(1 + rng() % (spec.levels - 1));
  const prop ahead = prop::always_observing("no node at level hi while another is at level 0", [](node_id, const typename P::state& x) { return std::uint64_t(x.s); },
                                             [hi](std::span<const std::uint64_t> lv) {
                                               return std::find(lv.begin(), lv.end(), hi) == lv.end() || std::count(lv.begin(), lv.end(), 0) == 0;
                                             });
  const prop so = prop::sometimes("some state with s0==b and some other s==a", [a, b](const global_state<P>& s) {
    return s.nodes[0].s == b && std::any_of(s.nodes.begin() + 1, s.nodes.end(), [a](const auto& x) { return x.s == a; });
  });
  const auto ref_q = terminates ? X(g, p, ro).run({q}) : ref;
  const auto ref_a = terminates ? X(g, p, ro).run({al}) : ref;
  const auto ref_l = terminates ? X(g, p, ro).run({local}) : ref;
  const auto ref_s = terminates ? X(g, p, ro).run({so}) : ref;
  const auto ref_h = terminates ? X(g, p, ro).run({ahead}) : ref;
  // The vectors of levels the search passes through: a recording observer (a `sometimes` property that
  // never holds). Every reduction but symmetry must meet every reachable vector: for dpor that is what
  // the visibility dependence guarantees (explored runs pass through the same observations).
  auto level_vectors = [](std::set<std::vector<std::uint64_t>>& into) {
    return prop::sometimes_observing("record the level vectors", [](node_id, const typename P::state& x) { return std::uint64_t(x.s); },
                                     [&into](std::span<const std::uint64_t> lv) { into.emplace(lv.begin(), lv.end()); return false; });
  };
  std::set<std::vector<std::uint64_t>> ref_vectors;
  if (terminates) (void)X(g, p, ro).run({level_vectors(ref_vectors)});
  if (ref_q.verdict == explore_verdict::violated || ref_a.verdict == explore_verdict::violated) ++c.violated_props;
  check_liveness(g, p, mut, c, where, tq);
  for (const auto& var : variants_for<P>(g, mut, ref.states, tq)) {
    if (!terminates && !var.counts) continue;  // BFS does not look for cycles (and the space may be infinite)
    auto opt = var.opt;
    opt.keep_quiescent_states = var.symmetric;
    const X x(g, p, opt);
    const std::string tag = where + " [" + var.name + "]: ";
    ++c.comparisons;
    try {
    const auto r = x.run({});
    if (r.verdict == explore_verdict::bound) { c.disagree(tag + "bound (" + r.bound_reason + ") where the full search finished"); continue; }
    if (!terminates) {
      if (var.counts && r.violated != "termination") c.disagree(tag + "misses the infinite run");
      continue;
    }
    if (r.verdict != explore_verdict::holds) { c.disagree(tag + "reports " + r.violated + " on a terminating program"); continue; }
    if (var.symmetric) {
      // Orbits of quiescent states, each side's states keyed by the correct symmetric explorer.
      const X canon(g, p, {.symmetry = true});
      std::set<std::pair<std::uint64_t, std::uint64_t>> want, got;
      for (const auto& s : ref.quiescent) want.insert(canon.visit_key(s));
      for (const auto& s : r.quiescent) got.insert(canon.visit_key(s));
      if (got != want) c.disagree(tag + std::to_string(got.size()) + " quiescent orbits instead of " + std::to_string(want.size()));
      // Without noop the symmetric search visits exactly one state per reachable orbit.
      // (all_states explores without timers at quiescence, so only the variants without it are counted)
      if ((var.name == "symmetry" || var.name == "symmetry (nauty)" || var.name == "symmetry (nauty group)") && ref.states <= 5000) {
        const std::size_t true_orbits = orbits(canon, all_states(X(g, p)));
        if (r.states != true_orbits) c.disagree(tag + std::to_string(r.states) + " states for " + std::to_string(true_orbits) + " reachable orbits");
      }
    } else if (fps(r) != fps(ref)) {
      c.disagree(tag + std::to_string(fps(r).size()) + " quiescent states instead of " + std::to_string(fps(ref).size()));
    }
    if (var.counts && (r.max_messages != ref.max_messages || r.min_messages != ref.min_messages))
      c.disagree(tag + "message counts " + std::to_string(r.max_messages.value_or(0)) + "/" + std::to_string(r.min_messages.value_or(0)) + " instead of " +
                 std::to_string(ref.max_messages.value_or(0)) + "/" + std::to_string(ref.min_messages.value_or(0)));
    // The properties: the same verdict, and a counterexample that really ends in a violation.
    auto check_prop = [&](const prop& pr, const explore_result<P>& want_r) {
      ++c.property_checks;
      const auto got = x.run({pr});
      if (got.verdict == explore_verdict::bound) { ++c.property_bounds; return; }  // less reduction (visibility): no verdict, not a wrong one
      if (got.verdict != want_r.verdict) { c.disagree(tag + "\"" + pr.name + "\" " + to_string(got.verdict) + " instead of " + to_string(want_r.verdict)); return; }
      if (got.verdict == explore_verdict::violated) {
        const auto end = x.replay(got.counterexample);
        if (pr.holds(end) || (pr.when == prop::kind::at_quiescence && !end.quiescent())) c.disagree(tag + "a counterexample that does not violate \"" + pr.name + "\"");
      } else if (pr.when == prop::kind::sometimes) {  // the witness is a real run to a state where it holds
        const auto w = std::find_if(got.witnesses.begin(), got.witnesses.end(), [&](const auto& wit) { return wit.first == pr.name; });
        if (w == got.witnesses.end() || !pr.holds(x.replay(w->second))) c.disagree(tag + "no witness run for \"" + pr.name + "\"");
      }
    };
    check_prop(q, ref_q);
    check_prop(local, ref_l);  // node-local invariants: every variant, dpor included
    if (var.always_props) check_prop(al, ref_a), check_prop(al_obs, ref_a), check_prop(so, ref_s), check_prop(ahead, ref_h);
    if (var.always_props && !var.symmetric) {
      std::set<std::vector<std::uint64_t>> got;
      ++c.property_checks;
      if (x.run({level_vectors(got)}).verdict == explore_verdict::bound) ++c.property_bounds;
      else if (got != ref_vectors) c.disagree(tag + std::to_string(got.size()) + " level vectors met instead of " + std::to_string(ref_vectors.size()));
    }
    } catch (const std::exception& e) {
      c.disagree(tag + "throws: " + e.what());
    }
  }
}

/// The timed mode: tick-order against the unreduced timed search.
template <class P>
void compare_timed(const graph& g, const P& p, const random_program_spec& spec, campaign& c) {
  using X = explorer<P>;
  using prop = typename X::property;
  const std::string where = spec.describe() + " timed on " + graph_name(g);
  explore_options ro{.search = search_order::dfs, .max_states = campaign_max_states, .timed = true, .delta = 2};
  const auto ref = X(g, p, ro).run({});
  if (ref.verdict != explore_verdict::holds) { ++c.skipped; return; }
  ++c.cases;
  const std::uint8_t a = std::uint8_t(spec.seed % spec.levels);
  prop local = prop::always("no node of class 0 at level a", [a](const global_state<P>& s) {
    for (node_id v = 1; v < s.nodes.size(); ++v)
      if (s.nodes[v].s == a) return false;
    return true;
  });
  local.node_local = true;
  const auto ref_l = X(g, p, ro).run({local});
  auto o = ro;
  o.reduction = explore_reduction::tick_order;
  const X x(g, p, o);
  const auto r = x.run({});
  ++c.comparisons;
  if (r.verdict != explore_verdict::holds || fps(r).size() == 0) { c.disagree(where + " [tick-order]: " + to_string(r.verdict)); return; }
  // tick-order keeps a cursor in the state: compare the quiescent states (cursor 0 there) and the counts.
  if (fps(r) != fps(ref)) c.disagree(where + " [tick-order]: " + std::to_string(fps(r).size()) + " quiescent states instead of " + std::to_string(fps(ref).size()));
  if (r.max_messages != ref.max_messages || r.min_messages != ref.min_messages) c.disagree(where + " [tick-order]: message counts differ");
  if (x.run({local}).verdict != ref_l.verdict) c.disagree(where + " [tick-order]: node-local property verdict differs");
}

template <bool Mono, bool Sym, bool Rec, bool Ign = false>
void run_family(campaign& c, const mutation& m, std::size_t max_n, std::uint64_t seeds, std::uint64_t seed0, bool may_loop, bool timed) {
  using P = random_program<Mono, Sym, Rec, Ign>;
  for (std::size_t n = 2; n <= max_n; ++n) {
    const auto graphs = connected_graphs(n);
    for (std::uint64_t seed = seed0; seed < seed0 + seeds; ++seed) {
      random_program_spec spec;
      spec.seed = seed;
      spec.levels = 2 + unsigned(seed % 2);
      spec.kinds = 1 + unsigned(seed % 2);
      spec.timers = unsigned(seed % 3);
      spec.may_loop = may_loop;
      spec.timed_delays = timed;
      const P p(spec);
      for (const auto& g : graphs) {
        if (c.stop_at_first && !c.disagreements.empty()) return;
        if (timed) {
          compare_timed(g, p, spec, c);
        } else {
          compare_program(g, p, spec, m, c);
          if (spec.timers > 0) compare_program(g, p, spec, m, c, true);
        }
      }
    }
  }
}

/// The whole campaign under one mutation; returns it. `scale` 1 is the CI size.
campaign run_campaign(const mutation& m, std::size_t max_n, std::uint64_t seeds, bool stop_at_first = false) {
  campaign c;
  c.stop_at_first = stop_at_first;
  run_family<true, true, true>(c, m, max_n, seeds, 1, false, false);      // monotone, symmetric, names in values
  run_family<true, true, false>(c, m, max_n, seeds, 101, false, false);   // monotone, symmetric, no names
  run_family<false, false, false>(c, m, max_n, seeds, 201, false, false); // arbitrary tables, no declarations
  run_family<false, true, true>(c, m, max_n, seeds, 301, false, false);   // arbitrary, symmetric, names
  run_family<true, false, true>(c, m, max_n, seeds, 401, true, false);    // monotone with looping timers
  run_family<true, true, false, true>(c, m, max_n, seeds, 701, false, false);  // monotone, symmetric, ignores its sender (bags)
  return c;
}

std::uint64_t campaign_seeds(std::uint64_t dflt) {
  if (const char* e = std::getenv("WSAN_CAMPAIGN_SEEDS")) return std::strtoull(e, nullptr, 10);
  return dflt;
}

void print(const campaign& c, const std::string& what) {
  std::cout << what << ": " << c.cases << " cases (" << c.nonterminating << " with infinite runs, " << c.violated_props << " with a violated property), "
            << c.comparisons << " comparisons, " << c.property_checks << " property verdicts (" << c.property_bounds << " at the state bound), " << c.skipped
            << " skipped at the state bound, " << c.disagreements.size() << " disagreements\n";
  for (const auto& d : c.disagreements) std::cout << "  " << d << "\n";
}
}  // namespace

// Seeds per family: WSAN_CAMPAIGN_SEEDS overrides the defaults below (4 in the quick run; the Slow runs,
// which CI runs in Release, take 12 on every graph up to 4 nodes and 4 on every graph with 5 nodes).
TEST(ExplorerCampaign, EveryReductionAgreesWithTheFullSearchOnRandomProgramsUpToFourNodes) {
  const std::uint64_t seeds = campaign_seeds(4);
  std::cout << "seeds per family: " << seeds << " (WSAN_CAMPAIGN_SEEDS)\n";
  const auto c = run_campaign({}, 4, seeds);
  print(c, "campaign n<=4");
  EXPECT_TRUE(c.disagreements.empty());
  EXPECT_GT(c.cases, 100u);
  EXPECT_GT(c.nonterminating, 0u);
  EXPECT_GT(c.violated_props, 0u);
}

TEST(ExplorerCampaignSlow, EveryReductionAgreesWithTheFullSearchOnRandomProgramsWithTwelveSeeds) {
  const auto c = run_campaign({}, 4, campaign_seeds(12));
  print(c, "campaign n<=4");
  EXPECT_TRUE(c.disagreements.empty());
}

TEST(ExplorerCampaignSlow, EveryReductionAgreesWithTheFullSearchOnRandomProgramsOnEveryGraphWithFiveNodes) {
  campaign c;
  const std::uint64_t seeds = campaign_seeds(4);
  run_family<true, true, true>(c, {}, 5, seeds, 1001, false, false);
  run_family<false, false, false>(c, {}, 5, seeds, 1201, false, false);
  run_family<true, false, true>(c, {}, 5, seeds, 1401, true, false);
  print(c, "campaign n<=5");
  EXPECT_TRUE(c.disagreements.empty());
}

TEST(ExplorerCampaign, TickOrderAgreesWithTheFullTimedSearch) {
  campaign c;
  run_family<true, false, false>(c, {}, 4, campaign_seeds(4), 501, false, true);
  run_family<false, false, true>(c, {}, 4, campaign_seeds(4), 601, false, true);
  print(c, "timed campaign n<=4");
  EXPECT_TRUE(c.disagreements.empty());
  EXPECT_GT(c.cases, 30u);
}

TEST(ExplorerCampaign, CatchesEveryDeliberatelyBrokenReduction) {
  for (const mutation m : {mutation{.ignore_disabling = true}, mutation{.symmetry_without_renaming = true}, mutation{.wrong_independence = true},
                           mutation{.no_races = true}, mutation{.liveness_without_cycles = true}, mutation{.ignore_visibility = true},
                           mutation{.merge_undeclared = true}, mutation{.labeller_without_classes = true}, mutation{.dpor_absorb = true},
                           mutation{.key_without_bags = true}, mutation{.parallel_by_arrival = true}}) {
    const auto c = run_campaign(m, 4, campaign_seeds(4), true);
    print(c, "broken: " + m.name());
    EXPECT_FALSE(c.disagreements.empty()) << m.name() << " was not caught";
  }
}

// ---- Liveness: eventually and leads-to ----------------------------------------------------------------

namespace {
/// A token bounces between nodes 0 and 1 for ever; node 0 also arms a timer whose firing makes it done.
/// Every fair run fires the timer, but the run that only bounces the token never does: without a
/// fairness assumption "eventually done" is violated, by a lasso.
struct bounce_or_timer {
  struct state {
    bool done = false;
    friend bool operator==(const state&, const state&) = default;
    friend std::uint64_t hash_value(const state& s) { return hash_fields(s); }
  };
  struct message {
    friend bool operator==(const message&, const message&) = default;
    friend std::uint64_t hash_value(const message&) { return 7; }
  };
  state initial_state(node_id) const { return {}; }
  void on_start(state&, context<message>& ctx) const {
    if (ctx.self() == 0) ctx.send(1, {}), ctx.set_timer(0, 1);
  }
  void on_message(state&, node_id from, const message& m, context<message>& ctx) const { ctx.send(from, m); }
  void on_timer(state& s, timer_id, context<message>&) const { s.done = true; }
};
}  // namespace

TEST(ExplorerLiveness, EventuallyAndLeadsToHoldOnAlgorithm2AndTheEchoWave) {
  using P = level_assignment_program;
  const auto g = cycle_graph(5);
  const std::vector<node_id> t{0};
  using S = global_state<P>;
  const explorer<P> x(g, P(5, t));
  const auto r = x.run({explorer<P>::property::eventually("node 2 gets level 2", [](const S& s) { return s.nodes[2].l == 2; }),
                        explorer<P>::property::leads_to("level 3 at node 2 leads to level 2", [](const S& s) { return s.nodes[2].l == 3; },
                                                        [](const S& s) { return s.nodes[2].l == 2; })});
  EXPECT_EQ(r.verdict, explore_verdict::holds);
  using E = echo::echo_wave<false>;
  const auto grid = grid_graph(3, 2);
  const auto e = explorer<E>(grid, E(grid, 0)).run({explorer<E>::property::eventually("the initiator decides", [](const global_state<E>& s) { return s.nodes[0].done; })});
  EXPECT_EQ(e.verdict, explore_verdict::holds);
}

TEST(ExplorerLiveness, AFiniteRunWithoutTheGoalIsACounterexample) {
  // A level mutant that forgets to rebroadcast: on the 5-path node 2 never gets a level.
  struct forgets : level_assignment_program {
    using level_assignment_program::level_assignment_program;
    void on_message(state& s, node_id, const message& m, context<message>&) const {
      if (m.l != unreached && s.l > m.l + 1) s.l = m.l + 1;
    }
  };
  const auto g = path_graph(5);
  const std::vector<node_id> t{0};
  const explorer<forgets> x(g, forgets(5, t));
  const auto r = x.run({explorer<forgets>::property::eventually("node 2 gets a level", [](const global_state<forgets>& s) { return s.nodes[2].l != unreached; })});
  ASSERT_EQ(r.verdict, explore_verdict::violated);
  EXPECT_FALSE(r.lasso_start.has_value());
  EXPECT_TRUE(x.replay(r.counterexample).quiescent());
  // Reductions are refused for liveness.
  EXPECT_THROW(explorer<level_assignment_program>(g, level_assignment_program(5, t), {.search = search_order::dfs, .reduction = explore_reduction::noop})
                   .run({explorer<level_assignment_program>::property::eventually("x", [](const auto&) { return true; })}),
               std::invalid_argument);
}

TEST(ExplorerLiveness, NoFairnessIsAssumedAndAnInfiniteRunIsALasso) {
  const auto g = path_graph(2);
  using X = explorer<bounce_or_timer>;
  const X x(g, {});
  const auto r = x.run({X::property::eventually("node 0 done", [](const global_state<bounce_or_timer>& s) { return s.nodes[0].done; })});
  ASSERT_EQ(r.verdict, explore_verdict::violated);
  ASSERT_TRUE(r.lasso_start.has_value());
  ASSERT_LT(*r.lasso_start, r.counterexample.size());
  // The cycle returns to the state it starts from, and nobody is done along it.
  const std::span<const X::action> path(r.counterexample);
  const auto stem_end = x.replay(path.first(*r.lasso_start));
  const auto loop_end = x.replay(path);
  EXPECT_TRUE(x.same_state(stem_end, loop_end));
  EXPECT_FALSE(loop_end.nodes[0].done);
  // The safety part of the same program holds ("done" is reachable): only the unfair run fails.
  EXPECT_EQ(x.run({X::property::sometimes("node 0 done", [](const global_state<bounce_or_timer>& s) { return s.nodes[0].done; })}).verdict, explore_verdict::holds);
}

// ---- The node's own neighbour list -----------------------------------------------------------------------

namespace {
/// Each node learns its degree from context::neighbours() and tells its neighbours; a node counts the
/// messages it receives. Under every driver each node's count must equal its degree.
struct degree_count {
  struct state {
    std::uint32_t degree = 0, heard = 0;
    friend bool operator==(const state&, const state&) = default;
    friend std::uint64_t hash_value(const state& s) { return hash_fields(s); }
  };
  struct message {
    friend bool operator==(const message&, const message&) = default;
    friend std::uint64_t hash_value(const message&) { return 3; }
  };
  state initial_state(node_id) const { return {}; }
  void on_start(state& s, context<message>& ctx) const {
    s.degree = std::uint32_t(ctx.neighbours().size());
    for (node_id u : ctx.neighbours()) ctx.send(u, {});
  }
  void on_message(state& s, node_id, const message&, context<message>&) const { ++s.heard; }
};
static_assert(check_node_program<degree_count>());  // no on_timer: it is optional
}  // namespace

TEST(ProgramContext, EveryDriverGivesANodeItsNeighboursAndOnTimerIsOptional) {
  const auto g = grid_graph(3, 2);
  null_observer obs;
  const degree_count p;
  round_driver<degree_count> rounds(g, p, obs);
  rounds.run(100);
  event_simulator<degree_count> sim(g, p, {delay_model::fixed(1), 0, 1}, obs);
  sim.run();
  const explorer<degree_count> x(g, degree_count{});
  const auto r = x.run({explorer<degree_count>::property::at_quiescence("heard = degree", [&](const global_state<degree_count>& s) {
    for (node_id v = 0; v < s.nodes.size(); ++v)
      if (s.nodes[v].heard != g.degree(v) || s.nodes[v].degree != g.degree(v)) return false;
    return true;
  })});
  EXPECT_EQ(r.verdict, explore_verdict::holds);
  for (node_id v = 0; v < g.num_nodes(); ++v) {
    EXPECT_EQ(rounds.states()[v].heard, g.degree(v));
    EXPECT_EQ(sim.states()[v].degree, g.degree(v));
    EXPECT_EQ(sim.states()[v].heard, g.degree(v));
  }
}

// ---- Issue #21: absorbed dead copies, per-destination bags, symmetry by canonical labelling -------------

namespace {
/// The 24-edge RGG of the SPIN table (wsan deploy --nodes 10 --width 100 --height 100 --rc 40 --connected
/// --targets 1 --ugvs 1 --seed 3): K7 on {0,1,2,3,4,6,7}, node 1 joined to the target 5, which has the
/// leaves 8 and 9.
graph spin_rgg() {
  const std::vector<std::pair<node_id, node_id>> e = {{0, 1}, {0, 2}, {0, 3}, {0, 4}, {0, 6}, {0, 7}, {1, 2}, {1, 3}, {1, 4}, {1, 5}, {1, 6}, {1, 7},
                                                      {2, 3}, {2, 4}, {2, 6}, {2, 7}, {3, 4}, {3, 6}, {3, 7}, {4, 6}, {4, 7}, {5, 8}, {5, 9}, {6, 7}};
  return graph::from_edges(10, e);
}

explore_result<level_assignment_program> explore_levels(const graph& g, std::vector<node_id> targets, explore_options o) {
  const level_assignment_program p(g.num_nodes(), targets);
  const explorer<level_assignment_program> x(g, p, o);
  return x.run({levels_match(g, targets)});
}

/// Node 0 pings its neighbours; a node answers every ping with a pong to node 0 without changing its state
/// (so a ping is never ignored), and node 0 counts pongs up to 3. Honest about the declarations: no message
/// that is ignored once becomes useful, and the handler never reads its sender.
struct ping_pong {
  struct state {
    std::uint8_t pongs = 0;
    friend bool operator==(const state&, const state&) = default;
    friend std::uint64_t hash_value(const state& s) { return hash_fields(s); }
  };
  struct message {
    bool pong = false;
    friend bool operator==(const message&, const message&) = default;
    friend std::uint64_t hash_value(const message& m) { return hash_fields(m); }
  };
  static constexpr bool ignored_messages_stay_ignored = true;
  static constexpr bool handler_ignores_sender = true;
  state initial_state(node_id) const { return {}; }
  void on_start(state&, context<message>& ctx) const {
    if (ctx.self() == 0) ctx.broadcast({false});
  }
  void on_message(state& s, node_id, const message& m, context<message>& ctx) const {
    if (!m.pong) ctx.send(0, {true});
    else if (s.pongs < 3) ++s.pongs;
  }
  void on_timer(state&, timer_id, context<message>&) const {}
};
}  // namespace

TEST(ExplorerAbsorb, ReproducesTheIndependentCountsOnTheSpinRgg) {
  // The counts of issue #21's table (independent explorers), every run holds with 10..25 broadcasts.
  const graph g = spin_rgg();
  struct row { const char* name; bool absorb, bags, symmetry; explore_reduction red; std::uint64_t states; };
  for (const row& c : {row{"absorbed + symmetry", true, false, true, explore_reduction::none, 8'622},
                       row{"absorbed, bags + symmetry", true, true, true, explore_reduction::none, 3'543}}) {
    explore_options o{.search = search_order::dfs, .reduction = c.red};
    o.absorb = c.absorb, o.merge_senders = c.bags, o.symmetry = c.symmetry;
    if (c.symmetry) o.labeller = nauty_labeller();
    const auto r = explore_levels(g, {5}, o);
    std::cout << c.name << ": " << to_string(r.verdict) << ", " << r.states << " states, " << r.transitions << " transitions, broadcasts "
              << r.min_messages.value_or(0) << ".." << r.max_messages.value_or(0) << ", " << r.seconds << " s\n";
    EXPECT_EQ(r.verdict, explore_verdict::holds) << c.name;
    EXPECT_EQ(r.states, c.states) << c.name;
    EXPECT_EQ(r.max_messages, 25u) << c.name;
    EXPECT_EQ(r.min_messages, 10u) << c.name;
  }
}

TEST(ExplorerAbsorbSlow, ReproducesTheIndependentCountsWithoutSymmetry) {
  explore_options o{.search = search_order::dfs};
  o.absorb = o.merge_senders = true;
  const auto bags = explore_levels(spin_rgg(), {5}, o);
  EXPECT_EQ(bags.states, 467'928u);  // the per-destination bag semantics, absorbed
  EXPECT_EQ(bags.max_messages, 25u);
  // K8, one target: the exact worst case 1 + 7*8/2 = 29, and the independent explorer's 4 194 150 states.
  const auto k8 = explore_levels(complete_graph(8), {0}, o);
  EXPECT_EQ(k8.verdict, explore_verdict::holds);
  EXPECT_EQ(k8.max_messages, 29u);
  EXPECT_EQ(k8.states, 4'194'150u);
}

TEST(ExplorerAbsorb, CanonicalLabellingVisitsOneStatePerOrbitBeyondTheBruteForceCap) {
  // On graphs the brute force handles, both symmetry keys give the same number of states (one per orbit);
  // beyond 9 nodes only canonical labelling runs.
  for (const graph& g : {complete_graph(5), cycle_graph(6), path_graph(7), grid_graph(3, 3)}) {
    explore_options brute{.search = search_order::dfs, .symmetry = true};
    brute.absorb = true;
    explore_options canon = brute;
    canon.labeller = nauty_labeller();
    const auto a = explore_levels(g, {0}, brute), b = explore_levels(g, {0}, canon);
    EXPECT_EQ(a.states, b.states) << graph_name(g);
    EXPECT_EQ(a.max_messages, b.max_messages);
    EXPECT_EQ(b.verdict, explore_verdict::holds);
  }
  // 12 nodes: the reflection of the 12-cycle that fixes the target halves the space, counts unchanged.
  explore_options plain{.search = search_order::dfs};
  plain.absorb = plain.merge_senders = true;
  explore_options canon = plain;
  canon.symmetry = true;
  canon.labeller = nauty_labeller();
  const auto ref = explore_levels(cycle_graph(12), {0}, plain), r = explore_levels(cycle_graph(12), {0}, canon);
  EXPECT_EQ(r.verdict, explore_verdict::holds);
  EXPECT_EQ(ref.verdict, explore_verdict::holds);
  EXPECT_EQ(r.max_messages, ref.max_messages);
  EXPECT_EQ(r.min_messages, ref.min_messages);
  EXPECT_LT(r.states, ref.states);
  EXPECT_GT(2 * r.states, ref.states);  // at least one state per orbit of size <= 2
  explore_options brute{.search = search_order::dfs, .symmetry = true};
  EXPECT_THROW(explore_levels(cycle_graph(12), {0}, brute), std::invalid_argument);
}

namespace {
/// Every node broadcasts once; a node remembers whether it heard anything. Node 0 is of its own class, so
/// on the path 0-1-2 the reflection is not a symmetry, yet "only node 0 heard" and "only node 2 heard"
/// are reflections of each other and both reachable.
struct heard_once {
  struct state {
    bool heard = false;
    friend bool operator==(const state&, const state&) = default;
    friend std::uint64_t hash_value(const state& s) { return hash_fields(s); }
  };
  struct message {
    friend bool operator==(const message&, const message&) = default;
    friend std::uint64_t hash_value(const message&) { return 1; }
  };
  static constexpr bool symmetric_under_automorphisms = true;
  static constexpr bool values_hold_no_node_ids = true;
  std::uint64_t node_class(node_id v) const { return v == 0; }
  state initial_state(node_id) const { return {}; }
  void on_start(state&, context<message>& ctx) const { ctx.broadcast({}); }
  void on_message(state& s, node_id, const message&, context<message>&) const { s.heard = true; }
  void on_timer(state&, timer_id, context<message>&) const {}
};
}  // namespace

TEST(ExplorerAbsorb, TheFingerprintCheckComparesCanonicalFormsAndCatchesAKeyThatForgetsClasses) {
  // check_fingerprints with canonical labelling: a hit is accepted only when a class-preserving
  // automorphism maps the stored state onto the new one. States of one orbit pass (the 5-cycle, whose
  // orbits have up to 10 states); the labeller that forgets node classes merges the two reflections on
  // the path, and the check names it.
  explore_options o{.search = search_order::dfs, .symmetry = true};
  o.check_fingerprints = true;
  o.labeller = nauty_labeller();
  const graph c5 = cycle_graph(5), p3 = path_graph(3);
  const auto ok = explorer<heard_once>(c5, heard_once{}, o).run({});
  EXPECT_EQ(ok.verdict, explore_verdict::holds);
  EXPECT_GT(ok.fingerprint_checks, 0u);
  EXPECT_NO_THROW((void)explorer<heard_once>(p3, heard_once{}, o).run({}));
  o.testing_labeller_without_classes = true;
  try {
    (void)explorer<heard_once>(p3, heard_once{}, o).run({});
    ADD_FAILURE() << "the check accepted two states that no class-preserving automorphism relates";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("fingerprint collision"), std::string::npos) << e.what();
  }
}

TEST(ExplorerAbsorb, ABrokenAbsorptionThatIgnoresEffectsIsCaught) {
  // A ping changes no state but sends a pong: absorbing it loses the pongs. The full search and the real
  // absorption agree; the broken one reaches another quiescent state and fewer messages.
  const graph g = complete_graph(4);
  const ping_pong p;
  explore_options full{.search = search_order::dfs};
  const auto ref = explorer<ping_pong>(g, p, full).run({});
  explore_options ab = full;
  ab.absorb = true;
  const auto good = explorer<ping_pong>(g, p, ab).run({});
  ab.testing_absorb_ignoring_effects = true;
  const auto bad = explorer<ping_pong>(g, p, ab).run({});
  EXPECT_EQ(fps(good), fps(ref));
  EXPECT_EQ(good.max_messages, ref.max_messages);
  EXPECT_EQ(good.min_messages, ref.min_messages);
  EXPECT_NE(fps(bad), fps(ref));
  EXPECT_NE(bad.max_messages, ref.max_messages);
  std::cout << "ping-pong on K4: " << ref.states << " states in full, " << good.states << " absorbed; the broken absorption ends with "
            << fps(bad).size() << " quiescent states instead of " << fps(ref).size() << "\n";
}

TEST(ExplorerAbsorb, AgreesWithTheFullSearchUnderFifoOnEveryGraphUpToFourNodes) {
  // The campaign compares under unordered links; FIFO links (a dead copy removed from the middle of a
  // link) get the same comparison here, on programs with names in their states, timers set and
  // cancelled, and messages that are not ignored, and on Algorithm 2.
  std::size_t cases = 0;
  for (std::size_t n = 2; n <= 4; ++n)
    for (const auto& g : connected_graphs(n)) {
      for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        random_program_spec spec;
        spec.seed = 900 + seed;
        spec.levels = 2 + unsigned(seed % 2);
        spec.kinds = 1 + unsigned(seed % 2);
        spec.timers = unsigned(seed % 3);
        using R = random_program<true, true, true>;
        const R p(spec);
        explore_options full{.semantics = network_semantics::fifo, .search = search_order::dfs, .max_states = 40'000};
        const auto ref = explorer<R>(g, p, full).run({});
        if (ref.verdict != explore_verdict::holds) continue;
        explore_options ab = full;
        ab.absorb = true;
        const auto got = explorer<R>(g, p, ab).run({});
        ++cases;
        EXPECT_EQ(got.verdict, explore_verdict::holds) << spec.describe() << " on " << graph_name(g);
        EXPECT_EQ(fps(got), fps(ref)) << spec.describe() << " on " << graph_name(g);
        EXPECT_EQ(got.max_messages, ref.max_messages) << spec.describe() << " on " << graph_name(g);
        EXPECT_EQ(got.min_messages, ref.min_messages) << spec.describe() << " on " << graph_name(g);
      }
      explore_options full{.semantics = network_semantics::fifo, .search = search_order::dfs};
      explore_options ab = full;
      ab.absorb = true;
      const auto ref = explore_levels(g, {0}, full), got = explore_levels(g, {0}, ab);
      EXPECT_EQ(got.verdict, explore_verdict::holds);
      EXPECT_EQ(got.max_messages, ref.max_messages);
      EXPECT_EQ(got.min_messages, ref.min_messages);
      EXPECT_LE(got.states, ref.states);
    }
  std::cout << cases << " random-program cases under fifo, absorbed against the full search\n";
  EXPECT_GT(cases, 50u);
  // The broken absorption is caught under fifo too.
  const ping_pong p;
  explore_options full{.semantics = network_semantics::fifo, .search = search_order::dfs};
  explore_options bad = full;
  bad.absorb = bad.testing_absorb_ignoring_effects = true;
  const graph k4 = complete_graph(4);
  EXPECT_NE(fps(explorer<ping_pong>(k4, p, bad).run({})), fps(explorer<ping_pong>(k4, p, full).run({})));
}

TEST(ExplorerAbsorb, RefusesWhatItCannotPreserve) {
  const graph g = complete_graph(3);
  const level_assignment_program p(3, std::vector<node_id>{0});
  using X = explorer<level_assignment_program>;
  auto opt = [](auto f) { explore_options o{.search = search_order::dfs}; o.absorb = true; f(o); return o; };
  EXPECT_THROW(X(g, p, opt([](auto& o) { o.max_duplicates = 1; })), std::invalid_argument);
  EXPECT_THROW(X(g, p, opt([](auto& o) { o.lossy = true; })), std::invalid_argument);
  EXPECT_THROW(X(g, p, opt([](auto& o) { o.timed = true; })), std::invalid_argument);
  EXPECT_THROW(X(g, p, opt([](auto& o) { o.reduction = explore_reduction::sleep; })), std::invalid_argument);
  // bags: fifo and dpor refused; a program that does not declare that it ignores its sender refused
  EXPECT_THROW(X(g, p, opt([](auto& o) { o.merge_senders = true; o.semantics = network_semantics::fifo; })), std::invalid_argument);
  EXPECT_THROW(X(g, p, opt([](auto& o) { o.merge_senders = true; o.reduction = explore_reduction::dpor; })), std::invalid_argument);
  using R = random_program<true, true, false>;
  random_program_spec spec;
  explore_options bags{.search = search_order::dfs};
  bags.merge_senders = true;
  EXPECT_THROW(explorer<R>(g, R(spec), bags), std::invalid_argument);
  // a property that reads in-flight copies
  const X x(g, p, opt([](auto&) {}));
  auto reads = X::property::always("no copy in flight to 2", [](const auto& s) { return std::none_of(s.msgs.begin(), s.msgs.end(), [](const auto& m) { return m.to == 2; }); });
  reads.reads_messages = true;
  EXPECT_THROW(x.run({reads}), std::invalid_argument);
  // canonical labelling needs a program without node names in its values
  using N = random_program<true, true, true>;
  explore_options canon{.search = search_order::dfs, .symmetry = true};
  canon.labeller = nauty_labeller();
  EXPECT_THROW(explorer<N>(g, N(spec), canon), std::invalid_argument);
}
