// wsan/multi/hop_maps.hpp — Algorithm 7: multi-destination level assignment (dissertation §4.2.2), and the
// event framework of Algorithm 4 that chains it to the leader election of Algorithm 6.
//
// Every node keeps map_t: task id -> hop distance (absent = ∞). A node that starts a task (every member of
// the task's cluster, once it knows the cluster's leader id_ℓ, the task's id) puts (id_ℓ, 0) and
// broadcasts (id_ℓ, 1); a node that hears (id, ℓ) with ℓ below its entry stores it and broadcasts
// (id, ℓ + 1). At quiescence every map holds the BFS distance to every task's cluster (property tested
// on every interleaving of small networks and on random runs).
// Decisions:
// - Every member of a cluster starts the task at distance 0 (Algorithm 6 posts activateHopCountEvent at
//   the leader, line 19, and at every member that learns the leader, line 44), so the distance is to the
//   nearest member of the cluster, as in the single-target case.
// - Maps are sorted vectors: clusters are few, and the state stays a hashable value for the explorer.
#pragma once

#include <algorithm>  // std::lower_bound
#include <cstdint>    // std::uint8_t, std::uint32_t, std::uint64_t
#include <utility>    // std::pair
#include <vector>     // std::vector

#include "wsan/multi/leader_election.hpp"
#include "wsan/levels/level_assignment.hpp"  // level, unreached
#include "wsan/core/program.hpp"

namespace wsan {

/// A task is named by its cluster's leader id (Algorithm 7, line 2).
using task_id = node_id;

/// map_t of one node: (task, hop distance), sorted by task.
struct hop_map {
  std::vector<std::pair<task_id, level>> entries;
  level get(task_id t) const {
    auto it = std::lower_bound(entries.begin(), entries.end(), std::pair<task_id, level>{t, 0});
    return it != entries.end() && it->first == t ? it->second : unreached;
  }
  void put(task_id t, level l) {
    auto it = std::lower_bound(entries.begin(), entries.end(), std::pair<task_id, level>{t, 0});
    if (it != entries.end() && it->first == t) it->second = l;
    else entries.insert(it, {t, l});
  }
  friend bool operator==(const hop_map&, const hop_map&) = default;
};
inline std::uint64_t hash_value(const hop_map& m) {
  std::uint64_t h = 0x4A7;
  for (const auto& [t, l] : m.entries) h = hash_mix(h, (std::uint64_t(t) << 32) | l);
  return h;
}

struct hop_message {
  task_id task = no_node;
  level l = 0;
  friend bool operator==(const hop_message&, const hop_message&) = default;
};
inline std::uint64_t hash_value(const hop_message& m) { return hash_mix(m.task, m.l); }

namespace detail {
/// PROCESSACTIVATEHOPCOUNT (lines 1–4).
template <class Msg, class Wrap>
void activate_hop_count(hop_map& m, task_id t, context<Msg>& ctx, Wrap wrap) {
  if (m.get(t) == 0) return;
  m.put(t, 0);
  ctx.broadcast(wrap(hop_message{t, 1}));
}
/// HANDLELEVELASSIGNMENTMESSAGE (lines 6–12).
template <class Msg, class Wrap>
void handle_hop(hop_map& m, const hop_message& r, context<Msg>& ctx, Wrap wrap) {
  if (m.get(r.task) > r.l) {
    m.put(r.task, r.l);
    ctx.broadcast(wrap(hop_message{r.task, r.l + 1}));
  }
}
}  // namespace detail

/// Algorithm 7 alone: `starts[v]` is the task node v starts at distance 0 (no_node: none), as when every
/// cluster already knows its leader.
class hop_maps {
public:
  using message = hop_message;
  using state = hop_map;
  static constexpr bool ignored_messages_stay_ignored = true;  // entries only decrease

  explicit hop_maps(std::vector<task_id> starts) : starts_(std::move(starts)) {}
  state initial_state(node_id) const { return {}; }
  void on_start(state& s, context<message>& ctx) const {
    if (ctx.self() < starts_.size() && starts_[ctx.self()] != no_node)
      detail::activate_hop_count(s, starts_[ctx.self()], ctx, [](const hop_message& m) { return m; });
  }
  void on_message(state& s, node_id, const message& m, context<message>& ctx) const {
    detail::handle_hop(s, m, ctx, [](const hop_message& x) { return x; });
  }
  void on_timer(state&, timer_id, context<message>&) const {}

private:
  std::vector<task_id> starts_;
};

/// Algorithm 4's event framework for the multi-destination case: members of each event's cluster elect
/// a leader (Algorithm 6); the leader, and every member when it learns the leader, starts the task's hop
/// count (Algorithm 7). One node program, composed from the two.
class event_framework {
public:
  struct message {
    enum class kind : std::uint8_t { election, hop } what = kind::election;
    election_message election{};
    hop_message hop{};
    friend bool operator==(const message&, const message&) = default;
  };
  struct state {
    leader_election::state election;
    hop_map map;
    friend bool operator==(const state&, const state&) = default;
  };

  event_framework(std::vector<char> members, election_options o = {}, std::vector<double> skew = {})
      : election_(std::move(members), o, std::move(skew)) {}
  const leader_election& election() const { return election_; }

  state initial_state(node_id v) const { return {election_.initial_state(v), {}}; }
  void on_start(state& s, context<message>& ctx) const {
    run(s, ctx, [&](context<election_message>& sub) { election_.on_start(s.election, sub); });
  }
  void on_timer(state& s, timer_id t, context<message>& ctx) const {
    run(s, ctx, [&](context<election_message>& sub) { election_.on_timer(s.election, t, sub); });
  }
  void on_message(state& s, node_id from, const message& m, context<message>& ctx) const {
    if (m.what == message::kind::hop) { detail::handle_hop(s.map, m.hop, ctx, wrap_hop); return; }
    run(s, ctx, [&](context<election_message>& sub) { election_.on_message(s.election, from, m.election, sub); });
  }

private:
  static message wrap_hop(const hop_message& h) { return {message::kind::hop, {}, h}; }

  /// Runs an election handler on its own outbox, forwards its effects, and starts the hop count when
  /// the handler made this node learn (or become) the leader: activateHopCountEvent.
  template <class F>
  void run(state& s, context<message>& ctx, F&& handler) const {
    const node_id before = s.election.leader;
    std::vector<effect<election_message>> out;
    context<election_message> sub(ctx.self(), out);
    handler(sub);
    forward_effects(out, ctx, [](const election_message& m) { return message{message::kind::election, m, {}}; });
    if (before == no_node && s.election.leader != no_node) detail::activate_hop_count(s.map, s.election.leader, ctx, wrap_hop);
  }

  leader_election election_;
};

inline std::uint64_t hash_value(const event_framework::message& m) {
  return hash_mix(std::uint64_t(m.what), m.what == event_framework::message::kind::hop ? hash_value(m.hop) : hash_value(m.election));
}
inline std::uint64_t hash_value(const event_framework::state& s) { return hash_mix(hash_value(s.election), hash_value(s.map)); }

}  // namespace wsan
