// wsan/present/experiment.hpp — the one experiment runner behind every figure and every baseline (DESIGN.md;
// modelled on OMPL's Benchmark): a trial is a function of its index that returns a *record* of typed
// properties; the runner runs the trials on all cores, keeps the results in trial order (so a run is
// reproducible from its seed whatever the thread count), turns a throwing trial into a record with an
// `error` property instead of losing the run, reports progress on long runs, and can be cancelled
// (SIGINT) between trials.
#pragma once

#include <algorithm>  // std::min
#include <atomic>     // std::atomic
#include <chrono>     // std::chrono::steady_clock
#include <cmath>      // std::isfinite, std::sqrt
#include <cstdint>    // std::int64_t
#include <iomanip>    // std::setprecision
#include <mutex>      // std::mutex
#include <ostream>    // std::ostream
#include <sstream>    // std::ostringstream
#include <stdexcept>  // std::runtime_error
#include <string>     // std::string
#include <thread>     // std::thread
#include <utility>    // std::pair
#include <variant>    // std::variant
#include <vector>     // std::vector

namespace wsan::experiment {

/// A typed per-trial property.
using value = std::variant<bool, std::int64_t, double, std::string>;

inline std::string to_string(const value& v) {
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&v)) {
    std::ostringstream s;
    s << std::setprecision(10) << *d;
    return s.str();
  }
  return std::get<std::string>(v);
}

/// The properties of one trial, in the order they were set.
struct record {
  std::vector<std::pair<std::string, value>> fields;

  record& set(const std::string& key, value v) {
    for (auto& [k, x] : fields)
      if (k == key) { x = std::move(v); return *this; }
    fields.emplace_back(key, std::move(v));
    return *this;
  }
  const value* find(const std::string& key) const {
    for (const auto& [k, x] : fields)
      if (k == key) return &x;
    return nullptr;
  }
  bool has(const std::string& key) const { return find(key) != nullptr; }
  /// The property as a number (bool: 0/1); throws std::out_of_range naming the key when absent or text.
  double num(const std::string& key) const {
    const value* v = find(key);
    if (!v) throw std::out_of_range("record: no property \"" + key + "\"");
    if (const auto* b = std::get_if<bool>(v)) return *b ? 1.0 : 0.0;
    if (const auto* i = std::get_if<std::int64_t>(v)) return double(*i);
    if (const auto* d = std::get_if<double>(v)) return *d;
    throw std::out_of_range("record: property \"" + key + "\" is text, not a number");
  }
  std::string text(const std::string& key) const {
    const value* v = find(key);
    return v ? to_string(*v) : std::string();
  }
  bool failed() const { return has("error"); }
};

/// Thrown by run_trials when the cancel flag was raised; the trials that finished are lost with it (a
/// figure is the unit of resumption in `wsan report`).
struct interrupted : std::runtime_error {
  interrupted() : std::runtime_error("interrupted") {}
};

struct runner_options {
  unsigned threads = 0;                     ///< 0: std::thread::hardware_concurrency()
  std::string label = "trials";             ///< shown in the progress lines
  std::ostream* progress = nullptr;         ///< progress lines go here (nullptr: silent)
  double progress_every = 5.0;              ///< seconds between progress lines
  const std::atomic<bool>* cancel = nullptr;  ///< checked before every trial
};

/// Runs trial(0) … trial(n − 1) on `threads` threads and returns their records in index order. A trial
/// that throws yields a record {trial, error}. Each trial must derive its randomness from its index (and
/// the experiment's seed) only. Throws `interrupted` when the cancel flag is raised.
template <class Trial>
std::vector<record> run_trials(std::size_t n, Trial&& trial, const runner_options& o = {}) {
  std::vector<record> out(n);
  unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(n, 1)));
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> stopped{false};
  std::mutex log;
  const auto t0 = std::chrono::steady_clock::now();
  double last = 0;
  auto work = [&] {
    for (;;) {
      if (o.cancel && o.cancel->load()) { stopped = true; return; }
      const std::size_t i = next.fetch_add(1);
      if (i >= n) return;
      try {
        out[i] = trial(i);
      } catch (const std::exception& e) {
        out[i] = record{};
        out[i].set("trial", std::int64_t(i)).set("error", std::string(e.what()));
      }
      const std::size_t k = done.fetch_add(1) + 1;
      if (o.progress) {
        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::lock_guard<std::mutex> g(log);
        if (t - last >= o.progress_every || (k == n && t >= o.progress_every)) {
          last = t;
          *o.progress << "wsan: " << o.label << ": " << k << "/" << n << " trials, " << std::fixed << std::setprecision(1) << t
                      << " s" << std::defaultfloat << "\n" << std::flush;
        }
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (stopped) throw interrupted();
  return out;
}

/// Mean, sample standard deviation, min, max and count of a property over the records that have it and
/// pass `keep` (failed trials are skipped).
struct stats {
  double mean = 0, sd = 0, min = 0, max = 0;
  std::size_t count = 0;
};
template <class Keep>
stats summarize(const std::vector<record>& rs, const std::string& key, Keep&& keep) {
  stats s;
  double sum = 0, sq = 0;
  for (const auto& r : rs) {
    if (r.failed() || !r.has(key) || !keep(r)) continue;
    const double x = r.num(key);
    if (!std::isfinite(x)) continue;
    if (s.count == 0 || x < s.min) s.min = x;
    if (s.count == 0 || x > s.max) s.max = x;
    sum += x, sq += x * x, ++s.count;
  }
  if (s.count) {
    s.mean = sum / double(s.count);
    s.sd = s.count > 1 ? std::sqrt(std::max(0.0, (sq - sum * sum / double(s.count)) / double(s.count - 1))) : 0.0;
  }
  return s;
}
inline stats summarize(const std::vector<record>& rs, const std::string& key) {
  return summarize(rs, key, [](const record&) { return true; });
}

/// Records as CSV: the union of the keys (first appearance order) as header; fields quoted when needed.
inline std::string to_csv(const std::vector<record>& rs) {
  std::vector<std::string> keys;
  for (const auto& r : rs)
    for (const auto& [k, v] : r.fields)
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  auto quote = [](const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  std::ostringstream o;
  for (std::size_t i = 0; i < keys.size(); ++i) o << (i ? "," : "") << quote(keys[i]);
  o << "\n";
  for (const auto& r : rs) {
    for (std::size_t i = 0; i < keys.size(); ++i) o << (i ? "," : "") << quote(r.text(keys[i]));
    o << "\n";
  }
  return o.str();
}

}  // namespace wsan::experiment
