// wsan_bench — speed of the foundation, as ratios against baselines measured in the same run.
// Every ratio in the summary is taken in CPU time over interleaved repetitions (by default 5, in random
// order: --benchmark_enable_random_interleaving), printed as the ratio of the medians and of the minima.
//   graph_build/N      what a user does: points in generation order -> spatially numbered unit-disk graph
//                      (spatial_unit_disk_graph; the renumbering is included), mean degree ~10 ...
//   graph_renumber_then_build/N ... against the two-step path: spatial_order + permute + unit_disk_graph
//   graph_build_presorted/N  unit_disk_graph on points deploy_uniform already numbered (no renumbering)
//   alg1/N             Algorithm 1 (multi-source BFS over wsan::graph), on the spatially numbered graph
//   alg1_scalar/N      the same with the portable kernel (alg1 uses AVX-512 where the CPU has it)
//   alg1_deploy_order/N  Algorithm 1 on the same points with ids in generation order
//   bgl_csr/N          boost::breadth_first_search on boost::compressed_sparse_row_graph, the identical
//                      (spatially numbered) graph alg1/N runs on
//   bgl_csr_deploy_order/N  the same on the generation-order graph alg1_deploy_order/N runs on
//   bgl_adjlist/N      boost::breadth_first_search on boost::adjacency_list (spatially numbered)
//   queue_calendar/N   the simulator's pending-event set (hold model, N pending, the simulator's 12-byte
//                      delivery payload) against queue_std_heap/N, std::priority_queue over (time, seq, payload)
//   alg2_rounds/N      Algorithm 2 under the synchronous rounds driver (items = deliveries)
//   alg2_async/N       Algorithm 2 under the event simulator, uniform(0.5,1.5) delays (items = deliveries)
//   nav_levels/N       the level assignment a mission needs (Algorithm 1) on the navigation network
//   nav_centralized/N  one Algorithm 3 mission (plan + listener-ring descent), items = UGV steps
//   nav_distributed/N  one Algorithm 5 mission (the protocol under the event simulator), items = steps
//     on the alg1 network (mean degree ~10), against nav_levels/N as the baseline;
//     N = 400: §7's network (800×600, r_c = 48, σ ≈ 6.0), from the highest-level node;
//     N = 10^6: the unit-density network above (σ ≈ 10), from a node 100 levels from the targets.
//   holes_betti/N      coverage holes: the Rips complex and β₁ with the fundamental-cycle basis (holes.hpp)
//   holes_tight/N      the same plus tight boundary cycles (items = holes)
//   holes_centralized/N    Fig. 7.10-density networks with carved holes: the centralized detector (tight cycles)
//   holes_decentralized/N  the same networks: the node program of holes/decentralized.hpp under rounds
//                          (counters: messages per node, rounds, core nodes, β₁; the ratio to the centralized one)
//   scenario_load/N    wsan::parse_scenario of the text `wsan deploy` writes for N nodes (strict JSON:
//                      duplicate keys refused, every field checked, the unit-disk graph built) ...
//   json_parse/N       ... against nlohmann::json::parse of the same text alone
// Before the benchmarks: the peak resident set of two child processes at 10^6 nodes — positions, graph
// and levels; the same plus an event-simulator run of Algorithm 2 to quiescence — and a growth table
// (10^4 … WSAN_BENCH_GROWTH_MAX, default 10^7; 0 skips it): one child per size times build, Algorithm 1,
// rounds and simulator in CPU seconds, with the peak resident set after each stage.
// After them, explore_bfs_speedup: the explorer's breadth-first search on 1 and on 2 threads (oneTBB),
// alternated 5 times (Algorithm 2 on the 4x4 grid, one target, absorbed, up to 400 000 states) in a
// fresh child process, then 3 times in this one (explore_bfs_speedup_in_bench_process), and 5 times with
// each run the only search of a fresh process of its own (explore_bfs_speedup_fresh_processes: page faults
// and a cold heap included, which two threads share well): a speed-up is a wall-time quantity, so these
// ratios are in wall time (with the CPU-time ratio beside them).
#include <benchmark/benchmark.h>

#include <boost/graph/breadth_first_search.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <queue>
#include <memory>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <sys/resource.h>
#include <sys/wait.h>
#include <spawn.h>
#include <string>
#include <unistd.h>
#include <fcntl.h>  // O_CLOEXEC
#include <vector>

#include "wsan/core/boost_graph.hpp"
#include "wsan/core/graph6.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/run/explorer.hpp"
#include "wsan/run/tbb_executor.hpp"
#include "wsan/core/deployment.hpp"
#include "wsan/holes/decentralized.hpp"
#include "wsan/holes/holes.hpp"
#include "wsan/core/scenario.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/navigation/ugv_mission.hpp"
#include "wsan/run/event_sim.hpp"
#include "wsan/run/rounds.hpp"

