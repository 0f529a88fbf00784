// Algorithm 5 (ugv_protocol.hpp, ugv_mission.hpp): missions under both drivers, failures, loss,
// backtracking, and the message protocol under the explorer (untimed, timed, lossy).
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "wsan/core/deployment.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/run/explorer.hpp"
#include "wsan/navigation/ugv_mission.hpp"

using namespace wsan;

namespace {
/// A triangular lattice (spacing 10, r_c = 10.5: the six nearest neighbours, with slack) in 100×80, target 0.
struct lattice_world {
  world w = make_world(deploy_triangular(100, 80, 10), {0, 0, 100, 80}, 10.5);
  std::vector<level> lv;
  node_id far = 0;
  lattice_world() {
    w.targets = {0};
    lv = centralized_levels(w.comm, w.targets);
    for (node_id v = 0; v < w.num_nodes(); ++v)
      if (lv[v] > lv[far]) far = v;
  }
  point start() const { return w.positions[far] + point(2, 1); }
};

/// §7's setting: 400 nodes uniform in 800×600, r_c = 50 (σ ≈ 6.5), connected; target: the node nearest
/// the origin; the UGV starts beside the node with the highest level.
struct random_world {
  world w;
  std::vector<level> lv;
  node_id far = 0;
  explicit random_world(std::uint64_t seed) {
    w = make_world(deploy_uniform_connected(400, 800, 600, 50, seed), {0, 0, 800, 600}, 50);
    node_id t = 0;
    for (node_id v = 0; v < w.num_nodes(); ++v)
      if (w.positions[v].norm() < w.positions[t].norm()) t = v;
    w.targets = {t};
    lv = centralized_levels(w.comm, w.targets);
    for (node_id v = 0; v < w.num_nodes(); ++v)
      if (lv[v] > lv[far]) far = v;
  }
  point start() const { return w.positions[far] + point(3, 4); }
};

distributed_mission_options random_options(std::uint64_t seed) {
  distributed_mission_options o;
  o.motion.ring = {8, 2.5, 0.0};  // ρ = r_c / 20, step ρ (the CLI's defaults)
  o.motion.step = 2.5;
  o.motion.seed = seed;
  return o;
}

distributed_mission_options lattice_options() {
  distributed_mission_options o;
  o.motion.ring = {8, 0.5, 0.0};
  o.motion.step = 0.5;
  return o;
}

/// The rules every chosen triplet obeys (ugv_protocol.hpp), with the common-neighbour assist rule.
void expect_valid_triplets(const graph& g, const std::vector<level>& lv, const mission_result& r, bool lattice = true) {
  level prev = unreached;
  for (const triplet& t : r.triplets) {
    ASSERT_NE(t.b, no_node);
    EXPECT_LT(lv[t.b], prev) << "B levels strictly decrease";
    prev = lv[t.b];
    if (t.c == no_node) { EXPECT_EQ(lv[t.b], 0u); EXPECT_EQ(t.a, no_node); continue; }
    EXPECT_TRUE(g.adjacent(t.b, t.c));
    EXPECT_EQ(lv[t.c] + 1, lv[t.b]);
    if (t.a != no_node) {
      EXPECT_NE(t.a, t.c);
      EXPECT_TRUE(g.adjacent(t.a, t.b));
      if (lattice) { EXPECT_TRUE(g.adjacent(t.a, t.c)) << "the lattice always has a common neighbour"; }
    }
  }
}
}  // namespace

TEST(Algorithm5, MissionReachesTheTargetUnderBothDrivers) {
  const lattice_world L;
  auto o = lattice_options();
  o.driver = distributed_mission_options::radio::rounds;
  const auto rounds = run_distributed_mission(L.w, L.lv, L.start(), o);
  o.driver = distributed_mission_options::radio::async;
  const auto async = run_distributed_mission(L.w, L.lv, L.start(), o);
  for (const auto* r : {&rounds, &async}) {
    ASSERT_TRUE(r->reached) << r->reason;
    expect_valid_triplets(L.w.comm, L.lv, *r);
    EXPECT_EQ(L.lv[r->triplets.back().b], 0u);
    EXPECT_LE(r->phases, L.lv[L.far] + 1u);  // a phase may skip a level; the last one homes onto the target
    EXPECT_LT(distance(r->trajectory.back(), L.w.positions[0]), 1.0);
    EXPECT_GT(r->messages, 0u);
    EXPECT_EQ(r->failures, 0u);
  }
  // Waits longer than the delays (2Δ = 3 < 3.5, 4Δ + 3.5 < 21.5): the asynchronous run makes the
  // synchronous choices.
  EXPECT_EQ(rounds.triplets, async.triplets);
  EXPECT_DOUBLE_EQ(rounds.distance, async.distance);
  EXPECT_EQ(rounds.messages, async.messages);
}

