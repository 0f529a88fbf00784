// wsan/holes/decentralized.hpp — coordinate-free hole detection as one node program (dissertation §4.3, after
// Yao, Zhang, Kanno and Selmic [75]; the design is the distributed reduction of Dlotko, Ghrist, Juda and
// Mrozek, field_notes §2.3 (a)). Each node knows only its alive neighbours (a neighbour-discovery phase)
// and learns everything else by messages. The argument is written out in proofs/decentralized_holes.md.
//
// 1. Reduction (3 synchronised rounds per step pair, `collapse_pairs` pairs): every node broadcasts once per
//    round, and handles round r when it holds the round-r message of every alive neighbour (an
//    α-synchroniser: a neighbour is at most one round ahead, so two inbox slots suffice). Round 3p: lists
//    of complex neighbours, then every *dominated vertex* (N[v] ⊆ N[u] for a neighbour u with a larger key
//    (|N(u)|, u)) leaves — a strong collapse. Round 3p+1: lists again (with the removals), and each node
//    finds its *dominated edges* (N[u] ∩ N[v] ⊆ N[w], w the lowest such id). Round 3p+2: the dominated edge
//    lists; an edge leaves unless a dominated edge of lower key lies in D(e) = {uw, vw} ∪ {wx : x common}
//    — an edge collapse (Boissonnat–Pritam). Both ends of an edge decide it alike from the same facts.
//    Every step keeps the flag complex's homotopy type, whatever was decided in parallel (proof file §2).
// 2. Gathering: each node left in the reduced complex (the core) makes one record — its core neighbours and
//    its alive original neighbours that are core. An echo wave with extinction over core edges gathers the
//    records of each core component at its least id: a node below all its core neighbours starts a wave,
//    a lower wave replaces a higher one, and a node that has heard every core neighbour in its wave sends
//    its subtree's records to its parent (unicast). Only the least id's wave completes, at that id, which
//    then computes the component's holes with the centralized detector (holes.hpp) and sends each child the
//    cycles through its subtree (unicast); every node keeps the cycles it lies on (proof file §4).
// 3. Tight cycles: the core's cycles go round the holes but the edge collapses removed short cuts. The
//    component's induced original graph G[C] is used instead when its β₁ equals the core's (then its
//    cycles are a basis too, proof file §3), and every cycle is shortened by the triangle rule x–y–z → x–z
//    when xz is an original edge (the triangle xyz is filled: the class is unchanged).
// Decisions where the published descriptions are silent: static tie-breaking keys (so parallel collapses
// cannot undo each other), a fixed number of reduction rounds (soundness never depends on it, only the
// core's size), the core gathered at one node per component (Dlotko et al. gather the reduced complex too;
// the echo also tells every node when the answer is final, so no separate termination detection).
// Costs: 3 broadcasts per step pair per node, then per wave a node joins one broadcast and one echo, and one
// result message; echoes carry subtrees (the leader receives its component's records: O(core) words).
// Limits: crashes during detection are outside the model (a node waits for every neighbour it discovered);
// extinction can make a node join several waves (each lower than the last) before the least one arrives.
#pragma once

#include <algorithm>  // std::sort, std::lower_bound, std::binary_search, std::unique, std::rotate, std::reverse, std::merge
#include <cstdint>    // std::uint8_t, std::uint32_t, std::uint64_t
#include <iterator>   // std::back_inserter
#include <memory>     // std::shared_ptr, std::make_shared
#include <mutex>      // std::mutex, std::lock_guard
#include <span>       // std::span
#include <stdexcept>  // std::logic_error
#include <unordered_map>  // std::unordered_map
#include <utility>    // std::pair
#include <vector>     // std::vector

#include "wsan/core/program.hpp"
#include "wsan/core/topology.hpp"
#include "wsan/core/value_hash.hpp"
#include "wsan/holes/holes.hpp"
#include "wsan/run/observer.hpp"
#include "wsan/run/rounds.hpp"

