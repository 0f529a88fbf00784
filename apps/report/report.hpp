// apps/report/report.hpp — what the report's figures share: the trial store, the context a figure runs in,
// its output, the aggregation helpers, and the registry each figure file adds itself to.
//
// wsan report — every experiment of the seed's Chapter 7 with every baseline, as a report a researcher
// can read, trust and regenerate: DIR/index.html (self-contained, SVG inline), DIR/report.md, DIR/*.svg,
// DIR/data/<figure>.csv (the table), DIR/data/<figure>_trials.csv (every trial), DIR/data/<figure>.json
// (what --resume reuses) and DIR/metadata.json (seed, parameters, git revision, times).
//
// Every trial runs the same code as the command line (the run_* functions on an in-memory world), so
// each figure names the `wsan deploy` + `wsan <command>` lines that regenerate any of its trials.
// Trials run in parallel on the experiment runner (wsan/present/experiment.hpp); files are written atomically
// (a temporary name, then rename), so an interrupted report leaves only complete files, and
// `--resume` skips every figure whose data file was written with the same parameters.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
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

#include "../commands.hpp"
#include "../shard.hpp"
#include "wsan/detail/atomic_file.hpp"
#include "wsan/present/experiment.hpp"
#include "wsan/holes/holes.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/present/plot.hpp"
#include "wsan/present/render.hpp"
#include "wsan/core/random.hpp"
#include "wsan/core/scenario.hpp"
#include "wsan/present/trace_files.hpp"  // read_text_file
#include "wsan/core/version.hpp"

#ifndef WSAN_SOURCE_DIR
#define WSAN_SOURCE_DIR ""
#endif

