// The reference PDDL encoding of a map, and maps read back from tasks and states.
//
// The writer reproduces the reference suites' text layout byte for byte (tabs, fact order), not
// just an equal task, so a reference file and ours can be compared with diff.
#include <algorithm>
#include <charconv>
#include <string>

#include "flax/errors.hpp"
#include "flax/mazenamo.hpp"

namespace flax::mazenamo {

namespace {

void append_int(std::string* out, int64_t value) {
  char buffer[24];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out->append(buffer, result.ptr);
}

// "\t\t(name a b)\n" with object names built from a prefix and an index.
void fact1(std::string* out, const char* predicate, char prefix, int64_t index) {
  out->append("\t\t(");
  out->append(predicate);
  out->push_back(' ');
  out->push_back(prefix);
  append_int(out, index);
  out->append(")\n");
}

void fact2(std::string* out, const char* predicate, char prefix1, int64_t index1, char prefix2,
           int64_t index2) {
  out->append("\t\t(");
  out->append(predicate);
  out->push_back(' ');
  out->push_back(prefix1);
  append_int(out, index1);
  out->push_back(' ');
  out->push_back(prefix2);
  append_int(out, index2);
  out->append(")\n");
}

void box_facts(std::string* out, int64_t obstacle, const char* weight, bool on_ground, bool clear) {
  fact1(out, weight, 'o', obstacle);
  fact1(out, "isMoveable", 'o', obstacle);
  if (on_ground) fact1(out, "onGround", 'o', obstacle);
  if (clear) fact1(out, "clear", 'o', obstacle);
}

const char* heading_predicate(Heading heading) {
  switch (heading) {
    case Heading::kUp: return "dirIsUp";
    case Heading::kRight: return "dirIsRight";
    case Heading::kDown: return "dirIsDown";
    case Heading::kLeft: return "dirIsLeft";
  }
  return "dirIsUp";
}

[[noreturn]] void not_mazenamo(const std::string& what) {
  throw FlaxError(ExitCode::kBadInput, "not a MazeNamo grid task: " + what);
}

// k for an object named "p{k}" (no sign, no leading zeros), else -1.
int64_t cell_number(const std::string& name, char prefix) {
  if (name.size() < 2 || name[0] != prefix) return -1;
  if (name.size() > 2 && name[1] == '0') return -1;
  int64_t value = 0;
  auto result = std::from_chars(name.data() + 1, name.data() + name.size(), value);
  if (result.ec != std::errc() || result.ptr != name.data() + name.size()) return -1;
  return value;
}

PredicateId need_predicate(const Domain& domain, const char* name) {
  auto id = domain.find_predicate(name);
  if (!id) not_mazenamo(std::string("the domain has no predicate ") + name);
  return *id;
}

}  // namespace

std::string write_problem(const Map& map, const std::string& problem_name) {
  check_map(map, "write_problem");
  const int n = map.size;
  const int64_t cells = int64_t{n} * n;
  std::string out;
  out.reserve(static_cast<size_t>(cells) * 120 + 256);
  out.append("(define (problem ").append(problem_name).append(")\n");
  out.append("    (:domain mazenamo)\n    (:objects\n\t\tr - robot\n");
  if (map.holding_light) out.append("\t\to0 - obstacle\n");
  for (int64_t k = 0; k < cells; ++k) {
    out.append("\t\tp");
    append_int(&out, k);
    out.append(" - pos\n");
    Terrain terrain = map.cells[k];
    if (terrain != Terrain::kFloor) {
      out.append("\t\to");
      append_int(&out, k + 1);
      out.append(" - obstacle\n");
    }
    if (terrain == Terrain::kLightOnHeavy) {
      out.append("\t\to");
      append_int(&out, cells + k + 1);
      out.append(" - obstacle\n");
    }
  }
  out.append("    )\n    (:init\n");
  out.append("\t\t(rAt r p");
  append_int(&out, map.robot);
  out.append(")\n");
  if (map.holding_light) {
    out.append("\t\t(holding r o0)\n");
    box_facts(&out, 0, "isLight", false, false);
  } else {
    out.append("\t\t(handempty)\n");
  }
  out.append("\t\t(").append(heading_predicate(map.heading)).append(" r)\n");
  for (int64_t k = 0; k < cells; ++k) {
    int64_t row = k / n, col = k % n;
    switch (map.cells[k]) {
      case Terrain::kFloor:
        fact1(&out, "posEmpty", 'p', k);
        break;
      case Terrain::kWall:
        fact2(&out, "oAt", 'o', k + 1, 'p', k);
        break;
      case Terrain::kHeavy:
        fact2(&out, "oAt", 'o', k + 1, 'p', k);
        box_facts(&out, k + 1, "isHeavy", true, true);
        break;
      case Terrain::kLight:
        fact2(&out, "oAt", 'o', k + 1, 'p', k);
        box_facts(&out, k + 1, "isLight", true, true);
        break;
      case Terrain::kLightOnHeavy: {
        int64_t light = cells + k + 1;
        fact2(&out, "oAt", 'o', k + 1, 'p', k);
        box_facts(&out, k + 1, "isHeavy", true, false);
        fact2(&out, "oAt", 'o', light, 'p', k);
        box_facts(&out, light, "isLight", false, true);
        fact2(&out, "upon", 'o', light, 'o', k + 1);
        break;
      }
    }
    if (row < n - 1) fact2(&out, "upTo", 'p', k, 'p', k + n);
    if (row > 0) fact2(&out, "downTo", 'p', k, 'p', k - n);
    if (col < n - 1) fact2(&out, "leftTo", 'p', k, 'p', k + 1);
    if (col > 0) fact2(&out, "rightTo", 'p', k, 'p', k - 1);
  }
  out.append("    )\n    (:goal\n");
  out.append("\t\t(rAt r p");
  append_int(&out, map.goal);
  out.append(")\n    )\n    )");
  return out;
}

StateReader::StateReader(const LiftedTask& task) : task_(&task) {
  const Domain& domain = *task.domain;
  o_at_ = need_predicate(domain, "oat");
  r_at_ = need_predicate(domain, "rat");
  upon_ = need_predicate(domain, "upon");
  holding_ = need_predicate(domain, "holding");
  dir_up_ = need_predicate(domain, "dirisup");
  dir_down_ = need_predicate(domain, "dirisdown");
  dir_left_ = need_predicate(domain, "dirisleft");
  dir_right_ = need_predicate(domain, "dirisright");
  PredicateId is_heavy = need_predicate(domain, "isheavy");
  PredicateId is_light = need_predicate(domain, "islight");
  PredicateId is_moveable = need_predicate(domain, "ismoveable");
  auto pos_type = domain.find_type("pos");
  auto obstacle_type = domain.find_type("obstacle");
  if (!pos_type || !obstacle_type) not_mazenamo("the domain lacks the types pos and obstacle");

  const int objects = task.num_objects();
  cell_of_object_.assign(objects, -1);
  is_obstacle_.assign(objects, false);
  kind_of_object_.assign(objects, Terrain::kWall);
  int64_t cells = 0;
  for (ObjectId o = 0; o < objects; ++o) {
    if (domain.is_subtype(task.object_types[o], *pos_type)) ++cells;
    if (domain.is_subtype(task.object_types[o], *obstacle_type)) is_obstacle_[o] = true;
  }
  int64_t n = 0;
  while ((n + 1) * (n + 1) <= cells) ++n;
  if (n * n != cells || n == 0) {
    not_mazenamo(std::to_string(cells) + " cells do not form a square grid");
  }
  size_ = static_cast<int>(n);
  for (ObjectId o = 0; o < objects; ++o) {
    if (!domain.is_subtype(task.object_types[o], *pos_type)) continue;
    int64_t k = cell_number(task.object_names[o], 'p');
    if (k < 0 || k >= cells) {
      not_mazenamo("cell \"" + task.object_names[o] + "\" is not named p0 .. p" +
                   std::to_string(cells - 1));
    }
    cell_of_object_[o] = static_cast<int>(k);
  }
  // Static obstacle kinds come from the initial state: they never change.
  std::vector<uint8_t> flags(objects, 0);  // 1 heavy, 2 light, 4 moveable
  for (const GroundAtom& atom : task.init) {
    if (atom.args.size() != 1) continue;
    if (atom.predicate == is_heavy) flags[atom.args[0]] |= 1;
    if (atom.predicate == is_light) flags[atom.args[0]] |= 2;
    if (atom.predicate == is_moveable) flags[atom.args[0]] |= 4;
  }
  for (ObjectId o = 0; o < objects; ++o) {
    if (!is_obstacle_[o]) continue;
    switch (flags[o]) {
      case 0: kind_of_object_[o] = Terrain::kWall; break;
      case 1 | 4: kind_of_object_[o] = Terrain::kHeavy; break;
      case 2 | 4: kind_of_object_[o] = Terrain::kLight; break;
      default:
        not_mazenamo("obstacle " + task.object_names[o] +
                     " is neither a wall, a heavy box (isHeavy isMoveable) nor a light box "
                     "(isLight isMoveable)");
    }
  }
  if (task.goal.size() != 1 || task.goal[0].negated || task.goal[0].atom.predicate != r_at_) {
    not_mazenamo("the goal must be a single (rAt r p)");
  }
  goal_ = cell_of_object_[task.goal[0].atom.args[1]];
  if (goal_ < 0) not_mazenamo("the goal's rAt names no cell");
}

Map StateReader::read(const std::vector<GroundAtom>& state) const {
  const LiftedTask& task = *task_;
  Map map;
  map.size = size_;
  map.cells.assign(static_cast<size_t>(size_) * size_, Terrain::kFloor);
  map.goal = goal_;
  int robots = 0, headings = 0;
  for (const GroundAtom& atom : state) {
    if (atom.predicate == o_at_) {
      ObjectId o = atom.args[0];
      int cell = cell_of_object_[atom.args[1]];
      if (cell < 0 || !is_obstacle_[o]) not_mazenamo(task.atom_string(atom) + " is ill-typed");
      Terrain kind = kind_of_object_[o];
      Terrain& here = map.cells[cell];
      if (here == Terrain::kFloor) {
        here = kind;
      } else if ((here == Terrain::kHeavy && kind == Terrain::kLight) ||
                 (here == Terrain::kLight && kind == Terrain::kHeavy)) {
        here = Terrain::kLightOnHeavy;
      } else {
        not_mazenamo("two obstacles on cell " + task.object_names[atom.args[1]] +
                     " that cannot be stacked");
      }
    } else if (atom.predicate == r_at_) {
      map.robot = cell_of_object_[atom.args[1]];
      ++robots;
    } else if (atom.predicate == holding_) {
      if (kind_of_object_[atom.args[1]] != Terrain::kLight) {
        not_mazenamo("the robot holds " + task.object_names[atom.args[1]] +
                     ", which is not a light box");
      }
      map.holding_light = true;
    } else if (atom.predicate == dir_up_ || atom.predicate == dir_down_ ||
               atom.predicate == dir_left_ || atom.predicate == dir_right_) {
      ++headings;
      map.heading = atom.predicate == dir_up_     ? Heading::kUp
                    : atom.predicate == dir_right_ ? Heading::kRight
                    : atom.predicate == dir_down_  ? Heading::kDown
                                                   : Heading::kLeft;
    }
  }
  if (robots != 1 || map.robot < 0) not_mazenamo("the state must place the robot on one cell");
  if (headings != 1) not_mazenamo("the robot must have exactly one heading");
  check_map(map, task.problem_name);
  return map;
}

Map map_from_task(const LiftedTask& task) {
  StateReader reader(task);
  Map map = reader.read(task.init);
  const Domain& domain = *task.domain;
  const int n = map.size;
  // The static grid must be exactly the reference adjacency, and posEmpty must agree with the
  // boxes: otherwise writing the map again would silently change the task.
  PredicateId up = need_predicate(domain, "upto"), down = need_predicate(domain, "downto");
  PredicateId left = need_predicate(domain, "leftto"), right = need_predicate(domain, "rightto");
  PredicateId empty = need_predicate(domain, "posempty");
  std::vector<int> object_of_cell(static_cast<size_t>(n) * n, -1);
  std::vector<int> cell_of_object(task.num_objects(), -1);
  for (ObjectId o = 0; o < task.num_objects(); ++o) {
    int64_t k = cell_number(task.object_names[o], 'p');
    if (k >= 0 && k < int64_t{n} * n && task.object_names[o][0] == 'p') {
      object_of_cell[k] = o;
      cell_of_object[o] = static_cast<int>(k);
    }
  }
  int64_t adjacency = 0;
  std::vector<bool> empty_cell(static_cast<size_t>(n) * n, false);
  for (const GroundAtom& atom : task.init) {
    PredicateId p = atom.predicate;
    if (p == empty) {
      int cell = cell_of_object[atom.args[0]];
      if (cell < 0) not_mazenamo(task.atom_string(atom) + " names no cell");
      empty_cell[cell] = true;
      continue;
    }
    if (p != up && p != down && p != left && p != right) continue;
    int a = cell_of_object[atom.args[0]], b = cell_of_object[atom.args[1]];
    bool ok = a >= 0 && b >= 0;
    if (ok && p == up) ok = b == a + n;
    if (ok && p == down) ok = b == a - n;
    if (ok && p == left) ok = b == a + 1 && a % n != n - 1;
    if (ok && p == right) ok = b == a - 1 && a % n != 0;
    if (!ok) not_mazenamo(task.atom_string(atom) + " is not an adjacency of the grid");
    ++adjacency;
  }
  if (adjacency != 4 * int64_t{n} * (n - 1)) {
    not_mazenamo("expected " + std::to_string(4 * n * (n - 1)) + " adjacency facts, found " +
                 std::to_string(adjacency));
  }
  for (int cell = 0; cell < n * n; ++cell) {
    if (empty_cell[cell] != (map.cells[cell] == Terrain::kFloor)) {
      not_mazenamo("posEmpty of " + task.object_names[object_of_cell[cell]] +
                   " disagrees with the boxes on it");
    }
  }
  return map;
}

std::vector<Map> plan_states(const LiftedTask& task, const Plan& plan) {
  std::vector<std::vector<GroundAtom>> states = simulate(task, plan);
  if (states.size() != plan.steps.size() + 1) {
    ValidationResult result = validate(task, plan);
    throw FlaxError(ExitCode::kInvalidPlan,
                    "plan step " + std::to_string(states.size()) + " is not applicable: " +
                        result.message);
  }
  StateReader reader(task);
  std::vector<Map> maps;
  maps.reserve(states.size());
  for (const auto& state : states) maps.push_back(reader.read(state));
  return maps;
}

}  // namespace flax::mazenamo
