// wsan render — a drawing of a scenario and what happened on it, as SVG (wsan/present/render.hpp);
// wsan view — one self-contained HTML file that replays a run step by step: a UGV mission (trajectory,
// the active triplet of each phase), the messages of a distributed level assignment, or an explorer
// counterexample. No network access and no external script: the data and a small player are inlined.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "replay.hpp"
#include "wsan/detail/atomic_file.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/present/render.hpp"
#include "wsan/run/event_sim.hpp"
#include "wsan/run/explorer.hpp"
#include "wsan/core/scenario.hpp"
#include "wsan/present/trace_files.hpp"
#include "wsan/core/version.hpp"

namespace wsan::cli {

namespace {
using nlohmann::json;

std::vector<std::vector<point>> read_trajectories(const std::string& path) { return parse_trajectories(read_text_file(path), path); }
void read_triplets(const std::string& path, std::size_t n, std::vector<triplet>& out, std::vector<point>& stops) {
  parse_triplets(read_text_file(path), path, n, out, stops);
}
std::vector<std::vector<node_id>> read_holes(const std::string& path, std::size_t n) { return parse_holes(read_text_file(path), path, n); }

/// Patch nodes: a scenario written by `wsan patch` says how many nodes it added (the last ones).
std::size_t first_patch_node(const scenario& sc) {
  const auto& e = sc.extra;
  if (e.contains("generator") && e["generator"] == "wsan patch" && e.contains("meta") && e["meta"].contains("added") && e["meta"]["added"].is_number_unsigned()) {
    const auto added = e["meta"]["added"].get<std::size_t>();
    if (added <= sc.w.num_nodes()) return sc.w.num_nodes() - added;
  }
  return ~std::size_t{0};
}

/// Positions to draw a graph-only scenario: its nodes on a circle.
world drawable(world w) {
  if (!w.positions.empty() || w.num_nodes() == 0) return w;
  const double r = 100, n = double(w.num_nodes());
  for (node_id v = 0; v < w.num_nodes(); ++v)
    w.positions.emplace_back(120 + r * std::cos(2 * 3.14159265358979323846 * v / n), 120 + r * std::sin(2 * 3.14159265358979323846 * v / n));
  w.field = rectangle{0, 0, 240, 240};
  return w;
}

// ----------------------------------------------------------------------------------- view frames
json level_json(level l) { return l == unreached ? json(nullptr) : json(l); }

/// Frames of an explorer counterexample, replayed through the explorer: levels and in-flight messages.
json counterexample_frames(const std::string& file, const world& w) {
  const replayed_counterexample rc = replay_counterexample(file, &w);
  json frames = json::array();
  for (std::size_t k = 0; k < rc.states.size(); ++k) {
    const auto& s = rc.states[k];
    json f{{"label", k == 0 ? std::string("initial state") : "step " + std::to_string(k) + ": " + rc.steps[k - 1]},
           {"levels", json::array()}, {"inflight", json::array()}, {"alive", json::array()}};
    for (node_id v = 0; v < w.num_nodes(); ++v) f["levels"].push_back(level_json(s.nodes[v].l)), f["alive"].push_back(s.alive[v] != 0);
    for (const auto& m : s.msgs) f["inflight"].push_back({m.from, m.to, m.msg.l == unreached ? std::string("∞") : std::to_string(m.msg.l)});
    frames.push_back(std::move(f));
  }
  return frames;
}

/// Frames of Algorithm 2 under the event simulator: one per broadcast and per delivery.
struct message_log : null_observer {
  struct event {
    double time;
    bool broadcast;
    node_id from, to;
    level l;
  };
  double now = 0;
  std::vector<event> events;
  void on_time(double t) { now = t; }
  void on_broadcast(node_id v, const level_assignment_program::message& m) { events.push_back({now, true, v, no_node, m.l}); }
  void on_deliver(node_id from, node_id to, const level_assignment_program::message& m) { events.push_back({now, false, from, to, m.l}); }
};
/// Frames of one run: the first holds every level and no message in flight; each later one only what its
/// event changed ("set": [[node, level]], "add" / "del": [[from, to, level]]), which the player applies.
/// Snapshots in every frame made a 2 000-node run a 549 MB page in 6.1 GB (issue #20, item 6); this is
/// linear in the events, and a run whose page would pass max_page_bytes is refused before it is written.
json levels_run_frames(const world& w, std::uint64_t seed, const std::string& delay) {
  const level_assignment_program prog(w.num_nodes(), w.targets);
  message_log log;
  async_options o{parse_delay(delay), 0.0, seed};
  event_simulator<level_assignment_program, message_log> d(w.comm, prog, o, log);
  d.set_dead(w.dead);
  d.run();
  constexpr double max_page_bytes = 256.0 * 1024 * 1024, bytes_per_event = 64, bytes_per_node = 48;
  const double estimate = bytes_per_event * double(log.events.size()) + bytes_per_node * double(w.num_nodes() + w.comm.num_edges());
  if (estimate > max_page_bytes)
    throw usage_error("--levels-run: the run has " + std::to_string(log.events.size()) + " events, a page of about " +
                      std::to_string(int(estimate / 1048576)) + " MiB (the limit is 256 MiB); view a smaller scenario");
  json frames = json::array();
  json first{{"label", "t=0: initial state"}, {"levels", json::array()}, {"inflight", json::array()}};
  for (node_id v = 0; v < w.num_nodes(); ++v) first["levels"].push_back(level_json(unreached));
  frames.push_back(std::move(first));
  for (const auto& e : log.events) {
    std::ostringstream label;
    label << "t=" << std::setprecision(4) << e.time << ": ";
    json f;
    if (e.broadcast) {  // Algorithm 2 broadcasts exactly when a node's level improves
      json add = json::array();
      for (node_id u : w.comm.neighbours(e.from))
        if (!w.is_dead(u)) add.push_back({e.from, u, std::to_string(e.l)});
      label << "node " << e.from << " takes level " << e.l << " and broadcasts it";
      f = {{"set", json::array({json::array({e.from, level_json(e.l)})})}, {"add", std::move(add)}};
    } else {
      label << "deliver " << e.from << "→" << e.to << " level=" << e.l;
      f = {{"del", json::array({json::array({e.from, e.to, std::to_string(e.l)})})}};
    }
    f["label"] = label.str();
    frames.push_back(std::move(f));
  }
  return frames;
}

/// Frames of a UGV mission: one per trajectory point, with the phase's triplet.
json mission_frames(const std::vector<point>& path, const std::vector<triplet>& trips, const std::vector<point>& stops) {
  json frames = json::array();
  std::size_t phase = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    json f{{"label", "step " + std::to_string(i) + ", phase " + std::to_string(phase + 1)}, {"ugv", {path[i].x(), path[i].y()}}, {"upto", i}};
    if (phase < trips.size()) {
      json act = json::array();
      for (node_id v : {trips[phase].a, trips[phase].b, trips[phase].c}) act.push_back(v == no_node ? json(nullptr) : json(v));
      f["active"] = act;
    }
    frames.push_back(std::move(f));
    if (phase < stops.size() && distance(path[i], stops[phase]) < 1e-6) ++phase;
  }
  return frames;
}

// The player: reads the inlined data, draws the network once, then each frame (levels, messages, UGV,
// active actuators). State is mirrored in <pre id="state"> and in window.wsanView for tests; the URL
// hash "#step=N" opens at frame N, "#clicks=next,prev,..." presses buttons once loaded.
const char* player_js = R"JS(
(function () {
  const data = JSON.parse(document.getElementById('wsan-data').textContent);
  if (data.levels) for (const f of data.frames) if (!f.levels) f.levels = data.levels;  // a mission: the levels do not change
  // Frames that hold changes ("set", "add", "del") instead of snapshots: the state at frame k is rebuilt from
  // the nearest checkpoint (one every EVERY frames, made in one pass now) plus at most EVERY changes.
  const EVERY = 128, checkpoints = [];
  const delta = f => f.set || f.add || f.del;
  const apply = (st, f) => {
    for (const [v, l] of (f.set || [])) st.levels[v] = l;
    for (const m of (f.add || [])) { const key = m.join(','); st.inflight.set(key, [m, ((st.inflight.get(key) || [m, 0])[1]) + 1]); }
    for (const m of (f.del || [])) { const key = m.join(','), e = st.inflight.get(key); if (e) { if (e[1] > 1) e[1]--; else st.inflight.delete(key); } }
  };
  const copy = st => ({levels: st.levels.slice(), inflight: new Map([...st.inflight].map(([k, [m, c]]) => [k, [m, c]]))});
  if (data.frames.some(delta)) {
    let st = {levels: (data.frames[0].levels || []).slice(), inflight: new Map()};
    for (const m of (data.frames[0].inflight || [])) apply(st, {add: [m]});
    data.frames.forEach((f, k) => { if (k > 0) apply(st, f); if (k % EVERY === 0) checkpoints.push(copy(st)); });
  }
  const frameAt = k => {
    const f = data.frames[k];
    if (!checkpoints.length) return f;
    const c = Math.floor(k / EVERY), st = copy(checkpoints[c]);
    for (let i = c * EVERY + 1; i <= k; ++i) apply(st, data.frames[i]);
    const out = Object.assign({}, f, {levels: st.levels, inflight: []});
    for (const [m, n] of st.inflight.values()) for (let i = 0; i < n; ++i) out.inflight.push(m);
    return out;
  };
  const svg = document.getElementById('stage'), NS = 'http://www.w3.org/2000/svg';
  const [fx0, fy0, fx1, fy1] = data.field, W = 760, s = (W - 40) / (fx1 - fx0), H = (fy1 - fy0) * s + 40;
  svg.setAttribute('viewBox', '0 0 ' + W + ' ' + H); svg.setAttribute('width', W); svg.setAttribute('height', H);
  const X = p => 20 + (p[0] - fx0) * s, Y = p => 20 + (fy1 - p[1]) * s;
  const el = (tag, attrs, parent) => { const e = document.createElementNS(NS, tag); for (const k in attrs) e.setAttribute(k, attrs[k]); (parent || svg).appendChild(e); return e; };
  const r = Math.max(1.5, Math.min(7, 0.18 * Math.sqrt((fx1 - fx0) * (fy1 - fy0) / Math.max(1, data.nodes.length)) * s));
  const gEdges = el('g', {class: 'edges', stroke: '#999', 'stroke-opacity': 0.5});
  for (const [a, b] of data.edges) el('line', {x1: X(data.nodes[a]), y1: Y(data.nodes[a]), x2: X(data.nodes[b]), y2: Y(data.nodes[b])}, gEdges);
  const gMsgs = el('g', {class: 'messages'}), gPath = el('polyline', {class: 'trajectory', fill: 'none', stroke: '#d62728', 'stroke-width': 2});
  const gNodes = el('g', {class: 'nodes'}), gLabels = el('g', {class: 'labels', 'font-size': 10, 'text-anchor': 'middle'});
  const dots = data.nodes.map((p, v) => el('circle', {cx: X(p), cy: Y(p), r: r, 'data-id': v, fill: '#333'}, gNodes));
  const labels = data.nodes.length <= 60 ? data.nodes.map((p, v) => el('text', {x: X(p), y: Y(p) - r - 2}, gLabels)) : [];
  for (const t of data.targets) el('circle', {cx: X(data.nodes[t]), cy: Y(data.nodes[t]), r: 2 * r + 2, fill: 'none', stroke: '#000', class: 'target'});
  const ugv = el('circle', {r: Math.max(4, r), fill: '#ff7f0e', stroke: '#000', class: 'ugv', visibility: 'hidden'});
  let maxLevel = 1;
  for (const f of data.frames) for (const l of (f.levels || [])) if (l !== null && l > maxLevel) maxLevel = l;
  for (const f of data.frames) for (const [v, l] of (f.set || [])) if (l !== null && l > maxLevel) maxLevel = l;
  const colour = l => { const t = l / maxLevel; return 'rgb(' + Math.round(30 + 220 * t) + ',' + Math.round(60 + 160 * t) + ',' + Math.round(200 - 170 * t) + ')'; };
  const slider = document.getElementById('slider'), stateBox = document.getElementById('state');
  slider.max = data.frames.length - 1;
  let k = 0, timer = null;
  function show(i) {
    k = Math.max(0, Math.min(data.frames.length - 1, i)); slider.value = k;
    const f = frameAt(k);
    const active = new Set((f.active || []).filter(v => v !== null));
    dots.forEach((d, v) => {
      const l = f.levels ? f.levels[v] : null, alive = f.alive ? f.alive[v] : true;
      d.setAttribute('fill', !alive ? '#fff' : l === null || l === undefined ? (f.levels ? '#bbb' : '#333') : colour(l));
      d.setAttribute('stroke', active.has(v) ? '#9467bd' : alive ? 'none' : '#333');
      d.setAttribute('stroke-width', active.has(v) ? 4 : 1);
      if (labels[v]) labels[v].textContent = f.levels ? (l === null ? '∞' : l) : '';
    });
    gMsgs.replaceChildren();
    for (const [a, b, text] of (f.inflight || [])) {
      const pa = data.nodes[a], pb = data.nodes[b], mx = X(pa) + 0.7 * (X(pb) - X(pa)), my = Y(pa) + 0.7 * (Y(pb) - Y(pa));
      el('line', {x1: X(pa), y1: Y(pa), x2: mx, y2: my, stroke: '#2ca02c', 'stroke-width': 2, class: 'message'}, gMsgs);
      el('text', {x: mx, y: my - 3, 'font-size': 10, fill: '#2ca02c'}, gMsgs).textContent = text;
    }
    if (f.ugv) {
      ugv.setAttribute('visibility', 'visible'); ugv.setAttribute('cx', X(f.ugv)); ugv.setAttribute('cy', Y(f.ugv));
      gPath.setAttribute('points', (data.path || []).slice(0, f.upto + 1).map(p => X(p) + ',' + Y(p)).join(' '));
    }
    const st = {step: k, steps: data.frames.length - 1, label: f.label, inflight: (f.inflight || []).length,
                levels: f.levels ? f.levels.map(l => l === null ? 'unreached' : l).join(',') : '', ugv: f.ugv || null, active: [...active]};
    window.wsanView = st;
    stateBox.textContent = Object.entries(st).map(([a, b]) => a + '=' + (Array.isArray(b) ? b.join(',') : b)).join('\n');
    document.getElementById('label').textContent = f.label;
  }
  function play() { if (timer) return; document.getElementById('play').textContent = 'pause';
    timer = setInterval(() => { if (k >= data.frames.length - 1) pause(); else show(k + 1); }, 1000 / Math.max(1, +document.getElementById('speed').value)); }
  function pause() { clearInterval(timer); timer = null; document.getElementById('play').textContent = 'play'; }
  document.getElementById('play').onclick = () => timer ? pause() : play();
  document.getElementById('next').onclick = () => { pause(); show(k + 1); };
  document.getElementById('prev').onclick = () => { pause(); show(k - 1); };
  document.getElementById('first').onclick = () => { pause(); show(0); };
  document.getElementById('last').onclick = () => { pause(); show(data.frames.length - 1); };
  slider.oninput = () => { pause(); show(+slider.value); };
  window.wsanShow = show;
  const m = /step=(\d+)/.exec(location.hash), c = /clicks=([a-z,]+)/.exec(location.hash);
  show(m ? +m[1] : 0);
  // "#clicks=next,next,prev": press these buttons in turn once loaded (how the browser test steps through a run).
  if (c) for (const id of c[1].split(',')) { const b = document.getElementById(id); if (b) b.click(); }
})();
)JS";

