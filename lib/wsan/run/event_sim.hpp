// wsan/run/event_sim.hpp — Driver 2: asynchronous discrete-event simulation.
//
// Every copy of a message (a broadcast makes one per neighbour) gets its own delay from a seeded delay
// model and, optionally, is lost with probability `loss`; links are therefore *not* FIFO. Nodes start at
// their start time (default 0; a per-node skew is settable), a node can crash at a given time (it stops;
// messages reaching it are dropped). Events are ordered by (time, sequence number), so a run is a pure
// function of (graph, program, options, seed). Like simcpp20: step(), run(), run_until(t).
#pragma once

#include <algorithm>  // std::max, std::min, std::stable_sort
#include <functional>  // std::function
#include <optional>    // std::optional
#include <cmath>      // std::isfinite
#include <stdexcept>  // std::invalid_argument
#include <string>     // std::string
#include <vector>     // std::vector

#include "wsan/core/random.hpp"
#include "wsan/run/driver_common.hpp"
#include "wsan/run/event_queue.hpp"

namespace wsan {

/// Per-message delay distribution.
struct delay_model {
  enum class kind { fixed, uniform, exponential } type = kind::fixed;
  double a = 1.0;  ///< fixed: the delay; uniform: lower bound; exponential: the mean
  double b = 1.0;  ///< uniform: upper bound

  static delay_model fixed(double d) { return {kind::fixed, d, d}; }
  static delay_model uniform(double lo, double hi) { return {kind::uniform, lo, hi}; }
  static delay_model exponential(double mean) { return {kind::exponential, mean, mean}; }

  void validate() const {
    if (!std::isfinite(a) || !std::isfinite(b)) throw std::invalid_argument("delay model: parameters must be finite");
    if (type == kind::fixed && !(a >= 0)) throw std::invalid_argument("delay model: fixed delay must be >= 0");
    if (type == kind::uniform && !(a >= 0 && b >= a)) throw std::invalid_argument("delay model: uniform needs 0 <= a <= b");
    if (type == kind::exponential && !(a > 0)) throw std::invalid_argument("delay model: exponential mean must be > 0");
  }
  double sample(rng& r) const {
    switch (type) {
      case kind::fixed: return a;
      case kind::uniform: return r.uniform(a, b);
      case kind::exponential: return r.exponential(a);
    }
    return a;
  }
  std::string describe() const {
    switch (type) {
      case kind::fixed: return "fixed(" + std::to_string(a) + ")";
      case kind::uniform: return "uniform(" + std::to_string(a) + "," + std::to_string(b) + ")";
      case kind::exponential: return "exponential(" + std::to_string(a) + ")";
    }
    return "?";
  }
};

struct async_options {
  delay_model delay = delay_model::uniform(0.5, 1.5);
  double loss = 0.0;        ///< per-copy loss probability in [0, 1)
  std::uint64_t seed = 1;
};

template <node_program P, class Obs = null_observer>
class event_simulator : public detail::driver_base<P, Obs> {
  using base = detail::driver_base<P, Obs>;
  using message = typename P::message;

public:
  event_simulator(const graph& g, const P& p, const async_options& opt, Obs& obs)
      : base(g, p, obs), opt_(opt), rng_(opt.seed), start_(g.num_nodes(), 0.0) {
    opt_.delay.validate();
    if (!(opt_.loss >= 0 && opt_.loss < 1)) throw std::invalid_argument("loss probability must be in [0, 1)");
  }
  /// The simulator keeps references to the graph and the program: temporaries would dangle.
  event_simulator(const graph&&, const P&, const async_options&, Obs&) = delete;
  event_simulator(const graph&, const P&&, const async_options&, Obs&) = delete;

