#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "wsan/navigation/listener_ring.hpp"
#include "wsan/navigation/potential_field.hpp"
#include "wsan/navigation/ugv_body.hpp"

using namespace wsan;

TEST(PotentialField, Equations31To33) {
  signal_model s;
  s.exponent = 2;
  EXPECT_DOUBLE_EQ(signal_strength(s, 3.0, 2.0), 3.0 / 4.0);   // a · d^-m
  EXPECT_DOUBLE_EQ(potential_term(s, 3.0, 2.0), 4.0 / 3.0);    // d^m / a
  const std::vector<actuator> abc{{{0, 0}, 1, 0}, {{4, 0}, 2, 1}, {{0, 3}, 1, 2}};
  const point p(0, 0.5);
  const double want = std::pow(0.5, 2) + std::pow(distance(p, {4, 0}), 2) / 2 + std::pow(2.5, 2);
  EXPECT_DOUBLE_EQ(artificial_potential(s, abc, p), want);
  s.exponent = 1;
  EXPECT_NEAR(artificial_potential(s, abc, {0, 0}), 0 + 4.0 / 2 + 3, 1e-8);  // d = 0 floored at 1e-9
}

TEST(PotentialField, ZeroDistanceIsFlooredAndUnheardActuatorsAreInfinite) {
  signal_model s;
  s.distance_floor = 1e-3;
  EXPECT_DOUBLE_EQ(signal_strength(s, 1, 0), std::pow(1e-3, -2));
  EXPECT_TRUE(std::isfinite(potential_term(s, 1, 0)));
  s.range = 10;
  EXPECT_EQ(signal_strength(s, 1, 10.5), 0.0);
  EXPECT_TRUE(std::isinf(potential_term(s, 1, 10.5)));
  EXPECT_TRUE(std::isfinite(potential_term(s, 1, 10.0)));  // exactly at r_a is heard
}

TEST(PotentialField, ValidationNamesTheProblem) {
  signal_model s;
  s.exponent = 0.5;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  const std::vector<actuator> same_freq{{{0, 0}, 1, 1}, {{1, 0}, 1, 1}};
  EXPECT_THROW(validate_actuators(same_freq), std::invalid_argument);
  const std::vector<actuator> bad_amp{{{0, 0}, 0, 0}};
  EXPECT_THROW(validate_actuators(bad_amp), std::invalid_argument);
  const std::vector<actuator> bad_freq{{{0, 0}, 1, 3}};
  EXPECT_THROW(validate_actuators(bad_freq), std::invalid_argument);
}

TEST(ListenerRing, GeometryAndTheDirectionRule) {
  const listener_ring ring{8, 0.5, 0};
  ring.validate();
  for (unsigned j = 1; j <= 8; ++j) EXPECT_NEAR(distance(ring.position(j, {1, 1}), {1, 1}), 0.5, 1e-12);
  EXPECT_NEAR(ring.position(1, {0, 0}, 1.5707963267948966).y(), 0.5, 1e-12);  // heading rotates the ring
  signal_model s;
  rng r(1);
  // One actuator due east: listener 1 (angle 0) is nearest, so the UGV heads east.
  const std::vector<actuator> east{{{10, 0}, 1, 0}};
  const auto d = read_ring(ring, s, {}, east, {0, 0}, 0, r);
  EXPECT_EQ(d.best, 1u);
  EXPECT_NEAR(d.direction, 0, 1e-12);
  EXPECT_FALSE(d.local_minimum);
  // Standing on the actuator: the centre is the minimum.
  EXPECT_TRUE(read_ring(ring, s, {}, east, {10, 0}, 0, r).local_minimum);
  EXPECT_THROW((listener_ring{2, 1, 0}.validate()), std::invalid_argument);
}

TEST(ListenerRing, SteepestDescentStopsNearTheTripletMinimum) {
  // m = 2 and equal amplitudes: U = Σ |p − X|², minimised at the centroid.
  const std::vector<actuator> abc{{{0, 0}, 1, 0}, {{30, 0}, 1, 1}, {{10, 25}, 1, 2}};
  const point centroid = (abc[0].position + abc[1].position + abc[2].position) / 3;
  signal_model s;
  const listener_ring ring{8, 1.0, 0};
  rng r(3);
  point p(-20, 40);
  int steps = 0;
  for (; steps < 1000; ++steps) {
    const auto d = read_ring(ring, s, {}, abc, p, 0, r);
    if (d.local_minimum) break;
    p += ring.radius * point(std::cos(d.direction), std::sin(d.direction));  // step = ρ, as in the seed's simulation
  }
  EXPECT_LT(steps, 1000);
  EXPECT_LT(distance(p, centroid), ring.radius) << "stopped at " << p.transpose();
}

