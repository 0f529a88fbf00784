// wsan_bench — speed of the foundation, as ratios against baselines measured in the same run.
//   graph/N            unit-disk graph construction (spatial hashing), uniform nodes, mean degree ~10
//   alg1/N             Algorithm 1 (multi-source BFS over wsan::graph, spatially numbered)
//   alg1_scalar/N      the same with the portable kernel (alg1 uses AVX-512 where the CPU has it)
//   alg1_random_ids/N  the same graph with ids in generation order: what spatial numbering buys
//   bgl_adjlist/N      boost::breadth_first_search on boost::adjacency_list (same graph, same targets)
//   bgl_csr/N          boost::breadth_first_search on boost::compressed_sparse_row_graph
//   bgl_csr_deploy_order/N  the same on the graph with ids in generation order (no spatial numbering)
//   queue_calendar/N   the simulator's pending-event set (hold model, N pending) ...
//   queue_std_heap/N   ... against std::priority_queue over (time, seq, payload)
//   alg2_rounds/N      Algorithm 2 under the synchronous rounds driver (items = deliveries)
//   alg2_async/N       Algorithm 2 under the event simulator, uniform(0.5,1.5) delays (items = deliveries)
//   nav_levels/N       the level assignment a mission needs (Algorithm 1) on the navigation network
//   nav_centralized/N  one Algorithm 3 mission (plan + listener-ring descent), items = UGV steps
//   nav_distributed/N  one Algorithm 5 mission (the protocol under the event simulator), items = steps
//   holes_betti/N      coverage holes: the Rips complex and β₁ with the fundamental-cycle basis (holes.hpp)
//   holes_tight/N      the same plus tight boundary cycles (items = holes)
//   scenario_load/N    wsan::parse_scenario of the text `wsan deploy` writes for N nodes (strict JSON:
//                      duplicate keys refused, every field checked, the unit-disk graph built) ...
//   json_parse/N       ... against nlohmann::json::parse of the same text alone (the summary's ratio is in
//                      CPU time; it was quadratic before issue #20: 200 000 nodes took 29 s)
//     on the alg1 network (mean degree ~10), against alg1/N as the baseline;
//     N = 400: §7's network (800×600, r_c = 48, σ ≈ 6.0), from the highest-level node;
//     N = 10^6: the unit-density network above (σ ≈ 10), from a node 100 levels from the targets.
// After the benchmarks, explore_bfs_speedup: the explorer's breadth-first search on 1 and on 2 threads
// (oneTBB), alternated 5 times on one workload (Algorithm 2 on the 4x4 grid, one target, absorbed, up
// to 400 000 states); the summary prints the median and the smallest wall-time ratio (a speed-up is a
// wall-time quantity) and the CPU-time ratio (what the second thread costs).
// Before the benchmarks, a child process forked at start-up deploys 10^6 nodes, builds the graph and runs
// Algorithm 1; its peak resident set (getrusage of the child) is printed as peak_memory_mib.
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

#include "wsan/core/boost_graph.hpp"
#include "wsan/core/graph6.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/run/explorer.hpp"
#include "wsan/run/tbb_executor.hpp"
#include "wsan/core/deployment.hpp"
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

void graph_build(benchmark::State& st) {
  const std::size_t n = std::size_t(st.range(0));
  const auto& in = cached(n);
  for (auto _ : st) benchmark::DoNotOptimize(unit_disk_graph(in.pts, in.rc));
  st.counters["mean_degree"] = in.g.mean_degree();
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
/// +uniform(0.5, 1.5), a 40-byte payload (the simulator's event size). items = pop+push pairs.
struct bench_payload { char bytes[40]; };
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

/// Records each run's time per iteration and items/s so that ratios can be printed at the end; with
/// --benchmark_repetitions=R the summary uses the median of the R repetitions.
class ratio_reporter : public benchmark::ConsoleReporter {
public:
  std::map<std::string, std::vector<double>> seconds_runs, rate_runs, cpu_runs;
  std::map<std::string, double> seconds, rate, cpu_seconds;
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      if (r.run_type != Run::RT_Iteration) continue;
      const std::string name = r.run_name.str();  // without the repetition suffix
      seconds[name] = median(seconds_runs[name], r.real_accumulated_time / double(r.iterations));
      cpu_seconds[name] = median(cpu_runs[name], r.cpu_accumulated_time / double(r.iterations));
      if (auto it = r.counters.find("items_per_second"); it != r.counters.end()) rate[name] = median(rate_runs[name], it->second);
    }
  }

