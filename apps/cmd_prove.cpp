// wsan prove levels — Algorithm 2 under the explorer on every connected graph with up to N nodes (from
// nauty's geng, up to isomorphism) and every target set up to the graph's automorphisms; and
// wsan prove merge — the shards of one such campaign (`--shard i/N`) checked and joined.
//
// Cases are numbered in one deterministic order (size, geng's order, target masks in increasing order);
// shard i of N takes the cases whose number is i modulo N, so shards are disjoint and together complete,
// and any engine that runs N processes (GNU parallel, a Slurm job array) can fan a campaign out
// (docs/cluster.md). Each result file records its settings and shard; merge refuses anything else.
#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <optional>
#include <set>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "shard.hpp"
#include "wsan/detail/atomic_file.hpp"
#include "wsan/detail/input_file.hpp"
#include "wsan/core/graph6.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/present/trace_files.hpp"  // read_text_file
#include "wsan/run/explorer.hpp"
#include "wsan/run/nauty_labeller.hpp"

namespace wsan::cli {

namespace {
std::vector<std::string> geng_graphs(const std::string& geng, std::size_t n) {
  const std::string cmd = geng + " -c -q " + std::to_string(n);
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) throw std::runtime_error("cannot run \"" + cmd + "\"");
  std::vector<std::string> out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe.get())) out.emplace_back(buf);
  const int status = pclose(pipe.release());
  if (status != 0 || (out.empty() && n > 0))
    throw std::runtime_error("\"" + cmd + "\" failed (is nauty installed? scripts/install-deps.sh installs it)");
  for (auto& s : out)
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return out;
}

constexpr const char* csv_header = "n,graph6,edges,targets,k,verdict,states,transitions,max_broadcasts,min_broadcasts,bound_k_plus_n_minus_k_sq,seconds,case";
constexpr const char* settings_prefix = "# wsan prove settings: ";
constexpr const char* shard_prefix = "# wsan prove shard: ";

/// One row of a result file, the fields the summary needs.
struct case_row {
  std::size_t n = 0, k = 0;
  std::string g6, verdict;
  std::uint64_t states = 0, id = 0;
  double seconds = 0;
  std::optional<std::uint64_t> max_messages;
};

/// Parses a CSV row; `where` names the file for the error.
case_row parse_row(const std::string& line, const std::string& where) {
  std::vector<std::string> c;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) c.push_back(cell);
  const std::string bad = where + ": malformed row \"" + line.substr(0, 200) + "\"";
  if (c.size() != 13) throw std::runtime_error(bad + " (expected 13 columns: " + csv_header + ")");
  case_row r;
  try {
    std::size_t used = 0;
    auto whole = [&](const std::string& t) {
      const auto v = std::stoull(t, &used);
      if (used != t.size()) throw std::invalid_argument(t);
      return v;
    };
    r.n = whole(c[0]);
    r.g6 = c[1];
    r.k = whole(c[4]);
    r.verdict = c[5];
    r.states = whole(c[6]);
    r.seconds = std::stod(c[11]);
    if (!c[8].empty()) r.max_messages = whole(c[8]);
    r.id = whole(c[12]);
  } catch (const std::logic_error&) {  // stoull and friends: invalid_argument, out_of_range
    throw std::runtime_error(bad);
  }
  if (r.verdict != "holds" && r.verdict != "violated" && r.verdict != "bound") throw std::runtime_error(bad + " (verdict must be holds, violated or bound)");
  return r;
}

