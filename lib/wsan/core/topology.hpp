// wsan/core/topology.hpp — the communication graph: a compact adjacency array (CSR), built from
// positions as a unit-disk graph (Assumption 3: i ~ j iff |p_i - p_j| <= r_c) by spatial hashing,
// or from an explicit edge list. Boost.Graph adaptors are in wsan/core/boost_graph.hpp.
#pragma once

#include <algorithm>  // std::sort, std::unique, std::max
#include <cmath>      // std::floor, std::ceil, std::sqrt
#include <cstdint>    // std::uint32_t, std::uintptr_t
#include <new>        // std::bad_alloc
#include <limits>     // std::numeric_limits
#include <memory>     // std::allocator
#include <type_traits>  // std::is_nothrow_default_constructible_v
#include <span>       // std::span
#include <stdexcept>  // std::invalid_argument
#include <string>     // std::to_string
#include <utility>    // std::pair
#include <vector>     // std::vector

#if defined(__linux__)
#include <sys/mman.h>  // madvise, MADV_HUGEPAGE
#endif

#include "wsan/detail/memory_budget.hpp"
#include "wsan/core/geometry.hpp"

namespace wsan {

namespace detail {
/// Allocator whose value-less construct() default-initialises: resize() of a large vector<uint32_t> then
/// neither zero-fills nor touches the pages before the real data is written (half the memory traffic).
template <class T>
struct default_init_allocator : std::allocator<T> {
  template <class U>
  struct rebind { using other = default_init_allocator<U>; };
  using std::allocator<T>::allocator;
  /// Arrays of at least this size get a mapping of their own, 2 MiB-aligned and marked for transparent huge
  /// pages (fewer page faults and TLB misses when a 10^6-node graph is built); smaller ones use
  /// std::allocator. Decision: mmap rather than aligned_alloc + madvise, because a heap block glibc reuses
  /// keeps the 4 KiB pages it was first touched with, and the benchmark measured the build 1.4× slower
  /// then (issue #24: 0.28 s instead of 0.18 s at 10^6 nodes in a process that had allocated before).
  static constexpr std::size_t huge_page = std::size_t{2} << 20, huge_threshold = 2 * huge_page;
  T* allocate(std::size_t k) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (k > std::size_t(-1) / sizeof(T)) throw std::bad_alloc();
    const std::size_t bytes = k * sizeof(T);
    if (bytes >= huge_threshold) {
      const std::size_t rounded = (bytes + huge_page - 1) / huge_page * huge_page;
      void* raw = ::mmap(nullptr, rounded + huge_page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (raw == MAP_FAILED) throw std::bad_alloc();
      // keep exactly [p, p + rounded): p is the first 2 MiB boundary in the mapping
      const auto base = reinterpret_cast<std::uintptr_t>(raw);
      const std::uintptr_t p = (base + huge_page - 1) / huge_page * huge_page;
      if (p > base) ::munmap(raw, p - base);
      if (const std::uintptr_t end = base + rounded + huge_page, mine = p + rounded; end > mine) ::munmap(reinterpret_cast<void*>(mine), end - mine);
      ::madvise(reinterpret_cast<void*>(p), rounded, MADV_HUGEPAGE);
      return reinterpret_cast<T*>(p);
    }
#endif
    return std::allocator<T>::allocate(k);
  }
  void deallocate(T* p, std::size_t k) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (k * sizeof(T) >= huge_threshold) {
      ::munmap(p, (k * sizeof(T) + huge_page - 1) / huge_page * huge_page);
      return;
    }
#endif
    std::allocator<T>::deallocate(p, k);
  }
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) { ::new (static_cast<void*>(p)) U; }
  template <class U, class... A>
  void construct(U* p, A&&... a) { ::new (static_cast<void*>(p)) U(std::forward<A>(a)...); }
};
}  // namespace detail

/// Node identifier: a dense index 0..n-1. It is also the node's ordinal id (leader election).
using node_id = std::uint32_t;
inline constexpr node_id no_node = std::numeric_limits<node_id>::max();

