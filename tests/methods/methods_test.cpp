// The five methods on hand-made MazeNamo tasks whose important objects are known. A fixed scorer
// stands in for the GNN, so each test says exactly which objects step 1 keeps.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <map>
#include <stop_token>
#include <string>

#include "flax/errors.hpp"
#include "flax/learn.hpp"
#include "flax/mazenamo.hpp"
#include "flax/methods.hpp"
#include "flax/pddl.hpp"
#include "flax/portfolio.hpp"
#include "flax/solve.hpp"
#include "oneway_task.hpp"

namespace flax {
namespace {

LiftedTask maze(const std::string& text) {
  return mazenamo::task_from_map(mazenamo::parse_map_text(text, "<test>"));
}

std::string cell(const LiftedTask& task, int row, int col, int n) {
  (void)task;
  // Appended rather than "p" + to_string(): g++ 12 -O3 warns about that (-Wrestrict, a false
  // positive of its inlined memcpy) once this file has enough callers.
  std::string name = "p";
  name += std::to_string(row * n + col);
  return name;
}

// Scores every object 0.95 except the named ones, which get the given scores.
std::function<std::vector<double>(const LiftedTask&)> scorer(
    std::map<std::string, double> overrides) {
  return [overrides](const LiftedTask& task) {
    std::vector<double> scores(task.num_objects(), 0.95);
    for (ObjectId o = 0; o < task.num_objects(); ++o) {
      auto it = overrides.find(task.object_names[o]);
      if (it != overrides.end()) scores[o] = it->second;
    }
    return scores;
  };
}

const RelaxationRules& relax_rules() {
  static const RelaxationRules rules = RelaxationRules::load(
      std::string(FLAX_SOURCE_DIR) + "/data/rules/mazenamo_relaxation_rules_1.json",
      *mazenamo::builtin_domain());
  return rules;
}

const ComplementaryRules& comp_rules() {
  static const ComplementaryRules rules = ComplementaryRules::load(
      std::string(FLAX_SOURCE_DIR) + "/data/rules/mazenamo_complementary_rules.json",
      *mazenamo::builtin_domain());
  return rules;
}

MethodOptions options_for(Method method) {
  MethodOptions options;
  options.method = method;
  options.time_limit = 20.0;
  options.relaxation_rules = &relax_rules();
  options.complementary_rules = &comp_rules();
  options.probe_nodes = 0;  // the pipeline's own steps (the probe has its tests below)
  return options;
}

bool added(const StepReport& step, const std::string& name, const std::string& reason_prefix) {
  return std::any_of(step.added.begin(), step.added.end(), [&](const AddedObject& a) {
    return a.name == name && a.reason.rfind(reason_prefix, 0) == 0;
  });
}

// A light box blocks a one-cell corridor: the robot must pick it up. The light box and its cell
// are the objects a GNN could miss.
constexpr const char* kLightCorridor =
    "########\n"
    "#>L...G#\n"
    "########\n"
    "########\n"
    "########\n"
    "########\n"
    "########\n"
    "########\n";
// A heavy box blocks the way down from the robot's dead end; it must be pushed into the pocket.
constexpr const char* kHeavyPocket =
    "#######\n"
    "##v####\n"
    "#.H..G#\n"
    "##.####\n"
    "#######\n"
    "#######\n"
    "#######\n";

TEST(Methods, PureSolvesAndValidatesOnFullTask) {
  LiftedTask task = maze(kLightCorridor);
  MethodResult result = run_method(task, options_for(Method::kPure));
  ASSERT_EQ(result.status, SearchStatus::kSolved);
  ASSERT_TRUE(result.plan.has_value());
  EXPECT_TRUE(validate(task, *result.plan).valid);
  ASSERT_EQ(result.steps.size(), 1u);
  EXPECT_EQ(result.steps[0].step, StepKind::kFull);
  EXPECT_EQ(result.steps[0].objects, task.num_objects());
}

TEST(Methods, PloiKeepsGoalObjectsAndHighScores) {
  LiftedTask task = maze(kLightCorridor);
  MethodOptions options = options_for(Method::kPloi);
  options.scorer = scorer({});  // everything scores 0.95: the first set is the whole task
  MethodResult result = run_method(task, options);
  ASSERT_EQ(result.status, SearchStatus::kSolved);
  EXPECT_TRUE(validate(task, *result.plan).valid);
  ASSERT_GE(result.steps.size(), 1u);
  EXPECT_EQ(result.steps[0].step, StepKind::kPloi);
  ASSERT_TRUE(result.steps[0].threshold.has_value());
  EXPECT_DOUBLE_EQ(*result.steps[0].threshold, 0.81);
}

TEST(Methods, PloiLowersThresholdUntilTheMissingBoxPasses) {
  LiftedTask task = maze(kLightCorridor);
  MethodOptions options = options_for(Method::kPloi);
  // The box scores 0.5: excluded at 0.81, its cell is blocked, the task is unsolvable. The
  // threshold falls 0.81 -> 0.729 -> ... -> 0.478 (first value below 0.5).
  options.scorer = scorer({{"o11", 0.5}});  // the light box on cell 10
  MethodResult result = run_method(task, options);
  ASSERT_EQ(result.status, SearchStatus::kSolved);
  ASSERT_EQ(result.steps.size(), 2u);
  EXPECT_EQ(result.steps[0].status, SearchStatus::kUnsolvable);
  EXPECT_LT(*result.steps[1].threshold, 0.5);
  EXPECT_GT(*result.steps[1].threshold, 0.5 * 0.9);
  EXPECT_TRUE(added(result.steps[1], "o11", "score"));
  EXPECT_TRUE(validate(task, *result.plan).valid);
}

TEST(Methods, OnStepReportsEachStepAsItIsRecorded) {
  // The same two PLOI attempts as above, seen from outside while the call runs: each report
  // arrives once, in order, before the call returns, and is the one MethodResult::steps keeps.
  LiftedTask task = maze(kLightCorridor);
  MethodOptions options = options_for(Method::kPloi);
  options.scorer = scorer({{"o11", 0.5}});
  std::vector<StepReport> seen;
  options.on_step = [&](const StepReport& step) { seen.push_back(step); };
  MethodResult result = run_method(task, options);
  ASSERT_EQ(result.status, SearchStatus::kSolved);
  ASSERT_EQ(seen.size(), result.steps.size());
  ASSERT_EQ(seen.size(), 2u);
  for (size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].step, result.steps[i].step);
    EXPECT_EQ(seen[i].objects, result.steps[i].objects);
    EXPECT_EQ(seen[i].status, result.steps[i].status);
    EXPECT_EQ(seen[i].threshold, result.steps[i].threshold);
    EXPECT_DOUBLE_EQ(seen[i].started_at, result.steps[i].started_at);
    EXPECT_EQ(seen[i].search.expansions, result.steps[i].search.expansions);
  }
  EXPECT_EQ(seen[0].status, SearchStatus::kUnsolvable);
  EXPECT_TRUE(seen[1].plan_valid_on_full);
}

