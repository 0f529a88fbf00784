// properties/support/networks.hpp — RapidCheck generators for random networks. Every case carries the
// seeds it was built from, so a failing case printed by RapidCheck can be rebuilt exactly (and the whole run
// reproduced with RC_PARAMS="seed=...").
#pragma once

#include <gtest/gtest.h>  // rapidcheck/gtest.h needs it first
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <ostream>
#include <vector>

#include "wsan/core/deployment.hpp"
#include "wsan/run/event_sim.hpp"
#include "wsan/core/world.hpp"

namespace wsan::props {

/// A random unit-disk network: n nodes in a 100×100 field with radius rc, and k targets.
struct network_case {
  std::size_t n = 1;
  double rc = 10;
  bool connected = true;      ///< grown connected (deploy_connected) or plain uniform (maybe disconnected)
  std::uint64_t seed = 0;     ///< positions
  std::uint64_t target_seed = 0;
  std::size_t k = 1;          ///< number of targets (>= 1)
  std::size_t dead = 0;       ///< number of dead non-target nodes

  world build() const {
    auto pts = connected ? deploy_connected(n, 100, 100, rc, seed) : deploy_uniform(n, 100, 100, seed);
    world w = make_world(std::move(pts), {0, 0, 100, 100}, rc);
    const auto chosen = choose_nodes(n, std::min(n, k + dead), target_seed);
    w.targets.assign(chosen.begin(), chosen.begin() + std::min(k, chosen.size()));
    for (std::size_t i = w.targets.size(); i < chosen.size(); ++i) w.dead[chosen[i]] = 1;
    std::sort(w.targets.begin(), w.targets.end());
    return w;
  }
};

inline std::ostream& operator<<(std::ostream& o, const network_case& c) {
  return o << "network_case{n=" << c.n << ", rc=" << c.rc << ", connected=" << c.connected << ", seed=" << c.seed
           << ", target_seed=" << c.target_seed << ", k=" << c.k << ", dead=" << c.dead << "}";
}

/// Connected or not, with or without dead nodes, as asked.
inline rc::Gen<network_case> gen_network(bool connected, bool with_dead = false, std::size_t max_n = 60) {
  return rc::gen::exec([=] {
    network_case c;
    c.n = *rc::gen::inRange<std::size_t>(1, max_n + 1);
    c.rc = *rc::gen::inRange(5, 60) * 1.0;
    c.connected = connected;
    c.seed = *rc::gen::arbitrary<std::uint64_t>();
    c.target_seed = *rc::gen::arbitrary<std::uint64_t>();
    c.k = *rc::gen::inRange<std::size_t>(1, std::min<std::size_t>(c.n, 4) + 1);
    c.dead = with_dead ? *rc::gen::inRange<std::size_t>(0, c.n - c.k + 1) : 0;
    return c;
  });
}

/// A delay model for the asynchronous driver: fixed, uniform or exponential with random parameters.
inline rc::Gen<delay_model> gen_delay() {
  return rc::gen::exec([] {
    switch (*rc::gen::inRange(0, 3)) {
      case 0: return delay_model::fixed(*rc::gen::inRange(1, 10) * 0.5);
      case 1: {
        const double a = *rc::gen::inRange(0, 10) * 0.1;
        return delay_model::uniform(a, a + *rc::gen::inRange(1, 50) * 0.1);
      }
      default: return delay_model::exponential(*rc::gen::inRange(1, 20) * 0.1);
    }
  });
}

}  // namespace wsan::props

namespace rc {
template <>
struct Arbitrary<wsan::props::network_case> {
  static Gen<wsan::props::network_case> arbitrary() { return wsan::props::gen_network(true); }
};
}  // namespace rc

namespace wsan {
inline std::ostream& operator<<(std::ostream& o, const delay_model& d) { return o << d.describe(); }
}  // namespace wsan
