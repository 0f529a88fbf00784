// wsan/holes/holes.hpp — coordinate-free coverage-hole detection (dissertation §1.2, §2.1, §4.3): from the
// communication graph alone, the Rips (flag) 2-complex, its first homology over GF(2) and, for each hole, a
// short boundary cycle — the hole boundary nodes and edges that Algorithm 10 patches and navigation targets.
//
// Method (field_notes §2.1–2.3, each step tested in tests/test_holes.cpp):
// - Complex: edges of the graph and its 3-cliques (alive nodes only). With r_s >= r_c/√3 every Rips
//   triangle is covered by its three sensing disks (Jung's theorem), so every uncovered point lies in a
//   hole of the complex: **no hole is missed**. The converse fails: a chordless cycle can be covered when
//   r_s is large enough (a 4-cycle of side s is covered once r_s >= s/√2 > r_c/√3), a **false alarm**.
// - Homology: β₀ by a BFS spanning forest; rank ∂₂ by the standard GF(2) column reduction of the triangle
//   boundaries, with edges ordered tree edges first. Then β₁ = |E| − (|V| − β₀) − rank ∂₂, and the non-tree
//   edges that are no triangle column's pivot are exactly the β₁ edges that create the essential cycles
//   (persistence pairing), so their fundamental cycles form a homology basis.
// - Tight cycles: the basis is shortened by the greedy shortest-homology-basis rule (candidates: two BFS
//   paths from a root plus one edge, roots near the current cycles; accept by length while independent
//   modulo boundaries), then by splitting off chords, until each cycle is chordless. The cycles are hole
//   boundaries: the ordered nodes around each hole.
// "Holes" are those of the complex: the region outside the network's outer boundary is not a hole (the
// seed: "only the area inside the boundary is considered as the coverage hole").
#pragma once

#include <algorithm>  // std::sort, std::lower_bound, std::reverse, std::min
#include <cstdint>    // std::uint32_t, std::int32_t
#include <span>       // std::span
#include <stdexcept>  // std::logic_error
#include <vector>     // std::vector

#include "wsan/core/topology.hpp"