TEST(Methods, RoughPlanRecoversBoxTheGnnMissed) {
  // The GNN misses the heavy box and the pocket under it. Step 1 gets no time, so step 2's rough
  // plan (which pushes the box: the relaxation removes only light boxes) must bring both.
  LiftedTask task = maze(kHeavyPocket);
  const int n = 7;
  std::string box = "o" + std::to_string(2 * n + 2 + 1);
  std::string pocket = cell(task, 3, 2, n);
  ASSERT_TRUE(task.find_object(box).has_value());
  MethodOptions options = options_for(Method::kFlax);
  options.scorer = scorer({{box, 0.0}, {pocket, 0.0}});
  options.step1_fraction = 0.0;
  MethodResult result = run_method(task, options);
  ASSERT_EQ(result.status, SearchStatus::kSolved) << result.steps.size();
  ASSERT_TRUE(validate(task, *result.plan).valid);
  ASSERT_GE(result.steps.size(), 1u);
  EXPECT_EQ(result.steps[0].step, StepKind::kRelax);
  // The relaxed task keeps heavy boxes, so its rough plan is already valid on the full task.
  EXPECT_TRUE(result.steps[0].plan_valid_on_full);
}

TEST(Methods, RoughPlanCellsAndRuleRecoverTheLightBox) {
  // The GNN misses the light box and its cell. The relaxed task (light boxes removed) walks
  // through the cell: the rough plan brings the cell, the oAt rule then brings the box on it.
  LiftedTask task = maze(kLightCorridor);
  const int n = 8;
  std::string light_cell = cell(task, 1, 2, n);
  std::string light_box = "o" + std::to_string(1 * n + 2 + 1);
  MethodOptions options = options_for(Method::kFlax);
  options.scorer = scorer({{light_box, 0.0}, {light_cell, 0.0}});
  options.step1_fraction = 0.0;
  MethodResult result = run_method(task, options);
  ASSERT_EQ(result.status, SearchStatus::kSolved);
  ASSERT_TRUE(validate(task, *result.plan).valid);
  ASSERT_EQ(result.steps.size(), 2u);
  EXPECT_EQ(result.steps[0].step, StepKind::kRelax);
  EXPECT_FALSE(result.steps[0].plan_valid_on_full);  // it walked through the box
  EXPECT_EQ(result.steps[1].step, StepKind::kComplement);
  EXPECT_TRUE(added(result.steps[1], light_cell, "rough plan"));
  EXPECT_TRUE(added(result.steps[1], light_box, "rule oat"));
}

TEST(Methods, OnlyTheComplementaryRuleRecoversTheCellUnderABox) {
  // The GNN keeps the heavy box but misses the cell it stands on: without that cell the box is
  // nowhere and cannot be pushed. ploi+comp's rule brings the cell back.
  LiftedTask task = maze(kHeavyPocket);
  const int n = 7;
  std::string box = "o" + std::to_string(2 * n + 2 + 1);
  std::string box_cell = cell(task, 2, 2, n);
  MethodOptions options = options_for(Method::kPloiComp);
  options.scorer = scorer({{box, 0.95}, {box_cell, 0.0}});
  options.step2_fraction = 0.0;  // no PLOI attempt: the rule alone must do it
  MethodResult result = run_method(task, options);
  ASSERT_EQ(result.status, SearchStatus::kSolved);
  ASSERT_TRUE(validate(task, *result.plan).valid);
  ASSERT_EQ(result.steps.size(), 1u);
  EXPECT_EQ(result.steps[0].step, StepKind::kComplement);
  EXPECT_TRUE(added(result.steps[0], box_cell, "rule oat"));
}

TEST(Methods, FallbackPlansOnFullTaskWhenFinalTaskFails) {
  // Scores keep out the light box and its cell, and step 1 and 2 get no time: step 3's set lacks
  // the box, so only the fallback to the full task can solve it. Paper-faithful mode gives up.
  LiftedTask task = maze(kLightCorridor);
  const int n = 8;
  std::string light_cell = cell(task, 1, 2, n);
  std::string light_box = "o" + std::to_string(1 * n + 2 + 1);
  MethodOptions options = options_for(Method::kPloiComp);
  options.scorer = scorer({{light_box, 0.0}, {light_cell, 0.0}});
  options.step2_fraction = 0.0;
  MethodResult with = run_method(task, options);
  ASSERT_EQ(with.status, SearchStatus::kSolved);
  ASSERT_EQ(with.steps.size(), 2u);
  EXPECT_EQ(with.steps[0].status, SearchStatus::kUnsolvable);
  EXPECT_EQ(with.steps[1].step, StepKind::kFallback);
  EXPECT_TRUE(validate(task, *with.plan).valid);

  options.fallback = false;
  MethodResult without = run_method(task, options);
  EXPECT_NE(without.status, SearchStatus::kSolved);
  EXPECT_FALSE(without.plan.has_value());
  EXPECT_EQ(without.steps.size(), 1u);
}

TEST(Methods, FullTaskProbeRunsBeforeTheLastPrunedStep) {
  // The task of FallbackPlansOnFullTaskWhenFinalTaskFails: step 3's set lacks the light box.
  // With a probe, the full task is tried first (for full_probe_fraction x B) and solves it, so step 3
  // never runs; without one (the default) step 3 fails and the fallback follows.
  const MethodOptions defaults;
  EXPECT_DOUBLE_EQ(defaults.full_probe_fraction, 0.0);
  LiftedTask task = maze(kLightCorridor);
  const int n = 8;
  std::string light_cell = cell(task, 1, 2, n);
  std::string light_box = "o" + std::to_string(1 * n + 2 + 1);
  for (Method m : {Method::kPloiComp, Method::kFlax}) {
    MethodOptions options = options_for(m);
    options.scorer = scorer({{light_box, 0.0}, {light_cell, 0.0}});
    options.step1_fraction = 0.0;
    options.step2_fraction = 0.0;
    options.time_limit = 20.0;
    options.full_probe_fraction = 0.5;
    MethodResult probed = run_method(task, options);
    ASSERT_EQ(probed.status, SearchStatus::kSolved) << to_string(m);
    EXPECT_TRUE(validate(task, *probed.plan).valid);
    ASSERT_FALSE(probed.steps.empty());
    EXPECT_EQ(probed.steps.back().step, StepKind::kFallback);
    EXPECT_EQ(probed.steps.back().objects, task.num_objects());
    for (const StepReport& step : probed.steps) EXPECT_NE(step.step, StepKind::kComplement);
    options.full_probe_fraction = 0.0;
    MethodResult unprobed = run_method(task, options);
    ASSERT_EQ(unprobed.status, SearchStatus::kSolved) << to_string(m);
    bool complement = false;
    for (const StepReport& step : unprobed.steps) complement |= step.step == StepKind::kComplement;
    EXPECT_TRUE(complement) << to_string(m);
    options.full_probe_fraction = 0.5;
    // Without fallback there is no probe (paper-faithful).
    options.fallback = false;
    MethodResult faithful = run_method(task, options);
    for (const StepReport& step : faithful.steps) EXPECT_NE(step.step, StepKind::kFallback);
  }
}

