// wsan/core/program.hpp — the node-program concept (DESIGN.md, "the one idea"; dissertation Algorithm 4).
//
// A node program is a pure, deterministic state machine. It is a const object P (parameters and each
// node's *local* knowledge, e.g. "am I a target") plus a per-node value type P::state. Drivers call
//   P::state s = p.initial_state(id);
//   p.on_start(s, ctx);  p.on_message(s, from, msg, ctx);  p.on_timer(s, timer, ctx);
// and the program answers only by recording effects in the context's outbox: broadcast, send,
// set_timer, cancel_timer, actuate_on/off, report. It owns no clock, socket, RNG or thread, and the
// context exposes no coordinate, distance or world: a node learns about the world only through messages
// and sensor readings. The same program therefore runs unchanged under synchronous rounds
// (run/rounds.hpp), the discrete-event simulator (run/event_sim.hpp), the interleaving explorer, and the
// hardware adapter.
//
// States and messages are values: equality-comparable and hashable through an ADL `hash_value(x)`
// returning std::uint64_t, so that an explorer can fingerprint global states.
#pragma once

#include <concepts>     // std::equality_comparable, std::same_as
#include <cstdint>      // std::uint64_t
#include <span>         // std::span
#include <stdexcept>    // std::logic_error
#include <string>       // std::to_string
#include <string_view>  // std::string_view
#include <vector>       // std::vector

#include "wsan/core/topology.hpp"

namespace wsan {

/// Timer name chosen by the program (re-arming a timer replaces its pending firing).
using timer_id = std::uint32_t;
/// Actuation frequency index f_k, k in {0,1,2} (Assumption 1).
using frequency = std::uint8_t;

enum class effect_kind : std::uint8_t { broadcast, send, set_timer, cancel_timer, actuate_on, actuate_off, report };

/// One effect recorded by a handler. `delay` is in the driver's time unit (rounds or seconds).
template <class Msg>
struct effect {
  effect_kind kind;
  node_id to = no_node;      ///< send
  timer_id timer = 0;        ///< set_timer / cancel_timer
  frequency freq = 0;        ///< actuate_on / actuate_off
  double value = 0;          ///< set_timer: delay; actuate_on: amplitude a; report: the value
  std::string_view key{};    ///< report: the key (must be a string literal or otherwise outlive the run)
  Msg msg{};                 ///< broadcast / send
};

/// The only window a node program has on the world: its own id, its radio, its timers, its actuator.
template <class Msg>
class context {
public:
  context(node_id self, std::vector<effect<Msg>>& out, std::span<const node_id> neighbours = {}) : self_(self), out_(&out), neighbours_(neighbours) {}

  node_id self() const { return self_; }
  /// The node's neighbours in the communication graph, as a neighbour-discovery phase would give them
  /// (alive or not; sorted by id). Names only, never positions or distances. Empty for a mobile node (the
  /// UGV, whose neighbourhood changes as it moves) and where a driver grants no such knowledge. A program
  /// that declares symmetry must not depend on the order of this list.
  std::span<const node_id> neighbours() const { return neighbours_; }

