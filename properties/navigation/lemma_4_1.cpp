// Lemma 4.1 (dissertation §4.1.2): with equal amplitudes and m >= 1, every local minimum of
// U_ABC = Σ d^m lies within r_c of A, B and C, whenever |AB| <= r_c and |BC| <= r_c (A–C unconstrained).
// Minima are located twice, independently: NLopt multi-start (Nelder–Mead, derivative-free) and the
// library's zooming grid search (wsan::locate_minimum). A mutant — unequal amplitudes — must fail.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "wsan/navigation/potential_field.hpp"
#include "wsan/core/random.hpp"

using namespace wsan;

namespace {

constexpr double r_c = 1.0;

struct triplet_case {
  std::vector<actuator> abc;
  double m = 2;
};

point in_disk(rng& r, const point& c, double radius) {
  const double a = r.uniform(0, 6.283185307179586), d = radius * std::sqrt(r.uniform01());
  return c + d * point(std::cos(a), std::sin(a));
}

/// A at distance <= r_c of B, C at distance <= r_c of B; optionally on the boundary (|AB| = |BC| = r_c),
/// where the lemma is tight.
triplet_case make_case(std::uint64_t seed, bool boundary, double amp_a = 1) {
  rng r(seed);
  triplet_case c;
  c.m = r.uniform(1, 4);
  const point b(0, 0);
  point a = in_disk(r, b, r_c), cc = in_disk(r, b, r_c);
  if (boundary) {
    a = a.normalized() * r_c;
    cc = cc.normalized() * r_c;
  }
  c.abc = {{a, amp_a, 0}, {b, 1, 1}, {cc, 1, 2}};
  return c;
}

/// Where NLopt's Nelder–Mead ends from 12 random starts around the triplet, with the value there, each
/// restarted from its end until it stays. Nelder–Mead can stall on a kink of U (m close to 1, near an
/// actuator), so not every end is a minimum.
std::vector<std::pair<point, double>> nlopt_ends(const triplet_case& c, std::uint64_t seed) {
  signal_model s;
  s.exponent = c.m;
  rng r(seed);
  std::vector<std::pair<point, double>> found;
  for (int k = 0; k < 12; ++k) {
    nlopt::opt opt(nlopt::LN_NELDERMEAD, 2);
    struct ctx { const signal_model* s; const std::vector<actuator>* abc; } data{&s, &c.abc};
    opt.set_min_objective([](const std::vector<double>& x, std::vector<double>&, void* d) {
      const auto* q = static_cast<const ctx*>(d);
      return artificial_potential(*q->s, *q->abc, point(x[0], x[1]));
    }, &data);
    opt.set_xtol_abs(1e-10);
    opt.set_maxeval(20000);
    const point start = in_disk(r, point(0, 0), 3 * r_c);
    std::vector<double> x{start.x(), start.y()};
    // Nelder–Mead can also stall where U is smooth, on a collapsed simplex (seed 174069, m = 2.16: an end
    // 0.19 r_c from the minimum, U 6 % above it). Restarting from the end with a fresh simplex moves on
    // from a stall and stays at a minimum, so an end is kept only once a restart no longer moves it.
    for (int restart = 0; restart < 8; ++restart) {
      const std::vector<double> before = x;
      double f = 0;
      try {
        opt.optimize(x, f);
      } catch (const nlopt::roundoff_limited&) {
        // converged as far as rounding allows: keep x
      }
      if (std::hypot(x[0] - before[0], x[1] - before[1]) <= 1e-9 * r_c) break;
    }
    found.emplace_back(point(x[0], x[1]), artificial_potential(s, c.abc, point(x[0], x[1])));
  }
  return found;
}

bool within_rc_of_all(const triplet_case& c, const point& p, double tol) {
  for (const auto& a : c.abc)
    if (distance(p, a.position) > r_c * (1 + tol)) return false;
  return true;
}

/// The property, as a predicate (so a mutant can be shown to fail it).
bool lemma_holds(const triplet_case& c, std::uint64_t seed) {
  signal_model s;
  s.exponent = c.m;
  const point grid = locate_minimum(s, c.abc);
  const double u_grid = artificial_potential(s, c.abc, grid);
  if (!within_rc_of_all(c, grid, 1e-6)) return false;
  const auto ends = nlopt_ends(c, seed);
  double best = std::numeric_limits<double>::infinity();
  point best_at = grid;
  for (const auto& [p, u] : ends) {
    // Every place NLopt stops (a local minimum, or a stall next to one) must satisfy the lemma too.
    if (!within_rc_of_all(c, p, 1e-4)) return false;
    // The grid found the global minimum: no NLopt end is lower (up to rounding).
    if (u < u_grid - 1e-9 * std::max(1.0, u_grid)) return false;
    if (u < best) { best = u; best_at = p; }
  }
  // ... and the two locators agree on where it is: U is convex, its minimiser unique (m > 1) or, for
  // m = 1, the weighted Fermat point.
  return distance(best_at, grid) <= 1e-4 * r_c;
}

}  // namespace

RC_GTEST_PROP(Lemma41, EveryLocalMinimumIsWithinRcOfABC, (std::uint64_t seed, bool boundary)) {
  const auto c = make_case(seed, boundary);
  RC_TAG(boundary ? "boundary" : "interior");
  RC_ASSERT(lemma_holds(c, seed));
}

// The seed's unequal-amplitude claim is false in general (proofs/lemma_4_1.md) but true when all three
// sides are <= r_c (A is also a neighbour of C, as the common-neighbour assist rule arranges): the
// minimum of a positively weighted convex sum lies in the triangle, and every point of such a triangle is
// within r_c of each vertex. Checked with amplitudes spread over six orders of magnitude.
RC_GTEST_PROP(Lemma41, AnyAmplitudesAreSafeWhenAllThreeSidesAreWithinRc, (std::uint64_t seed)) {
  rng r(seed);
  triplet_case c;
  c.m = r.uniform(1, 4);
  point a, cc;
  do {
    a = in_disk(r, point(0, 0), r_c);
    cc = in_disk(r, point(0, 0), r_c);
  } while (distance(a, cc) > r_c);
  auto amp = [&] { return std::pow(10.0, r.uniform(-3, 3)); };
  c.abc = {{a, amp(), 0}, {point(0, 0), amp(), 1}, {cc, amp(), 2}};
  RC_ASSERT(lemma_holds(c, seed));
}

TEST(Lemma41, TheMutantWithUnequalAmplitudesIsCaught) {
  // Halving A's amplitude (A weighs double in Eq. 3.3): on boundary triplets the minimum leaves C's range.
  int caught = 0;
  for (std::uint64_t seed = 1; seed <= 200 && caught == 0; ++seed)
    if (!lemma_holds(make_case(seed, true, 0.5), seed)) ++caught;
  EXPECT_GT(caught, 0) << "the unequal-amplitude mutant was never caught";
  // ... while the real (equal-amplitude) cases pass on the same seeds.
  for (std::uint64_t seed = 1; seed <= 50; ++seed) EXPECT_TRUE(lemma_holds(make_case(seed, true), seed)) << "seed=" << seed;
}
