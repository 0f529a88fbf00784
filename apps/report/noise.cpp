// apps/report/noise.cpp — beyond Chapter 7: R₁ and the failure rate against ranging noise (the noise the
// hardware chapter measures), for the three-actuator field, one actuator, and the centralized controller.
#include "report.hpp"

namespace wsan::cli::report {
namespace {

figure_output noise(const context& ctx) {
  // Noise as a fraction of r_c; the listener ring's radius ρ is r_c/20, so 0.05 r_c is one ρ.
  const std::vector<double> levels = ctx.quick ? std::vector<double>{0, 0.01, 0.04} : std::vector<double>{0, 0.0025, 0.005, 0.01, 0.02, 0.04, 0.08};
  const std::size_t per = ctx.per_point(50, 3);
  const double sigma = 10;
  figure_output f;
  f.setting = "As Fig. 7.3 at σ = 10: 400 nodes in 800×600, connected, one target and one UGV; every potential a listener reads is the true "
              "one at a distance perturbed by Gaussian noise of standard deviation s (wsan navigate --noise), s from 0 to 0.08 r_c (ρ = r_c/20, so "
              "0.05 r_c is one ring radius); " + std::to_string(per) + " networks per level, the same networks at every level (paired). "
              "wsan's sweep: the seed's Chapter 7 assumes exact readings, its Chapter 6 testbed measures noisy ones.";
  f.seed_finding = "No claim: Chapter 7 simulates exact readings; Chapter 6 shows that the Cricket motes' ranging is noisy.";
  f.trials = sweep(ctx, "noise", levels.size(), per, [&](std::size_t p, std::uint64_t s) {
    const deploy_args d = navigation_deployment(sigma, s);
    const world w = deploy_world(d);
    record r;
    r.set("noise_over_rc", levels[p]);
    auto three = navigation("distributed");
    three.noise = levels[p] * d.rc, three.seed = s;
    auto one = three;
    one.actuators = 1;
    auto central = navigation("centralized");
    central.noise = three.noise, central.seed = s;
    for (const auto& [name, a] : std::vector<std::pair<std::string, navigate_args>>{{"three", three}, {"one", one}, {"centralized", central}}) {
      const record x = navigate_on(a, w);
      r.set("R1_" + name, x.num("R1")).set("failed_" + name, 1 - x.num("reached"));
    }
    return r;
  });
  for (std::size_t p = 0; p < levels.size(); ++p) {
    record row;
    row.set("noise / r_c", levels[p]);
    for (auto& x : aggregate(f.trials, at_point(p), {{"R1 three", "R1_three"}, {"R1 one", "R1_one"}, {"R1 centralized", "R1_centralized"},
                                                      {"F three", "failed_three"}, {"F one", "failed_one"}, {"F centralized", "failed_centralized"}}).fields)
      row.set(x.first, x.second);
    f.table.push_back(row);
  }
  // R₁ against the noiseless run on the same network: paired by network seed.
  std::string growth;
  for (std::size_t p = 1; p < levels.size(); ++p) {
    std::map<std::int64_t, std::pair<double, double>> by_seed;
    for (const auto& r : f.trials) {
      if (r.failed() || !r.has("point")) continue;
      const auto q = std::size_t(r.num("point"));
      if (q != 0 && q != p) continue;
      auto& e = by_seed.try_emplace(std::int64_t(r.num("seed")), NAN, NAN).first->second;
      (q == 0 ? e.first : e.second) = r.num("R1_three");
    }
    std::vector<double> d;
    for (const auto& [seed, e] : by_seed)
      if (std::isfinite(e.first) && std::isfinite(e.second)) d.push_back(e.second - e.first);
    const paired_stats ps = bootstrap_mean(d, "noise/" + std::to_string(p));
    put_paired(f.table[p], "R1 three − noiseless", ps);
    growth += (growth.empty() ? "" : "; ") + ("s = " + fixed(levels[p], 4) + " r_c: " + with_interval(ps));
  }
  std::vector<record> rows = f.table;
  plot::chart c{"Ranging noise: R₁ over arrived missions", "noise s / r_c", "R₁", {}, {{"straight line", 1.0}}, false};
  c.lines.push_back(line_of(rows, "noise / r_c", "R1 three", "three actuators (Alg. 5)"));
  c.lines.push_back(line_of(rows, "noise / r_c", "R1 one", "one actuator"));
  c.lines.push_back(line_of(rows, "noise / r_c", "R1 centralized", "centralized (Alg. 3)", "", true));
  f.svgs.emplace_back("noise_r1.svg", plot::to_svg(c));
  plot::chart cf{"Ranging noise: failure rate F", "noise s / r_c", "F", {}, {}, true};
  cf.nonnegative = true;
  cf.lines.push_back(line_of(rows, "noise / r_c", "F three", "three actuators (Alg. 5)"));
  cf.lines.push_back(line_of(rows, "noise / r_c", "F one", "one actuator"));
  cf.lines.push_back(line_of(rows, "noise / r_c", "F centralized", "centralized (Alg. 3)", "", true));
  f.svgs.emplace_back("noise_f.svg", plot::to_svg(cf));
  double first_fail = NAN;
  for (const auto& r : rows)
    if (!std::isfinite(first_fail) && r.num("F three") > 0.1) first_fail = r.num("noise / r_c");
  f.finding = "R₁ of the three-actuator field against the noiseless run on the same network (paired, mean [95 % bootstrap interval]): " + growth + ". " +
              (std::isfinite(first_fail) ? "More than 10 % of the missions fail from s = " + fixed(first_fail, 4) + " r_c on."
                                         : std::string("Fewer than 10 % of the missions fail at every level measured."));
  f.rule = "no seed claim to test: a new measurement.";
  f.verdict = "new measurement";
  {
    auto a = navigation("distributed");
    const deploy_args d = navigation_deployment(sigma, ctx.seed);
    a.noise = levels.back() * d.rc, a.seed = ctx.seed;
    f.reproduce = "trial 0 at s = " + fixed(levels.back(), 2) + " r_c: " + command_line(d) + " && " + command_line(a);
  }
  return f;
}

const figure_registration registered{65, {"noise", "Beyond Chapter 7 — R₁ and failures against ranging noise", noise}};

}  // namespace
}  // namespace wsan::cli::report
