// wsan explore / wsan replay — the exhaustive interleaving explorer on a scenario, and the replay of a
// counterexample it saved.
#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "replay.hpp"
#include "wsan/detail/atomic_file.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/run/explorer.hpp"
#include "wsan/run/nauty_labeller.hpp"
#include "wsan/run/tbb_executor.hpp"
#include "wsan/levels/levels_counterexample.hpp"
#include "wsan/core/scenario.hpp"
#include "wsan/core/version.hpp"
#include "wsan/detail/input_file.hpp"
#include "wsan/detail/strict_json.hpp"

namespace wsan::cli {
namespace {

using prog = level_assignment_program;
using x_t = explorer<prog>;
using action = x_t::action;

explore_options to_options(const explore_args& a) {
  explore_options o;
  if (a.semantics == "unordered") o.semantics = network_semantics::unordered;
  else if (a.semantics == "fifo") o.semantics = network_semantics::fifo;
  else throw usage_error("--semantics: expected unordered or fifo, got \"" + a.semantics + "\"");
  const bool depth_first_only = a.reduction == "dpor" || a.reduction == "sleep";
  if (a.search == "bfs" || (a.search.empty() && !depth_first_only)) o.search = search_order::bfs;
  else if (a.search == "dfs" || a.search.empty()) o.search = search_order::dfs;
  else if (a.search == "random") o.search = search_order::random;
  else if (a.search == "pct") o.search = search_order::pct;
  else throw usage_error("--search: expected bfs, dfs, random or pct, got \"" + a.search + "\"");
  const bool sampled = o.search == search_order::random || o.search == search_order::pct;
  if (sampled && depth_first_only) throw usage_error("--search " + a.search + " samples runs: it cannot be combined with --reduction " + a.reduction);
  o.runs = a.runs;
  o.seed = a.seed;
  o.pct_depth = a.pct_depth;
  if (a.reduction == "none") o.reduction = explore_reduction::none;
  else if (a.reduction == "noop") o.reduction = explore_reduction::noop;
  else if (a.reduction == "tick-order") o.reduction = explore_reduction::tick_order;
  else if (a.reduction == "dpor") o.reduction = explore_reduction::dpor;
  else if (a.reduction == "sleep") o.reduction = explore_reduction::sleep;
  else throw usage_error("--reduction: expected none, noop, tick-order, dpor or sleep, got \"" + a.reduction + "\"");
  if (depth_first_only) {
    const std::string r = "--reduction " + a.reduction;
    if (o.search == search_order::bfs) throw usage_error(r + " is a depth-first search: drop --search bfs");
    if (a.semantics != "unordered") throw usage_error(r + " needs --semantics unordered");
    if (a.timed) throw usage_error(r + " is untimed (with --timed use --reduction tick-order)");
    if (a.lossy || a.crashes > 0 || a.duplicates > 0) throw usage_error(r + " explores deliveries and timers only: no --lossy, --crashes or --duplicates");
    if (a.symmetry) throw usage_error(r + " cannot be combined with --symmetry");
  }
  if (o.reduction == explore_reduction::tick_order && !a.timed) throw usage_error("--reduction tick-order needs --timed");
  if (a.absorb) {
    if (a.timed || a.lossy || a.duplicates > 0) throw usage_error("--absorb is untimed and cannot be combined with --lossy or --duplicates (a dead copy could be dropped or duplicated)");
    if (o.reduction == explore_reduction::tick_order || o.reduction == explore_reduction::sleep || o.reduction == explore_reduction::dpor)
      throw usage_error("--absorb cannot be combined with --reduction " + a.reduction + (o.reduction == explore_reduction::dpor ? " (an absorbed copy hides a race dpor needs; proofs/explorer.md)" : ""));
  }
  if (a.bags) {
    if (a.semantics != "unordered") throw usage_error("--bags needs --semantics unordered (a fifo link is ordered by sender)");
    if (depth_first_only) throw usage_error("--bags cannot be combined with --reduction " + a.reduction);
  }
  o.absorb = a.absorb;
  o.merge_senders = a.bags;
  if (a.symmetry) o.labeller = nauty_labeller();  // canonical labelling: no node cap
  if (a.threads > 1) {
    if (o.search != search_order::bfs && o.search != search_order::dfs) throw usage_error("--threads needs --search bfs or dfs (exhaustive searches; random and pct runs are independent: shard them)");
    if (o.reduction != explore_reduction::none && o.reduction != explore_reduction::noop) throw usage_error("--threads needs --reduction none or noop");
    o.threads = a.threads;
    o.executor = tbb_executor(a.threads);
  }
  if (a.max_states == 0) throw usage_error("--max-states must be >= 1");
  if (!(a.max_seconds > 0)) throw usage_error("--max-seconds must be > 0");
  if (a.timed && a.delta == 0) throw usage_error("--delta must be >= 1");
  o.timed = a.timed;
  o.symmetry = a.symmetry;
  o.delta = a.delta;
  o.lossy = a.lossy;
  if (a.max_drops != ~0u && !a.lossy) throw usage_error("--max-drops needs --lossy");
  o.max_drops = a.max_drops;
  o.max_crashes = a.crashes;
  o.max_duplicates = a.duplicates;
  o.max_states = a.max_states;
  o.max_depth = a.max_depth;
  o.max_memory_mib = a.max_memory_mib;
  o.max_seconds = a.max_seconds;
  return o;
}

nlohmann::json options_json(const explore_args& a, const explore_options& o) {
  return {{"semantics", a.semantics}, {"search", to_string(o.search)}, {"lossy", a.lossy}, {"max_drops", a.max_drops}, {"crashes", a.crashes},
          {"duplicates", a.duplicates}, {"reduction", a.reduction}, {"timed", a.timed}, {"delta", a.delta}, {"symmetry", a.symmetry},
          {"absorb", a.absorb}, {"bags", a.bags}, {"threads", a.threads}};
}

x_t::property levels_property(const world& w) {
  const auto ref = centralized_levels(w.comm, w.targets, w.dead);
  return x_t::property::at_quiescence("levels==bfs", [ref](const global_state<prog>& s) {
    for (node_id v = 0; v < s.nodes.size(); ++v)
      if (s.alive[v] && s.nodes[v].l != ref[v]) return false;
    return true;
  });
}

scenario load(const std::string& file, bool strict) {
  scenario_options so;
  so.strict = strict;
  so.require_targets = true;
  scenario sc = load_scenario_warning(file, so);
  return sc;
}

}  // namespace

int run_explore(const explore_args& a) {
  if (a.program != "levels") throw usage_error("explore: unknown program \"" + a.program + "\" (available: levels)");
  explore_options o = to_options(a);
  // SIGINT stops the search at its next step; the statistics are printed as for any bound, exit 130
  static std::atomic<bool> interrupted{false};
  interrupted = false;
  o.stop = &interrupted;
  struct sigint_scope {
    void (*old)(int);
    sigint_scope() : old(std::signal(SIGINT, [](int) { interrupted = true; })) {}
    ~sigint_scope() { std::signal(SIGINT, old); }
  } on_sigint;
  const scenario sc = load(a.scenario, a.strict);
  const world& w = sc.w;
  if (w.num_nodes() > 64) std::cerr << "wsan: warning: " << w.num_nodes() << " nodes: exhaustive exploration is meant for small networks\n";
  const prog p(w.num_nodes(), w.targets);
  const x_t x(w.comm, p, o, w.dead);
  const auto r = x.run({levels_property(w)});
  const std::uint64_t n = w.num_nodes(), k = w.targets.size();
  std::cout << "program=levels\nnodes=" << n << "\nedges=" << w.comm.num_edges() << "\ntargets=" << k
            << "\nsemantics=" << a.semantics << "\nsearch=" << to_string(o.search) << "\nreduction=" << a.reduction << "\nlossy=" << (a.lossy ? "true" : "false") << "\nmax_drops=" << (a.max_drops == ~0u ? std::string("unbounded") : std::to_string(a.max_drops))
            << "\ncrashes=" << a.crashes << "\nduplicates=" << a.duplicates << "\ntimed=" << (a.timed ? "true" : "false")
            << "\nsymmetry=" << (a.symmetry ? "true" : "false") << "\nabsorb=" << (a.absorb ? "true" : "false") << "\nbags=" << (a.bags ? "true" : "false");
  if (a.timed) std::cout << "\ndelta=" << a.delta;
  std::cout << "\nproperty=levels==bfs"
            << "\nstates=" << r.states << "\ntransitions=" << r.transitions << "\nquiescent_states=" << r.quiescent_states
            << "\nmax_depth=" << r.max_depth;
  if (o.reduction == explore_reduction::dpor || o.reduction == explore_reduction::sleep) std::cout << "\ndistinct_states=" << r.distinct_states;
  std::cout << "\nverdict=" << to_string(r.verdict);
  if (r.verdict == explore_verdict::violated) std::cout << "\nviolated=" << r.violated;
  if (r.verdict == explore_verdict::bound) std::cout << "\nbound=" << r.bound_reason;
  std::cout << "\ntermination=" << (r.violated == "termination" ? "violated" : r.termination_checked ? "holds" : "unchecked");
  if (r.max_messages) std::cout << "\nmax_messages=" << *r.max_messages << "\nmin_messages=" << *r.min_messages;
  if (o.search == search_order::random || o.search == search_order::pct) {
    std::cout << "\nruns=" << r.runs << "\nseed=" << o.seed << "\nunfinished_runs=" << r.unfinished_runs;
    if (r.failing_run) std::cout << "\nfailing_run=" << *r.failing_run;
    if (o.search == search_order::pct) std::cout << "\npct_depth=" << o.pct_depth;
    if (r.pct_bound) std::cout << "\npct_probability_bound_per_run=" << *r.pct_bound;
  }
  std::cout << "\nbroadcast_bound=" << level_assignment_broadcast_bound(n, k) << "\nseconds=" << r.seconds
            << "\nstates_per_second=" << (r.seconds > 0 ? double(r.states) / r.seconds : 0.0)
            << "\nfingerprint_bits=128\ncollision_probability_bound=" << double(r.states) * double(r.states) / 6.80564733841877e38;
  if (!r.counterexample.empty() || r.verdict == explore_verdict::violated) {
    std::cout << "\ncounterexample_steps=" << r.counterexample.size();
    for (std::size_t i = 0; i < r.counterexample.size(); ++i) std::cout << "\nstep " << i + 1 << ": " << describe(r.counterexample[i]);
    const auto end = x.replay(r.counterexample);
    std::cout << "\nfinal_levels=";
    for (node_id v = 0; v < n; ++v) std::cout << (v ? "," : "") << level_text(end.nodes[v].l);
    std::cout << "\nfinal_fingerprint=" << fingerprint_hex(x.fingerprint(end));
    if (!a.counterexample.empty()) {
      nlohmann::json j{{"generator", "wsan explore"}, {"wsan_version", WSAN_VERSION}, {"program", "levels"},
                       {"scenario", std::filesystem::absolute(a.scenario).lexically_normal().string()},
                       {"options", options_json(a, o)}, {"violated", r.violated}, {"final_fingerprint", fingerprint_hex(x.fingerprint(end))},
                       {"steps", nlohmann::json::array()}};
      for (const auto& s : r.counterexample) j["steps"].push_back(action_json(s));
      detail::write_file_atomically(a.counterexample, [&](std::ostream& out) { out << j.dump(1) << "\n"; });
      std::cout << "\ncounterexample=" << a.counterexample;
    }
  }
  std::cout << "\n";
  if (r.verdict == explore_verdict::bound && r.bound_reason == "interrupted") return 130;
  return r.verdict == explore_verdict::holds ? 0 : r.verdict == explore_verdict::bound ? 3 : 4;
}

replayed_counterexample replay_counterexample(const std::string& file, const world* given, const std::string& scenario_override) {
  const nlohmann::json j = ::wsan::detail::parse_strict_json<std::runtime_error>(::wsan::detail::read_input_file<std::runtime_error>(file), file);
  auto field = [&](const char* key) -> const nlohmann::json& {
    if (!j.is_object() || !j.contains(key)) throw std::runtime_error(file + ": missing \"" + key + "\"");
    return j[key];
  };
  if (field("program") != "levels") throw std::runtime_error(file + ": program: only \"levels\" can be replayed");
  if (!field("scenario").is_string() || !field("steps").is_array() || !field("options").is_object())
    throw std::runtime_error(file + ": scenario must be a string, steps an array and options an object");
  explore_args ea;
  const auto& jo = j["options"];
  try {
    ea.semantics = jo.value("semantics", "unordered");
    ea.lossy = jo.value("lossy", false);
    ea.max_drops = jo.value("max_drops", ~0u);
    ea.crashes = jo.value("crashes", 0u);
    ea.duplicates = jo.value("duplicates", 0u);
    ea.timed = jo.value("timed", false);
    ea.reduction = jo.value("reduction", "none");
    ea.symmetry = jo.value("symmetry", false);
    ea.absorb = jo.value("absorb", false);
    ea.bags = jo.value("bags", false);
    ea.delta = jo.value("delta", 1u);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file + ": options: " + e.what());
  }
  replayed_counterexample r;
  r.options = to_options(ea);
  r.scenario = scenario_override.empty() ? j["scenario"].get<std::string>() : scenario_override;
  if (j.contains("final_fingerprint") && j["final_fingerprint"].is_string()) r.saved_fingerprint = j["final_fingerprint"];
  scenario sc;
  if (!given) sc = load(r.scenario, false);
  const world& w = given ? *given : sc.w;
  const prog p(w.num_nodes(), w.targets);
  const x_t x(w.comm, p, r.options, w.dead);
  r.states.push_back(x.initial_state());
  std::size_t k = 0;
  for (const auto& js : j["steps"]) {
    const action step = [&] {
      try {
        return action_from_json(js, k);
      } catch (const std::runtime_error& e) {  // name the file: "steps[3].from: ..." alone did not
        throw std::runtime_error(file + ": " + e.what());
      }
    }();
    const auto enabled = x.actions(r.states.back());
    if (std::find(enabled.begin(), enabled.end(), step) == enabled.end())
      throw std::runtime_error(file + ": steps[" + std::to_string(k) + "] (" + describe(step) + ") is not enabled in the replayed state");
    r.states.push_back(x.apply(r.states.back(), step));
    r.steps.push_back(describe(step));
    r.actions.push_back(step);
    ++k;
  }
  return r;
}

