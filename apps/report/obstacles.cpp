// apps/report/obstacles.cpp — Beyond the seed — navigation among obstacles, against OMPL and the exact optimum.
#include "report.hpp"

namespace wsan::cli::report {
namespace {

figure_output obstacles(const context& ctx) {
  const std::size_t per = ctx.per_point(100, 3);
  figure_output f;
  f.setting = "Beyond the seed (its Ch. 8): 400 nodes in 800×600 (σ = 10), 3 random convex obstacles of half-extent 1.2 r_c (no node inside; radio passes "
              "through), connected; d_opt = the exact shortest path around the obstacles (visibility graph), d_OMPL = RRT* (1500 iterations); " +
              std::to_string(per) + " networks.";
  f.seed_finding = "Not evaluated in the seed (future work).";
  const std::vector<std::string> methods{"centralized", "distributed", "one-beacon", "one-beacon-early"};
  f.trials = sweep(ctx, "obstacles", 1, per, [&](std::size_t, std::uint64_t s) {
    const world w = navigation_world(10, s, 3);
    record r;
    for (const auto& m : methods) {
      auto a = navigation(m);
      if (m == "centralized") a.ompl_iterations = 1500;
      const record x = navigate_on(a, w);
      r.set(m + "_R_opt", x.num("R_opt")).set(m + "_collided", x.num("collisions") > 0).set(m + "_reached", x.num("reached"));
      if (m == "centralized") r.set("ompl_over_optimal", x.num("ompl_over_optimal"));
    }
    return r;
  });
  for (std::size_t i = 0; i < methods.size(); ++i) {
    record row;
    row.set("method", double(i)).set("name", methods[i]);
    for (auto& x : aggregate(f.trials, at_point(0), {{"d / d_opt", methods[i] + "_R_opt"}, {"sd", methods[i] + "_R_opt", column::agg::sd},
                                                      {"missions entering an obstacle (share)", methods[i] + "_collided"}, {"reached", methods[i] + "_reached"}}).fields)
      row.set(x.first, x.second);
    put_interval(row, "d / d_opt", f.trials, at_point(0), methods[i] + "_R_opt", "obstacles/" + methods[i]);
    f.table.push_back(row);
  }
  const stats og = experiment::summarize(f.trials, "ompl_over_optimal");
  plot::chart c{"Obstacles: d / d_opt and missions that enter an obstacle", "method", "value", {}, {}, true};
  c.nonnegative = true;
  c.x_categories = {"centralized", "distributed", "one-beacon", "early switch"};
  c.lines.push_back(line_of(f.table, "method", "d / d_opt", "d / d_opt", "d / d_opt ±95%"));
  c.lines.push_back(line_of(f.table, "method", "missions entering an obstacle (share)", "share entering an obstacle", "", true));
  for (auto& l : c.lines) l.points_only = true;  // methods are categories: no line joins them
  f.svgs.emplace_back("obstacles.svg", plot::to_svg(c));
  std::string shares;
  for (const auto& r : f.table)
    shares += (shares.empty() ? "" : ", ") + r.text("name") + " " + fixed(100 * r.num("missions entering an obstacle (share)"), 0) + " %";
  f.finding = "OMPL's RRT* path is on average " + fixed(100 * (og.mean - 1), 2) + " % (at most " + fixed(100 * (og.max - 1), 2) +
              " %) longer than the exact optimum. Missions whose path enters an obstacle: " + shares + ". No method knows the obstacles: "
              "the radio passes through them, so a field or a straight drive between nodes that hear each other can cut an obstacle's corner.";
  f.rule = "no seed claim to test: a new measurement.";
  f.verdict = "new measurement";
  f.reproduce = "wsan deploy --nodes 400 --rc 48.9 --connected --obstacles 3 --ugvs 1 --seed 1 --out s.json && wsan navigate --scenario s.json --ompl 1500";
  return f;
}

const figure_registration registered{110, {"obstacles", "Beyond the seed — navigation among obstacles, against OMPL and the exact optimum", obstacles}};

}  // namespace
}  // namespace wsan::cli::report