TEST(ReadingModel, NoiseAndMissesAreSeededAndHaveTheirStatistics) {
  reading_model rm{0.02, 0.1};
  rm.validate();
  rng r(11);
  double sum = 0, sq = 0;
  int n = 0, missed = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = rm.read(5.0, r);
    if (std::isnan(x)) { ++missed; continue; }
    sum += x;
    sq += (x - 5.0) * (x - 5.0);
    ++n;
  }
  EXPECT_NEAR(sum / n, 5.0, 0.002);
  EXPECT_NEAR(std::sqrt(sq / n), 0.02, 0.002);
  EXPECT_NEAR(double(missed) / 20000, 0.1, 0.01);
  rng a(5), b(5);
  EXPECT_EQ(rm.read(1, a), rm.read(1, b));
  EXPECT_THROW((reading_model{-1, 0}.validate()), std::invalid_argument);
  EXPECT_THROW((reading_model{0, 1}.validate()), std::invalid_argument);
  // A missed reading makes that listener's potential unknown; a missing centre reading declares no minimum.
  const std::vector<actuator> one{{{0, 0}, 1, 0}};
  rng c(1);
  const auto d = read_ring(listener_ring{4, 1, 0}, signal_model{}, reading_model{0, 0.999999}, one, {0, 0}, 0, c);
  EXPECT_FALSE(d.local_minimum);
}

TEST(PotentialField, LocateMinimumFindsKnownMinimisers) {
  signal_model s;
  // m = 2: the weighted centroid (weights 1/a).
  const std::vector<actuator> abc{{{0, 0}, 1, 0}, {{30, 0}, 2, 1}, {{10, 25}, 1, 2}};
  const point want = (abc[0].position / 1 + abc[1].position / 2 + abc[2].position / 1) / (1 + 0.5 + 1);
  EXPECT_LT(distance(locate_minimum(s, abc), want), 1e-6);
  // m = 1, an angle >= 120° at B: the Fermat point is B itself.
  s.exponent = 1;
  const std::vector<actuator> obtuse{{{-10, 0}, 1, 0}, {{0, 1}, 1, 1}, {{10, 0}, 1, 2}};
  EXPECT_LT(distance(locate_minimum(s, obtuse), point(0, 1)), 1e-6);
}

namespace {
/// |∇U(p)| relative to Σ_i |∇ term_i(p)|: 0 at a smooth minimiser, O(1) away from one.
double relative_gradient(const signal_model& s, const std::vector<actuator>& abc, const point& p) {
  point g(0, 0);
  double scale = 0;
  for (const auto& a : abc) {
    const double d = distance(p, a.position);
    const point t = s.exponent * std::pow(d, s.exponent - 2) / a.amplitude * (p - a.position);
    g += t;
    scale += t.norm();
  }
  return g.norm() / scale;
}

/// The broken variant: the zooming grid search locate_minimum used before, which kept two cells around its
/// best grid point (a convex function's minimiser need not be that close).
point zooming_grid_minimum(const signal_model& s, const std::vector<actuator>& active) {
  point lo = active[0].position, hi = lo;
  for (const auto& a : active) { lo = lo.cwiseMin(a.position); hi = hi.cwiseMax(a.position); }
  point centre = (lo + hi) / 2;
  double half = (hi - lo).maxCoeff() / 2;
  constexpr int cells = 40;
  for (int round = 0; round < 60 && half > 1e-12 * std::max(1.0, (hi - lo).maxCoeff()); ++round) {
    point best = centre;
    double best_u = artificial_potential(s, active, centre);
    for (int i = 0; i <= cells; ++i)
      for (int j = 0; j <= cells; ++j) {
        const point p = centre + half * point(2.0 * i / cells - 1, 2.0 * j / cells - 1);
        if (const double u = artificial_potential(s, active, p); u < best_u) { best_u = u; best = p; }
      }
    centre = best;
    half *= 4.0 / cells;
  }
  return centre;
}
}  // namespace