std::string script_safe(std::string s) {  // JSON inside <script>: never close the element early
  for (std::size_t p = s.find("</"); p != std::string::npos; p = s.find("</", p + 2)) s.replace(p, 2, "<\\/");
  return s;
}
}  // namespace

int run_render(const render_args& a) {
  scenario_options so;
  const scenario sc = load_scenario_warning(a.scenario, so);
  const world w = drawable(sc.w);
  render::layer_options o;
  o.title = a.title;
  if (!w.targets.empty()) o.levels = centralized_levels(w.comm, w.targets, w.dead);
  o.edges = !a.no_edges;
  o.coverage = a.coverage;
  o.first_patch_node = first_patch_node(sc);
  if (!a.trace.empty()) o.trajectories = read_trajectories(a.trace);
  if (!a.triplets.empty()) read_triplets(a.triplets, w.num_nodes(), o.triplets, o.minima);
  if (!a.holes.empty()) o.holes = read_holes(a.holes, w.num_nodes());
  if (!(a.width >= 100 && a.width <= 20000)) throw usage_error("--width: expected 100..20000 pixels");
  const std::string svg = render::to_svg(w, o, a.width);
  detail::write_file_atomically(a.out, [&](std::ostream& f) { f << svg; });
  std::cout << "out=" << a.out << "\nnodes=" << w.num_nodes() << "\ntrajectories=" << o.trajectories.size() << "\ntriplets=" << o.triplets.size()
            << "\nholes=" << o.holes.size() << "\nbytes=" << svg.size() << "\n";
  return 0;
}

