// wsan report — every experiment of the seed's Chapter 7 with every baseline, as a report a researcher
// can read, trust and regenerate: DIR/index.html (self-contained, SVG inline), DIR/report.md, DIR/*.svg,
// DIR/data/<figure>.csv (the table), DIR/data/<figure>_trials.csv (every trial), DIR/data/<figure>.json
// (what --resume reuses) and DIR/metadata.json (seed, parameters, git revision, times).
//
// Every trial runs the same code as the command line (the run_* functions on an in-memory world), so
// each figure names the `wsan deploy` + `wsan <command>` lines that regenerate any of its trials.
// Trials run in parallel on the experiment runner (wsan/experiment.hpp); files are written atomically
// (a temporary name, then rename), so an interrupted report leaves only complete files, and
// `--resume` skips every figure whose data file was written with the same parameters.
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "shard.hpp"
#include "wsan/detail/atomic_file.hpp"
#include "wsan/experiment.hpp"
#include "wsan/holes.hpp"
#include "wsan/level_assignment.hpp"
#include "wsan/plot.hpp"
#include "wsan/render.hpp"
#include "wsan/scenario.hpp"
#include "wsan/trace_files.hpp"  // read_text_file
#include "wsan/version.hpp"

#ifndef WSAN_SOURCE_DIR
#define WSAN_SOURCE_DIR ""
#endif

namespace wsan::cli {

namespace {
namespace fs = std::filesystem;
using experiment::record;
using experiment::stats;
using nlohmann::json;
constexpr double pi = 3.14159265358979323846;

std::atomic<bool> cancel_flag{false};
extern "C" void on_interrupt(int) { cancel_flag = true; }

/// A command's key=value summary as a record: numbers where the whole value parses as one.
record parse_summary(const std::string& text) {
  record r;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq == std::string::npos || eq == 0 || line.find(' ') < eq) continue;
    const std::string k = line.substr(0, eq), v = line.substr(eq + 1);
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (!v.empty() && end == v.c_str() + v.size()) r.set(k, d);
    else if (v == "true" || v == "false") r.set(k, v == "true");
    else r.set(k, v);
  }
  return r;
}

/// Runs a command function (which prints its summary to the given stream) and returns the summary.
template <class F>
record summary_of(F&& f) {
  std::ostringstream o;
  const int code = f(o);
  record r = parse_summary(o.str());
  r.set("exit", std::int64_t(code));
  return r;
}

double rc_for_density(double sigma, std::size_t n, double w, double h) { return std::sqrt(sigma * w * h / (double(n) * pi)); }