TEST(PotentialField, LocateMinimumKeepsTheMinimiserOnAThinSublevelSet) {
  // RapidCheck's case 35674 of Lemma41.AnyAmplitudesAreSafeWhenAllThreeSidesAreWithinRc: m = 1.009 and
  // amplitudes 0.0078, 0.0087, 1.03 put the minimiser 3.3e-6 from A, on a thin convex sublevel set.
  signal_model s;
  s.exponent = 0x1.026ddeeaa32d5p+0;
  const std::vector<actuator> abc{{{-0x1.2537ad22c7a82p-4, -0x1.c086454b96721p-2}, 0x1.006a147c996d3p-7, 0},
                                  {{0, 0}, 0x1.1ea84c25daca2p-7, 1},
                                  {{0x1.14af172f686a2p-1, -0x1.29208cea67b6p-1}, 0x1.07f42739dfb7bp+0, 2}};
  const point p = locate_minimum(s, abc);
  EXPECT_LT(relative_gradient(s, abc, p), 1e-6) << "p=(" << p.x() << ", " << p.y() << ")";
  EXPECT_NEAR(distance(p, abc[0].position), 3.312e-6, 1e-9);
  // The zooming grid lost it by 6e-7 (its point is 3.9e-6 from A, and U there is 5e-8 higher).
  const point old = zooming_grid_minimum(s, abc);
  EXPECT_GT(relative_gradient(s, abc, old), 1e-4);
  EXPECT_GT(artificial_potential(s, abc, old), artificial_potential(s, abc, p) + 1e-8);
}

TEST(PotentialField, LocateMinimumOnDegenerateHulls) {
  // Values resolve a quadratic minimum to about √ε of the hull (the documented accuracy): 1e-7 here.
  signal_model s;
  s.exponent = 2;
  const std::vector<actuator> one{{{3, 4}, 2, 0}};
  EXPECT_EQ(locate_minimum(s, one), point(3, 4));
  // Two actuators, m = 2: the weighted mean on their segment, vertical or slanted.
  const std::vector<actuator> vertical{{{1, 0}, 1, 0}, {{1, 6}, 2, 1}};
  EXPECT_LT(distance(locate_minimum(s, vertical), point(1, 2)), 1e-7);
  const std::vector<actuator> slanted{{{0, 0}, 1, 0}, {{3, 6}, 2, 1}};
  EXPECT_LT(distance(locate_minimum(s, slanted), point(1, 2)), 1e-7);
  // Three on a line, and two at the same place.
  const std::vector<actuator> line{{{0, 0}, 1, 0}, {{1, 1}, 1, 1}, {{2, 2}, 1, 2}};
  EXPECT_LT(distance(locate_minimum(s, line), point(1, 1)), 1e-7);
  const std::vector<actuator> twin{{{0, 0}, 1, 0}, {{0, 0}, 1, 1}, {{3, 0}, 1, 2}};
  EXPECT_LT(distance(locate_minimum(s, twin), point(1, 0)), 1e-7);
  // More actuators than Assumption 1 allows (the search takes their convex hull once): m = 2 gives the
  // weighted centroid of 200 of them.
  std::vector<actuator> many;
  point weighted(0, 0);
  double weights = 0;
  for (int i = 0; i < 200; ++i) {
    const point at(std::cos(i * 2.399) * (1 + i % 7), std::sin(i * 2.399) * (2 + i % 5));
    many.push_back({at, 1.0 + i % 3, 0});
    weighted += at / (1.0 + i % 3), weights += 1 / (1.0 + i % 3);
  }
  EXPECT_LT(distance(locate_minimum(s, many), weighted / weights), 1e-7);
  // A finite r_a is ignored by the search: the minimum is the field's (here heard by every actuator).
  s.range = 100;
  EXPECT_LT(distance(locate_minimum(s, line), point(1, 1)), 1e-7);
}

