// examples/echo/properties.hpp — what the echo wave must guarantee, as explorer properties.
#pragma once

#include <algorithm>
#include <vector>

#include "echo.hpp"
#include "wsan/run/explorer.hpp"

namespace echo {

template <bool Buggy>
std::vector<wsan::explore_property<echo_wave<Buggy>>> properties(const echo_wave<Buggy>& p) {
  using S = wsan::global_state<echo_wave<Buggy>>;
  using prop = wsan::explore_property<echo_wave<Buggy>>;
  const node_id root = p.initiator();
  return {
      // Safety, in every reachable state: the initiator decides only after every node has echoed.
      prop::always("decides only after every echo",
                   [root](const S& s) {
                     return !s.nodes[root].done || std::all_of(s.nodes.begin(), s.nodes.end(), [](const auto& x) { return x.done; });
                   }),
      // At the end of every run: the initiator has decided, and the parents form a tree rooted at it
      // whose edges are edges of the graph.
      prop::at_quiescence("decides, and the parents form a spanning tree",
                          [root, &p](const S& s) {
                            if (!s.nodes[root].done) return false;
                            for (node_id v = 0; v < s.nodes.size(); ++v) {
                              if (v == root) continue;
                              node_id u = v;
                              for (std::size_t hops = 0; u != root; ++hops) {
                                const node_id parent = s.nodes[u].parent;
                                const auto& nb = p.neighbours(u);
                                if (parent == no_node || hops > s.nodes.size() || std::find(nb.begin(), nb.end(), parent) == nb.end()) return false;
                                u = parent;
                              }
                            }
                            return true;
                          }),
  };
}

}  // namespace echo
