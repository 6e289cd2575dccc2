// box_reachability_proof(), unsolvable_proof(): a sound proof that a MazeNamo maze cannot be
// solved (contract in include/flax/mazenamo.hpp; the same rules as scripts/mazenamo-unsolvable.py).
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "flax/errors.hpp"
#include "flax/mazenamo.hpp"

namespace flax::mazenamo {

std::optional<std::string> box_reachability_proof(const Map& map) {
  const int n = map.size;
  const int cells = n * n;
  if (n <= 0 || static_cast<int>(map.cells.size()) != cells) return std::nullopt;
  // The neighbour of `cell` in direction d (up, right, down, left), or -1 off the grid.
  auto neighbour = [n](int cell, int d) {
    const int row = cell / n, col = cell % n;
    switch (d) {
      case 0: return row > 0 ? cell - n : -1;
      case 1: return col + 1 < n ? cell + 1 : -1;
      case 2: return row + 1 < n ? cell + n : -1;
      default: return col > 0 ? cell - 1 : -1;
    }
  };
  std::vector<char> robot(cells, 0), empty(cells, 0), common(cells, 0);
  // Boxes: own[b] = the cells box b can stand on, on the ground, other than by being placed
  // (the held boxes share `common`, the cells a held box can be placed on or pushed to from
  // there: every held box can be placed on the same cells).
  std::vector<std::vector<char>> own;
  std::vector<char> light, held;
  std::vector<std::vector<int>> boxes_at(cells), lift_at(cells);
  auto add_box = [&](bool is_light, int cell, bool on_ground) {
    own.emplace_back(cells, 0);
    light.push_back(is_light ? 1 : 0);
    held.push_back(0);
    const int b = static_cast<int>(own.size()) - 1;
    if (on_ground) {
      own[b][cell] = 1;
      boxes_at[cell].push_back(b);
    } else if (cell >= 0) {
      lift_at[cell].push_back(b);  // a light box stacked on a heavy one: lifted from there
    }
    return b;
  };
  for (int c = 0; c < cells; ++c) {
    switch (map.cells[c]) {
      case Terrain::kFloor: empty[c] = 1; break;
      case Terrain::kWall: break;
      case Terrain::kHeavy: add_box(false, c, true); break;
      case Terrain::kLight: add_box(true, c, true); break;
      case Terrain::kLightOnHeavy:
        add_box(false, c, true);
        add_box(true, c, false);
        break;
    }
  }
  bool any_held = false;
  if (map.holding_light) {
    held[add_box(true, -1, false)] = 1;
    any_held = true;
  }
  robot[map.robot] = 1;
  empty[map.robot] = 1;
  // Sets only grow, so the passes end; each rule follows one of the domain's actions (below).
  auto set = [](std::vector<char>& flags, int cell, bool& changed) {
    if (!flags[cell]) {
      flags[cell] = 1;
      changed = true;
    }
  };
  bool changed = true;
  while (changed) {
    changed = false;
    for (int p = 0; p < cells; ++p) {
      if (!robot[p]) continue;
      for (int d = 0; d < 4; ++d) {
        const int q = neighbour(p, d);
        if (q < 0) continue;
        if (empty[q]) set(robot, q, changed);  // a move (after turns)
        const int beyond = neighbour(q, d);
        const bool push_room = beyond >= 0 && empty[beyond];
        for (size_t k = 0; k < boxes_at[q].size(); ++k) {
          const int b = boxes_at[q][k];
          if (push_room) {  // a push: the box to `beyond`, the robot into q, q empty
            if (!own[b][beyond]) {
              own[b][beyond] = 1;
              boxes_at[beyond].push_back(b);
              changed = true;
            }
            set(empty, q, changed);
            set(robot, q, changed);
          }
          if (light[b]) {  // a pick-up from the ground: q empty, the box held
            set(empty, q, changed);
            if (!held[b]) {
              held[b] = 1;
              any_held = changed = true;
            }
          }
        }
        for (int b : lift_at[q]) {  // a pick-up from the heavy box under it
          if (!held[b]) {
            held[b] = 1;
            any_held = changed = true;
          }
        }
        if (any_held) {
          if (empty[q]) set(common, q, changed);  // a placement on the ground
          if (common[q] && push_room) {           // a held box placed at q, then pushed
            set(common, beyond, changed);
            set(empty, q, changed);
            set(robot, q, changed);
          }
        }
      }
    }
  }
  if (robot[map.goal]) return std::nullopt;
  int reachable = 0;
  for (int c = 0; c < cells; ++c) reachable += robot[c];
  return fmt::format(
      "box reachability: the goal cell (row {}, column {}) lies outside the {} cells the robot "
      "can ever stand on",
      map.row(map.goal), map.col(map.goal), reachable);
}

std::optional<std::string> unsolvable_proof(const LiftedTask& task) {
  Map map;
  try {
    map = map_from_task(task);
  } catch (const FlaxError&) {
    return std::nullopt;  // not a MazeNamo grid task
  }
  return box_reachability_proof(map);
}

}  // namespace flax::mazenamo
