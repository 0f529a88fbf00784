// wsan/levels/level_assignment.hpp — hop levels to the nearest target (dissertation §4.1.1).
//   Algorithm 1: centralized multi-source BFS, O(n + m) time, O(n) space; and the early-stop variant of
//                §4.1.1.1 that stops once a node of the UGV's neighbourhood has its level, O(T·b^D).
//   Algorithm 2: the distributed node program (targets broadcast 0; a node that hears l_r with
//                l > l_r + 1 takes l_r + 1 and rebroadcasts). At most k + (n-k)² broadcasts in any run
//                (§4.1.1.2); exactly one per reached node under synchronous rounds (proofs/level_assignment.md).
#pragma once

#include <algorithm>  // std::min
#include <cstdint>    // std::uint32_t
#include <limits>     // std::numeric_limits
#include <span>       // std::span
#include <stdexcept>  // std::runtime_error
#include <vector>     // std::vector

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>  // AVX-512 intrinsics for detail::bfs_avx512 (compiled with a target attribute)
#endif

#include "wsan/core/program.hpp"
#include "wsan/core/topology.hpp"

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

namespace detail {

// The BFS kernels of Algorithm 1. Pre: Q[0, tail) holds the sources (level 0 in L), every other node has
// L = unreached or is parked at level 0 (dead); Q has room for n + 16 entries. Post: L holds the levels.
// Software prefetch along the queue: BFS over a spatial graph is bound by memory latency (the wavefront
// visits scattered adjacency runs), and the queue says which runs come next: the offsets of the node
// `far` slots ahead, the adjacency run of the node `near` slots ahead.
inline constexpr std::size_t bfs_prefetch_far = 32, bfs_prefetch_near = 16;

/// Portable kernel. The relaxation is branch-free: every level already assigned is <= next (queue
/// order), so lv[v] = min(lv[v], next) assigns exactly the unreached nodes.
inline void bfs_scalar(const std::uint32_t* off, const node_id* adj, level* L, node_id* Q, std::size_t tail) {
  std::size_t head = 0;
  while (head < tail) {
    if (head + bfs_prefetch_far < tail) prefetch(off + Q[head + bfs_prefetch_far]);
    if (head + bfs_prefetch_near < tail) prefetch(adj + off[Q[head + bfs_prefetch_near]]);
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
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define WSAN_HAVE_BFS_AVX512 1
/// AVX-512 kernel, 16 neighbours per step: gather their levels, scatter `next` to the unreached ones,
/// compress-store them onto the queue. Same queue order as bfs_scalar, hence the same levels. Neighbour
/// lists are duplicate-free (graph invariant), so the scatter has no conflicts. ~1.25× bfs_scalar at 10^6.
__attribute__((target("avx512f"))) inline void bfs_avx512(const std::uint32_t* off, const node_id* adj, level* L,
                                                          node_id* Q, std::size_t tail) {
  std::size_t head = 0;
  const __m512i unr = _mm512_set1_epi32(-1);
  while (head < tail) {
    if (head + bfs_prefetch_far < tail) prefetch(off + Q[head + bfs_prefetch_far]);
    if (head + bfs_prefetch_near < tail) prefetch(adj + off[Q[head + bfs_prefetch_near]]);
    const node_id u = Q[head++];
    const __m512i next = _mm512_set1_epi32(static_cast<int>(L[u] + 1));
    const std::uint32_t e = off[u + 1];
    for (std::uint32_t k = off[u]; k < e; k += 16) {
      const std::uint32_t cnt = e - k < 16 ? e - k : 16;
      const auto live = static_cast<__mmask16>((1u << cnt) - 1);
      const __m512i vs = _mm512_maskz_loadu_epi32(live, adj + k);
      const __m512i old = _mm512_mask_i32gather_epi32(unr, live, vs, L, 4);
      const __mmask16 fresh = _mm512_mask_cmpeq_epi32_mask(live, old, unr);
      _mm512_mask_i32scatter_epi32(L, fresh, vs, next, 4);
      _mm512_mask_compressstoreu_epi32(Q + tail, fresh, vs);
      tail += static_cast<std::size_t>(__builtin_popcount(fresh));
    }
  }
}

inline bool cpu_has_avx512f() noexcept {
  static const bool yes = __builtin_cpu_supports("avx512f");
  return yes;
}
#endif

enum class bfs_kernel { automatic, scalar, avx512 };

}  // namespace detail

/// Algorithm 1. Levels of every node: 0 for targets, BFS hop distance to the nearest target otherwise.
/// Nodes with dead[v] set neither get a level nor relay (pass an empty span when all are alive).
/// Pre: targets < n. O(n + m). Uses the AVX-512 kernel where the CPU has it (`kernel` forces one; asking
/// for avx512 on a CPU without it throws std::runtime_error).
inline std::vector<level> centralized_levels(const graph& g, std::span<const node_id> targets,
                                             std::span<const char> dead = {},
                                             detail::bfs_kernel kernel = detail::bfs_kernel::automatic) {
  const std::size_t n = g.num_nodes();
  std::vector<level> lv(n, unreached);
  // Dead nodes are parked at level 0 during the search (so they are never enqueued) and reset at the end.
  const std::size_t nd = std::min(dead.size(), n);
  for (std::size_t v = 0; v < nd; ++v)
    if (dead[v]) lv[v] = 0;
  std::vector<node_id, detail::default_init_allocator<node_id>> queue(n + 16);  // slack: branch-free appends
  std::size_t tail = 0;
  for (node_id t : targets)
    if (lv[t] == unreached) { lv[t] = 0; queue[tail++] = t; }
  const std::uint32_t* const off = g.offsets().data();
  const node_id* const adj = g.adjacency().data();
#ifdef WSAN_HAVE_BFS_AVX512
  const bool simd = kernel == detail::bfs_kernel::avx512 || (kernel == detail::bfs_kernel::automatic && detail::cpu_has_avx512f());
  if (simd && !detail::cpu_has_avx512f()) throw std::runtime_error("centralized_levels: this CPU has no AVX-512F");
  if (simd) detail::bfs_avx512(off, adj, lv.data(), queue.data(), tail);
  else detail::bfs_scalar(off, adj, lv.data(), queue.data(), tail);
#else
  if (kernel == detail::bfs_kernel::avx512) throw std::runtime_error("centralized_levels: built without the AVX-512 kernel");
  detail::bfs_scalar(off, adj, lv.data(), queue.data(), tail);
#endif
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
  /// For the explorer's `noop` reduction: a level message is ignored iff m.l + 1 >= l, and l only
  /// decreases, so a message ignored once is ignored in every later state.
  static constexpr bool ignored_messages_stay_ignored = true;
  /// For the explorer's symmetry reduction: a node's behaviour depends only on whether it is a target.
  static constexpr bool symmetric_under_automorphisms = true;
  /// Levels and level messages name no node, so renaming nodes leaves them unchanged.
  static constexpr bool values_hold_no_node_ids = true;
  /// For the explorer's per-destination bags: on_message never reads its sender.
  static constexpr bool handler_ignores_sender = true;
  std::uint64_t node_class(node_id v) const { return is_target_.at(v); }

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

/// The exact worst case, k + (n-k)(n-k+1)/2 (proofs/level_assignment.md, Claim 5): the i-th non-target
/// to get a level gets at most level i first, so it broadcasts at most i times. Attained on the complete
/// graph (checked by the explorer over every connected graph up to 6 nodes, and 7 nodes but for 28 cases
/// at the state limit; proofs/levels_all_graphs.md). The seed's bound is about twice this.
inline std::uint64_t level_assignment_exact_broadcast_bound(std::uint64_t n, std::uint64_t k) {
  return k + (n - k) * (n - k + 1) / 2;
}

}  // namespace wsan
