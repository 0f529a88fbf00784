// Algorithm 10 (patching.hpp): patching terminates with β₁ = 0 and no ground-truth hole, never splits a
// hole, keeps the network connected; the number of added nodes against the area lower bound and the
// farthest-point reference; and with r_s < r_c/√3 (the premise broken) Rips-clean networks keep
// uncovered holes — the check catches it.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "wsan/core/deployment.hpp"
#include "wsan/holes/patching.hpp"
#include "support/hole_worlds.hpp"

using namespace wsan;
using wsan::test::carved;

namespace {
bool connected(const world& w) {
  std::vector<std::uint32_t> comp;
  return connected_components(w.comm, comp) == 1;
}
}  // namespace

TEST(Patching, TheRemovedBlockOfAGridIsPatched) {
  const world w = test::grid_without_central_block();
  const std::vector<point> ugv{point(0, 0)};
  patch_options o;
  o.audit = true;
  const auto r = patch_holes(w, ugv, o);
  EXPECT_TRUE(r.complete) << r.reason;
  EXPECT_EQ(r.holes_before, 1u);
  EXPECT_EQ(r.holes_after, 0u);
  EXPECT_EQ(r.truth_holes_after, 0u);
  EXPECT_EQ(r.uncovered_after, 0.0);
  EXPECT_EQ(r.new_holes, 0u);
  EXPECT_TRUE(connected(r.patched));
  EXPECT_EQ(r.patched.num_nodes(), w.num_nodes() + r.added);
  EXPECT_GT(r.ugv_distance, 0.0);
  std::cout << "[ patch ] grid block: added " << r.added << " in " << r.trials << " trials, UGV distance " << r.ugv_distance << "\n";
}

TEST(Patching, RandomNetworksWithThreeHoles) {
  std::size_t added = 0, reference = 0, trials = 0;
  double bound = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const world w = carved(500, 450, 340, 45, {point(110, 110), point(330, 100), point(220, 240)}, 50, seed);
    std::vector<std::uint32_t> comp;
    if (connected_components(w.comm, comp) != 1) continue;
    const std::vector<point> ugvs{point(10, 10), point(440, 330)};
    patch_options o;
    o.audit = seed <= 2;  // the audit recomputes the ground truth after every placement
    const auto r = patch_holes(w, ugvs, o);
    EXPECT_TRUE(r.complete) << "seed " << seed << ": " << r.reason;
    EXPECT_EQ(r.holes_after, 0u) << "seed " << seed;
    EXPECT_EQ(r.truth_holes_after, 0u) << "seed " << seed;
    EXPECT_EQ(r.new_holes, 0u) << "seed " << seed;  // no placement opens an uncovered hole
    EXPECT_TRUE(connected(r.patched)) << "seed " << seed;
    EXPECT_GE(r.truth_holes_before, 3u) << "seed " << seed;
    EXPECT_GT(r.allocation_messages, 0u);  // the holes were allocated with Algorithm 8 ...
    for (const auto& p : r.paths) EXPECT_GT(p.size(), 1u) << "seed " << seed;  // ... and both UGVs worked
    const std::size_t ref = farthest_point_patching(w);
    std::cout << "[ patch ] seed " << seed << ": Rips holes " << r.holes_before << ", ground-truth holes " << r.truth_holes_before << " ("
              << r.uncovered_before << " area); added " << r.added << " in " << r.trials << " trials, farthest-point reference " << ref
              << ", area bound " << r.uncovered_before / (M_PI * w.rs * w.rs) << ", UGV distance " << r.ugv_distance << ", Rips splits " << r.splits << ", uncovered holes split " << r.truth_splits << "\n";
    added += r.added, reference += ref, trials += r.trials;
    bound += r.uncovered_before / (M_PI * w.rs * w.rs);
    EXPECT_GE(double(r.added), r.uncovered_before / (M_PI * w.rs * w.rs));
  }
  EXPECT_GT(added, 0u);
  std::cout << "[ patch ] total: added " << added << ", reference " << reference << ", bound " << bound << ", trials " << trials << "\n";
}

