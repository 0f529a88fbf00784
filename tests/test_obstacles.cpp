// Convex obstacles (wsan/core/obstacles.hpp), their scenario form, the exact visibility-graph shortest path,
// and the OMPL baseline (wsan_baselines/ompl_path.hpp) against it.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "wsan/core/deployment.hpp"
#include "wsan/core/obstacles.hpp"
#include "wsan/core/scenario.hpp"
#include "wsan_baselines/ompl_path.hpp"

using namespace wsan;

namespace {
convex_polygon square(double x0, double y0, double x1, double y1) { return make_convex_obstacle({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}); }
}  // namespace

TEST(Obstacles, ConvexityIsCheckedAndOrientationNormalised) {
  EXPECT_THROW(make_convex_obstacle({{0, 0}, {1, 0}}), std::invalid_argument);
  EXPECT_THROW(make_convex_obstacle({{0, 0}, {1, 0}, {2, 0}}), std::invalid_argument);                // zero area
  EXPECT_THROW(make_convex_obstacle({{0, 0}, {4, 0}, {1, 1}, {0, 4}}), std::invalid_argument);        // a reflex vertex
  const auto cw = make_convex_obstacle({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
  EXPECT_TRUE(strictly_inside(cw, point(0.5, 0.5)));
  EXPECT_FALSE(strictly_inside(cw, point(1.0, 0.5)));  // on the boundary is not inside
}

TEST(Obstacles, SegmentsMayTouchButNotEnter) {
  const auto sq = square(0, 0, 10, 10);
  EXPECT_TRUE(segment_enters(sq, point(-5, 5), point(15, 5)));
  EXPECT_TRUE(segment_enters(sq, point(-5, 5), point(5, 5)));    // ends inside
  EXPECT_FALSE(segment_enters(sq, point(-5, 0), point(15, 0)));  // along an edge
  EXPECT_TRUE(segment_enters(sq, point(0, 0), point(10, 10)));  // the diagonal crosses the interior
  EXPECT_TRUE(segment_enters(sq, point(-5, 15), point(15, -5)));
  EXPECT_FALSE(segment_enters(sq, point(-1, 11), point(11, 11)));
  EXPECT_FALSE(segment_enters(sq, point(-10, 0), point(0, 10)));  // touches the corner (0, 10) only
  EXPECT_EQ(collisions(std::vector<convex_polygon>{sq}, std::vector<point>{{-5, 5}, {-1, 5}, {3, 5}, {3, 20}}), 2u);
  EXPECT_TRUE(overlap(sq, square(5, 5, 20, 20)));
  EXPECT_TRUE(overlap(sq, square(2, 2, 3, 3)));    // contained
  EXPECT_TRUE(overlap(sq, make_convex_obstacle({{-5, 4}, {15, 4}, {15, 6}, {-5, 6}})));  // a cross: no vertex inside
  EXPECT_FALSE(overlap(sq, square(10, 0, 20, 10)));  // sharing an edge
}

TEST(Obstacles, TheVisibilityPathGoesAroundASquareAndIsStraightInTheOpen) {
  const std::vector<convex_polygon> none;
  const auto open = visibility_shortest_path(none, point(0, 0), point(30, 40));
  ASSERT_TRUE(open.found);
  EXPECT_NEAR(open.length, 50, 1e-9);
  const std::vector<convex_polygon> one{square(10, -10, 20, 10)};
  const auto around = visibility_shortest_path(one, point(0, 0), point(30, 0));
  ASSERT_TRUE(around.found);
  EXPECT_NEAR(around.length, 2 * std::hypot(10, 10) + 10, 1e-9);  // via (10, ±10) and (20, ±10)
  EXPECT_EQ(around.path.size(), 4u);
  EXPECT_EQ(collisions(one, around.path), 0u);
  EXPECT_FALSE(visibility_shortest_path(one, point(15, 0), point(30, 0)).found);  // start inside
}

TEST(OmplBaseline, ComesWithinOnePercentOfTheExactPathInTheOpenAndAroundObstacles) {
  const rectangle field{0, 0, 100, 100};
  baselines::ompl_path_options o;
  o.iterations = 3000;
  const std::vector<convex_polygon> none;
  const auto open = baselines::ompl_shortest_path(field, none, point(5, 5), point(95, 80), o);
  ASSERT_TRUE(open.solved);
  EXPECT_LE(open.length, 1.01 * distance(point(5, 5), point(95, 80)));
  EXPECT_GE(open.length, distance(point(5, 5), point(95, 80)) - 1e-9);
  const std::vector<convex_polygon> obs{square(40, 10, 60, 90), make_convex_obstacle({{70, 40}, {85, 50}, {70, 60}})};
  const auto exact = visibility_shortest_path(obs, point(10, 50), point(95, 50));
  const auto r = baselines::ompl_shortest_path(field, obs, point(10, 50), point(95, 50), o);
  ASSERT_TRUE(r.solved);
  EXPECT_EQ(collisions(obs, r.path), 0u);
  EXPECT_GE(r.length, exact.length - 1e-6);  // never shorter than the optimum
  EXPECT_LE(r.length, 1.01 * exact.length) << "OMPL " << r.length << " exact " << exact.length;
  EXPECT_THROW(baselines::ompl_shortest_path(field, obs, point(50, 50), point(95, 50), o), std::invalid_argument);
  o.planner = "astar";
  EXPECT_THROW(baselines::ompl_shortest_path(field, none, point(5, 5), point(9, 9), o), std::invalid_argument);
}

// Issue #22: the same seed gives the same OMPL path, whatever RNGs the process made before and on any
// thread; unseeded (the old behaviour, the "broken variant" of this check) two runs differ.
TEST(Obstacles, OmplWithASeedIsReproducibleWhateverTheProcessDidBefore) {
  const rectangle field{0, 0, 100, 100};
  const std::vector<convex_polygon> obs{square(40, 10, 60, 90), make_convex_obstacle({{70, 40}, {85, 50}, {70, 60}})};
  baselines::ompl_path_options o;
  o.iterations = 800, o.seed = 42;
  const auto a = baselines::ompl_shortest_path(field, obs, point(10, 50), point(95, 50), o);
  ASSERT_TRUE(a.solved);
  baselines::ompl_path_options unseeded = o;
  unseeded.seed = 0;
  const auto u1 = baselines::ompl_shortest_path(field, obs, point(10, 50), point(95, 50), unseeded);
  const auto u2 = baselines::ompl_shortest_path(field, obs, point(10, 50), point(95, 50), unseeded);
  EXPECT_NE(u1.length, u2.length) << "unseeded runs should differ: the check below would then prove nothing";
  const auto b = baselines::ompl_shortest_path(field, obs, point(10, 50), point(95, 50), o);
  EXPECT_EQ(a.length, b.length);
  EXPECT_EQ(a.path, b.path);
  baselines::ompl_path_result c, d;
  std::thread t1([&] { c = baselines::ompl_shortest_path(field, obs, point(10, 50), point(95, 50), o); });
  std::thread t2([&] { d = baselines::ompl_shortest_path(field, obs, point(10, 50), point(95, 50), o); });
  t1.join(), t2.join();
  EXPECT_EQ(c.path, a.path);
  EXPECT_EQ(d.path, a.path);
  o.seed = 43;
  EXPECT_NE(baselines::ompl_shortest_path(field, obs, point(10, 50), point(95, 50), o).length, a.length);
  o.planner = "prmstar";
  EXPECT_THROW(baselines::ompl_shortest_path(field, obs, point(10, 50), point(95, 50), o), std::invalid_argument);
}

TEST(Obstacles, ScenarioFilesRoundTripAndBadObstaclesAreNamed) {
  auto w = make_world({point(5, 5), point(30, 5)}, rectangle{0, 0, 100, 100}, 30);
  w.targets = {1};
  w.obstacles = {square(50, 50, 60, 60)};
  const auto back = parse_scenario(to_json(w).dump());
  ASSERT_EQ(back.w.obstacles.size(), 1u);
  EXPECT_EQ(back.w.obstacles[0], w.obstacles[0]);
  auto j = to_json(w);
  auto bad = [&](nlohmann::json obs) {
    auto k = j;
    k["obstacles"] = std::move(obs);
    try {
      parse_scenario(k.dump(), "s.json");
    } catch (const scenario_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(bad(nlohmann::json::parse("[[[0,0],[1,0]]]")), "s.json: obstacles[0]: an obstacle needs at least 3 vertices, got 2");
  EXPECT_EQ(bad(nlohmann::json::parse("[[[0,0],[1,0],\"x\"]]")), "s.json: obstacles[0][2]: expected a vertex [x, y]");
  EXPECT_EQ(bad(nlohmann::json::parse("[[[0,0],[10,0],[10,10],[0,10]]]")), "s.json: obstacles[0]: node 0 lies inside the obstacle (no node is deployed inside one)");
  EXPECT_EQ(bad(nlohmann::json::parse("[[[50,50],[60,50],[60,60]],[[55,52],[70,52],[70,70]]]")), "s.json: obstacles[1]: overlaps obstacles[0] (obstacles must be disjoint)");
  EXPECT_EQ(bad(nlohmann::json::parse("{}")), "s.json: obstacles: expected an array of polygons (each an array of [x, y] vertices)");
}

TEST(Obstacles, DeployedObstaclesAreConvexDisjointAndEmptyOfNodes) {
  const rectangle field{0, 0, 800, 600};
  const auto obs = deploy_obstacles(field, 4, 60, 40, 7);
  ASSERT_EQ(obs.size(), 4u);
  for (std::size_t i = 0; i < obs.size(); ++i)
    for (std::size_t j = i + 1; j < obs.size(); ++j) EXPECT_FALSE(overlap(obs[i], obs[j]));
  auto pts = deploy_uniform(2000, 800, 600, 3);
  clear_obstacles(pts, obs);
  EXPECT_LT(pts.size(), 2000u);
  for (const auto& p : pts) EXPECT_FALSE(inside_any(obs, p));
  EXPECT_THROW(deploy_obstacles(field, 40, 200, 40, 7), std::invalid_argument);
}