  /// One radio transmission heard by every alive neighbour within r_c (counts as one message).
  void broadcast(const Msg& m) { out_->push_back(effect<Msg>{effect_kind::broadcast, no_node, 0, 0, 0, {}, m}); }
  /// A unicast to neighbour `to` (delivered only if `to` is a neighbour; otherwise lost).
  void send(node_id to, const Msg& m) { out_->push_back(effect<Msg>{effect_kind::send, to, 0, 0, 0, {}, m}); }
  /// Fires on_timer(t) after `delay` (> 0); re-arming t replaces the pending firing.
  void set_timer(timer_id t, double delay) { out_->push_back(effect<Msg>{effect_kind::set_timer, no_node, t, 0, delay, {}, {}}); }
  void cancel_timer(timer_id t) { out_->push_back(effect<Msg>{effect_kind::cancel_timer, no_node, t, 0, 0, {}, {}}); }
  /// Starts emitting the actuation signal at frequency f with amplitude a (Eq. 3.1).
  void actuate_on(frequency f, double amplitude = 1.0) {
    out_->push_back(effect<Msg>{effect_kind::actuate_on, no_node, 0, f, amplitude, {}, {}});
  }
  void actuate_off(frequency f) { out_->push_back(effect<Msg>{effect_kind::actuate_off, no_node, 0, f, 0, {}, {}}); }
  /// A named observation for the experimenter (never read back by programs).
  void report(std::string_view key, double value) { out_->push_back(effect<Msg>{effect_kind::report, no_node, 0, 0, value, key, {}}); }

private:
  node_id self_;
  std::vector<effect<Msg>>* out_;
  std::span<const node_id> neighbours_;
};

/// Program composition: replays the effects a sub-program recorded in its own outbox on the outer
/// context, its messages mapped by `wrap` (e.g. into the outer program's message variant).
template <class SubMsg, class Msg, class Wrap>
void forward_effects(const std::vector<effect<SubMsg>>& out, context<Msg>& ctx, Wrap wrap) {
  for (const auto& e : out) {
    switch (e.kind) {
      case effect_kind::broadcast: ctx.broadcast(wrap(e.msg)); break;
      case effect_kind::send: ctx.send(e.to, wrap(e.msg)); break;
      case effect_kind::set_timer: ctx.set_timer(e.timer, e.value); break;
      case effect_kind::cancel_timer: ctx.cancel_timer(e.timer); break;
      case effect_kind::actuate_on: ctx.actuate_on(e.freq, e.value); break;
      case effect_kind::actuate_off: ctx.actuate_off(e.freq); break;
      case effect_kind::report: ctx.report(e.key, e.value); break;
    }
  }
}

/// Values the explorer can fingerprint: equality plus an ADL `hash_value(const T&) -> uint64`.
template <class T>
concept hashable_value = std::equality_comparable<T> && std::copyable<T> && requires(const T& t) {
  { hash_value(t) } -> std::convertible_to<std::uint64_t>;
};

/// Parts of the concept, named so that a failed check says which member is missing.
template <class P>
concept has_state_and_message_types = requires {
  typename P::state;
  typename P::message;
};
template <class P>
concept has_initial_state = requires(const P& p) {
  { p.initial_state(node_id{}) } -> std::same_as<typename P::state>;
};
template <class P>
concept has_on_start = requires(const P& p, typename P::state& s, context<typename P::message>& ctx) { p.on_start(s, ctx); };
template <class P>
concept has_on_message = requires(const P& p, typename P::state& s, context<typename P::message>& ctx, node_id from, const typename P::message& m) {
  p.on_message(s, from, m, ctx);
};
/// on_timer is optional: a program without timers need not write one.
template <class P>
concept has_on_timer = requires(const P& p, typename P::state& s, context<typename P::message>& ctx, timer_id t) { p.on_timer(s, t, ctx); };

/// The node-program concept: state and message types, initial_state, on_start and on_message (on_timer
/// optional), with hashable, equality-comparable states and messages. `check_node_program<P>()` turns a
/// failure into a message naming the missing member.
template <class P>
concept node_program = has_state_and_message_types<P> && has_initial_state<P> && has_on_start<P> && has_on_message<P> &&
                       hashable_value<typename P::state> && hashable_value<typename P::message>;

/// static_asserts, one per requirement of node_program, each naming what is missing; returns true.
/// Write `static_assert(wsan::check_node_program<my_program>());` next to a program.
template <class P>
consteval bool check_node_program() {
  static_assert(has_state_and_message_types<P>, "node program: needs member types P::state and P::message");
  if constexpr (has_state_and_message_types<P>) {
    static_assert(has_initial_state<P>, "node program: needs `state initial_state(node_id) const`");
    static_assert(has_on_start<P>, "node program: needs `void on_start(state&, context<message>&) const`");
    static_assert(has_on_message<P>, "node program: needs `void on_message(state&, node_id from, const message&, context<message>&) const`");
    static_assert(std::equality_comparable<typename P::state> && std::equality_comparable<typename P::message>,
                  "node program: state and message need operator== (e.g. `friend bool operator==(const state&, const state&) = default;`)");
    static_assert(hashable_value<typename P::state>, "node program: state needs an ADL `std::uint64_t hash_value(const state&)` (wsan::hash_fields derives one)");
    static_assert(hashable_value<typename P::message>, "node program: message needs an ADL `std::uint64_t hash_value(const message&)` (wsan::hash_fields derives one)");
  }
  return true;
}

/// Calls p.on_timer, or, for a program without one, reports the impossible: a timer it never set fired.
template <class P>
void call_on_timer(const P& p, typename P::state& s, timer_id t, context<typename P::message>& ctx) {
  if constexpr (has_on_timer<P>) p.on_timer(s, t, ctx);
  else throw std::logic_error("node program without on_timer: timer " + std::to_string(t) + " fired (it set a timer it cannot handle)");
}

/// 64-bit mixing used by hash_value implementations (splitmix64 finaliser + combine).
inline std::uint64_t hash_mix(std::uint64_t h, std::uint64_t v) {
  std::uint64_t z = h ^ (v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2));
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace wsan
