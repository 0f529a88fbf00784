// apps/report/fig7_10_11.cpp — Fig. 7.10–7.11 — coverage holes before and after patching.
#include "report.hpp"

namespace wsan::cli::report {
namespace {

std::string fmt_count(double v) { return std::isfinite(v) ? std::to_string(std::llround(v)) : std::string("–"); }
std::string signed_fixed(double v, int digits) { return std::isfinite(v) && v >= 0 ? "+" + fixed(v, digits) : fixed(v, digits); }

figure_output fig7_11(const context& ctx) {
  const std::size_t per = ctx.per_point(20, 1);
  const std::size_t decentralized_networks = ctx.quick ? 1 : std::min<std::size_t>(per, 5);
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
        // The survey placement (beyond the seed), audited, and on the first networks both placements with
        // the decentralized detector (windowed re-detection; the costliest runs, so fewer networks).
        const auto patch_with = [&](const std::string& placement, const std::string& detector, const std::string& p, bool audit) {
          patch_args b = a;
          b.reference = false, b.placement = placement, b.detector = detector, b.audit = audit;
          const record y = summary_of([&](std::ostream& o) { return run_patch(b, &w, o); });
          for (const char* k : {"complete", "added", "ugv_distance", "survey_distance", "measured_covered", "holes_after", "ground_truth_after",
                                "uncovered_area_after", "new_holes", "detection_messages_per_node", "mean_window_nodes"})
            if (y.has(k)) r.set(p + k, y.num(k));
          return y.num("added");
        };
        const double survey_added = patch_with("survey", "centralized", "survey_", true);
        r.set("survey_ratio", survey_added / std::max(1.0, x.num("reference_added")));
        if (t < decentralized_networks) {
          const double ds = patch_with("seed", "decentralized", "dec_seed_", false), dv = patch_with("survey", "decentralized", "dec_survey_", false);
          r.set("dec_seed_minus_centralized", ds - x.num("added")), r.set("dec_survey_minus_centralized", dv - survey_added);
        }
        // Both detectors on the unpatched network against the ground truth (misses, false alarms), and the
        // decentralized one's cost (holes/decentralized.hpp under synchronous rounds).
        for (const char* det : {"centralized", "decentralized"}) {
          holes_args h;
          h.detector = det;
          const record y = summary_of([&](std::ostream& o) { return run_holes(h, &w, o); });
          const std::string p = std::string(det) + "_";
          for (const char* k : {"holes", "missed", "false_alarms", "cycle_nodes"}) r.set(p + k, y.num(k));
          if (std::string(det) == "decentralized") r.set("messages_per_node", y.num("messages_per_node")), r.set("core_nodes", y.num("core_nodes"));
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
                            {"messages per node (decentralized)", "messages_per_node"}, {"core nodes (decentralized)", "core_nodes"},
                            {"patched (survey)", "survey_complete"}, {"nodes added (survey)", "survey_added"},
                            {"survey / reference (mean)", "survey_ratio"}, {"survey / reference (max)", "survey_ratio", column::agg::max},
                            {"survey / reference (min)", "survey_ratio", column::agg::min}, {"UGV distance (survey)", "survey_ugv_distance"},
                            {"of which going round holes (survey)", "survey_survey_distance"}, {"cycles measured covered (survey)", "survey_measured_covered"},
                            {"uncovered area after (survey)", "survey_uncovered_area_after"}, {"new holes (survey, audit)", "survey_new_holes"},
                            {"Rips holes after (survey)", "survey_holes_after"},
                            {"networks (decentralized patching)", "dec_seed_added", column::agg::count},
                            {"patched (Alg. 10, decentralized)", "dec_seed_complete"}, {"nodes added (Alg. 10, decentralized)", "dec_seed_added"},
                            {"minus centralized (Alg. 10)", "dec_seed_minus_centralized"},
                            {"messages per node (Alg. 10, decentralized)", "dec_seed_detection_messages_per_node"},
                            {"patched (survey, decentralized)", "dec_survey_complete"}, {"nodes added (survey, decentralized)", "dec_survey_added"},
                            {"minus centralized (survey)", "dec_survey_minus_centralized"},
                            {"uncovered area after (survey, decentralized)", "dec_survey_uncovered_area_after"},
                            {"messages per node (survey, decentralized)", "dec_survey_detection_messages_per_node"},
                            {"mean window nodes (survey, decentralized)", "dec_survey_mean_window_nodes"}}).fields)
    row.set(x.first, x.second);
  put_interval(row, "nodes added (Alg. 10)", f.trials, [](const record&) { return true; }, "added", "fig7.11/added");
  put_interval(row, "nodes added (reference)", f.trials, [](const record&) { return true; }, "reference_added", "fig7.11/reference");
  put_interval(row, "nodes added (survey)", f.trials, [](const record&) { return true; }, "survey_added", "fig7.11/survey");
  {  // the distribution of survey / reference over the networks
    auto v = values_of(f.trials, [](const record&) { return true; }, "survey_ratio");
    std::sort(v.begin(), v.end());
    row.set("survey / reference (median)", v.empty() ? NAN : (v[(v.size() - 1) / 2] + v[v.size() / 2]) / 2);  // (a shard may hold none)
  }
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
  // Fig. 7.11: the same network after Algorithm 10, and after the survey placement.
  const auto draw_patched = [&](const std::string& placement, const std::string& name, const std::string& title) {
    patch_args a;
    a.ugvs = 2, a.placement = placement, a.out = (ctx.dir / "data" / (name + "_patched.json")).string();
    (void)summary_of([&](std::ostream& o) { return run_patch(a, &w, o); });
    const world after = load_scenario(a.out).w;
    render::layer_options la;
    la.coverage = true;
    la.first_patch_node = w.num_nodes();
    la.holes = detect_holes(after.comm, after.dead).cycles;
    la.title = title + std::to_string(after.num_nodes() - w.num_nodes()) + " nodes added (green squares)";
    f.svgs.emplace_back(name + ".svg", render::to_svg(after, la, 720));
  };
  draw_patched("seed", "fig7_11", "Fig. 7.11: after Algorithm 10: ");
  draw_patched("survey", "fig7_11_survey", "Fig. 7.11, survey placement (beyond the seed; the red cycles left were measured covered): ");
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
              fixed(row.num("false alarms (centralized)"), 2) + " centralized, at " + fixed(row.num("messages per node (decentralized)"), 1) +
              " messages per node (broadcasts and unicasts); its cycles total " + fixed(row.num("cycle nodes (decentralized)"), 0) + " nodes against " +
              fixed(row.num("cycle nodes (centralized)"), 0) + " (they form a basis but the core lost short cuts). "
              "Beyond the seed, the survey placement (the UGV ranges the hole's nodes going round it, then places one node at a time on a "
              "boundary edge's bisector where it covers the most of what it measured uncovered; patching.hpp) adds " +
              fixed(row.num("nodes added (survey)"), 1) + " nodes per network: " + fixed(row.num("survey / reference (median)"), 2) + "× the reference "
              "(median; mean " + fixed(row.num("survey / reference (mean)"), 2) + ", range " + fixed(row.num("survey / reference (min)"), 2) + "–" +
              fixed(row.num("survey / reference (max)"), 2) + "), with " + fixed(row.num("uncovered area after (survey)"), 1) + " uncovered area and " +
              fixed(row.num("new holes (survey, audit)"), 2) + " new holes after (ground-truth audit), for a UGV distance of " +
              fixed(row.num("UGV distance (survey)"), 0) + " (" + fixed(row.num("of which going round holes (survey)"), 0) + " of it going round "
              "holes; Algorithm 10: " + fixed(row.num("UGV distance"), 0) + "). Its certificate is the measurement, not β₁ = 0: the " + fixed(row.num("Rips holes after (survey)"), 1) + " Rips holes per network "
              "left afterwards are all measured covered — false alarms and cycles its own placements closed (" +
              fixed(row.num("cycles measured covered (survey)"), 1) + " surveys per network found a boundary covered on arrival; a false "
              "alarm whose cycle the next detection draws differently is surveyed again). "
              "With the decentralized detector (the node program over the network once per pass and, after every placement, in a window of "
              "2 hops around the hole; " + fmt_count(row.num("networks (decentralized patching)")) + " networks): Algorithm 10 adds " +
              fixed(row.num("nodes added (Alg. 10, decentralized)"), 1) + " nodes (" + signed_fixed(row.num("minus centralized (Alg. 10)"), 1) +
              " against the centralized loop) at " + fixed(row.num("messages per node (Alg. 10, decentralized)"), 0) + " messages per node "
              "over the whole patching; the survey placement " + fixed(row.num("nodes added (survey, decentralized)"), 1) + " (" +
              signed_fixed(row.num("minus centralized (survey)"), 1) + ") at " + fixed(row.num("messages per node (survey, decentralized)"), 0) +
              ", windows of " + fixed(row.num("mean window nodes (survey, decentralized)"), 0) + " nodes on average.";
  f.rule = "reproduced when Algorithm 10 patches every network (β₁ = 0 afterwards, checked by re-detection); node counts against the farthest-point reference are reported, not part of the rule (the seed gives none).";
  f.verdict = row.num("patched (share)") == 1 ? "reproduced (every hole patched; at a cost the seed does not report)" : "not reproduced";
  f.reproduce = "trial 0: " + command_line(dd) + " && wsan patch --scenario s.json --ugvs 2 --reference --out patched.json";
  return f;
}

const figure_registration registered{100, {"fig7.11", "Fig. 7.10–7.11 — coverage holes before and after patching", fig7_11}};

}  // namespace
}  // namespace wsan::cli::report