// The robot goes right to G through X; without X (which the scorer drops) it must go round the
// block: the pruned task is solvable, but takes more expansions than the full one.
constexpr const char* kShortcut =
    "#########\n"
    "#>.....G#\n"
    "#.#####.#\n"
    "#.#####.#\n"
    "#.#####.#\n"
    "#.......#\n"
    "#########\n"
    "#########\n"
    "#########\n";

TEST(Methods, FullTaskAlongsideTakesTurnsWithTheLastPrunedStep) {
  const MethodOptions defaults;
  EXPECT_FALSE(defaults.full_task_alongside);
  LiftedTask task = maze(kShortcut);
  const int n = 9;
  const std::string shortcut = cell(task, 1, 4, n);
  ASSERT_TRUE(task.find_object(shortcut).has_value());
  MethodOptions options = options_for(Method::kPloiComp);
  options.scorer = scorer({{shortcut, 0.0}});
  options.step2_fraction = 0.0;  // no PLOI attempt: the complement is the last pruned step
  options.exhaustive_check.nodes = 0;  // the engine alone decides each side
  // After (the default): the complement solves it the long way round, nothing else runs.
  MethodResult after = run_method(task, options);
  ASSERT_EQ(after.status, SearchStatus::kSolved);
  ASSERT_EQ(after.steps.size(), 1u);
  EXPECT_EQ(after.steps[0].step, StepKind::kComplement);
  EXPECT_LT(after.steps[0].objects, task.num_objects());
  const int64_t pruned_expansions = after.steps[0].search.expansions;

  // Alongside, one expansion a turn: the full task needs fewer expansions and wins; the
  // complement, stopped by its plan, is recorded first, the full task as a fallback step that
  // began before the complement ended.
  options.full_task_alongside = true;
  options.alongside_quantum = 1;
  MethodResult turns = run_method(task, options);
  ASSERT_EQ(turns.status, SearchStatus::kSolved);
  ASSERT_TRUE(validate(task, *turns.plan).valid);
  ASSERT_EQ(turns.steps.size(), 2u);
  const StepReport& pruned = turns.steps[0];
  const StepReport& full = turns.steps[1];
  EXPECT_EQ(pruned.step, StepKind::kComplement);
  EXPECT_EQ(pruned.status, SearchStatus::kTimeLimit);
  EXPECT_EQ(full.step, StepKind::kFallback);
  EXPECT_EQ(full.objects, task.num_objects());
  EXPECT_EQ(full.status, SearchStatus::kSolved);
  EXPECT_TRUE(full.plan_valid_on_full);
  EXPECT_LT(full.started_at, pruned.started_at + pruned.seconds);
  EXPECT_LT(full.search.expansions, pruned_expansions);
  // The turns alternate: the stopped complement got about as many expansions as the full task.
  EXPECT_GE(pruned.search.expansions, full.search.expansions - 1);
  EXPECT_LE(pruned.search.expansions, full.search.expansions + 2);
  EXPECT_LT(turns.plan->steps.size(), after.plan->steps.size());

  // Deterministic: counted in expansions, not time.
  MethodResult again = run_method(task, options);
  ASSERT_EQ(again.steps.size(), 2u);
  EXPECT_EQ(again.steps[0].search.expansions, pruned.search.expansions);
  EXPECT_EQ(again.steps[1].search.expansions, full.search.expansions);
  ASSERT_TRUE(again.plan.has_value());
  EXPECT_EQ(again.plan->steps.size(), turns.plan->steps.size());

  // The size rule (MethodOptions::full_task_alongside_above) does the same on a task of more
  // objects than its bound, and nothing on one of at most that many.
  MethodOptions by_size = options;
  by_size.full_task_alongside = false;
  by_size.full_task_alongside_above = task.num_objects() - 1;
  by_size.full_task_alongside_up_to = task.num_objects();
  MethodResult sized = run_method(task, by_size);
  ASSERT_EQ(sized.steps.size(), 2u);
  EXPECT_EQ(sized.steps[1].step, StepKind::kFallback);
  EXPECT_EQ(sized.steps[0].search.expansions, pruned.search.expansions);
  EXPECT_EQ(sized.steps[1].search.expansions, full.search.expansions);
  for (const auto& [above, up_to] : {std::pair{task.num_objects(), task.num_objects() + 1},
                                      std::pair{task.num_objects() - 2, task.num_objects() - 1}}) {
    by_size.full_task_alongside_above = above;  // too few objects, then too many
    by_size.full_task_alongside_up_to = up_to;
    MethodResult outside = run_method(task, by_size);
    ASSERT_EQ(outside.steps.size(), 1u);
    EXPECT_EQ(outside.steps[0].search.expansions, pruned_expansions);
  }

  // A turn long enough for the complement: it solves in its first turn, the full task never
  // starts (and is not recorded).
  options.alongside_quantum = 1000000;
  MethodResult long_turns = run_method(task, options);
  ASSERT_EQ(long_turns.status, SearchStatus::kSolved);
  ASSERT_EQ(long_turns.steps.size(), 1u);
  EXPECT_EQ(long_turns.steps[0].step, StepKind::kComplement);
  EXPECT_EQ(long_turns.steps[0].search.expansions, pruned_expansions);

  // Without fallback (paper-faithful), nothing runs beside the last step.
  options.alongside_quantum = 1;
  options.fallback = false;
  MethodResult faithful = run_method(task, options);
  ASSERT_EQ(faithful.steps.size(), 1u);
  EXPECT_EQ(faithful.steps[0].step, StepKind::kComplement);
}