namespace {

using namespace wsan;

constexpr double mean_degree = 10.0;

/// n uniform nodes on an area of n (unit density): r_c = sqrt(mean_degree / π).
struct instance {
  std::vector<point> pts;
  double rc = 0;
  graph g;
  std::vector<node_id> targets;
};

instance make_instance(std::size_t n, bool spatial) {
  instance in;
  const double side = std::sqrt(double(n));
  in.rc = std::sqrt(mean_degree / 3.14159265358979323846);
  in.pts = deploy_uniform(n, side, side, 2024, spatial);
  in.g = unit_disk_graph(in.pts, in.rc);
  in.targets = choose_nodes(n, 4, 7);
  return in;
}

const instance& cached(std::size_t n, bool spatial = true) {
  static std::map<std::pair<std::size_t, bool>, std::unique_ptr<instance>> cache;
  auto& slot = cache[{n, spatial}];
  if (!slot) slot = std::make_unique<instance>(make_instance(n, spatial));
  return *slot;
}

/// Points in generation order -> spatially numbered graph, renumbering included (what a user does).
void graph_build(benchmark::State& st) {
  const std::size_t n = std::size_t(st.range(0));
  const auto& in = cached(n, false);
  double degree = 0;
  for (auto _ : st) {
    const spatial_graph sg = spatial_unit_disk_graph(in.pts, in.rc);
    degree = sg.g.mean_degree();
    benchmark::DoNotOptimize(sg.g.adjacency().data());
  }
  st.counters["mean_degree"] = degree;
  st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(n));
}
/// The two-step path it replaces: spatial_order, permute the points, unit_disk_graph.
void graph_renumber_then_build(benchmark::State& st) {
  const std::size_t n = std::size_t(st.range(0));
  const auto& in = cached(n, false);
  const double side = std::sqrt(double(n));
  for (auto _ : st) {
    const auto perm = spatial_order(in.pts, std::sqrt(side * side / double(n)) * 2);
    std::vector<point> pts(n);
    for (std::size_t i = 0; i < n; ++i) pts[i] = in.pts[perm[i]];
    benchmark::DoNotOptimize(unit_disk_graph(pts, in.rc).adjacency().data());
  }
  st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(n));
}
/// unit_disk_graph on points deploy_uniform already numbered spatially (no renumbering charged).
void graph_build_presorted(benchmark::State& st) {
  const std::size_t n = std::size_t(st.range(0));
  const auto& in = cached(n);
  for (auto _ : st) benchmark::DoNotOptimize(unit_disk_graph(in.pts, in.rc).adjacency().data());
  st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(n));
}

void alg1(benchmark::State& st, bool spatial, detail::bfs_kernel kernel = detail::bfs_kernel::automatic) {
  const auto& in = cached(std::size_t(st.range(0)), spatial);
  for (auto _ : st) benchmark::DoNotOptimize(centralized_levels(in.g, in.targets, {}, kernel));
  st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(in.g.num_nodes()));
}

template <class G>
void bgl_bfs(benchmark::State& st, const G& g, const std::vector<node_id>& targets) {
  using V = typename boost::graph_traits<G>::vertex_descriptor;
  const std::size_t n = num_vertices(g);
  for (auto _ : st) {
    std::vector<level> d(n, unreached);
    for (auto t : targets) d[t] = 0;
    std::vector<boost::default_color_type> color(n, boost::white_color);
    boost::queue<V> q;
    boost::breadth_first_search(g, targets.begin(), targets.end(), q,
                                boost::make_bfs_visitor(boost::record_distances(d.data(), boost::on_tree_edge())),
                                boost::make_iterator_property_map(color.begin(), get(boost::vertex_index, g)));
    benchmark::DoNotOptimize(d.data());
  }
  st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(n));
}

void bgl_adjlist(benchmark::State& st) {
  const auto& in = cached(std::size_t(st.range(0)));
  const auto g = to_adjacency_list(in.g);
  bgl_bfs(st, g, in.targets);
}

void bgl_csr(benchmark::State& st) {
  const auto& in = cached(std::size_t(st.range(0)));
  const auto g = to_csr_graph(in.g);
  bgl_bfs(st, g, in.targets);
}

/// Boost.Graph CSR over the graph as deployed (ids in generation order): what a user who builds a
/// Boost.Graph straight from the deployment gets, as opposed to wsan's spatial numbering.
void bgl_csr_deploy_order(benchmark::State& st) {
  const auto& in = cached(std::size_t(st.range(0)), false);
  const auto g = to_csr_graph(in.g);
  bgl_bfs(st, g, in.targets);
}

void alg2_rounds(benchmark::State& st) {
  const auto& in = cached(std::size_t(st.range(0)));
  const level_assignment_program prog(in.g.num_nodes(), in.targets);
  std::uint64_t deliveries = 0;
  for (auto _ : st) {
    null_observer obs;
    round_driver<level_assignment_program> d(in.g, prog, obs);
    deliveries += d.run(~std::uint64_t{0}).deliveries;
    benchmark::DoNotOptimize(d.states().data());
  }
  st.SetItemsProcessed(std::int64_t(deliveries));
}

void alg2_async(benchmark::State& st) {
  const auto& in = cached(std::size_t(st.range(0)));
  const level_assignment_program prog(in.g.num_nodes(), in.targets);
  std::uint64_t deliveries = 0;
  for (auto _ : st) {
    null_observer obs;
    event_simulator<level_assignment_program> d(in.g, prog, {delay_model::uniform(0.5, 1.5), 0, 1}, obs);
    deliveries += d.run().deliveries;
    benchmark::DoNotOptimize(d.states().data());
  }
  st.SetItemsProcessed(std::int64_t(deliveries));
}

