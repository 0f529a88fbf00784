// wsan elect — Algorithm 6 on the event clusters of a scenario (its targets, or every node with --all),
// optionally followed by Algorithm 7's hop count, under the event simulator or synchronous rounds.
#include <algorithm>
#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "wsan/multi/hop_maps.hpp"
#include "wsan/core/random.hpp"
#include "wsan/run/event_sim.hpp"
#include "wsan/run/observer.hpp"
#include "wsan/run/rounds.hpp"
#include "wsan/core/scenario.hpp"

namespace wsan::cli {

namespace {
/// Messages sent, split into the election's (Algorithm 6) and the hop count's (Algorithm 7).
struct split_counter : null_observer {
  std::uint64_t election = 0, hop = 0;
  void count(const event_framework::message& m) { ++(m.what == event_framework::message::kind::hop ? hop : election); }
  void on_broadcast(node_id, const event_framework::message& m) { count(m); }
  void on_send(node_id, node_id, const event_framework::message& m) { count(m); }
};
}  // namespace

int run_elect(const elect_args& a, const world* given, std::ostream& out) {
  const delay_model delay = parse_delay(a.delay);
  if (!(a.skew >= 0) || !(a.skew < 1e9)) throw usage_error("--skew: expected a finite value >= 0");
  if (!(a.loss >= 0 && a.loss < 1)) throw usage_error("--loss: expected a probability in [0, 1)");
  if (a.loss > 0 && a.driver != "async") throw usage_error("--loss needs --driver async (the rounds driver is lossless)");
  scenario_options so;
  so.require_targets = !a.all;
  const scenario sc = given ? checked_given(*given, so) : load_scenario_warning(a.scenario, so);
  const world& w = given ? *given : sc.w;
  const std::size_t n = w.num_nodes();
  std::vector<char> member(n, a.all ? 1 : 0);
  for (node_id t : w.targets) member[t] = 1;
  for (node_id v = 0; v < n; ++v)
    if (w.is_dead(v)) member[v] = 0;
  const auto clusters = member_components(w.comm, member);
  election_options o;
  o.hop_time = a.hop_time > 0 ? a.hop_time : (a.driver == "rounds" ? 1.0 : std::max(delay.a, delay.b));
  o.d_max = a.d_max > 0 ? a.d_max : std::max<std::uint32_t>(1, hop_diameter(w.comm, member));
  o.initial_delay = a.initial_delay;
  std::vector<double> skew(n, 0.0);
  rng r(rng::derive(a.seed, 0x5C));
  for (node_id v = 0; v < n; ++v)
    if (member[v] && a.skew > 0) skew[v] = r.uniform(0, a.skew);
  try {
    o.validate();
  } catch (const std::invalid_argument& e) {
    throw usage_error(e.what());
  }
  const event_framework prog(member, o, skew);
  split_counter count;
  std::vector<event_framework::state> states;
  if (a.driver == "rounds") {
    round_driver<event_framework, split_counter> d(w.comm, prog, count);
    d.set_dead(w.dead);
    d.run(~std::uint64_t{0});
    states = d.states();
  } else {
    event_simulator<event_framework, split_counter> d(w.comm, prog, {delay, a.loss, a.seed}, count);
    d.set_dead(w.dead);
    d.run();
    states = d.states();
  }
  std::vector<node_id> leaders(n, no_node);
  for (node_id v = 0; v < n; ++v) leaders[v] = states[v].election.leader;
  bool agreed = true;
  std::ostringstream ids;
  for (std::size_t i = 0; i < clusters.size(); ++i) {
    agreed = agreed && unique_agreed_leader(leaders, clusters[i]);
    ids << (i ? "," : "") << (leaders[clusters[i][0]] == no_node ? std::string("none") : std::to_string(leaders[clusters[i][0]]));
  }
  std::size_t members = 0;
  for (char m : member) members += m != 0;
  out << "nodes=" << n << "\nmembers=" << members << "\nclusters=" << clusters.size() << "\nleaders=" << ids.str()
            << "\nagreed=" << (agreed ? "true" : "false") << "\nhop_time=" << o.hop_time << "\nd_max=" << o.d_max
            << "\nskew=" << a.skew << "\nloss=" << a.loss << "\ndriver=" << a.driver << "\nmessages=" << count.election
            << "\nmessages_per_node=" << (n ? double(count.election) / double(n) : 0.0);
  if (a.hop_count) {
    bool maps_ok = true;
    for (const auto& c : clusters) {
      const node_id task = leaders[c[0]];
      if (task == no_node) { maps_ok = false; continue; }
      const auto lv = centralized_levels(w.comm, c, w.dead);
      for (node_id v = 0; v < n; ++v)
        if (!w.is_dead(v) && states[v].map.get(task) != lv[v]) maps_ok = false;
    }
    out << "\nhop_count_messages=" << count.hop << "\nmaps_match_bfs=" << (maps_ok ? "true" : "false");
  }
  out << "\nseed=" << a.seed << "\n";
  return agreed ? 0 : 4;
}

}  // namespace wsan::cli

namespace wsan::cli {

void add_elect_command(CLI::App& app, command_list& out) {
  auto ela = std::make_shared<elect_args>();
  auto* elect = app.add_subcommand("elect", "Leader election of each event cluster (Algorithm 6), optionally followed by the hop count (Algorithm 7)");
  elect->add_option("--scenario", ela->scenario, "Scenario file (JSON); its targets are the nodes that sensed the event")->required();
  elect->add_flag("--all", ela->all, "Every node sensed the event (one cluster per component; the setting of Fig. 7.7)");
  elect->add_option("--hop-time", ela->hop_time, "T_p + T_t: the time one hop takes (default: the delay model's longest delay)")->check(nonnegative);
  elect->add_option("--d-max", ela->d_max, "Estimated cluster diameter in hops (default: the largest cluster's true diameter)");
  elect->add_option("--initial-delay", ela->initial_delay, "Delay before a member's first broadcast")->capture_default_str()->check(nonnegative);
  elect->add_option("--skew", ela->skew, "Members detect the event up to this much late (uniform, seeded)")->capture_default_str()->check(nonnegative);
  elect->add_option("--driver", ela->driver, "async | rounds")->capture_default_str()->check(CLI::IsMember({"async", "rounds"}));
  elect->add_option("--delay", ela->delay, "Async delay model: fixed:D | uniform:A,B | exponential:MEAN")->capture_default_str();
  elect->add_option("--loss", ela->loss, "Async: per-copy message loss probability in [0, 1)")->capture_default_str()->check(probability);
  elect->add_option("--seed", ela->seed, "Seed of the skews and the asynchronous driver")->capture_default_str();
  elect->add_flag("--hop-count", ela->hop_count, "Then run Algorithm 7 and check every node's map against BFS");
  out.push_back({elect, [ela] {
    return run_elect(*ela);
  }});
}

}  // namespace wsan::cli
