// wsan/core/geometry.hpp — 2-D geometry on Eigen (the world's coordinates; node programs never see these).
#pragma once

#include <Eigen/Core>  // Eigen::Vector2d
#include <cmath>       // std::isfinite

namespace wsan {

/// A point or vector in the plane, in the scenario's length unit.
using point = Eigen::Vector2d;

/// Euclidean distance.
inline double distance(const point& a, const point& b) { return (a - b).norm(); }

/// Squared Euclidean distance (cheaper; used for radius tests).
inline double distance_squared(const point& a, const point& b) { return (a - b).squaredNorm(); }

/// True when both coordinates are finite.
inline bool is_finite(const point& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

/// Axis-aligned rectangle [x0, x1] × [y0, y1].
struct rectangle {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  double area() const { return width() * height(); }
  bool contains(const point& p) const { return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1; }
};

}  // namespace wsan