TEST(Patching, SmallSensingRadiusIsRefusedAndBreaksTheGuarantee) {
  const world w = carved(500, 450, 340, 45, {point(110, 110), point(330, 100), point(220, 240)}, 50, 2, 45 * 0.4);
  const std::vector<point> ugv{point(10, 10)};
  EXPECT_THROW(patch_holes(w, ugv), std::invalid_argument);
  patch_options o;
  o.allow_small_rs = true;
  const auto r = patch_holes(w, ugv, o);
  // The complex is hole-free afterwards, but Rips triangles wider than √3 r_s hide uncovered area.
  EXPECT_EQ(r.holes_after, 0u);
  EXPECT_GT(r.truth_holes_after, 0u);
  std::cout << "[ patch ] r_s = 0.4 r_c: Rips holes after " << r.holes_after << ", ground-truth holes after " << r.truth_holes_after << "\n";
}

TEST(Patching, BadParametersAreRefused) {
  const world w = carved(100, 100, 100, 30, {}, 0, 1);
  EXPECT_THROW(patch_holes(w, std::vector<point>{}), std::invalid_argument);
  patch_options o;
  o.reach = 1.5;
  EXPECT_THROW(patch_holes(w, std::vector<point>{point(0, 0)}, o), std::invalid_argument);
}

// --- placement = survey (beyond the seed): measure the hole, place where it covers most ----------------

namespace {
/// Every kept node lies on the bisector of its boundary edge, within reach · r_c of both ends.
void expect_on_bisectors(const patch_result& r, const world& w, double reach, const std::string& what) {
  for (const auto& s : r.steps) {
    if (!s.kept) continue;
    const point pa = r.patched.positions[s.a], pb = r.patched.positions[s.b];
    EXPECT_NEAR(distance(s.p, pa), distance(s.p, pb), 1e-6 * w.rc) << what;
    EXPECT_LE(distance(s.p, pa), reach * w.rc * (1 + 1e-9)) << what;
  }
}
/// Four nodes on a square of side `side` (r_s = r_c/√3): a chordless 4-cycle, covered inside iff
/// side/√2 <= r_s, i.e. side <= 0.816 r_c; chordless iff side·√2 > r_c.
world square(double side) {
  const std::vector<point> pts{point(50, 50), point(50 + side, 50), point(50 + side, 50 + side), point(50, 50 + side)};
  return make_world(pts, {0, 0, 100 + side, 100 + side}, 45);
}
}  // namespace

TEST(PatchingSurvey, ACoveredChordlessSquareIsMeasuredCoveredAndGetsNoNode) {
  const world w = square(0.75 * 45);  // diagonal 1.06 r_c: no chord; centre 0.53 r_c < r_s from the corners
  const std::vector<point> ugv{point(40, 40)};
  patch_options o;
  o.max_added = 8;  // alone in its field, the seed rule's placements open cycles outward: a few are enough here
  const auto seed_rule = patch_holes(w, ugv, o);
  EXPECT_EQ(seed_rule.holes_before, 1u);
  EXPECT_GT(seed_rule.added, 0u);  // Algorithm 10 patches the false alarm
  o.max_added = 5000;
  o.placement = patch_options::placement_rule::survey;
  const auto r = patch_holes(w, ugv, o);
  EXPECT_TRUE(r.complete) << r.reason;
  EXPECT_EQ(r.added, 0u);
  EXPECT_EQ(r.measured_covered, 1u);
  EXPECT_EQ(r.holes_after, 1u);  // the Rips cycle stays: it was measured covered, not filled
  EXPECT_EQ(r.uncovered_after, 0.0);
  EXPECT_GT(r.survey_distance, 3 * 0.75 * 45);  // the UGV went round it
}

TEST(PatchingSurvey, AnUncoveredSquareIsNotMistakenForAFalseAlarm) {
  const world w = square(0.95 * 45);  // centre 0.67 r_c > r_s from every corner: a real hole
  ASSERT_GT(coverage_ground_truth(w).holes.size(), 0u);
  const std::vector<point> ugv{point(40, 40)};
  patch_options o;
  o.placement = patch_options::placement_rule::survey;
  o.audit = true;
  const auto r = patch_holes(w, ugv, o);
  EXPECT_TRUE(r.complete) << r.reason;
  EXPECT_GT(r.added, 0u);
  EXPECT_EQ(r.measured_covered, 0u);
  EXPECT_EQ(r.truth_holes_after, 0u);
  EXPECT_EQ(r.uncovered_after, 0.0);
  expect_on_bisectors(r, w, o.reach, "square");
}

