// wsan/core/scenario.hpp — scenario files (JSON) to and from a world, with validation that names the field.
//
// Accepted form (extra fields allowed, see below):
//   {"width":800,"height":600,"rc":35,"ra":70,"rs":21,
//    "nodes":[{"id":0,"x":1.5,"y":2}, ...], "targets":[0], "ugvs":[{"id":"u1","x":10,"y":10}]}
// Graph-only form: "edges":[[0,1],[1,2],...] with "nodes":[{"id":0},...] or "nodes":N, and UGVs given
// as {"id":"u1","node":3} (the node the UGV starts next to). Optional: "dead":[ids], "ugvs[].heading",
// "obstacles":[[[x,y],[x,y],[x,y],...], ...] (convex polygons, wsan/core/obstacles.hpp; no node or UGV inside).
//
// Decisions: node ids must be exactly 0..n-1 (in any order), because the id is also the node's ordinal
// for leader election and the index everywhere else; ra defaults to 2·rc and rs to rc/√3 (the smallest
// values the seed allows, Assumption 4 and §4.3). Unknown keys are reported as warnings naming the key
// (so a typo such as "tragets" is visible) and become errors with `strict`; documentation-style keys
// ("name", "description", "seed", "layout", "meta", "generator") are always accepted.
#pragma once

#include <algorithm>  // std::sort, std::lower_bound, std::minmax
#include <cmath>      // std::isfinite, std::sqrt
#include <set>        // std::set
#include <sstream>    // std::ostringstream
#include <stdexcept>  // std::runtime_error
#include <string>     // std::string
#include <vector>     // std::vector

#include <nlohmann/json.hpp>

#include "wsan/detail/atomic_file.hpp"
#include "wsan/core/topology.hpp"
#include "wsan/core/world.hpp"
#include "wsan/detail/input_file.hpp"
#include "wsan/detail/memory_budget.hpp"
#include "wsan/detail/strict_json.hpp"

namespace wsan {

/// The largest magnitude of a coordinate or a radius in a scenario. Products of two differences (cross
/// products, squared distances) then stay below 1e25, far from overflow; vertices near 1e155 used to make
/// `cross` infinite, so an obstacle containing every node passed validation (issue #20, item 13).
inline constexpr double max_coordinate = 1e12;

/// A scenario that cannot be used; what() names the file, the field and the problem.
struct scenario_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Options for loading a scenario.
struct scenario_options {
  bool strict = false;                 ///< unknown keys are errors instead of warnings
  bool require_targets = false;        ///< at least one target node
};

/// A loaded scenario: the world plus what the loader noticed but accepted.
struct scenario {
  world w;
  std::vector<std::string> warnings;
  nlohmann::json extra;  ///< the known-but-unused documentation keys, kept for round trips
};

namespace detail {

using json = nlohmann::json;

inline const std::set<std::string>& scenario_top_keys() {
  static const std::set<std::string> k{"width", "height", "rc", "ra", "rs", "nodes", "edges", "targets", "ugvs", "dead",
                                       "obstacles", "name", "description", "seed", "layout", "meta", "generator"};
  return k;
}

class scenario_reader {
public:
  scenario_reader(std::string origin, const scenario_options& opt) : origin_(std::move(origin)), opt_(opt) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw scenario_error(origin_ + ": " + (field.empty() ? "" : field + ": ") + what);
  }

  void unknown(const std::string& field, const std::set<std::string>& known) {
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    const std::string msg = "unknown key \"" + field + "\" (known: " + list + ")";
    if (opt_.strict) fail("", msg);
    warnings.push_back(origin_ + ": " + msg + "; ignored");
  }

  double number(const json& j, const std::string& field, bool positive) const {
    if (!j.is_number()) fail(field, "expected a number, got " + std::string(j.type_name()));
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(field, "must be finite");
    if (std::abs(v) > max_coordinate) fail(field, "magnitude at most 1e12 (wsan's coordinate limit), got " + detail::json_excerpt(j));
    if (positive && !(v > 0)) fail(field, "must be > 0, got " + detail::json_excerpt(j));
    return v;
  }

