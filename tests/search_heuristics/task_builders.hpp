// Hand-made and random GroundTasks for the LM-cut and landmark tests, and a brute-force oracle
// (explicit state-space Dijkstra) to check them against.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <queue>
#include <random>
#include <utility>
#include <vector>

#include "flax/ground_task.hpp"
#include "search/toy_tasks.hpp"

namespace flax::search::heuristics_testing {

using State = std::vector<int32_t>;
inline constexpr int64_t kUnreachable = std::numeric_limits<int64_t>::max();

inline GroundTask make_task(std::vector<int> domain_sizes) {
  GroundTask task;
  for (int size : domain_sizes) {
    GroundVariable v;
    v.value_atoms.assign(size, -1);
    task.variables.push_back(v);
  }
  task.initial_state.assign(domain_sizes.size(), 0);
  return task;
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

// The key-and-door task of the search tests (tests/search/toy_tasks.hpp): optimal cost 4.
using flax::search::testing::key_door_task;

inline bool applicable(const GroundOperator& op, const State& s) {
  for (const FactPair& p : op.preconditions) {
    if (s[p.var] != p.value) return false;
  }
  return true;
}

inline State apply_op(const GroundOperator& op, State s) {
  for (const FactPair& e : op.effects) s[e.var] = e.value;
  return s;
}

inline bool is_goal(const GroundTask& task, const State& s) {
  for (const FactPair& g : task.goal) {
    if (s[g.var] != g.value) return false;
  }
  return true;
}

// Optimal plan cost from `start` (kUnreachable when no plan exists).
inline int64_t optimal_cost(const GroundTask& task, const State& start) {
  std::map<State, int64_t> distance;
  using Entry = std::pair<int64_t, State>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  distance[start] = 0;
  queue.emplace(0, start);
  while (!queue.empty()) {
    auto [d, s] = queue.top();
    queue.pop();
    if (d > distance[s]) continue;
    if (is_goal(task, s)) return d;
    for (const GroundOperator& op : task.operators) {
      if (!applicable(op, s)) continue;
      State t = apply_op(op, s);
      auto it = distance.find(t);
      if (it == distance.end() || d + op.cost < it->second) {
        distance[t] = d + op.cost;
        queue.emplace(d + op.cost, t);
      }
    }
  }
  return kUnreachable;
}

// Every state reachable from the initial state, in BFS order.
inline std::vector<State> reachable_states(const GroundTask& task) {
  std::map<State, bool> seen;
  std::vector<State> order = {task.initial_state};
  seen[task.initial_state] = true;
  for (size_t i = 0; i < order.size(); ++i) {
    for (const GroundOperator& op : task.operators) {
      if (!applicable(op, order[i])) continue;
      State t = apply_op(op, order[i]);
      if (seen.emplace(t, true).second) order.push_back(t);
    }
  }
  return order;
}

// A random FDR task: `vars` variables of 2-3 values, `ops` operators with 0-2 preconditions and
// 1-2 effects (never an effect equal to its precondition), costs 0-4 unless `unit`.
inline GroundTask random_task(std::mt19937& rng, int vars, int ops, bool unit) {
  std::vector<int> sizes;
  for (int v = 0; v < vars; ++v) sizes.push_back(2 + static_cast<int>(rng() % 2));
  GroundTask task = make_task(sizes);
  for (int o = 0; o < ops; ++o) {
    std::vector<int> order(vars);
    for (int v = 0; v < vars; ++v) order[v] = v;
    std::shuffle(order.begin(), order.end(), rng);
    int num_pre = static_cast<int>(rng() % 3);
    int num_eff = 1 + static_cast<int>(rng() % 2);
    std::map<int, int> pre, eff;
    for (int i = 0; i < num_pre && i < vars; ++i) {
      pre[order[i]] = static_cast<int>(rng() % sizes[order[i]]);
    }
    std::shuffle(order.begin(), order.end(), rng);
    for (int i = 0; i < num_eff && i < vars; ++i) {
      int v = order[i];
      int value = static_cast<int>(rng() % sizes[v]);
      if (pre.count(v) && pre[v] == value) value = (value + 1) % sizes[v];
      eff[v] = value;
    }
    std::vector<FactPair> pre_list, eff_list;
    for (auto [v, d] : pre) pre_list.push_back({v, d});
    for (auto [v, d] : eff) eff_list.push_back({v, d});
    add_op(task, pre_list, eff_list, unit ? 1 : static_cast<int64_t>(rng() % 5));
  }
  for (int v = 0; v < vars; ++v) task.initial_state[v] = static_cast<int>(rng() % sizes[v]);
  int goals = 1 + static_cast<int>(rng() % 2);
  std::vector<int> order(vars);
  for (int v = 0; v < vars; ++v) order[v] = v;
  std::shuffle(order.begin(), order.end(), rng);
  std::map<int, int> goal;
  for (int i = 0; i < goals; ++i) goal[order[i]] = static_cast<int>(rng() % sizes[order[i]]);
  for (auto [v, d] : goal) task.goal.push_back({v, d});
  return task;
}

}  // namespace flax::search::heuristics_testing
