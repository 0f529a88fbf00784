// wsan/navigation/ugv_control.hpp — UGV control through actuator triplets (dissertation §4.1.2). This header holds
// the centralized control of Algorithm 3 and the mission loop shared by the controllers; the
// distributed protocol of Algorithm 5 is a node program (ugv_protocol.hpp) run by ugv_mission.hpp.
//   Algorithm 3: base nodes baseNode[L] form a descending chain from the UGV's initial node p (level l)
//   to a level-0 node; assistNode[L] is another neighbour of baseNode[L]. Step L switches on
//   (A, B, C) = (assistNode[L], baseNode[L], baseNode[L−1]) and moves the UGV to the local minimum.
// Decisions, each tested:
// - "Arbitrary" choices take the lowest node id, so a plan is a pure function of the network.
// - The assist node is a common neighbour of B and C when one exists (see assist_rule): a flaw of the
//   printed rule, found by test, fixed without coordinates.
// - Degree one (baseNode[L] has no neighbour besides baseNode[L−1]): the step runs with two actuators,
//   B and C. Their field's minimum lies on segment BC, within r_c of both, so descent is preserved;
//   the seed's remedy (dropping a node at the start, mission_options::drop_node_at_start) is offered
//   and tested, but this controller does not need it.
// - A step ends at a local minimum (the listener ring's test) or after `max_steps_per_phase` moves,
//   which fails the mission with reason "no_minimum".
#pragma once

#include <algorithm>  // std::min
#include <array>      // std::array
#include <cmath>      // std::cos, std::sin
#include <optional>   // std::optional
#include <stdexcept>  // std::invalid_argument
#include <string>     // std::string
#include <vector>     // std::vector

#include "wsan/levels/level_assignment.hpp"
#include "wsan/navigation/listener_ring.hpp"
#include "wsan/navigation/potential_field.hpp"
#include "wsan/core/topology.hpp"
#include "wsan/navigation/ugv_body.hpp"

