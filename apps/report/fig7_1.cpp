// apps/report/fig7_1.cpp — Fig. 7.1 — a path of the distributed navigation.
#include "report.hpp"

namespace wsan::cli::report {
namespace {

figure_output fig7_1(const context& ctx) {
  figure_output f;
  deploy_args d;
  d.nodes = 60, d.width = 400, d.height = 300, d.rc = 70, d.connected = true, d.ugvs = 1, d.seed = ctx.seed;
  world w = deploy_world(d);
  {  // for the illustration, the UGV starts next to the node farthest (in hops) from the target
    const auto lv = centralized_levels(w.comm, w.targets, w.dead);
    node_id far = w.targets.front();
    for (node_id v = 0; v < w.num_nodes(); ++v)
      if (lv[v] != unreached && lv[v] > lv[far]) far = v;
    const point p = w.positions[far] + point(w.positions[far].x() < 200 ? 6 : -6, w.positions[far].y() < 150 ? 6 : -6);
    w.ugvs[0].position = p;
  }
  f.setting = "60 nodes in 400×300, r_c = 70, one UGV next to the node farthest from the target; Algorithm 5 (distributed); the drawing shows the levels (blue = 0), the triplets of "
              "each phase (dashed), the local minima (orange) and the path.";
  f.seed_finding = "The UGV moves through the space between nodes rather than from node to node (Fig. 7.1).";
  const fs::path trace = ctx.dir / "data" / "fig7_1_trace.csv", trip = ctx.dir / "data" / "fig7_1_triplets.csv";
  auto a = navigation("distributed");
  a.trace = trace.string(), a.triplets = trip.string();
  const record x = navigate_on(a, w);
  record row;
  for (const char* k : {"reached", "phases", "steps", "distance", "straight", "R1", "R2", "messages"}) row.set(k, x.num(k));
  f.table.push_back(row);
  render::layer_options lo;
  lo.title = "Fig. 7.1: a UGV path by Algorithm 5";
  lo.levels = centralized_levels(w.comm, w.targets, w.dead);
  std::vector<point> path;
  std::ifstream tin(trace);
  std::string line;
  std::getline(tin, line);
  while (std::getline(tin, line)) {
    double i = 0, px = 0, py = 0;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf", &i, &px, &py) == 3) path.emplace_back(px, py);
  }
  lo.trajectories.push_back(path);
  std::ifstream trin(trip);
  std::getline(trin, line);
  while (std::getline(trin, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) c.push_back(cell);
    if (c.size() < 9) continue;
    auto id = [](const std::string& s) { return s == "none" ? no_node : node_id(std::stoul(s)); };
    lo.triplets.push_back({id(c[1]), id(c[2]), id(c[3])});
    if (!c[7].empty()) lo.minima.emplace_back(std::stod(c[7]), std::stod(c[8]));
  }
  f.svgs.emplace_back("fig7_1.svg", render::to_svg(w, lo, 640));
  f.finding = "R₁ = " + fixed(x.num("R1")) + " over " + fixed(x.num("phases"), 0) + " phases; the path runs between the nodes.";
  f.rule = "an illustration, not a statistic: reproduced when the drawn mission reaches the target through actuator triplets, as in the seed's figure.";
  f.verdict = x.num("reached") == 1 ? "reproduced" : "not reproduced";
  f.reproduce = "wsan deploy --nodes 60 --width 400 --height 300 --rc 70 --connected --ugvs 1 --seed 1 --out s.json && "
                "wsan navigate --scenario s.json --control distributed --trace t.csv --triplets p.csv";
  return f;
}

const figure_registration registered{10, {"fig7.1", "Fig. 7.1 — a path of the distributed navigation", fig7_1, false}};

}  // namespace
}  // namespace wsan::cli::report