TEST(Methods, FullTaskFromStep1RunsBesideTheWholePipeline) {
  const MethodOptions defaults;
  EXPECT_FALSE(defaults.full_task_from_step1);
  LiftedTask task = maze(kShortcut);
  const int n = 9;
  const std::string shortcut = cell(task, 1, 4, n);
  for (Method m : {Method::kPloi, Method::kFlax}) {
    SCOPED_TRACE(to_string(m));
    MethodOptions options = options_for(m);
    options.scorer = scorer({{shortcut, 0.0}});
    options.exhaustive_check.nodes = 0;
    options.full_task_alongside = true;
    // Beside the last pruned step only: PLOI's first set solves it the long way (step 1).
    MethodResult last_step = run_method(task, options);
    ASSERT_EQ(last_step.status, SearchStatus::kSolved);
    ASSERT_EQ(last_step.steps.size(), 1u);
    EXPECT_EQ(last_step.steps[0].step, StepKind::kPloi);
    // From step 1, one expansion a turn: the full task wins beside PLOI's first attempt, and no
    // later step runs.
    options.full_task_from_step1 = true;
    options.alongside_quantum = 1;
    MethodResult beside = run_method(task, options);
    ASSERT_EQ(beside.status, SearchStatus::kSolved);
    ASSERT_TRUE(validate(task, *beside.plan).valid);
    ASSERT_EQ(beside.steps.size(), 2u);
    EXPECT_EQ(beside.steps[0].step, StepKind::kPloi);
    EXPECT_EQ(beside.steps[0].status, SearchStatus::kTimeLimit);
    EXPECT_EQ(beside.steps[1].step, StepKind::kFallback);
    EXPECT_EQ(beside.steps[1].objects, task.num_objects());
    EXPECT_EQ(beside.steps[1].status, SearchStatus::kSolved);
    EXPECT_LT(beside.steps[1].started_at, beside.steps[0].started_at + beside.steps[0].seconds);
    EXPECT_LT(beside.steps[1].search.expansions, last_step.steps[0].search.expansions);
    MethodResult again = run_method(task, options);
    ASSERT_EQ(again.steps.size(), 2u);
    EXPECT_EQ(again.steps[0].search.expansions, beside.steps[0].search.expansions);
    EXPECT_EQ(again.steps[1].search.expansions, beside.steps[1].search.expansions);
    // Long turns: PLOI solves in its first; the full side never starts and is not recorded.
    options.alongside_quantum = 1000000;
    MethodResult long_turns = run_method(task, options);
    ASSERT_EQ(long_turns.steps.size(), 1u);
    EXPECT_EQ(long_turns.steps[0].step, StepKind::kPloi);
    // Without fallback, nothing beside.
    options.alongside_quantum = 1;
    options.fallback = false;
    EXPECT_EQ(run_method(task, options).steps.size(), 1u);
  }
}

TEST(Methods, FullTaskWeightGivesTheFullTaskBiggerTurnsOnceStep1HasEndedWithoutAPlan) {
  const MethodOptions defaults;
  EXPECT_EQ(defaults.full_task_weight, 1.0);
  EXPECT_EQ(defaults.full_task_weight_step1, 1.0);
  LiftedTask task = maze(kShortcut);
  const int n = 9;
  const std::string shortcut = cell(task, 1, 4, n);
  MethodOptions options = options_for(Method::kFlax);
  options.scorer = scorer({{shortcut, 0.0}});
  options.exhaustive_check.nodes = 0;
  options.full_task_alongside = true;
  options.full_task_from_step1 = true;
  options.alongside_quantum = 1;
  // Step 1 and step 2 get no time, so step 1 ends without a plan at once; step 3's set lacks
  // the shortcut (the long way) and the full task wins beside it.
  options.step1_fraction = 0.0;
  options.step2_fraction = 0.0;
  auto pair = [&](double weight) {
    options.full_task_weight = weight;
    MethodResult result = run_method(task, options);
    EXPECT_EQ(result.status, SearchStatus::kSolved);
    EXPECT_TRUE(result.plan && validate(task, *result.plan).valid);
    EXPECT_GE(result.steps.size(), 2u);
    if (result.steps.size() < 2) return std::pair<int64_t, int64_t>{-1, -1};
    const StepReport& pruned = result.steps[result.steps.size() - 2];
    const StepReport& full = result.steps.back();
    EXPECT_EQ(pruned.step, StepKind::kComplement);
    EXPECT_EQ(full.step, StepKind::kFallback);
    EXPECT_EQ(full.status, SearchStatus::kSolved);
    return std::pair{pruned.search.expansions, full.search.expansions};
  };
  const auto [equal_pruned, equal_full] = pair(1.0);
  ASSERT_GT(equal_full, 8);
  EXPECT_NEAR(equal_pruned, equal_full, 1);  // one expansion each a turn
  const auto [weighted_pruned, weighted_full] = pair(4.0);
  EXPECT_EQ(weighted_full, equal_full);  // the full task's own search is the same
  // Four expansions of the full task to each of the pipeline's.
  EXPECT_NEAR(static_cast<double>(weighted_pruned), equal_full / 4.0, 1.0);
  const auto again = pair(4.0);
  EXPECT_EQ(again.first, weighted_pruned);  // counted in expansions: the same every run
  EXPECT_EQ(again.second, weighted_full);
  // A weight below 1 (SokomindPlus's 0.25) turns it round: with turns of 4 expansions, the full
  // task gets one to the pipeline's four, whichever side finds its plan first.
  {
    options.alongside_quantum = 4;
    options.full_task_weight = 0.25;
    const MethodResult result = run_method(task, options);
    EXPECT_EQ(result.status, SearchStatus::kSolved);
    EXPECT_TRUE(result.plan && validate(task, *result.plan).valid);
    ASSERT_GE(result.steps.size(), 2u);
    const StepReport& pruned = result.steps[result.steps.size() - 2];
    const StepReport& full = result.steps.back();
    EXPECT_EQ(pruned.step, StepKind::kComplement);
    EXPECT_EQ(full.step, StepKind::kFallback);
    ASSERT_GT(full.search.expansions, 2);
    EXPECT_NEAR(static_cast<double>(pruned.search.expansions), 4.0 * full.search.expansions,
                4.0);  // within one turn
    options.alongside_quantum = 1;
  }
  // full_task_weight_step1: the same from the first turn, beside PLOI's attempt (step 1 now has
  // its time; FullTaskFromStep1RunsBesideTheWholePipeline's race, the full task winning).
  options.step1_fraction = MethodOptions{}.step1_fraction;
  options.step2_fraction = MethodOptions{}.step2_fraction;
  options.full_task_weight = 1.0;
  MethodResult equal = run_method(task, options);
  options.full_task_weight_step1 = 4.0;
  MethodResult early = run_method(task, options);
  ASSERT_EQ(equal.steps.size(), 2u);
  ASSERT_EQ(early.steps.size(), 2u);
  EXPECT_EQ(early.steps[0].step, StepKind::kPloi);
  EXPECT_EQ(early.steps[1].step, StepKind::kFallback);
  EXPECT_EQ(early.steps[1].search.expansions, equal.steps[1].search.expansions);
  EXPECT_NEAR(static_cast<double>(equal.steps[0].search.expansions),
              static_cast<double>(equal.steps[1].search.expansions), 1.0);
  EXPECT_NEAR(static_cast<double>(early.steps[0].search.expansions),
              equal.steps[1].search.expansions / 4.0, 1.0);
}

