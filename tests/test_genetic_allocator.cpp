// The genetic allocator (baselines/include/wsan_baselines/genetic_allocator.hpp): never below the exact
// optimum, reaches it on small instances, deterministic per seed, elitist, and a crippled variant (no
// generations) is measurably worse.
#include <gtest/gtest.h>

#include <iostream>

#include "wsan/core/deployment.hpp"
#include "wsan/core/random.hpp"
#include "wsan/multi/task_allocation.hpp"
#include "wsan_baselines/genetic_allocator.hpp"

using namespace wsan;
using namespace wsan::baselines;

namespace {
struct inst {
  std::vector<std::vector<double>> start, between;
};
inst random_instance(std::size_t N, std::size_t M, std::uint64_t seed) {
  rng r(seed);
  std::vector<point> ugv, task;
  for (std::size_t i = 0; i < N; ++i) ugv.push_back(uniform_point(r, 0, 100, 0, 100));
  for (std::size_t j = 0; j < M; ++j) task.push_back(uniform_point(r, 0, 100, 0, 100));
  inst in;
  in.start.assign(N, std::vector<double>(M));
  in.between.assign(M, std::vector<double>(M));
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < M; ++j) in.start[i][j] = distance(ugv[i], task[j]);
  for (std::size_t i = 0; i < M; ++i)
    for (std::size_t j = 0; j < M; ++j) in.between[i][j] = distance(task[i], task[j]);
  return in;
}
double cost_of(const inst& in, const std::vector<std::vector<std::size_t>>& routes) {
  double total = 0;
  for (std::size_t r = 0; r < routes.size(); ++r)
    for (std::size_t k = 0; k < routes[r].size(); ++k) total += k == 0 ? in.start[r][routes[r][0]] : in.between[routes[r][k - 1]][routes[r][k]];
  return total;
}
}  // namespace

TEST(GeneticAllocator, NeverBelowTheOptimumAndUsuallyOnItForSmallInstances) {
  std::size_t optimal = 0, cases = 0;
  double gap = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const std::size_t N = 1 + seed % 3, M = 4 + seed % 4;
    const auto in = random_instance(N, M, seed);
    const double opt = exact_sequential_service(in.start, in.between).total;
    const auto ga = genetic_allocation(in.start, in.between, {.generations = 300, .seed = seed});
    EXPECT_NEAR(cost_of(in, ga.routes), ga.total, 1e-9);  // the routes are what the cost says
    std::size_t served = 0;
    for (const auto& r : ga.routes) served += r.size();
    EXPECT_EQ(served, M);
    EXPECT_GE(ga.total, opt - 1e-9) << "seed " << seed;
    ++cases;
    optimal += ga.total <= opt + 1e-9;
    gap += ga.total / opt - 1;
  }
  std::cout << "[ ga ] 20 instances (N 1-3, M 4-7), 300 generations: optimal on " << optimal << ", mean gap " << gap / double(cases) << "\n";
  EXPECT_GE(optimal, 16u);
}

TEST(GeneticAllocator, DeterministicPerSeedAndElitist) {
  const auto in = random_instance(3, 12, 5);
  const auto a = genetic_allocation(in.start, in.between, {.generations = 200, .seed = 9});
  const auto b = genetic_allocation(in.start, in.between, {.generations = 200, .seed = 9});
  EXPECT_EQ(a.routes, b.routes);
  EXPECT_EQ(a.total, b.total);
  for (std::size_t g = 1; g < a.best_by_generation.size(); ++g) EXPECT_LE(a.best_by_generation[g], a.best_by_generation[g - 1]);
}

TEST(GeneticAllocator, EvolutionBeatsTheInitialPopulation) {  // the crippled variant: zero generations
  double evolved = 0, initial = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto in = random_instance(3, 12, seed);
    evolved += genetic_allocation(in.start, in.between, {.generations = 500, .seed = seed}).total;
    initial += genetic_allocation(in.start, in.between, {.generations = 0, .seed = seed}).total;
  }
  std::cout << "[ ga ] 3 UGVs / 12 tasks: initial best " << initial << ", after 500 generations " << evolved << "\n";
  EXPECT_LT(evolved, 0.8 * initial);
}

TEST(GeneticAllocator, RefusesBadParameters) {
  const auto in = random_instance(2, 3, 1);
  EXPECT_THROW(genetic_allocation(in.start, in.between, {.population = 1}), std::invalid_argument);
  EXPECT_THROW(genetic_allocation(in.start, in.between, {.tournament = 0}), std::invalid_argument);
  EXPECT_THROW(genetic_allocation(in.start, in.between, {.mutation = 2}), std::invalid_argument);
  EXPECT_THROW(genetic_allocation({}, in.between), std::invalid_argument);
  EXPECT_THROW(genetic_allocation({{1.0}}, in.between), std::invalid_argument);
}
