// SokomindPlus: the generator, the problem writer and the grid of a task (flax/domains.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <deque>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "domains/random.hpp"
#include "flax/domains.hpp"
#include "flax/errors.hpp"

namespace flax::domains {

namespace {

constexpr int kDr[4] = {-1, 1, 0, 0};  // up, down, left, right
constexpr int kDc[4] = {0, 0, -1, 1};

void check_options(const SokoOptions& o) {
  auto bad = [](const std::string& what) { throw FlaxError(ExitCode::kUsage, what); };
  if (o.size < 4 || o.size > 64) bad(fmt::format("--size {}: expected 4 to 64", o.size));
  if (o.wall_fraction < 0 || o.wall_fraction > 0.5)
    bad(fmt::format("--walls {}: expected a fraction from 0 to 0.5", o.wall_fraction));
  if (o.box_fraction < 0 || o.box_fraction > 0.4)
    bad(fmt::format("--boxes {}: expected a fraction from 0 to 0.4", o.box_fraction));
  if (o.goal_boxes_min < 1 || o.goal_boxes_max < o.goal_boxes_min || o.goal_boxes_max > 8)
    bad(fmt::format("--goal-boxes {},{}: expected 1 <= min <= max <= 8", o.goal_boxes_min,
                    o.goal_boxes_max));
}

}  // namespace

SokoGrid generate_sokomindplus(const SokoOptions& options, uint64_t seed) {
  check_options(options);
  Random random(seed);
  const int n = options.size;
  const int cells = n * n;
  SokoGrid grid;
  grid.size = n;
  grid.wall.assign(cells, false);
  std::vector<bool> taken(cells, false);  // walls, boxes, robot, goal-box paths
  auto inside = [n](int r, int c) { return r >= 0 && c >= 0 && r < n && c < n; };

  const int goal_boxes = random.between(options.goal_boxes_min, options.goal_boxes_max);
  const bool reference = options.profile == Profile::kReference;
  // Cells that walls avoid: the goal boxes' paths (kReference only; kClassic takes them).
  std::vector<bool> no_wall(cells, false);
  auto manhattan = [n](int a, int b) { return std::abs(a / n - b / n) + std::abs(a % n - b % n); };
  // Each goal box first: a goal cell, then reverse pushes (the robot stands beyond the box and
  // steps back, pulling it). kClassic keeps the path free of walls and clutter; kReference only
  // of walls, and each pull takes the box one cell further from its goal.
  std::vector<int> goal_box_cells, goal_cells;
  int robot = -1;
  for (int g = 0; g < goal_boxes; ++g) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      const int goal = random.below(cells);
      if (taken[goal]) continue;
      int box = goal;
      int pulls = reference ? random.between(1, n + n / 4) : random.between(n / 2, n);
      std::vector<int> path = {goal};
      int r_cell = -1;
      for (int k = 0; k < pulls * (reference ? 12 : 4) && pulls > 0; ++k) {
        const int d = random.below(4);
        const int br = box / n, bc = box % n;
        const int r1 = br + kDr[d], c1 = bc + kDc[d];
        const int r2 = br + 2 * kDr[d], c2 = bc + 2 * kDc[d];
        if (!inside(r1, c1) || !inside(r2, c2)) continue;
        const int next = r1 * n + c1, behind = r2 * n + c2;
        if (taken[next] || taken[behind]) continue;
        if (reference && manhattan(next, goal) <= manhattan(box, goal)) continue;
        box = next;
        r_cell = behind;
        path.push_back(next);
        path.push_back(behind);
        --pulls;
      }
      if (box == goal) continue;
      if (reference) {
        for (int cell : path) no_wall[cell] = true;
        taken[goal] = taken[box] = taken[r_cell] = true;
      } else {
        for (int cell : path) taken[cell] = true;
      }
      goal_box_cells.push_back(box);
      goal_cells.push_back(goal);
      robot = r_cell;
      break;
    }
  }
  if (goal_box_cells.empty()) {
    throw FlaxError(
        ExitCode::kUsage,
        fmt::format("--size {}: no room for a goal box; fewer walls or a bigger grid", n));
  }
  for (int cell = 0; cell < cells; ++cell) {
    if (!taken[cell] && !no_wall[cell] && random.chance(options.wall_fraction)) {
      grid.wall[cell] = true;
      taken[cell] = true;
    }
  }
  const int total_boxes =
      std::max<int>(static_cast<int>(goal_box_cells.size()),
                    static_cast<int>(options.box_fraction * cells * (0.5 + random.unit())));
  std::vector<int> clutter;
  for (int attempt = 0; attempt < cells * 4 &&
                        static_cast<int>(clutter.size() + goal_box_cells.size()) < total_boxes;
       ++attempt) {
    const int cell = random.below(cells);
    if (taken[cell]) continue;
    taken[cell] = true;
    clutter.push_back(cell);
  }
  // Clutter boxes first, the goal boxes last, as in the reference tasks.
  grid.boxes = clutter;
  grid.goal_cell.assign(clutter.size(), -1);
  for (size_t g = 0; g < goal_box_cells.size(); ++g) {
    grid.boxes.push_back(goal_box_cells[g]);
    grid.goal_cell.push_back(goal_cells[g]);
  }
  grid.robot = robot;
  return grid;
}

