// apps/report/faults.cpp — Fault campaign — loss, delay spread and crashes in level assignment, election and navigation.
#include "report.hpp"

namespace wsan::cli::report {
namespace {

figure_output faults(const context& ctx) {
  const std::size_t per = ctx.per_point(30, 3);
  figure_output f;
  f.setting = "Fault campaign: 400 nodes in 800×600 (σ = 10), connected; " + std::to_string(per) + " networks per point. Algorithm 2 "
              "under message loss, delay spread and node crashes during the run; Algorithm 6 (100 nodes, σ = 10) under loss; Algorithm 5 "
              "(distributed navigation, 3 repetitions per request) under loss. Each run is classified against the ground truth: exact, stale "
              "(a finite level that is wrong), missing (no level though reachable), or, for navigation, the failure reason.";
  f.seed_finding = "The seed assumes reliable links (Assumption 5) and studies only actuator failures after B is chosen (Fig. 7.6).";
  struct point_def {
    std::string group, label;
    double x;
    std::string delay = "uniform:0.5,1.5";
    double loss = 0;
    std::size_t crashes = 0;
  };
  std::vector<point_def> pts;
  for (double p : ctx.quick ? std::vector<double>{0, 0.1, 0.3} : std::vector<double>{0, 0.02, 0.05, 0.1, 0.2, 0.3}) pts.push_back({"levels: loss", "loss " + fixed(p, 2), p, "uniform:0.5,1.5", p});
  for (const auto& [d, x] : std::vector<std::pair<std::string, double>>{{"fixed:1", 0}, {"uniform:0.5,1.5", 1}, {"uniform:0.1,5", 2}, {"exponential:1", 3}})
    if (!ctx.quick || x == 0 || x == 3) pts.push_back({"levels: delay", "delay " + d, x, d});
  for (std::size_t c : ctx.quick ? std::vector<std::size_t>{0, 20} : std::vector<std::size_t>{0, 5, 20, 50}) pts.push_back({"levels: crashes", std::to_string(c) + " crashes in [0, 5]", double(c), "uniform:0.5,1.5", 0, c});
  for (double p : ctx.quick ? std::vector<double>{0, 0.2} : std::vector<double>{0, 0.05, 0.1, 0.2}) pts.push_back({"election: loss", "loss " + fixed(p, 2), p, "uniform:0.5,1.5", p});
  for (double p : ctx.quick ? std::vector<double>{0, 0.2} : std::vector<double>{0, 0.05, 0.1, 0.2, 0.3}) pts.push_back({"navigation: loss", "loss " + fixed(p, 2), p, "uniform:0.5,1.5", p});
  f.trials = sweep(ctx, "faults", pts.size(), per, [&](std::size_t p, std::uint64_t s) {
    const auto& q = pts[p];
    record r;
    r.set("group", q.group).set("x", q.x);
    if (q.group.rfind("levels", 0) == 0) {
      const world w = navigation_world(10, s);
      levels_args la;
      la.driver = "async", la.seed = s, la.loss = q.loss, la.delay = q.delay, la.crashes = q.crashes;
      const record x = summary_of([&](std::ostream& o) { return run_levels(la, &w, o); });
      r.set("ok", x.num("matches_survivors")).set("stale_nodes", x.num("stale")).set("missing_nodes", x.num("missing"));
      r.set("stale_run", x.num("stale") > 0).set("missing_run", x.num("missing") > 0).set("messages_per_node", x.num("messages_per_node"));
    } else if (q.group.rfind("election", 0) == 0) {
      deploy_args d;
      d.nodes = 100, d.rc = rc_for_density(10, 100, 800, 600), d.connected = true, d.seed = s;
      const world w = deploy_world(d);
      elect_args e;
      e.all = true, e.seed = s, e.loss = q.loss;
      const record x = summary_of([&](std::ostream& o) { return run_elect(e, &w, o); });
      r.set("ok", x.num("agreed")).set("messages_per_node", x.num("messages_per_node"));
    } else {
      const world w = navigation_world(10, s);
      auto a = navigation("distributed");
      a.loss = q.loss, a.seed = s;
      const record x = summary_of([&](std::ostream& o) { return run_navigate(a, &w, o); });
      r.set("ok", x.num("reached")).set("reason", x.text("reason")).set("messages_per_node", x.num("messages") / double(w.num_nodes()));
    }
    return r;
  });
  std::map<std::string, std::vector<record>> by_group;
  for (std::size_t p = 0; p < pts.size(); ++p) {
    const auto keep = at_point(p);
    record row;
    row.set("group", pts[p].group).set("x", pts[p].x).set("fault", pts[p].label);
    for (auto& x : aggregate(f.trials, keep, {{"correct / reached (share)", "ok"}, {"messages per node", "messages_per_node"}}).fields) row.set(x.first, x.second);
    if (pts[p].group.rfind("levels", 0) == 0)
      for (auto& x : aggregate(f.trials, keep, {{"runs with stale levels", "stale_run"}, {"stale nodes (mean)", "stale_nodes"},
                                                {"runs with missing levels", "missing_run"}}).fields)
        row.set(x.first, x.second);
    if (pts[p].group.rfind("navigation", 0) == 0) {
      std::map<std::string, std::size_t> reasons;
      for (const auto& t : f.trials)
        if (keep(t) && !t.failed() && t.num("ok") == 0) ++reasons[t.text("reason")];
      std::string why;
      for (const auto& [k, v] : reasons) why += (why.empty() ? "" : "; ") + k + " ×" + std::to_string(v);
      row.set("failure reasons", why.empty() ? std::string("none") : why);
    }
    f.table.push_back(row);
    by_group[pts[p].group].push_back(row);
  }
  plot::chart c{"Faults: share of runs that end correct (levels, election) or reach (navigation), against loss", "per-copy loss probability", "share", {}, {}, true};
  c.lines.push_back(line_of(by_group["levels: loss"], "x", "correct / reached (share)", "Algorithm 2: levels exact"));
  c.lines.push_back(line_of(by_group["levels: loss"], "x", "runs with stale levels", "Algorithm 2: runs with stale levels", "", true));
  c.lines.push_back(line_of(by_group["election: loss"], "x", "correct / reached (share)", "Algorithm 6: unique leader"));
  c.lines.push_back(line_of(by_group["navigation: loss"], "x", "correct / reached (share)", "Algorithm 5: reached"));
  f.svgs.emplace_back("faults.svg", plot::to_svg(c, 760, 420));
  const auto& lossy = by_group["levels: loss"].back();
  const auto& crash = by_group["levels: crashes"].back();
  const auto& delay = by_group["levels: delay"];
  double delay_ok = 1;
  for (const auto& r : delay) delay_ok = std::min(delay_ok, r.num("correct / reached (share)"));
  f.finding = "Delay spread never breaks Algorithm 2 (exact in " + fixed(100 * delay_ok, 0) + " % of runs for every delay model; only the "
              "messages grow). Loss does, and mostly silently: at " + lossy.text("fault") + ", " + fixed(100 * lossy.num("runs with stale levels"), 0) +
              " % of runs end with stale levels (" + fixed(lossy.num("stale nodes (mean)"), 1) + " nodes on average keep a level learnt over a longer "
              "path) — the protocol has no acknowledgement, so a lost copy is never repaired. Crashes during the run leave stale levels learnt through "
              "the crashed nodes (" + fixed(crash.num("stale nodes (mean)"), 1) + " nodes with " + crash.text("fault") + "). Election and navigation "
              "are shown against loss in the plot and table; navigation fails with a named reason, never silently (the failure reasons column).";
  f.rule = "no seed claim to test (the seed assumes reliable links and no crashes): a new measurement.";
  f.verdict = "new measurement (outside the seed's assumptions)";
  f.reproduce = "wsan levels --scenario s.json --driver async --loss 0.1 | --crashes 20; wsan elect --scenario s.json --all --loss 0.1; "
                "wsan navigate --scenario s.json --control distributed --loss 0.1";
  return f;
}

const figure_registration registered{120, {"faults", "Fault campaign — loss, delay spread and crashes in level assignment, election and navigation", faults}};

}  // namespace
}  // namespace wsan::cli::report