int run_view(const view_args& a) {
  const int sources = !a.counterexample.empty() + !a.trace.empty() + a.levels_run;
  if (sources != 1) throw usage_error("view: give exactly one of --counterexample, --trace or --levels-run");
  scenario_options so;
  so.require_targets = true;
  const scenario sc = load_scenario_warning(a.scenario, so);
  const world w = drawable(sc.w);
  json data{{"field", {w.field.x0, w.field.y0, w.field.x1, w.field.y1}}, {"nodes", json::array()}, {"edges", json::array()}, {"targets", w.targets}};
  for (const auto& p : w.positions) data["nodes"].push_back({p.x(), p.y()});
  for (auto [u, v] : w.comm.edge_list()) data["edges"].push_back({u, v});
  std::string kind;
  if (!a.counterexample.empty()) {
    kind = "explorer counterexample " + a.counterexample;
    data["frames"] = counterexample_frames(a.counterexample, w);
  } else if (a.levels_run) {
    kind = "Algorithm 2 under the event simulator (seed " + std::to_string(a.seed) + ")";
    data["frames"] = levels_run_frames(w, a.seed, a.delay);
  } else {
    const auto paths = read_trajectories(a.trace);
    if (paths.empty() || paths[0].empty()) throw std::runtime_error(a.trace + ": the trace has no positions");
    std::vector<triplet> trips;
    std::vector<point> stops;
    if (!a.triplets.empty()) read_triplets(a.triplets, w.num_nodes(), trips, stops);
    kind = "UGV mission " + a.trace;
    data["path"] = json::array();
    for (const auto& p : paths[0]) data["path"].push_back({p.x(), p.y()});
    data["frames"] = mission_frames(paths[0], trips, stops);
    json lv = json::array();
    for (level l : centralized_levels(w.comm, w.targets, w.dead)) lv.push_back(level_json(l));
    data["levels"] = lv;
  }
  const std::string title = a.title.empty() ? "wsan view — " + kind : a.title;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << plot::escape(title) << "</title>\n"
    << "<style>body{font-family:sans-serif;margin:1em}#controls button{margin-right:4px}#state{background:#f6f6f6;padding:.5em;font-size:12px}"
       "#label{font-weight:bold;margin:.4em 0}</style></head><body>\n<h2>" << plot::escape(title) << "</h2>\n"
    << "<div id=\"controls\"><button id=\"first\">|&lt;</button><button id=\"prev\">&lt;</button><button id=\"play\">play</button>"
       "<button id=\"next\">&gt;</button><button id=\"last\">&gt;|</button> <input id=\"slider\" type=\"range\" min=\"0\" value=\"0\" style=\"width:340px\"> "
       "speed <input id=\"speed\" type=\"number\" min=\"1\" max=\"100\" value=\"5\" style=\"width:3em\"> frames/s</div>\n"
    << "<div id=\"label\"></div>\n<svg id=\"stage\" xmlns=\"http://www.w3.org/2000/svg\" style=\"background:#fff;border:1px solid #ccc\"></svg>\n"
    << "<pre id=\"state\"></pre>\n<p style=\"font-size:11px;color:#666\">wsan " << WSAN_VERSION << " — scenario " << plot::escape(a.scenario)
    << "; open at a frame with #step=N.</p>\n"
    << "<script type=\"application/json\" id=\"wsan-data\">" << script_safe(data.dump()) << "</script>\n<script>" << player_js << "</script>\n</body></html>\n";
  const std::string html = h.str();
  detail::write_file_atomically(a.out, [&](std::ostream& f) { f << html; });
  std::cout << "out=" << a.out << "\nframes=" << data["frames"].size() << "\nnodes=" << w.num_nodes() << "\nsource=" << kind << "\nbytes=" << html.size() << "\n";
  return 0;
}

}  // namespace wsan::cli