private:
  static double median(std::vector<double>& xs, double x) {
    xs.push_back(x);
    std::vector<double> s = xs;
    std::sort(s.begin(), s.end());
    return s.size() % 2 ? s[s.size() / 2] : 0.5 * (s[s.size() / 2 - 1] + s[s.size() / 2]);
  }
};

/// Peak RSS of a fresh child that holds 10^6 positions, the graph and the levels.
double peak_memory_mib(std::size_t n) {
  const pid_t pid = fork();
  if (pid == 0) {
    const auto in = make_instance(n, true);
    const auto lv = centralized_levels(in.g, in.targets);
    _exit(lv.size() == n ? 0 : 1);
  }
  int status = 0;
  rusage ru{};
  if (pid < 0 || wait4(pid, &status, 0, &ru) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return double(ru.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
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

/// The machine's own ceiling for that workload: `copies` one-thread searches at once, each in a process
/// of its own (this binary run with --explore-one-thread-child), wall seconds until the last ends.
double explore_independent_copies(unsigned copies) {
  char self[4096];
  const ssize_t len = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (len <= 0) return -1;
  self[len] = 0;
  const auto w0 = std::chrono::steady_clock::now();
  std::vector<pid_t> kids;
  for (unsigned i = 0; i < copies; ++i) {
    pid_t pid = 0;
    char arg0[] = "wsan_bench", arg1[] = "--explore-one-thread-child";
    char* argv[] = {arg0, arg1, nullptr};
    if (::posix_spawn(&pid, self, nullptr, nullptr, argv, environ) != 0) return -1;
    kids.push_back(pid);
  }
  bool ok = true;
  for (pid_t k : kids) {
    int status = 0;
    ok = ::waitpid(k, &status, 0) == k && WIFEXITED(status) && WEXITSTATUS(status) == 0 && ok;
  }
  return ok ? std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count() : -1;
}

/// The parallel breadth-first search against one thread, alternated with the ceiling (T independent
/// one-thread searches at once): {median wall ratio, least wall ratio, median CPU ratio, median ceiling
/// (T · the wall of one fresh one-thread process / the wall of T at once: the throughput T independent
/// processes get), states}.
struct speedup { double wall_median, wall_best, cpu_median, ceiling_median; std::uint64_t states; };
speedup explore_bfs_speedup(unsigned threads, int reps) {
  std::vector<double> wall_ratio, cpu_ratio, ceiling;
  std::uint64_t states = 0;
  for (int i = 0; i < reps; ++i) {
    double w1 = 0, c1 = 0, wn = 0, cn = 0;
    states = explore_bfs_run(1, w1, c1);
    if (explore_bfs_run(threads, wn, cn) != states) return {-1, -1, -1, -1, 0};  // the same search, or no figure at all
    // the ceiling between fresh processes on both sides (a process's first search pays its page faults)
    const double alone = explore_independent_copies(1), together = explore_independent_copies(threads);
    wall_ratio.push_back(w1 / wn);
    cpu_ratio.push_back(cn / c1);
    ceiling.push_back(alone > 0 && together > 0 ? threads * alone / together : -1);
  }
  auto med = [](std::vector<double> v) { std::sort(v.begin(), v.end()); return v[v.size() / 2]; };
  return {med(wall_ratio), *std::min_element(wall_ratio.begin(), wall_ratio.end()), med(cpu_ratio), med(ceiling), states};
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
BENCHMARK(graph_build)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(alg1, spatial_ids, true)->Name("alg1")->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(alg1, scalar_kernel, true, detail::bfs_kernel::scalar)->Name("alg1_scalar")->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(alg1, random_ids, false)->Name("alg1_random_ids")->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(bgl_adjlist)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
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

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--explore-one-thread-child") {  // explore_independent_copies
    double wall = 0, cpu = 0;
    return explore_bfs_run(1, wall, cpu) > 0 ? 0 : 1;
  }
  const double peak = peak_memory_mib(1'000'000);  // first, while this process is still small
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  ratio_reporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  benchmark::Shutdown();
  auto ratio = [&](const std::string& a, const std::string& b) {
    if (!rep.seconds.count(a) || !rep.seconds.count(b)) return;
    std::printf("ratio %-28s / %-26s = %.3f\n", a.c_str(), b.c_str(), rep.seconds[a] / rep.seconds[b]);
  };
  std::printf("\n--- summary (same run, same machine) ---\n");
  std::printf("peak_memory_mib=%.1f  (child process: 10^6 nodes, positions + graph + levels)\n", peak);
  for (const char* n : {"10000", "100000", "1000000"}) {
    ratio(std::string("alg1/") + n, std::string("bgl_csr/") + n);
    ratio(std::string("alg1/") + n, std::string("bgl_adjlist/") + n);
  }
  ratio("alg1_random_ids/1000000", "alg1/1000000");
  ratio("alg1_scalar/1000000", "alg1/1000000");
  for (const char* n : {"10000", "100000", "1000000"}) ratio(std::string("queue_calendar/") + n, std::string("queue_std_heap/") + n);
  ratio("alg1/1000000", "bgl_csr_deploy_order/1000000");
  for (const auto& [name, r] : rep.rate)
    if (name.rfind("alg2", 0) == 0) std::printf("deliveries_per_second %-22s = %.3g\n", name.c_str(), r);
  for (const char* n : {"400", "1000000"}) {
    ratio(std::string("nav_centralized/") + n, std::string("nav_levels/") + n);
    ratio(std::string("nav_distributed/") + n, std::string("nav_levels/") + n);
    for (const char* c : {"nav_centralized/", "nav_distributed/"})
      if (rep.rate.count(std::string(c) + n)) std::printf("steps_per_second %-26s = %.3g\n", (std::string(c) + n).c_str(), rep.rate[std::string(c) + n]);
  }
  for (const char* n : {"10000", "100000"}) ratio(std::string("holes_betti/") + n, std::string("alg1/") + n);
  ratio("holes_tight/10000", "holes_betti/10000");
  for (const char* n : {"100000", "1000000"}) {
    const std::string a = std::string("scenario_load/") + n, b = std::string("json_parse/") + n;
    if (rep.cpu_seconds.count(a) && rep.cpu_seconds.count(b))
      std::printf("ratio %-28s / %-26s = %.3f  (CPU time; scenario_load_seconds=%.3f)\n", a.c_str(), b.c_str(), rep.cpu_seconds[a] / rep.cpu_seconds[b], rep.cpu_seconds[a]);
  }
  if (rep.seconds.count("graph_build/1000000")) std::printf("graph_build_1e6_seconds=%.3f\n", rep.seconds["graph_build/1000000"]);
  if (const char* e = std::getenv("WSAN_BENCH_SKIP_SPEEDUP"); !e || !*e) {
    const auto sp = explore_bfs_speedup(2, 5);
    std::printf("explore_bfs_speedup 2 threads / 1 = %.2f median, %.2f least of 5 alternated runs (wall); CPU ratio %.2f; %llu states (4x4 grid, absorbed)\n",
                sp.wall_median, sp.wall_best, sp.cpu_median, static_cast<unsigned long long>(sp.states));
    std::printf("explore_bfs_ceiling 2 independent 1-thread searches at once: throughput %.2f x one alone (median; the most 2 threads could give here)\n",
                sp.ceiling_median);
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
  return 0;
}
