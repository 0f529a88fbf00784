// libFuzzer target: counterexample steps of `wsan explore levels` (wsan/levels/levels_counterexample.hpp),
// replayed through the explorer on a 5-cycle with loss and one crash allowed: a step that does not parse
// is a std::runtime_error, a step that is not enabled is skipped (as `wsan replay` refuses it); a crash,
// a sanitizer report or any other exception is a bug.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "wsan/levels/levels_counterexample.hpp"
#include "wsan/core/topology.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wsan;
  static const std::vector<std::pair<node_id, node_id>> edges{{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 0}};
  static const graph g = graph::from_edges(5, edges);
  static const level_assignment_program p(5, std::vector<node_id>{0});
  static const explorer<level_assignment_program> x = [] {
    explore_options o;
    o.lossy = true, o.max_crashes = 1, o.max_duplicates = 1;
    return explorer<level_assignment_program>(g, p, o);
  }();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const nlohmann::json::exception&) {
    return 0;
  }
  if (!j.is_object() || !j.contains("steps") || !j["steps"].is_array()) return 0;
  auto s = x.initial_state();
  std::size_t k = 0;
  for (const auto& js : j["steps"]) {
    if (k > 200) break;
    try {
      const auto a = action_from_json(js, k++);
      (void)describe(a);
      const auto enabled = x.actions(s);
      if (std::find(enabled.begin(), enabled.end(), a) != enabled.end()) s = x.apply(s, a);
      (void)action_json(a).dump();
    } catch (const std::runtime_error&) {
    }
  }
  return 0;
}
