// The IPC plan format: reading, writing, errors with exact positions, moving plans between tasks.
#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "flax/errors.hpp"
#include "flax/pddl.hpp"
#include "flax/plan.hpp"
#include "plan/maze_fixture.hpp"

namespace flax {
namespace {

const std::string kData = FLAX_TEST_DATA_DIR;  // tests/data: copies of ../shared files

LiftedTask small_maze() {
  static const std::shared_ptr<const Domain> domain =
      load_domain(kData + "/reference/domains/mazenamo.pddl");
  return parse_problem(
      testing::maze_problem({"#####", "#R..#", "#HL.#", "#.L.#", "#####"}, "(rAt r p18)"), "<maze>",
      domain);
}

TEST(PlanFormat, ReadsStepsCommentsBlankLinesAnyCaseAndLineEndings) {
  const LiftedTask task = small_maze();
  const std::string text =
      "\xEF\xBB\xBF; produced by hand\r\n"
      "\r\n"
      "   (TurnLeftWhenDown r)   ; first turn\r\n"
      "\t(MOVEFORWARDWHENRIGHT R P6 P7)\n"
      "(moveforwardwhenright r p7 p8)\n"
      "; cost = 3 (unit cost)";
  const Plan plan = parse_plan(text, "plan.txt", task);
  ASSERT_EQ(plan.steps.size(), 3u);
  EXPECT_EQ(step_string(plan.steps[0], task), "(turnleftwhendown r)");
  EXPECT_EQ(step_string(plan.steps[1], task), "(moveforwardwhenright r p6 p7)");
  EXPECT_EQ(plan.steps[2].action, *task.domain->find_action("moveforwardwhenright"));
  EXPECT_EQ(plan.steps[2].args,
            (std::vector<ObjectId>{*task.find_object("r"), *task.find_object("p7"),
                                   *task.find_object("p8")}));
}

TEST(PlanFormat, EmptyTextIsTheEmptyPlan) {
  const LiftedTask task = small_maze();
  EXPECT_TRUE(parse_plan("", "plan.txt", task).steps.empty());
  EXPECT_TRUE(parse_plan("; nothing to do\n\n", "plan.txt", task).steps.empty());
}

TEST(PlanFormat, WritesOneStepPerLineAndTheUnitCost) {
  const LiftedTask task = small_maze();
  const Plan plan =
      parse_plan("(TurnLeftWhenDown r)\n(MoveForwardWhenRight r p6 p7)\n", "plan.txt", task);
  const std::string text = write_plan(plan, task);
  EXPECT_EQ(text, "(turnleftwhendown r)\n(moveforwardwhenright r p6 p7)\n; cost = 2 (unit cost)\n");
  EXPECT_EQ(parse_plan(text, "again.txt", task), plan);
  EXPECT_EQ(write_plan(Plan{}, task), "; cost = 0 (unit cost)\n");
}

struct MalformedPlan {
  const char* name;  // the test's parameter name: PlanErrors.NameFileLineAndColumn/<name>
  const char* text;
  const char* message;
};

// gtest prints a test's parameter when it fails or is listed; the name says which case it is.
void PrintTo(const MalformedPlan& plan, std::ostream* os) { *os << plan.name; }

std::string case_name(const ::testing::TestParamInfo<MalformedPlan>& info) {
  return info.param.name;
}

class PlanErrors : public ::testing::TestWithParam<MalformedPlan> {};

TEST_P(PlanErrors, NameFileLineAndColumn) {
  const LiftedTask task = small_maze();
  try {
    parse_plan(GetParam().text, "plan.txt", task);
    FAIL() << "accepted: " << GetParam().text;
  } catch (const ParseError& error) {
    EXPECT_EQ(std::string(error.what()), GetParam().message);
    EXPECT_EQ(error.code(), ExitCode::kBadInput);
    EXPECT_EQ(error.where().file, "plan.txt");
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, PlanErrors,
    ::testing::Values(
        MalformedPlan{"unknown_action", "(TurnLeftWhenDown r)\n(Fly r p7)\n",
                      "plan.txt:2:2: unknown action 'Fly', expected an action of domain "
                      "'mazenamo'"},
        MalformedPlan{"unknown_object_after_a_comment", "; comment\n\n(TurnLeftWhenDown q)",
                      "plan.txt:3:19: unknown object 'q', expected an object of problem "
                      "'hand_made'"},
        MalformedPlan{"unknown_cell", "(MoveForwardWhenDown r p6 p99)",
                      "plan.txt:1:27: unknown object 'p99', expected an object of problem "
                      "'hand_made'"},
        MalformedPlan{"too_many_arguments", "  (TurnLeftWhenDown r r)",
                      "plan.txt:1:3: wrong number of arguments: action 'turnleftwhendown' "
                      "takes 1, got 2"},
        MalformedPlan{"too_few_arguments", "(MoveForwardWhenDown r p6)",
                      "plan.txt:1:1: wrong number of arguments: action 'moveforwardwhendown' "
                      "takes 3, got 2"},
        MalformedPlan{"step_across_two_lines", "(TurnLeftWhenDown r\n)",
                      "plan.txt:1:1: unbalanced parentheses: '(' is not closed, expected ')' "
                      "before the end of the line (a step takes exactly one line)"},
        MalformedPlan{"close_inside_a_comment",
                      "(TurnLeftWhenDown r ; ) in a comment does not count",
                      "plan.txt:1:1: unbalanced parentheses: '(' is not closed, expected ')' "
                      "before the end of the line (a step takes exactly one line)"},
        MalformedPlan{"close_without_open", ")",
                      "plan.txt:1:1: unbalanced parentheses: ')' without a matching '(', "
                      "expected '(' to start a step"},
        MalformedPlan{"extra_close", "(TurnLeftWhenDown r))",
                      "plan.txt:1:21: unbalanced parentheses: ')' without a matching '(', "
                      "expected the end of the line or a ';' comment"},
        MalformedPlan{"nested_parenthesis", "(TurnLeftWhenDown (r))",
                      "plan.txt:1:19: unexpected '(' inside a step, expected an object name or "
                      "')'"},
        MalformedPlan{"empty_step", "()",
                      "plan.txt:1:1: empty step '()', expected an action name and its "
                      "arguments"},
        MalformedPlan{"step_without_parentheses", "\n  TurnLeftWhenDown r",
                      "plan.txt:2:3: unexpected 'TurnLeftWhenDown', expected '(' to start a "
                      "step or ';' to start a comment"},
        MalformedPlan{"numbered_step", "0: (TurnLeftWhenDown r) [1]",
                      "plan.txt:1:1: unexpected '0:', expected '(' to start a step or ';' to "
                      "start a comment"},
        MalformedPlan{"two_steps_on_a_line", "(TurnLeftWhenDown r) (TurnLeftWhenRight r)",
                      "plan.txt:1:22: unexpected '(' after the step, expected one step per line "
                      "(a ';' comment may follow)"},
        MalformedPlan{"text_after_the_step", "(TurnLeftWhenDown r) x",
                      "plan.txt:1:22: unexpected 'x' after the step, expected one step per line "
                      "(a ';' comment may follow)"},
        MalformedPlan{"control_characters", "\x01\x02\x7f",
                      "plan.txt:1:1: unexpected '\\x01\\x02\\x7f', expected '(' to start a step "
                      "or ';' to start a comment"}),
    case_name);

TEST(PlanFormat, LoadPlanReportsAMissingFile) {
  const LiftedTask task = small_maze();
  try {
    load_plan("/nonexistent/plan.txt", task);
    FAIL();
  } catch (const FlaxError& error) {
    EXPECT_EQ(error.code(), ExitCode::kBadInput);
    EXPECT_NE(std::string(error.what()).find("/nonexistent/plan.txt"), std::string::npos);
  }
}

TEST(PlanFormat, TranslatesBetweenARestrictedAndTheFullTask) {
  const LiftedTask full = small_maze();
  std::vector<ObjectId> keep;
  for (const char* name : {"r", "p6", "p7", "p8", "p13", "p18"}) {
    keep.push_back(*full.find_object(name));
  }
  const LiftedTask small = full.restrict(keep);
  ASSERT_LT(small.num_objects(), full.num_objects());
  const Plan on_small = parse_plan(
      "(TurnLeftWhenDown r)\n(MoveForwardWhenRight r p6 p7)\n(MoveForwardWhenRight r p7 p8)\n"
      "(TurnRightWhenRight r)\n(MoveForwardWhenDown r p8 p13)\n(MoveForwardWhenDown r p13 p18)\n",
      "plan.txt", small);
  EXPECT_TRUE(validate(small, on_small).valid);
  const std::optional<Plan> on_full = translate_plan(on_small, small, full);
  ASSERT_TRUE(on_full.has_value());
  EXPECT_EQ(write_plan(*on_full, full), write_plan(on_small, small));
  EXPECT_TRUE(validate(full, *on_full).valid);
  // Back again works; a plan naming an object the small task lacks does not translate.
  EXPECT_EQ(translate_plan(*on_full, full, small), on_small);
  const Plan needs_box = parse_plan("(PickUpFromGroundWhenDown r o13 p7 p12)\n", "p", full);
  EXPECT_FALSE(translate_plan(needs_box, full, small).has_value());
}

}  // namespace
}  // namespace flax
