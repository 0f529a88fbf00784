// wsan/navigation/ugv_protocol.hpp — Algorithm 5: the distributed UGV control protocol (dissertation §4.1.2.2) as
// one node program for the UGV and the network nodes. The UGV's motion is not in here: the world moves
// the body through the active field and tells the UGV's program, by a sensor event, that it stopped at a
// local minimum (ugv_mission.hpp). The explorer checks the messages with the motion abstracted away.
//
// Message flow of one phase (the seed's names in quotes):
//   UGV  --broadcast request ("UGV_request")-->              every node within r_c of the UGV
//   node --level_reply(l) -->                                UGV; after reply_wait the UGV picks B
//   UGV  --nb_on ("UGV_nB_on")-->                            B
//   B    --broadcast nb_query(l_B) ("NB_N" + l)-->           B's neighbours
//   nbr  --nb_reply(l, neighbour list) -->                   B; after query_wait B picks C and A
//   B    --nb(frequency) ("NB")-->                           A and C, which switch their actuators on
//   A, C --nb_ack-->                                         B
//   B    --triplet(A, C)-->                                  UGV; B switches its actuator on
//   ... the UGV descends the field to a local minimum (sensor event at_minimum) ...
//   UGV  --broadcast ugv_off(A, B, C) ("UGV_off")-->         A, B and C switch off
//   A, B, C --off_ack-->                                     UGV; then the next phase's request
// Decisions where the seed is silent or inconsistent, each tested:
// - "Wait for responses" is a timeout: the UGV waits `reply_wait` after its request, B waits
//   `query_wait` after its query, the UGV waits `triplet_wait` for B's answer. Replies that arrive later
//   are ignored (each request carries a round number). With delays <= Δ the choices are the ones of a
//   synchronous network iff reply_wait, query_wait > 2Δ and triplet_wait > 4Δ + query_wait (proved in
//   the explorer's timed mode, tests/test_ugv_protocol.cpp).
// - Ties go to the lowest (level, id): B among the UGV's repliers, C among B's lower-level repliers.
// - Every neighbour answers B's query, not only the lower-level ones as line 35 prints: A is "one other
//   neighbour", which the printed filter would forbid whenever B has a single lower neighbour. A reply
//   carries the replier's neighbour list so that B can apply the common-neighbour assist rule
//   (ugv_control.hpp) with one-hop knowledge only; A is the lowest-id common neighbour of B and C, else
//   the lowest-id other neighbour, else none (degree one: two actuators).
// - B at level 0 (a target) actuates alone: the last phase drives the UGV onto the target node, where
//   the loop of line 14 ends. The one-actuator variant always actuates B alone.
// - Eligibility: the next B must have a level below the last B's (Lemma 4.1 promises one); a B whose
//   triplet produced no signal at all (every actuator failed) is excluded and another is chosen at the
//   same spot, under the same bound ("an alternative actuator, whose level cannot be higher"). After a
//   phase in which some actuator of the triplet stayed silent (the body reports the frequencies it
//   heard), a node of B's own level is accepted too, at most max_retries phases in a row.
// - Loss: a missing reply looks like a lost one, so the UGV repeats a request that found no eligible B,
//   and a request whose triplet never came, up to `max_retries` times before it fails or backtracks.
//   The end-of-phase switch-off is acknowledged and repeated up to `max_retries` times (found by test:
//   with 20% loss an unacknowledged UGV_off left stale actuators sharing a frequency with the next
//   triplet, breaking Assumption 1). When the UGV abandons B it broadcasts ugv_off naming B, and B
//   forwards it to the A and C it woke; wake-ups and switch-offs carry the round, so a wake-up overtaken by
//   its switch-off is ignored. A stale actuator remains only if every repetition is lost, or if B dies
//   and its answer is lost (the protocol has no lease; the explorer shows the run).
// - Backtracking (not in the seed, off by default): when no eligible B answers, the UGV returns to the
//   previous spot where it chose a B and tries the best untried one there (a depth-first search over
//   B choices, bounded by `max_phases`).
// Node knowledge is local: a node reads only its own level (from Algorithm 2) and its own neighbour list.
#pragma once

