// wsan/core/deployment.hpp — seeded node deployments in a W×H field: uniform random, square grid,
// triangular lattice (the "equilateral triangle" network of Ch. 7, Fig. 7.1), connected random growth.
#pragma once

#include <algorithm>  // std::sort
#include <cmath>      // std::sqrt, std::cos, std::sin
#include <cstdint>    // std::uint64_t
#include <stdexcept>  // std::invalid_argument
#include <string>     // std::string
#include <utility>    // std::swap
#include <span>       // std::span
#include <vector>     // std::vector

#include "wsan/core/geometry.hpp"
#include "wsan/core/obstacles.hpp"
#include "wsan/core/random.hpp"
#include "wsan/core/topology.hpp"

namespace wsan {

/// uniform: i.i.d. uniform in the field; grid; triangular (the equilateral-triangle network of Ch. 7);
/// grown: each node uniform within the growth step of an earlier one (connected by construction, clumped).
enum class layout { uniform, grid, triangular, grown };

inline const char* to_string(layout l) {
  switch (l) {
    case layout::uniform: return "uniform";
    case layout::grid: return "grid";
    case layout::triangular: return "triangular";
    case layout::grown: return "grown";
  }
  return "?";
}

inline layout parse_layout(const std::string& s) {
  if (s == "uniform") return layout::uniform;
  if (s == "grid") return layout::grid;
  if (s == "triangular") return layout::triangular;
  if (s == "grown") return layout::grown;
  throw std::invalid_argument("unknown layout \"" + s + "\" (expected uniform, grid, triangular or grown)");
}

namespace detail {
inline void check_field(double w, double h) {
  if (!(w > 0) || !(h > 0) || !std::isfinite(w) || !std::isfinite(h))
    throw std::invalid_argument("field width and height must be finite and > 0");
}
}  // namespace detail

/// n points uniform in [0,W)×[0,H), numbered in spatial order (see spatial_order) when `spatial_ids`.
/// Decision: ids are renumbered spatially by default because the seed gives ids no geometric meaning and
/// spatial numbering makes every graph sweep cache-friendly; pass false for ids in generation order.
inline std::vector<point> deploy_uniform(std::size_t n, double w, double h, std::uint64_t seed, bool spatial_ids = true,
                                         double cell_hint = 0) {
  detail::check_field(w, h);
  rng r(seed);
  std::vector<point> pts(n);
  for (auto& p : pts) {
    const double x = r.uniform(0, w);
    p = point(x, r.uniform(0, h));
  }
  if (!spatial_ids || n == 0) return pts;
  const double cell = cell_hint > 0 ? cell_hint : std::sqrt(w * h / double(n)) * 2;
  const auto perm = spatial_order(pts, cell);
  std::vector<point> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = pts[perm[i]];
  return out;
}

/// A square grid with spacing `s` covering [0,W]×[0,H] (points at multiples of s, offset s/2).
inline std::vector<point> deploy_grid(double w, double h, double s) {
  detail::check_field(w, h);
  if (!(s > 0)) throw std::invalid_argument("grid spacing must be > 0");
  std::vector<point> pts;  // coordinates by multiplication, not accumulation, to keep spacings exact
  for (std::size_t r = 0; s / 2 + double(r) * s <= h; ++r)
    for (std::size_t c = 0; s / 2 + double(c) * s <= w; ++c) pts.emplace_back(s / 2 + double(c) * s, s / 2 + double(r) * s);
  return pts;
}

/// A triangular lattice of side `s` (every bounded face an equilateral triangle of side s; Ch. 7):
/// rows s·√3/2 apart, odd rows shifted by s/2.
inline std::vector<point> deploy_triangular(double w, double h, double s) {
  detail::check_field(w, h);
  if (!(s > 0)) throw std::invalid_argument("lattice side must be > 0");
  std::vector<point> pts;
  const double dy = s * std::sqrt(3.0) / 2;
  for (std::size_t r = 0; s / 2 + double(r) * dy <= h; ++r) {
    const double y = s / 2 + double(r) * dy, x0 = (r % 2 ? s : s / 2);
    for (std::size_t c = 0; x0 + double(c) * s <= w; ++c) pts.emplace_back(x0 + double(c) * s, y);
  }
  return pts;
}

/// Grid or lattice spacing that yields about n nodes in W×H.
inline double spacing_for(layout l, std::size_t n, double w, double h) {
  if (n == 0) throw std::invalid_argument("need at least one node");
  const double a = w * h / double(n);
  return l == layout::triangular ? std::sqrt(2 * a / std::sqrt(3.0)) : std::sqrt(a);
}

/// A point uniform in [x0,x1)×[y0,y1). The y coordinate is drawn first: the two draws were once passed as
/// unsequenced arguments, GCC evaluated them right to left, and that order is kept for every compiler so
/// that seeds give the networks they always gave.
inline point uniform_point(rng& r, double x0, double x1, double y0, double y1) {
  const double y = r.uniform(y0, y1);
  return point(r.uniform(x0, x1), y);
}

/// n points, each new one uniform within distance `step` (<= rc) of a uniformly chosen earlier one and
/// kept inside [0,W)×[0,H): the unit-disk graph with radius rc >= step is connected by construction.
inline std::vector<point> deploy_connected(std::size_t n, double w, double h, double step, std::uint64_t seed) {
  detail::check_field(w, h);
  if (!(step > 0)) throw std::invalid_argument("growth step must be > 0");
  rng r(seed);
  std::vector<point> pts;
  if (n == 0) return pts;
  pts.push_back(uniform_point(r, 0, w, 0, h));
  while (pts.size() < n) {
    const point& base = pts[r.below(pts.size())];
    const double ang = r.uniform(0, 2 * 3.14159265358979323846), rad = step * std::sqrt(r.uniform01());
    point p = base + rad * point(std::cos(ang), std::sin(ang));
    if (p.x() < 0 || p.x() >= w || p.y() < 0 || p.y() >= h) continue;
    pts.push_back(p);
  }
  return pts;
}

/// A uniform deployment conditioned on a connected unit-disk graph (radius rc), by rejection: attempt k
/// uses seed rng::derive(seed, k). Decision: rejection rather than growth, because the seed's random
/// networks are uniform deployments and conditioning keeps that distribution (growth clumps the nodes).
/// Throws std::runtime_error naming the parameters when no attempt out of `max_attempts` is connected.
/// `attempts` (optional) receives the number of deployments drawn. Points inside `obstacles` are removed
/// before the connectivity check (so the result can have fewer than n points).
inline std::vector<point> deploy_uniform_connected(std::size_t n, double w, double h, double rc, std::uint64_t seed,
                                                   std::size_t max_attempts = 1000, std::size_t* attempts = nullptr,
                                                   std::span<const convex_polygon> obstacles = {}) {
  if (!(rc > 0) || !std::isfinite(rc)) throw std::invalid_argument("rc must be finite and > 0");
  if (max_attempts == 0) throw std::invalid_argument("max_attempts must be >= 1");
  std::vector<std::uint32_t> comp;
  for (std::size_t k = 0; k < max_attempts; ++k) {
    auto pts = deploy_uniform(n, w, h, rng::derive(seed, k));
    std::erase_if(pts, [&](const point& p) { return inside_any(obstacles, p); });
    if (pts.size() <= 1 || connected_components(unit_disk_graph(pts, rc), comp) == 1) {
      if (attempts) *attempts = k + 1;
      return pts;
    }
  }
  throw std::runtime_error("no connected uniform deployment of " + std::to_string(n) + " nodes in " + std::to_string(w) + "x" +
                           std::to_string(h) + " with rc=" + std::to_string(rc) + " in " + std::to_string(max_attempts) +
                           " attempts: raise rc or the number of nodes (density n*pi*rc^2/area = " +
                           std::to_string(double(n) * 3.14159265358979323846 * rc * rc / (w * h)) + ")");
}

/// Carves coverage holes: removes every point closer than `radius` to one of the centres (the
/// generator behind `wsan deploy --holes` and the hole tests).
inline void carve_holes(std::vector<point>& pts, std::span<const point> centres, double radius) {
  std::erase_if(pts, [&](const point& p) {
    for (const auto& c : centres)
      if (distance(p, c) < radius) return true;
    return false;
  });
}

/// `count` random convex obstacles (Ch. 8 setting), each the convex hull of 4–7 points on an ellipse with
/// semi-axes `size` and 0.5–1 × `size`, randomly turned; centres at least 2·size + gap apart and size + gap
/// inside the field. Throws std::invalid_argument when they do not fit (after 10⁵ tries).
inline std::vector<convex_polygon> deploy_obstacles(rectangle field, std::size_t count, double size, double gap, std::uint64_t seed) {
  if (!(size > 0) || !std::isfinite(size) || !(gap >= 0)) throw std::invalid_argument("obstacles: size must be finite and > 0, gap >= 0");
  rng r(seed);
  std::vector<point> centres;
  const double m = size + gap;
  if (count > 0 && !(field.width() > 2 * m && field.height() > 2 * m))
    throw std::invalid_argument("obstacles of size " + std::to_string(size) + " do not fit in the field");
  for (std::size_t tries = 0; centres.size() < count && tries < 100000; ++tries) {
    const point c = uniform_point(r, field.x0 + m, field.x1 - m, field.y0 + m, field.y1 - m);
    bool far = true;
    for (const auto& d : centres) far = far && distance(c, d) >= 2 * size + gap;
    if (far) centres.push_back(c);
    if (tries % 1000 == 999 && centres.size() < count) centres.clear();  // a bad start can leave no room: start again
  }
  if (centres.size() < count) throw std::invalid_argument(std::to_string(count) + " obstacles of size " + std::to_string(size) + " do not fit far apart in the field");
  std::vector<convex_polygon> out;
  for (const auto& c : centres) {
    const std::size_t k = 4 + r.below(4);
    const double b = size * r.uniform(0.5, 1.0), turn = r.uniform(0, 6.283185307179586);
    std::vector<double> ang(k);
    for (std::size_t i = 0; i < k; ++i) ang[i] = (6.283185307179586 * (double(i) + r.uniform(0.1, 0.9))) / double(k);
    convex_polygon poly;
    for (double t : ang) {
      const point e(size * std::cos(t), b * std::sin(t));
      poly.push_back(c + point(e.x() * std::cos(turn) - e.y() * std::sin(turn), e.x() * std::sin(turn) + e.y() * std::cos(turn)));
    }
    out.push_back(make_convex_obstacle(std::move(poly)));
  }
  return out;
}

/// Removes every point inside an obstacle (no node is deployed inside one).
inline void clear_obstacles(std::vector<point>& pts, std::span<const convex_polygon> obstacles) {
  std::erase_if(pts, [&](const point& p) { return inside_any(obstacles, p); });
}

/// `k` distinct node ids chosen uniformly from 0..n-1 (partial Fisher–Yates), in ascending order.
inline std::vector<node_id> choose_nodes(std::size_t n, std::size_t k, std::uint64_t seed) {
  if (k > n) throw std::invalid_argument("cannot choose " + std::to_string(k) + " of " + std::to_string(n) + " nodes");
  rng r(seed);
  std::vector<node_id> ids(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<node_id>(i);
  for (std::size_t i = 0; i < k; ++i) std::swap(ids[i], ids[i + r.below(n - i)]);
  ids.resize(k);
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace wsan
