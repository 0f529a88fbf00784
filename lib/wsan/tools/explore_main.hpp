// wsan/tools/explore_main.hpp — a command line for *your* node program: explore, replay and view, with
// JSON counterexamples and a self-contained HTML viewer, like `wsan explore levels` for Algorithm 2.
//
//   int main(int argc, char** argv) {
//     return wsan::explore_main<my_program>(argc, argv, {
//       .name = "my_program",
//       .make = [](const wsan::graph& g) { return my_program(g); },
//       .properties = [](const wsan::graph& g, const my_program&) { return std::vector{...}; }});
//   }
//
//   ./my_explore explore --graph grid:3x3 --search dfs --out ce.json   # verdict=holds|violated|bound
//   ./my_explore replay ce.json                                       # re-executes it, step by step
//   ./my_explore view ce.json --out ce.html                           # the counterexample in a browser
//
// Graphs: path:N, cycle:N, complete:N, star:N, grid:WxH, edges:N:0-1,1-2,... and graph6:STRING (nauty).
// --absorb and --bags (proofs/explorer.md) need the program's declarations (ignored_messages_stay_ignored,
// handler_ignores_sender); without them they are refused with exit 2, naming the declaration. A
// counterexample file records them, and replay takes the same semantics.
// States and messages are printed with wsan::value_text (their ADL `describe(x)` if they have one, else
// their members). A counterexample file records each step by its index among the enabled actions of the
// state before it, with the action's text and every node's state after it, so it replays without any
// serialisation of the program's types; replay checks that each index is enabled, that its text is the
// saved one, and that the last state is the saved state and violates the saved property.
//
// Exit codes: 0 holds / replays, 1 violated / does not replay, 2 bad command line or input file,
// 3 a limit was hit (verdict=bound). Needs CLI11 (Debian libcli11-dev; CMake: find_package(CLI11)).
#pragma once

#include <charconv>    // std::from_chars
#include <cstdio>      // std::snprintf
#include <functional>  // std::function
#include <iostream>    // std::cout, std::cerr
#include <sstream>     // std::ostringstream
#include <stdexcept>   // std::invalid_argument, std::runtime_error
#include <string>      // std::string
#include <vector>      // std::vector

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "wsan/detail/atomic_file.hpp"
#include "wsan/core/graph6.hpp"
#include "wsan/run/explorer.hpp"
#include "wsan/core/value_hash.hpp"
#include "wsan/core/version.hpp"
#include "wsan/detail/input_file.hpp"
#include "wsan/detail/strict_json.hpp"

namespace wsan {

/// Parses a graph specification (see the header comment); throws std::invalid_argument naming it.
inline graph graph_from_spec(const std::string& spec) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos) throw std::invalid_argument("graph \"" + spec + "\": expected KIND:ARGS (path:N, cycle:N, complete:N, star:N, grid:WxH, edges:N:0-1,..., graph6:S)");
  const std::string kind = spec.substr(0, colon), arg = spec.substr(colon + 1);
  auto number = [&](const std::string& t, std::size_t lo, std::size_t hi) {
    std::size_t v = 0;
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc{} || p != t.data() + t.size() || v < lo || v > hi)
      throw std::invalid_argument("graph \"" + spec + "\": \"" + t + "\" is not a whole number in " + std::to_string(lo) + ".." + std::to_string(hi));
    return v;
  };
  constexpr std::size_t max_nodes = 64;  // an exhaustive search is for small networks
  std::vector<std::pair<node_id, node_id>> e;
  if (kind == "path") return path_graph(number(arg, 1, max_nodes));
  if (kind == "cycle") return cycle_graph(number(arg, 3, max_nodes));
  if (kind == "complete") return complete_graph(number(arg, 1, max_nodes));
  if (kind == "star") return star_graph(number(arg, 1, max_nodes));
  if (kind == "grid") {
    const auto x = arg.find('x');
    if (x == std::string::npos) throw std::invalid_argument("graph \"" + spec + "\": expected grid:WxH");
    const std::size_t w = number(arg.substr(0, x), 1, max_nodes), h = number(arg.substr(x + 1), 1, max_nodes);
    if (w * h > max_nodes) throw std::invalid_argument("graph \"" + spec + "\": more than " + std::to_string(max_nodes) + " nodes");
    return grid_graph(w, h);
  }
  if (kind == "edges") {
    const auto c2 = arg.find(':');
    const std::size_t n = number(arg.substr(0, c2), 1, max_nodes);
    if (c2 != std::string::npos) {
      std::stringstream list(arg.substr(c2 + 1));
      std::string item;
      while (std::getline(list, item, ',')) {
        const auto dash = item.find('-');
        if (dash == std::string::npos) throw std::invalid_argument("graph \"" + spec + "\": edge \"" + item + "\" is not U-V");
        const node_id u = node_id(number(item.substr(0, dash), 0, n - 1)), v = node_id(number(item.substr(dash + 1), 0, n - 1));
        if (u == v) throw std::invalid_argument("graph \"" + spec + "\": edge \"" + item + "\" is a loop");
        e.emplace_back(u, v);
      }
    }
    return graph::from_edges(n, e);
  }
  if (kind == "graph6") return parse_graph6(arg);
  throw std::invalid_argument("graph \"" + spec + "\": unknown kind \"" + kind + "\" (path, cycle, complete, star, grid, edges, graph6)");
}