TEST(PatchingSurvey, RandomNetworksAreCoveredWithFewerNodesThanTheSeedRule) {
  std::size_t seed_added = 0, survey_added = 0, reference = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const world w = carved(500, 450, 340, 45, {point(110, 110), point(330, 100), point(220, 240)}, 50, seed);
    std::vector<std::uint32_t> comp;
    if (connected_components(w.comm, comp) != 1) continue;
    const std::vector<point> ugvs{point(10, 10), point(440, 330)};
    patch_options o;
    const auto a = patch_holes(w, ugvs, o);
    o.placement = patch_options::placement_rule::survey;
    o.audit = seed <= 2;
    const auto r = patch_holes(w, ugvs, o);
    const std::string what = "seed " + std::to_string(seed);
    EXPECT_TRUE(r.complete) << what << ": " << r.reason;
    EXPECT_EQ(r.truth_holes_after, 0u) << what;
    EXPECT_EQ(r.uncovered_after, 0.0) << what;
    EXPECT_EQ(r.new_holes, 0u) << what;
    EXPECT_TRUE(connected(r.patched)) << what;
    expect_on_bisectors(r, w, o.reach, what);
    const std::size_t ref = farthest_point_patching(w);
    std::cout << "[ patch ] survey, seed " << seed << ": added " << r.added << " (seed rule " << a.added << ", farthest-point reference " << ref
              << "), measured covered " << r.measured_covered << " of " << r.holes_before << " Rips holes, UGV distance " << r.ugv_distance
              << " (survey " << r.survey_distance << ", seed rule " << a.ugv_distance << ")\n";
    seed_added += a.added, survey_added += r.added, reference += ref;
  }
  EXPECT_LT(survey_added, seed_added);
  std::cout << "[ patch ] survey total " << survey_added << ", seed rule " << seed_added << ", reference " << reference << "\n";
}

// --- detector = decentralized: the node program, once per pass, then in windows around each hole -------

TEST(PatchingDecentralized, PatchesLikeTheCentralizedLoopWithLocalRedetection) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const world w = carved(500, 450, 340, 45, {point(110, 110), point(330, 100), point(220, 240)}, 50, seed);
    std::vector<std::uint32_t> comp;
    if (connected_components(w.comm, comp) != 1) continue;
    const std::vector<point> ugvs{point(10, 10), point(440, 330)};
    for (auto placement : {patch_options::placement_rule::seed, patch_options::placement_rule::survey}) {
      patch_options o;
      o.placement = placement;
      const auto c = patch_holes(w, ugvs, o);
      o.detector = patch_options::detector_rule::decentralized;
      const auto d = patch_holes(w, ugvs, o);
      const std::string what = "seed " + std::to_string(seed) + (placement == patch_options::placement_rule::seed ? ", seed rule" : ", survey");
      EXPECT_TRUE(d.complete) << what << ": " << d.reason;
      EXPECT_EQ(d.truth_holes_after, 0u) << what;
      EXPECT_EQ(d.holes_before, c.holes_before) << what;  // the first network run finds the same β₁
      if (placement == patch_options::placement_rule::seed) {
        EXPECT_EQ(d.holes_after, 0u) << what;
      }
      EXPECT_TRUE(connected(d.patched)) << what;
      // Windows, not the network: the runs after the first see a fraction of the nodes.
      ASSERT_GT(d.detection_runs, d.network_runs) << what;
      EXPECT_GE(d.network_runs, 2u) << what;  // the first pass and the final check
      const double mean_window = double(d.window_nodes) / double(d.detection_runs - d.network_runs);
      EXPECT_LT(mean_window, 0.5 * double(w.num_nodes())) << what;
      std::cout << "[ patch ] decentralized, " << what << ": added " << d.added << " (centralized " << c.added << "), " << d.detection_runs
                << " detector runs, mean window " << mean_window << " nodes, " << double(d.detection_messages) / double(w.num_nodes())
                << " messages per node\n";
    }
  }
}