namespace wsan::cli::report {
namespace fs = std::filesystem;
using experiment::record;
using experiment::stats;
using nlohmann::json;
constexpr double pi = 3.14159265358979323846;

/// Raised by SIGINT / SIGTERM while a report runs (cmd_report.cpp installs the handler); every runner polls it.
inline std::atomic<bool> cancel_flag{false};

/// A command's key=value summary as a record: numbers where the whole value parses as one.
inline record parse_summary(const std::string& text) {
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

inline double rc_for_density(double sigma, std::size_t n, double w, double h) { return std::sqrt(sigma * w * h / (double(n) * pi)); }

inline std::string fixed(double v, int digits = 3) {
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
  /// The trials per point of a figure (--trials, else its own full or quick default); the least of them in
  /// the figure being run is kept, for the rule that a verdict needs min_trials_for_verdict.
  std::size_t per_point(std::size_t full, std::size_t quick_default) const {
    const std::size_t n = trials ? trials : quick ? quick_default : full;
    least_per_point = std::min(least_per_point, n);
    return n;
  }
  mutable std::size_t least_per_point = ~std::size_t{0};  ///< reset before each figure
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

/// Decision (issue #22): a statistical figure's verdict needs at least this many trials per point. With
/// fewer (--quick: 1-4) the verdict is "insufficient trials", the measured tendency said after it; the
/// threshold is where a 95 % interval over networks stops resting on a handful of them; the full report
/// gives every figure 20 or more.
constexpr std::size_t min_trials_for_verdict = 10;

/// One figure's results: the table, the plots, and the comparison with the seed.
struct figure_output {
  std::vector<record> trials, table;
  std::vector<std::pair<std::string, std::string>> svgs;  ///< file name, content
  std::string setting, seed_finding, finding, verdict, reproduce;
  std::string rule;  ///< the acceptance rule the verdict follows, printed next to it
  std::string html, md;  ///< optional: more of the section, after the setting (index.html / report.md)
  std::string headline;  ///< optional: a result a reader should not miss, listed at the top of the page
  std::vector<std::pair<std::string, std::string>> files;  ///< optional attachments: path under DIR, content
};

struct figure {
  std::string id, title;
  std::function<figure_output(const context&)> run;
  bool batched = true;  ///< its work is trial batches (context::run); false: shards skip it, merge runs it whole
  int order = 0;        ///< its place in the report (set by figure_registration)
};

/// A table row per point from the trials of that point.
struct column {
  std::string name, key;
  enum class agg { mean, sd, max, min, rate, count } how = agg::mean;
};
inline record aggregate(const std::vector<record>& trials, const std::function<bool(const record&)>& keep, const std::vector<column>& cols) {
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

/// A paired comparison over the networks of one point: d = b − a for every trial where both are finite.
/// The interval is the 95 % percentile bootstrap interval of the mean of d (2 000 resamples of the
/// networks, seeded by `label`, so the same trials give the same interval and the report stays
/// byte-identical for a seed).
struct paired_stats {
  std::size_t n = 0;
  double mean = NAN, median = NAN, lo = NAN, hi = NAN;
  bool excludes_zero() const { return n > 1 && (lo > 0 || hi < 0); }
  bool within(double margin) const { return n > 1 && lo >= -margin && hi <= margin; }
  bool beyond(double margin) const { return n > 1 && (lo > margin || hi < -margin); }
};
inline std::uint64_t label_seed(const std::string& label) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (unsigned char c : label) h = (h ^ c) * 1099511628211ull;
  return h;
}
/// Mean, median and the bootstrap interval of the mean of `v` (in any order; NaNs already removed).
inline paired_stats bootstrap_mean(std::vector<double> v, const std::string& label) {
  paired_stats s;
  s.n = v.size();
  if (v.empty()) return s;
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / double(v.size());
  std::vector<double> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t m = sorted.size();
  s.median = m % 2 ? sorted[m / 2] : (sorted[m / 2 - 1] + sorted[m / 2]) / 2;
  if (m < 2) return s;
  constexpr std::size_t B = 2000;
  rng r(label_seed(label));
  std::vector<double> means(B);
  for (std::size_t b = 0; b < B; ++b) {
    double t = 0;
    for (std::size_t i = 0; i < m; ++i) t += v[r.below(m)];
    means[b] = t / double(m);
  }
  std::sort(means.begin(), means.end());
  s.lo = means[std::size_t(0.025 * B)], s.hi = means[std::size_t(0.975 * B) - 1];
  return s;
}
inline paired_stats paired_difference(const std::vector<record>& trials, const std::function<bool(const record&)>& keep, const std::string& a,
                                      const std::string& b, const std::string& label) {
  std::vector<double> d;
  for (const auto& r : trials) {
    if (r.failed() || !keep(r) || !r.has(a) || !r.has(b)) continue;
    const double x = r.num(b) - r.num(a);
    if (std::isfinite(x)) d.push_back(x);
  }
  return bootstrap_mean(std::move(d), label);
}
/// The difference mean(b) − mean(a) of two independent samples (different networks), with the 95 %
/// percentile bootstrap interval from resampling each sample on its own (seeded by `label`).
inline paired_stats unpaired_difference(const std::vector<double>& a, const std::vector<double>& b, const std::string& label) {
  paired_stats s;
  s.n = std::min(a.size(), b.size());
  if (a.empty() || b.empty()) return s;
  auto mean = [](const std::vector<double>& v) { double t = 0; for (double x : v) t += x; return t / double(v.size()); };
  s.mean = mean(b) - mean(a);
  s.median = NAN;
  if (a.size() < 2 || b.size() < 2) return s;
  constexpr std::size_t B = 2000;
  rng r(label_seed(label));
  std::vector<double> d(B);
  for (std::size_t k = 0; k < B; ++k) {
    double ta = 0, tb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) ta += a[r.below(a.size())];
    for (std::size_t i = 0; i < b.size(); ++i) tb += b[r.below(b.size())];
    d[k] = tb / double(b.size()) - ta / double(a.size());
  }
  std::sort(d.begin(), d.end());
  s.lo = d[std::size_t(0.025 * B)], s.hi = d[std::size_t(0.975 * B) - 1];
  return s;
}
/// The finite values of `key` in the trials kept by `keep`.
inline std::vector<double> values_of(const std::vector<record>& trials, const std::function<bool(const record&)>& keep, const std::string& key) {
  std::vector<double> v;
  for (const auto& r : trials)
    if (!r.failed() && keep(r) && r.has(key) && std::isfinite(r.num(key))) v.push_back(r.num(key));
  return v;
}

/// "+0.034 [+0.021, +0.047]": a signed mean and its interval.
inline std::string with_interval(const paired_stats& s, int digits = 3) {
  auto sg = [&](double v) { return std::isfinite(v) ? (v >= 0 ? "+" : "") + fixed(v, digits) : std::string("n/a"); };
  return sg(s.mean) + " [" + sg(s.lo) + ", " + sg(s.hi) + "]";
}
/// Puts a paired comparison into a table row: mean, 95 % interval, median and n, under `name`.
inline void put_paired(record& row, const std::string& name, const paired_stats& s) {
  row.set(name + " mean", s.mean).set(name + " 95% lo", s.lo).set(name + " 95% hi", s.hi).set(name + " median", s.median).set(name + " n", double(s.n));
  row.set(name + " ±95%", (s.hi - s.lo) / 2);  // the half-width, for a chart's error bars
}

/// Puts the mean of `key` over the trials `keep` selects, with its 95 % bootstrap interval and median, into a row.
inline void put_interval(record& row, const std::string& name, const std::vector<record>& trials, const std::function<bool(const record&)>& keep,
                         const std::string& key, const std::string& label) {
  put_paired(row, name, bootstrap_mean(values_of(trials, keep, key), label));
}

inline plot::series line_of(const std::vector<record>& table, const std::string& x, const std::string& y, const std::string& name,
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

inline std::size_t failures(const std::vector<record>& trials) {
  std::size_t n = 0;
  for (const auto& r : trials) n += r.failed();
  return n;
}

/// The trials of a grid of points: `points` × `per` trials, trial (p, t) gets network seed `seed + t`
/// (the same networks at every point of a sweep that does not change the network, paired comparisons).
inline std::vector<record> sweep(const context& ctx, const std::string& label, std::size_t points, std::size_t per,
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

inline std::function<bool(const record&)> at_point(std::size_t p) {
  return [p](const record& r) { return r.has("point") && std::size_t(r.num("point")) == p; };
}

inline navigate_args navigation(const std::string& control) {
  navigate_args a;
  a.control = control;
  return a;
}

/// One navigation mission's summary. Decision: a UGV that starts within r_c of the target (start level 0)
/// has nothing to navigate (Algorithm 3 plans no phase; Algorithm 5 drives onto the target), so its ratios
/// are left out (NaN) of the R means, though not of the failure rates; so are failed missions, whose
/// ratios measure where the UGV got stuck rather than how well it navigated.
inline record navigate_on(const navigate_args& a, const world& w) {
  record x = summary_of([&](std::ostream& o) { return run_navigate(a, &w, o); });
  if ((x.has("start_level") && x.num("start_level") == 0) || !(x.has("reached") && x.num("reached") == 1))
    for (const char* k : {"R1", "R2", "R_opt", "R_ompl", "ompl_over_optimal"})
      if (x.has(k)) x.set(k, NAN);
  return x;
}

/// A number as the command line reads it back exactly (17 significant digits when needed).
inline std::string exact(double v) {
  for (int digits = 6; digits <= 17; ++digits) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) return buf;
  }
  return std::to_string(v);
}
/// The `wsan deploy` line that writes the world deploy_world(d) builds in memory: every option that
/// differs from the command's default, numbers exact (so a report's "reproduce" line regenerates its trial).
inline std::string command_line(const deploy_args& d, const std::string& out = "s.json") {
  const deploy_args z;
  std::string c = "wsan deploy";
  auto num = [&](const char* o, double v, double dv) { if (v != dv) c += std::string(" ") + o + " " + exact(v); };
  auto cnt = [&](const char* o, std::uint64_t v, std::uint64_t dv) { if (v != dv) c += std::string(" ") + o + " " + std::to_string(v); };
  cnt("--nodes", d.nodes, z.nodes), num("--width", d.width, z.width), num("--height", d.height, z.height), num("--rc", d.rc, z.rc);
  num("--ra", d.ra, z.ra), num("--rs", d.rs, z.rs);
  if (d.layout != z.layout) c += " --layout " + d.layout;
  num("--spacing", d.spacing, z.spacing);
  if (d.connected) c += " --connected";
  cnt("--targets", d.targets, z.targets), cnt("--ugvs", d.ugvs, z.ugvs), cnt("--holes", d.holes, z.holes), num("--hole-radius", d.hole_radius, z.hole_radius);
  cnt("--obstacles", d.obstacles, z.obstacles), num("--obstacle-size", d.obstacle_size, z.obstacle_size);
  if (d.ugvs_together) c += " --ugvs-together";
  c += " --seed " + std::to_string(d.seed) + " --out " + out;
  return c;
}
/// The `wsan navigate` line of a mission run_navigate(a, &w) makes on the scenario `scenario`.
inline std::string command_line(const navigate_args& a, const std::string& scenario = "s.json") {
  const navigate_args z;
  std::string c = "wsan navigate --scenario " + scenario;
  auto num = [&](const char* o, double v, double dv) { if (v != dv) c += std::string(" ") + o + " " + exact(v); };
  auto cnt = [&](const char* o, std::uint64_t v, std::uint64_t dv) { if (v != dv) c += std::string(" ") + o + " " + std::to_string(v); };
  if (a.control != z.control) c += " --control " + a.control;
  if (a.assist != z.assist) c += " --assist " + a.assist;
  if (a.driver != z.driver) c += " --driver " + a.driver;
  cnt("--actuators", a.actuators, z.actuators), cnt("--listeners", a.listeners, z.listeners), cnt("--retries", a.retries, z.retries), cnt("--ugv", a.ugv, z.ugv);
  num("--ring-radius", a.ring_radius, z.ring_radius), num("--step", a.step, z.step), num("--exponent", a.exponent, z.exponent);
  num("--noise", a.noise, z.noise), num("--miss", a.miss, z.miss), num("--tolerance", a.tolerance, z.tolerance);
  num("--dead-fraction", a.dead_fraction, z.dead_fraction), num("--loss", a.loss, z.loss);
  if (a.backtracking) c += " --backtracking";
  if (a.base != z.base) c += " --base " + a.base;
  if (a.end != z.end) c += " --end " + a.end;
  if (a.amplitudes != z.amplitudes) c += " --amplitudes " + exact(a.amplitudes[0]) + " " + exact(a.amplitudes[1]) + " " + exact(a.amplitudes[2]);
  if (a.amplitude_policy != z.amplitude_policy) c += " --amplitude-policy " + a.amplitude_policy;
  if (a.drop_node) c += " --drop-node";
  cnt("--ompl", a.ompl_iterations, z.ompl_iterations);
  if (a.seed != z.seed) c += " --seed " + std::to_string(a.seed);
  return c;
}

inline const std::vector<double>& navigation_densities(const context& ctx) {
  static const std::vector<double> full{6, 8, 10, 13, 16, 20}, quick{8, 16};
  return ctx.quick ? quick : full;
}

/// The networks of the navigation figures: 400 nodes in 800×600 at density σ, connected, one target and one UGV.
inline deploy_args navigation_deployment(double sigma, std::uint64_t seed, std::size_t obstacles = 0) {
  deploy_args d;
  d.nodes = 400, d.rc = rc_for_density(sigma, 400, 800, 600), d.connected = true, d.ugvs = 1, d.targets = 1, d.seed = seed;
  d.obstacles = obstacles, d.obstacle_size = obstacles ? 1.2 * d.rc : 0;
  return d;
}
inline world navigation_world(double sigma, std::uint64_t seed, std::size_t obstacles = 0) { return deploy_world(navigation_deployment(sigma, seed, obstacles)); }

// ------------------------------------------------------------------------------------------- registry
// Each figure is one file in apps/report/ that registers itself with its place in the report: adding a
// figure means adding a file (and listing it in apps/CMakeLists.txt).

inline std::vector<figure>& figure_registry() {
  static std::vector<figure> all;
  return all;
}
/// Registers `f` at `order` (the report lists figures by increasing order).
struct figure_registration {
  figure_registration(int order, figure f) {
    f.order = order;
    auto& all = figure_registry();
    all.insert(std::upper_bound(all.begin(), all.end(), order, [](int o, const figure& g) { return o < g.order; }), std::move(f));
  }
};
/// Every registered figure in report order; two figures with one id or one order are a build mistake.
inline const std::vector<figure>& figures() {
  const auto& all = figure_registry();
  for (std::size_t i = 1; i < all.size(); ++i)
    if (all[i].order == all[i - 1].order) throw std::logic_error("report: figures " + all[i - 1].id + " and " + all[i].id + " have the same order");
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (all[i].id == all[j].id) throw std::logic_error("report: two figures have the id " + all[i].id);
  return all;
}

}  // namespace wsan::cli::report
