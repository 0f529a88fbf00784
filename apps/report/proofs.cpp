// apps/report/proofs.cpp — Bounded proofs.
#include "report.hpp"

namespace wsan::cli::report {
namespace {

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
    f.rule = "proved when the explorer reports holds on every case of every size run.";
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
  f.rule = "proved when the explorer reports holds on every case of every size run (an exhaustive search: no statistics).";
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

const figure_registration registered{130, {"proofs", "Bounded proofs", proofs, false}};

}  // namespace
}  // namespace wsan::cli::report
