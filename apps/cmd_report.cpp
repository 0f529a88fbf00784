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

#include "cli_common.hpp"
#include "commands.hpp"
#include "shard.hpp"
#include "wsan/detail/atomic_file.hpp"
#include "wsan/present/experiment.hpp"
#include "wsan/holes/holes.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/present/plot.hpp"
#include "wsan/present/render.hpp"
#include "wsan/core/scenario.hpp"
#include "wsan/present/trace_files.hpp"  // read_text_file
#include "wsan/core/version.hpp"

#ifndef WSAN_SOURCE_DIR
#define WSAN_SOURCE_DIR ""
#endif

#include "report/report.hpp"

namespace wsan::cli {

namespace {
using namespace wsan::cli::report;
namespace fs = std::filesystem;
using experiment::record;
using nlohmann::json;
extern "C" void on_interrupt(int) { cancel_flag = true; }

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
  for (const auto& file : d.out.files) {  // (no structured binding: clang 14 cannot capture one in the lambda)
    fs::create_directories((ctx.dir / file.first).parent_path());
    detail::write_file_atomically((ctx.dir / file.first).string(), [&](std::ostream& o) { o << file.second; });
  }
  detail::write_file_atomically((ctx.dir / "data" / (stem + ".csv")).string(), [&](std::ostream& o) { o << experiment::to_csv(d.out.table); });
  detail::write_file_atomically((ctx.dir / "data" / (stem + "_trials.csv")).string(), [&](std::ostream& o) { o << experiment::to_csv(d.out.trials); });
  json j{{"id", d.fig->id}, {"params", params_key(ctx)}, {"seconds", d.seconds}, {"setting", d.out.setting}, {"seed_finding", d.out.seed_finding},
         {"finding", d.out.finding}, {"verdict", d.out.verdict}, {"rule", d.out.rule}, {"reproduce", d.out.reproduce}, {"failed_trials", failures(d.out.trials)}};
  j["table"] = json::array();
  for (const auto& r : d.out.table) j["table"].push_back(record_to_json(r));
  j["svgs"] = json::array();
  for (const auto& [name, svg] : d.out.svgs) j["svgs"].push_back(name);
  j["html"] = d.out.html, j["md"] = d.out.md, j["headline"] = d.out.headline, j["files"] = json::array();
  for (const auto& [name, text] : d.out.files) j["files"].push_back(name);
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
    d.out.verdict = j.at("verdict"), d.out.rule = j.at("rule"), d.out.reproduce = j.at("reproduce");
    d.seconds = j.at("seconds");
    for (const auto& r : j.at("table")) d.out.table.push_back(record_from_json(r));
    d.out.html = j.at("html"), d.out.md = j.at("md"), d.out.headline = j.at("headline");
    for (const auto& name : j.at("files"))
      if (!fs::exists(ctx.dir / name.get<std::string>())) return false;  // an attachment went missing: recompute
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
  md << "# wsan comparison report — Chapter 7 of Zhang (2013) against the baselines\n\n";
  // the command that regenerates the report (a merged one: the same trials, run as N shards)
  std::string command = std::string("wsan report") + (ctx.quick ? " --quick" : "") + " --seed " + std::to_string(ctx.seed);
  if (meta["trials_per_point"].get<std::size_t>()) command += " --trials " + std::to_string(meta["trials_per_point"].get<std::size_t>());
  if (!meta["only"].get<std::string>().empty()) command += " --only " + meta["only"].get<std::string>();
  const std::string shards = meta.contains("merged_shards") ? " as " + std::to_string(meta["merged_shards"].get<std::size_t>()) + " shards (--shard I/N, then wsan report merge)" : "";
  md << "Generated by `" << command << "`" << shards << " at git revision " << meta["git_revision"].get<std::string>()
     << ", wsan " << WSAN_VERSION << ", " << meta["threads"].get<unsigned>() << " threads, " << fixed(meta["seconds"].get<double>(), 1) << " s. "
     << "Every figure's data are in `data/`; every trial can be regenerated by the commands given with it (network seed = report seed + trial index).\n\n";
  std::string headlines_md, headlines_html;
  for (const auto& d : done)
    if (!d.out.headline.empty()) {
      headlines_md += "- **" + md_escape(d.fig->title) + ".** " + d.out.headline + "\n";
      headlines_html += "<li><a href=\"#" + file_stem(d.fig->id) + "\">" + plot::escape(d.fig->title) + "</a>: " + plot::escape(d.out.headline) + "</li>\n";
    }
  if (!headlines_md.empty()) md << "## Headlines\n\n" << headlines_md << "\n";
  md << "| figure | verdict | rule |\n|---|---|---|\n";
  for (const auto& d : done) md << "| " << md_escape(d.fig->title) << " | " << md_escape(d.out.verdict) << " | " << md_escape(d.out.rule) << " |\n";
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>wsan comparison report</title>\n<style>body{font-family:sans-serif;"
          "max-width:1000px;margin:2em auto;padding:0 1em;line-height:1.45}table{border-collapse:collapse;margin:1em 0;font-size:13px}td,th{border:1px solid "
          "#ccc;padding:3px 7px;text-align:right}th{background:#f4f4f4}.verdict{font-weight:bold}.seed{color:#555}pre{background:#f7f7f7;padding:.6em;"
          "overflow-x:auto;white-space:pre-wrap}</style></head><body>\n";
  html << "<h1>wsan comparison report — Chapter 7 of Zhang (2013) against the baselines</h1>\n<p>Generated by <code>" << plot::escape(command) << "</code>"
       << plot::escape(shards) << " at git revision " << plot::escape(meta["git_revision"].get<std::string>()) << ", wsan " << WSAN_VERSION << ", "
       << meta["threads"].get<unsigned>() << " threads, " << fixed(meta["seconds"].get<double>(), 1)
       << " s. Raw data: <code>data/</code>. This page needs no network access.</p>\n";
  if (!headlines_html.empty()) html << "<h2 id=\"headlines\">Headlines</h2>\n<ul>\n" << headlines_html << "</ul>\n";
  html << "<table><tr><th>figure</th><th>verdict</th><th>rule</th></tr>\n";
  for (const auto& d : done)
    html << "<tr><td style=\"text-align:left\"><a href=\"#" << file_stem(d.fig->id) << "\">" << plot::escape(d.fig->title) << "</a></td><td style=\"text-align:left\">"
         << plot::escape(d.out.verdict) << "</td><td style=\"text-align:left\">" << plot::escape(d.out.rule) << "</td></tr>\n";
  html << "</table>\n";
  for (const auto& d : done) {
    const std::string stem = file_stem(d.fig->id);
    const auto cols = table_columns(d.out.table);
    md << "\n## " << d.fig->title << "\n\n**Setting.** " << d.out.setting << "\n\n";
    if (!d.out.md.empty()) md << d.out.md << "\n";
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
    md << "\n**The seed.** " << d.out.seed_finding << "\n\n**wsan.** " << d.out.finding << "\n\n**Verdict: " << d.out.verdict << ".** Rule: " << d.out.rule << "\n\n"
       << "Reproduce: `" << d.out.reproduce << "`. Data: `data/" << stem << ".csv`, `data/" << stem << "_trials.csv`. Computed in " << fixed(d.seconds, 1)
       << " s" << (d.resumed ? " (resumed from an earlier run)" : "") << ".\n";
    html << "<h2 id=\"" << stem << "\">" << plot::escape(d.fig->title) << "</h2>\n";
    const auto setting_end = d.out.setting.find("\n\n");
    html << "<p><b>Setting.</b> " << plot::escape(d.out.setting.substr(0, setting_end)) << "</p>\n";
    if (setting_end != std::string::npos) html << "<pre>" << plot::escape(d.out.setting.substr(setting_end + 2)) << "</pre>\n";
    html << d.out.html;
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
         << "</p>\n<p class=\"verdict\">Verdict: " << plot::escape(d.out.verdict) << "</p>\n<p class=\"rule\"><b>Rule.</b> " << plot::escape(d.out.rule)
         << "</p>\n<p>Reproduce: <code>" << plot::escape(d.out.reproduce)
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
    ctx.least_per_point = ~std::size_t{0};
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
    if (d.out.rule.empty()) throw std::logic_error("report: figure " + f->id + " states no rule for its verdict");
    if (f->batched && ctx.least_per_point < min_trials_for_verdict && d.out.verdict.rfind("new measurement", 0) != 0)  // a claim needs the trials
      d.out.verdict = "insufficient trials (" + std::to_string(ctx.least_per_point) + " per point; a verdict needs " + std::to_string(min_trials_for_verdict) +
                      "); the measurement alone says: " + d.out.verdict,
      d.out.headline.clear();  // no headline from too few trials
    // in a merge: the shards' time on the figure's trials plus the merge's own
    d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count() + (ctx.store ? ctx.store->consumed_seconds - shard_seconds0 : 0);
    save_figure(ctx, d);
    std::cerr << "wsan: report: " << f->id << ": " << d.out.verdict << " (" << fixed(d.seconds, 1) << " s)\n";
    done.push_back(std::move(d));
  }
  if (ctx.store)
    for (const auto& [label, b] : ctx.store->batches)
      if (!b.used) throw std::runtime_error("report merge: the shards hold trials of \"" + label + "\", which this report does not ask for (made by another version of wsan?)");
  // --only reruns one figure; the documents keep every other figure DIR holds with the same parameters
  // (they used to be rewritten with that one figure alone, the other sections silently gone).
  std::size_t kept = 0;
  if (!a.only.empty()) {
    std::vector<done_figure> all;
    for (const figure& f : figures()) {
      const auto it = std::find_if(done.begin(), done.end(), [&](const done_figure& d) { return d.fig == &f; });
      if (it != done.end()) {
        all.push_back(std::move(*it));
        continue;
      }
      done_figure d;
      d.fig = &f;
      if (load_figure(ctx, d)) ++kept, all.push_back(std::move(d));
      else std::cerr << "wsan: report: " << f.id << ": not in " << ctx.dir.string() << " with these parameters; the documents leave it out\n";
    }
    done = std::move(all);
  }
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
            << "\nfigures=" << done.size() << "\nresumed=" << resumed << "\nkept=" << kept << "\nfailed_trials=" << failed << "\nquick=" << (a.quick ? "true" : "false")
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

namespace wsan::cli {

void add_report_command(CLI::App& app, command_list& out) {
  auto rpa = std::make_shared<report_args>();
  auto* report = app.add_subcommand("report", "Every experiment of Chapter 7 with every baseline: DIR/index.html, DIR/report.md, plots and data");
  report->add_option("--out", rpa->out, "Output directory (required; with --shard, where shard-I.json goes)");
  report->add_flag("--quick", rpa->quick, "Fewer points and trials (under a minute)");
  report->add_option("--trials", rpa->trials, "Trials per point (default: each figure's own; 20–40 full, 1–4 quick)");
  report->add_option("--seed", rpa->seed, "Report seed: trial t of every point uses network seed S + t")->capture_default_str();
  report->add_option("--only", rpa->only, "Run one figure: fig7.1 … fig7.9, fig7.10/fig7.11, obstacles, faults, proofs");
  report->add_flag("--resume", rpa->resume, "Skip every figure already written to DIR with the same parameters");
  report->add_option("--threads", rpa->threads, "Worker threads (default: all cores)");
  report->add_option("--shard", rpa->shard, "I/N: only this shard's share of every figure's trials, into OUT/shard-I.json (wsan report merge makes the report)");
  auto rma = std::make_shared<report_merge_args>();
  auto* report_merge = report->add_subcommand("merge", "Check that report shards are complete, disjoint and made with the same settings; write the report from their trials");
  report_merge->add_option("shards", rma->shards, "The OUT/shard-I.json files of wsan report --shard I/N, one per shard")->required();
  report_merge->add_option("--out", rma->out, "The report's directory")->required();
  report_merge->add_option("--threads", rma->threads, "Worker threads for the figures shards leave to the merge (fig7.1, proofs; default: all cores)");
  out.push_back({report_merge, [rma] {
    return run_report_merge(*rma);
  }});
  out.push_back({report, [rpa] {
    return run_report(*rpa);
  }});
}

}  // namespace wsan::cli
