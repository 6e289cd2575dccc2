// The validator on hand-made MazeNamo tasks, a small domain with negation and equality, and an
// IPC task with action costs.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "flax/errors.hpp"
#include "flax/pddl.hpp"
#include "flax/plan.hpp"
#include "plan/maze_fixture.hpp"

namespace flax {
namespace {

const std::string kData = FLAX_TEST_DATA_DIR;  // tests/data: copies of ../shared files

std::shared_ptr<const Domain> mazenamo_domain() {
  static const std::shared_ptr<const Domain> domain =
      load_domain(kData + "/reference/domains/mazenamo.pddl");
  return domain;
}

// #####     0  1  2  3  4
// #R..#     5  6  7  8  9      robot on p6, facing down
// #HL.#    10 11 12 13 14      heavy o12 on p11, light o13 on p12
// #.L.#    15 16 17 18 19      light o18 on p17
// #####    20 21 22 23 24
LiftedTask small_maze(const std::string& goal = "(rAt r p18)") {
  return parse_problem(testing::maze_problem({"#####", "#R..#", "#HL.#", "#.L.#", "#####"}, goal),
                       "<maze>", mazenamo_domain());
}

ValidationResult check(const LiftedTask& task, const std::string& plan_text) {
  return validate(task, parse_plan(plan_text, "<plan>", task));
}

std::vector<std::string> unsatisfied_strings(const ValidationResult& result,
                                             const LiftedTask& task) {
  std::vector<std::string> out;
  for (const GoalLiteral& literal : result.unsatisfied_literals) {
    out.push_back(literal_string(literal, task));
  }
  return out;
}

using Strings = std::vector<std::string>;

TEST(Validator, AcceptsAWalkToTheGoalWithUnitCost) {
  const LiftedTask task = small_maze();
  const ValidationResult result = check(task, R"(
; a walk around the boxes
(TurnLeftWhenDown r)
(MoveForwardWhenRight r p6 p7)
(moveforwardwhenright R P7 P8)   ; names are case-insensitive
(TurnRightWhenRight r)
(MoveForwardWhenDown r p8 p13)
(MoveForwardWhenDown r p13 p18)
)");
  EXPECT_TRUE(result.valid) << result.message;
  EXPECT_EQ(result.cost, 6);
  EXPECT_EQ(result.failed_step, -1);
  EXPECT_EQ(result.message, "valid, cost 6");
  EXPECT_TRUE(result.unmet_goals.empty());
}

TEST(Validator, AcceptsPushPickUpAndStackingOnAHeavyBox) {
  const LiftedTask task = small_maze("(rAt r p12) (upon o13 o12)");
  const ValidationResult result = check(task, R"(
(TurnLeftWhenDown r)
(MoveForwardWhenRight r p6 p7)
(TurnRightWhenRight r)
(PickUpFromGroundWhenDown r o13 p7 p12)
(MoveForwardWhenDown r p7 p12)
(TurnRightWhenDown r)
(PlaceOnObstacleWhenLeft r o13 o12 p12 p11)
)");
  EXPECT_TRUE(result.valid) << result.message;
  EXPECT_EQ(result.cost, 7);
}

TEST(Validator, RejectsPushingABoxIntoAWall) {
  const LiftedTask task = small_maze();
  // The first push moves the heavy box from p11 to p16; the second would move it into the wall
  // on p21, which is never empty.
  const ValidationResult result = check(task, R"(
(PushObstacleWhenDown r o12 p6 p11 p16)
(PushObstacleWhenDown r o12 p11 p16 p21)
)");
  EXPECT_FALSE(result.valid);
  EXPECT_EQ(result.failed_step, 1);
  EXPECT_EQ(result.cost, 1);
  EXPECT_EQ(unsatisfied_strings(result, task), Strings{"(posempty p21)"});
  ASSERT_EQ(result.unsatisfied.size(), 1u);
  EXPECT_EQ(task.atom_string(result.unsatisfied[0]), "(posempty p21)");
  EXPECT_EQ(result.message,
            "step 2 (pushobstaclewhendown r o12 p11 p16 p21): unsatisfied precondition "
            "(posempty p21)");
}

TEST(Validator, RejectsPushingAWall) {
  const LiftedTask task = small_maze();
  // Facing up from p6, the cell above holds a wall: no cell lies beyond it (the step names p6,
  // the robot's own, empty cell) and a wall is neither on the ground, clear nor movable.
  const ValidationResult result = check(task, R"(
(TurnLeftWhenDown r)
(TurnLeftWhenRight r)
(PushObstacleWhenUp r o2 p6 p1 p6)
)");
  EXPECT_EQ(result.failed_step, 2);
  EXPECT_EQ(unsatisfied_strings(result, task),
            (Strings{"(upto p6 p1)", "(onground o2)", "(clear o2)", "(ismoveable o2)"}));
}

TEST(Validator, RejectsPickingUpAHeavyBox) {
  const LiftedTask task = small_maze();
  const ValidationResult result = check(task, "(PickUpFromGroundWhenDown r o12 p6 p11)\n");
  EXPECT_FALSE(result.valid);
  EXPECT_EQ(result.failed_step, 0);
  EXPECT_EQ(result.cost, 0);
  EXPECT_EQ(unsatisfied_strings(result, task), Strings{"(islight o12)"});
}

TEST(Validator, RejectsPlacingALightBoxOnALightBox) {
  const LiftedTask task = small_maze();
  const ValidationResult result = check(task, R"(
(TurnLeftWhenDown r)
(MoveForwardWhenRight r p6 p7)
(TurnRightWhenRight r)
(PickUpFromGroundWhenDown r o13 p7 p12)
(MoveForwardWhenDown r p7 p12)
(PlaceOnObstacleWhenDown r o13 o18 p12 p17)
)");
  EXPECT_EQ(result.failed_step, 5);
  EXPECT_EQ(result.cost, 5);
  EXPECT_EQ(unsatisfied_strings(result, task), Strings{"(isheavy o18)"});
}

TEST(Validator, RejectsMovingIntoAnOccupiedCell) {
  const LiftedTask task = small_maze();
  const ValidationResult result = check(task, "(MoveForwardWhenDown r p6 p11)\n");
  EXPECT_EQ(result.failed_step, 0);
  EXPECT_EQ(unsatisfied_strings(result, task), Strings{"(posempty p11)"});
}

TEST(Validator, RejectsAStepWhoseCellIsVacatedOnlyLater) {
  const LiftedTask task = small_maze();
  // Picking up the light box from p12 empties it; walking there before that is not allowed.
  const ValidationResult result = check(task, R"(
(TurnLeftWhenDown r)
(MoveForwardWhenRight r p6 p7)
(TurnRightWhenRight r)
(MoveForwardWhenDown r p7 p12)
)");
  EXPECT_EQ(result.failed_step, 3);
  EXPECT_EQ(unsatisfied_strings(result, task), Strings{"(posempty p12)"});
}

TEST(Validator, ReportsUnmetGoals) {
  const LiftedTask task = small_maze("(rAt r p18) (holding r o13)");
  const ValidationResult result = check(task, R"(
(TurnLeftWhenDown r)
(MoveForwardWhenRight r p6 p7)
)");
  EXPECT_FALSE(result.valid);
  EXPECT_EQ(result.failed_step, -1);
  EXPECT_EQ(result.cost, 2);
  ASSERT_EQ(result.unmet_goals.size(), 2u);
  EXPECT_EQ(literal_string(result.unmet_goals[0], task), "(rat r p18)");
  EXPECT_EQ(literal_string(result.unmet_goals[1], task), "(holding r o13)");
  EXPECT_EQ(result.message, "goal not reached after 2 steps: unmet (rat r p18), (holding r o13)");
}

TEST(Validator, EmptyPlanIsValidOnlyWhenTheGoalHoldsInitially) {
  const LiftedTask at_start = small_maze("(rAt r p6)");
  EXPECT_TRUE(validate(at_start, Plan{}).valid);
  const LiftedTask elsewhere = small_maze();
  EXPECT_FALSE(validate(elsewhere, Plan{}).valid);
}

TEST(Validator, RejectsArgumentsOfTheWrongType) {
  const LiftedTask task = small_maze();
  // o12 is an obstacle where the schema wants a pos: the step is refused before preconditions.
  const ValidationResult result = check(task, "(MoveForwardWhenDown r o12 p11)\n");
  EXPECT_EQ(result.failed_step, 0);
  EXPECT_TRUE(result.unsatisfied_literals.empty());
  EXPECT_EQ(result.step_problem, "argument 2 (?p1) is 'o12' of type obstacle, expected pos");
}

TEST(Validator, RejectsMalformedHandBuiltSteps) {
  const LiftedTask task = small_maze();
  Plan bad_action{{PlanStep{999, {}}}};
  EXPECT_EQ(validate(task, bad_action).failed_step, 0);
  Plan bad_object{{PlanStep{*task.domain->find_action("turnleftwhendown"), {12345}}}};
  const ValidationResult result = validate(task, bad_object);
  EXPECT_EQ(result.failed_step, 0);
  EXPECT_NE(result.step_problem.find("object id 12345"), std::string::npos);
  Plan bad_arity{{PlanStep{*task.domain->find_action("turnleftwhendown"), {}}}};
  EXPECT_EQ(validate(task, bad_arity).step_problem,
            "action 'turnleftwhendown' takes 1 arguments, got 0");
}

TEST(Validator, SimulateListsEveryStateAndStopsAtTheFailingStep) {
  const LiftedTask task = small_maze();
  const Plan plan = parse_plan(R"(
(TurnLeftWhenDown r)
(MoveForwardWhenRight r p6 p7)
(MoveForwardWhenRight r p7 p12)
(TurnRightWhenRight r)
)",
                               "<plan>", task);
  const auto states = simulate(task, plan);
  // Step 3 is not applicable (p12 is not right of p7), so: init, after step 1, after step 2.
  ASSERT_EQ(states.size(), 3u);
  EXPECT_EQ(states[0], task.init);
  const auto contains = [&](const std::vector<GroundAtom>& state, const std::string& text) {
    for (const GroundAtom& atom : state) {
      if (task.atom_string(atom) == text) return true;
    }
    return false;
  };
  EXPECT_TRUE(contains(states[1], "(dirisright r)"));
  EXPECT_FALSE(contains(states[1], "(dirisdown r)"));
  EXPECT_TRUE(contains(states[2], "(rat r p7)"));
  EXPECT_FALSE(contains(states[2], "(rat r p6)"));
  for (const auto& state : states) EXPECT_TRUE(std::is_sorted(state.begin(), state.end()));
  EXPECT_EQ(states[2].size(), task.init.size());
}

// A domain with what MazeNamo lacks: negative preconditions, equality, constants, a type
// hierarchy, and an action that deletes and adds the same atom.
constexpr const char* kLogicDomain = R"(
(define (domain logic)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types block - object heavy - block)
  (:constants table - object)
  (:predicates (on ?x - object ?y - object) (free ?x - object) (marked ?x - object))
  (:action stack
    :parameters (?x - block ?y - object)
    :precondition (and (free ?x) (not (= ?x ?y)) (not (marked ?x)))
    :effect (and (on ?x ?y) (not (free ?x))))
  (:action same
    :parameters (?x - block ?y - block)
    :precondition (= ?x ?y)
    :effect (marked ?x))
  (:action refresh
    :parameters (?x - block)
    :precondition (free ?x)
    :effect (and (not (free ?x)) (free ?x) (on ?x table))))
)";

