// The delete relaxation of a GroundTask in flat arrays, the one layout shared by every heuristic
// here (h^max, h^add, h^FF, LM-cut) and the landmark generator (private to src/search).
//
// Contract:
// - A fact (var, value) is the proposition fact_offset[var] + value; propositions are dense.
// - Every operator keeps its preconditions and effects as proposition lists (CSR: the entries of
//   operator o lie in [begin[o], begin[o + 1])). Operators keep their GroundTask ids.
// - precondition_of[p] lists the operators that require p, achievers[p] those that add p, both
//   in increasing operator order, so every traversal is deterministic. The achiever index is
//   built only on request (h^max, h^add and h^FF never walk it backwards).
// - With `artificial` set, two extra propositions follow the facts: true_prop (the precondition
//   of every operator that has none, so each operator has at least one) and goal_prop, added
//   by one extra zero-cost operator goal_op whose preconditions are the goal facts.
// - cost[o] is the operator's cost as the heuristic sees it (CostType: the task's own, or 1),
//   read through the view, never from a copy of the task.
// - build() polls `deadline` once per few thousand operators and throws SetupTimeUp
//   (search/setup_poller.hpp) once it has passed.
// - Used by every heuristic on the delete relaxation (h^max, h^add, h^FF through
//   RelaxedExploration, LM-cut, the landmark generator and landmark count): one layout.
#pragma once

#include <cstdint>
#include <vector>

#include "flax/deadline.hpp"
#include "flax/ground_task.hpp"
#include "search/heuristic.hpp"
#include "search/setup_poller.hpp"

namespace flax::search {

struct RelaxedTask {
  int32_t num_facts = 0;  // propositions that are facts of the task
  int32_t num_props = 0;  // num_facts, plus 2 with artificial propositions
  int32_t num_ops = 0;    // operators of the task, plus 1 with the artificial goal operator
  int32_t true_prop = -1;
  int32_t goal_prop = -1;
  int32_t goal_op = -1;

  std::vector<int32_t> fact_offset;  // per variable
  std::vector<int32_t> pre_begin, pre;
  std::vector<int32_t> eff_begin, eff;
  std::vector<int64_t> cost;
  std::vector<int32_t> pre_of_begin, pre_of;
  std::vector<int32_t> ach_begin, ach;
  std::vector<int32_t> goal_facts;

  int32_t fact(int32_t var, int32_t value) const { return fact_offset[var] + value; }
  int32_t fact(const FactPair& f) const { return fact_offset[f.var] + f.value; }

  enum class Achievers { kIndexed, kNotIndexed };

  static RelaxedTask build(const GroundTask& task, bool artificial, CostType cost_type,
                           Achievers achievers = Achievers::kIndexed,
                           const Deadline& deadline = Deadline()) {
    SetupPoller poll(deadline);
    poll.check();
    RelaxedTask r;
    r.fact_offset.resize(task.variables.size());
    for (size_t v = 0; v < task.variables.size(); ++v) {
      r.fact_offset[v] = r.num_facts;
      r.num_facts += task.variables[v].domain_size();
    }
    r.num_props = r.num_facts + (artificial ? 2 : 0);
    if (artificial) {
      r.true_prop = r.num_facts;
      r.goal_prop = r.num_facts + 1;
    }
    for (const FactPair& g : task.goal) r.goal_facts.push_back(r.fact(g));

    r.num_ops = task.num_operators() + (artificial ? 1 : 0);
    r.pre_begin.reserve(r.num_ops + 1);
    r.eff_begin.reserve(r.num_ops + 1);
    r.cost.reserve(r.num_ops);
    for (const GroundOperator& op : task.operators) {
      poll();
      r.pre_begin.push_back(static_cast<int32_t>(r.pre.size()));
      r.eff_begin.push_back(static_cast<int32_t>(r.eff.size()));
      for (const FactPair& p : op.preconditions) r.pre.push_back(r.fact(p));
      if (artificial && op.preconditions.empty()) r.pre.push_back(r.true_prop);
      for (const FactPair& e : op.effects) r.eff.push_back(r.fact(e));
      r.cost.push_back(operator_cost(op, cost_type));
    }
    if (artificial) {
      r.goal_op = task.num_operators();
      r.pre_begin.push_back(static_cast<int32_t>(r.pre.size()));
      r.eff_begin.push_back(static_cast<int32_t>(r.eff.size()));
      for (int32_t g : r.goal_facts) r.pre.push_back(g);
      if (r.goal_facts.empty()) r.pre.push_back(r.true_prop);
      r.eff.push_back(r.goal_prop);
      r.cost.push_back(0);
    }
    r.pre_begin.push_back(static_cast<int32_t>(r.pre.size()));
    r.eff_begin.push_back(static_cast<int32_t>(r.eff.size()));

    poll.check();
    build_index(r.num_props, r.num_ops, r.pre_begin, r.pre, r.pre_of_begin, r.pre_of);
    poll.check();
    if (achievers == Achievers::kIndexed) {
      build_index(r.num_props, r.num_ops, r.eff_begin, r.eff, r.ach_begin, r.ach);
    }
    return r;
  }

 private:
  // Inverts operator -> propositions into proposition -> operators (counting sort keeps the
  // operators of each proposition in increasing order).
  static void build_index(int32_t num_props, int32_t num_ops, const std::vector<int32_t>& begin,
                          const std::vector<int32_t>& entries, std::vector<int32_t>& index_begin,
                          std::vector<int32_t>& index) {
    index_begin.assign(num_props + 1, 0);
    for (int32_t p : entries) ++index_begin[p + 1];
    for (int32_t p = 0; p < num_props; ++p) index_begin[p + 1] += index_begin[p];
    index.assign(entries.size(), 0);
    std::vector<int32_t> fill(index_begin.begin(), index_begin.end() - 1);
    for (int32_t o = 0; o < num_ops; ++o) {
      for (int32_t i = begin[o]; i < begin[o + 1]; ++i) index[fill[entries[i]]++] = o;
    }
  }
};

}  // namespace flax::search