int run_replay(const replay_args& a) {
  const replayed_counterexample rc = replay_counterexample(a.file, nullptr, a.scenario);
  const scenario sc = load(rc.scenario, false);
  const world& w = sc.w;
  const prog p(w.num_nodes(), w.targets);
  const x_t x(w.comm, p, rc.options, w.dead);
  for (std::size_t k = 0; k < rc.steps.size(); ++k) std::cout << "step " << k + 1 << ": " << rc.steps[k] << "\n";
  const auto& s = rc.states.back();
  const std::size_t k = rc.steps.size();
  const bool timed = rc.options.timed, dup = rc.options.max_duplicates != 0;
  // The same path through the ordinary event simulator (each step at its own time), when it can be scripted.
  std::string via_sim = "unsupported";
  if (!timed && !dup) {
    const auto states = replay_through_simulator(w.comm, p, w.dead, std::span<const action>(rc.actions));
    via_sim = states == s.nodes ? "true" : "false";
  }
  const auto prop = levels_property(w);
  const bool violated = s.quiescent() && !prop.holds(s);
  const std::string fp = fingerprint_hex(x.fingerprint(s));
  const bool same = rc.saved_fingerprint.empty() || rc.saved_fingerprint == fp;
  std::cout << "steps=" << k << "\nquiescent=" << (s.quiescent() ? "true" : "false") << "\nlevels==bfs=" << (violated ? "violated" : "holds")
            << "\nfinal_fingerprint=" << fp << "\nmatches_saved_state=" << (same ? "true" : "false")
            << "\nmatches_event_simulator=" << via_sim << "\nfinal_levels=";
  for (node_id v = 0; v < w.num_nodes(); ++v) std::cout << (v ? "," : "") << level_text(s.nodes[v].l);
  std::cout << "\n";
  return same && via_sim != "false" ? 0 : 1;
}

}  // namespace wsan::cli

