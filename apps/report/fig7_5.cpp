// apps/report/fig7_5.cpp — Fig. 7.5 — one vs three actuators, and the one-beacon baselines.
#include "report.hpp"

namespace wsan::cli::report {
namespace {

figure_output fig7_5(const context& ctx) {
  const auto& sigmas = navigation_densities(ctx);
  const std::size_t per = ctx.per_point(100, 3);
  figure_output f;
  f.setting = "As Fig. 7.3; Algorithm 5 with three actuators and its one-actuator variant (only B), and the one-beacon baselines of the related "
              "work: node to node down the levels (O'Hara et al.) and with an early switch to a lower level as soon as one is heard (Li et al.).";
  f.setting += " wsan's choices where the seed gives no value: k = 8 listeners, the number of networks.";
  f.seed_finding = "Navigating with three actuators performs better than with one regarding the total travelled distance (Fig. 7.5); the "
                   "seed argues its field-based motion \"between nodes\" improves on Li et al.'s node-to-node motion (§4.1.2.3).";
  f.trials = sweep(ctx, "fig7.5", sigmas.size(), per, [&](std::size_t p, std::uint64_t s) {
    const world w = navigation_world(sigmas[p], s);
    record r;
    r.set("sigma", sigmas[p]);
    auto one = navigation("distributed");
    one.actuators = 1;
    for (const auto& [name, a] : std::vector<std::pair<std::string, navigate_args>>{
             {"three", navigation("distributed")}, {"one", one}, {"beacon", navigation("one-beacon")}, {"beacon_early", navigation("one-beacon-early")}}) {
      const record x = navigate_on(a, w);
      r.set("R1_" + name, x.num("R1")).set("reached_" + name, x.num("reached"));
      if (x.has("messages")) r.set("messages_" + name, x.num("messages"));
    }
    return r;
  });
  // Decision (issue #22): both comparisons are paired, over the missions that both variants complete on the
  // same network; arrival (the failure rate without failures) is reported separately, never mixed in.
  std::size_t above = 0, below = 0, beacon_shorter = 0;
  std::string diffs, beacon_diffs;
  for (std::size_t p = 0; p < sigmas.size(); ++p) {
    record row;
    row.set("sigma", sigmas[p]);
    for (auto& x : aggregate(f.trials, at_point(p), {{"R1 three", "R1_three"}, {"sd three", "R1_three", column::agg::sd}, {"reached three", "reached_three"},
                                                      {"R1 one", "R1_one"}, {"sd one", "R1_one", column::agg::sd}, {"reached one", "reached_one"},
                                                      {"R1 one-beacon", "R1_beacon"}, {"R1 one-beacon early", "R1_beacon_early"},
                                                      {"messages three", "messages_three"}, {"messages one", "messages_one"},
                                                      {"messages one-beacon early", "messages_beacon_early"}}).fields)
      row.set(x.first, x.second);
    put_interval(row, "R1 three", f.trials, at_point(p), "R1_three", "fig7.5/three/" + std::to_string(p));
    put_interval(row, "R1 one", f.trials, at_point(p), "R1_one", "fig7.5/one-alone/" + std::to_string(p));
    const paired_stats d = paired_difference(f.trials, at_point(p), "R1_three", "R1_one", "fig7.5/one/" + std::to_string(p));
    const paired_stats b = paired_difference(f.trials, at_point(p), "R1_three", "R1_beacon_early", "fig7.5/beacon/" + std::to_string(p));
    put_paired(row, "one − three", d);
    put_paired(row, "early beacon − three", b);
    above += d.n > 1 && d.lo > 0, below += d.n > 1 && d.hi < 0, beacon_shorter += b.n > 1 && b.hi < 0;
    diffs += (diffs.empty() ? "" : "; ") + ("σ = " + fixed(sigmas[p], 0) + ": " + with_interval(d) + " (n = " + std::to_string(d.n) + ")");
    beacon_diffs += (beacon_diffs.empty() ? "" : "; ") + ("σ = " + fixed(sigmas[p], 0) + ": " + with_interval(b));
    f.table.push_back(row);
  }
  plot::chart c{"Fig. 7.5: R₁, one vs three actuators, one-beacon baselines (bars: 95 % interval)", "density σ", "R₁", {}, {{"straight line", 1.0}}, false};
  c.lines.push_back(line_of(f.table, "sigma", "R1 three", "three actuators (Alg. 5)", "R1 three ±95%"));
  c.lines.push_back(line_of(f.table, "sigma", "R1 one", "one actuator (B only)", "R1 one ±95%"));
  c.lines.push_back(line_of(f.table, "sigma", "R1 one-beacon", "one-beacon (O'Hara)", "", true));
  c.lines.push_back(line_of(f.table, "sigma", "R1 one-beacon early", "one-beacon, early (Li)", "", true));
  f.svgs.emplace_back("fig7_5.svg", plot::to_svg(c));
  const std::size_t n = f.table.size();
  const stats reach_one = experiment::summarize(f.trials, "reached_one"), reach_three = experiment::summarize(f.trials, "reached_three");
  const stats msg_one = experiment::summarize(f.trials, "messages_one"), msg_three = experiment::summarize(f.trials, "messages_three"),
              msg_beacon = experiment::summarize(f.trials, "messages_beacon_early");
  f.finding = "Paired over the missions both complete, R₁(one) − R₁(three) (mean [95 % bootstrap interval]): " + diffs + ". Three actuators are "
              "shorter (interval above 0) at " + std::to_string(above) + " of " + std::to_string(n) + " densities and longer at " + std::to_string(below) +
              ". Without any failure, three actuators arrive in " + fixed(100 * reach_three.mean, 1) + " % of the missions and one in " +
              fixed(100 * reach_one.mean, 1) + " % (one actuator stops up to ρ/(2cos(π/k)) from B, whose lower neighbours can be almost r_c away). "
              "Cost (the seed's energy argument): " + fixed(msg_three.mean, 0) + " messages per mission with three actuators, " + fixed(msg_one.mean, 0) +
              " with one, " + fixed(msg_beacon.mean, 0) + " for the early-switch one-beacon walk. "
              "The early-switch one-beacon baseline against the field, paired: " + beacon_diffs + "; shorter (interval below 0) at " +
              std::to_string(beacon_shorter) + " of " + std::to_string(n) + " densities: the straight drive to the lowest node heard cuts the "
              "corners that the field's minima (inside each triangle ABC) add." +
              (beacon_shorter == n && msg_beacon.mean < msg_three.mean
                   ? std::string(" So the baseline the seed argues against is both shorter and cheaper in messages than the three-actuator field on these networks.")
                   : std::string());
  f.rule = "per density, the 95 % bootstrap interval of the paired difference R₁(one) − R₁(three) over missions both complete: reproduced when it "
           "lies above 0 at every density, partly reproduced when at some, differs when it lies below 0 somewhere, not reproduced otherwise. "
           "Arrival rates are reported, not part of the rule.";
  f.verdict = below ? "differs" : above == n ? "reproduced" : above ? "partly reproduced (three shorter at " + std::to_string(above) + " of " + std::to_string(n) + " densities)"
                                                                      : "not reproduced";
  if (beacon_shorter == n && msg_beacon.mean < msg_three.mean)
    f.headline = "The one-beacon walk the seed argues against (node to node with an early switch, Li et al.) is shorter than the three-actuator "
                 "field at every density, paired on the same networks, and sends fewer messages (" + fixed(msg_beacon.mean, 0) + " against " +
                 fixed(msg_three.mean, 0) + " per mission).";
  if (below && above)
    f.headline += std::string(f.headline.empty() ? "" : " ") + "Three actuators beat one only at low density (" + std::to_string(above) + " of " +
                  std::to_string(n) + " densities); at " + std::to_string(below) + " one actuator is shorter.";
  if (beacon_shorter) f.verdict += "; the early one-beacon baseline is shorter than the field at " + std::to_string(beacon_shorter) + " of " + std::to_string(n);
  {
    auto one = navigation("distributed");
    one.actuators = 1;
    f.reproduce = "trial 0 at σ = " + fixed(sigmas[0], 0) + ": " + command_line(navigation_deployment(sigmas[0], ctx.seed)) + " && " +
                  command_line(navigation("distributed")) + " && " + command_line(one) + " && " + command_line(navigation("one-beacon-early"));
  }
  return f;
}

const figure_registration registered{50, {"fig7.5", "Fig. 7.5 — one vs three actuators, and the one-beacon baselines", fig7_5}};

}  // namespace
}  // namespace wsan::cli::report
