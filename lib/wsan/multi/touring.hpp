// wsan/multi/touring.hpp — one UGV, many destinations (dissertation §4.2.4): the WSAN-aided nearest-neighbour
// algorithm (Algorithm 9), the plain nearest-neighbour algorithm, and the exact open tour for the cost of
// Eq. 4.1 (Held–Karp over (visited set, last, previous)), with Fig. 4.8's adversarial case in the tests.
//
// The decisions of the two nearest-neighbour algorithms use hop counts only — each destination node's
// hop map (Algorithm 7), as a node can answer it — never coordinates. A tour is then *costed* with
// geometry, as the UGV would drive it (straight legs between destinations):
//   J = P · Σ d(ψ_i, ψ_{i+1}) + Q · Σ φ_i        (Eq. 4.1)
// with d in the scenario's length unit and φ_i the heading change, in degrees, before leg i (the first
// leg's from the UGV's initial heading). The seed's P = 0.35, Q = 0.65 normalise the Pioneer's 170 cm/s
// and 90°/s, i.e. they weigh centimetres against degrees.
// Decisions, each tested:
// - Algorithm 9 as printed (line 27, map_t ← the *filtered* map_tem) forgets every destination that got
//   farther, so the UGV can stop with destinations unserved (`tour_method::wsan_nn_literal` shows it).
//   wsan keeps the whole new map (the text: "take the newer map to replace map_t") and uses the filtered
//   one only to choose.
// - Ties go to the lower hop count, then the lower destination index.
#pragma once

#include <algorithm>  // std::min, std::find
#include <cmath>      // std::atan2, std::abs, std::remainder
#include <cstdint>    // std::uint32_t
#include <limits>     // std::numeric_limits
#include <span>       // std::span
#include <stdexcept>  // std::invalid_argument
#include <string>     // std::string
#include <vector>     // std::vector

#include "wsan/core/geometry.hpp"
#include "wsan/levels/level_assignment.hpp"  // level, unreached

namespace wsan {

enum class tour_method { wsan_nn, wsan_nn_literal, nn, exact };

struct tour_weights {
  double p = 0.35;  ///< per length unit
  double q = 0.65;  ///< per degree of heading change
};

/// A touring instance: destination i sits at `sites[i]`; hops[i][j] is the hop distance from
/// destination i's node to destination j (its hop map), start_hops[j] the one from the UGV's start node.
struct tour_instance {
  point start{0, 0};
  double start_heading = 0;  ///< radians
  std::vector<point> sites;
  std::vector<std::vector<level>> hops;
  std::vector<level> start_hops;

