// wsan/levels/levels_counterexample.hpp — the steps of a counterexample file of `wsan explore levels`
// (Algorithm 2's explorer actions) to and from JSON, and their one-line descriptions. Shared by
// `wsan explore`, `wsan replay` and `wsan view`; a malformed step is a std::runtime_error naming
// steps[k] and the field (fuzzed: tests/fuzz/fuzz_counterexample.cpp).
#pragma once

#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "wsan/levels/level_assignment.hpp"
#include "wsan/run/explorer.hpp"

namespace wsan {

using levels_action = explorer<level_assignment_program>::action;

inline std::string level_text(level l) { return l == unreached ? std::string("unreached") : std::to_string(l); }

inline std::string describe(const levels_action& s) {
  using K = levels_action::kind;
  switch (s.what) {
    case K::deliver:
      return "deliver " + std::to_string(s.from) + "->" + std::to_string(s.to) + " level=" + level_text(s.msg.l) +
             (s.age ? " age=" + std::to_string(s.age) : "");
    case K::drop:
    case K::duplicate:
      return std::string(s.name()) + " " + std::to_string(s.from) + "->" + std::to_string(s.to) + " level=" + level_text(s.msg.l) +
             (s.position ? " position=" + std::to_string(s.position) : "");
    case K::fire: return "fire node=" + std::to_string(s.to) + " timer=" + std::to_string(s.timer);
    case K::crash: return "crash node=" + std::to_string(s.to);
    case K::tick: return "tick";
  }
  return "?";
}

inline nlohmann::json action_json(const levels_action& s) {
  nlohmann::json j{{"action", s.name()}, {"from", s.from}, {"to", s.to}};
  if (s.what == levels_action::kind::fire) j["timer"] = s.timer;
  if (s.position) j["position"] = s.position;
  if (s.age) j["age"] = s.age;
  if (s.what != levels_action::kind::fire && s.what != levels_action::kind::crash && s.what != levels_action::kind::tick) j["level"] = s.msg.l == unreached ? nlohmann::json("unreached") : nlohmann::json(s.msg.l);
  return j;
}

inline levels_action action_from_json(const nlohmann::json& j, std::size_t k) {
  const std::string where = "steps[" + std::to_string(k) + "]";
  if (!j.is_object() || !j.contains("action") || !j["action"].is_string()) throw std::runtime_error(where + ": needs a string \"action\"");
  levels_action a;
  const std::string name = j["action"];
  using K = levels_action::kind;
  if (name == "deliver") a.what = K::deliver;
  else if (name == "drop") a.what = K::drop;
  else if (name == "duplicate") a.what = K::duplicate;
  else if (name == "fire") a.what = K::fire;
  else if (name == "crash") a.what = K::crash;
  else if (name == "tick") a.what = K::tick;
  else throw std::runtime_error(where + ".action: unknown action \"" + name + "\"");
  auto id = [&](const char* key, node_id dflt) -> node_id {
    if (!j.contains(key)) return dflt;
    if (!j[key].is_number_unsigned()) throw std::runtime_error(where + "." + key + ": must be a non-negative integer");
    const auto v = j[key].get<std::uint64_t>();  // not cut to 32 bits: 2^32 + 1 is not node 1
    if (v >= std::uint64_t(no_node)) throw std::runtime_error(where + "." + key + ": " + std::to_string(v) + " is beyond 32-bit node ids");
    return node_id(v);
  };
  a.from = id("from", no_node);
  a.to = id("to", no_node);
  a.timer = id("timer", 0);
  a.position = id("position", 0);
  a.age = id("age", 0);
  if (j.contains("level")) {
    if (j["level"] == "unreached") a.msg.l = unreached;
    else if (j["level"].is_number_unsigned() && j["level"].get<std::uint64_t>() < std::uint64_t(unreached)) a.msg.l = level(j["level"].get<std::uint64_t>());
    else throw std::runtime_error(where + ".level: must be a non-negative integer or \"unreached\"");
  }
  return a;
}

}  // namespace wsan
