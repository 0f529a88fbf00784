// wsan navigate — one UGV mission on a scenario: Algorithm 3 (centralized plan) or Algorithm 5 (the
// distributed protocol under a driver).
#include <cmath>
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "wsan/detail/atomic_file.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/core/scenario.hpp"
#include "wsan/navigation/ugv_control.hpp"
#include "wsan/navigation/ugv_mission.hpp"
#include "wsan/core/obstacles.hpp"
#include "wsan/core/random.hpp"
#include "wsan_baselines/one_beacon.hpp"
#include "wsan_baselines/ompl_path.hpp"

namespace wsan::cli {

namespace {
std::string id_or_none(node_id v) { return v == no_node ? std::string("none") : std::to_string(v); }
std::string level_or_none(const std::vector<level>& lv, node_id v) { return v == no_node ? std::string("none") : std::to_string(lv[v]); }
}  // namespace

int run_navigate(const navigate_args& a, const world* given, std::ostream& out) {
  const bool distributed = a.control == "distributed";
  const bool one_beacon = a.control == "one-beacon" || a.control == "one-beacon-early";
  if (!distributed && !one_beacon && a.control != "centralized")
    throw usage_error("--control: expected centralized, distributed, one-beacon or one-beacon-early");
  if (a.actuators != 3 && a.actuators != 1) throw usage_error("--actuators: expected 3 (triplets) or 1 (the one-actuator variant)");
  if (a.assist != "common" && a.assist != "any") throw usage_error("--assist: expected common or any");
  if (!distributed && (a.dead_fraction != 0 || a.loss != 0 || a.backtracking || a.base != "lowest" || a.end != "target"))
    throw usage_error("--dead-fraction, --loss, --backtracking, --base and --end need --control distributed");
  if (!(a.dead_fraction >= 0 && a.dead_fraction <= 1)) throw usage_error("--dead-fraction: expected a probability in [0, 1]");
  if (!(a.loss >= 0 && a.loss < 1)) throw usage_error("--loss: expected a probability in [0, 1)");
  if (a.loss != 0 && a.driver != "async") throw usage_error("--loss needs --driver async (the rounds driver is lossless)");
  if (!(a.step >= 0) || !std::isfinite(a.step)) throw usage_error("--step must be > 0 (or omitted for the ring radius)");
  if (!(a.ring_radius >= 0) || !std::isfinite(a.ring_radius)) throw usage_error("--ring-radius must be > 0 (or omitted for r_c/20)");
  scenario_options so;
  so.require_targets = true;
  const scenario sc = given ? checked_given(*given, so) : load_scenario_warning(a.scenario, so);
  const world& w = given ? *given : sc.w;
  require_positions_and_ugv(w, a.ugv, "navigate", scenario_source(given, a.scenario));
  mission_options o;
  detail::require_memory<usage_error>("--listeners " + std::to_string(a.listeners), 64.0 * double(a.listeners));  // positions, readings, potentials per listener
  o.ring = {a.listeners, a.ring_radius > 0 ? a.ring_radius : w.rc / 20, a.tolerance};
  o.step = a.step > 0 ? a.step : o.ring.radius;
  o.signal.exponent = a.exponent;
  o.signal.range = w.ra;
  o.reading = {a.noise, a.miss};
  o.seed = a.seed;
  o.actuators = a.actuators;
  o.rc = w.rc;
  o.drop_node_at_start = a.drop_node;
  if (a.amplitudes.size() != 3) throw usage_error("--amplitudes: expected three values a_A a_B a_C");
  for (std::size_t i = 0; i < 3; ++i) {
    if (!(a.amplitudes[i] > 0) || !std::isfinite(a.amplitudes[i])) throw usage_error("--amplitudes: each amplitude must be finite and > 0");
    o.amplitudes[i] = a.amplitudes[i];
  }
  o.policy = a.amplitude_policy == "refuse" ? mission_options::amplitude_policy::refuse
             : a.amplitude_policy == "as_is" ? mission_options::amplitude_policy::as_is
                                             : mission_options::amplitude_policy::clamp;
  try {
    o.ring.validate();
    o.signal.validate();
    o.reading.validate();
  } catch (const std::invalid_argument& e) {
    throw usage_error(e.what());
  }
  const auto lv = centralized_levels(w.comm, w.targets, w.dead);
  // The initial node p: the UGV's neighbour (within r_c) with the lowest level, ties to the lowest id.
  const auto around = w.ugv_neighbourhood(a.ugv);
  node_id p = no_node;
  for (node_id v : around)
    if (lv[v] != unreached && (p == no_node || lv[v] < lv[p])) p = v;
  if (p == no_node) throw std::runtime_error("navigate: no node within r_c of the UGV has a level (Assumption 7)");
  const point start = w.ugvs[a.ugv].position;
  const auto rule = a.assist == "common" ? assist_rule::common_neighbour : assist_rule::any_neighbour;
  mission_result r;
  if (distributed) {
    distributed_mission_options d;
    d.motion = o;
    d.protocol.assist = rule;
    d.protocol.backtracking = a.backtracking;
    d.protocol.base = a.base == "previous-c" ? protocol_options::base_rule::previous_c : protocol_options::base_rule::lowest_level;
    d.protocol.end_at_last_minimum = a.end == "minimum";
    d.protocol.max_retries = d.protocol.wake_retries = a.retries;
    d.driver = a.driver == "rounds" ? distributed_mission_options::radio::rounds : distributed_mission_options::radio::async;
    d.async.loss = a.loss;
    d.async.seed = rng::derive(a.seed, 0xA5);
    d.dead_fraction = a.dead_fraction;
    try {
      d.validate();
    } catch (const std::invalid_argument& e) {
      throw usage_error(e.what());
    }
    r = run_distributed_mission(w, lv, start, d);
  } else if (one_beacon) {
    baselines::one_beacon_options b;
    b.early_switch = a.control == "one-beacon-early";
    b.step = o.step;
    r = baselines::one_beacon_navigation(w, lv, start, b);
  } else {
    r = run_mission(w.positions, centralized_plan(w.comm, lv, p, rule), start, o);
  }
  if (!a.trace.empty()) {
    detail::write_file_atomically(a.trace, [&](std::ostream& f) {
      f << "step,x,y\n";
      for (std::size_t i = 0; i < r.trajectory.size(); ++i) f << i << ',' << r.trajectory[i].x() << ',' << r.trajectory[i].y() << '\n';
    });
  }
  if (!a.triplets.empty()) {
    detail::write_file_atomically(a.triplets, [&](std::ostream& f) {
      f << "phase,A,B,C,level_A,level_B,level_C,stop_x,stop_y\n";
      for (std::size_t i = 0; i < r.triplets.size(); ++i) {
        const triplet& t = r.triplets[i];
        f << i + 1 << ',' << id_or_none(t.a) << ',' << t.b << ',' << id_or_none(t.c) << ',' << level_or_none(lv, t.a) << ','
            << lv[t.b] << ',' << level_or_none(lv, t.c) << ',';
        if (i < r.minima.size()) f << r.minima[i].x() << ',' << r.minima[i].y();
        else f << ',';
        f << '\n';
      }
    });
  }
  out << "control=" << a.control << "\nactuators=" << a.actuators << "\nassist=" << a.assist << "\nreached=" << (r.reached ? "true" : "false")
            << "\nreason=" << r.reason << "\nstart_level=" << lv[p] << "\nphases=" << r.phases << "\nsteps=" << r.steps << "\ndistance=" << r.distance
            << "\nstraight=" << r.straight << "\nR1=" << r.r1() << "\nR2=" << r.r2() << "\nmessages=" << r.messages;
  if (distributed)
    out << "\ndriver=" << a.driver << "\ndead_fraction=" << a.dead_fraction << "\nloss=" << a.loss << "\nfailures=" << r.failures
              << "\nbacktracking=" << (a.backtracking ? "true" : "false") << "\nbacktracks=" << r.backtracks << "\nbase=" << a.base << "\nend=" << a.end;
  // The reference path: the straight line without obstacles, else the exact shortest path around them.
  const point end = r.trajectory.empty() ? start : r.trajectory.back();
  const auto best = visibility_shortest_path(w.obstacles, start, end);
  out << "\nobstacles=" << w.obstacles.size() << "\ncollisions=" << collisions(w.obstacles, r.trajectory) << "\noptimal=" << best.length
      << "\nR_opt=" << (best.found && best.length > 0 ? r.distance / best.length : 0.0);
  if (a.ompl_iterations > 0) {
    baselines::ompl_path_options po;
    po.iterations = a.ompl_iterations;
    po.seed = rng::derive(a.seed, 7) | 1;  // reproducible: the same scenario and --seed give the same OMPL path (never 0, which is unseeded)
    const auto op = baselines::ompl_shortest_path(w.field, w.obstacles, start, end, po);
    out << "\nompl_solved=" << (op.solved ? "true" : "false") << "\nompl_length=" << op.length
        << "\nR_ompl=" << (op.solved && op.length > 0 ? r.distance / op.length : 0.0)
        << "\nompl_over_optimal=" << (op.solved && best.length > 0 ? op.length / best.length : 0.0);
  }
  out << "\nlisteners=" << o.ring.count << "\nring_radius=" << o.ring.radius << "\nstep=" << o.step << "\nexponent=" << o.signal.exponent
            << "\nnoise=" << o.reading.noise_sigma << "\nseed=" << a.seed;
  if (!a.trace.empty()) out << "\ntrace=" << a.trace;
  if (!a.triplets.empty()) out << "\ntriplets=" << a.triplets;
  out << "\n";
  return r.reached ? 0 : 4;
}

}  // namespace wsan::cli

