// examples/echo/main.cpp — the echo wave on the command line: explore, replay, view.
//   echo_explore explore --graph grid:3x3                      # verdict=holds
//   echo_explore explore --graph grid:3x3 --symmetry           # the same, fewer states
//   echo_explore --buggy explore --graph path:3 --out ce.json  # verdict=violated, a counterexample
//   echo_explore --buggy replay ce.json
//   echo_explore --buggy view ce.json --out ce.html
#include <cstring>

#include "echo.hpp"
#include "properties.hpp"
#include "wsan/tools/explore_main.hpp"

template <bool Buggy>
int run(int argc, char** argv) {
  using P = echo::echo_wave<Buggy>;
  // Hold on to the program the properties refer to: explore_main makes it once per graph.
  return wsan::explore_main<P>(argc, argv,
                               {.name = Buggy ? "echo-buggy" : "echo",
                                .make = [](const wsan::graph& g) { return P(g, 0); },
                                .properties = [](const wsan::graph&, const P& p) { return echo::properties(p); }});
}

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--buggy") == 0) {
    argv[1] = argv[0];
    return run<true>(argc - 1, argv + 1);
  }
  return run<false>(argc, argv);
}
