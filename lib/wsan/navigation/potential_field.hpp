// wsan/navigation/potential_field.hpp — actuator signals and the artificial potential field (dissertation §3,
// Eq. 3.1–3.3).
//   Eq. 3.1: a listener j hears actuator i with strength U_ij = a_i · e_ij, e_ij = d_ij^(−m), m >= 1.
//   Eq. 3.2: per frequency f_k the listener receives the sum over the nodes actuating at f_k; with at most
//            one node per frequency (Assumption 1) each frequency isolates one actuator.
//   Eq. 3.3: the UGV's artificial potential at listener j is U_j = Σ_k 1 / U_ijk = Σ_i d_ij^m / a_i.
// Decisions, each tested:
// - The printed Eq. 3.3 has a single amplitude a; the issue makes amplitudes per node, so each term is
//   divided by its own a_i (equal amplitudes give the printed form up to the factor 1/a).
// - d = 0 (a listener exactly under an actuator) is floored at `distance_floor` (the seed: "set d
//   artificially to a very small value"); the potential is then finite and continuous.
// - An actuator farther than r_a is not heard (Assumption 6 promises it never happens on a correct run);
//   its term is +infinity, so a direction in which an actuator is lost is never preferred.
#pragma once

#include <algorithm>  // std::max, std::clamp
#include <cmath>      // std::pow, std::isfinite
#include <limits>     // std::numeric_limits
#include <span>       // std::span
#include <stdexcept>  // std::invalid_argument, std::logic_error
#include <string>     // std::to_string
#include <utility>    // std::pair
#include <vector>     // std::vector

#include "wsan/core/geometry.hpp"
#include "wsan/core/program.hpp"  // frequency

namespace wsan {

/// Parameters of the actuation signal (Eq. 3.1).
struct signal_model {
  double exponent = 2.0;         ///< path-loss exponent m >= 1
  double range = std::numeric_limits<double>::infinity();  ///< r_a: beyond it an actuator is not heard
  double distance_floor = 1e-9;  ///< d below this is read as this (d = 0 handling)

