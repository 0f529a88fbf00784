// Lemma 4.2 as a property (dissertation §4.2.1, Algorithm 6): on random networks, with a random set of
// members (each connected component of the members is one event's cluster), random asynchronous delays
// strictly shorter than the hop time T_p + T_t and d_max at least every cluster's diameter, every cluster
// elects exactly one leader, its highest id, and every member knows it. Non-members take no part. Two
// broken variants — d_max one below the diameter, and hops as long as T_p + T_t — must be caught.
#include <algorithm>  // std::max
#include <vector>     // std::vector

#include "support/networks.hpp"
#include "support/quiet_check.hpp"
#include "wsan/multi/leader_election.hpp"
#include "wsan/run/event_sim.hpp"

using namespace wsan;
using namespace wsan::props;

namespace {

struct election_case {
  network_case net;
  std::uint64_t member_seed = 0, run_seed = 0;
  unsigned member_percent = 100;  ///< chance that a node sensed the event
  double max_delay = 1.0;         ///< delays uniform in (0.1, max_delay]
};
std::ostream& operator<<(std::ostream& o, const election_case& c) {
  return o << "election_case{" << c.net << ", member_seed=" << c.member_seed << ", run_seed=" << c.run_seed
           << ", member_percent=" << c.member_percent << ", max_delay=" << c.max_delay << "}";
}
rc::Gen<election_case> gen_election() {
  return rc::gen::exec([] {
    election_case c;
    c.net = *gen_network(true, false, 40);
    c.member_seed = *rc::gen::arbitrary<std::uint64_t>();
    c.run_seed = *rc::gen::arbitrary<std::uint64_t>();
    c.member_percent = *rc::gen::element(30u, 60u, 100u);
    c.max_delay = *rc::gen::inRange(2, 20) * 0.1;
    return c;
  });
}

/// Runs the election; hop_time = max_delay · hop_factor, d_max = the largest cluster diameter + d_error.
/// Returns false (with the reason logged) when some cluster does not agree on its highest id.
bool elects_one_leader_per_cluster(const election_case& c, double hop_factor, int d_error) {
  const world w = c.net.build();
  const std::size_t n = w.num_nodes();
  rng r(c.member_seed);
  std::vector<char> member(n, 0);
  for (node_id v = 0; v < n; ++v) member[v] = r.below(100) < c.member_percent;
  const auto clusters = member_components(w.comm, member);
  election_options o;
  o.hop_time = c.max_delay * hop_factor;
  o.d_max = std::uint32_t(std::max(1, int(hop_diameter(w.comm, member)) + d_error));
  o.initial_delay = 1;
  const leader_election p(member, o);
  null_observer obs;
  event_simulator<leader_election, null_observer> sim(w.comm, p, {delay_model::uniform(0.1, c.max_delay), 0.0, c.run_seed}, obs);
  if (!sim.run().quiescent) { RC_LOG() << "did not terminate\n"; return false; }
  std::vector<node_id> leaders;
  for (const auto& s : sim.states()) leaders.push_back(s.leader);
  for (const auto& cl : clusters)
    if (!unique_agreed_leader(leaders, cl)) { RC_LOG() << "a cluster of " << cl.size() << " nodes disagrees\n"; return false; }
  for (node_id v = 0; v < n; ++v)
    if (!member[v] && leaders[v] != no_node) { RC_LOG() << "non-member " << v << " took part\n"; return false; }
  return true;
}

}  // namespace

RC_GTEST_PROP(UniqueLeader, OneAgreedLeaderPerClusterUnderTheStrictPremise, ()) {
  const auto c = *gen_election();
  RC_CLASSIFY(c.member_percent == 100, "every node a member");
  RC_ASSERT(elects_one_leader_per_cluster(c, 1.05, 0));
}

TEST(UniqueLeaderMutants, AnUnderestimatedDiameterIsCaught) {
  EXPECT_FALSE(quiet_check("d_max = diameter - 1", [] { RC_ASSERT(elects_one_leader_per_cluster(*gen_election(), 1.05, -1)); }));
}

TEST(UniqueLeaderMutants, HopsAsLongAsTheHopTimeAreCaught) {
  // Delays up to twice T_p + T_t: the premise T_w >= d_max (T_p + T_t) no longer bounds the passes.
  EXPECT_FALSE(quiet_check("hop time = max delay / 2", [] { RC_ASSERT(elects_one_leader_per_cluster(*gen_election(), 0.5, 0)); }));
}
