// wsan/run/explorer_model.hpp — the vocabulary of the interleaving explorer (run/explorer.hpp): network
// semantics, search orders, reductions and their declarations, options, actions, global states,
// properties and results. Split from the search so that each part can be read alone; the model itself
// is described at the top of run/explorer.hpp and in proofs/explorer.md.
#pragma once

#include <atomic>  // std::atomic

#include <cstdint>     // std::uint64_t, std::uint32_t
#include <cstdio>      // std::snprintf
#include <functional>  // std::function
#include <optional>    // std::optional
#include <span>        // std::span
#include <stdexcept>   // std::invalid_argument
#include <string>      // std::string
#include <utility>     // std::pair, std::move
#include <vector>      // std::vector

#include "wsan/core/program.hpp"
#include "wsan/core/topology.hpp"

namespace wsan {

enum class network_semantics { unordered, fifo };
/// bfs, dfs: exhaustive. random, pct: sampled runs for bug finding (wsan/run/explorer_random.hpp), which
/// never prove anything (verdict bound "sampled" without a violation).
enum class search_order { bfs, dfs, random, pct };
enum class explore_verdict { holds, violated, bound };
/// Reductions. `none`: every enabled action from every state. `noop`: when some delivery leaves its
/// receiver's state unchanged and has no effect, it is the only action explored from that state (an
/// ample set of one). Sound — the same quiescent states and the same verdicts for `at_quiescence`
/// properties and for `always` properties that read node states only — for programs whose ignored
/// messages stay ignored: a delivery that changes nothing would change nothing in every later state of
/// the receiver. Programs declare this with `static constexpr bool ignored_messages_stay_ignored = true`;
/// tests compare both reductions on many networks. Such a delivery removes a copy and adds none, so it
/// closes no cycle (the cycle proviso holds).
/// `tick_order` (timed mode only): within one tick, the events of different nodes are taken in node
/// order — every event of node v before any of node w > v (a cursor in the state; a tick resets it). It is
/// a persistent-set reduction: in timed mode an event of one node cannot enable or disable an event of
/// another node in the same tick (copies it sends are delivered at least one tick later, timers it sets
/// fire at least one tick later), so every interleaving of a tick equals its node-sorted version, node by
/// node. Exact for `at_quiescence` properties, for `always` properties declared `node_local` (a
/// conjunction of per-node predicates: each node passes through the same local states) and for message
/// counts; `sometimes` properties and other `always` properties are refused. Every order of the events of
/// one node in one tick, and every choice of delay, is still explored.
/// `dpor` (untimed, unordered, no faults): dynamic partial-order reduction, a depth-first search in the
/// manner of Flanagan and Godefroid (POPL 2005) with sleep sets and a table of explored states (each with
/// a summary of the races below it), with each in-flight copy and pending timer as one "process". Two events are dependent when they happen at the same node and the earlier one changes
/// something there; deliveries to different nodes commute. For programs that declare
/// `ignored_messages_stay_ignored`, a delivery that changes nothing is independent of every later event
/// (it stays ignored), and is taken alone, as under `noop`. An event that cancels a pending timer disables
/// it; the cancelled firing races with it and is added to the backtrack set of the state before it (an
/// outside audit found runs missed without this; proofs/explorer.md, "Soundness audit"). Under these
/// rules, and the refusals below (an event disables only its own node's timers), the search explores a
/// persistent set in every state it visits, hence at least one run of every Mazurkiewicz trace of
/// complete runs: exact for
/// `at_quiescence` properties, the set of quiescent states, termination (an infinite run has an explored
/// image, which repeats a state on the search path) and the largest and fewest message counts (equivalent
/// runs send the same messages), and `always` properties declared node_local. Other `always` and
/// `sometimes` properties (not reading in-flight copies) are preserved by a visibility dependence: an
/// event that changes what such a property reads of its node (its `observes` projection, by default the
/// node's state, timers and actuators) is dependent with every other such event, so every explored trace
/// passes through the property's values in the same order as each run it represents; a property whose
/// value changes at an event classified invisible is reported as a usage error.
/// `sleep` (same restrictions): sleep sets alone, with the same table of explored states. Every reachable
/// state is still visited (so every property is preserved, including `always`, `sometimes` and those that
/// read the in-flight copies); what is pruned is the re-execution of orders of independent events that a
/// sibling already covers. It is the baseline against which dpor's persistent sets are measured.
enum class explore_reduction { none, noop, tick_order, dpor, sleep };

template <class P>
concept declares_ignored_messages_stay_ignored = requires { requires P::ignored_messages_stay_ignored; };
/// For per-destination bags (explore_options::merge_senders): on_message's outcome does not depend on
/// its `from` argument (the same new state and the same effects, whoever sent the copy).
template <class P>
concept declares_handler_ignores_sender = requires { requires P::handler_ignores_sender; };

/// A vertex-coloured directed graph handed to a canonical labeller. `cell[v]` numbers v's colour class;
/// the classes are ordered by number and every number below the largest is used.
struct coloured_digraph {
  std::uint32_t n = 0;
  std::vector<std::uint32_t> cell;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> arcs;
  /// false: an undirected graph (every arc is given in both directions), which nauty refines far better
  /// than a digraph.
  bool digraph = true;
};
/// A canonical labelling: the vertices in canonical order (lab[i] is the vertex placed at position i),
/// with every colour class kept in its range of positions (cell 0 first). Two coloured digraphs that are
/// isomorphic by a colour-preserving map must get labellings under which they become the same digraph:
/// that is what nauty's densenauty computes (wsan/run/nauty_labeller.hpp).
struct canonical_labelling {
  std::vector<std::uint32_t> lab;
  double group_size = 1;  ///< the order of the digraph's colour-preserving automorphism group
  /// Generators of that group (each a permutation of the vertices: v goes to generators[k][v]); may be
  /// empty, and then the explorer labels every state (explore_options::enumerate_group_up_to).
  std::vector<std::vector<std::uint32_t>> generators;
};
using canonical_labeller = std::function<canonical_labelling(const coloured_digraph&)>;
/// For symmetry reduction: the program behaves the same on nodes of the same class, whatever their names.
template <class P>
concept declares_symmetry_flag = requires { requires P::symmetric_under_automorphisms; };
/// The program's states, messages and timer ids hold no node name (so renaming nodes leaves them alone).
template <class P>
concept declares_no_node_ids = requires { requires P::values_hold_no_node_ids; };
/// The program renames the node names its states and messages hold: rename(x, perm) replaces every node
/// name v inside x by perm[v] (perm is a permutation of the nodes; no_node stays no_node). Timer ids are
/// renamed by `rename_timer(t, perm)` when the program has it, else taken to name no node.
template <class P>
concept renames_node_ids = requires(const P& p, const typename P::state& s, const typename P::message& m, std::span<const node_id> perm) {
  { p.rename(s, perm) } -> std::same_as<typename P::state>;
  { p.rename(m, perm) } -> std::same_as<typename P::message>;
};
template <class P>
concept renames_timer_ids = requires(const P& p, timer_id t, std::span<const node_id> perm) {
  { p.rename_timer(t, perm) } -> std::convertible_to<timer_id>;
};
/// Everything symmetry reduction needs: the declaration, node classes, and either the statement that no
/// value holds a node name or the renaming of the names they hold (issue: a state holding a `parent` that
/// is compared unrenamed makes the orbit key wrong, and the search then misses states).
template <class P>
concept declares_symmetric = declares_symmetry_flag<P> && (declares_no_node_ids<P> || renames_node_ids<P>) && requires(const P& p, node_id v) {
  { p.node_class(v) } -> std::convertible_to<std::uint64_t>;
};

inline const char* to_string(network_semantics s) { return s == network_semantics::fifo ? "fifo" : "unordered"; }
inline const char* to_string(search_order s) { return s == search_order::dfs ? "dfs" : s == search_order::random ? "random" : s == search_order::pct ? "pct" : "bfs"; }
inline const char* to_string(explore_reduction r) {
  return r == explore_reduction::noop ? "noop" : r == explore_reduction::tick_order ? "tick-order" : r == explore_reduction::dpor ? "dpor" : r == explore_reduction::sleep ? "sleep" : "none";
}
inline const char* to_string(explore_verdict v) {
  return v == explore_verdict::holds ? "holds" : v == explore_verdict::violated ? "violated" : "bound";
}

/// Runs task(i, worker) for every i < tasks and returns when all have run, rethrowing an exception one of
/// them threw. `worker` names the calling thread, below the explorer's `threads`: two calls with one
/// worker never overlap. wsan/run/tbb_executor.hpp gives one on oneTBB (work stealing).
using explore_executor = std::function<void(std::size_t tasks, const std::function<void(std::size_t, unsigned)>& task)>;

struct explore_options {
  network_semantics semantics = network_semantics::unordered;
  search_order search = search_order::bfs;
  explore_reduction reduction = explore_reduction::none;
  bool lossy = false;                 ///< drop actions
  unsigned max_drops = ~0u;           ///< lossy: at most this many drops per run ("k losses" proofs)
  unsigned max_crashes = 0;           ///< crash actions, at most this many per run
  unsigned max_duplicates = 0;        ///< duplicate actions, at most this many per run
  std::uint64_t max_states = 10'000'000;
  std::uint64_t max_depth = ~std::uint64_t{0};
  std::uint64_t max_memory_mib = 4096;  ///< estimate of the explorer's own tables and frontier
  double max_seconds = 1e300;
  /// When set and true, the search stops at its next step with verdict bound and bound_reason
  /// "interrupted", its statistics intact (wsan explore sets it from SIGINT).
  const std::atomic<bool>* stop = nullptr;
  /// Breadth-first search on this many threads through `executor` (proofs/explorer.md, "Every core");
  /// with search dfs, the parallel breadth-first search stores the state graph and the depth-first
  /// search then runs over the stored graph (termination, exact message counts):
  /// each chunk of the frontier is expanded in parallel (successors and their keys) and merged in the
  /// sequential order, so states, ids, verdicts, counterexamples and witnesses are those of one thread.
  /// The program's const handlers then run concurrently on different states; properties do not.
  unsigned threads = 1;
  explore_executor executor = {};
  /// search random | pct: the number of runs, the seed they are drawn from (run i from
  /// rng::derive(seed, i)), and PCT's bug depth d. Each run ends at quiescence or after max_depth steps
  /// (100 000 when max_depth is unset); distinct states are counted up to max_states.
  std::uint64_t runs = 1000;
  std::uint64_t seed = 1;
  unsigned pct_depth = 3;
  bool check_termination = true;      ///< DFS only: report cycles (infinite runs) as violations
  /// Timed mode: discrete ticks; a copy is delivered 1..`delta` ticks after its send, a timer of delay d
  /// fires exactly max(1, ⌈d⌉) ticks after it is set (as in the rounds driver), and every ordering of the
  /// events of one tick is explored. Time itself is not part of the state (programs never read a clock):
  /// copies carry their age and timers their remaining ticks.
  bool timed = false;
  std::uint32_t delta = 1;
  /// Untimed: a pending timer may fire only when no copy is in flight (SPIN's usual reading of
  /// `timeout`: timers are slower than any message). The setting in which timeout-based protocols such
  /// as Algorithm 6 are usually stated; without it every timer races with every message. Refused with
  /// timed mode (which has real time) and with dpor and sleep (a delivery to one node would enable a
  /// timer at another, which their independence relation does not allow).
  bool timers_at_quiescence = false;
  /// Symmetry reduction: states equal up to an automorphism of the graph that preserves every node's
  /// class (P::node_class) are one state. Needs a program that declares `symmetric_under_automorphisms`
  /// (its behaviour does not depend on node names beyond their class) and properties invariant under
  /// those automorphisms. Brute-force automorphisms: at most 9 nodes.
  bool symmetry = false;
  /// Reduction dpor: detect races and backtrack (always true in use; false only lets the tests show that
  /// the search then misses runs, i.e. that they can catch a broken reduction).
  bool dpor_detect_races = true;
  /// Reduction dpor: keep a table of explored states with a summary of the race partners below each
  /// (stateful DPOR). False: the stateless search, which may explore a state many times.
  bool dpor_state_caching = true;
  /// Reduction dpor, stateful: detect races with the race partners summarised below a cached state
  /// (always true in use; false only lets the tests show that the summaries are needed).
  bool dpor_use_summaries = true;
  /// Reductions dpor and sleep: a deliberately wrong independence relation (events at one node commute),
  /// only for the tests that show a broken sleep set is caught. Never set it otherwise.
  bool testing_wrong_independence = false;
  /// Reduction dpor: forget that an event which cancels a pending timer races with that timer's firing
  /// (the defect found by an outside audit), only for the tests that show the campaign catches it.
  bool testing_ignore_disabling = false;
  /// Reduction dpor: treat visible events as independent (no visibility dependence), only for the tests
  /// that show the campaign catches the missed violations of global invariants. Never set it otherwise.
  bool testing_ignore_visibility = false;
  /// Symmetry: hash node states and messages unrenamed even when the program renames node ids (the
  /// defect found by an outside audit), only for the tests that show the campaign catches it.
  bool testing_symmetry_without_renaming = false;
  /// Symmetry by enumerated automorphisms with merge_senders: leave each node's bag of copies out of its
  /// lanes (explorer::symmetric_fingerprint), only for the test that shows the orbit check catches it.
  bool testing_key_without_bags = false;
  /// Keep every visited state in full and compare it with `==` on every fingerprint hit (with symmetry:
  /// up to the automorphisms); two different states with one fingerprint throw std::logic_error naming
  /// the component whose hash_value failed to tell them apart. Costs the memory of every state. Also
  /// switched on by the environment variable WSAN_EXPLORE_CHECK_FINGERPRINTS=1 (the test suite runs its
  /// explorer cases once that way).
  bool check_fingerprints = false;
  /// Keep every quiescent state reached in the result (explore_result::quiescent), for comparisons
  /// across reductions and for users who want the terminal states themselves.
  bool keep_quiescent_states = false;
  /// Liveness: skip the search for cycles of pending states (so infinite runs without the goal go
  /// unseen), only for the tests that show the campaign catches it. Never set it otherwise.
  bool testing_liveness_without_cycles = false;
  /// Absorb dead copies (proofs/explorer.md, "Absorbing dead copies"): a copy whose delivery would leave
  /// its receiver unchanged and record no effect is removed at once — when it is sent to a receiver that
  /// already ignores it, and when its receiver's state changes so that it now ignores it. No stored state
  /// then holds a copy its receiver would ignore. Needs a program that declares
  /// ignored_messages_stay_ignored. Exact for at-quiescence properties, the quiescent states, termination,
  /// the largest and fewest message counts, and `always`/`sometimes` properties that read node states
  /// only; refused with duplicates and loss (a dead copy could be duplicated or its drop counted), timed
  /// mode, tick-order, sleep and dpor, and properties that read in-flight copies. Composes with symmetry
  /// and merge_senders.
  bool absorb = false;
  /// Per-destination bags: the copies in flight to a node are one multiset, senders forgotten (two states
  /// that differ only in who sent which copy are one state). Needs a program that declares
  /// handler_ignores_sender. Unordered semantics only; refused with dpor and sleep and with properties
  /// that read in-flight copies. Counterexamples still name real senders (each stored state keeps the
  /// senders of the run that reached it first).
  bool merge_senders = false;
  /// Symmetry by canonical labelling (with symmetry = true): each state is keyed by the canonical form of
  /// a coloured digraph built from the graph and the state (nodes coloured by class, state, timers and
  /// actuators; one extra vertex per link with copies, coloured by the multiset it carries), so states
  /// in one orbit of the class-preserving automorphisms get one key and states in different orbits
  /// different keys. No node cap. Needs a program that declares values_hold_no_node_ids (a state holding
  /// node names would colour nodes by names); others use the brute-force automorphisms (at most 9 nodes).
  canonical_labeller labeller = {};
  /// Symmetry with a labeller: when the graph's class-preserving group has at most this many elements
  /// and the labeller gives its generators, the group is enumerated once and a state's key is its least
  /// fingerprint over the group, as without a labeller (no labelling per state: a fingerprint under a
  /// renaming costs about a hundredth of a nauty call). 0: label every state.
  std::uint32_t enumerate_group_up_to = 64;
  /// Enumerate the generators only, not the group they generate (the broken variant the tests must catch:
  /// the key is then not the same for every state of an orbit). Never set it otherwise.
  bool testing_generators_only = false;
  /// Absorb: count a delivery that changes its receiver's state not but sends messages as dead (the broken
  /// variant the campaign must catch). Never set it otherwise.
  bool testing_absorb_ignoring_effects = false;
  /// Allow absorb with dpor, which loses runs (the defect found on GTnv~{, which the campaign must catch).
  /// Never set it otherwise.
  bool testing_dpor_absorb = false;
  /// merge_senders without the program's declaration (the broken variant the campaign must catch).
  bool testing_merge_senders_undeclared = false;
  /// Canonical labelling that forgets node classes (the broken variant the campaign must catch).
  bool testing_labeller_without_classes = false;
  /// threads > 1: take each block's parents in reverse order in the sequential phase (as a merge in the
  /// order the workers finish might), the broken variant ExplorerParallel must catch. Never set it otherwise.
  bool testing_parallel_merge_reversed = false;
  /// threads > 1: the owner settles a key by arrival, not by its least tag (so two transitions of a block
  /// to one new state both count as its first discovery), the broken variant ExplorerParallel must catch.
  bool testing_parallel_skip_recheck = false;
  /// search dfs with threads > 1: leave out the transitions that end in a state found before (the
  /// hits) from the stored graph, so back edges and folds through them are lost: the broken variant
  /// ExplorerParallelDfs must catch (wrong counts, a cycle missed). Never set it otherwise.
  bool testing_parallel_dfs_drop_hits = false;
  /// search pct: keep the nodes' priorities in id order instead of drawing them (the broken scheduler the
  /// tests must catch: it misses bugs PCT's bound promises to find). Never set it otherwise.
  bool testing_pct_fixed_priorities = false;
};

/// One action, described by content (not by index), so that a path replays on any representative.
template <class Msg>
struct explore_action {
  enum class kind : std::uint8_t { deliver, fire, drop, duplicate, crash, tick } what = kind::deliver;
  node_id from = no_node, to = no_node;  ///< deliver/drop/duplicate: the link; fire/crash: `to` is the node
  timer_id timer = 0;
  std::uint32_t position = 0;  ///< fifo drop/duplicate: the copy's position on its link (0 = head)
  std::uint32_t age = 0;       ///< timed mode: the copy's age in ticks (copies of different ages differ)
  Msg msg{};
  friend bool operator==(const explore_action&, const explore_action&) = default;