std::string sokomindplus_problem_text(const SokoGrid& grid, const std::string& name) {
  const int n = grid.size;
  const int cells = n * n;
  std::vector<bool> has_box(cells, false);
  for (int cell : grid.boxes) has_box[cell] = true;
  std::string out =
      fmt::format("(define (problem {})\n  (:domain sokomindplus)\n  (:objects\n", name);
  out += "        r - robot\n";
  for (size_t b = 0; b < grid.boxes.size(); ++b) out += fmt::format("        b{} - obj\n", b);
  for (int cell = 0; cell < cells; ++cell) out += fmt::format("        p{} - pos\n", cell);
  out += "  )\n  (:init\n";
  out += fmt::format("        (rAt r p{})\n", grid.robot);
  for (size_t b = 0; b < grid.boxes.size(); ++b) {
    out += fmt::format("        (oAt b{} p{})\n        (isBox b{})\n", b, grid.boxes[b], b);
  }
  for (int cell = 0; cell < cells; ++cell) {
    if (!grid.wall[cell] && !has_box[cell]) out += fmt::format("        (posEmpty p{})\n", cell);
  }
  // Adjacency between open cells only: "(upTo a b)" says a is the cell above b.
  for (int cell = 0; cell < cells; ++cell) {
    if (grid.wall[cell]) continue;
    const int r = cell / n, c = cell % n;
    auto open = [&](int rr, int cc) {
      return rr >= 0 && cc >= 0 && rr < n && cc < n && !grid.wall[rr * n + cc];
    };
    if (open(r - 1, c)) out += fmt::format("        (upTo p{} p{})\n", cell - n, cell);
    if (open(r + 1, c)) out += fmt::format("        (downTo p{} p{})\n", cell + n, cell);
    if (open(r, c - 1)) out += fmt::format("        (leftTo p{} p{})\n", cell - 1, cell);
    if (open(r, c + 1)) out += fmt::format("        (rightTo p{} p{})\n", cell + 1, cell);
  }
  out += "  )\n  (:goal\n        (and\n";
  for (size_t b = 0; b < grid.boxes.size(); ++b) {
    if (grid.goal_cell[b] >= 0)
      out += fmt::format("          (oAt b{} p{})\n", b, grid.goal_cell[b]);
  }
  out += "        )\n  )\n)\n";
  return out;
}

