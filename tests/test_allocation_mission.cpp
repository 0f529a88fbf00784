// Many UGVs serving many destinations (allocation_mission.hpp): Algorithm 8 with travel and re-claims,
// the simple allocation, both travel models, both drivers; the exact optimum as a lower bound; the
// invariants of every allocation round, and the simple allocation as the variant that breaks them.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "wsan/multi/allocation_mission.hpp"
#include "wsan/core/deployment.hpp"
#include "wsan/multi/task_allocation.hpp"
#include "wsan_baselines/genetic_allocator.hpp"

using namespace wsan;

namespace {
/// Every task served exactly once.
bool served_once(const allocation_mission_result& r, std::span<const node_id> tasks) {
  std::vector<node_id> all;
  for (const auto& s : r.served) all.insert(all.end(), s.begin(), s.end());
  std::sort(all.begin(), all.end());
  std::vector<node_id> want(tasks.begin(), tasks.end());
  std::sort(want.begin(), want.end());
  return all == want;
}
/// Algorithm 8's round invariant: no task held twice; no UGV idle while there are at least as many
/// unserved tasks as UGVs. Returns the first round that breaks it, or -1.
long first_bad_round(const allocation_mission_result& r) {
  for (std::size_t k = 0; k < r.rounds.size(); ++k) {
    const auto& rd = r.rounds[k];
    std::vector<task_id> held;
    for (task_id t : rd.targets) {
      if (t == no_node) {
        if (rd.open >= rd.targets.size()) return long(k);
        continue;
      }
      if (std::find(held.begin(), held.end(), t) != held.end()) return long(k);
      held.push_back(t);
    }
  }
  return -1;
}

struct fig78_case {
  world w;
  std::vector<node_id> tasks;
  std::vector<point> starts;
};
/// The setting of Fig. 7.8: a connected uniform network, M destinations, N UGVs starting at one spot.
fig78_case fig78(std::size_t n, std::size_t N, std::size_t M, std::uint64_t seed) {
  fig78_case c;
  c.w = make_world(deploy_uniform_connected(n, 800, 600, 80, seed), {0, 0, 800, 600}, 80);
  c.tasks = choose_nodes(n, M, rng::derive(seed, 99));
  c.starts.assign(N, point(400, 300));
  return c;
}
}  // namespace

TEST(AllocationMission, TwoUgvsOnAPathSplitTheWork) {
  // Nodes 0..8 on a line, 10 apart; UGVs at both ends; tasks at 1, 3, 6, 8.
  std::vector<point> pts;
  for (int i = 0; i < 9; ++i) pts.emplace_back(10.0 * i, 0.0);
  const world w = make_world(pts, {0, -10, 80, 10}, 12);
  const std::vector<node_id> tasks{1, 3, 6, 8};
  const std::vector<point> starts{point(0, 0), point(80, 0)};
  const auto r = run_allocation_mission(w, tasks, starts);
  ASSERT_TRUE(r.complete) << r.reason;
  EXPECT_TRUE(served_once(r, tasks));
  EXPECT_EQ(first_bad_round(r), -1);
  // The left UGV takes 1 then 3, the right one 8 then 6: 30 + 20 of travel, the optimum.
  EXPECT_EQ(r.served[0], (std::vector<task_id>{1, 3}));
  EXPECT_EQ(r.served[1], (std::vector<task_id>{8, 6}));
  EXPECT_NEAR(r.total_distance, 50.0, 1e-9);
  const auto c = allocation_costs(w, tasks, starts, cost_metric::euclidean);
  EXPECT_NEAR(exact_sequential_service(c.start, c.between).total, 50.0, 1e-9);
  EXPECT_EQ(r.hop_map_messages, 4u * 9u);  // Algorithm 7 in synchronous rounds: one broadcast per node per task
  EXPECT_GT(r.claim_messages, 0u);
  EXPECT_EQ(r.served_messages, 4u * 9u);
}

TEST(AllocationMission, SimpleAllocationSendsEveryUgvToTheSameTaskAndTheRoundInvariantCatchesIt) {
  const auto c = fig78(200, 3, 6, 7);
  allocation_mission_options o;
  o.policy = allocation_policy::simple;
  const auto s = run_allocation_mission(c.w, c.tasks, c.starts, o);
  ASSERT_TRUE(s.complete) << s.reason;
  EXPECT_TRUE(served_once(s, c.tasks));
  EXPECT_EQ(first_bad_round(s), 0) << "three UGVs at one spot all head for the nearest task";
  EXPECT_EQ(s.claim_messages, 0u);
  const auto g = run_allocation_mission(c.w, c.tasks, c.starts);
  ASSERT_TRUE(g.complete) << g.reason;
  EXPECT_EQ(first_bad_round(g), -1);
  std::cout << "[ allocation ] seed 7, 3 UGVs / 6 tasks: greedy " << g.total_distance << ", simple " << s.total_distance << "\n";
}

