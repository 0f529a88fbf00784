#include <gtest/gtest.h>

#include <set>

#include "wsan/core/deployment.hpp"
#include "wsan/core/version.hpp"

using namespace wsan;

TEST(Deployment, UniformIsSeededAndInsideTheField) {
  const auto a = deploy_uniform(500, 800, 600, 42), b = deploy_uniform(500, 800, 600, 42), c = deploy_uniform(500, 800, 600, 43);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (const auto& p : a) EXPECT_TRUE(p.x() >= 0 && p.x() < 800 && p.y() >= 0 && p.y() < 600);
}

TEST(Deployment, UniformKnownValueIsPortable) {
  // mt19937_64 is bit-exact by the standard (first output for seed 5489: 14514284786278117030) and the
  // conversion to [0,1) is ours, so this coordinate is the same on every platform and standard library.
  const auto a = deploy_uniform(1, 1, 1, 5489, false);
  EXPECT_EQ(a[0].x(), 0.7868209548678019);
  EXPECT_EQ(std::mt19937_64(5489)(), 14514284786278117030ull);
}

TEST(Deployment, TriangularLatticeFacesAreEquilateral) {
  const double s = 35;
  const auto pts = deploy_triangular(800, 600, s);
  const auto g = unit_disk_graph(pts, s);  // exactly r_c = s: the seed's network (see unit_disk_slack)
  std::size_t interior = 0;
  for (node_id v = 0; v < pts.size(); ++v) {
    const auto& p = pts[v];
    for (node_id u : g.neighbours(v)) EXPECT_NEAR(distance(p, pts[u]), s, 1e-9);
    if (p.x() > 2 * s && p.x() < 800 - 2 * s && p.y() > 2 * s && p.y() < 600 - 2 * s) {
      ++interior;
      EXPECT_EQ(g.degree(v), 6u) << "node " << v;
    }
  }
  EXPECT_GT(interior, 100u);
}

TEST(Deployment, GridHasDegreeFourInside) {
  const auto pts = deploy_grid(100, 100, 10);
  EXPECT_EQ(pts.size(), 100u);
  const auto g = unit_disk_graph(pts, 10.0);
  for (node_id v = 0; v < pts.size(); ++v)
    if (pts[v].x() > 10 && pts[v].x() < 90 && pts[v].y() > 10 && pts[v].y() < 90) {
      EXPECT_EQ(g.degree(v), 4u);
    }
}

TEST(Deployment, SpacingForGivesAboutN) {
  for (auto l : {layout::grid, layout::triangular}) {
    const double s = spacing_for(l, 400, 800, 600);
    const auto pts = l == layout::grid ? deploy_grid(800, 600, s) : deploy_triangular(800, 600, s);
    EXPECT_NEAR(double(pts.size()), 400.0, 40.0) << to_string(l);
  }
}

TEST(Deployment, ConnectedGrowthIsConnected) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto pts = deploy_connected(200, 300, 300, 20, seed);
    std::vector<std::uint32_t> c;
    EXPECT_EQ(connected_components(unit_disk_graph(pts, 20), c), 1u) << "seed=" << seed;
  }
}

TEST(Deployment, UniformConditionedOnConnectivity) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    std::size_t attempts = 0;
    const auto pts = deploy_uniform_connected(400, 800, 600, 60, seed, 1000, &attempts);
    std::vector<std::uint32_t> c;
    EXPECT_EQ(connected_components(unit_disk_graph(pts, 60), c), 1u) << "seed=" << seed;
    EXPECT_GE(attempts, 1u);
    // The accepted deployment is exactly the attempt-th uniform draw: the distribution stays uniform.
    EXPECT_EQ(pts, deploy_uniform(400, 800, 600, rng::derive(seed, attempts - 1)));
    EXPECT_EQ(pts, deploy_uniform_connected(400, 800, 600, 60, seed));
  }
  try {
    deploy_uniform_connected(400, 800, 600, 5, 1, 3);
    FAIL() << "a hopelessly sparse field must be reported";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("3 attempts"), std::string::npos) << e.what();
  }
}

TEST(Deployment, ChooseNodesIsDistinctAndValidated) {
  const auto ids = choose_nodes(50, 20, 9);
  EXPECT_EQ(std::set<node_id>(ids.begin(), ids.end()).size(), 20u);
  EXPECT_THROW(choose_nodes(3, 4, 1), std::invalid_argument);
  EXPECT_THROW(deploy_uniform(3, 0, 1, 1), std::invalid_argument);
  EXPECT_THROW(parse_layout("hexagonal"), std::invalid_argument);
}

TEST(Version, HeaderMatchesTheCMakeProject) { EXPECT_STREQ(WSAN_VERSION, WSAN_CMAKE_VERSION); }
