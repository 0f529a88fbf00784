// wsan/core/world.hpp — ground truth: positions, radii (r_c, r_a, r_s), dead nodes, targets, UGV poses.
// Only drivers, physics and experiment code see a world; node programs never do (DESIGN.md): they get
// a node id, a radio, timers and sensors through wsan/core/program.hpp, and nothing here is reachable from it.
#pragma once

#include <cmath>      // std::sqrt
#include <optional>   // std::optional
#include <stdexcept>  // std::invalid_argument
#include <string>     // std::string
#include <vector>     // std::vector

#include "wsan/core/geometry.hpp"
#include "wsan/core/obstacles.hpp"
#include "wsan/core/topology.hpp"

namespace wsan {

/// A UGV's ground-truth pose. In a graph-only world it has no position, only the node it starts next to.
struct ugv_pose {
  std::string name;
  point position{0, 0};
  double heading = 0;             ///< radians, counter-clockwise from +x
  node_id start_node = no_node;   ///< graph-only worlds: the node the UGV can talk to at the start
};

/// The world of one scenario.
struct world {
  rectangle field{0, 0, 0, 0};
  double rc = 0;  ///< communication radius (Assumption 3)
  double ra = 0;  ///< actuation range, >= 2 rc (Assumption 4)
  double rs = 0;  ///< sensing radius (hole coverage; >= rc/√3 for Jung's condition, §4.3)
  std::vector<point> positions;   ///< empty in a graph-only world
  graph comm;                     ///< communication graph
  std::vector<char> dead;         ///< dead[v] != 0: node v performs no function (Ch. 7)
  std::vector<node_id> targets;   ///< level-0 nodes (hole boundary nodes), ascending
  std::vector<ugv_pose> ugvs;
  std::vector<convex_polygon> obstacles;  ///< convex, counter-clockwise; the UGV cannot enter them (Ch. 8)

  std::size_t num_nodes() const { return comm.num_nodes(); }
  bool has_positions() const { return !positions.empty() || comm.num_nodes() == 0; }
  bool is_dead(node_id v) const { return v < dead.size() && dead[v]; }

  /// Network density σ = n π r_c² / s of Ch. 7 (s = field area); 0 without a field.
  double density() const {
    const double s = field.area();
    return s > 0 ? double(num_nodes()) * 3.14159265358979323846 * rc * rc / s : 0.0;
  }

  /// Alive nodes within r_c of point p (the UGV's radio neighbourhood, Assumption 6), ascending.
  std::vector<node_id> nodes_within(const point& p, double r) const {
    std::vector<node_id> out;
    for (node_id v = 0; v < positions.size(); ++v)
      if (!is_dead(v) && distance_squared(p, positions[v]) <= r * r) out.push_back(v);
    return out;
  }

  /// The nodes UGV u can talk to at its start pose.
  std::vector<node_id> ugv_neighbourhood(std::size_t u) const {
    const auto& g = ugvs.at(u);
    if (!has_positions() || g.start_node != no_node) {
      std::vector<node_id> out;
      if (g.start_node != no_node && !is_dead(g.start_node)) out.push_back(g.start_node);
      return out;
    }
    return nodes_within(g.position, rc);
  }

  /// Builds the communication graph from positions and rc (expected O(n)).
  void rebuild_graph() { comm = unit_disk_graph(positions, rc); dead.resize(comm.num_nodes(), 0); }
};

/// A world from positions: unit-disk graph with radius rc; ra defaults to 2 rc, rs to rc/√3.
inline world make_world(std::vector<point> pts, rectangle field, double rc, std::optional<double> ra = {},
                        std::optional<double> rs = {}) {
  world w;
  w.field = field;
  w.rc = rc;
  w.ra = ra.value_or(2 * rc);
  w.rs = rs.value_or(rc / std::sqrt(3.0));
  w.positions = std::move(pts);
  w.rebuild_graph();
  return w;
}

}  // namespace wsan