  /// Node v runs on_start at time t (>= 0) instead of 0. Call before the first step.
  void set_start_time(node_id v, double t) {
    check_time(t, "set_start_time");
    if (started_) throw std::logic_error("set_start_time: the simulation has already started");
    start_.at(v) = t;
  }
  /// Scripted runs: `oracle(from, to, msg, now)` gives each copy's arrival time (>= now), or nullopt for
  /// a lost copy, instead of the delay and loss models. Used to replay an explorer counterexample through
  /// this driver (wsan replay). Call before the first step.
  using delivery_oracle = std::function<std::optional<double>(node_id, node_id, const message&, double)>;
  void set_delivery_oracle(delivery_oracle oracle) {
    if (started_) throw std::logic_error("set_delivery_oracle: the simulation has already started");
    oracle_ = std::move(oracle);
  }
  /// Node v crashes at time t (>= 0).
  void crash_at(node_id v, double t) {
    check_time(t, "crash_at");
    if (t < now_) throw std::invalid_argument("crash_at: time " + std::to_string(t) + " is before the current time " + std::to_string(now_));
    if (v >= this->g_->num_nodes()) throw std::out_of_range("crash_at: no node " + std::to_string(v));
    control_.push(t, seq_++, {event_kind::crash, v, 0, 0});
  }

  /// Delivers m to node v, as from v itself, `after` time units from now (never lost): how the world
  /// reports a sensor event (e.g. the UGV's body at a local minimum) to a program.
  void inject(node_id v, const message& m, double after = 0) {
    check_time(after, "inject");
    if (v >= this->g_->num_nodes()) throw std::out_of_range("inject: no node " + std::to_string(v));
    start_once();
    deliveries_q_.push(now_ + after, seq_++, {v, v, m});
  }

  double now() const { return now_; }
  bool quiescent() const { return started_ && pending() == 0; }
  /// Pending events (message copies in flight, timers, crashes, starts not yet run).
  std::size_t pending() const { return deliveries_q_.size() + control_.size() + (start_count_ - next_start_); }

  /// Processes one event; false when there is none left.
  bool step() {
    start_once();
    // The next event is the least (time, seq) of three sources sharing one sequence counter: message
    // copies, timers and crashes, and the start events (generated in order, not stored as events).
    const detail::event_key kd = deliveries_q_.top_key(), kc = control_.top_key(), ks = start_key();
    if (kd == detail::no_event_key && kc == detail::no_event_key && ks == detail::no_event_key) return false;
    ++steps_;
    if (kd < kc && kd < ks) {
      double t = 0;
      const delivery e = deliveries_q_.pop(t);
      advance(t);
      if (!this->alive_[e.to]) { this->obs_->on_drop(e.from, e.to, e.msg); return true; }
      ++deliveries_;
      last_ = now_;
      this->obs_->on_deliver(e.from, e.to, e.msg);
      this->outbox_.clear();
      context<message> ctx(e.to, this->outbox_, this->g_->neighbours(e.to));
      this->p_->on_message(this->states_[e.to], e.from, e.msg, ctx);
      flush(e.to);
      return true;
    }
    if (ks < kc) {
      const node_id v = start_order_.empty() ? node_id(next_start_) : start_order_[next_start_];
      ++next_start_;
      advance(detail::event_key_time(ks));
      if (this->alive_[v]) {
        this->outbox_.clear();
        context<message> ctx(v, this->outbox_, this->g_->neighbours(v));
        this->p_->on_start(this->states_[v], ctx);
        flush(v);
        last_ = now_;
      }
      return true;
    }
    double t = 0;
    const control e = control_.pop(t);
    advance(t);
    if (e.kind == event_kind::crash) { this->kill(e.node); return true; }
    if (!this->alive_[e.node] || !this->timer_current(e.node, e.timer, e.gen)) return true;
    last_ = now_;
    this->obs_->on_timer(e.node, e.timer);
    this->outbox_.clear();
    context<message> ctx(e.node, this->outbox_, this->g_->neighbours(e.node));
    call_on_timer(*this->p_, this->states_[e.node], e.timer, ctx);
    flush(e.node);
    return true;
  }

  /// Runs until no event is left or `max_events` events have been processed.
  run_result run(std::uint64_t max_events = ~std::uint64_t{0}) {
    std::uint64_t k = 0;
    while (k < max_events && step()) ++k;
    return result();
  }

  /// Runs every event with time <= t.
  run_result run_until(double t) {
    start_once();
    while (true) {
      const detail::event_key k = std::min({deliveries_q_.top_key(), control_.top_key(), start_key()});
      if (k == detail::no_event_key || detail::event_key_time(k) > t) break;
      step();
    }
    return result();
  }