// Fig. 7.8's setting on fixed seeds: every mission completes, every task is served once, every round of
// the greedy allocation keeps the invariant, nothing beats the exact optimum on straight lines, and the
// greedy allocation travels less than the simple one in total (the seed's finding).
TEST(AllocationMission, Fig78SettingOnFixedSeeds) {
  struct nm { std::size_t N, M; };
  double greedy_sum = 0, simple_sum = 0, exact_sum = 0;
  for (const nm x : {nm{1, 2}, nm{2, 4}, nm{2, 6}, nm{3, 6}, nm{3, 9}})
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const auto c = fig78(300, x.N, x.M, seed);
      const auto g = run_allocation_mission(c.w, c.tasks, c.starts);
      allocation_mission_options so;
      so.policy = allocation_policy::simple;
      const auto s = run_allocation_mission(c.w, c.tasks, c.starts, so);
      ASSERT_TRUE(g.complete && s.complete) << "seed " << seed << ": " << g.reason << " / " << s.reason;
      EXPECT_TRUE(served_once(g, c.tasks) && served_once(s, c.tasks)) << "seed " << seed;
      EXPECT_EQ(first_bad_round(g), -1) << "seed " << seed << " N=" << x.N << " M=" << x.M;
      const auto cm = allocation_costs(c.w, c.tasks, c.starts, cost_metric::euclidean);
      const double opt = exact_sequential_service(cm.start, cm.between).total;
      EXPECT_LE(opt, g.total_distance + 1e-9) << "seed " << seed;
      EXPECT_LE(opt, s.total_distance + 1e-9) << "seed " << seed;
      greedy_sum += g.total_distance, simple_sum += s.total_distance, exact_sum += opt;
    }
  std::cout << "[ allocation ] 20 instances: greedy/exact " << greedy_sum / exact_sum << ", simple/exact " << simple_sum / exact_sum << "\n";
  EXPECT_LT(greedy_sum, simple_sum);
}

TEST(AllocationMission, AsynchronousRoundsKeepTheInvariant) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto c = fig78(200, 3, 7, seed);
    allocation_mission_options o;
    o.async = true;
    o.async_radio.seed = seed;
    const auto r = run_allocation_mission(c.w, c.tasks, c.starts, o);
    ASSERT_TRUE(r.complete) << r.reason;
    EXPECT_TRUE(served_once(r, c.tasks));
    EXPECT_EQ(first_bad_round(r), -1) << "seed " << seed;
    std::cout << "[ allocation ] async seed " << seed << ": distance " << r.total_distance << ", messages " << r.messages() << ", rounds " << r.rounds.size()
              << ", retargets " << r.retargets << "\n";
  }
}

TEST(AllocationMission, ControllerTravelFollowsAlgorithm3) {
  // A 6×6 grid, spacing 10, r_c 15: the listener-ring controller carries each UGV from task to task.
  std::vector<point> pts;
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 6; ++x) pts.emplace_back(10.0 * x, 10.0 * y);
  const world w = make_world(pts, {0, 0, 50, 50}, 15);
  const std::vector<node_id> tasks{5, 30, 35, 14};
  const std::vector<point> starts{point(1, 1), point(2, 1)};
  allocation_mission_options o;
  o.travel = travel_model::controller;
  o.motion.ring = {8, 0.5, 0.0};
  o.motion.step = 0.5;
  const auto r = run_allocation_mission(w, tasks, starts, o);
  ASSERT_TRUE(r.complete) << r.reason;
  EXPECT_TRUE(served_once(r, tasks));
  EXPECT_EQ(first_bad_round(r), -1);
  const auto c = allocation_costs(w, tasks, starts, cost_metric::euclidean);
  const double opt = exact_sequential_service(c.start, c.between).total;
  // The controller stops near each actuator, not on it: allow the stopping tolerance per task.
  EXPECT_GE(r.total_distance, opt - 4 * 2.0);
  const auto h = run_allocation_mission(w, tasks, starts);
  std::cout << "[ allocation ] grid, controller travel " << r.total_distance << ", hop travel " << h.total_distance << ", optimum " << opt << "\n";
  for (const auto& p : r.paths) EXPECT_GT(p.size(), 4u);
}

TEST(AllocationMission, BadInputIsRefusedWithAReason) {
  std::vector<point> pts{point(0, 0), point(10, 0), point(20, 0)};
  world w = make_world(pts, {0, 0, 20, 0}, 12);
  const std::vector<point> one{point(0, 0)};
  const std::vector<node_id> t{2};
  EXPECT_THROW(run_allocation_mission(w, t, std::vector<point>{}), std::invalid_argument);
  EXPECT_THROW(run_allocation_mission(w, std::vector<node_id>{}, one), std::invalid_argument);
  EXPECT_THROW(run_allocation_mission(w, std::vector<node_id>{7}, one), std::invalid_argument);
  EXPECT_THROW(run_allocation_mission(w, std::vector<node_id>{2, 2}, one), std::invalid_argument);
  EXPECT_THROW(run_allocation_mission(w, t, std::vector<point>{point(500, 500)}), std::invalid_argument);
  allocation_mission_options o;
  o.speed = 0;
  EXPECT_THROW(run_allocation_mission(w, t, one, o), std::invalid_argument);
  w.dead[1] = 1;
  EXPECT_THROW(run_allocation_mission(w, t, one), std::invalid_argument);
  // A task that no UGV can reach ends the mission with a reason, not a hang.
  std::vector<point> split{point(0, 0), point(10, 0), point(100, 0)};
  const world w2 = make_world(split, {0, 0, 100, 0}, 12);
  const auto r = run_allocation_mission(w2, std::vector<node_id>{1, 2}, one);
  EXPECT_FALSE(r.complete);
  EXPECT_NE(r.reason.find("unreachable"), std::string::npos) << r.reason;
  EXPECT_EQ(r.served[0], (std::vector<task_id>{1}));
}