#include <algorithm>  // std::find, std::binary_search, std::max
#include <cstdint>    // std::uint8_t, std::uint32_t, std::uint64_t
#include <span>       // std::span
#include <stdexcept>  // std::invalid_argument
#include <string>     // std::string
#include <vector>     // std::vector

#include "wsan/levels/level_assignment.hpp"
#include "wsan/core/program.hpp"
#include "wsan/core/topology.hpp"
#include "wsan/navigation/ugv_control.hpp"  // assist_rule

namespace wsan {

struct navigation_message {
  enum class kind : std::uint8_t {
    request, level_reply, nb_on, nb_query, nb_reply, nb, nb_ack, triplet, ugv_off, off_ack,
    at_minimum, no_signal, moved_back  ///< sensor events from the UGV's body (injected by the world)
  };
  kind what = kind::request;
  std::uint32_t round = 0;            ///< the UGV's request round (request, level_reply, nb_on, nb, triplet, ugv_off)
  level l = unreached;                ///< level_reply, nb_query (B's level), nb_reply
  node_id a = no_node, b = no_node, c = no_node;  ///< triplet: A and C; ugv_off: the nodes to switch off
  frequency freq = 0;                 ///< nb: the frequency to actuate on; at_minimum: bit mask of the frequencies heard
  std::vector<node_id> neighbours;    ///< nb_reply: the replier's neighbour list
  friend bool operator==(const navigation_message&, const navigation_message&) = default;
};

inline std::uint64_t hash_value(const navigation_message& m) {
  std::uint64_t h = hash_mix(std::uint64_t(m.what), m.round);
  h = hash_mix(h, m.l);
  h = hash_mix(h, (std::uint64_t(m.a) << 32) | m.b);
  h = hash_mix(h, (std::uint64_t(m.c) << 8) | m.freq);
  for (node_id v : m.neighbours) h = hash_mix(h, v);
  return h;
}

inline const char* to_string(navigation_message::kind k) {
  using K = navigation_message::kind;
  switch (k) {
    case K::request: return "request";
    case K::level_reply: return "level_reply";
    case K::nb_on: return "nb_on";
    case K::nb_query: return "nb_query";
    case K::nb_reply: return "nb_reply";
    case K::nb: return "nb";
    case K::nb_ack: return "nb_ack";
    case K::triplet: return "triplet";
    case K::ugv_off: return "ugv_off";
    case K::off_ack: return "off_ack";
    case K::at_minimum: return "at_minimum";
    case K::no_signal: return "no_signal";
    case K::moved_back: return "moved_back";
  }
  return "?";
}

struct protocol_options {
  unsigned actuators = 3;  ///< 3: triplets; 1: the one-actuator variant (B alone)
  assist_rule assist = assist_rule::common_neighbour;
  double reply_wait = 3.5;    ///< UGV: after a request, in the driver's time unit
  double query_wait = 3.5;    ///< B: after its query
  double triplet_wait = 31.5; ///< UGV: after nb_on; covers B's queries and wake-ups with their repetitions:
                              ///< 2Δ + 2 (1 + wake_retries) query_wait for the default delays (Δ = 1.5)
  unsigned max_retries = 3;   ///< UGV: repeated requests (and switch-offs) before failing (or backtracking)
  unsigned wake_retries = 3;  ///< B: repeated queries when no lower neighbour answered, and repeated
                              ///< wake-ups of a partner that has not acknowledged
  bool backtracking = false;
  std::uint32_t max_backtracks = 8;  ///< backtracking: at most this many returns per mission
  /// Which replier becomes the next B. `lowest_level`: Algorithm 5 (the lowest (level, id) node that hears
  /// the UGV, which may skip levels). `previous_c`: the previous phase's C when it replies and is eligible,
  /// else the lowest — Algorithm 3's chain of base nodes (each B is the last phase's C), the ablation that
  /// isolates B's choice as a cause of Fig. 7.3's gap between the two controls.
  enum class base_rule { lowest_level, previous_c } base = base_rule::lowest_level;
  /// Where the mission ends. false (default): a last phase in which the target (B at level 0) actuates
  /// alone and draws the UGV onto it. true: Algorithm 3's end, at the minimum of the triplet whose C is a
  /// target (within r_c of it by Lemma 4.1), one phase earlier — the other half of Fig. 7.3's ablation.
  bool end_at_last_minimum = false;
  std::uint32_t max_phases = 1000;