namespace wsan {

namespace detail {
/// Deliberately broken variants, for the tests that show the checks can fail (never set otherwise).
enum class hole_detection_mutation : std::uint8_t {
  none,
  twins_both_leave,    ///< a vertex leaves for any dominating neighbour, keys ignored (twins remove each other)
  no_common_blocking,  ///< an edge is blocked only by uw and vw, not by the edges wx of D(e)
  no_blocking,         ///< every dominated edge leaves at once
  early_echo,          ///< gathering: a node echoes (or the leader computes) one core neighbour short
};
}  // namespace detail

struct decentralized_hole_options {
  /// Reduction step pairs (vertex step + edge step, 3 rounds). 0: no reduction, the whole network is gathered.
  std::uint32_t collapse_pairs = 12;
  bool edge_collapse = true;  ///< off: vertex (strong) collapses only, which never lengthen a shortest cycle
  bool tighten = true;        ///< G[C] when it is safe, then the triangle rule (else the core's cycles as found)
  detail::hole_detection_mutation mutation = detail::hole_detection_mutation::none;  ///< tests only
};

/// One hole-detection record of the gathering phase.
struct hole_record {
  node_id origin = no_node;
  std::vector<node_id> core;      ///< origin's neighbours in the reduced complex
  std::vector<node_id> original;  ///< origin's alive original neighbours that are in the core
  friend bool operator==(const hole_record&, const hole_record&) = default;
  friend std::uint64_t hash_value(const hole_record& r) { return hash_fields(r); }
};

struct hole_detection_message {
  enum class kind : std::uint8_t { round, wave, echo, result } what = kind::round;
  std::uint32_t round = 0;
  bool removed = false;        ///< round: the sender has left the complex (a dominated vertex)
  std::vector<node_id> list;   ///< round 3p, 3p+1: complex neighbours; 3p+2: far ends of dominated edges
  node_id label = no_node;     ///< wave, echo, result: the wave (its initiator's id)
  node_id parent = no_node;    ///< wave: the sender's parent in that wave (no_node: the sender started it)
  std::vector<hole_record> records;  ///< echo: the records of the sender's subtree, by origin
  std::uint32_t size = 0, beta1 = 0;  ///< result: the component's size and β₁
  std::vector<std::vector<node_id>> cycles;  ///< result: the component's cycles through the receiver's subtree
  friend bool operator==(const hole_detection_message&, const hole_detection_message&) = default;
  friend std::uint64_t hash_value(const hole_detection_message& m) { return hash_fields(m); }
};

struct hole_detection_slot {
  bool has = false;
  bool removed = false;
  std::vector<node_id> list;
  friend bool operator==(const hole_detection_slot&, const hole_detection_slot&) = default;
  friend std::uint64_t hash_value(const hole_detection_slot& s) { return hash_fields(s); }
};

struct hole_detection_state {
  struct inbox_t {
    std::vector<hole_detection_slot> cur, next;  ///< by alive-neighbour index: rounds `round` and `round + 1`
    std::vector<char> gone;                      ///< by alive-neighbour index: known to have left the complex
    std::vector<std::vector<node_id>> snap;      ///< by alive-neighbour index: its last list (filtered)
    friend bool operator==(const inbox_t&, const inbox_t&) = default;
    friend std::uint64_t hash_value(const inbox_t& s) { return hash_fields(s); }
  };
  struct result_t {
    bool done = false;                        ///< the component is known and its holes computed
    node_id component_min = no_node;          ///< the least id of the core component
    std::uint32_t component_size = 0, component_beta1 = 0;
    std::vector<std::vector<node_id>> cycles;  ///< the component's hole cycles through this node (canonical)
    friend bool operator==(const result_t&, const result_t&) = default;
    friend std::uint64_t hash_value(const result_t& s) { return hash_fields(s); }
  };
  std::uint32_t round = 0;
  bool started = false;    ///< on_start ran (a neighbour's round-0 message can arrive before it)
  bool removed = false;    ///< this node left the complex (dominated vertex)
  bool gathering = false;  ///< the reduction is over
  std::vector<node_id> nbrs;  ///< complex neighbours (sorted)
  std::vector<node_id> dom;   ///< far ends of this node's dominated edges (rounds 3p+1 → 3p+2)
  inbox_t in;
  // Gathering (an echo wave with extinction over the core component, proof file §4).
  hole_record own{};                  ///< this node's record
  node_id label = no_node;            ///< the wave this node is in (no_node: none yet; lower ids win)
  node_id parent = no_node;           ///< its parent in that wave (no_node: it started the wave)
  std::vector<node_id> heard;         ///< core neighbours heard from in that wave (sorted)
  std::vector<hole_record> bundle;    ///< this node's and its children's subtree records (sorted by origin)
  std::vector<std::pair<node_id, std::vector<node_id>>> children;  ///< child -> its subtree's nodes (sorted)
  bool echoed = false;                ///< this wave is complete here (echo sent, or the leader computed)
  std::vector<std::pair<node_id, hole_detection_message>> early;  ///< gathering messages heard before the reduction ended
  result_t result;
  friend bool operator==(const hole_detection_state&, const hole_detection_state&) = default;
  friend std::uint64_t hash_value(const hole_detection_state& s) { return hash_fields(s); }
};

namespace detail {
inline bool sorted_has(std::span<const node_id> xs, node_id x) { return std::binary_search(xs.begin(), xs.end(), x); }
inline void sorted_erase(std::vector<node_id>& xs, node_id x) {
  auto it = std::lower_bound(xs.begin(), xs.end(), x);
  if (it != xs.end() && *it == x) xs.erase(it);
}
/// A cycle as the same node list at every node: rotated to its least id, then the direction whose second
/// node is the smaller.
inline std::vector<node_id> canonical_cycle(std::vector<node_id> c) {
  if (c.size() < 2) return c;
  std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
  if (c.size() > 2 && c.back() < c[1]) std::reverse(c.begin() + 1, c.end());
  return c;
}
}  // namespace detail

/// The decentralized hole detector (see the header comment). `alive_neighbours[v]`: what v's neighbour
/// discovery gave it (sorted); `hole_detection_program(g, dead)` builds them from the graph's alive part.
class hole_detection_program {
public:
  using message = hole_detection_message;
  using state = hole_detection_state;
  /// A copy this node ignores now it ignores in every later state (explorer --absorb, proofs/explorer.md):
  /// a round message for a past round or a filled slot (rounds only grow), any round message once gathering,
  /// once gathering a wave message of a higher wave than its own (its wave only ever gets lower), of its own
  /// wave from a neighbour already heard or from its child, a result not from its parent in its wave, any
  /// gathering message from a non-core neighbour (the core is final then) or after its result; anything at a
  /// node that left the complex, anything from a node it did not discover. (A round message two rounds ahead
  /// would be ignored and later accepted, but the synchroniser never lets one exist.)
  static constexpr bool ignored_messages_stay_ignored = true;

