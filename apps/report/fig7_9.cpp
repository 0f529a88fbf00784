// apps/report/fig7_9.cpp — Fig. 7.9 — WSAN-aided nearest neighbour touring.
#include "report.hpp"

namespace wsan::cli::report {
namespace {

figure_output fig7_9(const context& ctx) {
  const std::vector<std::size_t> ks = ctx.quick ? std::vector<std::size_t>{3, 8} : std::vector<std::size_t>{3, 5, 8, 10, 12};
  const std::size_t per = ctx.per_point(100, 3);
  figure_output f;
  f.setting = "200 nodes in 800×600, r_c = 80, connected, one UGV, K destinations; Algorithm 9 (WSAN-aided nearest neighbour, hop maps only) "
              "against the plain nearest-neighbour tour and the exact optimum of Eq. 4.1 (P = 0.35, Q = 0.65); " + std::to_string(per) + " networks per K.";
  f.setting += " wsan's choices where the seed gives no value: 200 nodes, r_c = 80, the number of networks.";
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
    r.set("turning_wsan", x["wsan-nn"].num("turning")).set("turning_nn", x["nn"].num("turning"));
    r.set("distance_wsan", x["wsan-nn"].num("distance")).set("distance_nn", x["nn"].num("distance"));
    const bool same = std::abs(x["wsan-nn"].num("distance") - x["nn"].num("distance")) <= 1e-9 * (1 + x["nn"].num("distance")) &&
                      std::abs(x["wsan-nn"].num("turning") - x["nn"].num("turning")) <= 1e-9 * (1 + x["nn"].num("turning"));
    r.set("identical", same ? 1.0 : 0.0);
    return r;
  });
  // Decision (issue #22): on most networks both methods drive the same tour, where ratio₁ is a tie; the
  // comparison is reported over the tours that differ, paired, with 95 % bootstrap intervals.
  auto differs_at = [&](std::size_t p) { return [p](const record& r) { return r.has("point") && std::size_t(r.num("point")) == p && r.num("identical") == 0; }; };
  auto differs = [](const record& r) { return r.num("identical") == 0; };
  for (std::size_t p = 0; p < ks.size(); ++p) {
    record row;
    row.set("destinations", double(ks[p]));
    for (auto& x : aggregate(f.trials, at_point(p), {{"identical tours", "identical"}, {"ratio1 distance", "distance_no_worse"}, {"ratio1 turning", "turning_no_worse"},
                                                      {"ratio2", "cost_ratio"}, {"J / J_exact", "exact_gap"}}).fields)
      row.set(x.first, x.second);
    put_paired(row, "turning A9 − NN (differing)", paired_difference(f.trials, differs_at(p), "turning_nn", "turning_wsan", "fig7.9/turn/" + std::to_string(p)));
    put_paired(row, "distance A9 − NN (differing)", paired_difference(f.trials, differs_at(p), "distance_nn", "distance_wsan", "fig7.9/dist/" + std::to_string(p)));
    f.table.push_back(row);
  }
  plot::chart c{"Fig. 7.9: Algorithm 9 against nearest neighbour", "destinations K", "share / ratio", {}, {{"equal", 1.0}}, true};
  c.lines.push_back(line_of(f.table, "destinations", "ratio1 distance", "ratio₁ (distance)"));
  c.lines.push_back(line_of(f.table, "destinations", "ratio1 turning", "ratio₁ (turning)"));
  c.lines.push_back(line_of(f.table, "destinations", "ratio2", "ratio₂ = J / J_NN"));
  c.lines.push_back(line_of(f.table, "destinations", "J / J_exact", "J / J_exact", "", true));
  c.lines.push_back(line_of(f.table, "destinations", "identical tours", "identical tours (share)", "", true));
  f.svgs.emplace_back("fig7_9.svg", plot::to_svg(c));
  const paired_stats turn = paired_difference(f.trials, differs, "turning_nn", "turning_wsan", "fig7.9/turn");
  const paired_stats dist = paired_difference(f.trials, differs, "distance_nn", "distance_wsan", "fig7.9/dist");
  std::vector<double> r2v = values_of(f.trials, differs, "cost_ratio");
  const paired_stats r2 = bootstrap_mean(r2v, "fig7.9/ratio2");
  const stats same = experiment::summarize(f.trials, "identical");
  f.finding = "Both methods drive the identical tour on " + fixed(100 * same.mean, 0) + " % of the networks (from " + fixed(100 * f.table.front().num("identical tours"), 0) +
              " % at K = " + std::to_string(ks.front()) + " to " + fixed(100 * f.table.back().num("identical tours"), 0) + " % at K = " + std::to_string(ks.back()) +
              "), where ratio₁ is a tie. Over the " + std::to_string(turn.n) + " tours that differ, paired (Algorithm 9 − nearest neighbour, mean [95 % "
              "bootstrap interval]): turning " + with_interval(turn, 1) + " degrees, distance " + with_interval(dist, 1) + "; ratio₂ = J / J_NN " +
              fixed(r2.mean) + " [" + fixed(r2.lo) + ", " + fixed(r2.hi) + "].";
  f.rule = "over the tours that differ, pooled over K: reproduced when the 95 % interval of the paired turning difference (Algorithm 9 − NN) lies below "
           "0 and ratio₂'s interval lies within [0.95, 1.05] (\"not much advancement\"); partly reproduced when only one holds; not reproduced otherwise.";
  const bool turning_better = turn.n > 1 && turn.hi < 0, ratio2_flat = r2.n > 1 && r2.lo >= 0.95 && r2.hi <= 1.05;
  f.verdict = turning_better && ratio2_flat ? "reproduced (better in turning; ratio₂ ≈ 1)" : turning_better ? "partly reproduced (better in turning; ratio₂ not within 5 % of 1)"
            : ratio2_flat ? "partly reproduced (ratio₂ ≈ 1, turning not better)" : "not reproduced";
  {
    deploy_args d;
    d.nodes = 200, d.rc = 80, d.connected = true, d.targets = ks.front(), d.ugvs = 1, d.seed = ctx.seed;
    f.reproduce = "trial 0 at K = " + std::to_string(ks.front()) + ": " + command_line(d) + " && wsan tour --scenario s.json --method wsan-nn && "
                  "wsan tour --scenario s.json --method nn && wsan tour --scenario s.json --method exact";
  }
  return f;
}

const figure_registration registered{90, {"fig7.9", "Fig. 7.9 — WSAN-aided nearest neighbour touring", fig7_9}};

}  // namespace
}  // namespace wsan::cli::report