/// One line for an explorer action, messages printed with value_text.
template <class Msg>
std::string action_text(const explore_action<Msg>& a) {
  using K = typename explore_action<Msg>::kind;
  switch (a.what) {
    case K::deliver:
    case K::drop:
    case K::duplicate:
      return std::string(a.name()) + " " + std::to_string(a.from) + "->" + std::to_string(a.to) + " " + value_text(a.msg) +
             (a.age ? " age=" + std::to_string(a.age) : "") + (a.position ? " position=" + std::to_string(a.position) : "");
    case K::fire: return "fire node=" + std::to_string(a.to) + " timer=" + std::to_string(a.timer);
    case K::crash: return "crash node=" + std::to_string(a.to);
    case K::tick: return "tick";
  }
  return "?";
}

/// Every node's state as text, and the copies in flight.
template <node_program P>
nlohmann::json state_json(const global_state<P>& s) {
  nlohmann::json nodes = nlohmann::json::array(), flight = nlohmann::json::array();
  for (node_id v = 0; v < s.nodes.size(); ++v) nodes.push_back(s.alive[v] ? value_text(s.nodes[v]) : "crashed");
  for (const auto& m : s.msgs) flight.push_back({m.from, m.to, value_text(m.msg)});
  nlohmann::json timers = nlohmann::json::array();
  for (const auto& t : s.timers) timers.push_back({t.node, t.timer});
  return {{"nodes", nodes}, {"in_flight", flight}, {"timers", timers}};
}

template <node_program P>
struct explore_main_config {
  std::string name = "program";
  /// The program for a graph (node-local knowledge such as neighbour lists may be taken from it).
  std::function<P(const graph&)> make;
  /// The properties to check.
  std::function<std::vector<explore_property<P>>(const graph&, const P&)> properties;
};