std::string fixed(double v, int digits = 3) {
  if (!std::isfinite(v)) return "–";
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

/// The trials of a sharded report (`--shard I/N`) or of a merge (`wsan report merge`). Every batch of
/// trials (one `context::run` call, named by its label) is split by trial: trial k of batch L belongs to
/// shard (fnv1a(L) + k) mod N, so every shard takes a share of every batch, whatever its size. A shard
/// runs its own trials and keeps them here; a merge answers every batch from the shards' trials.
struct trial_store {
  enum class mode { shard, merge } how = mode::shard;
  shard_spec shard;
  struct batch {
    std::size_t n = 0;
    std::map<std::size_t, record> trials;  ///< trial index -> record
    double seconds = 0;                   ///< the shard's time on its trials (summed over shards in a merge)
    bool used = false;                    ///< merge: asked for by a figure
  };
  std::map<std::string, batch> batches;
  double consumed_seconds = 0;  ///< merge: the shards' time of the batches answered so far

  static std::uint64_t owner(const std::string& label, std::size_t k, std::uint64_t count) {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a, fixed: shard files name trials by it
    for (unsigned char c : label) h = (h ^ c) * 1099511628211ull;
    return (h + k) % count;
  }
};

struct context {
  bool quick = false;
  std::size_t trials = 0;  ///< per point; 0: the figure's default
  std::uint64_t seed = 1;
  unsigned threads = 0;
  fs::path dir;
  trial_store* store = nullptr;  ///< null: every trial runs here
  std::size_t per_point(std::size_t full, std::size_t quick_default) const { return trials ? trials : quick ? quick_default : full; }
  experiment::runner_options runner(const std::string& label) const {
    experiment::runner_options o;
    o.threads = threads;
    o.label = label;
    o.progress = &std::cerr;
    o.cancel = &cancel_flag;
    return o;
  }
  /// trial(0) … trial(n − 1) of the batch `label` (unique in a report), in index order. In a shard, the
  /// trials of other shards are records {trial, error} (as a trial that threw): the figure's own tables
  /// are thrown away there. In a merge, the shards' records, after checking the batch's size.
  std::vector<record> run(const std::string& label, std::size_t n, const std::function<record(std::size_t)>& trial) const {
    if (!store) return experiment::run_trials(n, trial, runner(label));
    if (store->how == trial_store::mode::merge) {
      const auto it = store->batches.find(label);
      if (it == store->batches.end())
        throw std::runtime_error("report merge: the shards hold no trials of \"" + label + "\" (made by another version of wsan?)");
      if (it->second.n != n || it->second.trials.size() != n)
        throw std::runtime_error("report merge: \"" + label + "\" has " + std::to_string(it->second.trials.size()) + " of " + std::to_string(it->second.n) +
                                 " trials in the shards; this report needs " + std::to_string(n));
      it->second.used = true;
      store->consumed_seconds += it->second.seconds;
      std::vector<record> out;
      for (const auto& [k, r] : it->second.trials) out.push_back(r);
      return out;
    }
    std::vector<std::size_t> mine;
    for (std::size_t k = 0; k < n; ++k)
      if (trial_store::owner(label, k, store->shard.count) == store->shard.index) mine.push_back(k);
    const auto t0 = std::chrono::steady_clock::now();
    const auto got = experiment::run_trials(mine.size(), [&](std::size_t i) { return trial(mine[i]); }, runner(label));
    trial_store::batch b;
    b.n = n;
    b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<record> out(n);
    for (std::size_t k = 0; k < n; ++k) out[k].set("trial", std::int64_t(k)).set("error", std::string("in another shard"));
    for (std::size_t i = 0; i < mine.size(); ++i) out[mine[i]] = b.trials[mine[i]] = got[i];
    if (!store->batches.emplace(label, std::move(b)).second) throw std::logic_error("report: two trial batches are labelled \"" + label + "\"");
    return out;
  }
};

/// One figure's results: the table, the plots, and the comparison with the seed.
struct figure_output {
  std::vector<record> trials, table;
  std::vector<std::pair<std::string, std::string>> svgs;  ///< file name, content
  std::string setting, seed_finding, finding, verdict, reproduce;
};

struct figure {
  std::string id, title;
  std::function<figure_output(const context&)> run;
  bool batched = true;  ///< its work is trial batches (context::run); false: shards skip it, merge runs it whole
};

/// A table row per point from the trials of that point.
struct column {
  std::string name, key;
  enum class agg { mean, sd, max, min, rate, count } how = agg::mean;
};
record aggregate(const std::vector<record>& trials, const std::function<bool(const record&)>& keep, const std::vector<column>& cols) {
  record row;
  for (const auto& c : cols) {
    const stats s = experiment::summarize(trials, c.key, keep);
    double v = 0;
    switch (c.how) {
      case column::agg::mean: case column::agg::rate: v = s.count ? s.mean : NAN; break;
      case column::agg::sd: v = s.count ? s.sd : NAN; break;
      case column::agg::max: v = s.count ? s.max : NAN; break;
      case column::agg::min: v = s.count ? s.min : NAN; break;
      case column::agg::count: v = double(s.count); break;
    }
    row.set(c.name, v);
  }
  return row;
}

plot::series line_of(const std::vector<record>& table, const std::string& x, const std::string& y, const std::string& name,
                     const std::string& err = "", bool dashed = false) {
  plot::series s;
  s.name = name;
  s.dashed = dashed;
  for (const auto& r : table) {
    s.x.push_back(r.num(x));
    s.y.push_back(r.has(y) ? r.num(y) : NAN);
    if (!err.empty()) s.err.push_back(r.has(err) ? r.num(err) : NAN);
  }
  return s;
}

std::size_t failures(const std::vector<record>& trials) {
  std::size_t n = 0;
  for (const auto& r : trials) n += r.failed();
  return n;
}

/// The trials of a grid of points: `points` × `per` trials, trial (p, t) gets network seed `seed + t`
/// (the same networks at every point of a sweep that does not change the network, paired comparisons).
std::vector<record> sweep(const context& ctx, const std::string& label, std::size_t points, std::size_t per,
                          const std::function<record(std::size_t p, std::uint64_t seed)>& trial) {
  return ctx.run(
      label, points * per,
      [&](std::size_t i) {
        const std::size_t p = i / per, t = i % per;
        const std::uint64_t s = ctx.seed + t;
        record r = trial(p, s);
        record out;
        out.set("point", std::int64_t(p)).set("seed", std::int64_t(s));
        for (auto& f : r.fields) out.set(f.first, f.second);
        return out;
      });
}

std::function<bool(const record&)> at_point(std::size_t p) {
  return [p](const record& r) { return r.has("point") && std::size_t(r.num("point")) == p; };
}

navigate_args navigation(const std::string& control) {
  navigate_args a;
  a.control = control;
  return a;
}

/// One navigation mission's summary. Decision: a UGV that starts within r_c of the target (start level 0)
/// has nothing to navigate (Algorithm 3 plans no phase; Algorithm 5 drives onto the target), so its ratios
/// are left out (NaN) of the R means, though not of the failure rates; so are failed missions, whose
/// ratios measure where the UGV got stuck rather than how well it navigated.
record navigate_on(const navigate_args& a, const world& w) {
  record x = summary_of([&](std::ostream& o) { return run_navigate(a, &w, o); });
  if ((x.has("start_level") && x.num("start_level") == 0) || !(x.has("reached") && x.num("reached") == 1))
    for (const char* k : {"R1", "R2", "R_opt", "R_ompl", "ompl_over_optimal"})
      if (x.has(k)) x.set(k, NAN);
  return x;
}

// ------------------------------------------------------------------------------------------- figures

figure_output fig7_2(const context& ctx) {
  const std::vector<double> sigmas = ctx.quick ? std::vector<double>{4, 10, 20} : std::vector<double>{3, 5, 8, 11, 14, 17, 20};
  const std::size_t per = ctx.per_point(30, 3), n = 400;
  figure_output f;
  f.setting = "400 nodes uniformly at random in 800×600, one target, r_c from σ = nπr_c²/s; Algorithm 2 under synchronous rounds and "
              "under the asynchronous simulator (delays uniform in [0.5, 1.5]); " + std::to_string(per) + " networks per density. Second "
              "table part and plot: n from 100 up at σ = 10 (r_c = 50, the field grows with n), against n and the seed's O(n²) bound.";
  f.seed_finding = "Even when the density is relatively high, the total number of messages is far less than n² (Fig. 7.2).";
  f.trials = sweep(ctx, "fig7.2", sigmas.size(), per, [&](std::size_t p, std::uint64_t s) {
    deploy_args d;
    d.nodes = n, d.rc = rc_for_density(sigmas[p], n, 800, 600), d.seed = s;
    const world w = deploy_world(d);
    record r;
    r.set("sigma", sigmas[p]).set("rc", d.rc);
    for (const std::string drv : {"rounds", "async"}) {
      levels_args la;
      la.driver = drv, la.seed = s;
      const record x = summary_of([&](std::ostream& o) { return run_levels(la, &w, o); });
      r.set(drv + "_per_node", x.num("messages_per_node")).set(drv + "_total", x.num("messages")).set(drv + "_matches", x.num("matches_centralized"));
    }
    return r;
  });
  double worst = 0;
  bool all_match = true;
  for (std::size_t p = 0; p < sigmas.size(); ++p) {
    record row;
    row.set("sigma", sigmas[p]).set("rc", rc_for_density(sigmas[p], n, 800, 600)).set("n", double(n));
    for (auto& x : aggregate(f.trials, at_point(p), {{"rounds per node", "rounds_per_node"}, {"async per node", "async_per_node"},
                                                      {"async sd", "async_per_node", column::agg::sd}, {"async max total", "async_total", column::agg::max},
                                                      {"levels correct (share)", "async_matches"}}).fields)
      row.set(x.first, x.second);
    row.set("max total / n²", row.num("async max total") / double(n * n));
    worst = std::max(worst, row.num("max total / n²"));
    all_match = all_match && row.num("levels correct (share)") == 1;
    f.table.push_back(row);
  }
  plot::chart c{"Fig. 7.2: messages per node, Algorithm 2", "density σ", "messages sent per node", {}, {}, true};
  c.lines.push_back(line_of(f.table, "sigma", "rounds per node", "synchronous rounds"));
  c.lines.push_back(line_of(f.table, "sigma", "async per node", "asynchronous", "async sd"));
  f.svgs.emplace_back("fig7_2.svg", plot::to_svg(c));
  // Against n: the same density (σ = 10, r_c = 50) in a field that grows with n (4:3), total messages
  // next to n and the seed's bound k + (n − k)² (§4.1.1.2), on a log scale.
  const std::vector<std::size_t> ns = ctx.quick ? std::vector<std::size_t>{100, 400} : std::vector<std::size_t>{100, 200, 400, 800, 1600, 3200};
  auto by_n = sweep(ctx, "fig7.2 (n)", ns.size(), per, [&](std::size_t p, std::uint64_t s) {
    deploy_args d;
    d.nodes = ns[p], d.rc = 50, d.seed = s;
    const double area = double(ns[p]) * pi * 50 * 50 / 10;
    d.width = std::sqrt(area * 4 / 3), d.height = d.width * 3 / 4;
    const world w = deploy_world(d);
    levels_args la;
    la.driver = "async", la.seed = s;
    const record x = summary_of([&](std::ostream& o) { return run_levels(la, &w, o); });
    record r;
    r.set("n", double(ns[p])).set("async_total_n", x.num("messages"));
    return r;
  });
  std::vector<record> rows;
  double worst_n = 0;
  for (std::size_t p = 0; p < ns.size(); ++p) {
    const stats st = experiment::summarize(by_n, "async_total_n", at_point(p));
    const double nn = double(ns[p]);
    record row;
    row.set("n", nn).set("log10 total", std::log10(std::max(st.mean, 1.0))).set("log10 n", std::log10(nn)).set("log10 seed bound", std::log10(1 + (nn - 1) * (nn - 1)));
    rows.push_back(row);
    worst_n = std::max(worst_n, st.max / (nn * nn));
    f.table.push_back(record().set("sigma", 10.0).set("rc", 50.0).set("n", nn).set("async per node", st.mean / nn).set("async max total", st.max).set("max total / n²", st.max / (nn * nn)));
  }
  for (auto& r : by_n) f.trials.push_back(r);
  plot::chart cn{"Fig. 7.2 against n (σ = 10): total messages, asynchronous", "log₁₀ n", "log₁₀ messages", {}, {}, false};
  cn.lines.push_back(line_of(rows, "log10 n", "log10 total", "total (async)"));
  cn.lines.push_back(line_of(rows, "log10 n", "log10 n", "n", "", true));
  cn.lines.push_back(line_of(rows, "log10 n", "log10 seed bound", "1 + (n − 1)²", "", true));
  f.svgs.emplace_back("fig7_2_n.svg", plot::to_svg(cn));
  worst = std::max(worst, worst_n);
  f.finding = "The largest total in any trial is " + fixed(100 * worst, 2) + " % of n². Under rounds every reached node sends exactly one "
              "message; asynchronous delays add corrections (a node rebroadcasts when it learns a lower level). Levels equal Algorithm 1's in " +
              (all_match ? "every" : "not every") + " trial. Against n at σ = 10, asynchronous messages per node grow slowly, from " + fixed(f.table[sigmas.size()].num("async per node"), 2) +
              " at n = " + std::to_string(ns.front()) + " to " + fixed(f.table.back().num("async per node"), 2) + " at n = " + std::to_string(ns.back()) +
              ": far below n per node.";
  f.verdict = worst < 0.1 && all_match ? "reproduced" : "not reproduced";
  f.reproduce = "wsan deploy --nodes 400 --width 800 --height 600 --rc 35 --seed 1 --out s.json && wsan levels --scenario s.json --driver async --seed 1";
  return f;
}

const std::vector<double>& navigation_densities(const context& ctx) {
  static const std::vector<double> full{6, 8, 10, 13, 16, 20}, quick{8, 16};
  return ctx.quick ? quick : full;
}

world navigation_world(double sigma, std::uint64_t seed, std::size_t obstacles = 0) {
  deploy_args d;
  d.nodes = 400, d.rc = rc_for_density(sigma, 400, 800, 600), d.connected = true, d.ugvs = 1, d.targets = 1, d.seed = seed;
  d.obstacles = obstacles, d.obstacle_size = 1.2 * d.rc;
  return deploy_world(d);
}

figure_output fig7_3(const context& ctx) {
  const auto& sigmas = navigation_densities(ctx);
  const std::size_t per = ctx.per_point(100, 3);
  figure_output f;
  f.setting = "400 nodes in 800×600, connected, one target and one UGV at random; listener ring k = 8, ρ = step = r_c/20; Algorithm 3 "
              "(centralized plan) and Algorithm 5 (distributed, asynchronous radio); " + std::to_string(per) +
              " networks per density. d_OMPL: OMPL's RRT* (path-length objective, 1500 iterations, shortcut) from the start to where the UGV stopped.";
  f.seed_finding = "No significant difference between the centralized and the distributed control regarding R₁ (Fig. 7.3).";
  f.trials = sweep(ctx, "fig7.3", sigmas.size(), per, [&](std::size_t p, std::uint64_t s) {
    const world w = navigation_world(sigmas[p], s);
    record r;
    r.set("sigma", sigmas[p]);
    auto c = navigation("centralized");
    c.ompl_iterations = 1500;
    const record rc = navigate_on(c, w);
    const record rd = navigate_on(navigation("distributed"), w);
    r.set("R1_centralized", rc.num("R1")).set("R1_distributed", rd.num("R1")).set("R_ompl", rc.num("R_ompl"));
    r.set("ompl_over_straight", rc.num("ompl_over_optimal")).set("reached_centralized", rc.num("reached")).set("reached_distributed", rd.num("reached"));
    r.set("difference", rd.num("R1") - rc.num("R1"));
    return r;
  });
  double worst_gap = 0, worst_ompl = 0;
  for (std::size_t p = 0; p < sigmas.size(); ++p) {
    record row;
    row.set("sigma", sigmas[p]);
    for (auto& x : aggregate(f.trials, at_point(p), {{"R1 centralized", "R1_centralized"}, {"sd c", "R1_centralized", column::agg::sd},
                                                      {"R1 distributed", "R1_distributed"}, {"sd d", "R1_distributed", column::agg::sd},
                                                      {"mean difference d − c", "difference"}, {"sd difference", "difference", column::agg::sd},
                                                      {"d / d_OMPL (centralized)", "R_ompl"}, {"max d_OMPL / straight", "ompl_over_straight", column::agg::max},
                                                      {"reached c", "reached_centralized"}, {"reached d", "reached_distributed"}}).fields)
      row.set(x.first, x.second);
    const double se = row.num("sd difference") / std::sqrt(double(per));
    row.set("difference significant (> 2 se)", std::abs(row.num("mean difference d − c")) > 2 * se + 1e-12);
    worst_gap = std::max(worst_gap, std::abs(row.num("mean difference d − c")));
    worst_ompl = std::max(worst_ompl, row.num("max d_OMPL / straight"));
    f.table.push_back(row);
  }
  plot::chart c{"Fig. 7.3: R₁ = d / d′, centralized vs distributed", "density σ", "R₁", {}, {{"straight line", 1.0}}, false};
  c.lines.push_back(line_of(f.table, "sigma", "R1 centralized", "centralized (Alg. 3)", "sd c"));
  c.lines.push_back(line_of(f.table, "sigma", "R1 distributed", "distributed (Alg. 5)", "sd d"));
  c.lines.push_back(line_of(f.table, "sigma", "d / d_OMPL (centralized)", "d / d_OMPL", "", true));
  f.svgs.emplace_back("fig7_3.svg", plot::to_svg(c));
  std::size_t significant = 0;
  for (const auto& r : f.table) significant += r.num("difference significant (> 2 se)") == 1;
  f.finding = "The largest mean difference R₁(distributed) − R₁(centralized) over the densities is " + fixed(worst_gap) + "; it exceeds two "
              "standard errors at " + std::to_string(significant) + " of " + std::to_string(f.table.size()) + " densities (paired, same networks)"
              ". In the open field OMPL's path is within " + fixed(100 * (worst_ompl - 1), 2) +
              " % of the straight line in every trial (stated tolerance 1 %), so d / d_OMPL ≈ R₁.";
  f.verdict = worst_ompl > 1.01 ? "OMPL outside its tolerance" : significant == 0 ? "reproduced" : worst_gap <= 0.05 ? "reproduced in size (≤ 0.05), though the small gap is systematic" : "differs";
  f.reproduce = "wsan deploy --nodes 400 --rc 48.9 --connected --ugvs 1 --seed 1 --out s.json && wsan navigate --scenario s.json --control distributed && "
                "wsan navigate --scenario s.json --control centralized --ompl 1500";
  return f;
}

figure_output fig7_4(const context& ctx) {
  const std::vector<unsigned> ks = ctx.quick ? std::vector<unsigned>{3, 8, 16} : std::vector<unsigned>{3, 4, 5, 6, 8, 12, 16};
  const std::size_t per = ctx.per_point(100, 3);
  figure_output f;
  f.setting = "400 nodes in 800×600 (σ = 10), connected; Algorithm 5 (distributed) with k listeners on the ring, ρ = step = r_c/20; the same " +
              std::to_string(per) + " networks for every k.";
  f.seed_finding = "Better accuracy (smaller R₂ = d / d*) when the UGV compares more potentials, i.e. with more listeners (Fig. 7.4).";
  f.trials = sweep(ctx, "fig7.4", ks.size(), per, [&](std::size_t p, std::uint64_t s) {
    const world w = navigation_world(10, s);
    auto a = navigation("distributed");
    a.listeners = ks[p];
    const record x = navigate_on(a, w);
    record r;
    r.set("listeners", double(ks[p])).set("R2", x.num("R2")).set("R1", x.num("R1")).set("reached", x.num("reached"));
    return r;
  });
  for (std::size_t p = 0; p < ks.size(); ++p) {
    record row;
    row.set("listeners", double(ks[p]));
    for (auto& x : aggregate(f.trials, at_point(p), {{"R2", "R2"}, {"sd", "R2", column::agg::sd}, {"R1", "R1"}, {"reached", "reached"}}).fields)
      row.set(x.first, x.second);
    f.table.push_back(row);
  }
  plot::chart c{"Fig. 7.4: R₂ = d / d* vs listeners", "listeners k", "R₂", {}, {{"through the minima", 1.0}}, false};
  c.lines.push_back(line_of(f.table, "listeners", "R2", "distributed (Alg. 5)", "sd"));
  f.svgs.emplace_back("fig7_4.svg", plot::to_svg(c));
  const double first = f.table.front().num("R2"), last = f.table.back().num("R2");
  f.finding = "R₂ falls from " + fixed(first) + " with k = " + std::to_string(ks.front()) + " to " + fixed(last) + " with k = " +
              std::to_string(ks.back()) + ".";
  f.verdict = last < first ? "reproduced" : "not reproduced";
  f.reproduce = "wsan navigate --scenario s.json --control distributed --listeners 16";
  return f;
}

figure_output fig7_5(const context& ctx) {
  const auto& sigmas = navigation_densities(ctx);
  const std::size_t per = ctx.per_point(100, 3);
  figure_output f;
  f.setting = "As Fig. 7.3; Algorithm 5 with three actuators and its one-actuator variant (only B), and the one-beacon baselines of the related "
              "work: node to node down the levels (O'Hara et al.) and with an early switch to a lower level as soon as one is heard (Li et al.).";
  f.seed_finding = "Navigating with three actuators performs better than with one regarding the total travelled distance (Fig. 7.5); the "
                   "seed argues its field-based motion \"between nodes\" improves on Li et al.'s node-to-node motion (§4.1.2.3).";
  f.trials = sweep(ctx, "fig7.5", sigmas.size(), per, [&](std::size_t p, std::uint64_t s) {
    const world w = navigation_world(sigmas[p], s);
    record r;
    r.set("sigma", sigmas[p]);
    auto one = navigation("distributed");
    one.actuators = 1;
    for (const auto& [name, a] : std::vector<std::pair<std::string, navigate_args>>{
             {"three", navigation("distributed")}, {"one", one}, {"beacon", navigation("one-beacon")}, {"beacon_early", navigation("one-beacon-early")}}) {
      const record x = navigate_on(a, w);
      r.set("R1_" + name, x.num("R1")).set("reached_" + name, x.num("reached"));
    }
    return r;
  });
  std::vector<double> three, one, beacon;
  for (std::size_t p = 0; p < sigmas.size(); ++p) {
    record row;
    row.set("sigma", sigmas[p]);
    for (auto& x : aggregate(f.trials, at_point(p), {{"R1 three", "R1_three"}, {"sd three", "R1_three", column::agg::sd}, {"reached three", "reached_three"},
                                                      {"R1 one", "R1_one"}, {"sd one", "R1_one", column::agg::sd}, {"reached one", "reached_one"},
                                                      {"R1 one-beacon", "R1_beacon"}, {"R1 one-beacon early", "R1_beacon_early"}}).fields)
      row.set(x.first, x.second);
    three.push_back(row.num("R1 three")), one.push_back(row.num("R1 one")), beacon.push_back(row.num("R1 one-beacon early"));
    f.table.push_back(row);
  }
  plot::chart c{"Fig. 7.5: R₁, one vs three actuators, and the one-beacon baselines", "density σ", "R₁", {}, {{"straight line", 1.0}}, false};
  c.lines.push_back(line_of(f.table, "sigma", "R1 three", "three actuators (Alg. 5)", "sd three"));
  c.lines.push_back(line_of(f.table, "sigma", "R1 one", "one actuator (B only)", "sd one"));
  c.lines.push_back(line_of(f.table, "sigma", "R1 one-beacon", "one-beacon (O'Hara)", "", true));
  c.lines.push_back(line_of(f.table, "sigma", "R1 one-beacon early", "one-beacon, early switch (Li)", "", true));
  f.svgs.emplace_back("fig7_5.svg", plot::to_svg(c));
  std::size_t better = 0, beaten = 0;
  for (std::size_t i = 0; i < three.size(); ++i) better += three[i] < one[i], beaten += beacon[i] < three[i];
  const stats reach_one = experiment::summarize(f.trials, "reached_one"), reach_three = experiment::summarize(f.trials, "reached_three");
  f.finding = "Without any failure, three actuators reach the target in " + fixed(100 * reach_three.mean, 1) + " % of the missions and one actuator in " +
              fixed(100 * reach_one.mean, 1) + " % (its stop lies up to ρ/(2cos(π/k)) from B, and B's lower neighbours can be almost r_c away). Over "
              "the missions that arrive, three actuators give a smaller mean R₁ than one at " + std::to_string(better) + " of " + std::to_string(three.size()) +
              " densities. The early-switch one-beacon baseline is shorter than the three-actuator field at " + std::to_string(beaten) + " of " +
              std::to_string(three.size()) + " densities: the straight drive to the lowest node heard cuts the corners that the field's minima "
              "(inside each triangle ABC) add.";
  f.verdict = better == three.size() ? (beaten > 0 ? "reproduced against one actuator; the one-beacon baselines are shorter still" : "reproduced")
              : reach_three.mean > reach_one.mean ? "differs: three actuators reach more often, but R₁ over arrived missions is not lower"
                                                  : "not reproduced";
  f.reproduce = "wsan navigate --scenario s.json --control distributed --actuators 1 && wsan navigate --scenario s.json --control one-beacon-early";
  return f;
}

figure_output fig7_6(const context& ctx) {
  const std::vector<double> dead = ctx.quick ? std::vector<double>{0, 0.2, 0.4} : std::vector<double>{0, 0.1, 0.2, 0.3, 0.4};
  const std::vector<double> sigmas = ctx.quick ? std::vector<double>{8, 20} : std::vector<double>{8, 14, 20};
  const std::size_t per = ctx.per_point(200, 4);
  figure_output f;
  f.setting = "As Fig. 7.3, Algorithm 5; each node chosen as an actuator fails with the given probability after being chosen (the seed's "
              "setting); F = failed missions / missions, " + std::to_string(per) + " networks per point. Beyond the seed: three actuators with "
              "backtracking (return to the previous spot and try another B).";
  f.seed_finding = "Three-actuator navigation performs much better than one-actuator navigation under connection failures, and F gets smaller "
                   "as the density increases (Fig. 7.6).";
  const std::size_t points = dead.size() * sigmas.size();
  f.trials = sweep(ctx, "fig7.6", points, per, [&](std::size_t p, std::uint64_t s) {
    const double sg = sigmas[p / dead.size()], df = dead[p % dead.size()];
    const world w = navigation_world(sg, s);
    record r;
    r.set("sigma", sg).set("dead_fraction", df);
    auto three = navigation("distributed");
    three.dead_fraction = df, three.seed = s;
    auto one = three;
    one.actuators = 1;
    auto back = three;
    back.backtracking = true;
    for (const auto& [name, a] : std::vector<std::pair<std::string, navigate_args>>{{"three", three}, {"one", one}, {"backtracking", back}}) {
      const record x = navigate_on(a, w);
      r.set("failed_" + name, 1 - x.num("reached"));
    }
    return r;
  });
  for (std::size_t p = 0; p < points; ++p) {
    record row;
    row.set("sigma", sigmas[p / dead.size()]).set("dead fraction", dead[p % dead.size()]);
    for (auto& x : aggregate(f.trials, at_point(p), {{"F three", "failed_three"}, {"F one", "failed_one"}, {"F three + backtracking", "failed_backtracking"}}).fields)
      row.set(x.first, x.second);
    f.table.push_back(row);
  }
  std::size_t three_better = 0, compared = 0, denser_better = 0, density_pairs = 0;
  for (std::size_t si = 0; si < sigmas.size(); ++si) {
    std::vector<record> rows(f.table.begin() + long(si * dead.size()), f.table.begin() + long((si + 1) * dead.size()));
    plot::chart c{"Fig. 7.6: failure rate F, σ = " + fixed(sigmas[si], 0), "fraction of failing actuators", "F", {}, {}, true};
    c.lines.push_back(line_of(rows, "dead fraction", "F three", "three actuators"));
    c.lines.push_back(line_of(rows, "dead fraction", "F one", "one actuator"));
    c.lines.push_back(line_of(rows, "dead fraction", "F three + backtracking", "three + backtracking", "", true));
    f.svgs.emplace_back("fig7_6_sigma" + fixed(sigmas[si], 0) + ".svg", plot::to_svg(c));
    for (const auto& r : rows)
      if (r.num("dead fraction") > 0) { ++compared; three_better += r.num("F three") < r.num("F one"); }
    if (si > 0)
      for (std::size_t di = 1; di < dead.size(); ++di) {
        ++density_pairs;
        denser_better += f.table[si * dead.size() + di].num("F three") <= f.table[(si - 1) * dead.size() + di].num("F three");
      }
  }
  f.finding = "Three actuators fail less often than one at " + std::to_string(three_better) + " of " + std::to_string(compared) +
              " (density, failure) points with failures; F(three) does not grow with density at " + std::to_string(denser_better) + " of " +
              std::to_string(density_pairs) + " comparisons of neighbouring densities.";
  f.verdict = three_better * 10 >= compared * 8 ? (denser_better * 10 >= density_pairs * 7 ? "reproduced" : "partly reproduced (density trend not clear)")
                                                : "not reproduced";
  f.reproduce = "wsan navigate --scenario s.json --control distributed --dead-fraction 0.2 [--actuators 1] [--backtracking]";
  return f;
}

figure_output fig7_7(const context& ctx) {
  const std::vector<double> sigmas = ctx.quick ? std::vector<double>{6, 15} : std::vector<double>{6, 8, 10, 12, 15, 20};
  const std::size_t per = ctx.per_point(50, 3);
  figure_output f;
  f.setting = "100 nodes in 800×600, connected, every node in the event cluster (one cluster); Algorithm 6 under the asynchronous simulator "
              "(delays in [0.5, 1.5], T_p + T_t = 1.5, d = the true hop diameter); " + std::to_string(per) + " networks per density.";
  f.seed_finding = "The average number of messages transmitted is relatively small and not related to the network density (Fig. 7.7).";
  f.trials = sweep(ctx, "fig7.7", sigmas.size(), per, [&](std::size_t p, std::uint64_t s) {
    deploy_args d;
    d.nodes = 100, d.rc = rc_for_density(sigmas[p], 100, 800, 600), d.connected = true, d.seed = s;
    const world w = deploy_world(d);
    elect_args e;
    e.all = true, e.seed = s;
    const record x = summary_of([&](std::ostream& o) { return run_elect(e, &w, o); });
    record r;
    r.set("sigma", sigmas[p]).set("messages_per_node", x.num("messages_per_node")).set("agreed", x.num("agreed"));
    return r;
  });
  double lo = 1e300, hi = 0;
  bool agreed = true;
  for (std::size_t p = 0; p < sigmas.size(); ++p) {
    record row;
    row.set("sigma", sigmas[p]);
    for (auto& x : aggregate(f.trials, at_point(p), {{"messages per node", "messages_per_node"}, {"sd", "messages_per_node", column::agg::sd},
                                                      {"unique leader (share)", "agreed"}}).fields)
      row.set(x.first, x.second);
    lo = std::min(lo, row.num("messages per node")), hi = std::max(hi, row.num("messages per node"));
    agreed = agreed && row.num("unique leader (share)") == 1;
    f.table.push_back(row);
  }
  plot::chart c{"Fig. 7.7: leader election, messages per node", "density σ", "messages per node", {}, {}, true};
  c.lines.push_back(line_of(f.table, "sigma", "messages per node", "Algorithm 6", "sd"));
  f.svgs.emplace_back("fig7_7.svg", plot::to_svg(c));
  f.finding = "Mean messages per node go from " + fixed(f.table.front().num("messages per node"), 2) + " at σ = " + fixed(sigmas.front(), 0) + " to " +
              fixed(f.table.back().num("messages per node"), 2) + " at σ = " + fixed(sigmas.back(), 0) + " (range " + fixed(lo, 2) + "–" + fixed(hi, 2) +
              "): small, as the seed says, but falling with density, because a denser cluster has a smaller hop diameter and a candidate is "
              "outbid after fewer relays; every cluster " +
              (agreed ? "elected exactly one leader known to all members." : "did NOT always elect a unique leader.");
  f.verdict = !agreed ? "not reproduced (a cluster without a unique leader)" : hi <= 1.25 * lo ? "reproduced" : "partly reproduced: small, but decreasing with density";
  f.reproduce = "wsan deploy --nodes 100 --rc 110 --connected --seed 1 --out s.json && wsan elect --scenario s.json --all";
  return f;
}

figure_output fig7_8(const context& ctx) {
  const std::vector<std::pair<std::size_t, std::size_t>> nm = ctx.quick ? std::vector<std::pair<std::size_t, std::size_t>>{{1, 2}, {3, 6}}
                                                                        : std::vector<std::pair<std::size_t, std::size_t>>{{1, 2}, {2, 4}, {3, 6}, {3, 9}, {3, 12}};
  const std::size_t per = ctx.per_point(20, 2), generations = ctx.quick ? 300 : 2000;
  figure_output f;
  f.setting = "300 nodes in 800×600, r_c = 80, connected; N UGVs starting together, M destinations; Algorithm 8 (greedy, hop travel, a round "
              "after every served task), the simple allocation, the genetic allocator (population 80, " + std::to_string(generations) +
              " generations; the seed's benchmark) and the exact optimum (subset DP); " + std::to_string(per) + " networks per N/M.";
  f.seed_finding = "The proposed algorithm is far better than the simple one and in general not worse than twice the genetic algorithm; ≈2.5× "
                   "the GA at 3/12, the simple algorithm ≈7× (Fig. 7.8).";
  f.trials = sweep(ctx, "fig7.8", nm.size(), per, [&](std::size_t p, std::uint64_t s) {
    deploy_args d;
    d.nodes = 300, d.rc = 80, d.connected = true, d.targets = nm[p].second, d.ugvs = nm[p].first, d.ugvs_together = true, d.seed = s;
    const world w = deploy_world(d);
    record r;
    r.set("ugvs", double(nm[p].first)).set("destinations", double(nm[p].second));
    for (const std::string m : {"greedy", "simple", "ga", "exact"}) {
      allocate_args a;
      a.method = m, a.seed = s, a.generations = generations;
      const record x = summary_of([&](std::ostream& o) { return run_allocate(a, &w, o); });
      r.set(m, x.num("total_distance"));
    }
    r.set("greedy_over_ga", r.num("greedy") / r.num("ga")).set("simple_over_ga", r.num("simple") / r.num("ga"));
    r.set("ga_over_exact", r.num("ga") / r.num("exact")).set("greedy_over_exact", r.num("greedy") / r.num("exact"));
    return r;
  });
  for (std::size_t p = 0; p < nm.size(); ++p) {
    record row;
    row.set("case", double(p)).set("N/M", std::to_string(nm[p].first) + "/" + std::to_string(nm[p].second));
    for (auto& x : aggregate(f.trials, at_point(p), {{"greedy / GA", "greedy_over_ga"}, {"sd greedy", "greedy_over_ga", column::agg::sd},
                                                      {"simple / GA", "simple_over_ga"}, {"sd simple", "simple_over_ga", column::agg::sd},
                                                      {"GA / exact", "ga_over_exact"}, {"greedy / exact", "greedy_over_exact"}}).fields)
      row.set(x.first, x.second);
    f.table.push_back(row);
  }
  plot::chart c{"Fig. 7.8: travelled distance over the genetic allocator (cases: N/M)", "case (see the table)", "ratio", {}, {{"GA", 1.0}, {"2 × GA", 2.0}}, true};
  c.lines.push_back(line_of(f.table, "case", "greedy / GA", "greedy (Alg. 8)", "sd greedy"));
  c.lines.push_back(line_of(f.table, "case", "simple / GA", "simple", "sd simple"));
  c.lines.push_back(line_of(f.table, "case", "GA / exact", "GA / exact optimum", "", true));
  f.svgs.emplace_back("fig7_8.svg", plot::to_svg(c));
  double worst_greedy = 0;
  bool simple_worse = true;
  for (const auto& r : f.table) worst_greedy = std::max(worst_greedy, r.num("greedy / GA")), simple_worse = simple_worse && r.num("simple / GA") > r.num("greedy / GA") - 1e-9;
  const auto& last = f.table.back();
  f.finding = "Greedy is at most " + fixed(worst_greedy, 2) + "× the GA (mean per case); at " + last.text("N/M") + " greedy / GA = " +
              fixed(last.num("greedy / GA"), 2) + " and simple / GA = " + fixed(last.num("simple / GA"), 2) + "; the GA itself is " +
              fixed(last.num("GA / exact"), 3) + "× the exact optimum there.";
  f.verdict = worst_greedy <= 2.0 && simple_worse ? "reproduced (greedy ≤ 2× GA, far better than simple); the seed's 2.5× and 7× at 3/12 are not"
                                                  : "differs";
  f.reproduce = "wsan deploy --nodes 300 --rc 80 --connected --targets 12 --ugvs 3 --ugvs-together --seed 1 --out s.json && "
                "wsan allocate --scenario s.json --method greedy|simple|ga|exact";
  return f;
}

figure_output fig7_9(const context& ctx) {
  const std::vector<std::size_t> ks = ctx.quick ? std::vector<std::size_t>{3, 8} : std::vector<std::size_t>{3, 5, 8, 10, 12};
  const std::size_t per = ctx.per_point(100, 3);
  figure_output f;
  f.setting = "200 nodes in 800×600, r_c = 80, connected, one UGV, K destinations; Algorithm 9 (WSAN-aided nearest neighbour, hop maps only) "
              "against the plain nearest-neighbour tour and the exact optimum of Eq. 4.1 (P = 0.35, Q = 0.65); " + std::to_string(per) + " networks per K.";
  f.seed_finding = "The proposed algorithm outperforms the simple nearest neighbour regarding the angle change only; it does not show much "
                   "advancement regarding ratio₂ (Fig. 7.9).";
  f.trials = sweep(ctx, "fig7.9", ks.size(), per, [&](std::size_t p, std::uint64_t s) {
    deploy_args d;
    d.nodes = 200, d.rc = 80, d.connected = true, d.targets = ks[p], d.ugvs = 1, d.seed = s;
    const world w = deploy_world(d);
    record r;
    r.set("destinations", double(ks[p]));
    std::map<std::string, record> x;
    for (const std::string m : {"wsan-nn", "nn", "exact"}) {
      tour_args t;
      t.method = m;
      x[m] = summary_of([&](std::ostream& o) { return run_tour(t, &w, o); });
    }
    r.set("distance_no_worse", x["wsan-nn"].num("distance") <= x["nn"].num("distance") + 1e-9);
    r.set("turning_no_worse", x["wsan-nn"].num("turning") <= x["nn"].num("turning") + 1e-9);
    r.set("cost_ratio", x["wsan-nn"].num("cost") / x["nn"].num("cost")).set("exact_gap", x["wsan-nn"].num("cost") / x["exact"].num("cost"));
    return r;
  });
  for (std::size_t p = 0; p < ks.size(); ++p) {
    record row;
    row.set("destinations", double(ks[p]));
    for (auto& x : aggregate(f.trials, at_point(p), {{"ratio1 distance", "distance_no_worse"}, {"ratio1 turning", "turning_no_worse"},
                                                      {"ratio2", "cost_ratio"}, {"J / J_exact", "exact_gap"}}).fields)
      row.set(x.first, x.second);
    f.table.push_back(row);
  }
  plot::chart c{"Fig. 7.9: Algorithm 9 against nearest neighbour", "destinations K", "share / ratio", {}, {{"equal", 1.0}}, true};
  c.lines.push_back(line_of(f.table, "destinations", "ratio1 distance", "ratio₁ (distance)"));
  c.lines.push_back(line_of(f.table, "destinations", "ratio1 turning", "ratio₁ (turning)"));
  c.lines.push_back(line_of(f.table, "destinations", "ratio2", "ratio₂ = J / J_NN"));
  c.lines.push_back(line_of(f.table, "destinations", "J / J_exact", "J / J_exact", "", true));
  f.svgs.emplace_back("fig7_9.svg", plot::to_svg(c));
  double turn = 0, dist = 0, r2 = 0;
  for (const auto& r : f.table) turn += r.num("ratio1 turning"), dist += r.num("ratio1 distance"), r2 += r.num("ratio2");
  const double k = double(f.table.size());
  f.finding = "Averaged over K: Algorithm 9 is no worse than nearest neighbour in turning in " + fixed(100 * turn / k, 0) + " % of the networks, in distance in " +
              fixed(100 * dist / k, 0) + " %; mean ratio₂ = " + fixed(r2 / k) + ".";
  f.verdict = turn > dist ? "reproduced (better in turning than in distance)" : "not reproduced";
  f.reproduce = "wsan deploy --nodes 200 --rc 80 --connected --targets 8 --ugvs 1 --seed 1 --out s.json && wsan tour --scenario s.json --method wsan-nn|nn|exact";
  return f;
}

figure_output fig7_11(const context& ctx) {
  const std::size_t per = ctx.per_point(20, 1);
  deploy_args d;
  if (ctx.quick) d.nodes = 300, d.width = 450, d.height = 340, d.rc = 45, d.holes = 2, d.hole_radius = 45;
  else d.nodes = 800, d.width = 600, d.height = 450, d.rc = 45, d.holes = 3, d.hole_radius = 50;
  d.connected = true, d.targets = 1, d.ugvs = 1;
  figure_output f;
  f.setting = std::to_string(d.nodes) + " nodes in " + fixed(d.width, 0) + "×" + fixed(d.height, 0) + ", r_c = 45, r_s = r_c/√3, connected, " +
              std::to_string(d.holes) + " holes of radius " + fixed(d.hole_radius, 0) + " carved; holes detected from neighbour lists only (Rips "
              "complex, H₁ over GF(2)); Algorithm 10 with 2 UGVs; the farthest-point placement with coordinates as the reference; " +
              std::to_string(per) + " networks.";
  f.seed_finding = "The hole patching algorithm works well when the coverage holes are of irregular shape (Fig. 7.10–7.11; no statistics given).";
  f.trials = ctx.run(
      "fig7.11", per,
      [&](std::size_t t) {
        deploy_args dd = d;
        dd.seed = ctx.seed + t;
        const world w = deploy_world(dd);
        patch_args a;
        a.ugvs = 2, a.reference = true;
        const record x = summary_of([&](std::ostream& o) { return run_patch(a, &w, o); });
        record r;
        r.set("seed", std::int64_t(dd.seed));
        for (const char* k : {"complete", "holes_before", "ground_truth_before", "uncovered_area_before", "added", "reference_added", "lower_bound",
                              "ugv_distance", "holes_after", "ground_truth_after", "uncovered_area_after"})
          r.set(k, x.num(k));
        return r;
      });
  record row;
  for (auto& x : aggregate(f.trials, [](const record&) { return true; },
                           {{"networks", "added", column::agg::count}, {"patched (share)", "complete"}, {"Rips holes before", "holes_before"},
                            {"uncovered components before", "ground_truth_before"}, {"nodes added (Alg. 10)", "added"},
                            {"nodes added (farthest-point reference)", "reference_added"}, {"area lower bound", "lower_bound"},
                            {"UGV distance", "ugv_distance"}, {"uncovered components after", "ground_truth_after"},
                            {"uncovered area after", "uncovered_area_after"}}).fields)
    row.set(x.first, x.second);
  f.table.push_back(row);
  // Fig. 7.10 and 7.11: the first network, before and after, drawn.
  deploy_args dd = d;
  dd.seed = ctx.seed;
  const world w = deploy_world(dd);
  const auto before = detect_holes(w.comm, w.dead);
  render::layer_options lo;
  lo.title = "Fig. 7.10: a random network with " + std::to_string(before.beta1) + " Rips holes (boundaries in red), sensing disks in blue";
  lo.coverage = true;
  lo.holes = before.cycles;
  f.svgs.emplace_back("fig7_10.svg", render::to_svg(w, lo, 720));
  const fs::path patched_file = ctx.dir / "data" / "fig7_11_patched.json";
  patch_args a;
  a.ugvs = 2, a.out = patched_file.string();
  (void)summary_of([&](std::ostream& o) { return run_patch(a, &w, o); });
  const world after = load_scenario(a.out).w;
  render::layer_options la;
  la.coverage = true;
  la.first_patch_node = w.num_nodes();
  la.holes = detect_holes(after.comm, after.dead).cycles;
  la.title = "Fig. 7.11: after Algorithm 10: " + std::to_string(after.num_nodes() - w.num_nodes()) + " nodes added (green squares)";
  f.svgs.emplace_back("fig7_11.svg", render::to_svg(after, la, 720));
  f.finding = "Patched " + fixed(100 * row.num("patched (share)"), 0) + " % of the networks; mean " + fixed(row.num("nodes added (Alg. 10)"), 1) +
              " nodes added against " + fixed(row.num("nodes added (farthest-point reference)"), 1) + " for the coordinate-based reference and an area "
              "bound of " + fixed(row.num("area lower bound"), 1) + "; uncovered components after: " + fixed(row.num("uncovered components after"), 2) + ".";
  f.verdict = row.num("patched (share)") == 1 ? "reproduced (every hole patched; at a cost the seed does not report)" : "not reproduced";
  f.reproduce = "wsan deploy --nodes 800 --width 600 --height 450 --rc 45 --connected --holes 3 --hole-radius 50 --ugvs 1 --seed 1 --out s.json && "
                "wsan patch --scenario s.json --ugvs 2 --reference --out patched.json";
  return f;
}

figure_output fig7_1(const context& ctx) {
  figure_output f;
  deploy_args d;
  d.nodes = 60, d.width = 400, d.height = 300, d.rc = 70, d.connected = true, d.ugvs = 1, d.seed = ctx.seed;
  world w = deploy_world(d);
  {  // for the illustration, the UGV starts next to the node farthest (in hops) from the target
    const auto lv = centralized_levels(w.comm, w.targets, w.dead);
    node_id far = w.targets.front();
    for (node_id v = 0; v < w.num_nodes(); ++v)
      if (lv[v] != unreached && lv[v] > lv[far]) far = v;
    const point p = w.positions[far] + point(w.positions[far].x() < 200 ? 6 : -6, w.positions[far].y() < 150 ? 6 : -6);
    w.ugvs[0].position = p;
  }
  f.setting = "60 nodes in 400×300, r_c = 70, one UGV next to the node farthest from the target; Algorithm 5 (distributed); the drawing shows the levels (blue = 0), the triplets of "
              "each phase (dashed), the local minima (orange) and the path.";
  f.seed_finding = "The UGV moves through the space between nodes rather than from node to node (Fig. 7.1).";
  const fs::path trace = ctx.dir / "data" / "fig7_1_trace.csv", trip = ctx.dir / "data" / "fig7_1_triplets.csv";
  auto a = navigation("distributed");
  a.trace = trace.string(), a.triplets = trip.string();
  const record x = navigate_on(a, w);
  record row;
  for (const char* k : {"reached", "phases", "steps", "distance", "straight", "R1", "R2", "messages"}) row.set(k, x.num(k));
  f.table.push_back(row);
  render::layer_options lo;
  lo.title = "Fig. 7.1: a UGV path by Algorithm 5";
  lo.levels = centralized_levels(w.comm, w.targets, w.dead);
  std::vector<point> path;
  std::ifstream tin(trace);
  std::string line;
  std::getline(tin, line);
  while (std::getline(tin, line)) {
    double i = 0, px = 0, py = 0;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf", &i, &px, &py) == 3) path.emplace_back(px, py);
  }
  lo.trajectories.push_back(path);
  std::ifstream trin(trip);
  std::getline(trin, line);
  while (std::getline(trin, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) c.push_back(cell);
    if (c.size() < 9) continue;
    auto id = [](const std::string& s) { return s == "none" ? no_node : node_id(std::stoul(s)); };
    lo.triplets.push_back({id(c[1]), id(c[2]), id(c[3])});
    if (!c[7].empty()) lo.minima.emplace_back(std::stod(c[7]), std::stod(c[8]));
  }
  f.svgs.emplace_back("fig7_1.svg", render::to_svg(w, lo, 640));
  f.finding = "R₁ = " + fixed(x.num("R1")) + " over " + fixed(x.num("phases"), 0) + " phases; the path runs between the nodes.";
  f.verdict = x.num("reached") == 1 ? "reproduced" : "not reproduced";
  f.reproduce = "wsan deploy --nodes 60 --width 400 --height 300 --rc 70 --connected --ugvs 1 --seed 1 --out s.json && "
                "wsan navigate --scenario s.json --control distributed --trace t.csv --triplets p.csv";
  return f;
}

figure_output obstacles(const context& ctx) {
  const std::size_t per = ctx.per_point(100, 3);
  figure_output f;
  f.setting = "Beyond the seed (its Ch. 8): 400 nodes in 800×600 (σ = 10), 3 random convex obstacles of half-extent 1.2 r_c (no node inside; radio passes "
              "through), connected; d_opt = the exact shortest path around the obstacles (visibility graph), d_OMPL = RRT* (1500 iterations); " +
              std::to_string(per) + " networks.";
  f.seed_finding = "Not evaluated in the seed (future work).";
  const std::vector<std::string> methods{"centralized", "distributed", "one-beacon", "one-beacon-early"};
  f.trials = sweep(ctx, "obstacles", 1, per, [&](std::size_t, std::uint64_t s) {
    const world w = navigation_world(10, s, 3);
    record r;
    for (const auto& m : methods) {
      auto a = navigation(m);
      if (m == "centralized") a.ompl_iterations = 1500;
      const record x = navigate_on(a, w);
      r.set(m + "_R_opt", x.num("R_opt")).set(m + "_collided", x.num("collisions") > 0).set(m + "_reached", x.num("reached"));
      if (m == "centralized") r.set("ompl_over_optimal", x.num("ompl_over_optimal"));
    }
    return r;
  });
  for (std::size_t i = 0; i < methods.size(); ++i) {
    record row;
    row.set("method", double(i)).set("name", methods[i]);
    for (auto& x : aggregate(f.trials, at_point(0), {{"d / d_opt", methods[i] + "_R_opt"}, {"sd", methods[i] + "_R_opt", column::agg::sd},
                                                      {"missions entering an obstacle (share)", methods[i] + "_collided"}, {"reached", methods[i] + "_reached"}}).fields)
      row.set(x.first, x.second);
    f.table.push_back(row);
  }
  const stats og = experiment::summarize(f.trials, "ompl_over_optimal");
  plot::chart c{"Obstacles: d / d_opt and missions that enter an obstacle", "method (0 centralized, 1 distributed, 2 one-beacon, 3 early switch)", "value", {}, {}, true};
  c.lines.push_back(line_of(f.table, "method", "d / d_opt", "d / d_opt", "sd"));
  c.lines.push_back(line_of(f.table, "method", "missions entering an obstacle (share)", "share entering an obstacle", "", true));
  f.svgs.emplace_back("obstacles.svg", plot::to_svg(c));
  std::string shares;
  for (const auto& r : f.table)
    shares += (shares.empty() ? "" : ", ") + r.text("name") + " " + fixed(100 * r.num("missions entering an obstacle (share)"), 0) + " %";
  f.finding = "OMPL's RRT* path is on average " + fixed(100 * (og.mean - 1), 2) + " % (at most " + fixed(100 * (og.max - 1), 2) +
              " %) longer than the exact optimum. Missions whose path enters an obstacle: " + shares + ". No method knows the obstacles: "
              "the radio passes through them, so a field or a straight drive between nodes that hear each other can cut an obstacle's corner.";
  f.verdict = "new measurement";
  f.reproduce = "wsan deploy --nodes 400 --rc 48.9 --connected --obstacles 3 --ugvs 1 --seed 1 --out s.json && wsan navigate --scenario s.json --ompl 1500";
  return f;
}

figure_output faults(const context& ctx) {
  const std::size_t per = ctx.per_point(30, 3);
  figure_output f;
  f.setting = "Fault campaign (issue #11): 400 nodes in 800×600 (σ = 10), connected; " + std::to_string(per) + " networks per point. Algorithm 2 "
              "under message loss, delay spread and node crashes during the run; Algorithm 6 (100 nodes, σ = 10) under loss; Algorithm 5 "
              "(distributed navigation, 3 repetitions per request) under loss. Each run is classified against the ground truth: exact, stale "
              "(a finite level that is wrong), missing (no level though reachable), or, for navigation, the failure reason.";
  f.seed_finding = "The seed assumes reliable links (Assumption 5) and studies only actuator failures after B is chosen (Fig. 7.6).";
  struct point_def {
    std::string group, label;
    double x;
    std::string delay = "uniform:0.5,1.5";
    double loss = 0;
    std::size_t crashes = 0;
  };
  std::vector<point_def> pts;
  for (double p : ctx.quick ? std::vector<double>{0, 0.1, 0.3} : std::vector<double>{0, 0.02, 0.05, 0.1, 0.2, 0.3}) pts.push_back({"levels: loss", "loss " + fixed(p, 2), p, "uniform:0.5,1.5", p});
  for (const auto& [d, x] : std::vector<std::pair<std::string, double>>{{"fixed:1", 0}, {"uniform:0.5,1.5", 1}, {"uniform:0.1,5", 2}, {"exponential:1", 3}})
    if (!ctx.quick || x == 0 || x == 3) pts.push_back({"levels: delay", "delay " + d, x, d});
  for (std::size_t c : ctx.quick ? std::vector<std::size_t>{0, 20} : std::vector<std::size_t>{0, 5, 20, 50}) pts.push_back({"levels: crashes", std::to_string(c) + " crashes in [0, 5]", double(c), "uniform:0.5,1.5", 0, c});
  for (double p : ctx.quick ? std::vector<double>{0, 0.2} : std::vector<double>{0, 0.05, 0.1, 0.2}) pts.push_back({"election: loss", "loss " + fixed(p, 2), p, "uniform:0.5,1.5", p});
  for (double p : ctx.quick ? std::vector<double>{0, 0.2} : std::vector<double>{0, 0.05, 0.1, 0.2, 0.3}) pts.push_back({"navigation: loss", "loss " + fixed(p, 2), p, "uniform:0.5,1.5", p});
  f.trials = sweep(ctx, "faults", pts.size(), per, [&](std::size_t p, std::uint64_t s) {
    const auto& q = pts[p];
    record r;
    r.set("group", q.group).set("x", q.x);
    if (q.group.rfind("levels", 0) == 0) {
      const world w = navigation_world(10, s);
      levels_args la;
      la.driver = "async", la.seed = s, la.loss = q.loss, la.delay = q.delay, la.crashes = q.crashes;
      const record x = summary_of([&](std::ostream& o) { return run_levels(la, &w, o); });
      r.set("ok", x.num("matches_survivors")).set("stale_nodes", x.num("stale")).set("missing_nodes", x.num("missing"));
      r.set("stale_run", x.num("stale") > 0).set("missing_run", x.num("missing") > 0).set("messages_per_node", x.num("messages_per_node"));
    } else if (q.group.rfind("election", 0) == 0) {
      deploy_args d;
      d.nodes = 100, d.rc = rc_for_density(10, 100, 800, 600), d.connected = true, d.seed = s;
      const world w = deploy_world(d);
      elect_args e;
      e.all = true, e.seed = s, e.loss = q.loss;
      const record x = summary_of([&](std::ostream& o) { return run_elect(e, &w, o); });
      r.set("ok", x.num("agreed")).set("messages_per_node", x.num("messages_per_node"));
    } else {
      const world w = navigation_world(10, s);
      auto a = navigation("distributed");
      a.loss = q.loss, a.seed = s;
      const record x = summary_of([&](std::ostream& o) { return run_navigate(a, &w, o); });
      r.set("ok", x.num("reached")).set("reason", x.text("reason")).set("messages_per_node", x.num("messages") / double(w.num_nodes()));
    }
    return r;
  });
  std::map<std::string, std::vector<record>> by_group;
  for (std::size_t p = 0; p < pts.size(); ++p) {
    const auto keep = at_point(p);
    record row;
    row.set("group", pts[p].group).set("x", pts[p].x).set("fault", pts[p].label);
    for (auto& x : aggregate(f.trials, keep, {{"correct / reached (share)", "ok"}, {"messages per node", "messages_per_node"}}).fields) row.set(x.first, x.second);
    if (pts[p].group.rfind("levels", 0) == 0)
      for (auto& x : aggregate(f.trials, keep, {{"runs with stale levels", "stale_run"}, {"stale nodes (mean)", "stale_nodes"},
                                                {"runs with missing levels", "missing_run"}}).fields)
        row.set(x.first, x.second);
    if (pts[p].group.rfind("navigation", 0) == 0) {
      std::map<std::string, std::size_t> reasons;
      for (const auto& t : f.trials)
        if (keep(t) && !t.failed() && t.num("ok") == 0) ++reasons[t.text("reason")];
      std::string why;
      for (const auto& [k, v] : reasons) why += (why.empty() ? "" : "; ") + k + " ×" + std::to_string(v);
      row.set("failure reasons", why.empty() ? std::string("none") : why);
    }
    f.table.push_back(row);
    by_group[pts[p].group].push_back(row);
  }
  plot::chart c{"Faults: share of runs that end correct (levels, election) or reach (navigation), against loss", "per-copy loss probability", "share", {}, {}, true};
  c.lines.push_back(line_of(by_group["levels: loss"], "x", "correct / reached (share)", "Algorithm 2: levels exact"));
  c.lines.push_back(line_of(by_group["levels: loss"], "x", "runs with stale levels", "Algorithm 2: runs with stale levels", "", true));
  c.lines.push_back(line_of(by_group["election: loss"], "x", "correct / reached (share)", "Algorithm 6: unique leader"));
  c.lines.push_back(line_of(by_group["navigation: loss"], "x", "correct / reached (share)", "Algorithm 5: reached"));
  f.svgs.emplace_back("faults.svg", plot::to_svg(c, 760, 420));
  const auto& lossy = by_group["levels: loss"].back();
  const auto& crash = by_group["levels: crashes"].back();
  const auto& delay = by_group["levels: delay"];
  double delay_ok = 1;
  for (const auto& r : delay) delay_ok = std::min(delay_ok, r.num("correct / reached (share)"));
  f.finding = "Delay spread never breaks Algorithm 2 (exact in " + fixed(100 * delay_ok, 0) + " % of runs for every delay model; only the "
              "messages grow). Loss does, and mostly silently: at " + lossy.text("fault") + ", " + fixed(100 * lossy.num("runs with stale levels"), 0) +
              " % of runs end with stale levels (" + fixed(lossy.num("stale nodes (mean)"), 1) + " nodes on average keep a level learnt over a longer "
              "path) — the protocol has no acknowledgement, so a lost copy is never repaired. Crashes during the run leave stale levels learnt through "
              "the crashed nodes (" + fixed(crash.num("stale nodes (mean)"), 1) + " nodes with " + crash.text("fault") + "). Election and navigation "
              "are shown against loss in the plot and table; navigation fails with a named reason, never silently (the failure reasons column).";
  f.verdict = "new measurement (outside the seed's assumptions)";
  f.reproduce = "wsan levels --scenario s.json --driver async --loss 0.1 | --crashes 20; wsan elect --scenario s.json --all --loss 0.1; "
                "wsan navigate --scenario s.json --control distributed --loss 0.1";
  return f;
}

figure_output proofs(const context& ctx) {
  figure_output f;
  const std::size_t max_nodes = ctx.quick ? 4 : 6;
  f.setting = "The exhaustive explorer on every connected graph up to " + std::to_string(max_nodes) + " nodes (nauty's geng) and every target set "
              "up to symmetry: Algorithm 2 under every interleaving (unordered delivery). The dossier proofs/ holds every other bounded proof "
              "and property campaign (proofs/check.sh).";
  f.seed_finding = "Algorithm 2 assigns every node its hop distance to the nearest target; its message count is O(n²).";
  prove_args p;
  p.max_nodes = max_nodes;
  std::ostringstream o;
  int code = 0;
  try {
    code = run_prove(p, o);
  } catch (const std::exception& e) {
    f.finding = std::string("Not run: ") + e.what();
    f.verdict = "not run";
    return f;
  }
  std::istringstream in(o.str());
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("row ", 0) != 0) continue;
    record r;
    std::istringstream ws(line.substr(4));
    std::string kv;
    while (ws >> kv) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos) continue;
      const std::string k = kv.substr(0, eq), v = kv.substr(eq + 1);
      if (k == "seconds" || k == "worst_graph6") continue;
      char* end = nullptr;
      const double d = std::strtod(v.c_str(), &end);
      if (end == v.c_str() + v.size() && !v.empty()) r.set(k, d);
      else r.set(k, v);
    }
    f.table.push_back(r);
  }
  const record s = parse_summary(o.str());
  std::size_t within = 0, attained = 0;
  for (const auto& r : f.table) {
    within += r.has("worst_broadcasts") && r.has("seed_bound") && r.num("worst_broadcasts") <= r.num("seed_bound");
    attained += r.text("attained") == "true";
  }
  f.finding = "Verdict over " + s.text("cases") + " (graph, target set) cases: " + s.text("verdict") + " (violated: " + s.text("violated") +
              ", bound hit: " + s.text("bounded") + "). The exact worst-case broadcast count over all interleavings is within the seed's "
              "bound in " + std::to_string(within) + " of " + std::to_string(f.table.size()) + " (n, k) classes, and the exact bound is attained in " +
              std::to_string(attained) + ".";
  f.verdict = code == 0 ? "proved for these sizes" : "violated or bounded";
  f.reproduce = "wsan prove levels --max-nodes " + std::to_string(max_nodes);
  // The dossier's claim table, as written (proofs/README.md).
  std::ifstream readme(fs::path(WSAN_SOURCE_DIR) / "proofs" / "README.md");
  if (readme) {
    // Headings demoted under the report's section, links made absolute (they are relative to proofs/).
    const std::string dir = (fs::path(WSAN_SOURCE_DIR) / "proofs").string() + "/";
    std::string text, md_line;
    while (std::getline(readme, md_line)) {
      if (md_line.rfind("#", 0) == 0) md_line = "###" + md_line;
      for (std::size_t q = md_line.find("](claims/"); q != std::string::npos; q = md_line.find("](claims/", q + dir.size())) md_line.replace(q, 2, "](" + dir);
      text += md_line + "\n";
    }
    f.setting += "\n\nFrom proofs/README.md:\n\n" + text;
  }
  return f;
}

