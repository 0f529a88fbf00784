// The Rips β₁ of holes.hpp against GUDHI's persistent cohomology of the same flag complex (over Z/2), on
// small shapes and random unit-disk networks of several densities, with dead nodes. GUDHI is the heavy
// translation unit: it stays alone in this file.
#include <iostream>  // gudhi/Persistent_cohomology.h uses std::cout without including it

#include <gtest/gtest.h>
#include <gudhi/Persistent_cohomology.h>
#include <gudhi/Simplex_tree.h>

#include "wsan/core/deployment.hpp"
#include "wsan/holes/decentralized.hpp"
#include "wsan/holes/holes.hpp"
#include "wsan/core/world.hpp"
#include "wsan/run/rounds.hpp"

using namespace wsan;

namespace {
/// β₀, β₁ of the flag complex of the alive subgraph, by GUDHI.
std::pair<int, int> gudhi_betti(const graph& g, const std::vector<char>& dead) {
  using ST = Gudhi::Simplex_tree<>;
  ST st;
  for (node_id v = 0; v < g.num_nodes(); ++v)
    if (dead.empty() || !dead[v]) st.insert_simplex({int(v)}, 0.0);
  for (const auto& [u, v] : g.edge_list())
    if (dead.empty() || (!dead[u] && !dead[v])) st.insert_simplex({int(u), int(v)}, 0.0);
  st.expansion(2);
  Gudhi::persistent_cohomology::Persistent_cohomology<ST, Gudhi::persistent_cohomology::Field_Zp> pc(st);
  pc.init_coefficients(2);
  pc.compute_persistent_cohomology();
  const auto b = pc.betti_numbers();
  return {b.size() > 0 ? b[0] : 0, b.size() > 1 ? b[1] : 0};
}
}  // namespace

TEST(HolesGudhi, BettiNumbersAgreeOnRandomNetworks) {
  std::size_t cases = 0, with_holes = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    rng r(seed);
    const std::size_t n = 20 + r.below(200);
    const double rc = 10 + double(r.below(25));
    auto pts = deploy_uniform(n, 100, 100, seed);
    world w = make_world(std::move(pts), {0, 0, 100, 100}, rc);
    if (seed % 3 == 0)
      for (node_id v = 0; v < w.num_nodes(); ++v) w.dead[v] = r.below(10) == 0;
    const auto mine = detect_holes(w.comm, w.dead, {.tighten = false});
    const auto [b0, b1] = gudhi_betti(w.comm, w.dead);
    EXPECT_EQ(int(mine.components), b0) << "seed " << seed;
    EXPECT_EQ(int(mine.beta1), b1) << "seed " << seed << " n=" << n << " rc=" << rc;
    ++cases;
    with_holes += b1 > 0;
  }
  std::cout << "[ holes ] " << cases << " networks agree with GUDHI (" << with_holes << " with holes)\n";
  EXPECT_GE(with_holes, 10u);
}

// The decentralized detector (node program, synchronous rounds) on the same 30 networks: GUDHI's β₀ and β₁,
// its cycles a basis of H₁, and the nodes in agreement.
TEST(HolesGudhi, DecentralizedDetectorAgreesOnRandomNetworks) {
  std::size_t with_holes = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    rng r(seed);
    const std::size_t n = 20 + r.below(200);
    const double rc = 10 + double(r.below(25));
    world w = make_world(deploy_uniform(n, 100, 100, seed), {0, 0, 100, 100}, rc);
    if (seed % 3 == 0)
      for (node_id v = 0; v < w.num_nodes(); ++v) w.dead[v] = r.below(10) == 0;
    const hole_detection_program p(w.comm, w.dead);
    null_observer obs;
    round_driver<hole_detection_program, null_observer> d(w.comm, p, obs);
    d.set_dead(w.dead);
    ASSERT_TRUE(d.run(1'000'000).quiescent);
    const auto s = summarize(d.states(), w.dead);
    const auto [b0, b1] = gudhi_betti(w.comm, w.dead);
    EXPECT_TRUE(s.complete && s.agreed) << "seed " << seed;
    EXPECT_EQ(int(s.components), b0) << "seed " << seed;
    EXPECT_EQ(int(s.beta1), b1) << "seed " << seed << " n=" << n << " rc=" << rc;
    EXPECT_TRUE(is_homology_basis(w.comm, w.dead, s.cycles)) << "seed " << seed;
    with_holes += b1 > 0;
  }
  EXPECT_GE(with_holes, 10u);
}

// Tightening (dual-basis exchanges, chords, pull-in) must keep a basis of H₁: checked by reducing the
// cycles modulo the boundaries, independently of the annotations; the broken variant (one cycle
// replaced by a copy of another) is caught by the same check.
TEST(HolesGudhi, TightCyclesStayABasisOfH1) {
  std::size_t checked = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    world w = make_world(deploy_uniform(300, 200, 200, seed), {0, 0, 200, 200}, 25);
    const auto tight = detect_holes(w.comm);
    EXPECT_EQ(int(tight.beta1), gudhi_betti(w.comm, {}).second);
    EXPECT_TRUE(is_homology_basis(w.comm, {}, tight.cycles)) << "seed " << seed;
    EXPECT_TRUE(is_homology_basis(w.comm, {}, detect_holes(w.comm, {}, {.tighten = false}).cycles)) << "seed " << seed;
    if (tight.cycles.size() >= 2) {
      auto broken = tight.cycles;
      broken[1] = broken[0];
      EXPECT_FALSE(is_homology_basis(w.comm, {}, broken)) << "seed " << seed;
      ++checked;
    }
  }
  EXPECT_GE(checked, 4u);
}