/// The (n, k) table and the totals, from rows.
struct summary {
  struct row { std::uint64_t graphs = 0, cases = 0, holds = 0, violated = 0, bounded = 0, states = 0, worst = 0, bound = 0; double seconds = 0; std::string worst_case; std::set<std::string> seen; };
  std::map<std::pair<std::size_t, std::size_t>, row> table;  // (n, k)
  std::uint64_t violated = 0, bounded = 0, cases = 0;
  void account(const case_row& c) {
    auto& t = table[{c.n, c.k}];
    if (t.seen.insert(c.g6).second) ++t.graphs;
    ++t.cases;
    ++cases;
    t.states += c.states;
    t.seconds += c.seconds;
    t.bound = level_assignment_broadcast_bound(c.n, c.k);
    if (c.verdict == "holds") ++t.holds;
    else if (c.verdict == "violated") { ++t.violated; ++violated; }
    else { ++t.bounded; ++bounded; }
    if (c.max_messages && *c.max_messages > level_assignment_exact_broadcast_bound(c.n, c.k)) {
      ++t.violated;
      ++violated;
      std::cerr << "wsan: Claim 5 violated on " << c.g6 << ": " << *c.max_messages << " broadcasts\n";
    }
    if (c.max_messages && *c.max_messages > t.worst) t.worst = *c.max_messages, t.worst_case = c.g6;
  }
  /// Prints the settings (one key=value a line), the table and the verdict; returns the exit code.
  int print(std::ostream& out, const std::string& settings) const {
    out << "program=levels\n";
    std::istringstream kv(settings.substr(std::string(settings_prefix).size()));
    std::string tok;
    while (kv >> tok) out << tok << "\n";
    out << "# per (n, k): graphs, cases, verdicts, states, the exact worst-case broadcasts over all of them, the seed's\n"
           "# bound k+(n-k)^2 and the bound k+(n-k)(n-k+1)/2 of proofs/level_assignment.md (Claim 5), and whether it is attained\n";
    for (const auto& [key, t] : table) {
      out << "row n=" << key.first << " k=" << key.second << " graphs=" << t.graphs << " cases=" << t.cases << " holds=" << t.holds
          << " violated=" << t.violated << " bound=" << t.bounded << " states=" << t.states << " seconds=" << t.seconds
          << " worst_broadcasts=" << t.worst << " seed_bound=" << t.bound
          << " exact_bound=" << level_assignment_exact_broadcast_bound(key.first, key.second)
          << " attained=" << (t.worst == level_assignment_exact_broadcast_bound(key.first, key.second) ? "true" : "false")
          << " worst_graph6=" << t.worst_case << "\n";
    }
    out << "cases=" << cases << "\nviolated=" << violated << "\nbounded=" << bounded
        << "\nverdict=" << (violated ? "violated" : bounded ? "bound" : "holds") << "\n";
    return violated ? 4 : bounded ? 3 : 0;
  }
};
}  // namespace

