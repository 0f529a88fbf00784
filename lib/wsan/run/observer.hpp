// wsan/run/observer.hpp — instrumentation for drivers, in the style of Boost.Graph visitors: metrics and
// traces live here, never inside algorithm bodies. An observer derives from null_observer and hides the
// hooks it cares about (static dispatch; no virtual calls on the hot path).
#pragma once

#include <cstdint>      // std::uint64_t
#include <string>       // std::string
#include <string_view>  // std::string_view
#include <tuple>        // std::tuple
#include <vector>       // std::vector

#include "wsan/core/program.hpp"

namespace wsan {

/// Does nothing; the default observer and the base of all others.
struct null_observer {
  template <class M> void on_broadcast(node_id, const M&) {}
  template <class M> void on_send(node_id, node_id, const M&) {}
  template <class M> void on_deliver(node_id, node_id, const M&) {}
  template <class M> void on_drop(node_id, node_id, const M&) {}
  void on_timer(node_id, timer_id) {}
  void on_crash(node_id) {}
  void on_actuate(node_id, frequency, bool, double) {}
  void on_report(node_id, std::string_view, double) {}
  /// A round began (rounds driver) or simulated time advanced to `t` (event simulator).
  void on_time(double) {}
};

/// Counts what the seed counts: messages *sent* per node (a broadcast is one message, §4.1.1.2),
/// deliveries, losses and timer firings, and the time of the last activity.
struct message_counter : null_observer {
  std::vector<std::uint64_t> sent;  ///< per node: broadcasts + unicasts
  std::uint64_t broadcasts = 0, unicasts = 0, deliveries = 0, drops = 0, timers = 0;
  double last_activity = 0, now = 0;

  explicit message_counter(std::size_t n = 0) : sent(n, 0) {}

  template <class M> void on_broadcast(node_id v, const M&) { bump(v); ++broadcasts; }
  template <class M> void on_send(node_id v, node_id, const M&) { bump(v); ++unicasts; }
  template <class M> void on_deliver(node_id, node_id, const M&) { ++deliveries; last_activity = now; }
  template <class M> void on_drop(node_id, node_id, const M&) { ++drops; }
  void on_timer(node_id, timer_id) { ++timers; last_activity = now; }
  void on_time(double t) { now = t; }

  std::uint64_t messages() const { return broadcasts + unicasts; }
  double messages_per_node() const { return sent.empty() ? 0.0 : double(messages()) / double(sent.size()); }

private:
  void bump(node_id v) {
    if (v >= sent.size()) sent.resize(v + 1, 0);
    ++sent[v];
    last_activity = now;
  }
};

/// Records every report(key, value) as (time, node, key, value).
struct report_recorder : null_observer {
  std::vector<std::tuple<double, node_id, std::string, double>> rows;
  double now = 0;
  void on_time(double t) { now = t; }
  void on_report(node_id v, std::string_view k, double x) { rows.emplace_back(now, v, std::string(k), x); }
};

/// Fans every hook out to two observers (compose more by nesting).
template <class A, class B>
struct observer_pair : null_observer {
  A& a;
  B& b;
  observer_pair(A& x, B& y) : a(x), b(y) {}
  template <class M> void on_broadcast(node_id v, const M& m) { a.on_broadcast(v, m); b.on_broadcast(v, m); }
  template <class M> void on_send(node_id v, node_id t, const M& m) { a.on_send(v, t, m); b.on_send(v, t, m); }
  template <class M> void on_deliver(node_id f, node_id t, const M& m) { a.on_deliver(f, t, m); b.on_deliver(f, t, m); }
  template <class M> void on_drop(node_id f, node_id t, const M& m) { a.on_drop(f, t, m); b.on_drop(f, t, m); }
  void on_timer(node_id v, timer_id t) { a.on_timer(v, t); b.on_timer(v, t); }
  void on_crash(node_id v) { a.on_crash(v); b.on_crash(v); }
  void on_actuate(node_id v, frequency f, bool on, double x) { a.on_actuate(v, f, on, x); b.on_actuate(v, f, on, x); }
  void on_report(node_id v, std::string_view k, double x) { a.on_report(v, k, x); b.on_report(v, k, x); }
  void on_time(double t) { a.on_time(t); b.on_time(t); }
};

/// How a run ended.
struct run_result {
  bool quiescent = false;     ///< no message in flight and no timer pending
  double end_time = 0;        ///< rounds driver: last round with activity; simulator: time of the last event
  std::uint64_t steps = 0;    ///< rounds executed, or events processed
  std::uint64_t deliveries = 0;
};

}  // namespace wsan