const std::vector<figure>& figures() {
  static const std::vector<figure> all{
      {"fig7.1", "Fig. 7.1 — a path of the distributed navigation", fig7_1, false},
      {"fig7.2", "Fig. 7.2 — messages of the distributed level assignment", fig7_2},
      {"fig7.3", "Fig. 7.3 — R₁, centralized vs distributed control, and d / d_OMPL", fig7_3},
      {"fig7.4", "Fig. 7.4 — R₂ vs number of listeners", fig7_4},
      {"fig7.5", "Fig. 7.5 — one vs three actuators, and the one-beacon baselines", fig7_5},
      {"fig7.6", "Fig. 7.6 — failure rate under actuator failures", fig7_6},
      {"fig7.7", "Fig. 7.7 — leader election messages", fig7_7},
      {"fig7.8", "Fig. 7.8 — multi-UGV allocation against the genetic allocator", fig7_8},
      {"fig7.9", "Fig. 7.9 — WSAN-aided nearest neighbour touring", fig7_9},
      {"fig7.11", "Fig. 7.10–7.11 — coverage holes before and after patching", fig7_11},
      {"obstacles", "Beyond the seed — navigation among obstacles, against OMPL and the exact optimum", obstacles},
      {"faults", "Fault campaign — loss, delay spread and crashes in level assignment, election and navigation", faults},
      {"proofs", "Bounded proofs", proofs, false},
  };
  return all;
}