  node_id id(const json& j, const std::string& field, std::size_t n) const {
    if (!j.is_number_integer()) fail(field, "expected an integer node id, got " + detail::json_excerpt(j));
    // unsigned ids are read as unsigned: 2^63 and above were printed as negative numbers (issue #20)
    const bool negative = !j.is_number_unsigned() && j.get<std::int64_t>() < 0;
    if (negative || j.get<std::uint64_t>() >= n)
      fail(field, "node id " + (negative ? std::to_string(j.get<std::int64_t>()) : std::to_string(j.get<std::uint64_t>())) + " out of range (ids are 0.." +
                      std::to_string(n == 0 ? 0 : n - 1) + ")");
    const std::uint64_t v = j.get<std::uint64_t>();
    return static_cast<node_id>(v);
  }

  std::vector<node_id> id_list(const json& root, const char* key, std::size_t n) const {
    std::vector<node_id> out;
    if (!root.contains(key)) return out;
    const json& a = root[key];
    if (!a.is_array()) fail(key, "expected an array of node ids");
    std::set<node_id> seen;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string f = std::string(key) + "[" + std::to_string(i) + "]";
      node_id v = id(a[i], f, n);
      if (!seen.insert(v).second) fail(f, "duplicate node id " + std::to_string(v));
      out.push_back(v);
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  scenario read(const json& root) {
    if (!root.is_object()) fail("", "the top level must be a JSON object");
    scenario sc;
    for (const auto& [k, v] : root.items()) {
      if (!scenario_top_keys().count(k)) unknown(k, scenario_top_keys());
      else if (k == "name" || k == "description" || k == "seed" || k == "layout" || k == "meta" || k == "generator") sc.extra[k] = v;
    }
    if (!root.contains("nodes")) fail("nodes", "missing (required)");
    world& w = sc.w;
    const bool graph_only = root.contains("edges");
    const json& nodes = root["nodes"];
    std::size_t n = 0;
    if (nodes.is_number_integer() && graph_only) {
      if (nodes.get<std::int64_t>() < 0) fail("nodes", "node count must be >= 0");
      n = nodes.get<std::size_t>();
    } else if (nodes.is_array()) {
      n = nodes.size();
    } else {
      fail("nodes", graph_only ? "expected an array of nodes or a node count" : "expected an array of nodes");
    }
    if (n > 0xFFFFFFF0u) fail("nodes", "too many nodes (ids are 32-bit)");
    // a count costs nothing to write but ~64 bytes a node to hold (a 40-byte file asked for 26 GB; issue #20)
    detail::require_memory<scenario_error>(origin_ + ": nodes: " + std::to_string(n) + " nodes", 64.0 * double(n));
    std::vector<char> seen(n, 0);
    if (!graph_only) {
      for (const char* k : {"width", "height", "rc"})
        if (!root.contains(k)) fail(k, "missing (required when nodes have positions)");
      w.field = rectangle{0, 0, number(root["width"], "width", true), number(root["height"], "height", true)};
      w.rc = number(root["rc"], "rc", true);
      w.positions.resize(n);
    } else {
      if (root.contains("width") != root.contains("height"))  // (found by fuzzing: a const operator[] on the missing one)
        fail(root.contains("width") ? "height" : "width", "missing (width and height go together)");
      if (root.contains("width")) w.field = rectangle{0, 0, number(root["width"], "width", true), number(root["height"], "height", true)};
      if (root.contains("rc")) w.rc = number(root["rc"], "rc", true);
    }
    w.ra = root.contains("ra") ? number(root["ra"], "ra", true) : 2 * w.rc;
    w.rs = root.contains("rs") ? number(root["rs"], "rs", true) : w.rc / std::sqrt(3.0);
    if (w.ra < 2 * w.rc)
      fail("ra", "ra=" + json(w.ra).dump() + " < 2*rc=" + json(2 * w.rc).dump() + " violates Assumption 4 (r_a >= 2 r_c)");
    if (nodes.is_array()) {
      static const std::set<std::string> node_keys{"id", "x", "y", "label"};
      for (std::size_t i = 0; i < n; ++i) {
        const std::string f = "nodes[" + std::to_string(i) + "]";
        const json& nd = nodes[i];
        if (!nd.is_object()) fail(f, "expected an object {\"id\":..,\"x\":..,\"y\":..}");
        for (const auto& [k, v] : nd.items())
          if (!node_keys.count(k)) unknown(f + "." + k, node_keys);
        if (!nd.contains("id")) fail(f + ".id", "missing");
        const node_id v = id(nd["id"], f + ".id", n);
        if (seen[v]) fail(f + ".id", "duplicate node id " + std::to_string(v));
        seen[v] = 1;
        if (graph_only) {
          if (nd.contains("x") || nd.contains("y")) fail(f, "positions are not allowed together with \"edges\" (graph-only scenario)");
          continue;
        }
        if (!nd.contains("x")) fail(f + ".x", "missing");
        if (!nd.contains("y")) fail(f + ".y", "missing");
        point p(number(nd["x"], f + ".x", false), number(nd["y"], f + ".y", false));
        if (!w.field.contains(p))
          fail(f, "position (" + json(p.x()).dump() + "," + json(p.y()).dump() + ") lies outside the field [0,width]x[0,height]");
        w.positions[v] = p;
      }
    }
    if (graph_only) {
      const json& e = root["edges"];
      if (!e.is_array()) fail("edges", "expected an array of [u,v] pairs");
      std::vector<std::pair<node_id, node_id>> edges;
      edges.reserve(e.size());
      for (std::size_t i = 0; i < e.size(); ++i) {
        const std::string f = "edges[" + std::to_string(i) + "]";
        if (!e[i].is_array() || e[i].size() != 2) fail(f, "expected a pair [u,v]");
        node_id u = id(e[i][0], f + "[0]", n), v = id(e[i][1], f + "[1]", n);
        if (u == v) fail(f, "self-loop on node " + std::to_string(u));
        edges.emplace_back(u, v);
      }
      w.comm = graph::from_edges(n, edges);
      w.dead.assign(n, 0);
    } else {
      w.rebuild_graph();
    }
    w.targets = id_list(root, "targets", n);
    for (node_id v : id_list(root, "dead", n)) w.dead[v] = 1;
    if (opt_.require_targets && w.targets.empty()) fail("targets", "at least one target node is required");
    read_obstacles(root, w, graph_only);
    read_ugvs(root, w, graph_only);
    for (std::size_t u = 0; u < w.ugvs.size(); ++u)
      for (std::size_t i = 0; i < w.obstacles.size(); ++i)
        if (!graph_only && strictly_inside(w.obstacles[i], w.ugvs[u].position))
          fail("ugvs[" + std::to_string(u) + "]", "the UGV starts inside obstacles[" + std::to_string(i) + "]");
    check_reachability(w);
    sc.warnings = warnings;
    return sc;
  }

  void read_obstacles(const json& root, world& w, bool graph_only) {
    if (!root.contains("obstacles")) return;
    const json& a = root["obstacles"];
    if (!a.is_array()) fail("obstacles", "expected an array of polygons (each an array of [x, y] vertices)");
    if (graph_only && !a.empty()) fail("obstacles", "obstacles need node positions (not allowed in a graph-only scenario)");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string f = "obstacles[" + std::to_string(i) + "]";
      if (!a[i].is_array()) fail(f, "expected an array of [x, y] vertices");
      convex_polygon poly;
      for (std::size_t k = 0; k < a[i].size(); ++k) {
        const std::string fk = f + "[" + std::to_string(k) + "]";
        const json& p = a[i][k];
        if (!p.is_array() || p.size() != 2) fail(fk, "expected a vertex [x, y]");
        poly.emplace_back(number(p[0], fk + "[0]", false), number(p[1], fk + "[1]", false));
      }
      try {
        poly = make_convex_obstacle(std::move(poly));
      } catch (const std::invalid_argument& e) {
        fail(f, e.what());
      }
      w.obstacles.push_back(std::move(poly));
    }
    // Nodes inside and overlapping pairs, by bounding boxes sorted on x (the pairwise test took 6 s for
    // 20 000 obstacles; issue #20, item 13): only boxes that meet are tested exactly.
    struct box {
      double x0, y0, x1, y1;
      std::size_t i;
    };
    std::vector<box> boxes;
    for (std::size_t i = 0; i < w.obstacles.size(); ++i) {
      box b{w.obstacles[i][0].x(), w.obstacles[i][0].y(), w.obstacles[i][0].x(), w.obstacles[i][0].y(), i};
      for (const auto& p : w.obstacles[i]) b.x0 = std::min(b.x0, p.x()), b.y0 = std::min(b.y0, p.y()), b.x1 = std::max(b.x1, p.x()), b.y1 = std::max(b.y1, p.y());
      boxes.push_back(b);
    }
    std::sort(boxes.begin(), boxes.end(), [](const box& p, const box& q) { return p.x0 < q.x0 || (p.x0 == q.x0 && p.i < q.i); });
    std::vector<node_id> by_x(w.positions.size());
    for (node_id v = 0; v < by_x.size(); ++v) by_x[v] = v;
    std::sort(by_x.begin(), by_x.end(), [&](node_id p, node_id q) { return w.positions[p].x() < w.positions[q].x(); });
    for (const box& b : boxes) {
      auto it = std::lower_bound(by_x.begin(), by_x.end(), b.x0, [&](node_id v, double x) { return w.positions[v].x() < x; });
      for (; it != by_x.end() && w.positions[*it].x() <= b.x1; ++it)
        if (const point& p = w.positions[*it]; p.y() >= b.y0 && p.y() <= b.y1 && strictly_inside(w.obstacles[b.i], p))
          fail("obstacles[" + std::to_string(b.i) + "]", "node " + std::to_string(*it) + " lies inside the obstacle (no node is deployed inside one)");
    }
    for (std::size_t k = 0; k < boxes.size(); ++k)
      for (std::size_t l = k + 1; l < boxes.size() && boxes[l].x0 <= boxes[k].x1; ++l)
        if (boxes[l].y0 <= boxes[k].y1 && boxes[k].y0 <= boxes[l].y1 && overlap(w.obstacles[boxes[k].i], w.obstacles[boxes[l].i])) {
          const auto [i, j] = std::minmax(boxes[k].i, boxes[l].i);
          fail("obstacles[" + std::to_string(j) + "]", "overlaps obstacles[" + std::to_string(i) + "] (obstacles must be disjoint)");
        }
  }