namespace wsan::cli {

void add_navigate_command(CLI::App& app, command_list& out) {
  auto na = std::make_shared<navigate_args>();
  auto* navigate = app.add_subcommand("navigate", "One UGV mission through actuator-triplet potential fields (Algorithm 3 or 5)");
  navigate->add_option("--scenario", na->scenario, "Scenario file with positions and a UGV (JSON)")->required();
  navigate->add_option("--control", na->control, "centralized (Algorithm 3) | distributed (Algorithm 5, a message protocol) | one-beacon (baseline: node to node down the levels, O'Hara et al.) | one-beacon-early (baseline: switch as soon as a lower level is heard, Li et al.)")->capture_default_str()->check(CLI::IsMember({"centralized", "distributed", "one-beacon", "one-beacon-early"}));
  navigate->add_option("--driver", na->driver, "distributed: async (event simulator, delays 0.5..1.5) | rounds")->capture_default_str()->check(CLI::IsMember({"async", "rounds"}));
  navigate->add_option("--dead-fraction", na->dead_fraction, "distributed: probability that a node fails when switched on as an actuator (§7)")->capture_default_str()->check(probability);
  navigate->add_option("--loss", na->loss, "distributed, async: per-copy message loss probability")->capture_default_str()->check(probability);
  navigate->add_option("--retries", na->retries, "distributed: repetitions of a request, query, wake-up or switch-off")->capture_default_str()->check(CLI::Range(0u, 1000u));
  navigate->add_option("--amplitudes", na->amplitudes, "Amplitudes a_A a_B a_C (Eq. 3.1)")->expected(3)->capture_default_str();
  navigate->add_option("--amplitude-policy", na->amplitude_policy, "clamp (to the admissible range) | refuse | as_is, for unequal amplitudes")->capture_default_str()->check(CLI::IsMember({"clamp", "refuse", "as_is"}));
  navigate->add_flag("--drop-node", na->drop_node, "The seed's degree-one remedy: a node dropped at the start acts as A in the first phase");
  navigate->add_flag("--backtracking", na->backtracking, "distributed: return to the previous spot and try another B when stuck (not in the seed)");
  navigate->add_option("--base", na->base, "distributed: how the next base node B is chosen: lowest (the lowest-level node that hears the UGV, Algorithm 5) | previous-c (the last phase's C when it replies, Algorithm 3's chain)")->capture_default_str()->check(CLI::IsMember({"lowest", "previous-c"}));
  navigate->add_option("--end", na->end, "distributed: where the mission ends: target (a last phase in which the target alone draws the UGV onto it) | minimum (at the minimum of the triplet whose C is the target, as Algorithm 3)")->capture_default_str()->check(CLI::IsMember({"target", "minimum"}));
  navigate->add_option("--actuators", na->actuators, "3 (triplets) | 1 (the one-actuator variant: only base nodes)")->capture_default_str()->check(CLI::IsMember({1u, 3u}));
  navigate->add_option("--assist", na->assist, "common (a neighbour of both B and C, default) | any (as printed in Algorithm 3)")->capture_default_str()->check(CLI::IsMember({"common", "any"}));
  navigate->add_option("--ugv", na->ugv, "Index of the UGV in the scenario")->capture_default_str();
  navigate->add_option("--listeners", na->listeners, "Ring listeners k (>= 3)")->capture_default_str();
  navigate->add_option("--ring-radius", na->ring_radius, "Ring radius rho (default r_c/20)")->check(nonnegative);
  navigate->add_option("--step", na->step, "Step length (default: the ring radius, as in the seed's simulation)")->check(nonnegative);
  navigate->add_option("--exponent", na->exponent, "Path-loss exponent m >= 1")->capture_default_str()->check(at_least_one);
  navigate->add_option("--noise", na->noise, "Gaussian ranging noise sigma")->capture_default_str()->check(nonnegative);
  navigate->add_option("--miss", na->miss, "Probability that a listener misses a reading")->capture_default_str()->check(probability);
  navigate->add_option("--tolerance", na->tolerance, "Relative local-minimum tolerance")->capture_default_str()->check(nonnegative);
  navigate->add_option("--ompl", na->ompl_iterations, "Also plan OMPL's optimal path (RRT*, this many iterations) from the start to where the UGV ended: R_ompl = d / d_OMPL");
  navigate->add_option("--seed", na->seed, "Seed of the reading noise, the failures, the radio and OMPL's planner")->capture_default_str();
  navigate->add_option("--trace", na->trace, "Write the trajectory (CSV)");
  navigate->add_option("--triplets", na->triplets, "Write the (A, B, C) triplets, their levels and the stops (CSV)");
  out.push_back({navigate, [na] {
    refuse_overwriting_inputs({{"--trace", na->trace}, {"--triplets", na->triplets}}, {{"--scenario", na->scenario}});
    return run_navigate(*na);
  }});
}

}  // namespace wsan::cli
