// Monotone level descent (dissertation §4.1.2, Algorithm 3): on random connected networks, with the
// discrete listener-ring controller and exact readings, the base nodes' levels strictly decrease, the UGV
// reaches a level-0 node within (initial level) phases, and every phase's stop is within r_c of the next
// base node C (so the UGV can talk to it: the premise of the next phase). The seed proves the last part
// for the exact minimum; the controller stops only near it (proofs/lemma_4_1.md).
#include "support/networks.hpp"
#include "wsan/ugv_control.hpp"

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