  const char* name() const {
    switch (what) {
      case kind::deliver: return "deliver";
      case kind::fire: return "fire";
      case kind::drop: return "drop";
      case kind::duplicate: return "duplicate";
      case kind::crash: return "crash";
      case kind::tick: return "tick";
    }
    return "?";
  }
};

/// The global state of the explored system.
template <node_program P>
struct global_state {
  using message = typename P::message;
  struct in_flight {
    node_id from, to;
    message msg;
    std::uint32_t age = 0;  ///< timed mode: ticks since the send
    friend bool operator==(const in_flight&, const in_flight&) = default;
  };
  struct pending_timer {
    node_id node;
    timer_id timer;
    std::uint32_t remaining = 0;  ///< timed mode: ticks until it fires (0: due now)
    friend bool operator==(const pending_timer&, const pending_timer&) = default;
    friend auto operator<=>(const pending_timer&, const pending_timer&) = default;
  };
  std::vector<typename P::state> nodes;
  std::vector<char> alive;
  std::vector<in_flight> msgs;                              ///< fifo: in send order (per link order matters)
  std::vector<pending_timer> timers;                        ///< pending, sorted
  std::vector<std::pair<node_id, frequency>> actuators;     ///< active, sorted (amplitude not tracked)
  std::uint32_t crashes = 0, duplicates = 0, drops = 0;
  node_id cursor = 0;  ///< reduction tick_order: the lowest node that may still act in this tick

