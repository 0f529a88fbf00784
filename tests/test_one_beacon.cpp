// The one-beacon navigation baseline (baselines/include/wsan_baselines/one_beacon.hpp): it reaches a
// level-0 node from every start on connected networks, its beacons' levels strictly decrease, the early
// switch never uses more beacon arrivals, and a start out of everyone's range is reported, not hidden.
#include <gtest/gtest.h>

#include <iostream>

#include "wsan/core/deployment.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/core/random.hpp"
#include "wsan_baselines/one_beacon.hpp"

using namespace wsan;
using namespace wsan::baselines;

namespace {
/// True when the beacons' levels strictly decrease and the last one is a target (level 0).
bool strictly_descends(const mission_result& r, const std::vector<level>& lv) {
  if (r.triplets.empty()) return false;
  for (std::size_t i = 1; i < r.triplets.size(); ++i)
    if (!(lv[r.triplets[i].b] < lv[r.triplets[i - 1].b])) return false;
  return lv[r.triplets.back().b] == 0;
}
}  // namespace

TEST(OneBeacon, ReachesATargetWithStrictlyDescendingBeaconsOnRandomNetworks) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    world w = make_world(deploy_uniform_connected(250, 600, 450, 50, seed), rectangle{0, 0, 600, 450}, 50);
    w.targets = choose_nodes(w.num_nodes(), 1, rng::derive(seed, 1));
    const auto lv = centralized_levels(w.comm, w.targets, w.dead);
    rng r(rng::derive(seed, 2));
    const point start = w.positions[r.below(w.num_nodes())] + point(5, 5);
    for (bool early : {false, true}) {
      one_beacon_options o;
      o.early_switch = early;
      o.step = 2.5;
      const auto res = one_beacon_navigation(w, lv, start, o);
      ASSERT_TRUE(res.reached) << res.reason;
      EXPECT_TRUE(strictly_descends(res, lv));
      EXPECT_GE(res.r1(), 1.0 - 1e-9);
      EXPECT_LE(distance(res.trajectory.back(), w.positions[res.triplets.back().b]), 0.1 * w.rc + 1e-9);
      EXPECT_EQ(res.phases, res.triplets.size());
    }
  }
}

TEST(OneBeacon, TheDescentCheckCatchesABeaconSequenceThatDoesNotDescend) {
  // The check above must be able to fail: a sequence with a repeated level is rejected.
  const std::vector<level> lv{2, 1, 1, 0};
  mission_result fake;
  fake.triplets = {{no_node, 0, no_node}, {no_node, 1, no_node}, {no_node, 2, no_node}, {no_node, 3, no_node}};
  EXPECT_FALSE(strictly_descends(fake, lv));
  fake.triplets.erase(fake.triplets.begin() + 2);
  EXPECT_TRUE(strictly_descends(fake, lv));
}

TEST(OneBeacon, OnAPathItVisitsEveryNodeAndTheEarlySwitchCutsTheCorners) {
  // Nodes on a line 40 apart, r_c = 50: each node hears only its neighbours.
  std::vector<point> pts;
  for (int i = 0; i < 6; ++i) pts.emplace_back(40.0 * i, 0);
  world w = make_world(pts, rectangle{-10, -10, 220, 10}, 50);
  w.targets = {5};
  const auto lv = centralized_levels(w.comm, w.targets, w.dead);
  one_beacon_options o;
  o.step = 1;
  const auto plain = one_beacon_navigation(w, lv, point(0, 0), o);
  ASSERT_TRUE(plain.reached);
  EXPECT_EQ(plain.phases, 5u);  // nodes 1..5 (node 0 is where it starts; node 1 is the lowest it hears)
  o.early_switch = true;
  const auto early = one_beacon_navigation(w, lv, point(0, 0), o);
  ASSERT_TRUE(early.reached);
  EXPECT_LE(early.distance, plain.distance + 1e-9);
  EXPECT_NEAR(plain.straight, 200 - 5, 1e-6);  // ends within the 0.1 r_c arrival radius of node 5
}

TEST(OneBeacon, AStartThatHearsNoNodeIsReportedAndBadOptionsAreRefused) {
  world w = make_world({point(0, 0), point(30, 0)}, rectangle{0, 0, 500, 500}, 50);
  w.targets = {1};
  const auto lv = centralized_levels(w.comm, w.targets, w.dead);
  const auto r = one_beacon_navigation(w, lv, point(400, 400), {});
  EXPECT_FALSE(r.reached);
  EXPECT_EQ(r.reason, "no_signal");
  one_beacon_options bad;
  bad.step = 0;
  EXPECT_THROW(one_beacon_navigation(w, lv, point(0, 0), bad), std::invalid_argument);
}
