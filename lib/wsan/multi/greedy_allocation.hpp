// wsan/multi/greedy_allocation.hpp — Algorithm 8: WSAN-aided greedy task allocation (dissertation §4.2.3), the
// claiming protocol between UGV programs and node programs, for one allocation round with the UGVs at
// their current nodes. wsan/multi/allocation_mission.hpp runs one round at the start and one after every
// served task, with the UGVs travelling in between.
//
// The network: nodes 0..n-1 with their hop maps (Algorithm 7's map_t, local knowledge), and UGVs
// n..n+N-1, each an extra vertex attached to the node it sits next to. A task is named by its cluster's
// leader id (hop_maps.hpp).
// Protocol, as specified here where the pseudo-code is loose:
// - A UGV's distance to task T is its node's map_t[T] + 1. It claims the task with the least distance
//   (ties: the lower task id) among those it does not know to be taken by a better claim, and broadcasts
//   claim(T, ugv, h). A UGV already travelling to a task (`prefer`) claims that task first, with its
//   remaining distance: it keeps its task unless a nearer UGV takes it.
// - A node keeps map_c[T] = the best claim heard (lower h wins). A better claim is stored and
//   rebroadcast (a flood). An equal-distance claim by another UGV is a tie: the node keeps what it had
//   and forwards the tie downhill along map_t[T] (to its lowest-id neighbour nearer T; a node that knows a
//   better claim drops it, the tie being moot; one that knows no claim yet passes it on — found by the
//   explorer: the tie can outrun the claims); a node of T's cluster (map_t[T] = 0) decides it for the lower UGV id (the leader's choice, deterministic so that
//   every cluster member decides alike) and floods decision(T, winner, h), which overrides the tie
//   everywhere and rejects the loser.
// - A UGV that hears a better claim, or a decision against it, for its target has lost it and claims
//   again among the tasks not taken by a better claim. It never withdraws a claim otherwise.
// Properties (tests/test_greedy_allocation.cpp, every interleaving of small instances): at quiescence no
// task is the target of two UGVs and, when M >= N, every UGV has a target.
#pragma once

#include <algorithm>  // std::min
#include <cstdint>    // std::uint8_t, std::uint32_t, std::uint64_t
#include <stdexcept>  // std::invalid_argument
#include <vector>     // std::vector

#include "wsan/multi/hop_maps.hpp"
#include "wsan/core/program.hpp"
#include "wsan/core/topology.hpp"

namespace wsan {

struct claim_message {
  enum class kind : std::uint8_t { claim, tie, decision } what = kind::claim;
  task_id task = no_node;
  node_id ugv = no_node;    ///< claim: the claimant; tie: the other claimant; decision: the winner
  node_id other = no_node;  ///< tie: the stored claimant
  level h = 0;
  friend bool operator==(const claim_message&, const claim_message&) = default;
};
inline std::uint64_t hash_value(const claim_message& m) {
  return hash_mix(hash_mix(hash_mix(std::uint64_t(m.what), m.task), (std::uint64_t(m.ugv) << 32) | m.other), m.h);
}

class greedy_allocation {
public:
  using message = claim_message;
  using K = claim_message::kind;

  /// map_c entry: the best known claim for a task.
  struct claim {
    task_id task = no_node;
    node_id ugv = no_node;
    level h = unreached;
    bool decided = false;  ///< a decision settled a tie on this distance
    friend bool operator==(const claim&, const claim&) = default;
  };
  struct state {
    std::vector<claim> map_c;  ///< sorted by task
    task_id target = no_node;  ///< UGV: the task it holds
    level target_h = unreached;
    friend bool operator==(const state&, const state&) = default;
  };

  /// maps[v]: node v's map_t (nodes 0..n-1); ugv_node[i]: the node UGV n+i sits next to; tasks: the ids.
  /// prefer[i] (optional): the task UGV n+i is travelling to, claimed first (no_node: none).
  greedy_allocation(std::vector<hop_map> maps, std::vector<node_id> ugv_node, std::vector<task_id> tasks, const graph& network,
                    std::vector<task_id> prefer = {})
      : maps_(std::move(maps)), ugv_node_(std::move(ugv_node)), tasks_(std::move(tasks)), prefer_(std::move(prefer)), g_(&network) {
    if (maps_.size() != network.num_nodes()) throw std::invalid_argument("greedy allocation: one hop map per network node expected");
    if (!prefer_.empty() && prefer_.size() != ugv_node_.size()) throw std::invalid_argument("greedy allocation: one preferred task (or none) per UGV expected");
    for (node_id v : ugv_node_)
      if (v >= network.num_nodes()) throw std::invalid_argument("greedy allocation: a UGV sits next to node " + std::to_string(v) + ", not in the network");
  }

  std::size_t network_size() const { return maps_.size(); }
  bool is_ugv(node_id v) const { return v >= maps_.size(); }
  const std::vector<task_id>& tasks() const { return tasks_; }