TEST(Methods, FullTaskAlongsideRunsAloneOnceThePrunedSetIsProvedUnsolvable) {
  // FallbackPlansOnFullTaskWhenFinalTaskFails's task: step 3's set lacks the light box and is
  // proved unsolvable at once; the full task then solves it, as the fallback after it would.
  LiftedTask task = maze(kLightCorridor);
  const int n = 8;
  std::string light_cell = cell(task, 1, 2, n);
  std::string light_box = "o" + std::to_string(1 * n + 2 + 1);
  for (Method m : {Method::kPloiComp, Method::kFlax}) {
    MethodOptions options = options_for(m);
    options.scorer = scorer({{light_box, 0.0}, {light_cell, 0.0}});
    options.step1_fraction = 0.0;
    options.step2_fraction = 0.0;
    options.full_task_alongside = true;
    options.full_probe_fraction = 0.5;  // replaced by the full task alongside
    MethodResult result = run_method(task, options);
    ASSERT_EQ(result.status, SearchStatus::kSolved) << to_string(m);
    EXPECT_TRUE(validate(task, *result.plan).valid);
    ASSERT_GE(result.steps.size(), 2u);
    const StepReport& pruned = result.steps[result.steps.size() - 2];
    EXPECT_EQ(pruned.step, StepKind::kComplement) << to_string(m);
    EXPECT_EQ(pruned.status, SearchStatus::kUnsolvable) << to_string(m);
    EXPECT_EQ(result.steps.back().step, StepKind::kFallback);
    EXPECT_EQ(result.steps.back().objects, task.num_objects());
    int fallbacks = 0;
    for (const StepReport& step : result.steps) fallbacks += step.step == StepKind::kFallback;
    EXPECT_EQ(fallbacks, 1) << to_string(m);
  }
}

TEST(Methods, TurnsInWorkGiveBothSidesAboutEqualWorkRatherThanEqualExpansions) {
  const MethodOptions defaults;
  EXPECT_EQ(defaults.alongside_turns, MethodOptions::TurnMeasure::kExpansions);
  // FullTaskAlongsideTakesTurnsWithTheLastPrunedStep's race: the complement (the long way) beside
  // the full task (the shortcut), now with turns counted in search work.
  LiftedTask task = maze(kShortcut);
  const std::string shortcut = cell(task, 1, 4, 9);
  MethodOptions options = options_for(Method::kPloiComp);
  options.scorer = scorer({{shortcut, 0.0}});
  options.step2_fraction = 0.0;
  options.exhaustive_check.nodes = 0;
  options.full_task_alongside = true;
  options.alongside_turns = MethodOptions::TurnMeasure::kWork;
  // The complement alone: the work a search counts (SearchStats::work) grows with its expansions.
  MethodOptions alone = options;
  alone.full_task_alongside = false;
  const MethodResult after = run_method(task, alone);
  ASSERT_EQ(after.steps.size(), 1u);
  const SearchStats& lone = after.steps[0].search;
  ASSERT_GT(lone.expansions, 8);
  EXPECT_GT(lone.work, 32 * lone.expansions);  // at least each expansion's own share
  // Turns of a twentieth of that: many of them before the full task's plan.
  const int64_t quantum = std::max<int64_t>(lone.work / 20, 1);
  options.alongside_work_quantum = quantum;
  const MethodResult turns = run_method(task, options);
  ASSERT_EQ(turns.status, SearchStatus::kSolved);
  ASSERT_TRUE(validate(task, *turns.plan).valid);
  ASSERT_EQ(turns.steps.size(), 2u);
  const SearchStats& pruned = turns.steps[0].search;
  const SearchStats& full = turns.steps[1].search;
  EXPECT_EQ(turns.steps[0].step, StepKind::kComplement);
  EXPECT_EQ(turns.steps[1].step, StepKind::kFallback);
  EXPECT_EQ(turns.steps[1].status, SearchStatus::kSolved);
  ASSERT_GT(full.work, 3 * quantum);
  // Each turn ends at the first expansion past the quantum: the sides' work differs by less than
  // one turn and one expansion of either.
  const int64_t slack =
      quantum + 2 * std::max(lone.work / lone.expansions, full.work / full.expansions);
  EXPECT_LE(std::abs(pruned.work - full.work), slack)
      << "pruned " << pruned.work << " full " << full.work << " quantum " << quantum;
  // Deterministic: counted work, not time.
  const MethodResult again = run_method(task, options);
  ASSERT_EQ(again.steps.size(), 2u);
  EXPECT_EQ(again.steps[0].search.expansions, pruned.expansions);
  EXPECT_EQ(again.steps[0].search.work, pruned.work);
  EXPECT_EQ(again.steps[1].search.work, full.work);
  // A weight of 0.25 from step 1 (SokomindPlus's default after step 1, here beside PLOI's attempt
  // from the first turn): about four units of the pipeline's to each of the full task's. Turns
  // of eight expansions' work for the pipeline, two for the full task.
  const int64_t per_expansion = lone.work / lone.expansions + 1;
  MethodOptions from_step1 = options_for(Method::kFlax);
  from_step1.scorer = options.scorer;
  from_step1.exhaustive_check.nodes = 0;
  from_step1.full_task_alongside = true;
  from_step1.full_task_from_step1 = true;
  from_step1.alongside_turns = MethodOptions::TurnMeasure::kWork;
  from_step1.alongside_work_quantum = 8 * per_expansion;
  from_step1.full_task_weight_step1 = 0.25;
  const MethodResult weighted = run_method(task, from_step1);
  ASSERT_EQ(weighted.status, SearchStatus::kSolved);
  ASSERT_EQ(weighted.steps.size(), 2u);
  EXPECT_EQ(weighted.steps[0].step, StepKind::kPloi);
  EXPECT_EQ(weighted.steps[1].step, StepKind::kFallback);
  const SearchStats& side = weighted.steps[1].search;
  ASSERT_GT(side.work, 3 * from_step1.alongside_work_quantum / 4);  // three turns or more
  EXPECT_NEAR(static_cast<double>(weighted.steps[0].search.work), 4.0 * side.work,
              static_cast<double>(from_step1.alongside_work_quantum + 8 * per_expansion))
      << "pipeline " << weighted.steps[0].search.work << " full " << side.work;
}

