// wsan/multi/leader_election.hpp — Algorithm 6: timer-based leader election of a cluster of nodes that sensed
// the same event (dissertation §4.2.1, Lemma 4.2), as a node program.
//
// Each member starts as a potential leader with its own id and, after `initial_delay` (plus its own
// detection skew), broadcasts (id, lifespan ℓ = 1), then waits T_w = ℓ·(T_p + T_t) and repeats with ℓ and
// T_w doubled while it has seen no higher id; a member that receives a higher id (or the same highest id
// with a longer remaining lifespan) adopts it and relays it with lifespan ℓ − 1. A potential leader whose
// next lifespan would reach 2·d_max declares itself leader and floods `elected` through the cluster.
// Decisions, each tested:
// - Relay only while the lifespan is above one (the text: "if the lifespan is larger than one, it
//   retransmits"); the pseudo-code's line 36 would also relay a lifespan-0 copy one hop too far.
// - A node never relays its own id: its own entry has ℓ_max = ∞ (line 5), so line 32 never fires for it.
// - Non-members (leaderFlag = false) ignore both messages, so `elected` floods the cluster only (the
//   pseudo-code's HANDLELEADERELECTED has no flag check, which would flood the whole network).
// - Time is in the driver's unit; `hop_time` is T_p + T_t. Under the explorer's timed mode one tick is the
//   unit, and messages take 1..Δ ticks.
#pragma once

#include <cstdint>    // std::uint32_t, std::uint64_t
#include <cstring>    // std::memcpy
#include <limits>     // std::numeric_limits
#include <span>       // std::span
#include <stdexcept>  // std::invalid_argument
#include <string>     // std::to_string
#include <vector>     // std::vector

#include "wsan/core/program.hpp"
#include "wsan/core/topology.hpp"

namespace wsan {

struct election_message {
  enum class kind : std::uint8_t { election, elected } what = kind::election;
  node_id id = no_node;
  std::uint32_t lifespan = 0;  ///< election: remaining hops
  friend bool operator==(const election_message&, const election_message&) = default;
};
inline std::uint64_t hash_value(const election_message& m) {
  return hash_mix(hash_mix(std::uint64_t(m.what), m.id), m.lifespan);
}

struct election_options {
  double hop_time = 1.0;       ///< T_p + T_t: the time one hop takes (processing + transmission)
  std::uint32_t d_max = 1;     ///< the estimated cluster diameter in hops (application specific)
  double initial_delay = 1.0;  ///< before the first broadcast (absorbs detection skew)

  void validate() const {
    if (!(hop_time > 0) || !(hop_time < 1e9)) throw std::invalid_argument("leader election: hop time must be > 0 and finite");
    if (d_max == 0 || d_max > (1u << 30)) throw std::invalid_argument("leader election: d_max must be in [1, 2^30]");
    if (!(initial_delay > 0) || !(initial_delay < 1e9)) throw std::invalid_argument("leader election: initial delay must be > 0 and finite");
  }
};

/// Algorithm 6. `members[v]` != 0: v sensed the event (leaderFlag); `skew[v]` (optional) is added to v's
/// initial delay: members detect the event at different times.
class leader_election {
public:
  using message = election_message;
  using K = election_message::kind;
  static constexpr timer_id alarm = 1;
  static constexpr std::uint32_t infinite = std::numeric_limits<std::uint32_t>::max();

  struct state {
    bool member = false;
    node_id id_max = no_node;
    std::uint32_t l_max = infinite;  ///< the lifespan with which id_max arrived (∞: our own id)
    std::uint32_t l_msg = 1;         ///< the next pass's lifespan
    double t_w = 0;                  ///< the next pass's wait
    node_id leader = no_node;        ///< id_ℓ: the elected leader, once known
    friend bool operator==(const state&, const state&) = default;
  };

  leader_election(std::vector<char> members, election_options o = {}, std::vector<double> skew = {})
      : members_(std::move(members)), skew_(std::move(skew)), o_(o) {
    o_.validate();
    if (!skew_.empty() && skew_.size() != members_.size()) throw std::invalid_argument("leader election: one skew per node expected");
    for (double x : skew_)
      if (!(x >= 0) || !(x < 1e9)) throw std::invalid_argument("leader election: skews must be >= 0 and finite");
  }

  const election_options& options() const { return o_; }
  bool member(node_id v) const { return v < members_.size() && members_[v]; }

  state initial_state(node_id v) const {
    state s;
    s.member = member(v);
    s.id_max = v;
    s.t_w = o_.hop_time;
    return s;
  }

  void on_start(state& s, context<message>& ctx) const {  // PROCESSSENSOREVENT
    if (!s.member) return;
    ctx.set_timer(alarm, o_.initial_delay + (skew_.empty() ? 0.0 : skew_[ctx.self()]));
  }

  void on_timer(state& s, timer_id t, context<message>& ctx) const {  // PROCESSLEADERALARM
    if (t != alarm || !s.member || s.id_max != ctx.self() || s.leader != no_node) return;
    if (s.l_msg >= 2 * o_.d_max) {
      s.leader = ctx.self();
      ctx.broadcast({K::elected, ctx.self(), 0});
      ctx.report("leader", double(ctx.self()));
      return;
    }
    ctx.broadcast({K::election, ctx.self(), s.l_msg});
    ctx.set_timer(alarm, s.t_w);
    s.l_msg *= 2;
    s.t_w *= 2;
  }

  void on_message(state& s, node_id, const message& m, context<message>& ctx) const {
    if (!s.member) return;
    if (m.what == K::election) {  // HANDLELEADERELECTIONMESSAGE
      if (m.id > s.id_max || (m.id == s.id_max && m.lifespan > s.l_max)) {
        s.id_max = m.id;
        s.l_max = m.lifespan;
        if (m.lifespan > 1) ctx.broadcast({K::election, m.id, m.lifespan - 1});
      }
    } else if (s.leader == no_node) {  // HANDLELEADERELECTED: the first notification
      s.leader = m.id;
      ctx.broadcast({K::elected, m.id, 0});
    }
  }

private:
  std::vector<char> members_;
  std::vector<double> skew_;
  election_options o_;
};

inline std::uint64_t hash_value(const leader_election::state& s) {
  std::uint64_t tw = 0;
  std::memcpy(&tw, &s.t_w, sizeof tw);
  std::uint64_t h = hash_mix(std::uint64_t(s.member), s.id_max);
  h = hash_mix(h, (std::uint64_t(s.l_max) << 32) | s.l_msg);
  return hash_mix(hash_mix(h, tw), s.leader);
}

/// Lemma 4.2's conclusion for one cluster (the members of one connected component of the members'
/// subgraph): exactly one member believes it is the leader, it is the member with the highest id, and
/// every member knows it. `leaders` is each node's id_ℓ (no_node when none).
inline bool unique_agreed_leader(std::span<const node_id> leaders, std::span<const node_id> cluster) {
  if (cluster.empty()) return true;
  node_id top = cluster[0];
  for (node_id v : cluster) top = std::max(top, v);
  std::size_t self_leaders = 0;
  for (node_id v : cluster) {
    if (leaders[v] != top) return false;
    self_leaders += leaders[v] == v;
  }
  return self_leaders == 1;
}

}  // namespace wsan
