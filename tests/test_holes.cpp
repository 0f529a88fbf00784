// Coverage holes (holes.hpp, coverage.hpp): β₁ and tight boundary cycles of the Rips complex on known
// shapes, the ground truth's area error, and on random networks with carved holes that no uncovered
// component is missed when r_s >= r_c/√3 (Jung), with the false alarms counted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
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

namespace {
/// Winding number of the closed polygon `poly` around p (non-zero: p is enclosed).
int winding(const std::vector<point>& poly, const point& p) {
  int w = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const point& a = poly[i];
    const point& b = poly[(i + 1) % poly.size()];
    const double cross = (b.x() - a.x()) * (p.y() - a.y()) - (p.x() - a.x()) * (b.y() - a.y());
    if (a.y() <= p.y()) {
      if (b.y() > p.y() && cross > 0) ++w;
    } else if (b.y() <= p.y() && cross < 0) {
      --w;
    }
  }
  return w;
}
/// The largest distance, over sampled points p the polygon encloses, from p to its nearest vertex.
double enclosed_cover_radius(const std::vector<point>& poly, rng& r, int samples) {
  double x0 = poly[0].x(), x1 = x0, y0 = poly[0].y(), y1 = y0;
  for (const auto& v : poly) x0 = std::min(x0, v.x()), x1 = std::max(x1, v.x()), y0 = std::min(y0, v.y()), y1 = std::max(y1, v.y());
  double worst = 0;
  for (int s = 0; s < samples; ++s) {
    const point p = uniform_point(r, x0, x1, y0, y1);
    if (winding(poly, p) == 0) continue;
    double d = std::numeric_limits<double>::infinity();
    for (const auto& v : poly) d = std::min(d, distance(p, v));
    worst = std::max(worst, d);
  }
  return worst;
}
/// The bound for a k-cycle with sides <= 1: every enclosed point is within 1 / (2 sin(π/k)) of a vertex.
double cycle_cover_bound(std::size_t k) { return 1.0 / (2.0 * std::sin(3.14159265358979323846 / double(k))); }
}  // namespace

// The coordinate-free certificate behind false alarms (issue #23 §3; proofs/coverage_holes.md,
// "Which chordless cycles a length alone certifies"): the k sides of a closed polygon subtend signed
// angles at an enclosed point p summing to 2π·(winding number), so one side ab subtends at least 2π/k, and
// |ab|² >= |pa|² + |pb|² − 2|pa||pb|cos(2π/k) gives min(|pa|, |pb|) <= |ab| / (2 sin(π/k)). A chordless
// k-cycle with sides <= r_c therefore encloses no uncovered point once r_s >= r_c / (2 sin(π/k)) — and the
// regular k-gon of side r_c shows the bound is tight. At the report's r_s = r_c/√3 no k >= 4 qualifies.
TEST(HoleCertificate, AChordlessCycleOfSidesAtMostRcIsCoveredFromRcOverTwoSinPiOverK) {
  rng r(2023);
  for (std::size_t k : {3u, 4u, 5u, 6u, 8u}) {
    double seen = 0;
    for (int t = 0; t < 300; ++t) {  // random polygons (star-shaped, some with crossings), scaled to longest side 1
      std::vector<point> poly;
      std::vector<double> ang;
      for (std::size_t i = 0; i < k; ++i) ang.push_back(r.uniform(0, 2 * 3.14159265358979323846));
      if (t % 3) std::sort(ang.begin(), ang.end());  // sorted angles: a simple star-shaped polygon
      for (double a : ang) {
        const double rad = r.uniform(0.3, 1.0);
        poly.emplace_back(rad * std::cos(a), rad * std::sin(a));
      }
      double longest = 0;
      for (std::size_t i = 0; i < k; ++i) longest = std::max(longest, distance(poly[i], poly[(i + 1) % k]));
      for (auto& v : poly) v /= longest;
      seen = std::max(seen, enclosed_cover_radius(poly, r, 400));
    }
    SCOPED_TRACE("k=" + std::to_string(k));
    EXPECT_LE(seen, cycle_cover_bound(k) + 1e-12);
    // tight: the centre of the regular k-gon of side 1 is exactly the bound away from every vertex
    std::vector<point> regular;
    for (std::size_t i = 0; i < k; ++i) {
      const double a = 2 * 3.14159265358979323846 * double(i) / double(k);
      regular.emplace_back(cycle_cover_bound(k) * std::cos(a), cycle_cover_bound(k) * std::sin(a));
    }
    EXPECT_NEAR(distance(regular[0], regular[1]), 1.0, 1e-12);
    double centre = std::numeric_limits<double>::infinity();
    for (const auto& v : regular) centre = std::min(centre, distance(point(0, 0), v));
    EXPECT_NEAR(centre, cycle_cover_bound(k), 1e-12);
    // a certificate 2 % weaker than the bound (the broken variant) is refuted by the regular polygon
    EXPECT_GT(centre, 0.98 * cycle_cover_bound(k));
  }
  EXPECT_LT(1.0 / std::sqrt(3.0), cycle_cover_bound(4));  // r_s = r_c/√3 certifies no chordless 4-cycle
}