  void validate() const {
    if (actuators != 1 && actuators != 3) throw std::invalid_argument("protocol: actuators must be 1 or 3");
    for (double w : {reply_wait, query_wait, triplet_wait})
      if (!(w > 0) || !(w < 1e9)) throw std::invalid_argument("protocol: wait times must be > 0 and finite");
    if (max_phases == 0) throw std::invalid_argument("protocol: max_phases must be >= 1");
  }
};

/// Algorithm 5 as a node program. Nodes 0..n-1 are the network (`network`, with their levels); node
/// `ugv` (usually n) is the UGV.
class distributed_navigation {
public:
  using message = navigation_message;
  using K = navigation_message::kind;
  enum class ugv_phase : std::uint8_t { idle, requesting, awaiting_triplet, navigating, switching_off, backtracking, done, failed };
  enum class failure : std::uint8_t { none, no_reply, no_lower_level_node, too_many_phases };
  static constexpr timer_id reply_timer = 1, query_timer = 2, triplet_timer = 3, off_timer = 4, ack_timer = 5;

  struct reply {
    level l = unreached;
    node_id id = no_node;
    std::vector<node_id> neighbours;
    friend bool operator==(const reply&, const reply&) = default;
  };
  /// A spot where the UGV chose a B: the level bound in force there and the B's already tried.
  struct spot {
    level bound = unreached;
    std::vector<node_id> tried;
    friend bool operator==(const spot&, const spot&) = default;
  };
  struct state {
    // network node
    bool actuating = false;
    frequency freq = 0;
    bool collecting = false;           ///< B, between its query and query_wait
    node_id asker = no_node;           ///< B: the UGV that woke it
    node_id partner_a = no_node, partner_c = no_node;  ///< B: the A and C it woke
    std::vector<node_id> unacked;      ///< B: partners that have not acknowledged their wake-up
    std::uint32_t ack_retries = 0, query_retries = 0;
    std::uint32_t round = 0;           ///< UGV: current request round; B: the round it answers
    std::uint32_t off_round = 0;       ///< the last round whose ugv_off named this node
    std::uint32_t on_round = 0;        ///< the round this node's actuator was switched on for
    std::vector<reply> replies;        ///< UGV: level replies; B: query replies
    // UGV
    ugv_phase phase = ugv_phase::idle;
    failure why = failure::none;
    std::uint32_t retries = 0, phases = 0, backtracks = 0;
    std::uint32_t stalls = 0;          ///< consecutive phases that allowed no level progress
    node_id a = no_node, b = no_node, c = no_node;
    level b_level = unreached;
    bool heard_any = false;            ///< some node answered at this spot (no_reply vs no_lower_level_node)
    frequency heard = 0;               ///< the frequencies the body heard at the last stop (bit mask)
    std::vector<node_id> pending_off;  ///< switching_off: actuators that have not acknowledged yet
    std::uint32_t off_retries = 0;
    spot here;                         ///< the current spot
    std::vector<spot> path;            ///< earlier spots, for backtracking
    friend bool operator==(const state&, const state&) = default;
  };

  distributed_navigation(const graph& network, std::span<const level> levels, node_id ugv, protocol_options o = {})
      : g_(&network), levels_(levels.begin(), levels.end()), ugv_(ugv), o_(o) {
    o_.validate();
    if (levels.size() != network.num_nodes()) throw std::invalid_argument("distributed_navigation: one level per network node expected");
    if (ugv < network.num_nodes()) throw std::invalid_argument("distributed_navigation: the UGV must not be a network node");
  }

  node_id ugv() const { return ugv_; }
  const protocol_options& options() const { return o_; }
  state initial_state(node_id) const { return {}; }

  void on_start(state& s, context<message>& ctx) const {
    if (ctx.self() == ugv_) start_round(s, ctx);
  }

