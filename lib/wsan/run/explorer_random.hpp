// wsan/run/explorer_random.hpp — bug finding where exhaustive search cannot finish: random walks and
// PCT-style prioritised scheduling (explore_options::search = random | pct; proofs/explorer.md, "When
// exhaustive search cannot finish"). Included by wsan/run/explorer.hpp.
//
// Each run starts at the initial state and takes one enabled action after another until the state is
// quiescent or `max_depth` steps were taken, checking `always` properties at every state and
// `at_quiescence` properties at the end. Run i draws from the stream rng::derive(seed, i), so a run — and
// a counterexample — is reproduced from the seed alone. A sampled search never proves anything: without
// a violation its verdict is `bound` ("sampled").
//
// random: every step takes an enabled action uniformly at random.
// pct (Burckhardt, Kothari, Musuvathi and Nagarakatte, "A randomized scheduler with probabilistic
//   guarantees of finding bugs", ASPLOS 2010), with the nodes as PCT's threads. Decision: a copy in
//   flight is an event of its *sender* (which copy arrives first is the race the network decides), a
//   timer or a crash an event of its node. The nodes get the random distinct priorities d, …, d+n−1;
//   d−1 change points are drawn in 1..k; each step runs an enabled event of the enabled node of highest
//   priority (which of its events, uniformly at random), and at the j-th change point that node's
//   priority drops to d−j. When every node has at most one enabled event at a time this is PCT exactly,
//   and a bug of depth d (d ordering constraints between events of different nodes) is found by one run
//   with probability at least 1/(n·k^(d−1)); several events of one node are chosen among at random,
//   which the bound does not cover. k is max_depth when set, else the longest run so far (the first run
//   is then a random walk, which measures it; with d = 1 no k is needed). explore_result::pct_bound
//   uses the k of the last run.
// Not a header to include on its own: run/explorer.hpp includes it at its end.
#pragma once

#ifndef WSAN_RUN_EXPLORER_PARTS
#error "wsan/run/explorer_random.hpp is a part of wsan/run/explorer.hpp: include that instead"
#endif

#include <algorithm>  // std::max, std::sort
#include <chrono>     // std::chrono::steady_clock
#include <cmath>      // std::pow
#include <cstdint>    // std::uint64_t
#include <set>        // std::set
#include <vector>     // std::vector

#include "wsan/core/random.hpp"  // rng

namespace wsan::detail {

template <node_program P>
class random_search {
public:
  using X = explorer<P>;
  using gstate = typename X::gstate;
  using action = typename X::action;
  using property = typename X::property;
  using result = typename X::result;
  using fp = typename X::fp;
  using checker = typename X::checker;
  explicit random_search(const X& x) : x_(x) {}

