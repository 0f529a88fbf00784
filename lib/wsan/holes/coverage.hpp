// wsan/holes/coverage.hpp — ground truth for coverage holes (dissertation §4.3): from positions (the world only,
// never node programs), the uncovered area and its connected components, by grid sampling
// (field_notes §2.4). Used to judge hole detection and patching.
//
// - A sample (cell centre) is covered when an alive node lies within r_s. Cells of side h form a grid over
//   the nodes' bounding box grown by r_s + 2h, so its border is uncovered; the grid is aligned to multiples
//   of h, so that two networks sample the same points where their grids overlap.
// - Uncovered cells are joined 4-connectedly into components. Which of them are **holes**:
//   `enclosed_by = union_of_disks`: every bounded uncovered component of the plane.
//   `enclosed_by = network` (default): the uncovered components inside the network's outer boundary, i.e.
//   not reachable from far away without crossing the drawn Rips complex (its triangles and edges, with
//   the nodes' positions). The seed: "only the area inside the boundary is considered as the coverage
//   hole". The difference: disks of nodes farther apart than r_c (but closer than 2 r_s) can close an
//   uncovered pocket at the network's rim that no communication cycle surrounds; coordinate-free
//   detection cannot see it, and it is not a hole of the network.
// - Error: a cell is misjudged only if a disk boundary crosses it, so the area error is at most the total
//   disk perimeter inside the region times h·√2/2; holes narrower than about h can be missed or merged.
//   The default h = r_s/20 (tested against π r_s² for one disk).
#pragma once

#include <algorithm>  // std::max, std::min
#include <cmath>      // std::floor, std::ceil
#include <cstdint>    // std::uint32_t
#include <sstream>
#include <stdexcept>  // std::invalid_argument
#include <vector>     // std::vector

#include "wsan/core/world.hpp"