TEST(Methods, FullTaskAlongsideIsOffInAPortfolioWithAPureMember) {
  MethodOptions chosen = options_for(Method::kFlax);
  chosen.full_task_alongside = true;
  std::vector<PortfolioMember> alone = portfolio_members(chosen, 1);
  ASSERT_EQ(alone.size(), 1u);
  EXPECT_TRUE(alone[0].options.full_task_alongside);
  for (const PortfolioMember& member : portfolio_members(chosen, 2)) {
    EXPECT_FALSE(member.options.full_task_alongside) << member.name;
  }
  chosen.full_task_alongside = false;
  chosen.full_task_alongside_above = 10;  // the size rule likewise
  chosen.full_task_alongside_up_to = 1000;
  EXPECT_EQ(portfolio_members(chosen, 1)[0].options.full_task_alongside_above, 10);
  for (const PortfolioMember& member : portfolio_members(chosen, 2)) {
    EXPECT_EQ(member.options.full_task_alongside_above, 0) << member.name;
  }
}

TEST(Methods, UnsolvableFullTaskIsReportedAsSuch) {
  LiftedTask task = maze(
      "#######\n"
      "#>.#.G#\n"
      "#######\n"
      "#######\n"
      "#######\n"
      "#######\n"
      "#######\n");
  for (Method m : {Method::kPure, Method::kPloi, Method::kFlax}) {
    MethodOptions options = options_for(m);
    options.scorer = scorer({});
    MethodResult result = run_method(task, options);
    EXPECT_EQ(result.status, SearchStatus::kUnsolvable) << to_string(m);
    EXPECT_FALSE(result.plan.has_value());
  }
}

// A hard 10x10 reference task (tests/data).
LiftedTask expert_task_0() {
  const std::string reference = FLAX_TEST_DATA_DIR "/reference/";
  return load_task(reference + "domains/mazenamo.pddl",
                   reference + "mazenamo/10x10_expert/mazenamo_problem_0.pddl");
}

TEST(Methods, BudgetIsHonoured) {
  // A hard 10x10 task with a budget far too small to solve it: every method stops on time.
  LiftedTask task = expert_task_0();
  for (Method m : {Method::kPure, Method::kFlax}) {
    MethodOptions options = options_for(m);
    options.scorer = scorer({});
    options.time_limit = 0.3;
    auto start = std::chrono::steady_clock::now();
    MethodResult result = run_method(task, options);
    double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (result.status != SearchStatus::kSolved) {
      EXPECT_EQ(result.status, SearchStatus::kTimeLimit);
    }
    // Generous against a loaded machine and sanitizer builds; the contract is a few ms.
    EXPECT_LT(took, 0.3 + 1.0) << to_string(m);
  }
}

// A call whose stop has come (a portfolio's winner was found) sets up no further step: before,
// a stopped flax member went on to build the relaxed task, apply the complementary rules and
// start two more groundings that could only time out, and the winner waited for that.
TEST(Methods, AStoppedCallStartsNoFurtherStep) {
  LiftedTask task = expert_task_0();
  for (Method m : all_methods()) {
    MethodOptions options = options_for(m);
    options.scorer = scorer({});
    options.time_limit = 60;
    std::stop_source stop;
    stop.request_stop();
    options.stop = stop.get_token();
    const MethodResult result = run_method(task, options);
    EXPECT_EQ(result.status, SearchStatus::kTimeLimit) << to_string(m);
    EXPECT_FALSE(result.plan.has_value()) << to_string(m);
    // pure's one attempt on the full task still records its (stopped) step; the pruning methods
    // stop before their first.
    EXPECT_EQ(result.steps.size(), m == Method::kPure ? 1u : 0u) << to_string(m);
  }
}

// The probe (flax only): on a small task whose full search is short it is the only step; with a
// node limit below what the full task needs it records its attempt and the pipeline follows; it
// never runs for the paper's baselines, nor above its object bound.
TEST(Methods, TheProbeSolvesAnEasyFullTaskBeforeAnyScoring) {
  LiftedTask task = maze(kLightCorridor);
  MethodOptions options = options_for(Method::kFlax);
  int scored = 0;
  options.scorer = [&scored](const LiftedTask& t) {
    ++scored;
    return std::vector<double>(t.num_objects(), 1.0);
  };
  options.probe_nodes = 3000;
  const MethodResult probed = run_method(task, options);
  ASSERT_EQ(probed.status, SearchStatus::kSolved);
  ASSERT_EQ(probed.steps.size(), 1u);
  EXPECT_EQ(probed.steps[0].step, StepKind::kFull);
  EXPECT_EQ(probed.steps[0].objects, task.num_objects());
  EXPECT_EQ(scored, 0) << "the GNN is not run when the probe solves the task";
  EXPECT_TRUE(validate(task, *probed.plan).valid);

  options.probe_nodes = 1;  // too few: the probe gives up, PLOI follows
  const MethodResult after = run_method(task, options);
  ASSERT_EQ(after.status, SearchStatus::kSolved);
  ASSERT_GE(after.steps.size(), 2u);
  EXPECT_EQ(after.steps[0].step, StepKind::kFull);
  EXPECT_EQ(after.steps[0].status, SearchStatus::kNodeLimit);
  EXPECT_EQ(after.steps[1].step, StepKind::kPloi);
  EXPECT_EQ(scored, 1);

  options.probe_max_objects = task.num_objects() - 1;  // above the bound: no probe
  const MethodResult large = run_method(task, options);
  ASSERT_FALSE(large.steps.empty());
  EXPECT_EQ(large.steps[0].step, StepKind::kPloi);

  for (Method m : {Method::kPloi, Method::kPloiComp, Method::kPloiRelax}) {
    MethodOptions baseline = options_for(m);
    baseline.scorer = scorer({});
    baseline.probe_nodes = 3000;
    const MethodResult result = run_method(task, baseline);
    ASSERT_FALSE(result.steps.empty()) << to_string(m);
    EXPECT_EQ(result.steps[0].step, StepKind::kPloi) << to_string(m);
  }
}

TEST(Methods, PaperFaithfulStepBoundaries) {
  // No fallback, budget 1.2 s on a task PLOI cannot solve in its slice: the relax step starts
  // once step 1's slice (B/6) is over, and the last step once B/2 is over or the rough plan exists.
  LiftedTask task = expert_task_0();
  MethodOptions options = options_for(Method::kFlax);
  options.fallback = false;
  options.time_limit = 1.2;
  // Only goal objects and the robot pass step 1: its tasks are tiny and keep failing.
  options.scorer = [](const LiftedTask& t) {
    std::vector<double> s(t.num_objects(), 0.0);
    s[*t.find_object("r")] = 0.99;
    return s;
  };
  MethodResult result = run_method(task, options);
  for (const StepReport& step : result.steps) {
    if (step.step == StepKind::kPloi) {
      EXPECT_LT(step.started_at, 1.2 / 6 + 0.02);
    }
    if (step.step == StepKind::kRelax) {
      EXPECT_LT(step.started_at + step.seconds, 1.2 / 2 + 0.1);
    }
  }
  EXPECT_LT(result.seconds, 1.2 + 1.0);
}