namespace detail {

struct explore_cli_args {
  std::string graph, search = "bfs", reduction = "none", semantics = "unordered", out;
  bool symmetry = false, lossy = false, timed = false, timers_at_quiescence = false, check_fingerprints = false, trace = false;
  bool absorb = false, bags = false;  ///< explore_options::absorb / merge_senders (need the program's declarations)
  unsigned max_drops = ~0u, crashes = 0, duplicates = 0, delta = 1;
  std::uint64_t max_states = 10'000'000, max_memory_mib = 4096;
  double max_seconds = 1e300;
};

inline explore_options options_of(const explore_cli_args& a) {
  explore_options o;
  o.search = a.search == "dfs" ? search_order::dfs : search_order::bfs;
  o.reduction = a.reduction == "noop" ? explore_reduction::noop : a.reduction == "dpor" ? explore_reduction::dpor : a.reduction == "sleep" ? explore_reduction::sleep
              : a.reduction == "tick-order" ? explore_reduction::tick_order : explore_reduction::none;
  o.semantics = a.semantics == "fifo" ? network_semantics::fifo : network_semantics::unordered;
  o.symmetry = a.symmetry;
  o.lossy = a.lossy;
  o.max_drops = a.max_drops;
  o.max_crashes = a.crashes;
  o.max_duplicates = a.duplicates;
  o.timed = a.timed;
  o.delta = a.delta;
  o.timers_at_quiescence = a.timers_at_quiescence;
  o.max_states = a.max_states;
  o.max_memory_mib = a.max_memory_mib;
  o.max_seconds = a.max_seconds;
  o.check_fingerprints = a.check_fingerprints;
  o.absorb = a.absorb;
  o.merge_senders = a.bags;
  return o;
}

inline nlohmann::json options_json(const explore_cli_args& a) {
  return {{"search", a.search}, {"reduction", a.reduction}, {"semantics", a.semantics}, {"symmetry", a.symmetry}, {"lossy", a.lossy},
          {"max_drops", a.max_drops}, {"crashes", a.crashes}, {"duplicates", a.duplicates}, {"timed", a.timed}, {"delta", a.delta}, {"timers_at_quiescence", a.timers_at_quiescence},
          {"absorb", a.absorb}, {"bags", a.bags}};
}

/// The semantic options back from a counterexample file (the ones that decide which actions exist).
inline explore_cli_args args_from_json(const nlohmann::json& j, const std::string& file) {
  explore_cli_args a;
  auto get = [&](const char* key, auto& into) {
    if (!j.contains(key)) return;
    try {
      into = j.at(key).get<std::decay_t<decltype(into)>>();
    } catch (const nlohmann::json::exception&) {
      throw std::runtime_error(file + ": options." + key + " has the wrong type");
    }
  };
  get("semantics", a.semantics);
  get("lossy", a.lossy);
  get("max_drops", a.max_drops);
  get("crashes", a.crashes);
  get("duplicates", a.duplicates);
  get("timed", a.timed);
  get("delta", a.delta);
  get("timers_at_quiescence", a.timers_at_quiescence);
  get("absorb", a.absorb);  // a path found with absorbed copies replays only with them absorbed
  get("bags", a.bags);
  if (a.semantics != "unordered" && a.semantics != "fifo") throw std::runtime_error(file + ": options.semantics must be unordered or fifo");
  if (a.timed && a.delta == 0) throw std::runtime_error(file + ": options.delta must be >= 1");
  return a;
}

inline nlohmann::json read_json_file(const std::string& file) {
  return ::wsan::detail::parse_strict_json<std::runtime_error>(::wsan::detail::read_input_file<std::runtime_error>(file, std::uint64_t{64} << 20), file);
}

/// The self-contained viewer page: the graph on a circle, each node's state and the copies in flight at
/// every step; keys ← →, a slider, and #step=N in the URL.
inline std::string viewer_page(const std::string& title, const nlohmann::json& data) {
  std::string d = data.dump();
  std::string safe;
  for (char c : d) safe += c == '<' ? std::string("\\u003c") : std::string(1, c);
  std::string esc;
  for (char c : title) esc += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + esc +
         "</title><style>body{font-family:sans-serif;margin:1em}pre{background:#f6f6f6;padding:.5em}</style></head><body>\n<h2>" + esc +
         "</h2>\n<div><button id=\"prev\">&lt;</button> <button id=\"next\">&gt;</button> <input id=\"slider\" type=\"range\" min=\"0\" value=\"0\" style=\"width:340px\"></div>\n"
         "<div id=\"label\" style=\"font-weight:bold;margin:.4em 0\"></div>\n<svg id=\"stage\" width=\"460\" height=\"460\" xmlns=\"http://www.w3.org/2000/svg\"></svg>\n"
         "<pre id=\"state\"></pre>\n<script type=\"application/json\" id=\"wsan-data\">" + safe + "</script>\n<script>\n"
         "const D=JSON.parse(document.getElementById('wsan-data').textContent);const F=D.frames,n=D.nodes;const S=document.getElementById('stage');\n"
         "const P=[...Array(n).keys()].map(i=>[230+180*Math.cos(2*Math.PI*i/n-Math.PI/2),230+180*Math.sin(2*Math.PI*i/n-Math.PI/2)]);\n"
         "function el(t,a,txt){const e=document.createElementNS('http://www.w3.org/2000/svg',t);for(const k in a)e.setAttribute(k,a[k]);if(txt!==undefined)e.textContent=txt;S.appendChild(e);return e;}\n"
         "let k=0;function show(i){k=Math.max(0,Math.min(F.length-1,i));const f=F[k];S.innerHTML='';\n"
         " for(const [u,v] of D.edges)el('line',{x1:P[u][0],y1:P[u][1],x2:P[v][0],y2:P[v][1],stroke:'#bbb'});\n"
         " for(const [u,v] of f.in_flight.map(m=>[m[0],m[1]]))el('line',{x1:P[u][0],y1:P[u][1],x2:(P[u][0]+P[v][0])/2,y2:(P[u][1]+P[v][1])/2,stroke:'#d33','stroke-width':3});\n"
         " for(let v=0;v<n;v++){el('circle',{cx:P[v][0],cy:P[v][1],r:14,fill:f.changed&&f.changed.includes(v)?'#fd6':'#9cf',stroke:'#333'});el('text',{x:P[v][0]-4,y:P[v][1]+4,'font-size':12},String(v));}\n"
         " document.getElementById('label').textContent=f.label;document.getElementById('slider').value=k;\n"
         " document.getElementById('state').textContent=f.nodes.map((s,v)=>'node '+v+': '+s).join('\\n')+'\\nin flight: '+f.in_flight.map(m=>m[0]+'->'+m[1]+' '+m[2]).join(', ');\n"
         " history.replaceState(null,'','#step='+k);window.wsanView={step:k,frames:F.length};}\n"
         "document.getElementById('slider').max=F.length-1;document.getElementById('prev').onclick=()=>show(k-1);document.getElementById('next').onclick=()=>show(k+1);\n"
         "document.getElementById('slider').oninput=e=>show(+e.target.value);document.onkeydown=e=>{if(e.key=='ArrowLeft')show(k-1);if(e.key=='ArrowRight')show(k+1);};\n"
         "const m=location.hash.match(/step=(\\d+)/);show(m?+m[1]:0);\n</script>\n</body></html>\n";
}
}  // namespace detail

