// wsan/run/explorer_search.hpp — the explorer's exhaustive searches: the breadth-first search's visited
// table of discovery tags, breadth-first search on one thread or on T (with the same result), depth-first
// search, and depth-first search over a state graph the parallel breadth-first search stored. Members of
// explorer<P>; the reasoning behind each is in proofs/explorer.md ("The model", "Every core"). A part of
// run/explorer.hpp, which includes it at its end; not a header to include on its own.
#pragma once

#ifndef WSAN_RUN_EXPLORER_PARTS
#error "wsan/run/explorer_search.hpp is a part of wsan/run/explorer.hpp: include that instead"
#endif

namespace wsan {

/// Breadth-first search's visited set: 128-bit keys, each with the least *discovery tag* seen so far,
/// in 2^k stripes (by the key's high bits). A tag names a transition: (id of its source + 1) · 2^24 +
/// its action's index (0 for the initial state). Sources get their ids in breadth-first order, so tags
/// order the transitions exactly as a one-state-at-a-time search takes them, and the least tag of a key
/// is the transition by which that search first found the state.
/// On T threads each stripe has an owner (stripe index mod T), the only thread that ever writes it
/// (phase 2 of run_bfs): no locks, and no cache line of the table moves between cores on a write
/// (with one lock per stripe, taking the lock's and the slot's lines from the other core cost a third
/// of a 2-thread search on this VM's EPYC: proofs/explorer.md, "Every core").
template <node_program P>
struct explorer<P>::tag_table {
  static constexpr std::uint64_t empty = ~std::uint64_t{0};
  struct slot {
    fp key;
    std::uint64_t tag = empty;  // empty = free slot
  };
  struct alignas(64) stripe {  // a line of its own: the owners of neighbouring stripes never share one
    std::vector<slot> slots;  // key and tag side by side: one cache line a probe (as visited_table)
    std::size_t count = 0;
  };
  std::unique_ptr<stripe[]> stripes;
  unsigned bits;
  std::atomic<std::size_t> total_bytes{0};
  static unsigned bits_for(unsigned threads) {
    if (threads <= 1) return 0;
    unsigned b = 10;  // 1024 stripes; at least 16 a thread beyond 64 threads
    while ((std::size_t{1} << b) < 16 * std::size_t(threads)) ++b;
    return b;
  }
  explicit tag_table(unsigned threads) : bits(bits_for(threads)) {
    stripes = std::make_unique<stripe[]>(std::size_t{1} << bits);
    for (std::size_t i = 0; i < (std::size_t{1} << bits); ++i) grow(stripes[i], 1024 >> std::min(bits, 6u));
  }
  std::size_t stripe_of(const fp& k) const { return bits ? std::size_t(k.second >> (64 - bits)) : 0; }
  /// The thread of T that owns key k's stripe.
  unsigned owner(const fp& k, unsigned threads) const { return unsigned(stripe_of(k) % threads); }
  static std::size_t probe(const stripe& st, const fp& k) {
    std::size_t i = std::size_t(k.first) & (st.slots.size() - 1);
    while (st.slots[i].tag != empty && !(st.slots[i].key == k)) i = (i + 1) & (st.slots.size() - 1);
    return i;
  }
  void grow(stripe& st, std::size_t n) {
    std::vector<slot> old(n);
    std::swap(old, st.slots);
    for (const auto& e : old)
      if (e.tag != empty) st.slots[probe(st, e.key)] = e;
    total_bytes += (n - old.size()) * sizeof(slot);
  }
  /// Records the discovery `tag` of key k; returns the key's least tag afterwards. On T threads only the
  /// key's owner may call it.
  std::uint64_t insert_min(const fp& k, std::uint64_t tag) {
    stripe& st = stripes[stripe_of(k)];
    if (2 * (st.count + 1) > st.slots.size()) grow(st, 2 * st.slots.size());
    slot& e = st.slots[probe(st, k)];
    if (e.tag == empty) {
      e = {k, tag}, ++st.count;
      return tag;
    }
    return e.tag = std::min(e.tag, tag);
  }
  /// The key's least tag (empty if absent). Not concurrent with an insert_min into the key's stripe.
  std::uint64_t least(const fp& k) const {
    const stripe& st = stripes[stripe_of(k)];
    return st.slots[probe(st, k)].tag;
  }
  std::size_t bytes() const { return total_bytes; }
  /// As visited_table::peak_bytes: a stripe about to double holds its old and new arrays at once (on
  /// one stripe exactly visited_table's figure; on many, a stripe's share of the table).
  std::size_t peak_bytes(std::size_t margin = explorer_growth_margin) const {
    if (bits == 0) return 2 * (stripes[0].count + margin) > stripes[0].slots.size() ? 3 * bytes() : bytes();
    return bytes() + 2 * (bytes() >> bits) + 2 * margin * sizeof(slot);
  }
};

/// Breadth-first search, on one thread or on T (explore_options::threads, through the executor), with
/// the same result. The frontier is taken in blocks of parents (64 states on one thread, 256·T on T),
/// in id order. On one thread each parent is expanded and each successor's key inserted into the table
/// at once (insert_min): tags rise within a block, so a key's first insertion is its least tag, and a
/// successor whose key holds a smaller one is a hit, dropped there (kept for the comparison when checking
/// fingerprints); then phase 3 below. On T threads, in four phases:
///  1. (parallel, by parent) each parent is expanded — actions, successors and their keys, the costly
///     part — by a worker with its own copy of the explorer (outboxes are per explorer), which reads no
///     table: each transition's key and tag go to the outbox of the worker that owns the key's stripe;
///  2. (parallel, by owner) each owner inserts the keys sent to it (insert_min), then reads each one's
///     least tag back into its transition's record: the first discovery of a key is the transition whose
///     tag is its least. A block's tags all exceed those of earlier blocks, so after it every key first
///     found in the block holds its least tag for good;
///  2b. (parallel, by parent) each first discovery's successor is computed again (apply_into, a pure
///     function of the parent and the action) and kept; the parent is freed; storing the graph, a hit on
///     a state of an earlier block gets that state's id;
///  3. (sequential, cheap) the transitions in tag order: budget checks before each, and each first
///     discovery gets the next id, its record, its property checks and its place in the frontier.
/// Phase 3 visits exactly the states, in exactly the order, of a search that takes one transition at
/// a time and keeps the first discovery of each state (the least tag), so ids, parents, counterexamples,
/// witnesses and budget stops are those of that search (proofs/explorer.md, "Every core";
/// ExplorerParallel.* compares 1 and 2 threads, and catches a phase 2 that settles keys by arrival and a
/// phase 3 out of order). No thread writes a line of the table that another thread reads or writes: on
/// this VM, locked stripes written by both threads cost 2-thread searches a third more CPU than one.
template <node_program P>
auto explorer<P>::run_bfs(const std::vector<property>& props) const -> result {
  const bool parallel = opt_.threads > 1;
  if (parallel && !opt_.executor) throw std::invalid_argument("explorer: threads > 1 needs explore_options::executor (wsan::tbb_executor in wsan/run/tbb_executor.hpp)");
  // search dfs on T threads: store the state graph (every transition: its target's id and the messages
  // it sends, by source in id order) and run the depth-first search over it afterwards
  const bool graph = opt_.search == search_order::dfs;
  // child_base[p]: the id of p's first child (ids are given in tag order, so p's children have the ids
  // child_base[p] .. child_base[p + 1] - 1, in the order of their action indices, index_of_id)
  std::vector<std::uint64_t> first_edge, edge_to, child_base;
  std::vector<std::uint32_t> edge_sent, index_of_id;
  const auto t0 = std::chrono::steady_clock::now();
  result r;
  checker chk(props);
  const unsigned threads = parallel ? opt_.threads : 1;
  tag_table seen(threads);
  struct record { std::uint64_t parent; action via; std::uint64_t depth; };
  std::vector<record> rec;  // by state id
  std::deque<std::pair<std::uint64_t, gstate>> frontier;
  std::size_t frontier_bytes = 0;
  auto path_to = [&](std::uint64_t id) {
    std::vector<action> path;
    for (; rec[id].parent != ~std::uint64_t{0}; id = rec[id].parent) path.push_back(rec[id].via);
    std::reverse(path.begin(), path.end());
    return path;
  };
  auto store = make_store(r);
  const bool checking = opt_.check_fingerprints;
  std::unordered_map<std::uint64_t, std::uint64_t> id_of_tag;  // checking fingerprints: the stored state of a tag
  auto visit = [&](gstate&& s, const fp& key, std::uint64_t tag, std::uint64_t parent, const action& via, std::uint64_t depth) -> bool {
    const std::uint64_t id = rec.size();
    // tags hold id + 1 in 40 bits: 10^12 states, far beyond any memory, but never wrapped silently
    if ((id + 1) >> (64 - tag_action_bits)) throw std::length_error("explorer: more than 2^40 states for breadth-first tags");
    if (checking) id_of_tag.emplace(tag, id);
    if (graph) index_of_id.push_back(std::uint32_t(tag & ((std::uint64_t{1} << tag_action_bits) - 1)));
    store.fresh(id, s);
    rec.push_back({parent, via, depth});
    ++r.states;
    r.max_depth = std::max(r.max_depth, depth);
    if (s.quiescent()) note_quiescent(r, key, s);
    const property* bad = chk.check(s);
    for (std::size_t i : chk.newly_seen) r.witnesses.emplace_back(props[i].name, path_to(id));
    if (bad) {
      r.verdict = explore_verdict::violated;
      r.violated = bad->name;
      r.counterexample = path_to(id);
      r.violating_state = s;
      return false;
    }
    frontier_bytes += state_bytes(s);
    frontier.emplace_back(id, std::move(s));
    return true;
  };
  {
    gstate s0 = initial_state();
    const fp k0 = visit_key(s0);
    seen.insert_min(k0, 0);
    if (!visit(std::move(s0), k0, 0, ~std::uint64_t{0}, action{}, 0)) { finish(r, t0); return r; }
  }
  // A parent's successors that may be new (or, checking fingerprints, every successor), in action order;
  // storing the graph (T threads), the other hits too, as their least tag and target only (hit_record).
  struct successor { std::uint32_t index; bool first; std::uint32_t sent; action via; gstate s; fp key; std::uint64_t least; };
  struct hit_record { std::uint32_t index, sent; std::uint64_t least, to = ~std::uint64_t{0}; };
  // T threads, phases 1-2b: each transition's key, the messages it sends and, once its owner settled it,
  // its key's least tag; the parent's actions, to compute the first discoveries again
  struct transition_record { fp key; std::uint64_t least; std::uint32_t sent; bool first; };
  struct expansion {
    std::uint64_t actions = 0;
    std::size_t parent_bytes = 0;
    std::vector<successor> kept;
    std::vector<hit_record> hits;
    std::vector<action> acts;
    std::vector<transition_record> trans;
  };
  // T threads: a transition's key and tag, sent to the worker that owns the key's stripe (phase 2)
  struct key_message { fp key; std::uint64_t tag; transition_record* at; };
  // A worker's outboxes, one an owner. A first discovery is made twice (in phase 1 for its key, in phase
  // 2b to keep it) rather than kept from phase 1: making every successor in one scratch state whose
  // buffers stay warm costs less than making each in a state of its own, even one recycled from the hits
  // and parents (that was 1.37x against 1.53x on 2 threads: proofs/explorer.md, "Every core").
  struct alignas(64) outbox_set { std::vector<std::vector<key_message>> to; };
  std::vector<outbox_set> outboxes(parallel ? threads : 0);
  for (auto& o : outboxes) o.to.resize(threads);
  // One thread (the stored graph is for T threads only: run() sends dfs on one thread to run_dfs).
  auto expand_into = [&seen, checking](const explorer& x, std::uint64_t parent, const gstate& s, expansion& out) {
    const auto acts = x.expand(s);
    if (acts.size() >> tag_action_bits) throw std::length_error("explorer: a state with 2^24 actions or more");
    out.actions = acts.size();
    gstate t;  // the scratch successor: moved out when kept, its buffers reused for the hits
    for (std::size_t j = 0; j < acts.size(); ++j) {
      std::uint64_t sent = 0;
      x.apply_into(s, acts[j], t, &sent);
      const fp k = x.visit_key(t);
      const std::uint64_t tag = ((parent + 1) << tag_action_bits) | j, least = seen.insert_min(k, tag);
      if (least == tag || checking) out.kept.push_back({std::uint32_t(j), least == tag, std::uint32_t(sent), acts[j], std::move(t), k, least});
    }
  };
  // T threads, phase 1: the parent's transitions' records, each key sent to its owner; nothing kept
  // unless checking fingerprints (then every successor, settled in phase 2b).
  auto expand_keys = [&seen, checking, threads](const explorer& x, std::uint64_t parent, const gstate& s, expansion& out, outbox_set& outbox) {
    out.acts = x.expand(s);
    if (out.acts.size() >> tag_action_bits) throw std::length_error("explorer: a state with 2^24 actions or more");
    out.actions = out.acts.size();
    out.trans.resize(out.acts.size());
    gstate t;  // the scratch successor: its buffers reused (moved out only when checking)
    for (std::size_t j = 0; j < out.acts.size(); ++j) {
      std::uint64_t sent = 0;
      x.apply_into(s, out.acts[j], t, &sent);
      transition_record& tr = out.trans[j];
      tr = {x.visit_key(t), tag_table::empty, std::uint32_t(sent), false};
      outbox.to[seen.owner(tr.key, threads)].push_back({tr.key, ((parent + 1) << tag_action_bits) | j, &tr});
      if (checking) out.kept.push_back({std::uint32_t(j), false, std::uint32_t(sent), out.acts[j], std::move(t), tr.key, tag_table::empty});
    }
  };
  // Storing the graph: the id of the state whose least tag is `least` (visited already: an earlier tag).
  auto id_of_least = [&](std::uint64_t least) -> std::uint64_t {
    if (least == 0) return 0;
    const std::uint64_t p = (least >> tag_action_bits) - 1;
    const auto j = std::uint32_t(least & ((std::uint64_t{1} << tag_action_bits) - 1));
    if (p >= child_base.size()) throw std::logic_error("explorer: the stored graph met a hit before the state's first discovery (out of tag order)");
    const std::uint64_t lo = child_base[p], hi = p + 1 < child_base.size() ? child_base[p + 1] : index_of_id.size();
    const auto at = std::lower_bound(index_of_id.begin() + std::ptrdiff_t(lo), index_of_id.begin() + std::ptrdiff_t(hi), j);
    if (at == index_of_id.begin() + std::ptrdiff_t(hi) || *at != j)
      throw std::logic_error("explorer: the stored graph met a hit before the state's first discovery (out of tag order)");
    return std::uint64_t(at - index_of_id.begin());
  };
  // Each worker's explorer on cache lines of its own: their outboxes and message counters are written on
  // every transition, and sharing a line with the next worker's read-mostly fields made the two threads
  // slower together than one alone.
  struct alignas(64) worker_slot { explorer x; };
  std::vector<worker_slot> workers;
  if (parallel) workers.assign(threads, worker_slot{*this});
  const std::size_t block_size = parallel ? 256 * std::size_t(threads) : 64;
  struct block_t {
    std::vector<std::pair<std::uint64_t, gstate>> parents;
    std::vector<expansion> out;
  };
  auto take = [&](block_t& b) {
    b.parents.clear();
    while (!frontier.empty() && b.parents.size() < block_size) {
      b.parents.push_back(std::move(frontier.front()));
      frontier.pop_front();
    }
    b.out.resize(b.parents.size());
    for (auto& e : b.out) e.actions = 0, e.parent_bytes = 0, e.kept.clear(), e.hits.clear(), e.trans.clear();
    for (auto& o : outboxes)
      for (auto& q : o.to) q.clear();
  };
  auto on_worker = [&](unsigned w) -> const explorer& {
    if (w >= workers.size()) throw std::logic_error("explorer: the executor named a worker beyond threads");
    return workers[w].x;
  };
  // One thread: phase 1 for a parent, which is freed there.
  auto phase1 = [&](block_t& b, std::size_t i) {
    expand_into(*this, b.parents[i].first, b.parents[i].second, b.out[i]);
    b.out[i].parent_bytes = state_bytes(b.parents[i].second);
    { const gstate done = std::move(b.parents[i].second); }
  };
  // T threads: phase 1 for a parent on worker w.
  auto phase1_keys = [&](block_t& b, std::size_t i, unsigned w) {
    if (w >= outboxes.size()) throw std::logic_error("explorer: the executor named a worker beyond threads");
    expand_keys(on_worker(w), b.parents[i].first, b.parents[i].second, b.out[i], outboxes[w]);
  };
  // T threads: phases 2 and 2b. The parent is freed by a worker, not later on the calling thread (that
  // cost 8 % of the 2-thread time: glibc's frees into another thread's arena); phase 3 needs its size only.
  auto phase2 = [&](block_t& b) {
    const std::uint64_t block_first = (b.parents.front().first + 1) << tag_action_bits;
    opt_.executor(threads, [&](std::size_t o, unsigned) {
      for (const auto& from : outboxes)
        for (const key_message& m : from.to[o]) {
          if (opt_.testing_parallel_skip_recheck) {  // the broken variant: settled by arrival, within the block
            const std::uint64_t before = seen.least(m.key);
            seen.insert_min(m.key, m.tag);
            m.at->first = before == tag_table::empty || before >= block_first;
            m.at->least = m.at->first ? m.tag : before;
          } else {
            seen.insert_min(m.key, m.tag);
          }
        }
      if (opt_.testing_parallel_skip_recheck) return;
      for (const auto& from : outboxes)
        for (const key_message& m : from.to[o]) {
          m.at->least = seen.least(m.key);
          m.at->first = m.at->least == m.tag;
        }
    });
    opt_.executor(b.parents.size(), [&](std::size_t i, unsigned w) {
      expansion& e = b.out[i];
      const explorer& x = on_worker(w);
      const gstate& parent = b.parents[i].second;
      if (checking) {
        for (auto& k : e.kept) k.first = e.trans[k.index].first, k.least = e.trans[k.index].least;
      } else {
        gstate t;
        for (std::size_t j = 0; j < e.trans.size(); ++j) {
          const transition_record& tr = e.trans[j];
          if (tr.first) {
            x.apply_into(parent, e.acts[j], t);
            e.kept.push_back({std::uint32_t(j), true, tr.sent, e.acts[j], std::move(t), tr.key, tr.least});
          } else if (graph) {
            // a hit on a state of an earlier block gets its id here, in parallel: those ids are final
            // (the earlier block's phase 3 is done, and this block's has not begun)
            e.hits.push_back({std::uint32_t(j), tr.sent, tr.least, tr.least < block_first ? id_of_least(tr.least) : ~std::uint64_t{0}});
          }
        }
      }
      e.parent_bytes = x.state_bytes(parent);
      { const gstate done = std::move(b.parents[i].second); }
    });
  };
  // phase 3: true when the search ends here (violation or budget; r is final)
  auto phase3 = [&](block_t& b) -> bool {
    std::size_t out_bytes = 0;
    for (const auto& e : b.out) {
      out_bytes += e.hits.size() * sizeof(hit_record);
      for (const auto& x : e.kept) out_bytes += state_bytes(x.s) + sizeof(successor);
    }
    for (std::size_t k = 0; k < b.parents.size(); ++k) {
      const std::size_t i = opt_.testing_parallel_merge_reversed ? b.parents.size() - 1 - k : k;
      frontier_bytes -= std::min(frontier_bytes, b.out[i].parent_bytes);
      const std::uint64_t id = b.parents[i].first, depth = rec[id].depth + 1;
      if (graph) {
        if (first_edge.size() != id) throw std::logic_error("explorer: the stored graph's sources out of id order");
        first_edge.push_back(edge_to.size());
        child_base.push_back(rec.size());
      }
      auto& kept = b.out[i].kept;
      const auto& hits = b.out[i].hits;
      std::size_t next = 0, next_hit = 0;
      for (std::uint64_t j = 0; j < b.out[i].actions; ++j) {
        const std::size_t graph_bytes = graph ? vector_peak_bytes(edge_to, 12) + vector_peak_bytes(first_edge, 20) : 0;
        if (out_of_budget(r, seen.peak_bytes() + vector_peak_bytes(rec) + frontier_bytes + out_bytes + store.bytes() + graph_bytes, depth, t0)) {
          r.verdict = explore_verdict::bound;
          return true;
        }
        ++r.transitions;
        if (next == kept.size() || kept[next].index != j) {  // a hit: dropped in phase 1, or its record for the graph
          if (graph && !opt_.testing_parallel_dfs_drop_hits) {
            if (next_hit == hits.size() || hits[next_hit].index != j) throw std::logic_error("explorer: the stored graph lost a transition");
            edge_to.push_back(hits[next_hit].to != ~std::uint64_t{0} ? hits[next_hit].to : id_of_least(hits[next_hit].least));
            edge_sent.push_back(hits[next_hit++].sent);
            out_bytes -= std::min(out_bytes, sizeof(hit_record));
          }
          continue;
        }
        successor& x = kept[next++];
        out_bytes -= std::min(out_bytes, state_bytes(x.s) + sizeof(successor));
        if (graph && !(opt_.testing_parallel_dfs_drop_hits && !x.first)) {
          // a first discovery gets the id visit gives next; a hit kept for the fingerprint check that of
          // its state's first discovery
          edge_to.push_back(x.first ? rec.size() : id_of_least(x.least));
          edge_sent.push_back(x.sent);
        }
        if (!x.first) {  // a hit kept for the fingerprint check
          if (checking) {
            const auto stored = id_of_tag.find(x.least);
            if (stored == id_of_tag.end()) throw std::logic_error("explorer: breadth-first phase 3 met a hit before the state's first discovery (out of tag order)");
            store.hit(stored->second, x.s);
          }
          continue;
        }
        if (!visit(std::move(x.s), x.key, (id + 1) << tag_action_bits | j, id, x.via, depth)) return true;
      }
    }
    return false;
  };
  block_t cur, nxt;
  take(cur);
  if (parallel) {
    opt_.executor(cur.parents.size(), [&](std::size_t i, unsigned w) { phase1_keys(cur, i, w); });
    phase2(cur);
    // Pipelined: the sequential phase of a block runs as one task beside the expansion of the next one
    // (taken from the frontier before that phase adds to it). Sound because phase 1 does not touch the
    // table, the next block's tags all exceed this block's (so settling them in its phase 2 cannot change
    // this block's least tags), and phase 3 does not touch the table (it reads only its size, for the
    // memory budget).
    for (;;) {
      take(nxt);
      bool stop = false;
      opt_.executor(1 + nxt.parents.size(), [&](std::size_t k, unsigned w) {
        if (k == 0) stop = phase3(cur);
        else phase1_keys(nxt, k - 1, w);
      });
      if (stop) { finish(r, t0); return r; }
      if (nxt.parents.empty()) {  // the frontier was empty before cur's phase 3: take what it added
        take(nxt);
        if (nxt.parents.empty()) break;
        opt_.executor(nxt.parents.size(), [&](std::size_t i, unsigned w) { phase1_keys(nxt, i, w); });
      }
      phase2(nxt);
      std::swap(cur, nxt);
    }
  } else {
    while (!cur.parents.empty()) {
      for (std::size_t i = 0; i < cur.parents.size(); ++i) phase1(cur, i);
      if (phase3(cur)) { finish(r, t0); return r; }
      take(cur);
    }
  }
  if (const property* unmet = chk.unmet_sometimes()) { r.verdict = explore_verdict::violated; r.violated = unmet->name; }
  if (graph && r.verdict == explore_verdict::holds) {
    first_edge.push_back(edge_to.size());
    r.max_depth = 0;  // the depth-first search's, below
    dfs_over_graph(r, first_edge, edge_to, edge_sent);
  }
  finish(r, t0);
  return r;
}

/// The depth-first search of run_dfs over a stored state graph (sources by id, each source's edges in
/// action order, state 0 the initial one): the same traversal, so the same cycle found first, the same
/// termination counterexample, the same depth and the same longest and shortest message counts.
template <node_program P>
void explorer<P>::dfs_over_graph(result& r, const std::vector<std::uint64_t>& first, const std::vector<std::uint64_t>& to, const std::vector<std::uint32_t>& sent) const {
  const std::size_t n = first.size() - 1;
  constexpr std::uint64_t none = ~std::uint64_t{0};
  std::vector<char> colour(n, 0);  // 0 new, 1 on the stack, 2 finished
  std::vector<std::uint64_t> most(n, 0), fewest(n, none);
  struct frame { std::uint64_t id, next; };
  std::vector<frame> stack{{0, first[0]}};
  colour[0] = 1;
  bool cycle = false;
  while (!stack.empty()) {
    frame& top = stack.back();
    if (top.next == first[top.id + 1]) {
      const std::uint64_t id = top.id;
      colour[id] = 2;
      if (fewest[id] == none) fewest[id] = 0;
      stack.pop_back();
      if (!stack.empty()) {
        const std::uint64_t p = stack.back().id, w = sent[stack.back().next - 1];
        most[p] = std::max(most[p], w + most[id]);
        fewest[p] = std::min(fewest[p], w + fewest[id]);
      }
      continue;
    }
    const std::uint64_t e = top.next++, v = to[e];
    if (colour[v] == 0) {
      colour[v] = 1;
      stack.push_back({v, first[v]});
      r.max_depth = std::max<std::uint64_t>(r.max_depth, stack.size() - 1);
    } else if (colour[v] == 1) {
      cycle = true;
      if (opt_.check_termination) {  // the path of the stack and the back edge, as run_dfs gives it
        gstate s = initial_state();
        r.counterexample.clear();
        for (const auto& f : stack) {
          const auto acts = expand(s);
          const action a = acts.at(f.next - 1 - first[f.id]);
          r.counterexample.push_back(a);
          s = apply(s, a);
        }
        r.verdict = explore_verdict::violated;
        r.violated = "termination";
        r.violating_state = std::move(s);
        return;
      }
    } else {
      const std::uint64_t p = top.id, w = sent[e];
      most[p] = std::max(most[p], w + most[v]);
      fewest[p] = std::min(fewest[p], w + fewest[v]);
    }
  }
  r.termination_checked = !cycle;
  if (!cycle) {
    const std::uint64_t start_sent = initial_messages();
    r.max_messages = start_sent + most[0];
    r.min_messages = start_sent + fewest[0];
  }
}

/// Depth-first search (one thread): termination, exact largest and smallest message counts.
template <node_program P>
auto explorer<P>::run_dfs(const std::vector<property>& props) const -> result {
  const auto t0 = std::chrono::steady_clock::now();
  result r;
  checker chk(props);
  visited_table seen;
  // Per state id: on the DFS stack?, finished?, most/fewest messages from here to quiescence.
  std::vector<char> on_stack;
  std::vector<std::uint64_t> most, fewest;  // fewest = none yet while exploring: ~0
  constexpr std::uint64_t none = ~std::uint64_t{0};
  std::uint64_t last_id = 0;
  auto fold = [&](std::uint64_t parent, std::uint64_t child, std::uint64_t w) {
    most[parent] = std::max(most[parent], w + most[child]);
    fewest[parent] = std::min(fewest[parent], w + fewest[child]);
  };
  struct frame { std::uint64_t id; gstate s; std::vector<action> acts; std::size_t next = 0; std::uint64_t pending_sent = 0; };
  std::vector<frame> stack;
  gstate scratch;
  std::size_t stack_bytes = 0;
  bool cycle = false, bounded = false;
  auto path_of_stack = [&]() {
    std::vector<action> path;
    for (std::size_t i = 0; i + 1 < stack.size(); ++i) path.push_back(stack[i].acts[stack[i].next - 1]);
    return path;
  };
  auto store = make_store(r);
  auto enter = [&](gstate&& s) -> int {  // 1 pushed, 0 already seen (id in last_id), -1 violation
    const auto f = visit_key(s);
    const auto [id, fresh] = seen.insert(f, on_stack.size());
    last_id = id;
    if (!fresh) { store.hit(id, s); return 0; }
    store.fresh(id, s);
    on_stack.push_back(1);
    most.push_back(0);
    fewest.push_back(none);
    ++r.states;
    if (s.quiescent()) note_quiescent(r, f, s);
    auto acts = expand(s);
    stack_bytes += state_bytes(s) + acts.capacity() * sizeof(action);
    stack.push_back({id, std::move(s), std::move(acts), 0, 0});
    r.max_depth = std::max<std::uint64_t>(r.max_depth, stack.size() - 1);
    const property* bad = chk.check(stack.back().s);
    for (std::size_t i : chk.newly_seen) r.witnesses.emplace_back(props[i].name, path_of_stack());
    if (bad) {
      r.verdict = explore_verdict::violated;
      r.violated = bad->name;
      r.counterexample = path_of_stack();
      r.violating_state = stack.back().s;
      return -1;
    }
    return 1;
  };
  if (enter(initial_state()) < 0) { finish(r, t0); return r; }
  while (!stack.empty()) {
    frame& top = stack.back();
    if (top.next == top.acts.size()) {  // finished: fold the message counts into the parent
      const std::uint64_t id = top.id;
      on_stack[id] = 0;
      if (fewest[id] == none) fewest[id] = 0;  // quiescent (or only back edges): no further messages
      stack_bytes -= std::min(stack_bytes, state_bytes(top.s) + top.acts.capacity() * sizeof(action));
      stack.pop_back();
      if (!stack.empty()) fold(stack.back().id, id, stack.back().pending_sent);
      continue;
    }
    if (out_of_budget(r, seen.peak_bytes() + vector_peak_bytes(on_stack, 17) + stack_bytes + store.bytes(), stack.size(), t0)) { bounded = true; break; }
    const action a = top.acts[top.next++];
    ++r.transitions;
    std::uint64_t sent = 0;
    apply_into(top.s, a, scratch, &sent);  // enter moves it out only when the state is new
    top.pending_sent = sent;
    const int e = enter(std::move(scratch));
    if (e < 0) { finish(r, t0); return r; }
    if (e == 0) {  // already seen: a back edge to the stack is a cycle; else fold its finished counts
      const std::uint64_t id = last_id;
      if (on_stack[id]) {
        cycle = true;
        if (opt_.check_termination) {
          r.verdict = explore_verdict::violated;
          r.violated = "termination";
          r.counterexample = path_of_stack();
          r.counterexample.push_back(a);
          r.violating_state = replay(r.counterexample);
          finish(r, t0);
          return r;
        }
        continue;
      }
      fold(stack.back().id, id, sent);
    }
  }
  if (bounded) {
    r.verdict = explore_verdict::bound;
    finish(r, t0);
    return r;
  }
  if (const property* unmet = chk.unmet_sometimes()) { r.verdict = explore_verdict::violated; r.violated = unmet->name; }
  r.termination_checked = !cycle;
  if (!cycle) {
    // Messages sent by the starts are not on any edge: count them from the initial state.
    const std::uint64_t start_sent = initial_messages();
    r.max_messages = start_sent + most[0];
    r.min_messages = start_sent + fewest[0];
  }
  finish(r, t0);
  return r;
}

}  // namespace wsan