TEST(Algorithm5, OneActuatorVariantUsesBAlone) {
  // §7, Fig. 7.5: on random networks three actuators travel less than one (R1); one needs fewer
  // messages. The one-actuator variant can also strand without any failure: its stop lies up to about
  // ρ/(2 cos(π/k)) from B, so when every lower neighbour of B is farther than r_c minus that, the UGV hears
  // none (ugv_protocol.hpp, "Decisions").
  double d1 = 0, d3 = 0;
  std::uint64_t m1 = 0, m3 = 0;
  int both = 0, stranded1 = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const random_world R(seed);
    auto o = random_options(seed);
    const auto r3 = run_distributed_mission(R.w, R.lv, R.start(), o);
    o.motion.actuators = 1;
    const auto r1 = run_distributed_mission(R.w, R.lv, R.start(), o);
    ASSERT_TRUE(r3.reached) << "seed " << seed << ": " << r3.reason;
    expect_valid_triplets(R.w.comm, R.lv, r3, false);
    for (const auto& t : r1.triplets) { EXPECT_EQ(t.a, no_node); EXPECT_EQ(t.c, no_node); }
    if (!r1.reached) { ++stranded1; EXPECT_EQ(r1.reason, "no_lower_level_node"); continue; }
    ++both;
    d1 += r1.r1(), d3 += r3.r1(), m1 += r1.messages, m3 += r3.messages;
  }
  std::cout << "[ R1 ] 8 networks: three actuators reached 8, one actuator " << both << " (" << stranded1 << " stranded); over those, mean R1 "
            << d1 / both << " (one) vs " << d3 / both << " (three); messages " << m1 << " vs " << m3 << "\n";
  ASSERT_GT(both, 3);
  EXPECT_LT(d3, d1);
  EXPECT_LT(m1, m3);
}

TEST(Algorithm5, EveryActuatorFailingEndsWithAReason) {
  const lattice_world L;
  auto o = lattice_options();
  o.dead_fraction = 1.0;  // every node fails when switched on
  const auto r = run_distributed_mission(L.w, L.lv, L.start(), o);
  EXPECT_FALSE(r.reached);
  EXPECT_EQ(r.reason, "no_lower_level_node");
  EXPECT_GE(r.failures, 3u);
  EXPECT_EQ(r.phases, 0u);
}

namespace {
struct failure_rates {
  int one = 0, one_back = 0, three = 0, three_back = 0, missions = 0;
  std::size_t backtracks = 0;
};
failure_rates measure_failures(double p, int networks, int per_network) {
  failure_rates f;
  for (int k = 1; k <= networks; ++k) {
    const random_world R{std::uint64_t(k)};
    for (int j = 0; j < per_network; ++j) {
      auto o = random_options(std::uint64_t(1000 * k + j));
      o.dead_fraction = p;
      ++f.missions;
      f.three += !run_distributed_mission(R.w, R.lv, R.start(), o).reached;
      o.protocol.backtracking = true;
      const auto b = run_distributed_mission(R.w, R.lv, R.start(), o);
      f.three_back += !b.reached;
      f.backtracks += b.backtracks;
      o.motion.actuators = 1;
      f.one_back += !run_distributed_mission(R.w, R.lv, R.start(), o).reached;
      o.protocol.backtracking = false;
      f.one += !run_distributed_mission(R.w, R.lv, R.start(), o).reached;
    }
  }
  return f;
}
}  // namespace

