// The event simulator against an independent reference of its whole semantics (issue #24): message
// copies, unicasts to neighbours and non-neighbours, timers armed, re-armed, cancelled and fired at zero
// delay, crashes, skewed start times, injections and loss — one std::priority_queue over (time, seq) with
// one sequence counter, written here without the simulator's queues. The simulator keeps copies, timers
// and starts in separate structures (starts are not even stored); its trace must be this one exactly.
// A reference with a deliberately wrong tie order must differ, so the comparison can fail.
#include <gtest/gtest.h>

#include <map>
#include <queue>
#include <tuple>

#include "wsan/core/deployment.hpp"
#include "wsan/run/event_sim.hpp"

using namespace wsan;

namespace {

/// Every node chatters: a broadcast at start, a periodic timer that re-arms a bounded number of times,
/// a zero-delay timer, a cancellation, unicasts back to the sender and to a node that may not be a
/// neighbour.
struct chatter_program {
  struct message {
    std::uint32_t tag = 0;
    friend bool operator==(const message&, const message&) = default;
    friend std::uint64_t hash_value(const message& m) { return m.tag; }
  };
  struct state {
    std::uint32_t heard = 0, fired = 0;
    friend bool operator==(const state&, const state&) = default;
    friend std::uint64_t hash_value(const state& s) { return hash_mix(s.heard, s.fired); }
  };
  state initial_state(node_id) const { return {}; }
  void on_start(state&, context<message>& ctx) const {
    ctx.set_timer(1, 0.25 + 0.5 * double(ctx.self() % 3));
    ctx.broadcast({ctx.self()});
  }
  void on_message(state& s, node_id from, const message& m, context<message>& ctx) const {
    ++s.heard;
    if (s.heard % 3 == 0 && m.tag < 60) ctx.send(from, {m.tag + 7});
    if (s.heard == 2) ctx.set_timer(2, 0.0);
    if (s.heard == 4) ctx.cancel_timer(1);
    if (s.heard == 5) ctx.send((ctx.self() + 5) % 40, {m.tag + 1});  // lost unless a neighbour
  }
  void on_timer(state& s, timer_id t, context<message>& ctx) const {
    ++s.fired;
    if (t == 1 && s.fired < 4) {
      ctx.broadcast({100 + s.fired});
      ctx.set_timer(1, 1.0);
    }
    if (t == 2) ctx.broadcast({200});
  }
};
static_assert(node_program<chatter_program>);

/// (time, what, a, b, x): what = 0 delivery (a from, b to, x tag), 1 drop, 2 timer (a node, x timer),
/// 3 crash (a node).
using trace = std::vector<std::tuple<double, int, node_id, node_id, std::uint32_t>>;

struct trace_log : null_observer {
  trace out;
  double now = 0;
  void on_time(double t) { now = t; }
  template <class M> void on_deliver(node_id f, node_id t, const M& m) { out.emplace_back(now, 0, f, t, m.tag); }
  template <class M> void on_drop(node_id f, node_id t, const M& m) { out.emplace_back(now, 1, f, t, m.tag); }
  void on_timer(node_id v, timer_id t) { out.emplace_back(now, 2, v, v, t); }
  void on_crash(node_id v) { out.emplace_back(now, 3, v, v, 0); }
};

struct scenario_setup {
  std::vector<double> start;
  std::vector<std::pair<node_id, double>> crashes;
  std::vector<std::tuple<node_id, std::uint32_t, double>> injections;  // (node, tag, after)
};

enum class mutation { none, starts_before_crashes, lifo_ties };

/// The reference: one heap of every event. Order of sequence numbers: crashes (as called), then every
/// start in node order, then injections, then effects as they happen (copy by copy in neighbour order,
/// RNG: loss draw, then delay draw).
trace reference(const graph& g, const chatter_program& p, const async_options& o, const scenario_setup& s, mutation mu = mutation::none) {
  struct ev {
    double t;
    std::uint64_t seq;
    int kind;  // 0 start, 1 deliver, 2 timer, 3 crash
    node_id from, to;
    timer_id timer;
    std::uint64_t gen;
    chatter_program::message m;
  };
  const bool lifo = mu == mutation::lifo_ties;
  auto later = [lifo](const ev& a, const ev& b) { return a.t != b.t ? a.t > b.t : (lifo ? a.seq < b.seq : a.seq > b.seq); };
  std::priority_queue<ev, std::vector<ev>, decltype(later)> q(later);
  std::uint64_t seq = 0;
  const std::size_t n = g.num_nodes();
  auto push_starts = [&] { for (node_id v = 0; v < n; ++v) q.push({s.start[v], seq++, 0, v, v, 0, 0, {}}); };
  if (mu == mutation::starts_before_crashes) push_starts();
  for (auto [v, t] : s.crashes) q.push({t, seq++, 3, v, v, 0, 0, {}});
  if (mu != mutation::starts_before_crashes) push_starts();
  for (auto [v, tag, after] : s.injections) q.push({after, seq++, 1, v, v, 0, 0, {tag}});
  rng r(o.seed);
  std::vector<chatter_program::state> st(n);
  std::vector<char> alive(n, 1);
  std::map<std::pair<node_id, timer_id>, std::uint64_t> gen;
  trace out;
  std::vector<effect<chatter_program::message>> box;
  while (!q.empty()) {
    const ev e = q.top();
    q.pop();
    const node_id v = e.to;
    box.clear();
    context<chatter_program::message> ctx(v, box, g.neighbours(v));
    if (e.kind == 3) {
      if (alive[v]) { alive[v] = 0; out.emplace_back(e.t, 3, v, v, 0); }
      continue;
    }
    if (e.kind == 0) {
      if (!alive[v]) continue;
      p.on_start(st[v], ctx);
    } else if (e.kind == 1) {
      if (!alive[v]) { out.emplace_back(e.t, 1, e.from, v, e.m.tag); continue; }
      out.emplace_back(e.t, 0, e.from, v, e.m.tag);
      p.on_message(st[v], e.from, e.m, ctx);
    } else {
      if (!alive[v] || gen[{v, e.timer}] != e.gen) continue;
      out.emplace_back(e.t, 2, v, v, e.timer);
      p.on_timer(st[v], e.timer, ctx);
    }
    for (const auto& f : box) {
      auto copy = [&](node_id u) {
        if (o.loss > 0 && r.bernoulli(o.loss)) { out.emplace_back(e.t, 1, v, u, f.msg.tag); return; }
        q.push({e.t + o.delay.sample(r), seq++, 1, v, u, 0, 0, f.msg});
      };
      switch (f.kind) {
        case effect_kind::broadcast: for (node_id u : g.neighbours(v)) copy(u); break;
        case effect_kind::send:
          if (f.to < n && g.adjacent(v, f.to)) copy(f.to);
          else out.emplace_back(e.t, 1, v, f.to, f.msg.tag);
          break;
        case effect_kind::set_timer: q.push({e.t + std::max(0.0, f.value), seq++, 2, v, v, f.timer, ++gen[{v, f.timer}], {}}); break;
        case effect_kind::cancel_timer: ++gen[{v, f.timer}]; break;
        default: break;
      }
    }
  }
  return out;
}

trace simulated(const graph& g, const chatter_program& p, const async_options& o, const scenario_setup& s) {
  trace_log log;
  event_simulator<chatter_program, trace_log> d(g, p, o, log);
  for (auto [v, t] : s.crashes) d.crash_at(v, t);
  for (node_id v = 0; v < g.num_nodes(); ++v) d.set_start_time(v, s.start[v]);
  for (auto [v, tag, after] : s.injections) d.inject(v, {tag}, after);
  const auto r = d.run();
  EXPECT_TRUE(r.quiescent);
  EXPECT_EQ(d.pending(), 0u);
  return log.out;
}

scenario_setup random_setup(rng& r, std::size_t n, bool skew) {
  scenario_setup s;
  s.start.assign(n, 0.0);
  if (skew)
    for (auto& t : s.start) t = r.below(3) == 0 ? 0.0 : double(r.below(4)) * 0.5;  // ties between starts and other events
  for (int k = 0; k < 3; ++k) s.crashes.emplace_back(node_id(r.below(n)), double(r.below(6)) * 0.5);
  for (int k = 0; k < 3; ++k) s.injections.emplace_back(node_id(r.below(n)), std::uint32_t(300 + k), double(r.below(4)) * 0.5);
  return s;
}

}  // namespace

