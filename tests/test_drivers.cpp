#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <queue>
#include <tuple>

#include "wsan/core/deployment.hpp"
#include "wsan/run/event_sim.hpp"
#include "wsan/run/rounds.hpp"

using namespace wsan;

namespace {

/// Test program: node 0 floods a hop counter; every node forwards the first copy it hears.
/// Also exercises timers (node 0: timers 7/8/9), unicasts (node 3 answers node 2) and actuation.
struct flood_program {
  struct message {
    std::uint32_t hops = 0;
    friend bool operator==(const message&, const message&) = default;
    friend std::uint64_t hash_value(const message& m) { return m.hops; }
  };
  struct state {
    bool heard = false;
    std::uint32_t hops = 0, timer_fired = 0;
    friend bool operator==(const state&, const state&) = default;
    friend std::uint64_t hash_value(const state& s) { return hash_mix(s.heard, s.hops); }
  };
  bool timers = false;

  state initial_state(node_id) const { return {}; }
  void on_start(state& s, context<message>& ctx) const {
    if (ctx.self() != 0) return;
    s.heard = true;
    ctx.broadcast({0});
    ctx.actuate_on(1, 2.5);
    if (timers) {
      ctx.set_timer(7, 3);
      ctx.set_timer(8, 1);
      ctx.set_timer(5, 1);
      ctx.set_timer(5, 4);  // re-arming replaces the first firing
    }
  }
  void on_message(state& s, node_id from, const message& m, context<message>& ctx) const {
    if (ctx.self() == 3 && from == 2) ctx.send(2, {99});
    if (ctx.self() == 3 && from == 2) ctx.send(0, {98});  // not a neighbour: lost
    if (s.heard) return;
    s.heard = true;
    s.hops = m.hops + 1;
    ctx.broadcast({s.hops});
    ctx.report("hops", s.hops);
  }
  void on_timer(state& s, timer_id t, context<message>& ctx) const {
    s.timer_fired = s.timer_fired * 10 + t;
    if (t == 8) {
      ctx.cancel_timer(7);
      ctx.set_timer(9, 2);
      ctx.actuate_off(1);
    }
  }
};
static_assert(node_program<flood_program>);

struct trace_observer : message_counter {
  std::vector<std::tuple<double, node_id, node_id, std::uint32_t>> deliveries_seen;
  std::vector<std::pair<double, timer_id>> timers_seen;
  std::vector<node_id> crashed;
  explicit trace_observer(std::size_t n) : message_counter(n) {}
  template <class M> void on_deliver(node_id f, node_id t, const M& m) {
    message_counter::on_deliver(f, t, m);
    deliveries_seen.emplace_back(now, f, t, m.hops);
  }
  void on_timer(node_id v, timer_id t) { message_counter::on_timer(v, t); timers_seen.emplace_back(now, t); }
  void on_crash(node_id v) { crashed.push_back(v); }
};


}  // namespace

TEST(RoundDriver, MessagesOfRoundKArriveInRoundKPlusOne) {
  const auto g = path_graph(4);
  flood_program p;
  trace_observer obs(4);
  round_driver<flood_program, trace_observer> d(g, p, obs);
  const auto r = d.run(100);
  EXPECT_TRUE(r.quiescent);
  // round 1: 0->1; round 2: 1->0, 1->2; round 3: 2->1, 2->3; round 4: node 3's unicast to 2, then its broadcast
  const std::vector<std::tuple<double, node_id, node_id, std::uint32_t>> expect{
      {1, 0, 1, 0}, {2, 1, 0, 1}, {2, 1, 2, 1}, {3, 2, 1, 2}, {3, 2, 3, 2}, {4, 3, 2, 99}, {4, 3, 2, 3}};
  EXPECT_EQ(obs.deliveries_seen, expect);
  EXPECT_EQ(r.end_time, 4);
  EXPECT_EQ(d.state_of(3).hops, 3u);
  EXPECT_EQ(obs.sent, (std::vector<std::uint64_t>{1, 1, 1, 3}));  // node 3: broadcast + 2 unicasts
  EXPECT_EQ(obs.drops, 1u);                                        // 3 -> 0 is not a link
  EXPECT_EQ(d.actuators().size(), 1u);
}