TEST(Algorithm5, ThreeActuatorsTolerateFailuresBetterThanOne) {
  // §7, Fig. 7.6: the failure rate F with three actuators is below the one-actuator rate.
  const auto f = measure_failures(0.05, 4, 10);
  std::cout << "[ F ] " << f.missions << " missions, 5% doomed, failures: one actuator " << f.one << " (with backtracking "
            << f.one_back << "), three " << f.three << " (with backtracking " << f.three_back << ", " << f.backtracks << " backtracks)\n";
  EXPECT_LT(f.three, f.one);
  EXPECT_GT(f.one, 0);
  EXPECT_LE(f.three_back, f.three) << "backtracking never loses a mission here";
  EXPECT_LE(f.one_back, f.one);
}

TEST(Algorithm5, LossIsRecoveredByTimeouts) {
  int reached = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const random_world R(seed);
    auto o = random_options(seed);
    o.async.loss = 0.1;
    o.async.seed = seed;
    o.protocol.max_retries = 6;
    const auto r = run_distributed_mission(R.w, R.lv, R.start(), o);  // never throws "deadlock"
    reached += r.reached;
    if (!r.reached) std::cout << "[ loss ] seed " << seed << ": " << r.reason << "\n";
  }
  std::cout << "[ loss ] 10% loss, 6 retries: " << reached << "/10 missions reached\n";
  EXPECT_GE(reached, 9);
}

TEST(Algorithm5, BadOptionsAreRejected) {
  const lattice_world L;
  auto o = lattice_options();
  o.dead_fraction = 1.5;
  EXPECT_THROW(run_distributed_mission(L.w, L.lv, L.start(), o), std::invalid_argument);
  o = lattice_options();
  o.protocol.reply_wait = 0;
  EXPECT_THROW(run_distributed_mission(L.w, L.lv, L.start(), o), std::invalid_argument);
  o = lattice_options();
  EXPECT_THROW(run_distributed_mission(L.w, std::vector<level>(3, 0), L.start(), o), std::invalid_argument);
}

// ---- the message protocol under the explorer (motion abstracted: one communication phase) ----------

namespace {
using prog_t = distributed_navigation;
using gs_t = global_state<prog_t>;
using x_t = explorer<prog_t>;

/// A 6-node network: a 2×3 triangulated strip, target 0, and the UGV (node 6) next to nodes 4 and 5.
///   0 - 1 - 2
///   | / | / |
///   3 - 4 - 5
struct strip {
  node_id ugv = 6;
  graph net = graph::from_edges(6, std::vector<std::pair<node_id, node_id>>{{0, 1}, {1, 2}, {0, 3}, {1, 3}, {1, 4}, {2, 4}, {2, 5}, {3, 4}, {4, 5}});
  std::vector<level> lv = centralized_levels(net, std::vector<node_id>{0});
  graph with_ugv = [this] {
    auto e = net.edge_list();
    e.push_back({4, 6});
    e.push_back({5, 6});
    return graph::from_edges(7, e);
  }();
};

std::string show(const std::vector<explore_action<navigation_message>>& path) {
  std::string out;
  for (const auto& a : path) {
    out += std::string(a.name()) + " " + (a.from == no_node ? std::string("-") : std::to_string(a.from)) + "->" + std::to_string(a.to);
    if (a.what == explore_action<navigation_message>::kind::fire) out += " timer " + std::to_string(a.timer);
    else if (a.what != explore_action<navigation_message>::kind::tick) out += std::string(" ") + to_string(a.msg.what) + " r" + std::to_string(a.msg.round);
    out += "\n";
  }
  return out;
}

/// At quiescence the UGV is navigating with a triplet that obeys the rules, or has failed; with
/// `exact_actuators`, the actuators on are exactly that triplet, on distinct frequencies. With `common`
/// (timed, waits above the delays) the triplet is complete and A a common neighbour of B and C; untimed or
/// lossy, B's timers may fire before the replies or acknowledgements arrive, and B then takes another
/// neighbour as A, or names no A or no C (by design); what it names must still obey the rules.
x_t::property triplet_rules(const strip& s, bool exact_actuators, bool common) {
  return x_t::property::at_quiescence("triplet rules", [&s, exact_actuators, common](const gs_t& g) {
    const auto& u = g.nodes[s.ugv];
    if (u.phase == prog_t::ugv_phase::failed) return !exact_actuators || g.actuators.empty();
    if (u.phase != prog_t::ugv_phase::navigating) return false;  // a deadlock
    if (u.c == no_node ? common : (!s.net.adjacent(u.b, u.c) || s.lv[u.c] + 1 != s.lv[u.b])) return false;
    if (u.a == no_node ? common : (u.a == u.c || !s.net.adjacent(u.a, u.b) || (common && !s.net.adjacent(u.a, u.c)))) return false;
    if (!exact_actuators) return true;
    const std::vector<std::pair<node_id, frequency>> want = [&] {
      std::vector<std::pair<node_id, frequency>> w{{u.b, 1}};
      if (u.a != no_node) w.push_back({u.a, 0});
      if (u.c != no_node) w.push_back({u.c, 2});
      std::sort(w.begin(), w.end());
      return w;
    }();
    return g.actuators == want;
  });
}
/// The choices of a synchronous network: B = 4 (the UGV's lowest-level neighbour), C = 1 (lowest id of
/// level 1), A = 2 (the lowest-id common neighbour of 4 and 1).
x_t::property synchronous_choice() {
  return x_t::property::at_quiescence("synchronous choice", [](const gs_t& g) {
    const auto& u = g.nodes[6];
    return u.phase == prog_t::ugv_phase::navigating && u.b == 4 && u.c == 1 && u.a == 2;
  });
}
}  // namespace