namespace wsan::cli {

void add_explore_command(CLI::App& app, command_list& out) {
  auto ea = std::make_shared<explore_args>();
  auto* explore = app.add_subcommand("explore", "Every interleaving of a node program on a small scenario: a proof or the shortest counterexample");
  explore->add_option("program", ea->program, "The node program: levels (Algorithm 2)")->required();
  explore->add_option("--scenario", ea->scenario, "Scenario file (JSON)")->required();
  explore->add_option("--semantics", ea->semantics, "unordered | fifo (per-link order)")->capture_default_str()->check(CLI::IsMember({"unordered", "fifo"}));
  explore->add_option("--search", ea->search, "bfs (shortest counterexamples; the default) | dfs (termination, exact message counts; the default and only choice under dpor and sleep) | random (random walks: bug finding, never a proof) | pct (PCT prioritised scheduling with bug depth --depth)")->check(CLI::IsMember({"bfs", "dfs", "random", "pct"}));
  explore->add_option("--runs", ea->runs, "--search random|pct: runs to sample")->capture_default_str()->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 40));
  explore->add_option("--depth", ea->pct_depth, "--search pct: the bug depth d (d-1 priority change points per run)")->capture_default_str()->check(CLI::Range(1u, 64u));
  explore->add_option("--seed", ea->seed, "--search random|pct: run i draws from a stream derived from this seed and i")->capture_default_str();
  explore->add_option("--reduction", ea->reduction, "none | noop (a delivery that changes nothing is taken alone; needs a program whose ignored messages stay ignored) | tick-order (with --timed: the events of one tick in node order) | dpor (dynamic partial-order reduction with sleep sets and a table of explored states; untimed, unordered, no faults; at-quiescence properties) | sleep (sleep sets alone: every state, fewer transitions; same restrictions, every property)")->capture_default_str()->check(CLI::IsMember({"none", "noop", "tick-order", "dpor", "sleep"}));
  explore->add_flag("--lossy", ea->lossy, "Messages may be dropped");
  explore->add_option("--max-drops", ea->max_drops, "With --lossy: at most this many drops per run (default unbounded)");
  explore->add_flag("--symmetry", ea->symmetry, "Symmetry reduction: states equal up to a graph automorphism that keeps targets are one (canonical labelling by nauty, no node cap)");
  explore->add_flag("--absorb", ea->absorb, "Absorb dead copies: a copy its receiver would ignore is removed when it is sent or when its receiver starts to ignore it (untimed; no --lossy or --duplicates; combines with --symmetry, --bags and --reduction none|noop; not with dpor)");
  explore->add_flag("--bags", ea->bags, "Per-destination bags: the copies in flight to a node are one multiset, senders forgotten (Algorithm 2's handler ignores the sender; unordered; not with dpor or sleep)");
  explore->add_option("--threads", ea->threads, "Search on this many threads (oneTBB; reduction none or noop): bfs gives the same states, verdict and shortest counterexample as one thread; dfs stores the state graph in a parallel breadth-first search, then gives one thread's termination verdict and exact message counts (more memory: 12 bytes a transition)")->check(CLI::Range(1u, 1024u));
  explore->add_flag("--timed", ea->timed, "Discrete time: copies delivered 1..delta ticks after their send, timers at their tick");
  explore->add_option("--delta", ea->delta, "Timed mode: the largest delivery delay in ticks")->capture_default_str();
  explore->add_option("--crashes", ea->crashes, "At most this many node crashes per run")->capture_default_str();
  explore->add_option("--duplicates", ea->duplicates, "At most this many duplicated messages per run")->capture_default_str();
  explore->add_option("--max-states", ea->max_states, "Stop with verdict=bound after this many states")->capture_default_str();
  explore->add_option("--max-depth", ea->max_depth, "Stop with verdict=bound beyond this depth");
  explore->add_option("--max-memory-mib", ea->max_memory_mib, "Stop with verdict=bound when the explorer's tables exceed this")->capture_default_str();
  explore->add_option("--max-seconds", ea->max_seconds, "Stop with verdict=bound after this long")->capture_default_str()->check(nonnegative);
  explore->add_option("--counterexample", ea->counterexample, "Write the counterexample (JSON) here, for wsan replay");
  explore->add_flag("--strict", ea->strict, "Unknown scenario keys are errors, not warnings");
  out.push_back({explore, [ea] {
    refuse_overwriting_inputs({{"--counterexample", ea->counterexample}}, {{"--scenario", ea->scenario}});
    return run_explore(*ea);
  }});
}

void add_replay_command(CLI::App& app, command_list& out) {
  auto ra = std::make_shared<replay_args>();
  auto* replay = app.add_subcommand("replay", "Replay a counterexample saved by wsan explore and check it reaches the same state");
  replay->add_option("file", ra->file, "Counterexample file (JSON)")->required();
  replay->add_option("--scenario", ra->scenario, "Scenario file to use instead of the path saved in the counterexample");
  out.push_back({replay, [ra] {
    return run_replay(*ra);
  }});
}

}  // namespace wsan::cli