TEST(RoundDriver, TimersFireAtTheirRoundAndCanBeCancelledOrRearmed) {
  const auto g = path_graph(2);
  flood_program p{true};
  trace_observer obs(2);
  round_driver<flood_program, trace_observer> d(g, p, obs);
  EXPECT_TRUE(d.run(100).quiescent);
  EXPECT_EQ(obs.timers_seen, (std::vector<std::pair<double, timer_id>>{{1, 8}, {3, 9}, {4, 5}}));
  EXPECT_TRUE(d.actuators().empty());
}

TEST(RoundDriver, CrashedNodesStopAndDropTheirMessages) {
  const auto g = path_graph(4);
  flood_program p;
  trace_observer obs(4);
  round_driver<flood_program, trace_observer> d(g, p, obs);
  d.crash_at(2, 1);
  d.run(100);
  EXPECT_FALSE(d.state_of(3).heard);
  EXPECT_EQ(obs.crashed, std::vector<node_id>{2});
  EXPECT_EQ(obs.drops, 1u);  // 1 -> 2
}

TEST(RoundDriver, MaxRoundsStopsARunThatIsNotQuiescent) {
  const auto g = path_graph(10);
  flood_program p;
  null_observer obs;
  round_driver<flood_program> d(g, p, obs);
  auto r = d.run(3);
  EXPECT_FALSE(r.quiescent);
  EXPECT_EQ(r.steps, 3u);
  r = d.run(100);  // resumes where it stopped
  EXPECT_TRUE(r.quiescent);
  EXPECT_EQ(d.state_of(9).hops, 9u);
}

TEST(EventSimulator, FixedDelayTiesAreBrokenBySequence) {
  std::vector<std::pair<node_id, node_id>> e{{0, 3}, {0, 1}, {0, 2}};
  const auto g = graph::from_edges(4, e);
  flood_program p;
  trace_observer obs(4);
  event_simulator<flood_program, trace_observer> d(g, p, {delay_model::fixed(1), 0, 1}, obs);
  d.run_until(1.0);
  ASSERT_EQ(obs.deliveries_seen.size(), 3u);
  for (node_id k = 0; k < 3; ++k) EXPECT_EQ(std::get<2>(obs.deliveries_seen[k]), k + 1);
}

TEST(EventSimulator, TimersMatchTheRoundsDriverUnderFixedDelay) {
  const auto g = path_graph(2);
  flood_program p{true};
  trace_observer obs(2);
  event_simulator<flood_program, trace_observer> d(g, p, {delay_model::fixed(1), 0, 1}, obs);
  EXPECT_TRUE(d.run().quiescent);
  EXPECT_EQ(obs.timers_seen, (std::vector<std::pair<double, timer_id>>{{1, 8}, {3, 9}, {4, 5}}));
}

TEST(EventSimulator, IsAPureFunctionOfTheSeed) {
  const auto g = unit_disk_graph(std::vector<point>{{0, 0}, {1, 0}, {2, 0}, {1, 1}, {2, 1}, {3, 1}}, 1.5);
  flood_program p;
  auto trace = [&](std::uint64_t seed, delay_model dm) {
    trace_observer obs(6);
    event_simulator<flood_program, trace_observer> d(g, p, {dm, 0, seed}, obs);
    d.run();
    return obs.deliveries_seen;
  };
  for (auto dm : {delay_model::uniform(0.1, 2), delay_model::exponential(1)}) {
    EXPECT_EQ(trace(5, dm), trace(5, dm));
    EXPECT_NE(trace(5, dm), trace(6, dm));
  }
}