namespace detail {
/// Node counts must leave no_node free; neighbour lists are indexed with 32 bits (graph::offsets()).
inline void check_graph_size(std::size_t n, const char* who) {
  if (n >= std::size_t(no_node))
    throw std::length_error(std::string(who) + ": " + std::to_string(n) + " nodes; wsan's node ids are 32-bit (at most 4 294 967 294 nodes)");
}
/// Turns per-node degrees (off[v + 1] = deg v) into offsets, refusing — instead of wrapping — a total of
/// more than 2³² − 1 adjacency entries (issue #20: 65 537 co-located nodes wrapped the sum and the
/// neighbour lists were written past the end of their buffer).
inline void degrees_to_offsets(std::vector<std::uint32_t>& off, const char* who) {
  std::uint64_t sum = 0;
  for (std::size_t i = 1; i < off.size(); ++i) {
    sum += off[i];
    if (sum > std::numeric_limits<std::uint32_t>::max())
      throw std::length_error(std::string(who) + ": more than 4 294 967 295 neighbour-list entries (" + std::to_string(off.size() - 1) +
                              " nodes); wsan's graphs index them with 32 bits — use a smaller radius or fewer nodes");
    off[i] = static_cast<std::uint32_t>(sum);
  }
  // a dense cloud of nodes can need far more than memory holds long before 2^32 (a 4 MB scenario of
  // 131 072 nodes on 100 spots asked for 14 GB): refused by estimate, 4 bytes an entry
  require_memory<std::length_error>(std::string(who) + ": " + std::to_string(sum) + " neighbour-list entries (" + std::to_string(off.size() - 1) + " nodes)",
                                    4.0 * double(sum));
}
}  // namespace detail

namespace detail { struct graph_builder; }

/// Undirected graph as a compressed adjacency array: neighbours of v are
/// `adjacency[offsets[v] .. offsets[v+1])`, sorted ascending, without self-loops or duplicates.
/// Memory: 4(n+1) + 8m bytes for n nodes and m undirected edges.
class graph {
public:
  graph() : offsets_(1, 0) {}

  /// Builds from an edge list over nodes 0..n-1; duplicates and both orientations are merged.
  /// Throws std::invalid_argument on a self-loop or an endpoint >= n.
  static graph from_edges(std::size_t n, std::span<const std::pair<node_id, node_id>> edges) {
    detail::check_graph_size(n, "graph::from_edges");
    graph g;
    g.offsets_.assign(n + 1, 0);
    for (auto [u, v] : edges) {
      if (u >= n || v >= n)
        throw std::invalid_argument("edge (" + std::to_string(u) + "," + std::to_string(v) +
                                    ") names a node >= n=" + std::to_string(n));
      if (u == v) throw std::invalid_argument("self-loop on node " + std::to_string(u));
      ++g.offsets_[u + 1];
      ++g.offsets_[v + 1];
    }
    detail::degrees_to_offsets(g.offsets_, "graph::from_edges");
    g.adjacency_.resize(g.offsets_[n]);
    std::vector<std::uint32_t> fill(g.offsets_.begin(), g.offsets_.end() - 1);
    for (auto [u, v] : edges) {
      g.adjacency_[fill[u]++] = v;
      g.adjacency_[fill[v]++] = u;
    }
    g.sort_and_dedupe();
    return g;
  }

  std::size_t num_nodes() const { return offsets_.size() - 1; }
  /// Number of undirected edges.
  std::size_t num_edges() const { return adjacency_.size() / 2; }
  std::span<const node_id> neighbours(node_id v) const {
    return {adjacency_.data() + offsets_[v], adjacency_.data() + offsets_[v + 1]};
  }
  std::size_t degree(node_id v) const { return offsets_[v + 1] - offsets_[v]; }
  bool adjacent(node_id u, node_id v) const {
    auto nb = neighbours(u);
    return std::binary_search(nb.begin(), nb.end(), v);
  }
  double mean_degree() const { return num_nodes() ? double(adjacency_.size()) / double(num_nodes()) : 0.0; }

  const std::vector<std::uint32_t>& offsets() const { return offsets_; }
  using adjacency_array = std::vector<node_id, detail::default_init_allocator<node_id>>;
  const adjacency_array& adjacency() const { return adjacency_; }

  /// Each undirected edge once, as (u, v) with u < v, in ascending order.
  std::vector<std::pair<node_id, node_id>> edge_list() const {
    std::vector<std::pair<node_id, node_id>> out;
    out.reserve(num_edges());
    for (node_id u = 0; u < num_nodes(); ++u)
      for (node_id v : neighbours(u))
        if (u < v) out.emplace_back(u, v);
    return out;
  }

