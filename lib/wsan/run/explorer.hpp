// wsan/run/explorer.hpp — driver 3: the exhaustive interleaving explorer (explicit-state model checking of
// node programs, in the manner of Stateright's ActorModel; DESIGN.md).
//
// For a small network it runs the very node program the simulators run under *every* order of events the
// network semantics allows, checks named properties in every reachable state, and returns either a proof
// for that network (verdict `holds`), the shortest counterexample (BFS), or an honest partial result
// (`bound`: a state, depth, memory or time limit was hit before the space was exhausted).
//
// Model (decisions, each tested):
// - Start: every alive node runs on_start before any other event. Starts only touch their own node and
//   add messages, so their order does not matter (as in the drivers: start at t = 0, delays > 0).
// - Actions: deliver an in-flight message copy to its receiver; fire a pending timer (untimed: a timer
//   may fire at any point after it is set, i.e. timers race with every message); optionally drop a copy
//   (`lossy`, at most `max_drops` in a run), duplicate a copy (at most `max_duplicates` in a run) and crash an alive node (at most
//   `max_crashes`). A broadcast puts one copy per alive neighbour in flight; a send to a non-neighbour and
//   messages to a crashed node are discarded.
// - Semantics: `unordered` — any in-flight copy may be delivered next (a multiset; identical copies give
//   one action); `fifo` — per directed link, copies are delivered in send order (only link heads are
//   deliverable; loss may drop any copy). Loss is indistinguishable from an unbounded delay for
//   properties checked at quiescence *only if* the program does not depend on the copy arriving; for
//   Algorithm 2 it is not (a lost copy can leave a level too high), so `lossy` finds counterexamples.
// - State: node states, alive flags, the in-flight multiset (fifo: per-link sequences), pending timers,
//   active actuators, crash and duplicate counters. It is identified by a 128-bit fingerprint that is a
//   *sum* of per-component hashes, so it does not depend on the order in which the multiset is stored.
//   Only fingerprints are kept for visited states (like SPIN's hash-compact): the probability that two
//   distinct states collide among N visited is about N²/2¹²⁹ for ideal hashing, *plus* the chance that
//   the program's 64-bit hash_value maps two distinct node states or messages alike (each component
//   enters through it). `check_fingerprints` keeps full states and compares them on every hit; derive
//   hash_value with wsan::hash_fields so that no member is forgotten.
// - Quiescent state: nothing in flight and no pending timer (a terminal state of the transition system).
// - Termination (no infinite run) is checked in DFS: a transition back to a state on the DFS stack is a
//   cycle, i.e. a run that never ends. BFS reports `termination=unchecked`.
// Parts, each readable alone: run/explorer_model.hpp (the vocabulary: options, actions, states,
// properties, results), this file (the transition system, fingerprints, BFS and DFS with the reductions
// noop, tick-order and symmetry), run/explorer_dpor.hpp (the reductions dpor and sleep),
// run/explorer_liveness.hpp (eventually, leads-to), run/explorer_replay.hpp (replay through the event
// simulator).
#pragma once

#include <atomic>      // std::atomic
#include <algorithm>   // std::find, std::sort, std::stable_sort, std::reverse, std::max, std::min
#include <array>       // std::array
#include <bit>         // std::countr_zero
#include <tuple>       // std::tuple
#include <chrono>      // std::chrono::steady_clock
#include <cmath>       // std::ceil
#include <cstddef>     // std::ptrdiff_t
#include <cstdint>     // std::uint64_t, std::uint32_t
#include <cstdlib>     // std::getenv
#include <stdexcept>   // std::logic_error
#include <deque>       // std::deque
#include <functional>  // std::function
#include <iterator>    // std::back_inserter
#include <memory>      // std::unique_ptr
#include <numeric>     // std::iota
#include <unordered_map>  // std::unordered_map
#include <optional>    // std::optional
#include <set>         // std::set
#include <span>        // std::span
#include <string>      // std::string
#include <string_view>  // std::string_view
#include <unordered_set>  // std::unordered_set
#include <utility>     // std::pair, std::move
#include <vector>      // std::vector

#include "wsan/core/graph6.hpp"  // automorphisms, for symmetry reduction
#include "wsan/core/program.hpp"
#include "wsan/run/explorer_model.hpp"   // options, actions, states, properties, results
#include "wsan/run/explorer_replay.hpp"  // replay_through_simulator (kept here for the users of this header)
#include "wsan/core/topology.hpp"

namespace wsan {

namespace detail {
template <node_program P>
class dpor_search;  // run/explorer_dpor.hpp
template <node_program P>
class liveness_search;  // run/explorer_liveness.hpp
template <node_program P>
class random_search;  // run/explorer_random.hpp
}  // namespace detail

/// Insertions allowed between two checks of --max-memory-mib before a table's growth must be counted
/// (every search checks before each action, so one would do; the margin costs nothing on large tables).
inline constexpr std::size_t explorer_growth_margin = 4096;

template <node_program P>
class explorer {
public:
  using message = typename P::message;
  using gstate = global_state<P>;
  using action = explore_action<message>;
  using property = explore_property<P>;
  using result = explore_result<P>;

  static_assert(!declares_symmetry_flag<P> || declares_no_node_ids<P> || renames_node_ids<P>,
                "explorer: the program declares symmetric_under_automorphisms but neither declares "
                "values_hold_no_node_ids = true nor renames node ids (state rename(const state&, std::span<const node_id>) "
                "and message rename(const message&, std::span<const node_id>)); symmetry would be unsound for a "
                "state or message that holds a node name");

