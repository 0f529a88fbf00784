#include <gtest/gtest.h>

#include "wsan/core/deployment.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/navigation/ugv_control.hpp"

using namespace wsan;

namespace {
/// The seed's equilateral-triangle network (spacing exactly r_c = 10) in a 100×80 field, target 0, and
/// the node farthest from it in hops.
struct lattice_case {
  double rc = 10;
  std::vector<point> pts = deploy_triangular(100, 80, rc);
  graph g = unit_disk_graph(pts, rc);
  std::vector<level> lv = centralized_levels(g, std::vector<node_id>{0});
  node_id far = farthest();
  node_id farthest() const {
    node_id f = 0;
    for (node_id v = 0; v < g.num_nodes(); ++v)
      if (lv[v] > lv[f]) f = v;
    return f;
  }
};
}  // namespace

TEST(Algorithm3, PlanDescendsOneLevelPerPhaseWithAssistNodes) {
  const lattice_case lc;
  const auto& [rc, pts, g, lv, far] = lc;
  const auto plan = centralized_plan(g, lv, far);
  ASSERT_EQ(plan.size(), lv[far]);
  for (std::size_t i = 0; i < plan.size(); ++i) {
    EXPECT_EQ(lv[plan[i].b], lv[far] - i);
    EXPECT_EQ(lv[plan[i].c], lv[plan[i].b] - 1);
    EXPECT_TRUE(g.adjacent(plan[i].b, plan[i].c));
    ASSERT_NE(plan[i].a, no_node);
    EXPECT_TRUE(g.adjacent(plan[i].b, plan[i].a));
    EXPECT_NE(plan[i].a, plan[i].c);
    if (i + 1 < plan.size()) {
      EXPECT_EQ(plan[i].c, plan[i + 1].b);
    }
  }
  EXPECT_EQ(plan.back().c, 0u);
  EXPECT_TRUE(centralized_plan(g, lv, 0).empty());
  const std::vector<level> none(g.num_nodes(), unreached);
  EXPECT_THROW(centralized_plan(g, none, far), std::invalid_argument);
}

TEST(Algorithm3, MissionReachesTheTargetThroughLemma41Minima) {
  const lattice_case lc;
  const auto& [rc, pts, g, lv, far] = lc;
  mission_options o;
  o.ring = {8, 1.0, 0.0};
  o.step = 1.0;
  const auto plan = centralized_plan(g, lv, far);
  const auto r = run_mission(pts, plan, pts[far] + point(2, 1), o);
  ASSERT_TRUE(r.reached) << r.reason;
  EXPECT_EQ(r.phases, plan.size());
  ASSERT_EQ(r.minima.size(), plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i)  // each stop is within r_c of its whole triplet
    for (node_id v : {plan[i].a, plan[i].b, plan[i].c}) EXPECT_LT(distance(r.minima[i], pts[v]), rc) << "phase " << i;
  EXPECT_LT(distance(r.minima.back(), pts[0]), rc);  // the UGV can talk to the target
  EXPECT_GE(r.r1(), 1.0);
  EXPECT_GE(r.r2(), 1.0 - 1e-12);
  EXPECT_NEAR(r.distance, double(r.steps) * o.step, 1e-9);
}

TEST(Algorithm3, DegreeOneStartRunsWithTwoActuators) {
  // A path: the far end has only its lower neighbour, so its phase has no assist node.
  std::vector<point> pts;
  for (int i = 0; i < 6; ++i) pts.emplace_back(8.0 * i, 0);
  const auto g = unit_disk_graph(pts, 10);
  const std::vector<node_id> t{0};
  const auto lv = centralized_levels(g, t);
  const auto plan = centralized_plan(g, lv, 5);
  ASSERT_EQ(plan.size(), 5u);
  EXPECT_EQ(plan.front().a, no_node);
  EXPECT_EQ(plan[1].a, 5u);  // later phases use the previous base node as assist
  const auto r = run_mission(pts, plan, {41, 3}, mission_options{});
  EXPECT_TRUE(r.reached) << r.reason;
  EXPECT_LT(distance(r.minima.back(), pts[0]), 10.0);
}

TEST(Algorithm3, APhaseThatNeverSettlesFailsWithAReason) {
  std::vector<point> pts{{0, 0}, {8, 0}};
  const auto g = unit_disk_graph(pts, 10);
  const std::vector<node_id> t{0};
  const auto lv = centralized_levels(g, t);
  mission_options o;
  o.max_steps_per_phase = 3;  // far too few steps from 500 units away
  const auto r = run_mission(pts, centralized_plan(g, lv, 1), {500, 500}, o);
  EXPECT_FALSE(r.reached);
  EXPECT_EQ(r.reason, "no_minimum");
}

