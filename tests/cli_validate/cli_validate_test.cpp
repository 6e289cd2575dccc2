// `flax validate` end to end: the built binary, its output and its exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "plan/maze_fixture.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kData = FLAX_TEST_DATA_DIR;  // tests/data: copies of ../shared files
const std::string kMazeDomain = kData + "/reference/domains/mazenamo.pddl";

struct Outcome {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class FlaxValidate : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(FLAX_BINARY)) << "build the flax target first: " << FLAX_BINARY;
    dir_ = fs::temp_directory_path() /
           ("flax_cli_validate_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    // #####     0  1  2  3  4
    // #R..#     5  6  7  8  9
    // #HL.#    10 11 12 13 14
    // #.L.#    15 16 17 18 19
    // #####    20 21 22 23 24
    problem_ = write(
        "maze.pddl",
        flax::testing::maze_problem({"#####", "#R..#", "#HL.#", "#.L.#", "#####"}, "(rAt r p18)"));
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }

  Outcome flax(const std::string& arguments) {
    const fs::path out = dir_ / "stdout.txt";
    const fs::path err = dir_ / "stderr.txt";
    const std::string command = std::string("'") + FLAX_BINARY + "' " + arguments + " >'" +
                                out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(command.c_str());
    Outcome run;
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.out = slurp(out);
    run.err = slurp(err);
    return run;
  }

  Outcome validate(const std::string& plan_text) {
    const std::string plan = write("plan.txt", plan_text);
    return flax("validate '" + kMazeDomain + "' '" + problem_ + "' '" + plan + "'");
  }

  fs::path dir_;
  std::string problem_;
};

TEST_F(FlaxValidate, ValidPlanPrintsItsCostAndExitsZero) {
  const Outcome run = validate(
      "(TurnLeftWhenDown r)\n(MoveForwardWhenRight r p6 p7)\n(MoveForwardWhenRight r p7 p8)\n"
      "(TurnRightWhenRight r)\n(MoveForwardWhenDown r p8 p13)\n(MoveForwardWhenDown r p13 p18)\n"
      "; cost = 6 (unit cost)\n");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, "valid, cost 6\n");
  EXPECT_EQ(run.err, "");
}

TEST_F(FlaxValidate, FailingStepIsNamedWithItsUnsatisfiedPreconditions) {
  const Outcome run = validate(
      "(TurnLeftWhenDown r)\n(TurnRightWhenRight r)\n"
      "(PickUpFromGroundWhenDown r o12 p6 p11)\n");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out,
            "invalid: step 3 of 3 is not applicable: (pickupfromgroundwhendown r o12 p6 p11)\n"
            "  unsatisfied precondition: (islight o12)\n");
}

TEST_F(FlaxValidate, PushIntoAWallListsEveryUnsatisfiedPrecondition) {
  const Outcome run = validate(
      "(PushObstacleWhenDown r o12 p6 p11 p16)\n"
      "(PushObstacleWhenDown r o12 p11 p16 p21)\n");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out,
            "invalid: step 2 of 2 is not applicable: (pushobstaclewhendown r o12 p11 p16 p21)\n"
            "  unsatisfied precondition: (posempty p21)\n");
}

TEST_F(FlaxValidate, WrongArgumentTypeIsExplained) {
  const Outcome run = validate("(MoveForwardWhenDown r o12 p11)\n");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out,
            "invalid: step 1 of 1 is not applicable: (moveforwardwhendown r o12 p11)\n"
            "  argument 2 (?p1) is 'o12' of type obstacle, expected pos\n");
}

TEST_F(FlaxValidate, UnmetGoalIsReported) {
  const Outcome run = validate("(TurnLeftWhenDown r)\n(MoveForwardWhenRight r p6 p7)\n");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out,
            "invalid: all 2 steps apply, but the goal does not hold\n"
            "  unmet goal: (rat r p18)\n");
}

TEST_F(FlaxValidate, QuietPrintsNothing) {
  const std::string empty_plan = write("empty.txt", "");
  const Outcome run =
      flax("validate -q '" + kMazeDomain + "' '" + problem_ + "' '" + empty_plan + "'");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err, "");
}

