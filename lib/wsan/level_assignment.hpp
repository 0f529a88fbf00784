// wsan/level_assignment.hpp — hop levels to the nearest target (dissertation §4.1.1).
//   Algorithm 1: centralized multi-source BFS, O(n + m) time, O(n) space; and the early-stop variant of
//                §4.1.1.1 that stops once a node of the UGV's neighbourhood has its level, O(T·b^D).
//   Algorithm 2: the distributed node program (targets broadcast 0; a node that hears l_r with
//                l > l_r + 1 takes l_r + 1 and rebroadcasts). At most k + (n-k)² broadcasts in any run
//                (§4.1.1.2); exactly one per reached node under synchronous rounds (proofs/level_assignment.md).
#pragma once

#include <cstdint>  // std::uint32_t
#include <limits>   // std::numeric_limits
#include <span>     // std::span
#include <vector>   // std::vector

#include "wsan/program.hpp"
#include "wsan/topology.hpp"

namespace wsan {

namespace detail {
/// Read prefetch hint (no-op where the compiler has no builtin).
inline void prefetch(const void* p) noexcept {
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p, 0, 1);
#else
  (void)p;
#endif
}
}  // namespace detail

/// A hop level; `unreached` for a node with no path to any target.
using level = std::uint32_t;
inline constexpr level unreached = std::numeric_limits<level>::max();

/// Algorithm 1. Levels of every node: 0 for targets, BFS hop distance to the nearest target otherwise.
/// Nodes with dead[v] set neither get a level nor relay (pass an empty span when all are alive).
/// Pre: targets < n. O(n + m).
inline std::vector<level> centralized_levels(const graph& g, std::span<const node_id> targets,
                                             std::span<const char> dead = {}) {
  const std::size_t n = g.num_nodes();
  std::vector<level> lv(n, unreached);
  // Dead nodes are parked at level 0 during the search (so they are never enqueued) and reset at the end.
  const std::size_t nd = std::min(dead.size(), n);
  for (std::size_t v = 0; v < nd; ++v)
    if (dead[v]) lv[v] = 0;
  std::vector<node_id, detail::default_init_allocator<node_id>> queue(n + 1);  // +1: branch-free append slot
  std::size_t head = 0, tail = 0;
  for (node_id t : targets)
    if (lv[t] == unreached) { lv[t] = 0; queue[tail++] = t; }
  const std::uint32_t* const off = g.offsets().data();
  const node_id* const adj = g.adjacency().data();
  level* const L = lv.data();
  node_id* const Q = queue.data();
  // Software prefetch along the queue: BFS over a spatial graph is bound by memory latency (the wavefront
  // visits scattered adjacency runs), and the queue says which runs come next: the offsets of the node
  // `far` slots ahead, the adjacency run of the node `near` slots ahead. The inner loop is branch-free:
  // every level already assigned is <= next, so lv[v] = min(lv[v], next) assigns exactly the unreached.
  constexpr std::size_t far = 32, near = 16;
  while (head < tail) {
    if (head + far < tail) detail::prefetch(off + Q[head + far]);
    if (head + near < tail) detail::prefetch(adj + off[Q[head + near]]);
    const node_id u = Q[head++];
    const level next = L[u] + 1;
    const std::uint32_t b = off[u], e = off[u + 1];
    for (std::uint32_t k = b; k < e; ++k) {
      const node_id v = adj[k];
      const level old = L[v];
      L[v] = old < next ? old : next;
      Q[tail] = v;
      tail += (old == unreached);
    }
  }
  for (std::size_t v = 0; v < nd; ++v)
    if (dead[v]) lv[v] = unreached;
  return lv;
}

/// Result of the early-stop variant.
struct partial_levels {
  std::vector<level> levels;  ///< exact for every node with level < `stop_level`; `unreached` = not computed
  node_id found = no_node;    ///< the first node of the stop set to get a level (a lowest-level one)
  level stop_level = unreached;
  std::size_t visited = 0;    ///< nodes that received a level (the O(T·b^D) work)
};

/// Algorithm 1 with the early stop of §4.1.1.1: BFS from the targets that stops as soon as a node of
/// `stop_set` (the UGV's neighbourhood) is assigned. Post: `found` has the smallest level among the stop
/// set, and every node with true level < that level has its exact level — which is all the navigation
/// needs, since it only ever moves to lower levels. When no stop-set node is reachable it is Algorithm 1.
inline partial_levels centralized_levels_until(const graph& g, std::span<const node_id> targets,
                                               std::span<const node_id> stop_set) {
  const std::size_t n = g.num_nodes();
  partial_levels r;
  r.levels.assign(n, unreached);
  std::vector<char> stop(n, 0);
  for (node_id v : stop_set) stop[v] = 1;
  std::vector<node_id> queue(n);
  std::size_t head = 0, tail = 0;
  auto assign = [&](node_id v, level l) {
    r.levels[v] = l;
    queue[tail++] = v;
    ++r.visited;
    if (stop[v] && r.found == no_node) { r.found = v; r.stop_level = l; }
  };
  for (node_id t : targets)
    if (r.levels[t] == unreached && r.found == no_node) assign(t, 0);
  while (head < tail && r.found == no_node) {
    const node_id u = queue[head++];
    for (node_id v : g.neighbours(u)) {
      if (r.levels[v] != unreached) continue;
      assign(v, r.levels[u] + 1);
      if (r.found != no_node) break;
    }
  }
  return r;
}

/// Message of Algorithm 2: the sender's current level.
struct level_message {
  level l = unreached;
  friend bool operator==(const level_message&, const level_message&) = default;
  friend std::uint64_t hash_value(const level_message& m) { return hash_mix(0x1e7e1, m.l); }
};

/// Algorithm 2 as a node program. The program knows only which nodes are targets, and each node reads
/// only its own flag (is_target[self]); it has no notion of time: termination is quiescence.
class level_assignment_program {
public:
  struct state {
    level l = unreached;
    friend bool operator==(const state&, const state&) = default;
    friend std::uint64_t hash_value(const state& s) { return hash_mix(0x5717e, s.l); }
  };
  using message = level_message;

  /// `targets`: the level-0 nodes of a graph with n nodes.
  level_assignment_program(std::size_t n, std::span<const node_id> targets) : is_target_(n, 0) {
    for (node_id t : targets) is_target_.at(t) = 1;
  }

  state initial_state(node_id) const { return {}; }

  void on_start(state& s, context<message>& ctx) const {
    if (is_target_[ctx.self()]) {  // lines 1-3
      s.l = 0;
      ctx.broadcast({0});
    }
  }

  void on_message(state& s, node_id, const message& m, context<message>& ctx) const {
    if (m.l != unreached && s.l > m.l + 1) {  // lines 8-11
      s.l = m.l + 1;
      ctx.broadcast({s.l});
    }
  }

  void on_timer(state&, timer_id, context<message>&) const {}

private:
  std::vector<char> is_target_;
};

/// The levels out of a finished run's states.
template <class States>
std::vector<level> levels_of(const States& states) {
  std::vector<level> out;
  out.reserve(states.size());
  for (const auto& s : states) out.push_back(s.l);
  return out;
}

/// §4.1.1.2's bound on the broadcasts of Algorithm 2 in any asynchronous run: k + (n-k)².
inline std::uint64_t level_assignment_broadcast_bound(std::uint64_t n, std::uint64_t k) { return k + (n - k) * (n - k); }

}  // namespace wsan
