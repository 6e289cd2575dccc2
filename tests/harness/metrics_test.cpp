#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "harness/test_util.hpp"
#include "flax/harness.hpp"

namespace flax::harness {
namespace {

using testing::make_row;
using testing::make_step;

// Two suites of different budgets, PLOI against Flax; the expected numbers are worked by hand in
// the comments.
std::vector<Row> paper_like_rows() {
  std::vector<Row> rows;
  // 10x10_easy, budget 5: ploi solves 2 of 4 in 1 s and 3 s -> SR 50%, WPT (1+3+5+5)/4 = 3.5 s
  // = 70%. flax solves 3 of 4 in 1, 1, 2 s -> SR 75%, WPT (1+1+2+5)/4 = 2.25 s = 45%.
  rows.push_back(make_row("10x10_easy", "p1", "ploi", 0, 5, true, 1));
  rows.push_back(make_row("10x10_easy", "p2", "ploi", 0, 5, true, 3));
  rows.push_back(make_row("10x10_easy", "p3", "ploi", 0, 5, false, 5.3));
  rows.push_back(make_row("10x10_easy", "p4", "ploi", 0, 5, false, 0.2));  // gave up early
  rows.push_back(make_row("10x10_easy", "p1", "flax", 0, 5, true, 1));
  rows.push_back(make_row("10x10_easy", "p2", "flax", 0, 5, true, 1));
  rows.push_back(make_row("10x10_easy", "p3", "flax", 0, 5, true, 2));
  rows.push_back(make_row("10x10_easy", "p4", "flax", 0, 5, false, 5.1));
  // 12x12_easy, budget 20: ploi 1 of 2 in 4 s -> SR 50%, WPT 12 s = 60%. flax 2 of 2 in 2 and
  // 6 s -> SR 100%, WPT 4 s = 20%.
  rows.push_back(make_row("12x12_easy", "p1", "ploi", 0, 20, true, 4));
  rows.push_back(make_row("12x12_easy", "p2", "ploi", 0, 20, false, 20.5));
  rows.push_back(make_row("12x12_easy", "p1", "flax", 0, 20, true, 2));
  rows.push_back(make_row("12x12_easy", "p2", "flax", 0, 20, true, 6));
  return rows;
}

TEST(Metrics, SuccessRateAndWeightedPlanningTimeChargeFailuresTheBudget) {
  Report report = make_report(paper_like_rows());
  ASSERT_EQ(report.suites.size(), 2u);
  EXPECT_EQ(report.methods, (std::vector<std::string>{"ploi", "flax"}));
  const SuiteTable& easy = report.suites[0];
  EXPECT_EQ(easy.suite, "10x10_easy");
  EXPECT_EQ(easy.budget, 5);
  EXPECT_EQ(easy.tasks, 4);
  EXPECT_DOUBLE_EQ(easy.cells.at("ploi").sr.mean, 0.5);
  EXPECT_DOUBLE_EQ(easy.cells.at("ploi").wpt_s.mean, 3.5);
  EXPECT_DOUBLE_EQ(easy.cells.at("ploi").wpt_pct.mean, 70);
  EXPECT_DOUBLE_EQ(easy.cells.at("flax").sr.mean, 0.75);
  EXPECT_DOUBLE_EQ(easy.cells.at("flax").wpt_s.mean, 2.25);
  EXPECT_DOUBLE_EQ(easy.cells.at("flax").wpt_pct.mean, 45);
  EXPECT_EQ(easy.cells.at("ploi").statuses.at("time-limit"), 2);
  const SuiteTable& twelve = report.suites[1];
  EXPECT_DOUBLE_EQ(twelve.cells.at("ploi").wpt_s.mean, 12);
  EXPECT_DOUBLE_EQ(twelve.cells.at("flax").sr.mean, 1);
  EXPECT_DOUBLE_EQ(twelve.cells.at("flax").wpt_pct.mean, 20);
  EXPECT_TRUE(report.warnings.empty());
}

TEST(Metrics, AverageRowAveragesSharesOfEachSuitesBudget) {
  Report report = make_report(paper_like_rows());
  EXPECT_DOUBLE_EQ(report.average.at("ploi").sr.mean, 0.5);
  EXPECT_DOUBLE_EQ(report.average.at("ploi").wpt_pct.mean, 65);  // (70 + 60) / 2
  EXPECT_DOUBLE_EQ(report.average.at("flax").sr.mean, 0.875);
  EXPECT_DOUBLE_EQ(report.average.at("flax").wpt_pct.mean, 32.5);  // (45 + 20) / 2
  EXPECT_EQ(report.average.at("flax").runs, 6);
  EXPECT_EQ(report.average.at("flax").solved, 5);
}

TEST(Metrics, FlaxGainOverPloiIsRelative) {
  Report report = make_report(paper_like_rows());
  ASSERT_TRUE(report.average_gain.has_value());
  EXPECT_DOUBLE_EQ(report.average_gain->sr_gain_pct, 75);        // (0.875 - 0.5) / 0.5
  EXPECT_DOUBLE_EQ(report.average_gain->wpt_reduction_pct, 50);  // (65 - 32.5) / 65
  ASSERT_TRUE(report.suites[0].gain.has_value());
  EXPECT_DOUBLE_EQ(report.suites[0].gain->sr_gain_pct, 50);
  EXPECT_NEAR(report.suites[0].gain->wpt_reduction_pct, 100.0 * 25 / 70, 1e-9);
}

TEST(Metrics, GainIsUndefinedWhenPloiSolvesNothing) {
  std::vector<Row> rows = {make_row("s", "p1", "ploi", 0, 5, false, 5),
                           make_row("s", "p1", "flax", 0, 5, true, 1)};
  Report report = make_report(rows);
  ASSERT_TRUE(report.average_gain.has_value());
  EXPECT_FALSE(report.average_gain->sr_defined);
  EXPECT_TRUE(report.average_gain->wpt_defined);
  EXPECT_DOUBLE_EQ(report.average_gain->wpt_reduction_pct, 80);
  EXPECT_NE(render_markdown(report).find("n/a"), std::string::npos);
  // No PLOI at all: no gain column.
  Report pure_only = make_report({make_row("s", "p1", "pure", 0, 5, true, 1)});
  EXPECT_FALSE(pure_only.average_gain.has_value());
  EXPECT_EQ(render_markdown(pure_only).find("Flax vs PLOI"), std::string::npos);
}

TEST(Metrics, SeedsAreAveragedWithSampleStandardDeviation) {
  // Per seed: SR 1, 0.5, 0 and WPT 2, 5.5, 10 s (budget 10).
  std::vector<Row> rows = {
      make_row("s", "p1", "pure", 0, 10, true, 1), make_row("s", "p2", "pure", 0, 10, true, 3),
      make_row("s", "p1", "pure", 1, 10, true, 1), make_row("s", "p2", "pure", 1, 10, false, 10),
      make_row("s", "p1", "pure", 2, 10, false, 9), make_row("s", "p2", "pure", 2, 10, false, 10),
  };
  Report report = make_report(rows);
  const Cell& cell = report.suites[0].cells.at("pure");
  EXPECT_EQ(cell.sr.seeds, 3);
  EXPECT_DOUBLE_EQ(cell.sr.mean, 0.5);
  EXPECT_DOUBLE_EQ(cell.sr.std, 0.5);
  EXPECT_NEAR(cell.wpt_s.mean, 17.5 / 3, 1e-12);
  EXPECT_NEAR(cell.wpt_s.std, std::sqrt(((2 - 17.5 / 3) * (2 - 17.5 / 3) +
                                         (5.5 - 17.5 / 3) * (5.5 - 17.5 / 3) +
                                         (10 - 17.5 / 3) * (10 - 17.5 / 3)) / 2),
              1e-12);
  EXPECT_EQ(report.suites[0].tasks, 2);
  EXPECT_TRUE(report.warnings.empty());
  std::string markdown = render_markdown(report);
  EXPECT_NE(markdown.find("50.0 ± 50.0%"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("3 seeds"), std::string::npos) << markdown;
}

TEST(Metrics, SolvedTimesAreCappedAtTheBudgetAndPlannerTimeIsSelectable) {
  std::vector<Row> rows = {make_row("s", "p1", "pure", 0, 10, true, 12),
                           make_row("s", "p2", "pure", 0, 10, true, 4)};
  EXPECT_DOUBLE_EQ(make_report(rows).suites[0].cells.at("pure").wpt_s.mean, 7);  // (10 + 4) / 2
  // make_row's planner time is 0.9 of the wall time: (min(10.8, 10) + 3.6) / 2.
  EXPECT_DOUBLE_EQ(
      make_report(rows, TimeSource::kPlanner).suites[0].cells.at("pure").wpt_s.mean, 6.8);
}

TEST(Metrics, LaterRowOfTheSameKeyWinsAndIsCounted) {
  std::vector<Row> rows = {make_row("s", "p1", "pure", 0, 10, false, 10),
                           make_row("s", "p1", "pure", 0, 10, true, 2)};
  Report report = make_report(rows);
  EXPECT_EQ(report.rows, 1);
  EXPECT_EQ(report.duplicates, 1);
  EXPECT_DOUBLE_EQ(report.suites[0].cells.at("pure").sr.mean, 1);
}

TEST(Metrics, IncompleteResultsAndInvalidPlansAreFlagged) {
  std::vector<Row> rows = {make_row("s", "p1", "pure", 0, 10, true, 1),
                           make_row("s", "p2", "pure", 0, 10, true, 1),
                           make_row("s", "p1", "flax", 0, 10, false, 1)};
  rows.back().status = RunStatus::kInvalidPlan;
  rows.back().error = "the plan does not validate: step 3";
  Report report = make_report(rows);
  ASSERT_EQ(report.invalid_plans.size(), 1u);
  EXPECT_NE(report.invalid_plans[0].find("s/p1 method flax"), std::string::npos);
  ASSERT_FALSE(report.warnings.empty());
  EXPECT_NE(report.warnings[0].find("incomplete"), std::string::npos);
  std::string markdown = render_markdown(report);
  EXPECT_NE(markdown.find("WARNING: 1 invalid plan"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("invalid-plan"), std::string::npos);
}

TEST(Metrics, MethodsInThePapersOrderThenOthers) {
  std::vector<Row> rows;
  for (const char* method : {"zeta", "flax", "ploi+relax", "pure", "alpha", "ploi"}) {
    rows.push_back(make_row("s", "p1", method, 0, 5, true, 1));
  }
  EXPECT_EQ(make_report(rows).methods,
            (std::vector<std::string>{"pure", "ploi", "ploi+relax", "flax", "alpha", "zeta"}));
}

TEST(Metrics, TimeBreakdownSumsStepsOtherAndHarness) {
  // Flax run 1: ploi 0.5 s (failed) then complement 1.5 s (solved); planner 2.25 s, wall 2.5 s.
  // Flax run 2: ploi 0.25 s solved; planner 0.5 s, wall 0.625 s. Pure: one full step.
  std::vector<Row> rows;
  Row a = make_row("10x10_easy", "p1", "flax", 0, 5, true, 2.5);
  a.planner_time_s = 2.25;
  a.steps = {make_step(StepKind::kPloi, 20, 0.81, 0.5, 0.125, SearchStatus::kUnsolvable),
             make_step(StepKind::kComplement, 40, std::nullopt, 1.5, 0.25,
                       SearchStatus::kSolved)};
  Row b = make_row("10x10_easy", "p2", "flax", 0, 5, true, 0.625);
  b.planner_time_s = 0.5;
  b.steps = {make_step(StepKind::kPloi, 25, 0.81, 0.25, std::nullopt, SearchStatus::kSolved)};
  Row c = make_row("10x10_easy", "p1", "pure", 0, 5, false, 5.2);
  c.planner_time_s = 5.0;
  c.steps = {make_step(StepKind::kFull, 169, std::nullopt, 4.75, std::nullopt,
                       SearchStatus::kTimeLimit)};
  rows = {a, b, c};
  Report report = make_report(rows);
  const TimeBreakdown& flax = report.time_breakdown.at("flax");
  EXPECT_EQ(flax.runs, 2);
  EXPECT_DOUBLE_EQ(flax.step_seconds.at("ploi"), 0.75);
  EXPECT_EQ(flax.step_count.at("ploi"), 2);
  EXPECT_DOUBLE_EQ(flax.step_seconds.at("complement"), 1.5);
  EXPECT_TRUE(flax.ground_recorded);
  EXPECT_DOUBLE_EQ(flax.ground_seconds, 0.375);
  EXPECT_DOUBLE_EQ(flax.other_seconds, (2.25 - 2.0) + (0.5 - 0.25));
  EXPECT_DOUBLE_EQ(flax.harness_seconds, 0.25 + 0.125);
  EXPECT_EQ(flax.solved_by.at("complement"), 1);
  EXPECT_EQ(flax.solved_by.at("ploi"), 1);
  const TimeBreakdown& pure = report.time_breakdown.at("pure");
  EXPECT_TRUE(pure.solved_by.empty());  // it failed
  EXPECT_FALSE(pure.ground_recorded);
  const std::string markdown = render_markdown(report);
  EXPECT_NE(markdown.find("Where the time goes"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| flax | 2 | 0.375 [1.00] | 0.750 [0.50] |"), std::string::npos)
      << markdown;
  const nlohmann::json json = nlohmann::json::parse(render_json(report));
  EXPECT_DOUBLE_EQ(json["time_breakdown"]["flax"]["steps"]["complement"]["seconds"], 1.5);
}

TEST(Median, OddAndEven) {
  EXPECT_EQ(median({3, 1, 2}), 2);
  EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(median({}), 0);
}

TEST(Render, MarkdownCsvJsonAndSvgCarryTheSameNumbers) {
  Report report = make_report(paper_like_rows());
  std::string markdown = render_markdown(report);
  EXPECT_NE(markdown.find("| 10x10_easy | 5 s | 4 | 50.0% | 3.50 s (70.0%) | 75.0% | 2.25 s "
                          "(45.0%) | +50.0% | +35.7% |"),
            std::string::npos)
      << markdown;
  EXPECT_NE(markdown.find("| **Average** | | | 50.0% | 65.0% | 87.5% | 32.5% | +75.0% | +50.0% |"),
            std::string::npos)
      << markdown;

  std::string csv = render_csv(report);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "suite,budget_s,tasks,method,runs,solved,seeds,sr_pct_mean,sr_pct_std,wpt_s_mean,"
            "wpt_s_std,wpt_pct_mean,wpt_pct_std,sr_gain_over_ploi_pct,wpt_reduction_vs_ploi_pct");
  EXPECT_NE(csv.find("10x10_easy,5,4,ploi,4,2,1,50.0000,0.0000,3.5000,0.0000,70.0000,0.0000,,\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("average,,,flax,6,5,1,87.5000,0.0000,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",75.0000,50.0000\n"), std::string::npos) << csv;

  auto json = nlohmann::json::parse(render_json(report));
  EXPECT_DOUBLE_EQ(json["suites"][1]["methods"]["flax"]["wpt_pct"]["mean"].get<double>(), 20);
  EXPECT_DOUBLE_EQ(json["average"]["ploi"]["sr_pct"]["mean"].get<double>(), 50);
  EXPECT_DOUBLE_EQ(json["average_flax_vs_ploi"]["sr_gain_pct"].get<double>(), 75);

  std::string svg = render_svg(report);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  size_t curves = 0;
  for (size_t at = 0; (at = svg.find("<path", at)) != std::string::npos; ++at) ++curves;
  EXPECT_EQ(curves, 4u);  // two methods in two suites
  EXPECT_NE(svg.find("3/4 solved"), std::string::npos);
  EXPECT_NE(svg.find("10x10_easy (5 s budget)"), std::string::npos);
  std::string log_svg = render_svg(report, true);
  EXPECT_NE(log_svg.find("log scale"), std::string::npos);
}

TEST(Metrics, RowsOfDifferentBuildsAreFlagged) {
  std::vector<Row> rows = {make_row("10x10_easy", "p1", "ploi", 0, 5, true, 1),
                           make_row("10x10_easy", "p2", "ploi", 0, 5, true, 1),
                           make_row("10x10_easy", "p3", "ploi", 0, 5, true, 1)};
  rows[0].commit = "abc";
  rows[1].commit = "abc";
  EXPECT_TRUE(make_report(rows).warnings.empty()) << "one build, and a row that names none";
  rows[2].commit = "def-dirty";
  const Report report = make_report(rows);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_EQ(report.warnings[0],
            "the rows come from 2 builds (abc, def-dirty); their times may not be comparable");
}

}  // namespace
}  // namespace flax::harness
