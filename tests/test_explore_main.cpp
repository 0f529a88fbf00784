// wsan::explore_main (wsan/tools/explore_main.hpp) with a program that makes the declarations --absorb and
// --bags need (Algorithm 2): the flags reach the explorer (the absorbed counts of the explorer itself) and
// are written into the counterexample file, so that a replay takes the same semantics.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "wsan/levels/level_assignment.hpp"
#include "wsan/tools/explore_main.hpp"

using namespace wsan;

namespace {

std::string run_main(std::vector<std::string> args, int& code) {
  explore_main_config<level_assignment_program> cfg;
  cfg.name = "levels";
  cfg.make = [](const graph& gr) { return level_assignment_program(gr.num_nodes(), std::vector<node_id>{0}); };
  args.insert(args.begin(), "explore_main_test");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream out;
  auto* old = std::cout.rdbuf(out.rdbuf());
  code = explore_main<level_assignment_program>(int(argv.size()), argv.data(), cfg);
  std::cout.rdbuf(old);
  return out.str();
}

std::string value_of(const std::string& text, const std::string& key) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key + "=", 0) == 0) return line.substr(key.size() + 1);
  return "";
}

}  // namespace

TEST(ExploreMain, AbsorbAndBagsReachTheExplorer) {
  const graph g = cycle_graph(6);
  const level_assignment_program p(6, std::vector<node_id>{0});
  for (const bool bags : {false, true}) {
    explore_options o;
    o.absorb = true;
    o.merge_senders = bags;
    const auto direct = explorer<level_assignment_program>(g, p, o).run({});
    int code = -1;
    std::vector<std::string> args{"explore", "--graph", "cycle:6", "--absorb"};
    if (bags) args.push_back("--bags");
    const std::string out = run_main(args, code);
    EXPECT_EQ(code, 0) << out;
    EXPECT_EQ(value_of(out, "absorb"), "true");
    EXPECT_EQ(value_of(out, "bags"), bags ? "true" : "false");
    EXPECT_EQ(value_of(out, "states"), std::to_string(direct.states)) << "bags " << bags;
    int plain_code = -1;
    const std::string plain = run_main({"explore", "--graph", "cycle:6"}, plain_code);
    EXPECT_LT(direct.states, std::stoull(value_of(plain, "states"))) << "absorbing saved nothing: the flag was not applied";
  }
  // the counterexample file's options carry both flags back to replay
  detail::explore_cli_args a;
  a.absorb = a.bags = true;
  const auto back = detail::args_from_json(detail::options_json(a), "options");
  EXPECT_TRUE(back.absorb);
  EXPECT_TRUE(back.bags);
}
