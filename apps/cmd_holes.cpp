// wsan holes / wsan patch — coordinate-free coverage-hole detection (holes.hpp) against the ground truth
// (coverage.hpp), and Algorithm 10's patching with UGVs (patching.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "wsan/holes/coverage.hpp"
#include "wsan/detail/atomic_file.hpp"
#include "wsan/holes/decentralized.hpp"
#include "wsan/holes/holes.hpp"
#include "wsan/holes/patching.hpp"
#include "wsan/run/event_sim.hpp"
#include "wsan/run/rounds.hpp"
#include "wsan/core/scenario.hpp"

namespace wsan::cli {

namespace {
void check_rs(const world& w, bool allow, const std::string& source) {
  if (!(w.rs > 0)) throw scenario_error(source + ": rs: the sensing radius must be > 0");
  if (w.rs < w.rc / std::sqrt(3.0) * (1 - 1e-12)) {
    if (!allow)
      throw scenario_error(source + ": rs = " + std::to_string(w.rs) + " < rc/sqrt(3) = " + std::to_string(w.rc / std::sqrt(3.0)) +
                        ": a Rips triangle can hide an uncovered area, so detection can miss holes (§4.3); pass --allow-small-rs to go on");
    std::cerr << "wsan: warning: rs < rc/sqrt(3): detection can miss holes hidden inside Rips triangles\n";
  }
}
/// Ground-truth holes that lie in no detected cycle (misses) and cycles that enclose none (false alarms).
std::pair<std::size_t, std::size_t> compare(const world& w, const hole_report& rep, const coverage_truth& t) {
  std::vector<std::vector<point>> polys;
  for (const auto& c : rep.cycles) {
    std::vector<point> p;
    for (node_id v : c) p.push_back(w.positions[v]);
    polys.push_back(std::move(p));
  }
  std::size_t missed = 0, false_alarms = 0;
  for (const auto& h : t.holes) {
    bool in = false;
    for (const auto& p : polys) in = in || inside_polygon(p, h.sample);
    missed += !in;
  }
  for (const auto& p : polys) {
    bool any = false;
    for (const auto& h : t.holes) any = any || inside_polygon(p, h.sample);
    false_alarms += !any;
  }
  return {missed, false_alarms};
}
}  // namespace

int run_holes(const holes_args& a, const world* given, std::ostream& out) {
  scenario_options so;
  const scenario sc = given ? checked_given(*given, so) : load_scenario_warning(a.scenario, so);
  const world& w = given ? *given : sc.w;
  hole_options ho;
  ho.tighten = !a.loose;
  if (a.detector != "centralized" && a.detector != "decentralized")
    throw usage_error("--detector: expected centralized or decentralized, got \"" + a.detector + "\"");
  if (a.driver != "rounds" && a.driver != "async") throw usage_error("--driver: expected rounds or async, got \"" + a.driver + "\"");
  const auto t0 = std::chrono::steady_clock::now();
  hole_report rep;
  std::ostringstream extra;
  if (a.detector == "centralized") {
    rep = detect_holes(w.comm, w.dead, ho);
  } else {
    // The node program under a driver; the summary is what the nodes' states say together.
    decentralized_hole_options o;
    o.collapse_pairs = a.collapse_pairs;
    o.edge_collapse = !a.no_edge_collapse;
    o.tighten = !a.loose;
    const hole_detection_program p(w.comm, w.dead, o);
    message_counter mc(w.num_nodes());
    std::vector<hole_detection_state> states;
    run_result rr;
    if (a.driver == "rounds") {
      round_driver<hole_detection_program, message_counter> d(w.comm, p, mc);
      d.set_dead(w.dead);
      rr = d.run(~std::uint64_t{0});
      states = d.states();
    } else {
      event_simulator<hole_detection_program, message_counter> d(w.comm, p, {.delay = delay_model::exponential(1), .loss = 0, .seed = a.seed}, mc);
      d.set_dead(w.dead);
      rr = d.run();
      states = d.states();
    }
    const auto s = summarize(states, w.dead);
    if (!s.complete || !s.agreed) throw std::logic_error("holes --detector decentralized: the nodes did not finish or disagree (a bug; please report it)");
    const auto size = count_flag_complex(w.comm, w.dead);
    rep.nodes = size.nodes, rep.edges = size.edges, rep.triangles = size.triangles;
    rep.components = s.components, rep.beta1 = s.beta1;
    rep.cycles = s.cycles, rep.boundary_nodes = s.boundary_nodes;
    const std::size_t alive = rep.nodes;
    extra << "driver=" << a.driver << "\nrounds=" << p.rounds() << "\nend_time=" << rr.end_time << "\nbroadcasts=" << mc.broadcasts
          << "\nunicasts=" << mc.unicasts << "\nbroadcasts_per_node=" << double(mc.broadcasts) / double(std::max<std::size_t>(alive, 1))
          << "\nmessages_per_node=" << double(mc.messages()) / double(std::max<std::size_t>(alive, 1)) << "\ndeliveries=" << rr.deliveries
          << "\ncore_nodes=" << s.core_nodes << "\ncore_components=" << s.components << "\nlargest_core_component=" << s.largest_component << "\n";
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t cycle_nodes = 0;
  for (const auto& c : rep.cycles) cycle_nodes += c.size();
  out << "detector=" << a.detector << "\n" << extra.str() << "cycle_nodes=" << cycle_nodes << "\nholes=" << rep.beta1 << "\nboundary_nodes=" << rep.boundary_nodes.size() << "\nnodes=" << rep.nodes << "\nedges=" << rep.edges
            << "\ntriangles=" << rep.triangles << "\ncomponents=" << rep.components << "\ndetection_seconds=" << seconds << "\n";
  nlohmann::json j{{"detector", a.detector}, {"holes", rep.beta1}, {"cycles", rep.cycles}, {"boundary_nodes", rep.boundary_nodes}};
  if (w.has_positions() && w.num_nodes() > 0) {
    check_rs(w, a.allow_small_rs, scenario_source(given, a.scenario));
    const auto t = coverage_ground_truth(w, a.step);
    const auto [missed, false_alarms] = compare(w, rep, t);
    out << "uncovered_area=" << t.hole_area << "\nground_truth_components=" << t.holes.size() << "\nmissed=" << missed
              << "\nfalse_alarms=" << false_alarms << "\ngrid_step=" << t.step << "\n";
    nlohmann::json gt = nlohmann::json::array();
    for (const auto& h : t.holes) gt.push_back({{"area", h.area}, {"x", h.sample.x()}, {"y", h.sample.y()}});
    j["ground_truth"] = gt;
    j["uncovered_area"] = t.hole_area;
  }
  if (!a.out.empty()) {
    detail::write_file_atomically(a.out, [&](std::ostream& o) { o << j.dump(1) << "\n"; });
    out << "out=" << a.out << "\n";
  }
  return 0;
}

int run_patch(const patch_args& a, const world* given, std::ostream& out) {
  scenario_options so;
  const scenario sc = given ? checked_given(*given, so) : load_scenario_warning(a.scenario, so);
  world w = given ? *given : sc.w;
  if (!w.has_positions() || w.num_nodes() == 0) throw scenario_error(scenario_source(given, a.scenario) + ": patch needs node positions");
  check_rs(w, a.allow_small_rs, scenario_source(given, a.scenario));
  if (a.ugvs == 0) throw usage_error("--ugvs must be >= 1");
  detail::require_memory<usage_error>("--ugvs " + std::to_string(a.ugvs), 256.0 * double(a.ugvs));  // start, position, path, route per UGV
  if (!(a.reach > 0 && a.reach <= 1)) throw usage_error("--reach must be in (0, 1]");
  std::vector<point> starts;
  for (const auto& u : w.ugvs) starts.push_back(u.position);
  for (std::size_t k = starts.size(); k < a.ugvs; ++k)  // more UGVs than the scenario has: at the field's corners
    starts.push_back(k % 4 == 0 ? point(w.field.x0, w.field.y0) : k % 4 == 1 ? point(w.field.x1, w.field.y1)
                     : k % 4 == 2 ? point(w.field.x1, w.field.y0) : point(w.field.x0, w.field.y1));
  starts.resize(a.ugvs);
  if (a.placement != "seed" && a.placement != "survey") throw usage_error("--placement: expected seed or survey, got \"" + a.placement + "\"");
  if (a.detector != "centralized" && a.detector != "decentralized")
    throw usage_error("--detector: expected centralized or decentralized, got \"" + a.detector + "\"");
  patch_options o;
  o.placement = a.placement == "survey" ? patch_options::placement_rule::survey : patch_options::placement_rule::seed;
  o.detector = a.detector == "decentralized" ? patch_options::detector_rule::decentralized : patch_options::detector_rule::centralized;
  o.window_hops = a.window_hops;
  o.decentralized.collapse_pairs = a.collapse_pairs;
  o.reach = a.reach;
  o.allow_small_rs = a.allow_small_rs;
  o.max_added = a.max_added;
  o.audit = a.audit;
  const auto r = patch_holes(w, starts, o);
  const std::size_t reference = a.reference ? farthest_point_patching(w, a.max_added) : 0;
  out << "complete=" << (r.complete ? "true" : "false") << "\nreason=" << r.reason << "\nadded=" << r.added << "\ntrials=" << r.trials
            << "\nholes_before=" << r.holes_before << "\nholes_after=" << r.holes_after << "\nground_truth_before=" << r.truth_holes_before
            << "\nground_truth_after=" << r.truth_holes_after << "\nuncovered_area_before=" << r.uncovered_before
            << "\nuncovered_area_after=" << r.uncovered_after << "\nugv_distance=" << r.ugv_distance << "\nugvs=" << starts.size()
            << "\nlower_bound=" << std::ceil(r.uncovered_before / (3.14159265358979323846 * w.rs * w.rs)) << "\nstuck=" << r.stuck
            << "\nrips_splits=" << r.splits << "\nplacement=" << a.placement << "\ndetector=" << a.detector << "\nmeasured_covered=" << r.measured_covered
            << "\nsurvey_distance=" << r.survey_distance << "\n";
  if (a.detector == "decentralized") {
    const std::size_t alive = w.num_nodes() - std::size_t(std::count(w.dead.begin(), w.dead.end(), char(1)));
    out << "window_hops=" << a.window_hops << "\ndetection_runs=" << r.detection_runs << "\ndetection_messages=" << r.detection_messages
        << "\ndetection_messages_per_node=" << double(r.detection_messages) / double(std::max<std::size_t>(alive, 1))
        << "\nnetwork_runs=" << r.network_runs << "\nwindow_runs=" << r.detection_runs - r.network_runs << "\nmean_window_nodes="
        << double(r.window_nodes) / double(std::max<std::uint64_t>(r.detection_runs - r.network_runs, 1)) << "\n";
  }
  if (a.audit) out << "new_holes=" << r.new_holes << "\nuncovered_splits=" << r.truth_splits << "\n";
  if (a.reference) out << "reference_added=" << reference << "\n";
  nlohmann::json meta{{"generator", "wsan patch"},
                      {"meta", {{"patched_from", a.scenario}, {"added", r.added}, {"holes_before", r.holes_before}, {"holes_after", r.holes_after},
                                {"placement", a.placement}, {"detector", a.detector}, {"complete", r.complete}}}};
  if (!a.out.empty()) {  // the CLI requires --out; the report may skip the file
    save_scenario(a.out, r.patched, meta);
    out << "out=" << a.out << "\n";
  }
  return r.complete ? 0 : 4;
}

}  // namespace wsan::cli

namespace wsan::cli {

void add_holes_command(CLI::App& app, command_list& out) {
  auto ha = std::make_shared<holes_args>();
  auto* holes = app.add_subcommand("holes", "Coverage holes from connectivity alone (Rips complex, H1 over GF(2)), against the ground truth");
  holes->add_option("--scenario", ha->scenario, "Scenario file (positions for the ground truth)")->required();
  holes->add_option("--out", ha->out, "Write the hole boundaries and the ground truth as JSON");
  holes->add_option("--step", ha->step, "Ground-truth grid step (default r_s/20)")->check(nonnegative);
  holes->add_flag("--loose", ha->loose, "Fundamental cycles instead of tight hole boundaries (faster)");
  holes->add_flag("--allow-small-rs", ha->allow_small_rs, "Go on when r_s < r_c/sqrt(3) (detection can then miss holes)");
  holes->add_option("--detector", ha->detector, "centralized (the Rips complex at once) or decentralized (the node program of holes/decentralized.hpp)")
      ->capture_default_str()->check(CLI::IsMember({"centralized", "decentralized"}));
  holes->add_option("--driver", ha->driver, "Decentralized: rounds (synchronous) or async (the event simulator, exponential delays)")
      ->capture_default_str()->check(CLI::IsMember({"rounds", "async"}));
  holes->add_option("--collapse-pairs", ha->collapse_pairs, "Decentralized: reduction step pairs (3 rounds each; 0: gather the whole network)")
      ->capture_default_str();
  holes->add_flag("--no-edge-collapse", ha->no_edge_collapse, "Decentralized: vertex collapses only (tight cycles, larger core)");
  holes->add_option("--seed", ha->seed, "Decentralized, async: the seed of the delays")->capture_default_str();
  out.push_back({holes, [ha] {
    refuse_overwriting_inputs({{"--out", ha->out}}, {{"--scenario", ha->scenario}});
    return run_holes(*ha);
  }});
}

void add_patch_command(CLI::App& app, command_list& out) {
  auto pa2 = std::make_shared<patch_args>();
  auto* patch = app.add_subcommand("patch", "Patch every coverage hole with UGVs (Algorithm 10) and write the patched scenario");
  patch->add_option("--scenario", pa2->scenario, "Scenario file with positions")->required();
  patch->add_option("--out", pa2->out, "The patched scenario (JSON)")->required();
  patch->add_option("--ugvs", pa2->ugvs, "UGVs (the scenario's first, then the field's corners)")->capture_default_str();
  patch->add_option("--reach", pa2->reach, "Placement distance from both ends of the edge, in r_c")->capture_default_str()->check(positive);
  patch->add_option("--max-added", pa2->max_added, "Stop after this many nodes")->capture_default_str();
  patch->add_flag("--audit", pa2->audit, "Ground truth after every placement (new_holes, uncovered_splits)");
  patch->add_flag("--reference", pa2->reference, "Also count the farthest-point reference placement (needs coordinates)");
  patch->add_flag("--allow-small-rs", pa2->allow_small_rs, "Go on when r_s < r_c/sqrt(3)");
  patch->add_option("--placement", pa2->placement,
                    "seed (Algorithm 10: a node per boundary edge per round) or survey (measure the hole, place where it covers most)")
      ->capture_default_str()->check(CLI::IsMember({"seed", "survey"}));
  patch->add_option("--detector", pa2->detector,
                    "centralized (the Rips complex after every placement) or decentralized (the node program, in a window around the hole)")
      ->capture_default_str()->check(CLI::IsMember({"centralized", "decentralized"}));
  patch->add_option("--collapse-pairs", pa2->collapse_pairs, "Decentralized: reduction step pairs of every detector run (0: gather all)")
      ->capture_default_str();
  patch->add_option("--window-hops", pa2->window_hops, "Decentralized: re-detect within this many hops of the hole's nodes")
      ->capture_default_str()->check(CLI::Range(std::size_t{1}, std::size_t{1000}));
  out.push_back({patch, [pa2] {
    refuse_overwriting_inputs({{"--out", pa2->out}}, {{"--scenario", pa2->scenario}});
    return run_patch(*pa2);
  }});
}

}  // namespace wsan::cli
