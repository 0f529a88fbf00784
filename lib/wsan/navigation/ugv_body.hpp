// wsan/navigation/ugv_body.hpp — the UGV's physical body: a point mass (Assumption 5, the seed's simulation) and a
// unicycle (heading, bounded turn rate and speed: how the Pioneer 3-DX executes a path, §6.2).
// Only the world and drivers move bodies; the UGV's program sees its listeners, never its position.
#pragma once

#include <cmath>      // std::atan2, std::cos, std::sin, std::remainder, std::abs
#include <stdexcept>  // std::invalid_argument
#include <vector>     // std::vector

#include "wsan/core/geometry.hpp"

namespace wsan {

/// Wraps an angle to (−π, π].
inline double wrap_angle(double a) {
  const double w = std::remainder(a, 6.283185307179586476925);
  return w <= -3.141592653589793238463 ? w + 6.283185307179586476925 : w;
}

/// Assumption 5: the UGV moves a step of length s in any direction, instantly.
struct point_mass {
  point position{0, 0};
  double heading = 0;        ///< kept for the listener ring's orientation; the point mass never turns it
  double travelled = 0;      ///< path length so far
  std::vector<point> trail;  ///< every position, starting with the first

  explicit point_mass(point p = {0, 0}, double h = 0) : position(p), heading(h), trail{p} {}
  void step(double direction, double length) {
    if (!(length >= 0)) throw std::invalid_argument("step length must be >= 0");
    position += length * point(std::cos(direction), std::sin(direction));
    travelled += length;
    trail.push_back(position);
  }
};

/// A unicycle: it turns on the spot at up to `turn_rate` (rad/s), then drives straight at `speed`
/// (length/s), as the Pioneer's controller executes "turn to θ, move s". Time and turning are costed.
struct unicycle {
  point position{0, 0};
  double heading = 0;
  double speed = 0.3;      ///< m/s (the Pioneer 3-DX's comfortable speed is ~0.3–0.5 m/s)
  double turn_rate = 1.0;  ///< rad/s
  double travelled = 0, turned = 0, elapsed = 0;
  std::vector<point> trail;

  unicycle(point p, double h, double v, double w) : position(p), heading(h), speed(v), turn_rate(w), trail{p} {
    if (!(speed > 0) || !(turn_rate > 0)) throw std::invalid_argument("unicycle: speed and turn rate must be > 0");
  }
  /// Turn to `direction` (shortest way), then drive `length`.
  void step(double direction, double length) {
    if (!(length >= 0)) throw std::invalid_argument("step length must be >= 0");
    const double turn = std::abs(wrap_angle(direction - heading));
    heading = wrap_angle(direction);
    turned += turn;
    elapsed += turn / turn_rate + length / speed;
    position += length * point(std::cos(heading), std::sin(heading));
    travelled += length;
    trail.push_back(position);
  }
};

}  // namespace wsan
