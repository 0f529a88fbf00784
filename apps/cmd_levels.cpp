// apps/cmd_levels.cpp — wsan levels: hop levels to the targets, Algorithm 2 under a driver or Algorithm 1.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "wsan/core/scenario.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/run/event_sim.hpp"
#include "wsan/run/observer.hpp"
#include "wsan/run/rounds.hpp"

#include "cli_common.hpp"

namespace wsan::cli {

// ----------------------------------------------------------------------------------------- levels
int run_levels(const levels_args& a, const world* given, std::ostream& out) {
  if (a.driver != "rounds" && a.driver != "async" && a.driver != "centralized")
    throw usage_error("--driver: expected rounds, async or centralized, got \"" + a.driver + "\"");
  if (!(a.loss >= 0 && a.loss < 1)) throw usage_error("--loss must be in [0, 1)");
  if (a.crashes > 0 && a.driver != "async") throw usage_error("--crashes needs --driver async");
  if (!(a.crash_window >= 0) || !std::isfinite(a.crash_window)) throw usage_error("--crash-window must be finite and >= 0");
  const delay_model delay = parse_delay(a.delay);
  scenario_options opt;
  opt.strict = a.strict;
  opt.require_targets = true;
  const scenario sc = given ? checked_given(*given, opt) : load_scenario_warning(a.scenario, opt);
  const world& w = given ? *given : sc.w;
  const std::size_t n = w.num_nodes();
  const auto reference = centralized_levels(w.comm, w.targets, w.dead);
  std::vector<level> lv;
  std::vector<node_id> crashed;
  message_counter counter(n);
  run_result rr;
  if (a.driver == "centralized") {
    lv = reference;
  } else {
    const level_assignment_program prog(n, w.targets);
    if (a.driver == "rounds") {
      round_driver<level_assignment_program, message_counter> d(w.comm, prog, counter);
      d.set_dead(w.dead);
      rr = d.run(~std::uint64_t{0});
      lv = levels_of(d.states());
    } else {
      async_options o{delay, a.loss, a.seed};
      event_simulator<level_assignment_program, message_counter> d(w.comm, prog, o, counter);
      d.set_dead(w.dead);
      // Crashes during the run: random alive non-target nodes, at uniform times in [0, crash_window].
      std::vector<node_id> candidates;
      for (node_id v = 0; v < n; ++v)
        if (!w.is_dead(v) && !std::binary_search(w.targets.begin(), w.targets.end(), v)) candidates.push_back(v);
      if (a.crashes > candidates.size()) throw usage_error("--crashes " + std::to_string(a.crashes) + " exceeds the " + std::to_string(candidates.size()) + " alive non-target nodes");
      rng cr(rng::derive(a.seed, 0xC7));
      for (std::size_t k = 0; k < a.crashes; ++k) {
        std::swap(candidates[k], candidates[k + cr.below(candidates.size() - k)]);
        crashed.push_back(candidates[k]);
        d.crash_at(candidates[k], cr.uniform(0, a.crash_window));
      }
      rr = d.run();
      lv = levels_of(d.states());
    }
  }
  level max_level = 0;
  std::size_t unreached_count = 0, dead_count = 0;
  for (node_id v = 0; v < n; ++v) {
    if (w.is_dead(v)) { ++dead_count; continue; }
    if (lv[v] == unreached) ++unreached_count;
    else max_level = std::max(max_level, lv[v]);
  }
  if (!a.out.empty()) {
    detail::write_file_atomically(a.out, [&](std::ostream& o) {
      o << "id,level\n";
      for (node_id v = 0; v < n; ++v) {
        o << v << ',';
        if (lv[v] == unreached) o << (w.is_dead(v) ? "dead" : "unreached");
        else o << lv[v];
        o << '\n';
      }
    });
  }
  out << "nodes=" << n << "\nedges=" << w.comm.num_edges() << "\ntargets=" << w.targets.size() << "\ndead=" << dead_count
            << "\nmax_level=" << max_level << "\nunreached=" << unreached_count << "\nmessages=" << counter.messages()
            << "\nmessages_per_node=" << counter.messages_per_node() << "\ndeliveries=" << counter.deliveries
            << "\ndropped=" << counter.drops << "\ndriver=" << a.driver;
  if (a.driver == "rounds") out << "\nrounds=" << rr.end_time;
  if (a.driver == "async") out << "\ntime=" << rr.end_time << "\ndelay=" << delay.describe() << "\nloss=" << a.loss;
  out << "\nquiescent=" << (a.driver == "centralized" || rr.quiescent ? "true" : "false")
            << "\nmatches_centralized=" << (lv == reference ? "true" : "false") << "\nseed=" << a.seed;
  {  // What the survivors hold against BFS on the survivors' graph: exact, stale (a finite level that is
     // wrong, e.g. learnt through a node that crashed or over a longer path when a copy was lost), or missing.
    std::vector<char> gone = w.dead;
    gone.resize(n, 0);
    for (node_id v : crashed) gone[v] = 1;
    const auto survivors = centralized_levels(w.comm, w.targets, gone);
    std::size_t stale = 0, missing = 0;
    for (node_id v = 0; v < n; ++v) {
      if (gone[v]) continue;
      if (lv[v] == survivors[v]) continue;
      if (lv[v] == unreached) ++missing;
      else ++stale;
    }
    out << "\ncrashed=" << crashed.size() << "\nstale=" << stale << "\nmissing=" << missing
        << "\nmatches_survivors=" << (stale == 0 && missing == 0 ? "true" : "false");
  }
  if (!a.out.empty()) out << "\nout=" << a.out;
  out << "\n";
  return 0;
}

void add_levels_command(CLI::App& app, command_list& out) {
  auto la = std::make_shared<levels_args>();
  auto* levels = app.add_subcommand("levels", "Hop levels to the targets: Algorithm 2 under a driver, or Algorithm 1");
  levels->add_option("--scenario", la->scenario, "Scenario file (JSON)")->required();
  levels->add_option("--driver", la->driver, "rounds | async | centralized")->capture_default_str()->check(CLI::IsMember({"rounds", "async", "centralized"}));
  levels->add_option("--seed", la->seed, "Seed of the asynchronous driver")->capture_default_str();
  levels->add_option("--delay", la->delay, "Async delay model: fixed:D | uniform:A,B | exponential:MEAN")->capture_default_str();
  levels->add_option("--loss", la->loss, "Async per-message loss probability in [0,1)")->capture_default_str()->check(probability);
  levels->add_option("--crashes", la->crashes, "Async: this many random non-target nodes crash during the run")->capture_default_str();
  levels->add_option("--crash-window", la->crash_window, "Async: crash times are uniform in [0, this]")->capture_default_str()->check(nonnegative);
  levels->add_flag("--strict", la->strict, "Unknown scenario keys are errors, not warnings");
  levels->add_option("--out", la->out, "Write id,level rows (CSV; 'unreached' / 'dead' for nodes without a level)");
  out.push_back({levels, [la] {
    refuse_overwriting_inputs({{"--out", la->out}}, {{"--scenario", la->scenario}});
    return run_levels(*la);
  }});
}

}  // namespace wsan::cli
