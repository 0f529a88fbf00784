// wsan — the command-line tool. Every command prints a key=value summary on stdout and writes files for
// the rest; errors go to stderr as "wsan: error: ..." with exit code 1 (bad input) or 2 (bad usage).
// `wsan explore` exits 0 when the property holds, 3 when a bound was hit, 4 when it is violated.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <new>
#include <optional>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "wsan/deployment.hpp"
#include "wsan/detail/memory_budget.hpp"
#include "wsan/version.hpp"
#include "wsan/level_assignment.hpp"
#include "wsan/run/event_sim.hpp"
#include "wsan/run/observer.hpp"
#include "wsan/run/rounds.hpp"
#include "wsan/random.hpp"
#include "wsan/scenario.hpp"

namespace wsan::cli {
namespace {
/// The whole of `text` as a double (strtod, so subnormals such as 1e-320 are numbers; stod threw on them),
/// or nullopt when it is empty or has anything after the number. nan and inf are numbers here.
std::optional<double> whole_number(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return std::nullopt;
  return v;
}
}  // namespace

/// "fixed:1", "uniform:0.5,1.5", "exponential:1" (or "exp:1").
delay_model parse_delay(const std::string& s) {
  const auto colon = s.find(':');
  const std::string kind = s.substr(0, colon);
  std::vector<double> args;
  if (colon != std::string::npos) {
    std::stringstream ss(s.substr(colon + 1));
    std::string tok;
    while (std::getline(ss, tok, ',')) {
      const auto v = whole_number(tok);
      if (!v) throw usage_error("--delay: \"" + tok + "\" is not a number");
      if (!std::isfinite(*v)) throw usage_error("--delay: \"" + tok + "\" is not finite");
      args.push_back(*v);
    }
  }
  delay_model d;
  if (kind == "fixed" && args.size() == 1) d = delay_model::fixed(args[0]);
  else if (kind == "uniform" && args.size() == 2) d = delay_model::uniform(args[0], args[1]);
  else if ((kind == "exponential" || kind == "exp") && args.size() == 1) d = delay_model::exponential(args[0]);
  else throw usage_error("--delay: expected fixed:D, uniform:A,B or exponential:MEAN, got \"" + s + "\"");
  try { d.validate(); } catch (const std::invalid_argument& e) { throw usage_error(std::string("--delay: ") + e.what()); }
  return d;
}
scenario load_scenario_warning(const std::string& path, const scenario_options& so) {
  scenario sc = load_scenario(path, so);
  for (const auto& w : sc.warnings) std::cerr << "wsan: warning: " << w << "\n";
  return sc;
}

scenario checked_given(const world& w, const scenario_options& so) {
  if (so.require_targets && w.targets.empty()) throw scenario_error("<in-memory world>: the scenario has no targets (expected at least one level-0 node)");
  return scenario{};
}

void require_positions_and_ugv(const world& w, std::size_t ugv, const std::string& command, const std::string& source) {
  if (w.positions.empty()) throw scenario_error(source + ": " + command + " needs node positions (graph-only scenarios cannot be navigated)");
  if (w.ugvs.empty()) throw scenario_error(source + ": ugvs: " + command + " needs at least one UGV; the scenario has none");
  if (ugv >= w.ugvs.size()) throw usage_error("--ugv: the scenario has " + std::to_string(w.ugvs.size()) + " UGVs");
}
}  // namespace wsan::cli

