// wsan/holes/patching.hpp — Algorithm 10 (dissertation §4.3, Fig. 4.10, Fig. 7.10–7.11): UGVs patch coverage
// holes by deploying nodes along the perpendicular bisectors of hole boundary edges, checking each
// placement with coordinate-free hole detection (wsan/holes/holes.hpp).
//
// Decisions, where the seed is loose (tested in tests/test_patching.cpp):
// - Holes are tasks (the seed's multi-destination case): each hole is named by its leader, the highest
//   id on its boundary (Algorithm 6 elects it), and the holes found at the start are allocated to the UGVs
//   with Algorithm 8 (wsan/multi/allocation_mission.hpp; `assignment = greedy`), which gives each UGV its holes in
//   order. Holes are patched one at a time, taking the UGVs in turn. Holes that appear later, or all of
//   them with `assignment = nearest`, go to the UGV nearest to the boundary in hops (ties: the lower id).
//   The UGV navigates to the boundary with Algorithm 3 (the listener-ring controller, the boundary nodes
//   as level-0 targets), then moves in straight lines along the bisectors.
// - For boundary edge ab, the UGV stops at the point p of the bisector with |ap| = |bp| = reach · r_c (within
//   r_c of both ends, as line 6 requires). It tries one side first (the left of a→b in the cycle's order;
//   coordinate-free this is an arbitrary but fixed choice), then the other.
// - "This hole is not changed" (line 8), read as the seed's text says: the new node is not a boundary node
//   of the hole. Coordinate-free: the node is a boundary node iff every node it hears is a boundary node of
//   the hole or a node added to it (on the covered side it hears the nodes that cover that side). The UGV
//   then takes the node back and tries the other side. If neither side is valid, the node goes to the side
//   where it hears strictly fewer other nodes (nearer the hole); on a tie the edge is skipped. A point
//   outside the field is never used (the UGV stays in the field).
//   (Whether the new node appears on the *shortest* boundary cycle is no test: a node that only hears a
//   and b makes a longer cycle, and the shortest one skips it.)
// - Rounds (Fig. 4.10): one placement per boundary edge, then a new round from the newly identified hole —
//   the cycle that shares the most nodes with the hole's boundary nodes and added nodes. When no cycle
//   shares any, the hole is gone.
// - A round without any kept node gives the hole up (`stuck`). Limits on added nodes and trials end the
//   run with a reason, never a hang.
// False alarms of Rips detection (covered chordless cycles, holes.hpp) are patched like real holes; those
// nodes are redundant, as the seed warns ("some redundant nodes might be added").
#pragma once

#include <algorithm>  // std::find, std::count
#include <cmath>      // std::sqrt
#include <limits>     // std::numeric_limits
#include <set>        // std::set
#include <stdexcept>  // std::invalid_argument
#include <string>     // std::string
#include <vector>     // std::vector

#include "wsan/multi/allocation_mission.hpp"
#include "wsan/holes/coverage.hpp"
#include "wsan/holes/holes.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/navigation/ugv_control.hpp"
#include "wsan/core/world.hpp"