  void validate() const {
    if (!(exponent >= 1) || !std::isfinite(exponent)) throw std::invalid_argument("signal model: exponent m must be finite and >= 1, got " + std::to_string(exponent));
    if (!(range > 0)) throw std::invalid_argument("signal model: actuation range r_a must be > 0");
    if (!(distance_floor > 0) || !std::isfinite(distance_floor)) throw std::invalid_argument("signal model: distance floor must be finite and > 0");
  }
};

/// A node currently actuating (ground truth: only the physics sees positions).
struct actuator {
  point position;
  double amplitude = 1.0;  ///< a_i > 0
  frequency freq = 0;      ///< f_k, k in {0, 1, 2}
};

/// Eq. 3.1: the strength a · d^(−m) a listener at distance d receives; 0 beyond r_a.
inline double signal_strength(const signal_model& s, double amplitude, double d) {
  if (d > s.range) return 0.0;
  return amplitude * std::pow(std::max(d, s.distance_floor), -s.exponent);
}

/// One term of Eq. 3.3, 1 / (a · d^(−m)) = d^m / a; +infinity when the actuator is not heard.
inline double potential_term(const signal_model& s, double amplitude, double d) {
  if (d > s.range) return std::numeric_limits<double>::infinity();
  return std::pow(std::max(d, s.distance_floor), s.exponent) / amplitude;
}

/// Eq. 3.3 at point p from the true distances: U(p) = Σ_i d(p, i)^m / a_i.
inline double artificial_potential(const signal_model& s, std::span<const actuator> active, const point& p) {
  double u = 0;
  for (const auto& a : active) u += potential_term(s, a.amplitude, distance(p, a.position));
  return u;
}

/// Checks Assumption 1 (at most one actuator per frequency, three frequencies) and positive amplitudes.
inline void validate_actuators(std::span<const actuator> active) {
  bool used[3] = {false, false, false};
  for (const auto& a : active) {
    if (a.freq > 2) throw std::invalid_argument("actuator frequency index must be 0, 1 or 2 (Assumption 1), got " + std::to_string(a.freq));
    if (used[a.freq]) throw std::invalid_argument("two actuators share frequency f" + std::to_string(a.freq) + " (Assumption 1)");
    used[a.freq] = true;
    if (!(a.amplitude > 0) || !std::isfinite(a.amplitude)) throw std::invalid_argument("actuator amplitude must be finite and > 0");
    if (!is_finite(a.position)) throw std::invalid_argument("actuator position must be finite");
  }
}

namespace detail {
/// A minimiser of a convex f on [a, b] by golden-section search, to width `tol`. Sound for convex f: when
/// f(c) <= f(d) (c < d) some minimiser lies in [a, d], otherwise in [c, b]; ties keep a minimiser too.
/// Returns the best point evaluated, so the value returned is never above f at any probe.
template <class F>
double golden_section_min(F&& f, double a, double b, double tol) {
  constexpr double inv_phi = 0.6180339887498949;  // 1/φ
  if (!(b - a > tol)) return (a + b) / 2;
  double c = b - inv_phi * (b - a), d = a + inv_phi * (b - a);
  double fc = f(c), fd = f(d);
  for (int it = 0; it < 400 && b - a > tol; ++it) {
    if (fc <= fd) {
      b = d; d = c; fd = fc;
      c = b - inv_phi * (b - a); fc = f(c);
    } else {
      a = c; c = d; fc = fd;
      d = a + inv_phi * (b - a); fd = f(d);
    }
  }
  return fc <= fd ? c : d;
}

/// The convex hull of `pts` (Andrew's monotone chain), counter-clockwise, without repeated or collinear
/// points: one point when all coincide, two when all lie on a segment.
inline std::vector<point> convex_hull(std::span<const actuator> pts) {
  std::vector<point> p;
  for (const auto& a : pts) p.push_back(a.position);
  std::sort(p.begin(), p.end(), [](const point& u, const point& v) { return u.x() != v.x() ? u.x() < v.x() : u.y() < v.y(); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  auto cross = [](const point& o, const point& u, const point& v) { return (u.x() - o.x()) * (v.y() - o.y()) - (u.y() - o.y()) * (v.x() - o.x()); };
  std::vector<point> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {  // lower chain
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {  // upper chain
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

/// The slice of a convex polygon `hull` (convex_hull's output) on the vertical line at x: [lo, hi] (lo >
/// hi when the line misses it), from the crossings of its edges and its vertices on the line.
inline std::pair<double, double> hull_slice(const std::vector<point>& hull, double x) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const point& p = hull[i];
    const point& q = hull[(i + 1) % hull.size()];
    if (p.x() == x) { lo = std::min(lo, p.y()); hi = std::max(hi, p.y()); }
    if ((p.x() - x) * (q.x() - x) < 0) {
      const double y = p.y() + (q.y() - p.y()) * (x - p.x()) / (q.x() - p.x());
      lo = std::min(lo, y); hi = std::max(hi, y);
    }
  }
  return {lo, hi};
}
}  // namespace detail

/// The minimiser of Eq. 3.3 over the plane, derivative-free (so it also handles m = 1, where U is not
/// smooth at the actuators). U(p) = Σ max(d_i, floor)^m / a_i is convex for m >= 1, so its minimum lies in
/// the convex hull of the actuators, and φ(x) = min_y U(x, y) over the hull's slice at x is convex as well:
/// a golden-section search over x of a golden-section search over y finds it, every step provably keeping
/// a minimiser. Accuracy: a search by values resolves U only to its rounding error, so where U is flat
/// (m close to 1, weighted Fermat points) the minimiser is found to about √ε of the hull's size.
/// Decision (a zooming grid search was used before): the grid kept a box of two cells around its best
/// point, assuming the minimiser of a convex function is that close to it; on thin convex sublevel sets
/// (m = 1.009, amplitudes 10⁻³..1) it lost the minimiser by 6·10⁻⁷ r_c, which RapidCheck found
/// (tests/test_potential_field.cpp keeps that case). The search ignores r_a: with every actuator heard on
/// the hull (Assumption 6) this is the minimum the UGV reaches; otherwise the point returned may be
/// unheard, and `minimum_within_range_of_all` then reports it out of range.
inline point locate_minimum(const signal_model& s, std::span<const actuator> active) {
  if (active.empty()) throw std::invalid_argument("locate_minimum: no actuator");
  if (active.size() == 1) return active[0].position;
  signal_model heard = s;
  heard.range = std::numeric_limits<double>::infinity();
  point lo = active[0].position, hi = lo;
  for (const auto& a : active) { lo = lo.cwiseMin(a.position); hi = hi.cwiseMax(a.position); }
  const double tol = 1e-12 * std::max(1.0, (hi - lo).maxCoeff());
  const std::vector<point> hull = detail::convex_hull(active);
  auto best_y = [&](double x) {
    auto [ylo, yhi] = detail::hull_slice(hull, x);
    // x lies in [lo.x, hi.x]: strictly inside, some hull edge crosses the line; at an end, a vertex is on it
    if (ylo > yhi) throw std::logic_error("locate_minimum: the hull has no slice at x inside its x-range");
    return detail::golden_section_min([&](double y) { return artificial_potential(heard, active, point(x, y)); }, ylo, yhi, tol);
  };
  const double x = detail::golden_section_min(
      [&](double xx) { return artificial_potential(heard, active, point(xx, best_y(xx))); }, lo.x(), hi.x(), tol);
  return point(x, best_y(x));
}

/// Lemma 4.1's conclusion for this triplet and these amplitudes: the minimum of Eq. 3.3 is within r_c
/// of every actuator. Lemma 4.1 proves it for equal amplitudes when |AB|, |BC| <= r_c; for unequal
/// amplitudes the seed's claim (end of §4.1.2) is false in general (proofs/lemma_4_1.md), so controllers
/// that adjust amplitudes must check it.
/// `tolerance` (relative to r_c) absorbs the minimiser's accuracy; configurations exactly on the boundary
/// (e.g. A, B, C collinear at spacing r_c) count as inside.
inline bool minimum_within_range_of_all(const signal_model& s, std::span<const actuator> active, double rc,
                                        double tolerance = 1e-6) {
  const point m = locate_minimum(s, active);
  for (const auto& a : active)
    if (distance(m, a.position) > rc * (1 + tolerance)) return false;
  return true;
}

/// The range [lo, hi] of factors s such that multiplying actuator `which`'s amplitude by s (the others
/// fixed) keeps the minimum of Eq. 3.3 within r_c of every actuator. Found by bisection outwards from
/// s = 1 on each side, so it is the connected interval around 1 (to relative precision 1e-6), searched up
/// to factors of 1e-3 and 1e3. Throws std::invalid_argument when the configuration fails already at s = 1.
/// A controller that adjusts amplitudes clamps them to this range (see proofs/lemma_4_1.md).
inline std::pair<double, double> admissible_amplitude_range(const signal_model& s, std::vector<actuator> active, std::size_t which,
                                                            double rc) {
  if (which >= active.size()) throw std::invalid_argument("admissible_amplitude_range: no actuator " + std::to_string(which));
  const double a0 = active[which].amplitude;
  auto ok = [&](double factor) {
    active[which].amplitude = a0 * factor;
    return minimum_within_range_of_all(s, active, rc);
  };
  if (!ok(1.0)) throw std::invalid_argument("admissible_amplitude_range: the minimum is out of range already at the given amplitudes");
  auto edge = [&](double limit) {  // the last admissible factor between 1 and limit, by bisection in log scale
    if (ok(limit)) return limit;
    double good = 0, bad = std::log(limit);
    while (std::abs(bad - good) > 1e-6) {
      const double mid = (good + bad) / 2;
      (ok(std::exp(mid)) ? good : bad) = mid;
    }
    return std::exp(good);
  };
  return {edge(1e-3), edge(1e3)};
}

/// Amplitudes as close to the wanted ones (each actuator's `amplitude`) as keeps the minimum of Eq. 3.3
/// within r_c of every actuator: starting from equal amplitudes (Lemma 4.1), each actuator in turn gets
/// its wanted factor clamped to its admissible range given the ones already set. Needs only the
/// actuators' mutual distances (in a deployment: ranging), not absolute coordinates. Throws
/// std::invalid_argument when even equal amplitudes put the minimum out of range.
inline std::vector<actuator> clamp_amplitudes(const signal_model& s, std::vector<actuator> active, double rc) {
  std::vector<double> want;
  for (auto& a : active) {
    if (!(a.amplitude > 0) || !std::isfinite(a.amplitude)) throw std::invalid_argument("clamp_amplitudes: amplitudes must be finite and > 0");
    want.push_back(a.amplitude);
    a.amplitude = 1.0;
  }
  for (std::size_t i = 0; i < active.size(); ++i) {
    const auto [lo, hi] = admissible_amplitude_range(s, active, i, rc);
    active[i].amplitude = std::clamp(want[i], lo, hi);
  }
  return active;
}

}  // namespace wsan