namespace wsan {

struct hole_options {
  bool tighten = true;            ///< shorten the basis into hole boundaries (else fundamental cycles)
  std::size_t root_radius = 2;    ///< tightening: roots within this many hops of the current cycles
  std::size_t max_rounds = 6;     ///< tightening rounds
  std::size_t max_search_depth = 12;  ///< tightening: BFS depth of the candidate search (replacements of <= 2·depth+1 nodes)
};

struct hole_report {
  std::size_t nodes = 0, edges = 0, triangles = 0;
  std::size_t components = 0;   ///< β₀ of the alive network
  std::size_t rank_d2 = 0;
  std::size_t beta1 = 0;        ///< number of holes
  std::vector<std::vector<node_id>> cycles;  ///< per hole, its boundary nodes in cyclic order
  std::vector<node_id> boundary_nodes;       ///< every node on some hole boundary, ascending
  std::size_t fill_in = 0;      ///< total length of the reduced columns (the reduction's cost)
};

/// The flag complex's size over the alive nodes: nodes, edges, triangles (each counted once).
struct flag_complex_size {
  std::size_t nodes = 0, edges = 0, triangles = 0;
};
inline flag_complex_size count_flag_complex(const graph& g, std::span<const char> dead = {}) {
  const auto alive = [&](node_id v) { return !(v < dead.size() && dead[v]); };
  flag_complex_size c;
  for (node_id v = 0; v < g.num_nodes(); ++v) {
    if (!alive(v)) continue;
    ++c.nodes;
    const auto nv = g.neighbours(v);
    for (node_id u : nv) {
      if (u <= v || !alive(u)) continue;
      ++c.edges;
      const auto nu = g.neighbours(u);  // triangles v < u < x: the sorted intersection above u
      for (auto i = std::upper_bound(nv.begin(), nv.end(), u), j = std::upper_bound(nu.begin(), nu.end(), u); i != nv.end() && j != nu.end();)
        if (*i < *j) ++i;
        else if (*j < *i) ++j;
        else c.triangles += alive(*i), ++i, ++j;
    }
  }
  return c;
}

namespace detail {

/// Sorted GF(2) vectors: symmetric difference.
inline void xor_into(std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b, std::vector<std::uint32_t>& scratch) {
  scratch.clear();
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (j == b.size() || (i < a.size() && a[i] < b[j])) scratch.push_back(a[i++]);
    else if (i == a.size() || b[j] < a[i]) scratch.push_back(b[j++]);
    else ++i, ++j;
  }
  a.swap(scratch);
}

/// The flag complex of the alive subgraph with the reduced ∂₂ (pivot = the largest edge rank).
class rips_homology {
public:
  rips_homology(const graph& g, std::span<const char> dead) : g_(&g), n_(g.num_nodes()) {
    alive_.assign(n_, 1);
    for (node_id v = 0; v < n_ && v < dead.size(); ++v) alive_[v] = !dead[v];
    // Upper adjacency (alive neighbours above u) and edge ids.
    first_.assign(n_ + 1, 0);
    for (node_id u = 0; u < n_; ++u) {
      first_[u + 1] = first_[u];
      if (!alive_[u]) continue;
      for (node_id v : g.neighbours(u))
        if (v > u && alive_[v]) { upper_.push_back(v); ++first_[u + 1]; }
    }
    const std::size_t E = upper_.size();
    edge_u_.resize(E);
    for (node_id u = 0; u < n_; ++u)
      for (std::uint32_t e = first_[u]; e < first_[u + 1]; ++e) edge_u_[e] = u;
    // Spanning forest by BFS from the lowest id of each component.
    parent_.assign(n_, no_node);
    depth_.assign(n_, 0);
    std::vector<char> seen(n_, 0), tree(E, 0);
    std::vector<node_id> queue;
    for (node_id s = 0; s < n_; ++s) {
      if (!alive_[s] || seen[s]) continue;
      ++components_;
      seen[s] = 1;
      queue.assign(1, s);
      for (std::size_t i = 0; i < queue.size(); ++i) {
        const node_id x = queue[i];
        for (node_id y : g.neighbours(x)) {
          if (!alive_[y] || seen[y]) continue;
          seen[y] = 1;
          parent_[y] = x;
          depth_[y] = depth_[x] + 1;
          tree[edge_id(x, y)] = 1;
          queue.push_back(y);
        }
      }
      ++alive_count_;
      alive_count_ += queue.size() - 1;
    }
    // Ranks: tree edges first.
    rank_.assign(E, 0);
    by_rank_.reserve(E);
    for (std::uint32_t e = 0; e < E; ++e)
      if (tree[e]) rank_[e] = std::uint32_t(by_rank_.size()), by_rank_.push_back(e);
    tree_edges_ = by_rank_.size();
    for (std::uint32_t e = 0; e < E; ++e)
      if (!tree[e]) rank_[e] = std::uint32_t(by_rank_.size()), by_rank_.push_back(e);
    // Triangles, reduced as they are listed.
    owner_.assign(E, -1);
    std::vector<std::uint32_t> col, scratch;
    for (node_id u = 0; u < n_; ++u)
      for (std::uint32_t a = first_[u]; a < first_[u + 1]; ++a)
        for (std::uint32_t b = a + 1; b < first_[u + 1]; ++b) {
          const node_id v = upper_[a], w = upper_[b];
          const std::uint32_t vw = find_edge(v, w);
          if (vw == none) continue;
          ++triangles_;
          col = {rank_[a], rank_[b], rank_[vw]};
          std::sort(col.begin(), col.end());
          reduce(col, scratch);
          if (!col.empty()) {
            owner_[col.back()] = std::int32_t(cols_.size());
            fill_ += col.size();
            cols_.push_back(col);
          }
        }
  }