/// A smaller network for the untimed and lossy searches (timers race with every message there):
///   0 - 1        target 0; the UGV (node 4) next to node 3 only
///   | / |
///   2 - 3
struct diamond : strip {
  diamond() {
    net = graph::from_edges(4, std::vector<std::pair<node_id, node_id>>{{0, 1}, {0, 2}, {1, 2}, {1, 3}, {2, 3}});
    ugv = 4;
    lv = centralized_levels(net, std::vector<node_id>{0});
    auto e = net.edge_list();
    e.push_back({3, 4});
    with_ugv = graph::from_edges(5, e);
  }
};

/// The smallest network with a full triplet: target 0, nodes 1 and 2 on level 1, the UGV (3) next to 1.
struct triangle : strip {
  triangle() {
    net = graph::from_edges(3, std::vector<std::pair<node_id, node_id>>{{0, 1}, {0, 2}, {1, 2}});
    ugv = 3;
    lv = centralized_levels(net, std::vector<node_id>{0});
    auto e = net.edge_list();
    e.push_back({1, 3});
    with_ugv = graph::from_edges(4, e);
  }
};

x_t::result untimed_rules(const strip& s, unsigned retries, unsigned wake_retries, std::uint64_t max_states,
                          search_order search = search_order::bfs) {
  protocol_options po;
  po.max_retries = retries;
  po.wake_retries = wake_retries;
  const prog_t p(s.net, s.lv, s.ugv, po);
  x_t x(s.with_ugv, p, {.search = search, .max_states = max_states});
  const auto r = x.run({triplet_rules(s, true, false),
                        x_t::property::sometimes("navigates", [&s](const gs_t& g) { return g.nodes[s.ugv].phase == prog_t::ugv_phase::navigating; })});
  std::cout << "[ explorer ] untimed, retries " << retries << "/" << wake_retries << ": states=" << r.states << " quiescent=" << r.quiescent_states
            << " verdict=" << to_string(r.verdict) << " seconds=" << r.seconds << "\n";
  return r;
}