/// Hold model for the pending-event set: N events pending, each op pops the least and pushes it again at
/// +uniform(0.5, 1.5), a 12-byte payload (the simulator's delivery of a level message: sender, receiver,
/// level). items = pop+push pairs.
struct bench_payload { std::uint32_t from, to, level; };
void queue_calendar(benchmark::State& st) {
  const std::size_t n = std::size_t(st.range(0));
  detail::event_queue<bench_payload> q;
  rng r(5);
  for (std::size_t i = 0; i < n; ++i) q.push(r.uniform(0, 1), {});
  double t = 0;
  for (auto _ : st) { auto p = q.pop(t); q.push(t + r.uniform(0.5, 1.5), p); }
  st.SetItemsProcessed(std::int64_t(st.iterations()));
}
void queue_std_heap(benchmark::State& st) {
  struct ev { double t; std::uint64_t seq; bench_payload p; };
  auto later = [](const ev& a, const ev& b) { return a.t != b.t ? a.t > b.t : a.seq > b.seq; };
  std::priority_queue<ev, std::vector<ev>, decltype(later)> q(later);
  const std::size_t n = std::size_t(st.range(0));
  rng r(5);
  std::uint64_t seq = 0;
  for (std::size_t i = 0; i < n; ++i) q.push({r.uniform(0, 1), seq++, {}});
  for (auto _ : st) { ev e = q.top(); q.pop(); e.t += r.uniform(0.5, 1.5); e.seq = seq++; q.push(e); }
  st.SetItemsProcessed(std::int64_t(st.iterations()));
}

