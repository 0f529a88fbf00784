// wsan/core/obstacles.hpp — convex obstacles in the field (the seed's Ch. 8 setting, "navigation with
// obstacles"): the UGV cannot enter them, no node is deployed inside them, and radio passes through them
// (decision: the seed's network model is a unit-disk graph; an obstacle only removes nodes, which shapes
// the levels around it). With obstacles the straight line is no longer the reference path: the exact
// shortest path of a point UGV is computed here from the visibility graph, and OMPL's planner
// (baselines/ompl_path.hpp) is checked against it.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "wsan/core/geometry.hpp"

namespace wsan {

/// A convex polygon, vertices counter-clockwise (normalised by make_convex_obstacle).
using convex_polygon = std::vector<point>;

namespace detail {
inline double cross(const point& o, const point& a, const point& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
}  // namespace detail

/// Checks that `v` is a strictly convex polygon with >= 3 finite vertices (either orientation) and returns
/// it counter-clockwise; throws std::invalid_argument naming what is wrong otherwise.
inline convex_polygon make_convex_obstacle(convex_polygon v) {
  if (v.size() < 3) throw std::invalid_argument("an obstacle needs at least 3 vertices, got " + std::to_string(v.size()));
  for (const auto& p : v)
    if (!is_finite(p)) throw std::invalid_argument("an obstacle vertex is not finite");
  double area2 = 0;
  for (std::size_t i = 0; i < v.size(); ++i) area2 += detail::cross(point(0, 0), v[i], v[(i + 1) % v.size()]);
  if (!(std::abs(area2) > 0)) throw std::invalid_argument("an obstacle has zero area");
  if (area2 < 0) std::reverse(v.begin(), v.end());
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!(detail::cross(v[i], v[(i + 1) % v.size()], v[(i + 2) % v.size()]) > 0))
      throw std::invalid_argument("an obstacle is not strictly convex (vertex " + std::to_string((i + 1) % v.size()) + " is not a left turn)");
  return v;
}

/// Whether p lies strictly inside the convex polygon, by more than `margin`.
inline bool strictly_inside(const convex_polygon& poly, const point& p, double margin = 0) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const point& a = poly[i];
    const point& b = poly[(i + 1) % poly.size()];
    if (!(detail::cross(a, b, p) / distance(a, b) > margin)) return false;
  }
  return true;
}

/// Whether the segment [a, b] passes through the polygon's interior (touching an edge or a vertex is
/// allowed: the visibility graph runs along them). Cyrus–Beck clipping against the closed half-planes,
/// then the clipped piece's midpoint must be strictly inside. O(vertices).
inline bool segment_enters(const convex_polygon& poly, const point& a, const point& b, double eps = 1e-9) {
  double t0 = 0, t1 = 1;
  const point d = b - a;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const point& p = poly[i];
    const point& q = poly[(i + 1) % poly.size()];
    const point n(-(q.y() - p.y()), q.x() - p.x());  // inward normal of a counter-clockwise edge
    const double num = n.dot(a - p), den = n.dot(d);
    if (std::abs(den) < 1e-15) {
      if (num < 0) return false;  // parallel and outside this edge
      continue;
    }
    const double t = -num / den;
    if (den > 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  if (t1 - t0 < 1e-12) return false;
  return strictly_inside(poly, a + 0.5 * (t0 + t1) * d, eps);
}

/// The mean of the vertices: a point of the interior of a strictly convex polygon.
inline point vertex_centroid(const convex_polygon& p) {
  point c(0, 0);
  for (const auto& v : p) c += v;
  return c / double(p.size());
}

/// Whether two convex polygons share interior points (an edge of one enters the other, or one contains
/// the other). Containment is tested with an interior point of each, not a vertex: a vertex can lie on the
/// other's boundary, so identical and nested polygons that share edges used to pass as "touching" (issue #20).
inline bool overlap(const convex_polygon& a, const convex_polygon& b) {
  if (strictly_inside(a, vertex_centroid(b)) || strictly_inside(b, vertex_centroid(a))) return true;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (segment_enters(b, a[i], a[(i + 1) % a.size()])) return true;
  return false;
}

/// The number of segments of the polyline `path` that enter some obstacle.
inline std::size_t collisions(std::span<const convex_polygon> obstacles, std::span<const point> path) {
  std::size_t n = 0;
  for (std::size_t i = 1; i < path.size(); ++i)
    for (const auto& o : obstacles)
      if (segment_enters(o, path[i - 1], path[i])) { ++n; break; }
  return n;
}

/// Whether p is inside some obstacle (strictly).
inline bool inside_any(std::span<const convex_polygon> obstacles, const point& p) {
  for (const auto& o : obstacles)
    if (strictly_inside(o, p)) return true;
  return false;
}

struct shortest_path_result {
  bool found = false;
  double length = std::numeric_limits<double>::infinity();
  std::vector<point> path;
};

/// The exact shortest path of a point from `a` to `b` among disjoint convex obstacles: Dijkstra over the
/// visibility graph of {a, b, every obstacle vertex} (a shortest path bends only at obstacle vertices).
/// Not found when a or b is inside an obstacle. O(V² · E_obstacles + V² log V), V = vertices + 2.
inline shortest_path_result visibility_shortest_path(std::span<const convex_polygon> obstacles, const point& a, const point& b) {
  shortest_path_result r;
  if (inside_any(obstacles, a) || inside_any(obstacles, b)) return r;
  std::vector<point> v{a, b};
  for (const auto& o : obstacles) v.insert(v.end(), o.begin(), o.end());
  const std::size_t n = v.size();
  auto visible = [&](std::size_t i, std::size_t j) {
    for (const auto& o : obstacles)
      if (segment_enters(o, v[i], v[j])) return false;
    return true;
  };
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> prev(n, n);
  std::vector<char> done(n, 0);
  using item = std::pair<double, std::size_t>;
  std::priority_queue<item, std::vector<item>, std::greater<>> q;
  dist[0] = 0;
  q.push({0, 0});
  while (!q.empty()) {
    const auto [d, i] = q.top();
    q.pop();
    if (done[i]) continue;
    done[i] = 1;
    if (i == 1) break;
    for (std::size_t j = 0; j < n; ++j) {
      if (done[j] || j == i) continue;
      const double nd = d + distance(v[i], v[j]);
      if (nd < dist[j] && visible(i, j)) { dist[j] = nd; prev[j] = i; q.push({nd, j}); }
    }
  }
  if (!done[1]) return r;
  r.found = true;
  r.length = dist[1];
  for (std::size_t i = 1; i != n; i = prev[i]) {
    r.path.push_back(v[i]);
    if (i == 0) break;
  }
  std::reverse(r.path.begin(), r.path.end());
  return r;
}

}  // namespace wsan