  /// The explorer keeps a copy of the program and a reference to the graph, which must outlive it (an
  /// explorer of a temporary graph does not compile).
  explorer(const graph& g, P p, explore_options opt = {}, std::span<const char> dead = {})
      : g_(&g), p_(std::move(p)), opt_(opt) {
    if (const char* e = std::getenv("WSAN_EXPLORE_CHECK_FINGERPRINTS"); e && *e && std::string_view(e) != "0") opt_.check_fingerprints = true;
    dead_.assign(dead.begin(), dead.end());
    if (opt_.reduction == explore_reduction::noop && !declares_ignored_messages_stay_ignored<P>)
      throw std::invalid_argument("explorer: reduction noop needs a program that declares ignored_messages_stay_ignored");
    if (opt_.reduction == explore_reduction::noop && opt_.max_duplicates > 0)
      throw std::invalid_argument("explorer: reduction noop cannot be combined with duplicates (a skipped copy could be duplicated)");
    if (opt_.timed && opt_.delta == 0) throw std::invalid_argument("explorer: timed mode needs delta >= 1");
    if (opt_.timers_at_quiescence && opt_.timed) throw std::invalid_argument("explorer: timers at quiescence is an untimed model (timed mode has its own clock)");
    if (opt_.timers_at_quiescence && (opt_.reduction == explore_reduction::dpor || opt_.reduction == explore_reduction::sleep))
      throw std::invalid_argument("explorer: reductions dpor and sleep assume deliveries to different nodes commute, which timers at quiescence breaks");
    if (opt_.reduction == explore_reduction::tick_order && !opt_.timed)
      throw std::invalid_argument("explorer: reduction tick-order needs timed mode (untimed, events of one node can enable events of another at once)");
    if (opt_.reduction == explore_reduction::dpor || opt_.reduction == explore_reduction::sleep) {
      if (opt_.timed) throw std::invalid_argument("explorer: reductions dpor and sleep are untimed (use tick-order in timed mode)");
      if (opt_.semantics != network_semantics::unordered) throw std::invalid_argument("explorer: reductions dpor and sleep need unordered semantics (a fifo link is one process, not one per copy)");
      if (opt_.lossy || opt_.max_crashes > 0 || opt_.max_duplicates > 0)
        throw std::invalid_argument("explorer: reductions dpor and sleep explore deliveries and timers only (no loss, crashes or duplicates)");
      if (opt_.symmetry) throw std::invalid_argument("explorer: reductions dpor and sleep cannot be combined with symmetry reduction");
      if (opt_.search != search_order::dfs) throw std::invalid_argument("explorer: reductions dpor and sleep are depth-first searches (--search dfs)");
    }
    if (opt_.reduction == explore_reduction::tick_order && opt_.symmetry)
      throw std::invalid_argument("explorer: reduction tick-order cannot be combined with symmetry reduction (the cursor names a node)");
    if (opt_.absorb) {
      if (!declares_ignored_messages_stay_ignored<P>)
        throw std::invalid_argument("explorer: absorbing dead copies needs a program that declares ignored_messages_stay_ignored");
      if (opt_.max_duplicates > 0 || opt_.lossy)
        throw std::invalid_argument("explorer: absorbing dead copies cannot be combined with duplicates or loss (a dead copy could be duplicated, or its drop counted)");
      if (opt_.timed) throw std::invalid_argument("explorer: absorbing dead copies is untimed (use tick-order in timed mode)");
      if (opt_.reduction == explore_reduction::tick_order || opt_.reduction == explore_reduction::sleep)
        throw std::invalid_argument("explorer: absorbing dead copies cannot be combined with tick-order or sleep");
      // A copy absorbed when it is sent never becomes the no-op delivery whose race with the earlier events
      // at its receiver makes dpor try the send first: combined, they lost runs (a worst case of 24
      // broadcasts instead of 28 on the 8-node graph GTnv~{ with target 0; proofs/explorer.md).
      if (opt_.reduction == explore_reduction::dpor && !opt_.testing_dpor_absorb)
        throw std::invalid_argument("explorer: absorbing dead copies cannot be combined with dpor (an absorbed copy hides the race dpor needs; proofs/explorer.md)");
    }
    if (opt_.merge_senders) {
      if (!declares_handler_ignores_sender<P> && !opt_.testing_merge_senders_undeclared)
        throw std::invalid_argument("explorer: per-destination bags (merge senders) need a program that declares handler_ignores_sender");
      if (opt_.semantics != network_semantics::unordered) throw std::invalid_argument("explorer: per-destination bags need unordered semantics (a fifo link is ordered by sender)");
      if (opt_.reduction == explore_reduction::dpor || opt_.reduction == explore_reduction::sleep)
        throw std::invalid_argument("explorer: per-destination bags cannot be combined with dpor or sleep (their processes are copies on links)");
    }
    if (opt_.labeller && !opt_.symmetry) throw std::invalid_argument("explorer: a canonical labeller is used by symmetry reduction only (set symmetry)");
    if (opt_.symmetry && opt_.labeller) {
      if constexpr (!declares_symmetry_flag<P> || !declares_no_node_ids<P>) {
        throw std::invalid_argument("explorer: symmetry by canonical labelling needs a program that declares symmetric_under_automorphisms and "
                                    "values_hold_no_node_ids (a program that renames node ids uses the brute-force automorphisms, at most 9 nodes)");
      } else {
        for (node_id v = 0; v < g.num_nodes(); ++v) cls_.push_back(p_.node_class(v) * 2 + (v < dead_.size() && dead_[v] ? 1 : 0));
        // The group of the graph with its classes: when it is trivial every orbit is one state and the
        // plain fingerprint is the key (most graphs; no labelling per state).
        std::vector<std::uint64_t> distinct(cls_);
        std::sort(distinct.begin(), distinct.end());
        distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
        coloured_digraph d;
        d.digraph = false;
        d.n = std::uint32_t(g.num_nodes());
        for (node_id v = 0; v < g.num_nodes(); ++v) d.cell.push_back(std::uint32_t(std::lower_bound(distinct.begin(), distinct.end(), cls_[v]) - distinct.begin()));
        for (node_id v = 0; v < g.num_nodes(); ++v)
          for (node_id u : g.neighbours(v)) d.arcs.push_back({v, u});
        const auto group = opt_.labeller(d);
        group_size_ = group.group_size;
        if (opt_.testing_labeller_without_classes) group_size_ = 2;  // the broken variant labels every state
        else if (group_size_ > 1 && group_size_ <= opt_.enumerate_group_up_to && !group.generators.empty()) enumerate_group(group.generators);
        labels_states_ = group_size_ > 1 && aut_.empty();
      }
    } else if (opt_.symmetry) {
      if constexpr (declares_symmetric<P>) {
        if (g.num_nodes() > 9) throw std::invalid_argument("explorer: symmetry reduction without a canonical labeller computes automorphisms by brute force: at most 9 nodes (wsan/run/nauty_labeller.hpp has no cap)");
        std::vector<std::uint64_t> cls(g.num_nodes());
        for (node_id v = 0; v < g.num_nodes(); ++v) cls[v] = p_.node_class(v) * 2 + (v < dead_.size() && dead_[v] ? 1 : 0);
        for (auto& perm : automorphisms(g)) {
          bool keeps = true, identity = true;
          for (node_id v = 0; v < g.num_nodes(); ++v) {
            keeps = keeps && cls[perm[v]] == cls[v];
            identity = identity && perm[v] == v;
          }
          if (keeps && !identity) aut_.push_back(std::move(perm));
        }
      } else {
        throw std::invalid_argument("explorer: symmetry reduction needs a program that declares symmetric_under_automorphisms");
      }
    }
  }
  explorer(const graph&& g, P p, explore_options opt = {}, std::span<const char> dead = {}) = delete;

private:
  /// The group generated by `gens` (class-preserving automorphisms from the labeller), by closure: every
  /// product of a known element with a generator, until no new element appears. Its size must be the
  /// group order the labeller reported (else the generators are wrong, and the keys would be too).
  void enumerate_group(const std::vector<std::vector<std::uint32_t>>& gens) {
    const node_id n = node_id(g_->num_nodes());
    std::vector<node_id> id(n);
    std::iota(id.begin(), id.end(), node_id{0});
    for (const auto& gen : gens)
      if (gen.size() != n) throw std::logic_error("explorer: the canonical labeller returned a generator of the wrong size");
    if (opt_.testing_generators_only) {
      for (const auto& gen : gens) aut_.emplace_back(gen.begin(), gen.end());
      return;
    }
    std::set<std::vector<node_id>> seen{id};
    std::vector<std::vector<node_id>> todo{id};
    while (!todo.empty()) {
      const auto x = std::move(todo.back());
      todo.pop_back();
      for (const auto& gen : gens) {
        std::vector<node_id> y(n);
        for (node_id v = 0; v < n; ++v) y[v] = node_id(gen[x[v]]);
        if (seen.insert(y).second) todo.push_back(std::move(y));
      }
    }
    if (double(seen.size()) != group_size_)
      throw std::logic_error("explorer: the labeller's generators generate " + std::to_string(seen.size()) + " automorphisms, not the group order " +
                             std::to_string(group_size_) + " it reported");
    for (const auto& x : seen)
      if (x != id) aut_.push_back(x);
  }

public:

  /// The actions explored from s: all enabled ones, or one no-op delivery under reduction `noop`.
  std::vector<action> expand(const gstate& s) const {
    auto all = actions(s);
    if (opt_.reduction == explore_reduction::tick_order) {
      // Nodes the cursor would skip must have no event due in this tick (else the run is not sorted).
      std::vector<char> urgent(s.nodes.size(), 0);
      for (const auto& m : s.msgs)
        if (m.age >= opt_.delta) urgent[m.to] = 1;
      for (const auto& tm : s.timers)
        if (tm.remaining == 0) urgent[tm.node] = 1;
      node_id first_urgent = node_id(s.nodes.size());
      for (node_id v = s.cursor; v < s.nodes.size(); ++v)
        if (urgent[v]) { first_urgent = v; break; }
      std::erase_if(all, [&](const action& a) { return a.what != action::kind::tick && (a.to < s.cursor || a.to > first_urgent); });
      return all;
    }
    if (opt_.reduction != explore_reduction::noop) return all;
    for (const auto& a : all) {
      if (a.what != action::kind::deliver) continue;
      std::uint64_t sent = 0;
      const gstate t = apply(s, a, &sent);
      if (sent == 0 && t.nodes[a.to] == s.nodes[a.to] && t.timers == s.timers && t.actuators == s.actuators) return {a};
    }
    return all;
  }

  /// The state after every alive node has run on_start (in id order; the order does not matter).
  gstate initial_state() const {
    gstate s;
    const std::size_t n = g_->num_nodes();
    s.alive.assign(n, 1);
    for (node_id v = 0; v < n && v < dead_.size(); ++v)
      if (dead_[v]) s.alive[v] = 0;
    s.nodes.reserve(n);
    for (node_id v = 0; v < n; ++v) s.nodes.push_back(p_.initial_state(v));
    for (node_id v = 0; v < n; ++v) {
      if (!s.alive[v]) continue;
      outbox_.clear();
      context<message> ctx(v, outbox_, g_->neighbours(v));
      p_.on_start(s.nodes[v], ctx);
      apply_effects(s, v);
    }
    if (opt_.absorb) std::erase_if(s.msgs, [&](const auto& m) { return dead_copy(s, m); });
    canonicalise(s);
    return s;
  }

  /// Enabled actions of s, in a deterministic order (identical in-flight copies give one action).
  std::vector<action> actions(const gstate& s) const {
    std::vector<action> out;
    using K = typename action::kind;
    const bool fifo = opt_.semantics == network_semantics::fifo;
    for (std::size_t i = 0; i < s.msgs.size(); ++i) {
      const auto& m = s.msgs[i];
      bool first_copy = true;
      std::uint32_t pos = 0;  // position on its link
      for (std::size_t j = 0; j < i; ++j) {
        if (same_copy(s.msgs[j], m)) first_copy = false;
        if (s.msgs[j].from == m.from && s.msgs[j].to == m.to) ++pos;
      }
      // unordered: identical copies are interchangeable (one action each); fifo: positions matter.
      if (!fifo && !first_copy) continue;
      if ((!fifo || pos == 0) && (!opt_.timed || m.age >= 1)) out.push_back({K::deliver, m.from, m.to, 0, 0, m.age, m.msg});
      if (opt_.lossy && s.drops < opt_.max_drops) out.push_back({K::drop, m.from, m.to, 0, fifo ? pos : 0, m.age, m.msg});
      if (s.duplicates < opt_.max_duplicates) out.push_back({K::duplicate, m.from, m.to, 0, fifo ? pos : 0, m.age, m.msg});
    }
    if (!opt_.timers_at_quiescence || s.msgs.empty())
      for (const auto& tm : s.timers)
        if (!opt_.timed || tm.remaining == 0) out.push_back({K::fire, no_node, tm.node, tm.timer, 0, 0, {}});
    if (opt_.timed && !s.quiescent()) {  // time may pass unless a copy is at its deadline or a timer is due
      const bool urgent = std::any_of(s.msgs.begin(), s.msgs.end(), [&](const auto& m) { return m.age >= opt_.delta; }) ||
                          std::any_of(s.timers.begin(), s.timers.end(), [](const auto& tm) { return tm.remaining == 0; });
      if (!urgent) out.push_back({K::tick, no_node, no_node, 0, 0, 0, {}});
    }
    if (s.crashes < opt_.max_crashes)
      for (node_id v = 0; v < s.alive.size(); ++v)
        if (s.alive[v]) out.push_back({K::crash, no_node, v, 0, 0, 0, {}});
    return out;
  }

  /// The successor of s under a (which must be enabled); `sent` receives the messages it sends.
  gstate apply(const gstate& s, const action& a, std::uint64_t* sent = nullptr) const {
    gstate t;
    apply_into(s, a, t, sent);
    return t;
  }
  /// apply into t, whose buffers are reused (t = s copies into the capacity t already has): the searches
  /// keep one scratch successor and allocate only for the states they keep, not for the hits, which are
  /// most successors.
  void apply_into(const gstate& s, const action& a, gstate& t, std::uint64_t* sent = nullptr) const {
    t = s;
    using K = typename action::kind;
    std::uint64_t before = messages_sent_;
    node_id actor = no_node;                // deliver, fire: the node whose handler ran
    std::size_t first_new = t.msgs.size();  // and the first copy it sent
    const bool fifo = opt_.semantics == network_semantics::fifo;
    // The copy an action refers to: unordered, the first copy equal to a.msg on the link; fifo, the copy
    // at a.position on the link (the head for delivery), which must carry a.msg.
    auto find_copy = [&](std::uint32_t position) {
      std::uint32_t pos = 0;
      for (std::size_t i = 0; i < t.msgs.size(); ++i) {
        const auto& m = t.msgs[i];
        if (m.from != a.from || m.to != a.to) continue;
        if (opt_.timed && m.age != a.age) { if (fifo) ++pos; continue; }
        if (fifo ? pos++ == position : m.msg == a.msg) return m.msg == a.msg ? i : t.msgs.size();
      }
      return t.msgs.size();
    };
    switch (a.what) {
      case K::deliver: {
        const std::size_t i = find_copy(0);
        if (i == t.msgs.size()) throw std::logic_error("explorer: deliver of a message not in flight");
        const auto m = t.msgs[i];
        t.msgs.erase(t.msgs.begin() + std::ptrdiff_t(i));
        actor = m.to;
        first_new = t.msgs.size();
        if (t.alive[m.to]) {
          outbox_.clear();
          context<message> ctx(m.to, outbox_, g_->neighbours(m.to));
          p_.on_message(t.nodes[m.to], m.from, m.msg, ctx);
          apply_effects(t, m.to);
        }
        break;
      }
      case K::drop:
      case K::duplicate: {
        const std::size_t i = find_copy(a.position);
        if (i == t.msgs.size()) throw std::logic_error("explorer: drop/duplicate of a message not in flight");
        if (a.what == K::drop) { t.msgs.erase(t.msgs.begin() + std::ptrdiff_t(i)); ++t.drops; }
        else { t.msgs.push_back(t.msgs[i]); ++t.duplicates; }
        break;
      }
      case K::fire: {
        auto it = std::find_if(t.timers.begin(), t.timers.end(), [&](const auto& tm) { return tm.node == a.to && tm.timer == a.timer; });
        if (it == t.timers.end() || (opt_.timed && it->remaining != 0)) throw std::logic_error("explorer: fire of a timer not due");
        t.timers.erase(it);
        actor = a.to;
        first_new = t.msgs.size();
        outbox_.clear();
        context<message> ctx(a.to, outbox_, g_->neighbours(a.to));
        call_on_timer(p_, t.nodes[a.to], a.timer, ctx);
        apply_effects(t, a.to);
        break;
      }
      case K::crash: {
        const node_id v = a.to;
        t.alive[v] = 0;
        ++t.crashes;
        std::erase_if(t.msgs, [v](const auto& m) { return m.to == v; });
        std::erase_if(t.timers, [v](const auto& x) { return x.node == v; });
        std::erase_if(t.actuators, [v](const auto& x) { return x.first == v; });
        break;
      }
      case K::tick: {
        for (auto& m : t.msgs) ++m.age;
        for (auto& tm : t.timers) --tm.remaining;
        break;
      }
    }
    if (opt_.reduction == explore_reduction::tick_order) t.cursor = a.what == K::tick || t.quiescent() ? 0 : a.to;  // quiescent: nothing left to order
    if (opt_.absorb && actor != no_node) {
      // Only two kinds of copy can have died: those the handler just sent, and those to the node whose
      // state just changed (every other receiver is as before, and before no stored state held a dead copy).
      std::size_t kept = 0;
      for (std::size_t i = 0; i < t.msgs.size(); ++i) {
        const bool suspect = t.msgs[i].to == actor || i >= first_new;
        if (suspect && dead_copy(t, t.msgs[i])) continue;
        if (kept != i) t.msgs[kept] = std::move(t.msgs[i]);
        ++kept;
      }
      t.msgs.resize(kept);
    }
    canonicalise(t);
    if (sent) *sent = messages_sent_ - before;
  }