TEST(EventSimulatorReference, WholeSemanticsMatchAnIndependentPriorityQueue) {
  const chatter_program p;
  std::size_t events = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    rng r(seed);
    std::vector<point> pts;
    for (int i = 0; i < 40; ++i) pts.push_back(uniform_point(r, 0, 5, 0, 5));
    const auto g = unit_disk_graph(pts, 1.5);
    for (const bool skew : {false, true})
      for (const async_options o : {async_options{delay_model::fixed(0.5), 0, seed}, async_options{delay_model::uniform(0, 2), 0.1, seed},
                                    async_options{delay_model::exponential(0.7), 0.02, seed}}) {
        const scenario_setup s = random_setup(r, g.num_nodes(), skew);
        SCOPED_TRACE("seed=" + std::to_string(seed) + " skew=" + std::to_string(skew) + " delay=" + o.delay.describe());
        const trace want = reference(g, p, o, s), got = simulated(g, p, o, s);
        ASSERT_EQ(got, want);
        events += want.size();
      }
  }
  EXPECT_GT(events, 10'000u);  // the traces are not trivially short
}

TEST(EventSimulatorReference, TheComparisonCatchesAWrongTieOrder) {
  // Fixed delays make ties between copies, timers and starts at the same instants; a reference that
  // breaks ties last-in-first-out, or numbers starts before crashes, must then disagree somewhere.
  const chatter_program p;
  for (const mutation mu : {mutation::lifo_ties, mutation::starts_before_crashes}) {
    bool differs = false;
    for (std::uint64_t seed = 1; seed <= 12 && !differs; ++seed) {
      rng r(seed);
      std::vector<point> pts;
      for (int i = 0; i < 40; ++i) pts.push_back(uniform_point(r, 0, 5, 0, 5));
      const auto g = unit_disk_graph(pts, 1.5);
      const async_options o{delay_model::fixed(0.5), 0, seed};
      const scenario_setup s = random_setup(r, g.num_nodes(), true);
      differs = reference(g, p, o, s, mu) != simulated(g, p, o, s);
    }
    EXPECT_TRUE(differs) << "mutation " << int(mu) << " went unnoticed";
  }
}