  result run(const std::vector<property>& props) const {
    const auto& o = x_.opt_;
    if (o.runs == 0) throw std::invalid_argument("explorer: --search random|pct needs at least one run");
    if (o.search == search_order::pct && o.pct_depth == 0) throw std::invalid_argument("explorer: --search pct needs a bug depth d >= 1");
    if (o.reduction == explore_reduction::dpor || o.reduction == explore_reduction::sleep)
      throw std::invalid_argument("explorer: --search random|pct samples runs; reductions dpor and sleep are searches of their own");
    const auto t0 = std::chrono::steady_clock::now();
    result r;
    checker chk(props);
    std::set<fp> seen, quiescent;  // coverage: distinct states (keys) and quiescent states met
    const std::uint64_t n = x_.g_->num_nodes();
    const std::uint64_t step_cap = o.max_depth == ~std::uint64_t{0} ? 100'000 : o.max_depth;
    std::uint64_t k = o.max_depth == ~std::uint64_t{0} ? 0 : o.max_depth;  // PCT's run length
    auto note = [&](const gstate& s) {
      if (seen.size() < o.max_states) seen.insert(x_.visit_key(s));
    };
    for (std::uint64_t run = 0; run < o.runs; ++run) {
      rng g(rng::derive(o.seed, run));
      const bool pct = o.search == search_order::pct && (o.pct_depth == 1 || k > 0 || run > 0);
      std::vector<std::uint64_t> prio(n), change;
      if (pct) {
        std::vector<std::uint64_t> perm(n);
        for (std::uint64_t v = 0; v < n; ++v) perm[v] = v;
        if (!o.testing_pct_fixed_priorities)
          for (std::uint64_t i = n; i > 1; --i) std::swap(perm[i - 1], perm[g.below(i)]);  // Fisher–Yates
        for (std::uint64_t v = 0; v < n; ++v) prio[v] = o.pct_depth + perm[v];
        for (unsigned j = 1; j < o.pct_depth; ++j) change.push_back(1 + g.below(std::max<std::uint64_t>(k, 1)));
      }
      gstate s = x_.initial_state();
      std::vector<action> path;
      note(s);
      if (const property* bad = chk.check(s)) return violated(bad, path, s, run, finish(r, seen, quiescent, k, t0));
      for (std::size_t i : chk.newly_seen) r.witnesses.emplace_back(props[i].name, path);
      std::uint64_t step = 0;
      for (; step < step_cap; ++step) {
        if (x_.out_of_budget(r, 0, 0, t0)) { r.verdict = explore_verdict::bound; return finish(r, seen, quiescent, k, t0); }
        auto acts = x_.expand(s);
        if (acts.empty()) break;
        std::size_t pick = 0;
        if (pct) {
          // the enabled node of highest priority (a tick belongs to no node: priority 0)
          std::uint64_t best = 0;
          for (const auto& a : acts) best = std::max(best, priority(a, prio));
          std::vector<std::size_t> mine;
          for (std::size_t i = 0; i < acts.size(); ++i)
            if (priority(acts[i], prio) == best) mine.push_back(i);
          pick = mine[g.below(mine.size())];
        } else {
          pick = std::size_t(g.below(acts.size()));
        }
        const action a = acts[pick];
        s = x_.apply(s, a);
        path.push_back(a);
        ++r.transitions;
        note(s);
        if (const node_id t = thread(a); pct && t < n)
          for (unsigned j = 0; j < change.size(); ++j)
            if (change[j] == step + 1) prio[t] = o.pct_depth - 1 - j;  // the (j+1)-th change point: d-(j+1)
        if (const property* bad = chk.check(s)) return violated(bad, path, s, run, finish(r, seen, quiescent, k, t0));
        for (std::size_t i : chk.newly_seen) r.witnesses.emplace_back(props[i].name, path);
      }
      ++r.runs;
      r.max_depth = std::max<std::uint64_t>(r.max_depth, path.size());
      if (o.max_depth == ~std::uint64_t{0}) k = std::max<std::uint64_t>(k, path.size());
      if (s.quiescent()) {
        quiescent.insert(x_.visit_key(s));
      } else {
        ++r.unfinished_runs;  // step cap reached: a very long or an infinite run
      }
    }
    r.verdict = explore_verdict::bound;
    r.bound_reason = "sampled";
    return finish(r, seen, quiescent, k, t0);
  }

private:
  /// PCT's thread of an action: the sender of a copy, the node of a timer or crash, none for a tick.
  static node_id thread(const action& a) {
    using K = typename action::kind;
    return a.what == K::deliver || a.what == K::drop || a.what == K::duplicate ? a.from : a.what == K::tick ? no_node : a.to;
  }
  static std::uint64_t priority(const action& a, const std::vector<std::uint64_t>& prio) {
    const node_id t = thread(a);
    return t < prio.size() ? prio[t] : 0;
  }
  /// `done`: the result with its coverage statistics filled in (finish), to which the violation is added.
  static result violated(const property* bad, std::vector<action>& path, const gstate& s, std::uint64_t run, result done) {
    done.verdict = explore_verdict::violated;
    done.violated = bad->name;
    done.counterexample = std::move(path);
    done.violating_state = s;
    done.failing_run = run;
    done.runs = run + 1;
    return done;
  }
  result finish(result& r, const std::set<fp>& seen, const std::set<fp>& quiescent, std::uint64_t k, const std::chrono::steady_clock::time_point& t0) const {
    r.states = seen.size();
    r.distinct_states = seen.size();
    r.quiescent_states = quiescent.size();
    for (const auto& q : quiescent) r.quiescent_fingerprints.push_back(q.first);
    std::sort(r.quiescent_fingerprints.begin(), r.quiescent_fingerprints.end());
    if (x_.opt_.search == search_order::pct && k > 0)
      r.pct_bound = 1.0 / (double(x_.g_->num_nodes()) * std::pow(double(k), double(x_.opt_.pct_depth) - 1.0));
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }
  const X& x_;
};

}  // namespace wsan::detail
