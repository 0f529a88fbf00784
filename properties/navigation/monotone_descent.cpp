// Monotone level descent (dissertation §4.1.2, Algorithm 3): on random connected networks, with the
// discrete listener-ring controller and exact readings, the base nodes' levels strictly decrease, the UGV
// reaches a level-0 node within (initial level) phases, and every phase's stop is within r_c of the next
// base node C (so the UGV can talk to it: the premise of the next phase). The seed proves the last part
// for the exact minimum; the controller stops only near it (proofs/lemma_4_1.md).
#include <array>   // std::array
#include <cmath>   // std::cos
#include <cstdio>  // std::printf
#include <limits>  // std::numeric_limits

#include "support/networks.hpp"
#include "wsan/navigation/ugv_control.hpp"

using namespace wsan;
using namespace wsan::props;

namespace {

struct descent_report {
  bool ok = true;
  std::string why;
};

/// Runs one mission from a random node near the start and checks the property.
descent_report check_descent(const network_case& c, assist_rule rule, double step_over_rc, std::size_t* phases = nullptr) {
  const world w = c.build();
  const auto lv = centralized_levels(w.comm, w.targets);
  node_id start = 0;
  for (node_id v = 0; v < w.num_nodes(); ++v)
    if (lv[v] != unreached && lv[v] > lv[start]) start = v;
  descent_report rep;
  if (lv[start] == 0 || lv[start] == unreached) return rep;  // nothing to navigate
  const auto plan = centralized_plan(w.comm, lv, start, rule);
  mission_options o;
  o.step = step_over_rc * c.rc;
  o.ring = {8, o.step, 0.0};
  const auto r = run_mission(w.positions, plan, w.positions[start], o);
  if (phases) *phases = r.phases;
  if (!r.reached) return {false, "mission failed: " + r.reason};
  if (r.phases > lv[start]) return {false, "more phases than the initial level"};
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (i > 0 && lv[plan[i].b] >= lv[plan[i - 1].b]) return {false, "level of B did not decrease"};
    const double d = distance(r.minima[i], w.positions[plan[i].c]);
    if (d > c.rc) return {false, "phase " + std::to_string(i) + " stopped " + std::to_string(d / c.rc) + " r_c from C"};
  }
  return rep;
}

}  // namespace

RC_GTEST_PROP(MonotoneDescent, CommonNeighbourRuleWithSmallStepsKeepsTheUgvInRange, ()) {
  const auto c = *gen_network(true, false, 40);
  std::size_t phases = 0;
  const auto rep = check_descent(c, assist_rule::common_neighbour, 0.02, &phases);
  RC_CLASSIFY(phases == 0, "no navigation (start at level 0)");
  RC_CLASSIFY(phases >= 3, "3+ phases");
  RC_LOG() << rep.why;
  RC_ASSERT(rep.ok);
}

TEST(MonotoneDescent, ThePrintedAssistRuleWithLargeStepsIsCaught) {
  // The mutant: the seed's any-neighbour rule and steps of 0.2 r_c. Some random network strands the UGV.
  int caught = 0;
  std::string example;
  for (std::uint64_t seed = 1; seed <= 300 && caught == 0; ++seed) {
    network_case c;
    c.n = 30;
    c.rc = 25;
    c.seed = seed;
    c.target_seed = seed + 1000;
    const auto rep = check_descent(c, assist_rule::any_neighbour, 0.2);
    if (!rep.ok) { ++caught; example = rep.why + " (seed " + std::to_string(seed) + ")"; }
  }
  EXPECT_GT(caught, 0) << "no network stranded the UGV";
  std::printf("mutant caught: %s\n", example.c_str());
}

