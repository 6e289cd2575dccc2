// Grounding on small hand-checked tasks: operator counts, typing, either, constants, equality,
// negative preconditions, action costs, no-op removal, unsolvable goals, deadlines, variables.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "flax/ground_task.hpp"
#include "flax/pddl.hpp"
#include "ground/ground_checks.hpp"

namespace flax {
namespace {

using testing::check_against_strips;
using testing::check_contract;
using testing::task_from_text;

const char* kTypedDomain = R"(
(define (domain typed)
  (:requirements :strips :typing)
  (:types vehicle place - object truck car - vehicle)
  (:constants depot - place)
  (:predicates (at ?v - vehicle ?p - place) (road ?a ?b - place) (fuelled ?t - truck)
               (marked ?x - object))
  (:action drive
    :parameters (?v - vehicle ?from ?to - place)
    :precondition (and (at ?v ?from) (road ?from ?to))
    :effect (and (at ?v ?to) (not (at ?v ?from))))
  (:action refuel
    :parameters (?t - truck)
    :precondition (at ?t depot)
    :effect (fuelled ?t))
  (:action mark
    :parameters (?x - (either car place))
    :precondition (and)
    :effect (marked ?x))
  (:action wait
    :parameters (?v - vehicle ?p - place)
    :precondition (at ?v ?p)
    :effect (at ?v ?p)))
)";

std::string typed_problem(const std::string& goal) {
  return R"(
(define (problem typed-1) (:domain typed)
  (:objects t1 - truck c1 - car a b e - place)
  (:init (at t1 a) (at c1 b) (road a b) (road b depot) (road depot a))
  (:goal )" +
         goal + "))";
}

std::multiset<std::string> names_of(const GroundTask& g, const LiftedTask& t) {
  std::multiset<std::string> names;
  for (const GroundOperator& op : g.operators) names.insert(operator_name(op, t));
  return names;
}

TEST(Ground, TypingEitherConstantsAndNoOps) {
  LiftedTask task = task_from_text(kTypedDomain, typed_problem("(fuelled t1)"));
  GroundingResult r = ground(task);
  ASSERT_EQ(r.status, GroundingStatus::kOk) << r.reason;
  // drive: 2 vehicles x 3 roads (every place is reachable for both); refuel: the truck only;
  // mark: the car and the four places (either car place), not the truck; wait changes nothing.
  const std::multiset<std::string> expected = {
      "(drive t1 a b)",     "(drive t1 b depot)", "(drive t1 depot a)", "(drive c1 a b)",
      "(drive c1 b depot)", "(drive c1 depot a)", "(refuel t1)",        "(mark c1)",
      "(mark depot)",       "(mark a)",           "(mark b)",           "(mark e)"};
  EXPECT_EQ(names_of(r.task, task), expected);
  EXPECT_EQ(r.stats.operators, 12);
  EXPECT_TRUE(r.task.unit_cost);
  check_contract(r.task);
  // Canonical order: by schema, then by argument names.
  EXPECT_EQ(operator_name(r.task.operators.front(), task), "(drive c1 a b)");
  // Each vehicle's position is one variable without a "none" value.
  int position_variables = 0;
  for (const GroundVariable& var : r.task.variables) {
    if (var.domain_size() == 3 &&
        std::count(var.value_atoms.begin(), var.value_atoms.end(), -1) == 0) {
      ++position_variables;
    }
  }
  EXPECT_EQ(position_variables, 2);
  EXPECT_EQ(r.stats.mutex_groups, 2);
  check_against_strips(task, r.task, 5, 30, 1);
}

TEST(Ground, UnreachableGoalIsUnsolvable) {
  LiftedTask task = task_from_text(kTypedDomain, typed_problem("(at t1 e)"));
  GroundingResult r = ground(task);
  EXPECT_EQ(r.status, GroundingStatus::kUnsolvable);
  EXPECT_NE(r.reason.find("(at t1 e)"), std::string::npos) << r.reason;
  EXPECT_TRUE(r.task.operators.empty());

  LiftedTask static_goal = task_from_text(kTypedDomain, typed_problem("(road a e)"));
  GroundingResult s = ground(static_goal);
  EXPECT_EQ(s.status, GroundingStatus::kUnsolvable);
  EXPECT_NE(s.reason.find("(road a e)"), std::string::npos) << s.reason;
}

TEST(Ground, ExpiredDeadline) {
  LiftedTask task = task_from_text(kTypedDomain, typed_problem("(fuelled t1)"));
  GroundingResult r = ground(task, Deadline::in_seconds(0));
  EXPECT_EQ(r.status, GroundingStatus::kTimeLimit);
}

const char* kSwitchDomain = R"(
(define (domain switches)
  (:requirements :strips :negative-preconditions :equality :action-costs)
  (:predicates (on ?s) (broken ?s) (linked ?a ?b))
  (:functions (total-cost) - number (press-cost ?s) - number)
  (:action turn-on
    :parameters (?s)
    :precondition (and (not (on ?s)) (not (broken ?s)))
    :effect (and (on ?s) (increase (total-cost) (press-cost ?s))))
  (:action turn-off
    :parameters (?s)
    :precondition (on ?s)
    :effect (and (not (on ?s)) (increase (total-cost) 2)))
  (:action couple
    :parameters (?a ?b)
    :precondition (and (on ?a) (linked ?a ?b) (not (= ?a ?b)))
    :effect (on ?b)))
)";

const char* kSwitchProblem = R"(
(define (problem switches-1) (:domain switches)
  (:objects s1 s2 s3)
  (:init (broken s3) (linked s1 s2) (linked s2 s2) (linked s1 s3)
         (= (press-cost s1) 5) (= (press-cost s2) 7) (= (press-cost s3) 1) (= (total-cost) 0))
  (:goal (and (on s2) (not (on s1))))
  (:metric minimize (total-cost)))
)";

