// apps/replay.hpp — a counterexample file of `wsan explore levels`, read and replayed step by step
// through the explorer (shared by `wsan replay` and `wsan view`).
#pragma once

#include <string>
#include <vector>

#include "wsan/levels/level_assignment.hpp"
#include "wsan/run/explorer.hpp"
#include "wsan/core/scenario.hpp"

namespace wsan::cli {

struct replayed_counterexample {
  explore_options options;
  std::string scenario;                    ///< the scenario path saved in the file (or the override)
  std::string saved_fingerprint;           ///< empty when the file has none
  std::vector<std::string> steps;          ///< each step, described
  std::vector<explorer<level_assignment_program>::action> actions;  ///< each step
  std::vector<global_state<level_assignment_program>> states;  ///< the initial state, then one per step
};

/// Reads `file` and replays it on `w` (or on the file's own scenario when `w` is null). Throws
/// std::runtime_error naming the file and the step that is malformed or not enabled.
replayed_counterexample replay_counterexample(const std::string& file, const world* w, const std::string& scenario_override = "");

}  // namespace wsan::cli
