// The decentralized hole detector (holes/decentralized.hpp) against the centralized one (holes.hpp): the same
// β₀ and β₁, cycles that form a basis of H₁ of the whole network, and nodes that agree, under synchronous
// rounds, the event simulator and every interleaving of every small connected graph; each broken variant
// (twins leaving together, edge collapses without the blocking rule) is caught.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "support/hole_worlds.hpp"
#include "support/small_graphs.hpp"
#include "wsan/core/deployment.hpp"
#include "wsan/core/random.hpp"
#include "wsan/holes/decentralized.hpp"
#include "wsan/run/event_sim.hpp"
#include "wsan/run/explorer.hpp"
#include "wsan/run/rounds.hpp"

using namespace wsan;
using mutation = detail::hole_detection_mutation;

namespace {

/// Why the summary of the nodes' states is not the centralized answer ("" when it is).
std::string disagreement(const graph& g, std::span<const char> dead, const decentralized_hole_summary& s) {
  const auto c = detect_holes(g, dead);
  if (!s.complete) return "a node did not finish";
  if (!s.agreed) return "the nodes disagree on their cycles";
  if (s.components != c.components) return "β₀ " + std::to_string(s.components) + " != " + std::to_string(c.components);
  if (s.beta1 != c.beta1) return "β₁ " + std::to_string(s.beta1) + " != " + std::to_string(c.beta1);
  if (!is_homology_basis(g, dead, s.cycles)) return "the cycles are not a basis of H₁";
  return "";
}

decentralized_hole_summary under_rounds(const graph& g, std::span<const char> dead, decentralized_hole_options o, message_counter* mc = nullptr) {
  const hole_detection_program p(g, dead, o);
  message_counter local(g.num_nodes());
  round_driver<hole_detection_program, message_counter> r(g, p, mc ? *mc : local);
  r.set_dead(dead);
  EXPECT_TRUE(r.run(1'000'000).quiescent);
  return summarize(r.states(), dead);
}

std::vector<char> some_dead(std::size_t n, std::uint64_t seed) {
  rng r(seed);
  std::vector<char> dead(n, 0);
  for (auto& d : dead) d = r.below(12) == 0;
  return dead;
}

}  // namespace

TEST(DecentralizedHoles, AgreesWithTheCentralizedDetectorUnderRoundsAndTheSimulator) {
  std::size_t with_holes = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const world w = test::carved(400, 300, 300, 30, {{100, 100}, {200, 210}}, 35, seed);
    const auto dead = seed % 3 == 0 ? some_dead(w.num_nodes(), seed) : std::vector<char>(w.num_nodes(), 0);
    message_counter mc(w.num_nodes());
    const auto s = under_rounds(w.comm, dead, {}, &mc);
    EXPECT_EQ(disagreement(w.comm, dead, s), "") << "rounds, seed " << seed;
    with_holes += s.beta1 > 0;
    // The simulator (random delays, skewed starts): the same answer, node for node.
    const hole_detection_program p(w.comm, dead);
    message_counter ma(w.num_nodes());
    event_simulator<hole_detection_program, message_counter> a(w.comm, p, {.delay = delay_model::exponential(1), .loss = 0, .seed = seed}, ma);
    a.set_dead(dead);
    rng skew(seed + 100);
    for (node_id v = 0; v < w.num_nodes(); ++v) a.set_start_time(v, skew.uniform(0, 3));
    ASSERT_TRUE(a.run().quiescent);
    const auto sa = summarize(a.states(), dead);
    EXPECT_EQ(disagreement(w.comm, dead, sa), "") << "simulator, seed " << seed;
    EXPECT_EQ(sa.cycles, s.cycles) << "seed " << seed;
    // Unicasts: at least one echo up and exactly one result down per core node but the leaders; how many
    // waves (broadcasts beyond one per round) and echoes of waves later extinguished depends on the order.
    EXPECT_GE(mc.unicasts, 2 * (s.core_nodes - s.components)) << "seed " << seed;
    EXPECT_GE(ma.unicasts, 2 * (s.core_nodes - s.components)) << "seed " << seed;
    std::size_t alive = 0;
    for (node_id v = 0; v < w.num_nodes(); ++v) alive += !dead[v];
    const hole_detection_program pr(w.comm, dead);
    EXPECT_GE(mc.broadcasts, alive * pr.rounds() + s.components) << "seed " << seed;
    EXPECT_GE(ma.broadcasts, alive * pr.rounds() + s.components) << "seed " << seed;
    if (seed == 1)
      std::printf("[ holes ] decentralized, seed 1: %zu nodes, β₁ = %zu, core %zu nodes, %.1f broadcasts per node\n", w.num_nodes(), s.beta1,
                  s.core_nodes, double(mc.broadcasts) / double(w.num_nodes()));
  }
  EXPECT_GE(with_holes, 10u);
}

