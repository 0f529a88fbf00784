// The explorer's parallel searches on real threads without oneTBB (wsan/run/thread_executor.hpp): built
// into wsan_thread_tests, which .ci/run runs under ThreadSanitizer, so the explorer's own sharing (the
// owners' stripes and outboxes, the worker copies, the pipelined phase 3, the stored graph) is checked
// for data races; TSan cannot see through TBB's uninstrumented scheduler. Small cases: TSan is 5-15x
// slower.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "wsan/levels/level_assignment.hpp"
#include "wsan/run/explorer.hpp"
#include "wsan/run/thread_executor.hpp"
#include "wsan/core/topology.hpp"

using namespace wsan;

namespace {
using P = level_assignment_program;
explore_result<P> run(const graph& g, search_order search, unsigned threads, bool absorb) {
  explore_options o;
  o.search = search;
  o.absorb = absorb;
  if (threads > 1) o.threads = threads, o.executor = thread_executor(threads);
  const std::vector<node_id> targets{0};
  return explorer<P>(g, P(g.num_nodes(), targets), o).run({});
}
std::string summary(const explore_result<P>& r) {
  return std::string(to_string(r.verdict)) + " states=" + std::to_string(r.states) + " transitions=" + std::to_string(r.transitions) +
         " depth=" + std::to_string(r.max_depth) + " quiescent=" + std::to_string(r.quiescent_states) +
         " most=" + (r.max_messages ? std::to_string(*r.max_messages) : "-") + " fewest=" + (r.min_messages ? std::to_string(*r.min_messages) : "-");
}
}  // namespace

TEST(ExplorerThreads, BreadthAndDepthFirstOnThreeThreadsEqualOne) {
  for (const auto& [g, absorb] : {std::pair{complete_graph(4), true}, std::pair{cycle_graph(5), false}, std::pair{grid_graph(3, 3), true}})
    for (auto search : {search_order::bfs, search_order::dfs}) {
      const auto one = run(g, search, 1, absorb), three = run(g, search, 3, absorb);
      EXPECT_EQ(one.verdict, explore_verdict::holds);
      EXPECT_EQ(summary(three), summary(one)) << g.num_nodes() << " nodes, " << (search == search_order::bfs ? "bfs" : "dfs");
    }
}

TEST(ExplorerThreads, TheExecutorRunsEveryTaskOnceAndPassesExceptionsOn) {
  auto ex = thread_executor(4);
  std::vector<std::atomic<int>> hits(1000);
  ex(hits.size(), [&](std::size_t i, unsigned w) {
    EXPECT_LT(w, 4u);
    hits[i].fetch_add(1);
  });
  for (const auto& h : hits) EXPECT_EQ(h.load(), 1);
  EXPECT_THROW(ex(100, [](std::size_t i, unsigned) { if (i == 57) throw std::runtime_error("task 57"); }), std::runtime_error);
  EXPECT_THROW((void)thread_executor(0), std::invalid_argument);
  ex(0, [](std::size_t, unsigned) { FAIL() << "no task to run"; });
}
