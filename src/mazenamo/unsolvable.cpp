// box_reachability_proof(), gate_box_proof(), unsolvable_proof(): sound proofs that a MazeNamo
// maze cannot be solved (contracts in include/flax/mazenamo.hpp; box reachability follows the
// rules of scripts/mazenamo-unsolvable.py).
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include <fmt/format.h>

#include "flax/errors.hpp"
#include "flax/mazenamo.hpp"

namespace flax::mazenamo {

namespace {

// The neighbour of `cell` in direction d (up, right, down, left) on an n x n grid, or -1 off it.
int step(int n, int cell, int d) {
  const int row = cell / n, col = cell % n;
  switch (d) {
    case 0: return row > 0 ? cell - n : -1;
    case 1: return col + 1 < n ? cell + 1 : -1;
    case 2: return row + 1 < n ? cell + n : -1;
    default: return col > 0 ? cell - 1 : -1;
  }
}

bool is_heavy(Terrain t) { return t == Terrain::kHeavy || t == Terrain::kLightOnHeavy; }

// The cells reachable from `from` over cells that are neither walls nor heavy boxes.
std::vector<char> component_without_heavy(const Map& map, int from) {
  const int n = map.size;
  std::vector<char> seen(static_cast<size_t>(n) * n, 0);
  std::vector<int> queue{from};
  seen[from] = 1;
  for (size_t next = 0; next < queue.size(); ++next) {
    for (int d = 0; d < 4; ++d) {
      const int q = step(n, queue[next], d);
      if (q < 0 || seen[q] || map.cells[q] == Terrain::kWall || is_heavy(map.cells[q])) continue;
      seen[q] = 1;
      queue.push_back(q);
    }
  }
  return seen;
}

}  // namespace

std::optional<std::string> box_reachability_proof(const Map& map) {
  const int n = map.size;
  const int cells = n * n;
  if (n <= 0 || static_cast<int>(map.cells.size()) != cells) return std::nullopt;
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
  // A worklist over robot cells: a rule at robot cell p reads only p+d and p+2d, so a change at
  // cell x queues the robot cells x-d and x-2d (and a new robot cell itself). Sets only grow, so
  // the work ends; each rule follows one of the domain's actions.
  std::vector<int> queue;
  std::vector<char> queued(cells, 0);
  auto enqueue = [&](int cell) {
    if (cell >= 0 && robot[cell] && !queued[cell]) {
      queued[cell] = 1;
      queue.push_back(cell);
    }
  };
  auto touch = [&](int cell) {
    for (int d = 0; d < 4; ++d) {
      const int back = step(n, cell, (d + 2) % 4);
      enqueue(back);
      if (back >= 0) enqueue(step(n, back, (d + 2) % 4));
    }
  };
  auto set_empty = [&](int cell) {
    if (!empty[cell]) {
      empty[cell] = 1;
      touch(cell);
    }
  };
  auto set_robot = [&](int cell) {
    if (!robot[cell]) {
      robot[cell] = 1;
      enqueue(cell);
    }
  };
  auto set_common = [&](int cell) {
    if (!common[cell]) {
      common[cell] = 1;
      touch(cell);
    }
  };
  auto hold = [&](int b) {
    if (held[b]) return;
    held[b] = 1;
    if (!any_held) {  // placements become possible next to every robot cell
      any_held = true;
      for (int c = 0; c < cells; ++c) enqueue(c);
    }
  };
  robot[map.robot] = 1;
  empty[map.robot] = 1;
  enqueue(map.robot);
  if (any_held) {
    for (int c = 0; c < cells; ++c) enqueue(c);
  }
  // Per robot cell and direction: how many of boxes_at[q] were handled, and whether there was
  // room to push then (it only appears): a cell processed again looks only at the boxes new at
  // q, unless the room to push is new too.
  std::vector<uint32_t> handled(static_cast<size_t>(cells) * 4, 0);
  std::vector<char> handled_room(static_cast<size_t>(cells) * 4, 0);
  for (size_t next = 0; next < queue.size(); ++next) {
    const int p = queue[next];
    queued[p] = 0;
    for (int d = 0; d < 4; ++d) {
      const int q = step(n, p, d);
      if (q < 0) continue;
      if (empty[q]) set_robot(q);  // a move (after turns)
      const int beyond = step(n, q, d);
      const bool push_room = beyond >= 0 && empty[beyond];
      const size_t slot = static_cast<size_t>(p) * 4 + d;
      size_t first = push_room && !handled_room[slot] ? 0 : handled[slot];
      handled_room[slot] = push_room ? 1 : 0;
      for (size_t k = first; k < boxes_at[q].size(); ++k) {
        const int b = boxes_at[q][k];
        // A light box is held as soon as the robot is next to it (below); from then on `common`
        // covers everything its own pushes would give (it can be placed back where it stood and
        // pushed from there), so its own cells stop growing.
        if (push_room && !(light[b] && held[b])) {  // a push: the box to `beyond`, the robot into q, q empty
          if (!own[b][beyond]) {
            own[b][beyond] = 1;
            boxes_at[beyond].push_back(b);
            touch(beyond);
          }
          set_empty(q);
          set_robot(q);
        }
        if (light[b]) {  // a pick-up from the ground: q empty, the box held
          set_empty(q);
          hold(b);
        }
      }
      handled[slot] = static_cast<uint32_t>(boxes_at[q].size());
      for (int b : lift_at[q]) hold(b);  // a pick-up from the heavy box under it
      if (any_held) {
        if (empty[q]) set_common(q);  // a placement on the ground
        if (common[q] && push_room) {  // a held box placed at q, then pushed
          set_common(beyond);
          set_empty(q);
          set_robot(q);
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

std::optional<std::string> gate_box_proof(const Map& map, const GateProofLimits& limits) {
  const int n = map.size;
  const int cells = n * n;
  if (n <= 0 || n > 255 || static_cast<int>(map.cells.size()) != cells) return std::nullopt;
  const std::vector<char> goal_side = component_without_heavy(map, map.goal);
  if (goal_side[map.robot]) return std::nullopt;  // nothing heavy stands between them
  const std::vector<char> robot_side = component_without_heavy(map, map.robot);
  // Two candidate sets of kept boxes: the heavy boxes bordering the goal's side, then those
  // bordering the robot's. Any subset is sound; these are the ones that can wall a side in.
  for (const std::vector<char>* side : {&goal_side, &robot_side}) {
    std::vector<int> gates;
    std::vector<char> is_gate(cells, 0);
    for (int c = 0; c < cells; ++c) {
      if (!(*side)[c]) continue;
      for (int d = 0; d < 4; ++d) {
        const int q = step(n, c, d);
        if (q >= 0 && is_heavy(map.cells[q]) && !is_gate[q]) {
          is_gate[q] = 1;
          gates.push_back(q);
        }
      }
    }
    if (gates.empty() || static_cast<int>(gates.size()) > limits.max_boxes) continue;
    std::sort(gates.begin(), gates.end());
    // Breadth-first over (robot cell, sorted kept-box cells) in the reduced maze: walls stay,
    // the kept boxes can be pushed (turns, the hand and the held box no longer matter), every
    // other cell is floor. A state is its cells as 16-bit numbers, stored exactly (a hash
    // collision would skip a state and could prove a solvable maze unsolvable).
    const size_t k = gates.size();
    auto key_of = [](int robot, const std::vector<int>& boxes) {
      std::string key;
      key.reserve(2 * (boxes.size() + 1));
      auto put = [&key](int cell) {
        key.push_back(static_cast<char>(cell & 0xff));
        key.push_back(static_cast<char>(cell >> 8));
      };
      put(robot);
      for (int b : boxes) put(b);
      return key;
    };
    auto cell_at = [](const std::string& key, size_t i) {
      return static_cast<int>(static_cast<unsigned char>(key[2 * i])) |
             (static_cast<int>(static_cast<unsigned char>(key[2 * i + 1])) << 8);
    };
    std::unordered_set<std::string> seen;
    std::vector<std::string> queue;
    queue.push_back(key_of(map.robot, gates));
    seen.insert(queue.back());
    bool reached = false, capped = false;
    std::vector<int> boxes(k);
    for (size_t next = 0; next < queue.size() && !capped; ++next) {
      const std::string state = queue[next];
      const int robot = cell_at(state, 0);
      if (robot == map.goal) {
        reached = true;
        break;
      }
      for (size_t i = 0; i < k; ++i) boxes[i] = cell_at(state, i + 1);
      auto box_at = [&boxes](int cell) {
        auto it = std::lower_bound(boxes.begin(), boxes.end(), cell);
        return it != boxes.end() && *it == cell ? static_cast<int>(it - boxes.begin()) : -1;
      };
      for (int d = 0; d < 4; ++d) {
        const int q = step(n, robot, d);
        if (q < 0 || map.cells[q] == Terrain::kWall) continue;
        std::string successor;
        const int b = box_at(q);
        if (b < 0) {
          successor = state;
          successor[0] = static_cast<char>(q & 0xff);
          successor[1] = static_cast<char>(q >> 8);
        } else {
          const int beyond = step(n, q, d);
          if (beyond < 0 || map.cells[beyond] == Terrain::kWall || box_at(beyond) >= 0) continue;
          std::vector<int> moved = boxes;
          moved[b] = beyond;
          std::sort(moved.begin(), moved.end());
          successor = key_of(q, moved);
        }
        if (seen.insert(successor).second) {
          if (seen.size() > limits.max_states) {
            capped = true;
            break;
          }
          queue.push_back(std::move(successor));
        }
      }
    }
    if (reached || capped) continue;
    std::string where;
    for (size_t i = 0; i < k && i < 4; ++i) {
      where += fmt::format("{}(row {}, column {})", i == 0 ? "" : ", ", map.row(gates[i]),
                           map.col(gates[i]));
    }
    if (k > 4) where += fmt::format(" and {} more", k - 4);
    const char* side_name = side == &goal_side ? "goal's" : "robot's";
    return fmt::format(
        "gate boxes: with every light box taken away and every heavy box but {} {} side of the "
        "maze, at {}, the robot still cannot reach the goal cell (row {}, column {}); all {} "
        "states of that smaller maze were searched",
        k == 1 ? std::string("the one that borders the") : fmt::format("the {} that border the", k),
        side_name, where, map.row(map.goal), map.col(map.goal), seen.size());
  }
  return std::nullopt;
}

std::optional<std::string> unsolvable_proof(const LiftedTask& task) {
  if (task.domain == nullptr || task.domain->name != "mazenamo") return std::nullopt;
  Map map;
  try {
    map = map_from_task(task);
  } catch (const FlaxError&) {
    return std::nullopt;  // not a MazeNamo grid task
  }
  if (std::optional<std::string> proof = box_reachability_proof(map)) return proof;
  return gate_box_proof(map);
}

}  // namespace flax::mazenamo