// One round, timers racing with every message: proved for the triangle (every reachable state).
TEST(Algorithm5Explorer, UntimedEveryInterleavingEndsNavigatingOrFailedWithValidTriplets) {
  const auto r = untimed_rules(triangle{}, 0, 0, 5'000'000);
  EXPECT_EQ(r.verdict, explore_verdict::holds) << r.violated << "\n" << show(r.counterexample);
}
// With a retry the space outgrows CI (> 5·10⁷ states); a bounded DFS (deep runs first) still finds no
// violation in its first 3·10⁵ states, where the cross-round races fixed in ugv_protocol.hpp were found
// (late switch-offs and wake-ups, a re-woken node's old frequency, a silent partner left on). Reverting
// the on_round guard of ugv_off, for one, is caught here.
TEST(Algorithm5Explorer, UntimedWithARetryHasNoViolationInABoundedSearch) {
  const auto r = untimed_rules(triangle{}, 1, 0, 300'000, search_order::dfs);
  EXPECT_NE(r.verdict, explore_verdict::violated) << r.violated << "\n" << show(r.counterexample);
}
TEST(Algorithm5Explorer, UntimedOnTheDiamond) {
  const auto d = untimed_rules(diamond{}, 0, 0, 5'000'000);
  EXPECT_EQ(d.verdict, explore_verdict::holds) << d.violated << "\n" << show(d.counterexample);
}

TEST(Algorithm5Explorer, UntimedSynchronousChoiceIsNotGuaranteed) {
  const strip s;
  protocol_options po;
  po.max_retries = 1;
  const prog_t p(s.net, s.lv, s.ugv, po);
  // Timers race with messages here, so a synchronous choice is not guaranteed:
  const auto q = x_t(s.with_ugv, p, {.max_states = 5'000'000}).run({synchronous_choice()});
  EXPECT_EQ(q.verdict, explore_verdict::violated);
}

TEST(Algorithm5Explorer, TimedWaitsAboveTwoDeltaGiveTheSynchronousChoice) {
  const strip s;
  for (std::uint32_t delta : {1u, 2u}) {
    protocol_options po;
    po.max_retries = 1;
    po.reply_wait = po.query_wait = 2 * delta + 1;
    po.triplet_wait = 4 * delta + po.query_wait + 1;
    const prog_t ok(s.net, s.lv, s.ugv, po);
    const auto r = x_t(s.with_ugv, ok, {.max_states = 5'000'000, .timed = true, .delta = delta}).run({triplet_rules(s, true, true), synchronous_choice()});
    std::cout << "[ explorer ] timed delta=" << delta << ": states=" << r.states << " verdict=" << to_string(r.verdict) << "\n";
    EXPECT_EQ(r.verdict, explore_verdict::holds) << "delta " << delta << ": " << r.violated << "\n" << show(r.counterexample);
    // One tick less on the UGV's wait: a reply can lose the race with the timer.
    protocol_options tight = po;
    tight.reply_wait = 2 * delta;
    const prog_t bad(s.net, s.lv, s.ugv, tight);
    const auto b = x_t(s.with_ugv, bad, {.max_states = 5'000'000, .timed = true, .delta = delta}).run({synchronous_choice()});
    EXPECT_EQ(b.verdict, explore_verdict::violated) << "delta " << delta;
    EXPECT_FALSE(b.counterexample.empty());
    tight = po;
    tight.triplet_wait = 4 * delta + po.query_wait;
    const prog_t bad2(s.net, s.lv, s.ugv, tight);
    EXPECT_EQ(x_t(s.with_ugv, bad2, {.max_states = 5'000'000, .timed = true, .delta = delta}).run({synchronous_choice()}).verdict,
              explore_verdict::violated);
  }
}

// The tick-order reduction on a second program (actuators, a mobile node's timers, ties): the same
// verdicts and the same quiescent states as the full timed search, for the safe waits and the too-short one.
TEST(Algorithm5Explorer, TickOrderReductionKeepsVerdictsAndQuiescentStates) {
  const strip s;
  protocol_options po;
  po.max_retries = 1;
  po.reply_wait = po.query_wait = 3;
  po.triplet_wait = 4 + po.query_wait + 1;
  protocol_options tight = po;
  tight.reply_wait = 2;
  for (const auto& o : {po, tight}) {
    const prog_t p(s.net, s.lv, s.ugv, o);
    const auto full = x_t(s.with_ugv, p, {.max_states = 5'000'000, .timed = true, .delta = 1}).run({synchronous_choice()});
    const auto red = x_t(s.with_ugv, p, {.reduction = explore_reduction::tick_order, .max_states = 5'000'000, .timed = true, .delta = 1})
                         .run({synchronous_choice()});
    std::cout << "[ explorer ] reply_wait=" << o.reply_wait << ": " << full.states << " states without, " << red.states << " with tick-order, verdict "
              << to_string(full.verdict) << "\n";
    EXPECT_EQ(full.verdict, red.verdict);
    EXPECT_EQ(full.quiescent_fingerprints, red.quiescent_fingerprints);
    EXPECT_LE(red.states, full.states);
  }
}

TEST(Algorithm5Explorer, LossNeverDeadlocksButALostSwitchOffLeavesStaleActuators) {
  const triangle s;
  protocol_options po;
  po.max_retries = 0;  // one round, no repetitions, at most one lost copy: small enough for CI
  po.wake_retries = 0;
  const prog_t p(s.net, s.lv, s.ugv, po);
  const explore_options lossy{.search = search_order::dfs, .lossy = true, .max_drops = 1, .max_states = 5'000'000};
  const auto r = x_t(s.with_ugv, p, lossy).run({triplet_rules(s, false, false)});
  std::cout << "[ explorer ] lossy: states=" << r.states << " verdict=" << to_string(r.verdict) << "\n";
  EXPECT_EQ(r.verdict, explore_verdict::holds) << r.violated << "\n" << show(r.counterexample);  // no deadlock, every triplet valid
  const auto stale = x_t(s.with_ugv, p, {.lossy = true, .max_drops = 1, .max_states = 5'000'000}).run({triplet_rules(s, true, false)});
  std::cout << "[ explorer ] lossy, exact actuators: shortest counterexample (" << stale.counterexample.size() << " steps):\n" << show(stale.counterexample);
  // The shortest run: the UGV gives up on B and its switch-off is lost, so B, A and C stay on (no lease).
  EXPECT_EQ(stale.verdict, explore_verdict::violated);
  ASSERT_FALSE(stale.counterexample.empty());
  EXPECT_TRUE(std::any_of(stale.counterexample.begin(), stale.counterexample.end(),
                          [](const auto& a) { return a.what == explore_action<navigation_message>::kind::drop; }));
}

TEST(Algorithm5Explorer, TimedWithOneLossTheTimeoutsAlwaysRecover) {
  // Waits above the thresholds, one repetition of everything, any single copy lost: every interleaving
  // ends navigating with a valid triplet — the timeouts recover from the loss (never "failed").
  const triangle s;
  protocol_options po;
  po.max_retries = 1;
  po.wake_retries = 1;
  po.reply_wait = po.query_wait = 3;  // 2Δ + 1 for Δ = 1
  po.triplet_wait = 4 + 2 * (1 + po.wake_retries) * po.query_wait + 1;
  const prog_t p(s.net, s.lv, s.ugv, po);
  const auto always_navigating = x_t::property::at_quiescence("navigating after one loss", [&s](const gs_t& g) {
    const auto& u = g.nodes[s.ugv];
    return u.phase == prog_t::ugv_phase::navigating && u.b == 1 && u.c == 0;
  });
  const auto r = x_t(s.with_ugv, p, {.lossy = true, .max_drops = 1, .max_states = 5'000'000, .timed = true, .delta = 1}).run({always_navigating});
  std::cout << "[ explorer ] timed, one loss, one retry: states=" << r.states << " verdict=" << to_string(r.verdict) << "\n";
  EXPECT_EQ(r.verdict, explore_verdict::holds) << r.violated << "\n" << show(r.counterexample);
  // Without repetitions the same single loss can fail the phase: the retries are what recovers.
  po.max_retries = po.wake_retries = 0;
  const prog_t q(s.net, s.lv, s.ugv, po);
  EXPECT_EQ(x_t(s.with_ugv, q, {.lossy = true, .max_drops = 1, .max_states = 5'000'000, .timed = true, .delta = 1}).run({always_navigating}).verdict,
            explore_verdict::violated);
}

TEST(Algorithm5Explorer, ALateWakeUpOfASwitchedOffRoundStaysDark) {
  // The round guard on wake-ups, unit by unit (in context, the bounded search above catches the removal
  // of its sibling, the switch-off guard):
  // a node switched off for round 2 ignores a late "nb" of round 2 and obeys one of round 3.
  prog_t::state s;
  std::vector<effect<navigation_message>> out;
  context<navigation_message> ctx(3, out);
  const strip st;
  const prog_t p(st.net, st.lv, 6);
  navigation_message off;
  off.what = navigation_message::kind::ugv_off;
  off.round = 2;
  off.a = 3;
  p.on_message(s, 6, off, ctx);
  navigation_message nb;
  nb.what = navigation_message::kind::nb;
  nb.round = 2;
  p.on_message(s, 1, nb, ctx);
  EXPECT_FALSE(s.actuating);
  nb.round = 3;
  p.on_message(s, 1, nb, ctx);
  EXPECT_TRUE(s.actuating);
}
