// The experiment runner (wsan/present/experiment.hpp), the SVG charts (wsan/present/plot.hpp) and the network drawings
// (wsan/present/render.hpp): results in trial order whatever the thread count, errors kept as records,
// cancellation, statistics, CSV quoting, and drawings that contain what they must.
#include <gtest/gtest.h>

#include <atomic>

#include "wsan/core/deployment.hpp"
#include "wsan/present/experiment.hpp"
#include "wsan/levels/level_assignment.hpp"
#include "wsan/present/plot.hpp"
#include "wsan/core/random.hpp"
#include "wsan/present/render.hpp"

using namespace wsan;
using experiment::record;

namespace {
record noisy_trial(std::size_t i) {
  rng r(rng::derive(42, i));  // randomness from the index only
  double s = 0;
  for (int k = 0; k < 1000; ++k) s += r.uniform01();
  record x;
  x.set("trial", std::int64_t(i)).set("sum", s).set("even", i % 2 == 0).set("name", "t" + std::to_string(i));
  return x;
}
std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}
}  // namespace

TEST(ExperimentRunner, ResultsAreInTrialOrderAndIndependentOfTheThreadCount) {
  experiment::runner_options one, four;
  one.threads = 1, four.threads = 4;
  const auto a = experiment::run_trials(57, noisy_trial, one);
  const auto b = experiment::run_trials(57, noisy_trial, four);
  ASSERT_EQ(a.size(), 57u);
  EXPECT_EQ(experiment::to_csv(a), experiment::to_csv(b));
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].num("trial"), double(i));
  EXPECT_TRUE(experiment::run_trials(0, noisy_trial).empty());
}

TEST(ExperimentRunner, AThrowingTrialBecomesAnErrorRecordAndCancellationStopsTheRun) {
  const auto rs = experiment::run_trials(6, [](std::size_t i) {
    if (i == 3) throw std::runtime_error("no connected deployment");
    return noisy_trial(i);
  });
  EXPECT_TRUE(rs[3].failed());
  EXPECT_EQ(rs[3].text("error"), "no connected deployment");
  EXPECT_FALSE(rs[2].failed());
  std::atomic<bool> stop{false};
  experiment::runner_options o;
  o.cancel = &stop;
  o.threads = 2;
  std::atomic<std::size_t> ran{0};
  EXPECT_THROW(experiment::run_trials(1000, [&](std::size_t i) { if (++ran == 5) stop = true; return noisy_trial(i); }, o), experiment::interrupted);
  EXPECT_LT(ran.load(), 1000u);
}

TEST(ExperimentRunner, StatisticsSkipFailedTrialsAndCsvQuotesWhatNeedsIt) {
  std::vector<record> rs(4);
  rs[0].set("x", 1.0), rs[1].set("x", 3.0), rs[2].set("x", std::int64_t(5)), rs[3].set("x", 100.0).set("error", "boom");
  const auto s = experiment::summarize(rs, "x");
  EXPECT_EQ(s.count, 3u);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.sd, 2.0);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  record q;
  q.set("text", "a,\"b\"").set("flag", true);
  EXPECT_EQ(experiment::to_csv({q}), "text,flag\n\"a,\"\"b\"\"\",true\n");
  EXPECT_THROW(q.num("text"), std::out_of_range);
  EXPECT_THROW(q.num("missing"), std::out_of_range);
}

TEST(Plot, ASvgChartHasItsSeriesLegendAndSkipsNonFinitePoints) {
  plot::chart c{"R1 <vs> density", "sigma", "R1", {}, {{"straight", 1.0}}, false};
  c.lines.push_back({"three & more", {1, 2, 3}, {1.2, NAN, 1.1}, {0.1, 0.1, 0.1}, false});
  c.lines.push_back({"one", {1, 2, 3}, {1.3, 1.25, 1.2}, {}, true});
  const auto svg = plot::to_svg(c);
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_NE(svg.find("R1 &lt;vs&gt; density"), std::string::npos);
  EXPECT_NE(svg.find("data-name=\"three &amp; more\""), std::string::npos);
  EXPECT_EQ(count(svg, "<circle"), 5u);  // 2 + 3 points, the NaN skipped
  EXPECT_EQ(count(svg, "class=\"reference\""), 1u);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  const auto empty = plot::to_svg(plot::chart{"empty", "x", "y", {}, {}, false});
  EXPECT_NE(empty.find("no data"), std::string::npos);
}

TEST(Render, TheDrawingHasOneMarkPerNodeAndEveryLayerAt10And10000Nodes) {
  for (std::size_t n : {10u, 10000u}) {
    world w = make_world(deploy_uniform(n, 800, 600, 3), rectangle{0, 0, 800, 600}, n == 10 ? 300.0 : 12.0);
    w.targets = {0};
    w.dead.assign(n, 0);
    w.dead[1] = 1;
    render::layer_options o;
    o.levels = centralized_levels(w.comm, w.targets, w.dead);
    o.trajectories = {{point(10, 10), point(100, 100)}};
    o.holes = {{2, 3, 4}};
    o.first_patch_node = n - 2;
    o.minima = {point(50, 50)};
    const auto svg = render::to_svg(w, o);
    for (const char* layer : {"edges", "nodes", "targets", "holes", "patch", "trajectory", "minima", "triplets", "obstacles"})
      EXPECT_NE(svg.find(std::string("class=\"") + layer + "\""), std::string::npos) << layer;
    EXPECT_EQ(count(svg, "<circle data-id="), n - 2 + 1);  // every node but the two patch nodes, plus the target ring
    EXPECT_EQ(count(svg, "<rect data-id="), 2u);
    EXPECT_EQ(count(svg, "class=\"dead\""), 1u);
    EXPECT_NE(svg.find("data-id=\"0\" data-level=\"0\""), std::string::npos);
  }
}
