// The projection check before the engine (flax/solve.hpp, ExhaustiveCheck::projection_states;
// projection_unsolvability_proof in flax/search.hpp): it proves a Sokoban-like task unsolvable
// where the delete relaxation reaches the goal, claims nothing on solvable tasks, and solve()
// reports the proof as the check's.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "flax/ground_task.hpp"
#include "flax/pddl.hpp"
#include "flax/search.hpp"
#include "flax/solve.hpp"

namespace flax {
namespace {

std::shared_ptr<const Domain> sokoban() {
  const std::string path = std::string(FLAX_SOURCE_DIR) + "/data/domains/sokomindplus.pddl";
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return parse_domain(text.str(), path);
}

// A corridor c0 - c1 - c2 - c3 (left to right), the robot at `robot`, box b at `box`, whose goal
// is c3.
LiftedTask corridor(int robot, int box) {
  std::string init;
  for (int i = 0; i < 4; ++i) {
    if (i != box) init += " (posEmpty c" + std::to_string(i) + ")";
  }
  for (int i = 0; i + 1 < 4; ++i) {
    init += " (rightTo c" + std::to_string(i + 1) + " c" + std::to_string(i) + ")";
    init += " (leftTo c" + std::to_string(i) + " c" + std::to_string(i + 1) + ")";
  }
  const std::string text = "(define (problem corridor) (:domain sokomindplus)"
                           " (:objects r - robot b - obj c0 c1 c2 c3 - pos)"
                           " (:init (rAt r c" + std::to_string(robot) + ") (oAt b c" +
                           std::to_string(box) + ") (isBox b)" + init +
                           ") (:goal (oAt b c3)))";
  return parse_problem(text, "corridor.pddl", sokoban());
}

GroundTask ground_ok(const LiftedTask& task) {
  GroundingResult grounded = ground(task, Deadline());
  EXPECT_EQ(grounded.status, GroundingStatus::kOk) << grounded.reason;
  return std::move(grounded.task);
}

ProjectionProofLimits limits() { return {.max_states = 30000, .max_operators = 200000}; }

TEST(ProjectionCheck, ProvesABoxThatCannotBePushedToItsGoal) {
  // The robot right of the box cannot get behind it: the box can only go left, to c0. The delete
  // relaxation lets the robot walk through the cell the box leaves and reaches the goal, so
  // grounding keeps the task; the projection on the box and the robot, with the mutex "a box on
  // a cell means the cell is not empty", does not.
  const GroundTask task = ground_ok(corridor(/*robot=*/2, /*box=*/1));
  const auto proof = projection_unsolvability_proof(task, limits());
  ASSERT_TRUE(proof.has_value());
  EXPECT_NE(proof->find("none a goal"), std::string::npos) << *proof;
  SearchOptions blind;
  blind.engine = "astar-blind";
  EXPECT_EQ(run_search(task, blind).status, SearchStatus::kUnsolvable);
}

TEST(ProjectionCheck, ClaimsNothingOnSolvableTasks) {
  for (int box = 1; box <= 2; ++box) {
    const GroundTask task = ground_ok(corridor(/*robot=*/0, box));
    EXPECT_FALSE(projection_unsolvability_proof(task, limits()).has_value()) << "box at c" << box;
  }
  // Off, out of its operator budget, or out of time: no claim either.
  const GroundTask stuck = ground_ok(corridor(2, 1));
  EXPECT_FALSE(projection_unsolvability_proof(stuck, {.max_states = 0, .max_operators = 100}));
  EXPECT_FALSE(projection_unsolvability_proof(stuck, {.max_states = 30000, .max_operators = 1}));
  EXPECT_FALSE(projection_unsolvability_proof(
      stuck, {.max_states = 30000, .max_operators = 100, .deadline = Deadline::in_seconds(0)}));
}

TEST(ProjectionCheck, SolveReportsTheProofAsTheChecks) {
  const LiftedTask task = corridor(2, 1);
  SearchOptions options;
  options.deadline = Deadline::in_seconds(30);
  const ExhaustiveCheck check{.nodes = 1000, .projection_states = 30000};
  const SolveResult result = solve(task, task, options, GroundingPolicy{}, check);
  EXPECT_EQ(result.status, SearchStatus::kUnsolvable);
  EXPECT_TRUE(result.decided_by_check);
  EXPECT_NE(result.detail.find("projection check"), std::string::npos) << result.detail;
  EXPECT_EQ(result.search.expansions, 0);
  // Without the projection, the blind check proves it by exhaustion instead.
  const SolveResult blind = solve(task, task, options, GroundingPolicy{}, {.nodes = 1000});
  EXPECT_EQ(blind.status, SearchStatus::kUnsolvable);
  EXPECT_TRUE(blind.decided_by_check);
  EXPECT_EQ(blind.detail.find("projection"), std::string::npos) << blind.detail;
}

}  // namespace
}  // namespace flax