namespace wsan::cli {

// ----------------------------------------------------------------------------------------- deploy
world deploy_world(const deploy_args& a, std::size_t* attempts_out) {
  const layout l = parse_layout(a.layout);
  if (a.rc <= 0) throw usage_error("--rc must be > 0");
  for (auto [name, v] : {std::pair{"--width", a.width}, {"--height", a.height}, {"--rc", a.rc}, {"--ra", a.ra}, {"--rs", a.rs}, {"--spacing", a.spacing},
                         {"--hole-radius", a.hole_radius}, {"--obstacle-size", a.obstacle_size}})
    if (!(std::abs(v) <= max_coordinate))  // the scenario reader's limit: wsan never writes a file it would refuse
    {
      char got[32];
      std::snprintf(got, sizeof got, "%g", v);
      throw usage_error(std::string(name) + ": at most 1e12 (wsan's coordinate limit), got " + got);
    }
  if (a.ra != 0 && a.ra < 2 * a.rc) throw usage_error("--ra must be >= 2*rc (Assumption 4)");
  if (a.ra == 0 && 2 * a.rc > max_coordinate) throw usage_error("--rc: at most 5e11 without --ra (the default r_a = 2 r_c must stay within wsan's coordinate limit 1e12)");
  std::vector<convex_polygon> obstacles;
  if (a.obstacles > 0) {
    try {
      obstacles = deploy_obstacles(rectangle{0, 0, a.width, a.height}, a.obstacles, a.obstacle_size > 0 ? a.obstacle_size : 2 * a.rc, a.rc,
                                   rng::derive(a.seed, 4));
    } catch (const std::invalid_argument& e) {
      throw usage_error(std::string("--obstacles: ") + e.what());
    }
  }
  {  // refuse before allocating: about 400 bytes a node (positions, the graph, the JSON written)
    const bool lattice = l == layout::grid || l == layout::triangular;
    const double s = lattice && a.spacing > 0 ? a.spacing : 0;
    const double count = s > 0 ? (std::floor(a.width / s) + 1) * (std::floor(a.height / s) + 1) * (l == layout::triangular ? 1.16 : 1.0) : double(a.nodes);
    char what[96];
    if (s > 0) std::snprintf(what, sizeof what, "--spacing %g (%.4g nodes)", s, count);
    else std::snprintf(what, sizeof what, "--nodes %.4g", count);
    detail::require_memory<usage_error>(what, 400.0 * count);
    if (count > 4.0e9) throw usage_error((s > 0 ? "--spacing: " : "--nodes: ") + std::string("node ids are 32-bit, at most 4e9 nodes"));
  }
  std::vector<point> pts;
  std::size_t attempts = 1;
  double spacing = a.spacing;
  switch (l) {
    case layout::uniform:
      pts = a.connected ? deploy_uniform_connected(a.nodes, a.width, a.height, a.rc, rng::derive(a.seed, 0), 1000, &attempts, obstacles)
                        : deploy_uniform(a.nodes, a.width, a.height, rng::derive(a.seed, 0));
      break;
    case layout::grown:
      pts = deploy_connected(a.nodes, a.width, a.height, a.rc, rng::derive(a.seed, 0));
      break;
    case layout::grid:
      if (spacing <= 0) spacing = spacing_for(l, a.nodes, a.width, a.height);
      pts = deploy_grid(a.width, a.height, spacing);
      break;
    case layout::triangular:
      if (spacing <= 0) spacing = spacing_for(l, a.nodes, a.width, a.height);
      pts = deploy_triangular(a.width, a.height, spacing);
      break;
  }
  if (a.holes > 0) {  // carve holes: no node within hole_radius of each centre; centres far apart (Assumption 8)
    const double hr = a.hole_radius > 0 ? a.hole_radius : 1.5 * a.rc;
    rng r(rng::derive(a.seed, 3));
    std::vector<point> centres;
    for (std::size_t tries = 0; centres.size() < a.holes && tries < 100000; ++tries) {
      const point c = uniform_point(r, hr + a.rc, a.width - hr - a.rc, hr + a.rc, a.height - hr - a.rc);
      bool far = true;
      for (const auto& d : centres) far = far && distance(c, d) >= 2 * hr + 2 * a.rc;
      if (far) centres.push_back(c);
    }
    if (centres.size() < a.holes || !(a.width > 2 * (hr + a.rc) && a.height > 2 * (hr + a.rc)))
      throw usage_error("--holes " + std::to_string(a.holes) + " of radius " + std::to_string(hr) + " do not fit far apart in the field");
    carve_holes(pts, centres, hr);
    std::vector<std::uint32_t> comp;
    if (a.connected && connected_components(unit_disk_graph(pts, a.rc), comp) != 1)
      throw usage_error("--holes: carving disconnected the network; use a smaller --hole-radius or more nodes");
  }
  if (!obstacles.empty()) {  // the other layouts: clear them afterwards (the uniform --connected draw already has)
    clear_obstacles(pts, obstacles);
    std::vector<std::uint32_t> comp;
    if (a.connected && connected_components(unit_disk_graph(pts, a.rc), comp) != 1)
      throw usage_error("--obstacles: removing the nodes inside them disconnected the network; use a smaller --obstacle-size or more nodes");
  }
  if (a.targets > pts.size()) throw usage_error("--targets " + std::to_string(a.targets) + " exceeds the " + std::to_string(pts.size()) + " deployed nodes");
  world w = make_world(std::move(pts), rectangle{0, 0, a.width, a.height}, a.rc,
                       a.ra > 0 ? std::optional<double>(a.ra) : std::nullopt, a.rs > 0 ? std::optional<double>(a.rs) : std::nullopt);
  w.obstacles = std::move(obstacles);
  w.targets = choose_nodes(w.num_nodes(), a.targets, rng::derive(a.seed, 1));
  // UGVs: each next to a random node that is connected to a target (Assumption 7 by construction).
  if (a.ugvs > 0) {
    const auto lv = centralized_levels(w.comm, w.targets);
    std::vector<node_id> reachable;
    for (node_id v = 0; v < w.num_nodes(); ++v)
      if (lv[v] != unreached) reachable.push_back(v);
    if (reachable.empty()) throw usage_error("--ugvs: no node is connected to a target");
    rng r(rng::derive(a.seed, 2));
    for (std::size_t u = 0; u < a.ugvs; ++u) {
      const point& base = w.positions[reachable[r.below(reachable.size())]];
      point p = base;
      for (int tries = 0; tries < 64; ++tries) {
        const double ang = r.uniform(0, 6.283185307179586), rad = 0.5 * a.rc * std::sqrt(r.uniform01());
        point q = base + rad * point(std::cos(ang), std::sin(ang));
        if (w.field.contains(q) && !inside_any(w.obstacles, q)) { p = q; break; }
      }
      if (a.ugvs_together && u > 0) p = w.ugvs[0].position;
      w.ugvs.push_back({"u" + std::to_string(u + 1), p, 0, no_node});
    }
  }
  if (attempts_out) *attempts_out = attempts;
  return w;
}

int run_deploy(const deploy_args& a, std::ostream& out) {
  const layout l = parse_layout(a.layout);
  std::size_t attempts = 1;
  const world w = deploy_world(a, &attempts);
  const bool lattice = l == layout::grid || l == layout::triangular;
  const double spacing = lattice && a.spacing <= 0 ? spacing_for(l, a.nodes, a.width, a.height) : a.spacing;
  nlohmann::json meta{{"generator", "wsan deploy"}, {"layout", a.layout}, {"seed", a.seed},
                      {"meta", {{"wsan_version", WSAN_VERSION}, {"nodes_requested", a.nodes}, {"connected", a.connected},
                                {"attempts", attempts}, {"spacing", spacing}}}};
  save_scenario(a.out, w, meta);
  std::vector<std::uint32_t> comp;
  out << "nodes=" << w.num_nodes() << "\nedges=" << w.comm.num_edges() << "\nmean_degree=" << w.comm.mean_degree()
            << "\ndensity=" << w.density() << "\ncomponents=" << connected_components(w.comm, comp)
            << "\ntargets=" << w.targets.size() << "\nugvs=" << w.ugvs.size() << "\nobstacles=" << w.obstacles.size() << "\nlayout=" << a.layout << "\nattempts=" << attempts;
  if (lattice) out << "\nspacing=" << spacing;
  out << "\nseed=" << a.seed << "\nout=" << a.out << "\n";
  return 0;
}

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

}  // namespace wsan::cli

