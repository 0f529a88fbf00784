// wsan_baselines/ompl_path.hpp — the OMPL optimal-path baseline: for a navigation trial, the shortest
// collision-free path of a point UGV from start to end in the field, among the scenario's convex
// obstacles (wsan/core/obstacles.hpp), by an asymptotically optimal OMPL planner with a path-length objective
// and a bounded number of iterations, then shortcut-simplified.
//
// OMPL is compiled into one translation unit (baselines/src/ompl_path.cpp, target wsan_baselines_ompl);
// this header does not include OMPL. Unseeded (seed 0), OMPL's samplers draw seeds from a process-wide
// generator, so runs are not bit-reproducible (../shared/reference/dependencies.md); with a seed, RRT*'s
// run depends on its inputs and the seed alone (every generator it consults is seeded; see the .cpp), and
// the wall-clock cap is the only thing left that can change a result (it does not bind at the report's
// budgets). The exact reference is visibility_shortest_path; the report states OMPL's gap to it.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "wsan/core/geometry.hpp"
#include "wsan/core/obstacles.hpp"

namespace wsan::baselines {

struct ompl_path_options {
  std::string planner = "rrtstar";  ///< rrtstar | prmstar | bitstar
  unsigned iterations = 4000;       ///< planner iterations (a deterministic budget, unlike wall-clock time)
  double max_seconds = 2.0;         ///< and a wall-clock cap, whichever comes first
  bool simplify = true;             ///< OMPL's PathSimplifier (shortcutting) after planning
  std::uint64_t seed = 0;           ///< rrtstar: != 0 makes the run reproducible from this seed; 0: OMPL's process-wide generator
  void validate() const;
};

struct ompl_path_result {
  bool solved = false;  ///< an exact solution (the path ends at the goal and is collision-free)
  double length = 0;
  std::vector<point> path;
  std::string planner;
  double seconds = 0;
};

/// The shortest path found by OMPL from `start` to `goal` inside `field`, avoiding `obstacles`.
/// Throws std::invalid_argument for bad options or a start/goal inside an obstacle or outside the field.
ompl_path_result ompl_shortest_path(rectangle field, std::span<const convex_polygon> obstacles, point start, point goal,
                                    const ompl_path_options& o = {});

}  // namespace wsan::baselines