  /// This graph plus k isolated vertices numbered n..n+k-1 (e.g. a mobile UGV's vertex). O(n + m).
  graph with_isolated_vertices(std::size_t k) const {
    graph g;
    g.offsets_ = offsets_;
    g.offsets_.resize(offsets_.size() + k, offsets_.back());
    g.adjacency_ = adjacency_;
    return g;
  }

  friend bool operator==(const graph&, const graph&) = default;

private:
  friend struct detail::graph_builder;

  void sort_and_dedupe() {
    std::vector<std::uint32_t> out_offsets(offsets_.size(), 0);
    std::size_t w = 0;
    for (std::size_t v = 0; v + 1 < offsets_.size(); ++v) {
      auto b = adjacency_.begin() + offsets_[v], e = adjacency_.begin() + offsets_[v + 1];
      std::sort(b, e);
      auto last = std::unique(b, e);
      for (auto it = b; it != last; ++it) adjacency_[w++] = *it;
      out_offsets[v + 1] = static_cast<std::uint32_t>(w);
    }
    adjacency_.resize(w);
    offsets_ = std::move(out_offsets);
  }

  std::vector<std::uint32_t> offsets_;
  adjacency_array adjacency_;
};

namespace detail {

/// Uniform grid over the bounding box of `pts` with square cells of side >= cell; nodes bucketed by
/// cell with a counting sort. The cell side is enlarged when the box is so sparse that there would be
/// more than 2n+16 cells, which keeps memory O(n) without changing any query result.
struct cell_grid {
  double x0 = 0, y0 = 0, side = 1;
  std::int64_t nx = 1, ny = 1;
  std::vector<std::uint32_t> start;  // size nx*ny+1
  std::vector<node_id, default_init_allocator<node_id>> order;  // nodes sorted by cell (stable)

  /// With xs and ys (n entries each), also writes the coordinates in slot order (xs[k] is the x of
  /// order[k]) in the same scatter pass, which saves a random gather of the points afterwards.
  cell_grid(std::span<const point> pts, double cell, double* xs = nullptr, double* ys = nullptr) {
    const std::size_t n = pts.size();
    if (n == 0) { start.assign(2, 0); return; }
    double x1 = pts[0].x(), y1 = pts[0].y();
    x0 = x1; y0 = y1;
    for (const auto& p : pts) {
      x0 = std::min(x0, p.x()); y0 = std::min(y0, p.y());
      x1 = std::max(x1, p.x()); y1 = std::max(y1, p.y());
    }
    side = cell;
    const double max_cells = 2.0 * double(n) + 16.0;
    auto count = [&](double s) { return (std::floor((x1 - x0) / s) + 1) * (std::floor((y1 - y0) / s) + 1); };
    while (count(side) > max_cells) side *= 1.5;
    nx = static_cast<std::int64_t>(std::floor((x1 - x0) / side)) + 1;
    ny = static_cast<std::int64_t>(std::floor((y1 - y0) / side)) + 1;
    start.assign(static_cast<std::size_t>(nx * ny) + 1, 0);
    std::vector<std::uint32_t, default_init_allocator<std::uint32_t>> cell_of(n);
    for (std::size_t i = 0; i < n; ++i) {
      cell_of[i] = static_cast<std::uint32_t>(cell_index(pts[i]));
      ++start[cell_of[i] + 1];
    }
    for (std::size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
    order.resize(n);
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    if (xs && ys) {
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t k = fill[cell_of[i]]++;
        order[k] = static_cast<node_id>(i);
        xs[k] = pts[i].x(), ys[k] = pts[i].y();
      }
    } else {
      for (std::size_t i = 0; i < n; ++i) order[fill[cell_of[i]]++] = static_cast<node_id>(i);
    }
  }

  std::int64_t cx(double x) const { return std::min<std::int64_t>(nx - 1, static_cast<std::int64_t>((x - x0) / side)); }
  std::int64_t cy(double y) const { return std::min<std::int64_t>(ny - 1, static_cast<std::int64_t>((y - y0) / side)); }
  std::int64_t cell_index(const point& p) const { return cy(p.y()) * nx + cx(p.x()); }

