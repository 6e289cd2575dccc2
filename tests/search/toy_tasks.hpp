// Hand-made GroundTasks for the search tests, small enough to check by hand.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "flax/ground_task.hpp"

namespace flax::search::testing {

inline GroundVariable variable(int domain_size) {
  GroundVariable v;
  v.value_atoms.assign(domain_size, -1);
  return v;
}

inline int add_op(GroundTask& task, std::vector<FactPair> pre, std::vector<FactPair> eff,
                  int64_t cost = 1) {
  GroundOperator op;
  op.action = static_cast<ActionId>(task.operators.size());
  op.preconditions = std::move(pre);
  op.effects = std::move(eff);
  op.cost = cost;
  if (cost != 1) task.unit_cost = false;
  task.operators.push_back(std::move(op));
  return task.num_operators() - 1;
}

// A line of `n` cells with moves both ways; start at 0, goal at n-1. Optimal cost n-1.
inline GroundTask line_task(int n) {
  GroundTask task;
  task.variables = {variable(n)};
  for (int i = 0; i + 1 < n; ++i) {
    add_op(task, {{0, i}}, {{0, i + 1}});
    add_op(task, {{0, i + 1}}, {{0, i}});
  }
  task.initial_state = {0};
  task.goal = {{0, n - 1}};
  return task;
}

// Key and door. Variables: robot at {A=0, B=1, C=2}; key {on floor=0, held=1};
// door {closed=0, open=1}. Operators (cost 1 unless `costly`):
//   0 pick key (at A, key on floor)   1 move A->B   2 move B->A
//   3 open door (at B, key held, door closed)   4 move B->C (door open)   5 move C->B
// Init: at A, key on floor, door closed. Goal: at C. Optimal plan: 0 1 3 4 (cost 4).
// By hand: h^max(init) = 3, h^add(init) = 5, h^FF(init) = 4 with preferred {0, 1}.
inline GroundTask key_door_task() {
  GroundTask task;
  task.variables = {variable(3), variable(2), variable(2)};
  add_op(task, {{0, 0}, {1, 0}}, {{1, 1}});
  add_op(task, {{0, 0}}, {{0, 1}});
  add_op(task, {{0, 1}}, {{0, 0}});
  add_op(task, {{0, 1}, {1, 1}, {2, 0}}, {{2, 1}});
  add_op(task, {{0, 1}, {2, 1}}, {{0, 2}});
  add_op(task, {{0, 2}}, {{0, 1}});
  task.initial_state = {0, 0, 0};
  task.goal = {{0, 2}};
  return task;
}

// Relaxed-solvable but unsolvable: the goal needs a = 0 and b = 1, but b = 1 needs a = 1 and
// a never returns to 0. Plus `toggles` free binary variables that multiply the state space.
inline GroundTask trap_task(int toggles = 0) {
  GroundTask task;
  task.variables = {variable(2), variable(2), variable(2)};
  add_op(task, {{0, 0}}, {{0, 1}});                  // a: 0 -> 1, for good
  add_op(task, {{0, 1}}, {{1, 1}});                  // b = 1 needs a = 1
  add_op(task, {{0, 0}, {1, 1}}, {{2, 1}});          // the goal needs a = 0 and b = 1
  for (int t = 0; t < toggles; ++t) {
    const int var = task.num_variables();
    task.variables.push_back(variable(2));
    add_op(task, {{var, 0}}, {{var, 1}});
    add_op(task, {{var, 1}}, {{var, 0}});
  }
  task.initial_state.assign(task.num_variables(), 0);
  task.goal = {{2, 1}};
  return task;
}

// Goal unreachable even in the relaxation: moves 0 <-> 1 only, goal 3.
inline GroundTask relaxed_unsolvable_task() {
  GroundTask task;
  task.variables = {variable(4)};
  add_op(task, {{0, 0}}, {{0, 1}});
  add_op(task, {{0, 1}}, {{0, 0}});
  add_op(task, {{0, 2}}, {{0, 3}});
  task.initial_state = {0};
  task.goal = {{0, 3}};
  return task;
}

// A w x h grid with a robot and `num_switches` binary switches, each set by visiting its cell.
// Goal: all switches on and the robot back at the corner. Non-trivial for every engine.
inline GroundTask switches_task(int w, int h, int num_switches, uint32_t seed) {
  GroundTask task;
  task.variables.push_back(variable(w * h));
  std::mt19937 rng(seed);
  for (int cell = 0; cell < w * h; ++cell) {
    const int x = cell % w, y = cell / w;
    if (x + 1 < w) add_op(task, {{0, cell}}, {{0, cell + 1}});
    if (x > 0) add_op(task, {{0, cell}}, {{0, cell - 1}});
    if (y + 1 < h) add_op(task, {{0, cell}}, {{0, cell + w}});
    if (y > 0) add_op(task, {{0, cell}}, {{0, cell - w}});
  }
  for (int s = 0; s < num_switches; ++s) {
    const int var = task.num_variables();
    task.variables.push_back(variable(2));
    const int cell = static_cast<int>(rng() % static_cast<uint32_t>(w * h));
    add_op(task, {{0, cell}, {var, 0}}, {{var, 1}}, 1 + static_cast<int64_t>(rng() % 3));
    task.goal.push_back({var, 1});
  }
  task.initial_state.assign(task.num_variables(), 0);
  task.goal.insert(task.goal.begin(), FactPair{0, 0});
  return task;
}

// Applies `plan` from the initial state; true when every step is applicable and the goal holds.
inline bool plan_is_valid(const GroundTask& task, const std::vector<int32_t>& plan,
                          int64_t* cost = nullptr) {
  std::vector<int32_t> state = task.initial_state;
  int64_t total = 0;
  for (int32_t op : plan) {
    if (op < 0 || op >= task.num_operators()) return false;
    const GroundOperator& o = task.operators[op];
    for (const FactPair& pre : o.preconditions) {
      if (state[pre.var] != pre.value) return false;
    }
    for (const FactPair& eff : o.effects) state[eff.var] = eff.value;
    total += o.cost;
  }
  for (const FactPair& g : task.goal) {
    if (state[g.var] != g.value) return false;
  }
  if (cost) *cost = total;
  return true;
}

}  // namespace flax::search::testing