/// The command line for program P (see the header comment). Returns the process exit code.
template <node_program P>
int explore_main(int argc, char** argv, const explore_main_config<P>& cfg) {
  using X = explorer<P>;
  using action = typename X::action;
  CLI::App app{"Explore, replay and view the node program \"" + cfg.name + "\" (wsan " + WSAN_VERSION + ")"};
  app.require_subcommand(1);
  detail::explore_cli_args a;
  auto* ex = app.add_subcommand("explore", "Every interleaving on one graph: verdict=holds|violated|bound");
  ex->add_option("--graph", a.graph, "path:N, cycle:N, complete:N, star:N, grid:WxH, edges:N:0-1,..., graph6:S")->required();
  ex->add_option("--search", a.search)->check(CLI::IsMember({"bfs", "dfs"}));
  ex->add_option("--reduction", a.reduction)->check(CLI::IsMember({"none", "noop", "sleep", "dpor", "tick-order"}));
  ex->add_option("--semantics", a.semantics)->check(CLI::IsMember({"unordered", "fifo"}));
  ex->add_flag("--symmetry", a.symmetry, "States equal up to a graph automorphism that keeps node classes are one");
  ex->add_flag("--lossy", a.lossy);
  ex->add_option("--max-drops", a.max_drops);
  ex->add_option("--crashes", a.crashes);
  ex->add_option("--duplicates", a.duplicates);
  ex->add_flag("--timed", a.timed);
  ex->add_option("--delta", a.delta)->check(CLI::Range(1u, 1000u));
  ex->add_flag("--timers-at-quiescence", a.timers_at_quiescence, "Untimed: a timer fires only when no message is in flight (SPIN's timeout)");
  ex->add_option("--max-states", a.max_states)->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 40));
  ex->add_option("--max-memory-mib", a.max_memory_mib)->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 24));
  ex->add_option("--max-seconds", a.max_seconds)->check(CLI::PositiveNumber);
  ex->add_flag("--check-fingerprints", a.check_fingerprints, "Keep full states and compare them on every fingerprint hit");
  ex->add_flag("--absorb", a.absorb, "Absorb dead copies (the program must declare ignored_messages_stay_ignored; proofs/explorer.md)");
  ex->add_flag("--bags", a.bags, "Per-destination bags, senders forgotten (the program must declare handler_ignores_sender)");
  ex->add_flag("--trace", a.trace, "Print every node's state after each step of the counterexample");
  ex->add_option("--out", a.out, "Write the counterexample (if any) to this JSON file");
  std::string file, page;
  auto* rp = app.add_subcommand("replay", "Re-execute a counterexample file and print its trace");
  rp->add_option("file", file)->required();
  auto* vw = app.add_subcommand("view", "A counterexample as a self-contained HTML page");
  vw->add_option("file", file)->required();
  vw->add_option("--out", page)->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  auto print_trace = [&](const X& x, const std::vector<action>& path, bool full) {
    auto s = x.initial_state();
    for (std::size_t k = 0; k < path.size(); ++k) {
      const auto t = x.apply(s, path[k]);
      std::cout << "step " << k + 1 << ": " << action_text(path[k]) << "\n";
      if (full)
        for (node_id v = 0; v < t.nodes.size(); ++v)
          if (!(t.nodes[v] == s.nodes[v]) || t.alive[v] != s.alive[v]) std::cout << "  node " << v << ": " << (t.alive[v] ? value_text(t.nodes[v]) : "crashed") << "\n";
      s = t;
    }
    return s;
  };
  try {
    if (ex->parsed()) {
      const graph g = graph_from_spec(a.graph);
      const P p = cfg.make(g);
      const X x(g, p, detail::options_of(a));
      const auto props = cfg.properties ? cfg.properties(g, p) : std::vector<explore_property<P>>{};
      const auto r = x.run(props);
      std::cout << "program=" << cfg.name << "\ngraph=" << a.graph << "\nnodes=" << g.num_nodes() << "\nedges=" << g.num_edges() << "\nsearch=" << a.search
                << "\nreduction=" << a.reduction << "\nsymmetry=" << (a.symmetry ? "true" : "false") << "\nabsorb=" << (a.absorb ? "true" : "false")
                << "\nbags=" << (a.bags ? "true" : "false") << "\nautomorphisms=" << x.symmetries().size() + 1;
      for (const auto& pr : props) std::cout << "\nproperty=" << pr.name;
      std::cout << "\nstates=" << r.states << "\ntransitions=" << r.transitions << "\nquiescent_states=" << r.quiescent_states << "\nmax_depth=" << r.max_depth;
      if (a.reduction == "dpor" || a.reduction == "sleep") std::cout << "\ndistinct_states=" << r.distinct_states;  // `states` counts re-entries
      std::cout << "\nverdict=" << to_string(r.verdict);
      if (r.verdict == explore_verdict::violated) std::cout << "\nviolated=" << r.violated;
      if (r.verdict == explore_verdict::bound) std::cout << "\nbound=" << r.bound_reason;
      std::cout << "\ntermination=" << (r.violated == "termination" ? "violated" : r.termination_checked ? "holds" : "unchecked");
      if (r.max_messages) std::cout << "\nmax_messages=" << *r.max_messages << "\nmin_messages=" << *r.min_messages;
      if (a.check_fingerprints) std::cout << "\nfingerprint_checks=" << r.fingerprint_checks;
      std::cout << "\nseconds=" << r.seconds << "\n";
      for (const auto& [name, path] : r.witnesses) {  // an example run for each "sometimes" property
        std::cout << "witness=" << name << "\nwitness_steps=" << path.size() << "\n";
        if (a.trace) print_trace(x, path, true);
      }
      if (r.verdict == explore_verdict::violated) {
        std::cout << "counterexample_steps=" << r.counterexample.size() << "\n";
        const auto end = print_trace(x, r.counterexample, a.trace);
        std::cout << "final_state:\n";
        for (node_id v = 0; v < end.nodes.size(); ++v) std::cout << "  node " << v << ": " << (end.alive[v] ? value_text(end.nodes[v]) : "crashed") << "\n";
        if (!a.out.empty()) {
          nlohmann::json j{{"generator", "wsan::explore_main"}, {"wsan_version", WSAN_VERSION}, {"program", cfg.name}, {"graph", a.graph},
                           {"options", detail::options_json(a)}, {"violated", r.violated}, {"initial", state_json<P>(x.initial_state())},
                           {"steps", nlohmann::json::array()}};
          auto s = x.initial_state();
          for (const auto& act : r.counterexample) {
            const auto acts = x.actions(s);
            const auto it = std::find(acts.begin(), acts.end(), act);
            if (it == acts.end()) throw std::logic_error("explore_main: a counterexample step is not enabled");
            s = x.apply(s, act);
            nlohmann::json step{{"index", it - acts.begin()}, {"action", action_text(act)}};
            step["state"] = state_json<P>(s);
            j["steps"].push_back(std::move(step));
          }
          j["final_fingerprint"] = fingerprint_hex(x.fingerprint(s));
          wsan::detail::write_file_atomically(a.out, [&](std::ostream& f) { f << j.dump(1) << "\n"; });
          std::cout << "counterexample=" << a.out << "\n";
        }
      }
      return r.verdict == explore_verdict::holds ? 0 : r.verdict == explore_verdict::violated ? 1 : 3;
    }
    // replay / view: re-execute the file's steps.
    const nlohmann::json j = detail::read_json_file(file);
    if (!j.is_object() || !j.contains("graph") || !j["graph"].is_string() || !j.contains("steps") || !j["steps"].is_array())
      throw std::runtime_error(file + ": not a counterexample file (needs \"graph\" and \"steps\")");
    if (j.value("program", std::string{}) != cfg.name) throw std::runtime_error(file + ": a counterexample of program \"" + j.value("program", std::string{"?"}) + "\", not \"" + cfg.name + "\"");
    const auto fa = detail::args_from_json(j.value("options", nlohmann::json::object()), file);
    const graph g = graph_from_spec(j["graph"].get<std::string>());
    const P p = cfg.make(g);
    const X x(g, p, detail::options_of(fa));
    auto s = x.initial_state();
    nlohmann::json frames = nlohmann::json::array();
    auto frame = [&](const std::string& label, const global_state<P>& st, const std::vector<node_id>& changed) {
      nlohmann::json f = state_json<P>(st);
      f["label"] = label;
      f["changed"] = changed;
      frames.push_back(std::move(f));
    };
    frame("initial state", s, {});
    std::size_t k = 0;
    for (const auto& step : j["steps"]) {
      ++k;
      const std::string where = file + ": steps[" + std::to_string(k - 1) + "]";
      if (!step.is_object() || !step.contains("index") || !step["index"].is_number_unsigned()) throw std::runtime_error(where + ": needs a non-negative \"index\"");
      const auto acts = x.actions(s);
      const std::size_t i = step["index"].get<std::size_t>();
      if (i >= acts.size()) {
        std::cout << "replayed=false\nreason=" << where << ": index " << i << " but only " << acts.size() << " actions are enabled\n";
        return 1;
      }
      const std::string text = action_text(acts[i]);
      if (step.contains("action") && step["action"] != text) {
        std::cout << "replayed=false\nreason=" << where << ": action " << text << ", saved as " << step["action"].dump() << "\n";
        return 1;
      }
      const auto t = x.apply(s, acts[i]);
      std::vector<node_id> changed;
      for (node_id v = 0; v < t.nodes.size(); ++v)
        if (!(t.nodes[v] == s.nodes[v]) || t.alive[v] != s.alive[v]) changed.push_back(v);
      if (rp->parsed()) {
        std::cout << "step " << k << ": " << text << "\n";
        for (node_id v : changed) std::cout << "  node " << v << ": " << (t.alive[v] ? value_text(t.nodes[v]) : "crashed") << "\n";
      }
      frame("step " + std::to_string(k) + ": " + text, t, changed);
      s = t;
    }
    const bool same = !j.contains("final_fingerprint") || j["final_fingerprint"] == fingerprint_hex(x.fingerprint(s));
    const std::string violated = j.value("violated", std::string{});
    bool violates = false;
    if (cfg.properties && violated != "termination")
      for (const auto& pr : cfg.properties(g, p))
        if (pr.name == violated) violates = (pr.when != explore_property<P>::kind::at_quiescence || s.quiescent()) && !pr.holds(s);
    if (violated == "termination") violates = !s.quiescent();
    if (vw->parsed()) {
      nlohmann::json data{{"nodes", g.num_nodes()}, {"edges", nlohmann::json::array()}, {"frames", frames}};
      for (const auto& [u, v] : g.edge_list()) data["edges"].push_back({u, v});
      const std::string html = detail::viewer_page(cfg.name + ": counterexample to \"" + violated + "\" on " + j["graph"].get<std::string>(), data);
      wsan::detail::write_file_atomically(page, [&](std::ostream& f) { f << html; });
      std::cout << "out=" << page << "\nframes=" << frames.size() << "\n";
    }
    std::cout << "replayed=true\nsteps=" << k << "\nmatches_saved_state=" << (same ? "true" : "false") << "\nviolated=" << violated
              << "\nviolated_at_end=" << (violates ? "true" : "false") << "\n";
    return same && violates ? 0 : 1;
  } catch (const std::invalid_argument& e) {
    std::cerr << cfg.name << ": " << e.what() << "\n";
    return 2;
  } catch (const std::runtime_error& e) {
    std::cerr << cfg.name << ": " << e.what() << "\n";
    return 2;
  }
}

}  // namespace wsan