  hole_detection_program(const graph& g, std::span<const char> dead = {}, decentralized_hole_options o = {}) : o_(o) {
    const auto is_dead = [&](node_id v) { return v < dead.size() && dead[v]; };
    nbrs_.resize(g.num_nodes());
    for (node_id v = 0; v < g.num_nodes(); ++v)
      if (!is_dead(v))
        for (node_id u : g.neighbours(v))
          if (u != v && !is_dead(u)) nbrs_[v].push_back(u);
    for (auto& l : nbrs_) {
      std::sort(l.begin(), l.end());
      l.erase(std::unique(l.begin(), l.end()), l.end());
    }
  }
  const decentralized_hole_options& options() const { return o_; }
  std::uint32_t rounds() const { return 3 * o_.collapse_pairs; }

  state initial_state(node_id v) const {
    state s;
    const std::size_t k = v < nbrs_.size() ? nbrs_[v].size() : 0;
    s.in.cur.assign(k, {});
    s.in.next.assign(k, {});
    s.in.gone.assign(k, 0);
    s.in.snap.assign(k, {});
    return s;
  }
  void on_start(state& s, context<message>& ctx) const {
    s.started = true;
    s.nbrs = alive(ctx.self());
    if (rounds() == 0) return start_gathering(s, ctx);
    ctx.broadcast(round_message(s));
    advance(s, ctx);
  }
  void on_message(state& s, node_id from, const message& m, context<message>& ctx) const {
    const auto& mine = alive(ctx.self());
    const auto it = std::lower_bound(mine.begin(), mine.end(), from);
    if (it == mine.end() || *it != from) return;  // not a neighbour this node discovered
    const std::size_t i = std::size_t(it - mine.begin());
    if (m.what != message::kind::round) return on_gather(s, from, m, ctx);
    if (s.gathering) return;
    // The synchroniser: a neighbour is at most one round ahead (it waits for this node's message of the
    // round it is in), so a message is for this round or the next; a duplicate is ignored.
    auto* slot = m.round == s.round ? &s.in.cur[i] : m.round == s.round + 1 ? &s.in.next[i] : nullptr;
    if (!slot || slot->has) return;
    *slot = {true, m.removed, m.list};
    advance(s, ctx);
  }
  void on_timer(state&, timer_id, context<message>&) const {}

private:
  const std::vector<node_id>& alive(node_id v) const {
    static const std::vector<node_id> none;
    return v < nbrs_.size() ? nbrs_[v] : none;
  }
  std::size_t index_of(node_id self, node_id u) const {
    const auto& mine = alive(self);
    return std::size_t(std::lower_bound(mine.begin(), mine.end(), u) - mine.begin());
  }
  message round_message(const state& s) const {
    message m;
    m.round = s.round;
    m.removed = s.removed;
    m.list = s.round % 3 == 2 ? s.dom : s.nbrs;
    return m;
  }
  void advance(state& s, context<message>& ctx) const {
    while (s.started && !s.gathering && std::all_of(s.in.cur.begin(), s.in.cur.end(), [](const hole_detection_slot& x) { return x.has; })) {
      handle_round(s, ctx.self());
      ++s.round;
      s.in.cur.swap(s.in.next);
      for (auto& x : s.in.next) x = {};
      if (s.round == rounds()) return start_gathering(s, ctx);
      ctx.broadcast(round_message(s));
    }
  }
  /// The edge uv's dominator in the current snapshot (the lowest id w with N[u] ∩ N[v] ⊆ N[w]), or no_node,
  /// and the common neighbours. Computed at u from u's list and the neighbours' lists (filtered by u's
  /// knowledge of removals, which covers every node it inspects: all lie in N[u]).
  std::pair<node_id, std::vector<node_id>> dominator(const state& s, node_id self, node_id v) const {
    std::vector<node_id> common;
    const auto& lv = s.in.snap[index_of(self, v)];
    for (node_id x : s.nbrs)
      if (x != v && detail::sorted_has(lv, x)) common.push_back(x);
    for (node_id w : common) {
      const auto& lw = s.in.snap[index_of(self, w)];
      bool ok = true;
      for (node_id x : common)
        if (x != w && !detail::sorted_has(lw, x)) { ok = false; break; }
      if (ok) return {w, common};
    }
    return {no_node, common};
  }
  void handle_round(state& s, node_id self) const {
    const auto& mine = alive(self);
    for (std::size_t i = 0; i < mine.size(); ++i)
      if (s.in.cur[i].removed && !s.in.gone[i]) s.in.gone[i] = 1, detail::sorted_erase(s.nbrs, mine[i]);
    const std::uint32_t step = s.round % 3;
    if (step == 0 || step == 1) {
      for (std::size_t i = 0; i < mine.size(); ++i) {
        auto& l = s.in.snap[i];
        l.clear();
        for (node_id x : s.in.cur[i].list) {
          const std::size_t j = index_of(self, x);
          if (!(j < mine.size() && mine[j] == x && s.in.gone[j])) l.push_back(x);
        }
      }
    }
    if (s.removed) return;
    if (step == 0) {
      // A dominated vertex leaves: N[self] ⊆ N[u] and (|N(u)|, u) > (|N(self)|, self). Every list of this
      // round is exact (removals were applied a round ago), so all nodes compute the same keys.
      for (node_id u : s.nbrs) {
        const auto& lu = s.in.snap[index_of(self, u)];
        if (std::pair(lu.size(), u) < std::pair(s.nbrs.size(), self) && o_.mutation != detail::hole_detection_mutation::twins_both_leave) continue;
        if (!detail::sorted_has(lu, self)) continue;
        bool sub = true;
        for (node_id x : s.nbrs)
          if (x != u && !detail::sorted_has(lu, x)) { sub = false; break; }
        if (sub) {
          s.removed = true;
          s.nbrs.clear();
          return;
        }
      }
    } else if (step == 1) {
      s.dom.clear();
      if (!o_.edge_collapse) return;
      for (node_id v : s.nbrs)
        if (dominator(s, self, v).first != no_node) s.dom.push_back(v);
    } else {
      if (!o_.edge_collapse) return;
      using key = std::pair<node_id, node_id>;
      const auto key_of = [](node_id a, node_id b) { return a < b ? key{a, b} : key{b, a}; };
      // Whether edge wz is dominated, as w announced it (w is an end of every edge of D(e)).
      const auto dominated = [&](node_id w, node_id z) {
        if (w == self) return detail::sorted_has(s.dom, z);
        return detail::sorted_has(s.in.cur[index_of(self, w)].list, z);
      };
      std::vector<node_id> leave;
      for (node_id v : s.dom) {
        const auto [w, common] = dominator(s, self, v);
        const key e = key_of(self, v);
        bool blocked = (key_of(self, w) < e && dominated(self, w)) || (key_of(v, w) < e && dominated(w, v));
        for (node_id x : common)
          if (!blocked && x != w && key_of(w, x) < e && dominated(w, x) && o_.mutation != detail::hole_detection_mutation::no_common_blocking) blocked = true;
        if (o_.mutation == detail::hole_detection_mutation::no_blocking) blocked = false;
        if (!blocked) leave.push_back(v);
      }
      for (node_id v : leave) detail::sorted_erase(s.nbrs, v);
    }
  }

