// examples/echo/echo.hpp — the echo (PIF) wave of Chang and Segall as a wsan node program: an initiator
// sends a token to every neighbour; a node that receives its first token adopts the sender as its parent
// and passes the token to every other neighbour; once a node has heard from *every* neighbour it echoes
// to its parent, and the initiator, once it has heard from every neighbour, decides. Every node is then
// reached, the parents form a spanning tree, and the initiator decides only after every node has echoed.
//
// It is the model-checking example of the README and of examples/echo/README.md: its state holds a node
// name (the parent), so its symmetry declaration comes with a renaming; `echo_wave<true>` is the buggy
// twin that echoes one answer too early, which the explorer catches.
#pragma once

#include <cstdint>  // std::uint32_t, std::uint64_t
#include <span>     // std::span
#include <vector>   // std::vector

#include "wsan/core/program.hpp"
#include "wsan/core/topology.hpp"
#include "wsan/core/value_hash.hpp"

namespace echo {

using wsan::node_id;
using wsan::no_node;

/// Buggy = true: a node echoes when it has heard from all neighbours but one (the bug).
template <bool Buggy = false>
class echo_wave {
public:
  struct state {
    node_id parent = no_node;
    std::uint32_t heard = 0;  ///< tokens received so far
    bool reached = false;
    bool done = false;        ///< echoed to the parent (the initiator: decided)
    friend bool operator==(const state&, const state&) = default;
    friend std::uint64_t hash_value(const state& s) { return wsan::hash_fields(s); }
  };
  struct message {  // the token: it names nobody
    friend bool operator==(const message&, const message&) = default;
    friend std::uint64_t hash_value(const message&) { return 0x70c3; }
  };

  /// The explorer may merge states equal up to an automorphism that fixes the initiator; the state
  /// names a node (parent), so the program says how to rename it.
  static constexpr bool symmetric_under_automorphisms = true;
  std::uint64_t node_class(node_id v) const { return v == initiator_ ? 1 : 0; }
  state rename(const state& s, std::span<const node_id> perm) const {
    state t = s;
    if (t.parent != no_node) t.parent = perm[t.parent];
    return t;
  }
  message rename(const message& m, std::span<const node_id>) const { return m; }

  /// Each node knows its own neighbours (the node-local knowledge the program is given) and whether it
  /// is the initiator.
  echo_wave(const wsan::graph& g, node_id initiator) : initiator_(initiator), neighbours_(g.num_nodes()) {
    for (node_id v = 0; v < g.num_nodes(); ++v)
      for (node_id u : g.neighbours(v)) neighbours_[v].push_back(u);
  }

  state initial_state(node_id) const { return {}; }

  void on_start(state& s, wsan::context<message>& ctx) const {
    if (ctx.self() != initiator_) return;
    s.reached = true;
    for (node_id u : neighbours_[ctx.self()]) ctx.send(u, {});
    if (neighbours_[ctx.self()].empty()) s.done = true;
  }

  void on_message(state& s, node_id from, const message&, wsan::context<message>& ctx) const {
    const node_id self = ctx.self();
    ++s.heard;
    if (!s.reached) {
      s.reached = true;
      s.parent = from;
      for (node_id u : neighbours_[self])
        if (u != from) ctx.send(u, {});
    }
    const std::uint32_t need = std::uint32_t(neighbours_[self].size()) - (Buggy && self != initiator_ ? 1 : 0);
    if (!s.done && s.heard >= need) {
      s.done = true;
      if (self != initiator_) ctx.send(s.parent, {});
    }
  }

  void on_timer(state&, wsan::timer_id, wsan::context<message>&) const {}

  node_id initiator() const { return initiator_; }
  const std::vector<node_id>& neighbours(node_id v) const { return neighbours_[v]; }

private:
  node_id initiator_;
  std::vector<std::vector<node_id>> neighbours_;
};

}  // namespace echo