  void on_message(state& s, node_id from, const message& m, context<message>& ctx) const {
    if (ctx.self() == ugv_) ugv_message(s, from, m, ctx);
    else node_message(s, from, m, ctx);
  }

  void on_timer(state& s, timer_id t, context<message>& ctx) const {
    if (ctx.self() == ugv_) {
      if (t == reply_timer && s.phase == ugv_phase::requesting) choose_b(s, ctx);
      else if (t == triplet_timer && s.phase == ugv_phase::awaiting_triplet) {  // B or its answer is lost
        ctx.broadcast(off(no_node, s.b, no_node, s.round));
        retry(s, ctx);
      } else if (t == off_timer && s.phase == ugv_phase::switching_off) {
        if (++s.off_retries <= o_.max_retries) send_off(s, ctx);
        else after_switch_off(s, ctx);  // the silent ones are dead (a dead actuator is dark) or out of reach
      }
    } else if (t == query_timer && s.collecting) {
      choose_a_and_c(s, ctx);
    } else if (t == ack_timer && !s.unacked.empty()) {
      if (++s.ack_retries <= o_.wake_retries) wake_partners(s, ctx);
      else {  // give up on the silent ones (and switch them off, in case only their acks were lost): the
              // UGV navigates with those that answered
        node_id ga = no_node, gc = no_node;
        for (node_id v : s.unacked) {
          if (v == s.partner_a) ga = v, s.partner_a = no_node;
          if (v == s.partner_c) gc = v, s.partner_c = no_node;
        }
        s.unacked.clear();
        ctx.broadcast(off(ga, no_node, gc, s.round));
        answer_ugv(s, ctx);
      }
    }
  }

private:
  static message off(node_id a, node_id b, node_id c, std::uint32_t round) {
    message m;
    m.what = K::ugv_off;
    m.round = round;
    m.a = a, m.b = b, m.c = c;
    return m;
  }

  // ---- the UGV ----------------------------------------------------------------------------------
  void start_round(state& s, context<message>& ctx) const {
    ++s.round;
    s.replies.clear();
    s.phase = ugv_phase::requesting;
    message m;
    m.what = K::request;
    m.round = s.round;
    ctx.broadcast(m);
    ctx.set_timer(reply_timer, o_.reply_wait);
  }

  void send_off(state& s, context<message>& ctx) const {
    const auto& p = s.pending_off;
    auto named = [&](node_id v) { return std::find(p.begin(), p.end(), v) != p.end() ? v : no_node; };
    ctx.broadcast(off(named(s.a), named(s.b), named(s.c), s.round));
    ctx.set_timer(off_timer, o_.reply_wait);
  }

  void after_switch_off(state& s, context<message>& ctx) const {
    if (s.b_level == 0) { s.phase = ugv_phase::done; return; }
    // end_at_last_minimum: the triplet's C (a lower neighbour of B, so at level b_level − 1) was a target,
    // and every actuator of the triplet was heard
    if (o_.end_at_last_minimum && s.b_level == 1 && s.c != no_node) {
      const unsigned expected = (s.a != no_node ? 1u : 0u) | 2u | 4u;
      if ((s.heard & expected) == expected) { s.phase = ugv_phase::done; return; }
    }
    if (s.phases >= o_.max_phases) { s.phase = ugv_phase::failed; s.why = failure::too_many_phases; return; }
    s.here.tried.push_back(s.b);
    s.path.push_back(s.here);
    // A triplet that lost an actuator may stop short of B's lower neighbours: then a node of B's own
    // level (not B) is accepted next, as §7 allows ("at least one active node should not have a higher
    // level than node B"), at most max_retries times in a row so that the mission cannot circle.
    const unsigned expected = (s.a != no_node ? 1u : 0u) | 2u | (s.c != no_node ? 4u : 0u);  // f_0 A, f_1 B, f_2 C
    const bool incomplete = (s.heard & expected) != expected;
    if (incomplete && s.stalls < o_.max_retries) {
      ++s.stalls;
      s.here = spot{s.b_level + 1, {s.b}};
    } else {
      s.stalls = 0;
      s.here = spot{s.b_level, {}};
    }
    s.heard_any = false;
    start_round(s, ctx);
  }