  void validate() const {
    const std::size_t n = sites.size();
    if (hops.size() != n || start_hops.size() != n) throw std::invalid_argument("tour: one hop map per destination and one for the start");
    for (const auto& h : hops)
      if (h.size() != n) throw std::invalid_argument("tour: every hop map must name every destination");
  }
};

struct tour_result {
  std::vector<std::size_t> order;  ///< destinations in visiting order
  double distance = 0, turning_degrees = 0, cost = 0;
  bool complete = false;           ///< every destination visited
};

namespace detail {
inline double heading_change_degrees(double from, double to) {
  return std::abs(std::remainder(to - from, 6.283185307179586476925)) * 57.29577951308232;
}
}  // namespace detail

/// Eq. 4.1 for a visiting order (straight legs, turning on the spot at each destination).
inline tour_result cost_of(const tour_instance& in, const std::vector<std::size_t>& order, tour_weights w = {}) {
  tour_result r;
  r.order = order;
  point at = in.start;
  double heading = in.start_heading;
  for (std::size_t i : order) {
    const point leg = in.sites.at(i) - at;
    const double len = leg.norm();
    if (len > 0) {
      const double dir = std::atan2(leg.y(), leg.x());
      r.turning_degrees += detail::heading_change_degrees(heading, dir);
      heading = dir;
    }
    r.distance += len;
    at = in.sites[i];
  }
  r.cost = w.p * r.distance + w.q * r.turning_degrees;
  std::vector<char> seen(in.sites.size(), 0);
  for (std::size_t i : order) seen.at(i) = 1;
  r.complete = std::all_of(seen.begin(), seen.end(), [](char c) { return c != 0; });
  return r;
}

namespace detail {
inline std::size_t nearest(const std::vector<level>& h, const std::vector<char>& candidate) {
  std::size_t best = h.size();
  for (std::size_t j = 0; j < h.size(); ++j)
    if (candidate[j] && h[j] != unreached && (best == h.size() || h[j] < h[best])) best = j;
  return best;
}

/// Algorithm 9 (literal = line 27 as printed).
inline std::vector<std::size_t> wsan_nearest_neighbour(const tour_instance& in, bool literal) {
  const std::size_t n = in.sites.size();
  std::vector<char> in_map_t(n, 0);  // map_t's key set; its values are map_t_val
  std::vector<level> map_t_val = in.start_hops;
  for (std::size_t j = 0; j < n; ++j) in_map_t[j] = in.start_hops[j] != unreached;
  std::vector<std::size_t> order;
  std::size_t current = nearest(map_t_val, in_map_t);  // line 14
  while (current != n) {
    order.push_back(current);
    in_map_t[current] = 0;  // line 16: reached
    std::vector<char> closer(n, 0), remaining(n, 0);
    const auto& tem = in.hops[current];  // line 17: the destination's hop map
    for (std::size_t j = 0; j < n; ++j) {
      remaining[j] = in_map_t[j];
      closer[j] = in_map_t[j] && tem[j] != unreached && tem[j] <= map_t_val[j];  // lines 18–24 keep those not farther
    }
    const std::size_t pick = nearest(tem, closer);
    if (pick != n) {  // lines 25–27
      if (literal) in_map_t = closer;  // map_t ← the filtered map_tem: the farther ones are forgotten
      for (std::size_t j = 0; j < n; ++j) map_t_val[j] = tem[j];
      current = pick;
    } else {  // lines 28–29: nothing got closer: the nearest of map_t (by the new distances)
      for (std::size_t j = 0; j < n; ++j) map_t_val[j] = tem[j];
      current = nearest(map_t_val, remaining);
    }
  }
  return order;
}

/// Plain nearest neighbour by hop count from the current destination's node.
inline std::vector<std::size_t> nearest_neighbour(const tour_instance& in) {
  const std::size_t n = in.sites.size();
  std::vector<char> left(n, 1);
  std::vector<std::size_t> order;
  std::size_t current = nearest(in.start_hops, left);
  while (current != n) {
    order.push_back(current);
    left[current] = 0;
    current = nearest(in.hops[current], left);
  }
  return order;
}

/// The open tour minimising Eq. 4.1 exactly: DP over (visited set, last, previous). O(2^n n^3) time.
inline std::vector<std::size_t> exact_tour(const tour_instance& in, tour_weights w) {
  const std::size_t n = in.sites.size();
  if (n == 0) return {};
  if (n > 16) throw std::invalid_argument("tour: the exact method handles at most 16 destinations, got " + std::to_string(n));
  const std::size_t full = (std::size_t{1} << n), P = n + 1;  // previous index n = the start
  auto dist = [&](std::size_t a, std::size_t b) { return ((a == n ? in.start : in.sites[a]) - in.sites[b]).norm(); };
  auto dir = [&](std::size_t a, std::size_t b) {
    const point d = in.sites[b] - (a == n ? in.start : in.sites[a]);
    return std::atan2(d.y(), d.x());
  };
  // Heading when standing at `last` having come from `prev` (prev == n: from the start; at the start: the
  // initial heading). A zero-length leg keeps the heading of the leg before it: approximated by its own
  // direction, which is 0 — co-located destinations are not expected.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> best(full * n * P, inf);
  std::vector<std::uint8_t> from(full * n * P, 0xFF);
  auto at = [&](std::size_t mask, std::size_t last, std::size_t prev) -> std::size_t { return (mask * n + last) * P + prev; };
  for (std::size_t j = 0; j < n; ++j)
    best[at(std::size_t{1} << j, j, n)] = w.p * dist(n, j) + w.q * detail::heading_change_degrees(in.start_heading, dir(n, j));
  for (std::size_t mask = 1; mask < full; ++mask)
    for (std::size_t last = 0; last < n; ++last) {
      if (!(mask >> last & 1)) continue;
      for (std::size_t prev = 0; prev < P; ++prev) {
        const double c = best[at(mask, last, prev)];
        if (c == inf) continue;
        const double h = dir(prev, last);
        for (std::size_t next = 0; next < n; ++next) {
          if (mask >> next & 1) continue;
          const double cn = c + w.p * dist(last, next) + w.q * detail::heading_change_degrees(h, dir(last, next));
          const std::size_t k = at(mask | (std::size_t{1} << next), next, last);
          if (cn < best[k]) { best[k] = cn; from[k] = std::uint8_t(prev); }
        }
      }
    }
  std::size_t bl = 0, bp = 0;
  double bc = inf;
  for (std::size_t last = 0; last < n; ++last)
    for (std::size_t prev = 0; prev < P; ++prev)
      if (best[at(full - 1, last, prev)] < bc) { bc = best[at(full - 1, last, prev)]; bl = last; bp = prev; }
  std::vector<std::size_t> order;
  std::size_t mask = full - 1, last = bl, prev = bp;
  while (true) {
    order.push_back(last);
    if (prev == n) break;
    const std::size_t pp = from[at(mask, last, prev)];
    mask &= ~(std::size_t{1} << last);
    last = prev;
    prev = pp;
  }
  std::reverse(order.begin(), order.end());
  return order;
}
}  // namespace detail

/// Plans and costs a tour by the given method.
inline tour_result plan_tour(const tour_instance& in, tour_method m, tour_weights w = {}) {
  in.validate();
  std::vector<std::size_t> order;
  switch (m) {
    case tour_method::wsan_nn: order = detail::wsan_nearest_neighbour(in, false); break;
    case tour_method::wsan_nn_literal: order = detail::wsan_nearest_neighbour(in, true); break;
    case tour_method::nn: order = detail::nearest_neighbour(in); break;
    case tour_method::exact: order = detail::exact_tour(in, w); break;
  }
  return cost_of(in, order, w);
}

inline const char* to_string(tour_method m) {
  switch (m) {
    case tour_method::wsan_nn: return "wsan-nn";
    case tour_method::wsan_nn_literal: return "wsan-nn-literal";
    case tour_method::nn: return "nn";
    case tour_method::exact: return "exact";
  }
  return "?";
}

}  // namespace wsan