  void read_ugvs(const json& root, world& w, bool graph_only) {
    if (!root.contains("ugvs")) return;
    const json& a = root["ugvs"];
    if (!a.is_array()) fail("ugvs", "expected an array of UGVs");
    static const std::set<std::string> ugv_keys{"id", "x", "y", "heading", "node"};
    std::set<std::string> names;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string f = "ugvs[" + std::to_string(i) + "]";
      const json& u = a[i];
      if (!u.is_object()) fail(f, "expected an object");
      for (const auto& [k, v] : u.items())
        if (!ugv_keys.count(k)) unknown(f + "." + k, ugv_keys);
      ugv_pose p;
      if (!u.contains("id")) fail(f + ".id", "missing");
      if (u["id"].is_string()) p.name = u["id"].get<std::string>();
      else if (u["id"].is_number_integer()) p.name = u["id"].dump();
      else fail(f + ".id", "expected a string or an integer");
      if (!names.insert(p.name).second) fail(f + ".id", "duplicate UGV id \"" + p.name + "\"");
      if (u.contains("node")) {
        if (!graph_only) fail(f + ".node", "only graph-only scenarios place UGVs at a node; this one has positions, so give \"x\" and \"y\"");
        p.start_node = id(u["node"], f + ".node", w.num_nodes());
      }
      if (graph_only) {
        if (u.contains("x") || u.contains("y")) fail(f, "UGV positions are not allowed in a graph-only scenario; give \"node\"");
        if (!u.contains("node")) fail(f + ".node", "missing (graph-only scenarios place UGVs next to a node)");
      } else {
        if (!u.contains("x")) fail(f + ".x", "missing");
        if (!u.contains("y")) fail(f + ".y", "missing");
        p.position = point(number(u["x"], f + ".x", false), number(u["y"], f + ".y", false));
        if (!w.field.contains(p.position)) fail(f, "position lies outside the field");
      }
      if (u.contains("heading")) p.heading = number(u["heading"], f + ".heading", false);
      w.ugvs.push_back(p);
    }
  }

