// Coverage holes (holes.hpp, coverage.hpp): β₁ and tight boundary cycles of the Rips complex on known
// shapes, the ground truth's area error, and on random networks with carved holes that no uncovered
// component is missed when r_s >= r_c/√3 (Jung), with the false alarms counted.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "wsan/holes/coverage.hpp"
#include "wsan/core/deployment.hpp"
#include "wsan/holes/holes.hpp"
#include "support/hole_worlds.hpp"

using namespace wsan;
using wsan::test::carved;

namespace {
graph edges(std::size_t n, std::vector<std::pair<node_id, node_id>> e) { return graph::from_edges(n, e); }
bool chordless(const graph& g, const std::vector<node_id>& c) {
  for (std::size_t i = 0; i < c.size(); ++i)
    for (std::size_t j = i + 2; j < c.size(); ++j)
      if (!(i == 0 && j == c.size() - 1) && g.adjacent(c[i], c[j])) return false;
  return true;
}
bool is_cycle(const graph& g, const std::vector<node_id>& c) {
  for (std::size_t i = 0; i < c.size(); ++i)
    if (!g.adjacent(c[i], c[(i + 1) % c.size()])) return false;
  std::vector<node_id> s = c;
  std::sort(s.begin(), s.end());
  return std::adjacent_find(s.begin(), s.end()) == s.end();
}
}  // namespace

TEST(Holes, SmallShapes) {
  const auto tri = detect_holes(edges(3, {{0, 1}, {1, 2}, {0, 2}}));
  EXPECT_EQ(tri.beta1, 0u);
  EXPECT_EQ(tri.triangles, 1u);
  const auto sq = detect_holes(edges(4, {{0, 1}, {1, 2}, {2, 3}, {3, 0}}));
  EXPECT_EQ(sq.beta1, 1u);
  ASSERT_EQ(sq.cycles.size(), 1u);
  EXPECT_EQ(sq.cycles[0].size(), 4u);
  // A centre node adjacent to all four fills the square with four triangles.
  EXPECT_EQ(detect_holes(edges(5, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 0}, {4, 1}, {4, 2}, {4, 3}})).beta1, 0u);
  // Two squares sharing a vertex: two holes, each its own 4-cycle.
  const auto two = detect_holes(edges(7, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {4, 5}, {5, 6}, {6, 0}}));
  EXPECT_EQ(two.beta1, 2u);
  for (const auto& c : two.cycles) EXPECT_EQ(c.size(), 4u);
  // A dead node opens a hole; two components count in β₀.
  const std::vector<char> dead{0, 0, 0, 0, 1};
  EXPECT_EQ(detect_holes(edges(5, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 0}, {4, 1}, {4, 2}, {4, 3}}), dead).beta1, 1u);
  EXPECT_EQ(detect_holes(edges(4, {{0, 1}, {2, 3}})).components, 2u);
}

TEST(Holes, TightBoundaryAroundARemovedBlock) {
  // One hole, bounded by a chordless cycle of nodes next to the removed block.
  const world w = test::grid_without_central_block();
  hole_options loose;
  loose.tighten = false;
  const auto raw = detect_holes(w.comm, {}, loose);
  const auto r = detect_holes(w.comm);
  ASSERT_EQ(r.beta1, 1u);
  ASSERT_EQ(r.cycles.size(), 1u);
  const auto& c = r.cycles[0];
  EXPECT_TRUE(is_cycle(w.comm, c));
  EXPECT_TRUE(chordless(w.comm, c));
  for (node_id v : c) {  // every boundary node touches the removed block
    const point p = w.positions[v];
    EXPECT_TRUE(p.x() >= 20 && p.x() <= 60 && p.y() >= 20 && p.y() <= 60) << p.transpose();
  }
  std::cout << "[ holes ] grid hole: fundamental cycle " << raw.cycles[0].size() << " nodes, tight " << c.size() << "\n";
  EXPECT_LE(c.size(), raw.cycles[0].size());
  EXPECT_LE(c.size(), 12u);
}

TEST(Coverage, GridAreaErrorIsWithinItsBound) {
  const world one = make_world({point(0, 0)}, {-10, -10, 10, 10}, 10, std::nullopt, 5.0);
  const auto t = coverage_ground_truth(one);
  EXPECT_TRUE(t.holes.empty());
  // Covered cells: total cells minus the outside; compare with π r_s² within perimeter · h · √2/2.
  std::size_t covered = 0;
  for (auto l : t.label) covered += l == -2;
  const double area = double(covered) * t.step * t.step, exact = M_PI * 25;
  EXPECT_NEAR(area, exact, 2 * M_PI * 5 * t.step * std::sqrt(2.0) / 2);
  // Eight disks on a ring leave one hole in the middle.
  std::vector<point> ring;
  for (int k = 0; k < 8; ++k) ring.emplace_back(20 * std::cos(k * M_PI / 4), 20 * std::sin(k * M_PI / 4));
  const world rw = make_world(ring, {-30, -30, 30, 30}, 16, std::nullopt, 9.0);
  const auto rt = coverage_ground_truth(rw);
  ASSERT_EQ(rt.holes.size(), 1u);
  EXPECT_EQ(rt.hole_at(point(0, 0)), 0);
  EXPECT_GT(rt.holes[0].area, M_PI * 9 * 9);  // at least the disk of radius 20 - 9 around the centre
}

// Random networks with three carved holes, r_s = r_c/√3: every ground-truth hole (inside the network's
// outer boundary) lies inside some detected boundary cycle (Jung: no miss), and the false alarms — cycles
// that enclose no uncovered component — are counted. (One Rips hole may hold two uncovered components.)
TEST(Holes, RandomNetworksMissNoUncoveredComponent) {
  std::size_t cycles = 0, with_one = 0, false_alarms = 0, truth = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const world w = carved(900, 600, 450, 45, {point(150, 150), point(420, 120), point(300, 320)}, 55, seed);
    const auto rep = detect_holes(w.comm);
    const auto t = coverage_ground_truth(w);
    ASSERT_EQ(rep.components, 1u) << "seed " << seed;
    std::vector<std::vector<point>> polys;
    for (const auto& c : rep.cycles) {
      EXPECT_TRUE(is_cycle(w.comm, c));
      std::vector<point> poly;
      for (node_id v : c) poly.push_back(w.positions[v]);
      polys.push_back(poly);
    }
    for (const auto& h : t.holes) {
      bool in = false;
      for (const auto& p : polys) in = in || inside_polygon(p, h.sample);
      EXPECT_TRUE(in) << "seed " << seed << ": an uncovered component at " << h.sample.transpose() << " is in no detected hole";
    }
    for (const auto& p : polys) {
      std::size_t k = 0;
      for (const auto& h : t.holes) k += inside_polygon(p, h.sample);
      ++cycles;
      with_one += k == 1;
      false_alarms += k == 0;
    }
    truth += t.holes.size();
  }
  std::cout << "[ holes ] 8 networks: " << truth << " ground-truth holes, " << cycles << " detected, " << with_one
            << " enclose exactly one component, " << false_alarms << " false alarms\n";
  EXPECT_GE(truth, 24u);
}
