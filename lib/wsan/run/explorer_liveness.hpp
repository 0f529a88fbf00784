// wsan/run/explorer_liveness.hpp — the explorer's liveness check (`eventually`, leads-to) on the product
// of the explicit state graph with a one-bit monitor, by Tarjan's strongly connected components; no
// fairness is assumed (proofs/explorer.md, "Liveness"). Included by run/explorer.hpp; not a header to
// include on its own.
#pragma once

#ifndef WSAN_RUN_EXPLORER_PARTS
#error "wsan/run/explorer_liveness.hpp is a part of wsan/run/explorer.hpp: include that instead"
#endif

namespace wsan::detail {

template <node_program P>
class liveness_search {
public:
  using X = explorer<P>;
  using message = typename X::message;
  using gstate = typename X::gstate;
  using action = typename X::action;
  using property = typename X::property;
  using result = typename X::result;
  using fp = typename X::fp;
  using checker = typename X::checker;
  using visited_table = typename X::visited_table;
  explicit liveness_search(const X& x) : x_(x) {}

  /// Liveness on the product of the state graph with a monitor bit `pending` ("owes a state where q
  /// holds"): eventually q starts pending unless q holds initially and never sets it again; p leads to q
  /// sets it in every state where p holds and q does not. A state where q holds clears it. The property
  /// fails iff a pending product state is terminal (a maximal finite run without q) or lies on a cycle
  /// of pending states (an infinite run without q): Tarjan's strongly connected components over the
  /// pending part of the explicit product graph. Small spaces only: the graph is kept in memory.
  result run(const property& pr) const {
    const auto t0 = std::chrono::steady_clock::now();
    result r;
    const bool leads = pr.when == property::kind::leads_to;
    visited_table seen;
    struct node_rec { std::uint64_t parent; std::uint32_t via; bool pending; };
    std::vector<node_rec> rec;
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> out;  // (target, index into edge actions)
    std::vector<action> edge_actions;
    std::deque<std::pair<std::uint64_t, gstate>> frontier;
    std::size_t frontier_bytes = 0;
    auto key_of = [&](const gstate& s, bool pending) {
      auto k = x_.fingerprint(s);
      if (pending) k.second ^= 0x9E3779B97F4A7C15ull, k.first = hash_mix(k.first, 1);
      return k;
    };
    auto visit = [&](gstate&& s, bool pending, std::uint64_t parent, std::uint32_t via) -> std::uint64_t {
      const auto [id, fresh] = seen.insert(key_of(s, pending), rec.size());
      if (!fresh) return id;
      rec.push_back({parent, via, pending});
      out.emplace_back();
      ++r.states;
      frontier_bytes += x_.state_bytes(s);
      frontier.emplace_back(id, std::move(s));
      return id;
    };
    auto next_pending = [&](bool pending, const gstate& s) { return (pending || (leads && pr.trigger(s))) && !pr.holds(s); };
    {
      gstate s0 = x_.initial_state();
      const bool p0 = leads ? pr.trigger(s0) && !pr.holds(s0) : !pr.holds(s0);
      visit(std::move(s0), p0, ~std::uint64_t{0}, 0);
    }
    while (!frontier.empty()) {
      auto [id, s] = std::move(frontier.front());
      frontier.pop_front();
      frontier_bytes -= std::min(frontier_bytes, x_.state_bytes(s));
      for (const auto& a : x_.actions(s)) {
        if (x_.out_of_budget(r, seen.peak_bytes() + X::vector_peak_bytes(rec, sizeof(node_rec) + 32) + X::vector_peak_bytes(edge_actions) + frontier_bytes, 0, t0)) {
          r.verdict = explore_verdict::bound;
          X::finish(r, t0);
          return r;
        }
        ++r.transitions;
        gstate t = x_.apply(s, a);
        const bool pend = next_pending(rec[id].pending, t);
        edge_actions.push_back(a);
        const std::uint32_t e = std::uint32_t(edge_actions.size() - 1);
        const std::uint64_t tid = visit(std::move(t), pend, id, e);
        out[id].emplace_back(std::uint32_t(tid), e);
      }
    }
    auto path_to = [&](std::uint64_t id) {
      std::vector<action> path;
      for (; rec[id].parent != ~std::uint64_t{0}; id = rec[id].parent) path.push_back(edge_actions[rec[id].via]);
      std::reverse(path.begin(), path.end());
      return path;
    };
    auto fail = [&](std::vector<action> path) {
      r.verdict = explore_verdict::violated;
      r.violated = pr.name;
      r.counterexample = std::move(path);
      r.violating_state = x_.replay(r.counterexample);
      X::finish(r, t0);
      return r;
    };
    const std::size_t N = rec.size();
    for (std::size_t v = 0; v < N; ++v)  // a maximal finite run that never reaches q
      if (rec[v].pending && out[v].empty()) return fail(path_to(v));
    if (x_.opt_.testing_liveness_without_cycles) { X::finish(r, t0); return r; }
    // Tarjan's SCCs (iterative) over pending nodes and the edges between them.
    constexpr std::uint32_t none = ~std::uint32_t{0};
    std::vector<std::uint32_t> index(N, none), low(N, 0), comp(N, none);
    std::vector<char> on(N, 0);
    std::vector<std::uint32_t> stk;
    std::uint32_t counter = 0, comps = 0;
    struct frame { std::uint32_t v; std::size_t next; };
    for (std::uint32_t root = 0; root < N; ++root) {
      if (!rec[root].pending || index[root] != none) continue;
      std::vector<frame> call{{root, 0}};
      index[root] = low[root] = counter++;
      stk.push_back(root);
      on[root] = 1;
      while (!call.empty()) {
        frame& f = call.back();
        if (f.next < out[f.v].size()) {
          const std::uint32_t w = out[f.v][f.next++].first;
          if (!rec[w].pending) continue;
          if (index[w] == none) {
            index[w] = low[w] = counter++;
            stk.push_back(w);
            on[w] = 1;
            call.push_back({w, 0});
          } else if (on[w]) {
            low[f.v] = std::min(low[f.v], index[w]);
          }
          continue;
        }
        const std::uint32_t v = f.v;
        call.pop_back();
        if (!call.empty()) low[call.back().v] = std::min(low[call.back().v], low[v]);
        if (low[v] == index[v]) {
          std::uint32_t w;
          do {
            w = stk.back();
            stk.pop_back();
            on[w] = 0;
            comp[w] = comps;
          } while (w != v);
          ++comps;
        }
      }
    }
    std::vector<char> tried(comps, 0);
    std::vector<std::uint32_t> back(N, none), back_edge(N, none);
    for (std::uint32_t v = 0; v < N; ++v) {
      // One search per component: a component of two or more nodes has a cycle through each of them, a
      // single node only with a self-loop. BFS from v's successors in the component back to v.
      if (!rec[v].pending || tried[comp[v]]) continue;
      tried[comp[v]] = 1;
      std::fill(back.begin(), back.end(), none);
      std::deque<std::uint32_t> q;
      for (const auto& [w, e] : out[v])
        if (rec[w].pending && comp[w] == comp[v] && back[w] == none) back[w] = v, back_edge[w] = e, q.push_back(w);
      bool found = false;
      while (!q.empty() && !found) {
        const std::uint32_t u = q.front();
        q.pop_front();
        if (u == v) { found = true; break; }
        for (const auto& [w, e] : out[u])
          if (rec[w].pending && comp[w] == comp[v] && back[w] == none) back[w] = u, back_edge[w] = e, q.push_back(w);
      }
      if (!found) continue;
      std::vector<action> cycle;
      std::uint32_t u = v;
      do {
        cycle.push_back(edge_actions[back_edge[u]]);
        u = back[u];
      } while (u != v);
      std::reverse(cycle.begin(), cycle.end());
      auto path = path_to(v);
      r.lasso_start = path.size();
      path.insert(path.end(), cycle.begin(), cycle.end());
      return fail(std::move(path));
    }
    X::finish(r, t0);
    return r;
  }

private:
  const X& x_;
};

}  // namespace wsan::detail
