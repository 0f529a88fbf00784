// tests/support/explorer_props.hpp — properties and names the explorer tests share: Algorithm 2's
// "levels == BFS at quiescence", the echo wave's "the initiator decides only after every node echoed",
// and a readable name for a graph in failure messages.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "examples/echo/echo.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/run/explorer.hpp"

namespace wsan::testing {

inline std::string graph_name(const graph& g) {
  std::string s = std::to_string(g.num_nodes()) + " nodes {";
  for (const auto& [u, v] : g.edge_list()) s += std::to_string(u) + "-" + std::to_string(v) + " ";
  return s + "}";
}

/// At quiescence every node holds its BFS level from `targets` (for Algorithm 2 and its mutants, whose
/// states have a level `l`).
template <class P = level_assignment_program>
explore_property<P> levels_match(const graph& g, const std::vector<node_id>& targets) {
  const auto ref = centralized_levels(g, targets);
  return explore_property<P>::at_quiescence("levels==bfs", [ref](const global_state<P>& s) {
    for (node_id v = 0; v < s.nodes.size(); ++v)
      if (s.nodes[v].l != ref[v]) return false;
    return true;
  });
}

/// The echo wave's safety property (violated by echo_wave<true>).
template <bool B>
explore_property<echo::echo_wave<B>> decides_after_everyone() {
  return explore_property<echo::echo_wave<B>>::always("initiator decides only after every node echoed", [](const global_state<echo::echo_wave<B>>& s) {
    bool decided = false;
    for (node_id v = 0; v < s.nodes.size(); ++v)
      if (s.nodes[v].parent == no_node && s.nodes[v].reached) decided = s.nodes[v].done;
    if (!decided) return true;
    return std::all_of(s.nodes.begin(), s.nodes.end(), [](const auto& x) { return x.done; });
  });
}

}  // namespace wsan::testing
