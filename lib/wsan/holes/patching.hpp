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
//
// Beyond the seed (issue #23), tested in tests/test_patching.cpp:
// - `placement = survey`: the UGV goes round the hole's boundary nodes and ranges every node it hears there
//   (the boundary and its neighbours: the positions Algorithm 10's bisector points already need, measured,
//   not known). It then places one node at a time at the point of a boundary edge's bisector (within
//   reach · r_c of both ends, either side) whose sensing disk covers the most lattice points it measured
//   uncovered inside the boundary, re-detects, and follows the hole; a boundary measured covered gets no
//   more nodes — a false alarm none at all. The lattice is the audit's (coverage.hpp's cell centres), so
//   "measured covered" and the audit agree; nodes not heard make the measurement err towards "uncovered",
//   never a miss. Complete: every Rips cycle left is measured covered (so β₁ may stay > 0).
// - `detector = decentralized`: the node program of holes/decentralized.hpp (vertex collapses only, so
//   the cycles stay tight enough to follow a hole by shared nodes) runs over the network once per pass
//   over the holes; before and after every placement only the nodes within window_hops of the hole's nodes
//   take part. A pass that adds no node ends the patching; its network run is the final check.
#pragma once

#include <algorithm>  // std::find, std::count
#include <cmath>      // std::sqrt, std::floor, std::ceil
#include <cstdint>    // std::uint64_t
#include <limits>     // std::numeric_limits
#include <set>        // std::set
#include <span>       // std::span
#include <stdexcept>  // std::invalid_argument
#include <string>     // std::string
#include <vector>     // std::vector

#include "wsan/multi/allocation_mission.hpp"
#include "wsan/holes/coverage.hpp"
#include "wsan/holes/decentralized.hpp"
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
  /// Where to place. `seed`: Algorithm 10 as written (one node per boundary edge per round, at reach · r_c).
  /// `survey`: beyond the seed — the UGV ranges the hole's nodes as it goes round the boundary, and places
  /// one node at a time at the bisector point that covers the most of what it measured uncovered; a cycle
  /// it measures covered (a false alarm of Rips detection) gets no node.
  enum class placement_rule { seed, survey } placement = placement_rule::seed;
  /// Which detector re-checks the hole. `centralized`: the Rips complex of the whole network after every
  /// placement. `decentralized`: the node program of holes/decentralized.hpp under synchronous rounds,
  /// once over the network per pass over the holes, and after every placement only in a window of
  /// `window_hops` hops around the hole's nodes (the other nodes take no part).
  enum class detector_rule { centralized, decentralized } detector = detector_rule::centralized;
  /// The detector's settings, for the runs over the network and in windows: vertex collapses only, which
  /// never lengthen a shortest cycle. A hole is followed from one report to the next by the nodes its
  /// cycles share, which needs tight cycles in both (edge collapses cut short cuts, proof file §3; with
  /// them a long network cycle can miss every node of the window's tight one).
  decentralized_hole_options decentralized{12, false};
  std::size_t window_hops = 2;
  std::size_t bisector_samples = 12;  ///< survey: candidate points per side of each boundary edge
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
  std::size_t measured_covered = 0;  ///< survey: Rips cycles left as they are, measured covered (no node added inside)
  double ugv_distance = 0;
  double survey_distance = 0;        ///< survey: the part of ugv_distance spent going round boundaries
  std::uint64_t allocation_messages = 0;  ///< Algorithm 8 over the holes' leaders (assignment = greedy)
  /// decentralized: messages (broadcasts and unicasts) of every detector run (over the network and in windows), the runs, and the
  /// nodes that took part in the windowed runs (summed over them)
  std::uint64_t detection_messages = 0, detection_runs = 0, window_nodes = 0;
  std::uint64_t network_runs = 0;  ///< decentralized: the runs over the whole network (one per pass, and the final check)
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

inline std::vector<node_id> sorted_nodes(std::vector<node_id> c) {
  std::sort(c.begin(), c.end());
  c.erase(std::unique(c.begin(), c.end()), c.end());
  return c;
}