TEST(DecentralizedHoles, EveryReductionSettingGivesABasis) {
  // No reduction (the whole network gathered), vertex collapses only, and few or many step pairs.
  const world w = test::grid_without_central_block();
  for (const decentralized_hole_options o : {decentralized_hole_options{.collapse_pairs = 0}, decentralized_hole_options{.edge_collapse = false},
                                             decentralized_hole_options{.collapse_pairs = 1}, decentralized_hole_options{.collapse_pairs = 30},
                                             decentralized_hole_options{.tighten = false}}) {
    const auto s = under_rounds(w.comm, {}, o);
    EXPECT_EQ(disagreement(w.comm, {}, s), "") << "pairs " << o.collapse_pairs << " edges " << o.edge_collapse << " tighten " << o.tighten;
    EXPECT_EQ(s.beta1, 1u);
  }
  // Vertex collapses never lengthen a shortest cycle: the grid's hole is the centralized 12-cycle. Edge
  // collapses remove short cuts the triangle rule cannot always restore (15 nodes here; proof file, limits).
  const std::size_t tight = detect_holes(w.comm).cycles.at(0).size();
  const auto vertex = under_rounds(w.comm, {}, {.edge_collapse = false});
  ASSERT_EQ(vertex.cycles.size(), 1u);
  EXPECT_EQ(vertex.cycles[0].size(), tight);
  const auto both = under_rounds(w.comm, {}, {});
  ASSERT_EQ(both.cycles.size(), 1u);
  EXPECT_LE(both.cycles[0].size(), 2 * tight);
  std::printf("[ holes ] grid hole: %zu nodes centralized and vertex-only, %zu with edge collapses\n", tight, both.cycles[0].size());
}

TEST(DecentralizedHoles, TheReductionShrinksTheGatheredCore) {
  const world w = test::carved(600, 400, 300, 30, {{130, 150}, {270, 150}}, 40, 5);
  const auto vertex = under_rounds(w.comm, {}, {.edge_collapse = false});
  const auto both = under_rounds(w.comm, {}, {});
  std::printf("[ holes ] core nodes of %zu: %zu with vertex collapses, %zu with vertex + edge collapses\n", w.num_nodes(), vertex.core_nodes,
              both.core_nodes);
  EXPECT_LT(vertex.core_nodes, w.num_nodes());
  EXPECT_LT(3 * both.core_nodes, 2 * vertex.core_nodes);
  EXPECT_EQ(both.beta1, vertex.beta1);
}

TEST(DecentralizedHoles, BrokenVariantsAreCaught) {
  // Twins (N[u] = N[v]) leaving together: already K2 loses its component.
  {
    const graph k2 = path_graph(2);
    const auto s = under_rounds(k2, {}, {.mutation = mutation::twins_both_leave});
    EXPECT_NE(disagreement(k2, {}, s), "");
  }
  // Edge collapses without (all of) the blocking rule: parallel collapses that together open holes or cut
  // the network, on random unit-disk graphs.
  for (const mutation m : {mutation::no_blocking, mutation::no_common_blocking}) {
    std::size_t caught = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      rng r(seed);
      const std::size_t n = 7 + r.below(60);
      const double rc = 15 + double(r.below(30));
      const graph g = unit_disk_graph(deploy_uniform(n, 100, 100, seed), rc);
      caught += disagreement(g, {}, under_rounds(g, {}, {.collapse_pairs = 4, .mutation = m})) != "";
      EXPECT_EQ(disagreement(g, {}, under_rounds(g, {}, {.collapse_pairs = 4})), "") << "seed " << seed;
    }
    EXPECT_GE(caught, 5u) << "mutation " << int(m);
  }
  // The gathering's echo sent one core neighbour short: a subtree is left out of the leader's component.
  {
    std::size_t caught = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const graph g = unit_disk_graph(deploy_uniform(40, 100, 100, seed), 25);
      caught += disagreement(g, {}, under_rounds(g, {}, {.collapse_pairs = 2, .mutation = mutation::early_echo})) != "";
    }
    EXPECT_GE(caught, 15u);
  }
}