  /// 128-bit fingerprint: independent of the storage order of the multiset (unordered) and of the
  /// interleaving of different links (fifo), dependent on per-link order (fifo).
  /// (fingerprint_under(s, hashes_of(s), nullptr), fused: no arrays of component hashes; the same value,
  /// pinned by Explorer.FingerprintsAreStableAcrossVersions.)
  std::pair<std::uint64_t, std::uint64_t> fingerprint(const gstate& s) const {
    std::uint64_t a = 0, b = 0;
    auto add = [&](std::uint64_t tag, std::uint64_t x, std::uint64_t y) { add_term(a, b, tag, x, y); };
    for (node_id v = 0; v < s.nodes.size(); ++v) add(1, v, node_hash(s, v));
    for (std::size_t i = 0; i < s.msgs.size(); ++i)
      add(2, (opt_.merge_senders ? std::uint64_t(0xffffffffu) << 32 : std::uint64_t(s.msgs[i].from) << 32) | s.msgs[i].to, msg_hash(s, i));
    add_fixed_terms(s, nullptr, add);
    return {a, b};
  }

  /// The key under which a state is stored: its fingerprint, or with symmetry reduction the least
  /// fingerprint over the automorphisms (the same for every state of an orbit).
  ///
  /// Two ways, one result. A program whose values hold no node name (`values_hold_no_node_ids`) takes the
  /// shortcut: each node's and copy's hash is computed once and only the names the explorer itself keeps
  /// (positions, link ends, timer owners) are permuted — valid because renaming leaves such values
  /// unchanged. Any other program pays for the real thing: the fingerprint of every renamed state
  /// `permuted(s, π)`. `ExplorerSymmetry.ShortcutEqualsTheRenamedFingerprint` checks the two agree.
  std::pair<std::uint64_t, std::uint64_t> visit_key(const gstate& s) const {
    if (labels_states_) return canonical_key(s).first;
    if (aut_.empty()) return fingerprint(s);
    if (declares_no_node_ids<P> || opt_.testing_symmetry_without_renaming) {
      const auto l = lanes_of(s, hashes_of(s));
      auto best = key_under(s, l, nullptr);
      for (const auto& p : aut_) best = std::min(best, key_under(s, l, p.data()));
      return best;
    }
    auto best = symmetric_fingerprint(s);
    for (const auto& p : aut_) best = std::min(best, symmetric_fingerprint(permuted(s, p)));
    return best;
  }

  /// The fingerprint that symmetry reduction by enumerated automorphisms minimises: a function of the
  /// state like `fingerprint`, but with everything attached to one node (its state, the bag of copies to
  /// it under merge_senders, its timers and actuators) folded into that node's two lanes first, so each
  /// renaming costs two hash rounds per node instead of four per node and per copy (the DFS of the
  /// 8-node case G]y~~{, 4 automorphisms, took 1.5x less CPU time). `fingerprint` itself is unchanged:
  /// counterexample files record it (Explorer.FingerprintsAreStableAcrossVersions).
  std::pair<std::uint64_t, std::uint64_t> symmetric_fingerprint(const gstate& s) const { return key_under(s, lanes_of(s, hashes_of(s)), nullptr); }

  /// The state s with every node v renamed perm[v]: node states and messages through the program's
  /// renaming (identity for programs that declare values_hold_no_node_ids), link ends, timer owners (and
  /// timer ids, when the program renames them), actuators and the tick cursor.
  gstate permuted(const gstate& s, std::span<const node_id> perm) const {
    const std::size_t n = s.nodes.size();
    if (perm.size() != n) throw std::invalid_argument("explorer: a renaming must name every node");
    auto name = [&](node_id v) { return v == no_node ? no_node : perm[v]; };
    gstate t = s;
    for (node_id v = 0; v < n; ++v) {
      t.nodes[perm[v]] = rename_value(s.nodes[v], perm);
      t.alive[perm[v]] = s.alive[v];
    }
    for (auto& m : t.msgs) {
      m.from = name(m.from);
      m.to = name(m.to);
      m.msg = rename_value(m.msg, perm);
    }
    for (auto& tm : t.timers) {
      tm.node = name(tm.node);
      if constexpr (renames_timer_ids<P>) tm.timer = timer_id(p_.rename_timer(tm.timer, perm));
    }
    for (auto& a : t.actuators) a.first = name(a.first);
    t.cursor = s.cursor == 0 ? 0 : name(s.cursor);
    canonicalise(t);
    return t;
  }

  /// Equality of global states as the explorer means it: node states and flags equal, the in-flight
  /// copies equal as a multiset per link (unordered) or a sequence per link (fifo), timers, actuators and
  /// counters equal (the drop count only when it is bounded, as in the fingerprint).
  bool same_state(const gstate& a, const gstate& b) const { return first_difference(a, b).empty(); }

  /// Empty when same_state(a, b); else which component differs (for the collision report).
  std::string first_difference(const gstate& a, const gstate& b) const {
    if (a.nodes.size() != b.nodes.size()) return "the number of nodes";
    for (node_id v = 0; v < a.nodes.size(); ++v) {
      if (!(a.nodes[v] == b.nodes[v]))
        return "the state of node " + std::to_string(v) + (hash_value(a.nodes[v]) == hash_value(b.nodes[v]) ? " (two different states with one hash_value)" : "");
      if (a.alive[v] != b.alive[v]) return "node " + std::to_string(v) + "'s alive flag";
    }
    if (a.msgs.size() != b.msgs.size()) return "the number of copies in flight";
    const bool fifo = opt_.semantics == network_semantics::fifo;
    std::vector<char> used(b.msgs.size(), 0);
    for (std::size_t i = 0; i < a.msgs.size(); ++i) {
      const auto& m = a.msgs[i];
      std::size_t pos = 0;
      for (std::size_t k = 0; k < i; ++k) pos += a.msgs[k].from == m.from && a.msgs[k].to == m.to;
      bool found = false;
      std::size_t bpos = 0;
      for (std::size_t j = 0; j < b.msgs.size() && !found; ++j) {
        if (!same_link(b.msgs[j], m)) continue;
        const bool here = !fifo || bpos == pos;
        ++bpos;
        if (here && !used[j] && same_copy(b.msgs[j], m)) { used[j] = 1; found = true; }
      }
      if (!found) {
        for (const auto& x : b.msgs)
          if (x.from == m.from && x.to == m.to && !(x.msg == m.msg) && hash_value(x.msg) == hash_value(m.msg))
            return "the copies in flight on link " + std::to_string(m.from) + "->" + std::to_string(m.to) + " (two different messages with one hash_value)";
        return "the copies in flight on link " + std::to_string(m.from) + "->" + std::to_string(m.to);
      }
    }
    if (a.timers != b.timers) return "the pending timers";
    if (a.actuators != b.actuators) return "the active actuators";
    if (a.crashes != b.crashes || a.duplicates != b.duplicates) return "the crash or duplicate counters";
    if (opt_.lossy && opt_.max_drops != ~0u && a.drops != b.drops) return "the drop counter";
    if (a.cursor != b.cursor) return "the tick cursor";
    return {};
  }

