// task_allocation.hpp and exact/glpk_allocation.hpp: the ILP of Eq. 3.5–3.7 by GLPK against exhaustive
// search, and the exact sequential-service optimum against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "wsan/multi/glpk_allocation.hpp"
#include "wsan/core/deployment.hpp"
#include "wsan/core/random.hpp"
#include "wsan/multi/task_allocation.hpp"

using namespace wsan;

namespace {
allocation_instance random_instance(rng& r, std::size_t n, std::size_t m) {
  allocation_instance in;
  in.d.assign(n, std::vector<double>(m));
  for (auto& row : in.d)
    for (auto& x : row) x = double(r.below(12));  // hop distances, 0 included
  for (std::size_t j = 0; j < m; ++j) in.w.push_back(double(1 + r.below(6)));
  return in;
}

/// Every way to split the tasks among the UGVs and order each share.
double brute_sequential(const std::vector<std::vector<double>>& start, const std::vector<std::vector<double>>& between) {
  const std::size_t n = start.size(), m = between.size();
  std::vector<std::size_t> owner(m, 0);
  double best = std::numeric_limits<double>::infinity();
  for (;;) {
    double total = 0;
    for (std::size_t r = 0; r < n; ++r) {
      std::vector<std::size_t> mine;
      for (std::size_t j = 0; j < m; ++j)
        if (owner[j] == r) mine.push_back(j);
      if (mine.empty()) continue;
      double b = std::numeric_limits<double>::infinity();
      do {
        double c = start[r][mine[0]];
        for (std::size_t k = 1; k < mine.size(); ++k) c += between[mine[k - 1]][mine[k]];
        b = std::min(b, c);
      } while (std::next_permutation(mine.begin(), mine.end()));
      total += b;
    }
    best = std::min(best, total);
    std::size_t k = 0;
    while (k < m && ++owner[k] == n) owner[k++] = 0;
    if (k == m) break;
  }
  return best;
}
}  // namespace

TEST(TaskAllocationIlp, GlpkMatchesExhaustiveSearch) {
  rng r(2013);
  for (int trial = 0; trial < 60; ++trial) {
    const std::size_t n = 1 + r.below(3), m = n + r.below(4);
    const auto in = random_instance(r, n, m);
    const auto bf = exact_allocation_brute_force(in);
    const auto lp = exact_allocation_glpk(in);
    EXPECT_NEAR(lp.value, bf.value, 1e-9) << "trial " << trial;
    std::vector<char> used(n, 0);
    for (std::size_t u : lp.ugv_of) used.at(u) = 1;
    EXPECT_TRUE(std::all_of(used.begin(), used.end(), [](char c) { return c != 0; })) << "every UGV gets a task (Eq. 3.6)";
  }
}

TEST(TaskAllocationIlp, BadInstancesAreRejected) {
  allocation_instance in;
  in.d = {{1, 2}, {3, 4}, {5, 6}};
  in.w = {1, 1};
  EXPECT_THROW(exact_allocation_glpk(in), std::invalid_argument);  // M < N
  in.d = {{1, -2}};
  EXPECT_THROW(exact_allocation_brute_force(in), std::invalid_argument);
}

TEST(SequentialService, SubsetDynamicProgrammingMatchesBruteForce) {
  rng r(7);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t n = 1 + r.below(3), m = 1 + r.below(5);
    std::vector<point> starts, sites;
    for (std::size_t i = 0; i < n; ++i) starts.push_back(uniform_point(r, 0, 100, 0, 100));
    for (std::size_t j = 0; j < m; ++j) sites.push_back(uniform_point(r, 0, 100, 0, 100));
    std::vector<std::vector<double>> start(n, std::vector<double>(m)), between(m, std::vector<double>(m));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < m; ++j) start[i][j] = (starts[i] - sites[j]).norm();
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t j = 0; j < m; ++j) between[i][j] = (sites[i] - sites[j]).norm();
    const auto plan = exact_sequential_service(start, between);
    EXPECT_NEAR(plan.total, brute_sequential(start, between), 1e-9) << "trial " << trial;
    // The routes realise the total and serve every task once.
    double total = 0;
    std::vector<int> served(m, 0);
    for (std::size_t r2 = 0; r2 < n; ++r2) {
      const auto& route = plan.routes[r2];
      for (std::size_t k = 0; k < route.size(); ++k) {
        ++served[route[k]];
        total += k == 0 ? start[r2][route[0]] : between[route[k - 1]][route[k]];
      }
    }
    EXPECT_NEAR(total, plan.total, 1e-9);
    EXPECT_TRUE(std::all_of(served.begin(), served.end(), [](int c) { return c == 1; }));
  }
}