int run_prove(const prove_args& args, std::ostream& out) {
  prove_args a = args;
  // With --absorb no stored state holds a copy its receiver ignores, so noop never skips anything; it
  // would still try a delivery per action to find out (1.23x the time on the 8-node case GUZvv{).
  if (a.reduction.empty()) a.reduction = a.absorb ? "none" : "noop";
  if (a.program != "levels") throw usage_error("prove: unknown program \"" + a.program + "\" (available: levels)");
  if (a.max_nodes < 1 || a.max_nodes > 8) throw usage_error("--max-nodes must be in 1..8");
  if (a.min_nodes < 1 || a.min_nodes > a.max_nodes) throw usage_error("--min-nodes must be in 1..max-nodes");
  if (a.k > a.max_nodes) throw usage_error("--k must be at most --max-nodes (0: every target-set size)");
  if (a.semantics != "unordered" && a.semantics != "fifo") throw usage_error("--semantics: expected unordered or fifo");
  const shard_spec shard = parse_shard(a.shard);
  explore_options o;
  o.semantics = a.semantics == "fifo" ? network_semantics::fifo : network_semantics::unordered;
  o.search = search_order::dfs;  // termination and exact message counts
  if (a.reduction == "none") o.reduction = explore_reduction::none;
  else if (a.reduction == "noop") o.reduction = explore_reduction::noop;
  else if (a.reduction == "dpor") o.reduction = explore_reduction::dpor;
  else throw usage_error("--reduction: expected none, noop or dpor");
  if (o.reduction == explore_reduction::dpor && (a.symmetry || a.bags || a.semantics != "unordered"))
    throw usage_error("--reduction dpor needs --no-symmetry, no --bags and --semantics unordered");
  if (a.bags && a.semantics != "unordered") throw usage_error("--bags needs --semantics unordered");
  if (a.absorb && o.reduction == explore_reduction::dpor) throw usage_error("--absorb cannot be combined with --reduction dpor (proofs/explorer.md)");
  o.max_states = a.max_states_per_case;
  o.symmetry = a.symmetry;
  if (a.symmetry) o.labeller = nauty_labeller();
  o.absorb = a.absorb;
  o.merge_senders = a.bags;
  if (a.resume && a.out.empty()) throw usage_error("--resume needs --out (the checkpoints are OUT.n<N>.part)");
  std::ostringstream csv;
  summary table;
  // SIGINT/SIGTERM stop between cases; every completed size is already in its checkpoint.
  static std::atomic<bool> stop{false};
  stop = false;
  auto old_int = std::signal(SIGINT, [](int) { stop = true; });
  auto old_term = std::signal(SIGTERM, [](int) { stop = true; });
  struct restore { void (*i)(int); void (*t)(int); ~restore() { std::signal(SIGINT, i), std::signal(SIGTERM, t); } } restore_signals{old_int, old_term};
  std::size_t resumed = 0;
  // Every result file and checkpoint begins with the settings its rows were made under; --resume and
  // merge refuse others (issue #20, item 10: rows proved under 2 M states sat next to rows bounded at 1,
  // and the summary claimed max_states_per_case=1). The shard is on its own line (merge compares the
  // settings of different shards).
  const std::string settings = std::string(settings_prefix) + "semantics=" + a.semantics + " reduction=" + a.reduction +
                               " max_states_per_case=" + std::to_string(a.max_states_per_case) + " symmetry=" + (a.symmetry ? "true" : "false") +
                               " absorb=" + (a.absorb ? "true" : "false") + " bags=" + (a.bags ? "true" : "false") +
                               " k=" + (a.k ? std::to_string(a.k) : std::string("all")) + " min_nodes=" + std::to_string(a.min_nodes) +
                               " max_nodes=" + std::to_string(a.max_nodes);
  const std::string part_settings = settings + " shard=" + shard.text();
  std::uint64_t case_id = 0;  // over every size: the deterministic numbering that shards split
  for (std::size_t n = a.min_nodes; n <= a.max_nodes; ++n) {
    const std::string part = a.out + ".n" + std::to_string(n) + ".part";
    const auto lines = geng_graphs(a.geng, n);
    // The cases of this size, in order: (graph, target mask).
    std::vector<std::pair<std::size_t, std::uint32_t>> cases;
    std::vector<graph> graphs;
    graphs.reserve(lines.size());
    for (std::size_t gi = 0; gi < lines.size(); ++gi) {
      graphs.push_back(parse_graph6(lines[gi]));
      for (std::uint32_t mask : subsets_up_to_symmetry(n, automorphisms(graphs.back())))
        if (a.k == 0 || std::size_t(__builtin_popcount(mask)) == a.k) cases.push_back({gi, mask});
    }
    const std::uint64_t first_id = case_id;
    case_id += cases.size();
    if (a.resume) {
      std::ifstream in(part);
      if (in) {  // a completed size: its rows, accounted again
        std::string line;
        if (!std::getline(in, line) || line != part_settings)
          throw usage_error("--resume: " + part + " was made with other settings (\"" + line.substr(0, 300) + "\"; this run: \"" + part_settings +
                            "\"); rerun with the same settings, or delete the checkpoint to recompute size " + std::to_string(n));
        while (std::getline(in, line)) {
          csv << line << '\n';
          table.account(parse_row(line, part + " (delete the file to recompute size " + std::to_string(n) + ")"));
        }
        ++resumed;
        std::cerr << "wsan prove: n=" << n << " resumed from " << part << "\n";
        continue;
      }
    }
    std::ostringstream rows;
    std::size_t done = 0;
    for (std::size_t ci = 0; ci < cases.size(); ++ci) {
      const std::uint64_t id = first_id + ci;
      if (id % shard.count != shard.index) continue;
      if (stop) {
        std::cerr << "wsan prove: interrupted at n=" << n << "; completed sizes are kept in " << a.out << ".n*.part; rerun with --resume\n";
        return 130;
      }
      if (a.progress && done % 200 == 0) std::cerr << "wsan prove: n=" << n << " case " << ci << "/" << cases.size() << "\n";
      ++done;
      const auto& [gi, mask] = cases[ci];
      const graph& g = graphs[gi];
      std::vector<node_id> targets;
      for (node_id v = 0; v < n; ++v)
        if (mask >> v & 1) targets.push_back(v);
      const level_assignment_program p(n, targets);
      const auto ref = centralized_levels(g, targets);
      const explorer<level_assignment_program> x(g, p, o);
      const auto r = x.run({explorer<level_assignment_program>::property::at_quiescence("levels==bfs", [&ref](const auto& s) {
        for (node_id v = 0; v < s.nodes.size(); ++v)
          if (s.nodes[v].l != ref[v]) return false;
        return true;
      })});
      std::ostringstream row;
      row << n << ',' << lines[gi] << ',' << g.num_edges() << ',';
      for (std::size_t i = 0; i < targets.size(); ++i) row << (i ? " " : "") << targets[i];
      row << ',' << targets.size() << ',' << to_string(r.verdict) << ',' << r.states << ',' << r.transitions << ','
          << (r.max_messages ? std::to_string(*r.max_messages) : "") << ',' << (r.min_messages ? std::to_string(*r.min_messages) : "") << ','
          << level_assignment_broadcast_bound(n, targets.size()) << ',' << r.seconds << ',' << id;
      table.account(parse_row(row.str(), "wsan prove"));
      rows << row.str() << '\n';
    }
    csv << rows.str();
    if (!a.out.empty()) detail::write_file_atomically(part, [&](std::ostream& f) { f << part_settings << '\n' << rows.str(); });
  }
  const std::string shard_line = std::string(shard_prefix) + "index=" + std::to_string(shard.index) + " count=" + std::to_string(shard.count) +
                                 " total_cases=" + std::to_string(case_id);
  if (!a.out.empty()) {
    detail::write_file_atomically(a.out, [&](std::ostream& f) { f << settings << '\n' << shard_line << '\n' << csv_header << '\n' << csv.str(); });
    for (std::size_t n = a.min_nodes; n <= a.max_nodes; ++n) std::remove((a.out + ".n" + std::to_string(n) + ".part").c_str());
  }
  const int code = table.print(out, settings);
  out << "shard=" << shard.text() << "\ntotal_cases=" << case_id << "\n";
  if (!a.out.empty()) out << "out=" << a.out << "\nresumed_sizes=" << resumed << "\n";
  return code;
}