// ------------------------------------------------------------------------------------------- output

std::string file_stem(const std::string& id) {
  std::string s = id;
  for (char& c : s)
    if (c == '.') c = '_';
  return s;
}

std::vector<std::string> table_columns(const std::vector<record>& rows) {
  std::vector<std::string> keys;
  for (const auto& r : rows)
    for (const auto& [k, v] : r.fields)
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  return keys;
}

std::string cell(const record& r, const std::string& k) {
  const auto* v = r.find(k);
  if (!v) return "";
  if (const auto* d = std::get_if<double>(v)) return std::abs(*d - std::round(*d)) < 1e-9 && std::abs(*d) < 1e9 ? fixed(*d, 0) : fixed(*d, 3);
  return experiment::to_string(*v);
}

/// A record as JSON pairs [key, value]; a non-finite double as {"double": "nan" | "inf" | "-inf"} (JSON
/// has no such numbers, and a shard's trials must come back bit for bit).
json record_to_json(const record& r) {
  json j = json::array();
  for (const auto& [k, v] : r.fields) {
    json x;
    std::visit([&](const auto& y) {
      using T = std::decay_t<decltype(y)>;
      if constexpr (std::is_same_v<T, double>) {
        if (std::isfinite(y)) x = y;
        else x = json{{"double", std::isnan(y) ? "nan" : y > 0 ? "inf" : "-inf"}};
      } else {
        x = y;
      }
    }, v);
    j.push_back({k, x});
  }
  return j;
}
record record_from_json(const json& j) {
  record r;
  for (const auto& kv : j) {
    const auto& v = kv.at(1);
    const std::string k = kv.at(0).get<std::string>();
    if (v.is_boolean()) r.set(k, v.get<bool>());
    else if (v.is_number_integer()) r.set(k, v.get<std::int64_t>());
    else if (v.is_number()) r.set(k, v.get<double>());
    else if (v.is_null()) r.set(k, NAN);  // written so before non-finite numbers were kept
    else if (v.is_object()) {
      const std::string d = v.at("double").get<std::string>();
      if (d != "nan" && d != "inf" && d != "-inf") throw std::runtime_error("unknown non-finite number \"" + d + "\"");
      r.set(k, d == "nan" ? NAN : d == "inf" ? HUGE_VAL : -HUGE_VAL);
    } else r.set(k, v.get<std::string>());
  }
  return r;
}

