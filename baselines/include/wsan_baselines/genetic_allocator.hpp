// wsan_baselines/genetic_allocator.hpp — the genetic allocator, the seed's benchmark for Fig. 7.8 ("tests 80
// samples in each iteration and runs 2000 iterations"), for sequential service: every task served once,
// each UGV an open route from its start, minimum total travel.
//
// Encoding: the two-part chromosome of Carter & Ragsdale (2006): a permutation of the M tasks and N counts
// (non-negative, summing to M); UGV r takes the next counts[r] tasks of the permutation, in order. Unlike
// one permutation with delimiters it has no redundant encodings of the same split.
// Operators (each named in the code):
// - selection: tournament of `tournament` individuals; the `elite` best are copied unchanged;
// - crossover (probability `crossover`): order crossover OX1 on the permutations, and the counts of one
//   parent or the other, chosen at random (both are valid splits);
// - mutation (each with probability `mutation`): swap two tasks, reverse a segment of the permutation
//   (inversion), move one task from one UGV's count to another's.
// Deterministic for a seed (wsan::rng).
#pragma once

#include <algorithm>  // std::sort, std::reverse, std::swap, std::min_element
#include <cstdint>    // std::uint64_t
#include <numeric>    // std::iota
#include <stdexcept>  // std::invalid_argument
#include <string>     // std::to_string
#include <vector>     // std::vector

#include "wsan/detail/memory_budget.hpp"
#include "wsan/core/random.hpp"

