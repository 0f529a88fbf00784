// wsan/run/nauty_labeller.hpp — canonical labelling of coloured digraphs by nauty (B. McKay and A. Piperno,
// "Practical graph isomorphism, II", J. Symbolic Computation 60, 2014), for the explorer's symmetry
// reduction without a node cap (explore_options::labeller; proofs/explorer.md, "Symmetry by canonical
// labelling").
//
// Opt-in: include it in the one translation unit that configures the explorer, and link nauty
// (`pkg-config nauty`, CMake target wsan::nauty). nauty's C declarations are kept in the namespace
// wsan::nauty_c, so its global `graph` and `set` typedefs do not meet yours; its macros (WORDSIZE,
// SETWORDSNEEDED, ADDELEMENT, TRUE, FALSE, ...) are macros and do leak into that translation unit.
#pragma once

// Everything nauty.h includes, first and outside the namespace, so that its own includes are no-ops there.
#include <climits>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <malloc.h>
#include <strings.h>
#include <sys/types.h>
#include <unistd.h>
#if __has_include(<x86intrin.h>)
#include <x86intrin.h>
#endif
#if __has_include(<cpuid.h>)
#include <cpuid.h>
#endif

#include <algorithm>  // std::sort
#include <cmath>      // std::pow
#include <mutex>      // std::mutex
#include <numeric>    // std::iota
#include <stdexcept>  // std::invalid_argument
#include <vector>     // std::vector

#include "wsan/run/explorer_model.hpp"  // coloured_digraph, canonical_labeller

namespace wsan::nauty_c {
extern "C" {
#include <nauty.h>
#include <nautinv.h>
}
}  // namespace wsan::nauty_c

namespace wsan {

/// The canonical labelling of d by densenauty (graph or digraph mode, the colour classes as the initial ordered
/// partition), the order of d's automorphism group and generators of it. nauty keeps global work space, so calls are
/// serialised.
inline canonical_labelling nauty_canonical_labelling(const coloured_digraph& d) {
  using namespace wsan::nauty_c;
  if (d.n == 0) return {};
  if (d.cell.size() != d.n) throw std::invalid_argument("nauty_canonical_labelling: one cell number per vertex");
  if (d.n > 100000) throw std::invalid_argument("nauty_canonical_labelling: more than 100000 vertices");
  const int n = int(d.n), m = SETWORDSNEEDED(n);
  static std::mutex lock;
  const std::lock_guard<std::mutex> hold(lock);
  static bool checked = false;
  if (!checked) nauty_check(WORDSIZE, m, n, NAUTYVERSIONID), checked = true;
  std::vector<setword> adj(std::size_t(m) * std::size_t(n), 0), canon(std::size_t(m) * std::size_t(n), 0);
  for (const auto& [u, v] : d.arcs) {
    if (u >= d.n || v >= d.n) throw std::invalid_argument("nauty_canonical_labelling: an arc names a vertex out of range");
    ADDELEMENT(GRAPHROW(adj.data(), u, m), v);
  }
  std::vector<int> lab(d.n), ptn(d.n), orbits(d.n);
  std::iota(lab.begin(), lab.end(), 0);
  std::stable_sort(lab.begin(), lab.end(), [&](int a, int b) { return d.cell[std::size_t(a)] < d.cell[std::size_t(b)]; });
  for (std::size_t i = 0; i < d.n; ++i) ptn[i] = i + 1 < d.n && d.cell[std::size_t(lab[i])] == d.cell[std::size_t(lab[i + 1])] ? 1 : 0;
  DEFAULTOPTIONS_DIGRAPH(digraph_options);
  DEFAULTOPTIONS_GRAPH(graph_options);
  optionblk& options = d.digraph ? digraph_options : graph_options;
  options.getcanon = TRUE;
  options.defaultptn = FALSE;
  // Digraphs keep DEFAULTOPTIONS_DIGRAPH's vertex invariant `adjacencies` (without it one 6-node state
  // ran for 19 minutes); the explorer hands over undirected graphs, which need none.
  // The generators nauty finds, through its callback (a plain function: the list is a static, which the
  // lock above guards).
  static std::vector<std::vector<std::uint32_t>>* generators = nullptr;
  canonical_labelling out;
  generators = &out.generators;
  options.userautomproc = [](int, int* perm, int*, int, int, int nv) { generators->emplace_back(perm, perm + nv); };
  statsblk stats;
  densenauty(adj.data(), lab.data(), ptn.data(), orbits.data(), &options, &stats, m, n, canon.data());
  generators = nullptr;
  out.lab.assign(lab.begin(), lab.end());
  out.group_size = stats.grpsize1 * std::pow(10.0, stats.grpsize2);
  return out;
}

/// For explore_options::labeller.
inline canonical_labeller nauty_labeller() { return [](const coloured_digraph& d) { return nauty_canonical_labelling(d); }; }

}  // namespace wsan
