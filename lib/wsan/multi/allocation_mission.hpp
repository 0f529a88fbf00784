// wsan/multi/allocation_mission.hpp — many UGVs serving many destinations (dissertation §4.2.3, Fig. 7.8): the
// WSAN-aided greedy allocation (Algorithm 8, wsan/multi/greedy_allocation.hpp) or the simple allocation, with
// the UGVs actually travelling and claiming again after every served task; and the cost matrices that the
// exact optimum (wsan/multi/task_allocation.hpp) and the genetic allocator (baselines/) are computed on.
//
// Decisions, where the seed is loose (each tested in tests/test_allocation_mission.cpp):
// - A task is one destination node (the scenario's targets; for an event cluster, its leader). Its hop map
//   is computed by running Algorithm 7 (wsan/multi/hop_maps.hpp) once; those messages are counted.
// - Radio is much faster than the UGVs: each allocation round (the node program of Algorithm 8, under the
//   rounds driver or the asynchronous simulator) runs to quiescence while the UGVs stand still. A round
//   runs at the start and after every served task, with the UGVs at their current nodes (a UGV talks to
//   the nearest alive node within r_c). Claims are soft state: every round starts from empty map_c.
// - In a round a UGV already travelling claims its own task first, with its remaining hop distance, and
//   keeps it unless a UGV nearer in hops claims it (then it re-claims from where it stands). A UGV that
//   arrives serves the task and floods `served(T)` (one broadcast per alive node, counted).
// - Simple allocation (§7: "each UGV will just converge to the nearest destination without checking if any
//   other UGV is heading towards the same destination"): no claims; a UGV heads for the nearest unserved
//   task in hops and re-targets only when the served flood tells it its task is done.
// - Travel: `hops` moves a UGV node to node down the task's levels (to the lowest-id lower neighbour, as
//   Algorithm 3's base nodes), straight between nodes, at `speed`; `controller` runs Algorithm 3's
//   listener-ring controller (wsan/navigation/ugv_control.hpp) for each leg and follows its trajectory. A leg abandoned
//   midway is paid for up to where the UGV turned.
#pragma once

#include <algorithm>  // std::min, std::find
#include <cmath>      // std::sqrt
#include <cstdint>    // std::uint64_t
#include <limits>     // std::numeric_limits
#include <stdexcept>  // std::invalid_argument
#include <string>     // std::string
#include <vector>     // std::vector

#include "wsan/multi/greedy_allocation.hpp"
#include "wsan/multi/hop_maps.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/run/event_sim.hpp"
#include "wsan/run/rounds.hpp"
#include "wsan/navigation/ugv_control.hpp"
#include "wsan/core/world.hpp"

