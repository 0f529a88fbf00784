// wsan/present/render.hpp — drawings of a network and what happened on it, as standalone SVG: nodes coloured by
// level, communication edges, targets, dead nodes, obstacles, coverage disks, hole boundary cycles,
// patch nodes, actuator triplets, local minima and UGV trajectories — the equivalents of the seed's
// Fig. 4.3, 5.5–5.7, 7.1, 7.10 and 7.11. Marks scale with the field and the node count, so the same
// code draws 10 and 10 000 nodes legibly (edges fade as the network grows).
#pragma once

#include <algorithm>  // std::max, std::min
#include <cmath>      // std::sqrt
#include <sstream>    // std::ostringstream
#include <string>     // std::string
#include <vector>     // std::vector

#include "wsan/levels/level_assignment.hpp"  // level, unreached
#include "wsan/present/plot.hpp"              // escape, px
#include "wsan/navigation/ugv_control.hpp"       // triplet
#include "wsan/core/world.hpp"

namespace wsan::render {

struct layer_options {
  std::string title;
  std::vector<level> levels;                    ///< empty: nodes are not coloured by level
  bool edges = true;
  bool coverage = false;                        ///< disks of radius r_s
  std::vector<std::vector<node_id>> holes;      ///< hole boundary cycles (node ids in cyclic order)
  std::size_t first_patch_node = ~std::size_t{0};  ///< ids >= this are drawn as patch nodes
  std::vector<std::vector<point>> trajectories;  ///< one polyline per UGV
  std::vector<point> minima;                     ///< local minima (where phases stopped)
  std::vector<triplet> triplets;                 ///< active triplets per phase (A, B, C)
};

/// Level colour: a blue (level 0) to yellow ramp over [0, max_level].
inline std::string level_colour(level l, level max_level) {
  const double t = max_level > 0 ? double(l) / double(max_level) : 0.0;
  const int r = int(30 + 220 * t), g = int(60 + 160 * t), b = int(200 - 170 * t);
  std::ostringstream o;
  o << "rgb(" << r << ',' << g << ',' << b << ')';
  return o.str();
}

/// The drawing as a complete SVG document, `width` pixels wide (height from the field's aspect). Every
/// layer is a <g> with a class (edges, coverage, obstacles, holes, nodes, targets, patch, triplets,
/// trajectory, minima, endpoints, level-scale) and nodes carry data-id/data-level, so tests and viewers can find them.
inline std::string to_svg(const world& w, const layer_options& o, int width = 800) {
  using plot::detail::px;
  const rectangle f = w.field.area() > 0 ? w.field : rectangle{0, 0, 1, 1};
  const double margin = 20, title_h = o.title.empty() ? 0 : 24;
  const double scale = (width - 2 * margin) / f.width();
  const double height = f.height() * scale + 2 * margin + title_h;
  auto X = [&](const point& p) { return px(margin + (p.x() - f.x0) * scale); };
  auto Y = [&](const point& p) { return px(title_h + margin + (f.y1 - p.y()) * scale); };  // y up, as in the seed's figures
  const std::size_t n = w.positions.size();
  const double spacing = n ? std::sqrt(f.area() / double(n)) * scale : 10;
  const double r = std::clamp(0.18 * spacing, 0.8, 6.0);
  level max_level = 0;
  for (level l : o.levels)
    if (l != unreached) max_level = std::max(max_level, l);
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << px(height) << "\" viewBox=\"0 0 " << width << ' '
    << px(height) << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!o.title.empty()) s << "<text x=\"" << width / 2 << "\" y=\"17\" text-anchor=\"middle\" font-size=\"14\">" << plot::escape(o.title) << "</text>\n";
  s << "<rect x=\"" << px(margin) << "\" y=\"" << px(title_h + margin) << "\" width=\"" << px(f.width() * scale) << "\" height=\""
    << px(f.height() * scale) << "\" fill=\"none\" stroke=\"#999\"/>\n";
  if (o.coverage && w.rs > 0) {
    s << "<g class=\"coverage\" fill=\"#9ecae1\" fill-opacity=\"0.35\" stroke=\"none\">\n";
    for (node_id v = 0; v < n; ++v)
      if (!w.is_dead(v)) s << "<circle cx=\"" << X(w.positions[v]) << "\" cy=\"" << Y(w.positions[v]) << "\" r=\"" << px(w.rs * scale) << "\"/>\n";
    s << "</g>\n";
  }
  s << "<g class=\"obstacles\" fill=\"#bbb\" stroke=\"#555\">\n";
  for (const auto& poly : w.obstacles) {
    s << "<polygon points=\"";
    for (const auto& p : poly) s << X(p) << ',' << Y(p) << ' ';
    s << "\"/>\n";
  }
  s << "</g>\n";
  if (o.edges && n) {
    const double opacity = std::clamp(600.0 / double(std::max<std::size_t>(n, 1)), 0.08, 0.6);
    s << "<g class=\"edges\" stroke=\"#888\" stroke-opacity=\"" << px(opacity) << "\" stroke-width=\"" << px(std::clamp(0.12 * spacing, 0.3, 1.2)) << "\">\n";
    for (auto [a, b] : w.comm.edge_list())
      if (!w.is_dead(a) && !w.is_dead(b))
        s << "<line x1=\"" << X(w.positions[a]) << "\" y1=\"" << Y(w.positions[a]) << "\" x2=\"" << X(w.positions[b]) << "\" y2=\"" << Y(w.positions[b]) << "\"/>\n";
    s << "</g>\n";
  }
  s << "<g class=\"holes\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"" << px(std::clamp(0.3 * spacing, 1.0, 3.0)) << "\">\n";
  for (const auto& cyc : o.holes) {
    s << "<polygon points=\"";
    for (node_id v : cyc)
      if (v < n) s << X(w.positions[v]) << ',' << Y(w.positions[v]) << ' ';
    s << "\"/>\n";
  }
  s << "</g>\n<g class=\"nodes\" stroke=\"none\">\n";
  for (node_id v = 0; v < n; ++v) {
    if (v >= o.first_patch_node) continue;
    const bool has_level = v < o.levels.size() && o.levels[v] != unreached;
    const std::string fill = w.is_dead(v) ? "#fff" : has_level ? level_colour(o.levels[v], max_level) : "#333";
    s << "<circle data-id=\"" << v << "\"";
    if (has_level) s << " data-level=\"" << o.levels[v] << "\"";
    s << " cx=\"" << X(w.positions[v]) << "\" cy=\"" << Y(w.positions[v]) << "\" r=\"" << px(r) << "\" fill=\"" << fill << "\""
      << (w.is_dead(v) ? " stroke=\"#333\" class=\"dead\"" : "") << "/>\n";
  }
  s << "</g>\n<g class=\"patch\" fill=\"#2ca02c\" stroke=\"#000\" stroke-width=\"0.5\">\n";
  for (node_id v = 0; v < n; ++v)
    if (v >= o.first_patch_node)
      s << "<rect data-id=\"" << v << "\" x=\"" << px(margin + (w.positions[v].x() - f.x0) * scale - 1.3 * r) << "\" y=\""
        << px(title_h + margin + (f.y1 - w.positions[v].y()) * scale - 1.3 * r) << "\" width=\"" << px(2.6 * r) << "\" height=\"" << px(2.6 * r) << "\"/>\n";
  s << "</g>\n<g class=\"targets\" fill=\"none\" stroke=\"#000\" stroke-width=\"1.5\">\n";
  for (node_id t : w.targets)
    if (t < n) s << "<circle data-id=\"" << t << "\" cx=\"" << X(w.positions[t]) << "\" cy=\"" << Y(w.positions[t]) << "\" r=\"" << px(2.2 * r + 2) << "\"/>\n";
  s << "</g>\n<g class=\"triplets\" fill=\"none\" stroke=\"#9467bd\" stroke-width=\"1\" stroke-dasharray=\"3,2\">\n";
  for (const triplet& t : o.triplets) {
    std::ostringstream pts;
    std::size_t k = 0;
    for (node_id v : {t.a, t.b, t.c})
      if (v != no_node && v < n) { pts << X(w.positions[v]) << ',' << Y(w.positions[v]) << ' '; ++k; }
    if (k >= 2) s << "<polygon points=\"" << pts.str() << "\"/>\n";
  }
  s << "</g>\n<g class=\"trajectory\" fill=\"none\" stroke-width=\"2\">\n";
  for (std::size_t u = 0; u < o.trajectories.size(); ++u) {
    s << "<polyline stroke=\"" << plot::colour(u + 1) << "\" points=\"";
    for (const auto& p : o.trajectories[u]) s << X(p) << ',' << Y(p) << ' ';
    s << "\"/>\n";
  }
  s << "</g>\n<g class=\"minima\" fill=\"#ff7f0e\" stroke=\"#000\" stroke-width=\"0.5\">\n";
  for (const auto& p : o.minima) s << "<circle cx=\"" << X(p) << "\" cy=\"" << Y(p) << "\" r=\"" << px(std::max(2.0, 0.8 * r)) << "\"/>\n";
  // Each trajectory's start (a triangle) and end (a square), so a reader sees which way the UGV went.
  s << "</g>\n<g class=\"endpoints\" stroke=\"#000\" stroke-width=\"1\">\n";
  const double m = std::max(4.0, 1.6 * r);
  for (std::size_t u = 0; u < o.trajectories.size(); ++u) {
    if (o.trajectories[u].empty()) continue;
    const point a = o.trajectories[u].front(), b = o.trajectories[u].back();
    const double ax = margin + (a.x() - f.x0) * scale, ay = title_h + margin + (f.y1 - a.y()) * scale;
    const double bx = margin + (b.x() - f.x0) * scale, by = title_h + margin + (f.y1 - b.y()) * scale;
    s << "<polygon class=\"start\" fill=\"" << plot::colour(u + 1) << "\" points=\"" << px(ax) << ',' << px(ay - m) << ' ' << px(ax - m) << ','
      << px(ay + m) << ' ' << px(ax + m) << ',' << px(ay + m) << "\"><title>start</title></polygon>\n";
    s << "<rect class=\"end\" fill=\"#fff\" x=\"" << px(bx - m) << "\" y=\"" << px(by - m) << "\" width=\"" << px(2 * m) << "\" height=\"" << px(2 * m)
      << "\"><title>end</title></rect>\n";
  }
  s << "</g>\n";
  // The level colour scale (when nodes are coloured by level): a ramp from 0 to the largest level.
  if (max_level > 0) {
    const double bw = std::min(160.0, width / 4.0), bx0 = width - margin - bw, by0 = title_h + 4;
    s << "<g class=\"level-scale\" font-size=\"10\">\n";
    constexpr int steps = 16;
    for (int k = 0; k < steps; ++k)
      s << "<rect x=\"" << px(bx0 + bw * k / steps) << "\" y=\"" << px(by0) << "\" width=\"" << px(bw / steps + 0.5) << "\" height=\"8\" fill=\""
        << level_colour(level(std::lround(double(max_level) * k / (steps - 1))), max_level) << "\"/>\n";
    s << "<text x=\"" << px(bx0 - 4) << "\" y=\"" << px(by0 + 8) << "\" text-anchor=\"end\">level 0</text><text x=\"" << px(bx0 + bw + 2) << "\" y=\""
      << px(by0 + 8) << "\">" << max_level << "</text>\n</g>\n";
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace wsan::render