  /// Automorphisms used by the symmetry reduction (empty when it is off, or when it labels every state).
  const std::vector<std::vector<node_id>>& symmetries() const { return aut_; }
  /// The order of the automorphism group the symmetry reduction uses (1 when it is off).
  double symmetry_group_order() const { return opt_.labeller && opt_.symmetry ? group_size_ : double(aut_.size() + (opt_.symmetry ? 1 : 0)); }

  /// Explores every reachable state and checks `props`.
  result run(const std::vector<property>& props) const {
    if (opt_.threads > 1 && ((opt_.search != search_order::bfs && opt_.search != search_order::dfs) ||
                             (opt_.reduction != explore_reduction::none && opt_.reduction != explore_reduction::noop)))
      throw std::invalid_argument("explorer: threads > 1 is the breadth-first search, or the depth-first one over the graph it stores "
                                  "(--search bfs|dfs, reduction none or noop)");
    if (opt_.search == search_order::random || opt_.search == search_order::pct) {
      if (std::any_of(props.begin(), props.end(), [](const property& p) { return p.liveness(); }))
        throw std::invalid_argument("explorer: --search random|pct samples finite runs; eventually and leads-to need the exhaustive search");
      return detail::random_search<P>(*this).run(props);
    }
    if (std::any_of(props.begin(), props.end(), [](const property& p) { return p.liveness(); })) {
      if (opt_.reduction != explore_reduction::none || !aut_.empty() || opt_.symmetry || opt_.absorb || opt_.merge_senders)
        throw std::invalid_argument("explorer: eventually and leads-to properties need --reduction none without symmetry, absorption or bags (the reductions do not preserve them)");
      std::vector<property> safety;
      for (const auto& p : props)
        if (!p.liveness()) safety.push_back(p);
      result r = run(safety);
      if (r.verdict != explore_verdict::holds) return r;
      for (const auto& p : props)
        if (p.liveness()) {
          result l = detail::liveness_search<P>(*this).run(p);
          if (l.verdict != explore_verdict::holds) return l;
        }
      return r;
    }
    if (opt_.reduction == explore_reduction::sleep) return detail::dpor_search<P>(*this).run(props);  // every state: every property
    if (opt_.reduction != explore_reduction::none || opt_.absorb || opt_.merge_senders)
      for (const auto& pr : props)
        if (pr.reads_messages)
          throw std::invalid_argument("explorer: property \"" + pr.name + "\" reads in-flight messages, which reductions, absorption and bags do not preserve");
    if (opt_.reduction == explore_reduction::tick_order)
      for (const auto& pr : props)
        if (pr.when == property::kind::sometimes || (pr.when == property::kind::always && !pr.node_local))
          throw std::invalid_argument("explorer: reduction tick-order preserves at-quiescence properties and node-local invariants only; \"" + pr.name + "\" is neither");
    if (opt_.reduction == explore_reduction::dpor) {
      // Node-local invariants are preserved as they are: equivalent runs order the events of one node
      // alike (they are dependent) and no-op deliveries change no node, so every node passes through the
      // same local states in the explored run as in any run of its trace; and every finite run of a
      // terminating program is a prefix of a complete run, whose trace dpor represents. Other `always`
      // and `sometimes` properties switch on the visibility dependence (run/explorer_dpor.hpp).
      return detail::dpor_search<P>(*this).run(props);
    }
    return opt_.search == search_order::dfs && opt_.threads <= 1 ? run_dfs(props) : run_bfs(props);
  }

  /// Re-executes `path` from the initial state; the state it ends in.
  gstate replay(std::span<const action> path) const {
    gstate s = initial_state();
    for (const auto& a : path) s = apply(s, a);
    return s;
  }

  const explore_options& options() const { return opt_; }

private:
  template <node_program Q>
  friend class detail::dpor_search;
  template <node_program Q>
  friend class detail::liveness_search;
  template <node_program Q>
  friend class detail::random_search;
  using fp = std::pair<std::uint64_t, std::uint64_t>;

  template <class V>
  V rename_value(const V& x, std::span<const node_id> perm) const {
    if constexpr (renames_node_ids<P>) return p_.rename(x, perm);
    else return x;
  }

  /// check_fingerprints: every visited state in full, by id, compared on every fingerprint hit.
  struct fingerprint_store {
    const explorer* x;
    bool on;
    std::vector<gstate> states;
    std::uint64_t* checks;
    std::size_t total = 0;
    void fresh(std::uint64_t id, const gstate& s) {
      if (!on) return;
      if (id != states.size()) throw std::logic_error("explorer: fingerprint store out of step");
      states.push_back(s);
      total += x->state_bytes(s);
    }
    void hit(std::uint64_t id, const gstate& s) {
      if (!on) return;
      ++*checks;
      const gstate& old = states.at(id);
      if (x->same_state(old, s)) return;
      for (const auto& p : x->aut_)
        if (x->same_state(old, x->permuted(s, p))) return;
      if (x->labels_states_ && x->in_one_orbit(old, s)) return;
      throw std::logic_error("explorer: fingerprint collision: two different states have one fingerprint; they differ in " +
                             x->first_difference(old, s) +
                             ". A hash_value that ignores a member does this: derive it with wsan::hash_fields (wsan/core/value_hash.hpp)");
    }
    std::size_t bytes() const { return total; }
  };
  /// check_fingerprints with canonical labelling: the renaming q that takes old's canonical labelling to
  /// s's (q = b⁻¹∘a) must be a class-preserving automorphism of the graph that maps old onto s. Checked
  /// in full, not through the key, so a key that collides across orbits is reported.
  bool in_one_orbit(const gstate& old, const gstate& s) const {
    const auto a = canonical_key(old).second, b = canonical_key(s).second;
    const node_id n = node_id(a.size());
    std::vector<node_id> b_inv(n), q(n);
    for (node_id v = 0; v < n; ++v) b_inv[b[v]] = v;
    for (node_id v = 0; v < n; ++v) q[v] = b_inv[a[v]];
    for (node_id v = 0; v < n; ++v) {
      if (cls_[v] != cls_[q[v]] || g_->degree(v) != g_->degree(q[v])) return false;
      for (node_id u : g_->neighbours(v))
        if (!g_->adjacent(q[v], q[u])) return false;
    }
    return same_state(permuted(old, q), s);
  }
  fingerprint_store make_store(result& r) const { return {this, opt_.check_fingerprints, {}, &r.fingerprint_checks}; }

