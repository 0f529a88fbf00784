// wsan/core/graph6.hpp — graphs in nauty's graph6 format (the output of `geng`), and automorphisms of small
// graphs, for the explorer's bounded proofs over every graph of a size (issue #3).
//   graph6: one line per graph; N(n) = n + 63 for n <= 62; then the upper triangle x(i,j), i < j, in
//   column order (j = 1..n-1, i = 0..j-1), six bits per character (value + 63), most significant first.
#pragma once

#include <algorithm>  // std::next_permutation, std::min
#include <cstdint>    // std::uint32_t
#include <numeric>    // std::iota
#include <stdexcept>  // std::invalid_argument
#include <string>     // std::string
#include <string_view>
#include <utility>    // std::pair
#include <vector>     // std::vector

#include "wsan/core/topology.hpp"

namespace wsan {

/// Parses one graph6 line (no header, n <= 62). Throws std::invalid_argument naming the problem.
inline graph parse_graph6(std::string_view line) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  if (line.rfind(">>graph6<<", 0) == 0) line.remove_prefix(10);
  if (line.empty()) throw std::invalid_argument("graph6: empty line");
  for (char c : line)
    if (c < 63 || c > 126) throw std::invalid_argument("graph6: character outside 63..126 in \"" + std::string(line) + "\"");
  const std::size_t n = std::size_t(line[0] - 63);
  if (n > 62) throw std::invalid_argument("graph6: only n <= 62 is supported");
  const std::size_t bits = n * (n - (n ? 1 : 0)) / 2, chars = (bits + 5) / 6;
  if (line.size() != 1 + chars)
    throw std::invalid_argument("graph6: \"" + std::string(line) + "\" has " + std::to_string(line.size() - 1) + " data characters, expected " + std::to_string(chars));
  std::vector<std::pair<node_id, node_id>> e;
  std::size_t k = 0;
  for (std::size_t j = 1; j < n; ++j)
    for (std::size_t i = 0; i < j; ++i, ++k) {
      const int v = line[1 + k / 6] - 63;
      if (v >> (5 - k % 6) & 1) e.emplace_back(node_id(i), node_id(j));
    }
  return graph::from_edges(n, e);
}

/// Every automorphism of g, perm[v] = image of v, in lexicographic order of perm (the order of the
/// brute force over all n! permutations it replaced: the same list). Backtracking assigns images to
/// 0, 1, ... in increasing order and keeps a partial map only while it preserves degrees and adjacency
/// among the assigned nodes: the 11 117 connected 8-node graphs took 6 s by brute force (the fixed cost of
/// every `wsan prove --shard` of n = 8), a few milliseconds this way. Limited to 9 nodes (the listing
/// itself can be 9! long).
inline std::vector<std::vector<node_id>> automorphisms(const graph& g) {
  const std::size_t n = g.num_nodes();
  if (n > 9) throw std::invalid_argument("automorphisms: the list is limited to 9 nodes");
  std::vector<node_id> p(n);
  std::vector<char> used(n, 0);
  std::vector<std::vector<node_id>> out;
  auto extend = [&](auto&& self, std::size_t v) -> void {
    if (v == n) {
      out.push_back(p);
      return;
    }
    for (node_id img = 0; img < n; ++img) {
      if (used[img] || g.degree(img) != g.degree(node_id(v))) continue;
      bool ok = true;
      for (std::size_t u = 0; u < v && ok; ++u) ok = g.adjacent(node_id(u), node_id(v)) == g.adjacent(p[u], img);
      if (!ok) continue;
      p[v] = img, used[img] = 1;
      self(self, v + 1);
      used[img] = 0;
    }
  };
  extend(extend, 0);
  return out;
}

/// Non-empty node subsets (bitmasks) up to the automorphism group: the least mask of each orbit.
inline std::vector<std::uint32_t> subsets_up_to_symmetry(std::size_t n, const std::vector<std::vector<node_id>>& aut) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t m = 1; m < (std::uint32_t{1} << n); ++m) {
    std::uint32_t least = m;
    for (const auto& p : aut) {
      std::uint32_t img = 0;
      for (std::size_t v = 0; v < n; ++v)
        if (m >> v & 1) img |= std::uint32_t{1} << p[v];
      least = std::min(least, img);
    }
    if (least == m) out.push_back(m);
  }
  return out;
}

}  // namespace wsan
