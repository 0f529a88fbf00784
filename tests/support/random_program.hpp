// tests/support/random_program.hpp — small random node programs nobody hand-picked, for the differential
// campaign that checks every reduction of the explorer against the unreduced search
// (tests/test_explorer_soundness.cpp; proofs/explorer.md, "Differential campaign").
//
// A program is drawn from a seed: a local state (a level s in 0..S-1, a step counter, and optionally the
// name of the node it first heard from), message kinds 0..M-1 (optionally carrying a node name), and
// tables indexed by (node class, s, message kind or timer) that give the next level and up to two effects
// (broadcast, send back to the sender, send to the remembered node, set a timer, cancel a timer).
//
// Template switches say which traits the program declares, and the generator makes each declaration true
// by construction:
// - Monotone (declares ignored_messages_stay_ignored): a message is ignored exactly when s >= θ(c, m), and
//   s never decreases, so an ignored message stays ignored. Useful deliveries raise s: finite runs.
// - !Monotone: arbitrary next levels; each node handles at most `max_steps` messages (a step counter in the
//   state), after which it ignores every message — finite runs, no declaration.
// - Symmetric (declares symmetric_under_automorphisms, node_class = "node 0 or not"): the tables depend on
//   the class only, and when the state or messages hold node names the program renames them.
// - RecordSender: the state holds a node name (`heard`) and messages carry one (`origin`).
// Timers may re-arm themselves without progress when `may_loop` is set: then runs can be infinite, and the
// campaign compares termination verdicts too.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "wsan/core/program.hpp"
#include "wsan/core/value_hash.hpp"

namespace wsan::testing {

struct random_program_spec {
  std::uint64_t seed = 1;
  unsigned levels = 3;        ///< S
  unsigned kinds = 2;         ///< M
  unsigned timers = 2;        ///< timer ids 0..timers-1 (0: no timers)
  unsigned max_steps = 3;     ///< !Monotone: messages a node handles before it ignores all
  bool may_loop = false;      ///< timers may re-arm without progress (infinite runs possible)
  bool timed_delays = false;  ///< delays 1 or 2 (timed mode), else 1
  std::string describe() const {
    return "seed=" + std::to_string(seed) + " S=" + std::to_string(levels) + " M=" + std::to_string(kinds) + " timers=" + std::to_string(timers) +
           " max_steps=" + std::to_string(max_steps) + (may_loop ? " may_loop" : "");
  }
};

/// IgnoresSender: no reply effects (replies go to the sender) and no recorded sender, and the program
/// declares handler_ignores_sender, for the explorer's per-destination bags.
template <bool Monotone, bool Symmetric, bool RecordSender, bool IgnoresSender = false>
class random_program {
  static_assert(!(IgnoresSender && RecordSender), "random_program: a program that records its sender reads it");

public:
  struct state {
    std::uint8_t s = 0;
    std::uint8_t steps = 0;
    node_id heard = no_node;
    friend bool operator==(const state&, const state&) = default;
    friend std::uint64_t hash_value(const state& x) { return hash_fields(x); }
  };
  struct message {
    std::uint8_t kind = 0;
    node_id origin = no_node;
    friend bool operator==(const message&, const message&) = default;
    friend std::uint64_t hash_value(const message& m) { return hash_fields(m); }
  };
  static constexpr bool ignored_messages_stay_ignored = Monotone;
  static constexpr bool symmetric_under_automorphisms = Symmetric;
  static constexpr bool values_hold_no_node_ids = Symmetric && !RecordSender;
  static constexpr bool handler_ignores_sender = IgnoresSender;

  enum class fx : std::uint8_t { none, broadcast, reply, to_heard, set_timer, cancel_timer };
  struct effect_spec {
    fx what = fx::none;
    std::uint8_t arg = 0;  ///< message kind or timer id
    std::uint8_t delay = 1;
  };
  struct entry {
    bool ignore = false;  ///< the handler does nothing
    std::uint8_t next = 0;
    std::array<effect_spec, 2> effects{};
  };