  void start_gathering(state& s, context<message>& ctx) const {
    s.gathering = true;
    s.own = hole_record{ctx.self(), s.nbrs, {}};
    const auto& orig = alive(ctx.self());
    for (std::size_t i = 0; i < orig.size(); ++i)
      if (!s.in.gone[i]) s.own.original.push_back(orig[i]);
    s.in = {};
    s.dom.clear();
    if (s.removed) {
      s.early.clear();
      s.result.done = true;  // not in the core: on no hole cycle
      return;
    }
    // A node below all its core neighbours starts a wave (every component has one: its least id).
    if (s.nbrs.empty() || ctx.self() < s.nbrs.front()) adopt(s, ctx.self(), no_node, ctx);
    auto early = std::move(s.early);
    s.early.clear();
    for (auto& [from, m] : early) gather(s, from, m, ctx);
    complete(s, ctx);
  }
  void on_gather(state& s, node_id from, const message& m, context<message>& ctx) const {
    if (!s.gathering) {
      if (std::find(s.early.begin(), s.early.end(), std::pair(from, m)) == s.early.end()) s.early.emplace_back(from, m);
      return;
    }
    if (s.removed) return;
    gather(s, from, m, ctx);
    complete(s, ctx);
  }
  /// Joins wave `label` under `parent`: what was gathered for a larger wave is dropped, and the wave goes on.
  void adopt(state& s, node_id label, node_id parent, context<message>& ctx) const {
    s.label = label, s.parent = parent, s.echoed = false;
    s.heard.clear(), s.children.clear();
    s.bundle = {s.own};
    if (s.nbrs.empty()) return;
    message w;
    w.what = message::kind::wave, w.label = label, w.parent = parent;
    ctx.broadcast(w);
  }
  /// Echo with extinction (each core edge carries one message each way per wave: a wave, or the echo of
  /// a child): a wave of a lower id replaces the current one, a higher one is ignored. Only core neighbours
  /// count; the core is final here and both ends of an edge agree on it.
  void gather(state& s, node_id from, const message& m, context<message>& ctx) const {
    if (!detail::sorted_has(s.nbrs, from) || s.result.done) return;
    if (m.what == message::kind::result) {
      if (m.label == s.label && from == s.parent) finish(s, m.label, m.size, m.beta1, m.cycles, ctx);  // (it echoed: its parent waited for it)
      return;
    }
    if (m.label > s.label) return;  // an extinguished wave (no_node, "none yet", is above every id)
    if (m.label < s.label) {
      if (m.what != message::kind::wave) return;  // an echo can only answer a wave this node sent
      adopt(s, m.label, from, ctx);
    }
    if (detail::sorted_has(s.heard, from)) return;
    if (m.what == message::kind::wave && m.parent == ctx.self()) return;  // a child: its echo will count
    s.heard.insert(std::lower_bound(s.heard.begin(), s.heard.end(), from), from);
    if (m.what == message::kind::echo) {
      std::vector<node_id> sub;
      for (const auto& r : m.records) sub.push_back(r.origin);
      s.children.emplace_back(from, std::move(sub));
      std::vector<hole_record> merged;
      std::merge(s.bundle.begin(), s.bundle.end(), m.records.begin(), m.records.end(), std::back_inserter(merged),
                 [](const hole_record& x, const hole_record& y) { return x.origin < y.origin; });
      s.bundle.swap(merged);
    }
  }
  /// Every core neighbour heard: echo the subtree's records to the parent; at the wave's initiator (the
  /// component's least id, the only wave that completes) compute the component's holes and send them down.
  void complete(state& s, context<message>& ctx) const {
    const bool broken = o_.mutation == detail::hole_detection_mutation::early_echo && !s.nbrs.empty();
    if (s.echoed || s.label == no_node || s.heard.size() + (broken ? 1 : 0) < s.nbrs.size()) return;
    s.echoed = true;
    if (s.parent != no_node) {
      message e;
      e.what = message::kind::echo, e.label = s.label, e.records = s.bundle;
      ctx.send(s.parent, e);
      return;
    }
    std::vector<node_id> comp;
    for (const auto& r : s.bundle) comp.push_back(r.origin);
    const auto holes = cache_->get(s.bundle, [&] { return component_holes(comp, s.bundle); });
    finish(s, s.label, std::uint32_t(comp.size()), std::uint32_t(holes->beta1), holes->cycles, ctx);
  }
  /// The component is known: keep the cycles through this node, and pass each child those through its subtree.
  void finish(state& s, node_id label, std::uint32_t size, std::uint32_t beta1, const std::vector<std::vector<node_id>>& cycles,
              context<message>& ctx) const {
    s.result.done = true;
    s.result.component_min = label;
    s.result.component_size = size;
    s.result.component_beta1 = beta1;
    for (const auto& c : cycles)
      if (std::find(c.begin(), c.end(), ctx.self()) != c.end()) s.result.cycles.push_back(c);
    for (const auto& [child, sub] : s.children) {
      message r;
      r.what = message::kind::result, r.label = label, r.size = size, r.beta1 = beta1;
      for (const auto& c : cycles) {
        bool touches = false;
        for (node_id x : c) touches = touches || detail::sorted_has(sub, x);
        if (touches) r.cycles.push_back(c);
      }
      ctx.send(child, r);
    }
    s.bundle.clear(), s.children.clear(), s.heard.clear();
  }