  void retry(state& s, context<message>& ctx) const {
    if (++s.retries <= o_.max_retries) { start_round(s, ctx); return; }
    if (o_.backtracking && !s.path.empty() && s.backtracks < o_.max_backtracks) {  // the world moves the body back, then reports moved_back
      s.here = s.path.back();
      s.path.pop_back();
      s.retries = 0;
      s.heard_any = false;
      ++s.backtracks;
      s.phase = ugv_phase::backtracking;
      return;
    }
    s.phase = ugv_phase::failed;
    s.why = s.heard_any ? failure::no_lower_level_node : failure::no_reply;
  }

  void choose_b(state& s, context<message>& ctx) const {
    const reply* best = nullptr;
    const reply* chain = nullptr;  // base_rule::previous_c: the last phase's C (still in s.c until the choice)
    for (const reply& r : s.replies) {
      s.heard_any = true;
      const bool eligible = (s.here.bound == unreached || r.l < s.here.bound) &&
                            std::find(s.here.tried.begin(), s.here.tried.end(), r.id) == s.here.tried.end();
      if (eligible && (!best || r.l < best->l || (r.l == best->l && r.id < best->id))) best = &r;
      if (eligible && o_.base == protocol_options::base_rule::previous_c && r.id == s.c) chain = &r;
    }
    if (chain) best = chain;
    if (!best) { retry(s, ctx); return; }
    s.b = best->id;
    s.b_level = best->l;
    s.a = s.c = no_node;
    s.phase = ugv_phase::awaiting_triplet;
    message m;
    m.what = K::nb_on;
    m.round = s.round;
    ctx.send(s.b, m);
    ctx.set_timer(triplet_timer, o_.triplet_wait);
  }

  void ugv_message(state& s, node_id from, const message& m, context<message>& ctx) const {
    switch (m.what) {
      case K::level_reply:
        if (s.phase == ugv_phase::requesting && m.round == s.round) s.replies.push_back({m.l, from, {}});
        break;
      case K::triplet:
        if (s.phase == ugv_phase::awaiting_triplet && m.round == s.round && from == s.b) {
          ctx.cancel_timer(triplet_timer);
          s.a = m.a, s.c = m.c;
          s.phase = ugv_phase::navigating;
          s.retries = 0;
          ++s.phases;
        }
        break;
      case K::at_minimum:  // the phase is over: switch the triplet off (acknowledged), then move on
        if (from != ugv_ || s.phase != ugv_phase::navigating) break;
        s.heard = m.freq;  // the sensor's report: which frequencies sounded at the stop
        s.pending_off.clear();
        for (node_id v : {s.a, s.b, s.c})
          if (v != no_node) s.pending_off.push_back(v);
        s.off_retries = 0;
        s.phase = ugv_phase::switching_off;
        send_off(s, ctx);
        break;
      case K::off_ack:
        if (s.phase != ugv_phase::switching_off || m.round != s.round) break;
        std::erase(s.pending_off, from);
        if (s.pending_off.empty()) { ctx.cancel_timer(off_timer); after_switch_off(s, ctx); }
        break;
      case K::no_signal:  // every actuator of the triplet failed: choose another B from the same spot
        if (from != ugv_ || s.phase != ugv_phase::navigating) break;
        ctx.broadcast(off(s.a, s.b, s.c, s.round));
        s.here.tried.push_back(s.b);
        start_round(s, ctx);
        break;
      case K::moved_back:
        if (from == ugv_ && s.phase == ugv_phase::backtracking) start_round(s, ctx);
        break;
      default: break;  // other nodes' traffic the UGV overhears (nb_query, ugv_off, ...)
    }
  }

  // ---- a network node -----------------------------------------------------------------------------
  message own_reply(node_id self, K what, std::uint32_t round) const {
    message r;
    r.what = what;
    r.round = round;
    r.l = levels_[self];
    return r;
  }

