// Algorithm 6 (leader_election.hpp): both drivers, the explorer's timed mode on every connected labelled
// graph with up to 5 nodes (so every id order), the timing condition's edge, and mutants.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "wsan/core/deployment.hpp"
#include "wsan/multi/leader_election.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/run/event_sim.hpp"
#include "wsan/run/explorer.hpp"
#include "wsan/run/rounds.hpp"

using namespace wsan;

namespace {
std::vector<node_id> all_nodes(std::size_t n) {
  std::vector<node_id> c(n);
  for (node_id v = 0; v < n; ++v) c[v] = v;
  return c;
}

/// Every connected labelled graph on n nodes (each edge subset once): all graphs and all id orders.
std::vector<graph> connected_labelled_graphs(std::size_t n) {
  std::vector<std::pair<node_id, node_id>> pairs;
  for (node_id u = 0; u < n; ++u)
    for (node_id v = u + 1; v < n; ++v) pairs.emplace_back(u, v);
  std::vector<graph> out;
  for (std::uint64_t mask = 0; mask < (std::uint64_t{1} << pairs.size()); ++mask) {
    std::vector<std::pair<node_id, node_id>> e;
    for (std::size_t i = 0; i < pairs.size(); ++i)
      if (mask >> i & 1) e.push_back(pairs[i]);
    auto g = graph::from_edges(n, e);
    std::vector<std::uint32_t> comp;
    if (connected_components(g, comp) == 1) out.push_back(std::move(g));
  }
  return out;
}

using x_t = explorer<leader_election>;
x_t::property lemma_4_2(std::size_t n) {
  return x_t::property::at_quiescence("one leader, the highest id, known to all", [n](const global_state<leader_election>& s) {
    std::vector<node_id> leaders;
    for (const auto& st : s.nodes) leaders.push_back(st.leader);
    return unique_agreed_leader(leaders, all_nodes(n));
  });
}

struct sweep {
  std::size_t cases = 0, violated = 0, states = 0;
  std::string first;
  std::vector<std::vector<std::uint64_t>> quiescent;  ///< per case, its quiescent fingerprints
  std::vector<explore_verdict> verdicts;
};
sweep timed_sweep(std::size_t n, std::uint32_t delta, double hop_time, double max_skew = 0, int d_max_error = 0,
                  explore_reduction reduction = explore_reduction::none, node_id late = no_node) {
  sweep out;
  for (const auto& g : connected_labelled_graphs(n)) {
    election_options o;
    o.hop_time = hop_time;
    o.d_max = std::uint32_t(std::max(1, int(hop_diameter(g)) + d_max_error));
    o.initial_delay = 1;
    std::vector<double> skew(n, 0.0);
    skew[late == no_node ? n - 1 : late] = max_skew;  // by default the highest id detects the event last
    const leader_election p(std::vector<char>(n, 1), o, skew);
    const auto r = x_t(g, p, {.reduction = reduction, .max_states = 2'000'000, .timed = true, .delta = delta}).run({lemma_4_2(n)});
    ++out.cases;
    out.quiescent.push_back(r.quiescent_fingerprints);
    out.verdicts.push_back(r.verdict);
    out.states += r.states;
    EXPECT_NE(r.verdict, explore_verdict::bound);
    if (r.verdict == explore_verdict::violated && out.violated++ == 0) {
      for (const auto& [u, v] : g.edge_list()) out.first += std::to_string(u) + "-" + std::to_string(v) + " ";
      out.first += "(" + std::to_string(r.counterexample.size()) + " steps)";
    }
  }
  return out;
}
}  // namespace

TEST(Algorithm6, RoundsElectTheHighestIdOnAPath) {
  const auto g = path_graph(5);
  const leader_election p(std::vector<char>(5, 1), {.hop_time = 1, .d_max = 4, .initial_delay = 1});
  message_counter count(5);
  round_driver<leader_election, message_counter> d(g, p, count);
  ASSERT_TRUE(d.run(1000).quiescent);
  std::vector<node_id> leaders;
  for (const auto& s : d.states()) leaders.push_back(s.leader);
  EXPECT_TRUE(unique_agreed_leader(leaders, all_nodes(5)));
  EXPECT_EQ(leaders[0], 4u);
  EXPECT_GT(count.messages(), 5u);
}

TEST(Algorithm6, NonMembersTakeNoPartAndEachClusterElectsItsOwn) {
  // Two clusters {0,1,2} and {4,5} joined through non-member 3.
  const auto g = graph::from_edges(6, std::vector<std::pair<node_id, node_id>>{{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}});
  const leader_election p(std::vector<char>{1, 1, 1, 0, 1, 1}, {.hop_time = 1, .d_max = 2, .initial_delay = 1});
  message_counter count(6);
  round_driver<leader_election, message_counter> d(g, p, count);
  d.run(1000);
  std::vector<node_id> leaders;
  for (const auto& s : d.states()) leaders.push_back(s.leader);
  EXPECT_TRUE(unique_agreed_leader(leaders, std::vector<node_id>{0, 1, 2}));
  EXPECT_TRUE(unique_agreed_leader(leaders, std::vector<node_id>{4, 5}));
  EXPECT_EQ(leaders[3], no_node);
  EXPECT_EQ(count.sent[3], 0u);
}