  /// Per-component hashes that do not depend on node names (so permutations can reuse them).
  struct component_hashes {
    std::vector<std::uint64_t> node, msg;
  };
  /// One term (tag, x, y) of a two-lane multiset hash: added to both lanes through different mixes.
  static void add_term(std::uint64_t& a, std::uint64_t& b, std::uint64_t tag, std::uint64_t x, std::uint64_t y) {
    a += hash_mix(hash_mix(tag, x), y);
    b += hash_mix(hash_mix(tag ^ 0x5bd1e995u, y), x ^ 0x27d4eb2fu);
  }
  std::uint64_t node_hash(const gstate& s, node_id v) const { return hash_mix(hash_value(s.nodes[v]), s.alive[v]); }
  std::uint64_t msg_hash(const gstate& s, std::size_t i) const {
    const auto& m = s.msgs[i];
    std::uint64_t pos = 0;  // fifo: the copy's place on its link
    if (opt_.semantics == network_semantics::fifo)
      for (std::size_t j = 0; j < i; ++j) pos += (s.msgs[j].from == m.from && s.msgs[j].to == m.to);
    return hash_mix(hash_mix(hash_value(m.msg), pos), m.age);
  }
  component_hashes hashes_of(const gstate& s) const {
    component_hashes h;
    h.node.reserve(s.nodes.size());
    for (node_id v = 0; v < s.nodes.size(); ++v) h.node.push_back(node_hash(s, v));
    h.msg.reserve(s.msgs.size());
    for (std::size_t i = 0; i < s.msgs.size(); ++i) h.msg.push_back(msg_hash(s, i));
    return h;
  }
  /// The terms of fingerprint_under that are neither a node's state nor a copy.
  template <class Add>
  void add_fixed_terms(const gstate& s, const node_id* perm, Add& add) const {
    auto name = [perm](node_id v) { return perm ? perm[v] : v; };
    for (const auto& tm : s.timers) add(3, (std::uint64_t(name(tm.node)) << 32) | tm.timer, tm.remaining);
    for (const auto& [v, f] : s.actuators) add(4, name(v), f);
    add(5, s.crashes, s.duplicates);
    if (opt_.lossy && opt_.max_drops != ~0u) add(6, s.drops, 0);  // only a bounded count tells states apart
    if (s.cursor != 0) add(7, name(s.cursor), 0);
  }
  fp fingerprint_under(const gstate& s, const component_hashes& h, const node_id* perm) const {
    std::uint64_t a = 0, b = 0;
    auto add = [&](std::uint64_t tag, std::uint64_t x, std::uint64_t y) { add_term(a, b, tag, x, y); };
    auto name = [perm](node_id v) { return perm ? perm[v] : v; };
    for (node_id v = 0; v < s.nodes.size(); ++v) add(1, name(v), h.node[v]);
    for (std::size_t i = 0; i < s.msgs.size(); ++i)  // merge_senders: one bag per destination, senders forgotten
      add(2, (opt_.merge_senders ? std::uint64_t(0xffffffffu) << 32 : std::uint64_t(name(s.msgs[i].from)) << 32) | name(s.msgs[i].to), h.msg[i]);
    add_fixed_terms(s, perm, add);
    return {a, b};
  }

  /// Per-node lanes of symmetric_fingerprint: a multiset hash (a sum of mixed terms, two independent
  /// lanes) of what is attached to the node and renames with it. Copies are attached to their receiver
  /// only under merge_senders (otherwise the sender's name is part of the copy: key_under adds them).
  struct node_lanes {
    std::vector<std::uint64_t> a, b, msg;  // msg: the copies' hashes, kept without merge_senders
  };
  node_lanes lanes_of(const gstate& s, component_hashes h) const {
    const std::size_t n = s.nodes.size();
    node_lanes l;
    l.a.resize(n), l.b.resize(n);
    auto add = [&](node_id v, std::uint64_t tag, std::uint64_t x, std::uint64_t y) { add_term(l.a[v], l.b[v], tag, x, y); };
    for (node_id v = 0; v < n; ++v) add(v, 1, 0, h.node[v]);
    if (opt_.merge_senders && !opt_.testing_key_without_bags)
      for (std::size_t i = 0; i < s.msgs.size(); ++i) add(s.msgs[i].to, 2, 0, h.msg[i]);
    for (const auto& tm : s.timers) add(tm.node, 3, tm.timer, tm.remaining);
    for (const auto& [v, f] : s.actuators) add(v, 4, 0, f);
    if (!opt_.merge_senders) l.msg = std::move(h.msg);
    return l;
  }
  fp key_under(const gstate& s, const node_lanes& l, const node_id* perm) const {
    std::uint64_t a = 0, b = 0;
    auto add = [&](std::uint64_t tag, std::uint64_t x, std::uint64_t y) { add_term(a, b, tag, x, y); };
    auto name = [perm](node_id v) { return perm ? perm[v] : v; };
    for (node_id v = 0; v < s.nodes.size(); ++v) {  // l.a[v], l.b[v] are mixed already: one round each
      a += hash_mix(l.a[v], 0x6e0de00000000ull + name(v));
      b += hash_mix(l.b[v] ^ 0x27d4eb2fu, (std::uint64_t(name(v)) << 32) ^ 0x3a7e5ull);
    }
    if (!opt_.merge_senders)
      for (std::size_t i = 0; i < s.msgs.size(); ++i) add(2, (std::uint64_t(name(s.msgs[i].from)) << 32) | name(s.msgs[i].to), l.msg[i]);
    add(5, s.crashes, s.duplicates);
    if (opt_.lossy && opt_.max_drops != ~0u) add(6, s.drops, 0);
    if (s.cursor != 0) add(7, name(s.cursor), 0);
    return {a, b};
  }

  /// Two copies on one link (merge_senders: to one node), and equal copies there.
  bool same_link(const typename gstate::in_flight& x, const typename gstate::in_flight& y) const {
    return x.to == y.to && (opt_.merge_senders || x.from == y.from);
  }
  bool same_copy(const typename gstate::in_flight& x, const typename gstate::in_flight& y) const {
    return same_link(x, y) && x.age == y.age && x.msg == y.msg;
  }

  /// Absorb: would delivering m in s change nothing? The handler runs on a copy of the receiver's state
  /// with its own outbox: dead when the state is unchanged and nothing but reports was recorded (so the
  /// delivery is the identity on the global state, now and, by ignored_messages_stay_ignored, later).
  bool dead_copy(const gstate& s, const typename gstate::in_flight& m) const {
    if (!s.alive[m.to]) return true;
    typename P::state trial = s.nodes[m.to];
    trial_outbox_.clear();
    context<message> ctx(m.to, trial_outbox_, g_->neighbours(m.to));
    p_.on_message(trial, m.from, m.msg, ctx);
    if (!(trial == s.nodes[m.to])) return false;
    if (opt_.testing_absorb_ignoring_effects) return true;
    return std::all_of(trial_outbox_.begin(), trial_outbox_.end(), [](const auto& e) { return e.kind == effect_kind::report; });
  }

