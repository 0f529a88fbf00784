// Tests of the explorer at scale (issue #21): the parallel breadth-first search (explore_options::threads,
// wsan/run/tbb_executor.hpp) against the sequential one, and symmetry keys from the labeller's enumerated
// group (explore_options::enumerate_group_up_to) against labelling every state and against the brute force.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <numeric>
#include <random>
#include <set>
#include <string>

#include "examples/echo/echo.hpp"
#include "support/explorer_props.hpp"
#include "support/random_program.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/run/explorer.hpp"
#include "wsan/run/nauty_labeller.hpp"
#include "wsan/run/tbb_executor.hpp"
#include "wsan/core/value_hash.hpp"

using namespace wsan;
using wsan::testing::decides_after_everyone;
using wsan::testing::graph_name;
using wsan::testing::levels_match;
using wsan::testing::random_program;
using wsan::testing::random_program_spec;

namespace {

level_assignment_program prog(std::size_t n, const std::vector<node_id>& targets) { return level_assignment_program(n, targets); }
using E_echo = echo::echo_wave<true>;

template <class P>
std::string path_text(const std::vector<explore_action<typename P::message>>& path) {
  std::string t;
  for (const auto& a : path) t += std::to_string(int(a.what)) + ":" + std::to_string(a.from) + ">" + std::to_string(a.to) + " ";
  return t;
}

/// Everything a breadth-first run reports, as one comparable text.
template <class P>
std::string summary(const explore_result<P>& r) {
  std::string t = std::string(to_string(r.verdict)) + " states=" + std::to_string(r.states) + " transitions=" + std::to_string(r.transitions) +
                  " depth=" + std::to_string(r.max_depth) + " quiescent=" + std::to_string(r.quiescent_states) + " violated=" + r.violated +
                  " bound=" + r.bound_reason + " cex=" + path_text<P>(r.counterexample);
  for (const auto& fp : r.quiescent_fingerprints) t += " q" + std::to_string(fp);
  for (const auto& [name, path] : r.witnesses) t += " witness " + name + ": " + path_text<P>(path);
  return t;
}

template <class P>
explore_result<P> bfs(const graph& g, const P& p, const std::vector<explore_property<P>>& props, unsigned threads, explore_options o = {}) {
  o.search = search_order::bfs;
  o.threads = threads;
  if (threads > 1) o.executor = tbb_executor(threads);
  return explorer<P>(g, p, o).run(props);
}

}  // namespace

TEST(ExplorerParallel, EqualsTheSequentialSearchOnAlgorithmTwo) {
  // Unabsorbed on K4 and the 6-cycle, absorbed on the 3x3 grid.
  const graph k4 = complete_graph(4), c6 = cycle_graph(6), grid = grid_graph(3, 3);
  for (const auto& [g, absorb] : {std::pair{&k4, false}, std::pair{&c6, false}, std::pair{&grid, true}}) {
    const level_assignment_program p = prog(g->num_nodes(), {0});
    explore_options o;
    o.absorb = absorb;
    const auto one = bfs(*g, p, {levels_match(*g, {0})}, 1, o), two = bfs(*g, p, {levels_match(*g, {0})}, 2, o);
    EXPECT_EQ(one.verdict, explore_verdict::holds) << graph_name(*g);
    EXPECT_EQ(summary(two), summary(one)) << graph_name(*g) << ", absorb " << absorb;
    std::cout << graph_name(*g) << (absorb ? ", absorbed: " : ": ") << one.states << " states, equal on 2 threads\n";
  }
}