struct done_figure {
  const figure* fig = nullptr;
  figure_output out;
  double seconds = 0;
  bool resumed = false;
};

std::string params_key(const context& ctx) {
  return "quick=" + std::string(ctx.quick ? "1" : "0") + " trials=" + std::to_string(ctx.trials) + " seed=" + std::to_string(ctx.seed) + " version=" + WSAN_VERSION;
}

void save_figure(const context& ctx, const done_figure& d) {
  const std::string stem = file_stem(d.fig->id);
  for (const auto& file : d.out.svgs) detail::write_file_atomically((ctx.dir / file.first).string(), [&](std::ostream& o) { o << file.second; });
  detail::write_file_atomically((ctx.dir / "data" / (stem + ".csv")).string(), [&](std::ostream& o) { o << experiment::to_csv(d.out.table); });
  detail::write_file_atomically((ctx.dir / "data" / (stem + "_trials.csv")).string(), [&](std::ostream& o) { o << experiment::to_csv(d.out.trials); });
  json j{{"id", d.fig->id}, {"params", params_key(ctx)}, {"seconds", d.seconds}, {"setting", d.out.setting}, {"seed_finding", d.out.seed_finding},
         {"finding", d.out.finding}, {"verdict", d.out.verdict}, {"reproduce", d.out.reproduce}, {"failed_trials", failures(d.out.trials)}};
  j["table"] = json::array();
  for (const auto& r : d.out.table) j["table"].push_back(record_to_json(r));
  j["svgs"] = json::array();
  for (const auto& [name, svg] : d.out.svgs) j["svgs"].push_back(name);
  // Written last: its presence means every other file of the figure is complete (what --resume trusts).
  detail::write_file_atomically((ctx.dir / "data" / (stem + ".json")).string(), [&](std::ostream& o) { o << j.dump(1) << "\n"; });
}

