// wsan/navigation/listener_ring.hpp — the UGV's ring of listeners and the direction rule (dissertation §3, Fig. 3.1,
// Eq. 3.4), with the reading models of the simulator and of the Cricket testbed (§6).
//   Listener 0 sits at the UGV's centre; listeners 1..k are equally spaced on a circle of radius ρ, at
//   angles θ_j = heading + 2π(j − 1)/k. Each listener evaluates the artificial potential of Eq. 3.3 from
//   its own readings; the UGV moves towards the listener with the least potential (Eq. 3.4), and is at a
//   local minimum when the centre listener is the least, within a relative tolerance.
// Decisions, each tested:
// - Readings are distances (the Cricket measures ranges by RF/ultrasound time difference, §6.1, and the
//   seed's simulator inverts signal strengths into the same Eq. 3.3 terms).
// - The local-minimum test is relative: U_0 <= (1 + tolerance) · min_j U_j. A relative test does not
//   depend on the length unit or the exponent m.
// - A missed reading (a listener that hears nothing from an actuator) makes that listener's potential
//   unknown: it is excluded from the choice (its potential is +infinity). If the centre listener misses a
//   reading, or no ring listener has a complete set of readings, no local minimum is declared at this step.
// - Ties between ring listeners go to the lowest index (deterministic).
#pragma once

#include <cmath>      // std::cos, std::sin, std::isfinite
#include <limits>     // std::numeric_limits
#include <span>       // std::span
#include <stdexcept>  // std::invalid_argument
#include <string>     // std::to_string
#include <vector>     // std::vector

#include "wsan/core/geometry.hpp"
#include "wsan/navigation/potential_field.hpp"
#include "wsan/core/random.hpp"

namespace wsan {

/// Geometry of the ring (Fig. 3.1).
struct listener_ring {
  unsigned count = 8;     ///< k ring listeners (>= 3), plus the centre listener 0
  double radius = 1.0;    ///< ρ > 0
  double tolerance = 0.0; ///< local minimum when U_0 <= (1 + tolerance) · min_j U_j

  void validate() const {
    if (count < 3) throw std::invalid_argument("listener ring: need at least 3 ring listeners, got " + std::to_string(count));
    if (!(radius > 0) || !std::isfinite(radius)) throw std::invalid_argument("listener ring: radius must be finite and > 0");
    if (!(tolerance >= 0) || !std::isfinite(tolerance)) throw std::invalid_argument("listener ring: tolerance must be finite and >= 0");
  }
  /// Angle of ring listener j (1..k) for a UGV with the given heading.
  double angle(unsigned j, double heading = 0) const { return heading + 6.283185307179586476925 * double(j - 1) / double(count); }
  /// Position of listener j (0 = centre) for a UGV at `centre` with `heading`.
  point position(unsigned j, const point& centre, double heading = 0) const {
    if (j == 0) return centre;
    const double a = angle(j, heading);
    return centre + radius * point(std::cos(a), std::sin(a));
  }
};

/// How listeners read distances to actuators.
struct reading_model {
  double noise_sigma = 0;  ///< Gaussian ranging noise (the Cricket: 1–3 cm); 0 = exact
  double miss_probability = 0;  ///< a listener misses an actuator's reading with this probability

  void validate() const {
    if (!(noise_sigma >= 0) || !std::isfinite(noise_sigma)) throw std::invalid_argument("reading model: noise sigma must be finite and >= 0");
    if (!(miss_probability >= 0 && miss_probability < 1)) throw std::invalid_argument("reading model: miss probability must be in [0, 1)");
  }
  /// One reading of true distance d: nullopt-like NaN when missed; noisy readings are clamped at 0.
  double read(double d, rng& r) const {
    if (miss_probability > 0 && r.bernoulli(miss_probability)) return std::numeric_limits<double>::quiet_NaN();
    if (noise_sigma == 0) return d;
    const double x = r.normal(d, noise_sigma);
    return x < 0 ? 0 : x;
  }
};

/// What the ring decided at one step.
struct ring_decision {
  std::vector<double> potential;  ///< U_j for j = 0..k (+infinity where a reading is missing or an actuator unheard)
  unsigned best = 0;              ///< the ring listener (1..k) with the least potential; 0 if none is known
  bool local_minimum = false;     ///< the centre listener is the least, within the tolerance
  double direction = 0;           ///< θ of Eq. 3.4 (radians), meaningful when best != 0
};

/// Reads every listener, evaluates Eq. 3.3 at each, and applies Eq. 3.4. `r` is used only by noisy or
/// lossy reading models.
inline ring_decision read_ring(const listener_ring& ring, const signal_model& sig, const reading_model& rm,
                               std::span<const actuator> active, const point& centre, double heading, rng& r) {
  ring_decision out;
  out.potential.assign(ring.count + 1, 0.0);
  for (unsigned j = 0; j <= ring.count; ++j) {
    const point at = ring.position(j, centre, heading);
    double u = 0;
    for (const auto& a : active) {
      const double d = rm.read(distance(at, a.position), r);
      u += std::isnan(d) ? std::numeric_limits<double>::infinity() : potential_term(sig, a.amplitude, d);
    }
    out.potential[j] = u;
  }
  double least = std::numeric_limits<double>::infinity();
  for (unsigned j = 1; j <= ring.count; ++j)
    if (out.potential[j] < least) { least = out.potential[j]; out.best = j; }
  if (out.best) out.direction = ring.angle(out.best, heading);
  const double u0 = out.potential[0];
  out.local_minimum = std::isfinite(u0) && out.best != 0 && u0 <= (1 + ring.tolerance) * least;
  return out;
}

}  // namespace wsan