namespace wsan::baselines {

struct ga_options {
  std::size_t population = 80;
  std::size_t generations = 2000;
  double crossover = 0.9;
  double mutation = 0.3;
  std::size_t tournament = 2;
  std::size_t elite = 1;
  std::uint64_t seed = 1;
  void validate() const {
    if (population < 2) throw std::invalid_argument("genetic allocator: population must be >= 2");
    if (tournament < 1 || tournament > population) throw std::invalid_argument("genetic allocator: tournament must be in [1, population]");
    if (elite >= population) throw std::invalid_argument("genetic allocator: elite must be < population");
    if (!(crossover >= 0 && crossover <= 1) || !(mutation >= 0 && mutation <= 1))
      throw std::invalid_argument("genetic allocator: crossover and mutation are probabilities in [0, 1]");
  }
};

struct ga_result {
  double total = 0;
  std::vector<std::vector<std::size_t>> routes;  ///< per UGV, task indices in order
  std::vector<double> best_by_generation;        ///< the best cost after each generation (index 0: initial)
};

namespace detail {
struct chromosome {
  std::vector<std::size_t> perm;
  std::vector<std::size_t> counts;
  double cost = 0;
};
}  // namespace detail

/// start[r][j]: UGV r's start to task j; between[i][j]: task i to task j.
inline ga_result genetic_allocation(const std::vector<std::vector<double>>& start, const std::vector<std::vector<double>>& between,
                                    const ga_options& o = {}) {
  o.validate();
  const std::size_t N = start.size(), M = between.size();
  if (N == 0) throw std::invalid_argument("genetic allocator: no UGV");
  for (const auto& row : start)
    if (row.size() != M) throw std::invalid_argument("genetic allocator: every UGV needs a cost to every task");
  for (const auto& row : between)
    if (row.size() != M) throw std::invalid_argument("genetic allocator: the task cost matrix must be square");
  // two generations live at once (the current one and the next), each chromosome a permutation and counts
  ::wsan::detail::require_memory<std::invalid_argument>(
      "genetic allocator: population " + std::to_string(o.population) + " (" + std::to_string(M) + " tasks, " + std::to_string(N) + " UGVs)",
      2.0 * double(o.population) * (double(sizeof(detail::chromosome)) + double(sizeof(std::size_t)) * (double(M) + double(N))));
  rng r(o.seed);
  using detail::chromosome;
  auto evaluate = [&](chromosome& c) {
    double total = 0;
    std::size_t k = 0;
    for (std::size_t u = 0; u < N; ++u)
      for (std::size_t i = 0; i < c.counts[u]; ++i, ++k) total += i == 0 ? start[u][c.perm[k]] : between[c.perm[k - 1]][c.perm[k]];
    c.cost = total;
  };
  auto random_individual = [&] {
    chromosome c;
    c.perm.resize(M);
    std::iota(c.perm.begin(), c.perm.end(), std::size_t{0});
    for (std::size_t i = M; i > 1; --i) std::swap(c.perm[i - 1], c.perm[r.below(i)]);
    c.counts.assign(N, 0);
    for (std::size_t j = 0; j < M; ++j) ++c.counts[r.below(N)];
    evaluate(c);
    return c;
  };
  auto tournament_pick = [&](const std::vector<chromosome>& pop) -> const chromosome& {
    std::size_t best = r.below(pop.size());
    for (std::size_t k = 1; k < o.tournament; ++k) {
      const std::size_t x = r.below(pop.size());
      if (pop[x].cost < pop[best].cost) best = x;
    }
    return pop[best];
  };
  auto order_crossover = [&](const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) {  // OX1
    if (M < 2) return a;
    std::size_t i = r.below(M), j = r.below(M);
    if (i > j) std::swap(i, j);
    std::vector<std::size_t> child(M, M);
    std::vector<char> used(M, 0);
    for (std::size_t k = i; k <= j; ++k) child[k] = a[k], used[a[k]] = 1;
    std::size_t pos = (j + 1) % M;
    for (std::size_t k = 0; k < M; ++k) {
      const std::size_t g = b[(j + 1 + k) % M];
      if (used[g]) continue;
      child[pos] = g;
      used[g] = 1;
      pos = (pos + 1) % M;
    }
    return child;
  };
  auto mutate = [&](chromosome& c) {
    if (M >= 2 && r.bernoulli(o.mutation)) std::swap(c.perm[r.below(M)], c.perm[r.below(M)]);  // swap
    if (M >= 2 && r.bernoulli(o.mutation)) {                                                  // inversion
      std::size_t i = r.below(M), j = r.below(M);
      if (i > j) std::swap(i, j);
      std::reverse(c.perm.begin() + std::ptrdiff_t(i), c.perm.begin() + std::ptrdiff_t(j + 1));
    }
    if (N >= 2 && r.bernoulli(o.mutation)) {  // move one task between UGVs' counts
      const std::size_t from = r.below(N), to = r.below(N);
      if (c.counts[from] > 0 && from != to) --c.counts[from], ++c.counts[to];
    }
  };
  auto by_cost = [](const chromosome& a, const chromosome& b) { return a.cost < b.cost; };

  std::vector<chromosome> pop;
  pop.reserve(o.population);
  for (std::size_t k = 0; k < o.population; ++k) pop.push_back(random_individual());
  std::sort(pop.begin(), pop.end(), by_cost);
  ga_result res;
  res.best_by_generation.push_back(pop[0].cost);
  for (std::size_t gen = 0; gen < o.generations; ++gen) {
    std::vector<chromosome> next(pop.begin(), pop.begin() + std::ptrdiff_t(o.elite));
    while (next.size() < o.population) {
      const chromosome& a = tournament_pick(pop);
      const chromosome& b = tournament_pick(pop);
      chromosome c = a;
      if (r.bernoulli(o.crossover)) {
        c.perm = order_crossover(a.perm, b.perm);
        c.counts = r.bernoulli(0.5) ? a.counts : b.counts;
      }
      mutate(c);
      evaluate(c);
      next.push_back(std::move(c));
    }
    pop = std::move(next);
    std::sort(pop.begin(), pop.end(), by_cost);
    res.best_by_generation.push_back(pop[0].cost);
  }
  const chromosome& best = pop[0];
  res.total = best.cost;
  res.routes.assign(N, {});
  std::size_t k = 0;
  for (std::size_t u = 0; u < N; ++u)
    for (std::size_t i = 0; i < best.counts[u]; ++i) res.routes[u].push_back(best.perm[k++]);
  return res;
}

}  // namespace wsan::baselines
