// wsan/run/driver_common.hpp — what every driver shares: per-node states, liveness, actuator status and
// the effect dispatch that turns an outbox into observer calls. Drivers differ only in *when* things happen.
#pragma once

#include <cstdint>        // std::uint64_t
#include <functional>     // std::function
#include <map>            // std::map
#include <span>           // std::span
#include <stdexcept>      // std::invalid_argument, std::out_of_range
#include <string>         // std::to_string
#include <unordered_map>  // std::unordered_map
#include <utility>        // std::pair
#include <vector>         // std::vector

#include "wsan/core/program.hpp"
#include "wsan/run/observer.hpp"
#include "wsan/core/topology.hpp"

namespace wsan::detail {

template <node_program P, class Obs>
class driver_base {
public:
  using state = typename P::state;
  using message = typename P::message;

  driver_base(const graph& g, const P& p, Obs& obs) : g_(&g), p_(&p), obs_(&obs), alive_(g.num_nodes(), 1) {
    states_.reserve(g.num_nodes());
    for (node_id v = 0; v < g.num_nodes(); ++v) states_.push_back(p.initial_state(v));
  }

  /// Nodes with dead[v] != 0 never run (the seed's "dead" nodes); call before running.
  void set_dead(std::span<const char> dead) {
    for (node_id v = 0; v < dead.size() && v < alive_.size(); ++v)
      if (dead[v]) alive_[v] = 0;
  }
  bool alive(node_id v) const { return alive_[v] != 0; }
  const std::vector<state>& states() const { return states_; }
  const state& state_of(node_id v) const { return states_[v]; }
  const graph& network() const { return *g_; }
  /// Node u is mobile (a UGV): instead of its graph edges, u hears and is heard by exactly the nodes v
  /// with in_range(v), decided at each transmission (the UGV's radio neighbourhood changes as it moves,
  /// Assumption 6). u must be a node of the graph (usually an extra, isolated vertex). A broadcast by u
  /// tests the nodes `candidates` lists (a superset of those in range, e.g. from a spatial grid), or
  /// every node when it is empty: O(n) per UGV broadcast.
  using candidate_list = std::function<void(std::vector<node_id>&)>;
  void set_mobile_node(node_id u, std::function<bool(node_id)> in_range, candidate_list candidates = {}) {
    candidates_ = std::move(candidates);
    if (u >= g_->num_nodes()) throw std::out_of_range("set_mobile_node: no node " + std::to_string(u));
    if (g_->degree(u) != 0) throw std::invalid_argument("set_mobile_node: node " + std::to_string(u) + " has graph edges; a mobile node must be isolated");
    mobile_ = u;
    in_range_ = std::move(in_range);
  }
  /// Crashes node v now (between runs: the experimenter's failure injection).
  void crash_now(node_id v) {
    if (v >= alive_.size()) throw std::out_of_range("crash_now: no node " + std::to_string(v));
    kill(v);
  }
  /// (node, frequency) -> amplitude of every actuator currently on.
  const std::map<std::pair<node_id, frequency>, double>& actuators() const { return actuators_; }

protected:
  /// Applies the non-radio, non-timer effects and reports radio ones to the observer; returns nothing.
  void note_effect(node_id v, const effect<message>& e) {
    switch (e.kind) {
      case effect_kind::broadcast: obs_->on_broadcast(v, e.msg); break;
      case effect_kind::send: obs_->on_send(v, e.to, e.msg); break;
      case effect_kind::actuate_on: actuators_[{v, e.freq}] = e.value; obs_->on_actuate(v, e.freq, true, e.value); break;
      case effect_kind::actuate_off: actuators_.erase({v, e.freq}); obs_->on_actuate(v, e.freq, false, 0); break;
      case effect_kind::report: obs_->on_report(v, e.key, e.value); break;
      case effect_kind::set_timer:
      case effect_kind::cancel_timer: break;
    }
  }

  /// Calls f(w) for every node that hears a transmission of v.
  template <class F>
  void for_each_receiver(node_id v, F&& f) const {
    if (v == mobile_) {
      if (candidates_) {
        scratch_.clear();
        candidates_(scratch_);
        for (node_id w : scratch_)
          if (w != v && w < g_->num_nodes() && in_range_(w)) f(w);
        return;
      }
      for (node_id w = 0; w < g_->num_nodes(); ++w)
        if (w != v && in_range_(w)) f(w);
      return;
    }
    for (node_id w : g_->neighbours(v)) f(w);
    if (mobile_ != no_node && in_range_(v)) f(mobile_);
  }
  /// Whether a unicast from v reaches w.
  bool linked(node_id v, node_id w) const {
    if (v == mobile_) return w != v && w < g_->num_nodes() && in_range_(w);
    if (w == mobile_) return in_range_(v);
    return w < g_->num_nodes() && g_->adjacent(v, w);
  }

  void kill(node_id v) {
    if (!alive_[v]) return;
    alive_[v] = 0;
    for (auto it = actuators_.begin(); it != actuators_.end();)
      it = it->first.first == v ? actuators_.erase(it) : std::next(it);
    obs_->on_crash(v);
  }

  /// Timer generations: a firing is valid only if it carries the latest generation for (node, timer).
  std::uint64_t arm_timer(node_id v, timer_id t) { return ++timer_gen_[key(v, t)]; }
  void disarm_timer(node_id v, timer_id t) { ++timer_gen_[key(v, t)]; }
  bool timer_current(node_id v, timer_id t, std::uint64_t gen) const {
    auto it = timer_gen_.find(key(v, t));
    return it != timer_gen_.end() && it->second == gen;
  }
  static std::uint64_t key(node_id v, timer_id t) { return (std::uint64_t(v) << 32) | t; }

  const graph* g_;
  const P* p_;
  Obs* obs_;
  std::vector<state> states_;
  std::vector<char> alive_;
  std::vector<effect<message>> outbox_;
  std::map<std::pair<node_id, frequency>, double> actuators_;
  std::unordered_map<std::uint64_t, std::uint64_t> timer_gen_;
  node_id mobile_ = no_node;
  std::function<bool(node_id)> in_range_;
  candidate_list candidates_;
  mutable std::vector<node_id> scratch_;
};

}  // namespace wsan::detail
