// apps/report/fig7_10_11.cpp — Fig. 7.10–7.11 — coverage holes before and after patching.
#include "report.hpp"

namespace wsan::cli::report {
namespace {

figure_output fig7_11(const context& ctx) {
  const std::size_t per = ctx.per_point(20, 1);
  deploy_args d;
  if (ctx.quick) d.nodes = 300, d.width = 450, d.height = 340, d.rc = 45, d.holes = 2, d.hole_radius = 45;
  else d.nodes = 800, d.width = 600, d.height = 450, d.rc = 45, d.holes = 3, d.hole_radius = 50;
  d.connected = true, d.targets = 1, d.ugvs = 1;
  figure_output f;
  f.setting = std::to_string(d.nodes) + " nodes in " + fixed(d.width, 0) + "×" + fixed(d.height, 0) + ", r_c = 45, r_s = r_c/√3, connected, " +
              std::to_string(d.holes) + " holes of radius " + fixed(d.hole_radius, 0) + " carved; holes detected from neighbour lists only (Rips "
              "complex, H₁ over GF(2)); Algorithm 10 with 2 UGVs; the farthest-point placement with coordinates as the reference; " +
              std::to_string(per) + " networks.";
  f.setting += " wsan's choices where the seed gives no value: the node count, field, r_c, the number and radius of the carved holes, 2 UGVs, the "
               "number of networks.";
  f.seed_finding = "The hole patching algorithm works well when the coverage holes are of irregular shape (Fig. 7.10–7.11; no statistics given).";
  f.trials = ctx.run(
      "fig7.11", per,
      [&](std::size_t t) {
        deploy_args dd = d;
        dd.seed = ctx.seed + t;
        const world w = deploy_world(dd);
        patch_args a;
        a.ugvs = 2, a.reference = true;
        const record x = summary_of([&](std::ostream& o) { return run_patch(a, &w, o); });
        record r;
        r.set("seed", std::int64_t(dd.seed));
        for (const char* k : {"complete", "holes_before", "ground_truth_before", "uncovered_area_before", "added", "reference_added", "lower_bound",
                              "ugv_distance", "holes_after", "ground_truth_after", "uncovered_area_after"})
          r.set(k, x.num(k));
        // Both detectors on the unpatched network against the ground truth (misses, false alarms), and the
        // decentralized one's cost (holes/decentralized.hpp under synchronous rounds).
        for (const char* det : {"centralized", "decentralized"}) {
          holes_args h;
          h.detector = det;
          const record y = summary_of([&](std::ostream& o) { return run_holes(h, &w, o); });
          const std::string p = std::string(det) + "_";
          for (const char* k : {"holes", "missed", "false_alarms", "cycle_nodes"}) r.set(p + k, y.num(k));
          if (std::string(det) == "decentralized") r.set("broadcasts_per_node", y.num("broadcasts_per_node")), r.set("core_nodes", y.num("core_nodes"));
        }
        return r;
      });
  record row;
  for (auto& x : aggregate(f.trials, [](const record&) { return true; },
                           {{"networks", "added", column::agg::count}, {"patched (share)", "complete"}, {"Rips holes before", "holes_before"},
                            {"uncovered components before", "ground_truth_before"}, {"nodes added (Alg. 10)", "added"},
                            {"nodes added (farthest-point reference)", "reference_added"}, {"area lower bound", "lower_bound"},
                            {"UGV distance", "ugv_distance"}, {"uncovered components after", "ground_truth_after"},
                            {"uncovered area after", "uncovered_area_after"}, {"false alarms (centralized)", "centralized_false_alarms"},
                            {"misses (centralized)", "centralized_missed"}, {"holes (decentralized)", "decentralized_holes"},
                            {"false alarms (decentralized)", "decentralized_false_alarms"}, {"misses (decentralized)", "decentralized_missed"},
                            {"cycle nodes (centralized)", "centralized_cycle_nodes"}, {"cycle nodes (decentralized)", "decentralized_cycle_nodes"},
                            {"broadcasts per node (decentralized)", "broadcasts_per_node"}, {"core nodes (decentralized)", "core_nodes"}}).fields)
    row.set(x.first, x.second);
  put_interval(row, "nodes added (Alg. 10)", f.trials, [](const record&) { return true; }, "added", "fig7.11/added");
  put_interval(row, "nodes added (reference)", f.trials, [](const record&) { return true; }, "reference_added", "fig7.11/reference");
  f.table.push_back(row);
  // Fig. 7.10 and 7.11: the first network, before and after, drawn.
  deploy_args dd = d;
  dd.seed = ctx.seed;
  const world w = deploy_world(dd);
  const auto before = detect_holes(w.comm, w.dead);
  render::layer_options lo;
  lo.title = "Fig. 7.10: a random network with " + std::to_string(before.beta1) + " Rips holes (boundaries in red), sensing disks in blue";
  lo.coverage = true;
  lo.holes = before.cycles;
  f.svgs.emplace_back("fig7_10.svg", render::to_svg(w, lo, 720));
  const fs::path patched_file = ctx.dir / "data" / "fig7_11_patched.json";
  patch_args a;
  a.ugvs = 2, a.out = patched_file.string();
  (void)summary_of([&](std::ostream& o) { return run_patch(a, &w, o); });
  const world after = load_scenario(a.out).w;
  render::layer_options la;
  la.coverage = true;
  la.first_patch_node = w.num_nodes();
  la.holes = detect_holes(after.comm, after.dead).cycles;
  la.title = "Fig. 7.11: after Algorithm 10: " + std::to_string(after.num_nodes() - w.num_nodes()) + " nodes added (green squares)";
  f.svgs.emplace_back("fig7_11.svg", render::to_svg(after, la, 720));
  f.finding = "Patched " + fixed(100 * row.num("patched (share)"), 0) + " % of the networks; mean " + fixed(row.num("nodes added (Alg. 10)"), 1) +
              " nodes added against " + fixed(row.num("nodes added (farthest-point reference)"), 1) + " for the coordinate-based reference and an area "
              "bound of " + fixed(row.num("area lower bound"), 1) + "; uncovered components after: " + fixed(row.num("uncovered components after"), 2) + ". "
              "Before patching the Rips complex reports " + fixed(row.num("Rips holes before"), 2) + " holes per network against " +
              fixed(row.num("uncovered components before"), 2) + " uncovered components and " + std::to_string(d.holes) + " carved: coordinate-free "
              "detection also reports covered chordless 4- and 5-cycles (false alarms: the disks cover their inside, but no triangle of mutual "
              "neighbours fills them), and the carving leaves extra pockets; a carved hole can hold 2–3 uncovered components. Algorithm 10 patches "
              "every reported cycle, false alarms included, which is part of its cost against the reference (proofs/coverage_holes.md measures both). "
              "The decentralized detector (node programs: collapses, then the core gathered; proofs/decentralized_holes.md) reports "
              "β₁ = " + fixed(row.num("holes (decentralized)"), 2) + " per network (centralized " + fixed(row.num("Rips holes before"), 2) + "), with " + fixed(row.num("misses (decentralized)"), 2) + " misses and " +
              fixed(row.num("false alarms (decentralized)"), 2) + " false alarms against " + fixed(row.num("misses (centralized)"), 2) + " and " +
              fixed(row.num("false alarms (centralized)"), 2) + " centralized, at " + fixed(row.num("broadcasts per node (decentralized)"), 1) +
              " broadcasts per node; its cycles total " + fixed(row.num("cycle nodes (decentralized)"), 0) + " nodes against " +
              fixed(row.num("cycle nodes (centralized)"), 0) + " (they form a basis but the core lost short cuts).";
  f.rule = "reproduced when Algorithm 10 patches every network (β₁ = 0 afterwards, checked by re-detection); node counts against the farthest-point reference are reported, not part of the rule (the seed gives none).";
  f.verdict = row.num("patched (share)") == 1 ? "reproduced (every hole patched; at a cost the seed does not report)" : "not reproduced";
  f.reproduce = "trial 0: " + command_line(dd) + " && wsan patch --scenario s.json --ugvs 2 --reference --out patched.json";
  return f;
}

const figure_registration registered{100, {"fig7.11", "Fig. 7.10–7.11 — coverage holes before and after patching", fig7_11}};

}  // namespace
}  // namespace wsan::cli::report