TEST(Algorithm3, TheSeedsAssistRuleCanStrandTheUgvOutOfRange) {
  // Triangular lattice at spacing exactly r_c. With the printed rule (any other neighbour of B), the last
  // phase's A can lie opposite the target C through B: the minimum of Eq. 3.3 is then B itself, exactly
  // r_c from C (Lemma 4.1's bound, attained), and the ring's stop — near, not at, the minimum — ends
  // beyond r_c: the UGV cannot talk to the target. The common-neighbour rule keeps every stop in range.
  const lattice_case lc;
  const auto& [rc, pts, g, lv, far] = lc;
  const point start = pts[far] + point(2, 1);
  const auto seed_rule = run_mission(pts, centralized_plan(g, lv, far, assist_rule::any_neighbour), start, mission_options{});
  ASSERT_TRUE(seed_rule.reached);
  EXPECT_GT(distance(seed_rule.minima.back(), pts[0]), rc) << "the flaw no longer shows: revisit the decision";
  const auto plan = centralized_plan(g, lv, far);
  const auto fixed = run_mission(pts, plan, start, mission_options{});
  ASSERT_TRUE(fixed.reached);
  for (std::size_t i = 0; i < plan.size(); ++i)
    for (node_id v : {plan[i].a, plan[i].b, plan[i].c}) EXPECT_LT(distance(fixed.minima[i], pts[v]), rc) << "phase " << i;
}

TEST(Algorithm3, OneActuatorVariantVisitsEveryBaseNode) {
  const lattice_case lc;
  const auto& [rc, pts, g, lv, far] = lc;
  const auto plan = centralized_plan(g, lv, far);
  mission_options o;
  o.actuators = 1;
  const auto one = run_mission(pts, plan, pts[far] + point(2, 1), o);
  ASSERT_TRUE(one.reached) << one.reason;
  EXPECT_EQ(one.phases, plan.size() + 1);
  for (std::size_t i = 0; i < plan.size(); ++i) EXPECT_LT(distance(one.minima[i], pts[plan[i].b]), 2 * o.step) << "phase " << i;
  EXPECT_LT(distance(one.minima.back(), pts[0]), 2 * o.step);  // ends on the target itself
  o.actuators = 2;
  EXPECT_THROW(run_mission(pts, plan, pts[far], o), std::invalid_argument);
}

TEST(Algorithm3, DroppedNodeRemedyAddsAThirdActuatorAtTheStart) {
  std::vector<point> pts;
  for (int i = 0; i < 6; ++i) pts.emplace_back(8.0 * i, 0);
  const auto g = unit_disk_graph(pts, 10);
  const auto lv = centralized_levels(g, std::vector<node_id>{0});
  const auto plan = centralized_plan(g, lv, 5);
  ASSERT_EQ(plan.front().a, no_node);  // degree one at the start
  mission_options o;
  o.ring = {8, 0.2, 0.0};
  o.step = 0.2;
  const point start{41, 6};
  const auto two = run_mission(pts, plan, start, o);
  o.drop_node_at_start = true;
  const auto three = run_mission(pts, plan, start, o);
  ASSERT_TRUE(two.reached);
  ASSERT_TRUE(three.reached);
  // Two actuators stop on segment BC; with the dropped node the first stop moves towards the start.
  EXPECT_NEAR(two.minima[0].y(), 0.0, 0.2);
  EXPECT_GT(three.minima[0].y(), 1.0);
  for (const point& p : {start, pts[plan[0].b], pts[plan[0].c]}) EXPECT_LT(distance(three.minima[0], p), 10.0);
}

TEST(Algorithm3, UnequalAmplitudesAreClampedOrRefused) {
  // The refuted claim's extreme: A, B, C collinear at spacing r_c, a_A = a_B / 2 moves the minimum
  // about 1.25 r_c from C (proofs/lemma_4_1.md). The policy clamps it, refuses it, or (as_is) shows it.
  const double rc = 10;
  const std::vector<point> pts{{-10, 0}, {0, 0}, {10, 0}};
  const std::vector<triplet> plan{{0, 1, 2}};
  mission_options o;
  o.ring = {8, 0.1, 0.0};
  o.step = 0.1;
  o.rc = rc;
  o.amplitudes = {0.5, 1.0, 1.0};
  o.policy = mission_options::amplitude_policy::as_is;
  const auto raw = run_mission(pts, plan, {0, 3}, o);
  ASSERT_TRUE(raw.reached);
  EXPECT_GT(distance(raw.minima[0], pts[2]), rc) << "unchecked amplitudes strand the UGV beyond C's range";
  o.policy = mission_options::amplitude_policy::clamp;
  const auto clamped = run_mission(pts, plan, {0, 3}, o);
  ASSERT_TRUE(clamped.reached);
  EXPECT_LE(distance(clamped.minima[0], pts[2]), rc + o.ring.radius);
  o.policy = mission_options::amplitude_policy::refuse;
  EXPECT_THROW(run_mission(pts, plan, {0, 3}, o), std::invalid_argument);
  o.rc = 0;
  o.policy = mission_options::amplitude_policy::clamp;
  EXPECT_THROW(run_mission(pts, plan, {0, 3}, o), std::invalid_argument);  // needs r_c
  o.amplitudes = {1, 1, 1};
  EXPECT_NO_THROW(run_mission(pts, plan, {0, 3}, o));  // equal amplitudes need no r_c
}