TEST(ExplorerParallel, GivesTheSameShortestCounterexampleAndCatchesAMergeOutOfOrder) {
  // The buggy echo on the 3x3 grid: many violating states at the shortest depth, so a merge in another
  // order than the sequential one reports another counterexample (the broken variant).
  const graph g = grid_graph(3, 3);
  using E = echo::echo_wave<true>;
  const E p(g, 0);
  const auto one = bfs(g, p, {decides_after_everyone<true>()}, 1), two = bfs(g, p, {decides_after_everyone<true>()}, 2);
  ASSERT_EQ(one.verdict, explore_verdict::violated);
  EXPECT_EQ(summary(two), summary(one));
  explore_options broken;
  broken.testing_parallel_merge_reversed = true;
  explore_result<E> bad;
  try {
    bad = bfs(g, p, {decides_after_everyone<true>()}, 2, broken);
  } catch (const std::logic_error& e) {
    // under WSAN_EXPLORE_CHECK_FINGERPRINTS=1 (a CI stage) the check meets a hit before its state's first
    // discovery and says so: caught there already
    EXPECT_TRUE(std::getenv("WSAN_EXPLORE_CHECK_FINGERPRINTS")) << e.what();
    std::cout << "the reversed merge, caught by the fingerprint check: " << e.what() << "\n";
    return;
  }
  EXPECT_EQ(bad.verdict, explore_verdict::violated);
  EXPECT_EQ(bad.counterexample.size(), one.counterexample.size());  // still shortest (levels are kept)
  EXPECT_NE(summary(bad), summary(one)) << "the reversed merge was not told apart";
  std::cout << "buggy echo on the 3x3 grid: counterexample of " << one.counterexample.size() << " steps after " << one.states
            << " states, equal on 2 threads; the reversed merge reports another one after " << bad.states << " states\n";
}

namespace {
/// An executor that runs a call's tasks on the calling thread, last task first, naming the workers in
/// turn: the interleaving in which later tags reach the table first, deterministic.
explore_executor reversed_executor(unsigned threads) {
  return [threads](std::size_t tasks, const std::function<void(std::size_t, unsigned)>& task) {
    for (std::size_t k = tasks; k-- > 0;) task(k, unsigned(k % threads));
  };
}
/// An executor that runs a call's tasks on the calling thread in a shuffled order, naming a worker drawn
/// at random for each task (seeded: the seed is printed by the tests that use it). The explorer may rely
/// neither on the order of tasks nor on which worker runs which: an owner of the table's stripes is a
/// task, not a worker, and a worker's explorer copy and outboxes must be whichever worker it is. (The
/// reversed executor names worker k mod T for task k, so it cannot tell an owner taken from the worker
/// index apart from one taken from the task index: this one does.)
explore_executor shuffled_executor(unsigned threads, std::uint64_t seed) {
  auto rng = std::make_shared<std::mt19937_64>(seed);
  return [threads, rng](std::size_t tasks, const std::function<void(std::size_t, unsigned)>& task) {
    std::vector<std::size_t> order(tasks);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::shuffle(order.begin(), order.end(), *rng);
    for (std::size_t k : order) task(k, unsigned((*rng)() % threads));
  };
}
}  // namespace

TEST(ExplorerParallel, AnyTaskOrderGivesTheSequentialResultAndSettlingByArrivalIsCaught) {
  // The executor may run a block's tasks in any order. Run last-first, a successor with a larger tag
  // reaches its owner before a sibling's smaller one: the owner must settle the key by its least tag.
  // Settled by arrival (the broken variant), both are kept, and the count shows it; by the least tag, the
  // result is one thread's, exactly.
  const graph g = complete_graph(6), grid = grid_graph(3, 3);
  for (const auto& [gr, absorb] : {std::pair{&g, true}, std::pair{&grid, true}}) {
    const level_assignment_program p = prog(gr->num_nodes(), {0});
    explore_options o;
    o.absorb = absorb;
    const auto one = bfs(*gr, p, {levels_match(*gr, {0})}, 1, o);
    ASSERT_EQ(one.verdict, explore_verdict::holds);
    explore_options rev = o;
    rev.search = search_order::bfs;
    rev.threads = 2;
    rev.executor = reversed_executor(2);
    const auto two = explorer<level_assignment_program>(*gr, p, rev).run({levels_match(*gr, {0})});
    EXPECT_EQ(summary(two), summary(one)) << graph_name(*gr);
    rev.testing_parallel_skip_recheck = true;
    const auto bad = explorer<level_assignment_program>(*gr, p, rev).run({levels_match(*gr, {0})});
    EXPECT_GT(bad.states, one.states) << graph_name(*gr) << ": the owners settling keys by arrival were not told apart";
    std::cout << graph_name(*gr) << ", absorbed: " << one.states << " states on one thread and with the tasks reversed; settled by arrival "
              << bad.states << "\n";
  }
  // and the buggy echo's shortest counterexample, tasks reversed
  const E_echo p(grid, 0);
  const auto one = bfs(grid, p, {decides_after_everyone<true>()}, 1);
  explore_options rev;
  rev.search = search_order::bfs;
  rev.threads = 3;
  rev.executor = reversed_executor(3);
  EXPECT_EQ(summary(explorer<E_echo>(grid, p, rev).run({decides_after_everyone<true>()})), summary(one));
}

