// A* with LM-cut is optimal: on the IPC tasks of ipc/optimal_costs.tsv, astar-lmcut returns a plan
// of exactly the listed optimal cost, which the validator accepts at that cost.
//
// OptimalCosts/* runs the tasks Fast Downward solved within 2 s (fd_wall_s <= 2.0), each with a
// generous time and node cap: a timeout fails loudly instead of skipping. Data/* are the tasks
// copied into tests/data (every clone runs them), Shared/* the rest of ../shared's table (where
// it exists). At the end a table of our expansions next to Fast Downward's (same heuristic) is
// printed; a large excess would point to a weak LM-cut.
//
// DISABLED_AllIpcTasks/* runs all 99 tasks of ../shared (those of tests/data without it) with
// FLAX_OPTIMAL_TIME_LIMIT seconds each (default 60) and prints the same table plus the count
// solved optimally:
//   test_cli_optimal --gtest_also_run_disabled_tests --gtest_filter='*AllIpcTasks*'
#include <gtest/gtest.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "flax/ground_task.hpp"
#include "flax/pddl.hpp"
#include "flax/plan.hpp"
#include "flax/search.hpp"
#include "test_data.hpp"

namespace flax {
namespace {

using testing::IpcTask;

// The whole table: ../shared's, or tests/data's where ../shared is missing.
std::vector<IpcTask> read_table() {
  return testing::have_shared() ? testing::read_ipc_table(testing::shared("ipc/optimal_costs.tsv"))
                                : testing::data_ipc_tasks();
}

std::vector<IpcTask> quick(const std::vector<IpcTask>& tasks) {
  std::vector<IpcTask> out;
  for (const IpcTask& task : tasks) {
    if (task.fd_wall_s <= 2.0) out.push_back(task);
  }
  return out;
}

struct Outcome {
  std::string name;
  std::string status;
  int64_t cost = -1;
  int64_t optimal = 0;
  int64_t expansions = 0;
  int64_t fd_expansions = 0;
  double seconds = 0;
  bool optimal_and_valid = false;
};

std::vector<Outcome>& outcomes() {
  static std::vector<Outcome> list;
  return list;
}

std::string task_name(const IpcTask& task) {
  std::string name = task.problem_file;
  if (name.size() > 5 && name.ends_with(".pddl")) name.resize(name.size() - 5);
  return name;
}

// Grounds and solves one task, checking status, cost and the validator; records the outcome.
void solve_optimally(const IpcTask& entry, double time_limit_s, int64_t node_limit) {
  Outcome outcome;
  outcome.name = task_name(entry);
  outcome.optimal = entry.optimal_cost;
  outcome.fd_expansions = entry.fd_expansions;
  auto start = std::chrono::steady_clock::now();
  auto finish = [&](const std::string& status) {
    outcome.status = status;
    outcome.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    outcomes().push_back(outcome);
  };

  LiftedTask task = load_task(entry.domain_path(), entry.problem_path());
  Deadline deadline = Deadline::in_seconds(time_limit_s);
  GroundingResult grounded = ground(task, deadline);
  if (grounded.status != GroundingStatus::kOk) {
    finish(grounded.status == GroundingStatus::kTimeLimit ? "ground-timeout" : "ground-unsolvable");
    FAIL() << outcome.name << ": grounding did not succeed: " << grounded.reason;
  }

  SearchOptions options;
  options.engine = "astar-lmcut";
  options.deadline = deadline;
  options.node_limit = node_limit;
  SearchResult result = run_search(grounded.task, options);
  outcome.expansions = result.stats.expansions;
  if (result.status != SearchStatus::kSolved) {
    finish(to_string(result.status));
    FAIL() << outcome.name << ": astar-lmcut ended with " << to_string(result.status) << " after "
           << result.stats.expansions << " expansions (FD: " << entry.fd_expansions
           << "); the cap is " << time_limit_s << " s / " << node_limit << " nodes";
  }
  outcome.cost = result.plan_cost;

  Plan plan;
  for (int32_t op : result.plan) {
    const GroundOperator& ground_op = grounded.task.operators.at(op);
    plan.steps.push_back(PlanStep{ground_op.action, ground_op.args});
  }
  ValidationResult validation = validate(task, plan);
  outcome.optimal_and_valid = validation.valid && validation.cost == entry.optimal_cost &&
                              result.plan_cost == entry.optimal_cost;
  finish(outcome.optimal_and_valid ? "optimal" : "wrong");
  EXPECT_TRUE(validation.valid) << outcome.name << ": " << validation.message;
  EXPECT_EQ(result.plan_cost, entry.optimal_cost) << outcome.name;
  EXPECT_EQ(validation.cost, entry.optimal_cost) << outcome.name;
}

void print_table() {
  if (outcomes().empty()) return;
  int optimal = 0;
  int64_t ours = 0, theirs = 0;
  double seconds = 0;
  std::printf("\n%-52s %-12s %6s %6s %10s %10s %7s %8s\n", "task", "status", "cost", "opt",
              "expanded", "fd_expand", "ratio", "seconds");
  for (const Outcome& o : outcomes()) {
    double ratio = o.fd_expansions > 0 ? static_cast<double>(o.expansions) / o.fd_expansions : 0;
    std::printf("%-52s %-12s %6lld %6lld %10lld %10lld %7.2f %8.2f\n", o.name.c_str(),
                o.status.c_str(), static_cast<long long>(o.cost),
                static_cast<long long>(o.optimal), static_cast<long long>(o.expansions),
                static_cast<long long>(o.fd_expansions), ratio, o.seconds);
    if (o.optimal_and_valid) {
      ++optimal;
      ours += o.expansions;
      theirs += o.fd_expansions;
    }
    seconds += o.seconds;
  }
  std::printf("solved optimally: %d of %zu; expansions on those: ours %lld, FD %lld; %.1f s\n",
              optimal, outcomes().size(), static_cast<long long>(ours),
              static_cast<long long>(theirs), seconds);
  outcomes().clear();
}

class OptimalCosts : public ::testing::TestWithParam<IpcTask> {
 public:
  static void TearDownTestSuite() { print_table(); }
};

TEST_P(OptimalCosts, AstarLmcutFindsOptimalPlan) {
  solve_optimally(GetParam(), /*time_limit_s=*/30.0, /*node_limit=*/2'000'000);
}

class AllIpcTasks : public ::testing::TestWithParam<IpcTask> {
 public:
  static void TearDownTestSuite() { print_table(); }
};

TEST_P(AllIpcTasks, AstarLmcutFindsOptimalPlan) {
  double limit = 60.0;
  if (const char* text = std::getenv("FLAX_OPTIMAL_TIME_LIMIT")) limit = std::atof(text);
  solve_optimally(GetParam(), limit, /*node_limit=*/0);
}

std::string param_name(const ::testing::TestParamInfo<IpcTask>& info) {
  return testing::ipc_test_name(info.param);
}

INSTANTIATE_TEST_SUITE_P(Data, OptimalCosts, ::testing::ValuesIn(quick(testing::data_ipc_tasks())),
                         param_name);
// Empty without ../shared; OptimalCostsTable.HasTheListedTasks then says so.
INSTANTIATE_TEST_SUITE_P(Shared, OptimalCosts,
                         ::testing::ValuesIn(quick(testing::shared_only_ipc_tasks())), param_name);
INSTANTIATE_TEST_SUITE_P(DISABLED_Ipc, AllIpcTasks, ::testing::ValuesIn(read_table()),
                         param_name);

TEST(OptimalCostsTable, HasTheListedTasks) {
  FLAX_SKIP_WITHOUT_SHARED("OptimalCosts on the quick tasks of ../shared/ipc/optimal_costs.tsv "
                           "(only Data/*, those of tests/data, ran)");
  const std::vector<IpcTask> all = read_table();
  EXPECT_EQ(all.size(), 99U);
  EXPECT_GE(quick(all).size(), 70U);
}

TEST(OptimalCostsTable, TestDataHasQuickTasksOfActionCostDomains) {
  const std::vector<IpcTask> copied = quick(testing::data_ipc_tasks());
  EXPECT_GE(copied.size(), 12U);
  int costly = 0;
  for (const IpcTask& task : copied) {
    costly += load_task(task.domain_path(), task.problem_path()).uses_action_costs();
  }
  EXPECT_GE(costly, 2) << "Data/* must cover action costs too";
}

}  // namespace
}  // namespace flax