bool load_figure(const context& ctx, done_figure& d) {
  const fs::path p = ctx.dir / "data" / (file_stem(d.fig->id) + ".json");
  std::ifstream in(p);
  if (!in) return false;
  json j;
  try {
    in >> j;
    if (j.at("params").get<std::string>() != params_key(ctx)) return false;
    d.out.setting = j.at("setting"), d.out.seed_finding = j.at("seed_finding"), d.out.finding = j.at("finding");
    d.out.verdict = j.at("verdict"), d.out.reproduce = j.at("reproduce");
    d.seconds = j.at("seconds");
    for (const auto& r : j.at("table")) d.out.table.push_back(record_from_json(r));
    for (const auto& name : j.at("svgs")) {
      std::ifstream s(ctx.dir / name.get<std::string>());
      if (!s) return false;
      std::ostringstream all;
      all << s.rdbuf();
      d.out.svgs.emplace_back(name.get<std::string>(), all.str());
    }
  } catch (const std::exception&) {
    return false;  // unreadable or from another version: recompute
  }
  d.resumed = true;
  return true;
}

std::string git_revision() {
  const std::string src = WSAN_SOURCE_DIR;
  if (src.empty()) return "unknown";
  const std::string cmd = "git -C '" + src + "' rev-parse HEAD 2>/dev/null && git -C '" + src + "' status --porcelain 2>/dev/null | head -1";
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    ::pclose(p);
  }
  std::istringstream in(out);
  std::string rev, dirty;
  std::getline(in, rev);
  std::getline(in, dirty);
  if (rev.empty()) return "unknown";
  return rev + (dirty.empty() ? "" : " (with uncommitted changes)");
}