namespace wsan::cli {
/// Every floating-point option refuses nan and ±inf (and 1e999, which strtod makes inf): a non-finite
/// value used to slip past every range check ("--ra nan" became the default, "--seconds nan" exited at
/// once, "tour --P inf" gave cost=inf; issue #20, item 11). Walks every option of every subcommand.
void require_finite_numbers(CLI::App& app) {
  static const CLI::Validator finite(
      [](std::string& text) -> std::string {
        const auto v = whole_number(text);  // not a number at all: the option's own conversion says so
        return v && !std::isfinite(*v) ? "expected a finite number, got " + text : "";
      },
      "");
  for (CLI::Option* o : app.get_options())
    if (o->get_type_name().rfind("FLOAT", 0) == 0) o->check(finite);  // the type name, then ":VALIDATOR" suffixes
  for (CLI::App* sub : app.get_subcommands({})) require_finite_numbers(*sub);
}

/// Refuses (usage_error) an output that names the same file as an input, or as another output.
void refuse_overwriting_inputs(const std::vector<std::pair<const char*, std::string>>& outputs,
                               const std::vector<std::pair<const char*, std::string>>& inputs) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const auto& [oname, out] = outputs[i];
    if (out.empty()) continue;
    for (const auto& [iname, in] : inputs)
      if (!in.empty() && fs::exists(out, ec) && fs::equivalent(out, in, ec))
        throw usage_error(std::string(oname) + " " + out + " is also the input " + iname + "; refusing to overwrite it");
    for (std::size_t j = 0; j < i; ++j)
      if (!outputs[j].second.empty() && fs::weakly_canonical(out, ec) == fs::weakly_canonical(outputs[j].second, ec))
        throw usage_error(std::string(oname) + " and " + outputs[j].first + " name the same file " + out);
  }
}

/// Range checks with messages that say what is expected (CLI11's NonNegativeNumber prints its range up to
/// 1.8e308 in full). Each refuses text that is not a number.
CLI::Validator number_check(const char* name, bool (*ok)(double), const char* expected) {
  return CLI::Validator(
      [ok, expected](std::string& text) -> std::string {
        const auto v = whole_number(text);
        if (!v) return "expected a number, got \"" + text + "\"";
        return ok(*v) ? "" : std::string("must be ") + expected + ", got " + text;
      },
      name);
}
const CLI::Validator nonnegative = number_check("NONNEGATIVE", [](double v) { return v >= 0; }, ">= 0");
const CLI::Validator positive = number_check("POSITIVE", [](double v) { return v > 0; }, "> 0");
const CLI::Validator probability = number_check("[0,1]", [](double v) { return v >= 0 && v <= 1; }, "a probability in [0, 1]");
const CLI::Validator at_least_one = number_check(">=1", [](double v) { return v >= 1; }, ">= 1");
}  // namespace wsan::cli

namespace cli = wsan::cli;
using cli::usage_error;