  /// Assumption 7: every UGV and the target set are connected through the graph of *alive* nodes.
  void check_reachability(const world& w) const {
    if (w.ugvs.empty()) return;
    if (w.targets.empty()) fail("targets", "UGVs are given but no target node (Assumption 7)");
    // The alive nodes connected to an alive target (a breadth-first search here rather than Algorithm 1,
    // so that scenario files, a core layer, do not depend on an algorithm's header).
    const std::size_t n = w.comm.num_nodes();
    std::vector<char> reach(n, 0);
    std::vector<node_id> queue;
    for (node_id t : w.targets)
      if (t < n && !w.is_dead(t) && !reach[t]) reach[t] = 1, queue.push_back(t);
    for (std::size_t i = 0; i < queue.size(); ++i)
      for (node_id v : w.comm.neighbours(queue[i]))
        if (!reach[v] && !w.is_dead(v)) reach[v] = 1, queue.push_back(v);
    for (std::size_t u = 0; u < w.ugvs.size(); ++u) {
      const auto nb = w.ugv_neighbourhood(u);
      const std::string f = "ugvs[" + std::to_string(u) + "]";
      if (nb.empty()) fail(f, "UGV \"" + w.ugvs[u].name + "\" has no alive node within rc; no target is reachable (Assumption 7)");
      bool ok = false;
      for (node_id v : nb) ok = ok || reach[v];
      if (!ok) fail(f, "no target is reachable from UGV \"" + w.ugvs[u].name + "\" through the communication graph (Assumption 7)");
    }
  }

