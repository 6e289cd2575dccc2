// Hand-made MazeNamo problems for tests and benchmarks, written as PDDL text from a grid picture.
//
// The text follows the reference problems (../shared/reference/mazenamo): cell k (row-major) is
// object p<k>, an obstacle on cell k is o<k+1>, the robot is r; `(upTo pA pB)` says pA is the
// cell above pB (row 0 is the top), likewise downTo, leftTo, rightTo. Grid characters:
//   '#' wall (an obstacle with no markers)   'H' heavy movable box   'L' light movable box
//   '.' empty cell                           'R' the robot, on an empty cell
#pragma once

#include <string>
#include <vector>

namespace flax::testing {

// std::string("p") + ..., not "p" + ...: g++ 12 warns (-Wrestrict) on the latter, falsely.
inline std::string maze_cell(int cell) { return std::string("p") + std::to_string(cell); }
inline std::string maze_obstacle(int cell) { return std::string("o") + std::to_string(cell + 1); }

// `goal` is PDDL goal literals, e.g. "(rAt r p18)"; `direction` one of Up, Down, Left, Right.
inline std::string maze_problem(const std::vector<std::string>& rows, const std::string& goal,
                                const std::string& direction = "Down",
                                const std::string& name = "hand_made") {
  const int height = static_cast<int>(rows.size());
  const int width = height == 0 ? 0 : static_cast<int>(rows[0].size());
  std::string objects = "    r - robot\n";
  std::string robot;
  std::string cells;
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width; ++col) {
      const int k = row * width + col;
      const char c = rows[row][col];
      const std::string p = maze_cell(k);
      const std::string o = maze_obstacle(k);
      objects += "    " + p + " - pos\n";
      if (c == '#' || c == 'H' || c == 'L') {
        objects += "    " + o + " - obstacle\n";
        cells += "    (oAt " + o + " " + p + ")\n";
        if (c != '#') {
          cells += std::string("    (") + (c == 'H' ? "isHeavy " : "isLight ") + o + ")\n";
          cells += "    (isMoveable " + o + ")\n    (onGround " + o + ")\n    (clear " + o + ")\n";
        }
      } else {
        cells += "    (posEmpty " + p + ")\n";
        if (c == 'R') robot = p;
      }
      if (row + 1 < height) cells += "    (upTo " + p + " " + maze_cell(k + width) + ")\n";
      if (row > 0) cells += "    (downTo " + p + " " + maze_cell(k - width) + ")\n";
      if (col + 1 < width) cells += "    (leftTo " + p + " " + maze_cell(k + 1) + ")\n";
      if (col > 0) cells += "    (rightTo " + p + " " + maze_cell(k - 1) + ")\n";
    }
  }
  return "(define (problem " + name + ")\n  (:domain mazenamo)\n  (:objects\n" + objects +
         "  )\n  (:init\n    (rAt r " + robot + ")\n    (handempty)\n    (dirIs" + direction +
         " r)\n" + cells + "  )\n  (:goal (and " + goal + "))\n)\n";
}

}  // namespace flax::testing