TEST(ExplorerParallel, EqualsTheSequentialSearchOnRandomPrograms) {
  // Random programs (timers, replies, names in states) with an always and a sometimes property that read
  // node states through their hashes, so violations and witnesses fall at many depths.
  using R = random_program<false, false, true>;
  std::size_t cases = 0, violated = 0, caught_broken = 0;
  for (const graph& g : {path_graph(3), cycle_graph(4), complete_graph(4), star_graph(5)})
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      random_program_spec spec;
      spec.seed = 4200 + seed;
      spec.timers = unsigned(seed % 3);
      const R p(spec);
      const std::uint64_t m = 3 + seed % 5;
      const std::vector<explore_property<R>> props = {
          explore_property<R>::always("hash of node 0 not 0 mod m", [m](const global_state<R>& s) { return hash_value(s.nodes[0]) % (3 * m) != 0; }),
          explore_property<R>::sometimes("hash of the last node 1 mod m", [m](const global_state<R>& s) { return hash_value(s.nodes.back()) % m == 1; })};
      explore_options o;
      o.max_states = 30'000;
      const auto one = bfs(g, p, props, 1, o), two = bfs(g, p, props, 2, o);
      EXPECT_EQ(summary(two), summary(one)) << graph_name(g) << " " << spec.describe();
      // and in the worst task order, deterministically (later tags reach the table first)
      explore_options rev = o;
      rev.search = search_order::bfs;
      rev.threads = 3;
      rev.executor = reversed_executor(3);
      EXPECT_EQ(summary(explorer<R>(g, p, rev).run(props)), summary(one)) << graph_name(g) << " " << spec.describe() << ", tasks reversed";
      // and in a shuffled task order with workers named at random
      explore_options shuffled = rev;
      shuffled.executor = shuffled_executor(3, 977 + seed);
      EXPECT_EQ(summary(explorer<R>(g, p, shuffled).run(props)), summary(one)) << graph_name(g) << " " << spec.describe() << ", tasks shuffled, seed " << 977 + seed;
      rev.testing_parallel_skip_recheck = true;
      caught_broken += summary(explorer<R>(g, p, rev).run(props)) != summary(one);
      ++cases;
      violated += one.verdict == explore_verdict::violated;
    }
  std::cout << cases << " random-program cases on 2 threads, with the tasks reversed and shuffled (seeds 978..989) equal to 1 (" << violated << " violated); settled by arrival, it differs in "
            << caught_broken << "\n";
  EXPECT_GT(caught_broken, 0u) << "owners settling keys by arrival were never told apart on random programs";
  EXPECT_GT(violated, 0u);
  EXPECT_LT(violated, cases);
}

TEST(ExplorerParallel, StopsAtTheSameStateBudgetAndWithSymmetry) {
  const graph g = complete_graph(5);
  const level_assignment_program p = prog(5, {0});
  explore_options o;
  o.max_states = 777;
  const auto one = bfs(g, p, {}, 1, o), two = bfs(g, p, {}, 2, o);
  EXPECT_EQ(one.verdict, explore_verdict::bound);
  EXPECT_EQ(summary(two), summary(one));
  explore_options sym;
  sym.symmetry = true;
  sym.labeller = nauty_labeller();
  sym.absorb = sym.merge_senders = true;
  for (std::uint32_t enumerate : {0u, 64u}) {  // labelling every state (nauty under its lock) and the enumerated group
    sym.enumerate_group_up_to = enumerate;
    const auto a = bfs(g, p, {levels_match(g, {0})}, 1, sym), b = bfs(g, p, {levels_match(g, {0})}, 2, sym);
    EXPECT_EQ(a.verdict, explore_verdict::holds);
    EXPECT_EQ(summary(b), summary(a)) << "enumerate_group_up_to=" << enumerate;
  }
}