TEST_F(FlaxValidate, UnknownActionIsBadInputWithPosition) {
  const std::string plan = write("plan.txt", "; two steps\n(TurnLeftWhenDown r)\n  (Jump r p7)\n");
  const Outcome run = flax("validate '" + kMazeDomain + "' '" + problem_ + "' '" + plan + "'");
  EXPECT_EQ(run.exit_code, 33);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err, plan +
                         ":3:4: unknown action 'Jump', expected an action of domain "
                         "'mazenamo'\n");
}

TEST_F(FlaxValidate, UnknownObjectAndUnbalancedParenthesesAreBadInput) {
  Outcome run = validate("(TurnLeftWhenDown robot)\n");
  EXPECT_EQ(run.exit_code, 33);
  EXPECT_NE(run.err.find("plan.txt:1:19: unknown object 'robot'"), std::string::npos) << run.err;
  run = validate("(TurnLeftWhenDown r\n");
  EXPECT_EQ(run.exit_code, 33);
  EXPECT_NE(run.err.find("plan.txt:1:1: unbalanced parentheses"), std::string::npos) << run.err;
}

TEST_F(FlaxValidate, MissingFilesAreBadInput) {
  const Outcome run = flax("validate '" + kMazeDomain + "' '" + problem_ + "' '" +
                       (dir_ / "no_such_plan.txt").string() + "'");
  EXPECT_EQ(run.exit_code, 33);
  EXPECT_NE(run.err.find("no_such_plan.txt"), std::string::npos) << run.err;
  EXPECT_EQ(flax("validate /no/such/domain.pddl '" + problem_ + "' x").exit_code, 33);
}

TEST_F(FlaxValidate, MalformedProblemIsBadInput) {
  const std::string broken = write("broken.pddl", "(define (problem p) (:domain mazenamo)");
  const std::string plan = write("plan.txt", "");
  const Outcome run = flax("validate '" + kMazeDomain + "' '" + broken + "' '" + plan + "'");
  EXPECT_EQ(run.exit_code, 33);
  EXPECT_NE(run.err.find("broken.pddl:"), std::string::npos) << run.err;
}

TEST_F(FlaxValidate, MissingArgumentIsAUsageError) {
  EXPECT_EQ(flax("validate '" + kMazeDomain + "'").exit_code, 2);
}

TEST_F(FlaxValidate, ActionCostsOnAnIpcTask) {
  const std::string dir = kData + "/ipc/elevators-opt08-strips/";
  const std::string plan = write("elevators.txt",
                                 "(move-up-fast fast0 n0 n4)\n(move-down-fast fast0 n4 n2)\n"
                                 "(move-down-slow slow0-0 n2 n1)\n");
  const Outcome run = flax("validate '" + dir + "domain.pddl' '" + dir + "p01.pddl' '" + plan + "'");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out,
            "invalid: all 3 steps apply, but the goal does not hold\n"
            "  unmet goal: (passenger-at p0 n4)\n"
            "  unmet goal: (passenger-at p1 n6)\n"
            "  unmet goal: (passenger-at p2 n1)\n");
}

TEST_F(FlaxValidate, ReferenceProblemWithAHandPlan) {
  // 10x10_easy problem 0: the robot on p65 facing down must reach p33. It picks up the light box
  // east of it, sets it down further east, and pushes the heavy box on p46 two cells up to clear
  // the way west.
  const std::string problem = kData + "/reference/mazenamo/10x10_easy/mazenamo_problem_0.pddl";
  const std::string plan = write("reference.txt", R"((TurnLeftWhenDown r)
(TurnLeftWhenRight r)
(MoveForwardWhenUp r p65 p55)
(TurnRightWhenUp r)
(PickUpFromGroundWhenRight r o57 p55 p56)
(MoveForwardWhenRight r p55 p56)
(PlaceOnGroundWhenRight r o57 p56 p57)
(TurnLeftWhenRight r)
(PushObstacleWhenUp r o47 p56 p46 p36)
(PushObstacleWhenUp r o47 p46 p36 p26)
(TurnLeftWhenUp r)
(MoveForwardWhenLeft r p36 p35)
(MoveForwardWhenLeft r p35 p34)
(MoveForwardWhenLeft r p34 p33)
)");
  const Outcome run = flax("validate '" + kMazeDomain + "' '" + problem + "' '" + plan + "'");
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_EQ(run.out, "valid, cost 14\n");
}

}  // namespace