// The exact descent condition for m = 2 (proofs/lemma_4_1.md, "The descent condition"). With equal
// amplitudes the potential Σ|x − P_i|² is 3|x − G|² + const, G the centroid, so the ring test (centre
// least, tolerance 0) passes exactly when |x − G| · max_j cos θ_j <= ρ/2: every stop lies within
// δ = ρ / (2 cos(π/k)) of G, and that bound is attained. A common-neighbour triplet has |G − C| <= 2 r_c/3,
// so descent is guaranteed whenever δ <= r_c/3 and step <= ρ. (Step <= ρ makes every move decrease the
// convex potential, so the UGV enters the stop region; a longer step can jump over it forever.)
namespace {
double stop_offset(const std::array<point, 3>& abc, point start, double rho, unsigned k, double step) {
  mission_options o;
  o.ring = {k, rho, 0.0};
  o.step = step;
  o.signal.exponent = 2;
  o.max_steps_per_phase = 1u << 20;
  std::vector<actuator> act;
  for (int i = 0; i < 3; ++i) act.push_back({abc[std::size_t(i)], 1.0, frequency(i)});
  point_mass ugv(start);
  rng noise(1);
  std::size_t steps = 0;
  if (!detail::descend_to_minimum(ugv, act, o, noise, steps)) return std::numeric_limits<double>::infinity();
  const point g = (abc[0] + abc[1] + abc[2]) / 3.0;
  return distance(ugv.position, g);
}
}  // namespace

RC_GTEST_PROP(MonotoneDescent, ForMEqualsTwoEveryStopIsWithinRhoOverTwoCosPiOverKOfTheCentroid, ()) {
  const double rc = 10;
  const auto sides = *rc::gen::inRange(0, 1000);
  const double a = rc * (0.2 + 0.8 * sides / 1000.0);
  const auto ang = *rc::gen::inRange(300, 3142);  // angle ABC in (0.3, π) radians: |AB| = a, |BC| = rc
  const point B(0, 0), C(rc, 0), A = a * point(std::cos(ang / 1000.0), std::sin(ang / 1000.0));
  const unsigned k = *rc::gen::element(3u, 4u, 6u, 8u, 12u);
  const double rho = rc * (*rc::gen::inRange(20, 200)) / 1000.0;
  const double step = rho * (*rc::gen::inRange(10, 101)) / 100.0;  // step <= ρ (see the oscillation test)
  const point start(*rc::gen::inRange(-30, 30), *rc::gen::inRange(-30, 30));
  const double off = stop_offset({A, B, C}, start, rho, k, step);
  const double delta = rho / (2 * std::cos(3.14159265358979323846 / k));
  RC_LOG() << "k=" << k << " rho=" << rho << " step=" << step << " A=(" << A.x() << "," << A.y() << ") start=(" << start.x() << "," << start.y() << ") offset=" << off << " bound=" << delta;
  RC_ASSERT(off <= delta * (1 + 1e-9));
}

TEST(MonotoneDescent, TheStopBoundIsAttainedSoATighterOneIsCaught) {
  // The mutant bound ρ/2 (forgetting the angular gap between listeners) is exceeded: the centroid sits
  // between two listener directions.
  const double rc = 10, rho = 1.0;
  const unsigned k = 8;
  double worst = 0;
  for (int i = 0; i < 400; ++i) {
    const double t = 6.283185307179586 * i / 400.0;
    worst = std::max(worst, stop_offset({point(0, 5), point(0, 0), point(rc, 0)}, point(30 * std::cos(t), 30 * std::sin(t)), rho, k, 0.05));
  }
  const double delta = rho / (2 * std::cos(3.14159265358979323846 / k));
  std::printf("worst stop offset %.4f, rho/2 = %.4f, bound rho/(2cos(pi/k)) = %.4f\n", worst, rho / 2, delta);
  EXPECT_GT(worst, rho / 2);
  EXPECT_LE(worst, delta * (1 + 1e-9));
}

TEST(MonotoneDescent, AStepLongerThanTheRingRadiusCanOscillateForever) {
  // Found by the property above when steps up to 2ρ were allowed: k = 4, ρ = 0.2, step 0.22.
  const double rc = 10;
  const std::array<point, 3> abc{point(1.45242, 1.37494), point(0, 0), point(rc, 0)};
  EXPECT_TRUE(std::isinf(stop_offset(abc, point(-26, -30), 0.2, 4, 0.22)));
  EXPECT_LE(stop_offset(abc, point(-26, -30), 0.2, 4, 0.2), 0.2 / (2 * std::cos(3.14159265358979323846 / 4)) * (1 + 1e-9));
}
