// apps/report/fig7_7.cpp — Fig. 7.7 — leader election messages.
#include "report.hpp"

namespace wsan::cli::report {
namespace {

figure_output fig7_7(const context& ctx) {
  const std::vector<double> sigmas = ctx.quick ? std::vector<double>{6, 15} : std::vector<double>{6, 8, 10, 12, 15, 20};
  const std::size_t per = ctx.per_point(50, 3);
  figure_output f;
  f.setting = "100 nodes in 800×600, connected, every node in the event cluster (one cluster); Algorithm 6 under the asynchronous simulator "
              "(delays in [0.5, 1.5], T_p + T_t = 1.5, d = the true hop diameter); " + std::to_string(per) + " networks per density.";
  f.setting += " wsan's choices where the seed gives no value: 100 nodes, the number of networks.";
  f.seed_finding = "The average number of messages transmitted is relatively small and not related to the network density (Fig. 7.7).";
  f.trials = sweep(ctx, "fig7.7", sigmas.size(), per, [&](std::size_t p, std::uint64_t s) {
    deploy_args d;
    d.nodes = 100, d.rc = rc_for_density(sigmas[p], 100, 800, 600), d.connected = true, d.seed = s;
    const world w = deploy_world(d);
    elect_args e;
    e.all = true, e.seed = s;
    const record x = summary_of([&](std::ostream& o) { return run_elect(e, &w, o); });
    record r;
    r.set("sigma", sigmas[p]).set("messages_per_node", x.num("messages_per_node")).set("agreed", x.num("agreed"));
    return r;
  });
  double lo = 1e300, hi = 0;
  bool agreed = true;
  for (std::size_t p = 0; p < sigmas.size(); ++p) {
    record row;
    row.set("sigma", sigmas[p]);
    for (auto& x : aggregate(f.trials, at_point(p), {{"messages per node", "messages_per_node"}, {"sd", "messages_per_node", column::agg::sd},
                                                      {"unique leader (share)", "agreed"}}).fields)
      row.set(x.first, x.second);
    put_interval(row, "messages per node", f.trials, at_point(p), "messages_per_node", "fig7.7/" + std::to_string(p));
    lo = std::min(lo, row.num("messages per node")), hi = std::max(hi, row.num("messages per node"));
    agreed = agreed && row.num("unique leader (share)") == 1;
    f.table.push_back(row);
  }
  plot::chart c{"Fig. 7.7: leader election, messages per node (bars: 95 % interval)", "density σ", "messages per node", {}, {}, true};
  c.nonnegative = true;
  c.lines.push_back(line_of(f.table, "sigma", "messages per node", "Algorithm 6", "messages per node ±95%"));
  f.svgs.emplace_back("fig7_7.svg", plot::to_svg(c));
  f.finding = "Mean messages per node go from " + fixed(f.table.front().num("messages per node"), 2) + " at σ = " + fixed(sigmas.front(), 0) + " to " +
              fixed(f.table.back().num("messages per node"), 2) + " at σ = " + fixed(sigmas.back(), 0) + " (range " + fixed(lo, 2) + "–" + fixed(hi, 2) +
              "): small, as the seed says, but falling with density, because a denser cluster has a smaller hop diameter and a candidate is "
              "outbid after fewer relays; every cluster " +
              (agreed ? "elected exactly one leader known to all members." : "did NOT always elect a unique leader.");
  const paired_stats trend = unpaired_difference(values_of(f.trials, at_point(0), "messages_per_node"),
                                                 values_of(f.trials, at_point(sigmas.size() - 1), "messages_per_node"), "fig7.7/trend");
  f.finding += " Densest minus sparsest (unpaired): " + with_interval(trend, 2) + " messages per node.";
  f.rule = "every cluster must elect exactly one leader known to all members (in every trial); the seed's \"small and independent of density\" is read as: the largest mean messages per node over the densities is at most 1.25× the smallest (else \"partly reproduced\").";
  f.verdict = !agreed ? "not reproduced (a cluster without a unique leader)" : hi <= 1.25 * lo ? "reproduced" : "partly reproduced: small, but decreasing with density";
  f.reproduce = "wsan deploy --nodes 100 --rc 110 --connected --seed 1 --out s.json && wsan elect --scenario s.json --all";
  return f;
}

const figure_registration registered{70, {"fig7.7", "Fig. 7.7 — leader election messages", fig7_7}};

}  // namespace
}  // namespace wsan::cli::report
