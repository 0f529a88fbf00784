// Every property of proofs/level_assignment.md is shown to catch a deliberately broken Algorithm 2.
// Each mutant differs from level_assignment_program in one line; each test expects RapidCheck to find a
// counterexample (the check returns false), and for contrast that the real program passes the same check.
#include "level_assignment/level_properties.hpp"
#include "support/quiet_check.hpp"

using namespace wsan;
using namespace wsan::props;

namespace {

/// Shared skeleton: `Update` decides what a node does with a received level.
template <class Update>
class mutant_program {
public:
  using state = level_assignment_program::state;
  using message = level_message;
  mutant_program(std::size_t n, std::span<const node_id> targets) : n_(n), is_target_(n, 0) {
    for (node_id t : targets) is_target_[t] = 1;
    k_ = targets.size();
  }
  state initial_state(node_id) const { return {}; }
  void on_start(state& s, context<message>& ctx) const {
    if (is_target_[ctx.self()]) { s.l = 0; ctx.broadcast({0}); }
  }
  void on_message(state& s, node_id, const message& m, context<message>& ctx) const { Update{}(s, m, ctx, n_ - k_); }
  void on_timer(state&, timer_id, context<message>&) const {}

private:
  std::size_t n_, k_ = 0;
  std::vector<char> is_target_;
};

/// Takes the better level but forgets to rebroadcast it.
struct forgets_to_rebroadcast {
  void operator()(level_assignment_program::state& s, const level_message& m, context<level_message>&, std::size_t) const {
    if (s.l > m.l + 1) s.l = m.l + 1;
  }
};
/// Counts two hops per link.
struct off_by_one {
  void operator()(level_assignment_program::state& s, const level_message& m, context<level_message>& ctx, std::size_t) const {
    if (s.l > m.l + 2) { s.l = m.l + 2; ctx.broadcast({s.l}); }
  }
};
/// Rebroadcasts on an equal level too (">=" for ">"): still correct levels, but redundant messages.
struct rebroadcasts_on_equal {
  void operator()(level_assignment_program::state& s, const level_message& m, context<level_message>& ctx, std::size_t) const {
    if (s.l >= m.l + 1) { s.l = m.l + 1; ctx.broadcast({s.l}); }
  }
};
/// Stutters: repeats every broadcast n-k+1 times (a radio driver that retransmits blindly).
struct stutters {
  void operator()(level_assignment_program::state& s, const level_message& m, context<level_message>& ctx, std::size_t nk) const {
    if (s.l > m.l + 1) {
      s.l = m.l + 1;
      for (std::size_t i = 0; i <= nk; ++i) ctx.broadcast({s.l});
    }
  }
};

template <class P>
bool check_rounds_levels() { return quiet_check("rounds levels", [](const network_case& c) { rounds_levels_equal_bfs<P>(c); }); }
template <class P>
bool check_async_levels() {
  return quiet_check("async levels", [](const network_case& c, std::uint64_t seed) {
    async_levels_equal_bfs<P>(c, delay_model::uniform(0.1, 2.0), seed);
  });
}
template <class P>
bool check_rounds_count() { return quiet_check("rounds count", [](const network_case& c) { rounds_one_broadcast_per_node<P>(c); }); }
template <class P>
bool check_async_bound() {
  return quiet_check("async bound", [](const network_case& c, std::uint64_t seed) {
    async_broadcasts_within_bound<P>(c, delay_model::exponential(1.0), seed);
  });
}

}  // namespace

TEST(Mutants, TheRealProgramPassesEveryCheck) {
  EXPECT_TRUE(check_rounds_levels<level_assignment_program>());
  EXPECT_TRUE(check_async_levels<level_assignment_program>());
  EXPECT_TRUE(check_rounds_count<level_assignment_program>());
  EXPECT_TRUE(check_async_bound<level_assignment_program>());
}

TEST(Mutants, ForgettingToRebroadcastIsCaughtByBothLevelProperties) {
  EXPECT_FALSE(check_rounds_levels<mutant_program<forgets_to_rebroadcast>>());
  EXPECT_FALSE(check_async_levels<mutant_program<forgets_to_rebroadcast>>());
}

TEST(Mutants, OffByOneIsCaughtByBothLevelProperties) {
  EXPECT_FALSE(check_rounds_levels<mutant_program<off_by_one>>());
  EXPECT_FALSE(check_async_levels<mutant_program<off_by_one>>());
}

TEST(Mutants, RebroadcastingOnEqualLevelsIsCaughtByTheOncePerNodeProperty) {
  EXPECT_TRUE(check_rounds_levels<mutant_program<rebroadcasts_on_equal>>());  // levels stay right...
  EXPECT_FALSE(check_rounds_count<mutant_program<rebroadcasts_on_equal>>());  // ...but messages are wasted
}

TEST(Mutants, StutteringIsCaughtByTheAsynchronousBound) {
  EXPECT_TRUE(check_async_levels<mutant_program<stutters>>());
  EXPECT_FALSE(check_async_bound<mutant_program<stutters>>());
}
