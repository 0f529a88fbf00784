// wsan allocate — many UGVs, many destinations (§4.2.3, Fig. 7.8): the WSAN-aided greedy allocation
// (Algorithm 8, with travel and a round after every served task), the simple allocation, the genetic
// allocator (the seed's benchmark) or the exact optimum, on a scenario's targets and UGVs.
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "wsan/multi/allocation_mission.hpp"
#include "wsan/detail/atomic_file.hpp"
#include "wsan/core/scenario.hpp"
#include "wsan/multi/task_allocation.hpp"
#include "wsan_baselines/genetic_allocator.hpp"

namespace wsan::cli {

namespace {
std::string routes_text(const std::vector<std::vector<node_id>>& routes) {
  std::ostringstream s;
  for (std::size_t r = 0; r < routes.size(); ++r) {
    s << (r ? ";" : "") << r << ":";
    for (std::size_t k = 0; k < routes[r].size(); ++k) s << (k ? ">" : "") << routes[r][k];
  }
  return s.str();
}
}  // namespace

int run_allocate(const allocate_args& a, const world* given, std::ostream& out) {
  if (a.method != "greedy" && a.method != "simple" && a.method != "ga" && a.method != "exact")
    throw usage_error("--method: expected greedy, simple, ga or exact, got \"" + a.method + "\"");
  if (!(a.speed > 0) || !(a.speed < 1e300)) throw usage_error("--speed must be > 0 and finite");
  scenario_options so;
  so.require_targets = true;
  const scenario sc = given ? checked_given(*given, so) : load_scenario_warning(a.scenario, so);
  const world& w = given ? *given : sc.w;
  require_positions_and_ugv(w, 0, "allocate", scenario_source(given, a.scenario));
  std::vector<point> starts;
  for (const auto& u : w.ugvs) starts.push_back(u.position);
  const std::vector<node_id>& tasks = w.targets;
  out << std::setprecision(10) << "method=" << a.method << "\nugvs=" << starts.size() << "\ntasks=" << tasks.size() << "\n";
  if (a.method == "ga" || a.method == "exact") {
    if (a.metric != "euclidean" && a.metric != "descent") throw usage_error("--metric: expected euclidean or descent");
    if (a.method == "exact" && tasks.size() > 16) throw usage_error("--method exact: at most 16 tasks, the scenario has " + std::to_string(tasks.size()));
    const auto c = allocation_costs(w, tasks, starts, a.metric == "euclidean" ? cost_metric::euclidean : cost_metric::descent);
    std::vector<std::vector<std::size_t>> routes;
    double total = 0;
    if (a.method == "exact") {
      const auto p = exact_sequential_service(c.start, c.between);
      routes = p.routes, total = p.total;
    } else {
      baselines::ga_options go;
      go.population = a.population, go.generations = a.generations, go.seed = a.seed;
      try {
        go.validate();
      } catch (const std::invalid_argument& e) {
        throw usage_error(e.what());
      }
      const auto g = [&] {
        try {
          return baselines::genetic_allocation(c.start, c.between, go);
        } catch (const std::invalid_argument& e) {  // --population beyond memory
          throw usage_error(std::string("--population: ") + e.what());
        }
      }();
      routes = g.routes, total = g.total;
    }
    std::vector<std::vector<node_id>> named(routes.size());
    for (std::size_t r = 0; r < routes.size(); ++r)
      for (std::size_t j : routes[r]) named[r].push_back(tasks[j]);
    out << "metric=" << a.metric << "\ncomplete=true\ntotal_distance=" << total << "\nassignment=" << routes_text(named) << "\nmessages=0\n";
    if (a.method == "ga") out << "population=" << a.population << "\ngenerations=" << a.generations << "\nseed=" << a.seed << "\n";
    return 0;
  }
  allocation_mission_options o;
  o.policy = a.method == "greedy" ? allocation_policy::greedy : allocation_policy::simple;
  if (a.travel == "hops") o.travel = travel_model::hops;
  else if (a.travel == "controller") o.travel = travel_model::controller;
  else throw usage_error("--travel: expected hops or controller");
  if (a.driver != "rounds" && a.driver != "async") throw usage_error("--driver: expected rounds or async");
  o.async = a.driver == "async";
  o.async_radio.delay = parse_delay(a.delay);
  o.async_radio.seed = a.seed;
  o.speed = a.speed;
  o.motion.ring = {8, w.rc / 20, 0.0};  // as `wsan navigate`'s defaults
  o.motion.step = w.rc / 20;
  o.motion.rc = w.rc;
  o.motion.seed = a.seed;
  const auto r = run_allocation_mission(w, tasks, starts, o);
  out << "travel=" << a.travel << "\ndriver=" << a.driver << "\ncomplete=" << (r.complete ? "true" : "false") << "\nreason=" << r.reason
            << "\ntotal_distance=" << r.total_distance << "\nmakespan=" << r.makespan << "\nassignment=" << routes_text(r.served)
            << "\nmessages=" << r.messages() << "\nhop_map_messages=" << r.hop_map_messages << "\nclaim_messages=" << r.claim_messages
            << "\nserved_messages=" << r.served_messages << "\nrounds=" << r.rounds.size() << "\nretargets=" << r.retargets << "\n";
  if (!a.trace.empty()) {
    nlohmann::json j;
    j["method"] = a.method;
    j["travel"] = a.travel;
    j["complete"] = r.complete;
    j["total_distance"] = r.total_distance;
    j["rounds"] = nlohmann::json::array();
    for (const auto& rd : r.rounds) {
      nlohmann::json t = nlohmann::json::array();
      for (node_id x : rd.targets) t.push_back(x == no_node ? nlohmann::json(nullptr) : nlohmann::json(x));
      j["rounds"].push_back({{"time", rd.time}, {"open", rd.open}, {"targets", t}, {"at", rd.at}, {"messages", rd.messages}});
    }
    j["ugvs"] = nlohmann::json::array();
    for (std::size_t i = 0; i < r.paths.size(); ++i) {
      nlohmann::json path = nlohmann::json::array();
      for (const auto& p : r.paths[i]) path.push_back({p.x(), p.y()});
      j["ugvs"].push_back({{"served", r.served[i]}, {"distance", r.distance[i]}, {"path", path}});
    }
    detail::write_file_atomically(a.trace, [&](std::ostream& f) { f << j.dump(1) << "\n"; });
    out << "trace=" << a.trace << "\n";
  }
  return r.complete ? 0 : 4;
}

}  // namespace wsan::cli