// ---- The depth-first search on T threads: the parallel breadth-first search stores the graph ------------

namespace {
/// Everything a depth-first run reports (the counts, the depth, termination and its counterexample).
/// For a run that never ends, what both report alike: the cycle and its counterexample (the sequential
/// search stops there, the stored graph was built whole first, so their state counts differ).
template <class P>
std::string dfs_summary(const explore_result<P>& r) {
  const bool cycle = r.violated == "termination";
  std::string t = std::string(to_string(r.verdict)) + " depth=" + std::to_string(r.max_depth) + " violated=" + r.violated +
                  " terminates=" + std::to_string(r.termination_checked) + " most=" + (r.max_messages ? std::to_string(*r.max_messages) : "-") +
                  " fewest=" + (r.min_messages ? std::to_string(*r.min_messages) : "-") + " cex=" + path_text<P>(r.counterexample);
  if (cycle) return t;
  t += " states=" + std::to_string(r.states) + " transitions=" + std::to_string(r.transitions) + " quiescent=" + std::to_string(r.quiescent_states);
  for (const auto& fp : r.quiescent_fingerprints) t += " q" + std::to_string(fp);
  return t;
}
template <class P>
explore_result<P> dfs_on(const graph& g, const P& p, const std::vector<explore_property<P>>& props, unsigned threads, explore_options o = {},
                         bool reversed = false) {
  o.search = search_order::dfs;
  o.threads = threads;
  if (threads > 1) o.executor = reversed ? reversed_executor(threads) : tbb_executor(threads);
  return explorer<P>(g, p, o).run(props);
}
}  // namespace

TEST(ExplorerParallelDfs, EqualsTheSequentialDepthFirstSearchOnAlgorithmTwo) {
  // The same states, transitions, depth, quiescent states and exact largest and smallest broadcast
  // counts as run_dfs, on 2 threads and in the worst task order; dropping the hits from the stored graph
  // (the broken variant) loses folds and is told apart.
  const graph k4 = complete_graph(4), c6 = cycle_graph(6), grid = grid_graph(3, 3), k5 = complete_graph(5);
  std::size_t caught = 0, rows = 0;
  for (const auto& [g, absorb, bags] : {std::tuple{&k4, true, false}, std::tuple{&c6, false, false}, std::tuple{&grid, true, false},
                                        std::tuple{&k5, true, true}}) {
    const level_assignment_program p = prog(g->num_nodes(), {0});
    explore_options o;
    o.absorb = absorb;
    o.merge_senders = bags;
    o.symmetry = bags;
    const auto one = dfs_on(*g, p, {levels_match(*g, {0})}, 1, o);
    ASSERT_EQ(one.verdict, explore_verdict::holds);
    ASSERT_TRUE(one.max_messages.has_value());
    EXPECT_EQ(dfs_summary(dfs_on(*g, p, {levels_match(*g, {0})}, 2, o)), dfs_summary(one)) << graph_name(*g);
    EXPECT_EQ(dfs_summary(dfs_on(*g, p, {levels_match(*g, {0})}, 3, o, true)), dfs_summary(one)) << graph_name(*g) << ", tasks reversed";
    o.testing_parallel_dfs_drop_hits = true;
    caught += dfs_summary(dfs_on(*g, p, {levels_match(*g, {0})}, 2, o)) != dfs_summary(one);
    ++rows;
    std::cout << graph_name(*g) << (absorb ? ", absorbed" : "") << (bags ? ", bags, symmetry" : "") << ": " << one.states << " states, "
              << *one.min_messages << ".." << *one.max_messages << " broadcasts, equal on 2 and 3 threads\n";
  }
  EXPECT_EQ(caught, rows) << "the stored graph without its hits was not told apart everywhere";
}

