#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "wsan/core/scenario.hpp"

using namespace wsan;

namespace {
const char* minimal = R"({"width":800,"height":600,"rc":35,"ra":70,"rs":21,
  "nodes":[{"id":0,"x":1.5,"y":2},{"id":1,"x":30,"y":2},{"id":2,"x":60,"y":2}],
  "targets":[0], "ugvs":[{"id":"u1","x":60,"y":10}]})";

std::string error_of(const std::string& text, const scenario_options& opt = {}) {
  try {
    parse_scenario(text, "s.json", opt);
  } catch (const scenario_error& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string s, const std::string& a, const std::string& b) {
  const auto p = s.find(a);
  EXPECT_NE(p, std::string::npos) << a;
  return s.replace(p, a.size(), b);
}
}  // namespace

TEST(Scenario, LoadsTheMinimalForm) {
  const auto sc = parse_scenario(minimal);
  EXPECT_EQ(sc.w.num_nodes(), 3u);
  EXPECT_EQ(sc.w.comm.num_edges(), 2u);
  EXPECT_EQ(sc.w.targets, std::vector<node_id>{0});
  ASSERT_EQ(sc.w.ugvs.size(), 1u);
  EXPECT_EQ(sc.w.ugvs[0].name, "u1");
  EXPECT_EQ(sc.w.ugv_neighbourhood(0), (std::vector<node_id>{1u, 2u}));
  EXPECT_DOUBLE_EQ(sc.w.rs, 21);
  EXPECT_TRUE(sc.warnings.empty());
}

TEST(Scenario, LoadsTheGraphOnlyForm) {
  const auto sc = parse_scenario(R"({"nodes":4,"edges":[[0,1],[1,2],[2,3]],"targets":[3],"ugvs":[{"id":"a","node":0}]})");
  EXPECT_EQ(sc.w.num_nodes(), 4u);
  EXPECT_FALSE(sc.w.has_positions());
  EXPECT_EQ(sc.w.ugv_neighbourhood(0), std::vector<node_id>{0});
  const auto sc2 = parse_scenario(R"({"nodes":[{"id":1},{"id":0}],"edges":[[0,1]]})");
  EXPECT_EQ(sc2.w.comm.num_edges(), 1u);
}

TEST(Scenario, DefaultsFollowTheAssumptions) {
  const auto sc = parse_scenario(R"({"width":10,"height":10,"rc":3,"nodes":[{"id":0,"x":1,"y":1}]})");
  EXPECT_DOUBLE_EQ(sc.w.ra, 6);
  EXPECT_NEAR(sc.w.rs, 3 / std::sqrt(3.0), 1e-12);
}

TEST(Scenario, ErrorsNameTheField) {
  struct bad { std::string text, expect; };
  const std::string m = minimal;
  const std::vector<bad> cases{
      {replace(m, R"({"id":1,"x":30)", R"({"id":0,"x":30)"), "nodes[1].id: duplicate node id 0"},
      {replace(m, R"({"id":2,"x":60)", R"({"id":7,"x":60)"), "nodes[2].id: node id 7 out of range"},
      {replace(m, R"("x":30)", R"("x":1e999)"), "not valid JSON: [json.exception.out_of_range.406] number overflow parsing '1e999'"},
      {replace(m, R"("x":30)", R"("x":NaN)"), "not valid JSON"},
      {replace(m, R"("x":30)", R"("x":"30")"), "nodes[1].x: expected a number"},
      {replace(m, R"("ra":70)", R"("ra":60)"), "ra: ra=60.0 < 2*rc=70.0 violates Assumption 4"},
      {replace(m, R"("targets":[0])", R"("targets":[5])"), "targets[0]: node id 5 out of range"},
      {replace(m, R"("targets":[0])", R"("targets":[0,0])"), "targets[1]: duplicate node id 0"},
      {replace(m, R"("targets":[0])", R"("targets":[0.5])"), "targets[0]: expected an integer node id"},
      {replace(m, R"("rc":35)", R"("rc":-1)"), "rc: must be > 0"},
      {replace(m, R"("width":800,)", ""), "width: missing"},
      {replace(m, R"({"id":0,"x":1.5,"y":2})", R"({"id":0,"x":1.5})"), "nodes[0].y: missing"},
      {replace(m, R"("x":60,"y":2)", R"("x":900,"y":2)"), "nodes[2]: position (900.0,2.0) lies outside the field"},
      {replace(m, R"("x":60,"y":10)", R"("x":700,"y":500)"), "ugvs[0]: UGV \"u1\" has no alive node within rc"},
      {replace(m, R"("targets":[0])", R"("targets":[0],"dead":[1])"), "no target is reachable from UGV \"u1\""},
      {replace(m, R"("targets":[0], )", ""), "targets: UGVs are given but no target node (Assumption 7)"},
      {replace(m, R"("rs":21,)", R"("rs":21,"rs":22,)"), "duplicate key \"rs\""},
      {replace(m, "]}", "]"), "not valid JSON"},
      {"[1,2]", "the top level must be a JSON object"},
      {R"({"nodes":2,"edges":[[0,0]]})", "edges[0]: self-loop on node 0"},
      {R"({"nodes":2,"edges":[[0,2]]})", "edges[0][1]: node id 2 out of range"},
      {R"({"nodes":[{"id":0,"x":1,"y":1}],"edges":[]})", "positions are not allowed together with \"edges\""},
      {R"({"nodes":2,"edges":[[0,1]],"ugvs":[{"id":"a","x":1,"y":1}]})", "UGV positions are not allowed in a graph-only scenario"},
      // Found by tests/fuzz/fuzz_scenario (a const operator[] on the missing key read past a buffer):
      {R"({"nodes":2,"edges":[[0,1]],"width":10})", "height: missing (width and height go together)"},
      {R"({"nodes":2,"edges":[[0,1]],"height":10})", "width: missing (width and height go together)"},
  };
  for (const auto& c : cases) {
    const auto e = error_of(c.text);
    EXPECT_NE(e.find(c.expect), std::string::npos) << "expected: " << c.expect << "\n     got: " << e;
    EXPECT_EQ(e.rfind("s.json: ", 0), 0u) << e;
  }
}