  /// Calls f(j) for every node j in the 3×3 block of cells around p's cell (candidates only).
  template <class F>
  void for_each_candidate(const point& p, F&& f) const {
    const std::int64_t ix = cx(p.x()), iy = cy(p.y());
    for (std::int64_t y = std::max<std::int64_t>(0, iy - 1); y <= std::min(ny - 1, iy + 1); ++y) {
      const std::int64_t row = y * nx;
      const auto b = start[static_cast<std::size_t>(row + std::max<std::int64_t>(0, ix - 1))];
      const auto e = start[static_cast<std::size_t>(row + std::min(nx - 1, ix + 1)) + 1];
      for (auto k = b; k < e; ++k) f(order[k]);
    }
  }
};

}  // namespace detail

/// Relative slack on the radius test: |p - q|² <= rc² (1 + 1e-9). Decision: lattice deployments put
/// neighbours at exactly r_c (the seed's equilateral-triangle network, Ch. 7), where rounding of the
/// coordinates would otherwise drop about half of the edges; 1e-9 is far below any physical precision.
inline constexpr double unit_disk_slack = 1e-9;

namespace detail {
/// Builds unit-disk graphs for unit_disk_graph and spatial_unit_disk_graph (the graph's friend).
struct graph_builder {
  /// Checks the radius and every coordinate; returns r_c² with the slack.
  static double checked_radius(std::span<const point> pts, double rc, const char* who) {
    if (!(rc > 0) || !std::isfinite(rc)) throw std::invalid_argument(std::string(who) + ": rc must be finite and > 0");
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (!is_finite(pts[i])) throw std::invalid_argument(std::string(who) + ": node " + std::to_string(i) + " has a non-finite coordinate");
    check_graph_size(pts.size(), who);
    return rc * rc * (1 + unit_disk_slack);
  }

  using coordinates = std::vector<double, default_init_allocator<double>>;

  /// The candidates of cell c's points: for each of the <= 3 rows of its 3×3 block of cells, the slots
  /// [runs[i], runs[i + 1]) (contiguous: cells are in row-major slot order). Returns the number of
  /// entries written (two per row).
  [[gnu::always_inline]] static int block_runs(const cell_grid& grid, std::uint32_t c, std::uint32_t (&runs)[6]) {
    const std::int64_t cy = std::int64_t(c) / grid.nx, cx = std::int64_t(c) % grid.nx;
    const std::int64_t x0 = std::max<std::int64_t>(0, cx - 1), x1 = std::min(grid.nx - 1, cx + 1);
    int nr = 0;
    for (std::int64_t y = std::max<std::int64_t>(0, cy - 1); y <= std::min(grid.ny - 1, cy + 1); ++y) {
      runs[nr++] = grid.start[static_cast<std::size_t>(y * grid.nx + x0)];
      runs[nr++] = grid.start[static_cast<std::size_t>(y * grid.nx + x1) + 1];
    }
    return nr;
  }
  /// How many points of the candidate runs lie within r_c of slot k (k itself included): branch-free.
  [[gnu::always_inline]] static std::uint32_t within(const coordinates& xs, const coordinates& ys, double r2, std::uint32_t k,
                                                     const std::uint32_t* runs, int nr) {
    const double px = xs[k], py = ys[k];
    std::uint32_t d = 0;
    for (int r = 0; r < nr; r += 2)
      for (std::uint32_t j = runs[r], end = runs[r + 1]; j < end; ++j) {
        const double dx = xs[j] - px, dy = ys[j] - py;
        d += (dx * dx + dy * dy <= r2);
      }
    return d;
  }
  /// Writes the d ids of `scratch` to first[0, d) in ascending order (insertion sort: lists are ~10 long
  /// and nearly sorted).
  [[gnu::always_inline]] static void sorted_into(const node_id* scratch, std::size_t d, node_id* first) {
    for (std::size_t i = 0; i < d; ++i) {
      const node_id v = scratch[i];
      std::size_t p = i;
      for (; p > 0 && first[p - 1] > v; --p) first[p] = first[p - 1];
      first[p] = v;
    }
  }
  /// The graph over `grid`'s points (xs, ys in the grid's slot order), visiting the non-empty cells
  /// in the order `cells` lists them (row-major indices) and naming the point in slot k `id[k]`.
  /// Expected O(n) for a bounded density: every candidate scan of a 3×3 block is three contiguous runs
  /// of slots. Pass 1 counts degrees branch-free; pass 2 appends branch-free into a scratch run (every
  /// candidate is written, the cursor advances only on a hit), then insertion-sorts it into place.
  static graph build(const cell_grid& grid, const coordinates& xs, const coordinates& ys, double r2,
                     std::span<const std::uint32_t> cells, std::span<const node_id> id) {
    const std::size_t n = xs.size();
    graph g;
    g.offsets_.assign(n + 1, 0);
    if (n == 0) return g;
    const auto sweep = [&](auto&& per_point) {
      for (const std::uint32_t c : cells) {
        std::uint32_t runs[6];
        const int nr = block_runs(grid, c, runs);
        for (std::uint32_t k = grid.start[c]; k < grid.start[c + 1]; ++k) per_point(k, runs, nr);
      }
    };
    sweep([&](std::uint32_t k, const std::uint32_t* runs, int nr) {
      g.offsets_[id[k] + 1] = within(xs, ys, r2, k, runs, nr) - 1;  // the point itself is always counted
    });
    degrees_to_offsets(g.offsets_, "unit_disk_graph");
    g.adjacency_.resize(g.offsets_[n]);
    std::vector<node_id> scratch;
    sweep([&](std::uint32_t k, const std::uint32_t* runs, int nr) {
      const double px = xs[k], py = ys[k];
      std::size_t cand = 0;
      for (int r = 0; r < nr; r += 2) cand += runs[r + 1] - runs[r];
      if (scratch.size() < cand) scratch.resize(2 * cand);
      node_id* out = scratch.data();
      for (int r = 0; r < nr; r += 2)
        for (std::uint32_t j = runs[r], end = runs[r + 1]; j < end; ++j) {
          const double dx = xs[j] - px, dy = ys[j] - py;
          *out = id[j];
          out += (dx * dx + dy * dy <= r2) & (j != k);
        }
      sorted_into(scratch.data(), static_cast<std::size_t>(out - scratch.data()), g.adjacency_.data() + g.offsets_[id[k]]);
    });
    return g;
  }

