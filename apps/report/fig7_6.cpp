// apps/report/fig7_6.cpp — Fig. 7.6 — failure rate under actuator failures.
#include "report.hpp"

namespace wsan::cli::report {
namespace {

figure_output fig7_6(const context& ctx) {
  const std::vector<double> dead = ctx.quick ? std::vector<double>{0, 0.2, 0.4} : std::vector<double>{0, 0.1, 0.2, 0.3, 0.4};
  const std::vector<double> sigmas = ctx.quick ? std::vector<double>{8, 20} : std::vector<double>{8, 14, 20};
  const std::size_t per = ctx.per_point(200, 4);
  figure_output f;
  f.setting = "As Fig. 7.3, Algorithm 5; each node chosen as an actuator fails with the given probability after being chosen (the seed's "
              "setting); F = failed missions / missions, " + std::to_string(per) + " networks per point. Beyond the seed: three actuators with "
              "backtracking (return to the previous spot and try another B).";
  f.setting += " wsan's choices where the seed gives no value: k = 8 listeners, the number of networks.";
  f.seed_finding = "Three-actuator navigation performs much better than one-actuator navigation under connection failures, and F gets smaller "
                   "as the density increases (Fig. 7.6).";
  const std::size_t points = dead.size() * sigmas.size();
  f.trials = sweep(ctx, "fig7.6", points, per, [&](std::size_t p, std::uint64_t s) {
    const double sg = sigmas[p / dead.size()], df = dead[p % dead.size()];
    const world w = navigation_world(sg, s);
    record r;
    r.set("sigma", sg).set("dead_fraction", df);
    auto three = navigation("distributed");
    three.dead_fraction = df, three.seed = s;
    auto one = three;
    one.actuators = 1;
    auto back = three;
    back.backtracking = true;
    for (const auto& [name, a] : std::vector<std::pair<std::string, navigate_args>>{{"three", three}, {"one", one}, {"backtracking", back}}) {
      const record x = navigate_on(a, w);
      r.set("failed_" + name, 1 - x.num("reached"));
      if (x.has("messages")) r.set("messages_" + name, x.num("messages"));
    }
    return r;
  });
  for (std::size_t p = 0; p < points; ++p) {
    record row;
    row.set("sigma", sigmas[p / dead.size()]).set("dead fraction", dead[p % dead.size()]);
    for (auto& x : aggregate(f.trials, at_point(p), {{"F three", "failed_three"}, {"F one", "failed_one"}, {"F three + backtracking", "failed_backtracking"},
                                                      {"messages three", "messages_three"}, {"messages one", "messages_one"},
                                                      {"messages three + backtracking", "messages_backtracking"}}).fields)
      row.set(x.first, x.second);
    f.table.push_back(row);
  }
  // Decision (issue #22): three against one is paired (the same networks and failure draws), per point, with
  // the 95 % bootstrap interval of F(one) − F(three); the density trend compares the sparsest and densest
  // networks (different networks: an unpaired bootstrap of F(densest) − F(sparsest)) at each failure fraction.
  std::size_t better = 0, worse = 0, compared = 0, trend_down = 0, trend_up = 0, trend_points = 0;
  std::string trend;
  for (std::size_t p = 0; p < points; ++p) {
    if (dead[p % dead.size()] == 0) continue;
    const paired_stats d = paired_difference(f.trials, at_point(p), "failed_three", "failed_one", "fig7.6/" + std::to_string(p));
    put_paired(f.table[p], "F one − three", d);
    ++compared, better += d.n > 1 && d.lo > 0, worse += d.n > 1 && d.hi < 0;
  }
  for (std::size_t di = 1; di < dead.size(); ++di) {
    const std::size_t sparse = di, dense = (sigmas.size() - 1) * dead.size() + di;
    const paired_stats t = unpaired_difference(values_of(f.trials, at_point(sparse), "failed_three"), values_of(f.trials, at_point(dense), "failed_three"),
                                               "fig7.6/trend/" + std::to_string(di));
    ++trend_points, trend_down += t.n > 1 && t.hi < 0, trend_up += t.n > 1 && t.lo > 0;
    trend += (trend.empty() ? "" : "; ") + ("failure " + fixed(dead[di], 1) + ": " + with_interval(t));
  }
  for (std::size_t si = 0; si < sigmas.size(); ++si) {
    std::vector<record> rows(f.table.begin() + long(si * dead.size()), f.table.begin() + long((si + 1) * dead.size()));
    plot::chart c{"Fig. 7.6: failure rate F, σ = " + fixed(sigmas[si], 0), "fraction of failing actuators", "F", {}, {}, true};
    c.nonnegative = true;
    c.lines.push_back(line_of(rows, "dead fraction", "F three", "three actuators"));
    c.lines.push_back(line_of(rows, "dead fraction", "F one", "one actuator"));
    c.lines.push_back(line_of(rows, "dead fraction", "F three + backtracking", "three + backtracking", "", true));
    f.svgs.emplace_back("fig7_6_sigma" + fixed(sigmas[si], 0) + ".svg", plot::to_svg(c));
  }
  f.finding = "Paired on the same networks and failures, F(one) − F(three) has a 95 % bootstrap interval above 0 at " + std::to_string(better) + " of " +
              std::to_string(compared) + " (density, failure) points with failures, below 0 at " + std::to_string(worse) + ". Densest minus "
              "sparsest F(three) (σ = " + fixed(sigmas.back(), 0) + " − σ = " + fixed(sigmas.front(), 0) + ", unpaired): " + trend + ". Cost (messages per "
              "mission, all points): three actuators " + fixed(experiment::summarize(f.trials, "messages_three").mean, 0) + ", one " +
              fixed(experiment::summarize(f.trials, "messages_one").mean, 0) + ", three with backtracking " +
              fixed(experiment::summarize(f.trials, "messages_backtracking").mean, 0) + ".";
  f.rule = "three better than one: the interval of the paired F(one) − F(three) lies above 0 at every point with failures (reproduced), at some "
           "(partly), or below 0 somewhere (differs); F falling with density: the interval of F(densest) − F(sparsest) lies below 0 at every "
           "failure fraction (else \"density trend not shown\").";
  const std::string trend_verdict = trend_up ? "; F grows with density at " + std::to_string(trend_up) + " of " + std::to_string(trend_points) + " failure fractions"
                                    : trend_down == trend_points ? "" : "; density trend shown at " + std::to_string(trend_down) + " of " + std::to_string(trend_points) + " failure fractions";
  f.verdict = (worse ? "differs" : better == compared ? "reproduced" : better ? "partly reproduced (three better at " + std::to_string(better) + " of " + std::to_string(compared) + " points)"
                                                                               : "not reproduced") + trend_verdict;
  {
    auto three = navigation("distributed");
    three.dead_fraction = dead.back(), three.seed = ctx.seed;
    auto one = three;
    one.actuators = 1;
    f.reproduce = "trial 0 at σ = " + fixed(sigmas[0], 0) + ", failure " + fixed(dead.back(), 1) + ": " + command_line(navigation_deployment(sigmas[0], ctx.seed)) +
                  " && " + command_line(three) + " && " + command_line(one);
  }
  return f;
}

const figure_registration registered{60, {"fig7.6", "Fig. 7.6 — failure rate under actuator failures", fig7_6}};

}  // namespace
}  // namespace wsan::cli::report