// When the relax step of `options`' method starts on `task` (seconds since the call began): the
// call is stopped there, and every step before it must be one of PLOI's attempts.
double relax_step_start(const LiftedTask& task, MethodOptions options) {
  std::stop_source stop;
  options.stop = stop.get_token();
  options.on_step = [&stop](const StepReport& step) {
    if (step.step == StepKind::kRelax) stop.request_stop();
  };
  const MethodResult result = run_method(task, options);
  for (const StepReport& step : result.steps) {
    if (step.step == StepKind::kRelax) return step.started_at;
    EXPECT_EQ(step.step, StepKind::kPloi);
  }
  ADD_FAILURE() << "no relax step";
  return -1.0;
}

// Issue 19: flax's step 1 ends at cut_step1_fraction x B (1/12) on a task of more than
// large_task_objects objects instead of B/6. 10x10 expert task 0 with the shipped model: PLOI's
// last attempt is undecided for as long as it is given, so step 1 runs to its end. With the
// default bound (1,000 objects) this 164-object task keeps B/6 (the relax step starts at 2 s of
// 12); with the bound at 100 it is "large" and the relax step starts at 1 s. The paper's
// ploi+relax keeps B/6.
TEST(Methods, LargeTaskGetsAShorterStep1) {
  const MethodOptions defaults;
  EXPECT_DOUBLE_EQ(defaults.cut_step1_fraction, 1.0 / 12.0);
  EXPECT_DOUBLE_EQ(defaults.last_step_round_share, 0.15);  // the last steps' cut rounds
  EXPECT_EQ(defaults.large_task_objects, 1000);
  LiftedTask task = expert_task_0();
  ASSERT_LT(task.num_objects(), 1000);
  ASSERT_GT(task.num_objects(), 100);
  const ImportanceModel model = ImportanceModel::load(
      std::string(FLAX_SOURCE_DIR) + "/data/models/mazenamo.json", "mazenamo");
  auto relax_start = [&](Method method, int large_task_objects) {
    MethodOptions options = options_for(method);
    options.model = &model;
    options.time_limit = 12.0;
    options.probe_nodes = 0;
    options.large_task_objects = large_task_objects;
    return relax_step_start(task, options);
  };
  // Deadline polls are every few hundred expansions: 0.8 s of slack for a loaded machine.
  const double normal = relax_start(Method::kFlax, 1000);
  EXPECT_GE(normal, 12.0 / 6);
  EXPECT_LT(normal, 12.0 / 6 + 0.8);
  const double shorter = relax_start(Method::kFlax, 100);
  EXPECT_GE(shorter, 12.0 / 12);
  EXPECT_LT(shorter, 12.0 / 12 + 0.8);
  const double paper = relax_start(Method::kPloiRelax, 100);
  EXPECT_GE(paper, 12.0 / 6);
}

// With the full task beside the pipeline from step 1, step 1's slice can be counted on the
// pipeline's share of the core (MethodOptions::step1_on_pipeline_share): it ends at
// step1_fraction x (1 + full_task_weight_step1) of B. 10x10 expert task 0 with the shipped model,
// as above (PLOI's last attempt is undecided for as long as it is given); the pipeline's turns are
// made longer than the call, so the full side never takes the core and only the boundary moves.
TEST(Methods, Step1OnThePipelinesShareEndsWhenThePipelineHasHadItsSlice) {
  const MethodOptions defaults;
  EXPECT_FALSE(defaults.step1_on_pipeline_share);
  LiftedTask task = expert_task_0();
  const ImportanceModel model = ImportanceModel::load(
      std::string(FLAX_SOURCE_DIR) + "/data/models/mazenamo.json", "mazenamo");
  auto relax_start = [&](Method method, bool share, double weight_step1) {
    MethodOptions options = options_for(method);
    options.model = &model;
    options.time_limit = 6.0;
    options.probe_nodes = 0;
    options.full_task_alongside = true;
    options.full_task_from_step1 = true;
    options.alongside_quantum = int64_t{1} << 50;  // the pipeline keeps the core
    options.full_task_weight_step1 = weight_step1;
    options.step1_on_pipeline_share = share;
    return relax_step_start(task, options);
  };
  // Deadline polls are every few hundred expansions: 0.8 s of slack for a loaded machine.
  const double wall = relax_start(Method::kFlax, false, 1.0);
  EXPECT_GE(wall, 6.0 / 6);
  EXPECT_LT(wall, 6.0 / 6 + 0.8);
  const double equal = relax_start(Method::kFlax, true, 1.0);  // half the core: B/3
  EXPECT_GE(equal, 6.0 / 3);
  EXPECT_LT(equal, 6.0 / 3 + 0.8);
  const double weighted = relax_start(Method::kPloiRelax, true, 0.5);  // two thirds: B/4
  EXPECT_GE(weighted, 6.0 / 4);
  EXPECT_LT(weighted, 6.0 / 4 + 0.8);
  // Never past step 2's boundary (B/2): a weight of 4 would put it at 5B/6.
  const double capped = relax_start(Method::kFlax, true, 4.0);
  EXPECT_GE(capped, 6.0 / 2);
  EXPECT_LT(capped, 6.0 / 2 + 0.8);
}

TEST(Methods, PrunedLastStepLeavesTheFullTaskAReserve) {
  // 10x10 expert task 0 with the shipped model: step 1's last PLOI attempt and step 3's pruned
  // set (about 60 objects) are undecided for as long as they are given (docs/methods.md, "The
  // fallback's reserve"), while the full task is easy. Step 3 must end by final_fraction x B
  // and the fallback must plan with the rest. The reserve is set to half the budget (4 s, the
  // default leaves 2 s here) so that a heavily loaded test machine still has time for the
  // fallback (pure bfws needs about 0.15 s idle).
  const MethodOptions defaults;
  EXPECT_DOUBLE_EQ(defaults.final_fraction, 0.75);
  LiftedTask task = expert_task_0();
  const ImportanceModel model = ImportanceModel::load(
      std::string(FLAX_SOURCE_DIR) + "/data/models/mazenamo.json", "mazenamo");
  MethodOptions options = options_for(Method::kFlax);
  options.model = &model;
  options.time_limit = 8.0;
  options.final_fraction = 0.5;
  MethodResult result = run_method(task, options);
  ASSERT_EQ(result.status, SearchStatus::kSolved);
  ASSERT_TRUE(result.plan.has_value());
  EXPECT_TRUE(validate(task, *result.plan).valid);
  for (size_t i = 0; i < result.steps.size(); ++i) {
    const StepReport& step = result.steps[i];
    if (step.step != StepKind::kComplement) continue;
    EXPECT_LT(step.objects, task.num_objects());
    // Deadline polls are every few hundred expansions; 1 s of slack for a loaded machine (without
    // the reserve step 3 would run to 8 s).
    EXPECT_LT(step.started_at + step.seconds, 0.5 * 8.0 + 1.0);
    if (step.status == SearchStatus::kTimeLimit) {
      ASSERT_EQ(i + 2, result.steps.size()) << "the fallback follows a step 3 out of time";
      EXPECT_EQ(result.steps.back().step, StepKind::kFallback);
      EXPECT_EQ(result.steps.back().objects, task.num_objects());
    }
  }
}

