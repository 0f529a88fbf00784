// wsan/multi/task_allocation.hpp — many UGVs, many tasks (dissertation §3, Eq. 3.5–3.7; §4.2.3): the exact
// one-shot allocation of the ILP, by exhaustive search for small instances (the GLPK solver is in
// wsan/multi/glpk_allocation.hpp), and the exact minimum total travel when UGVs serve tasks in sequence
// (subset dynamic programming), the true optimum to compare greedy and genetic allocators against.
//
// Eq. 3.5–3.7: choose α_ij ∈ {0, 1} maximising Σ α_ij C_ij w_j subject to Σ_j α_ij ≥ 1 for every UGV i
// and Σ_i α_ij = 1 for every task j (M ≥ N tasks), with C_ij = 1/d_ij, d_ij the hop distance.
// Decisions:
// - d_ij = 0 (the UGV's node is in the task's cluster) is read as 1/2, so that such a task is worth the
//   most without an infinite utility.
// - The variables are binary: "non-negative integers" with Σ_i α_ij = 1 forces them to {0, 1} anyway.
#pragma once

#include <algorithm>  // std::max, std::min, std::all_of, std::reverse
#include <cstdint>    // std::uint32_t
#include <limits>     // std::numeric_limits
#include <stdexcept>  // std::invalid_argument
#include <string>     // std::to_string
#include <vector>     // std::vector

#include "wsan/core/geometry.hpp"  // point, for callers that build distance matrices

namespace wsan {

/// N UGVs, M tasks: d[i][j] the hop distance from UGV i to task j, w[j] the task's weight (e.g. the
/// number of nodes of its cluster).
struct allocation_instance {
  std::vector<std::vector<double>> d;
  std::vector<double> w;