TEST(ExplorerParallelDfs, FindsTheSequentialSearchsCycleOnRandomPrograms) {
  // Random programs with timers and replies, some of which run forever: the depth-first search over the
  // stored graph is the sequential traversal, so it finds the same first cycle and reports the same
  // termination counterexample (which replays to a state the run has been in), and otherwise the same
  // counts. With safety properties only the verdict is compared (the breadth-first phase finds the
  // shortest violation, the sequential depth-first search the first in its order).
  using R = random_program<false, false, true>;
  std::size_t cases = 0, cycles = 0, caught = 0, beyond_budget = 0;
  for (const graph& g : {path_graph(3), cycle_graph(4), complete_graph(4), star_graph(5)})
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      random_program_spec spec;
      spec.seed = 4200 + seed;
      spec.timers = 1 + unsigned(seed % 2);
      spec.may_loop = seed % 3 == 0;  // timers that re-arm without progress: runs that never end
      const R p(spec);
      explore_options o;
      o.max_states = 50'000;
      const auto one = dfs_on(g, p, {}, 1, o), two = dfs_on(g, p, {}, 2, o);
      // A state budget stops the two searches in different places, and the sequential search may meet a
      // cycle early in a space too large to store, which the stored graph reaches only whole: compared
      // where both finish.
      if (one.verdict == explore_verdict::bound || two.verdict == explore_verdict::bound) {
        ++beyond_budget;
        continue;
      }
      EXPECT_EQ(dfs_summary(two), dfs_summary(one)) << graph_name(g) << " " << spec.describe();
      EXPECT_EQ(dfs_summary(dfs_on(g, p, {}, 3, o, true)), dfs_summary(one)) << graph_name(g) << " " << spec.describe() << ", tasks reversed";
      {  // and in a shuffled task order with workers named at random (the stored graph's ids come from phase 2b)
        explore_options shuffled = o;
        shuffled.search = search_order::dfs;
        shuffled.threads = 3;
        shuffled.executor = shuffled_executor(3, 1313 + seed);
        EXPECT_EQ(dfs_summary(explorer<R>(g, p, shuffled).run({})), dfs_summary(one)) << graph_name(g) << " " << spec.describe() << ", tasks shuffled, seed " << 1313 + seed;
      }
      const std::uint64_t m = 3 + seed % 5;
      const std::vector<explore_property<R>> props = {
          explore_property<R>::always("hash of node 0 not 0 mod m", [m](const global_state<R>& s) { return hash_value(s.nodes[0]) % (3 * m) != 0; })};
      const auto safe1 = dfs_on(g, p, props, 1, o), safe2 = dfs_on(g, p, props, 2, o);
      if (safe1.verdict != explore_verdict::bound && safe2.verdict != explore_verdict::bound) {
        EXPECT_EQ(safe2.verdict, safe1.verdict) << graph_name(g) << " " << spec.describe();
      }
      o.testing_parallel_dfs_drop_hits = true;
      caught += dfs_summary(dfs_on(g, p, {}, 2, o)) != dfs_summary(one);
      ++cases;
      cycles += one.violated == "termination";
    }
  std::cout << cases << " random-program cases within the budget (" << beyond_budget << " beyond it), " << cycles << " of them with a cycle: the depth-first search on 2 and 3 threads equals one; "
            << "without the hits it differs in " << caught << "\n";
  EXPECT_GE(cycles, 3u);
  EXPECT_LT(cycles, cases);
  EXPECT_GE(cases, 10u) << "too many cases stopped at the state budget to compare";
  EXPECT_GT(caught, cases / 2) << "the stored graph without its hits was rarely told apart";
}

TEST(ExplorerParallel, RefusesWhatItDoesNotDo) {
  const graph g = path_graph(3);
  const level_assignment_program p = prog(3, {0});
  explore_options sampled{.search = search_order::random};  // threads would be ignored: refused instead
  sampled.threads = 2;
  sampled.executor = tbb_executor(2);
  EXPECT_THROW((void)explorer<level_assignment_program>(g, p, sampled).run({}), std::invalid_argument);
  explore_options dpor{.search = search_order::dfs, .reduction = explore_reduction::dpor};
  dpor.threads = 2;
  dpor.executor = tbb_executor(2);
  EXPECT_THROW((void)explorer<level_assignment_program>(g, p, dpor).run({}), std::invalid_argument);
  explore_options no_executor;
  no_executor.threads = 2;
  EXPECT_THROW((void)explorer<level_assignment_program>(g, p, no_executor).run({}), std::invalid_argument);
  EXPECT_THROW((void)tbb_executor(0), std::invalid_argument);
  // An exception thrown by a task reaches the caller.
  auto ex = tbb_executor(2);
  EXPECT_THROW(ex(100, [](std::size_t i, unsigned) { if (i == 57) throw std::runtime_error("task 57"); }), std::runtime_error);
}

