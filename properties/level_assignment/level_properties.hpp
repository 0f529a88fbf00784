// properties/level_assignment/level_properties.hpp — the predicates behind proofs/level_assignment.md,
// written once over any node program with the level_assignment_program interface, so that the real program
// and its mutants (mutants.cpp) are checked by the very same code.
#pragma once

#include "support/networks.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/run/event_sim.hpp"
#include "wsan/run/rounds.hpp"

namespace wsan::props {

/// Cap on rounds/events so that a mutant that never quiesces fails instead of hanging.
inline constexpr std::uint64_t round_cap = 10'000, event_cap = 5'000'000;

template <class Program>
struct level_run {
  std::vector<level> levels, reference;
  message_counter count;
  bool quiescent = false;
};

template <class Program>
level_run<Program> run_rounds(const world& w) {
  level_run<Program> r;
  r.reference = centralized_levels(w.comm, w.targets, w.dead);
  r.count = message_counter(w.num_nodes());
  const Program prog(w.num_nodes(), w.targets);
  round_driver<Program, message_counter> d(w.comm, prog, r.count);
  d.set_dead(w.dead);
  r.quiescent = d.run(round_cap).quiescent;
  r.levels = levels_of(d.states());
  return r;
}

template <class Program>
level_run<Program> run_async(const world& w, const delay_model& delay, std::uint64_t seed) {
  level_run<Program> r;
  r.reference = centralized_levels(w.comm, w.targets, w.dead);
  r.count = message_counter(w.num_nodes());
  const Program prog(w.num_nodes(), w.targets);
  event_simulator<Program, message_counter> d(w.comm, prog, {delay, 0.0, seed}, r.count);
  d.set_dead(w.dead);
  r.quiescent = d.run(event_cap).quiescent;
  r.levels = levels_of(d.states());
  return r;
}

/// Claim 1: under synchronous rounds Algorithm 2 ends with the BFS levels of Algorithm 1.
template <class Program>
void rounds_levels_equal_bfs(const network_case& c) {
  const auto r = run_rounds<Program>(c.build());
  RC_ASSERT(r.quiescent);
  RC_ASSERT(r.levels == r.reference);
}

/// Claim 2: under any asynchronous delays (no loss) Algorithm 2 ends with the BFS levels of Algorithm 1.
template <class Program>
void async_levels_equal_bfs(const network_case& c, const delay_model& delay, std::uint64_t seed) {
  const auto r = run_async<Program>(c.build(), delay, seed);
  RC_ASSERT(r.quiescent);
  RC_ASSERT(r.levels == r.reference);
}

/// Claim 3: under synchronous rounds every reached node broadcasts exactly once (n broadcasts when
/// every node is connected to a target), and an unreached or dead node never broadcasts.
template <class Program>
void rounds_one_broadcast_per_node(const network_case& c) {
  const world w = c.build();
  const auto r = run_rounds<Program>(w);
  RC_ASSERT(r.quiescent);
  for (node_id v = 0; v < w.num_nodes(); ++v) {
    RC_ASSERT(r.count.sent[v] == (r.reference[v] != unreached ? 1u : 0u));
  }
}

/// Claim 4 (§4.1.1.2): in any asynchronous run, at most k + (n-k)² broadcasts in all; more precisely a
/// target broadcasts once, a non-target at distance d at most n-k-d+1 times, an unreached node never.
template <class Program>
void async_broadcasts_within_bound(const network_case& c, const delay_model& delay, std::uint64_t seed) {
  const world w = c.build();
  const auto r = run_async<Program>(w, delay, seed);
  RC_ASSERT(r.quiescent);
  const std::uint64_t n = w.num_nodes(), k = w.targets.size();
  RC_ASSERT(r.count.messages() <= level_assignment_broadcast_bound(n, k));
  RC_ASSERT(r.count.messages() <= level_assignment_exact_broadcast_bound(n, k));  // Claim 5, sharper
  for (node_id v = 0; v < n; ++v) {  // the sharper per-node bound of the proof: n - k - d(v) + 1
    const bool target = std::binary_search(w.targets.begin(), w.targets.end(), v);
    const level d = r.reference[v];
    const std::uint64_t per_node = target ? 1u : d == unreached ? 0u : n - k - d + 1;
    RC_ASSERT(r.count.sent[v] <= per_node);
  }
}

}  // namespace wsan::props