namespace wsan {

struct uncovered_component {
  double area = 0;
  std::size_t cells = 0;
  point sample{0, 0};  ///< the centre of one of its cells
};

struct coverage_truth {
  double step = 0;
  double hole_area = 0;                    ///< total area of the holes
  std::vector<uncovered_component> holes;  ///< bounded uncovered components
  double x0 = 0, y0 = 0;
  std::size_t nx = 0, ny = 0;
  std::vector<std::int32_t> label;         ///< per cell: -2 covered, -1 outside, k >= 0 hole k
  /// The hole containing p (-1: none, covered or outside).
  int hole_at(point p) const {
    const double fx = std::floor((p.x() - x0) / step), fy = std::floor((p.y() - y0) / step);
    if (!(fx >= 0 && fy >= 0 && fx < double(nx) && fy < double(ny))) return -1;
    const std::int32_t l = label[std::size_t(fy) * nx + std::size_t(fx)];
    return l >= 0 ? l : -1;
  }
};

enum class enclosure { network, union_of_disks };

/// The holes of the union of sensing disks of the alive nodes. `step` <= 0: r_s / 20.
inline coverage_truth coverage_ground_truth(const world& w, double step = 0, enclosure enclosed_by = enclosure::network,
                                            std::size_t max_cells = 50'000'000) {
  if (!w.has_positions() || w.num_nodes() == 0) throw std::invalid_argument("coverage: the world needs node positions");
  if (!(w.rs > 0)) throw std::invalid_argument("coverage: the sensing radius r_s must be > 0");
  coverage_truth t;
  if (!std::isfinite(step) || step < 0) throw std::invalid_argument("coverage: the grid step must be finite and >= 0 (0: r_s / 20)");
  if (!std::isfinite(w.rs)) throw std::invalid_argument("coverage: the sensing radius r_s must be finite");
  t.step = step > 0 ? step : w.rs / 20;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (node_id v = 0; v < w.num_nodes(); ++v) {
    if (w.is_dead(v)) continue;
    x0 = std::min(x0, w.positions[v].x()), y0 = std::min(y0, w.positions[v].y());
    x1 = std::max(x1, w.positions[v].x()), y1 = std::max(y1, w.positions[v].y());
  }
  if (x0 > x1) return t;  // no alive node
  const double pad = w.rs + 2 * t.step;
  // Aligned to the lattice of multiples of h, so that runs on growing networks sample the same points.
  t.x0 = std::floor((x0 - pad) / t.step) * t.step, t.y0 = std::floor((y0 - pad) / t.step) * t.step;
  // The cell counts are checked as doubles, before any conversion (a double beyond size_t's range
  // converts to an undefined value; issue #20 reached 9.8·10¹⁹ cells with --step 1e-18).
  const double nxd = std::ceil((x1 + pad - t.x0) / t.step), nyd = std::ceil((y1 + pad - t.y0) / t.step);
  if (!std::isfinite(nxd) || !std::isfinite(nyd) || !(nxd >= 1) || !(nyd >= 1) || nxd * nyd > double(max_cells)) {
    std::ostringstream m;
    m << "coverage: a grid of " << nxd << " x " << nyd << " cells (step " << t.step << ") exceeds the limit of " << max_cells << " cells; use a larger step";
    throw std::invalid_argument(m.str());
  }
  t.nx = std::size_t(nxd), t.ny = std::size_t(nyd);
  // Mark covered cells disk by disk (only the cells in each disk's bounding box).
  t.label.assign(t.nx * t.ny, -1);
  const double r2 = w.rs * w.rs;
  for (node_id v = 0; v < w.num_nodes(); ++v) {
    if (w.is_dead(v)) continue;
    const point& c = w.positions[v];
    const std::size_t i0 = std::size_t(std::max(0.0, std::floor((c.x() - w.rs - t.x0) / t.step)));
    const std::size_t i1 = std::min(t.nx - 1, std::size_t(std::floor((c.x() + w.rs - t.x0) / t.step)));
    const std::size_t j0 = std::size_t(std::max(0.0, std::floor((c.y() - w.rs - t.y0) / t.step)));
    const std::size_t j1 = std::min(t.ny - 1, std::size_t(std::floor((c.y() + w.rs - t.y0) / t.step)));
    for (std::size_t j = j0; j <= j1; ++j) {
      const double cy = t.y0 + (double(j) + 0.5) * t.step - c.y();
      for (std::size_t i = i0; i <= i1; ++i) {
        const double cx = t.x0 + (double(i) + 0.5) * t.step - c.x();
        if (cx * cx + cy * cy <= r2) t.label[j * t.nx + i] = -2;
      }
    }
  }
  // The drawn Rips complex: cells inside a triangle or touched by an edge block the outside's flood.
  std::vector<char> wall;
  if (enclosed_by == enclosure::network) {
    wall.assign(t.label.size(), 0);
    auto cell_of = [&](point p) {
      const std::size_t i = std::min(t.nx - 1, std::size_t(std::max(0.0, std::floor((p.x() - t.x0) / t.step))));
      const std::size_t j = std::min(t.ny - 1, std::size_t(std::max(0.0, std::floor((p.y() - t.y0) / t.step))));
      return j * t.nx + i;
    };
    auto mark = [&](std::size_t k) {  // the cell and its 4-neighbours: a rasterised edge must not leak
      wall[k] = 1;
      if (k % t.nx > 0) wall[k - 1] = 1;
      if (k % t.nx + 1 < t.nx) wall[k + 1] = 1;
      if (k >= t.nx) wall[k - t.nx] = 1;
      if (k + t.nx < wall.size()) wall[k + t.nx] = 1;
    };
    const graph& g = w.comm;
    for (node_id u = 0; u < g.num_nodes(); ++u) {
      if (w.is_dead(u)) continue;
      for (node_id v : g.neighbours(u)) {
        if (v <= u || w.is_dead(v)) continue;
        const point a = w.positions[u], b = w.positions[v];
        const std::size_t steps = std::size_t(std::ceil(distance(a, b) / (0.5 * t.step))) + 1;
        for (std::size_t k = 0; k <= steps; ++k) mark(cell_of(a + (b - a) * (double(k) / double(steps))));
        for (node_id x : g.neighbours(v)) {  // triangles u < v < x
          if (x <= v || w.is_dead(x) || !g.adjacent(u, x)) continue;
          const point c = w.positions[x];
          const double bx0 = std::min({a.x(), b.x(), c.x()}), bx1 = std::max({a.x(), b.x(), c.x()});
          const double by0 = std::min({a.y(), b.y(), c.y()}), by1 = std::max({a.y(), b.y(), c.y()});
          const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
          if (det == 0) continue;
          const std::size_t k0 = cell_of(point(bx0, by0)), k1 = cell_of(point(bx1, by1));
          for (std::size_t j = k0 / t.nx; j <= k1 / t.nx; ++j)
            for (std::size_t i = k0 % t.nx; i <= k1 % t.nx; ++i) {
              const point p(t.x0 + (double(i) + 0.5) * t.step, t.y0 + (double(j) + 0.5) * t.step);
              const double l1 = ((b.x() - p.x()) * (c.y() - p.y()) - (c.x() - p.x()) * (b.y() - p.y())) / det;
              const double l2 = ((c.x() - p.x()) * (a.y() - p.y()) - (a.x() - p.x()) * (c.y() - p.y())) / det;
              if (l1 >= 0 && l2 >= 0 && l1 + l2 <= 1) wall[j * t.nx + i] = 1;
            }
        }
      }
    }
  }
  // Flood the outside from the border, then label the holes.
  std::vector<std::size_t> stack;
  std::vector<std::size_t> visited;
  auto flood = [&](std::size_t start, std::int32_t id, uncovered_component* comp) {
    stack.assign(1, start);
    visited.clear();
    t.label[start] = id;
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      if (comp) ++comp->cells, visited.push_back(k);
      const std::size_t i = k % t.nx, j = k / t.nx;
      const std::size_t nb[4] = {i > 0 ? k - 1 : k, i + 1 < t.nx ? k + 1 : k, j > 0 ? k - t.nx : k, j + 1 < t.ny ? k + t.nx : k};
      for (std::size_t m : nb)
        if (t.label[m] == -1 && m != k) { t.label[m] = id; stack.push_back(m); }
    }
  };
  // Off the drawn complex, the outside reaches every cell it can without crossing a wall.
  std::vector<char> reached;
  if (!wall.empty()) {
    reached.assign(t.label.size(), 0);
    stack.assign(1, 0);
    reached[0] = 1;
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      const std::size_t i = k % t.nx, j = k / t.nx;
      const std::size_t nb[4] = {i > 0 ? k - 1 : k, i + 1 < t.nx ? k + 1 : k, j > 0 ? k - t.nx : k, j + 1 < t.ny ? k + t.nx : k};
      for (std::size_t m : nb)
        if (!wall[m] && !reached[m]) reached[m] = 1, stack.push_back(m);
    }
  }
  // Unvisited uncovered cells are -1 until flooded; the outside becomes -3 first. A bounded component
  // that the outside reaches off the drawn complex is not a hole of the network (-3 as well).
  flood(0, -3, nullptr);
  for (std::size_t k = 0; k < t.label.size(); ++k)
    if (t.label[k] == -1) {
      uncovered_component c;
      c.sample = point(t.x0 + (double(k % t.nx) + 0.5) * t.step, t.y0 + (double(k / t.nx) + 0.5) * t.step);
      const std::int32_t id = std::int32_t(t.holes.size());
      flood(k, id, &c);
      bool outside = false;
      if (!reached.empty())
        for (std::size_t m : visited) outside = outside || reached[m];
      if (outside) {
        for (std::size_t m : visited) t.label[m] = -3;
        continue;
      }
      c.area = double(c.cells) * t.step * t.step;
      t.hole_area += c.area;
      t.holes.push_back(c);
    }
  for (auto& l : t.label)
    if (l == -3) l = -1;
  return t;
}

/// Whether p lies inside the polygon (even-odd rule).
inline bool inside_polygon(std::span<const point> poly, point p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const point& a = poly[i];
    const point& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) in = !in;
  }
  return in;
}

}  // namespace wsan
