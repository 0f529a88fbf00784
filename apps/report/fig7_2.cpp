// apps/report/fig7_2.cpp — Fig. 7.2 — messages of the distributed level assignment.
#include "report.hpp"

namespace wsan::cli::report {
namespace {

figure_output fig7_2(const context& ctx) {
  const std::vector<double> sigmas = ctx.quick ? std::vector<double>{4, 10, 20} : std::vector<double>{3, 5, 8, 11, 14, 17, 20};
  const std::size_t per = ctx.per_point(30, 3), n = 400;
  figure_output f;
  f.setting = "400 nodes uniformly at random in 800×600, one target, r_c from σ = nπr_c²/s; Algorithm 2 under synchronous rounds and "
              "under the asynchronous simulator (delays uniform in [0.5, 1.5]); " + std::to_string(per) + " networks per density. Second "
              "table part and plot: n from 100 up at σ = 10 (r_c = 50, the field grows with n), against n and the seed's O(n²) bound.";
  f.setting += " wsan's choice where the seed gives no value: the number of networks.";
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
      // Deployments here are not conditioned on connectivity: at low density the per-node count mixes in the
      // nodes no message reaches, so the count per reached node is kept apart (issue #22).
      const double reached = double(n) - x.num("unreached");
      r.set("unreached_share", x.num("unreached") / double(n)).set(drv + "_per_reached_node", reached > 0 ? x.num("messages") / reached : NAN);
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
                                                      {"levels correct (share)", "async_matches"}, {"unreached (share)", "unreached_share"},
                                                      {"rounds per reached node", "rounds_per_reached_node"}, {"async per reached node", "async_per_reached_node"}}).fields)
      row.set(x.first, x.second);
    row.set("max total / n²", row.num("async max total") / double(n * n));
    put_interval(row, "async per node", f.trials, at_point(p), "async_per_node", "fig7.2/" + std::to_string(p));
    worst = std::max(worst, row.num("max total / n²"));
    all_match = all_match && row.num("levels correct (share)") == 1;
    f.table.push_back(row);
  }
  plot::chart c{"Fig. 7.2: messages per node, Algorithm 2", "density σ", "messages sent per node", {}, {}, true};
  c.nonnegative = true;
  c.lines.push_back(line_of(f.table, "sigma", "rounds per node", "synchronous rounds"));
  c.lines.push_back(line_of(f.table, "sigma", "async per node", "asynchronous", "async sd"));
  c.lines.push_back(line_of(f.table, "sigma", "async per reached node", "asynchronous, per reached node", "", true));
  c.lines.push_back(line_of(f.table, "sigma", "unreached (share)", "unreached nodes (share)", "", true));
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
  f.finding += " The deployments are not conditioned on connectivity: at σ = " + fixed(sigmas.front(), 0) + ", " + fixed(100 * f.table.front().num("unreached (share)"), 0) +
               " % of the nodes are cut off from the target, so the per-node count there (" + fixed(f.table.front().num("async per node"), 2) +
               ") mixes in silent nodes; per reached node it is " + fixed(f.table.front().num("async per reached node"), 2) + ".";
  f.rule = "reproduced when every trial gives the centralized levels (Algorithm 1) and no trial sends more than 10 % of n² messages (the seed: \"far below n²\"); a deterministic bound, checked in every trial, so no interval.";
  f.verdict = worst < 0.1 && all_match ? "reproduced" : "not reproduced";
  f.reproduce = "wsan deploy --nodes 400 --width 800 --height 600 --rc 35 --seed 1 --out s.json && wsan levels --scenario s.json --driver async --seed 1";
  return f;
}

const figure_registration registered{20, {"fig7.2", "Fig. 7.2 — messages of the distributed level assignment", fig7_2}};

}  // namespace
}  // namespace wsan::cli::report
