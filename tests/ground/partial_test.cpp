// Partial grounding (ground_partial): a cut task is a sub-task of the full one (same initial state
// and goal, a subset of the operators), a task it cannot cut grounds exactly as ground() grounds
// it, and the bound grows with the factor until nothing is cut.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "flax/ground_task.hpp"
#include "flax/pddl.hpp"
#include "ground/ground_checks.hpp"

namespace flax {
namespace {

using testing::check_contract;
using testing::render;

LiftedTask example(const std::string& name) {
  const std::string dir = std::string(FLAX_SOURCE_DIR) + "/data/";
  return load_task(dir + "domains/mazenamo.pddl", dir + "examples/" + name);
}

std::set<std::string> operator_names(const GroundTask& g, const LiftedTask& t) {
  std::set<std::string> names;
  for (const GroundOperator& op : g.operators) names.insert(operator_name(op, t));
  return names;
}

// A line a - b with c - d apart: the goal (at d) is unreachable from a.
LiftedTask walled_line() {
  return testing::task_from_text(R"(
(define (domain line) (:requirements :strips)
  (:predicates (at ?x) (link ?x ?y))
  (:action go :parameters (?x ?y) :precondition (and (at ?x) (link ?x ?y))
   :effect (and (at ?y) (not (at ?x)))))
)", R"(
(define (problem line-1) (:domain line) (:objects a b c d)
  (:init (at a) (link a b) (link b a) (link c d))
  (:goal (at d)))
)");
}

TEST(PartialGrounding, CutTaskIsASubTaskOfTheFullOne) {
  const LiftedTask task = example("mazenamo_10x10.pddl");
  const GroundingResult full = ground(task);
  ASSERT_EQ(full.status, GroundingStatus::kOk);
  const GroundingResult cut = ground_partial(task, {.bound_factor = 1.0, .full_below = 0});
  ASSERT_EQ(cut.status, GroundingStatus::kOk);
  EXPECT_TRUE(cut.stats.partial);
  EXPECT_GT(cut.stats.goal_cost, 0);
  EXPECT_GE(cut.stats.cost_bound, cut.stats.goal_cost);
  EXPECT_GT(cut.stats.instances_seen, 0);
  check_contract(cut.task);
  EXPECT_LT(cut.task.num_operators(), full.task.num_operators());
  const std::set<std::string> all = operator_names(full.task, task);
  for (const std::string& name : operator_names(cut.task, task)) {
    EXPECT_TRUE(all.count(name)) << name << " is not an operator of the full task";
  }
}

// The memory cap (issue 19): the exploration stops after about max_instances instances and keeps
// the cheapest ones, a sub-task of the full task (and of the uncapped cut); a cap below what the
// goal needs leaves a sub-task whose goal is out of reach, reported as unsolvable for it only.
TEST(PartialGrounding, InstanceCapKeepsTheCheapestInstances) {
  const LiftedTask task = example("mazenamo_10x10.pddl");
  const GroundingResult whole = ground_partial(task, {.bound_factor = 1e6, .full_below = 0});
  ASSERT_EQ(whole.status, GroundingStatus::kOk);
  const int64_t all = whole.stats.instances_seen;
  ASSERT_GT(all, 2000);
  const GroundingResult capped =
      ground_partial(task, {.bound_factor = 1e6, .full_below = 0, .max_instances = all * 3 / 4});
  ASSERT_EQ(capped.status, GroundingStatus::kOk) << capped.reason;
  EXPECT_TRUE(capped.stats.capped);
  EXPECT_TRUE(capped.stats.partial);
  EXPECT_GT(capped.stats.instances_seen, all * 3 / 4);
  EXPECT_LT(capped.stats.instances_seen, all);
  check_contract(capped.task);
  EXPECT_LT(capped.task.num_operators(), whole.task.num_operators());
  const std::set<std::string> full_names = operator_names(whole.task, task);
  for (const std::string& name : operator_names(capped.task, task)) {
    EXPECT_TRUE(full_names.count(name)) << name << " is not an operator of the full task";
  }
  // A cap above the whole exploration changes nothing.
  const GroundingResult roomy =
      ground_partial(task, {.bound_factor = 1e6, .full_below = 0, .max_instances = all + 1});
  EXPECT_FALSE(roomy.stats.capped);
  EXPECT_FALSE(roomy.stats.partial);
  EXPECT_EQ(render(roomy.task, task), render(whole.task, task));
  // A tiny cap: the goal is out of reach of what is kept.
  const GroundingResult tiny =
      ground_partial(task, {.bound_factor = 1.0, .full_below = 0, .max_instances = 10});
  EXPECT_EQ(tiny.status, GroundingStatus::kUnsolvable);
  EXPECT_TRUE(tiny.stats.capped);
  EXPECT_TRUE(tiny.stats.partial);
  EXPECT_LT(tiny.stats.instances_seen, 200);
}

// The focused order (issue 19): with the objects of a known plan preferred, the exploration
// reaches the goal after fewer instances than the cost order, so a cap at which the cost order's
// cheapest instances reach no goal still leaves the focused sub-task its goal; what it keeps is a
// sub-task of the full task, with more of its instances on the plan's objects.
TEST(PartialGrounding, FocusedOrderReachesTheGoalWithinACapTheCostOrderCannot) {
  const LiftedTask task = example("mazenamo_10x10.pddl");
  const std::string dir = std::string(FLAX_SOURCE_DIR) + "/data/examples/";
  // The objects the hand-written plan names ("(action a b ...)" lines).
  std::vector<uint8_t> preferred(task.num_objects(), 0);
  std::ifstream plan(dir + "mazenamo_10x10.plan");
  ASSERT_TRUE(plan.good());
  int named = 0;
  for (std::string line; std::getline(plan, line);) {
    if (line.empty() || line[0] != '(') continue;
    std::istringstream words(line.substr(1, line.find(')') - 1));
    std::string word;
    words >> word;  // the action
    while (words >> word) {
      const auto id = task.find_object(word);
      ASSERT_TRUE(id.has_value()) << word;
      preferred[*id] = 1;
      ++named;
    }
  }
  ASSERT_GT(named, 10);
  const auto on_plan_objects = [&](const GroundTask& g) {
    int64_t count = 0;
    for (const GroundOperator& op : g.operators) {
      count += std::all_of(op.args.begin(), op.args.end(),
                           [&](ObjectId o) { return preferred[o] != 0; });
    }
    return count;
  };
  const GroundingResult whole = ground(task);
  ASSERT_EQ(whole.status, GroundingStatus::kOk);
  const std::set<std::string> full_names = operator_names(whole.task, task);
  // The smallest cap (of a doubling sequence) under which each order still reaches the goal.
  const auto reach_cap = [&](bool focused) {
    for (int64_t cap = 16; cap < 1'000'000; cap *= 2) {
      PartialGroundingOptions options{.bound_factor = 1e6, .full_below = 0, .max_instances = cap};
      if (focused) {
        options.preferred_objects = preferred;
        options.off_focus_penalty = 1;
      }
      const GroundingResult g = ground_partial(task, options);
      if (g.status == GroundingStatus::kOk) return cap;
    }
    return int64_t{-1};
  };
  const int64_t cost_cap = reach_cap(false);
  const int64_t focus_cap = reach_cap(true);
  ASSERT_GT(cost_cap, 0);
  ASSERT_GT(focus_cap, 0);
  EXPECT_LT(focus_cap, cost_cap);

  const PartialGroundingOptions focused{.bound_factor = 1e6, .full_below = 0,
                                        .max_instances = focus_cap, .preferred_objects = preferred,
                                        .off_focus_penalty = 1};
  const GroundingResult kept = ground_partial(task, focused);
  ASSERT_EQ(kept.status, GroundingStatus::kOk) << kept.reason;
  EXPECT_TRUE(kept.stats.focused);
  EXPECT_TRUE(kept.stats.capped);
  check_contract(kept.task);
  for (const std::string& name : operator_names(kept.task, task)) {
    EXPECT_TRUE(full_names.count(name)) << name << " is not an operator of the full task";
  }
  const GroundingResult cheapest = ground_partial(
      task, {.bound_factor = 1e6, .full_below = 0, .max_instances = focus_cap});
  EXPECT_EQ(cheapest.status, GroundingStatus::kUnsolvable);
  EXPECT_FALSE(cheapest.stats.focused);
  EXPECT_GT(on_plan_objects(kept.task), on_plan_objects(cheapest.task));

  // The focused bound (factor 1: the goal's level, its h^add) cuts, and a huge factor keeps
  // everything: the full task, exactly, and then not reported as focused.
  const GroundingResult cut = ground_partial(
      task, {.bound_factor = 1.0, .full_below = 0, .preferred_objects = preferred,
             .off_focus_penalty = 1});
  ASSERT_EQ(cut.status, GroundingStatus::kOk) << cut.reason;
  EXPECT_TRUE(cut.stats.partial);
  EXPECT_TRUE(cut.stats.focused);
  EXPECT_LT(cut.task.num_operators(), whole.task.num_operators());
  const GroundingResult all = ground_partial(
      task, {.bound_factor = 1e12, .full_below = 0, .preferred_objects = preferred,
             .off_focus_penalty = 1});
  ASSERT_EQ(all.status, GroundingStatus::kOk);
  EXPECT_FALSE(all.stats.partial);
  EXPECT_FALSE(all.stats.focused);
  EXPECT_EQ(render(all.task, task), render(whole.task, task));
  // Flags of the wrong length are ignored (cost order).
  const GroundingResult wrong = ground_partial(
      task, {.bound_factor = 1.0, .full_below = 0, .preferred_objects = {1, 0},
             .off_focus_penalty = 1});
  EXPECT_FALSE(wrong.stats.focused);
}

TEST(PartialGrounding, NothingCutMeansExactlyTheFullTask) {
  const LiftedTask task = example("mazenamo_10x10.pddl");
  const GroundingResult full = ground(task);
  // A factor past every cost, and a task under the "ground it whole" count, both cut nothing.
  for (const PartialGroundingOptions& options :
       {PartialGroundingOptions{.bound_factor = 1e6, .full_below = 0},
        PartialGroundingOptions{.bound_factor = 1.0, .full_below = 10'000'000}}) {
    const GroundingResult whole = ground_partial(task, options);
    ASSERT_EQ(whole.status, GroundingStatus::kOk);
    EXPECT_FALSE(whole.stats.partial);
    EXPECT_EQ(whole.stats.cost_bound, -1);
    EXPECT_EQ(render(whole.task, task), render(full.task, task));
    EXPECT_EQ(whole.stats.operators, full.stats.operators);
    EXPECT_EQ(whole.stats.state_bytes, full.stats.state_bytes);
  }
}

TEST(PartialGrounding, LargerFactorsKeepMoreUntilNothingIsCut) {
  const LiftedTask task = example("mazenamo_10x10.pddl");
  int64_t previous = 0;
  bool reached_full = false;
  for (double factor = 1.0; factor < 1e4 && !reached_full; factor *= 2) {
    const GroundingResult g = ground_partial(task, {.bound_factor = factor, .full_below = 0});
    ASSERT_EQ(g.status, GroundingStatus::kOk) << g.reason;
    EXPECT_GE(g.stats.operators, previous) << "factor " << factor;
    previous = g.stats.operators;
    reached_full = !g.stats.partial;
  }
  EXPECT_TRUE(reached_full);
  EXPECT_EQ(previous, ground(task).stats.operators);
}

TEST(PartialGrounding, UnreachableGoalIsProvedOnTheFullExploration) {
  // The goal cell is walled in: the exploration never reaches it, runs to completion, and the
  // unsolvability is the full task's (not cut).
  const LiftedTask task = walled_line();
  const GroundingResult g = ground_partial(task, {.bound_factor = 1.0, .full_below = 0});
  EXPECT_EQ(g.status, GroundingStatus::kUnsolvable);
  EXPECT_FALSE(g.stats.partial);
  EXPECT_EQ(g.stats.goal_cost, -1);
}

// goal_reachable_in_relaxation(): the complete exploration without instances answers what
// grounding's own goal check answers, on solvable tasks and on tasks whose goal grounding proves
// unreachable; it stops early on a reachable goal; an expired deadline gives no answer.
TEST(PartialGrounding, GoalReachabilityWithoutInstancesAgreesWithGrounding) {
  const LiftedTask line = walled_line();
  EXPECT_EQ(goal_reachable_in_relaxation(line), std::optional<bool>(false));
  EXPECT_EQ(goal_reachable_in_relaxation(line, Deadline::in_seconds(0)), std::nullopt);

  std::vector<LiftedTask> tasks;
  tasks.push_back(line);
  tasks.push_back(example("mazenamo_10x10.pddl"));
  tasks.push_back(example("mazenamo_15x15.pddl"));
  const std::string ipc = FLAX_TEST_DATA_DIR "/ipc/";
  for (const char* problem : {"blocks/probBLOCKS-4-0.pddl", "gripper/prob01.pddl"}) {
    const std::string path = ipc + problem;
    tasks.push_back(load_task(path.substr(0, path.rfind('/')) + "/domain.pddl", path));
  }
  int unsolvable = 0;
  for (const LiftedTask& task : tasks) {
    const GroundingResult g = ground(task);
    const std::optional<bool> reachable = goal_reachable_in_relaxation(task);
    ASSERT_TRUE(reachable.has_value());
    EXPECT_EQ(*reachable, g.status != GroundingStatus::kUnsolvable) << g.reason;
    unsolvable += g.status == GroundingStatus::kUnsolvable;
  }
  EXPECT_EQ(unsolvable, 1);
}

TEST(PartialGrounding, DeadlineGivesTimeLimit) {
  const LiftedTask task = example("mazenamo_15x15.pddl");
  const GroundingResult g = ground_partial(task, {}, Deadline::in_seconds(0));
  EXPECT_EQ(g.status, GroundingStatus::kTimeLimit);
  EXPECT_EQ(g.task.num_operators(), 0);
}

}  // namespace
}  // namespace flax
