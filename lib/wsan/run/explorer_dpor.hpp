// wsan/run/explorer_dpor.hpp — the explorer's reductions `dpor` and `sleep` (untimed, unordered, no
// faults): a depth-first search in the manner of Flanagan and Godefroid with sleep sets and a table of
// explored states, each with a summary of the races below it; the visibility dependence for global
// invariants. What it assumes and why it is exact: proofs/explorer.md, "The dpor reduction" and
// "Invariants under dpor". Included by run/explorer.hpp (explorer<P>::run dispatches here); not a header
// to include on its own.
#pragma once

#ifndef WSAN_RUN_EXPLORER_PARTS
#error "wsan/run/explorer_dpor.hpp is a part of wsan/run/explorer.hpp: include that instead"
#endif

namespace wsan::detail {

template <node_program P>
class dpor_search {
public:
  using X = explorer<P>;
  using message = typename X::message;
  using gstate = typename X::gstate;
  using action = typename X::action;
  using property = typename X::property;
  using result = typename X::result;
  using fp = typename X::fp;
  using checker = typename X::checker;
  using visited_table = typename X::visited_table;
  explicit dpor_search(const X& x) : x_(x) {}

  // Event k is the action taken from the k-th state of the search path. Each in-flight copy and pending
  // timer is a "process" with one transition; it remembers the event that created it (-1: the starts).
  // A frame's processes are kept in a canonical order (content, then creator), so that the same state
  // reached along two paths lists them alike and a cached summary can name them by position.
  struct dpor_pending {
    node_id from, to;
    message msg;
    timer_id timer;
    bool is_timer;
    std::int64_t creator;
    std::uint64_t h;  ///< content hash, for the canonical order
  };
  /// Symbols of a summary: node w (bit w: "the last event on the path that changed w") and process q
  /// (bit n + q: "the event that created the q-th process of the state").
  using dpor_bits = std::array<std::uint64_t, 4>;
  static constexpr std::size_t dpor_max_symbols = 255;  // symbols and counts fit one byte each
  /// One possible race partner below a cached state: a process p at node v, pending in some state of the
  /// explored subtree in which no event had yet changed v. Either p is a process of the cached state itself
  /// (`self`), or `past` says which events of the path before the cached state happen before p's creator.
  struct dpor_entry {
    node_id v;
    std::int32_t self;
    dpor_bits past;
    friend bool operator==(const dpor_entry&, const dpor_entry&) = default;
    friend auto operator<=>(const dpor_entry&, const dpor_entry&) = default;
  };
  struct dpor_frame {
    gstate s;
    fp key{};
    std::uint64_t id = 0;                   ///< index into the cache (stateful search)
    std::vector<dpor_pending> pending;      ///< the processes of s, canonical order
    std::vector<std::int64_t> last_useful;  ///< per node: the last event on the path that changed it
    std::vector<action> backtrack, done;
    std::vector<action> sleep;              ///< sleep set: actions whose runs are covered elsewhere
    bool forced = false;                    ///< a no-op delivery taken alone
    std::vector<char> visible;              ///< visibility dependence: per process, is it visible here
    std::vector<dpor_entry> summary;        ///< gathered from the explored children, without its own processes' entries
    std::uint64_t most = 0, fewest = 0;     ///< messages from s to quiescence over the explored runs
    bool any_run = false;                   ///< most/fewest are set
    // The event taken from this state:
    std::size_t which = 0;                  ///< the process it executes
    node_id node = no_node;
    bool useful = true;
    bool visible_event = false;             ///< visibility dependence: it changes what a property reads
    std::int64_t creator = -1;              ///< the creator of the process it executes
    std::uint64_t sent = 0;                 ///< messages it sent
    std::vector<std::uint64_t> hb;          ///< bitset: the earlier events that happen before it
  };
  /// A state of the table. `blob` packs, one byte each: the sleep set it was explored with (the
  /// intersection, if explored again) as positions in the state's canonical process list, then its
  /// summary without the entries of its own processes (one per process, rebuilt on use) as
  /// (node, symbol count, symbols...). About 140 bytes a state in all, table included (measured).
  struct dpor_cached {
    std::vector<std::uint8_t> blob;
    std::uint64_t most = 0, fewest = 0;
    bool any_run = false, on_path = true;
  };
  /// The sleep set of f as sorted positions in f's process list (a sleeping action is always enabled).
  std::vector<std::uint8_t> sleep_positions(const dpor_frame& f) const {
    std::vector<std::uint8_t> out;
    for (const auto& b : f.sleep) {
      std::size_t q = 0;
      while (q < f.pending.size() && !(pending_action(f.pending[q]) == b)) ++q;
      if (q == f.pending.size()) throw std::logic_error("explorer: a sleeping action is not enabled");
      out.push_back(std::uint8_t(q));
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }
  static std::vector<std::uint8_t> pack(const std::vector<std::uint8_t>& sleep, const std::vector<dpor_entry>& sum) {
    std::vector<std::uint8_t> b;
    b.reserve(1 + sleep.size() + sum.size() * 4);
    b.push_back(std::uint8_t(sleep.size()));
    for (const std::uint8_t q : sleep) b.push_back(q);
    for (const auto& e : sum) {
      b.push_back(std::uint8_t(e.v));
      const std::size_t at = b.size();
      b.push_back(0);
      any_sym(e.past, [&](std::size_t i) { b.push_back(std::uint8_t(i)); ++b[at]; return false; });
    }
    b.shrink_to_fit();
    return b;
  }
  static void unpack(const std::vector<std::uint8_t>& b, std::vector<std::uint8_t>* sleep, std::vector<dpor_entry>* sum) {
    const std::size_t ns = b.at(0);
    if (sleep) sleep->assign(b.begin() + 1, b.begin() + 1 + std::ptrdiff_t(ns));
    if (!sum) return;
    sum->clear();
    for (std::size_t i = 1 + ns; i < b.size();) {
      dpor_entry e{node_id(b[i]), -1, dpor_bits{}};
      const std::size_t k = b[i + 1];
      for (std::size_t j = 0; j < k; ++j) set_sym(e.past, b[i + 2 + j]);
      sum->push_back(e);
      i += 2 + k;
    }
  }

  static bool bit(const std::vector<std::uint64_t>& b, std::int64_t i) {
    const auto w = std::size_t(i) / 64;
    return w < b.size() && ((b[w] >> (std::size_t(i) % 64)) & 1);
  }
  static void set_bit(std::vector<std::uint64_t>& b, std::int64_t i) {
    const auto w = std::size_t(i) / 64;
    if (b.size() <= w) b.resize(w + 1, 0);
    b[w] |= std::uint64_t{1} << (std::size_t(i) % 64);
  }
  static bool sym(const dpor_bits& b, std::size_t i) { return (b[i / 64] >> (i % 64)) & 1; }
  /// Calls f(s) for every symbol s set in b, in increasing order; stops early when f returns true.
  template <class F>
  static bool any_sym(const dpor_bits& b, F&& f) {
    for (std::size_t w = 0; w < b.size(); ++w)
      for (std::uint64_t x = b[w]; x; x &= x - 1)
        if (f(w * 64 + std::size_t(std::countr_zero(x)))) return true;
    return false;
  }
  static void set_sym(dpor_bits& b, std::size_t i) { b[i / 64] |= std::uint64_t{1} << (i % 64); }
  static void or_syms(dpor_bits& a, const dpor_bits& b) {
    for (std::size_t w = 0; w < a.size(); ++w) a[w] |= b[w];
  }
  /// Does event i happen before (or equal) event c on the path? (c = -1: nothing does.)
  static bool in_past(const std::vector<dpor_frame>& st, std::int64_t c, std::int64_t i) {
    return c >= 0 && (i == c || bit(st[std::size_t(c)].hb, i));
  }
  action pending_action(const dpor_pending& p) const {
    using K = typename action::kind;
    if (p.is_timer) return {K::fire, no_node, p.to, p.timer, 0, 0, {}};
    return {K::deliver, p.from, p.to, 0, 0, 0, p.msg};
  }
  static bool asleep(const dpor_frame& f, const action& a) { return std::find(f.sleep.begin(), f.sleep.end(), a) != f.sleep.end(); }
  static void add_once(std::vector<action>& v, const action& a) {
    if (std::find(v.begin(), v.end(), a) == v.end()) v.push_back(a);
  }
  static bool same_content(const dpor_pending& a, const dpor_pending& b) {
    return a.is_timer == b.is_timer && a.to == b.to && (a.is_timer ? a.timer == b.timer : a.from == b.from && a.msg == b.msg);
  }
  static void sort_pending(std::vector<dpor_pending>& v) {
    auto key = [](const dpor_pending& p) { return std::tuple(p.is_timer, p.to, p.from, p.timer, p.h, p.creator); };
    std::sort(v.begin(), v.end(), [&](const auto& a, const auto& b) { return key(a) < key(b); });
    for (std::size_t i = 1; i < v.size(); ++i)
      if (!same_content(v[i - 1], v[i]) && v[i - 1].is_timer == v[i].is_timer && v[i - 1].to == v[i].to && v[i - 1].from == v[i].from &&
          v[i - 1].timer == v[i].timer && v[i - 1].h == v[i].h)
        throw std::logic_error("explorer: dpor: two different messages on one link with one hash (no canonical order)");
  }

  /// Does some symbol of `b` name an event that happens after or at path event i? (top: the frame whose
  /// processes and last-changed events the symbols name.)
  bool past_contains(const std::vector<dpor_frame>& st, const dpor_frame& top, const dpor_bits& b, std::int64_t i) const {
    const std::size_t n = top.last_useful.size();
    return any_sym(b, [&](std::size_t s) { return in_past(st, s < n ? top.last_useful[s] : top.pending[s - n].creator, i); });
  }

  /// A race of path event i (the last event that changed a node) with a later process p: the search must
  /// also try, in the state before i, to let p — or an event leading to p that was already possible
  /// there — go first (Flanagan and Godefroid's backtracking rule). `pc` is p's creator when p is a
  /// process of `top` (else -1 and `past` describes p's causes); `pact` its action.
  void dpor_race(std::vector<dpor_frame>& st, std::size_t path_events, const dpor_frame& top, std::int64_t i, bool is_process_of_top,
                 std::int64_t pc, const action& pact, const dpor_bits& past) const {
    dpor_frame& f = st[std::size_t(i)];
    if (f.forced) throw std::logic_error("explorer: dpor race at a state whose no-op delivery was taken alone");
    if (is_process_of_top && pc < i) { add_once(f.backtrack, pact); return; }
    for (std::int64_t j = i + 1; j < std::int64_t(path_events); ++j) {
      const bool before_p = is_process_of_top ? in_past(st, pc, j) : past_contains(st, top, past, j);
      if (before_p && st[std::size_t(j)].creator < i) { add_once(f.backtrack, st[std::size_t(j)].done.back()); return; }
    }
    if (!is_process_of_top) {  // a process of `top` executed below it, on the way to p, and possible before i
      const std::size_t n = top.last_useful.size();
      for (std::size_t q = 0; q < top.pending.size(); ++q)
        if (sym(past, n + q) && top.pending[q].creator < i) { add_once(f.backtrack, pending_action(top.pending[q])); return; }
    }
    for (const auto& a : x_.actions(f.s)) add_once(f.backtrack, a);
  }

  /// Race detection at `top` (not yet on the path; the path holds its predecessors) for a list of
  /// summary entries: its own processes, or a cached subtree's race partners.
  void dpor_detect(std::vector<dpor_frame>& st, const dpor_frame& top, const std::vector<dpor_entry>& entries) const {
    for (const auto& e : entries) {
      const std::int64_t i = top.last_useful[e.v];
      if (i < 0) continue;
      if (e.self >= 0) {
        const auto& p = top.pending[std::size_t(e.self)];
        if (!in_past(st, p.creator, i)) dpor_race(st, st.size(), top, i, true, p.creator, pending_action(p), e.past);
      } else if (!past_contains(st, top, e.past, i)) {
        dpor_race(st, st.size(), top, i, false, -1, action{}, e.past);
      }
    }
  }

  /// A frame's own race entries: each process at its node, and each visible process also at the
  /// virtual node V = num_nodes() that stands for "the property's observation" (visibility dependence).
  std::vector<dpor_entry> own_entries(const dpor_frame& f) const {
    std::vector<dpor_entry> out;
    for (std::size_t q = 0; q < f.pending.size(); ++q) out.push_back({f.pending[q].to, std::int32_t(q), dpor_bits{}});
    for (std::size_t q = 0; q < f.visible.size(); ++q)
      if (f.visible[q]) out.push_back({node_id(x_.g_->num_nodes()), std::int32_t(q), dpor_bits{}});
    return out;
  }

  /// A child's summary in the parent's symbols; the parent's event created the child's processes it did
  /// not have, and drops the entries at the node it changed (those races are with the event itself, and
  /// were found below).
  std::vector<dpor_entry> lift(const dpor_frame& parent, const dpor_frame& child, const std::vector<dpor_entry>& sum) const {
    const std::size_t n = parent.last_useful.size();
    const std::size_t vnode = x_.g_->num_nodes();  // the virtual node of the visibility dependence
    dpor_bits event{};  // the parent's event: its process and the node's last change before it
    set_sym(event, n + parent.which);
    set_sym(event, parent.node);
    if (parent.visible_event) set_sym(event, vnode);  // and the last visible event before it
    std::vector<std::int32_t> parent_index(child.pending.size(), -1);
    std::vector<char> used(parent.pending.size(), 0);
    for (std::size_t q = 0; q < child.pending.size(); ++q)
      for (std::size_t pq = 0; pq < parent.pending.size(); ++pq)
        if (!used[pq] && pq != parent.which && child.pending[q].creator == parent.pending[pq].creator && same_content(child.pending[q], parent.pending[pq])) {
          parent_index[q] = std::int32_t(pq);
          used[pq] = 1;
          break;
        }
    std::vector<dpor_entry> out;
    out.reserve(sum.size());
    for (const auto& e : sum) {
      if (parent.useful && e.v == parent.node) continue;
      if (parent.visible_event && e.v == vnode) continue;
      dpor_entry x{e.v, -1, dpor_bits{}};
      if (e.self >= 0) {
        if (parent_index[std::size_t(e.self)] >= 0) continue;  // a process of the parent: one of its own entries
        x.past = event;
      } else {
        any_sym(e.past, [&](std::size_t s) {
          if (s < n) {
            if ((parent.useful && s == parent.node) || (parent.visible_event && s == vnode)) or_syms(x.past, event);
            else set_sym(x.past, s);
          } else if (parent_index[s - n] >= 0) {
            set_sym(x.past, n + std::size_t(parent_index[s - n]));
          } else {
            or_syms(x.past, event);
          }
          return false;
        });
      }
      out.push_back(x);
    }
    return out;
  }

  /// Union of two summaries, kept small: the entries of one node whose process is not one of the state's
  /// become one entry whose causes are the *common* causes. That entry races whenever one of them did
  /// (fewer causes, fewer events ordered before it), and what its race adds is valid for each of them (a
  /// process that leads to all of them, or else every enabled action): over-approximation only costs
  /// extra backtracking.
  static void merge_entries(std::vector<dpor_entry>& into, std::vector<dpor_entry>&& more) {
    into.insert(into.end(), more.begin(), more.end());
    std::sort(into.begin(), into.end());
    std::size_t out = 0;
    for (std::size_t i = 0; i < into.size(); ++i) {
      if (out > 0 && into[out - 1].v == into[i].v && into[out - 1].self == into[i].self) {
        if (into[i].self >= 0) continue;  // the same process of the state: identical entries
        for (std::size_t w = 0; w < into[i].past.size(); ++w) into[out - 1].past[w] &= into[i].past[w];
        continue;
      }
      into[out++] = into[i];
    }
    into.resize(out);
  }

  result run(const std::vector<property>& props) const {
    const auto t0 = std::chrono::steady_clock::now();
    const bool persistent = x_.opt_.reduction == explore_reduction::dpor;  // false: sleep sets alone
    const bool stays_ignored = persistent && declares_ignored_messages_stay_ignored<P>;
    const bool caching = x_.opt_.dpor_state_caching || !persistent;
    const std::size_t n = x_.g_->num_nodes();
    // The visibility dependence, for `always` and `sometimes` properties that are not node-local
    // (proofs/explorer.md, "Invariants under dpor"): an event that changes what such a property reads at
    // its node is visible, and every visible event also "changes" a virtual node V = n, so visible events
    // are ordered among themselves like the events of one node (races, happens-before, sleep sets).
    std::vector<const property*> observed;
    if (persistent)
      for (const auto& pr : props)
        if ((pr.when == property::kind::always && !pr.node_local) || pr.when == property::kind::sometimes) observed.push_back(&pr);
    const bool vis = !observed.empty() && !x_.opt_.testing_ignore_visibility;
    const std::size_t slots = n + (vis ? 1 : 0);  // last_useful entries: the nodes, then V
    auto visible_at = [&](const gstate& before, const gstate& after, node_id v) {
      for (const property* pr : observed) {
        if (pr->observes) {
          if (pr->observes(v, before.nodes[v]) != pr->observes(v, after.nodes[v])) return true;
          continue;
        }
        if (!(before.nodes[v] == after.nodes[v])) return true;
        auto own_timers = [v](const gstate& x) {
          std::vector<typename gstate::pending_timer> t;
          for (const auto& tm : x.timers) if (tm.node == v) t.push_back(tm);
          return t;
        };
        auto own_actuators = [v](const gstate& x) {
          std::vector<std::pair<node_id, frequency>> t;
          for (const auto& a : x.actuators) if (a.first == v) t.push_back(a);
          return t;
        };
        if (own_timers(before) != own_timers(after) || own_actuators(before) != own_actuators(after)) return true;
      }
      return false;
    };
    auto mark_visible = [&](dpor_frame& f) {
      if (!vis) return;
      f.visible.assign(f.pending.size(), 0);
      for (std::size_t q = 0; q < f.pending.size(); ++q) f.visible[q] = visible_at(f.s, x_.apply(f.s, pending_action(f.pending[q])), f.pending[q].to);
    };
    auto visible_action = [&](const dpor_frame& f, const action& b) {
      for (std::size_t q = 0; q < f.pending.size(); ++q)
        if (pending_action(f.pending[q]) == b) return f.visible[q] != 0;
      throw std::logic_error("explorer: dpor: an action of the sleep set is not enabled");
    };
    result r;
    checker chk(props);
    visited_table seen;               // stateful: key -> cache index; stateless: distinct states, for the report
    std::vector<dpor_cached> cache;
    std::size_t cache_bytes = 0;
    std::unordered_set<std::uint64_t> quiescent;
    std::vector<dpor_frame> st;
    std::size_t stack_bytes = 0;
    auto frame_bytes = [&](const dpor_frame& f) {
      return x_.state_bytes(f.s) + f.pending.capacity() * sizeof(dpor_pending) + f.last_useful.size() * 8 + f.summary.capacity() * sizeof(dpor_entry) + f.visible.capacity() +
             (f.backtrack.capacity() + f.done.capacity() + f.sleep.capacity()) * sizeof(action);
    };
    auto path = [&]() {
      std::vector<action> out;
      for (std::size_t k = 0; k + 1 < st.size(); ++k) out.push_back(st[k].done.back());
      return out;
    };
    auto fold = [&](dpor_frame& parent, bool any, std::uint64_t most, std::uint64_t fewest) {
      if (!any) return;
      const std::uint64_t w = parent.sent;
      parent.most = parent.any_run ? std::max(parent.most, w + most) : w + most;
      parent.fewest = parent.any_run ? std::min(parent.fewest, w + fewest) : w + fewest;
      parent.any_run = true;
    };
    auto violation = [&](std::string name) {
      r.verdict = explore_verdict::violated;
      r.violated = std::move(name);
      r.counterexample = path();
      r.violating_state = st.back().s;
    };
    auto store = x_.make_store(r);
    // A new top of the path: check it, detect races, choose its first action. False: stop (violation).
    auto enter = [&]() -> bool {
      dpor_frame& f = st.back();
      ++r.states;
      r.max_depth = std::max<std::uint64_t>(r.max_depth, st.size() - 1);
      if (!caching) {
        const auto [id, fresh] = seen.insert(f.key, r.distinct_states);
        if (fresh) { store.fresh(id, f.s); ++r.distinct_states; }
        else store.hit(id, f.s);
      }
      stack_bytes += frame_bytes(f);
      const property* bad = chk.check(f.s);
      for (std::size_t i : chk.newly_seen) r.witnesses.emplace_back(props[i].name, path());
      if (bad) { violation(bad->name); return false; }
      if (f.s.quiescent()) {
        ++r.runs;
        if (quiescent.insert(f.key.first).second && x_.opt_.keep_quiescent_states) r.quiescent.push_back(f.s);
        f.any_run = true;
        return true;
      }
      if (!persistent) {  // sleep sets alone: every enabled action that does not sleep
        for (const auto& a : x_.actions(f.s))
          if (!asleep(f, a)) f.backtrack.push_back(a);
        return true;
      }
      if (x_.opt_.dpor_detect_races) {
        dpor_frame top = std::move(st.back());  // race detection reads the path below it
        st.pop_back();
        dpor_detect(st, top, own_entries(top));
        st.push_back(std::move(top));
      }
      dpor_frame& t = st.back();
      const auto all = x_.actions(t.s);
      if (stays_ignored) {
        for (const auto& a : all) {
          if (a.what != action::kind::deliver) continue;
          std::uint64_t sent = 0;
          const gstate u = x_.apply(t.s, a, &sent);
          if (sent == 0 && u.nodes[a.to] == t.s.nodes[a.to] && u.timers == t.s.timers && u.actuators == t.s.actuators) {
            t.forced = true;  // {a} is persistent; if a sleeps, every run from here is covered elsewhere
            if (!asleep(t, a)) t.backtrack = {a};
            return true;
          }
        }
      }
      for (const auto& a : all)
        if (!asleep(t, a)) { t.backtrack = {a}; break; }
      return true;
    };
    auto make_processes = [&](dpor_frame& f) {
      if (slots + f.pending.size() > dpor_max_symbols)
        throw std::invalid_argument("explorer: reduction dpor: more than " + std::to_string(dpor_max_symbols) + " nodes and pending messages/timers in one state");
      sort_pending(f.pending);
      mark_visible(f);
    };
    {
      dpor_frame root;
      root.s = x_.initial_state();
      root.last_useful.assign(slots, -1);
      for (const auto& m : root.s.msgs) root.pending.push_back({m.from, m.to, m.msg, 0, false, -1, hash_value(m.msg)});
      for (const auto& tm : root.s.timers) root.pending.push_back({no_node, tm.node, {}, tm.timer, true, -1, 0});
      make_processes(root);
      root.key = x_.fingerprint(root.s);
      if (caching) { seen.insert(root.key, 0); store.fresh(0, root.s); cache.push_back({pack({}, {}), 0, 0, false, true}); r.distinct_states = 1; }
      st.push_back(std::move(root));
    }
    const std::uint64_t start_sent = x_.initial_messages();
    if (!enter()) { X::finish(r, t0); return r; }
    bool bounded = false;
    while (!st.empty()) {
      dpor_frame& f = st.back();
      const action* next = nullptr;
      for (const auto& a : f.backtrack)
        if (std::find(f.done.begin(), f.done.end(), a) == f.done.end() && !asleep(f, a)) { next = &a; break; }
      if (!next) {  // finished: record it, hand its summary and message counts to the parent
        stack_bytes -= std::min(stack_bytes, frame_bytes(f));
        dpor_frame done = std::move(st.back());
        st.pop_back();
        if (caching) {
          dpor_cached& c = cache[done.id];
          cache_bytes -= std::min(cache_bytes, c.blob.capacity());
          std::vector<std::uint8_t> slept;
          std::vector<dpor_entry> sum;
          unpack(c.blob, &slept, &sum);
          merge_entries(sum, std::move(done.summary));
          c.blob = pack(slept, sum);
          if (done.any_run) {
            c.most = c.any_run ? std::max(c.most, done.most) : done.most;
            c.fewest = c.any_run ? std::min(c.fewest, done.fewest) : done.fewest;
            c.any_run = true;
          }
          c.on_path = false;
          cache_bytes += c.blob.capacity();
        }
        if (st.empty()) {
          if (done.any_run) { r.max_messages = start_sent + done.most; r.min_messages = start_sent + done.fewest; }
          break;
        }
        dpor_frame& parent = st.back();
        if (caching && persistent) {
          std::vector<dpor_entry> sum;
          unpack(cache[done.id].blob, nullptr, &sum);
          merge_entries(sum, own_entries(done));
          merge_entries(parent.summary, lift(parent, done, sum));
        }
        if (caching) fold(parent, cache[done.id].any_run, cache[done.id].most, cache[done.id].fewest);  // every run found from it
        else fold(parent, done.any_run, done.most, done.fewest);
        continue;
      }
      if (x_.out_of_budget(r, seen.peak_bytes() + X::vector_peak_bytes(cache, sizeof(dpor_cached) + 16) + cache_bytes + quiescent.size() * 48 + stack_bytes + store.bytes(), st.size(), t0)) {
        bounded = true;
        break;
      }
      const action a = *next;
      f.done.push_back(a);
      ++r.transitions;
      const std::int64_t k = std::int64_t(st.size()) - 1;
      // The process it executes (for equal copies, the earliest-created one: fewer happens-before facts,
      // so at most extra backtracking), and what it changes.
      std::size_t which = f.pending.size();
      for (std::size_t q = 0; q < f.pending.size(); ++q)
        if (pending_action(f.pending[q]) == a && (which == f.pending.size() || f.pending[q].creator < f.pending[which].creator)) which = q;
      if (which == f.pending.size()) throw std::logic_error("explorer: dpor action without a process");
      dpor_frame c;
      std::uint64_t sent = 0;
      c.s = x_.apply(f.s, a, &sent);
      const node_id v = a.to;
      f.which = which;
      f.node = v;
      f.sent = sent;
      f.creator = f.pending[which].creator;
      f.useful = !stays_ignored || sent != 0 || !(c.s.nodes[v] == f.s.nodes[v]) || c.s.timers != f.s.timers || c.s.actuators != f.s.actuators;
      f.visible_event = vis && visible_at(f.s, c.s, v);
      if (vis && !f.visible_event)  // what the reduction relies on, checked on every event it explores
        for (const property* pr : observed)
          if (pr->holds(f.s) != pr->holds(c.s))
            throw std::invalid_argument("explorer: reduction dpor: property \"" + pr->name + "\" changed its value at an event that changes nothing it declares to read " +
                                        "at node " + std::to_string(v) + (pr->observes ? " (its `observes` projection is incomplete" : " (it reads more than node states, timers and actuators") +
                                        "; if it reads in-flight messages, set reads_messages)");
      f.hb.clear();
      auto add_past = [&](std::int64_t e) {
        if (e < 0) return;
        set_bit(f.hb, e);
        const auto& h = st[std::size_t(e)].hb;
        if (f.hb.size() < h.size()) f.hb.resize(h.size(), 0);
        for (std::size_t w = 0; w < h.size(); ++w) f.hb[w] |= h[w];
      };
      add_past(f.creator);
      add_past(f.last_useful[v]);  // dependence: the earlier events at v that changed it
      if (f.visible_event) add_past(f.last_useful[n]);  // and the earlier visible events
      // Sleep set of the child: what slept here or was explored here before a, if independent of a (another
      // node, or a is a delivery that changes nothing).
      for (const auto* from : {&f.sleep, &f.done})
        for (const auto& b : *from)
          if (!(b == a) && (b.to != v || !f.useful || x_.opt_.testing_wrong_independence) && !(f.visible_event && visible_action(f, b))) add_once(c.sleep, b);
      c.last_useful = f.last_useful;
      if (f.useful) c.last_useful[v] = k;
      if (f.visible_event) c.last_useful[n] = k;
      // The child's processes: the parent's, minus the one executed, plus what the event created.
      c.pending = f.pending;
      c.pending.erase(c.pending.begin() + std::ptrdiff_t(which));
      std::vector<typename gstate::in_flight> before, after;
      for (const auto& m : f.s.msgs) if (m.from == v) before.push_back(m);
      for (const auto& m : c.s.msgs) if (m.from == v) after.push_back(m);
      for (const auto& m : after) {
        auto it = std::find(before.begin(), before.end(), m);
        if (it != before.end()) { before.erase(it); continue; }
        c.pending.push_back({m.from, m.to, m.msg, 0, false, k, hash_value(m.msg)});
      }
      // Absorb (only with explore_options::testing_dpor_absorb, the broken combination the campaign must
      // catch): copies to v that v's new state ignores are gone from c.s, so their processes go too. The
      // race of a copy absorbed when sent is lost, which is why the combination is refused.
      if (x_.opt_.absorb)
        std::erase_if(c.pending, [&](const dpor_pending& p) {
          if (p.is_timer) return false;
          const bool gone = std::none_of(c.s.msgs.begin(), c.s.msgs.end(), [&](const auto& m) { return m.from == p.from && m.to == p.to && m.msg == p.msg; });
          if (gone && persistent && x_.opt_.dpor_detect_races) add_once(f.backtrack, pending_action(p));
          return gone;
        });
      // Timers the event cancelled. An event that disables another is dependent with it: the cancelled
      // firing races with this event, and the race is decided here — the firing was enabled in this
      // state, so Flanagan and Godefroid's rule adds it to this state's backtrack set. (Without this, a
      // run in which the timer fires first is never tried once the cancelling event is explored: the
      // disabled process is gone from every later state, so no later race check can see it.)
      std::erase_if(c.pending, [&](const dpor_pending& p) {
        const bool cancelled = p.is_timer && p.to == v && std::none_of(c.s.timers.begin(), c.s.timers.end(), [&](const auto& tm) { return tm.node == v && tm.timer == p.timer; });
        if (cancelled && persistent && x_.opt_.dpor_detect_races && !x_.opt_.testing_ignore_disabling) add_once(f.backtrack, pending_action(p));
        return cancelled;
      });
      for (const auto& tm : c.s.timers)
        if (tm.node == v && std::none_of(c.pending.begin(), c.pending.end(), [&](const dpor_pending& p) { return p.is_timer && p.to == v && p.timer == tm.timer; }))
          c.pending.push_back({no_node, v, {}, tm.timer, true, k, 0});
      make_processes(c);
      c.key = x_.fingerprint(c.s);
      std::uint64_t id = 0;
      bool fresh = true;
      if (caching) {
        std::tie(id, fresh) = seen.insert(c.key, cache.size());
        if (fresh) store.fresh(id, c.s);
        else store.hit(id, c.s);
      }
      const bool repeats = caching ? !fresh && cache[id].on_path
                                   : std::any_of(st.begin(), st.end(), [&](const dpor_frame& x) { return x.key == c.key; });
      if (repeats) {  // a state repeats on the path: a run that never ends
        violation("termination");
        r.counterexample.push_back(a);
        r.violating_state = c.s;
        X::finish(r, t0);
        return r;
      }
      if (caching) {
        c.id = id;
        if (fresh) {
          cache.push_back({pack(sleep_positions(c), {}), 0, 0, false, true});
          cache_bytes += cache.back().blob.capacity();
          ++r.distinct_states;
        } else {
          dpor_cached& e = cache[id];
          std::vector<std::uint8_t> slept, now = sleep_positions(c);
          std::vector<dpor_entry> esum;
          unpack(e.blob, &slept, &esum);
          const bool covered = std::includes(now.begin(), now.end(), slept.begin(), slept.end());
          if (covered) {  // explored before with no more pruning than now: reuse its summary and counts
            dpor_frame& parent = st.back();
            if (persistent) {
              merge_entries(esum, own_entries(c));
              if (x_.opt_.dpor_detect_races) dpor_detect(st, c, x_.opt_.dpor_use_summaries ? esum : own_entries(c));
              merge_entries(parent.summary, lift(parent, c, esum));
            }
            fold(parent, e.any_run, e.most, e.fewest);
            continue;
          }
          // Explored before, but what slept then may not sleep now: explore it again with the smaller set.
          std::vector<std::uint8_t> both;
          std::set_intersection(slept.begin(), slept.end(), now.begin(), now.end(), std::back_inserter(both));
          cache_bytes -= std::min(cache_bytes, e.blob.capacity());
          e.blob = pack(both, esum);
          cache_bytes += e.blob.capacity();
          e.on_path = true;
        }
      }
      st.push_back(std::move(c));
      if (!enter()) { X::finish(r, t0); return r; }
    }
    r.quiescent_fingerprints.assign(quiescent.begin(), quiescent.end());
    r.quiescent_states = quiescent.size();
    if (!bounded)
      if (const property* unmet = chk.unmet_sometimes()) { r.verdict = explore_verdict::violated; r.violated = unmet->name; }
    if (bounded) {
      r.verdict = explore_verdict::bound;
      r.max_messages.reset();
      r.min_messages.reset();
    } else {
      r.termination_checked = true;
    }
    X::finish(r, t0);
    return r;
  }

private:
  const X& x_;
};

}  // namespace wsan::detail