int main(int argc, char** argv) {
  CLI::App app{"wsan: UGV navigation and coverage-hole patching in coordinate-free wireless sensor and actuator networks"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help for every command");

  cli::deploy_args da;
  auto* deploy = app.add_subcommand("deploy", "Write a seeded scenario: uniform, grid or triangular-lattice deployment");
  deploy->add_option("--nodes", da.nodes, "Number of nodes (grid/triangular: approximate, sets the spacing)")->capture_default_str()->check(cli::positive);
  deploy->add_option("--width", da.width, "Field width")->capture_default_str()->check(cli::positive);
  deploy->add_option("--height", da.height, "Field height")->capture_default_str()->check(cli::positive);
  deploy->add_option("--rc", da.rc, "Communication radius r_c")->capture_default_str()->check(cli::positive);
  deploy->add_option("--ra", da.ra, "Actuation range r_a (default 2 r_c; must be >= 2 r_c)")->check(cli::nonnegative);
  deploy->add_option("--rs", da.rs, "Sensing radius r_s (default r_c/sqrt(3))")->check(cli::nonnegative);
  deploy->add_option("--layout", da.layout, "uniform | grid | triangular | grown (each node within r_c of an earlier one)")->capture_default_str()->check(CLI::IsMember({"uniform", "grid", "triangular", "grown"}));
  deploy->add_option("--spacing", da.spacing, "Grid/lattice spacing (default: from --nodes)")->check(cli::nonnegative);
  deploy->add_flag("--connected", da.connected, "Uniform layout: redraw (up to 1000 times) until the unit-disk graph is connected");
  deploy->add_option("--targets", da.targets, "Number of random target (level-0) nodes")->capture_default_str();
  deploy->add_option("--ugvs", da.ugvs, "Number of UGVs, each placed near a node connected to a target")->capture_default_str();
  deploy->add_option("--holes", da.holes, "Carve this many coverage holes (no node within --hole-radius of each centre)")->capture_default_str();
  deploy->add_option("--hole-radius", da.hole_radius, "Radius of each carved hole (default 1.5 r_c)")->check(cli::nonnegative);
  deploy->add_option("--obstacles", da.obstacles, "Place this many random convex obstacles (Ch. 8; no node inside, the UGV cannot enter)")->capture_default_str();
  deploy->add_option("--obstacle-size", da.obstacle_size, "Largest half-extent of each obstacle (default 2 r_c)")->check(cli::nonnegative);
  deploy->add_flag("--ugvs-together", da.ugvs_together, "Every UGV starts where the first one does (the setting of Fig. 7.8)");
  deploy->add_option("--seed", da.seed, "Random seed")->capture_default_str();
  deploy->add_option("--out", da.out, "Scenario file to write (JSON)")->required();

  cli::levels_args la;
  auto* levels = app.add_subcommand("levels", "Hop levels to the targets: Algorithm 2 under a driver, or Algorithm 1");
  levels->add_option("--scenario", la.scenario, "Scenario file (JSON)")->required();
  levels->add_option("--driver", la.driver, "rounds | async | centralized")->capture_default_str()->check(CLI::IsMember({"rounds", "async", "centralized"}));
  levels->add_option("--seed", la.seed, "Seed of the asynchronous driver")->capture_default_str();
  levels->add_option("--delay", la.delay, "Async delay model: fixed:D | uniform:A,B | exponential:MEAN")->capture_default_str();
  levels->add_option("--loss", la.loss, "Async per-message loss probability in [0,1)")->capture_default_str()->check(cli::probability);
  levels->add_option("--crashes", la.crashes, "Async: this many random non-target nodes crash during the run")->capture_default_str();
  levels->add_option("--crash-window", la.crash_window, "Async: crash times are uniform in [0, this]")->capture_default_str()->check(cli::nonnegative);
  levels->add_flag("--strict", la.strict, "Unknown scenario keys are errors, not warnings");
  levels->add_option("--out", la.out, "Write id,level rows (CSV; 'unreached' / 'dead' for nodes without a level)");

  cli::explore_args ea;
  auto* explore = app.add_subcommand("explore", "Every interleaving of a node program on a small scenario: a proof or the shortest counterexample");
  explore->add_option("program", ea.program, "The node program: levels (Algorithm 2)")->required();
  explore->add_option("--scenario", ea.scenario, "Scenario file (JSON)")->required();
  explore->add_option("--semantics", ea.semantics, "unordered | fifo (per-link order)")->capture_default_str()->check(CLI::IsMember({"unordered", "fifo"}));
  explore->add_option("--search", ea.search, "bfs (shortest counterexamples; the default) | dfs (termination, exact message counts; the default and only choice under dpor and sleep) | random (random walks: bug finding, never a proof) | pct (PCT prioritised scheduling with bug depth --depth)")->check(CLI::IsMember({"bfs", "dfs", "random", "pct"}));
  explore->add_option("--runs", ea.runs, "--search random|pct: runs to sample")->capture_default_str()->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 40));
  explore->add_option("--depth", ea.pct_depth, "--search pct: the bug depth d (d-1 priority change points per run)")->capture_default_str()->check(CLI::Range(1u, 64u));
  explore->add_option("--seed", ea.seed, "--search random|pct: run i draws from a stream derived from this seed and i")->capture_default_str();
  explore->add_option("--reduction", ea.reduction, "none | noop (a delivery that changes nothing is taken alone; needs a program whose ignored messages stay ignored) | tick-order (with --timed: the events of one tick in node order) | dpor (dynamic partial-order reduction with sleep sets and a table of explored states; untimed, unordered, no faults; at-quiescence properties) | sleep (sleep sets alone: every state, fewer transitions; same restrictions, every property)")->capture_default_str()->check(CLI::IsMember({"none", "noop", "tick-order", "dpor", "sleep"}));
  explore->add_flag("--lossy", ea.lossy, "Messages may be dropped");
  explore->add_option("--max-drops", ea.max_drops, "With --lossy: at most this many drops per run (default unbounded)");
  explore->add_flag("--symmetry", ea.symmetry, "Symmetry reduction: states equal up to a graph automorphism that keeps targets are one (canonical labelling by nauty, no node cap)");
  explore->add_flag("--absorb", ea.absorb, "Absorb dead copies: a copy its receiver would ignore is removed when it is sent or when its receiver starts to ignore it (untimed; no --lossy or --duplicates; combines with --symmetry, --bags and --reduction none|noop; not with dpor)");
  explore->add_flag("--bags", ea.bags, "Per-destination bags: the copies in flight to a node are one multiset, senders forgotten (Algorithm 2's handler ignores the sender; unordered; not with dpor or sleep)");
  explore->add_option("--threads", ea.threads, "Search on this many threads (oneTBB; reduction none or noop): bfs gives the same states, verdict and shortest counterexample as one thread; dfs stores the state graph in a parallel breadth-first search, then gives one thread's termination verdict and exact message counts (more memory: 12 bytes a transition)")->check(CLI::Range(1u, 1024u));
  explore->add_flag("--timed", ea.timed, "Discrete time: copies delivered 1..delta ticks after their send, timers at their tick");
  explore->add_option("--delta", ea.delta, "Timed mode: the largest delivery delay in ticks")->capture_default_str();
  explore->add_option("--crashes", ea.crashes, "At most this many node crashes per run")->capture_default_str();
  explore->add_option("--duplicates", ea.duplicates, "At most this many duplicated messages per run")->capture_default_str();
  explore->add_option("--max-states", ea.max_states, "Stop with verdict=bound after this many states")->capture_default_str();
  explore->add_option("--max-depth", ea.max_depth, "Stop with verdict=bound beyond this depth");
  explore->add_option("--max-memory-mib", ea.max_memory_mib, "Stop with verdict=bound when the explorer's tables exceed this")->capture_default_str();
  explore->add_option("--max-seconds", ea.max_seconds, "Stop with verdict=bound after this long")->capture_default_str()->check(cli::nonnegative);
  explore->add_option("--counterexample", ea.counterexample, "Write the counterexample (JSON) here, for wsan replay");
  explore->add_flag("--strict", ea.strict, "Unknown scenario keys are errors, not warnings");

  cli::prove_args pa;
  auto* prove = app.add_subcommand("prove", "The explorer on every connected graph up to N nodes (nauty geng) and every target set up to symmetry");
  prove->add_option("program", pa.program, "The node program: levels (Algorithm 2)");
  prove->add_option("--min-nodes", pa.min_nodes, "Smallest graph size")->capture_default_str();
  prove->add_option("--max-nodes", pa.max_nodes, "Largest graph size (1..8)")->capture_default_str();
  prove->add_option("--semantics", pa.semantics, "unordered | fifo")->capture_default_str()->check(CLI::IsMember({"unordered", "fifo"}));
  prove->add_option("--reduction", pa.reduction, "none | noop | dpor (with --no-symmetry, unordered, no --bags); default noop, and none with --absorb (which leaves noop nothing to skip but costs it a trial delivery per action)")->check(CLI::IsMember({"none", "noop", "dpor"}));
  prove->add_flag("--absorb", pa.absorb, "Absorb dead copies (wsan explore --absorb): the same verdicts and exact broadcast counts, far fewer states");
  prove->add_flag("--bags", pa.bags, "Per-destination bags, senders forgotten (wsan explore --bags; unordered)");
  prove->add_option("--k", pa.k, "Only target sets of this size (default: every size)")->check(CLI::Range(std::size_t{1}, std::size_t{8}));
  prove->add_option("--shard", pa.shard, "I/N: only the cases whose number is I modulo N (N processes cover every case once; wsan prove merge joins them)")->capture_default_str();
  prove->add_option("--max-states-per-case", pa.max_states_per_case, "State limit of each exploration (verdict=bound beyond)")->capture_default_str();
  prove->add_flag("--symmetry,!--no-symmetry", pa.symmetry, "Symmetry reduction (default on)");
  prove->add_flag("--progress", pa.progress, "Report progress on stderr every 50 graphs");
  prove->add_option("--geng", pa.geng, "nauty's geng program")->capture_default_str();
  prove->add_option("--out", pa.out, "Write one CSV row per (graph, target set); each completed size is checkpointed in OUT.n<N>.part");
  prove->add_flag("--resume", pa.resume, "With --out: reuse the checkpoints of the sizes an interrupted run completed");
  cli::prove_merge_args pma;
  auto* prove_merge = prove->add_subcommand("merge", "Check that shard files of one campaign are complete, disjoint and made with the same settings; write the joined table");
  prove_merge->add_option("shards", pma.shards, "The --out files of wsan prove --shard I/N, one per shard")->required();
  prove_merge->add_option("--out", pma.out, "The joined table (CSV)");

  cli::promela_args ma;
  auto* promela = app.add_subcommand("promela", "Write a Promela model of a node program on a scenario, for SPIN (baselines/spin)");
  promela->add_option("program", ma.program, "The node program: levels (Algorithm 2)")->required();
  promela->add_option("--scenario", ma.scenario, "Scenario file (JSON)")->required();
  promela->add_option("--semantics", ma.semantics, "unordered | fifo")->capture_default_str()->check(CLI::IsMember({"unordered", "fifo"}));
  promela->add_option("--out", ma.out, "Model file (default: stdout)");

  cli::elect_args ela;
  auto* elect = app.add_subcommand("elect", "Leader election of each event cluster (Algorithm 6), optionally followed by the hop count (Algorithm 7)");
  elect->add_option("--scenario", ela.scenario, "Scenario file (JSON); its targets are the nodes that sensed the event")->required();
  elect->add_flag("--all", ela.all, "Every node sensed the event (one cluster per component; the setting of Fig. 7.7)");
  elect->add_option("--hop-time", ela.hop_time, "T_p + T_t: the time one hop takes (default: the delay model's longest delay)")->check(cli::nonnegative);
  elect->add_option("--d-max", ela.d_max, "Estimated cluster diameter in hops (default: the largest cluster's true diameter)");
  elect->add_option("--initial-delay", ela.initial_delay, "Delay before a member's first broadcast")->capture_default_str()->check(cli::nonnegative);
  elect->add_option("--skew", ela.skew, "Members detect the event up to this much late (uniform, seeded)")->capture_default_str()->check(cli::nonnegative);
  elect->add_option("--driver", ela.driver, "async | rounds")->capture_default_str()->check(CLI::IsMember({"async", "rounds"}));
  elect->add_option("--delay", ela.delay, "Async delay model: fixed:D | uniform:A,B | exponential:MEAN")->capture_default_str();
  elect->add_option("--loss", ela.loss, "Async: per-copy message loss probability in [0, 1)")->capture_default_str()->check(cli::probability);
  elect->add_option("--seed", ela.seed, "Seed of the skews and the asynchronous driver")->capture_default_str();
  elect->add_flag("--hop-count", ela.hop_count, "Then run Algorithm 7 and check every node's map against BFS");

  cli::allocate_args aa;
  auto* allocate = app.add_subcommand("allocate", "Many UGVs serving a scenario's targets: Algorithm 8 (greedy), the simple allocation, the genetic allocator or the exact optimum");
  allocate->add_option("--scenario", aa.scenario, "Scenario file with positions, targets (the tasks) and UGVs")->required();
  allocate->add_option("--method", aa.method, "greedy (Algorithm 8) | simple (no coordination) | ga (genetic, the seed's benchmark) | exact (subset DP, <= 16 tasks)")
      ->capture_default_str()->check(CLI::IsMember({"greedy", "simple", "ga", "exact"}));
  allocate->add_option("--travel", aa.travel, "greedy/simple: hops (node to node) | controller (Algorithm 3's listener ring)")->capture_default_str()->check(CLI::IsMember({"hops", "controller"}));
  allocate->add_option("--driver", aa.driver, "greedy: allocation rounds under rounds | async")->capture_default_str()->check(CLI::IsMember({"rounds", "async"}));
  allocate->add_option("--delay", aa.delay, "Async delay model: fixed:D | uniform:A,B | exponential:MEAN")->capture_default_str();
  allocate->add_option("--metric", aa.metric, "ga/exact: euclidean (straight lines) | descent (the hop model's paths)")->capture_default_str()->check(CLI::IsMember({"euclidean", "descent"}));
  allocate->add_option("--population", aa.population, "ga: population size")->capture_default_str();
  allocate->add_option("--generations", aa.generations, "ga: generations")->capture_default_str();
  allocate->add_option("--speed", aa.speed, "UGV speed (distance per time unit), for the makespan")->capture_default_str()->check(cli::positive);
  allocate->add_option("--seed", aa.seed, "Seed of the genetic allocator and the asynchronous driver")->capture_default_str();
  allocate->add_option("--trace", aa.trace, "greedy/simple: write the rounds and the UGVs' paths as JSON");

  cli::holes_args ha;
  auto* holes = app.add_subcommand("holes", "Coverage holes from connectivity alone (Rips complex, H1 over GF(2)), against the ground truth");
  holes->add_option("--scenario", ha.scenario, "Scenario file (positions for the ground truth)")->required();
  holes->add_option("--out", ha.out, "Write the hole boundaries and the ground truth as JSON");
  holes->add_option("--step", ha.step, "Ground-truth grid step (default r_s/20)")->check(cli::nonnegative);
  holes->add_flag("--loose", ha.loose, "Fundamental cycles instead of tight hole boundaries (faster)");
  holes->add_flag("--allow-small-rs", ha.allow_small_rs, "Go on when r_s < r_c/sqrt(3) (detection can then miss holes)");
  cli::patch_args pa2;
  auto* patch = app.add_subcommand("patch", "Patch every coverage hole with UGVs (Algorithm 10) and write the patched scenario");
  patch->add_option("--scenario", pa2.scenario, "Scenario file with positions")->required();
  patch->add_option("--out", pa2.out, "The patched scenario (JSON)")->required();
  patch->add_option("--ugvs", pa2.ugvs, "UGVs (the scenario's first, then the field's corners)")->capture_default_str();
  patch->add_option("--reach", pa2.reach, "Placement distance from both ends of the edge, in r_c")->capture_default_str()->check(cli::positive);
  patch->add_option("--max-added", pa2.max_added, "Stop after this many nodes")->capture_default_str();
  patch->add_flag("--audit", pa2.audit, "Ground truth after every placement (new_holes, uncovered_splits)");
  patch->add_flag("--reference", pa2.reference, "Also count the farthest-point reference placement (needs coordinates)");
  patch->add_flag("--allow-small-rs", pa2.allow_small_rs, "Go on when r_s < r_c/sqrt(3)");

  cli::tour_args ta;
  auto* tour = app.add_subcommand("tour", "One UGV visiting every target (Algorithm 9, nearest neighbour, or the exact tour for Eq. 4.1)");
  tour->add_option("--scenario", ta.scenario, "Scenario file with positions, targets (the destinations) and a UGV")->required();
  tour->add_option("--method", ta.method, "wsan-nn (Algorithm 9) | wsan-nn-literal (as printed) | nn | exact")->capture_default_str()->check(CLI::IsMember({"wsan-nn", "wsan-nn-literal", "nn", "exact"}));
  tour->add_option("--P", ta.p, "Weight of distance in Eq. 4.1")->capture_default_str()->check(cli::nonnegative);
  tour->add_option("--Q", ta.q, "Weight of heading change (degrees) in Eq. 4.1")->capture_default_str()->check(cli::nonnegative);
  tour->add_option("--ugv", ta.ugv, "Index of the UGV in the scenario")->capture_default_str();

  cli::navigate_args na;
  auto* navigate = app.add_subcommand("navigate", "One UGV mission through actuator-triplet potential fields (Algorithm 3 or 5)");
  navigate->add_option("--scenario", na.scenario, "Scenario file with positions and a UGV (JSON)")->required();
  navigate->add_option("--control", na.control, "centralized (Algorithm 3) | distributed (Algorithm 5, a message protocol) | one-beacon (baseline: node to node down the levels, O'Hara et al.) | one-beacon-early (baseline: switch as soon as a lower level is heard, Li et al.)")->capture_default_str()->check(CLI::IsMember({"centralized", "distributed", "one-beacon", "one-beacon-early"}));
  navigate->add_option("--driver", na.driver, "distributed: async (event simulator, delays 0.5..1.5) | rounds")->capture_default_str()->check(CLI::IsMember({"async", "rounds"}));
  navigate->add_option("--dead-fraction", na.dead_fraction, "distributed: probability that a node fails when switched on as an actuator (§7)")->capture_default_str()->check(cli::probability);
  navigate->add_option("--loss", na.loss, "distributed, async: per-copy message loss probability")->capture_default_str()->check(cli::probability);
  navigate->add_option("--retries", na.retries, "distributed: repetitions of a request, query, wake-up or switch-off")->capture_default_str()->check(CLI::Range(0u, 1000u));
  navigate->add_option("--amplitudes", na.amplitudes, "Amplitudes a_A a_B a_C (Eq. 3.1)")->expected(3)->capture_default_str();
  navigate->add_option("--amplitude-policy", na.amplitude_policy, "clamp (to the admissible range) | refuse | as_is, for unequal amplitudes")->capture_default_str()->check(CLI::IsMember({"clamp", "refuse", "as_is"}));
  navigate->add_flag("--drop-node", na.drop_node, "The seed's degree-one remedy: a node dropped at the start acts as A in the first phase");
  navigate->add_flag("--backtracking", na.backtracking, "distributed: return to the previous spot and try another B when stuck (not in the seed)");
  navigate->add_option("--actuators", na.actuators, "3 (triplets) | 1 (the one-actuator variant: only base nodes)")->capture_default_str()->check(CLI::IsMember({1u, 3u}));
  navigate->add_option("--assist", na.assist, "common (a neighbour of both B and C, default) | any (as printed in Algorithm 3)")->capture_default_str()->check(CLI::IsMember({"common", "any"}));
  navigate->add_option("--ugv", na.ugv, "Index of the UGV in the scenario")->capture_default_str();
  navigate->add_option("--listeners", na.listeners, "Ring listeners k (>= 3)")->capture_default_str();
  navigate->add_option("--ring-radius", na.ring_radius, "Ring radius rho (default r_c/20)")->check(cli::nonnegative);
  navigate->add_option("--step", na.step, "Step length (default: the ring radius, as in the seed's simulation)")->check(cli::nonnegative);
  navigate->add_option("--exponent", na.exponent, "Path-loss exponent m >= 1")->capture_default_str()->check(cli::at_least_one);
  navigate->add_option("--noise", na.noise, "Gaussian ranging noise sigma")->capture_default_str()->check(cli::nonnegative);
  navigate->add_option("--miss", na.miss, "Probability that a listener misses a reading")->capture_default_str()->check(cli::probability);
  navigate->add_option("--tolerance", na.tolerance, "Relative local-minimum tolerance")->capture_default_str()->check(cli::nonnegative);
  navigate->add_option("--ompl", na.ompl_iterations, "Also plan OMPL's optimal path (RRT*, this many iterations) from the start to where the UGV ended: R_ompl = d / d_OMPL");
  navigate->add_option("--seed", na.seed, "Seed of the reading noise, the failures and the radio")->capture_default_str();
  navigate->add_option("--trace", na.trace, "Write the trajectory (CSV)");
  navigate->add_option("--triplets", na.triplets, "Write the (A, B, C) triplets, their levels and the stops (CSV)");

  cli::render_args rna;
  auto* render = app.add_subcommand("render", "Draw a scenario and a run as SVG: levels, edges, targets, triplets, minima, trajectories, coverage, holes, patch nodes");
  render->add_option("--scenario", rna.scenario, "Scenario file (a patched one from wsan patch draws its added nodes as patch nodes)")->required();
  render->add_option("--trace", rna.trace, "Trajectory: wsan navigate --trace (CSV) or wsan allocate --trace (JSON)");
  render->add_option("--triplets", rna.triplets, "wsan navigate --triplets (CSV): the triplets and local minima");
  render->add_option("--holes", rna.holes, "wsan holes --out (JSON): hole boundary cycles");
  render->add_flag("--coverage", rna.coverage, "Draw the sensing disks (radius r_s)");
  render->add_flag("--no-edges", rna.no_edges, "Leave out the communication edges");
  render->add_option("--title", rna.title, "Title above the drawing");
  render->add_option("--width", rna.width, "Width in pixels")->capture_default_str();
  render->add_option("--out", rna.out, "SVG file to write")->required();

  cli::view_args vwa;
  auto* view = app.add_subcommand("view", "One self-contained HTML file that replays a run step by step (play/pause/step, slider)");
  view->add_option("--scenario", vwa.scenario, "Scenario file")->required();
  view->add_option("--counterexample", vwa.counterexample, "An explorer counterexample (wsan explore --counterexample)");
  view->add_option("--trace", vwa.trace, "A UGV mission: wsan navigate --trace (CSV)");
  view->add_option("--triplets", vwa.triplets, "With --trace: wsan navigate --triplets (CSV), to show the active actuators of each phase");
  view->add_flag("--levels-run", vwa.levels_run, "Run Algorithm 2 under the event simulator and replay its messages");
  view->add_option("--seed", vwa.seed, "--levels-run: the simulator's seed")->capture_default_str();
  view->add_option("--delay", vwa.delay, "--levels-run: delay model")->capture_default_str();
  view->add_option("--title", vwa.title, "Page title");
  view->add_option("--out", vwa.out, "HTML file to write")->required();

  auto* hw = app.add_subcommand("hw", "The hardware testbed of Ch. 6: a Pioneer 3-DX over ARCOS and Cricket motes (or their emulators)");
  hw->require_subcommand(1);
  cli::hw_navigate_args hna;
  auto* hw_nav = hw->add_subcommand("navigate", "Potential-field navigation on the hardware stack; logs the trajectory, minima and potentials");
  hw_nav->add_option("--robot", hna.robot, "tcp:HOST:PORT or serial:DEVICE[@BAUD] (default 9600)")->required();
  hw_nav->add_option("--listeners", hna.listeners, "The listeners' ports in the lab file's order: serial:DEV[@BAUD],... (default 115200)")->required();
  hw_nav->add_option("--lab", hna.lab, "Lab file (JSON): beacons, listeners, target, step")->required();
  hw_nav->add_option("--step", hna.step, "Step length in metres (default: the lab's, 0.15)")->check(cli::nonnegative);
  hw_nav->add_option("--samples", hna.samples, "Fresh ranged readings averaged per listener and beacon at each step")->capture_default_str()->check(CLI::Range(1, 100));
  hw_nav->add_option("--log", hna.log, "Directory for trajectory.csv, potentials.csv, minima.csv");
  cli::hw_emulate_args hea;
  auto* hw_emu = hw->add_subcommand("emulate", "Start the Pioneer emulator (TCP and a pseudo-terminal) and the Cricket listener emulators; ports printed");
  hw_emu->add_option("--lab", hea.lab, "Lab file (JSON)")->required();
  hw_emu->add_option("--port", hea.port, "TCP port (0: any free one; the standard simulator uses 8101)")->capture_default_str()->check(CLI::Range(0, 65535));
  hw_emu->add_option("--watchdog-ms", hea.watchdog_ms, "Stop the robot after this long without a command (default: the lab's, 2000)");
  hw_emu->add_flag("--once", hea.once, "Exit after the first client session");
  hw_emu->add_option("--seconds", hea.seconds, "Exit after this long (0: until SIGINT)")->capture_default_str()->check(cli::nonnegative);

  cli::report_args rpa;
  auto* report = app.add_subcommand("report", "Every experiment of Chapter 7 with every baseline: DIR/index.html, DIR/report.md, plots and data");
  report->add_option("--out", rpa.out, "Output directory (required; with --shard, where shard-I.json goes)");
  report->add_flag("--quick", rpa.quick, "Fewer points and trials (under a minute)");
  report->add_option("--trials", rpa.trials, "Trials per point (default: each figure's own; 20–40 full, 1–4 quick)");
  report->add_option("--seed", rpa.seed, "Report seed: trial t of every point uses network seed S + t")->capture_default_str();
  report->add_option("--only", rpa.only, "Run one figure: fig7.1 … fig7.9, fig7.10/fig7.11, obstacles, faults, proofs");
  report->add_flag("--resume", rpa.resume, "Skip every figure already written to DIR with the same parameters");
  report->add_option("--threads", rpa.threads, "Worker threads (default: all cores)");
  report->add_option("--shard", rpa.shard, "I/N: only this shard's share of every figure's trials, into OUT/shard-I.json (wsan report merge makes the report)");
  cli::report_merge_args rma;
  auto* report_merge = report->add_subcommand("merge", "Check that report shards are complete, disjoint and made with the same settings; write the report from their trials");
  report_merge->add_option("shards", rma.shards, "The OUT/shard-I.json files of wsan report --shard I/N, one per shard")->required();
  report_merge->add_option("--out", rma.out, "The report's directory")->required();
  report_merge->add_option("--threads", rma.threads, "Worker threads for the figures shards leave to the merge (fig7.1, proofs; default: all cores)");

  cli::replay_args ra;
  auto* replay = app.add_subcommand("replay", "Replay a counterexample saved by wsan explore and check it reaches the same state");
  replay->add_option("file", ra.file, "Counterexample file (JSON)")->required();
  replay->add_option("--scenario", ra.scenario, "Scenario file to use instead of the path saved in the counterexample");

  cli::require_finite_numbers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --help-all exit 0; every other command-line error exits 2, whatever CLI11's own code
    // (104 ... 114) for its kind: the contract is docs/cli.md's table, checked by tests/cli_test.sh.
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    // no output may be one of the inputs, or another output (levels --out S.json used to overwrite S.json)
    using files = std::vector<std::pair<const char*, std::string>>;
    if (*levels) cli::refuse_overwriting_inputs(files{{"--out", la.out}}, files{{"--scenario", la.scenario}});
    if (*explore) cli::refuse_overwriting_inputs(files{{"--counterexample", ea.counterexample}}, files{{"--scenario", ea.scenario}});
    if (*promela) cli::refuse_overwriting_inputs(files{{"--out", ma.out}}, files{{"--scenario", ma.scenario}});
    if (*allocate) cli::refuse_overwriting_inputs(files{{"--trace", aa.trace}}, files{{"--scenario", aa.scenario}});
    if (*holes) cli::refuse_overwriting_inputs(files{{"--out", ha.out}}, files{{"--scenario", ha.scenario}});
    if (*patch) cli::refuse_overwriting_inputs(files{{"--out", pa2.out}}, files{{"--scenario", pa2.scenario}});
    if (*navigate) cli::refuse_overwriting_inputs(files{{"--trace", na.trace}, {"--triplets", na.triplets}}, files{{"--scenario", na.scenario}});
    if (*render)
      cli::refuse_overwriting_inputs(files{{"--out", rna.out}}, files{{"--scenario", rna.scenario}, {"--trace", rna.trace}, {"--triplets", rna.triplets}, {"--holes", rna.holes}});
    if (*view)
      cli::refuse_overwriting_inputs(files{{"--out", vwa.out}}, files{{"--scenario", vwa.scenario}, {"--counterexample", vwa.counterexample}, {"--trace", vwa.trace}, {"--triplets", vwa.triplets}});
    if (*deploy) return cli::run_deploy(da);
    if (*levels) return cli::run_levels(la);
    if (*explore) return cli::run_explore(ea);
    if (*replay) return cli::run_replay(ra);
    if (*report_merge) return cli::run_report_merge(rma);
    if (*report) return cli::run_report(rpa);
    if (*hw_nav) return cli::run_hw_navigate(hna);
    if (*hw_emu) return cli::run_hw_emulate(hea);
    if (*render) return cli::run_render(rna);
    if (*view) return cli::run_view(vwa);
    if (*prove_merge) return cli::run_prove_merge(pma);
    if (*prove) return cli::run_prove(pa);
    if (*promela) return cli::run_promela(ma);
    if (*navigate) return cli::run_navigate(na);
    if (*elect) return cli::run_elect(ela);
    if (*tour) return cli::run_tour(ta);
    if (*allocate) return cli::run_allocate(aa);
    if (*holes) return cli::run_holes(ha);
    if (*patch) return cli::run_patch(pa2);
  } catch (const usage_error& e) {
    std::cerr << "wsan: error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {  // what escaped the estimates: say so, not just "std::bad_alloc"
    std::cerr << "wsan: error: out of memory: this input or these parameters need more memory than the process may use (std::bad_alloc)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "wsan: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