/// The survey's lattice: the audit's (coverage_ground_truth's cell centres), so that "measured covered"
/// means what the audit means by covered; a sliver between lattice points is seen by neither.
struct survey_lattice {
  double x0 = 0, y0 = 0, step = 1;
};

/// Lattice points inside the polygon of `cycle` (even-odd) that no sensing disk of `nodes` covers: what a
/// UGV that has ranged `nodes` measures uncovered inside the hole's boundary.
inline std::vector<point> uncovered_inside(const world& w, const std::vector<node_id>& cycle, const std::vector<node_id>& nodes, const survey_lattice& g) {
  std::vector<point> poly;
  for (node_id v : cycle) poly.push_back(w.positions[v]);
  double lx = poly[0].x(), hx = lx, ly = poly[0].y(), hy = ly;
  for (const auto& q : poly) lx = std::min(lx, q.x()), hx = std::max(hx, q.x()), ly = std::min(ly, q.y()), hy = std::max(hy, q.y());
  const long i0 = long(std::floor((lx - g.x0) / g.step)), i1 = long(std::ceil((hx - g.x0) / g.step));
  const long j0 = long(std::floor((ly - g.y0) / g.step)), j1 = long(std::ceil((hy - g.y0) / g.step));
  const std::size_t nx = std::size_t(i1 - i0 + 1), ny = std::size_t(j1 - j0 + 1);
  std::vector<char> covered(nx * ny, 0);
  const double rs2 = w.rs * w.rs;
  for (node_id v : nodes) {
    const point c = w.positions[v];
    const long a0 = std::max(i0, long(std::floor((c.x() - w.rs - g.x0) / g.step))), a1 = std::min(i1, long(std::ceil((c.x() + w.rs - g.x0) / g.step)));
    const long b0 = std::max(j0, long(std::floor((c.y() - w.rs - g.y0) / g.step))), b1 = std::min(j1, long(std::ceil((c.y() + w.rs - g.y0) / g.step)));
    for (long j = b0; j <= b1; ++j)
      for (long i = a0; i <= a1; ++i) {
        const point q(g.x0 + (double(i) + 0.5) * g.step, g.y0 + (double(j) + 0.5) * g.step);
        if (distance_squared(q, c) <= rs2) covered[std::size_t(j - j0) * nx + std::size_t(i - i0)] = 1;
      }
  }
  std::vector<point> out;
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      if (covered[j * nx + i]) continue;
      const point q(g.x0 + (double(long(i) + i0) + 0.5) * g.step, g.y0 + (double(long(j) + j0) + 0.5) * g.step);
      if (inside_polygon(poly, q)) out.push_back(q);
    }
  return out;
}

/// The perpendicular bisector of ab: its midpoint, the unit normal to the left of a→b, and how far along it
/// a point stays within r of both ends (0 when |ab| >= 2r).
struct bisector_line {
  point mid{0, 0}, left{0, 0};
  double reach = 0;
};
inline bisector_line bisector(point pa, point pb, double r) {
  const point dir = pb - pa;
  const double half = dir.norm() / 2;
  return {(pa + pb) / 2, point(-dir.y(), dir.x()).normalized(), half < r ? std::sqrt(r * r - half * half) : 0.0};
}