/// The navigation benchmarks' network, start point and levels.
struct nav_instance {
  world w;
  std::vector<level> lv;
  point start{0, 0};
};
const nav_instance& nav_cached(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<nav_instance>> cache;
  auto& slot = cache[n];
  if (slot) return *slot;
  slot = std::make_unique<nav_instance>();
  auto& ni = *slot;
  if (n == 400) {
    ni.w = make_world(deploy_uniform_connected(400, 800, 600, 48, 2013), {0, 0, 800, 600}, 48);
    ni.w.targets = {0};
  } else {
    const auto& in = cached(n);
    const double side = std::sqrt(double(n));
    ni.w = make_world(in.pts, {0, 0, side, side}, in.rc);
    ni.w.targets = in.targets;
  }
  ni.lv = centralized_levels(ni.w.comm, ni.w.targets);
  node_id s = 0;
  const level want = n == 400 ? ~level{0} : 100;
  for (node_id v = 0; v < ni.w.num_nodes(); ++v)
    if (ni.lv[v] != unreached && (ni.lv[s] == unreached || (ni.lv[v] > ni.lv[s] && ni.lv[s] < want) || ni.lv[v] == want)) {
      s = v;
      if (ni.lv[v] == want) break;
    }
  ni.start = ni.w.positions[s] + point(0.1 * ni.w.rc, 0.05 * ni.w.rc);
  return ni;
}
mission_options nav_motion(const nav_instance& ni) {
  mission_options o;
  o.ring = {8, ni.w.rc / 20, 0.0};
  o.step = o.ring.radius;
  return o;
}
void nav_levels(benchmark::State& st) {
  const auto& ni = nav_cached(std::size_t(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(centralized_levels(ni.w.comm, ni.w.targets));
}
void nav_centralized(benchmark::State& st) {
  const auto& ni = nav_cached(std::size_t(st.range(0)));
  node_id p = no_node;
  for (node_id v : ni.w.nodes_within(ni.start, ni.w.rc))
    if (p == no_node || ni.lv[v] < ni.lv[p]) p = v;
  std::size_t steps = 0, phases = 0;
  for (auto _ : st) {
    const auto r = run_mission(ni.w.positions, centralized_plan(ni.w.comm, ni.lv, p), ni.start, nav_motion(ni));
    if (!r.reached) st.SkipWithError("mission failed");
    steps = r.steps, phases = r.phases;
  }
  st.counters["phases"] = double(phases);
  st.counters["start_level"] = double(ni.lv[p]);
  st.SetItemsProcessed(std::int64_t(st.iterations() * steps));
}
void nav_distributed(benchmark::State& st) {
  const auto& ni = nav_cached(std::size_t(st.range(0)));
  distributed_mission_options o;
  o.motion = nav_motion(ni);
  std::size_t steps = 0, phases = 0;
  std::uint64_t messages = 0;
  for (auto _ : st) {
    const auto r = run_distributed_mission(ni.w, ni.lv, ni.start, o);
    if (!r.reached) st.SkipWithError("mission failed");
    steps = r.steps, phases = r.phases, messages = r.messages;
  }
  st.counters["phases"] = double(phases);
  st.counters["messages"] = double(messages);
  st.SetItemsProcessed(std::int64_t(st.iterations() * steps));
}

void holes_bench(benchmark::State& st, bool tight) {
  const auto& in = cached(std::size_t(st.range(0)));
  hole_options o;
  o.tighten = tight;
  std::size_t b1 = 0, tri = 0;
  for (auto _ : st) {
    const auto r = detect_holes(in.g, {}, o);
    b1 = r.beta1, tri = r.triangles;
    benchmark::DoNotOptimize(r.cycles.data());
  }
  st.counters["beta1"] = double(b1);
  st.counters["triangles"] = double(tri);
  st.SetItemsProcessed(std::int64_t(st.iterations() * b1));
}

/// A network of the report's Fig. 7.10 kind at any size: n nodes at 800 per 600 x 450 (mean degree about
/// 19 with r_c = 45), holes of radius 50 carved at 3 per 800 nodes, spatially numbered.
const graph& coverage_network(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<graph>> cache;
  auto& slot = cache[n];
  if (!slot) {
    const double scale = std::sqrt(double(n) / 800.0), w = 600 * scale, h = 450 * scale;
    auto pts = deploy_uniform(n, w, h, 2024, true);
    rng r(7);
    std::vector<point> centres;
    for (std::size_t k = 0; k < 3 * n / 800; ++k) centres.emplace_back(r.uniform(0, w), r.uniform(0, h));
    carve_holes(pts, centres, 50);
    slot = std::make_unique<graph>(unit_disk_graph(pts, 45));
  }
  return *slot;
}
/// Hole detection on that network: the centralized detector (tight cycles), the baseline ...
void holes_centralized(benchmark::State& st) {
  const graph& g = coverage_network(std::size_t(st.range(0)));
  std::size_t b1 = 0;
  for (auto _ : st) {
    const auto r = detect_holes(g);
    b1 = r.beta1;
    benchmark::DoNotOptimize(r.cycles.data());
  }
  st.counters["beta1"] = double(b1);
  st.counters["nodes"] = double(g.num_nodes());
}
/// ... and the decentralized node program under synchronous rounds (every node's handlers, in one process).
void holes_decentralized(benchmark::State& st) {
  const graph& g = coverage_network(std::size_t(st.range(0)));
  decentralized_hole_run run;
  for (auto _ : st) {
    run = detect_holes_decentralized(g);
    benchmark::DoNotOptimize(run.report.cycles.data());
  }
  st.counters["beta1"] = double(run.report.beta1);
  st.counters["messages_per_node"] = double(run.messages()) / double(g.num_nodes());
  st.counters["core_nodes"] = double(run.summary.core_nodes);
  st.counters["rounds"] = double(run.rounds);
}

/// The scenario text of n nodes as `wsan deploy` writes it (to_json, one-space indentation).
const std::string& scenario_text(std::size_t n) {
  static std::map<std::size_t, std::string> cache;
  auto& t = cache[n];
  if (t.empty()) {
    const auto& in = cached(n);
    const double side = std::sqrt(double(n));
    world w = make_world(in.pts, rectangle{0, 0, side, side}, in.rc);
    w.targets = in.targets;
    t = to_json(w).dump(1);
  }
  return t;
}

void scenario_load(benchmark::State& st) {
  const std::string& text = scenario_text(std::size_t(st.range(0)));
  for (auto _ : st) {
    const scenario sc = parse_scenario(text, "bench.json");
    benchmark::DoNotOptimize(sc.w.num_nodes());
  }
  st.SetBytesProcessed(std::int64_t(st.iterations() * text.size()));
}

void json_parse(benchmark::State& st) {
  const std::string& text = scenario_text(std::size_t(st.range(0)));
  for (auto _ : st) {
    const auto j = nlohmann::json::parse(text);
    benchmark::DoNotOptimize(j.size());
  }
  st.SetBytesProcessed(std::int64_t(st.iterations() * text.size()));
}

/// Records every repetition's CPU time per iteration and items/s, so that the summary can print ratios of
/// medians and of minima over the interleaved repetitions.
class ratio_reporter : public benchmark::ConsoleReporter {
public:
  std::map<std::string, std::vector<double>> cpu_runs, rate_runs;
  std::map<std::string, double> counter;
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      if (r.run_type != Run::RT_Iteration || r.error_occurred) continue;
      std::string name = r.run_name.str();  // without the repetition suffix
      for (const char* tag : {"/iterations:", "/repeats:"})  // nor the settings of a benchmark with its own
        if (const auto at = name.find(tag); at != std::string::npos) name.erase(at);
      cpu_runs[name].push_back(r.cpu_accumulated_time / double(r.iterations));
      if (auto it = r.counters.find("items_per_second"); it != r.counters.end()) rate_runs[name].push_back(it->second);
      for (const auto& [k, c] : r.counters) counter[name + "/" + k] = c.value;  // the last repetition's (they are deterministic)
    }
  }
  bool has(const std::string& name) const { return cpu_runs.count(name) != 0; }
  double cpu_median(const std::string& name) const { return median(cpu_runs.at(name)); }
  double cpu_min(const std::string& name) const { return *std::min_element(cpu_runs.at(name).begin(), cpu_runs.at(name).end()); }
  double rate_median(const std::string& name) const { return median(rate_runs.at(name)); }
  double rate_max(const std::string& name) const { return *std::max_element(rate_runs.at(name).begin(), rate_runs.at(name).end()); }
  std::size_t repetitions(const std::string& name) const { return cpu_runs.at(name).size(); }

  static double median(std::vector<double> s) {
    std::sort(s.begin(), s.end());
    return s.size() % 2 ? s[s.size() / 2] : 0.5 * (s[s.size() / 2 - 1] + s[s.size() / 2]);
  }
};