TEST(Scenario, UnknownKeysWarnAndAreErrorsWhenStrict) {
  const std::string text = replace(minimal, R"("rs":21,)", R"("rs":21,"tragets":[1],"name":"demo",)");
  const auto sc = parse_scenario(text, "s.json");
  ASSERT_EQ(sc.warnings.size(), 1u);
  EXPECT_NE(sc.warnings[0].find("unknown key \"tragets\""), std::string::npos);
  EXPECT_EQ(sc.extra["name"], "demo");
  scenario_options strict;
  strict.strict = true;
  EXPECT_NE(error_of(text, strict).find("unknown key \"tragets\""), std::string::npos);
  const auto sc2 = parse_scenario(replace(minimal, R"("x":1.5,)", R"("x":1.5,"colour":3,)"));
  ASSERT_EQ(sc2.warnings.size(), 1u);
  EXPECT_NE(sc2.warnings[0].find("nodes[0].colour"), std::string::npos);
}

TEST(Scenario, RequireTargets) {
  scenario_options o;
  o.require_targets = true;
  EXPECT_NE(error_of(R"({"nodes":2,"edges":[[0,1]]})", o).find("at least one target"), std::string::npos);
}

TEST(Scenario, RoundTripsThroughAFile) {
  auto sc = parse_scenario(replace(minimal, R"("targets":[0])", R"("targets":[0],"dead":[2])"));
  const auto dir = std::filesystem::temp_directory_path() / "wsan_scenario_test";
  std::filesystem::create_directories(dir);
  const auto path = (dir / "s.json").string();
  save_scenario(path, sc.w);
  const auto back = load_scenario(path);
  EXPECT_EQ(back.w.positions, sc.w.positions);
  EXPECT_EQ(back.w.comm, sc.w.comm);
  EXPECT_EQ(back.w.targets, sc.w.targets);
  EXPECT_EQ(back.w.dead, sc.w.dead);
  EXPECT_EQ(back.w.ugvs[0].name, "u1");
  auto g = parse_scenario(R"({"nodes":3,"edges":[[0,1],[1,2]],"targets":[2],"ugvs":[{"id":"a","node":0}]})");
  save_scenario(path, g.w);
  const auto gb = load_scenario(path);
  EXPECT_EQ(gb.w.comm, g.w.comm);
  EXPECT_EQ(gb.w.ugvs[0].start_node, 0u);
  EXPECT_THROW(load_scenario((dir / "missing.json").string()), scenario_error);
}

TEST(AtomicFile, FailedWriteLeavesNoFile) {
  const auto dir = std::filesystem::temp_directory_path() / "wsan_atomic_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto path = (dir / "out.csv").string();
  EXPECT_THROW(detail::write_file_atomically(path, [](std::ostream& o) { o << "half"; throw std::runtime_error("boom"); }),
               std::runtime_error);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  detail::write_file_atomically(path, [](std::ostream& o) { o << "whole\n"; });
  std::ifstream in(path);
  std::string s;
  std::getline(in, s);
  EXPECT_EQ(s, "whole");
}
