// Uses the public headers and checks a known answer: a 5-node path with target 0 has levels 0..4.
#include <wsan/levels/level_assignment.hpp>
#include <wsan/run/rounds.hpp>

#include <cstdio>
#include <utility>
#include <vector>

int main() {
  std::vector<std::pair<wsan::node_id, wsan::node_id>> e{{0, 1}, {1, 2}, {2, 3}, {3, 4}};
  const auto g = wsan::graph::from_edges(5, e);
  const std::vector<wsan::node_id> targets{0};
  wsan::level_assignment_program prog(5, targets);
  wsan::message_counter count(5);
  wsan::round_driver<wsan::level_assignment_program, wsan::message_counter> d(g, prog, count);
  d.run(100);
  const auto lv = wsan::levels_of(d.states());
  for (wsan::node_id v = 0; v < 5; ++v)
    if (lv[v] != v) { std::printf("wrong level at %u\n", v); return 1; }
  std::printf("consumer ok: messages=%llu\n", static_cast<unsigned long long>(count.messages()));
  return count.messages() == 5 ? 0 : 1;
}
