// Partial grounding (ground_partial): a cut task is a sub-task of the full one (same initial state
// and goal, a subset of the operators), a task it cannot cut grounds exactly as ground() grounds
// it, and the bound grows with the factor until nothing is cut.
#include <gtest/gtest.h>

#include <set>
#include <string>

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
  const LiftedTask task = testing::task_from_text(R"(
(define (domain line) (:requirements :strips)
  (:predicates (at ?x) (link ?x ?y))
  (:action go :parameters (?x ?y) :precondition (and (at ?x) (link ?x ?y))
   :effect (and (at ?y) (not (at ?x)))))
)", R"(
(define (problem line-1) (:domain line) (:objects a b c d)
  (:init (at a) (link a b) (link b a) (link c d))
  (:goal (at d)))
)");
  const GroundingResult g = ground_partial(task, {.bound_factor = 1.0, .full_below = 0});
  EXPECT_EQ(g.status, GroundingStatus::kUnsolvable);
  EXPECT_FALSE(g.stats.partial);
  EXPECT_EQ(g.stats.goal_cost, -1);
}

TEST(PartialGrounding, DeadlineGivesTimeLimit) {
  const LiftedTask task = example("mazenamo_15x15.pddl");
  const GroundingResult g = ground_partial(task, {}, Deadline::in_seconds(0));
  EXPECT_EQ(g.status, GroundingStatus::kTimeLimit);
  EXPECT_EQ(g.task.num_operators(), 0);
}

}  // namespace
}  // namespace flax