TEST(EventSimulator, DelaysStayInsideTheUniformBounds) {
  const auto g = path_graph(2);
  flood_program p;
  for (std::uint64_t seed = 1; seed < 50; ++seed) {
    trace_observer obs(2);
    event_simulator<flood_program, trace_observer> d(g, p, {delay_model::uniform(2, 3), 0, seed}, obs);
    d.run();
    ASSERT_FALSE(obs.deliveries_seen.empty());
    const double t = std::get<0>(obs.deliveries_seen[0]);
    EXPECT_GE(t, 2.0);
    EXPECT_LT(t, 3.0);
  }
}

TEST(EventSimulator, LossDropsAboutTheGivenFraction) {
  std::vector<point> pts;
  for (int i = 0; i < 200; ++i) pts.emplace_back(i * 0.001, 0);
  const auto g = unit_disk_graph(pts, 1);  // complete graph: every node forwards once to 199 others
  flood_program p;
  message_counter obs(200);
  event_simulator<flood_program, message_counter> d(g, p, {delay_model::fixed(1), 0.3, 11}, obs);
  d.run();
  const double frac = double(obs.drops) / double(obs.drops + obs.deliveries);
  EXPECT_NEAR(frac, 0.3, 0.02) << "drops=" << obs.drops << " deliveries=" << obs.deliveries;
}

TEST(EventSimulator, CrashAndStartSkew) {
  const auto g = path_graph(4);
  flood_program p;
  trace_observer obs(4);
  event_simulator<flood_program, trace_observer> d(g, p, {delay_model::fixed(1), 0, 1}, obs);
  d.set_start_time(0, 10);
  d.crash_at(3, 11.5);
  d.run();
  EXPECT_EQ(std::get<0>(obs.deliveries_seen.front()), 11.0);
  EXPECT_TRUE(d.state_of(2).heard);
  EXPECT_FALSE(d.state_of(3).heard);
  EXPECT_EQ(obs.crashed, std::vector<node_id>{3});
}

TEST(EventSimulator, RejectsImpossibleParameters) {
  const auto g = path_graph(2);
  flood_program p;
  null_observer obs;
  using sim = event_simulator<flood_program>;
  EXPECT_THROW(sim(g, p, {delay_model::uniform(2, 1), 0, 1}, obs), std::invalid_argument);
  EXPECT_THROW(sim(g, p, {delay_model::exponential(0), 0, 1}, obs), std::invalid_argument);
  EXPECT_THROW(sim(g, p, {delay_model::fixed(1), 1.0, 1}, obs), std::invalid_argument);
  EXPECT_THROW(sim(g, p, {delay_model::fixed(-1), 0, 1}, obs), std::invalid_argument);
}

TEST(EventSimulator, RejectsBadTimes) {
  const auto g = path_graph(2);
  flood_program p;
  null_observer obs;
  event_simulator<flood_program> d(g, p, {delay_model::fixed(1), 0, 1}, obs);
  EXPECT_THROW(d.crash_at(0, -1), std::invalid_argument);
  EXPECT_THROW(d.crash_at(0, std::nan("")), std::invalid_argument);
  EXPECT_THROW(d.crash_at(7, 1), std::out_of_range);
  EXPECT_THROW(d.set_start_time(0, std::numeric_limits<double>::infinity()), std::invalid_argument);
  d.step();
  EXPECT_THROW(d.set_start_time(0, 1), std::logic_error);
}

TEST(EventQueue, PopsInTimeThenPushOrder) {
  rng r(42);
  detail::event_queue<std::uint64_t> q;
  std::vector<std::pair<double, std::uint64_t>> ref;  // (time, seq) still pending
  double now = 0;
  for (int round = 0; round < 2000; ++round) {
    const int pushes = int(r.below(4));
    for (int k = 0; k < pushes; ++k) {
      const double t = now + double(r.below(3)) * 0.5;  // many exact ties, including zero delay
      ref.emplace_back(t, q.pushed());
      q.push(t, q.pushed());
    }
    if (!q.empty()) {
      const auto it = std::min_element(ref.begin(), ref.end());
      double t = -1;
      ASSERT_EQ(q.top_time(), it->first);
      ASSERT_EQ(q.pop(t), it->second) << "round " << round;
      EXPECT_EQ(t, it->first);
      now = t;
      ref.erase(it);
    }
  }
  EXPECT_EQ(q.size(), ref.size());
}

