// Claims 3 and 4 of proofs/level_assignment.md: message counts of Algorithm 2.
#include "level_assignment/level_properties.hpp"

using namespace wsan;
using namespace wsan::props;

RC_GTEST_PROP(Algorithm2Broadcasts, ExactlyOncePerReachedNodeUnderSynchronousRounds, ()) {
  rounds_one_broadcast_per_node<level_assignment_program>(*gen_network(*rc::gen::arbitrary<bool>(), true));
}

RC_GTEST_PROP(Algorithm2Broadcasts, WithinKPlusNMinusKSquaredUnderAnyAsynchronousRun, (std::uint64_t seed)) {
  const auto c = *gen_network(*rc::gen::arbitrary<bool>(), true);
  async_broadcasts_within_bound<level_assignment_program>(c, *gen_delay(), seed);
}

// Dense small networks with heavy-tailed delays are where redundant broadcasts actually happen.
RC_GTEST_PROP(Algorithm2Broadcasts, WithinBoundOnDenseNetworksWithExponentialDelays, (std::uint64_t seed)) {
  auto c = *gen_network(true, false, 25);
  c.rc = 60;
  async_broadcasts_within_bound<level_assignment_program>(c, delay_model::exponential(1.0), seed);
}