namespace {

struct SokoNames {
  PredicateId rat, oat, pos_empty, is_box;
  TypeId pos_type;
};

SokoNames soko_names(const LiftedTask& task) {
  const Domain& d = *task.domain;
  auto need = [&](const char* p) {
    auto id = d.find_predicate(p);
    if (!id) {
      throw FlaxError(ExitCode::kBadInput,
                      fmt::format("task '{}' is not a SokomindPlus task: its domain '{}' has no "
                                  "predicate {}",
                                  task.problem_name, d.name, p));
    }
    return *id;
  };
  SokoNames names{need("rat"), need("oat"), need("posempty"), need("isbox"), -1};
  return names;
}

// The cell of "p<i>", or -1.
int cell_of(const std::string& name) {
  if (name.size() < 2 || name[0] != 'p') return -1;
  int value = 0;
  for (size_t i = 1; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9' || value > 1'000'000) return -1;
    value = value * 10 + (name[i] - '0');
  }
  return value;
}

SokoGrid grid_from_atoms(const LiftedTask& task, const SokoNames& names,
                         const std::vector<GroundAtom>& atoms, int size,
                         const std::vector<ObjectId>& box_objects) {
  SokoGrid grid;
  grid.size = size;
  const int cells = size * size;
  grid.wall.assign(cells, true);
  grid.boxes.assign(box_objects.size(), -1);
  grid.goal_cell.assign(box_objects.size(), -1);
  grid.robot = -1;
  auto box_index = [&](ObjectId o) {
    auto it = std::find(box_objects.begin(), box_objects.end(), o);
    return it == box_objects.end() ? -1 : static_cast<int>(it - box_objects.begin());
  };
  for (const GroundAtom& atom : atoms) {
    if (atom.predicate == names.pos_empty) {
      const int cell = cell_of(task.object_names[atom.args[0]]);
      if (cell >= 0 && cell < cells) grid.wall[cell] = false;
    } else if (atom.predicate == names.oat) {
      const int cell = cell_of(task.object_names[atom.args[1]]);
      const int b = box_index(atom.args[0]);
      if (cell >= 0 && cell < cells && b >= 0) {
        grid.boxes[b] = cell;
        grid.wall[cell] = false;
      }
    } else if (atom.predicate == names.rat) {
      const int cell = cell_of(task.object_names[atom.args[1]]);
      if (cell >= 0 && cell < cells) {
        grid.robot = cell;
        grid.wall[cell] = false;
      }
    }
  }
  for (const GoalLiteral& goal : task.goal) {
    if (goal.negated || goal.atom.predicate != names.oat) continue;
    const int b = box_index(goal.atom.args[0]);
    if (b >= 0) grid.goal_cell[b] = cell_of(task.object_names[goal.atom.args[1]]);
  }
  return grid;
}

struct SokoLayout {
  SokoNames names;
  int size = 0;
  std::vector<ObjectId> boxes;
};

SokoLayout soko_layout(const LiftedTask& task) {
  SokoLayout layout{soko_names(task), 0, {}};
  int positions = 0;
  int max_cell = -1;
  for (ObjectId o = 0; o < task.num_objects(); ++o) {
    const int cell = cell_of(task.object_names[o]);
    if (cell >= 0) {
      ++positions;
      max_cell = std::max(max_cell, cell);
    }
  }
  int size = 0;
  while (size * size < positions) ++size;
  if (positions == 0 || size * size != positions || max_cell != positions - 1) {
    throw FlaxError(ExitCode::kBadInput,
                    fmt::format("task '{}': {} cells p0..p{} do not make a square grid (the "
                                "reference layout)",
                                task.problem_name, positions, max_cell));
  }
  layout.size = size;
  for (const GroundAtom& atom : task.init) {
    if (atom.predicate == layout.names.is_box) layout.boxes.push_back(atom.args[0]);
  }
  std::sort(layout.boxes.begin(), layout.boxes.end());
  return layout;
}

}  // namespace

SokoGrid sokomindplus_grid(const LiftedTask& task) {
  const SokoLayout layout = soko_layout(task);
  SokoGrid grid = grid_from_atoms(task, layout.names, task.init, layout.size, layout.boxes);
  if (grid.robot < 0) {
    throw FlaxError(
        ExitCode::kBadInput,
        fmt::format("task '{}': no (rAt r p<i>) in the initial state", task.problem_name));
  }
  return grid;
}

