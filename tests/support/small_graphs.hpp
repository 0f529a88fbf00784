// tests/support/small_graphs.hpp — every connected graph on n <= 6 nodes, one per isomorphism class: the
// inputs of the all-small-graphs explorer checks (test_explorer_soundness.cpp, test_decentralized_holes.cpp).
#pragma once

#include <algorithm>  // std::next_permutation, std::min
#include <cstdint>    // std::uint64_t
#include <numeric>    // std::iota
#include <set>        // std::set
#include <utility>    // std::pair
#include <vector>     // std::vector

#include "wsan/core/topology.hpp"

namespace wsan::testing {

inline bool is_connected(const graph& g) {
  std::vector<std::uint32_t> comp;
  return connected_components(g, comp) == 1;
}
/// Every connected graph with n nodes, one per isomorphism class (brute-force canonical form: the least
/// edge mask over all relabellings). n <= 6.
inline std::vector<graph> connected_graphs(std::size_t n) {
  std::vector<std::pair<node_id, node_id>> pairs;
  for (node_id j = 1; j < n; ++j)
    for (node_id i = 0; i < j; ++i) pairs.emplace_back(i, j);
  std::vector<std::vector<int>> index(n, std::vector<int>(n, -1));
  for (std::size_t k = 0; k < pairs.size(); ++k) index[pairs[k].first][pairs[k].second] = index[pairs[k].second][pairs[k].first] = int(k);
  std::vector<std::vector<node_id>> perms;
  std::vector<node_id> p(n);
  std::iota(p.begin(), p.end(), node_id{0});
  do perms.push_back(p); while (std::next_permutation(p.begin(), p.end()));
  std::set<std::uint64_t> seen;
  std::vector<graph> out;
  for (std::uint64_t mask = 0; mask < (std::uint64_t{1} << pairs.size()); ++mask) {
    std::uint64_t least = mask;
    for (const auto& q : perms) {
      std::uint64_t img = 0;
      for (std::size_t k = 0; k < pairs.size(); ++k)
        if (mask >> k & 1) img |= std::uint64_t{1} << index[q[pairs[k].first]][q[pairs[k].second]];
      least = std::min(least, img);
    }
    if (least != mask || !seen.insert(mask).second) continue;
    std::vector<std::pair<node_id, node_id>> e;
    for (std::size_t k = 0; k < pairs.size(); ++k)
      if (mask >> k & 1) e.push_back(pairs[k]);
    graph g = graph::from_edges(n, e);
    if (n == 1 || is_connected(g)) out.push_back(std::move(g));
  }
  return out;
}

}  // namespace wsan::testing