  void switch_on(state& s, frequency f, std::uint32_t round, context<message>& ctx) const {
    if (s.actuating && s.freq != f) ctx.actuate_off(s.freq);  // re-woken in a new role (explorer-found)
    s.actuating = true;
    s.freq = f;
    s.on_round = round;
    ctx.actuate_on(f);
  }

  void node_message(state& s, node_id from, const message& m, context<message>& ctx) const {
    const node_id self = ctx.self();
    if (levels_[self] == unreached) return;  // a node without a level takes no part (Assumption 7)
    switch (m.what) {
      case K::request:
        ctx.send(from, own_reply(self, K::level_reply, m.round));
        break;
      case K::nb_on:
        if (m.round <= s.off_round || m.round < s.round) break;  // overtaken by a switch-off or a newer round
        if (s.partner_a != no_node || s.partner_c != no_node)  // a new round: the UGV gave up the old one
          ctx.broadcast(off(s.partner_a, no_node, s.partner_c, s.round));
        s.asker = from;
        s.round = m.round;
        s.partner_a = s.partner_c = no_node;
        s.unacked.clear();
        if (o_.actuators == 1 || levels_[self] == 0) {  // B alone
          message t;
          t.what = K::triplet;
          t.round = m.round;
          ctx.send(from, t);
          switch_on(s, 1, m.round, ctx);
          break;
        }
        s.collecting = true;
        s.query_retries = 0;
        s.replies.clear();
        ctx.broadcast(own_reply(self, K::nb_query, 0));
        ctx.set_timer(query_timer, o_.query_wait);
        break;
      case K::nb_query: {
        if (from == ugv_) break;
        message r = own_reply(self, K::nb_reply, 0);
        const auto nb = g_->neighbours(self);
        r.neighbours.assign(nb.begin(), nb.end());
        ctx.send(from, r);
        break;
      }
      case K::nb_reply:
        if (s.collecting) s.replies.push_back({m.l, from, m.neighbours});
        break;
      case K::nb: {  // a late wake-up (its round already switched off, or older than the current one) is ignored
        if (m.round <= s.off_round || m.round < s.on_round) break;
        switch_on(s, m.freq, m.round, ctx);
        message ack;
        ack.what = K::nb_ack;
        ack.round = m.round;
        ctx.send(from, ack);
        break;
      }
      case K::nb_ack:
        if (m.round == s.round && std::erase(s.unacked, from) && s.unacked.empty()) {
          ctx.cancel_timer(ack_timer);
          answer_ugv(s, ctx);
        }
        break;
      case K::ugv_off:
        if (self != m.a && self != m.b && self != m.c) break;
        s.off_round = std::max(s.off_round, m.round);
        // A late switch-off of an earlier round must not darken this round's actuator (found by the
        // explorer: B's forwarded off of round r overtaken by round r+1's wake-up).
        if (s.actuating && m.round >= s.on_round) { ctx.actuate_off(s.freq); s.actuating = false; }
        if (from == ugv_) {
          message ack;
          ack.what = K::off_ack;
          ack.round = m.round;
          ctx.send(from, ack);
        }
        if (self == m.b && from == s.asker && m.round == s.round) {  // forward to the A and C this B woke, if the UGV did not name them
          const node_id fa = s.partner_a != m.a ? s.partner_a : no_node, fc = s.partner_c != m.c ? s.partner_c : no_node;
          if (fa != no_node || fc != no_node) ctx.broadcast(off(fa, no_node, fc, s.round));
          s.partner_a = s.partner_c = no_node;
          s.unacked.clear();
          s.collecting = false;
        }
        break;
      default: break;
    }
  }

