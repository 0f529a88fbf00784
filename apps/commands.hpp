// apps/commands.hpp — what the wsan command-line tool's translation units share.
#pragma once

#include <cstdint>
#include <iostream>  // std::cout, the default output of every command
#include <stdexcept>
#include <string>
#include <vector>

#include "wsan/run/event_sim.hpp"  // delay_model
#include "wsan/core/scenario.hpp"

namespace wsan::cli {

/// A bad command line (exit code 2); any other exception is bad input (exit code 1).
struct usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// "fixed:1", "uniform:0.5,1.5", "exponential:1" (or "exp:1"); throws usage_error.
delay_model parse_delay(const std::string& s);

/// load_scenario, with its warnings printed to stderr as "wsan: warning: ...".
scenario load_scenario_warning(const std::string& path, const scenario_options& so);
/// For commands that move a UGV in space: the scenario has node positions and a UGV number `ugv`
/// (usage_error naming `command` otherwise).
/// For a command run on an in-memory world (`given`, as the report does) instead of a file: the checks
/// the loader would make with `so`; returns an empty scenario to hold nothing.
scenario checked_given(const world& w, const scenario_options& so);

/// `source` names the scenario in the message (a file path, or "<in-memory world>"): a scenario that lacks what
/// the command needs is bad input (scenario_error, exit 1), a --ugv beyond its UGVs a usage error (exit 2).
void require_positions_and_ugv(const world& w, std::size_t ugv, const std::string& command, const std::string& source);
/// The name of the scenario a command runs on, for messages.
inline std::string scenario_source(const world* given, const std::string& path) { return given ? "<in-memory world>" : path; }

struct deploy_args {
  std::size_t nodes = 400;
  double width = 800, height = 600, rc = 35, ra = 0, rs = 0, spacing = 0;
  std::string layout = "uniform", out;
  std::size_t targets = 1, ugvs = 0;
  std::uint64_t seed = 1;
  bool connected = false, ugvs_together = false;
  std::size_t holes = 0, obstacles = 0;
  double hole_radius = 0, obstacle_size = 0;
};
/// The world `wsan deploy` writes (usage_error on impossible parameters); `attempts` gets the number of
/// uniform draws a --connected deployment took.
world deploy_world(const deploy_args& a, std::size_t* attempts = nullptr);
int run_deploy(const deploy_args& a, std::ostream& out = std::cout);

struct levels_args {
  std::string scenario, driver = "rounds", out, delay = "uniform:0.5,1.5";
  std::uint64_t seed = 1;
  double loss = 0;
  std::size_t crashes = 0;   ///< async: this many random non-target nodes crash during the run
  double crash_window = 5;   ///< at times uniform in [0, crash_window]
  bool strict = false;
};
int run_levels(const levels_args& a, const world* given = nullptr, std::ostream& out = std::cout);

struct explore_args {
  std::string program = "levels", scenario, semantics = "unordered", search, reduction = "none", counterexample;  // search: "" = the default
  bool lossy = false, strict = false, timed = false, symmetry = false, absorb = false, bags = false;
  unsigned threads = 1;  ///< --threads: the parallel breadth-first search
  std::uint64_t runs = 1000, seed = 1;  ///< --search random|pct
  unsigned pct_depth = 3;
  std::uint32_t delta = 1;
  unsigned crashes = 0, duplicates = 0, max_drops = ~0u;
  std::uint64_t max_states = 10'000'000, max_depth = ~std::uint64_t{0}, max_memory_mib = 4096;
  double max_seconds = 600;
};
/// Exit code: 0 the property holds on every interleaving, 3 a bound was hit, 4 violated.
int run_explore(const explore_args& a);

struct prove_args {
  std::string program = "levels", semantics = "unordered", reduction, geng = "nauty-geng", out, shard = "0/1";  // reduction "": noop, none with --absorb
  bool symmetry = true, progress = false, resume = false, absorb = false, bags = false;
  std::size_t min_nodes = 1, max_nodes = 5;
  std::size_t k = 0;  ///< only target sets of this size (0: every size)
  std::uint64_t max_states_per_case = 2'000'000;
};
/// Exit code as for run_explore, over all cases.
int run_prove(const prove_args& a, std::ostream& out = std::cout);

struct prove_merge_args {
  std::vector<std::string> shards;
  std::string out;
};
/// Checks that the shard files of one `wsan prove --shard i/N` campaign are complete, disjoint and made
/// with the same settings, writes the merged table (OUT) and prints the summary. Exit code as run_prove.
int run_prove_merge(const prove_merge_args& a, std::ostream& out = std::cout);

struct promela_args {
  std::string program = "levels", scenario, semantics = "unordered", out;
};
int run_promela(const promela_args& a);

struct elect_args {
  std::string scenario, driver = "async", delay = "uniform:0.5,1.5";
  bool all = false, hop_count = false;
  double hop_time = 0, initial_delay = 1, skew = 0;
  std::uint32_t d_max = 0;
  double loss = 0;  ///< async: per-copy loss probability
  std::uint64_t seed = 1;
};
/// Exit code 0 when every cluster has exactly one leader that every member knows, 4 otherwise.
int run_elect(const elect_args& a, const world* given = nullptr, std::ostream& out = std::cout);

struct tour_args {
  std::string scenario, method = "wsan-nn";
  double p = 0.35, q = 0.65;
  std::size_t ugv = 0;
};
/// Exit code 0 when every target was visited, 4 otherwise (the printed Algorithm 9 can forget some).
int run_tour(const tour_args& a, const world* given = nullptr, std::ostream& out = std::cout);

struct allocate_args {
  std::string scenario, method = "greedy", travel = "hops", driver = "rounds", delay = "uniform:0.5,1.5", metric = "euclidean", trace;
  std::size_t population = 80, generations = 2000;
  double speed = 1;
  std::uint64_t seed = 1;
};
/// Exit code 0 when every task was served, 4 otherwise (reason printed).
int run_allocate(const allocate_args& a, const world* given = nullptr, std::ostream& out = std::cout);

struct holes_args {
  std::string scenario, out;
  double step = 0;  ///< ground-truth grid step (0: r_s/20)
  bool loose = false, allow_small_rs = false;
  std::string detector = "centralized";  ///< centralized | decentralized (holes/decentralized.hpp)
  std::string driver = "rounds";         ///< decentralized: rounds | async (the event simulator)
  std::uint32_t collapse_pairs = 12;     ///< decentralized: reduction step pairs
  bool no_edge_collapse = false;         ///< decentralized: vertex collapses only
  std::uint64_t seed = 1;                ///< decentralized, async: the delays' seed
};
int run_holes(const holes_args& a, const world* given = nullptr, std::ostream& out = std::cout);

struct patch_args {
  std::string scenario, out;
  std::size_t ugvs = 1, max_added = 5000;
  double reach = 0.95;
  bool allow_small_rs = false, audit = false, reference = false;
  std::string placement = "seed";       ///< seed (Algorithm 10 as written) | survey (patching.hpp)
  std::string detector = "centralized";  ///< centralized | decentralized (windowed re-detection)
  std::size_t window_hops = 2;          ///< decentralized: the re-detection window around a hole
  std::uint32_t collapse_pairs = 12;    ///< decentralized: reduction step pairs of every run
};
/// Exit code 0 when every hole was patched, 4 otherwise (reason printed).
int run_patch(const patch_args& a, const world* given = nullptr, std::ostream& out = std::cout);

struct navigate_args {
  std::string scenario, control = "centralized", assist = "common", trace, triplets, driver = "async";
  unsigned actuators = 3, listeners = 8, retries = 3;
  std::size_t ugv = 0;
  double ring_radius = 0, step = 0, exponent = 2, noise = 0, miss = 0, tolerance = 0;
  double dead_fraction = 0, loss = 0;  ///< distributed control only
  bool backtracking = false;           ///< distributed control only
  std::string base = "lowest";         ///< distributed: lowest (Algorithm 5) | previous-c (Algorithm 3's chain of base nodes)
  std::string end = "target";          ///< distributed: target (a last phase onto the target) | minimum (Algorithm 3's end)
  std::vector<double> amplitudes{1, 1, 1};  ///< a_A, a_B, a_C
  std::string amplitude_policy = "clamp";
  bool drop_node = false;
  unsigned ompl_iterations = 0;  ///< > 0: also plan the OMPL optimal path (RRT*) with this many iterations
  std::uint64_t seed = 1;
};
/// Exit code 0 when the UGV reached a level-0 node, 4 when the mission failed (reason printed).
int run_navigate(const navigate_args& a, const world* given = nullptr, std::ostream& out = std::cout);

struct render_args {
  std::string scenario, trace, triplets, holes, out, title;
  bool coverage = false, no_edges = false;
  int width = 800;
};
int run_render(const render_args& a);

struct view_args {
  std::string scenario, counterexample, trace, triplets, out, title, delay = "uniform:0.5,1.5";
  bool levels_run = false;
  std::uint64_t seed = 1;
};
int run_view(const view_args& a);

struct hw_navigate_args {
  std::string robot, listeners, lab, log;
  double step = 0;  ///< 0: the lab's
  int samples = 3;
};
/// Exit code 0 reached, 4 not reached, 130 interrupted (the robot was stopped and closed), 1 I/O error.
int run_hw_navigate(const hw_navigate_args& a);

struct hw_emulate_args {
  std::string lab;
  int port = 0, watchdog_ms = -1;
  bool once = false;
  double seconds = 0;
};
/// Exit code 0, 4 when a client violated the protocol.
int run_hw_emulate(const hw_emulate_args& a);

struct report_args {
  std::string out, only;
  bool quick = false, resume = false;
  std::size_t trials = 0;  ///< per point; 0: each figure's default
  std::uint64_t seed = 1;
  unsigned threads = 0;
  std::string shard;  ///< "I/N": only this shard's trials, into OUT/shard-I.json (empty: the whole report)
};
/// Exit code 0, 4 when some trial threw (its error is in the trials CSV), 130 when interrupted.
int run_report(const report_args& a);

struct report_merge_args {
  std::vector<std::string> shards;  ///< OUT/shard-I.json files of `wsan report --shard I/N`
  std::string out;                  ///< the report's directory
  unsigned threads = 0;             ///< for the figures the shards leave to the merge
};
/// Checks that the shards are of one report (same settings and N, each once, every trial of every batch
/// once and in its shard), then writes the report as run_report would from the same trials.
int run_report_merge(const report_merge_args& a);

struct replay_args {
  std::string file, scenario;  ///< scenario: overrides the path saved in the file
};
int run_replay(const replay_args& a);

}  // namespace wsan::cli
