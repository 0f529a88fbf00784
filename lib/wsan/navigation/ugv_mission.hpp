// wsan/navigation/ugv_mission.hpp — one distributed navigation mission (Algorithm 5, §4.1.2.2 and §7): the protocol
// of ugv_protocol.hpp runs under a driver (synchronous rounds or the event simulator) with the UGV as a
// mobile node whose radio reaches the nodes within r_c of its body; between communication phases the
// world moves the body through the field of the actuators that are on, reading the listener ring.
//
// Failures, as §7 simulates them: with `dead_fraction` p, each node is doomed with probability p and
// fails at the moment it is switched on as an actuator ("the node failure(s) should happen after nodes
// A, B and C are chosen"); from then on it is dead and answers nothing. The UGV keeps going with the
// surviving actuators of a triplet; when none survives it asks for another B from the same spot
// (ugv_protocol.hpp). Nodes dead in the scenario (world::dead) never run at all.
//
// Backtracking (protocol_options::backtracking): when the program asks for it, the world drives the body
// straight back to the previous spot (odometry; costed in the path length) and reports moved_back.
#pragma once

#include <algorithm>  // std::min
#include <cmath>      // std::atan2, std::floor
#include <map>        // std::map
#include <stdexcept>  // std::logic_error, std::invalid_argument
#include <string>     // std::string
#include <vector>     // std::vector

#include "wsan/core/random.hpp"
#include "wsan/run/event_sim.hpp"
#include "wsan/run/observer.hpp"
#include "wsan/run/rounds.hpp"
#include "wsan/navigation/ugv_control.hpp"
#include "wsan/navigation/ugv_protocol.hpp"
#include "wsan/core/world.hpp"

namespace wsan {

struct distributed_mission_options {
  mission_options motion;      ///< ring, signal, readings, step, actuators (3 or 1), seed
  protocol_options protocol;   ///< waits, retries, assist rule, backtracking (its `actuators` is taken from motion)
  enum class radio { rounds, async } driver = radio::async;
  async_options async{};       ///< the event simulator's delays and loss (driver = async)
  double dead_fraction = 0;    ///< probability that a node fails when it is switched on as an actuator
  double time_per_step = 1;    ///< simulated time a navigation step takes (async: timers keep running)
  std::uint64_t max_events_per_phase = 10'000'000;