  void choose_a_and_c(state& s, context<message>& ctx) const {
    const node_id self = ctx.self();
    s.collecting = false;
    const reply* c = nullptr;
    for (const reply& r : s.replies)
      if (r.l < levels_[self] && (!c || r.l < c->l || (r.l == c->l && r.id < c->id))) c = &r;
    if (!c) {  // no lower neighbour answered (lost, or none alive): ask again, then stay silent (the UGV's
               // triplet_wait expires and it retries elsewhere)
      if (++s.query_retries <= o_.wake_retries) {
        s.collecting = true;
        ctx.broadcast(own_reply(self, K::nb_query, 0));
        ctx.set_timer(query_timer, o_.query_wait);
      }
      return;
    }
    node_id a = no_node;
    if (o_.assist == assist_rule::common_neighbour)
      for (const reply& r : s.replies)
        if (r.id != c->id && std::binary_search(r.neighbours.begin(), r.neighbours.end(), c->id) && r.id < a) a = r.id;
    if (a == no_node)
      for (const reply& r : s.replies)
        if (r.id != c->id && r.id < a) a = r.id;
    s.partner_a = a;
    s.partner_c = c->id;
    s.unacked.clear();
    if (a != no_node) s.unacked.push_back(a);
    s.unacked.push_back(c->id);
    s.ack_retries = 0;
    wake_partners(s, ctx);
  }

  /// "NB" to every partner that has not acknowledged yet; acknowledged wake-ups, repeated up to
  /// wake_retries times (found by test: with 20% loss, lost wake-ups left triplets without C and
  /// stranded the UGV).
  void wake_partners(state& s, context<message>& ctx) const {
    message on;
    on.what = K::nb;
    on.round = s.round;
    for (node_id v : s.unacked) {
      on.freq = v == s.partner_a ? 0 : 2;
      ctx.send(v, on);
    }
    ctx.set_timer(ack_timer, o_.query_wait);
  }

  void answer_ugv(state& s, context<message>& ctx) const {
    message t;
    t.what = K::triplet;
    t.round = s.round;
    t.a = s.partner_a;
    t.c = s.partner_c;
    ctx.send(s.asker, t);
    switch_on(s, 1, s.round, ctx);
  }

  const graph* g_;
  std::vector<level> levels_;
  node_id ugv_;
  protocol_options o_;
};

inline std::uint64_t hash_value(const distributed_navigation::reply& r) {
  std::uint64_t h = hash_mix(r.l, r.id);
  for (node_id v : r.neighbours) h = hash_mix(h, v);
  return h;
}
inline std::uint64_t hash_value(const distributed_navigation::spot& p) {
  std::uint64_t h = hash_mix(0x5, p.bound);
  for (node_id v : p.tried) h = hash_mix(h, v);
  return h;
}
inline std::uint64_t hash_value(const distributed_navigation::state& s) {
  std::uint64_t h = hash_mix(s.actuating, s.freq);
  h = hash_mix(h, (std::uint64_t(s.collecting) << 40) ^ (std::uint64_t(s.asker) << 8) ^ std::uint64_t(s.phase));
  h = hash_mix(h, (std::uint64_t(s.partner_a) << 32) | s.partner_c);
  h = hash_mix(h, (std::uint64_t(s.round) << 32) | s.retries);
  h = hash_mix(h, (std::uint64_t(s.off_round) << 32) | s.on_round);
  h = hash_mix(h, (std::uint64_t(s.query_retries) << 32) | s.ack_retries);
  h = hash_mix(h, (std::uint64_t(s.stalls) << 16) | s.heard);
  for (node_id v : s.unacked) h = hash_mix(h, v ^ 0xACull);
  h = hash_mix(h, (std::uint64_t(s.phases) << 32) | s.backtracks);
  h = hash_mix(h, (std::uint64_t(s.a) << 32) | s.b);
  h = hash_mix(h, (std::uint64_t(s.c) << 32) | s.b_level);
  h = hash_mix(h, (std::uint64_t(s.why) << 1) | std::uint64_t(s.heard_any));
  h = hash_mix(h, s.off_retries);
  for (node_id v : s.pending_off) h = hash_mix(h, v);
  for (const auto& r : s.replies) h = hash_mix(h, hash_value(r));
  h = hash_mix(h, hash_value(s.here));
  for (const auto& p : s.path) h = hash_mix(h, hash_value(p));
  return h;
}

inline const char* to_string(distributed_navigation::failure f) {
  using F = distributed_navigation::failure;
  switch (f) {
    case F::none: return "none";
    case F::no_reply: return "no_reply";
    case F::no_lower_level_node: return "no_lower_level_node";
    case F::too_many_phases: return "too_many_phases";
  }
  return "?";
}

}  // namespace wsan