  /// The same graph in one pass, when visiting `cells` in order meets the ids 0, 1, 2, … in order (the
  /// spatial numbering): each list is appended where the previous one ended, so distances are computed
  /// once, not twice. The adjacency array is sized to an upper bound (each point's candidates), whose
  /// pages are not touched beyond what is written.
  static graph build_in_id_order(const cell_grid& grid, const coordinates& xs, const coordinates& ys, double r2,
                                 std::span<const std::uint32_t> cells, std::span<const node_id> id, std::uint64_t candidate_bound) {
    const std::size_t n = xs.size();
    graph g;
    g.offsets_.assign(n + 1, 0);
    if (n == 0) return g;
    // The bound can be ~3× the entries; when it alone breaks a limit, count exactly first (a pass without
    // writes), so that a graph is refused before anything is allocated, never after filling memory.
    std::uint64_t cap = candidate_bound;
    if (cap > std::numeric_limits<std::uint32_t>::max() || !(4.0 * double(cap) <= memory_limit_bytes())) {
      cap = 0;
      for (const std::uint32_t c : cells) {
        std::uint32_t runs[6];
        const int nr = block_runs(grid, c, runs);
        for (std::uint32_t k = grid.start[c]; k < grid.start[c + 1]; ++k) cap += within(xs, ys, r2, k, runs, nr) - 1;
      }
    }
    if (cap > std::numeric_limits<std::uint32_t>::max())
      throw std::length_error("unit_disk_graph: more than 4 294 967 295 neighbour-list entries (" + std::to_string(n) +
                              " nodes); wsan's graphs index them with 32 bits — use a smaller radius or fewer nodes");
    require_memory<std::length_error>("unit_disk_graph: " + std::to_string(cap) + " neighbour-list entries (" + std::to_string(n) + " nodes)", 4.0 * double(cap));
    g.adjacency_.resize(static_cast<std::size_t>(cap));
    std::uint64_t used = 0;
    std::vector<node_id> scratch;
    node_id expect = 0;
    for (const std::uint32_t c : cells) {
      std::uint32_t runs[6];
      const int nr = block_runs(grid, c, runs);
      std::size_t cand = 0;
      for (int r = 0; r < nr; r += 2) cand += runs[r + 1] - runs[r];
      if (scratch.size() < cand) scratch.resize(2 * cand);
      for (std::uint32_t k = grid.start[c]; k < grid.start[c + 1]; ++k) {
        if (id[k] != expect++) throw std::logic_error("unit_disk_graph: ids not met in order");
        const double px = xs[k], py = ys[k];
        node_id* out = scratch.data();
        for (int r = 0; r < nr; r += 2)
          for (std::uint32_t j = runs[r], end = runs[r + 1]; j < end; ++j) {
            const double dx = xs[j] - px, dy = ys[j] - py;
            *out = id[j];
            out += (dx * dx + dy * dy <= r2) & (j != k);
          }
        const std::size_t d = static_cast<std::size_t>(out - scratch.data());
        if (used + d > cap) throw std::logic_error("unit_disk_graph: the adjacency bound was exceeded");  // cap bounds every list
        sorted_into(scratch.data(), d, g.adjacency_.data() + used);
        used += d;
        g.offsets_[id[k] + 1] = static_cast<std::uint32_t>(used);
      }
    }
    g.adjacency_.resize(static_cast<std::size_t>(used));
    return g;
  }
};
}  // namespace detail