  void validate() const {
    motion.ring.validate();
    motion.signal.validate();
    motion.reading.validate();
    if (!(motion.step > 0)) throw std::invalid_argument("mission: step must be > 0");
    if (motion.actuators != 1 && motion.actuators != 3) throw std::invalid_argument("mission: actuators must be 1 or 3");
    protocol_options p = protocol;
    p.actuators = motion.actuators;
    p.validate();
    if (!(dead_fraction >= 0 && dead_fraction <= 1)) throw std::invalid_argument("mission: dead fraction must be in [0, 1]");
    if (!(time_per_step >= 0)) throw std::invalid_argument("mission: time per step must be >= 0");
  }
};

namespace detail {
/// Nodes bucketed by square cells of side r_c: the candidates within r_c of a point are in its 3×3 cells.
class cell_index {
public:
  cell_index(std::span<const point> pts, double cell) : cell_(cell) {
    if (pts.empty() || !(cell > 0)) return;
    lo_ = hi_ = pts[0];
    for (const point& p : pts) lo_ = lo_.cwiseMin(p), hi_ = hi_.cwiseMax(p);
    nx_ = std::size_t((hi_.x() - lo_.x()) / cell_) + 1;
    ny_ = std::size_t((hi_.y() - lo_.y()) / cell_) + 1;
    start_.assign(nx_ * ny_ + 1, 0);
    for (const point& p : pts) ++start_[cell_of(p) + 1];
    for (std::size_t i = 0; i + 1 < start_.size(); ++i) start_[i + 1] += start_[i];
    ids_.resize(pts.size());
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (node_id v = 0; v < pts.size(); ++v) ids_[fill[cell_of(pts[v])]++] = v;
  }
  /// Appends every node whose cell touches the 3×3 block around p.
  void near(const point& p, std::vector<node_id>& out) const {
    if (ids_.empty()) return;
    const long cx = long(std::floor((p.x() - lo_.x()) / cell_)), cy = long(std::floor((p.y() - lo_.y()) / cell_));
    for (long y = cy - 1; y <= cy + 1; ++y)
      for (long x = cx - 1; x <= cx + 1; ++x) {
        if (x < 0 || y < 0 || x >= long(nx_) || y >= long(ny_)) continue;
        const std::size_t c = std::size_t(y) * nx_ + std::size_t(x);
        out.insert(out.end(), ids_.begin() + std::ptrdiff_t(start_[c]), ids_.begin() + std::ptrdiff_t(start_[c + 1]));
      }
  }

private:
  std::size_t cell_of(const point& p) const {
    const std::size_t x = std::min(nx_ - 1, std::size_t((p.x() - lo_.x()) / cell_));
    const std::size_t y = std::min(ny_ - 1, std::size_t((p.y() - lo_.y()) / cell_));
    return y * nx_ + x;
  }
  double cell_;
  point lo_{0, 0}, hi_{0, 0};
  std::size_t nx_ = 0, ny_ = 0;
  std::vector<std::size_t> start_;
  std::vector<node_id> ids_;
};

template <class Driver>
void run_driver(Driver& d, std::uint64_t max_events) {
  if constexpr (requires { d.pending(); }) d.run(max_events);  // event simulator: events
  else d.run(d.round() + max_events);                          // rounds: rounds
}

template <class Driver>
mission_result drive_distributed(Driver& d, const world& w, const graph& net, point start,
                                 const distributed_mission_options& o, point_mass& ugv, message_counter& count) {
  using phase = distributed_navigation::ugv_phase;
  const node_id u = node_id(net.num_nodes());
  mission_result r;
  rng doom(rng::derive(o.motion.seed, 0xD00Du)), noise(rng::derive(o.motion.seed, 0x5E45u));
  std::vector<char> doomed(net.num_nodes(), 0);
  if (o.dead_fraction > 0)
    for (auto& x : doomed) x = doom.bernoulli(o.dead_fraction);
  std::vector<point> spots{start};
  const double rc2 = w.rc * w.rc;
  const cell_index cells(w.positions, w.rc);
  d.set_mobile_node(u, [&](node_id v) { return distance_squared(ugv.position, w.positions[v]) <= rc2; },
                    [&](std::vector<node_id>& out) { cells.near(ugv.position, out); });
  auto inject = [&](navigation_message::kind k, std::size_t steps_taken, frequency heard = 0) {
    navigation_message m;
    m.what = k;
    m.freq = heard;
    if constexpr (requires { d.pending(); }) d.inject(u, m, o.time_per_step * double(steps_taken));
    else d.inject(u, m);
  };
  for (;;) {
    run_driver(d, o.max_events_per_phase);
    for (const auto& [key, amp] : std::map(d.actuators()))  // failures after the choice
      if (doomed[key.first] && d.alive(key.first)) { d.crash_now(key.first); ++r.failures; }
    const auto& s = d.state_of(u);
    if (s.phase == phase::done) { r.reason = "reached"; break; }
    if (s.phase == phase::failed) { r.reason = to_string(s.why); break; }
    if (s.phase == phase::backtracking) {
      spots.pop_back();
      if (spots.empty()) throw std::logic_error("mission: backtracking past the start");
      const point back = spots.back();
      const double len = distance(ugv.position, back);
      if (len > 0) ugv.step(std::atan2(back.y() - ugv.position.y(), back.x() - ugv.position.x()), len);
      ++r.backtracks;
      inject(navigation_message::kind::moved_back, 0);
      continue;
    }
    if (s.phase != phase::navigating) {
      bool budget_spent = true;  // the rounds driver cannot tell; the event simulator can
      if constexpr (requires { d.pending(); }) budget_spent = d.pending() > 0;
      if (budget_spent)  // e.g. --dead-fraction 1 with --retries 10000000: the retries outlast the budget
        throw std::runtime_error("mission: a communication phase did not end within max_events_per_phase=" + std::to_string(o.max_events_per_phase) +
                                 " (retries to dead or unreachable nodes can outlast it; lower the retries)");
      throw std::logic_error("mission: the protocol stopped in a communication phase with nothing left to do (a deadlock; report it)");
    }
    r.triplets.push_back({s.a, s.b, s.c});
    std::vector<actuator> active;
    for (const auto& [key, amp] : d.actuators()) active.push_back({w.positions[key.first], amp, key.second});
    if (active.empty()) { inject(navigation_message::kind::no_signal, 0); continue; }
    if (o.motion.drop_node_at_start && r.phases == 0 && s.a == no_node && o.motion.actuators == 3)
      active.push_back({start, 1.0, 0});  // the seed's degree-one remedy: the node dropped at the start acts as A
    mission_options motion = o.motion;
    if (!(motion.rc > 0)) motion.rc = w.rc;
    active = detail::phase_actuators(std::move(active), motion);
    ++r.phases;
    const std::size_t before = r.steps;
    if (!detail::descend_to_minimum(ugv, active, o.motion, noise, r.steps)) { r.reason = "no_minimum"; break; }
    r.minima.push_back(ugv.position);
    spots.push_back(ugv.position);
    frequency heard = 0;  // the frequencies sounding at the stop (a sensor reading, not a coordinate)
    for (const auto& [key, amp] : d.actuators()) heard = frequency(heard | (1u << key.second));
    inject(navigation_message::kind::at_minimum, r.steps - before, heard);
  }
  run_driver(d, o.max_events_per_phase);  // let the last switch-off be delivered
  r.reached = r.reason == "reached";
  r.messages = count.messages();
  detail::finish_metrics(r, ugv, start);
  return r;
}
}  // namespace detail

/// One mission of the UGV from `start` under Algorithm 5. `levels` are the nodes' levels (Algorithm 2's
/// result; each node knows only its own). Throws std::invalid_argument on a world without positions or
/// on bad options.
inline mission_result run_distributed_mission(const world& w, std::span<const level> levels, point start,
                                              const distributed_mission_options& opt) {
  opt.validate();
  if (!w.has_positions() || w.positions.size() != w.num_nodes()) throw std::invalid_argument("mission: the world has no node positions");
  if (levels.size() != w.num_nodes()) throw std::invalid_argument("mission: one level per node expected");
  protocol_options po = opt.protocol;
  po.actuators = opt.motion.actuators;
  const graph g1 = w.comm.with_isolated_vertices(1);  // the UGV is node n
  const node_id u = node_id(w.num_nodes());
  const distributed_navigation prog(w.comm, levels, u, po);
  std::vector<char> dead(w.dead.begin(), w.dead.end());
  dead.resize(g1.num_nodes(), 0);
  dead[u] = 0;
  message_counter count(g1.num_nodes());
  point_mass ugv(start);
  if (opt.driver == distributed_mission_options::radio::rounds) {
    round_driver<distributed_navigation, message_counter> d(g1, prog, count);
    d.set_dead(dead);
    return detail::drive_distributed(d, w, w.comm, start, opt, ugv, count);
  }
  event_simulator<distributed_navigation, message_counter> d(g1, prog, opt.async, count);
  d.set_dead(dead);
  return detail::drive_distributed(d, w, w.comm, start, opt, ugv, count);
}

}  // namespace wsan
