// wsan/present/plot.hpp — line charts as standalone SVG (no plotting toolkit needed; readable offline), for the
// comparison report: series of (x, y) points with optional error bars (± one standard deviation),
// "nice" axis ticks, a legend, and optional horizontal reference lines (e.g. y = 1 or the n² bound).
#pragma once

#include <algorithm>  // std::min, std::max
#include <cmath>      // std::floor, std::log10, std::pow, std::isfinite
#include <cstdio>     // std::snprintf
#include <sstream>    // std::ostringstream
#include <string>     // std::string
#include <utility>    // std::move
#include <vector>     // std::vector

namespace wsan::plot {

struct series {
  std::string name;
  std::vector<double> x, y, err;  ///< err empty or one per point (drawn as ± err)
  bool dashed = false;
  bool points_only = false;  ///< markers without a joining line (categories on the x axis have no order)
};

struct reference_line {
  std::string name;
  double y = 0;
};

struct chart {
  chart() = default;
  /// The common case in one line; the options below are set as members afterwards.
  chart(std::string title_, std::string x_label_, std::string y_label_, std::vector<series> lines_ = {}, std::vector<reference_line> references_ = {},
        bool y_from_zero_ = false)
      : title(std::move(title_)), x_label(std::move(x_label_)), y_label(std::move(y_label_)), lines(std::move(lines_)),
        references(std::move(references_)), y_from_zero(y_from_zero_) {}
  std::string title, x_label, y_label;
  std::vector<series> lines;
  std::vector<reference_line> references;
  bool y_from_zero = false;  ///< include 0 on the y axis
  bool nonnegative = false;  ///< a count or a share: the y axis never goes below 0 (error bars are cut there)
  std::vector<std::string> x_categories;  ///< non-empty: x = 0, 1, … are these categories, labelled so
};

/// Escapes &, <, >, " for SVG/HTML text.
inline std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

namespace detail {
inline std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}
inline std::string px(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}
/// Ticks at 1, 2 or 5 × 10^k covering [lo, hi].
inline std::vector<double> ticks(double& lo, double& hi) {
  if (!(hi > lo)) { lo -= 0.5; hi += 0.5; }
  const double raw = (hi - lo) / 5, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / mag < 1.5 ? mag : raw / mag < 3.5 ? 2 * mag : raw / mag < 7.5 ? 5 * mag : 10 * mag;
  lo = std::floor(lo / step) * step;
  hi = std::ceil(hi / step) * step;
  std::vector<double> t;
  for (double v = lo; v <= hi + step * 1e-9; v += step) t.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return t;
}
}  // namespace detail

inline const char* colour(std::size_t i) {
  static const char* c[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};
  return c[i % 8];
}