  /// Symmetry by canonical labelling: the key of s's orbit and the renaming that takes s to its canonical
  /// representative. The coloured graph (undirected: nauty's refinement is weak on digraphs, and one
  /// state of a 6-node case ran for 19 minutes in digraph mode without a vertex invariant): one vertex per
  /// node, coloured by its class (and dead flag), its state, its timers and actuators (and, with
  /// merge_senders, the bag of copies to it); for each link that carries copies a tail vertex joined to
  /// the sender and a head vertex joined to the receiver, joined to each other, coloured "tail" and
  /// "head" with the multiset the link carries; and the graph's edges. Node colours come before link
  /// colours, so the canonical order puts the nodes at positions 0..n-1, which is the renaming. The key hashes the renamed state together with
  /// the renamed graph and classes: equal keys mean equal renamed states on equal renamed graphs, so the
  /// two renamings compose to a class-preserving automorphism taking one state to the other.
  std::pair<fp, std::vector<node_id>> canonical_key(const gstate& s) const {
    const std::uint32_t n = std::uint32_t(s.nodes.size());
    const auto h = hashes_of(s);
    const bool classes = !opt_.testing_labeller_without_classes;
    std::vector<std::uint64_t> colour(n);
    for (node_id v = 0; v < n; ++v) colour[v] = hash_mix(classes ? cls_[v] : 0, h.node[v]);
    for (const auto& tm : s.timers) colour[tm.node] += hash_mix(hash_mix(0x71e4, tm.timer), tm.remaining);
    for (const auto& [v, f] : s.actuators) colour[v] += hash_mix(0xac7, f);
    // links with copies (msgs are sorted by (to, from)), each a vertex after the nodes
    std::vector<std::pair<std::uint64_t, std::pair<node_id, node_id>>> links;
    for (std::size_t i = 0; i < s.msgs.size(); ++i) {
      const auto& m = s.msgs[i];
      const std::uint64_t c = hash_mix(0x11e5, h.msg[i]);
      if (opt_.merge_senders) { colour[m.to] += c; continue; }
      if (links.empty() || links.back().second != std::pair{m.from, m.to}) links.push_back({0, {m.from, m.to}});
      links.back().first += c;  // a sum of mixed hashes: a multiset hash
    }
    coloured_digraph d;
    d.digraph = false;
    d.n = n + 2 * std::uint32_t(links.size());
    std::vector<std::pair<std::pair<int, std::uint64_t>, std::uint32_t>> order;  // ((node 0 / tail 1 / head 2, colour), vertex)
    order.reserve(d.n);
    for (node_id v = 0; v < n; ++v) order.push_back({{0, colour[v]}, v});
    for (std::size_t k = 0; k < links.size(); ++k) {
      order.push_back({{1, links[k].first}, n + 2 * std::uint32_t(k)});
      order.push_back({{2, links[k].first}, n + 2 * std::uint32_t(k) + 1});
    }
    std::sort(order.begin(), order.end());
    d.cell.assign(d.n, 0);
    for (std::size_t i = 1; i < order.size(); ++i) d.cell[order[i].second] = d.cell[order[i - 1].second] + (order[i].first != order[i - 1].first);
    d.arcs.reserve(2 * g_->num_edges() + 6 * links.size());
    for (node_id v = 0; v < n; ++v)
      for (node_id u : g_->neighbours(v)) d.arcs.push_back({v, u});
    auto edge = [&](std::uint32_t a, std::uint32_t b) { d.arcs.push_back({a, b}), d.arcs.push_back({b, a}); };
    for (std::size_t k = 0; k < links.size(); ++k) {
      const std::uint32_t tail = n + 2 * std::uint32_t(k), head = tail + 1;
      edge(links[k].second.first, tail);
      edge(tail, head);
      edge(head, links[k].second.second);
    }
    const auto lab = opt_.labeller(d).lab;
    if (lab.size() != d.n) throw std::logic_error("explorer: the canonical labeller returned a labelling of the wrong size");
    std::vector<node_id> perm(n, no_node);
    for (std::uint32_t i = 0; i < n; ++i) {
      if (lab[i] >= n || perm[lab[i]] != no_node) throw std::logic_error("explorer: the canonical labeller mixed nodes with link vertices or repeated a vertex");
      perm[lab[i]] = i;
    }
    fp key = fingerprint_under(s, h, perm.data());
    std::uint64_t ga = 0, gb = 0;  // the renamed graph and classes
    for (node_id v = 0; v < n; ++v) {
      if (classes) ga += hash_mix(hash_mix(0xc1a55, perm[v]), cls_[v]), gb += hash_mix(hash_mix(0x5ac1c, cls_[v]), perm[v]);
      for (node_id u : g_->neighbours(v))
        if (v < u) {
          const std::uint64_t lo = std::min(perm[v], perm[u]), hi = std::max(perm[v], perm[u]);
          ga += hash_mix(0xed9e, (lo << 32) | hi);
          gb += hash_mix((hi << 32) | lo, 0x9e3d);
        }
    }
    key.first = hash_mix(key.first, ga);
    key.second = hash_mix(key.second, gb);
    return {key, std::move(perm)};
  }

  void apply_effects(gstate& s, node_id v) const {
    for (const auto& e : outbox_) {
      switch (e.kind) {
        case effect_kind::broadcast:
          ++messages_sent_;
          for (node_id u : g_->neighbours(v))
            if (s.alive[u]) s.msgs.push_back({v, u, e.msg});
          break;
        case effect_kind::send:
          ++messages_sent_;
          if (g_->adjacent(v, e.to) && s.alive[e.to]) s.msgs.push_back({v, e.to, e.msg});
          break;
        case effect_kind::set_timer: {  // re-arming replaces the pending firing
          const std::uint32_t ticks = opt_.timed ? timer_ticks(e.value) : 0;
          auto it = std::find_if(s.timers.begin(), s.timers.end(), [&](const auto& tm) { return tm.node == v && tm.timer == e.timer; });
          if (it == s.timers.end()) s.timers.push_back({v, e.timer, ticks});
          else it->remaining = ticks;
          break;
        }
        case effect_kind::cancel_timer:
          std::erase_if(s.timers, [&](const auto& tm) { return tm.node == v && tm.timer == e.timer; });
          break;
        case effect_kind::actuate_on:
          if (std::find(s.actuators.begin(), s.actuators.end(), std::pair<node_id, frequency>{v, e.freq}) == s.actuators.end())
            s.actuators.emplace_back(v, e.freq);
          break;
        case effect_kind::actuate_off: std::erase(s.actuators, std::pair<node_id, frequency>{v, e.freq}); break;
        case effect_kind::report: break;
      }
    }
  }

  /// Timed mode: a delay of d fires after max(1, ⌈d⌉) ticks (the rounds driver's rule).
  static std::uint32_t timer_ticks(double d) {
    const double c = std::ceil(d);
    if (!(c < 4e9)) throw std::invalid_argument("explorer: timer delay too large for timed mode");
    return c < 1 ? 1u : static_cast<std::uint32_t>(c);
  }

  /// Sorted timers and actuators; in-flight copies sorted by (to, from) with a stable sort, which keeps the
  /// per-link send order (fifo) and makes action order deterministic.
  static void canonicalise(gstate& s) {
    std::sort(s.timers.begin(), s.timers.end());
    std::sort(s.actuators.begin(), s.actuators.end());
    auto before = [](const auto& x, const auto& y) { return x.to != y.to ? x.to < y.to : x.from < y.from; };
    // Stable either way (the order among copies on one link is kept); insertion sort on the short and
    // almost sorted arrays a transition leaves (std::stable_sort's buffer was 9 % of a DFS), identical result.
    if (s.msgs.size() > 48) return std::stable_sort(s.msgs.begin(), s.msgs.end(), before);
    for (std::size_t i = 1; i < s.msgs.size(); ++i) {
      if (!before(s.msgs[i], s.msgs[i - 1])) continue;
      auto m = std::move(s.msgs[i]);
      std::size_t j = i;
      for (; j > 0 && before(m, s.msgs[j - 1]); --j) s.msgs[j] = std::move(s.msgs[j - 1]);
      s.msgs[j] = std::move(m);
    }
  }