  static constexpr std::uint32_t none = ~std::uint32_t{0};
  std::size_t edges() const { return upper_.size(); }
  std::size_t triangles() const { return triangles_; }
  std::size_t components() const { return components_; }
  std::size_t rank_d2() const { return cols_.size(); }
  std::size_t fill_in() const { return fill_; }
  std::size_t beta1() const { return edges() - (alive_count_ - components_) - rank_d2(); }
  bool alive(node_id v) const { return alive_[v] != 0; }
  const graph& g() const { return *g_; }

  std::uint32_t find_edge(node_id u, node_id v) const {
    if (u > v) std::swap(u, v);
    const auto b = upper_.begin() + first_[u], e = upper_.begin() + first_[u + 1];
    const auto it = std::lower_bound(b, e, v);
    return it != e && *it == v ? std::uint32_t(it - upper_.begin()) : none;
  }
  std::uint32_t edge_id(node_id u, node_id v) const {
    const std::uint32_t e = find_edge(u, v);
    if (e == none) throw std::logic_error("holes: not an edge");
    return e;
  }

  /// Reduces a sorted rank vector modulo the boundaries (and, when given, accepted cycles).
  void reduce(std::vector<std::uint32_t>& c, std::vector<std::uint32_t>& scratch, const std::vector<std::int32_t>* acc_owner = nullptr,
              const std::vector<std::vector<std::uint32_t>>* acc = nullptr) const {
    while (!c.empty()) {
      const std::uint32_t p = c.back();
      if (owner_[p] >= 0) xor_into(c, cols_[std::size_t(owner_[p])], scratch);
      else if (acc_owner && (*acc_owner)[p] >= 0) xor_into(c, (*acc)[std::size_t((*acc_owner)[p])], scratch);
      else break;
    }
  }

  /// The non-tree edges that create the essential cycles (as edge ids).
  std::vector<std::uint32_t> essential_edges() const {
    std::vector<std::uint32_t> out;
    for (std::size_t r = tree_edges_; r < by_rank_.size(); ++r)
      if (owner_[r] < 0) out.push_back(by_rank_[r]);
    return out;
  }

  /// Annotations (Busaryev et al.): per edge id, its coordinates in H₁ over the basis of essential
  /// fundamental cycles, `words` 64-bit words each. Tree edges 0; the k-th essential edge e_k; a paired edge
  /// the sum of the other edges of its reduced column (all of lower rank, so one pass in rank order). The
  /// class of any cycle is the sum of its edges' annotations.
  std::vector<std::uint64_t> annotations(std::size_t& words) const {
    const std::size_t b1 = beta1();
    words = (b1 + 63) / 64;
    std::vector<std::uint64_t> by_rank_ann(by_rank_.size() * words, 0), out(by_rank_.size() * words, 0);
    std::size_t k = 0;
    for (std::size_t r = tree_edges_; r < by_rank_.size(); ++r) {
      std::uint64_t* a = &by_rank_ann[r * words];
      if (owner_[r] < 0) {
        a[k / 64] |= std::uint64_t{1} << (k % 64);
        ++k;
        continue;
      }
      for (std::uint32_t f : cols_[std::size_t(owner_[r])])
        if (f != r)
          for (std::size_t w = 0; w < words; ++w) a[w] ^= by_rank_ann[std::size_t(f) * words + w];
    }
    for (std::size_t r = 0; r < by_rank_.size(); ++r)
      for (std::size_t w = 0; w < words; ++w) out[std::size_t(by_rank_[r]) * words + w] = by_rank_ann[r * words + w];
    return out;
  }

  /// The fundamental cycle of edge e (u–v plus the forest path between them), as cyclic vertices.
  std::vector<node_id> fundamental_cycle(std::uint32_t e) const {
    node_id a = edge_u_[e], b = upper_[e];
    std::vector<node_id> left{a}, right{b};
    while (a != b) {
      if (depth_[a] >= depth_[b]) left.push_back(a = parent_[a]);
      else right.push_back(b = parent_[b]);
    }
    right.pop_back();  // the common ancestor is already in `left`
    std::reverse(right.begin(), right.end());
    left.insert(left.end(), right.begin(), right.end());
    return left;  // a ... lca ... b, and the edge b–a closes it
  }