  bool quiescent() const { return msgs.empty() && timers.empty(); }
};

/// A named property over global states.
template <node_program P>
struct explore_property {
  enum class kind { always, at_quiescence, sometimes, eventually, leads_to } when = kind::always;
  std::string name;
  std::function<bool(const global_state<P>&)> holds;
  /// Set when `holds` reads the in-flight copies: such properties are not preserved by reductions.
  bool reads_messages = false;
  /// Set when `holds` is a conjunction of per-node predicates (needed by reduction tick_order for
  /// `always` properties).
  bool node_local = false;
  /// leads_to: the premise p of "p leads to q" (q is `holds`).
  std::function<bool(const global_state<P>&)> trigger = {};
  /// Reduction dpor, `always` and `sometimes` properties that are not node_local: what `holds` reads of
  /// node v, as a value of v's local state. When set, the property promises to be a function of the
  /// values observes(v, nodes[v]) over all nodes (reading no timers, actuators or messages); unset, it
  /// may read every node's state, timers and actuators. An event is *visible* when it changes what some
  /// such property reads at its node, and dpor makes visible events mutually dependent (proofs/
  /// explorer.md, "Invariants under dpor"). A finer projection means fewer visible events, more reduction.
  /// Set by hand, it is a promise the search can only spot-check (an explored event classified invisible
  /// that changes the property's value is reported); `always_observing` makes it true by construction.
  std::function<std::uint64_t(node_id, const typename P::state&)> observes = {};