int run_prove_merge(const prove_merge_args& a, std::ostream& out) {
  if (a.shards.empty()) throw usage_error("prove merge: name the shard files (the --out files of wsan prove --shard I/N)");
  std::string settings;
  std::uint64_t count = 0, total = 0;
  std::map<std::uint64_t, std::string> index_file;      // shard index -> file
  std::map<std::uint64_t, std::pair<std::string, case_row>> rows;  // case id -> row, in case order
  summary table;
  for (const auto& file : a.shards) {
    std::istringstream in(read_text_file(file));
    std::string s, sh, header, line;
    if (!std::getline(in, s) || s.rfind(settings_prefix, 0) != 0) throw std::runtime_error(file + ": not a wsan prove result (no settings line)");
    if (!std::getline(in, sh) || sh.rfind(shard_prefix, 0) != 0) throw std::runtime_error(file + ": not a wsan prove result (no shard line)");
    if (!std::getline(in, header) || header != csv_header) throw std::runtime_error(file + ": unexpected column header (expected \"" + csv_header + "\")");
    if (settings.empty()) settings = s;
    else if (s != settings)
      throw std::runtime_error(file + " was made with other settings than " + a.shards.front() + ":\n  \"" + s.substr(0, 300) + "\"\n  \"" + settings.substr(0, 300) + "\"");
    std::uint64_t index = 0, c = 0, t = 0;
    if (std::sscanf(sh.c_str() + std::string(shard_prefix).size(), "index=%lu count=%lu total_cases=%lu", &index, &c, &t) != 3 || c == 0 || index >= c)
      throw std::runtime_error(file + ": malformed shard line \"" + sh.substr(0, 200) + "\"");
    if (count == 0) count = c, total = t;
    else if (c != count || t != total)
      throw std::runtime_error(file + " is shard " + std::to_string(index) + "/" + std::to_string(c) + " of " + std::to_string(t) + " cases; " + a.shards.front() +
                               " is of " + std::to_string(count) + " shards and " + std::to_string(total) + " cases");
    if (const auto [it, fresh] = index_file.emplace(index, file); !fresh)
      throw std::runtime_error(file + " and " + it->second + " are both shard " + std::to_string(index) + "/" + std::to_string(count));
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      const case_row r = parse_row(line, file);
      if (r.id >= total || r.id % count != index)
        throw std::runtime_error(file + ": case " + std::to_string(r.id) + " does not belong to shard " + std::to_string(index) + "/" + std::to_string(count));
      if (!rows.emplace(r.id, std::pair{line, r}).second) throw std::runtime_error(file + ": case " + std::to_string(r.id) + " appears twice");
    }
  }
  if (index_file.size() != count) {
    std::string missing;
    for (std::uint64_t i = 0; i < count && missing.size() < 200; ++i)
      if (!index_file.count(i)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
    throw std::runtime_error("prove merge: " + std::to_string(count - index_file.size()) + " of " + std::to_string(count) + " shards missing (shard " + missing + ")");
  }
  if (rows.size() != total) {
    std::uint64_t first_missing = 0;
    while (rows.count(first_missing)) ++first_missing;
    throw std::runtime_error("prove merge: " + std::to_string(rows.size()) + " of " + std::to_string(total) + " cases present (case " + std::to_string(first_missing) +
                             " is missing: was a shard interrupted?)");
  }
  for (const auto& [id, row] : rows) table.account(row.second);  // in case order, as an unsharded run
  if (!a.out.empty()) {
    for (const auto& s : a.shards)
      if (s == a.out) throw usage_error("prove merge: --out " + a.out + " is one of the shard files");
    detail::write_file_atomically(a.out, [&](std::ostream& f) {
      f << settings << '\n' << shard_prefix << "index=all count=" << count << " total_cases=" << total << '\n' << csv_header << '\n';
      for (const auto& [id, row] : rows) f << row.first << '\n';
    });
  }
  const int code = table.print(out, settings);
  out << "shards=" << count << "\ntotal_cases=" << total << "\n";
  if (!a.out.empty()) out << "out=" << a.out << "\n";
  return code;
}

}  // namespace wsan::cli