TEST(EventQueue, MatchesASortedReferenceAcrossTimeScales) {
  // Bursts at one instant, heavy tails and long quiet gaps force every tier and several rebuilds.
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed=" + std::to_string(seed));
    rng r(seed);
    detail::event_queue<std::uint64_t> q;
    std::vector<std::pair<double, std::uint64_t>> ref;
    double now = 0;
    for (int k = 0; k < 300; ++k) { ref.emplace_back(0.0, q.pushed()); q.push(0.0, q.pushed()); }
    for (int step = 0; step < 6000 && !ref.empty(); ++step) {
      const auto it = std::min_element(ref.begin(), ref.end());
      double t = -1;
      ASSERT_EQ(q.pop(t), it->second) << "step " << step;
      ASSERT_EQ(t, it->first);
      now = t;
      ref.erase(it);
      for (int c = int(r.below(3)); c > 0; --c) {
        const auto pick = r.below(10);
        const double d = pick < 6 ? r.uniform(0.5, 1.5) : pick < 8 ? r.exponential(3.0) : pick < 9 ? 0.0 : r.uniform(1e3, 1e6);
        ref.emplace_back(now + d, q.pushed());
        q.push(now + d, q.pushed());
      }
    }
    EXPECT_EQ(q.size(), ref.size());
  }
}

namespace {
/// Reference semantics for broadcast-only programs, written independently of the simulator: one
/// std::priority_queue entry per message copy, sequence numbers in neighbour order, RNG drawn copy by
/// copy (loss first, then delay). The simulator (calendar queue) must reproduce exactly this order.
std::vector<std::tuple<double, node_id, node_id, std::uint32_t>> reference_trace(const graph& g, const flood_program& p,
                                                                                 const async_options& o) {
  struct ev { double t; std::uint64_t seq; bool start; node_id from, to; flood_program::message m; };
  auto later = [](const ev& a, const ev& b) { return a.t != b.t ? a.t > b.t : a.seq > b.seq; };
  std::priority_queue<ev, std::vector<ev>, decltype(later)> q(later);
  std::uint64_t seq = 0;
  rng r(o.seed);
  std::vector<flood_program::state> st(g.num_nodes());
  for (node_id v = 0; v < g.num_nodes(); ++v) q.push({0, seq++, true, v, v, {}});
  std::vector<std::tuple<double, node_id, node_id, std::uint32_t>> out;
  std::vector<effect<flood_program::message>> box;
  while (!q.empty()) {
    const ev e = q.top();
    q.pop();
    box.clear();
    context<flood_program::message> ctx(e.to, box);
    if (e.start) p.on_start(st[e.to], ctx);
    else { out.emplace_back(e.t, e.from, e.to, e.m.hops); p.on_message(st[e.to], e.from, e.m, ctx); }
    for (const auto& f : box) {
      if (f.kind != effect_kind::broadcast && f.kind != effect_kind::send) continue;
      auto copy_to = [&](node_id u) {
        if (o.loss > 0 && r.bernoulli(o.loss)) return;
        q.push({e.t + o.delay.sample(r), seq++, false, e.to, u, f.msg});
      };
      if (f.kind == effect_kind::broadcast) for (node_id u : g.neighbours(e.to)) copy_to(u);
      else if (g.adjacent(e.to, f.to)) copy_to(f.to);
    }
  }
  return out;
}
}  // namespace

