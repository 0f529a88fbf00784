// wsan prove levels — Algorithm 2 under the explorer on every connected graph with up to N nodes (from
// nauty's geng, up to isomorphism) and every target set up to the graph's automorphisms.
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "wsan/detail/atomic_file.hpp"
#include "wsan/graph6.hpp"
#include "wsan/level_assignment.hpp"
#include "wsan/run/explorer.hpp"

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
}  // namespace

int run_prove(const prove_args& a, std::ostream& out) {
  if (a.program != "levels") throw usage_error("prove: unknown program \"" + a.program + "\" (available: levels)");
  if (a.max_nodes < 1 || a.max_nodes > 8) throw usage_error("--max-nodes must be in 1..8");
  if (a.min_nodes < 1 || a.min_nodes > a.max_nodes) throw usage_error("--min-nodes must be in 1..max-nodes");
  if (a.semantics != "unordered" && a.semantics != "fifo") throw usage_error("--semantics: expected unordered or fifo");
  explore_options o;
  o.semantics = a.semantics == "fifo" ? network_semantics::fifo : network_semantics::unordered;
  o.search = search_order::dfs;  // termination and exact message counts
  o.reduction = a.reduction == "none" ? explore_reduction::none : explore_reduction::noop;
  if (a.reduction != "none" && a.reduction != "noop") throw usage_error("--reduction: expected none or noop");
  o.max_states = a.max_states_per_case;
  o.symmetry = a.symmetry;
  std::ostringstream csv;
  csv << "n,graph6,edges,targets,k,verdict,states,transitions,max_broadcasts,min_broadcasts,bound_k_plus_n_minus_k_sq,seconds\n";
  struct row { std::uint64_t graphs = 0, cases = 0, holds = 0, violated = 0, bounded = 0, states = 0, worst = 0, bound = 0; double seconds = 0; std::string worst_case; };
  std::map<std::pair<std::size_t, std::size_t>, row> table;  // (n, k)
  std::uint64_t total_violated = 0, total_bounded = 0;
  for (std::size_t n = a.min_nodes; n <= a.max_nodes; ++n) {
    const auto lines = geng_graphs(a.geng, n);
    std::size_t done = 0;
    for (const auto& g6 : lines) {
      if (a.progress && done % 50 == 0) std::cerr << "wsan prove: n=" << n << " graph " << done << "/" << lines.size() << "\n";
      ++done;
      const graph g = parse_graph6(g6);
      const auto aut = automorphisms(g);
      std::map<std::size_t, bool> counted;
      for (std::uint32_t mask : subsets_up_to_symmetry(n, aut)) {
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
        auto& t = table[{n, targets.size()}];
        if (!counted[targets.size()]) { ++t.graphs; counted[targets.size()] = true; }
        ++t.cases;
        t.states += r.states;
        t.seconds += r.seconds;
        t.bound = level_assignment_broadcast_bound(n, targets.size());
        if (r.verdict == explore_verdict::holds) ++t.holds;
        else if (r.verdict == explore_verdict::violated) { ++t.violated; ++total_violated; }
        else { ++t.bounded; ++total_bounded; }
        if (r.max_messages && *r.max_messages > level_assignment_exact_broadcast_bound(n, targets.size())) {
          ++t.violated;
          ++total_violated;
          std::cerr << "wsan: Claim 5 violated on " << g6 << ": " << *r.max_messages << " broadcasts\n";
        }
        if (r.max_messages && *r.max_messages > t.worst) {
          t.worst = *r.max_messages;
          t.worst_case = g6;
        }
        csv << n << ',' << g6 << ',' << g.num_edges() << ',';
        for (std::size_t i = 0; i < targets.size(); ++i) csv << (i ? " " : "") << targets[i];
        csv << ',' << targets.size() << ',' << to_string(r.verdict) << ',' << r.states << ',' << r.transitions << ','
            << (r.max_messages ? std::to_string(*r.max_messages) : "") << ',' << (r.min_messages ? std::to_string(*r.min_messages) : "") << ','
            << level_assignment_broadcast_bound(n, targets.size()) << ',' << r.seconds << '\n';
      }
    }
  }
  if (!a.out.empty()) detail::write_file_atomically(a.out, [&](std::ostream& f) { f << csv.str(); });
  out << "program=levels\nmin_nodes=" << a.min_nodes << "\nmax_nodes=" << a.max_nodes << "\nsemantics=" << a.semantics << "\nreduction=" << a.reduction
            << "\nsymmetry=" << (a.symmetry ? "true" : "false") << "\nmax_states_per_case=" << a.max_states_per_case << "\n";
  out << "# per (n, k): graphs, cases, verdicts, states, the exact worst-case broadcasts over all of them, the seed's\n"
               "# bound k+(n-k)^2 and the bound k+(n-k)(n-k+1)/2 of proofs/level_assignment.md (Claim 5), and whether it is attained\n";
  std::uint64_t cases = 0;
  for (const auto& [key, t] : table) {
    cases += t.cases;
    out << "row n=" << key.first << " k=" << key.second << " graphs=" << t.graphs << " cases=" << t.cases << " holds=" << t.holds
              << " violated=" << t.violated << " bound=" << t.bounded << " states=" << t.states << " seconds=" << t.seconds
              << " worst_broadcasts=" << t.worst << " seed_bound=" << t.bound
              << " exact_bound=" << level_assignment_exact_broadcast_bound(key.first, key.second)
              << " attained=" << (t.worst == level_assignment_exact_broadcast_bound(key.first, key.second) ? "true" : "false")
              << " worst_graph6=" << t.worst_case << "\n";
  }
  out << "cases=" << cases << "\nviolated=" << total_violated << "\nbounded=" << total_bounded
            << "\nverdict=" << (total_violated ? "violated" : total_bounded ? "bound" : "holds") << "\n";
  if (!a.out.empty()) out << "out=" << a.out << "\n";
  return total_violated ? 4 : total_bounded ? 3 : 0;
}

}  // namespace wsan::cli