/// Unit-disk graph of `pts` with radius rc (> 0, finite): edge iff distance <= rc (see unit_disk_slack);
/// node i is pts[i]. Expected O(n) time for a bounded density (spatial hashing with cell rc; never all
/// pairs): points are bucketed by cell with a counting sort and copied in cell order (structure of
/// arrays). Neighbour lists come out sorted. Fastest on points already in spatial order (see
/// spatial_unit_disk_graph for points in any order). Throws std::invalid_argument on a bad radius or
/// coordinate.
inline graph unit_disk_graph(std::span<const point> pts, double rc) {
  const double r2 = detail::graph_builder::checked_radius(pts, rc, "unit_disk_graph");
  const std::size_t n = pts.size();
  if (n == 0) return graph{};
  detail::graph_builder::coordinates xs(n), ys(n);
  const detail::cell_grid grid(pts, rc, xs.data(), ys.data());
  std::vector<std::uint32_t> cells;
  cells.reserve(grid.start.size() - 1);
  for (std::uint32_t c = 0; c + 1 < grid.start.size(); ++c)
    if (grid.start[c + 1] > grid.start[c]) cells.push_back(c);
  return detail::graph_builder::build(grid, xs, ys, r2, cells, grid.order);
}

/// Reference O(n²) unit-disk graph, for tests only.
inline graph unit_disk_graph_all_pairs(std::span<const point> pts, double rc) {
  std::vector<std::pair<node_id, node_id>> e;
  for (node_id i = 0; i < pts.size(); ++i)
    for (node_id j = i + 1; j < pts.size(); ++j)
      if (distance_squared(pts[i], pts[j]) <= rc * rc * (1 + unit_disk_slack)) e.emplace_back(i, j);
  return graph::from_edges(pts.size(), e);
}

namespace detail {
/// Index of cell (x, y) along a Hilbert curve over a 2^bits × 2^bits grid (the classic rotate-and-flip walk).
inline std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y, unsigned bits) noexcept {
  std::uint64_t d = 0;
  for (std::uint32_t s = bits ? (std::uint32_t{1} << (bits - 1)) : 0; s > 0; s >>= 1) {
    const std::uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += std::uint64_t(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) { x = s - 1 - (x & (s - 1)); y = s - 1 - (y & (s - 1)); }
      std::swap(x, y);
    }
    x &= s - 1; y &= s - 1;
  }
  return d;
}
}  // namespace detail