TEST(Ground, EqualityNegativePreconditionsAndCosts) {
  LiftedTask task = task_from_text(kSwitchDomain, kSwitchProblem);
  GroundingResult r = ground(task);
  ASSERT_EQ(r.status, GroundingStatus::kOk) << r.reason;
  // turn-on: s3 is statically broken; couple: (s2 s2) fails the inequality, s3 is reached only
  // through (couple s1 s3), so turn-off applies to all three.
  std::map<std::string, int64_t> cost;
  for (const GroundOperator& op : r.task.operators) cost[operator_name(op, task)] = op.cost;
  const std::map<std::string, int64_t> expected = {
      {"(turn-on s1)", 5},  {"(turn-on s2)", 7},   {"(turn-off s1)", 2}, {"(turn-off s2)", 2},
      {"(turn-off s3)", 2}, {"(couple s1 s2)", 0}, {"(couple s1 s3)", 0}};
  EXPECT_EQ(cost, expected);
  EXPECT_FALSE(r.task.unit_cost);
  // Atoms that occur negated are binary variables.
  for (const GroundVariable& var : r.task.variables) EXPECT_EQ(var.domain_size(), 2);
  EXPECT_EQ(r.task.goal.size(), 2u);
  check_contract(r.task);
  check_against_strips(task, r.task, 5, 30, 2);
}

TEST(Ground, UnitCostsWithoutMetric) {
  std::string problem = kSwitchProblem;
  problem.erase(problem.find("(:metric"), std::string("(:metric minimize (total-cost))").size());
  LiftedTask task = task_from_text(kSwitchDomain, problem);
  GroundingResult r = ground(task);
  ASSERT_EQ(r.status, GroundingStatus::kOk) << r.reason;
  EXPECT_TRUE(r.task.unit_cost);
  for (const GroundOperator& op : r.task.operators) EXPECT_EQ(op.cost, 1);
}

// `zap` deletes (at home) without requiring it: merging (at home) into the robot's position
// variable would need a conditional effect, so it must become a binary variable.
const char* kZapDomain = R"(
(define (domain zap)
  (:requirements :strips)
  (:constants home)
  (:predicates (at ?p) (adj ?a ?b) (armed))
  (:action move :parameters (?a ?b) :precondition (and (at ?a) (adj ?a ?b))
    :effect (and (at ?b) (not (at ?a))))
  (:action zap :parameters () :precondition (armed) :effect (and (not (at home)) (not (armed)))))
)";

const char* kZapProblem = R"(
(define (problem zap-1) (:domain zap)
  (:objects x y)
  (:init (at home) (adj home x) (adj x y) (adj y home) (armed))
  (:goal (at y)))
)";

TEST(Ground, DeletesWithoutPreconditionStayExpressible) {
  LiftedTask task = task_from_text(kZapDomain, kZapProblem);
  GroundingResult r = ground(task);
  ASSERT_EQ(r.status, GroundingStatus::kOk) << r.reason;
  EXPECT_EQ(r.stats.operators, 4);
  check_contract(r.task);
  const FactPair home = r.task.atom_facts.at(std::distance(
      r.task.atoms.begin(),
      std::find_if(r.task.atoms.begin(), r.task.atoms.end(),
                   [&](const GroundAtom& a) { return task.atom_string(a) == "(at home)"; })));
  EXPECT_EQ(r.task.variables[home.var].domain_size(), 2);
  check_against_strips(task, r.task, 10, 20, 3);
}

TEST(Ground, OperatorName) {
  LiftedTask task = task_from_text(kTypedDomain, typed_problem("(fuelled t1)"));
  GroundOperator op;
  op.action = *task.domain->find_action("drive");
  op.args = {*task.find_object("t1"), *task.find_object("a"), *task.find_object("depot")};
  EXPECT_EQ(operator_name(op, task), "(drive t1 a depot)");
}

}  // namespace
}  // namespace flax
