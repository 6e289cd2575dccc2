// solve() with a grounding policy (flax/solve.hpp): partial rounds give plans valid on the full
// task, agree with full grounding on which tasks are solvable, auto grounds small tasks whole, and
// a bad --grounding value is a usage error.
#include <gtest/gtest.h>

#include <string>

#include "flax/errors.hpp"
#include "flax/mazenamo.hpp"
#include "flax/methods.hpp"
#include "flax/pddl.hpp"
#include "flax/solve.hpp"

namespace flax {
namespace {

LiftedTask example(const std::string& name) {
  const std::string dir = std::string(FLAX_SOURCE_DIR) + "/data/";
  return load_task(dir + "domains/mazenamo.pddl", dir + "examples/" + name);
}

SearchOptions within(double seconds) {
  SearchOptions options;
  options.deadline = Deadline::in_seconds(seconds);
  return options;
}

GroundingPolicy policy(GroundingMode mode) {
  GroundingPolicy p;
  p.mode = mode;
  return p;
}

TEST(PartialSolve, PlansAreValidOnTheFullTask) {
  const std::string reference = FLAX_TEST_DATA_DIR "/reference/";
  for (const std::string& name : {std::string("10x10 example"), std::string("10x10 easy 0")}) {
    const LiftedTask task =
        name == "10x10 example"
            ? example("mazenamo_10x10.pddl")
            : load_task(reference + "domains/mazenamo.pddl",
                        reference + "mazenamo/10x10_easy/mazenamo_problem_0.pddl");
    const SolveResult r = solve(task, task, within(60), policy(GroundingMode::kPartial));
    ASSERT_EQ(r.status, SearchStatus::kSolved) << name;
    ASSERT_TRUE(r.plan_on_full.has_value()) << r.invalid_reason;
    const ValidationResult check = validate(task, *r.plan_on_full);
    EXPECT_TRUE(check.valid) << check.message;
    EXPECT_EQ(check.cost, r.cost);
    EXPECT_GE(r.grounding.rounds, 1);
    EXPECT_GT(r.grounding.goal_cost, 0);
  }
}

// Small generated mazes, solvable and not: partial rounds and full grounding give the same answer
// (a cut task's unsolvability never leaks out; the last round is the full task).
TEST(PartialSolve, AgreesWithFullGroundingOnSolvability) {
  mazenamo::GeneratorOptions generator;
  generator.size = 6;
  int solvable = 0;
  int unsolvable = 0;
  for (uint64_t i = 0; i < 24; ++i) {
    const LiftedTask task = mazenamo::task_from_map(mazenamo::generate(generator, 1900 + i));
    const SolveResult full = solve(task, task, within(20), policy(GroundingMode::kFull));
    const SolveResult partial = solve(task, task, within(20), policy(GroundingMode::kPartial));
    ASSERT_TRUE(full.status == SearchStatus::kSolved || full.status == SearchStatus::kUnsolvable)
        << "maze " << i << ": " << to_string(full.status);
    EXPECT_EQ(partial.status, full.status) << "maze " << i;
    if (full.status == SearchStatus::kSolved) {
      ++solvable;
      EXPECT_TRUE(partial.plan_on_full.has_value()) << "maze " << i;
    } else {
      ++unsolvable;
      EXPECT_FALSE(partial.grounding.partial) << "maze " << i << ": proved on a cut task";
    }
  }
  EXPECT_GT(solvable, 0);
  EXPECT_GT(unsolvable, 0);
}

TEST(PartialSolve, AutoGroundsSmallTasksWholeAndLargeOnesInRounds) {
  const LiftedTask task = example("mazenamo_10x10.pddl");
  const SolveResult full = solve(task, task, within(60), policy(GroundingMode::kFull));
  const SolveResult automatic = solve(task, task, within(60), policy(GroundingMode::kAuto));
  ASSERT_EQ(automatic.status, SearchStatus::kSolved);
  EXPECT_FALSE(automatic.grounding.partial);
  EXPECT_EQ(automatic.grounding.rounds, 1);
  EXPECT_EQ(automatic.grounding.operators, full.grounding.operators);
  EXPECT_EQ(automatic.cost, full.cost);
  EXPECT_EQ(automatic.search.expansions, full.search.expansions);

  GroundingPolicy small = policy(GroundingMode::kAuto);
  small.auto_full_below = 100;  // this task's exploration finds far more
  const SolveResult cut = solve(task, task, within(60), small);
  ASSERT_EQ(cut.status, SearchStatus::kSolved);
  EXPECT_TRUE(cut.plan_on_full.has_value());
  EXPECT_LT(cut.grounding.operators, full.grounding.operators);

  // A caller that knows the task is too big (a restriction of it was cut) skips the capped
  // whole-task attempt: the same small task is then cut at once, as `partial` cuts it.
  GroundingPolicy known = policy(GroundingMode::kAuto);
  known.known_too_big = true;
  const SolveResult skipped = solve(task, task, within(60), known);
  const SolveResult partial = solve(task, task, within(60), policy(GroundingMode::kPartial));
  ASSERT_EQ(skipped.status, SearchStatus::kSolved);
  EXPECT_TRUE(skipped.plan_on_full.has_value());
  EXPECT_EQ(skipped.grounding.partial, partial.grounding.partial);
  EXPECT_EQ(skipped.grounding.rounds, partial.grounding.rounds);
  EXPECT_EQ(skipped.grounding.operators, partial.grounding.operators);
  EXPECT_TRUE(skipped.grounding.partial);
}

// Issue 19: a deadline that passes once grounding is done ends the attempt there. On a 50x50
// maze the search's set-up on 2.6M operators ran 20 s past flax.plan's budget; now neither the
// exhaustive check nor the engine starts (nothing is expanded), and the outcome is the time limit.
TEST(PartialSolve, DeadlinePassedAfterGroundingEndsTheAttempt) {
  const LiftedTask task = example("mazenamo_10x10.pddl");
  GroundingResult grounded = ground(task);
  ASSERT_EQ(grounded.status, GroundingStatus::kOk);
  const int64_t operators = grounded.task.num_operators();
  ASSERT_GT(operators, 1000);
  SearchOptions expired;
  expired.deadline = Deadline::in_seconds(0);
  const SolveResult result = solve(std::move(grounded), task, task, expired,
                                   ExhaustiveCheck{.nodes = 50000, .share = 0.1});
  EXPECT_TRUE(result.grounded);
  EXPECT_EQ(result.grounding.operators, operators);
  EXPECT_EQ(result.status, SearchStatus::kTimeLimit);
  EXPECT_EQ(result.search.expansions, 0);
  EXPECT_EQ(result.search.evaluations, 0);
  EXPECT_FALSE(result.plan.has_value());
  // The same task with time to spare is solved: the deadline, not the task, ended the attempt.
  const SolveResult solved = solve(task, task, within(60), policy(GroundingMode::kFull));
  EXPECT_EQ(solved.status, SearchStatus::kSolved);
}

// The memory cap in solve(): a capped round is the last one; below what the goal needs the
// attempt ends at once with the memory limit (not "unsolvable": nothing was proved); a memory
// limit of the search lowers the cap; with room for a plan the capped round solves the task.
TEST(PartialSolve, MemoryCapEndsTheRoundsGracefully) {
  const LiftedTask task = example("mazenamo_10x10.pddl");
  GroundingPolicy tiny = policy(GroundingMode::kPartial);
  tiny.max_instances = 10;
  const SolveResult stopped = solve(task, task, within(60), tiny);
  EXPECT_EQ(stopped.status, SearchStatus::kMemoryLimit);
  EXPECT_EQ(stopped.grounding.rounds, 1);
  EXPECT_TRUE(stopped.grounding.capped);
  EXPECT_NE(stopped.detail.find("memory cap of 10 action instances"), std::string::npos)
      << stopped.detail;

  // 1 MiB of memory limit fits 1 MiB / kBytesPerInstance instances: far too few here.
  SearchOptions limited = within(60);
  limited.memory_limit_mb = 1;
  GroundingPolicy uncapped = policy(GroundingMode::kPartial);
  uncapped.max_instances = 0;
  uncapped.first_factor = 1e6;  // the bound keeps everything: only the cap can cut
  const SolveResult by_limit = solve(task, task, limited, uncapped);
  EXPECT_EQ(by_limit.status, SearchStatus::kMemoryLimit);
  EXPECT_TRUE(by_limit.grounding.capped);
  EXPECT_LE(by_limit.grounding.instances_seen,
            1024 * 1024 / GroundingPolicy::kBytesPerInstance + 200);

  // Room for the cheapest few thousand instances: enough for a plan, valid on the full task.
  const GroundingResult whole = ground(task);
  GroundingPolicy roomy = policy(GroundingMode::kPartial);
  roomy.first_factor = 1e6;  // the bound keeps everything: only the cap cuts
  roomy.max_instances = whole.task.num_operators() * 9 / 10;
  const SolveResult solved = solve(task, task, within(60), roomy);
  ASSERT_EQ(solved.status, SearchStatus::kSolved) << solved.detail;
  EXPECT_TRUE(solved.plan_on_full.has_value()) << solved.invalid_reason;
  EXPECT_TRUE(solved.grounding.capped);
  EXPECT_LT(solved.grounding.operators, whole.task.num_operators());
}

// cut_engine searches the cut rounds only: a task grounded whole never uses it.
TEST(PartialSolve, CutEngineSearchesOnlyCutRounds) {
  const LiftedTask task = example("mazenamo_10x10.pddl");
  GroundingPolicy whole = policy(GroundingMode::kAuto);
  whole.cut_engine = "no-such-engine";
  const SolveResult kept = solve(task, task, within(60), whole);
  EXPECT_EQ(kept.status, SearchStatus::kSolved);
  EXPECT_FALSE(kept.grounding.partial);

  GroundingPolicy cut = policy(GroundingMode::kPartial);
  cut.cut_engine = "no-such-engine";
  EXPECT_THROW(solve(task, task, within(60), cut), FlaxError);
  cut.cut_engine = "lama-first";
  const SolveResult lama = solve(task, task, within(60), cut);
  GroundingPolicy plain = policy(GroundingMode::kPartial);
  plain.cut_engine = "";
  const SolveResult bfws = solve(task, task, within(60), plain);
  ASSERT_EQ(lama.status, SearchStatus::kSolved);
  ASSERT_EQ(bfws.status, SearchStatus::kSolved);
  EXPECT_TRUE(lama.grounding.partial);
  EXPECT_TRUE(lama.plan_on_full.has_value());
  // Different engines on the same cut task: their searches differ.
  EXPECT_NE(lama.search.expansions, bfws.search.expansions);
}

TEST(PartialSolve, MethodsUseThePolicy) {
  const LiftedTask task = example("mazenamo_10x10.pddl");
  MethodOptions options;
  options.method = Method::kPure;
  options.time_limit = 60;
  options.grounding.mode = GroundingMode::kPartial;
  const MethodResult result = run_method(task, options);
  ASSERT_EQ(result.status, SearchStatus::kSolved);
  ASSERT_EQ(result.steps.size(), 1u);
  EXPECT_GE(result.steps[0].grounding.rounds, 1);
  EXPECT_GT(result.steps[0].grounding.goal_cost, 0);
}

TEST(PartialSolve, GroundingNamesParseAndBadOnesAreUsageErrors) {
  EXPECT_EQ(parse_grounding_mode("auto"), GroundingMode::kAuto);
  EXPECT_EQ(parse_grounding_mode("full"), GroundingMode::kFull);
  EXPECT_EQ(parse_grounding_mode("partial"), GroundingMode::kPartial);
  for (const char* bad : {"lifted", "Full", "", "partial "}) {
    try {
      parse_grounding_mode(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const FlaxError& error) {
      EXPECT_EQ(error.code(), ExitCode::kUsage);
      EXPECT_NE(std::string(error.what()).find("expected auto, full or partial"),
                std::string::npos)
          << error.what();
    }
  }
}

}  // namespace
}  // namespace flax