namespace wsan {

struct patch_options {
  double reach = 0.95;             ///< |ap| = |bp| = reach · r_c, in (0, 1]
  std::size_t max_added = 5000;    ///< nodes deployed (kept)
  std::size_t max_trials = 50000;  ///< placements tried (kept or taken back)
  bool navigate = true;            ///< reach each hole with Algorithm 3 (else a straight line)
  mission_options motion{};        ///< the controller (its ring radius and step are set from `step`)
  double step = 0;                 ///< the controller's step and ring radius; 0: r_c/20 (as `wsan navigate`)
  hole_options detection{};
  bool allow_small_rs = false;     ///< r_s < r_c/√3: refused unless set (placements may then open holes)
 enum class assignment_rule { greedy, nearest } assignment = assignment_rule::greedy;
  bool audit = false;              ///< ground truth after every kept placement (`truth_splits`, `new_holes`; slow)
};

struct patch_step {
  point p{0, 0};
  node_id a = no_node, b = no_node;  ///< the boundary edge
  bool kept = false;
  std::size_t ugv = 0;
  std::size_t beta1_after = 0;
};

struct patch_result {
  bool complete = false;
  std::string reason;
  std::size_t added = 0, trials = 0;
  std::size_t holes_before = 0, holes_after = 0;  ///< β₁ of the Rips complex
  std::size_t truth_holes_before = 0, truth_holes_after = 0;
  double uncovered_before = 0, uncovered_after = 0;  ///< ground-truth hole area
  std::size_t splits = 0;            ///< kept placements after which β₁ grew (a Rips hole split or opened)
  std::size_t truth_splits = 0;      ///< audit: kept placements that split an uncovered hole in two or more
  std::size_t new_holes = 0;         ///< audit: ground-truth holes that did not overlap any earlier hole
  std::size_t stuck = 0;             ///< holes given up after a pass without progress
  double ugv_distance = 0;
  std::uint64_t allocation_messages = 0;  ///< Algorithm 8 over the holes' leaders (assignment = greedy)
  std::vector<std::vector<point>> paths;  ///< per UGV
  std::vector<patch_step> steps;
  world patched;
};

namespace detail {
/// The cycle of `rep` that continues a hole whose known nodes are `known` (sorted): the one sharing the
/// most of them, or -1 when none shares any.
inline long follow_hole(const hole_report& rep, const std::vector<node_id>& known) {
  long best = -1;
  std::size_t bo = 0;
  for (std::size_t i = 0; i < rep.cycles.size(); ++i) {
    std::size_t o = 0;
    for (node_id v : rep.cycles[i]) o += std::binary_search(known.begin(), known.end(), v);
    if (o > bo) bo = o, best = long(i);
  }
  return best;
}
}  // namespace detail

/// Patches every hole of the Rips complex of `w` with UGVs starting at `starts`. Needs positions.
inline patch_result patch_holes(world w, std::span<const point> starts, const patch_options& o = {}) {
  if (!w.has_positions() || w.num_nodes() == 0) throw std::invalid_argument("patching: the world needs node positions");
  if (starts.empty()) throw std::invalid_argument("patching: no UGV");
  if (!(o.reach > 0 && o.reach <= 1)) throw std::invalid_argument("patching: reach must be in (0, 1] (line 6: within r_c of both ends)");
  if (!(w.rs > 0)) throw std::invalid_argument("patching: the sensing radius r_s must be > 0");
  if (w.rs < w.rc / std::sqrt(3.0) * (1 - 1e-12) && !o.allow_small_rs)
    throw std::invalid_argument("patching: r_s = " + std::to_string(w.rs) + " < r_c/sqrt(3) = " + std::to_string(w.rc / std::sqrt(3.0)) +
                                ": a Rips triangle can hide an uncovered area and a placement can open a hole (§4.3); allow it explicitly to proceed");
  patch_result res;
  mission_options mo = o.motion;
  if (!(o.step >= 0) || !(o.step < 1e300)) throw std::invalid_argument("patching: step must be >= 0 and finite");
  mo.ring.radius = mo.step = o.step > 0 ? o.step : w.rc / 20;
  mo.rc = w.rc;
  std::vector<point> pos(starts.begin(), starts.end());
  res.paths.assign(pos.size(), {});
  for (std::size_t i = 0; i < pos.size(); ++i) res.paths[i].push_back(pos[i]);
  auto move_to = [&](std::size_t u, point p) {
    res.ugv_distance += distance(pos[u], p);
    pos[u] = p;
    res.paths[u].push_back(p);
  };
  auto add_node = [&](point p) {
    w.positions.push_back(p);
    w.rebuild_graph();
  };
  auto remove_last = [&] {
    w.positions.pop_back();
    w.rebuild_graph();
  };

  hole_report rep = detect_holes(w.comm, w.dead, o.detection);
  res.holes_before = rep.beta1;
  coverage_truth truth = coverage_ground_truth(w);
  res.truth_holes_before = truth.holes.size();
  res.uncovered_before = truth.hole_area;
  std::set<std::vector<node_id>> given_up;  // boundaries of holes that could not be patched
  // Algorithm 8 on the holes' leaders: each UGV's holes, in order.
  std::vector<std::vector<node_id>> plan(pos.size());
  if (o.assignment == patch_options::assignment_rule::greedy && rep.beta1 > 0) {
    std::vector<node_id> leaders;
    for (const auto& c : rep.cycles) leaders.push_back(*std::max_element(c.begin(), c.end()));
    std::sort(leaders.begin(), leaders.end());
    leaders.erase(std::unique(leaders.begin(), leaders.end()), leaders.end());
    bool in_range = true;
    for (const auto& p : pos) in_range = in_range && detail::nearest_alive(w, p, w.rc) != no_node;
    if (in_range && w.dead.end() == std::find(w.dead.begin(), w.dead.end(), 1)) {
      const auto alloc = run_allocation_mission(w, leaders, pos);
      for (std::size_t k = 0; k < pos.size(); ++k) plan[k] = alloc.served[k];
      res.allocation_messages = alloc.messages();
    }
  }
  std::size_t turn = 0;
  while (rep.beta1 > 0 && res.reason.empty()) {
    // The next hole: the next UGV's next planned hole (the cycle through its leader), else the first
    // cycle not given up and the UGV nearest to it in hops.
    long hi = -1;
    std::size_t u = 0;
    bool planned = false;
    for (std::size_t k = 0; k < pos.size() && !planned; ++k) {
      const std::size_t cand = (turn + k) % pos.size();
      while (!plan[cand].empty() && !planned) {
        const node_id leader = plan[cand].front();
        plan[cand].erase(plan[cand].begin());
        for (std::size_t i = 0; i < rep.cycles.size() && hi < 0; ++i)
          if (std::count(rep.cycles[i].begin(), rep.cycles[i].end(), leader) > 0) hi = long(i);
        if (hi >= 0) planned = true, u = cand, turn = cand + 1;
      }
    }
    for (std::size_t i = 0; i < rep.cycles.size() && hi < 0; ++i) {
      auto key = rep.cycles[i];
      std::sort(key.begin(), key.end());
      if (!given_up.count(key)) hi = long(i);
    }
    if (hi < 0) break;
    std::vector<node_id> cycle = rep.cycles[std::size_t(hi)];
    const auto lv = centralized_levels(w.comm, cycle, w.dead);
    level best = unreached;
    for (std::size_t k = 0; k < pos.size(); ++k) {
      const auto near = w.nodes_within(pos[k], w.rc);
      for (node_id v : near)
        if (lv[v] < best && (!planned || k == u)) best = lv[v], u = planned ? u : k;
    }
    // Reach the hole: Algorithm 3 toward the boundary nodes, else straight to the nearest one.
    node_id entry = cycle[0];
    for (node_id v : cycle)
      if (distance(pos[u], w.positions[v]) < distance(pos[u], w.positions[entry])) entry = v;
    bool navigated = false;
    if (o.navigate && best != unreached) {
      node_id start = no_node;
      for (node_id v : w.nodes_within(pos[u], w.rc))
        if (start == no_node || lv[v] < lv[start]) start = v;
      const auto m = run_mission(w.positions, centralized_plan(w.comm, lv, start), pos[u], mo);
      if (m.reached) {
        for (const auto& p : m.trajectory) res.paths[u].push_back(p);
        res.ugv_distance += m.distance;
        if (!m.trajectory.empty()) pos[u] = m.trajectory.back();
        navigated = true;
      }
    }
    if (!navigated) move_to(u, w.positions[entry]);

    // Algorithm 10, lines 2-16, for this hole, in rounds over its boundary (Fig. 4.10).
    std::vector<node_id> known(cycle.begin(), cycle.end());  // its boundary nodes and the nodes added to it
    std::sort(known.begin(), known.end());
    bool gone = false;
    while (!gone && res.reason.empty()) {
      std::vector<std::pair<node_id, node_id>> stack;
      for (std::size_t k = cycle.size(); k-- > 0;) stack.emplace_back(cycle[k], cycle[(k + 1) % cycle.size()]);
      std::size_t kept = 0;
      while (!stack.empty() && !gone && res.reason.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        const point pa = w.positions[a], pb = w.positions[b], mid = (pa + pb) / 2;
        const point dir = pb - pa;
        const point left = point(-dir.y(), dir.x()).normalized();
        const double half = dir.norm() / 2, r = o.reach * w.rc;
        const double t = half < r ? std::sqrt(r * r - half * half) : 0.0;
        // Try one side, then the other; a side is valid when the new node hears only the hole's nodes.
        // When neither is, the side where it hears strictly fewer other nodes is taken (nearer the hole).
        long score[2] = {-1, -1};
        int chosen = 0;
        for (int k = 0; k < 3 && !chosen; ++k) {
          const int side = k == 2 ? (score[0] < score[1] ? 1 : -1) : (k == 0 ? 1 : -1);
          if (k == 2 && score[0] == score[1]) break;  // no side is nearer the hole: skip the edge
          if (res.trials >= o.max_trials) { res.reason = "trial limit"; break; }
          if (res.added >= o.max_added) { res.reason = "node limit"; break; }
          const point p = mid + double(side) * t * left;
          if (w.field.area() > 0 && !w.field.contains(p)) {  // the UGV stays in the field
            if (k < 2) score[k] = std::numeric_limits<long>::max();
            continue;
          }
          move_to(u, p);
          add_node(p);
          ++res.trials;
          const node_id c = node_id(w.num_nodes() - 1);
          long others = 0;
          for (node_id y : w.comm.neighbours(c)) others += !w.is_dead(y) && !std::binary_search(known.begin(), known.end(), y);
          if (k < 2) score[k] = others;
          patch_step st{p, a, b, false, u, rep.beta1};
          if (others > 0 && k < 2) {
            remove_last();  // not a boundary node of this hole: take the node back
            res.steps.push_back(st);
            continue;
          }
          chosen = side;
          st.kept = true;
          ++res.added, ++kept;
          known.insert(std::upper_bound(known.begin(), known.end(), c), c);
          hole_report next = detect_holes(w.comm, w.dead, o.detection);
          if (next.beta1 > rep.beta1) ++res.splits;
          if (o.audit) {  // a new node only adds coverage: a hole after it is a piece of one before, or new
            coverage_truth now = coverage_ground_truth(w, truth.step);
            std::vector<char> old(now.holes.size(), 0);
            for (std::size_t cell = 0; cell < now.label.size(); ++cell)
              if (now.label[cell] >= 0 && !old[std::size_t(now.label[cell])]) {
                const point q(now.x0 + (double(cell % now.nx) + 0.5) * now.step, now.y0 + (double(cell / now.nx) + 0.5) * now.step);
                old[std::size_t(now.label[cell])] = truth.hole_at(q) >= 0;
              }
            for (char x : old) res.new_holes += !x;
            if (now.holes.size() > truth.holes.size()) ++res.truth_splits;
            truth = std::move(now);
          }
          st.beta1_after = next.beta1;
          gone = detail::follow_hole(next, known) < 0;  // no cycle left around these nodes
          rep = std::move(next);
          res.steps.push_back(st);
        }
      }
      if (gone || !res.reason.empty()) break;
      if (kept == 0) {  // a whole round without a placement: give up on this hole
        ++res.stuck;
        auto key = cycle;
        std::sort(key.begin(), key.end());
        given_up.insert(key);
        break;
      }
      // A new round from the newly identified hole.
      const long f = detail::follow_hole(rep, known);
      if (f < 0) break;
      cycle = rep.cycles[std::size_t(f)];
      for (node_id v : cycle)
        if (!std::binary_search(known.begin(), known.end(), v)) known.insert(std::upper_bound(known.begin(), known.end(), v), v);
    }
    rep = detect_holes(w.comm, w.dead, o.detection);
  }
  res.holes_after = rep.beta1;
  const auto t = coverage_ground_truth(w);
  res.truth_holes_after = t.holes.size();
  res.uncovered_after = t.hole_area;
  res.complete = rep.beta1 == 0;
  if (res.reason.empty()) res.reason = res.complete ? "patched" : "stuck on " + std::to_string(res.stuck) + " hole(s)";
  res.patched = std::move(w);
  return res;
}

/// The coordinate-using reference: repeatedly deploy a node at the ground-truth hole cell farthest from
/// every node, until no hole is left (or `max_added`). Returns the number of nodes added.
inline std::size_t farthest_point_patching(world w, std::size_t max_added = 5000, double step = 0) {
  std::size_t added = 0;
  for (;;) {
    const auto t = coverage_ground_truth(w, step);
    if (t.holes.empty() || added >= max_added) return added;
    double bd = -1;
    point best{0, 0};
    for (std::size_t k = 0; k < t.label.size(); ++k) {
      if (t.label[k] < 0) continue;
      const point p(t.x0 + (double(k % t.nx) + 0.5) * t.step, t.y0 + (double(k / t.nx) + 0.5) * t.step);
      double d = std::numeric_limits<double>::infinity();
      for (const auto& q : w.positions) d = std::min(d, distance_squared(p, q));
      if (d > bd) bd = d, best = p;
    }
    w.positions.push_back(best);
    w.rebuild_graph();
    ++added;
  }
}

}  // namespace wsan