constexpr const char* kLogicProblem = R"(
(define (problem logic1) (:domain logic)
  (:objects a b - block h - heavy)
  (:init (free a) (free b) (free h) (marked b))
  (:goal (and (on a table) (free a) (not (free h)))))
)";

LiftedTask logic_task() {
  return parse_problem(kLogicProblem, "<logic problem>", parse_domain(kLogicDomain, "<logic>"));
}

TEST(Validator, NegativePreconditionFails) {
  const LiftedTask task = logic_task();
  const ValidationResult result = check(task, "(stack b a)\n");
  EXPECT_EQ(result.failed_step, 0);
  EXPECT_EQ(unsatisfied_strings(result, task), Strings{"(not (marked b))"});
  ASSERT_EQ(result.unsatisfied.size(), 1u);
  EXPECT_EQ(task.atom_string(result.unsatisfied[0]), "(marked b)");
}

TEST(Validator, EqualityPreconditions) {
  const LiftedTask task = logic_task();
  EXPECT_EQ(unsatisfied_strings(check(task, "(stack a a)\n"), task), Strings{"(not (= a a))"});
  EXPECT_EQ(unsatisfied_strings(check(task, "(same a b)\n"), task), Strings{"(= a b)"});
  EXPECT_EQ(check(task, "(same a a)\n").failed_step, -1);
}

