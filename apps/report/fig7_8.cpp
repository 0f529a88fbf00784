// apps/report/fig7_8.cpp — Fig. 7.8 — multi-UGV allocation against the genetic allocator.
#include "report.hpp"

namespace wsan::cli::report {
namespace {

figure_output fig7_8(const context& ctx) {
  const std::vector<std::pair<std::size_t, std::size_t>> nm = ctx.quick ? std::vector<std::pair<std::size_t, std::size_t>>{{1, 2}, {3, 6}}
                                                                        : std::vector<std::pair<std::size_t, std::size_t>>{{1, 2}, {2, 4}, {3, 6}, {3, 9}, {3, 12}};
  const std::size_t per = ctx.per_point(20, 2), generations = ctx.quick ? 300 : 2000;
  figure_output f;
  f.setting = "300 nodes in 800×600, r_c = 80, connected; N UGVs starting together, M destinations; Algorithm 8 (greedy, hop travel, a round "
              "after every served task), the simple allocation, the genetic allocator (population 80, " + std::to_string(generations) +
              " generations; the seed's benchmark) and the exact optimum (subset DP); " + std::to_string(per) + " networks per N/M.";
  f.setting += " wsan's choices where the seed gives no value: 300 nodes, r_c = 80, the GA's population and generations, the number of networks.";
  f.seed_finding = "The proposed algorithm is far better than the simple one and in general not worse than twice the genetic algorithm; ≈2.5× "
                   "the GA at 3/12, the simple algorithm ≈7× (Fig. 7.8).";
  f.trials = sweep(ctx, "fig7.8", nm.size(), per, [&](std::size_t p, std::uint64_t s) {
    deploy_args d;
    d.nodes = 300, d.rc = 80, d.connected = true, d.targets = nm[p].second, d.ugvs = nm[p].first, d.ugvs_together = true, d.seed = s;
    const world w = deploy_world(d);
    record r;
    r.set("ugvs", double(nm[p].first)).set("destinations", double(nm[p].second));
    for (const std::string m : {"greedy", "simple", "ga", "exact", "exact_descent"}) {
      allocate_args a;
      a.method = m == "exact_descent" ? "exact" : m, a.seed = s, a.generations = generations;
      if (m == "exact_descent") a.metric = "descent";  // the optimum on greedy's own travel model (node to node down the levels)
      const record x = summary_of([&](std::ostream& o) { return run_allocate(a, &w, o); });
      r.set(m, x.num("total_distance"));
    }
    r.set("greedy_over_exact_descent", r.num("greedy") / r.num("exact_descent"));
    r.set("greedy_over_ga", r.num("greedy") / r.num("ga")).set("simple_over_ga", r.num("simple") / r.num("ga"));
    r.set("ga_over_exact", r.num("ga") / r.num("exact")).set("greedy_over_exact", r.num("greedy") / r.num("exact"));
    return r;
  });
  for (std::size_t p = 0; p < nm.size(); ++p) {
    record row;
    row.set("case", double(p)).set("N/M", std::to_string(nm[p].first) + "/" + std::to_string(nm[p].second));
    for (auto& x : aggregate(f.trials, at_point(p), {{"greedy / GA", "greedy_over_ga"}, {"sd greedy", "greedy_over_ga", column::agg::sd},
                                                      {"simple / GA", "simple_over_ga"}, {"sd simple", "simple_over_ga", column::agg::sd},
                                                      {"GA / exact", "ga_over_exact"}, {"greedy / exact", "greedy_over_exact"},
                                                      {"greedy / exact (same travel)", "greedy_over_exact_descent"}}).fields)
      row.set(x.first, x.second);
    put_interval(row, "greedy / GA", f.trials, at_point(p), "greedy_over_ga", "fig7.8/greedy/" + std::to_string(p));
    put_interval(row, "simple / GA", f.trials, at_point(p), "simple_over_ga", "fig7.8/simple/" + std::to_string(p));
    f.table.push_back(row);
  }
  plot::chart c{"Fig. 7.8: travelled distance over the genetic allocator (bars: 95 % interval)", "UGVs / destinations (N/M)", "ratio", {}, {{"GA", 1.0}, {"2 × GA", 2.0}}, true};
  for (const auto& [n_ugvs, m_tasks] : nm) c.x_categories.push_back(std::to_string(n_ugvs) + "/" + std::to_string(m_tasks));
  c.lines.push_back(line_of(f.table, "case", "greedy / GA", "greedy (Alg. 8)", "greedy / GA ±95%"));
  c.lines.push_back(line_of(f.table, "case", "simple / GA", "simple", "simple / GA ±95%"));
  c.lines.push_back(line_of(f.table, "case", "GA / exact", "GA / exact optimum", "", true));
  c.lines.push_back(line_of(f.table, "case", "greedy / exact (same travel)", "greedy / exact on greedy's travel model", "", true));
  for (auto& l : c.lines) l.points_only = true;  // N/M cases are categories: no line joins them
  f.svgs.emplace_back("fig7_8.svg", plot::to_svg(c));
  double worst_greedy = 0;
  bool simple_worse = true;
  for (const auto& r : f.table) worst_greedy = std::max(worst_greedy, r.num("greedy / GA")), simple_worse = simple_worse && r.num("simple / GA") > r.num("greedy / GA") - 1e-9;
  const auto& last = f.table.back();
  f.finding = "Greedy is at most " + fixed(worst_greedy, 2) + "× the GA (mean per case); at " + last.text("N/M") + " greedy / GA = " +
              fixed(last.num("greedy / GA"), 2) + " and simple / GA = " + fixed(last.num("simple / GA"), 2) + "; the GA itself is " +
              fixed(last.num("GA / exact"), 3) + "× the exact optimum there. The GA and the exact optimum plan straight lines, greedy drives "
              "node to node down the levels, so greedy / GA mixes the travel model with the allocation; against the exact optimum on greedy's own "
              "travel model (the hop model's paths, wsan allocate --method exact --metric descent) greedy is " + fixed(last.num("greedy / exact (same travel)"), 3) +
              "× at " + last.text("N/M") + ": that is the allocation's own loss.";
  f.rule = "reproduced when greedy stays within 2× the genetic allocator (mean per case) and the simple allocation is never better than greedy; the seed's own ratios (2.5×, 7× at 3/12) are compared in the text, not part of the rule.";
  f.verdict = worst_greedy <= 2.0 && simple_worse ? "reproduced (greedy ≤ 2× GA, far better than simple); the seed's 2.5× and 7× at 3/12 are not"
                                                  : "differs";
  {
    deploy_args d;
    d.nodes = 300, d.rc = 80, d.connected = true, d.targets = nm.back().second, d.ugvs = nm.back().first, d.ugvs_together = true, d.seed = ctx.seed;
    f.reproduce = "trial 0 at " + last.text("N/M") + ": " + command_line(d) + " && wsan allocate --scenario s.json --method greedy && wsan allocate --scenario s.json "
                  "--method simple && wsan allocate --scenario s.json --method ga --generations " + std::to_string(generations) + " --seed " + std::to_string(ctx.seed) +
                  " && wsan allocate --scenario s.json --method exact && wsan allocate --scenario s.json --method exact --metric descent";
  }
  return f;
}

const figure_registration registered{80, {"fig7.8", "Fig. 7.8 — multi-UGV allocation against the genetic allocator", fig7_8}};

}  // namespace
}  // namespace wsan::cli::report