  struct component_result {
    std::size_t beta1 = 0;
    std::vector<std::vector<node_id>> cycles;  ///< canonical, sorted, global ids
  };
  /// The holes of one core component from its records (comp: its nodes, ascending; recs: their records).
  component_result component_holes(const std::vector<node_id>& comp, const std::vector<hole_record>& recs) const {
    const auto local = [&](node_id v) { return node_id(std::lower_bound(comp.begin(), comp.end(), v) - comp.begin()); };
    std::vector<std::pair<node_id, node_id>> ek, eg;
    for (const hole_record& r : recs) {
      const node_id v = r.origin;
      for (node_id y : r.core)  // (every core neighbour is in the component; only a broken gathering misses one)
        if (v < y && std::binary_search(comp.begin(), comp.end(), y)) ek.emplace_back(local(v), local(y));
      for (node_id y : r.original)
        if (v < y && std::binary_search(comp.begin(), comp.end(), y)) eg.emplace_back(local(v), local(y));
    }
    const graph k = graph::from_edges(comp.size(), ek), gc = graph::from_edges(comp.size(), eg);
    hole_options ho;
    ho.tighten = o_.tighten;
    auto rep = detect_holes(k, {}, ho);
    component_result out;
    out.beta1 = rep.beta1;
    if (o_.tighten) {
      auto full = detect_holes(gc, {}, ho);
      if (full.beta1 == out.beta1) rep = std::move(full);  // H₁(K_C) → H₁(G[C]) is injective; equal ranks: an isomorphism
      for (auto& c : rep.cycles) {  // x–y–z → x–z when xz is an original edge: the triangle xyz bounds
        for (bool changed = true; changed && c.size() > 3;) {
          changed = false;
          for (std::size_t i = 0; i < c.size() && c.size() > 3; ++i)
            if (gc.adjacent(c[i], c[(i + 2) % c.size()])) {
              c.erase(c.begin() + std::ptrdiff_t((i + 1) % c.size()));
              changed = true;
            }
        }
      }
    }
    for (const auto& c : rep.cycles) {
      std::vector<node_id> global;
      for (node_id x : c) global.push_back(comp[x]);
      out.cycles.push_back(detail::canonical_cycle(std::move(global)));
    }
    std::sort(out.cycles.begin(), out.cycles.end());
    return out;
  }
  /// Every node of a component evaluates component_holes on the same records; a simulation runs all of them
  /// in one process, so the result is memoised by the records (equal records, equal result: the cache
  /// changes no outcome, only the simulator's CPU time). Shared by copies of the program; thread-safe.
  class result_cache {
  public:
    template <class F>
    std::shared_ptr<const component_result> get(const std::vector<hole_record>& key, F&& compute) {
      const std::uint64_t h = hash_one_records(key);
      {
        std::lock_guard<std::mutex> lock(m_);
        for (const auto& [k, r] : table_[h])
          if (k == key) return r;
      }
      auto r = std::make_shared<const component_result>(compute());
      std::lock_guard<std::mutex> lock(m_);
      table_[h].emplace_back(key, r);
      return r;
    }