namespace wsan {

/// One actuator triplet; `a` is no_node in the degree-one case.
struct triplet {
  node_id a = no_node, b = no_node, c = no_node;
  friend bool operator==(const triplet&, const triplet&) = default;
};

/// How the assist node A is chosen among B's neighbours other than C.
///   any_neighbour: Algorithm 3, line 13, as printed.
///   common_neighbour (default): prefer a neighbour of both B and C. Then all three sides of ABC are
///   <= r_c, so the field's minimum (inside the triangle) is strictly inside every actuator's range with a
///   margin, and the discrete controller's stop — which is only *near* the minimum — stays in range too.
///   With any neighbour, A may sit opposite C (|AC| = 2 r_c): the minimum is then exactly r_c from C, and
///   the discrete stop lands outside C's range (test Algorithm3.TheSeedsAssistRuleCanStrandTheUgvOutOfRange).
///   Coordinate-free: it needs only neighbour lists.
enum class assist_rule { any_neighbour, common_neighbour };

/// Algorithm 3, lines 1–16: the plan from initial node p. Empty when p is a target. Throws
/// std::invalid_argument when p has no level (not connected to a target).
inline std::vector<triplet> centralized_plan(const graph& g, std::span<const level> levels, node_id p,
                                             assist_rule rule = assist_rule::common_neighbour) {
  if (p >= g.num_nodes()) throw std::invalid_argument("centralized_plan: no node " + std::to_string(p));
  if (levels[p] == unreached) throw std::invalid_argument("centralized_plan: node " + std::to_string(p) + " has no level (Assumption 7)");
  std::vector<node_id> base{p};
  while (levels[base.back()] > 0) {
    node_id next = no_node;
    for (node_id v : g.neighbours(base.back()))  // sorted: the first lower-level neighbour has the lowest id
      if (levels[v] == levels[base.back()] - 1) { next = v; break; }
    if (next == no_node) throw std::logic_error("centralized_plan: levels are not BFS levels");
    base.push_back(next);
  }
  std::vector<triplet> plan;
  for (std::size_t i = 0; i + 1 < base.size(); ++i) {
    triplet t{no_node, base[i], base[i + 1]};
    if (rule == assist_rule::common_neighbour)
      for (node_id v : g.neighbours(base[i]))
        if (v != t.c && g.adjacent(v, t.c)) { t.a = v; break; }
    if (t.a == no_node)
      for (node_id v : g.neighbours(base[i]))
        if (v != t.c) { t.a = v; break; }
    plan.push_back(t);
  }
  return plan;
}

struct mission_options {
  /// 3: the triplets of the plan; 1: the one-actuator variant of §7 ("only finding and using the base
  /// nodes"): each phase actuates one base node, whose field's minimum is the node itself, ending on the
  /// level-0 node; one more phase than the three-actuator mission.
  unsigned actuators = 3;
  listener_ring ring{8, 1.0, 0.0};
  signal_model signal{};
  reading_model reading{};
  double step = 1.0;  ///< step length (the seed's simulation: ρ); <= ρ guarantees each phase ends (proofs/lemma_4_1.md)
  /// Amplitudes a of the actuators on frequencies f_0 (A), f_1 (B), f_2 (C) (Eq. 3.1).
  std::array<double, 3> amplitudes{1.0, 1.0, 1.0};
  /// Unequal amplitudes can move the minimum out of range (the seed's claim is refuted,
  /// proofs/lemma_4_1.md): `clamp` (default) clamps them per phase with clamp_amplitudes, `refuse` throws
  /// std::invalid_argument for a phase whose amplitudes are not admissible, `as_is` uses them unchecked.
  enum class amplitude_policy { clamp, refuse, as_is } policy = amplitude_policy::clamp;
  /// The seed's remedy for a degree-one start (§4.1.2.2): the UGV drops a node at its initial position,
  /// which acts as A in the first phase when B has no other neighbour than C.
  bool drop_node_at_start = false;
  double rc = 0;  ///< r_c, for the amplitude policy (needed only when the amplitudes differ)
  std::size_t max_steps_per_phase = 10'000;
  std::uint64_t seed = 1;
};

struct mission_result {
  bool reached = false;
  std::string reason;                ///< "reached", "no_minimum" (a phase hit max_steps_per_phase), or a
                                     ///< distributed failure: no_reply, no_lower_level_node, too_many_phases
  std::size_t phases = 0, steps = 0;
  double distance = 0;               ///< d: the path length
  double straight = 0;               ///< d′: start to end, straight
  double through_minima = 0;         ///< d*: start through each local minimum in turn
  std::vector<point> minima;         ///< where each phase stopped
  std::vector<triplet> triplets;
  std::vector<point> trajectory;
  std::uint64_t messages = 0;        ///< radio messages (a broadcast counts once); 0 for centralized control
  std::size_t failures = 0;          ///< actuators that failed after being chosen
  std::size_t backtracks = 0;        ///< returns to an earlier spot (backtracking option)
  double r1() const { return straight > 0 ? distance / straight : 0; }
  double r2() const { return through_minima > 0 ? distance / through_minima : 0; }
};

namespace detail {
/// The physics' view of one phase's actuators, with the amplitude policy applied.
inline std::vector<actuator> phase_actuators(std::vector<actuator> active, const mission_options& o) {
  const double rc = o.rc;
  for (auto& a : active) a.amplitude = o.amplitudes.at(a.freq);
  bool equal = true;
  for (const auto& a : active) equal = equal && a.amplitude == active.front().amplitude;
  if (equal || o.policy == mission_options::amplitude_policy::as_is || active.size() < 2) return active;
  if (!(rc > 0)) throw std::invalid_argument("mission: unequal amplitudes need mission_options::rc for the amplitude policy");
  if (o.policy == mission_options::amplitude_policy::clamp) return clamp_amplitudes(o.signal, std::move(active), rc);
  if (!minimum_within_range_of_all(o.signal, active, rc))
    throw std::invalid_argument("mission: these amplitudes put the potential's minimum out of r_c of an actuator (policy refuse)");
  return active;
}

/// One navigation phase: read the ring, step towards the least potential, until the centre listener is
/// the least (true) or `max_steps_per_phase` reads have passed (false). Adds the steps taken to `steps`.
inline bool descend_to_minimum(point_mass& ugv, std::span<const actuator> active, const mission_options& o, rng& noise,
                               std::size_t& steps) {
  for (std::size_t k = 0; k < o.max_steps_per_phase; ++k) {
    const auto d = read_ring(o.ring, o.signal, o.reading, active, ugv.position, ugv.heading, noise);
    if (d.local_minimum) return true;
    if (d.best == 0) continue;  // no usable reading this step: read again
    ugv.step(d.direction, o.step);
    ++steps;
  }
  return false;
}
/// d, d′, d* and the trajectory from the body and the recorded minima.
inline void finish_metrics(mission_result& r, const point_mass& ugv, point start) {
  r.distance = ugv.travelled;
  r.trajectory = ugv.trail;
  r.straight = wsan::distance(start, ugv.position);
  point from = start;
  for (const point& m : r.minima) { r.through_minima += wsan::distance(from, m); from = m; }
}
}  // namespace detail

/// Moves a point-mass UGV through the phases of `plan` (Algorithm 3, lines 17–24), reading the listener
/// ring at every step. Positions are ground truth (physics only).
inline mission_result run_mission(std::span<const point> positions, const std::vector<triplet>& plan, point start,
                                  const mission_options& o) {
  o.ring.validate();
  o.signal.validate();
  o.reading.validate();
  if (!(o.step > 0)) throw std::invalid_argument("mission: step must be > 0");
  if (o.actuators != 1 && o.actuators != 3) throw std::invalid_argument("mission: actuators must be 1 or 3");
  mission_result r;
  r.triplets = plan;
  rng noise(o.seed);
  point_mass ugv(start);
  std::vector<std::vector<actuator>> phases;
  if (o.actuators == 3) {
    for (const triplet& t : plan) {
      std::vector<actuator> active;
      if (t.a != no_node) active.push_back({positions[t.a], 1.0, 0});
      else if (o.drop_node_at_start && phases.empty()) active.push_back({start, 1.0, 0});  // the dropped node acts as A
      active.push_back({positions[t.b], 1.0, 1});
      active.push_back({positions[t.c], 1.0, 2});
      phases.push_back(std::move(active));
    }
  } else if (!plan.empty()) {
    for (const triplet& t : plan) phases.push_back({{positions[t.b], 1.0, 1}});
    phases.push_back({{positions[plan.back().c], 1.0, 1}});
  }
  for (const auto& planned : phases) {
    ++r.phases;
    const auto active = detail::phase_actuators(planned, o);
    if (!detail::descend_to_minimum(ugv, active, o, noise, r.steps)) { r.reason = "no_minimum"; break; }
    r.minima.push_back(ugv.position);
  }
  r.reached = r.reason.empty();
  if (r.reached) r.reason = "reached";
  detail::finish_metrics(r, ugv, start);
  return r;
}

}  // namespace wsan
