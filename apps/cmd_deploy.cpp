// apps/cmd_deploy.cpp — wsan deploy: a seeded scenario (uniform, connected-uniform, grid, triangular lattice, grown; holes, obstacles, UGVs).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wsan/core/deployment.hpp"
#include "wsan/core/random.hpp"
#include "wsan/core/scenario.hpp"
#include "wsan/core/version.hpp"
#include "wsan/detail/memory_budget.hpp"
#include "wsan/levels/level_assignment.hpp"

#include "cli_common.hpp"

namespace wsan::cli {

// ----------------------------------------------------------------------------------------- deploy
world deploy_world(const deploy_args& a, std::size_t* attempts_out) {
  const layout l = parse_layout(a.layout);
  if (a.rc <= 0) throw usage_error("--rc must be > 0");
  for (auto [name, v] : {std::pair{"--width", a.width}, {"--height", a.height}, {"--rc", a.rc}, {"--ra", a.ra}, {"--rs", a.rs}, {"--spacing", a.spacing},
                         {"--hole-radius", a.hole_radius}, {"--obstacle-size", a.obstacle_size}})
    if (!(std::abs(v) <= max_coordinate))  // the scenario reader's limit: wsan never writes a file it would refuse
    {
      char got[32];
      std::snprintf(got, sizeof got, "%g", v);
      throw usage_error(std::string(name) + ": at most 1e12 (wsan's coordinate limit), got " + got);
    }
  if (a.ra != 0 && a.ra < 2 * a.rc) throw usage_error("--ra must be >= 2*rc (Assumption 4)");
  if (a.ra == 0 && 2 * a.rc > max_coordinate) throw usage_error("--rc: at most 5e11 without --ra (the default r_a = 2 r_c must stay within wsan's coordinate limit 1e12)");
  std::vector<convex_polygon> obstacles;
  if (a.obstacles > 0) {
    try {
      obstacles = deploy_obstacles(rectangle{0, 0, a.width, a.height}, a.obstacles, a.obstacle_size > 0 ? a.obstacle_size : 2 * a.rc, a.rc,
                                   rng::derive(a.seed, 4));
    } catch (const std::invalid_argument& e) {
      throw usage_error(std::string("--obstacles: ") + e.what());
    }
  }
  {  // refuse before allocating: about 400 bytes a node (positions, the graph, the JSON written)
    const bool lattice = l == layout::grid || l == layout::triangular;
    const double s = lattice && a.spacing > 0 ? a.spacing : 0;
    const double count = s > 0 ? (std::floor(a.width / s) + 1) * (std::floor(a.height / s) + 1) * (l == layout::triangular ? 1.16 : 1.0) : double(a.nodes);
    char what[96];
    if (s > 0) std::snprintf(what, sizeof what, "--spacing %g (%.4g nodes)", s, count);
    else std::snprintf(what, sizeof what, "--nodes %.4g", count);
    detail::require_memory<usage_error>(what, 400.0 * count);
    if (count > 4.0e9) throw usage_error((s > 0 ? "--spacing: " : "--nodes: ") + std::string("node ids are 32-bit, at most 4e9 nodes"));
  }
  std::vector<point> pts;
  std::size_t attempts = 1;
  double spacing = a.spacing;
  switch (l) {
    case layout::uniform:
      pts = a.connected ? deploy_uniform_connected(a.nodes, a.width, a.height, a.rc, rng::derive(a.seed, 0), 1000, &attempts, obstacles)
                        : deploy_uniform(a.nodes, a.width, a.height, rng::derive(a.seed, 0));
      break;
    case layout::grown:
      pts = deploy_connected(a.nodes, a.width, a.height, a.rc, rng::derive(a.seed, 0));
      break;
    case layout::grid:
      if (spacing <= 0) spacing = spacing_for(l, a.nodes, a.width, a.height);
      pts = deploy_grid(a.width, a.height, spacing);
      break;
    case layout::triangular:
      if (spacing <= 0) spacing = spacing_for(l, a.nodes, a.width, a.height);
      pts = deploy_triangular(a.width, a.height, spacing);
      break;
  }
  if (a.holes > 0) {  // carve holes: no node within hole_radius of each centre; centres far apart (Assumption 8)
    const double hr = a.hole_radius > 0 ? a.hole_radius : 1.5 * a.rc;
    rng r(rng::derive(a.seed, 3));
    std::vector<point> centres;
    for (std::size_t tries = 0; centres.size() < a.holes && tries < 100000; ++tries) {
      const point c = uniform_point(r, hr + a.rc, a.width - hr - a.rc, hr + a.rc, a.height - hr - a.rc);
      bool far = true;
      for (const auto& d : centres) far = far && distance(c, d) >= 2 * hr + 2 * a.rc;
      if (far) centres.push_back(c);
    }
    if (centres.size() < a.holes || !(a.width > 2 * (hr + a.rc) && a.height > 2 * (hr + a.rc)))
      throw usage_error("--holes " + std::to_string(a.holes) + " of radius " + std::to_string(hr) + " do not fit far apart in the field");
    carve_holes(pts, centres, hr);
    std::vector<std::uint32_t> comp;
    if (a.connected && connected_components(unit_disk_graph(pts, a.rc), comp) != 1)
      throw usage_error("--holes: carving disconnected the network; use a smaller --hole-radius or more nodes");
  }
  if (!obstacles.empty()) {  // the other layouts: clear them afterwards (the uniform --connected draw already has)
    clear_obstacles(pts, obstacles);
    std::vector<std::uint32_t> comp;
    if (a.connected && connected_components(unit_disk_graph(pts, a.rc), comp) != 1)
      throw usage_error("--obstacles: removing the nodes inside them disconnected the network; use a smaller --obstacle-size or more nodes");
  }
  if (a.targets > pts.size()) throw usage_error("--targets " + std::to_string(a.targets) + " exceeds the " + std::to_string(pts.size()) + " deployed nodes");
  world w = make_world(std::move(pts), rectangle{0, 0, a.width, a.height}, a.rc,
                       a.ra > 0 ? std::optional<double>(a.ra) : std::nullopt, a.rs > 0 ? std::optional<double>(a.rs) : std::nullopt);
  w.obstacles = std::move(obstacles);
  w.targets = choose_nodes(w.num_nodes(), a.targets, rng::derive(a.seed, 1));
  // UGVs: each next to a random node that is connected to a target (Assumption 7 by construction).
  if (a.ugvs > 0) {
    const auto lv = centralized_levels(w.comm, w.targets);
    std::vector<node_id> reachable;
    for (node_id v = 0; v < w.num_nodes(); ++v)
      if (lv[v] != unreached) reachable.push_back(v);
    if (reachable.empty()) throw usage_error("--ugvs: no node is connected to a target");
    rng r(rng::derive(a.seed, 2));
    for (std::size_t u = 0; u < a.ugvs; ++u) {
      const point& base = w.positions[reachable[r.below(reachable.size())]];
      point p = base;
      for (int tries = 0; tries < 64; ++tries) {
        const double ang = r.uniform(0, 6.283185307179586), rad = 0.5 * a.rc * std::sqrt(r.uniform01());
        point q = base + rad * point(std::cos(ang), std::sin(ang));
        if (w.field.contains(q) && !inside_any(w.obstacles, q)) { p = q; break; }
      }
      if (a.ugvs_together && u > 0) p = w.ugvs[0].position;
      w.ugvs.push_back({"u" + std::to_string(u + 1), p, 0, no_node});
    }
  }
  if (attempts_out) *attempts_out = attempts;
  return w;
}

int run_deploy(const deploy_args& a, std::ostream& out) {
  const layout l = parse_layout(a.layout);
  std::size_t attempts = 1;
  const world w = deploy_world(a, &attempts);
  const bool lattice = l == layout::grid || l == layout::triangular;
  const double spacing = lattice && a.spacing <= 0 ? spacing_for(l, a.nodes, a.width, a.height) : a.spacing;
  nlohmann::json meta{{"generator", "wsan deploy"}, {"layout", a.layout}, {"seed", a.seed},
                      {"meta", {{"wsan_version", WSAN_VERSION}, {"nodes_requested", a.nodes}, {"connected", a.connected},
                                {"attempts", attempts}, {"spacing", spacing}}}};
  save_scenario(a.out, w, meta);
  std::vector<std::uint32_t> comp;
  out << "nodes=" << w.num_nodes() << "\nedges=" << w.comm.num_edges() << "\nmean_degree=" << w.comm.mean_degree()
            << "\ndensity=" << w.density() << "\ncomponents=" << connected_components(w.comm, comp)
            << "\ntargets=" << w.targets.size() << "\nugvs=" << w.ugvs.size() << "\nobstacles=" << w.obstacles.size() << "\nlayout=" << a.layout << "\nattempts=" << attempts;
  if (lattice) out << "\nspacing=" << spacing;
  out << "\nseed=" << a.seed << "\nout=" << a.out << "\n";
  return 0;
}

void add_deploy_command(CLI::App& app, command_list& out) {
  auto da = std::make_shared<deploy_args>();
  auto* deploy = app.add_subcommand("deploy", "Write a seeded scenario: uniform, grid or triangular-lattice deployment");
  deploy->add_option("--nodes", da->nodes, "Number of nodes (grid/triangular: approximate, sets the spacing)")->capture_default_str()->check(positive);
  deploy->add_option("--width", da->width, "Field width")->capture_default_str()->check(positive);
  deploy->add_option("--height", da->height, "Field height")->capture_default_str()->check(positive);
  deploy->add_option("--rc", da->rc, "Communication radius r_c")->capture_default_str()->check(positive);
  deploy->add_option("--ra", da->ra, "Actuation range r_a (default 2 r_c; must be >= 2 r_c)")->check(nonnegative);
  deploy->add_option("--rs", da->rs, "Sensing radius r_s (default r_c/sqrt(3))")->check(nonnegative);
  deploy->add_option("--layout", da->layout, "uniform | grid | triangular | grown (each node within r_c of an earlier one)")->capture_default_str()->check(CLI::IsMember({"uniform", "grid", "triangular", "grown"}));
  deploy->add_option("--spacing", da->spacing, "Grid/lattice spacing (default: from --nodes)")->check(nonnegative);
  deploy->add_flag("--connected", da->connected, "Uniform layout: redraw (up to 1000 times) until the unit-disk graph is connected");
  deploy->add_option("--targets", da->targets, "Number of random target (level-0) nodes")->capture_default_str();
  deploy->add_option("--ugvs", da->ugvs, "Number of UGVs, each placed near a node connected to a target")->capture_default_str();
  deploy->add_option("--holes", da->holes, "Carve this many coverage holes (no node within --hole-radius of each centre)")->capture_default_str();
  deploy->add_option("--hole-radius", da->hole_radius, "Radius of each carved hole (default 1.5 r_c)")->check(nonnegative);
  deploy->add_option("--obstacles", da->obstacles, "Place this many random convex obstacles (Ch. 8; no node inside, the UGV cannot enter)")->capture_default_str();
  deploy->add_option("--obstacle-size", da->obstacle_size, "Largest half-extent of each obstacle (default 2 r_c)")->check(nonnegative);
  deploy->add_flag("--ugvs-together", da->ugvs_together, "Every UGV starts where the first one does (the setting of Fig. 7.8)");
  deploy->add_option("--seed", da->seed, "Random seed")->capture_default_str();
  deploy->add_option("--out", da->out, "Scenario file to write (JSON)")->required();
  out.push_back({deploy, [da] {
    return run_deploy(*da);
  }});
}

}  // namespace wsan::cli