namespace wsan::cli {

void add_render_command(CLI::App& app, command_list& out) {
  auto rna = std::make_shared<render_args>();
  auto* render = app.add_subcommand("render", "Draw a scenario and a run as SVG: levels, edges, targets, triplets, minima, trajectories, coverage, holes, patch nodes");
  render->add_option("--scenario", rna->scenario, "Scenario file (a patched one from wsan patch draws its added nodes as patch nodes)")->required();
  render->add_option("--trace", rna->trace, "Trajectory: wsan navigate --trace (CSV) or wsan allocate --trace (JSON)");
  render->add_option("--triplets", rna->triplets, "wsan navigate --triplets (CSV): the triplets and local minima");
  render->add_option("--holes", rna->holes, "wsan holes --out (JSON): hole boundary cycles");
  render->add_flag("--coverage", rna->coverage, "Draw the sensing disks (radius r_s)");
  render->add_flag("--no-edges", rna->no_edges, "Leave out the communication edges");
  render->add_option("--title", rna->title, "Title above the drawing");
  render->add_option("--width", rna->width, "Width in pixels")->capture_default_str();
  render->add_option("--out", rna->out, "SVG file to write")->required();
  out.push_back({render, [rna] {
    refuse_overwriting_inputs({{"--out", rna->out}}, {{"--scenario", rna->scenario}, {"--trace", rna->trace}, {"--triplets", rna->triplets}, {"--holes", rna->holes}});
    return run_render(*rna);
  }});
}

void add_view_command(CLI::App& app, command_list& out) {
  auto vwa = std::make_shared<view_args>();
  auto* view = app.add_subcommand("view", "One self-contained HTML file that replays a run step by step (play/pause/step, slider)");
  view->add_option("--scenario", vwa->scenario, "Scenario file")->required();
  view->add_option("--counterexample", vwa->counterexample, "An explorer counterexample (wsan explore --counterexample)");
  view->add_option("--trace", vwa->trace, "A UGV mission: wsan navigate --trace (CSV)");
  view->add_option("--triplets", vwa->triplets, "With --trace: wsan navigate --triplets (CSV), to show the active actuators of each phase");
  view->add_flag("--levels-run", vwa->levels_run, "Run Algorithm 2 under the event simulator and replay its messages");
  view->add_option("--seed", vwa->seed, "--levels-run: the simulator's seed")->capture_default_str();
  view->add_option("--delay", vwa->delay, "--levels-run: delay model")->capture_default_str();
  view->add_option("--title", vwa->title, "Page title");
  view->add_option("--out", vwa->out, "HTML file to write")->required();
  out.push_back({view, [vwa] {
    refuse_overwriting_inputs({{"--out", vwa->out}}, {{"--scenario", vwa->scenario}, {"--counterexample", vwa->counterexample}, {"--trace", vwa->trace}, {"--triplets", vwa->triplets}});
    return run_view(*vwa);
  }});
}

}  // namespace wsan::cli
