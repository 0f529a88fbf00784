// touring.hpp: Algorithm 9 against plain nearest neighbour and the exact tour for Eq. 4.1, on Fig. 4.8's
// adversarial case and on random instances (the exact DP against brute force).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "wsan/core/deployment.hpp"
#include "wsan/core/random.hpp"
#include "wsan/multi/touring.hpp"

using namespace wsan;

namespace {
/// Destinations at the given nodes of a network; hop maps from Algorithm 1 (what Algorithm 7 computes).
tour_instance from_network(const graph& g, std::span<const point> pts, node_id start, const std::vector<node_id>& dest, double heading = 0) {
  tour_instance in;
  in.start = pts[start];
  in.start_heading = heading;
  for (node_id d : dest) in.sites.push_back(pts[d]);
  auto hops_from = [&](node_id s) {
    const auto lv = centralized_levels(g, std::vector<node_id>{s});
    std::vector<level> h;
    for (node_id d : dest) h.push_back(lv[d]);
    return h;
  };
  in.start_hops = hops_from(start);
  for (node_id d : dest) in.hops.push_back(hops_from(d));
  return in;
}

/// Fig. 4.8: o at 0 on a line, destinations alternating sides at growing distances, so that the nearest
/// one is always on the other side: a = 1, a' = −(1 + δ), b = 3 + 2δ, b' = −(5 + 5δ), c = 11 + 10δ,
/// c' = −(21 + 21δ), δ = 0.1, all scaled by 10. The network: nodes at every integer of the line, r_c = 1
/// (a path), so hop counts are the distances.
struct fig_4_8 {
  std::vector<point> pts;
  graph g;
  node_id o = 0;
  std::vector<node_id> dest;
  fig_4_8() {
    const int lo = -240;
    for (int x = lo; x <= 140; ++x) pts.emplace_back(double(x), 0);
    g = unit_disk_graph(pts, 1.0);
    auto at = [&](int x) { return node_id(x - lo); };
    o = at(0);
    for (int x : {10, -11, 32, -55, 120, -231}) dest.push_back(at(x));
  }
};
}  // namespace

TEST(Algorithm9, Figure48NearestNeighbourZigzagsAndTheWsanAidedOneDoesNot) {
  const fig_4_8 f;
  const auto in = from_network(f.g, f.pts, f.o, f.dest, 0.0);
  const auto nn = plan_tour(in, tour_method::nn);
  const auto wn = plan_tour(in, tour_method::wsan_nn);
  const auto ex = plan_tour(in, tour_method::exact);
  EXPECT_EQ(nn.order, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));  // a a' b b' c c'
  EXPECT_NEAR(nn.turning_degrees, 5 * 180.0, 1e-6);
  EXPECT_EQ(wn.order, (std::vector<std::size_t>{0, 2, 4, 1, 3, 5}));  // a b c, then a' b' c'
  EXPECT_NEAR(wn.turning_degrees, 180.0, 1e-6);
  EXPECT_TRUE(nn.complete && wn.complete && ex.complete);
  EXPECT_LT(wn.distance, nn.distance);
  EXPECT_LT(wn.cost, nn.cost);
  EXPECT_LE(ex.cost, wn.cost + 1e-9);
  std::printf("[ Fig. 4.8 ] J: nn %.2f (d %.2f, turning %.0f deg), wsan-nn %.2f (d %.2f, %.0f deg), exact %.2f\n", nn.cost, nn.distance,
              nn.turning_degrees, wn.cost, wn.distance, wn.turning_degrees, ex.cost);
}

TEST(Algorithm9, ThePrintedMapUpdateForgetsDestinations) {
  // Line 27 replaces map_t by the filtered map_tem: after a, the destinations on the other side got
  // farther and are dropped for good.
  const fig_4_8 f;
  const auto lit = plan_tour(from_network(f.g, f.pts, f.o, f.dest), tour_method::wsan_nn_literal);
  EXPECT_FALSE(lit.complete);
  EXPECT_EQ(lit.order, (std::vector<std::size_t>{0, 2, 4}));
}

TEST(Algorithm9, ExactTourMatchesBruteForceOnRandomInstances) {
  rng r(42);
  for (int trial = 0; trial < 30; ++trial) {
    const std::size_t n = 2 + r.below(5);  // 2..6 destinations
    tour_instance in;
    in.start = {r.uniform(0, 100), r.uniform(0, 100)};
    in.start_heading = r.uniform(-3, 3);
    for (std::size_t i = 0; i < n; ++i) in.sites.push_back(uniform_point(r, 0, 100, 0, 100));
    in.start_hops.assign(n, 1);
    in.hops.assign(n, std::vector<level>(n, 1));
    const tour_weights w{r.uniform(0, 1), r.uniform(0, 1)};
    std::vector<std::size_t> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    double brute = std::numeric_limits<double>::infinity();
    do brute = std::min(brute, cost_of(in, perm, w).cost);
    while (std::next_permutation(perm.begin(), perm.end()));
    const auto ex = plan_tour(in, tour_method::exact, w);
    EXPECT_TRUE(ex.complete);
    EXPECT_NEAR(ex.cost, brute, 1e-9 * std::max(1.0, brute)) << "trial " << trial << ", n " << n;
  }
}

TEST(Algorithm9, RandomNetworksCompareTheThreeMethods) {
  // §7, Fig. 7.9's setting (the figure's exact parameters are not printed): 200 nodes in 800×600,
  // r_c = 80, 6 destinations, start at node 0. Counts how often wsan-nn is at least as good as nn.
  int better_turning = 0, better_cost = 0, runs = 0;
  double ratio_sum = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto pts = deploy_uniform_connected(200, 800, 600, 80, seed);
    const auto g = unit_disk_graph(pts, 80);
    const auto dest = choose_nodes(200, 6, seed + 7);
    node_id start = 0;
    while (std::find(dest.begin(), dest.end(), start) != dest.end()) ++start;
    const auto in = from_network(g, pts, start, dest);
    const auto nn = plan_tour(in, tour_method::nn), wn = plan_tour(in, tour_method::wsan_nn), ex = plan_tour(in, tour_method::exact);
    ASSERT_TRUE(nn.complete && wn.complete && ex.complete);
    EXPECT_LE(ex.cost, std::min(nn.cost, wn.cost) + 1e-9);
    better_turning += wn.turning_degrees <= nn.turning_degrees;
    better_cost += wn.cost <= nn.cost;
    ratio_sum += wn.cost / nn.cost;
    ++runs;
  }
  std::printf("[ Fig. 7.9 ] %d networks: wsan-nn turns no more than nn in %d, costs no more in %d; mean J ratio wsan-nn/nn %.3f\n", runs,
              better_turning, better_cost, ratio_sum / runs);
}

TEST(Algorithm9, BadInstancesAreRejected) {
  tour_instance in;
  in.sites = {point(0, 0)};
  EXPECT_THROW(plan_tour(in, tour_method::nn), std::invalid_argument);
  tour_instance big;
  for (int i = 0; i < 17; ++i) big.sites.emplace_back(i, 0);
  big.start_hops.assign(17, 1);
  big.hops.assign(17, std::vector<level>(17, 1));
  EXPECT_THROW(plan_tour(big, tour_method::exact), std::invalid_argument);
}
