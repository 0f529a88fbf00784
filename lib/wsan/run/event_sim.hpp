// wsan/run/event_sim.hpp — Driver 2: asynchronous discrete-event simulation.
//
// Every copy of a message (a broadcast makes one per neighbour) gets its own delay from a seeded delay
// model and, optionally, is lost with probability `loss`; links are therefore *not* FIFO. Nodes start at
// their start time (default 0; a per-node skew is settable), a node can crash at a given time (it stops;
// messages reaching it are dropped). Events are ordered by (time, sequence number), so a run is a pure
// function of (graph, program, options, seed). Like simcpp20: step(), run(), run_until(t).
#pragma once

#include <algorithm>  // std::max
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
    queue_.push(t, {event_kind::crash, v, v, 0, 0, {}});
  }

  /// Delivers m to node v, as from v itself, `after` time units from now (never lost): how the world
  /// reports a sensor event (e.g. the UGV's body at a local minimum) to a program.
  void inject(node_id v, const message& m, double after = 0) {
    check_time(after, "inject");
    if (v >= this->g_->num_nodes()) throw std::out_of_range("inject: no node " + std::to_string(v));
    start_once();
    queue_.push(now_ + after, {event_kind::deliver, v, v, 0, 0, m});
  }

  double now() const { return now_; }
  bool quiescent() const { return started_ && queue_.empty(); }
  /// Pending events (message copies in flight, timers, crashes, starts not yet run).
  std::size_t pending() const { return queue_.size(); }

  /// Processes one event; false when there is none left.
  bool step() {
    start_once();
    if (queue_.empty()) return false;
    double t = 0;
    const event e = queue_.pop(t);
    now_ = t;
    this->obs_->on_time(now_);
    ++steps_;
    switch (e.kind) {
      case event_kind::start:
        if (this->alive_[e.to]) {
          this->outbox_.clear();
          context<message> ctx(e.to, this->outbox_, this->g_->neighbours(e.to));
          this->p_->on_start(this->states_[e.to], ctx);
          flush(e.to);
          last_ = now_;
        }
        break;
      case event_kind::deliver:
        if (!this->alive_[e.to]) { this->obs_->on_drop(e.from, e.to, e.msg); break; }
        ++deliveries_;
        last_ = now_;
        this->obs_->on_deliver(e.from, e.to, e.msg);
        {
          this->outbox_.clear();
          context<message> ctx(e.to, this->outbox_, this->g_->neighbours(e.to));
          this->p_->on_message(this->states_[e.to], e.from, e.msg, ctx);
          flush(e.to);
        }
        break;
      case event_kind::timer:
        if (!this->alive_[e.to] || !this->timer_current(e.to, e.timer, e.gen)) break;
        last_ = now_;
        this->obs_->on_timer(e.to, e.timer);
        {
          this->outbox_.clear();
          context<message> ctx(e.to, this->outbox_, this->g_->neighbours(e.to));
          call_on_timer(*this->p_, this->states_[e.to], e.timer, ctx);
          flush(e.to);
        }
        break;
      case event_kind::crash: this->kill(e.to); break;
    }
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
    while (!queue_.empty() && queue_.top_time() <= t) step();
    return result();
  }

  run_result result() const {
    run_result r;
    r.quiescent = queue_.empty();
    r.end_time = last_;
    r.steps = steps_;
    r.deliveries = deliveries_;
    return r;
  }

private:
  static void check_time(double t, const char* what) {
    if (!(t >= 0) || !std::isfinite(t)) throw std::invalid_argument(std::string(what) + ": time must be finite and >= 0, got " + std::to_string(t));
  }

  enum class event_kind : std::uint8_t { start, deliver, timer, crash };
  struct event {  // the time and the (time, seq) order are kept by the queue
    event_kind kind;
    node_id from, to;
    timer_id timer;
    std::uint64_t gen;
    message msg;
  };

  void start_once() {
    if (started_) return;
    started_ = true;
    for (node_id v = 0; v < this->g_->num_nodes(); ++v) queue_.push(start_[v], {event_kind::start, v, v, 0, 0, {}});
  }

  /// One copy: lost with probability `loss`, else delayed by a sample of the delay model (RNG draws in
  /// this order, copy by copy in neighbour order; a broadcast is one copy per neighbour).
  void transmit(node_id from, node_id to, const message& m) {
    if (oracle_) {  // scripted: the oracle decides the arrival time, or loss
      const std::optional<double> at = oracle_(from, to, m, now_);
      if (!at) { this->obs_->on_drop(from, to, m); return; }
      if (!(*at >= now_) || !std::isfinite(*at)) throw std::logic_error("delivery oracle: arrival time before now or not finite");
      queue_.push(*at, {event_kind::deliver, from, to, 0, 0, m});
      return;
    }
    if (opt_.loss > 0 && rng_.bernoulli(opt_.loss)) { this->obs_->on_drop(from, to, m); return; }
    queue_.push(now_ + opt_.delay.sample(rng_), {event_kind::deliver, from, to, 0, 0, m});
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
          queue_.push(now_ + std::max(0.0, e.value), {event_kind::timer, v, v, e.timer, gen, {}});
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
  detail::event_queue<event> queue_;
  delivery_oracle oracle_;
  std::uint64_t steps_ = 0, deliveries_ = 0;
  double now_ = 0, last_ = 0;
  bool started_ = false;
};

}  // namespace wsan
