// box_reachability_proof(): proves unsolvable the mazes whose goal the robot can never reach, where
// the delete relaxation of the PDDL task cannot, and proves nothing of a solvable maze.
// gate_box_proof(): proves the goal rooms whose heavy door box can only be pushed the wrong way,
// which box reachability cannot (tests/methods/grounding_test.cpp: blind search agrees).
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "flax/mazenamo.hpp"
#include "flax/pddl.hpp"
#include "mazenamo_maps.hpp"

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
  const Map map = parse_map_text(test_maps::kWalledGoal10x10, "<walled>");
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

// A goal room on row 1 whose only way in is the shaft at column 7, from the corridor on row 4; the
// heavy box at (3, 7) stands in the shaft. Pushed up it ends at the shaft's top, (1, 7), in the
// doorway: the robot behind it at (2, 7) has walls on both sides.
const char* const kDoorPushedShut =
    "#########\n"
    "#G......#\n"
    "#######.#\n"
    "#######H#\n"
    "#>......#\n";

TEST(GateBoxes, ProveAGoalRoomWhoseDoorBoxCanOnlyBePushedIntoTheDoorway) {
  const Map map = parse_map_text(padded(kDoorPushedShut, 9), "<door>");
  // Box reachability cannot tell: (1, 7) was empty once, and the robot reaches (2, 7) once the box
  // has gone up, so its rules let the robot step into the doorway.
  EXPECT_EQ(box_reachability_proof(map), std::nullopt);
  const std::optional<std::string> proof = gate_box_proof(map);
  ASSERT_TRUE(proof.has_value());
  EXPECT_NE(proof->find("the one that borders the goal's side"), std::string::npos) << *proof;
  EXPECT_NE(proof->find("(row 3, column 7)"), std::string::npos) << *proof;
  EXPECT_NE(proof->find("goal cell (row 1, column 1)"), std::string::npos) << *proof;
  EXPECT_EQ(unsolvable_proof(task_from_map(map)), proof);
  // Its limits: no box may be kept, or too few states may be searched: no proof.
  EXPECT_EQ(gate_box_proof(map, {.max_boxes = 0, .max_states = 50000}), std::nullopt);
  EXPECT_EQ(gate_box_proof(map, {.max_boxes = 16, .max_states = 10}), std::nullopt);
}

TEST(GateBoxes, ProveNothingWhereTheDoorBoxCanBePushedPastTheDoorway) {
  // The same room one row lower: the box pushed to the shaft's top now clears the doorway.
  const Map map = parse_map_text(
      padded("#########\n#######.#\n#G......#\n#######H#\n#>......#\n", 9), "<open door>");
  EXPECT_EQ(gate_box_proof(map), std::nullopt);
  EXPECT_EQ(unsolvable_proof(task_from_map(map)), std::nullopt);
  // The shipped examples are solvable: no proof.
  const std::string dir = std::string(FLAX_SOURCE_DIR) + "/data/examples/";
  for (const char* name : {"mazenamo_10x10.map", "mazenamo_15x15.map"}) {
    EXPECT_EQ(gate_box_proof(load_map(dir + name)), std::nullopt) << name;
  }
}

}  // namespace
}  // namespace flax::mazenamo