namespace wsan::cli {

void add_prove_command(CLI::App& app, command_list& out) {
  auto pa = std::make_shared<prove_args>();
  auto* prove = app.add_subcommand("prove", "The explorer on every connected graph up to N nodes (nauty geng) and every target set up to symmetry");
  prove->add_option("program", pa->program, "The node program: levels (Algorithm 2)");
  prove->add_option("--min-nodes", pa->min_nodes, "Smallest graph size")->capture_default_str();
  prove->add_option("--max-nodes", pa->max_nodes, "Largest graph size (1..8)")->capture_default_str();
  prove->add_option("--semantics", pa->semantics, "unordered | fifo")->capture_default_str()->check(CLI::IsMember({"unordered", "fifo"}));
  prove->add_option("--reduction", pa->reduction, "none | noop | dpor (with --no-symmetry, unordered, no --bags); default noop, and none with --absorb (which leaves noop nothing to skip but costs it a trial delivery per action)")->check(CLI::IsMember({"none", "noop", "dpor"}));
  prove->add_flag("--absorb", pa->absorb, "Absorb dead copies (wsan explore --absorb): the same verdicts and exact broadcast counts, far fewer states");
  prove->add_flag("--bags", pa->bags, "Per-destination bags, senders forgotten (wsan explore --bags; unordered)");
  prove->add_option("--k", pa->k, "Only target sets of this size (default: every size)")->check(CLI::Range(std::size_t{1}, std::size_t{8}));
  prove->add_option("--shard", pa->shard, "I/N: only the cases whose number is I modulo N (N processes cover every case once; wsan prove merge joins them)")->capture_default_str();
  prove->add_option("--max-states-per-case", pa->max_states_per_case, "State limit of each exploration (verdict=bound beyond)")->capture_default_str();
  prove->add_flag("--symmetry,!--no-symmetry", pa->symmetry, "Symmetry reduction (default on)");
  prove->add_flag("--progress", pa->progress, "Report progress on stderr every 50 graphs");
  prove->add_option("--geng", pa->geng, "nauty's geng program")->capture_default_str();
  prove->add_option("--out", pa->out, "Write one CSV row per (graph, target set); each completed size is checkpointed in OUT.n<N>.part");
  prove->add_flag("--resume", pa->resume, "With --out: reuse the checkpoints of the sizes an interrupted run completed");
  auto pma = std::make_shared<prove_merge_args>();
  auto* prove_merge = prove->add_subcommand("merge", "Check that shard files of one campaign are complete, disjoint and made with the same settings; write the joined table");
  prove_merge->add_option("shards", pma->shards, "The --out files of wsan prove --shard I/N, one per shard")->required();
  prove_merge->add_option("--out", pma->out, "The joined table (CSV)");
  out.push_back({prove_merge, [pma] {
    return run_prove_merge(*pma);
  }});
  out.push_back({prove, [pa] {
    return run_prove(*pa);
  }});
}

}  // namespace wsan::cli
