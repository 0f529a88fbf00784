// wsan/run/rounds.hpp — Driver 1: synchronous rounds (the seed's "simplified model", §4.1.1.2).
//
// Round 0 runs on_start at every alive node in id order. A message sent in round k is delivered at the
// start of round k+1; within a round, messages are delivered in the order they were sent (senders in id
// order, each sender's effects in outbox order), a broadcast to the sender's neighbours in ascending id.
// After the deliveries of round k, timers due in round k fire in (node, timer) order. A timer set with
// delay d in round k is due in round k + max(1, ceil(d)). The run is quiescent when nothing is in flight
// and no timer is pending. Complexity per round: O(deliveries + effects).
#pragma once

#include <algorithm>  // std::sort, std::max
#include <cmath>    // std::ceil
#include <map>      // std::map
#include <stdexcept>  // std::out_of_range
#include <string>     // std::to_string
#include <vector>   // std::vector

#include "wsan/run/driver_common.hpp"

namespace wsan {

template <node_program P, class Obs = null_observer>
class round_driver : public detail::driver_base<P, Obs> {
  using base = detail::driver_base<P, Obs>;
  using message = typename P::message;

public:
  round_driver(const graph& g, const P& p, Obs& obs) : base(g, p, obs) {}
  /// The driver keeps references to the graph and the program: temporaries would dangle.
  round_driver(const graph&&, const P&, Obs&) = delete;
  round_driver(const graph&, const P&&, Obs&) = delete;

  /// Node v stops at the start of round r (before any delivery of that round).
  void crash_at(node_id v, std::uint64_t round) { crashes_[round].push_back(v); }

  /// Runs until quiescent or until `max_rounds` rounds after round 0 have run.
  run_result run(std::uint64_t max_rounds) {
    run_result r;
    if (!started_) {
      started_ = true;
      this->obs_->on_time(0);
      apply_crashes(0);
      for (node_id v = 0; v < this->g_->num_nodes(); ++v) {
        if (!this->alive_[v]) continue;
        this->outbox_.clear();
        context<message> ctx(v, this->outbox_, this->g_->neighbours(v));
        this->p_->on_start(this->states_[v], ctx);
        flush(v);
      }
      last_active_ = 0;
    }
    while (!quiescent() && round_ < max_rounds) {
      ++round_;
      this->obs_->on_time(double(round_));
      apply_crashes(round_);
      current_.swap(next_);
      next_.clear();
      bool active = !current_.empty();
      for (const auto& f : current_) {
        if (f.to == no_node) {
          this->for_each_receiver(f.from, [&](node_id v) { deliver(f.from, v, f.msg); });
        } else if (f.from == f.to ? injected(f) : this->linked(f.from, f.to)) {
          deliver(f.from, f.to, f.msg);
        } else {
          this->obs_->on_drop(f.from, f.to, f.msg);
        }
      }
      if (auto it = timers_.find(round_); it != timers_.end()) {
        auto due = std::move(it->second);
        timers_.erase(it);
        std::sort(due.begin(), due.end());
        for (const auto& t : due) {
          if (!this->alive_[t.node] || !this->timer_current(t.node, t.timer, t.gen)) continue;
          active = true;
          this->obs_->on_timer(t.node, t.timer);
          this->outbox_.clear();
          context<message> ctx(t.node, this->outbox_, this->g_->neighbours(t.node));
          call_on_timer(*this->p_, this->states_[t.node], t.timer, ctx);
          flush(t.node);
        }
      }
      if (active) last_active_ = round_;
    }
    r.quiescent = quiescent();
    r.end_time = double(last_active_);
    r.steps = round_;
    r.deliveries = deliveries_;
    return r;
  }

  std::uint64_t round() const { return round_; }

  /// Delivers m to node v, as from v itself, at the start of the next round: how the world reports a
  /// sensor event (e.g. the UGV's body at a local minimum) to a program.
  void inject(node_id v, const message& m) {
    if (v >= this->g_->num_nodes()) throw std::out_of_range("inject: no node " + std::to_string(v));
    next_.push_back({v, v, m, true});
  }
  bool quiescent() const { return next_.empty() && timers_.empty(); }

private:
  struct in_flight {
    node_id from, to;  // to == no_node: broadcast
    message msg;
    bool injected = false;  // from inject(): delivered although from == to
  };
  static bool injected(const in_flight& f) { return f.injected; }
  struct timer_entry {
    node_id node;
    timer_id timer;
    std::uint64_t gen;
    bool operator<(const timer_entry& o) const { return node != o.node ? node < o.node : timer < o.timer; }
  };

  void apply_crashes(std::uint64_t r) {
    if (auto it = crashes_.find(r); it != crashes_.end())
      for (node_id v : it->second) this->kill(v);
  }

  void deliver(node_id from, node_id to, const message& m) {
    if (!this->alive_[to]) { this->obs_->on_drop(from, to, m); return; }
    ++deliveries_;
    this->obs_->on_deliver(from, to, m);
    this->outbox_.clear();
    context<message> ctx(to, this->outbox_, this->g_->neighbours(to));
    this->p_->on_message(this->states_[to], from, m, ctx);
    flush(to);
  }

  void flush(node_id v) {
    for (const auto& e : this->outbox_) {
      this->note_effect(v, e);
      switch (e.kind) {
        case effect_kind::broadcast: next_.push_back({v, no_node, e.msg}); break;
        case effect_kind::send: next_.push_back({v, e.to, e.msg}); break;
        case effect_kind::set_timer: {
          const auto gen = this->arm_timer(v, e.timer);
          const auto d = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(e.value)));
          timers_[round_ + d].push_back({v, e.timer, gen});
          break;
        }
        case effect_kind::cancel_timer: this->disarm_timer(v, e.timer); prune_timers(); break;
        default: break;
      }
    }
  }

  /// Drops stale timer entries so that `quiescent()` is exact after cancellations.
  void prune_timers() {
    for (auto it = timers_.begin(); it != timers_.end();) {
      auto& vec = it->second;
      std::erase_if(vec, [&](const timer_entry& t) { return !this->timer_current(t.node, t.timer, t.gen); });
      it = vec.empty() ? timers_.erase(it) : std::next(it);
    }
  }

  std::vector<in_flight> current_, next_;
  std::map<std::uint64_t, std::vector<timer_entry>> timers_;
  std::map<std::uint64_t, std::vector<node_id>> crashes_;
  std::uint64_t round_ = 0, last_active_ = 0, deliveries_ = 0;
  bool started_ = false;
};

}  // namespace wsan