/// Peak RSS (MiB) of a fresh child that runs `work` (getrusage of the child); -1 if it failed.
template <class F>
double child_peak_mib(F&& work) {
  const pid_t pid = fork();
  if (pid == 0) _exit(work() ? 0 : 1);
  int status = 0;
  rusage ru{};
  if (pid < 0 || wait4(pid, &status, 0, &ru) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return double(ru.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

/// One row of the growth table, measured in a child: CPU seconds of each stage and the peak RSS after it.
struct growth_row {
  double build_s = -1, alg1_s = -1, rounds_s = -1, sim_s = -1;
  double build_mib = -1, alg1_mib = -1, rounds_mib = -1, sim_mib = -1;
  double sim_deliveries = 0, mean_degree = 0;
};
double peak_now_mib() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_maxrss) / 1024.0;
}
double cpu_now() { return double(std::clock()) / CLOCKS_PER_SEC; }

growth_row growth_child(std::size_t n) {
  growth_row row;
  int fd[2];
  if (pipe(fd) != 0) return row;
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    const double side = std::sqrt(double(n)), rc = std::sqrt(mean_degree / 3.14159265358979323846);
    growth_row r;
    const auto pts = deploy_uniform(n, side, side, 2024, false);  // generation order: the build renumbers
    double t = cpu_now();
    const spatial_graph sg = spatial_unit_disk_graph(pts, rc);
    r.build_s = cpu_now() - t, r.build_mib = peak_now_mib(), r.mean_degree = sg.g.mean_degree();
    const auto targets = choose_nodes(n, 4, 7);
    t = cpu_now();
    const auto lv = centralized_levels(sg.g, targets);
    r.alg1_s = cpu_now() - t, r.alg1_mib = peak_now_mib();
    const level_assignment_program prog(n, targets);
    {
      null_observer obs;
      t = cpu_now();
      round_driver<level_assignment_program> d(sg.g, prog, obs);
      d.run(~std::uint64_t{0});
      r.rounds_s = cpu_now() - t, r.rounds_mib = peak_now_mib();
    }
    {
      null_observer obs;
      t = cpu_now();
      event_simulator<level_assignment_program> d(sg.g, prog, {delay_model::uniform(0.5, 1.5), 0, 1}, obs);
      r.sim_deliveries = double(d.run().deliveries);
      r.sim_s = cpu_now() - t, r.sim_mib = peak_now_mib();
      if (levels_of(d.states()) != lv) _exit(1);  // the simulator must reach Algorithm 1's levels
    }
    const bool ok = write(fd[1], &r, sizeof r) == ssize_t(sizeof r);
    _exit(ok ? 0 : 1);
  }
  close(fd[1]);
  growth_row got;
  const bool read_ok = pid > 0 && read(fd[0], &got, sizeof got) == ssize_t(sizeof got);
  close(fd[0]);
  int status = 0;
  if (pid > 0) waitpid(pid, &status, 0);
  return read_ok && WIFEXITED(status) && WEXITSTATUS(status) == 0 ? got : row;
}

/// x.run({}), with its wall and CPU seconds.
template <class X>
auto timed_explore(const X& x, double& wall, double& cpu) {
  const auto c0 = std::clock();
  const auto w0 = std::chrono::steady_clock::now();
  auto r = x.run({});
  wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  return r;
}

/// The explorer's workload for the speed-up: Algorithm 2 on the 4x4 grid, one target, absorbed, breadth
/// first up to 400 000 states, on t threads; returns the states, sets wall and CPU seconds.
std::uint64_t explore_bfs_run(unsigned t, double& wall, double& cpu) {
  const graph g = grid_graph(4, 4);
  const std::vector<node_id> targets{0};
  const level_assignment_program p(16, targets);
  {
    explore_options o;
    o.search = search_order::bfs;
    o.absorb = true;
    o.max_states = 400'000;
    if (t > 1) o.threads = t, o.executor = tbb_executor(t);
    return timed_explore(explorer<level_assignment_program>(g, p, o), wall, cpu).states;
  }
}