TEST(EventSimulator, MatchesAnIndependentReferenceOfItsSemantics) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    SCOPED_TRACE("seed=" + std::to_string(seed));
    rng r(seed);
    std::vector<point> pts;
    for (int i = 0; i < 60; ++i) pts.push_back(uniform_point(r, 0, 6, 0, 6));
    const auto g = unit_disk_graph(pts, 1.6);
    flood_program p;
    for (const async_options o : {async_options{delay_model::exponential(1), 0, seed}, async_options{delay_model::fixed(1), 0.2, seed},
                                  async_options{delay_model::uniform(0, 2), 0.05, seed}}) {
      trace_observer obs(g.num_nodes());
      event_simulator<flood_program, trace_observer> d(g, p, o, obs);
      d.run();
      EXPECT_EQ(obs.deliveries_seen, reference_trace(g, p, o)) << o.delay.describe();
    }
  }
}

namespace {
/// Counts what each node hears; node 0 is a mobile "UGV" that broadcasts on start and on every injection.
struct beacon_program {
  struct message {
    std::uint32_t tag = 0;
    friend bool operator==(const message&, const message&) = default;
    friend std::uint64_t hash_value(const message& m) { return m.tag; }
  };
  struct state {
    std::uint32_t heard = 0, pokes = 0;
    friend bool operator==(const state&, const state&) = default;
    friend std::uint64_t hash_value(const state& s) { return hash_mix(s.heard, s.pokes); }
  };
  state initial_state(node_id) const { return {}; }
  void on_start(state&, context<message>& ctx) const {
    if (ctx.self() == 0) ctx.broadcast({1});
  }
  void on_message(state& s, node_id from, const message& m, context<message>& ctx) const {
    if (from == ctx.self()) {  // an injected sensor event
      ++s.pokes;
      ctx.broadcast({m.tag});
      return;
    }
    ++s.heard;
    if (ctx.self() != 0 && m.tag == 1) ctx.send(0, {7});  // answer the mobile node
  }
  void on_timer(state&, timer_id, context<message>&) const {}
};

template <class Driver>
void check_mobile(Driver& d, bool& near3) {
  near3 = true;  // the mobile node (0, isolated in the graph) hears and is heard by 1 and 3 only
  d.set_mobile_node(0, [&](node_id v) { return v == 1 || (near3 && v == 3); });
  d.run(100);
  EXPECT_EQ(d.state_of(1).heard, 1u);
  EXPECT_EQ(d.state_of(2).heard, 0u);
  EXPECT_EQ(d.state_of(3).heard, 1u);
  EXPECT_EQ(d.state_of(0).heard, 2u);  // both answers arrive: the link is decided at each transmission
  near3 = false;                       // the UGV moved away from 3
  d.inject(0, {1});
  d.run(200);
  EXPECT_EQ(d.state_of(0).pokes, 1u);
  EXPECT_EQ(d.state_of(1).heard, 2u);
  EXPECT_EQ(d.state_of(3).heard, 1u);
  EXPECT_EQ(d.state_of(0).heard, 3u);
}
}  // namespace

TEST(Drivers, AMobileNodeHearsWhoeverIsInRangeAndInjectedEventsReachIt) {
  // Nodes 1–2–3 on a path; node 0 is the mobile one (no graph edges).
  const auto g = graph::from_edges(4, std::vector<std::pair<node_id, node_id>>{{1, 2}, {2, 3}});
  const beacon_program p;
  bool near3 = true;
  null_observer obs;
  round_driver<beacon_program, null_observer> r(g, p, obs);
  check_mobile(r, near3);
  event_simulator<beacon_program, null_observer> a(g, p, {}, obs);
  check_mobile(a, near3);
  // A mobile node must be an isolated vertex of the graph.
  round_driver<beacon_program, null_observer> bad(g, p, obs);
  EXPECT_THROW(bad.set_mobile_node(2, [](node_id) { return true; }), std::invalid_argument);
  EXPECT_THROW(bad.set_mobile_node(9, [](node_id) { return true; }), std::out_of_range);
  EXPECT_THROW(bad.inject(9, {1}), std::out_of_range);
  EXPECT_THROW(bad.crash_now(9), std::out_of_range);
}
