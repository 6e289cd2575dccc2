// box_reachability_proof(): proves unsolvable the mazes whose goal the robot can never reach, where
// the delete relaxation of the PDDL task cannot, and proves nothing of a solvable maze.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "flax/mazenamo.hpp"
#include "flax/pddl.hpp"

namespace flax::mazenamo {
namespace {

std::string padded(const std::string& first_rows, int size) {
  std::string text = first_rows;
  int rows = 0;
  for (char c : first_rows) rows += c == '\n';
  for (; rows < size; ++rows) text += std::string(size, '#') + "\n";
  return text;
}

TEST(BoxReachability, ProvesAGoalBehindTwoHeavyBoxesInACorridor) {
  // The light box can be picked up, but the two heavy boxes can only be pushed towards the goal
  // and each blocks the other. In the delete relaxation a light box placed on a heavy box and
  // "picked up from the ground" there empties the heavy box's cell, so grounding sees a way.
  const Map map = parse_map_text(padded("#########\n#>.L.HHG#\n#########\n", 9), "<corridor>");
  const std::optional<std::string> proof = box_reachability_proof(map);
  ASSERT_TRUE(proof.has_value());
  EXPECT_NE(proof->find("row 1, column 7"), std::string::npos) << *proof;
  EXPECT_NE(proof->find("the 4 cells"), std::string::npos) << *proof;
  // The task of the map gives the same proof (tests/methods/grounding_test.cpp: and grounding
  // proves nothing there).
  EXPECT_EQ(unsolvable_proof(task_from_map(map)), proof);
}

TEST(BoxReachability, ProvesAWalledInGoal) {
  const Map map = parse_map_text(
      "##########\n"
      "#>.H....##\n"
      "######L###\n"
      "#G#..L...#\n"
      "####.#H#.#\n"
      "#.#..#..L#\n"
      "#.H.##.#.#\n"
      "#...#..#.#\n"
      "#L#...H..#\n"
      "##########\n",
      "<walled>");
  EXPECT_TRUE(box_reachability_proof(map).has_value());
}

TEST(BoxReachability, ProvesNothingOfSolvableMazes) {
  const std::string dir = std::string(FLAX_SOURCE_DIR) + "/data/examples/";
  for (const char* name : {"mazenamo_10x10.map", "mazenamo_15x15.map"}) {
    EXPECT_EQ(box_reachability_proof(load_map(dir + name)), std::nullopt) << name;
  }
  // One heavy box in the corridor: pushed into the goal's dead end... the robot follows it only
  // as far as the box, but the rules cannot tell (the goal cell was empty once): no proof. A
  // light box instead: picked up, and the way is free.
  EXPECT_EQ(box_reachability_proof(parse_map_text(padded("#########\n#>.L.L.G#\n", 9), "<l>")),
            std::nullopt);
  // A task that is not a MazeNamo grid: nothing.
  const std::string ipc = FLAX_TEST_DATA_DIR "/ipc/gripper/";
  EXPECT_EQ(unsolvable_proof(load_task(ipc + "domain.pddl", ipc + "prob01.pddl")), std::nullopt);
}

}  // namespace
}  // namespace flax::mazenamo
