// apps/report/fig7_4.cpp — Fig. 7.4 — R₂ vs number of listeners.
#include "report.hpp"

namespace wsan::cli::report {
namespace {

figure_output fig7_4(const context& ctx) {
  const std::vector<unsigned> ks = ctx.quick ? std::vector<unsigned>{3, 8, 16} : std::vector<unsigned>{3, 4, 5, 6, 8, 12, 16};
  const std::size_t per = ctx.per_point(100, 3);
  figure_output f;
  f.setting = "400 nodes in 800×600 (σ = 10), connected; Algorithm 5 (distributed) with k listeners on the ring, ρ = step = r_c/20; the same " +
              std::to_string(per) + " networks for every k. A second sweep (wsan's): k = 8 over the densities, the seed's claim that R₂ does not depend on them.";
  f.setting += " wsan's choices where the seed gives no value: σ = 10 for the k sweep, k = 8 for the density sweep, the number of networks.";
  f.seed_finding = "Better accuracy (smaller R₂ = d / d*) when the UGV compares more potentials, i.e. with more listeners (Fig. 7.4).";
  f.trials = sweep(ctx, "fig7.4", ks.size(), per, [&](std::size_t p, std::uint64_t s) {
    const world w = navigation_world(10, s);
    auto a = navigation("distributed");
    a.listeners = ks[p];
    const record x = navigate_on(a, w);
    record r;
    r.set("listeners", double(ks[p])).set("R2", x.num("R2")).set("R1", x.num("R1")).set("reached", x.num("reached"));
    return r;
  });
  for (std::size_t p = 0; p < ks.size(); ++p) {
    record row;
    row.set("listeners", double(ks[p]));
    for (auto& x : aggregate(f.trials, at_point(p), {{"R2", "R2"}, {"sd", "R2", column::agg::sd}, {"R1", "R1"}, {"reached", "reached"}}).fields)
      row.set(x.first, x.second);
    put_interval(row, "R2", f.trials, at_point(p), "R2", "fig7.4/" + std::to_string(p));
    f.table.push_back(row);
  }
  // The seed also says R₂ does not vary with density (issue #22): a second sweep, k = 8, over densities.
  const std::vector<double> sigmas = ctx.quick ? std::vector<double>{8, 16} : std::vector<double>{6, 10, 20};
  const auto by_density = sweep(ctx, "fig7.4/density", sigmas.size(), per, [&](std::size_t p, std::uint64_t s) {
    const record x = navigate_on(navigation("distributed"), navigation_world(sigmas[p], s));
    record r;
    r.set("sigma", sigmas[p]).set("R2", x.num("R2")).set("reached", x.num("reached"));
    return r;
  });
  std::vector<record> density_rows;
  for (std::size_t p = 0; p < sigmas.size(); ++p) {
    record row;
    row.set("sigma", sigmas[p]);
    for (auto& x : aggregate(by_density, at_point(p), {{"R2", "R2"}, {"sd", "R2", column::agg::sd}, {"reached", "reached"}}).fields) row.set(x.first, x.second);
    put_interval(row, "R2", by_density, at_point(p), "R2", "fig7.4/density/" + std::to_string(p));
    density_rows.push_back(row);
  }
  for (auto r : by_density) {  // one trials file: the density sweep's trials follow, their points numbered after the k sweep's
    if (r.has("point")) r.set("point", r.num("point") + double(ks.size()));  // (a shard's placeholders for other shards' trials have none)
    f.trials.push_back(r);
  }
  for (const auto& r : density_rows) {
    record row;
    row = r;
    row.set("listeners", 8.0);
    f.table.push_back(row);
  }
  const std::size_t nk = ks.size();
  std::vector<record> k_rows(f.table.begin(), f.table.begin() + long(nk));
  plot::chart c{"Fig. 7.4: R₂ = d / d* vs listeners (bars: 95 % interval)", "listeners k", "R₂", {}, {{"through the minima", 1.0}}, false};
  c.lines.push_back(line_of(k_rows, "listeners", "R2", "distributed (Alg. 5), σ = 10", "R2 ±95%"));
  f.svgs.emplace_back("fig7_4.svg", plot::to_svg(c));
  plot::chart cd{"Fig. 7.4 (density): R₂ vs density, k = 8", "density σ", "R₂", {}, {{"through the minima", 1.0}}, false};
  cd.lines.push_back(line_of(density_rows, "sigma", "R2", "distributed (Alg. 5), k = 8", "R2 ±95%"));
  f.svgs.emplace_back("fig7_4_density.svg", plot::to_svg(cd));
  // k: the same networks for every k, so R₂(k_max) − R₂(k_min) is paired; density: different networks, unpaired.
  const std::size_t last_k = nk - 1;
  std::vector<record> kk;
  for (const auto& r : f.trials)
    if (r.has("point") && (std::size_t(r.num("point")) == 0 || std::size_t(r.num("point")) == last_k)) kk.push_back(r);
  std::map<std::int64_t, std::pair<double, double>> by_seed;  // seed -> (R2 at k_min, R2 at k_max)
  for (const auto& r : kk) {
    auto& e = by_seed.try_emplace(std::int64_t(r.num("seed")), NAN, NAN).first->second;
    (std::size_t(r.num("point")) == 0 ? e.first : e.second) = r.num("R2");
  }
  std::vector<double> dk;
  for (const auto& [seed, e] : by_seed)
    if (std::isfinite(e.first) && std::isfinite(e.second)) dk.push_back(e.second - e.first);
  const paired_stats k_diff = bootstrap_mean(dk, "fig7.4/k");
  const paired_stats d_diff = unpaired_difference(values_of(by_density, at_point(0), "R2"), values_of(by_density, at_point(sigmas.size() - 1), "R2"), "fig7.4/density");
  constexpr double flat = 0.02;
  f.finding = "R₂ falls from " + fixed(k_rows.front().num("R2")) + " with k = " + std::to_string(ks.front()) + " to " + fixed(k_rows.back().num("R2")) + " with k = " +
              std::to_string(ks.back()) + "; paired on the same networks, R₂(k = " + std::to_string(ks.back()) + ") − R₂(k = " + std::to_string(ks.front()) +
              ") = " + with_interval(k_diff) + " (n = " + std::to_string(k_diff.n) + "). With k = 8, R₂ is " + fixed(density_rows.front().num("R2")) + " at σ = " +
              fixed(sigmas.front(), 0) + " and " + fixed(density_rows.back().num("R2")) + " at σ = " + fixed(sigmas.back(), 0) + ": the difference is " +
              with_interval(d_diff) + " (unpaired).";
  f.rule = "k: reproduced when the 95 % bootstrap interval of the paired R₂(k_max) − R₂(k_min) lies below 0; density: R₂ does not vary when the interval "
           "of R₂(densest) − R₂(sparsest) lies within ±0.02, varies when it lies wholly outside, inconclusive otherwise.";
  const bool k_ok = k_diff.n > 1 && k_diff.hi < 0;
  const std::string density = d_diff.within(flat) ? "R₂ does not vary with density" : d_diff.beyond(flat) ? "R₂ varies with density" : "density effect inconclusive";
  f.verdict = std::string(k_ok ? "reproduced (R₂ falls with k)" : "not reproduced (R₂ does not fall with k)") + "; " + density;
  {
    auto a = navigation("distributed");
    a.listeners = ks.back();
    f.reproduce = "trial 0 at k = " + std::to_string(ks.back()) + ": " + command_line(navigation_deployment(10, ctx.seed)) + " && " + command_line(a);
  }
  return f;
}

const figure_registration registered{40, {"fig7.4", "Fig. 7.4 — R₂ vs number of listeners", fig7_4}};

}  // namespace
}  // namespace wsan::cli::report