TEST(Algorithm6, AsynchronousRunsOnRandomClustersElectOneLeader) {
  // Delays uniform(0.5, 1.5) and T_p + T_t = 1.5 (the longest delay): Lemma 4.2's premise.
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto pts = deploy_uniform_connected(30, 200, 200, 60, seed);
    const auto g = unit_disk_graph(pts, 60);
    const leader_election p(std::vector<char>(30, 1), {.hop_time = 1.5, .d_max = hop_diameter(g), .initial_delay = 1});
    null_observer obs;
    event_simulator<leader_election, null_observer> d(g, p, {.delay = delay_model::uniform(0.5, 1.5), .loss = 0, .seed = seed}, obs);
    ASSERT_TRUE(d.run().quiescent);
    std::vector<node_id> leaders;
    for (const auto& s : d.states()) leaders.push_back(s.leader);
    EXPECT_TRUE(unique_agreed_leader(leaders, all_nodes(30))) << "seed " << seed;
  }
}

// Lemma 4.2 in the explorer's timed mode: every connected labelled graph (so every graph and every id
// order) with 2..4 nodes, each copy delivered 1..Δ ticks after its send, every ordering of the events of
// a tick explored. The premise must be strict: a hop that can take exactly T_p + T_t ties with the
// decisive alarm, and the tie elects two leaders (proofs/leader_election.md).
TEST(Algorithm6Explorer, OneLeaderOnEveryLabelledGraphUpToFourNodesIffHopsAreShorterThanHopTime) {
  for (std::size_t n = 2; n <= 4; ++n)
    for (auto [delta, hop] : {std::pair<std::uint32_t, double>{1, 2.0}, {2, 3.0}, {1, 1.0}, {2, 2.0}}) {
      if (hop <= delta && n == 4) continue;  // the tie shows at 2 and 3 nodes already (n = 4: 1.5·10⁶ states)
      const auto s = timed_sweep(n, delta, hop);
      std::cout << "[ explorer ] n=" << n << " delta=" << delta << " hop_time=" << hop << ": " << s.cases << " labelled graphs, " << s.states
                << " states, " << s.violated << " violated " << s.first << "\n";
      if (hop > delta) EXPECT_EQ(s.violated, 0u) << s.first;
      else EXPECT_GT(s.violated, 0u) << "n=" << n << ": the tie is not found";
    }
}

TEST(Algorithm6Explorer, AnUnderestimatedDiameterIsCaught) {
  const auto s = timed_sweep(4, 1, 2.0, 0, -1);
  std::cout << "[ explorer ] d_max = diameter - 1: " << s.violated << " of " << s.cases << " violated, e.g. " << s.first << "\n";
  EXPECT_GT(s.violated, 0u);
}

TEST(Algorithm6Explorer, TheHighestIdMayDetectTheEventAtMostHopTimeMinusDeltaLate) {
  // The seed: "a simple delay in processing the initial passing of messages can accommodate" detection
  // skew. It cannot: every member delays by the same amount from its *own* detection. The tolerated skew
  // of the highest id is below T_p + T_t − Δ, whatever the initial delay.
  for (auto [delta, hop] : {std::pair<std::uint32_t, double>{1, 2.0}, {1, 3.0}}) {
    for (double skew = 0; skew <= hop; skew += 1) {
      std::size_t violated = 0, cases = 0;
      for (std::size_t n = 2; n <= 4; ++n) {
        const auto s = timed_sweep(n, delta, hop, skew);
        violated += s.violated, cases += s.cases;
      }
      std::cout << "[ explorer ] delta=" << delta << " hop_time=" << hop << " skew=" << skew << ": " << violated << " of " << cases << " violated\n";
      if (skew < hop - delta) EXPECT_EQ(violated, 0u);
      else EXPECT_GT(violated, 0u);
    }
  }
}

// A late member that is not the highest id: its own start only delays its alarms, and the highest id's
// pass reaches it before its decisive alarm; the explorer finds no bound on such a skew in this range.
TEST(Algorithm6Explorer, ALateMemberOtherThanTheHighestIdIsTolerated) {
  for (node_id late : {0u, 1u, 2u})
    for (double skew : {1.0, 2.0, 4.0, 8.0, 16.0}) {
      const auto s = timed_sweep(4, 1, 2.0, skew, 0, explore_reduction::tick_order, late);
      std::cout << "[ explorer ] n=4 delta=1 hop_time=2, node " << late << " late by " << skew << ": " << s.violated << " of " << s.cases << " violated\n";
      EXPECT_EQ(s.violated, 0u) << s.first;
    }
}

