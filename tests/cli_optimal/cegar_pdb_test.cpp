// astar-cegar-pdb (A* on one projection with a counterexample-refined pattern, the fast MazeNamo
// label engine) on the ten MazeNamo tasks of tests/data: the plan the validator accepts has the
// optimal cost, the one astar-lmcut finds (pinned from astar-lmcut runs; two are rerun here with
// astar-lmcut to keep the pins honest), and the expansions are pinned. The refinement, the
// abstract path's tie-breaking or A*'s tie-breaking moves the expansions; they should move only
// on purpose. On eight of these tasks the refined projection also expands no more states than
// LM-cut.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "flax/pddl.hpp"
#include "flax/search.hpp"
#include "flax/solve.hpp"
#include "test_data.hpp"

namespace flax {
namespace {

struct Pinned {
  int problem;
  int64_t optimal_cost;       // astar-lmcut's
  int64_t lmcut_expansions;   // astar-lmcut's
  int64_t expansions;         // astar-cegar-pdb's
};

SolveResult solve_easy(int problem, const std::string& engine) {
  const LiftedTask task =
      load_task(testing::test_data("reference/domains/mazenamo.pddl"),
                testing::test_data("reference/mazenamo/10x10_easy/mazenamo_problem_" +
                                   std::to_string(problem) + ".pddl"));
  SearchOptions options;
  options.engine = engine;
  options.node_limit = 100000;  // far above the expansions expected: a failure, not a hang
  return solve(task, options);
}

TEST(CegarPdb, OptimalAndPinnedOnTheEasyMazeNamoTasks) {
  // LM-cut's expansions are those of its reverse operator order (eighth session); in the task's
  // order they were 15, 44, 780, 30, 51, 71, 22, 67, 130, 25.
  const Pinned pinned[] = {{0, 12, 15, 14},  {1, 13, 46, 20}, {2, 27, 801, 403},
                           {3, 11, 25, 20},  {4, 18, 30, 32}, {5, 16, 67, 37},
                           {6, 12, 21, 12},  {7, 19, 65, 53}, {8, 22, 122, 127},
                           {9, 15, 25, 15}};
  for (const Pinned& p : pinned) {
    const SolveResult result = solve_easy(p.problem, "astar-cegar-pdb");
    ASSERT_EQ(result.status, SearchStatus::kSolved) << "problem " << p.problem;
    ASSERT_TRUE(result.plan_on_full.has_value()) << result.invalid_reason;
    EXPECT_EQ(result.cost, p.optimal_cost) << "problem " << p.problem;
    EXPECT_EQ(result.search.expansions, p.expansions) << "problem " << p.problem;
    // No more states than LM-cut, except on 4 and 8 (32 against 30, 127 against 122).
    if (p.problem != 4 && p.problem != 8) {
      EXPECT_LE(result.search.expansions, p.lmcut_expansions) << "problem " << p.problem;
    }
  }
  for (int problem : {0, 1}) {
    const SolveResult lmcut = solve_easy(problem, "astar-lmcut");
    ASSERT_EQ(lmcut.status, SearchStatus::kSolved);
    EXPECT_EQ(lmcut.cost, pinned[problem].optimal_cost);
    EXPECT_EQ(lmcut.search.expansions, pinned[problem].lmcut_expansions);
  }
}

// The same engine twice gives the same plan (the label must be deterministic).
TEST(CegarPdb, DeterministicPlan) {
  const SolveResult a = solve_easy(2, "astar-cegar-pdb");
  const SolveResult b = solve_easy(2, "astar-cegar-pdb");
  ASSERT_TRUE(a.plan.has_value());
  ASSERT_TRUE(b.plan.has_value());
  EXPECT_FALSE(a.plan->steps.empty());
  EXPECT_TRUE(*a.plan == *b.plan);
  EXPECT_EQ(a.search.expansions, b.search.expansions);
  EXPECT_EQ(a.search.evaluations, b.search.evaluations);
}

// astar-auto (the default label engine): the refined projection where its initial value is at
// least LM-cut's, LM-cut elsewhere. On the easy MazeNamo tasks it takes the projection and does
// astar-cegar-pdb's search exactly; on woodworking and elevators (action costs, where one
// projection is far below LM-cut) it keeps LM-cut and does astar-lmcut's search exactly; on
// gripper the refinement reaches the optimal cost at the start and the projection is taken.
// Every plan has the optimal cost.
TEST(AutoEngine, PicksTheProjectionOrLmCutFromTheInitialValues) {
  const Pinned pinned[] = {{0, 12, 15, 14}, {2, 27, 801, 403}, {8, 22, 122, 127}};
  for (const Pinned& p : pinned) {
    const SolveResult result = solve_easy(p.problem, "astar-auto");
    ASSERT_EQ(result.status, SearchStatus::kSolved) << "problem " << p.problem;
    ASSERT_TRUE(result.plan_on_full.has_value()) << result.invalid_reason;
    EXPECT_EQ(result.search.heuristic, "pdb") << "problem " << p.problem;
    EXPECT_EQ(result.cost, p.optimal_cost) << "problem " << p.problem;
    EXPECT_EQ(result.search.expansions, p.expansions) << "problem " << p.problem;
  }
  struct Ipc {
    std::string problem;
    const char* heuristic;
  };
  const Ipc ipc[] = {{"woodworking-opt08-strips/p01.pddl", "lmcut"},
                     {"woodworking-opt08-strips/p02.pddl", "lmcut"},
                     {"elevators-opt08-strips/p01.pddl", "lmcut"},
                     {"gripper/prob01.pddl", "pdb"}};
  const std::vector<testing::IpcTask> table = testing::data_ipc_tasks();
  for (const Ipc& want : ipc) {
    const testing::IpcTask* entry = nullptr;
    for (const testing::IpcTask& task : table) {
      if (task.problem_file == want.problem) entry = &task;
    }
    ASSERT_NE(entry, nullptr) << want.problem;
    const LiftedTask task = load_task(entry->domain_path(), entry->problem_path());
    SearchOptions options;
    options.node_limit = 100000;
    options.engine = "astar-auto";
    const SolveResult automatic = solve(task, options);
    options.engine = std::string("astar-") + want.heuristic;
    if (options.engine == "astar-pdb") options.engine = "astar-cegar-pdb";
    const SolveResult alone = solve(task, options);
    ASSERT_EQ(automatic.status, SearchStatus::kSolved) << want.problem;
    ASSERT_TRUE(automatic.plan_on_full.has_value()) << automatic.invalid_reason;
    EXPECT_EQ(automatic.search.heuristic, want.heuristic) << want.problem;
    EXPECT_EQ(automatic.cost, entry->optimal_cost) << want.problem;
    EXPECT_EQ(automatic.search.expansions, alone.search.expansions) << want.problem;
    EXPECT_EQ(automatic.search.initial_h, alone.search.initial_h) << want.problem;
  }
}

}  // namespace
}  // namespace flax
