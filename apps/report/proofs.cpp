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
  // The dossier (proofs/README.md) rendered into the section: its table of claims with their status, and each
  // claim's page copied into DIR/proofs/claims/, so that the links work offline (they used to point at the
  // build machine's absolute paths inside a <pre>).
  const fs::path dossier = fs::path(WSAN_SOURCE_DIR) / "proofs";
  std::ifstream readme(dossier / "README.md");
  std::string md_line, table_md;
  std::vector<std::vector<std::string>> rows;
  while (readme && std::getline(readme, md_line)) {
    if (md_line.rfind("| ", 0) != 0 || md_line.rfind("|---", 0) == 0) continue;
    std::vector<std::string> cells;
    for (std::size_t a = 1, b; (b = md_line.find(" |", a)) != std::string::npos; a = b + 2) cells.push_back(md_line.substr(a + 1, b - a - 1));
    rows.push_back(cells);
    table_md += md_line + "\n";
    if (rows.size() == 1) table_md += "|" + [&] { std::string d; for (std::size_t k = 0; k < cells.size(); ++k) d += "---|"; return d; }() + "\n";
  }
  // Inline Markdown of one cell: `code`, **bold**, [text](claims/X.md) -> a link to the copied page.
  auto inline_html = [&](const std::string& t) {
    std::string out;
    for (std::size_t k = 0; k < t.size();) {
      if (t[k] == '`') {
        const auto e = t.find('`', k + 1);
        if (e != std::string::npos) { out += "<code>" + plot::escape(t.substr(k + 1, e - k - 1)) + "</code>"; k = e + 1; continue; }
      }
      if (t.compare(k, 2, "**") == 0) {
        const auto e = t.find("**", k + 2);
        if (e != std::string::npos) { out += "<b>" + plot::escape(t.substr(k + 2, e - k - 2)) + "</b>"; k = e + 2; continue; }
      }
      if (t[k] == '[') {
        const auto m = t.find("](", k), e = m == std::string::npos ? m : t.find(')', m);
        if (e != std::string::npos) {
          const std::string text = t.substr(k + 1, m - k - 1), target = t.substr(m + 2, e - m - 2);
          out += "<a href=\"proofs/" + plot::escape(target) + "\">" + plot::escape(text) + "</a>";
          k = e + 1;
          continue;
        }
      }
      out += plot::escape(std::string(1, t[k]));
      ++k;
    }
    return out;
  };
  if (!rows.empty()) {
    f.html = "<p><b>The claim dossier</b> (proofs/README.md; each claim's page is copied into <code>proofs/claims/</code> next to this page):</p>\n<table>";
    for (std::size_t r = 0; r < rows.size(); ++r) {
      f.html += "<tr>";
      for (const auto& c : rows[r]) f.html += (r ? "<td style=\"text-align:left\">" : "<th>") + inline_html(c) + (r ? "</td>" : "</th>");
      f.html += "</tr>\n";
    }
    f.html += "</table>\n";
    std::string md_table = table_md;
    for (std::size_t q = md_table.find("](claims/"); q != std::string::npos; q = md_table.find("](claims/", q + 9)) md_table.replace(q, 2, "](proofs/");
    f.md = "**The claim dossier** (proofs/README.md; the pages are copied into `proofs/claims/`):\n\n" + md_table;
    for (const auto& entry : fs::directory_iterator(dossier / "claims")) {
      if (entry.path().extension() != ".md") continue;
      std::ifstream page(entry.path());
      std::ostringstream all;
      all << page.rdbuf();
      f.files.emplace_back("proofs/claims/" + entry.path().filename().string(), all.str());
    }
    std::sort(f.files.begin(), f.files.end());
  }
  return f;
}

const figure_registration registered{130, {"proofs", "Bounded proofs", proofs, false}};

}  // namespace
}  // namespace wsan::cli::report