TEST(PotentialField, UnequalAmplitudesBreakLemma41sConclusion) {
  // The seed (end of §4.1.2) says the minimum stays within r_c of A, B and C for unequal amplitudes too.
  // Smallest counterexample kept as a regression: A, B, C on a line at spacing r_c = 1 (|AB| = |BC| = 1),
  // m = 2, a_A = a_B / 2. The weighted centroid is at x = (−2 + 0 + 1)/4 = −0.25, 1.25 from C.
  signal_model s;
  std::vector<actuator> line{{{-1, 0}, 0.5, 0}, {{0, 0}, 1, 1}, {{1, 0}, 1, 2}};
  EXPECT_LT(distance(locate_minimum(s, line), point(-0.25, 0)), 1e-6);
  EXPECT_FALSE(minimum_within_range_of_all(s, line, 1.0));
  line[0].amplitude = 1;  // equal amplitudes: Lemma 4.1 holds (the centroid, at B)
  EXPECT_TRUE(minimum_within_range_of_all(s, line, 1.0));
}

TEST(UgvBody, PointMassAndUnicycleCostTheirMoves) {
  point_mass pm({0, 0});
  pm.step(0, 3);
  pm.step(1.5707963267948966, 4);
  EXPECT_NEAR(distance(pm.position, {3, 4}), 0, 1e-12);
  EXPECT_DOUBLE_EQ(pm.travelled, 7);
  EXPECT_EQ(pm.trail.size(), 3u);
  unicycle u({0, 0}, 0, 0.5, 1.0);
  u.step(3.141592653589793, 1);  // half a turn (π s at 1 rad/s) then 2 s of driving
  EXPECT_NEAR(u.position.x(), -1, 1e-12);
  EXPECT_NEAR(u.elapsed, 3.141592653589793 + 2, 1e-12);
  u.step(-3.141592653589793 + 0.1, 1);  // nearly the same heading: a 0.1 rad turn, not 2π − 0.1
  EXPECT_NEAR(u.turned, 3.141592653589793 + 0.1, 1e-9);
  EXPECT_NEAR(wrap_angle(7.0), 7.0 - 6.283185307179586, 1e-12);
  EXPECT_THROW(unicycle({0, 0}, 0, 0, 1), std::invalid_argument);
  EXPECT_THROW(pm.step(0, -1), std::invalid_argument);
}

TEST(PotentialField, AdmissibleAmplitudeRanges) {
  signal_model s;
  // The collinear extreme of Lemma 4.1: any change of A's amplitude moves the minimum out of range.
  const std::vector<actuator> line{{{-1, 0}, 1, 0}, {{0, 0}, 1, 1}, {{1, 0}, 1, 2}};
  const auto [lo, hi] = admissible_amplitude_range(s, line, 0, 1.0);
  EXPECT_NEAR(lo, 1.0, 1e-3);
  EXPECT_NEAR(hi, 1.0, 1e-3);
  // An equilateral triangle of side r_c: every side <= r_c, so any amplitude is admissible (the whole
  // searched range [1e-3, 1e3]).
  const std::vector<actuator> tri{{{0, 0}, 1, 0}, {{1, 0}, 1, 1}, {{0.5, 0.8660254037844386}, 1, 2}};
  const auto [tlo, thi] = admissible_amplitude_range(s, tri, 0, 1.0);
  EXPECT_NEAR(tlo, 1e-3, 1e-9);
  EXPECT_NEAR(thi, 1e3, 1e-6);
  // A right angle at B (|AC| = √2 r_c), m = 2: with A's weight w = 1/s the minimum is (w, 1)/(w + 2);
  // it stays within r_c of C iff w <= 3 and of A iff w >= √5 − 2, so s ∈ [1/3, 1/(√5 − 2)] exactly.
  const std::vector<actuator> right{{{1, 0}, 1, 0}, {{0, 0}, 1, 1}, {{0, 1}, 1, 2}};
  const auto [rlo, rhi] = admissible_amplitude_range(s, right, 0, 1.0);
  EXPECT_NEAR(rlo, 1.0 / 3, 1e-4);
  EXPECT_NEAR(rhi, 1.0 / (std::sqrt(5.0) - 2), 1e-3);
  // Out of range to begin with: refused.
  std::vector<actuator> bad = line;
  bad[0].amplitude = 0.5;
  EXPECT_THROW(admissible_amplitude_range(s, bad, 0, 1.0), std::invalid_argument);
}