  explicit random_program(const random_program_spec& spec) : spec_(spec) {
    std::mt19937_64 rng(spec.seed * 0x9E3779B97F4A7C15ull + 17);
    auto pick = [&](unsigned k) { return unsigned(rng() % k); };
    const unsigned S = spec.levels, M = spec.kinds, T = spec.timers;
    auto effect = [&](bool allow_timer_set) {
      effect_spec e;
      const unsigned r = pick(10);
      if (r < 3) e = {fx::broadcast, std::uint8_t(pick(M)), 1};
      else if (r < 5) e = {IgnoresSender ? fx::broadcast : fx::reply, std::uint8_t(pick(M)), 1};
      else if (r < 6 && RecordSender) e = {fx::to_heard, std::uint8_t(pick(M)), 1};
      else if (r < 8 && T > 0 && allow_timer_set) e = {fx::set_timer, std::uint8_t(pick(T)), std::uint8_t(spec.timed_delays ? 1 + pick(2) : 1)};
      else if (r < 9 && T > 0) e = {fx::cancel_timer, std::uint8_t(pick(T)), 1};
      return e;
    };
    if (S < 2 || S > max_levels || M < 1 || M > max_kinds || T > max_timers) throw std::invalid_argument("random_program: levels 2..6, kinds 1..3, timers 0..3");
    for (unsigned c = 0; c < classes; ++c) {
      for (unsigned m = 0; m < M; ++m) theta_[c][m] = 1 + pick(S - 1);  // 1..S-1
      start_[c].next = std::uint8_t(pick(2));
      start_[c].effects = {effect(true), effect(true)};
      for (unsigned s = 0; s < S; ++s) {
        // Messages: monotone tables ignore kind m exactly from a threshold on.
        for (unsigned m = 0; m < M; ++m) {
          entry e;
          if constexpr (Monotone) {
            e.ignore = s >= theta_[c][m];
            if (!e.ignore) e.next = std::uint8_t(s + 1 + pick(S - 1 - s));
          } else {
            e.ignore = pick(5) == 0;
            e.next = std::uint8_t(pick(S));
          }
          if (!e.ignore) e.effects = {effect(true), pick(3) == 0 ? effect(true) : effect_spec{}};
          on_msg_[c][s][m] = e;
        }
        // Timers: progress (monotone: never down); without may_loop a timer is re-armed only with progress.
        for (unsigned t = 0; t < T; ++t) {
          entry e;
          e.next = Monotone ? std::uint8_t(s + pick(S - s)) : std::uint8_t(pick(S));
          const bool progress = e.next > s;
          e.effects = {effect(progress || spec.may_loop), pick(3) == 0 ? effect(progress || spec.may_loop) : effect_spec{}};
          if (spec.may_loop && !progress && pick(2) == 0) e.effects[0] = {fx::set_timer, std::uint8_t(t), 1};  // re-arms itself: a loop
          on_timer_[c][s][t] = e;
        }
      }
    }
  }

  /// Node classes: node 0 is special (like an initiator or a target); the rest are alike. A program that
  /// is not Symmetric uses v mod 3 instead, so its tables depend on names.
  std::uint64_t node_class(node_id v) const { return v == 0 ? 1 : 0; }

  state initial_state(node_id) const { return {}; }

  void on_start(state& x, context<message>& ctx) const {
    const entry& e = start_[cls(ctx.self())];
    x.s = e.next;
    run(e, x, no_node, ctx);
  }
  void on_message(state& x, node_id from, const message& m, context<message>& ctx) const {
    if constexpr (!Monotone) {
      if (x.steps >= spec_.max_steps) return;
    }
    const entry& e = on_msg_[cls(ctx.self())][x.s][m.kind % spec_.kinds];
    if (e.ignore) return;
    if constexpr (!Monotone) ++x.steps;
    if constexpr (RecordSender) {
      // The first useful message names a node: its origin's (the sender's self, or whom the sender
      // heard from) for odd kinds, the sender for even kinds.
      if (x.heard == no_node) x.heard = (m.kind & 1) && m.origin != no_node ? m.origin : from;
    }
    x.s = e.next;
    run(e, x, from, ctx);
  }
  void on_timer(state& x, timer_id t, context<message>& ctx) const {
    if (spec_.timers == 0) return;
    const entry& e = on_timer_[cls(ctx.self())][x.s][t % spec_.timers];
    x.s = e.next;
    run(e, x, no_node, ctx);
  }

  state rename(const state& x, std::span<const node_id> perm) const
    requires RecordSender
  {
    state y = x;
    if (y.heard != no_node) y.heard = perm[y.heard];
    return y;
  }
  message rename(const message& m, std::span<const node_id> perm) const
    requires RecordSender
  {
    message y = m;
    if (y.origin != no_node) y.origin = perm[y.origin];
    return y;
  }

  const random_program_spec& spec() const { return spec_; }

private:
  static constexpr unsigned classes = 3;
  static constexpr unsigned max_levels = 6, max_kinds = 3, max_timers = 3;
  unsigned cls(node_id v) const { return Symmetric ? unsigned(node_class(v)) : unsigned(v % 3); }

  void run(const entry& e, const state& x, node_id from, context<message>& ctx) const {
    const node_id origin = RecordSender ? ((x.s & 1) && x.heard != no_node ? x.heard : ctx.self()) : no_node;
    for (const auto& f : e.effects) {
      switch (f.what) {
        case fx::none: break;
        case fx::broadcast: ctx.broadcast({f.arg, origin}); break;
        case fx::reply: if (from != no_node) ctx.send(from, {f.arg, origin}); break;
        case fx::to_heard: if (x.heard != no_node) ctx.send(x.heard, {f.arg, origin}); break;
        case fx::set_timer: ctx.set_timer(f.arg, f.delay); break;
        case fx::cancel_timer: ctx.cancel_timer(f.arg); break;
      }
    }
  }

  random_program_spec spec_;
  entry start_[classes]{};
  entry on_msg_[classes][max_levels][max_kinds]{};
  entry on_timer_[classes][max_levels][max_timers]{};
  unsigned theta_[classes][max_kinds]{};
};

}  // namespace wsan::testing