/// A permutation `perm` (perm[new] = old) that numbers nodes in spatial order: cells of side `cell` in
/// Hilbert-curve order, ties by old id. Decision: Hilbert rather than row-by-row order because a BFS
/// wavefront then visits mostly nearby ids in both axes (Algorithm 1 is ~1.5× faster at 10^6 nodes, see
/// bench). O(n log n).
inline std::vector<node_id> spatial_order(std::span<const point> pts, double cell) {
  const detail::cell_grid grid(pts, cell);
  unsigned bits = 0;
  while ((std::int64_t{1} << bits) < std::max(grid.nx, grid.ny)) ++bits;
  std::vector<std::pair<std::uint64_t, node_id>> key(pts.size());
  for (node_id i = 0; i < pts.size(); ++i)
    key[i] = {detail::hilbert_index(static_cast<std::uint32_t>(grid.cx(pts[i].x())),
                                    static_cast<std::uint32_t>(grid.cy(pts[i].y())), bits), i};
  std::sort(key.begin(), key.end());
  std::vector<node_id> perm(pts.size());
  for (std::size_t i = 0; i < key.size(); ++i) perm[i] = key[i].second;
  return perm;
}

/// A unit-disk graph whose nodes are numbered in spatial order (see spatial_unit_disk_graph).
struct spatial_graph {
  graph g;                       ///< node k is the input point old_id[k]
  std::vector<node_id> old_id;   ///< new id -> index of the point in the input
  std::vector<point> positions;  ///< positions[k] = the input's point old_id[k]
};

/// The unit-disk graph of points in any order, with nodes renumbered along a Hilbert curve over cells
/// of side r_c (ties by input index), in one pass of the builder: the cell bucketing the builder does
/// anyway is the renumbering, so spatial numbering costs a sort of the cells, not of the points. Edges
/// are exactly those of unit_disk_graph(pts, rc) renamed by old_id. Decision: cells of side r_c rather
/// than deploy_uniform's 2·sqrt(area/n) (that numbering is kept for every existing scenario; the two
/// differ). Throws std::invalid_argument on a bad radius or coordinate.
inline spatial_graph spatial_unit_disk_graph(std::span<const point> pts, double rc) {
  const double r2 = detail::graph_builder::checked_radius(pts, rc, "spatial_unit_disk_graph");
  const std::size_t n = pts.size();
  spatial_graph out;
  if (n == 0) return out;
  detail::graph_builder::coordinates xs(n), ys(n);
  const detail::cell_grid grid(pts, rc, xs.data(), ys.data());
  unsigned bits = 0;
  while ((std::int64_t{1} << bits) < std::max(grid.nx, grid.ny)) ++bits;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> key;  // (Hilbert index, cell) of non-empty cells
  key.reserve(grid.start.size() - 1);
  for (std::uint32_t c = 0; c + 1 < grid.start.size(); ++c)
    if (grid.start[c + 1] > grid.start[c])
      key.emplace_back(detail::hilbert_index(static_cast<std::uint32_t>(std::int64_t(c) % grid.nx), static_cast<std::uint32_t>(std::int64_t(c) / grid.nx), bits), c);
  std::sort(key.begin(), key.end());
  std::vector<std::uint32_t> cells(key.size());
  std::vector<node_id, detail::default_init_allocator<node_id>> id(n);  // grid slot -> new id
  out.old_id.reserve(n);
  out.positions.reserve(n);
  node_id next = 0;
  std::uint64_t bound = 0;  // candidates over all points: an upper bound on the adjacency entries
  for (std::size_t i = 0; i < key.size(); ++i) {
    const std::uint32_t c = key[i].second;
    cells[i] = c;
    std::uint32_t runs[6];
    const int nr = detail::graph_builder::block_runs(grid, c, runs);
    std::uint64_t cand = 0;
    for (int r = 0; r < nr; r += 2) cand += runs[r + 1] - runs[r];
    bound += (grid.start[c + 1] - grid.start[c]) * (cand - 1);
    for (std::uint32_t k = grid.start[c]; k < grid.start[c + 1]; ++k) {
      id[k] = next++;
      out.old_id.push_back(grid.order[k]);
      out.positions.emplace_back(xs[k], ys[k]);
    }
  }
  out.g = detail::graph_builder::build_in_id_order(grid, xs, ys, r2, cells, id, bound);
  return out;
}