  state initial_state(node_id) const { return {}; }

  void on_start(state& s, context<message>& ctx) const {
    if (is_ugv(ctx.self())) choose(s, ctx);
  }
  void on_timer(state&, timer_id, context<message>&) const {}

  void on_message(state& s, node_id, const message& m, context<message>& ctx) const {
    const bool ugv = is_ugv(ctx.self());
    claim& c = entry(s, m.task);
    switch (m.what) {
      case K::claim:
        if (m.h < c.h) {
          c = {m.task, m.ugv, m.h, false};
          if (!ugv) ctx.broadcast(m);
        } else if (m.h == c.h && m.ugv != c.ugv && !c.decided && !ugv) {
          forward_tie(s, {K::tie, m.task, m.ugv, c.ugv, m.h}, ctx);
        }
        break;
      case K::tie:  // moot when a better claim is known here; otherwise on towards the task
        if (!ugv && m.h <= c.h && !(m.h == c.h && c.decided)) forward_tie(s, m, ctx);
        break;
      case K::decision:
        if (m.h < c.h || (m.h == c.h && !c.decided)) {
          c = {m.task, m.ugv, m.h, true};
          if (!ugv) ctx.broadcast(m);
        }
        break;
    }
    if (ugv && s.target == m.task && lost(s, m.task, ctx.self())) choose(s, ctx);
  }

private:
  static claim& entry(state& s, task_id t) {
    auto it = std::lower_bound(s.map_c.begin(), s.map_c.end(), t, [](const claim& c, task_id x) { return c.task < x; });
    if (it == s.map_c.end() || it->task != t) it = s.map_c.insert(it, claim{t, no_node, unreached, false});
    return *it;
  }
  static const claim* find(const state& s, task_id t) {
    auto it = std::lower_bound(s.map_c.begin(), s.map_c.end(), t, [](const claim& c, task_id x) { return c.task < x; });
    return it != s.map_c.end() && it->task == t ? &*it : nullptr;
  }
  /// Whether UGV `me`'s hold on t is beaten by what it knows.
  static bool lost(const state& s, task_id t, node_id me) {
    const claim* c = find(s, t);
    return c && c->ugv != me && (c->h < s.target_h || (c->h == s.target_h && c->decided));
  }

  level distance_to(node_id ugv, task_id t) const {
    const level l = maps_[ugv_node_.at(ugv - maps_.size())].get(t);
    return l == unreached ? unreached : l + 1;
  }

  /// Claim the preferred task if it is not taken by a better claim, else the nearest task not taken by
  /// a better (or decided equal) claim; idle when there is none.
  void choose(state& s, context<message>& ctx) const {
    const node_id me = ctx.self();
    task_id best = no_node;
    level bh = unreached;
    const task_id pref = prefer_.empty() ? no_node : prefer_[me - maps_.size()];
    for (task_id t : tasks_) {
      const level h = distance_to(me, t);
      if (h == unreached) continue;
      const claim* c = find(s, t);
      if (c && c->ugv != me && (c->h < h || (c->h == h && c->decided && c->ugv != me))) continue;
      if (t == pref) { best = t, bh = h; break; }
      if (h < bh || (h == bh && t < best)) best = t, bh = h;
    }
    s.target = best;
    s.target_h = bh;
    if (best == no_node) return;
    claim& c = entry(s, best);
    if (bh < c.h) c = {best, me, bh, false};
    ctx.broadcast({K::claim, best, me, no_node, bh});
  }

  /// Sends a tie one hop nearer the task, or decides it at the task's cluster (the lower UGV id wins).
  void forward_tie(state& s, const message& tie, context<message>& ctx) const {
    const node_id self = ctx.self();
    const level here = maps_[self].get(tie.task);
    if (here == 0) {
      const node_id winner = std::min(tie.ugv, tie.other);
      claim& c = entry(s, tie.task);
      c = {tie.task, winner, tie.h, true};
      ctx.broadcast({K::decision, tie.task, winner, no_node, tie.h});
      return;
    }
    node_id next = no_node;
    for (node_id v : g_->neighbours(self))
      if (!is_ugv(v) && here != unreached && maps_[v].get(tie.task) + 1 == here) { next = v; break; }
    if (next != no_node) ctx.send(next, tie);
  }

  std::vector<hop_map> maps_;
  std::vector<node_id> ugv_node_;
  std::vector<task_id> tasks_;
  std::vector<task_id> prefer_;
  const graph* g_;
};

inline std::uint64_t hash_value(const greedy_allocation::state& s) {
  std::uint64_t h = hash_mix(s.target, s.target_h);
  for (const auto& c : s.map_c) h = hash_mix(h, hash_mix(hash_mix(c.task, c.ugv), (std::uint64_t(c.h) << 1) | c.decided));
  return h;
}

}  // namespace wsan
