// apps/report/fig7_3.cpp — Fig. 7.3 — R₁, centralized vs distributed control, and d / d_OMPL.
#include "report.hpp"

namespace wsan::cli::report {
namespace {

figure_output fig7_3(const context& ctx) {
  const auto& sigmas = navigation_densities(ctx);
  const std::size_t per = ctx.per_point(100, 3);
  figure_output f;
  f.setting = "400 nodes in 800×600, connected, one target and one UGV at random; listener ring k = 8, ρ = step = r_c/20; Algorithm 3 "
              "(centralized plan) and Algorithm 5 (distributed, asynchronous radio); " + std::to_string(per) +
              " networks per density. d_OMPL: OMPL's RRT* (path-length objective, 1500 iterations, shortcut) from the start to where the UGV stopped.";
  f.setting += " wsan's choices where the seed gives no value: k = 8 listeners, the number of networks.";
  f.seed_finding = "No significant difference between the centralized and the distributed control regarding R₁ (Fig. 7.3).";
  f.trials = sweep(ctx, "fig7.3", sigmas.size(), per, [&](std::size_t p, std::uint64_t s) {
    const world w = navigation_world(sigmas[p], s);
    record r;
    r.set("sigma", sigmas[p]);
    auto c = navigation("centralized");
    c.ompl_iterations = 1500;
    const record rc = navigate_on(c, w);
    const record rd = navigate_on(navigation("distributed"), w);
    r.set("R1_centralized", rc.num("R1")).set("R1_distributed", rd.num("R1")).set("R_ompl", rc.num("R_ompl"));
    r.set("ompl_over_straight", rc.num("ompl_over_optimal")).set("reached_centralized", rc.num("reached")).set("reached_distributed", rd.num("reached"));
    r.set("difference", rd.num("R1") - rc.num("R1"));
    // The ablation (issue #22): one cause at a time, on the same network. B's choice: Algorithm 3's chain of
    // base nodes (each B the last phase's C) instead of the lowest-level node that hears the UGV; the
    // timing: synchronous rounds instead of the asynchronous radio's delays and timeouts; both.
    auto chain = navigation("distributed");
    chain.base = "previous-c";
    auto rounds = navigation("distributed");
    rounds.driver = "rounds";
    auto both = chain;
    both.driver = "rounds";
    auto end = navigation("distributed");
    end.end = "minimum";
    auto chain_end = chain;
    chain_end.end = "minimum";
    const record x1 = navigate_on(chain, w), x2 = navigate_on(rounds, w), x3 = navigate_on(both, w), x4 = navigate_on(end, w), x5 = navigate_on(chain_end, w);
    r.set("R1_distributed_chain", x1.num("R1")).set("R1_distributed_rounds", x2.num("R1")).set("R1_distributed_chain_rounds", x3.num("R1"));
    r.set("R1_distributed_end", x4.num("R1")).set("R1_distributed_chain_end", x5.num("R1"));
    r.set("phases_centralized", rc.num("phases")).set("phases_distributed", rd.num("phases")).set("phases_distributed_chain", x1.num("phases"));
    return r;
  });
  // Decision (issue #22): the seed claims no significant difference, so the rule is an equivalence test.
  // Per density, the paired difference d = R₁(distributed) − R₁(centralized) over the networks where both
  // arrive, with its 95 % bootstrap interval; the margin δ = 0.05 (a detour of 5 % of the straight line).
  constexpr double margin = 0.05;
  double worst_ompl = 0;
  std::size_t equivalent = 0, different = 0, detectable = 0;
  std::string diffs;
  for (std::size_t p = 0; p < sigmas.size(); ++p) {
    record row;
    row.set("sigma", sigmas[p]);
    for (auto& x : aggregate(f.trials, at_point(p), {{"R1 centralized", "R1_centralized"}, {"sd c", "R1_centralized", column::agg::sd},
                                                      {"R1 distributed", "R1_distributed"}, {"sd d", "R1_distributed", column::agg::sd},
                                                      {"d / d_OMPL (centralized)", "R_ompl"}, {"max d_OMPL / straight", "ompl_over_straight", column::agg::max},
                                                      {"reached c", "reached_centralized"}, {"reached d", "reached_distributed"}}).fields)
      row.set(x.first, x.second);
    put_interval(row, "R1 centralized", f.trials, at_point(p), "R1_centralized", "fig7.3/c/" + std::to_string(p));
    put_interval(row, "R1 distributed", f.trials, at_point(p), "R1_distributed", "fig7.3/d/" + std::to_string(p));
    const paired_stats d = paired_difference(f.trials, at_point(p), "R1_centralized", "R1_distributed", "fig7.3/" + std::to_string(p));
    put_paired(row, "d − c", d);
    for (const auto& [name, key] : std::vector<std::pair<std::string, std::string>>{{"chain − c", "R1_distributed_chain"}, {"rounds − c", "R1_distributed_rounds"},
                                                                                   {"chain+rounds − c", "R1_distributed_chain_rounds"},
                                                                                   {"end − c", "R1_distributed_end"}, {"chain+end − c", "R1_distributed_chain_end"}})
      put_paired(row, name, paired_difference(f.trials, at_point(p), "R1_centralized", key, "fig7.3/" + name + "/" + std::to_string(p)));
    for (auto& x : aggregate(f.trials, at_point(p), {{"phases c", "phases_centralized"}, {"phases d", "phases_distributed"}, {"phases d chain", "phases_distributed_chain"}}).fields)
      row.set(x.first, x.second);
    equivalent += d.within(margin), different += d.beyond(margin), detectable += d.excludes_zero();
    diffs += (diffs.empty() ? "" : "; ") + ("σ = " + fixed(sigmas[p], 0) + ": " + with_interval(d));
    worst_ompl = std::max(worst_ompl, row.num("max d_OMPL / straight"));
    f.table.push_back(row);
  }
  plot::chart c{"Fig. 7.3: R₁ = d / d′ (bars: 95 % interval of the mean)", "density σ", "R₁", {}, {{"straight line", 1.0}}, false};
  // In the open field d_OMPL is the straight line, so d / d_OMPL lies on the centralized curve and hid it:
  // drawn only where it differs, else named in the centralized curve's legend.
  double ompl_gap = 0;
  for (const auto& r : f.table) ompl_gap = std::max(ompl_gap, std::abs(r.num("d / d_OMPL (centralized)") - r.num("R1 centralized")));
  const bool coincide = ompl_gap < 0.005;
  c.lines.push_back(line_of(f.table, "sigma", "R1 centralized", coincide ? "centralized (Alg. 3) = d / d_OMPL" : "centralized (Alg. 3)", "R1 centralized ±95%"));
  c.lines.push_back(line_of(f.table, "sigma", "R1 distributed", "distributed (Alg. 5)", "R1 distributed ±95%"));
  if (!coincide) c.lines.push_back(line_of(f.table, "sigma", "d / d_OMPL (centralized)", "d / d_OMPL", "", true));
  f.svgs.emplace_back("fig7_3.svg", plot::to_svg(c));
  const std::size_t n = f.table.size();
  f.finding = "Paired over the networks where both arrive, R₁(distributed) − R₁(centralized) (mean [95 % bootstrap interval]): " + diffs +
              ". The interval lies within ±" + fixed(margin, 2) + " at " + std::to_string(equivalent) + " of " + std::to_string(n) +
              " densities and excludes 0 at " + std::to_string(detectable) + "." + (detectable && equivalent == n ? " The gap is detectable but smaller than the margin." : "") +
              " In the open field OMPL's path is within " + fixed(100 * (worst_ompl - 1), 2) +
              " % of the straight line in every trial (stated tolerance 1 %), so d / d_OMPL ≈ R₁.";
  // The ablation, pooled over the densities: which change closes the gap? Each variant differs from
  // Algorithm 5 in one thing (or two), on the same networks; "closes" = its interval contains 0.
  {
    auto pooled = [&](const std::string& key) { return paired_difference(f.trials, [](const record&) { return true; }, "R1_centralized", key, "fig7.3/pooled/" + key); };
    const std::vector<std::pair<std::string, std::string>> variants{
        {"Algorithm 5 as built", "R1_distributed"},
        {"synchronous rounds (no delays, no timeouts)", "R1_distributed_rounds"},
        {"B = the last phase's C (Algorithm 3's chain)", "R1_distributed_chain"},
        {"ending at the last triplet's minimum (Algorithm 3's end)", "R1_distributed_end"},
        {"the chain and that end", "R1_distributed_chain_end"}};
    std::string text, closes;
    std::map<std::string, paired_stats> by;
    for (const auto& [name, key] : variants) {
      const paired_stats d = by[key] = pooled(key);
      text += (text.empty() ? "" : "; ") + name + ": " + with_interval(d);
      if (key != "R1_distributed" && d.n > 1 && d.lo <= 0 && d.hi >= 0) closes += (closes.empty() ? "" : ", ") + name;
    }
    const bool timing_irrelevant = std::abs(by["R1_distributed_rounds"].mean - by["R1_distributed"].mean) < 0.002;
    const bool both_exact = by["R1_distributed_chain_end"].n > 1 && by["R1_distributed_chain_end"].lo == 0 && by["R1_distributed_chain_end"].hi == 0;
    const stats ph_c = experiment::summarize(f.trials, "phases_centralized"), ph_d = experiment::summarize(f.trials, "phases_distributed");
    f.finding += " Ablation on the same networks, R₁(variant) − R₁(centralized) pooled over the densities: " + text + ". Phases per mission: centralized " +
                 fixed(ph_c.mean, 1) + ", distributed " + fixed(ph_d.mean, 1) + "." +
                 (closes.empty() ? std::string(" No variant closes the gap (every interval excludes 0).")
                                 : " The gap's interval contains 0 with: " + closes + ".") +
                 (timing_irrelevant ? " The radio's timing plays no part (its waits are proved to give a synchronous network's choices)." : "") +
                 (both_exact ? " With both changes the distributed control makes exactly Algorithm 3's choices and paths (a difference of 0 on every "
                               "network): the gap comes from two decisions of Algorithm 5, B as the lowest-level node that hears the UGV (it skips "
                               "levels sideways) and the last phase that draws the UGV onto the target."
                             : "");
    if (both_exact)
      f.headline = "The distributed control's longer paths are two decisions of Algorithm 5 (B as the lowest-level node that hears the UGV; a last "
                   "phase onto the target): with Algorithm 3's choices instead, the protocol gives Algorithm 3's paths exactly.";
  }
  f.rule = "reproduced when, at every density, the 95 % bootstrap interval of the paired difference R₁(distributed) − R₁(centralized) lies within "
           "±0.05 (equivalence); differs when at some density it lies wholly outside ±0.05; inconclusive otherwise. OMPL must stay within 1 % of "
           "the straight line.";
  f.verdict = worst_ompl > 1.01 ? "OMPL outside its tolerance"
            : equivalent == n ? (detectable ? "reproduced (equivalent within ±0.05; a small systematic gap at " + std::to_string(detectable) + " of " +
                                                  std::to_string(n) + " densities)"
                                            : "reproduced")
            : different ? "differs" : "inconclusive";
  {
    const deploy_args d = navigation_deployment(sigmas[0], ctx.seed);
    auto c3 = navigation("centralized");
    c3.ompl_iterations = 1500;
    f.reproduce = "trial 0 at σ = " + fixed(sigmas[0], 0) + ": " + command_line(d) + " && " + command_line(navigation("distributed")) + " && " + command_line(c3);
  }
  return f;
}

const figure_registration registered{30, {"fig7.3", "Fig. 7.3 — R₁, centralized vs distributed control, and d / d_OMPL", fig7_3}};

}  // namespace
}  // namespace wsan::cli::report
