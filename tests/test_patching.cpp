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