/// The path 0–1–…–(n−1).
inline graph path_graph(std::size_t n) {
  std::vector<std::pair<node_id, node_id>> e;
  for (node_id i = 0; i + 1 < n; ++i) e.emplace_back(i, i + 1);
  return graph::from_edges(n, e);
}
/// The cycle 0–1–…–(n−1)–0; n >= 3.
inline graph cycle_graph(std::size_t n) {
  if (n < 3) throw std::invalid_argument("cycle_graph: a cycle needs at least 3 nodes, got " + std::to_string(n));
  std::vector<std::pair<node_id, node_id>> e;
  for (node_id i = 0; i < n; ++i) e.emplace_back(i, node_id((i + 1) % n));
  return graph::from_edges(n, e);
}
/// K_n.
inline graph complete_graph(std::size_t n) {
  std::vector<std::pair<node_id, node_id>> e;
  for (node_id i = 0; i < n; ++i)
    for (node_id j = i + 1; j < n; ++j) e.emplace_back(i, j);
  return graph::from_edges(n, e);
}

/// The w×h grid: node (x, y) has id y·w + x and is joined to its right and lower neighbours.
inline graph grid_graph(std::size_t w, std::size_t h) {
  std::vector<std::pair<node_id, node_id>> e;
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      const node_id v = node_id(y * w + x);
      if (x + 1 < w) e.emplace_back(v, v + 1);
      if (y + 1 < h) e.emplace_back(v, node_id(v + w));
    }
  return graph::from_edges(w * h, e);
}
/// The star: node 0 joined to each of nodes 1..n−1.
inline graph star_graph(std::size_t n) {
  std::vector<std::pair<node_id, node_id>> e;
  for (node_id v = 1; v < n; ++v) e.emplace_back(0, v);
  return graph::from_edges(n, e);
}

/// The largest hop distance between two nodes of the same component of the subgraph induced by
/// `members` (all nodes when empty): the diameter of a connected graph, or the largest cluster
/// diameter. O(k·(n + m)) for k members (one BFS per member).
inline std::uint32_t hop_diameter(const graph& g, std::span<const char> members = {}) {
  const std::size_t n = g.num_nodes();
  auto in = [&](node_id v) { return members.empty() || (v < members.size() && members[v]); };
  constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> dist(n, none);
  std::vector<node_id> queue, touched;
  std::uint32_t d = 0;
  for (node_id s = 0; s < n; ++s) {
    if (!in(s)) continue;
    for (node_id v : touched) dist[v] = none;
    touched.assign(1, s);
    queue.assign(1, s);
    dist[s] = 0;
    for (std::size_t i = 0; i < queue.size(); ++i)
      for (node_id u : g.neighbours(queue[i]))
        if (in(u) && dist[u] == none) {
          dist[u] = dist[queue[i]] + 1;
          d = std::max(d, dist[u]);
          queue.push_back(u);
          touched.push_back(u);
        }
  }
  return d;
}

/// Connected components: comp[v] in 0..k-1, numbered by smallest member. Returns k.
inline std::size_t connected_components(const graph& g, std::vector<std::uint32_t>& comp) {
  const std::size_t n = g.num_nodes();
  comp.assign(n, std::numeric_limits<std::uint32_t>::max());
  std::vector<node_id> stack;
  std::uint32_t k = 0;
  for (node_id s = 0; s < n; ++s) {
    if (comp[s] != std::numeric_limits<std::uint32_t>::max()) continue;
    comp[s] = k;
    stack.push_back(s);
    while (!stack.empty()) {
      node_id u = stack.back();
      stack.pop_back();
      for (node_id v : g.neighbours(u))
        if (comp[v] == std::numeric_limits<std::uint32_t>::max()) { comp[v] = k; stack.push_back(v); }
    }
    ++k;
  }
  return k;
}

/// The connected components of the subgraph induced by the members (member[v] != 0), each sorted,
/// listed by smallest member: the event clusters of Algorithm 6.
inline std::vector<std::vector<node_id>> member_components(const graph& g, std::span<const char> member) {
  std::vector<std::vector<node_id>> out;
  std::vector<char> seen(g.num_nodes(), 0);
  auto in = [&](node_id v) { return v < member.size() && member[v]; };
  for (node_id s = 0; s < g.num_nodes(); ++s) {
    if (!in(s) || seen[s]) continue;
    std::vector<node_id> c{s};
    seen[s] = 1;
    for (std::size_t i = 0; i < c.size(); ++i)
      for (node_id u : g.neighbours(c[i]))
        if (in(u) && !seen[u]) seen[u] = 1, c.push_back(u);
    std::sort(c.begin(), c.end());
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace wsan