// The tick-order reduction keeps every verdict and every reachable quiescent state, on every labelled
// graph up to 4 nodes, with and without the timing premise, skew and an underestimated diameter (the
// verdicts differ between these settings, so a reduction that lost runs would show here).
TEST(Algorithm6Explorer, TickOrderReductionKeepsVerdictsAndQuiescentStates) {
  struct setting { std::size_t n; std::uint32_t delta; double hop, skew; int d_err; };
  for (const setting c : {setting{3, 1, 2.0, 0, 0}, setting{4, 1, 2.0, 0, 0}, setting{4, 1, 1.0, 0, 0}, setting{4, 2, 3.0, 0, 0},
                          setting{3, 2, 2.0, 0, 0}, setting{4, 1, 3.0, 1, 0}, setting{4, 1, 2.0, 1, 0}, setting{4, 1, 2.0, 0, -1}}) {
    const auto full = timed_sweep(c.n, c.delta, c.hop, c.skew, c.d_err);
    const auto red = timed_sweep(c.n, c.delta, c.hop, c.skew, c.d_err, explore_reduction::tick_order);
    std::cout << "[ explorer ] n=" << c.n << " delta=" << c.delta << " hop_time=" << c.hop << " skew=" << c.skew << " d_max_error=" << c.d_err
              << ": " << full.states << " states without, " << red.states << " with tick-order (" << full.violated << " violated)\n";
    EXPECT_EQ(full.verdicts, red.verdicts);
    EXPECT_EQ(full.quiescent, red.quiescent);
    EXPECT_LE(red.states, full.states);
  }
}

TEST(Algorithm6Explorer, TickOrderRefusesWhatItDoesNotPreserve) {
  const auto g = path_graph(3);
  const leader_election p(std::vector<char>(3, 1), {.hop_time = 2, .d_max = 2, .initial_delay = 1});
  EXPECT_THROW(x_t(g, p, {.reduction = explore_reduction::tick_order}), std::invalid_argument);  // untimed
  const x_t x(g, p, {.reduction = explore_reduction::tick_order, .timed = true});
  const auto global = x_t::property::always("at most one leader", [](const global_state<leader_election>& s) {
    std::size_t self_leaders = 0;
    for (node_id v = 0; v < s.nodes.size(); ++v) self_leaders += s.nodes[v].leader == v;
    return self_leaders <= 1;
  });
  EXPECT_THROW(x.run({global}), std::invalid_argument);
  EXPECT_THROW(x.run({x_t::property::sometimes("a leader", [](const auto&) { return true; })}), std::invalid_argument);
  auto local = x_t::property::always("leader ids are nodes", [](const global_state<leader_election>& s) {
    return std::all_of(s.nodes.begin(), s.nodes.end(), [&](const auto& st) { return st.leader == no_node || st.leader < s.nodes.size(); });
  });
  local.node_local = true;
  EXPECT_EQ(x.run({local, lemma_4_2(3)}).verdict, explore_verdict::holds);
}

// 728 labelled graphs on 5 nodes, 10 497 725 states without reduction (about a minute), none violated
// (Δ = 1, hop_time = 2); with tick-order the same verdicts in a fraction of the states.
TEST(Algorithm6Explorer, EveryLabelledGraphOnFiveNodes) {
  const auto s = timed_sweep(5, 1, 2.0, 0, 0, explore_reduction::tick_order);
  std::cout << "[ explorer ] n=5 (tick-order): " << s.cases << " labelled graphs, " << s.states << " states, " << s.violated << " violated\n";
  EXPECT_EQ(s.cases, 728u);
  EXPECT_EQ(s.violated, 0u) << s.first;
  const auto tie = timed_sweep(5, 1, 1.0, 0, 0, explore_reduction::tick_order);  // a hop as long as T_p + T_t
  std::cout << "[ explorer ] n=5 hop_time=delta (tick-order): " << tie.violated << " of " << tie.cases << " violated, e.g. " << tie.first << "\n";
  EXPECT_GT(tie.violated, 0u);
}

// 26 704 labelled graphs on 6 nodes (every connected graph with every id order), Δ = 1, hop_time = 2,
// tick-order reduction: 3 615 706 states, a few seconds.
TEST(Algorithm6Explorer, EveryLabelledGraphOnSixNodes) {
  const auto s = timed_sweep(6, 1, 2.0, 0, 0, explore_reduction::tick_order);
  std::cout << "[ explorer ] n=6 (tick-order): " << s.cases << " labelled graphs, " << s.states << " states, " << s.violated << " violated\n";
  EXPECT_EQ(s.cases, 26704u);
  EXPECT_EQ(s.violated, 0u) << s.first;
}