/// The nodes a UGV going round `cycle` ranges: the cycle's nodes and their alive neighbours.
inline std::vector<node_id> ranged_nodes(const world& w, const std::vector<node_id>& cycle) {
  std::vector<node_id> out(cycle.begin(), cycle.end());
  for (node_id v : cycle)
    for (node_id u : w.comm.neighbours(v))
      if (!w.is_dead(u)) out.push_back(u);
  return sorted_nodes(std::move(out));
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
  if (o.placement == patch_options::placement_rule::survey && o.bisector_samples == 0)
    throw std::invalid_argument("patching: bisector_samples must be >= 1");
  patch_result res;
  mission_options mo = o.motion;
  if (!(o.step >= 0) || !(o.step < 1e300)) throw std::invalid_argument("patching: step must be >= 0 and finite");
  mo.ring.radius = mo.step = o.step > 0 ? o.step : w.rc / 20;
  mo.rc = w.rc;
  const bool decentralized = o.detector == patch_options::detector_rule::decentralized;
  const bool survey = o.placement == patch_options::placement_rule::survey;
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
  // The detectors. Over the network: the centralized report, or one run of the node program. Around a hole
  // (decentralized): the node program with every node farther than window_hops from `known` taking no part.
  auto detect_all = [&]() -> hole_report {
    if (!decentralized) return detect_holes(w.comm, w.dead, o.detection);
    auto r = detect_holes_decentralized(w.comm, w.dead, o.decentralized);
    res.detection_messages += r.messages(), ++res.detection_runs, ++res.network_runs;
    return std::move(r.report);
  };
  auto detect_near = [&](const std::vector<node_id>& known) -> hole_report {
    if (!decentralized) return detect_holes(w.comm, w.dead, o.detection);
    std::vector<char> outside(w.num_nodes(), 1);
    std::vector<node_id> frontier;
    for (node_id v : known)
      if (!w.is_dead(v) && outside[v]) outside[v] = 0, frontier.push_back(v);
    for (std::size_t hop = 0; hop < o.window_hops && !frontier.empty(); ++hop) {
      std::vector<node_id> next;
      for (node_id v : frontier)
        for (node_id u : w.comm.neighbours(v))
          if (outside[u] && !w.is_dead(u)) outside[u] = 0, next.push_back(u);
      frontier.swap(next);
    }
    for (node_id v = 0; v < w.num_nodes(); ++v) outside[v] = outside[v] || w.is_dead(v);
    auto r = detect_holes_decentralized(w.comm, outside, o.decentralized);
    res.detection_messages += r.messages(), ++res.detection_runs, res.window_nodes += r.report.nodes;
    return std::move(r.report);
  };
  // Cycles through the hole's known nodes (the decentralized windows count splits by them).
  auto cycles_through = [](const hole_report& r, const std::vector<node_id>& known) {
    std::size_t k = 0;
    for (const auto& c : r.cycles) {
      bool any = false;
      for (node_id v : c) any = any || std::binary_search(known.begin(), known.end(), v);
      k += any;
    }
    return k;
  };

  hole_report rep = detect_all();
  res.holes_before = rep.beta1;
  coverage_truth truth = coverage_ground_truth(w);
  const detail::survey_lattice lattice{truth.x0, truth.y0, truth.step};
  res.truth_holes_before = truth.holes.size();
  res.uncovered_before = truth.hole_area;
  std::set<std::vector<node_id>> given_up;  // boundaries of holes that could not be patched
  std::set<std::vector<node_id>> measured;  // survey: boundaries measured covered
  auto settled = [&](const std::vector<node_id>& c) {
    const auto key = detail::sorted_nodes(c);
    return given_up.count(key) > 0 || measured.count(key) > 0;
  };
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
  // The holes of this pass: the last report's cycles. Centralized, the report is renewed after every hole;
  // decentralized, a pass works through one network run's cycles (each re-detected in its window first)
  // and the next network run starts the next pass. A pass that adds no node ends the run.
  std::vector<std::vector<node_id>> pending = rep.cycles;
  std::size_t added_at_pass = 0;
  bool fresh = false;  // decentralized: `rep` is a network run of the network as it is now
  std::size_t turn = 0;
  for (;;) {
    if (!res.reason.empty()) break;
    bool open = false;
    for (const auto& c : pending) open = open || !settled(c);
    if (!open) {
      if (!decentralized || res.added == added_at_pass) { fresh = res.added == added_at_pass; break; }
      added_at_pass = res.added;
      rep = detect_all();
      pending = rep.cycles;
      continue;
    }
    // The next hole: the next UGV's next planned hole (the cycle through its leader), else the first
    // cycle not settled and the UGV nearest to it in hops.
    long hi = -1;
    std::size_t u = 0;
    bool planned = false;
    for (std::size_t k = 0; k < pos.size() && !planned; ++k) {
      const std::size_t cand = (turn + k) % pos.size();
      while (!plan[cand].empty() && !planned) {
        const node_id leader = plan[cand].front();
        plan[cand].erase(plan[cand].begin());
        for (std::size_t i = 0; i < pending.size() && hi < 0; ++i)
          if (std::count(pending[i].begin(), pending[i].end(), leader) > 0 && !settled(pending[i])) hi = long(i);
        if (hi >= 0) planned = true, u = cand, turn = cand + 1;
      }
    }
    for (std::size_t i = 0; i < pending.size() && hi < 0; ++i)
      if (!settled(pending[i])) hi = long(i);
    std::vector<node_id> cycle = pending[std::size_t(hi)];
    auto finish_hole = [&] {  // the hole is done (patched, measured covered or given up): renew the pass
      if (decentralized) pending.erase(pending.begin() + hi);
      else rep = detect_all(), pending = rep.cycles;
    };
    if (decentralized) {  // the pass's cycle may be out of date: its hole as the window sees it now
      rep = detect_near(cycle);
      const long f = detail::follow_hole(rep, detail::sorted_nodes(cycle));
      if (f < 0) { finish_hole(); continue; }  // gone with an earlier hole's patch
      cycle = rep.cycles[std::size_t(f)];
      if (settled(cycle)) { finish_hole(); continue; }
    }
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

    std::vector<node_id> known = detail::sorted_nodes(cycle);  // its boundary nodes and the nodes added to it
    auto learn = [&](const std::vector<node_id>& c) {  // the hole's new boundary: its nodes are the hole's too
      for (node_id v : c)
        if (!std::binary_search(known.begin(), known.end(), v)) known.insert(std::upper_bound(known.begin(), known.end(), v), v);
    };
    // A kept placement at p on the bisector of ab: the detector's verdict, the audit, and whether the hole
    // is gone (no cycle left around its nodes); `rep` becomes the new report.
    auto keep = [&](patch_step st, node_id c) {
      st.kept = true;
      ++res.added;
      known.insert(std::upper_bound(known.begin(), known.end(), c), c);
      const std::size_t before = decentralized ? cycles_through(rep, known) : rep.beta1;
      hole_report next = detect_near(known);
      if ((decentralized ? cycles_through(next, known) : next.beta1) > before) ++res.splits;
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
      const bool gone = detail::follow_hole(next, known) < 0;
      rep = std::move(next);
      res.steps.push_back(st);
      return gone;
    };
    auto give_up = [&] {
      ++res.stuck;
      given_up.insert(detail::sorted_nodes(cycle));
    };

    if (survey) {
      // Go round the boundary once, ranging every node heard; then place one node at a time where it covers
      // the most of what is measured uncovered inside the boundary, until it is measured covered or gone.
      const std::size_t e = std::size_t(std::find(cycle.begin(), cycle.end(), entry) - cycle.begin());
      for (std::size_t k = 1; k <= cycle.size(); ++k) {
        const point q = w.positions[cycle[(e + k) % cycle.size()]];
        res.survey_distance += distance(pos[u], q);
        move_to(u, q);
      }
      std::size_t blind = 0, added_here = 0;  // placements in a row that covered nothing measured
      for (;;) {
        const auto gap = detail::uncovered_inside(w, cycle, detail::ranged_nodes(w, cycle), lattice);
        if (gap.empty()) {
          measured.insert(detail::sorted_nodes(cycle));
          res.measured_covered += added_here == 0;
          break;
        }
        if (res.trials >= o.max_trials) { res.reason = "trial limit"; break; }
        if (res.added >= o.max_added) { res.reason = "node limit"; break; }
        if (blind >= 3) { give_up(); break; }
        // Candidates: points of every boundary edge's bisector within reach · r_c of both ends, both sides.
        const double rs2 = w.rs * w.rs, r = o.reach * w.rc;
        long best_score = -1;
        double best_gap = std::numeric_limits<double>::infinity();
        point bp{0, 0};
        node_id ba = no_node, bb = no_node;
        for (std::size_t k = 0; k < cycle.size(); ++k) {
          const node_id a = cycle[k], b = cycle[(k + 1) % cycle.size()];
          if (!(distance(w.positions[a], w.positions[b]) > 0)) continue;
          const auto line = detail::bisector(w.positions[a], w.positions[b], r);
          for (int side : {1, -1})
            for (std::size_t j = 0; j <= o.bisector_samples; ++j) {
              const point p = line.mid + double(side) * (line.reach * double(j) / double(o.bisector_samples)) * line.left;
              if (w.field.area() > 0 && !w.field.contains(p)) continue;  // the UGV stays in the field
              long score = 0;
              double near = std::numeric_limits<double>::infinity();
              for (const auto& q : gap) {
                const double d2 = distance_squared(p, q);
                score += d2 <= rs2;
                near = std::min(near, d2);
              }
              if (score > best_score || (score == best_score && score == 0 && near < best_gap))
                best_score = score, best_gap = near, bp = p, ba = a, bb = b;
            }
        }
        if (ba == no_node) { give_up(); break; }  // no bisector point inside the field
        blind = best_score > 0 ? 0 : blind + 1;
        move_to(u, bp);
        add_node(bp);
        ++res.trials, ++added_here;
        const node_id c = node_id(w.num_nodes() - 1);
        const bool gone = keep(patch_step{bp, ba, bb, false, u, rep.beta1}, c);
        if (gone) break;
        const long f = detail::follow_hole(rep, known);
        cycle = rep.cycles[std::size_t(f)];
        learn(cycle);
      }
      finish_hole();
      continue;
    }

    // Algorithm 10, lines 2-16, for this hole, in rounds over its boundary (Fig. 4.10).
    bool gone = false;
    while (!gone && res.reason.empty()) {
      std::vector<std::pair<node_id, node_id>> stack;
      for (std::size_t k = cycle.size(); k-- > 0;) stack.emplace_back(cycle[k], cycle[(k + 1) % cycle.size()]);
      std::size_t kept = 0;
      while (!stack.empty() && !gone && res.reason.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        const auto line = detail::bisector(w.positions[a], w.positions[b], o.reach * w.rc);
        // Try one side, then the other; a side is valid when the new node hears only the hole's nodes.
        // When neither is, the side where it hears strictly fewer other nodes is taken (nearer the hole).
        long score[2] = {-1, -1};
        int chosen = 0;
        for (int k = 0; k < 3 && !chosen; ++k) {
          const int side = k == 2 ? (score[0] < score[1] ? 1 : -1) : (k == 0 ? 1 : -1);
          if (k == 2 && score[0] == score[1]) break;  // no side is nearer the hole: skip the edge
          if (res.trials >= o.max_trials) { res.reason = "trial limit"; break; }
          if (res.added >= o.max_added) { res.reason = "node limit"; break; }
          const point p = line.mid + double(side) * line.reach * line.left;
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
          const patch_step st{p, a, b, false, u, rep.beta1};
          if (others > 0 && k < 2) {
            remove_last();  // not a boundary node of this hole: take the node back
            res.steps.push_back(st);
            continue;
          }
          chosen = side;
          ++kept;
          gone = keep(st, c);
        }
      }
      if (gone || !res.reason.empty()) break;
      if (kept == 0) {  // a whole round without a placement: give up on this hole
        give_up();
        break;
      }
      // A new round from the newly identified hole.
      const long f = detail::follow_hole(rep, known);
      if (f < 0) break;
      cycle = rep.cycles[std::size_t(f)];
      learn(cycle);
    }
    finish_hole();
  }
  if (decentralized && !fresh) rep = detect_all();  // the final check, over the network
  res.holes_after = rep.beta1;
  const auto t = coverage_ground_truth(w);
  res.truth_holes_after = t.holes.size();
  res.uncovered_after = t.hole_area;
  // Complete: no Rips hole left, or (survey) every one left was measured covered.
  std::size_t open_after = 0;
  if (survey)
    for (const auto& c : rep.cycles) open_after += !measured.count(detail::sorted_nodes(c)) && !detail::uncovered_inside(w, c, detail::ranged_nodes(w, c), lattice).empty();
  res.complete = survey ? open_after == 0 : rep.beta1 == 0;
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