  /// A closed walk as a sorted rank vector (edges walked twice cancel).
  std::vector<std::uint32_t> chain(const std::vector<node_id>& cyc) const {
    std::vector<std::uint32_t> c;
    for (std::size_t i = 0; i < cyc.size(); ++i) c.push_back(rank_[edge_id(cyc[i], cyc[(i + 1) % cyc.size()])]);
    std::sort(c.begin(), c.end());
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i < c.size();) {
      std::size_t j = i;
      while (j < c.size() && c[j] == c[i]) ++j;
      if ((j - i) % 2) out.push_back(c[i]);
      i = j;
    }
    return out;
  }

private:
  const graph* g_;
  std::size_t n_;
  std::vector<char> alive_;
  std::vector<std::uint32_t> first_;
  std::vector<node_id> upper_, edge_u_;
  std::vector<node_id> parent_;
  std::vector<std::uint32_t> depth_;
  std::vector<std::uint32_t> rank_, by_rank_;
  std::size_t tree_edges_ = 0, components_ = 0, alive_count_ = 0, triangles_ = 0, fill_ = 0;
  std::vector<std::int32_t> owner_;
  std::vector<std::vector<std::uint32_t>> cols_;
};

/// Splits off chords until the cycle is chordless, keeping the part that stays independent (preferring
/// the shorter part). A chord is found through the neighbour lists and each node's place on the cycle.
template <class Independent>
std::vector<node_id> drop_chords(const rips_homology& h, std::vector<node_id> cyc, Independent independent) {
  const graph& g = h.g();
  std::vector<std::uint32_t> at;  // at[v]: 1 + v's place on the cycle (0: not on it), sized lazily
  bool changed = true;
  while (changed && cyc.size() > 3) {
    changed = false;
    const std::size_t k = cyc.size();
    node_id top = 0;
    for (node_id v : cyc) top = std::max(top, v);
    at.assign(std::size_t(top) + 1, 0);
    for (std::size_t i = 0; i < k; ++i) at[cyc[i]] = std::uint32_t(i + 1);
    for (std::size_t i = 0; i < k && !changed; ++i)
      for (node_id y : g.neighbours(cyc[i])) {
        if (y > top || at[y] == 0 || !h.alive(y)) continue;
        std::size_t lo = i, hi = at[y] - 1;
        if (lo > hi) std::swap(lo, hi);
        if (hi - lo < 2 || (lo == 0 && hi == k - 1)) continue;  // consecutive around the cycle
        std::vector<node_id> a(cyc.begin() + std::ptrdiff_t(lo), cyc.begin() + std::ptrdiff_t(hi + 1));
        std::vector<node_id> b(cyc.begin() + std::ptrdiff_t(hi), cyc.end());
        b.insert(b.end(), cyc.begin(), cyc.begin() + std::ptrdiff_t(lo + 1));
        if (a.size() > b.size()) std::swap(a, b);
        if (independent(a)) cyc = std::move(a), changed = true;
        else if (independent(b)) cyc = std::move(b), changed = true;
        if (changed) break;
      }
  }
  return cyc;
}

/// Pulls a cycle onto the hole: a node w between u and v is replaced by a common neighbour w' of u, v
/// and w with fewer neighbours (the quadrilateral u w v w' is filled by the triangles u w w' and w v w',
/// so the class is unchanged). Nodes next to a hole miss the neighbours the hole would have held, so the
/// lower degree is the coordinate-free sign of being nearer the hole. Ends: the degree sum decreases.
inline std::vector<node_id> pull_in(const rips_homology& h, std::vector<node_id> cyc) {
  const graph& g = h.g();
  auto deg = [&](node_id v) {
    std::size_t d = 0;
    for (node_id y : g.neighbours(v)) d += h.alive(y);
    return d;
  };
  bool changed = true;
  while (changed && cyc.size() >= 4) {
    changed = false;
    for (std::size_t i = 0; i < cyc.size() && !changed; ++i) {
      const node_id u = cyc[(i + cyc.size() - 1) % cyc.size()], w = cyc[i], v = cyc[(i + 1) % cyc.size()];
      for (node_id x : g.neighbours(w)) {
        if (!h.alive(x) || deg(x) >= deg(w) || !g.adjacent(x, u) || !g.adjacent(x, v)) continue;
        if (std::find(cyc.begin(), cyc.end(), x) != cyc.end()) continue;
        cyc[i] = x;
        changed = true;
        break;
      }
    }
  }
  return cyc;
}

}  // namespace detail