/// The chart as a complete SVG document (width × height pixels). Points with a non-finite coordinate
/// are skipped; an empty chart draws its axes and says "no data".
inline std::string to_svg(const chart& c, int width = 640, int height = 400) {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool any = false;
  auto grow = [&](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    if (!any) { x0 = x1 = x; y0 = y1 = y; any = true; return; }
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  };
  for (const auto& s : c.lines)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      const double e = i < s.err.size() && std::isfinite(s.err[i]) ? s.err[i] : 0;
      grow(s.x[i], s.y[i] - e);
      grow(s.x[i], s.y[i] + e);
    }
  if (any)
    for (const auto& r : c.references) grow(x0, r.y);
  if (c.y_from_zero && any) y0 = std::min(y0, 0.0), y1 = std::max(y1, 0.0);
  if (c.nonnegative && any) y0 = std::max(y0, 0.0), y1 = std::max(y1, y0);
  std::vector<double> xt;
  if (c.x_categories.empty()) xt = detail::ticks(x0, x1);
  else {
    x0 = -0.5, x1 = double(c.x_categories.size()) - 0.5;
    for (std::size_t i = 0; i < c.x_categories.size(); ++i) xt.push_back(double(i));
  }
  auto yt = detail::ticks(y0, y1);
  if (c.nonnegative && y0 < 0) {  // ticks() rounds outward; a count's axis starts at 0
    y0 = 0;
    yt.erase(std::remove_if(yt.begin(), yt.end(), [](double t) { return t < 0; }), yt.end());
  }
  // The legend's column is as wide as its longest entry (about 7 px a character at 12 px), so no name is cut.
  std::size_t longest = 0;
  for (const auto& s : c.lines) longest = std::max(longest, s.name.size());
  for (const auto& r : c.references) longest = std::max(longest, r.name.size());
  const double L = 70, R = std::min(0.45 * width, std::max(190.0, 52 + 7.0 * double(longest))), T = 36, B = 52;
  const double pw = width - L - R, ph = height - T - B;
  auto X = [&](double x) { return L + (x - x0) / (x1 - x0) * pw; };
  auto Y = [&](double y) { return T + ph - (y - y0) / (y1 - y0) * ph; };
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height << "\" viewBox=\"0 0 " << width << ' '
    << height << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << width / 2 << "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\">" << escape(c.title) << "</text>\n";
  for (double t : xt)
    o << "<line x1=\"" << detail::px(X(t)) << "\" y1=\"" << detail::px(T) << "\" x2=\"" << detail::px(X(t)) << "\" y2=\"" << detail::px(T + ph)
      << "\" stroke=\"#eee\"/><text x=\"" << detail::px(X(t)) << "\" y=\"" << detail::px(T + ph + 16) << "\" text-anchor=\"middle\">"
      << (c.x_categories.empty() ? detail::num(t) : escape(c.x_categories[std::size_t(t)])) << "</text>\n";
  for (double t : yt)
    o << "<line x1=\"" << detail::px(L) << "\" y1=\"" << detail::px(Y(t)) << "\" x2=\"" << detail::px(L + pw) << "\" y2=\"" << detail::px(Y(t))
      << "\" stroke=\"#eee\"/><text x=\"" << detail::px(L - 6) << "\" y=\"" << detail::px(Y(t) + 4) << "\" text-anchor=\"end\">"
      << detail::num(t) << "</text>\n";
  o << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << detail::px(pw) << "\" height=\"" << detail::px(ph)
    << "\" fill=\"none\" stroke=\"#333\"/>\n";
  o << "<text x=\"" << detail::px(L + pw / 2) << "\" y=\"" << height - 12 << "\" text-anchor=\"middle\">" << escape(c.x_label) << "</text>\n";
  o << "<text transform=\"translate(16," << detail::px(T + ph / 2) << ") rotate(-90)\" text-anchor=\"middle\">" << escape(c.y_label)
    << "</text>\n";
  if (!any) o << "<text x=\"" << detail::px(L + pw / 2) << "\" y=\"" << detail::px(T + ph / 2) << "\" text-anchor=\"middle\">no data</text>\n";
  double ly = T + 10;
  for (const auto& r : c.references) {
    if (!any) break;
    o << "<line class=\"reference\" x1=\"" << detail::px(L) << "\" y1=\"" << detail::px(Y(r.y)) << "\" x2=\"" << detail::px(L + pw) << "\" y2=\""
      << detail::px(Y(r.y)) << "\" stroke=\"#888\" stroke-dasharray=\"2,3\"/>\n";
    o << "<line x1=\"" << detail::px(L + pw + 12) << "\" y1=\"" << detail::px(ly) << "\" x2=\"" << detail::px(L + pw + 36) << "\" y2=\""
      << detail::px(ly) << "\" stroke=\"#888\" stroke-dasharray=\"2,3\"/><text x=\"" << detail::px(L + pw + 42) << "\" y=\""
      << detail::px(ly + 4) << "\">" << escape(r.name) << "</text>\n";
    ly += 18;
  }
  for (std::size_t k = 0; k < c.lines.size(); ++k) {
    const auto& s = c.lines[k];
    std::ostringstream pts;
    o << "<g class=\"series\" data-name=\"" << escape(s.name) << "\" stroke=\"" << colour(k) << "\" fill=\"" << colour(k) << "\">\n";
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      pts << detail::px(X(s.x[i])) << ',' << detail::px(Y(s.y[i])) << ' ';
      if (i < s.err.size() && std::isfinite(s.err[i]) && s.err[i] > 0)
        o << "<line x1=\"" << detail::px(X(s.x[i])) << "\" y1=\"" << detail::px(Y(std::max(s.y[i] - s.err[i], c.nonnegative ? 0.0 : s.y[i] - s.err[i]))) << "\" x2=\"" << detail::px(X(s.x[i]))
          << "\" y2=\"" << detail::px(Y(s.y[i] + s.err[i])) << "\" stroke-width=\"1\"/>\n";
      o << "<circle cx=\"" << detail::px(X(s.x[i])) << "\" cy=\"" << detail::px(Y(s.y[i])) << "\" r=\"3\"/>\n";
    }
    if (!s.points_only)
      o << "<polyline points=\"" << pts.str() << "\" fill=\"none\" stroke-width=\"2\"" << (s.dashed ? " stroke-dasharray=\"6,4\"" : "") << "/>\n";
    o << "<line x1=\"" << detail::px(L + pw + 12) << "\" y1=\"" << detail::px(ly) << "\" x2=\"" << detail::px(L + pw + 36) << "\" y2=\""
      << detail::px(ly) << "\" stroke-width=\"2\"" << (s.dashed ? " stroke-dasharray=\"6,4\"" : "") << "/><text x=\""
      << detail::px(L + pw + 42) << "\" y=\"" << detail::px(ly + 4) << "\" stroke=\"none\" fill=\"#000\">" << escape(s.name) << "</text>\n</g>\n";
    ly += 18;
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace wsan::plot