/// Starts this binary again with the arguments `args` (a child mode of main), its standard output
/// into `out_fd` unless that is -1; the child's pid, or -1.
pid_t spawn_self(const std::vector<std::string>& args, int out_fd = -1) {
  char self[4096];
  const ssize_t len = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (len <= 0) return -1;
  self[len] = 0;
  std::vector<std::string> words{"wsan_bench"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  if (::posix_spawn_file_actions_init(&actions) != 0) return -1;
  pid_t pid = 0;
  const bool ok = (out_fd < 0 || ::posix_spawn_file_actions_adddup2(&actions, out_fd, STDOUT_FILENO) == 0) &&
                  ::posix_spawn(&pid, self, &actions, nullptr, argv.data(), environ) == 0;
  ::posix_spawn_file_actions_destroy(&actions);
  return ok ? pid : -1;
}
pid_t spawn_self(const char* flag) { return spawn_self(std::vector<std::string>{flag}); }

/// Whether child `pid` ended with exit status 0.
bool child_succeeded(pid_t pid) {
  int status = 0;
  return pid > 0 && ::waitpid(pid, &status, 0) == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

/// The speed-up's workload on t threads as the only search of a fresh process (this binary run with
/// --explore-one-run-child t, which prints "wall cpu states"): sets its seconds; its states, or 0 when the
/// child failed.
std::uint64_t explore_bfs_fresh_run(unsigned t, double& wall, double& cpu) {
  int fd[2];
  if (::pipe2(fd, O_CLOEXEC) != 0) return 0;
  const pid_t pid = spawn_self({"--explore-one-run-child", std::to_string(t)}, fd[1]);
  ::close(fd[1]);
  std::string text;
  char buf[256];
  for (ssize_t n; (n = ::read(fd[0], buf, sizeof buf)) > 0;) text.append(buf, std::size_t(n));
  ::close(fd[0]);
  unsigned long long states = 0;
  if (!child_succeeded(pid) || std::sscanf(text.c_str(), "%lf %lf %llu", &wall, &cpu, &states) != 3) return 0;
  return states;
}

/// The machine's own ceiling for that workload: `copies` one-thread searches at once, each in a process
/// of its own (this binary run with --explore-one-thread-child), wall seconds until the last ends.
double explore_independent_copies(unsigned copies) {
  const auto w0 = std::chrono::steady_clock::now();
  std::vector<pid_t> kids;
  for (unsigned i = 0; i < copies; ++i) {
    const pid_t pid = spawn_self("--explore-one-thread-child");
    if (pid < 0) return -1;
    kids.push_back(pid);
  }
  bool ok = true;
  for (pid_t k : kids) ok = child_succeeded(k) && ok;
  return ok ? std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count() : -1;
}

/// The parallel breadth-first search against one thread, alternated with the ceiling (T independent
/// one-thread searches at once): {median wall ratio, least wall ratio, median CPU ratio, median ceiling
/// (T · the wall of one fresh one-thread process / the wall of T at once: the throughput T independent
/// processes get), states}.
struct speedup { double wall_median, wall_best, cpu_median, ceiling_median; std::uint64_t states; };
double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? -1 : v[v.size() / 2];
}
speedup explore_bfs_speedup(unsigned threads, int reps, bool with_ceiling = true) {
  std::vector<double> wall_ratio, cpu_ratio, ceiling;
  std::uint64_t states = 0;
  for (int i = 0; i < reps; ++i) {
    double w1 = 0, c1 = 0, wn = 0, cn = 0;
    states = explore_bfs_run(1, w1, c1);
    if (explore_bfs_run(threads, wn, cn) != states) return {-1, -1, -1, -1, 0};  // the same search, or no figure at all
    // the ceiling between fresh processes on both sides (a process's first search pays its page faults)
    const double alone = with_ceiling ? explore_independent_copies(1) : -1, together = with_ceiling ? explore_independent_copies(threads) : -1;
    wall_ratio.push_back(w1 / wn);
    cpu_ratio.push_back(cn / c1);
    ceiling.push_back(alone > 0 && together > 0 ? threads * alone / together : -1);
  }
  return {median_of(wall_ratio), *std::min_element(wall_ratio.begin(), wall_ratio.end()), median_of(cpu_ratio), median_of(ceiling), states};
}

/// The depth-first search (termination, exact message counts) on t threads — one: run_dfs; more: the
/// parallel breadth-first search storing the graph, then the depth-first search over it — on the 8-node
/// case GCrvvw with target 5 (Algorithm 2, absorbed, bags: 386 057 states, 3.6·10⁶ transitions).
/// Returns the largest broadcast count (the same on every thread count, or no figure), sets the seconds.
std::uint64_t explore_dfs_run(unsigned t, double& wall, double& cpu) {
  const graph g = parse_graph6("GCrvvw");
  const std::vector<node_id> targets{5};
  const level_assignment_program p(8, targets);
  explore_options o;
  o.search = search_order::dfs;
  o.absorb = o.merge_senders = true;
  if (t > 1) o.threads = t, o.executor = tbb_executor(t);
  const auto r = timed_explore(explorer<level_assignment_program>(g, p, o), wall, cpu);
  return r.verdict == explore_verdict::holds ? r.max_messages.value_or(0) * 1'000'000'000ull + r.states : 0;
}

}  // namespace