TEST(Validator, SubtypesMatchAndSupertypesDoNot) {
  const LiftedTask task = logic_task();
  // h is heavy, a subtype of block: fine for ?x - block. The constant table is only an object.
  EXPECT_EQ(check(task, "(stack h table)\n").failed_step, -1);
  const ValidationResult result = check(task, "(refresh table)\n");
  EXPECT_EQ(result.failed_step, 0);
  EXPECT_EQ(result.step_problem, "argument 1 (?x) is 'table' of type object, expected block");
}

TEST(Validator, AddWinsOverDeleteAndNegatedGoalsCount) {
  const LiftedTask task = logic_task();
  // refresh deletes and adds (free a): it stays true. The goal wants (not (free h)).
  EXPECT_TRUE(check(task, "(refresh a)\n(stack h a)\n").valid);
  const ValidationResult result = check(task, "(refresh a)\n");
  EXPECT_FALSE(result.valid);
  ASSERT_EQ(result.unmet_goals.size(), 1u);
  EXPECT_EQ(literal_string(result.unmet_goals[0], task), "(not (free h))");
}

std::string optimal_cost(const std::string& problem) {
  std::ifstream table(kData + "/ipc/optimal_costs.tsv");
  std::string line;
  while (std::getline(table, line)) {
    std::istringstream fields(line);
    std::string domain_file, problem_file, cost;
    fields >> domain_file >> problem_file >> cost;
    if (problem_file == problem) return cost;
  }
  return "";
}