TEST(DecentralizedHolesExplorer, EveryInterleavingOnEveryConnectedGraphUpToFourNodes) {
  // Every connected graph on 1..4 nodes (10), one step pair of reduction: in every interleaving the run
  // terminates, every node finishes, and the nodes agree on a basis of H₁ with the centralized β₀, β₁.
  // (The 21 graphs on 5 nodes take minutes each at the largest: proofs/decentralized_holes.md.)
  // Dead copies are absorbed (the program declares ignored_messages_stay_ignored; proofs/explorer.md);
  // on the graphs of up to 3 nodes the unreduced search is run too and must reach the same outcomes.
  using X = explorer<hole_detection_program>;
  std::size_t graphs = 0, states = 0, with_holes = 0, largest = 0;
  std::vector<graph> cases;
  for (std::size_t n = 1; n <= 4; ++n)
    for (graph& g : wsan::testing::connected_graphs(n)) cases.push_back(std::move(g));
  for (const graph& g : cases) {
    {
      const std::size_t n = g.num_nodes();
      const hole_detection_program p(g, {}, {.collapse_pairs = 1});
      const auto prop = X::property::at_quiescence("agrees with the centralized detector", [&](const global_state<hole_detection_program>& s) {
        return disagreement(g, {}, summarize(s.nodes)) == "";
      });
      const auto x = X(g, p, {.search = search_order::dfs, .max_states = 20'000'000, .absorb = true}).run({prop});
      EXPECT_EQ(x.verdict, explore_verdict::holds) << "n=" << n << " edges=" << g.num_edges();
      EXPECT_TRUE(x.termination_checked);
      if (n <= 3) {
        const auto full = X(g, p, {.search = search_order::dfs}).run({prop});
        EXPECT_EQ(full.verdict, explore_verdict::holds);
        EXPECT_EQ(full.quiescent_fingerprints, x.quiescent_fingerprints) << "n=" << n << " edges=" << g.num_edges();
      }
      ++graphs, states += x.states, with_holes += detect_holes(g).beta1 > 0, largest = std::max<std::size_t>(largest, x.states);
    }
  }
  std::printf("[ explorer ] decentralized holes: %zu graphs (%zu with a hole), %zu states (largest %zu), all hold\n", graphs, with_holes, states, largest);
  EXPECT_EQ(graphs, 10u);
  EXPECT_EQ(with_holes, 1u);  // C4
  // The broken variant is caught by the same property, with a counterexample to replay.
  const graph k2 = path_graph(2);
  const hole_detection_program bad(k2, {}, {.collapse_pairs = 1, .mutation = mutation::twins_both_leave});
  const auto prop = X::property::at_quiescence("agrees", [&](const global_state<hole_detection_program>& s) { return disagreement(k2, {}, summarize(s.nodes)) == ""; });
  const auto x = X(k2, bad, {.search = search_order::dfs, .absorb = true}).run({prop});
  EXPECT_EQ(x.verdict, explore_verdict::violated);
  EXPECT_FALSE(x.counterexample.empty());
  // So is the gathering's broken echo, on the path of 3 nodes (the middle node echoes before hearing the end).
  const graph p3 = path_graph(3);
  const hole_detection_program early(p3, {}, {.collapse_pairs = 0, .mutation = mutation::early_echo});
  const auto prop3 = X::property::at_quiescence("agrees", [&](const global_state<hole_detection_program>& s) { return disagreement(p3, {}, summarize(s.nodes)) == ""; });
  const auto y = X(p3, early, {.search = search_order::dfs, .absorb = true}).run({prop3});
  EXPECT_EQ(y.verdict, explore_verdict::violated);
  EXPECT_FALSE(y.counterexample.empty());
}

// Every connected graph on 5 nodes (21): minutes per graph at the largest, so not in the suite. Run with
// build/tests/wsan_unit_tests --gtest_also_run_disabled_tests --gtest_filter='*EveryConnectedGraphOnFiveNodes'
// (results in proofs/decentralized_holes.md). A graph whose search hits the bound is reported, not failed.
TEST(DecentralizedHolesExplorer, DISABLED_EveryConnectedGraphOnFiveNodes) {
  using X = explorer<hole_detection_program>;
  for (const graph& g : wsan::testing::connected_graphs(5)) {
    const hole_detection_program p(g, {}, {.collapse_pairs = 1});
    const auto prop = X::property::at_quiescence("agrees with the centralized detector", [&](const global_state<hole_detection_program>& s) {
      return disagreement(g, {}, summarize(s.nodes)) == "";
    });
    const auto x = X(g, p, {.search = search_order::dfs, .max_states = 40'000'000, .absorb = true}).run({prop});
    std::printf("[ explorer ] 5 nodes, %zu edges: %s, %llu states\n", g.num_edges(), to_string(x.verdict), (unsigned long long)x.states);
    EXPECT_NE(x.verdict, explore_verdict::violated) << g.num_edges() << " edges";
  }
}