  /// Open-addressing set of fingerprints with a parent record per state (for counterexamples). Key and
  /// id side by side in one slot, so a probe misses the cache once, not once in each of two arrays.
  struct visited_table {
    struct slot {
      fp key;
      std::uint64_t id = ~std::uint64_t{0};  // ~0 = empty
    };
    std::vector<slot> slots;
    std::size_t count = 0;
    visited_table() : slots(1024) {}
    /// Inserts; returns {id, inserted}.
    std::pair<std::uint64_t, bool> insert(const fp& k, std::uint64_t id) {
      if (2 * (count + 1) > slots.size()) grow();
      std::size_t i = std::size_t(k.first) & (slots.size() - 1);
      while (slots[i].id != ~std::uint64_t{0}) {
        if (slots[i].key == k) return {slots[i].id, false};
        i = (i + 1) & (slots.size() - 1);
      }
      slots[i] = {k, id};
      ++count;
      return {id, true};
    }
    /// Read-only lookup (safe from several threads while nobody inserts).
    bool contains(const fp& k) const {
      std::size_t i = std::size_t(k.first) & (slots.size() - 1);
      while (slots[i].id != ~std::uint64_t{0}) {
        if (slots[i].key == k) return true;
        i = (i + 1) & (slots.size() - 1);
      }
      return false;
    }
    void grow() {
      visited_table bigger;
      bigger.slots.assign(slots.size() * 2, {});
      for (const auto& e : slots)
        if (e.id != ~std::uint64_t{0}) bigger.insert(e.key, e.id);
      *this = std::move(bigger);
    }
    std::size_t bytes() const { return slots.size() * sizeof(slot); }
    /// What the table may hold before the next budget check: when fewer than `margin` insertions are left
    /// before it doubles, the old and the new arrays at once (3 × bytes()). Counting only bytes() let the
    /// grow itself overshoot --max-memory-mib by 1.6× (issue #20, item 8).
    std::size_t peak_bytes(std::size_t margin = explorer_growth_margin) const { return 2 * (count + margin) > slots.size() ? 3 * bytes() : bytes(); }
  };

  struct checker {
    const std::vector<property>* props;
    std::vector<char> sometimes_seen;
    std::vector<std::size_t> newly_seen;  ///< sometimes properties first satisfied by the last state checked
    explicit checker(const std::vector<property>& p) : props(&p), sometimes_seen(p.size(), 0) {}
    /// The first violated always/at_quiescence property, or nullptr.
    const property* check(const gstate& s) {
      newly_seen.clear();
      for (std::size_t i = 0; i < props->size(); ++i) {
        const auto& pr = (*props)[i];
        if (pr.when == property::kind::sometimes) {
          if (!sometimes_seen[i] && pr.holds(s)) sometimes_seen[i] = 1, newly_seen.push_back(i);
          continue;
        }
        if (pr.when == property::kind::at_quiescence && !s.quiescent()) continue;
        if (!pr.holds(s)) return &pr;
      }
      return nullptr;
    }
    const property* unmet_sometimes() const {
      for (std::size_t i = 0; i < props->size(); ++i)
        if ((*props)[i].when == property::kind::sometimes && !sometimes_seen[i]) return &(*props)[i];
      return nullptr;
    }
  };

  std::size_t state_bytes(const gstate& s) const {
    // each non-empty buffer also costs malloc's chunk header and rounding to 16 bytes: about 24 bytes
    const auto chunks = std::size_t(!s.nodes.empty()) + !s.alive.empty() + (s.msgs.capacity() > 0) + (s.timers.capacity() > 0) + (s.actuators.capacity() > 0);
    return sizeof(gstate) + s.nodes.size() * sizeof(typename P::state) + s.alive.size() +
           s.msgs.capacity() * sizeof(typename gstate::in_flight) + s.timers.capacity() * 8 + s.actuators.capacity() * 8 + 24 * chunks;
  }

  /// The bytes of a vector's buffer, or, when it is within `margin` elements of its capacity, the transient
  /// peak of its reallocation (old and new buffers: 3 × the capacity). `per_element` counts what goes with
  /// each element elsewhere (vectors indexed alike).
  template <class V>
  static std::size_t vector_peak_bytes(const V& v, std::size_t per_element = sizeof(typename V::value_type), std::size_t margin = explorer_growth_margin) {
    return (v.size() + margin >= v.capacity() ? 3 : 1) * v.capacity() * per_element;
  }

  bool out_of_budget(result& r, std::size_t mem_bytes, std::uint64_t depth, const std::chrono::steady_clock::time_point& t0) const {
    if (r.states >= opt_.max_states) { r.bound_reason = "max_states=" + std::to_string(opt_.max_states); return true; }
    if (mem_bytes > opt_.max_memory_mib * (std::size_t{1} << 20)) { r.bound_reason = "max_memory_mib=" + std::to_string(opt_.max_memory_mib); return true; }
    if (depth > opt_.max_depth) { r.bound_reason = "max_depth=" + std::to_string(opt_.max_depth); return true; }
    if (opt_.stop && opt_.stop->load(std::memory_order_relaxed)) { r.bound_reason = "interrupted"; return true; }
    // the clock at the first call and every 256th (reading it on every transition cost 2 % of a search)
    if ((budget_calls_++ & 255) == 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > opt_.max_seconds) {
      r.bound_reason = "max_seconds";
      return true;
    }
    return false;
  }

  void note_quiescent(result& r, const fp& key, const gstate& s) const {
    ++r.quiescent_states;
    r.quiescent_fingerprints.push_back(key.first);
    if (opt_.keep_quiescent_states) r.quiescent.push_back(s);
  }

  static void finish(result& r, const std::chrono::steady_clock::time_point& t0) {
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::sort(r.quiescent_fingerprints.begin(), r.quiescent_fingerprints.end());
  }

  // The searches, defined in run/explorer_search.hpp: the breadth-first search's table of discovery tags,
  // breadth-first search on one thread or on T, depth-first search, and depth-first search over a stored
  // state graph.
  struct tag_table;
  static constexpr unsigned tag_action_bits = 24;
  result run_bfs(const std::vector<property>& props) const;
  void dfs_over_graph(result& r, const std::vector<std::uint64_t>& first, const std::vector<std::uint64_t>& to, const std::vector<std::uint32_t>& sent) const;
  result run_dfs(const std::vector<property>& props) const;


  std::uint64_t initial_messages() const {
    const std::uint64_t before = messages_sent_;
    (void)initial_state();
    return messages_sent_ - before;
  }

  const graph* g_;
  P p_;
  explore_options opt_;
  std::vector<char> dead_;
  std::vector<std::vector<node_id>> aut_;  ///< non-identity automorphisms preserving node classes
  std::vector<std::uint64_t> cls_;         ///< symmetry by canonical labelling: class * 2 + dead, by node
  double group_size_ = 1;                  ///< and the order of the graph's class-preserving automorphism group
  bool labels_states_ = false;             ///< symmetry keys by canonical labelling of every state (else aut_)
  mutable std::vector<effect<message>> outbox_;
  mutable std::vector<effect<message>> trial_outbox_;  ///< absorb: the effects of a trial delivery
  mutable std::uint64_t messages_sent_ = 0;
  mutable std::uint64_t budget_calls_ = 0;  ///< out_of_budget's calls, to read the clock on every 256th
};

}  // namespace wsan

// The parts that define the rest of explorer<P>'s members; each refuses to be included on its own, so the
// include graph has no cycle (tests/include_layers.py).
#define WSAN_RUN_EXPLORER_PARTS
#include "wsan/run/explorer_dpor.hpp"      // the reductions dpor and sleep
#include "wsan/run/explorer_liveness.hpp"  // eventually and leads-to
#include "wsan/run/explorer_random.hpp"    // random walks and PCT
#include "wsan/run/explorer_search.hpp"    // breadth-first and depth-first search