  static explore_property always(std::string n, std::function<bool(const global_state<P>&)> f) { return {kind::always, std::move(n), std::move(f)}; }
  static explore_property at_quiescence(std::string n, std::function<bool(const global_state<P>&)> f) { return {kind::at_quiescence, std::move(n), std::move(f)}; }
  /// "Some run reaches a state where f holds" (violated when no explored state satisfies it).
  static explore_property sometimes(std::string n, std::function<bool(const global_state<P>&)> f) { return {kind::sometimes, std::move(n), std::move(f)}; }
  /// Liveness: "every maximal run reaches a state where f holds". No fairness is assumed: every run
  /// counts, including infinite runs that starve an enabled delivery or timer for ever, and runs that
  /// end (quiescence) count as maximal. Checked on the product of the state graph with a one-bit
  /// monitor; a counterexample is a finite run ending in a quiescent state, or a lasso (a stem and a
  /// cycle, explore_result::lasso_start) along which f never holds. Reduction none only.
  static explore_property eventually(std::string n, std::function<bool(const global_state<P>&)> f) { return {kind::eventually, std::move(n), std::move(f)}; }
  /// Liveness: "every reachable state where p holds is followed, on every maximal run from it, by a state
  /// where q holds" (p leads to q; the same fairness-free reading as `eventually`).
  static explore_property leads_to(std::string n, std::function<bool(const global_state<P>&)> p, std::function<bool(const global_state<P>&)> q) {
    explore_property x{kind::leads_to, std::move(n), std::move(q)};
    x.trigger = std::move(p);
    return x;
  }
  /// A global invariant that sees only obs(v, nodes[v]) for every node v (f gets them in node order):
  /// its dpor projection is right by construction, and only events that change an observation are visible.
  static explore_property always_observing(std::string n, std::function<std::uint64_t(node_id, const typename P::state&)> obs,
                                           std::function<bool(std::span<const std::uint64_t>)> f) {
    return observing(kind::always, std::move(n), std::move(obs), std::move(f));
  }
  /// "Some run reaches a state whose observations satisfy f" (as `always_observing`).
  static explore_property sometimes_observing(std::string n, std::function<std::uint64_t(node_id, const typename P::state&)> obs,
                                              std::function<bool(std::span<const std::uint64_t>)> f) {
    return observing(kind::sometimes, std::move(n), std::move(obs), std::move(f));
  }
  bool liveness() const { return when == kind::eventually || when == kind::leads_to; }

private:
  static explore_property observing(kind k, std::string n, std::function<std::uint64_t(node_id, const typename P::state&)> obs,
                                    std::function<bool(std::span<const std::uint64_t>)> f) {
    if (!obs || !f) throw std::invalid_argument("explore_property: \"" + n + "\" needs an observation and a predicate");
    explore_property x{k, std::move(n), {}};
    x.holds = [obs, f](const global_state<P>& s) {
      std::vector<std::uint64_t> o(s.nodes.size());
      for (std::size_t v = 0; v < o.size(); ++v) o[v] = obs(node_id(v), s.nodes[v]);
      return f(o);
    };
    x.observes = std::move(obs);
    return x;
  }
};

template <node_program P>
struct explore_result {
  explore_verdict verdict = explore_verdict::holds;
  std::string violated;              ///< the property's name (or "termination")
  std::string bound_reason;          ///< which limit was hit, when verdict == bound
  std::uint64_t states = 0, transitions = 0, quiescent_states = 0, max_depth = 0;
  double seconds = 0;
  bool termination_checked = false;  ///< true when the search proved there is no cycle (DFS, no bound)
  /// Reductions dpor and sleep: quiescent states entered (stateless dpor: one or more per Mazurkiewicz
  /// trace of complete runs), and distinct states among the states entered (`states` counts re-entries).
  std::uint64_t runs = 0, distinct_states = 0;
  /// DFS without bound: the most and fewest messages (broadcasts + sends) over all complete runs.
  std::optional<std::uint64_t> max_messages, min_messages;
  std::vector<explore_action<typename P::message>> counterexample;  ///< from the initial state
  /// The state the counterexample ends in (the violating state; for termination the repeated state).
  std::optional<global_state<P>> violating_state;
  /// For each `sometimes` property that holds: a path from the initial state to a state satisfying it
  /// (BFS: a shortest one), by property name.
  std::vector<std::pair<std::string, std::vector<explore_action<typename P::message>>>> witnesses;
  /// Liveness counterexamples that are lassos: the cycle is counterexample[*lasso_start ..], and it
  /// leads back to the state before counterexample[*lasso_start].
  std::optional<std::size_t> lasso_start;
  std::vector<std::uint64_t> quiescent_fingerprints;                ///< sorted (first 64 bits)
  std::vector<global_state<P>> quiescent;                           ///< explore_options::keep_quiescent_states
  std::uint64_t fingerprint_checks = 0;  ///< check_fingerprints: fingerprint hits compared in full
  /// search random | pct: the run that found the violation (reproduced by the same seed), the runs that
  /// reached the step cap without quiescence, and PCT's lower bound on the probability that one run finds
  /// a bug of depth d, 1/(n·k^(d−1)) with k the run length used.
  std::optional<std::uint64_t> failing_run;
  std::uint64_t unfinished_runs = 0;
  std::optional<double> pct_bound;
};

/// A 128-bit state fingerprint as 32 hex digits (counterexample files record the final state so).
inline std::string fingerprint_hex(std::pair<std::uint64_t, std::uint64_t> f) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(f.first), static_cast<unsigned long long>(f.second));
  return buf;
}

}  // namespace wsan