TEST(Methods, Deterministic) {
  LiftedTask task = maze(kHeavyPocket);
  MethodOptions options = options_for(Method::kFlax);
  options.scorer = scorer({});
  MethodResult a = run_method(task, options);
  MethodResult b = run_method(task, options);
  ASSERT_TRUE(a.plan && b.plan);
  EXPECT_EQ(*a.plan, *b.plan);
}

TEST(Methods, UnknownMethodNameIsAUsageError) {
  EXPECT_THROW(parse_method("magic"), FlaxError);
  EXPECT_EQ(parse_method("ploi+comp"), Method::kPloiComp);
}

// solve(), the primitive every method's attempt is.
TEST(Solve, FullTaskPlanIsValidatedOnceWithItsCost) {
  const LiftedTask task = maze(kLightCorridor);
  SearchOptions options;
  options.deadline = Deadline::in_seconds(20);
  const SolveResult result = solve(task, options);
  ASSERT_EQ(result.status, SearchStatus::kSolved);
  EXPECT_TRUE(result.grounded);
  ASSERT_TRUE(result.plan_on_full.has_value()) << result.invalid_reason;
  ASSERT_TRUE(result.plan.has_value());
  EXPECT_EQ(write_plan(*result.plan, task), write_plan(*result.plan_on_full, task));
  const ValidationResult check = validate(task, *result.plan_on_full);
  EXPECT_TRUE(check.valid);
  EXPECT_EQ(result.cost, check.cost);
  EXPECT_EQ(result.search_cost, check.cost);
  EXPECT_GT(result.search.expansions, 0);
  EXPECT_LE(result.validate_seconds, result.seconds);
}

TEST(Solve, RoughPlanThatFailsOnTheFullTaskIsKeptButNotValid) {
  // Without its light box the corridor is free: the relaxed plan walks through the box's cell.
  const LiftedTask task = maze(kLightCorridor);
  const LiftedTask relaxed = relax_rules().apply(task);
  SearchOptions options;
  options.deadline = Deadline::in_seconds(20);
  const SolveResult result = solve(relaxed, task, options);
  ASSERT_EQ(result.status, SearchStatus::kSolved);
  ASSERT_TRUE(result.plan.has_value());
  EXPECT_FALSE(result.plan_on_full.has_value());
  EXPECT_FALSE(result.invalid_reason.empty());
  EXPECT_EQ(result.cost, 0);
}

TEST(Solve, UnsolvableAndOutOfTimeSayWhy) {
  const LiftedTask task = maze(kLightCorridor);
  // The robot and the goal cell alone: nothing connects them.
  std::vector<ObjectId> few;
  for (const char* name : {"r", "p9", "p14"}) {
    if (auto id = task.find_object(name)) few.push_back(*id);
  }
  ASSERT_EQ(few.size(), 3u);
  const LiftedTask cut = task.restrict(few);
  SearchOptions options;
  options.deadline = Deadline::in_seconds(20);
  const SolveResult unsolvable = solve(cut, task, options);
  EXPECT_EQ(unsolvable.status, SearchStatus::kUnsolvable);
  EXPECT_FALSE(unsolvable.plan.has_value());
  if (!unsolvable.grounded) {
    EXPECT_EQ(unsolvable.grounding_status, GroundingStatus::kUnsolvable);
    EXPECT_EQ(unsolvable.detail.rfind("grounding proved the task unsolvable: ", 0), 0u)
        << unsolvable.detail;
  }
  options.deadline = Deadline::in_seconds(0);
  const SolveResult late = solve(task, options);
  EXPECT_EQ(late.status, SearchStatus::kTimeLimit);
  EXPECT_FALSE(late.plan_on_full.has_value());
}

// MethodOptions::goal_dead_ends on the one-way task (tests/oneway_task.hpp: unsolvable, so every
// attempt searches its whole space). The spare cell scores low: PLOI's first set prunes it, and
// that subtask is searched without the dead end's states (kPrunedSets, the default) or with them
// (kOff); the second set is the whole task, searched the same way under both, and under kAll
// without them.
TEST(Methods, GoalDeadEndsAreDroppedOnPrunedSetsByDefault) {
  LiftedTask task = parse_problem(test_tasks::kOneWayProblem, "<oneway_p>",
                                  parse_domain(test_tasks::kOneWayDomain, "<oneway>"));
  auto run = [&](MethodOptions::GoalDeadEnds mode) {
    MethodOptions options;
    options.method = Method::kPloi;
    options.scorer = scorer({{"spare", 0.1}});
    options.goal_dead_ends = mode;
    options.exhaustive_check.nodes = 0;  // bfws decides each attempt, not the blind check
    MethodResult result = run_method(task, options);
    EXPECT_EQ(result.status, SearchStatus::kUnsolvable);
    EXPECT_EQ(result.steps.size(), 2u);
    return result;
  };
  EXPECT_EQ(MethodOptions{}.goal_dead_ends, MethodOptions::GoalDeadEnds::kPrunedSets);
  const MethodResult pruned = run(MethodOptions::GoalDeadEnds::kPrunedSets);
  const MethodResult off = run(MethodOptions::GoalDeadEnds::kOff);
  const MethodResult all = run(MethodOptions::GoalDeadEnds::kAll);
  ASSERT_EQ(pruned.steps.size(), 2u);
  ASSERT_EQ(off.steps.size(), 2u);
  ASSERT_EQ(all.steps.size(), 2u);
  EXPECT_LT(pruned.steps[0].objects, task.num_objects());
  EXPECT_EQ(pruned.steps[1].objects, task.num_objects());
  EXPECT_LT(pruned.steps[0].search.expansions, off.steps[0].search.expansions);
  EXPECT_EQ(pruned.steps[1].search.expansions, off.steps[1].search.expansions);
  EXPECT_LT(all.steps[1].search.expansions, off.steps[1].search.expansions);
}

}  // namespace
}  // namespace flax