BENCHMARK_CAPTURE(holes_bench, betti, false)->Name("holes_betti")->Arg(10'000)->Arg(100'000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(holes_bench, tight, true)->Name("holes_tight")->Arg(10'000)->Unit(benchmark::kMillisecond);
BENCHMARK(holes_centralized)->Arg(1'000)->Arg(10'000)->Unit(benchmark::kMillisecond);
BENCHMARK(holes_decentralized)->Arg(1'000)->Arg(10'000)->Unit(benchmark::kMillisecond);
// 10⁵: about 20 s and 30 s an iteration here, so one iteration, three repetitions
BENCHMARK(holes_centralized)->Arg(100'000)->Iterations(1)->Repetitions(3)->Unit(benchmark::kMillisecond);
BENCHMARK(holes_decentralized)->Arg(100'000)->Iterations(1)->Repetitions(3)->Unit(benchmark::kMillisecond);
BENCHMARK(graph_build)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(graph_renumber_then_build)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(graph_build_presorted)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(alg1, spatial_ids, true)->Name("alg1")->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(alg1, scalar_kernel, true, detail::bfs_kernel::scalar)->Name("alg1_scalar")->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(alg1, deploy_order, false)->Name("alg1_deploy_order")->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(bgl_adjlist)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(bgl_csr)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(bgl_csr_deploy_order)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(queue_calendar)->Arg(10'000)->Arg(100'000)->Arg(1'000'000);
BENCHMARK(queue_std_heap)->Arg(10'000)->Arg(100'000)->Arg(1'000'000);
BENCHMARK(alg2_rounds)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(alg2_async)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(nav_levels)->Arg(400)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(nav_centralized)->Arg(400)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(nav_distributed)->Arg(400)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(scenario_load)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(json_parse)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

/// The explorer's parallel speed-ups (explore_bfs_speedup, explore_bfs_ceiling, explore_dfs_speedup
/// lines), printed by a fresh child process (--explore-speedup-child), so that they do not depend on what
/// the benchmarks before them left in this process's glibc heap (after a 3·10^6-state search in the same
/// process, two threads ran at 1.2x one where a fresh process gave 1.7-1.9x: proofs/explorer.md, "Every
/// core"). The figure in this process is printed too (explore_bfs_speedup_in_bench_process), afterwards.
void print_explore_speedups() {
  const auto sp = explore_bfs_speedup(2, 5);
  std::printf("explore_bfs_speedup 2 threads / 1 = %.2f median, %.2f least of 5 alternated runs (wall); CPU ratio %.2f; %llu states (4x4 grid, absorbed)\n",
              sp.wall_median, sp.wall_best, sp.cpu_median, static_cast<unsigned long long>(sp.states));
  std::printf("explore_bfs_ceiling 2 independent 1-thread searches at once: throughput %.2f x one alone (median; the most 2 threads could give here)\n",
              sp.ceiling_median);
  {  // the same search, each run the only one of a fresh process: page faults and a cold heap included
    std::vector<double> wall_ratio, cpu_ratio;
    bool same = true;
    for (int i = 0; i < 5; ++i) {
      double w1 = 0, c1 = 0, w2 = 0, c2 = 0;
      const auto a = explore_bfs_fresh_run(1, w1, c1), b = explore_bfs_fresh_run(2, w2, c2);
      same = same && a != 0 && a == b && w2 > 0 && c1 > 0;
      if (same) wall_ratio.push_back(w1 / w2), cpu_ratio.push_back(c2 / c1);
    }
    if (same)
      std::printf("explore_bfs_speedup_fresh_processes 2 threads / 1 = %.2f median, %.2f least of 5 alternated runs (wall), each the first search of a "
                  "fresh process; CPU ratio %.2f\n", median_of(wall_ratio), *std::min_element(wall_ratio.begin(), wall_ratio.end()), median_of(cpu_ratio));
    else
      std::printf("explore_bfs_speedup_fresh_processes: a child failed or the searches disagreed (no figure)\n");
  }
  std::vector<double> wall_ratio, cpu_ratio;
  bool same = true;
  for (int i = 0; i < 3; ++i) {
    double w1 = 0, c1 = 0, w2 = 0, c2 = 0;
    const auto a = explore_dfs_run(1, w1, c1), b = explore_dfs_run(2, w2, c2);
    same = same && a != 0 && a == b;
    wall_ratio.push_back(w1 / w2), cpu_ratio.push_back(c2 / c1);
  }
  std::sort(wall_ratio.begin(), wall_ratio.end()), std::sort(cpu_ratio.begin(), cpu_ratio.end());
  if (same)
    std::printf("explore_dfs_speedup 2 threads / 1 = %.2f median, %.2f least of 3 alternated runs (wall); CPU ratio %.2f; the same states and exact counts "
                "(8-node GCrvvw, absorbed, bags; 2 threads store the graph)\n", wall_ratio[1], wall_ratio[0], cpu_ratio[1]);
  else
    std::printf("explore_dfs_speedup: the searches on 1 and 2 threads disagreed (no figure)\n");
}

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--explore-speedup-child") {
    print_explore_speedups();
    return 0;
  }
  if (argc == 3 && std::string(argv[1]) == "--explore-one-run-child") {  // explore_bfs_fresh_run
    double wall = 0, cpu = 0;
    const auto states = explore_bfs_run(unsigned(std::strtoul(argv[2], nullptr, 10)), wall, cpu);
    std::printf("%.6f %.6f %llu\n", wall, cpu, static_cast<unsigned long long>(states));
    return states > 0 ? 0 : 1;
  }
  if (argc == 2 && std::string(argv[1]) == "--explore-one-thread-child") {  // explore_independent_copies
    double wall = 0, cpu = 0;
    return explore_bfs_run(1, wall, cpu) > 0 ? 0 : 1;
  }
  // Children first, while this process is still small.
  const double peak = child_peak_mib([] {
    const auto in = make_instance(1'000'000, true);
    return centralized_levels(in.g, in.targets).size() == 1'000'000;
  });
  const double peak_sim = child_peak_mib([] {
    const auto in = make_instance(1'000'000, true);
    const auto lv = centralized_levels(in.g, in.targets);
    const level_assignment_program prog(in.g.num_nodes(), in.targets);
    null_observer obs;
    event_simulator<level_assignment_program> d(in.g, prog, {delay_model::uniform(0.5, 1.5), 0, 1}, obs);
    d.run();
    return levels_of(d.states()) == lv;
  });
  std::size_t growth_max = 10'000'000;
  if (const char* e = std::getenv("WSAN_BENCH_GROWTH_MAX"); e && *e) growth_max = std::size_t(std::strtoull(e, nullptr, 10));
  std::vector<std::pair<std::size_t, growth_row>> growth;
  for (std::size_t n = 10'000; n <= growth_max && growth_max > 0; n *= 10) growth.emplace_back(n, growth_child(n));

  // Interleaved repetitions by default (flags given on the command line win).
  std::vector<char*> args(argv, argv + argc);
  bool reps = false, interleave = false;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    reps = reps || a.rfind("--benchmark_repetitions", 0) == 0;
    interleave = interleave || a.rfind("--benchmark_enable_random_interleaving", 0) == 0;
  }
  char rep_flag[] = "--benchmark_repetitions=5", inter_flag[] = "--benchmark_enable_random_interleaving=true";
  if (!reps) args.push_back(rep_flag);
  if (!interleave) args.push_back(inter_flag);
  int nargs = int(args.size());
  benchmark::Initialize(&nargs, args.data());
  if (benchmark::ReportUnrecognizedArguments(nargs, args.data())) return 1;
  ratio_reporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  benchmark::Shutdown();

  std::printf("\n--- summary (one run, one machine; CPU time; median and min over interleaved repetitions) ---\n");
  auto ratio = [&](const std::string& a, const std::string& b, const char* what) {
    if (!rep.has(a) || !rep.has(b)) return;
    std::printf("ratio %-30s / %-28s = %.3f median, %.3f min  (%zu reps; %s)\n", a.c_str(), b.c_str(), rep.cpu_median(a) / rep.cpu_median(b),
                rep.cpu_min(a) / rep.cpu_min(b), rep.repetitions(a), what);
  };
  auto seconds = [&](const std::string& a, const char* key, const char* what) {
    if (!rep.has(a)) return;
    std::printf("%s = %.3f s median, %.3f s min  (%s)\n", key, rep.cpu_median(a), rep.cpu_min(a), what);
  };
  std::printf("peak_memory_mib = %.1f  (child: 10^6 nodes, positions + graph + levels)\n", peak);
  std::printf("peak_memory_with_simulator_mib = %.1f  (child: the same plus the event simulator running Algorithm 2 to quiescence)\n", peak_sim);
  seconds("graph_build/1000000", "graph_build_1e6", "points in generation order -> spatially numbered graph, renumbering included");
  seconds("graph_build_presorted/1000000", "graph_build_presorted_1e6", "points already spatially numbered, no renumbering");
  ratio("graph_build/1000000", "graph_renumber_then_build/1000000", "one-pass spatial build vs spatial_order + permute + build");
  for (const char* n : {"10000", "100000", "1000000"}) ratio(std::string("alg1/") + n, std::string("bgl_csr/") + n, "identical spatial numbering");
  ratio("alg1_deploy_order/1000000", "bgl_csr_deploy_order/1000000", "identical generation-order numbering");
  ratio("alg1/1000000", "bgl_adjlist/1000000", "identical spatial numbering, BGL adjacency_list");
  ratio("alg1_scalar/1000000", "alg1/1000000", "portable kernel vs AVX-512 where present");
  for (const char* n : {"10000", "100000", "1000000"})
    ratio(std::string("queue_calendar/") + n, std::string("queue_std_heap/") + n, "hold model");
  for (const char* b : {"alg2_rounds/", "alg2_async/"})
    for (const char* n : {"10000", "100000", "1000000"})
      if (const std::string name = std::string(b) + n; rep.rate_runs.count(name))
        std::printf("deliveries_per_second %-20s = %.3g median, %.3g max\n", name.c_str(), rep.rate_median(name), rep.rate_max(name));
  for (const char* n : {"400", "1000000"}) {
    ratio(std::string("nav_centralized/") + n, std::string("nav_levels/") + n, "one Algorithm 3 mission vs its Algorithm 1");
    ratio(std::string("nav_distributed/") + n, std::string("nav_levels/") + n, "one Algorithm 5 mission vs its Algorithm 1");
  }
  for (const char* n : {"10000", "100000"}) ratio(std::string("holes_betti/") + n, std::string("alg1/") + n, "holes vs Algorithm 1");
  ratio("holes_tight/10000", "holes_betti/10000", "tight cycles on top");
  for (const char* n : {"1000", "10000", "100000"}) {
    const std::string d = std::string("holes_decentralized/") + n, c = std::string("holes_centralized/") + n;
    ratio(d, c, "the node program under rounds vs the centralized detector, Fig. 7.10 density");
    if (rep.has(d) && rep.counter.count(d + "/messages_per_node"))
      std::printf("holes_decentralized_messages_per_node/%-7s = %.1f  (broadcasts + unicasts; %.0f rounds; core %.0f nodes; beta1 %.0f)\n", n,
                  rep.counter.at(d + "/messages_per_node"), rep.counter.at(d + "/rounds"), rep.counter.at(d + "/core_nodes"), rep.counter.at(d + "/beta1"));
  }
  for (const char* n : {"100000", "1000000"})
    ratio(std::string("scenario_load/") + n, std::string("json_parse/") + n, "strict scenario parse vs nlohmann::json::parse");
  if (!growth.empty()) {
    std::printf("growth (one child per size; CPU seconds; peak resident MiB after each stage; deliveries/s of the simulator):\n");
    std::printf("growth %9s %9s %9s %9s %9s %12s %10s %10s %10s %10s\n", "nodes", "build_s", "alg1_s", "rounds_s", "sim_s", "sim_deliv/s",
                "build_MiB", "alg1_MiB", "rounds_MiB", "sim_MiB");
    for (const auto& [n, r] : growth)
      std::printf("growth %9zu %9.4f %9.4f %9.4f %9.3f %12.3g %10.1f %10.1f %10.1f %10.1f\n", n, r.build_s, r.alg1_s, r.rounds_s, r.sim_s,
                  r.sim_s > 0 ? r.sim_deliveries / r.sim_s : 0.0, r.build_mib, r.alg1_mib, r.rounds_mib, r.sim_mib);
  }
  if (const char* e = std::getenv("WSAN_BENCH_SKIP_SPEEDUP"); !e || !*e) {
    std::fflush(stdout);
    if (!child_succeeded(spawn_self("--explore-speedup-child"))) std::printf("explore_bfs_speedup: the child process failed (no figure)\n");
    std::fflush(stdout);
    const auto warm = explore_bfs_speedup(2, 3, false);
    std::printf("explore_bfs_speedup_in_bench_process 2 threads / 1 = %.2f median, %.2f least of 3 alternated runs (wall); CPU ratio %.2f; "
                "the same search in this process, after the benchmarks above\n", warm.wall_median, warm.wall_best, warm.cpu_median);
  }
  return 0;
}