  std::size_t ugvs() const { return d.size(); }
  std::size_t tasks() const { return w.size(); }
  void validate() const {
    if (d.empty()) throw std::invalid_argument("allocation: no UGV");
    if (tasks() < ugvs()) throw std::invalid_argument("allocation: Eq. 3.6 needs M >= N tasks, got " + std::to_string(tasks()) + " < " + std::to_string(ugvs()));
    for (const auto& row : d) {
      if (row.size() != tasks()) throw std::invalid_argument("allocation: every UGV needs a distance to every task");
      for (double x : row)
        if (!(x >= 0) || !(x < 1e300)) throw std::invalid_argument("allocation: distances must be finite and >= 0");
    }
    for (double x : w)
      if (!(x >= 0) || !(x < 1e300)) throw std::invalid_argument("allocation: weights must be finite and >= 0");
  }
  /// C_ij of Eq. 3.7.
  double utility(std::size_t i, std::size_t j) const { return 1.0 / std::max(d[i][j], 0.5); }
};

struct allocation {
  std::vector<std::size_t> ugv_of;  ///< ugv_of[j]: the UGV that takes task j
  double value = 0;                 ///< Eq. 3.5
};

/// Eq. 3.5 for an assignment.
inline double allocation_value(const allocation_instance& in, const std::vector<std::size_t>& ugv_of) {
  double v = 0;
  for (std::size_t j = 0; j < ugv_of.size(); ++j) v += in.utility(ugv_of[j], j) * in.w[j];
  return v;
}

/// The ILP's optimum by exhaustive search over the N^M assignments that give every UGV a task. For
/// checking solvers on small instances (N^M <= 10^7).
inline allocation exact_allocation_brute_force(const allocation_instance& in) {
  in.validate();
  const std::size_t n = in.ugvs(), m = in.tasks();
  double states = 1;
  for (std::size_t j = 0; j < m; ++j) states *= double(n);
  if (states > 1e7) throw std::invalid_argument("allocation: too large for exhaustive search");
  std::vector<std::size_t> cur(m, 0);
  allocation best;
  best.value = -1;
  for (;;) {
    std::vector<char> used(n, 0);
    for (std::size_t j = 0; j < m; ++j) used[cur[j]] = 1;
    if (std::all_of(used.begin(), used.end(), [](char c) { return c != 0; })) {
      const double v = allocation_value(in, cur);
      if (v > best.value + 1e-12) best = {cur, v};
    }
    std::size_t k = 0;
    while (k < m && ++cur[k] == n) cur[k++] = 0;
    if (k == m) break;
  }
  return best;
}

/// Sequential service: UGV r starts at its own point and serves an ordered subset of the tasks (an open
/// path); every task is served once. start[r][j]: travel from UGV r's start to task j; between[i][j]:
/// from task i to task j. Returns the minimum total travel (optionally some UGVs idle), by one Held–Karp
/// per UGV (f_r(T) for every subset T) and a subset-partition DP, O(N·3^M + N·2^M·M²). M <= 16.
struct sequential_plan {
  double total = 0;
  std::vector<std::vector<std::size_t>> routes;  ///< per UGV, its tasks in order
};
inline sequential_plan exact_sequential_service(const std::vector<std::vector<double>>& start, const std::vector<std::vector<double>>& between) {
  const std::size_t n = start.size(), m = between.size();
  if (n == 0) throw std::invalid_argument("sequential service: no UGV");
  if (m > 16) throw std::invalid_argument("sequential service: at most 16 tasks, got " + std::to_string(m));
  for (const auto& row : start)
    if (row.size() != m) throw std::invalid_argument("sequential service: every UGV needs a distance to every task");
  for (const auto& row : between)
    if (row.size() != m) throw std::invalid_argument("sequential service: the task distance matrix must be square");
  const std::size_t full = std::size_t{1} << m;
  const double inf = std::numeric_limits<double>::infinity();
  // f[r][T] and the Held–Karp tables to rebuild routes.
  std::vector<std::vector<double>> f(n, std::vector<double>(full, inf));
  std::vector<std::vector<double>> dp(n, std::vector<double>(full * std::max<std::size_t>(m, 1), inf));
  std::vector<std::vector<std::uint8_t>> par(n, std::vector<std::uint8_t>(full * std::max<std::size_t>(m, 1), 0xFF));
  for (std::size_t r = 0; r < n; ++r) {
    f[r][0] = 0;
    auto& D = dp[r];
    auto& Pt = par[r];
    for (std::size_t j = 0; j < m; ++j) D[(std::size_t{1} << j) * m + j] = start[r][j];
    for (std::size_t S = 1; S < full; ++S)
      for (std::size_t j = 0; j < m; ++j) {
        if (!(S >> j & 1)) continue;
        const double c = D[S * m + j];
        if (c == inf) continue;
        f[r][S] = std::min(f[r][S], c);
        for (std::size_t k = 0; k < m; ++k) {
          if (S >> k & 1) continue;
          const std::size_t T = S | (std::size_t{1} << k);
          if (c + between[j][k] < D[T * m + k]) { D[T * m + k] = c + between[j][k]; Pt[T * m + k] = std::uint8_t(j); }
        }
      }
  }
  // g[k][S]: UGVs 0..k-1 serve exactly S.
  std::vector<std::vector<double>> g(n + 1, std::vector<double>(full, inf));
  std::vector<std::vector<std::size_t>> pick(n + 1, std::vector<std::size_t>(full, 0));
  g[0][0] = 0;
  for (std::size_t k = 1; k <= n; ++k)
    for (std::size_t S = 0; S < full; ++S)
      for (std::size_t T = S;; T = (T - 1) & S) {  // T: UGV k-1's share
        const double c = g[k - 1][S & ~T] + f[k - 1][T];
        if (c < g[k][S]) { g[k][S] = c; pick[k][S] = T; }
        if (T == 0) break;
      }
  sequential_plan plan;
  plan.total = g[n][full - 1];
  plan.routes.assign(n, {});
  std::size_t S = full - 1;
  for (std::size_t k = n; k >= 1; --k) {
    const std::size_t T = pick[k][S];
    S &= ~T;
    if (T == 0) continue;
    const std::size_t r = k - 1;
    std::size_t last = 0;
    for (std::size_t j = 0; j < m; ++j)
      if ((T >> j & 1) && dp[r][T * m + j] == f[r][T]) { last = j; break; }
    std::vector<std::size_t> route;
    std::size_t U = T, j = last;
    while (true) {
      route.push_back(j);
      const std::uint8_t p = par[r][U * m + j];
      U &= ~(std::size_t{1} << j);
      if (U == 0) break;
      j = p;
    }
    std::reverse(route.begin(), route.end());
    plan.routes[r] = route;
  }
  return plan;
}

}  // namespace wsan