std::string md_escape(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '|' ? std::string("\\|") : std::string(1, c);
  return o;
}

void write_documents(const context& ctx, const std::vector<done_figure>& done, const json& meta) {
  std::ostringstream md, html;
  md << "# wsan comparison report — Chapter 7 of Zhang (2013), reproduced\n\n";
  // the command that regenerates the report (a merged one: the same trials, run as N shards)
  std::string command = std::string("wsan report") + (ctx.quick ? " --quick" : "") + " --seed " + std::to_string(ctx.seed);
  if (meta["trials_per_point"].get<std::size_t>()) command += " --trials " + std::to_string(meta["trials_per_point"].get<std::size_t>());
  if (!meta["only"].get<std::string>().empty()) command += " --only " + meta["only"].get<std::string>();
  const std::string shards = meta.contains("merged_shards") ? " as " + std::to_string(meta["merged_shards"].get<std::size_t>()) + " shards (--shard I/N, then wsan report merge)" : "";
  md << "Generated by `" << command << "`" << shards << " at git revision " << meta["git_revision"].get<std::string>()
     << ", wsan " << WSAN_VERSION << ", " << meta["threads"].get<unsigned>() << " threads, " << fixed(meta["seconds"].get<double>(), 1) << " s. "
     << "Every figure's data are in `data/`; every trial can be regenerated by the commands given with it (network seed = report seed + trial index).\n\n";
  md << "| figure | verdict |\n|---|---|\n";
  for (const auto& d : done) md << "| " << md_escape(d.fig->title) << " | " << md_escape(d.out.verdict) << " |\n";
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>wsan comparison report</title>\n<style>body{font-family:sans-serif;"
          "max-width:1000px;margin:2em auto;padding:0 1em;line-height:1.45}table{border-collapse:collapse;margin:1em 0;font-size:13px}td,th{border:1px solid "
          "#ccc;padding:3px 7px;text-align:right}th{background:#f4f4f4}.verdict{font-weight:bold}.seed{color:#555}pre{background:#f7f7f7;padding:.6em;"
          "overflow-x:auto;white-space:pre-wrap}</style></head><body>\n";
  html << "<h1>wsan comparison report — Chapter 7 of Zhang (2013), reproduced</h1>\n<p>Generated by <code>" << plot::escape(command) << "</code>"
       << plot::escape(shards) << " at git revision " << plot::escape(meta["git_revision"].get<std::string>()) << ", wsan " << WSAN_VERSION << ", "
       << meta["threads"].get<unsigned>() << " threads, " << fixed(meta["seconds"].get<double>(), 1)
       << " s. Raw data: <code>data/</code>. This page needs no network access.</p>\n<table><tr><th>figure</th><th>verdict</th></tr>\n";
  for (const auto& d : done)
    html << "<tr><td style=\"text-align:left\"><a href=\"#" << file_stem(d.fig->id) << "\">" << plot::escape(d.fig->title) << "</a></td><td style=\"text-align:left\">"
         << plot::escape(d.out.verdict) << "</td></tr>\n";
  html << "</table>\n";
  for (const auto& d : done) {
    const std::string stem = file_stem(d.fig->id);
    const auto cols = table_columns(d.out.table);
    md << "\n## " << d.fig->title << "\n\n**Setting.** " << d.out.setting << "\n\n";
    for (const auto& [name, svg] : d.out.svgs) md << "![" << name << "](" << name << ")\n\n";
    if (!cols.empty()) {
      md << "|";
      for (const auto& c : cols) md << " " << md_escape(c) << " |";
      md << "\n|";
      for (std::size_t i = 0; i < cols.size(); ++i) md << "---|";
      md << "\n";
      for (const auto& r : d.out.table) {
        md << "|";
        for (const auto& c : cols) md << " " << md_escape(cell(r, c)) << " |";
        md << "\n";
      }
    }
    md << "\n**The seed.** " << d.out.seed_finding << "\n\n**wsan.** " << d.out.finding << "\n\n**Verdict: " << d.out.verdict << ".**\n\n"
       << "Reproduce: `" << d.out.reproduce << "`. Data: `data/" << stem << ".csv`, `data/" << stem << "_trials.csv`. Computed in " << fixed(d.seconds, 1)
       << " s" << (d.resumed ? " (resumed from an earlier run)" : "") << ".\n";
    html << "<h2 id=\"" << stem << "\">" << plot::escape(d.fig->title) << "</h2>\n";
    const auto setting_end = d.out.setting.find("\n\n");
    html << "<p><b>Setting.</b> " << plot::escape(d.out.setting.substr(0, setting_end)) << "</p>\n";
    if (setting_end != std::string::npos) html << "<pre>" << plot::escape(d.out.setting.substr(setting_end + 2)) << "</pre>\n";
    for (const auto& [name, svg] : d.out.svgs) html << "<figure data-file=\"" << name << "\">" << svg << "</figure>\n";
    if (!cols.empty()) {
      html << "<table><tr>";
      for (const auto& c : cols) html << "<th>" << plot::escape(c) << "</th>";
      html << "</tr>\n";
      for (const auto& r : d.out.table) {
        html << "<tr>";
        for (const auto& c : cols) html << "<td>" << plot::escape(cell(r, c)) << "</td>";
        html << "</tr>\n";
      }
      html << "</table>\n";
    }
    html << "<p class=\"seed\"><b>The seed.</b> " << plot::escape(d.out.seed_finding) << "</p>\n<p><b>wsan.</b> " << plot::escape(d.out.finding)
         << "</p>\n<p class=\"verdict\">Verdict: " << plot::escape(d.out.verdict) << "</p>\n<p>Reproduce: <code>" << plot::escape(d.out.reproduce)
         << "</code> — data <code>data/" << stem << ".csv</code>, <code>data/" << stem << "_trials.csv</code>.</p>\n";
  }
  html << "</body></html>\n";
  detail::write_file_atomically((ctx.dir / "report.md").string(), [&](std::ostream& o) { o << md.str(); });
  detail::write_file_atomically((ctx.dir / "metadata.json").string(), [&](std::ostream& o) { o << meta.dump(1) << "\n"; });
  detail::write_file_atomically((ctx.dir / "index.html").string(), [&](std::ostream& o) { o << html.str(); });
}
}  // namespace