std::vector<SokoGrid> sokomindplus_states(const LiftedTask& task, const Plan& plan) {
  const SokoLayout layout = soko_layout(task);
  const auto states = simulate(task, plan);
  if (states.size() != plan.steps.size() + 1) {
    throw FlaxError(ExitCode::kBadInput,
                    fmt::format("the plan is not valid on task '{}': step {} cannot be applied",
                                task.problem_name, states.size()));
  }
  std::vector<SokoGrid> grids;
  grids.reserve(states.size());
  const SokoGrid first = grid_from_atoms(task, layout.names, task.init, layout.size, layout.boxes);
  for (const auto& atoms : states) {
    SokoGrid grid = grid_from_atoms(task, layout.names, atoms, layout.size, layout.boxes);
    grid.wall = first.wall;  // walls never move; a cell under the robot is not posEmpty-free
    grids.push_back(std::move(grid));
  }
  return grids;
}

std::optional<std::string> sokomindplus_dead_end(const SokoGrid& grid) {
  const int n = grid.size;
  const int cells = n * n;
  auto inside = [n](int r, int c) { return r >= 0 && c >= 0 && r < n && c < n; };
  std::vector<int> box_at(cells, -1);
  for (size_t b = 0; b < grid.boxes.size(); ++b) {
    if (grid.boxes[b] >= 0 && grid.boxes[b] < cells) box_at[grid.boxes[b]] = static_cast<int>(b);
  }
  // Frozen boxes: start from every box, drop those with a free cell on both sides of an axis
  // ("free": not a wall, not the grid's edge, not a box still in the set) until nothing changes.
  std::vector<bool> frozen(grid.boxes.size(), true);
  auto blocks = [&](int r, int c) {
    if (!inside(r, c)) return true;
    const int cell = r * n + c;
    return grid.wall[cell] || (box_at[cell] >= 0 && frozen[box_at[cell]]);
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t b = 0; b < grid.boxes.size(); ++b) {
      if (!frozen[b]) continue;
      const int r = grid.boxes[b] / n, c = grid.boxes[b] % n;
      const bool horizontal = blocks(r, c - 1) || blocks(r, c + 1);
      const bool vertical = blocks(r - 1, c) || blocks(r + 1, c);
      if (!horizontal || !vertical) {
        frozen[b] = false;
        changed = true;
      }
    }
  }
  std::vector<bool> solid = grid.wall;  // walls and frozen boxes
  int frozen_count = 0;
  for (size_t b = 0; b < grid.boxes.size(); ++b) {
    if (frozen[b]) {
      solid[grid.boxes[b]] = true;
      ++frozen_count;
    }
  }
  for (size_t b = 0; b < grid.boxes.size(); ++b) {
    const int goal = grid.goal_cell[b];
    const int start = grid.boxes[b];
    if (goal < 0 || goal == start) continue;
    if (frozen[b]) {
      return fmt::format("goal box b{} at p{} can never move (frozen: a wall, the edge or a "
                         "frozen box beside it on both axes), and its goal is p{}",
                         b, start, goal);
    }
    // Exhaustive search of (box cell, robot cell) with this box alone.
    std::vector<bool> seen(static_cast<size_t>(cells) * cells, false);
    std::deque<std::pair<int, int>> open;
    auto visit = [&](int box, int robot) {
      const size_t key = static_cast<size_t>(box) * cells + robot;
      if (seen[key]) return;
      seen[key] = true;
      open.emplace_back(box, robot);
    };
    visit(start, grid.robot);
    bool reached = false;
    while (!open.empty() && !reached) {
      const auto [box, robot] = open.front();
      open.pop_front();
      const int rr = robot / n, rc = robot % n;
      for (int d = 0; d < 4; ++d) {
        const int r1 = rr + kDr[d], c1 = rc + kDc[d];
        if (!inside(r1, c1) || solid[r1 * n + c1]) continue;
        const int next = r1 * n + c1;
        if (next != box) {
          visit(box, next);
          continue;
        }
        const int r2 = r1 + kDr[d], c2 = c1 + kDc[d];
        if (!inside(r2, c2) || solid[r2 * n + c2]) continue;
        if (r2 * n + c2 == goal) reached = true;
        visit(r2 * n + c2, next);
      }
    }
    if (!reached) {
      return fmt::format("goal box b{} at p{} cannot reach its goal p{} even alone with the "
                         "robot, the walls and the {} frozen boxes",
                         b, start, goal, frozen_count);
    }
  }
  return std::nullopt;
}

}  // namespace flax::domains
