// wsan_baselines/one_beacon.hpp — the one-beacon navigation baseline of the seed's related work (§2.2,
// §4.1.2.3): Li et al.'s / O'Hara et al.'s hop-gradient navigation, where the UGV hears the nodes within r_c,
// picks the one with the lowest level (ties: lowest id) as its beacon and drives straight to it; on
// arrival it picks the next beacon, until it reaches a level-0 node.
//
// Two variants (../shared/reference/field_notes.md §3.1–3.2):
//  - `early_switch = false` (O'Hara et al.'s GNATs): the UGV visits every beacon, arriving within
//    `arrival` of its position;
//  - `early_switch = true` (Li et al.'s): after every step it listens again and switches as soon as a
//    node with a lower level than its beacon's is audible.
// Decision (the literature leaves it open): when no lower level is audible at the arrival radius, the UGV
// drives on to the beacon itself, where every lower neighbour is within r_c (unit-disk graph), so the walk
// always progresses; a level never rises, so it ends in at most level(start) + 1 beacons.
#pragma once

#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "wsan/levels/level_assignment.hpp"  // level, unreached
#include "wsan/navigation/ugv_body.hpp"          // point_mass
#include "wsan/navigation/ugv_control.hpp"       // mission_result (the same metrics as Algorithm 3's missions)
#include "wsan/core/world.hpp"

namespace wsan::baselines {

struct one_beacon_options {
  bool early_switch = false;
  double step = 1.0;            ///< step length (as the potential-field missions: ρ = r_c/20 by default in the CLI)
  double arrival = 0;           ///< arrival radius (0: 0.1 r_c)
  std::size_t max_steps = 1'000'000;
  void validate() const {
    if (!(step > 0) || !std::isfinite(step)) throw std::invalid_argument("one-beacon: step must be finite and > 0");
    if (!(arrival >= 0) || !std::isfinite(arrival)) throw std::invalid_argument("one-beacon: arrival radius must be finite and >= 0");
  }
};

namespace detail {
/// The lowest-level alive node within r_c of p (ties: lowest id), or no_node.
inline node_id lowest_heard(const world& w, std::span<const level> lv, point p) {
  node_id best = no_node;
  for (node_id v : w.nodes_within(p, w.rc))
    if (lv[v] != unreached && (best == no_node || lv[v] < lv[best])) best = v;
  return best;
}
}  // namespace detail

/// Runs the one-beacon baseline from `start` on levels `lv` (Algorithm 1 or 2). The result's `phases` is
/// the number of beacons used, `triplets` the beacons in turn (as B, without A and C), `minima` where
/// the UGV arrived at each, `messages` the beacon queries (one per
/// listening step); R₁ = distance / straight as for Algorithm 3. O(steps · n).
inline mission_result one_beacon_navigation(const world& w, std::span<const level> lv, point start, const one_beacon_options& o) {
  o.validate();
  if (!w.has_positions() || lv.size() != w.num_nodes()) throw std::invalid_argument("one-beacon: needs node positions and one level per node");
  const double arrive = o.arrival > 0 ? o.arrival : 0.1 * w.rc;
  mission_result r;
  point_mass ugv(start);
  node_id beacon = detail::lowest_heard(w, lv, start);
  ++r.messages;
  if (beacon == no_node) {
    r.reason = "no_signal";
    wsan::detail::finish_metrics(r, ugv, start);
    return r;
  }
  r.phases = 1;
  r.triplets.push_back({no_node, beacon, no_node});
  bool to_node = false;  // the arrival radius gave no lower level: drive to the beacon itself
  while (r.steps < o.max_steps) {
    const point goal = w.positions[beacon];
    const double left = distance(ugv.position, goal);
    const double radius = to_node ? 0.0 : arrive;
    if (left <= radius + 1e-12) {
      r.minima.push_back(ugv.position);
      if (lv[beacon] == 0) { r.reached = true; r.reason = "reached"; break; }
      const node_id next = detail::lowest_heard(w, lv, ugv.position);
      ++r.messages;
      if (next != no_node && lv[next] < lv[beacon]) { beacon = next; to_node = false; ++r.phases; r.triplets.push_back({no_node, beacon, no_node}); }
      else if (!to_node) { to_node = true; r.minima.pop_back(); }
      else { r.reason = "no_lower_level_node"; break; }  // at the node itself: cannot happen on a unit-disk graph
      continue;
    }
    ugv.step(std::atan2(goal.y() - ugv.position.y(), goal.x() - ugv.position.x()), std::min(o.step, left - radius));
    ++r.steps;
    if (o.early_switch) {
      const node_id heard = detail::lowest_heard(w, lv, ugv.position);
      ++r.messages;
      if (heard != no_node && lv[heard] < lv[beacon]) { beacon = heard; to_node = false; ++r.phases; r.triplets.push_back({no_node, beacon, no_node}); }
    }
  }
  if (!r.reached && r.reason.empty()) r.reason = "too_many_steps";
  wsan::detail::finish_metrics(r, ugv, start);
  return r;
}

}  // namespace wsan::baselines