// elevators p01 by hand: the slow lifts shuttle the three passengers; the fast lift stays idle.
constexpr const char* kElevatorsP01Plan = R"(
(board p2 slow0-0 n2 n0 n1)
(move-down-slow slow0-0 n2 n1)
(leave p2 slow0-0 n1 n1 n0)
(move-up-slow slow0-0 n1 n3)
(board p1 slow0-0 n3 n0 n1)
(move-up-slow slow0-0 n3 n4)
(leave p1 slow0-0 n4 n1 n0)
(board p1 slow1-0 n4 n0 n1)
(move-up-slow slow1-0 n4 n6)
(leave p1 slow1-0 n6 n1 n0)
(move-up-slow slow1-0 n6 n8)
(board p0 slow1-0 n8 n0 n1)
(move-down-slow slow1-0 n8 n4)
(leave p0 slow1-0 n4 n1 n0)
)";

TEST(Validator, ActionCostsOnElevators) {
  const std::string dir = kData + "/ipc/elevators-opt08-strips/";
  const LiftedTask task = load_task(dir + "domain.pddl", dir + "p01.pddl");
  ASSERT_TRUE(task.uses_action_costs());
  const Plan plan = parse_plan(kElevatorsP01Plan, "<p01 plan>", task);
  const ValidationResult result = validate(task, plan);
  ASSERT_TRUE(result.valid) << result.message;
  // 6 + 7 + 6 + 7 + 7 + 9: only the moves cost; this hand plan happens to be optimal.
  EXPECT_EQ(result.cost, 42);
  EXPECT_EQ(std::to_string(result.cost), optimal_cost("elevators-opt08-strips/p01.pddl"));
  EXPECT_NE(write_plan(plan, task).find("; cost = 42 (general cost)"), std::string::npos);

  // The same plan with a wrong floor count: the capacity precondition names the atom.
  Plan broken = plan;
  broken.steps[0].args[4] = *task.find_object("n2");
  const ValidationResult wrong = validate(task, broken);
  EXPECT_EQ(wrong.failed_step, 0);
  EXPECT_EQ(unsatisfied_strings(wrong, task), (Strings{"(next n0 n2)"}));
}

TEST(Validator, FastLiftPrefixCostsTravelFast) {
  const std::string dir = kData + "/ipc/elevators-opt08-strips/";
  const LiftedTask task = load_task(dir + "domain.pddl", dir + "p01.pddl");
  const ValidationResult result =
      check(task, "(move-up-fast fast0 n0 n4)\n(move-down-fast fast0 n4 n2)\n");
  EXPECT_FALSE(result.valid);  // the goal is far away
  EXPECT_EQ(result.failed_step, -1);
  EXPECT_EQ(result.cost, 13 + 7);
}

}  // namespace
}  // namespace flax