// ---- Symmetry keys from the enumerated group ------------------------------------------------------------

namespace {
explore_result<level_assignment_program> dfs_levels(const graph& g, const std::vector<node_id>& targets, explore_options o) {
  o.search = search_order::dfs;
  return explorer<level_assignment_program>(g, prog(g.num_nodes(), targets), o).run({levels_match(g, targets)});
}
}  // namespace

TEST(ExplorerSymmetryGroup, EnumeratedGroupGivesTheSameStatesAsLabellingEveryState) {
  // One state per orbit either way: the counts must be equal (and equal to the brute force up to 9 nodes).
  struct row { graph g; std::vector<node_id> targets; };
  const std::vector<row> rows = {{complete_graph(5), {0}}, {cycle_graph(6), {0}}, {path_graph(7), {3}}, {grid_graph(3, 3), {4}},
                                 {star_graph(6), {0}}, {cycle_graph(12), {0}}, {complete_graph(6), {0, 1}}};
  for (const auto& [g, targets] : rows) {
    explore_options label{.symmetry = true};
    label.absorb = label.merge_senders = true;
    label.labeller = nauty_labeller();
    label.enumerate_group_up_to = 0;
    explore_options group = label;
    group.enumerate_group_up_to = 1'000'000;
    const explorer<level_assignment_program> xg(g, prog(g.num_nodes(), targets), group);
    const auto a = dfs_levels(g, targets, label), b = dfs_levels(g, targets, group);
    EXPECT_EQ(a.verdict, explore_verdict::holds);
    EXPECT_EQ(b.states, a.states) << graph_name(g);
    EXPECT_EQ(b.max_messages, a.max_messages) << graph_name(g);
    EXPECT_EQ(b.min_messages, a.min_messages) << graph_name(g);
    EXPECT_EQ(double(xg.symmetries().size() + 1), xg.symmetry_group_order()) << graph_name(g);
    if (g.num_nodes() <= 9) {
      explore_options brute{.symmetry = true};
      brute.absorb = brute.merge_senders = true;
      EXPECT_EQ(dfs_levels(g, targets, brute).states, a.states) << graph_name(g);
    }
    std::cout << graph_name(g) << ": group of " << xg.symmetry_group_order() << ", " << a.states << " states either way\n";
  }
}

TEST(ExplorerSymmetryGroup, TheGeneratorsAloneAreCaught) {
  // K5 with one target: the group is S4 (24 elements), generated by fewer; keys over the generators only
  // are not constant on orbits, and the count shows it.
  const graph g = complete_graph(5);
  explore_options good{.symmetry = true};
  good.absorb = good.merge_senders = true;
  good.labeller = nauty_labeller();
  explore_options bad = good;
  bad.testing_generators_only = true;
  const auto a = dfs_levels(g, {0}, good);
  const explorer<level_assignment_program> xb(g, prog(5, {0}), bad);
  EXPECT_LT(xb.symmetries().size() + 1, 24u);
  // Caught by the count; under WSAN_EXPLORE_CHECK_FINGERPRINTS=1 already by the check, which cannot
  // relate two states of one orbit through the generators alone.
  try {
    const auto b = dfs_levels(g, {0}, bad);
    EXPECT_NE(b.states, a.states);
    std::cout << "K5: " << a.states << " states over the group, " << b.states << " over its " << xb.symmetries().size() << " generators\n";
  } catch (const std::logic_error& e) {
    EXPECT_TRUE(bad.check_fingerprints || std::getenv("WSAN_EXPLORE_CHECK_FINGERPRINTS")) << e.what();
    std::cout << "K5, keys over the generators only: the fingerprint check reports " << e.what() << "\n";
  }
}