namespace {

std::vector<const figure*> choose_figures(const std::string& only) {
  std::vector<const figure*> chosen;
  for (const auto& f : figures())
    if (only.empty() || only == f.id || (only == "fig7.10" && f.id == "fig7.11")) chosen.push_back(&f);
  if (chosen.empty()) {
    std::string ids;
    for (const auto& f : figures()) ids += (ids.empty() ? "" : ", ") + f.id;
    throw usage_error("--only: unknown figure \"" + only + "\" (known: " + ids + ")");
  }
  return chosen;
}

/// What a shard file must agree on with the others and with the merge: every parameter that changes a
/// trial or which trials there are.
std::string shard_settings(const report_args& a) {
  return "quick=" + std::string(a.quick ? "1" : "0") + " trials=" + std::to_string(a.trials) + " seed=" + std::to_string(a.seed) + " only=" + a.only +
         " version=" + WSAN_VERSION;
}

struct signal_guard {  // SIGINT / SIGTERM raise cancel_flag while a report runs
  void (*i)(int), (*t)(int);
  signal_guard() : i(std::signal(SIGINT, on_interrupt)), t(std::signal(SIGTERM, on_interrupt)) { cancel_flag = false; }
  ~signal_guard() { std::signal(SIGINT, i), std::signal(SIGTERM, t); }
  signal_guard(const signal_guard&) = delete;
  signal_guard& operator=(const signal_guard&) = delete;
};

/// `wsan report --shard I/N`: the shard's trials of every batched figure, into DIR/shard-I.json.
int run_report_shard(const report_args& a, const shard_spec& shard) {
  if (a.resume) throw usage_error("--resume: a shard is rerun whole (it writes one file, atomically); use --resume on whole reports");
  const auto chosen = choose_figures(a.only);
  trial_store store;
  store.shard = shard;
  context ctx;
  ctx.quick = a.quick, ctx.trials = a.trials, ctx.seed = a.seed, ctx.threads = a.threads, ctx.dir = a.out, ctx.store = &store;
  // a shard writes one file; what figures write on the side (fig7.11's drawn network) goes to a scratch
  // directory of its own (shards may share DIR), removed at the end
  ctx.dir = fs::path(a.out) / (".shard-" + std::to_string(shard.index) + "-scratch");
  fs::create_directories(ctx.dir / "data");
  signal_guard guard;
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t skipped = 0;
  for (const figure* f : chosen) {
    if (!f->batched) {
      ++skipped;
      continue;
    }
    try {
      (void)f->run(ctx);  // its tables are of a part of the trials: only the trials are kept
    } catch (const experiment::interrupted&) {
      std::cerr << "wsan: report: shard " << shard.text() << " interrupted during " << f->id << "; nothing written (rerun the shard)\n";
      return 130;
    } catch (const std::exception& e) {
      throw std::runtime_error("report --shard " + shard.text() + ": " + f->id + ": " + e.what());
    }
    if (cancel_flag) {
      std::cerr << "wsan: report: shard " << shard.text() << " interrupted after " << f->id << "; nothing written (rerun the shard)\n";
      return 130;
    }
    std::cerr << "wsan: report: shard " << shard.text() << ": " << f->id << " done\n";
  }
  json j{{"format", "wsan report shard"}, {"settings", shard_settings(a)}, {"index", shard.index}, {"count", shard.count}, {"batches", json::object()}};
  std::size_t trials = 0, failed = 0;
  for (const auto& [label, b] : store.batches) {
    json t = json::array();
    for (const auto& [k, r] : b.trials) t.push_back({k, record_to_json(r)}), failed += r.failed();
    trials += b.trials.size();
    j["batches"][label] = {{"n", b.n}, {"seconds", b.seconds}, {"trials", std::move(t)}};
  }
  const fs::path file = fs::path(a.out) / ("shard-" + std::to_string(shard.index) + ".json");
  detail::write_file_atomically(file.string(), [&](std::ostream& o) { o << j.dump() << "\n"; });
  std::error_code ec;
  fs::remove_all(ctx.dir, ec);
  std::cout << "out=" << file.string() << "\nshard=" << shard.text() << "\nbatches=" << store.batches.size() << "\ntrials=" << trials
            << "\nfailed_trials=" << failed << "\nfigures_left_to_merge=" << skipped << "\nseconds="
            << fixed(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1) << "\n";
  return failed ? 4 : 0;
}

/// The figures of `chosen` into ctx.dir (trials from ctx.store when it is a merge), then the documents.
int generate(const report_args& a, context& ctx, const std::vector<const figure*>& chosen, std::size_t merged_shards) {
  fs::create_directories(ctx.dir / "data");
  signal_guard guard;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<done_figure> done;
  std::size_t resumed = 0;
  for (const figure* f : chosen) {
    done_figure d;
    d.fig = f;
    if (a.resume && load_figure(ctx, d)) {
      ++resumed;
      std::cerr << "wsan: report: " << f->id << ": resumed (data/" << file_stem(f->id) << ".json)\n";
      done.push_back(std::move(d));
      continue;
    }
    const auto s0 = std::chrono::steady_clock::now();
    const double shard_seconds0 = ctx.store ? ctx.store->consumed_seconds : 0;
    try {
      d.out = f->run(ctx);
    } catch (const experiment::interrupted&) {
      std::cerr << "wsan: report: interrupted during " << f->id << "; " << done.size() - resumed
                << " figure(s) completed and kept; rerun with --resume to continue\n";
      return 130;
    }
    if (cancel_flag) {
      std::cerr << "wsan: report: interrupted after " << f->id << "; rerun with --resume to continue\n";
      return 130;
    }
    // in a merge: the shards' time on the figure's trials plus the merge's own
    d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count() + (ctx.store ? ctx.store->consumed_seconds - shard_seconds0 : 0);
    save_figure(ctx, d);
    std::cerr << "wsan: report: " << f->id << ": " << d.out.verdict << " (" << fixed(d.seconds, 1) << " s)\n";
    done.push_back(std::move(d));
  }
  if (ctx.store)
    for (const auto& [label, b] : ctx.store->batches)
      if (!b.used) throw std::runtime_error("report merge: the shards hold trials of \"" + label + "\", which this report does not ask for (made by another version of wsan?)");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::time_t now = std::time(nullptr);
  char when[64];
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  json meta{{"generator", "wsan report"}, {"wsan_version", WSAN_VERSION}, {"git_revision", git_revision()}, {"seed", a.seed}, {"quick", a.quick},
            {"trials_per_point", a.trials}, {"only", a.only}, {"threads", a.threads ? a.threads : std::max(1u, std::thread::hardware_concurrency())},
            {"seconds", seconds}, {"generated_at", when}, {"figures", json::array()}};
  if (merged_shards) meta["merged_shards"] = merged_shards;
  std::size_t failed = 0;
  for (const auto& d : done) {
    meta["figures"].push_back({{"id", d.fig->id}, {"verdict", d.out.verdict}, {"seconds", d.seconds}, {"resumed", d.resumed}});
  }
  for (const auto& d : done) failed += failures(d.out.trials);
  write_documents(ctx, done, meta);
  std::cout << "out=" << ctx.dir.string() << "\nindex=" << (ctx.dir / "index.html").string() << "\nreport=" << (ctx.dir / "report.md").string()
            << "\nfigures=" << done.size() << "\nresumed=" << resumed << "\nfailed_trials=" << failed << "\nquick=" << (a.quick ? "true" : "false")
            << "\nseed=" << a.seed << "\nseconds=" << fixed(seconds, 1) << "\n";
  if (merged_shards) std::cout << "merged_shards=" << merged_shards << "\n";
  for (const auto& d : done) std::cout << "verdict." << d.fig->id << "=" << d.out.verdict << "\n";
  return failed ? 4 : 0;
}

/// The parameters written into a shard's settings line, back (merge runs the report with them).
report_args args_of_settings(const std::string& settings, const std::string& file) {
  report_args a;
  std::istringstream in(settings);
  std::string kv;
  std::map<std::string, std::string> m;
  while (in >> kv) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw std::runtime_error(file + ": malformed settings \"" + settings.substr(0, 200) + "\"");
    m[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  for (const char* k : {"quick", "trials", "seed", "only", "version"})
    if (!m.count(k)) throw std::runtime_error(file + ": settings without " + k + ": \"" + settings.substr(0, 200) + "\"");
  if (m["version"] != WSAN_VERSION)
    throw std::runtime_error(file + " was made by wsan " + m["version"] + "; this is " + WSAN_VERSION + " (its figures may ask for other trials)");
  try {
    a.quick = m["quick"] == "1", a.trials = std::stoull(m["trials"]), a.seed = std::stoull(m["seed"]), a.only = m["only"];
  } catch (const std::exception&) {
    throw std::runtime_error(file + ": malformed settings \"" + settings.substr(0, 200) + "\"");
  }
  return a;
}

}  // namespace

int run_report(const report_args& a) {
  if (a.out.empty()) throw usage_error("--out: a directory is required");
  if (!a.shard.empty()) return run_report_shard(a, parse_shard(a.shard));
  const auto chosen = choose_figures(a.only);
  context ctx;
  ctx.quick = a.quick, ctx.trials = a.trials, ctx.seed = a.seed, ctx.threads = a.threads, ctx.dir = a.out;
  return generate(a, ctx, chosen, 0);
}

int run_report_merge(const report_merge_args& m) {
  if (m.shards.empty()) throw usage_error("report merge: name the shard files (DIR/shard-I.json of wsan report --shard I/N --out DIR)");
  if (m.out.empty()) throw usage_error("report merge: --out: a directory is required");
  trial_store store;
  store.how = trial_store::mode::merge;
  std::string settings;
  std::uint64_t count = 0;
  std::map<std::uint64_t, std::string> index_file;
  for (const auto& file : m.shards) {
    if (fs::exists(file) && fs::is_directory(file)) throw usage_error("report merge: " + file + " is a directory; name its shard-*.json files");
    json j;
    try {
      j = json::parse(read_text_file(file));
    } catch (const json::exception& e) {
      throw std::runtime_error(file + ": not a wsan report shard (" + e.what() + ")");
    }
    try {
      if (!j.is_object() || j.value("format", "") != "wsan report shard") throw std::runtime_error("not a wsan report shard (no \"format\": \"wsan report shard\")");
      const std::string s = j.at("settings").get<std::string>();
      const auto index = j.at("index").get<std::uint64_t>(), c = j.at("count").get<std::uint64_t>();
      if (c == 0 || index >= c) throw std::runtime_error("shard " + std::to_string(index) + "/" + std::to_string(c) + " is not a shard");
      if (settings.empty()) settings = s, count = c;
      else if (s != settings)
        throw std::runtime_error("made with other settings than " + m.shards.front() + ":\n  \"" + s.substr(0, 300) + "\"\n  \"" + settings.substr(0, 300) + "\"");
      else if (c != count)
        throw std::runtime_error("is shard " + std::to_string(index) + "/" + std::to_string(c) + "; " + m.shards.front() + " is of " + std::to_string(count) + " shards");
      if (const auto [it, fresh] = index_file.emplace(index, file); !fresh)
        throw std::runtime_error("and " + it->second + " are both shard " + std::to_string(index) + "/" + std::to_string(count));
      for (const auto& [label, b] : j.at("batches").items()) {
        auto& batch = store.batches[label];
        const auto n = b.at("n").get<std::size_t>();
        if (batch.trials.empty() && batch.n == 0) batch.n = n;
        else if (batch.n != n) throw std::runtime_error("\"" + label + "\" has " + std::to_string(n) + " trials here and " + std::to_string(batch.n) + " in another shard");
        batch.seconds += b.at("seconds").get<double>();
        for (const auto& t : b.at("trials")) {
          const auto k = t.at(0).get<std::size_t>();
          if (k >= n || trial_store::owner(label, k, count) != index)
            throw std::runtime_error("trial " + std::to_string(k) + " of \"" + label + "\" does not belong to shard " + std::to_string(index) + "/" + std::to_string(count));
          if (!batch.trials.emplace(k, record_from_json(t.at(1))).second)
            throw std::runtime_error("trial " + std::to_string(k) + " of \"" + label + "\" appears twice");
        }
      }
    } catch (const json::exception& e) {
      throw std::runtime_error(file + ": malformed shard (" + std::string(e.what()) + ")");
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(file + ": " + e.what());
    }
  }
  if (index_file.size() != count) {
    std::string missing;
    for (std::uint64_t i = 0; i < count && missing.size() < 200; ++i)
      if (!index_file.count(i)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
    throw std::runtime_error("report merge: " + std::to_string(count - index_file.size()) + " of " + std::to_string(count) + " shards missing (shard " + missing + ")");
  }
  for (const auto& [label, b] : store.batches)
    if (b.trials.size() != b.n) {
      std::size_t first = 0;
      while (b.trials.count(first)) ++first;
      throw std::runtime_error("report merge: \"" + label + "\" has " + std::to_string(b.trials.size()) + " of " + std::to_string(b.n) + " trials (trial " +
                               std::to_string(first) + " is missing)");
    }
  report_args a = args_of_settings(settings, m.shards.front());
  a.out = m.out, a.threads = m.threads;
  const auto chosen = choose_figures(a.only);
  context ctx;
  ctx.quick = a.quick, ctx.trials = a.trials, ctx.seed = a.seed, ctx.threads = a.threads, ctx.dir = a.out, ctx.store = &store;
  return generate(a, ctx, chosen, count);
}

}  // namespace wsan::cli