  run_result result() const {
    run_result r;
    r.quiescent = pending() == 0;
    r.end_time = last_;
    r.steps = steps_;
    r.deliveries = deliveries_;
    return r;
  }

private:
  static void check_time(double t, const char* what) {
    if (!(t >= 0) || !std::isfinite(t)) throw std::invalid_argument(std::string(what) + ": time must be finite and >= 0, got " + std::to_string(t));
  }

  // Events are kept in two queues and a start schedule, so that a message copy (by far the most
  // events) carries only what a delivery needs: 16 bytes of key plus sender, receiver and message.
  struct delivery {
    node_id from, to;
    message msg;
  };
  enum class event_kind : std::uint8_t { timer, crash };
  struct control {
    event_kind kind;
    node_id node;
    timer_id timer;
    std::uint64_t gen;
  };

  void advance(double t) {
    now_ = t;
    this->obs_->on_time(now_);
  }

  /// Start events are not stored: node v's start has key (start time, base + v), as if all were pushed
  /// in node order at the first step, and they are produced in key order from start_order_ (or in node
  /// order when every start time is the same, which needs no table).
  void start_once() {
    if (started_) return;
    started_ = true;
    start_base_ = seq_;
    const std::size_t n = this->g_->num_nodes();
    seq_ += n;
    start_count_ = n;
    bool same = true;
    for (node_id v = 1; v < n && same; ++v) same = start_[v] == start_[0];
    if (!same) {
      start_order_.resize(n);
      for (node_id v = 0; v < n; ++v) start_order_[v] = v;
      std::stable_sort(start_order_.begin(), start_order_.end(), [&](node_id a, node_id b) { return start_[a] < start_[b]; });
    }
  }
  detail::event_key start_key() const {
    if (next_start_ >= start_count_) return detail::no_event_key;
    const node_id v = start_order_.empty() ? node_id(next_start_) : start_order_[next_start_];
    return detail::make_event_key(start_[v], start_base_ + v);
  }

  /// One copy: lost with probability `loss`, else delayed by a sample of the delay model (RNG draws in
  /// this order, copy by copy in neighbour order; a broadcast is one copy per neighbour).
  void transmit(node_id from, node_id to, const message& m) {
    if (oracle_) {  // scripted: the oracle decides the arrival time, or loss
      const std::optional<double> at = oracle_(from, to, m, now_);
      if (!at) { this->obs_->on_drop(from, to, m); return; }
      if (!(*at >= now_) || !std::isfinite(*at)) throw std::logic_error("delivery oracle: arrival time before now or not finite");
      deliveries_q_.push(*at, seq_++, {from, to, m});
      return;
    }
    if (opt_.loss > 0 && rng_.bernoulli(opt_.loss)) { this->obs_->on_drop(from, to, m); return; }
    deliveries_q_.push(now_ + opt_.delay.sample(rng_), seq_++, {from, to, m});
  }
  void flush(node_id v) {
    for (const auto& e : this->outbox_) {
      this->note_effect(v, e);
      switch (e.kind) {
        case effect_kind::broadcast:
          this->for_each_receiver(v, [&](node_id u) { transmit(v, u, e.msg); });
          break;
        case effect_kind::send:
          if (this->linked(v, e.to)) transmit(v, e.to, e.msg);
          else this->obs_->on_drop(v, e.to, e.msg);
          break;
        case effect_kind::set_timer: {
          const auto gen = this->arm_timer(v, e.timer);
          control_.push(now_ + std::max(0.0, e.value), seq_++, {event_kind::timer, v, e.timer, gen});
          break;
        }
        case effect_kind::cancel_timer: this->disarm_timer(v, e.timer); break;
        default: break;
      }
    }
  }

  async_options opt_;
  rng rng_;
  std::vector<double> start_;
  detail::event_queue<delivery> deliveries_q_;
  detail::event_queue<control> control_;
  std::vector<node_id> start_order_;  ///< nodes by (start time, id) when start times differ
  std::size_t next_start_ = 0, start_count_ = 0;
  std::uint64_t seq_ = 0, start_base_ = 0;  ///< one sequence counter for every event
  delivery_oracle oracle_;
  std::uint64_t steps_ = 0, deliveries_ = 0;
  double now_ = 0, last_ = 0;
  bool started_ = false;
};

}  // namespace wsan
