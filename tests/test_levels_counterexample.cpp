// Counterexample steps of Algorithm 2 to and from JSON (wsan/levels/levels_counterexample.hpp): a real
// counterexample survives the round trip and replays to the same violating state; malformed steps are
// refused with the step and the field named.
#include <gtest/gtest.h>

#include <string>

#include "wsan/core/topology.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/levels/levels_counterexample.hpp"

namespace {
using namespace wsan;
using X = explorer<level_assignment_program>;

TEST(LevelsCounterexample, ALossyRunRoundTripsThroughJsonAndReplaysToTheSameState) {
  const graph g = cycle_graph(5);
  const std::vector<node_id> targets{0};
  const auto bfs = centralized_levels(g, targets);
  explore_options o;
  o.lossy = true, o.max_drops = 1;
  const X x(g, level_assignment_program(5, targets), o);
  const auto r = x.run({X::property::at_quiescence("levels == BFS", [&](const auto& s) { return levels_of(s.nodes) == bfs; })});
  ASSERT_EQ(r.verdict, explore_verdict::violated);  // one lost copy leaves a node too high (proofs/level_assignment.md)
  ASSERT_FALSE(r.counterexample.empty());
  std::vector<levels_action> back;
  for (std::size_t k = 0; k < r.counterexample.size(); ++k) {
    const auto j = action_json(r.counterexample[k]);
    back.push_back(action_from_json(nlohmann::json::parse(j.dump()), k));
    EXPECT_EQ(describe(back.back()), describe(r.counterexample[k])) << "step " << k;
  }
  EXPECT_EQ(x.fingerprint(x.replay(back)), x.fingerprint(x.replay(r.counterexample)));
  bool dropped = false;
  for (const auto& a : back) dropped = dropped || a.what == levels_action::kind::drop;
  EXPECT_TRUE(dropped) << "the counterexample loses a copy";
}

TEST(LevelsCounterexample, MalformedStepsNameTheStepAndTheField) {
  auto refused = [](const std::string& text, std::size_t k, const std::string& needle) {
    try {
      (void)action_from_json(nlohmann::json::parse(text), k);
    } catch (const std::runtime_error& e) {
      return std::string(e.what()).find(needle) != std::string::npos ? std::string() : std::string("message \"") + e.what() + "\" lacks \"" + needle + "\"";
    }
    return std::string("accepted ") + text;
  };
  EXPECT_EQ(refused(R"({"from": 1})", 3, "steps[3]: needs a string \"action\""), "");
  EXPECT_EQ(refused(R"({"action": "teleport"})", 0, "steps[0].action: unknown action"), "");
  EXPECT_EQ(refused(R"({"action": "deliver", "from": -1, "to": 2})", 1, "steps[1].from"), "");
  EXPECT_EQ(refused(R"({"action": "deliver", "from": 4294967297, "to": 2})", 1, "beyond 32-bit node ids"), "");
  EXPECT_EQ(refused(R"({"action": "deliver", "from": 0, "to": 1, "level": "high"})", 2, "steps[2].level"), "");
  EXPECT_NO_THROW((void)action_from_json(nlohmann::json::parse(R"({"action": "deliver", "from": 0, "to": 1, "level": "unreached"})"), 2));
}
}  // namespace