  private:
    static std::uint64_t hash_one_records(const std::vector<hole_record>& key) {
      std::uint64_t h = 0xC0DE;
      for (const auto& r : key) h = hash_mix(h, hash_value(r));
      return h;
    }
    std::mutex m_;
    std::unordered_map<std::uint64_t, std::vector<std::pair<std::vector<hole_record>, std::shared_ptr<const component_result>>>> table_;
  };

  decentralized_hole_options o_;
  std::vector<std::vector<node_id>> nbrs_;
  std::shared_ptr<result_cache> cache_ = std::make_shared<result_cache>();
};

/// What the nodes' states say together: β₁ (one count per core component), the distinct hole cycles, and
/// whether they agree — every node on a listed cycle lists it, and every node of a component reports the
/// same component (least id, size, β₁). `complete`: every alive node finished.
struct decentralized_hole_summary {
  bool complete = true, agreed = true;
  std::size_t beta1 = 0, core_nodes = 0, components = 0, largest_component = 0;
  std::vector<std::vector<node_id>> cycles;
  std::vector<node_id> boundary_nodes;  ///< every node on some cycle, ascending
};
inline decentralized_hole_summary summarize(std::span<const hole_detection_state> states, std::span<const char> dead = {}) {
  decentralized_hole_summary out;
  const auto is_dead = [&](node_id v) { return v < dead.size() && dead[v]; };
  std::vector<std::pair<node_id, std::pair<std::uint32_t, std::uint32_t>>> comps;
  for (node_id v = 0; v < states.size(); ++v) {
    if (is_dead(v)) continue;
    const auto& s = states[v];
    if (!s.result.done) { out.complete = false; continue; }
    if (s.removed) continue;
    ++out.core_nodes;
    comps.push_back({s.result.component_min, {s.result.component_size, s.result.component_beta1}});
    for (const auto& c : s.result.cycles) {
      out.cycles.push_back(c);
      if (std::find(c.begin(), c.end(), v) == c.end()) out.agreed = false;  // a node lists only cycles through itself
      for (node_id x : c) {
        if (x >= states.size() || is_dead(x)) { out.agreed = false; continue; }
        const auto& cx = states[x].result.cycles;
        if (!std::binary_search(cx.begin(), cx.end(), c)) out.agreed = false;
      }
    }
  }
  std::sort(comps.begin(), comps.end());
  for (std::size_t i = 0; i < comps.size(); ++i) {
    if (i > 0 && comps[i].first == comps[i - 1].first) {
      if (comps[i].second != comps[i - 1].second) out.agreed = false;
      continue;
    }
    ++out.components;
    out.beta1 += comps[i].second.second;
    out.largest_component = std::max<std::size_t>(out.largest_component, comps[i].second.first);
  }
  std::sort(out.cycles.begin(), out.cycles.end());
  out.cycles.erase(std::unique(out.cycles.begin(), out.cycles.end()), out.cycles.end());
  // Each component's β₁ is the number of its cycles (a basis): a node that computed another basis shows here.
  if (out.complete && out.cycles.size() != out.beta1) out.agreed = false;
  for (const auto& c : out.cycles) out.boundary_nodes.insert(out.boundary_nodes.end(), c.begin(), c.end());
  std::sort(out.boundary_nodes.begin(), out.boundary_nodes.end());
  out.boundary_nodes.erase(std::unique(out.boundary_nodes.begin(), out.boundary_nodes.end()), out.boundary_nodes.end());
  return out;
}

/// One run of the detector under synchronous rounds, as a network would run it, in the centralized
/// detector's terms (a hole_report: β₁, the cycles, the boundary nodes, the complex's size) with its cost.
/// Nodes marked in `dead` take no part — which is also how a run is confined to a window of the network.
struct decentralized_hole_run {
  hole_report report;
  decentralized_hole_summary summary;
  std::uint64_t broadcasts = 0, unicasts = 0, deliveries = 0, rounds = 0;
  std::uint64_t messages() const { return broadcasts + unicasts; }
};
inline decentralized_hole_run detect_holes_decentralized(const graph& g, std::span<const char> dead = {}, const decentralized_hole_options& o = {}) {
  const hole_detection_program p(g, dead, o);
  message_counter mc(g.num_nodes());
  round_driver<hole_detection_program, message_counter> d(g, p, mc);
  d.set_dead(dead);
  const run_result rr = d.run(~std::uint64_t{0});
  decentralized_hole_run out;
  out.summary = summarize(d.states(), dead);
  if (!out.summary.complete || !out.summary.agreed)
    throw std::logic_error("decentralized hole detection: the nodes did not finish or disagree (a bug; please report it)");
  const auto size = count_flag_complex(g, dead);
  out.report.nodes = size.nodes, out.report.edges = size.edges, out.report.triangles = size.triangles;
  out.report.components = out.summary.components, out.report.beta1 = out.summary.beta1;
  out.report.cycles = out.summary.cycles, out.report.boundary_nodes = out.summary.boundary_nodes;
  out.broadcasts = mc.broadcasts, out.unicasts = mc.unicasts, out.deliveries = rr.deliveries, out.rounds = p.rounds();
  return out;
}

}  // namespace wsan
