// wsan tour — one UGV visiting every target of a scenario (§4.2.4): Algorithm 9, plain nearest
// neighbour, or the exact tour for Eq. 4.1. Decisions use hop maps only; the tour is costed with geometry.
#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/core/scenario.hpp"
#include "wsan/multi/touring.hpp"

namespace wsan::cli {

int run_tour(const tour_args& a, const world* given, std::ostream& out) {
  tour_method m;
  if (a.method == "wsan-nn") m = tour_method::wsan_nn;
  else if (a.method == "wsan-nn-literal") m = tour_method::wsan_nn_literal;
  else if (a.method == "nn") m = tour_method::nn;
  else if (a.method == "exact") m = tour_method::exact;
  else throw usage_error("--method: expected wsan-nn, wsan-nn-literal, nn or exact");
  if (!(a.p >= 0) || !(a.q >= 0)) throw usage_error("--P and --Q must be >= 0");
  scenario_options so;
  so.require_targets = true;
  const scenario sc = given ? checked_given(*given, so) : load_scenario_warning(a.scenario, so);
  const world& w = given ? *given : sc.w;
  require_positions_and_ugv(w, a.ugv, "tour", scenario_source(given, a.scenario));
  if (m == tour_method::exact && w.targets.size() > 16) throw usage_error("--method exact: at most 16 targets, the scenario has " + std::to_string(w.targets.size()));
  const auto& u = w.ugvs[a.ugv];
  // The UGV's start node: the nearest alive node (it asks that node for its hop map).
  node_id start = no_node;
  for (node_id v = 0; v < w.num_nodes(); ++v)
    if (!w.is_dead(v) && (start == no_node || distance_squared(u.position, w.positions[v]) < distance_squared(u.position, w.positions[start]))) start = v;
  if (start == no_node) throw std::runtime_error("tour: no alive node");
  tour_instance in;
  in.start = u.position;
  in.start_heading = u.heading;
  std::vector<std::vector<level>> from_target;  // Algorithm 7's maps, by Algorithm 1 (equal, tested)
  for (node_id t : w.targets) from_target.push_back(centralized_levels(w.comm, std::vector<node_id>{t}, w.dead));
  auto map_at = [&](node_id v) {
    std::vector<level> h;
    for (const auto& lv : from_target) h.push_back(lv[v]);
    return h;
  };
  for (node_id t : w.targets) {
    in.sites.push_back(w.positions[t]);
    in.hops.push_back(map_at(t));
  }
  in.start_hops = map_at(start);
  const auto r = plan_tour(in, m, {a.p, a.q});
  std::ostringstream order;
  for (std::size_t i = 0; i < r.order.size(); ++i) order << (i ? "," : "") << w.targets[r.order[i]];
  out << "method=" << a.method << "\ndestinations=" << w.targets.size() << "\norder=" << order.str() << "\ncomplete=" << (r.complete ? "true" : "false")
            << "\ndistance=" << r.distance << "\nturning=" << r.turning_degrees << "\ncost=" << r.cost << "\nP=" << a.p << "\nQ=" << a.q
            << "\nstart_node=" << start << "\n";
  return r.complete ? 0 : 4;
}

}  // namespace wsan::cli

namespace wsan::cli {

void add_tour_command(CLI::App& app, command_list& out) {
  auto ta = std::make_shared<tour_args>();
  auto* tour = app.add_subcommand("tour", "One UGV visiting every target (Algorithm 9, nearest neighbour, or the exact tour for Eq. 4.1)");
  tour->add_option("--scenario", ta->scenario, "Scenario file with positions, targets (the destinations) and a UGV")->required();
  tour->add_option("--method", ta->method, "wsan-nn (Algorithm 9) | wsan-nn-literal (as printed) | nn | exact")->capture_default_str()->check(CLI::IsMember({"wsan-nn", "wsan-nn-literal", "nn", "exact"}));
  tour->add_option("--P", ta->p, "Weight of distance in Eq. 4.1")->capture_default_str()->check(nonnegative);
  tour->add_option("--Q", ta->q, "Weight of heading change (degrees) in Eq. 4.1")->capture_default_str()->check(nonnegative);
  tour->add_option("--ugv", ta->ugv, "Index of the UGV in the scenario")->capture_default_str();
  out.push_back({tour, [ta] {
    return run_tour(*ta);
  }});
}

}  // namespace wsan::cli