/// Whether `cycles` (closed walks of alive nodes) form a basis of H₁ of the Rips complex: β₁ of them,
/// independent modulo boundaries. Independent of the annotations detect_holes uses, to check it.
inline bool is_homology_basis(const graph& g, std::span<const char> dead, const std::vector<std::vector<node_id>>& cycles) {
  const detail::rips_homology h(g, dead);
  if (cycles.size() != h.beta1()) return false;
  std::vector<std::int32_t> owner(h.edges(), -1);
  std::vector<std::vector<std::uint32_t>> acc;
  std::vector<std::uint32_t> scratch;
  for (const auto& c : cycles) {
    for (std::size_t i = 0; i < c.size(); ++i)
      if (h.find_edge(c[i], c[(i + 1) % c.size()]) == detail::rips_homology::none) return false;
    auto x = h.chain(c);
    h.reduce(x, scratch, &owner, &acc);
    if (x.empty()) return false;  // a boundary, or in the span of the earlier ones
    owner[x.back()] = std::int32_t(acc.size());
    acc.push_back(std::move(x));
  }
  return true;
}

/// Detects the holes of the Rips complex of the alive part of g (see the header comment).
inline hole_report detect_holes(const graph& g, std::span<const char> dead = {}, const hole_options& o = {}) {
  const detail::rips_homology h(g, dead);
  hole_report rep;
  for (node_id v = 0; v < g.num_nodes(); ++v) rep.nodes += h.alive(v);
  rep.edges = h.edges();
  rep.triangles = h.triangles();
  rep.components = h.components();
  rep.rank_d2 = h.rank_d2();
  rep.fill_in = h.fill_in();
  rep.beta1 = h.beta1();
  const auto ess = h.essential_edges();
  if (ess.size() != rep.beta1) throw std::logic_error("holes: essential edges and β₁ disagree");
  std::vector<std::vector<node_id>> basis;
  for (auto e : ess) basis.push_back(h.fundamental_cycle(e));

  if (o.tighten && !basis.empty()) {
    std::size_t words = 0;
    const auto ann = h.annotations(words);
    using cls = std::vector<std::uint64_t>;
    auto class_of = [&](const std::vector<node_id>& c) {
      cls x(words, 0);
      for (std::size_t i = 0; i < c.size(); ++i) {
        const std::uint32_t e = h.edge_id(c[i], c[(i + 1) % c.size()]);
        for (std::size_t w = 0; w < words; ++w) x[w] ^= ann[std::size_t(e) * words + w];
      }
      return x;
    };
    // The dual basis: dual[i]·class(basis[k]) = δ_ik. A cycle c can replace basis[i] (the rest staying a
    // basis) iff dual[i]·class(c) = 1; then dual[k] += (dual[k]·class(c)) dual[i] for k ≠ i.
    const std::size_t b1 = basis.size();
    auto dot = [&](const cls& a, const cls& b) {
      std::uint64_t x = 0;
      for (std::size_t w = 0; w < words; ++w) x ^= a[w] & b[w];
      return __builtin_parityll(x) != 0;
    };
    auto bit = [](const cls& a, std::size_t k) { return (a[k / 64] >> (k % 64) & 1) != 0; };
    std::vector<cls> dual;
    {
      // Invert the matrix whose row k is class(basis[k]) (Gauss–Jordan over GF(2)); dual[i] = column i of
      // the inverse, written as a row vector over H₁ coordinates.
      std::vector<cls> m, inv;
      for (std::size_t k = 0; k < b1; ++k) {
        m.push_back(class_of(basis[k]));
        inv.emplace_back(words, 0);
        inv.back()[k / 64] |= std::uint64_t{1} << (k % 64);
      }
      for (std::size_t col = 0; col < b1; ++col) {
        std::size_t piv = col;
        while (piv < b1 && !bit(m[piv], col)) ++piv;
        if (piv == b1) throw std::logic_error("holes: the basis is not independent");
        std::swap(m[piv], m[col]);
        std::swap(inv[piv], inv[col]);
        for (std::size_t r = 0; r < b1; ++r)
          if (r != col && bit(m[r], col))
            for (std::size_t w = 0; w < words; ++w) m[r][w] ^= m[col][w], inv[r][w] ^= inv[col][w];
      }
      // Now inv = M⁻¹. dual_i · M[k] = δ_ik asks for D Mᵀ = I, so dual_i is column i of M⁻¹.
      dual.assign(b1, cls(words, 0));
      for (std::size_t j = 0; j < b1; ++j)
        for (std::size_t i = 0; i < b1; ++i)
          if (bit(inv[j], i)) dual[i][j / 64] |= std::uint64_t{1} << (j % 64);
    }
    auto replace = [&](std::size_t i, std::vector<node_id> c) {
      const cls x = class_of(c);
      for (std::size_t k = 0; k < b1; ++k)
        if (k != i && dot(dual[k], x))
          for (std::size_t w = 0; w < words; ++w) dual[k][w] ^= dual[i][w];
      basis[i] = std::move(c);
    };
    // Chords off, pulled onto the hole, chords off again; each step keeps the basis a basis.
    auto shorten = [&](std::size_t i) {
      auto indep = [&](const std::vector<node_id>& c) { return dot(dual[i], class_of(c)); };
      auto c = detail::drop_chords(h, detail::pull_in(h, detail::drop_chords(h, basis[i], indep)), indep);
      if (c != basis[i]) replace(i, std::move(c));
    };
    for (std::size_t i = 0; i < b1; ++i) shorten(i);
    const graph& gg = h.g();
    const std::size_t n = gg.num_nodes();
    std::vector<std::size_t> deg_of(n, 0);
    for (node_id v = 0; v < n; ++v)
      for (node_id y : gg.neighbours(v)) deg_of[v] += h.alive(y);
    auto degree = [&](node_id v) { return deg_of[v]; };
    std::vector<std::uint32_t> dist(n, ~0u), near(n, ~0u);
    std::vector<node_id> par(n, no_node), branch(n, no_node), seen, q;
    // The cocycle of the cycle being improved: cob(e) = dual[i]·ann(e), memoised per edge for one cycle.
    std::vector<std::uint32_t> cob_epoch(h.edges(), 0);
    std::vector<char> cob_val(h.edges(), 0), ppar(n, 0);
    std::uint32_t epoch = 0;
    const cls* cur_dual = nullptr;
    auto cob = [&](std::uint32_t e) -> char {
      if (cob_epoch[e] != epoch) {
        std::uint64_t x = 0;
        for (std::size_t w = 0; w < words; ++w) x ^= ann[std::size_t(e) * words + w] & (*cur_dual)[w];
        cob_val[e] = char(__builtin_parityll(x));
        cob_epoch[e] = epoch;
      }
      return cob_val[e];
    };
    std::vector<std::size_t> pdeg(n, 0);
    auto bfs = [&](node_id r, std::uint32_t max_depth) {
      for (node_id v : seen) dist[v] = ~0u, par[v] = no_node;
      seen.assign(1, r);
      dist[r] = 0;
      branch[r] = r;
      pdeg[r] = degree(r);
      ppar[r] = 0;
      for (std::size_t k = 0; k < seen.size(); ++k) {
        const node_id x = seen[k];
        if (dist[x] >= max_depth) continue;
        for (node_id y : gg.neighbours(x)) {
          if (!h.alive(y) || dist[y] != ~0u) continue;
          dist[y] = dist[x] + 1;
          par[y] = x;
          branch[y] = x == r ? y : branch[x];
          pdeg[y] = pdeg[x] + degree(y);
          ppar[y] = char(ppar[x] ^ cob(h.edge_id(x, y)));
          seen.push_back(y);
        }
      }
    };
    std::vector<char> widen(b1, 0);
    for (std::size_t round = 0; round < o.max_rounds; ++round) {
      bool improved = false;
      for (std::size_t i = 0; i < b1; ++i) {
        ++epoch;
        cur_dual = &dual[i];
        // Roots within root_radius hops of cycle i; candidates (two BFS paths + one edge) shorter than it
        // (or as long, with fewer neighbours) that can replace it.
        // A non-bounding cycle of a flag complex has at least 4 nodes (triangles are filled), so a 4-cycle
        // cannot be shortened; pull_in already moved it to the fewest neighbours.
        if (basis[i].size() <= 4) continue;
        std::size_t best_len = basis[i].size(), best_deg = 0;
        for (node_id v : basis[i]) best_deg += degree(v);
        node_id br = no_node, bx = no_node, by = no_node;
        std::uint32_t bdepth = 0;  // the BFS depth the best candidate was found with (to rebuild it)
        for (node_id v : q) near[v] = ~0u;
        q.clear();
        for (node_id v : basis[i]) near[v] = 0, q.push_back(v);
        // Roots: the cycle's own nodes first; the ring around them only when those find nothing.
        const std::size_t radius = widen[i] ? o.root_radius : 0;
        for (std::size_t k = 0; k < q.size(); ++k)
          if (near[q[k]] < radius)
            for (node_id y : gg.neighbours(q[k]))
              if (h.alive(y) && near[y] == ~0u) near[y] = near[q[k]] + 1, q.push_back(y);
        for (node_id r : q) {
          const std::uint32_t depth = std::uint32_t(std::min(best_len / 2, o.max_search_depth));
          bfs(r, depth);
          for (node_id x : seen)
            for (node_id y : gg.neighbours(x)) {
              if (y <= x || dist[y] == ~0u || par[y] == x || par[x] == y) continue;
              if (x != r && y != r && branch[x] == branch[y]) continue;
              const std::size_t len = dist[x] + dist[y] + 1;
              if (len > best_len) continue;
              const std::size_t dg = pdeg[x] + pdeg[y] - pdeg[r];
              if (len == best_len && dg >= best_deg) continue;
              if (!(ppar[x] ^ ppar[y] ^ cob(h.edge_id(x, y)))) continue;  // cannot replace cycle i
              best_len = len, best_deg = dg, br = r, bx = x, by = y, bdepth = depth;
            }
        }
        if (br == no_node) {
          if (!widen[i] && o.root_radius > 0 && basis[i].size() <= 24) widen[i] = 1, improved = true;  // retry wider next round
          continue;
        }
        bfs(br, bdepth);
        std::vector<node_id> cyc;
        for (node_id v = bx; v != br; v = par[v]) cyc.push_back(v);
        cyc.push_back(br);
        std::vector<node_id> back;
        for (node_id v = by; v != br; v = par[v]) back.push_back(v);
        cyc.insert(cyc.end(), back.rbegin(), back.rend());
        replace(i, std::move(cyc));
        shorten(i);
        improved = true;
      }
      if (!improved) break;
    }
  }
  rep.cycles = std::move(basis);
  for (const auto& c : rep.cycles) rep.boundary_nodes.insert(rep.boundary_nodes.end(), c.begin(), c.end());
  std::sort(rep.boundary_nodes.begin(), rep.boundary_nodes.end());
  rep.boundary_nodes.erase(std::unique(rep.boundary_nodes.begin(), rep.boundary_nodes.end()), rep.boundary_nodes.end());
  return rep;
}

}  // namespace wsan
