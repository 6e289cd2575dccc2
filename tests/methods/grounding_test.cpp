// solve() with a grounding policy (flax/solve.hpp): partial rounds give plans valid on the full
// task, agree with full grounding on which tasks are solvable, auto grounds small tasks whole, and
// a bad --grounding value is a usage error.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "flax/errors.hpp"
#include "flax/mazenamo.hpp"
#include "flax/methods.hpp"
#include "flax/pddl.hpp"
#include "flax/rules.hpp"
#include "flax/solve.hpp"
#include "mazenamo_maps.hpp"

namespace flax {
namespace {

LiftedTask example(const std::string& name) {
  const std::string dir = std::string(FLAX_SOURCE_DIR) + "/data/";
  return load_task(dir + "domains/mazenamo.pddl", dir + "examples/" + name);
}

LiftedTask maze(const std::string& text) {
  return mazenamo::task_from_map(mazenamo::parse_map_text(text, "<test>"));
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

// A capped round whose instances reach no goal asks whether the goal is reachable at all: the
// complete exploration of the atoms alone proves a walled-in goal unsolvable, where the cap
// alone could only stop with the memory limit (issue 19: a 30x30 maze whose goal cell is walled
// in). The solvable example under the same cap still stops with the memory limit (below).
TEST(PartialSolve, ACappedRoundProvesAnUnreachableGoalUnsolvable) {
  // The bundled 10x10 example with its goal cell (row 3, column 1) walled in.
  const LiftedTask walled =
      mazenamo::task_from_map(mazenamo::parse_map_text(test_maps::kWalledGoal10x10, "<walled>"));
  EXPECT_EQ(ground(walled).status, GroundingStatus::kUnsolvable);
  GroundingPolicy tiny = policy(GroundingMode::kPartial);
  tiny.max_instances = 10;
  const SolveResult proved = solve(walled, walled, within(60), tiny);
  EXPECT_EQ(proved.status, SearchStatus::kUnsolvable);
  EXPECT_TRUE(proved.grounding.capped);
  EXPECT_NE(proved.detail.find("unreachable in the delete relaxation"), std::string::npos)
      << proved.detail;
  // The method on top of it: flax's last step on the full task is such a round, so the call
  // ends with the proof, not at the memory limit.
  GroundingPolicy auto_tiny = policy(GroundingMode::kAuto);
  auto_tiny.auto_full_below = 10;
  auto_tiny.max_instances = 10;
  MethodOptions pure;
  pure.method = Method::kPure;
  pure.time_limit = 60;
  pure.grounding = auto_tiny;
  const MethodResult method = run_method(walled, pure);
  EXPECT_EQ(method.status, SearchStatus::kUnsolvable);
}

// What MazeNamo's box reachability proves and the delete relaxation cannot (flax/mazenamo.hpp):
// two heavy boxes in a corridor before the goal block each other, but a light box placed on a
// heavy one and "picked up from the ground" there empties the heavy box's cell in the
// relaxation, so grounding finds the goal reachable.
TEST(PartialSolve, BoxReachabilityProvesWhatTheDeleteRelaxationCannot) {
  std::string text = "#########\n#>.L.HHG#\n";
  for (int row = 2; row < 9; ++row) text += "#########\n";
  const LiftedTask task = maze(text);
  EXPECT_EQ(ground(task).status, GroundingStatus::kOk);
  EXPECT_TRUE(mazenamo::unsolvable_proof(task).has_value());
}

// The gate boxes' proof (mazenamo::gate_box_proof) is sound: on small random mazes with many heavy
// boxes, every maze it proves unsolvable is proved so by blind A* over the whole task, and it does
// prove some (the test would fail if it proved nothing, or a solvable maze).
TEST(PartialSolve, EveryGateBoxProofIsConfirmedByBlindSearchOnSmallRandomMazes) {
  mazenamo::GeneratorOptions options;
  options.size = 6;
  options.wall_ppm = 150000;
  options.heavy_ppm = 300000;
  options.light_ppm = 100000;
  int proved = 0;
  for (uint64_t seed = 0; seed < 3000 && proved < 8; ++seed) {
    const mazenamo::Map map = mazenamo::generate(options, mazenamo::maze_seed(7, seed));
    if (mazenamo::box_reachability_proof(map)) continue;  // only what box reachability misses
    const std::optional<std::string> proof = mazenamo::gate_box_proof(map);
    if (!proof) continue;
    ++proved;
    const LiftedTask task = mazenamo::task_from_map(map);
    SearchOptions blind = within(120);
    blind.engine = "astar-blind";
    blind.node_limit = 3'000'000;
    EXPECT_EQ(solve(task, blind).status, SearchStatus::kUnsolvable)
        << "seed " << seed << ": " << *proof << "\n"
        << mazenamo::map_to_text(map);
  }
  EXPECT_GE(proved, 4);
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

// The objects named by the 10x10 example's hand-written plan.
std::vector<std::string> plan_objects() {
  std::vector<std::string> names;
  std::ifstream plan(std::string(FLAX_SOURCE_DIR) + "/data/examples/mazenamo_10x10.plan");
  for (std::string line; std::getline(plan, line);) {
    if (line.empty() || line[0] != '(') continue;
    std::istringstream words(line.substr(1, line.find(')') - 1));
    std::string word;
    words >> word;  // the action
    while (words >> word) names.push_back(word);
  }
  return names;
}

// The focused order in solve()'s rounds (issue 19): under a cap at which the cheapest instances
// reach no goal, the focused rounds (always, or after-cap: the capped round grounded again in the
// focused order) keep the plan's objects' instances and solve, the plan valid on the full task;
// with the order off the attempt ends at the cap. Names the task lacks are ignored.
TEST(PartialSolve, FocusedRoundsSolveWithinACapTheCostOrderCannot) {
  const LiftedTask task = example("mazenamo_10x10.pddl");
  std::vector<std::string> focus = plan_objects();
  ASSERT_GT(focus.size(), 10u);
  std::vector<uint8_t> flags(task.num_objects(), 0);
  for (const std::string& name : focus) flags[*task.find_object(name)] = 1;
  // The smallest cap (doubling) at which the focused order reaches the goal.
  int64_t cap = 16;
  for (; cap < 1'000'000; cap *= 2) {
    const GroundingResult g = ground_partial(
        task, {.bound_factor = 1e6, .full_below = 0, .max_instances = cap,
               .preferred_objects = flags, .off_focus_penalty = 1});
    if (g.status == GroundingStatus::kOk) break;
  }
  focus.push_back("no-such-object");
  GroundingPolicy base = policy(GroundingMode::kPartial);
  base.first_factor = 1e6;  // the bound keeps everything: only the cap cuts
  base.max_instances = cap;
  base.focus_objects = focus;

  GroundingPolicy off = base;
  off.focus = FocusMode::kOff;
  const SolveResult cheapest = solve(task, task, within(60), off);
  EXPECT_EQ(cheapest.status, SearchStatus::kMemoryLimit);
  EXPECT_FALSE(cheapest.grounding.focused);

  GroundingPolicy always = base;
  always.focus = FocusMode::kAlways;
  const SolveResult focused = solve(task, task, within(60), always);
  ASSERT_EQ(focused.status, SearchStatus::kSolved) << focused.detail;
  EXPECT_TRUE(focused.plan_on_full.has_value()) << focused.invalid_reason;
  EXPECT_TRUE(focused.grounding.focused);
  EXPECT_TRUE(focused.grounding.capped);
  EXPECT_EQ(focused.grounding.rounds, 1);

  GroundingPolicy after_cap = base;
  after_cap.focus = FocusMode::kAfterCap;
  const SolveResult refocused = solve(task, task, within(60), after_cap);
  ASSERT_EQ(refocused.status, SearchStatus::kSolved) << refocused.detail;
  EXPECT_TRUE(refocused.plan_on_full.has_value());
  EXPECT_TRUE(refocused.grounding.focused);
  EXPECT_EQ(refocused.grounding.rounds, 2);  // the cost-ordered capped round, then the focused
  EXPECT_EQ(refocused.plan_on_full->steps.size(), focused.plan_on_full->steps.size());

  // A penalty of 0, or no name of the task, is the cost order.
  GroundingPolicy no_penalty = always;
  no_penalty.focus_penalty = 0;
  EXPECT_EQ(solve(task, task, within(60), no_penalty).status, SearchStatus::kMemoryLimit);
  GroundingPolicy strangers = always;
  strangers.focus_objects = {"no-such-object"};
  EXPECT_EQ(solve(task, task, within(60), strangers).status, SearchStatus::kMemoryLimit);
  // A task grounded whole is never focused.
  GroundingPolicy whole = policy(GroundingMode::kAuto);
  whole.focus_objects = focus;
  const SolveResult small = solve(task, task, within(60), whole);
  EXPECT_EQ(small.status, SearchStatus::kSolved);
  EXPECT_FALSE(small.grounding.partial);
  EXPECT_FALSE(small.grounding.focused);
}

// A pruned last step that ends at the memory cap hands the rest of the budget to the full task
// (issue 19: 50x50 runs ended at 11 s with 48 s unused); without fallback nothing does.
TEST(PartialSolve, CappedLastStepHandsOverToTheFallback) {
  const LiftedTask task = example("mazenamo_10x10.pddl");
  const std::string rules = std::string(FLAX_SOURCE_DIR) + "/data/rules/";
  const Domain& domain = *mazenamo::builtin_domain();
  const RelaxationRules relax =
      RelaxationRules::load(rules + "mazenamo_relaxation_rules_1.json", domain);
  const ComplementaryRules comp =
      ComplementaryRules::load(rules + "mazenamo_complementary_rules.json", domain);
  MethodOptions options;
  options.method = Method::kFlax;
  options.time_limit = 30;
  options.probe_nodes = 0;
  options.relaxation_rules = &relax;
  options.complementary_rules = &comp;
  // Every object scores high but three wall cells of the last row and their walls, which no
  // complementary rule adds back: PLOI's capped first attempt (a memory limit) ends PLOI with
  // them left out, so the relax and complement steps before the fallback are pruned.
  options.scorer = [](const LiftedTask& t) {
    std::vector<double> scores(t.num_objects(), 0.9);
    for (const char* cell : {"p96", "p97", "p98", "o97", "o98", "o99"}) {
      if (auto id = t.find_object(cell)) scores[*id] = 0.0;
    }
    return scores;
  };
  options.grounding.mode = GroundingMode::kPartial;
  options.grounding.max_instances = 10;  // every cut round is capped before its goal
  const MethodResult result = run_method(task, options);
  ASSERT_GE(result.steps.size(), 2u);
  std::string steps;
  for (const StepReport& step : result.steps) {
    steps += std::string(to_string(step.step)) + " " + std::to_string(step.objects) + " " +
             to_string(step.status) + "; ";
  }
  SCOPED_TRACE(steps);
  const StepReport& last = result.steps.back();
  const StepReport& before = result.steps[result.steps.size() - 2];
  EXPECT_EQ(before.step, StepKind::kComplement);
  EXPECT_EQ(before.status, SearchStatus::kMemoryLimit);
  EXPECT_TRUE(before.grounding.capped);
  EXPECT_EQ(last.step, StepKind::kFallback);
  EXPECT_EQ(last.objects, task.num_objects());
  EXPECT_EQ(result.status, SearchStatus::kMemoryLimit);

  options.fallback = false;
  const MethodResult paper = run_method(task, options);
  ASSERT_FALSE(paper.steps.empty());
  for (const StepReport& step : paper.steps) EXPECT_NE(step.step, StepKind::kFallback);
}

// The cut rounds' search memory bound (GroundingPolicy::cut_search_memory_mb): a cut round whose
// search passes it ends the attempt with the memory limit, marked capped (so a method hands over
// to the fallback), and the detail names the bound, after a second search of the round with
// memory_bound_engine; a task grounded whole is not bounded; 0 is no bound. 1 MiB: the
// process's resident memory is always above it.
TEST(PartialSolve, CutRoundSearchMemoryBoundEndsTheAttemptAsTheCap) {
  const LiftedTask task = example("mazenamo_10x10.pddl");
  GroundingPolicy bounded = policy(GroundingMode::kPartial);
  bounded.cut_search_memory_mb = 1;
  const SolveResult ended = solve(task, task, within(60), bounded);
  EXPECT_EQ(ended.status, SearchStatus::kMemoryLimit);
  EXPECT_TRUE(ended.grounding.partial);
  EXPECT_TRUE(ended.grounding.capped);
  EXPECT_EQ(ended.grounding.rounds, 1);
  EXPECT_NE(ended.detail.find("memory bound of 1 MiB"), std::string::npos) << ended.detail;
  // The round was searched again with memory_bound_engine (the default bfws stopped first): an
  // unknown engine there is an error, none is no second search.
  GroundingPolicy retried = bounded;
  retried.memory_bound_engine = "no-such-engine";
  EXPECT_THROW(solve(task, task, within(60), retried), FlaxError);
  retried.memory_bound_engine = "";
  EXPECT_EQ(solve(task, task, within(60), retried).status, SearchStatus::kMemoryLimit);

  GroundingPolicy whole = policy(GroundingMode::kAuto);
  whole.cut_search_memory_mb = 1;
  const SolveResult kept = solve(task, task, within(60), whole);
  EXPECT_EQ(kept.status, SearchStatus::kSolved);
  EXPECT_FALSE(kept.grounding.partial);

  bounded.cut_search_memory_mb = 0;
  const SolveResult free = solve(task, task, within(60), bounded);
  EXPECT_EQ(free.status, SearchStatus::kSolved);
  EXPECT_TRUE(free.plan_on_full.has_value());
}

// A pruned last step ended by that bound hands over to the fallback, as at the instance cap.
TEST(PartialSolve, MemoryBoundedLastStepHandsOverToTheFallback) {
  const LiftedTask task = example("mazenamo_10x10.pddl");
  const std::string rules = std::string(FLAX_SOURCE_DIR) + "/data/rules/";
  const Domain& domain = *mazenamo::builtin_domain();
  const RelaxationRules relax =
      RelaxationRules::load(rules + "mazenamo_relaxation_rules_1.json", domain);
  const ComplementaryRules comp =
      ComplementaryRules::load(rules + "mazenamo_complementary_rules.json", domain);
  MethodOptions options;
  options.method = Method::kFlax;
  options.time_limit = 30;
  options.probe_nodes = 0;
  options.relaxation_rules = &relax;
  options.complementary_rules = &comp;
  // As in CappedLastStepHandsOverToTheFallback: three wall cells of the last row left out.
  options.scorer = [](const LiftedTask& t) {
    std::vector<double> scores(t.num_objects(), 0.9);
    for (const char* cell : {"p96", "p97", "p98", "o97", "o98", "o99"}) {
      if (auto id = t.find_object(cell)) scores[*id] = 0.0;
    }
    return scores;
  };
  options.grounding.mode = GroundingMode::kPartial;
  options.grounding.cut_search_memory_mb = 1;  // every cut round's search ends at once
  const MethodResult result = run_method(task, options);
  std::string steps;
  for (const StepReport& step : result.steps) {
    steps += std::string(to_string(step.step)) + " " + std::to_string(step.objects) + " " +
             to_string(step.status) + "; ";
  }
  SCOPED_TRACE(steps);
  ASSERT_GE(result.steps.size(), 2u);
  const StepReport& before = result.steps[result.steps.size() - 2];
  EXPECT_EQ(before.step, StepKind::kComplement);
  EXPECT_EQ(before.status, SearchStatus::kMemoryLimit);
  EXPECT_TRUE(before.grounding.capped);
  EXPECT_EQ(result.steps.back().step, StepKind::kFallback);
  EXPECT_EQ(result.steps.back().objects, task.num_objects());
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

// GroundingPolicy::cut_deadline (issue 19: flax's shorter step 1 once a PLOI attempt is cut)
// bounds only cut rounds: a task grounded whole ignores it; a cut round's search ends by it (and
// with cut_deadline_now on a task known too big, round 1's grounding too); a later deadline
// changes nothing.
TEST(PartialSolve, CutDeadlineBoundsOnlyCutRounds) {
  const LiftedTask task = example("mazenamo_10x10.pddl");
  GroundingPolicy whole = policy(GroundingMode::kAuto);
  whole.cut_deadline = Deadline::in_seconds(0);
  whole.cut_deadline_now = true;
  const SolveResult kept = solve(task, task, within(60), whole);
  EXPECT_EQ(kept.status, SearchStatus::kSolved);
  EXPECT_FALSE(kept.grounding.partial);

  GroundingPolicy cut = policy(GroundingMode::kPartial);
  cut.cut_deadline = Deadline::in_seconds(0);
  const SolveResult ended = solve(task, task, within(60), cut);
  EXPECT_EQ(ended.status, SearchStatus::kTimeLimit);
  EXPECT_TRUE(ended.grounded);  // round 1 was grounded (by the attempt's own deadline)
  EXPECT_TRUE(ended.grounding.partial);
  EXPECT_EQ(ended.grounding.rounds, 1);
  EXPECT_EQ(ended.search.expansions, 0);

  cut.cut_deadline_now = true;  // the caller knows the task is cut: its grounding ends too
  cut.known_too_big = true;
  const SolveResult unground = solve(task, task, within(60), cut);
  EXPECT_EQ(unground.status, SearchStatus::kTimeLimit);
  EXPECT_FALSE(unground.grounded);

  GroundingPolicy later = policy(GroundingMode::kPartial);
  later.cut_deadline = Deadline::in_seconds(120);
  const SolveResult same = solve(task, task, within(60), later);
  const SolveResult plain = solve(task, task, within(60), policy(GroundingMode::kPartial));
  ASSERT_EQ(same.status, SearchStatus::kSolved);
  EXPECT_EQ(same.grounding.rounds, plain.grounding.rounds);
  EXPECT_EQ(same.grounding.operators, plain.grounding.operators);
  EXPECT_EQ(same.search.expansions, plain.search.expansions);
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

TEST(PartialSolve, FocusOrderNamesParseAndBadOnesAreUsageErrors) {
  for (FocusMode mode : {FocusMode::kOff, FocusMode::kAfterCap, FocusMode::kAlways}) {
    EXPECT_EQ(parse_focus_mode(to_string(mode)), mode);
  }
  EXPECT_STREQ(to_string(FocusMode::kAfterCap), "after-cap");
  for (const char* bad : {"", "on", "Always", "after cap"}) {
    try {
      parse_focus_mode(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const FlaxError& e) {
      EXPECT_EQ(e.code(), ExitCode::kUsage);
    }
  }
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