namespace wsan {

enum class travel_model { hops, controller };
enum class allocation_policy { greedy, simple };
inline const char* to_string(travel_model t) { return t == travel_model::hops ? "hops" : "controller"; }
inline const char* to_string(allocation_policy p) { return p == allocation_policy::greedy ? "greedy" : "simple"; }

struct allocation_mission_options {
  allocation_policy policy = allocation_policy::greedy;
  travel_model travel = travel_model::hops;
  bool async = false;          ///< allocation rounds under the asynchronous simulator (else synchronous rounds)
  async_options async_radio{};  ///< delays, loss and seed of the asynchronous rounds (the seed advances per round)
  mission_options motion{};    ///< the controller's settings (travel = controller)
  double speed = 1.0;          ///< distance per unit of time
  std::size_t max_rounds = 100'000;  ///< allocation rounds (a guard; a mission needs at most one per task + 1)
};

/// What one allocation round decided.
struct allocation_round {
  double time = 0;
  std::size_t open = 0;             ///< unserved tasks
  std::vector<task_id> targets;     ///< per UGV (no_node: idle)
  std::vector<node_id> at;          ///< per UGV, the node it talked to
  std::uint64_t messages = 0;
};

struct allocation_mission_result {
  bool complete = false;
  std::string reason;                         ///< "complete", "unreachable: ...", "navigation failed: ..."
  double total_distance = 0, makespan = 0;
  std::vector<std::vector<task_id>> served;   ///< per UGV, the tasks it served in order
  std::vector<double> distance;               ///< per UGV
  std::vector<std::vector<point>> paths;      ///< per UGV, the polyline it travelled
  std::uint64_t hop_map_messages = 0, claim_messages = 0, served_messages = 0;
  std::size_t retargets = 0;                  ///< legs abandoned midway (a lost claim, or a task served by another)
  std::vector<allocation_round> rounds;
  std::uint64_t messages() const { return hop_map_messages + claim_messages + served_messages; }
};

namespace detail {
/// A polyline with arc lengths, walked from its start.
struct leg {
  std::vector<point> pts;
  std::vector<double> at;  ///< cumulative length at each point
  double walked = 0;
  double length() const { return at.empty() ? 0 : at.back(); }
  double remaining() const { return length() - walked; }
  static leg through(std::vector<point> p) {
    leg l;
    l.pts = std::move(p);
    l.at.assign(l.pts.size(), 0.0);
    for (std::size_t i = 1; i < l.pts.size(); ++i) l.at[i] = l.at[i - 1] + distance(l.pts[i - 1], l.pts[i]);
    return l;
  }
  /// The point at arc length s, and the index of the last vertex at or before it.
  point position(double s, std::size_t* last = nullptr) const {
    if (pts.empty()) return point::Zero();
    std::size_t i = 0;
    while (i + 1 < pts.size() && at[i + 1] <= s) ++i;
    if (last) *last = i;
    if (i + 1 >= pts.size()) return pts.back();
    const double seg = at[i + 1] - at[i], f = seg > 0 ? (s - at[i]) / seg : 0.0;
    return pts[i] + f * (pts[i + 1] - pts[i]);
  }
};

/// The nodes from v down `levels` to level 0 (to the lowest-id lower neighbour each time).
inline std::vector<node_id> descent(const graph& g, std::span<const level> levels, node_id v) {
  if (levels[v] == unreached) throw std::invalid_argument("allocation: node " + std::to_string(v) + " has no hop distance to the task");
  std::vector<node_id> path{v};
  while (levels[path.back()] > 0) {
    node_id next = no_node;
    for (node_id u : g.neighbours(path.back()))
      if (levels[u] == levels[path.back()] - 1) { next = u; break; }
    if (next == no_node) throw std::logic_error("allocation: levels are not BFS levels");
    path.push_back(next);
  }
  return path;
}

/// The alive node nearest to p within r (no_node: none).
inline node_id nearest_alive(const world& w, point p, double r) {
  node_id best = no_node;
  double bd = r * r;
  for (node_id v = 0; v < w.num_nodes(); ++v) {
    if (w.is_dead(v)) continue;
    const double d = distance_squared(p, w.positions[v]);
    if (d <= bd && (best == no_node || d < bd)) best = v, bd = d;
  }
  return best;
}
}  // namespace detail

/// Cost matrices for sequential service: start[r][j] from UGV r's start to task j, between[i][j] from
/// task i to task j. `euclidean`: straight lines (an omniscient planner with coordinates; a lower bound on
/// any travel). `descent`: the hop model's own paths (UGV r first goes to its nearest node), so the exact
/// optimum on it is the best any allocation can do with hop-model travel.
enum class cost_metric { euclidean, descent };
struct cost_matrices {
  std::vector<std::vector<double>> start, between;
};
inline cost_matrices allocation_costs(const world& w, std::span<const node_id> tasks, std::span<const point> starts, cost_metric m) {
  if (!w.has_positions() || w.num_nodes() == 0) throw std::invalid_argument("allocation: the world needs node positions");
  for (node_id t : tasks)
    if (t >= w.num_nodes()) throw std::invalid_argument("allocation: task node " + std::to_string(t) + " is not in the network");
  cost_matrices c;
  const std::size_t M = tasks.size();
  c.start.assign(starts.size(), std::vector<double>(M, 0));
  c.between.assign(M, std::vector<double>(M, 0));
  if (m == cost_metric::euclidean) {
    for (std::size_t r = 0; r < starts.size(); ++r)
      for (std::size_t j = 0; j < M; ++j) c.start[r][j] = distance(starts[r], w.positions[tasks[j]]);
    for (std::size_t i = 0; i < M; ++i)
      for (std::size_t j = 0; j < M; ++j) c.between[i][j] = distance(w.positions[tasks[i]], w.positions[tasks[j]]);
    return c;
  }
  auto path_length = [&](point from, node_id v, std::span<const level> lv) {
    const auto p = detail::descent(w.comm, lv, v);
    double d = distance(from, w.positions[v]);
    for (std::size_t k = 1; k < p.size(); ++k) d += distance(w.positions[p[k - 1]], w.positions[p[k]]);
    return d;
  };
  for (std::size_t j = 0; j < M; ++j) {
    const auto lv = centralized_levels(w.comm, std::vector<node_id>{tasks[j]}, w.dead);
    for (std::size_t r = 0; r < starts.size(); ++r) {
      const node_id a = detail::nearest_alive(w, starts[r], w.rc);
      if (a == no_node) throw std::invalid_argument("allocation: UGV " + std::to_string(r) + " is out of range of every alive node");
      c.start[r][j] = path_length(starts[r], a, lv);
    }
    for (std::size_t i = 0; i < M; ++i) c.between[i][j] = path_length(w.positions[tasks[i]], tasks[i], lv);
  }
  return c;
}

/// The total cost of routes (per UGV, task indices in order) on cost matrices.
inline double route_cost(const cost_matrices& c, const std::vector<std::vector<std::size_t>>& routes) {
  double total = 0;
  for (std::size_t r = 0; r < routes.size(); ++r)
    for (std::size_t k = 0; k < routes[r].size(); ++k)
      total += k == 0 ? c.start.at(r).at(routes[r][0]) : c.between.at(routes[r][k - 1]).at(routes[r][k]);
  return total;
}

/// Runs the mission: UGVs start at `starts` (points), tasks are destination nodes. Needs positions.
inline allocation_mission_result run_allocation_mission(const world& w, std::span<const node_id> tasks, std::span<const point> starts,
                                                        const allocation_mission_options& o = {}) {
  if (!w.has_positions() || w.num_nodes() == 0) throw std::invalid_argument("allocation mission: the world needs node positions");
  if (starts.empty()) throw std::invalid_argument("allocation mission: no UGV");
  if (tasks.empty()) throw std::invalid_argument("allocation mission: no task");
  if (!(o.speed > 0) || !(o.speed < 1e300)) throw std::invalid_argument("allocation mission: speed must be > 0 and finite");
  const std::size_t n = w.num_nodes(), N = starts.size();
  std::vector<task_id> all(tasks.begin(), tasks.end());
  for (std::size_t j = 0; j < all.size(); ++j) {
    if (all[j] >= n) throw std::invalid_argument("allocation mission: task node " + std::to_string(all[j]) + " is not in the network");
    if (w.is_dead(all[j])) throw std::invalid_argument("allocation mission: task node " + std::to_string(all[j]) + " is dead");
    for (std::size_t k = 0; k < j; ++k)
      if (all[k] == all[j]) throw std::invalid_argument("allocation mission: task node " + std::to_string(all[j]) + " is listed twice");
  }
  for (node_id v = 0; v < n; ++v)
    if (w.is_dead(v)) throw std::invalid_argument("allocation mission: dead nodes are not supported (node " + std::to_string(v) + ")");

  allocation_mission_result res;
  // Algorithm 7: every task node starts its hop count; the maps are the nodes' final states.
  std::vector<task_id> starts_at(n, no_node);
  for (task_id t : all) starts_at[t] = t;
  const hop_maps hm(starts_at);
  message_counter hm_count(n);
  round_driver<hop_maps, message_counter> hd(w.comm, hm, hm_count);
  if (!hd.run(4 * n + 16).quiescent) throw std::logic_error("allocation mission: hop maps did not converge");
  const std::vector<hop_map> maps = hd.states();
  res.hop_map_messages = hm_count.messages();
  std::vector<std::vector<level>> levels(n);  // levels[t] for task nodes only
  for (task_id t : all) {
    levels[t].assign(n, unreached);
    for (node_id v = 0; v < n; ++v) levels[t][v] = maps[v].get(t);
  }

  std::vector<point> pos(starts.begin(), starts.end());
  std::vector<task_id> target(N, no_node);
  std::vector<detail::leg> legs(N);
  res.served.assign(N, {});
  res.distance.assign(N, 0.0);
  res.paths.assign(N, {});
  for (std::size_t i = 0; i < N; ++i) res.paths[i].push_back(pos[i]);
  std::vector<task_id> open = all;
  double now = 0;
  std::uint64_t round_seed = o.async_radio.seed;

  auto plan_leg = [&](std::size_t i, node_id at) -> bool {
    const auto& lv = levels[target[i]];
    if (o.travel == travel_model::hops) {
      std::vector<point> p{pos[i]};
      for (node_id v : detail::descent(w.comm, lv, at)) p.push_back(w.positions[v]);
      legs[i] = detail::leg::through(std::move(p));
      return true;
    }
    const auto plan = centralized_plan(w.comm, lv, at);
    mission_options mo = o.motion;
    if (mo.rc == 0) mo.rc = w.rc;
    const auto m = run_mission(w.positions, plan, pos[i], mo);
    if (!m.reached) {
      res.reason = "navigation failed: UGV " + std::to_string(i) + " to task " + std::to_string(target[i]) + " (" + m.reason + ")";
      return false;
    }
    std::vector<point> p{pos[i]};
    p.insert(p.end(), m.trajectory.begin(), m.trajectory.end());
    legs[i] = detail::leg::through(std::move(p));
    return true;
  };

  while (!open.empty()) {
    if (res.rounds.size() >= o.max_rounds) { res.reason = "round limit"; break; }
    allocation_round rd;
    rd.time = now;
    rd.open = open.size();
    rd.at.assign(N, no_node);
    for (std::size_t i = 0; i < N; ++i) {
      rd.at[i] = detail::nearest_alive(w, pos[i], w.rc);
      if (rd.at[i] == no_node) throw std::invalid_argument("allocation mission: UGV " + std::to_string(i) + " is out of range of every alive node");
    }
    std::vector<task_id> next = target;
    if (o.policy == allocation_policy::greedy) {
      auto e = w.comm.edge_list();
      for (std::size_t i = 0; i < N; ++i) e.emplace_back(rd.at[i], node_id(n + i));
      const graph full = graph::from_edges(n + N, e);
      const greedy_allocation prog(maps, rd.at, open, w.comm, target);
      message_counter count(n + N);
      std::vector<greedy_allocation::state> st;
      if (o.async) {
        async_options ao = o.async_radio;
        ao.seed = round_seed++;
        event_simulator<greedy_allocation, message_counter> sim(full, prog, ao, count);
        if (!sim.run(std::uint64_t(1) << 32).quiescent) throw std::logic_error("allocation mission: an allocation round did not end");
        st = sim.states();
      } else {
        round_driver<greedy_allocation, message_counter> rdv(full, prog, count);
        if (!rdv.run(1'000'000).quiescent) throw std::logic_error("allocation mission: an allocation round did not end");
        st = rdv.states();
      }
      for (std::size_t i = 0; i < N; ++i) next[i] = st[n + i].target;
      rd.messages = count.messages();
      res.claim_messages += rd.messages;
    } else {
      for (std::size_t i = 0; i < N; ++i) {
        if (next[i] != no_node) continue;
        level bh = unreached;
        for (task_id t : open) {
          const level h = maps[rd.at[i]].get(t);
          if (h < bh) bh = h, next[i] = t;  // open is ascending: ties go to the lower id
        }
      }
    }
    rd.targets = next;
    res.rounds.push_back(rd);
    for (std::size_t i = 0; i < N; ++i) {
      if (next[i] == target[i] && (target[i] == no_node || legs[i].remaining() > 0)) continue;
      if (target[i] != no_node && legs[i].walked > 0 && next[i] != target[i]) ++res.retargets;
      target[i] = next[i];
      legs[i] = {};
      if (target[i] != no_node && !plan_leg(i, rd.at[i])) return res;
    }
    // Walk until the next arrival.
    double dt = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < N; ++i)
      if (target[i] != no_node) dt = std::min(dt, legs[i].remaining() / o.speed);
    if (dt == std::numeric_limits<double>::infinity()) {
      res.reason = "unreachable: no UGV can reach the " + std::to_string(open.size()) + " unserved task(s)";
      break;
    }
    now += dt;
    for (std::size_t i = 0; i < N; ++i) {
      if (target[i] == no_node) continue;
      auto& l = legs[i];
      const double before = l.walked;
      l.walked = std::min(l.length(), l.walked + dt * o.speed);
      std::size_t a = 0, b = 0;
      l.position(before, &a);
      pos[i] = l.position(l.walked, &b);
      for (std::size_t k = a + 1; k <= b; ++k) res.paths[i].push_back(l.pts[k]);
      if (distance_squared(res.paths[i].back(), pos[i]) > 0) res.paths[i].push_back(pos[i]);
      res.distance[i] += l.walked - before;
    }
    for (std::size_t i = 0; i < N; ++i) {
      if (target[i] == no_node || legs[i].remaining() > 1e-9) continue;
      const task_id t = target[i];
      target[i] = no_node;
      legs[i] = {};
      auto it = std::find(open.begin(), open.end(), t);
      if (it == open.end()) continue;  // served a moment ago by another UGV (simple allocation)
      open.erase(it);
      res.served[i].push_back(t);
      res.served_messages += n;  // the served(T) flood: one broadcast per alive node
      res.makespan = now;
    }
    for (std::size_t i = 0; i < N; ++i)  // the flood tells UGVs heading for a served task
      if (target[i] != no_node && std::find(open.begin(), open.end(), target[i]) == open.end()) {
        ++res.retargets;
        target[i] = no_node;
        legs[i] = {};
      }
  }
  for (double d : res.distance) res.total_distance += d;
  res.complete = open.empty();
  if (res.complete) res.reason = "complete";
  return res;
}

}  // namespace wsan
