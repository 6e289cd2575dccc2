// Projections of a GroundTask onto a pattern (a set of variables), for pattern-database
// heuristics (private to src/search).
//
// Contract:
// - select_pattern(): the goal variables first (in variable order, each only while the number
//   of abstract states stays within `max_states`), then greedily the variable that is a
//   precondition of the most operators changing a pattern variable (ties: smaller domain, then
//   smaller id), again only within the budget. Sorted by variable.
// - An abstract operator is the restriction of task operators to the pattern; operators with
//   the same restricted preconditions and effects share one, and those that change no pattern
//   variable have none. Under a cost function c (per task operator) an abstract operator costs
//   the least c of its task operators, so every abstract distance is at most the cost of any
//   concrete plan under c: admissible for every non-negative c.
// - goal_distances(c): the distance of every abstract state under c (kNoPath when no abstract
//   goal is reachable, which proves every concrete state mapped there a dead end).
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "flax/ground_task.hpp"
#include "search/heuristic.hpp"

namespace flax::search {

inline constexpr int64_t kNoPath = std::numeric_limits<int64_t>::max();

std::vector<int32_t> select_pattern(const GroundTask& task, int64_t max_states);
// The same greedy choice started from the variables of `seeds` instead of the goal's, and with
// `multi_valued_only` adding no variable of two values.
std::vector<int32_t> select_pattern(const GroundTask& task, int64_t max_states,
                                    std::span<const FactPair> seeds, bool multi_valued_only);

class Projection {
 public:
  Projection(const GroundTask& task, std::vector<int32_t> pattern);

  const std::vector<int32_t>& pattern() const { return pattern_; }
  int64_t num_states() const { return num_states_; }
  int64_t abstract_state(StateView state) const {
    int64_t index = 0;
    for (size_t i = 0; i < pattern_.size(); ++i) index += multiplier_[i] * state[pattern_[i]];
    return index;
  }
  // Task operators that have an abstract operator (that change some pattern variable).
  const std::vector<int32_t>& relevant_operators() const { return ground_ops_; }

  std::vector<int64_t> goal_distances(std::span<const int64_t> op_costs) const;
  // Per task operator: the least cost that keeps every finite distance of `distances` (from
  // goal_distances()) a lower bound, max(0, h(s) - h(t)) over the transitions s -> t of its
  // abstract operator; 0 for operators without one. At most the operator's cost.
  std::vector<int64_t> saturated_costs(const std::vector<int64_t>& distances,
                                       int32_t num_operators) const;

 private:
  void abstract_costs(std::span<const int64_t> op_costs, std::vector<int64_t>& out) const;

  std::vector<int32_t> pattern_;
  std::vector<int64_t> multiplier_;
  int64_t num_states_ = 1;
  std::vector<char> is_goal_;
  // Abstract operators: the task operators of abstract operator a are
  // ground_ops_[ops_begin_[a] .. ops_begin_[a + 1]).
  std::vector<int32_t> ops_begin_, ground_ops_;
  // Forward transitions in CSR form: from abstract state s, (target, abstract operator).
  std::vector<int64_t> edge_begin_;
  std::vector<int32_t> edge_target_, edge_op_;
};

}  // namespace flax::search
