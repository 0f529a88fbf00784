// Claims 1 and 2 of proofs/level_assignment.md: Algorithm 2 computes exactly Algorithm 1's levels.
#include "level_assignment/level_properties.hpp"

using namespace wsan;
using namespace wsan::props;

RC_GTEST_PROP(Algorithm2EqualsAlgorithm1, UnderSynchronousRoundsOnConnectedNetworks, (const network_case& c)) {
  rounds_levels_equal_bfs<level_assignment_program>(c);
}

RC_GTEST_PROP(Algorithm2EqualsAlgorithm1, UnderSynchronousRoundsWithUnreachedAndDeadNodes, ()) {
  rounds_levels_equal_bfs<level_assignment_program>(*gen_network(false, true));
}

RC_GTEST_PROP(Algorithm2EqualsAlgorithm1, UnderRandomAsynchronousDelays, (std::uint64_t seed)) {
  const auto c = *gen_network(true);
  async_levels_equal_bfs<level_assignment_program>(c, *gen_delay(), seed);
}

RC_GTEST_PROP(Algorithm2EqualsAlgorithm1, UnderRandomAsynchronousDelaysWithUnreachedAndDeadNodes, (std::uint64_t seed)) {
  const auto c = *gen_network(false, true);
  async_levels_equal_bfs<level_assignment_program>(c, *gen_delay(), seed);
}