TEST(EventQueueStress, RefitsKeepTheExactOrderThroughGrowthAndShrinkage) {
  // Populations that grow a thousandfold and shrink back force the growth and shrink refits; a few far
  // outliers force the far heap; every pop is checked against a sorted reference.
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE("seed=" + std::to_string(seed));
    rng r(seed);
    detail::event_queue<std::uint64_t> q;
    std::priority_queue<std::pair<double, std::uint64_t>, std::vector<std::pair<double, std::uint64_t>>, std::greater<>> ref;
    double now = 0;
    auto push = [&](double t) { ref.emplace(t, q.pushed()); q.push(t, q.pushed()); };
    for (int phase = 0; phase < 3; ++phase) {
      for (int k = 0; k < 40'000; ++k) {  // growth: two pushes per pop
        for (int c = 0; c < 2; ++c) push(now + (r.below(500) == 0 ? r.uniform(50, 5e4) : r.uniform(0.5, 1.5)));
        double t = -1;
        ASSERT_EQ(q.pop(t), ref.top().second);
        ASSERT_EQ(t, ref.top().first);
        now = t;
        ref.pop();
      }
      while (ref.size() > 10) {  // shrinkage: pops only (with an occasional push)
        if (r.below(8) == 0) push(now + r.uniform(0, 2));
        double t = -1;
        ASSERT_EQ(q.pop(t), ref.top().second);
        now = t;
        ref.pop();
      }
    }
    EXPECT_EQ(q.size(), ref.size());
  }
}
