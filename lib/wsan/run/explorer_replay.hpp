// wsan/run/explorer_replay.hpp — an explorer path replayed through the ordinary event simulator
// (run/event_sim.hpp), the check that a counterexample is a run of the real driver.
#pragma once

#include <optional>   // std::optional
#include <span>       // std::span
#include <stdexcept>  // std::invalid_argument
#include <string>     // std::string
#include <utility>    // std::pair
#include <vector>     // std::vector

#include "wsan/core/program.hpp"
#include "wsan/run/event_sim.hpp"
#include "wsan/run/explorer_model.hpp"

namespace wsan {

/// Replays an explorer path through the ordinary event simulator: step k happens at time k + 1. A delivery or drop step is matched to the earliest
/// copy with the same (from, to, message) that was sent before it; copies no step consumes arrive after
/// the last step; crash steps become crash_at. Returns the simulator's node states after the last step.
/// Untimed paths without timers only (throws std::invalid_argument otherwise); duplicates are not
/// replayable this way (a simulator copy is sent once).
template <node_program P>
std::vector<typename P::state> replay_through_simulator(const graph& g, const P& p, std::span<const char> dead,
                                                        std::span<const explore_action<typename P::message>> path) {
  using A = explore_action<typename P::message>;
  struct slot { node_id from, to; typename P::message msg; bool drop; bool used = false; double at; };
  std::vector<slot> slots;
  std::vector<std::pair<node_id, double>> crashes;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const A& a = path[k];
    switch (a.what) {
      case A::kind::deliver: slots.push_back({a.from, a.to, a.msg, false, false, double(k + 1)}); break;
      case A::kind::drop: slots.push_back({a.from, a.to, a.msg, true, false, double(k + 1)}); break;
      case A::kind::crash: crashes.emplace_back(a.to, double(k + 1)); break;
      default: throw std::invalid_argument(std::string("replay through the simulator: cannot script a ") + a.name() + " step");
    }
  }
  const double after = double(path.size() + 1);
  null_observer obs;
  event_simulator<P> sim(g, p, {delay_model::fixed(1), 0, 1}, obs);
  sim.set_dead(dead);
  sim.set_delivery_oracle([&slots, after](node_id from, node_id to, const typename P::message& m, double now) -> std::optional<double> {
    for (auto& sl : slots)
      if (!sl.used && sl.at > now && sl.from == from && sl.to == to && sl.msg == m) {
        sl.used = true;
        if (sl.drop) return std::nullopt;
        return sl.at;
      }
    return after;  // not consumed by the path: still in flight at its end
  });
  for (const auto& [v, t] : crashes) sim.crash_at(v, t - 0.5);  // before the step's own time
  sim.run_until(double(path.size()) + 0.5);
  for (const auto& sl : slots)
    if (!sl.used) throw std::invalid_argument("replay through the simulator: a step's copy was never sent");
  return sim.states();
}

}  // namespace wsan