  std::vector<std::string> warnings;

private:
  std::string origin_;
  scenario_options opt_;
};

}  // namespace detail

/// Reads a scenario from JSON text. Throws scenario_error naming `origin`, the field and the problem.
inline scenario parse_scenario(const std::string& text, const std::string& origin = "<scenario>", const scenario_options& opt = {}) {
  detail::scenario_reader r(origin, opt);
  const auto j = detail::parse_strict_json<scenario_error>(text, origin);
  try {
    return r.read(j);
  } catch (const nlohmann::json::exception& e) {  // a type the checks above did not foresee: still name the file
    throw scenario_error(origin + ": " + e.what());
  } catch (const std::length_error& e) {  // a graph beyond 32-bit offsets or beyond memory
    throw scenario_error(origin + ": " + e.what());
  }
}

/// Reads a scenario file.
inline scenario load_scenario(const std::string& path, const scenario_options& opt = {}) {
  return parse_scenario(detail::read_input_file<scenario_error>(path), path, opt);
}

/// The JSON form of a world (positions or edges, radii, targets, dead nodes, UGVs), plus `extra` keys.
inline nlohmann::json to_json(const world& w, const nlohmann::json& extra = nlohmann::json::object()) {
  nlohmann::json j = extra.is_object() ? extra : nlohmann::json::object();
  const bool graph_only = w.positions.empty() && w.num_nodes() > 0;
  if (w.field.area() > 0) { j["width"] = w.field.width(); j["height"] = w.field.height(); }
  if (w.rc > 0) { j["rc"] = w.rc; j["ra"] = w.ra; j["rs"] = w.rs; }
  nlohmann::json nodes = nlohmann::json::array();
  for (node_id v = 0; v < w.num_nodes(); ++v) {
    if (graph_only) nodes.push_back({{"id", v}});
    else nodes.push_back({{"id", v}, {"x", w.positions[v].x()}, {"y", w.positions[v].y()}});
  }
  j["nodes"] = std::move(nodes);
  if (graph_only) {
    nlohmann::json e = nlohmann::json::array();
    for (auto [u, v] : w.comm.edge_list()) e.push_back({u, v});
    j["edges"] = std::move(e);
  }
  j["targets"] = w.targets;
  std::vector<node_id> dead;
  for (node_id v = 0; v < w.num_nodes(); ++v)
    if (w.is_dead(v)) dead.push_back(v);
  if (!dead.empty()) j["dead"] = dead;
  nlohmann::json ugvs = nlohmann::json::array();
  for (const auto& u : w.ugvs) {
    nlohmann::json o{{"id", u.name}};
    if (graph_only) o["node"] = u.start_node;
    else { o["x"] = u.position.x(); o["y"] = u.position.y(); if (u.heading != 0) o["heading"] = u.heading; }
    ugvs.push_back(std::move(o));
  }
  if (!ugvs.empty()) j["ugvs"] = std::move(ugvs);
  if (!w.obstacles.empty()) {
    nlohmann::json obs = nlohmann::json::array();
    for (const auto& o : w.obstacles) {
      nlohmann::json poly = nlohmann::json::array();
      for (const auto& p : o) poly.push_back({p.x(), p.y()});
      obs.push_back(std::move(poly));
    }
    j["obstacles"] = std::move(obs);
  }
  return j;
}

/// Writes a scenario file atomically (whole or absent).
inline void save_scenario(const std::string& path, const world& w, const nlohmann::json& extra = nlohmann::json::object()) {
  const std::string text = to_json(w, extra).dump(1);
  detail::write_file_atomically(path, [&](std::ostream& o) { o << text << '\n'; });
}

}  // namespace wsan
