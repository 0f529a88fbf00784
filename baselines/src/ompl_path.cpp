// The only translation unit that includes OMPL (see wsan_baselines/ompl_path.hpp).
#include "wsan_baselines/ompl_path.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

namespace wsan::baselines {

namespace {
namespace ob = ompl::base;
namespace og = ompl::geometric;

point to_point(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return point(v->values[0], v->values[1]);
}

/// Exact motion checking for a point among convex polygons (segment_enters), instead of OMPL's
/// discretised checks: a path OMPL returns never cuts an obstacle's corner.
class exact_motion_validator : public ob::MotionValidator {
public:
  exact_motion_validator(const ob::SpaceInformationPtr& si, std::span<const convex_polygon> obstacles)
      : ob::MotionValidator(si), obstacles_(obstacles) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    if (!si_->isValid(b)) { ++invalid_; return false; }
    const point pa = to_point(a), pb = to_point(b);
    for (const auto& o : obstacles_)
      if (segment_enters(o, pa, pb)) { ++invalid_; return false; }
    ++valid_;
    return true;
  }
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(a, b)) return true;
    if (last_valid.first != nullptr) si_->copyState(last_valid.first, a);  // conservative: the start of the motion
    last_valid.second = 0;
    return false;
  }

private:
  std::span<const convex_polygon> obstacles_;
};

// Seeded runs (ompl_path_options::seed != 0). OMPL gives every RNG a seed from one process-wide generator,
// so a planner's result depended on how many RNGs the process had made before (two identical report runs
// gave worst excesses of 2.71 % and 9.73 %). Every generator RRT* consults is given the run's own seed
// instead: the state sampler's, the planner's (goal bias) and the path simplifier's; and the default
// nearest-neighbour structure (GNAT, whose pivot selection draws from its own unseeded generator) is
// replaced by the exact linear one, which draws nothing. Then a run is a function of its inputs and seed.
struct seeded_sampler : ob::RealVectorStateSampler {
  seeded_sampler(const ob::StateSpace* space, std::uint32_t seed) : ob::RealVectorStateSampler(space) { rng_.setLocalSeed(seed); }
};
struct seeded_rrtstar : og::RRTstar {
  seeded_rrtstar(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::RRTstar(si) {
    rng_.setLocalSeed(seed);
    nn_ = std::make_shared<ompl::NearestNeighborsLinear<Motion*>>();  // setup() keeps a structure that is already set
  }
};
struct seeded_simplifier : og::PathSimplifier {
  seeded_simplifier(const ob::SpaceInformationPtr& si, const ob::GoalPtr& goal, const ob::OptimizationObjectivePtr& obj, std::uint32_t seed)
      : og::PathSimplifier(si, goal, obj) {
    rng_.setLocalSeed(seed);
  }
};
/// A 32-bit seed for OMPL (its RNG takes std::uint_fast32_t) from a 64-bit one, never 0.
std::uint32_t ompl_seed(std::uint64_t seed) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  const auto s = std::uint32_t(z ^ (z >> 31));
  return s ? s : 1;
}
}  // namespace

void ompl_path_options::validate() const {
  if (planner != "rrtstar" && planner != "prmstar" && planner != "bitstar")
    throw std::invalid_argument("ompl: planner must be rrtstar, prmstar or bitstar, got \"" + planner + "\"");
  if (iterations == 0) throw std::invalid_argument("ompl: iterations must be >= 1");
  if (seed != 0 && planner != "rrtstar") throw std::invalid_argument("ompl: a seed is supported for rrtstar only (" + planner + " draws from OMPL's process-wide generator)");
  if (!(max_seconds > 0) || !std::isfinite(max_seconds)) throw std::invalid_argument("ompl: max_seconds must be finite and > 0");
}

ompl_path_result ompl_shortest_path(rectangle field, std::span<const convex_polygon> obstacles, point start, point goal,
                                    const ompl_path_options& o) {
  o.validate();
  if (!(field.area() > 0)) throw std::invalid_argument("ompl: the field has no area");
  for (const auto& [p, what] : {std::pair{start, "start"}, std::pair{goal, "goal"}}) {
    if (!field.contains(p)) throw std::invalid_argument(std::string("ompl: the ") + what + " lies outside the field");
    if (inside_any(obstacles, p)) throw std::invalid_argument(std::string("ompl: the ") + what + " lies inside an obstacle");
  }
  static std::once_flag quiet;
  std::call_once(quiet, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
  const auto t0 = std::chrono::steady_clock::now();
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, field.x0), bounds.setHigh(0, field.x1);
  bounds.setLow(1, field.y0), bounds.setHigh(1, field.y1);
  space->setBounds(bounds);
  const std::uint32_t seed = o.seed ? ompl_seed(o.seed) : 0;
  if (seed) space->setStateSamplerAllocator([seed](const ob::StateSpace* sp) -> ob::StateSamplerPtr { return std::make_shared<seeded_sampler>(sp, seed); });
  og::SimpleSetup ss(space);
  const auto si = ss.getSpaceInformation();
  ss.setStateValidityChecker([space, obstacles](const ob::State* s) { return space->satisfiesBounds(s) && !inside_any(obstacles, to_point(s)); });
  si->setMotionValidator(std::make_shared<exact_motion_validator>(si, obstacles));
  ob::ScopedState<ob::RealVectorStateSpace> s(space), g(space);
  s[0] = start.x(), s[1] = start.y(), g[0] = goal.x(), g[1] = goal.y();
  ss.setStartAndGoalStates(s, g);
  ss.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  if (o.planner == "rrtstar" && seed) ss.setPlanner(std::make_shared<seeded_rrtstar>(si, seed));
  else if (o.planner == "rrtstar") ss.setPlanner(std::make_shared<og::RRTstar>(si));
  else if (o.planner == "prmstar") ss.setPlanner(std::make_shared<og::PRMstar>(si));
  else ss.setPlanner(std::make_shared<og::BITstar>(si));
  ss.setup();
  ob::IterationTerminationCondition iters(o.iterations);
  const auto ptc = ob::plannerOrTerminationCondition(iters, ob::timedPlannerTerminationCondition(o.max_seconds));
  const ob::PlannerStatus st = ss.solve(ptc);
  ompl_path_result r;
  r.planner = o.planner;
  if (st == ob::PlannerStatus::EXACT_SOLUTION && ss.haveExactSolutionPath()) {
    og::PathGeometric p = ss.getSolutionPath();
    if (o.simplify && seed) seeded_simplifier(si, ss.getProblemDefinition()->getGoal(), ss.getProblemDefinition()->getOptimizationObjective(), seed).simplifyMax(p);
    else if (o.simplify) {
      ss.simplifySolution();
      p = ss.getSolutionPath();
    }
    r.solved = true;
    r.length = p.length();
    for (unsigned i = 0; i < p.getStateCount(); ++i) r.path.push_back(to_point(p.getState(i)));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace wsan::baselines