namespace wsan::cli {

void add_allocate_command(CLI::App& app, command_list& out) {
  auto aa = std::make_shared<allocate_args>();
  auto* allocate = app.add_subcommand("allocate", "Many UGVs serving a scenario's targets: Algorithm 8 (greedy), the simple allocation, the genetic allocator or the exact optimum");
  allocate->add_option("--scenario", aa->scenario, "Scenario file with positions, targets (the tasks) and UGVs")->required();
  allocate->add_option("--method", aa->method, "greedy (Algorithm 8) | simple (no coordination) | ga (genetic, the seed's benchmark) | exact (subset DP, <= 16 tasks)")
      ->capture_default_str()->check(CLI::IsMember({"greedy", "simple", "ga", "exact"}));
  allocate->add_option("--travel", aa->travel, "greedy/simple: hops (node to node) | controller (Algorithm 3's listener ring)")->capture_default_str()->check(CLI::IsMember({"hops", "controller"}));
  allocate->add_option("--driver", aa->driver, "greedy: allocation rounds under rounds | async")->capture_default_str()->check(CLI::IsMember({"rounds", "async"}));
  allocate->add_option("--delay", aa->delay, "Async delay model: fixed:D | uniform:A,B | exponential:MEAN")->capture_default_str();
  allocate->add_option("--metric", aa->metric, "ga/exact: euclidean (straight lines) | descent (the hop model's paths)")->capture_default_str()->check(CLI::IsMember({"euclidean", "descent"}));
  allocate->add_option("--population", aa->population, "ga: population size")->capture_default_str();
  allocate->add_option("--generations", aa->generations, "ga: generations")->capture_default_str();
  allocate->add_option("--speed", aa->speed, "UGV speed (distance per time unit), for the makespan")->capture_default_str()->check(positive);
  allocate->add_option("--seed", aa->seed, "Seed of the genetic allocator and the asynchronous driver")->capture_default_str();
  allocate->add_option("--trace", aa->trace, "greedy/simple: write the rounds and the UGVs' paths as JSON");
  out.push_back({allocate, [aa] {
    refuse_overwriting_inputs({{"--trace", aa->trace}}, {{"--scenario", aa->scenario}});
    return run_allocate(*aa);
  }});
}

}  // namespace wsan::cli
