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

#include "flax/deadline.hpp"
#include "flax/ground_task.hpp"
#include "search/heuristic.hpp"

namespace flax::search {

inline constexpr int64_t kNoPath = std::numeric_limits<int64_t>::max();

std::vector<int32_t> select_pattern(const GroundTask& task, int64_t max_states);
// The same greedy choice started from the variables of `seeds` instead of the goal's, and with
// `multi_valued_only` adding no variable of two values.
std::vector<int32_t> select_pattern(const GroundTask& task, int64_t max_states,
                                    std::span<const FactPair> seeds, bool multi_valued_only);

// Counterexample-guided growth of `pattern` (Rovner, Sievers and Helmert's CEGAR idea for
// patterns, on one pattern): take an optimal abstract plan from the initial state under the
// task's costs, replay it on the concrete initial state, and at the first abstract step that no
// task operator of it can take (a precondition outside the pattern fails: on MazeNamo a cell the
// robot walks through is not empty) add that precondition's variable; when the plan runs
// through but a goal fact outside the pattern fails, add its variable. Repeats until the
// abstract plan is a concrete one, no abstract plan exists, or the next variable would take the
// pattern past `max_states` abstract states or its projection past 2^24 transitions (the
// flaw's other variables are tried first), or after `max_refinements` projections. Deterministic: the
// abstract plan follows the first optimal edge (abstract operator order) at each state, and
// among a step's task operators the flaw is read from the one with fewest failed
// preconditions (the first such). Sorted by variable. With a deadline, building and solving
// each projection polls it (SetupPoller, setup_poller.hpp) and throws SetupTimeUp once it has
// passed, so run_search() reports a time limit instead of finishing the refinement.
std::vector<int32_t> refine_pattern(const GroundTask& task, std::vector<int32_t> pattern,
                                    int64_t max_states, int max_refinements,
                                    const Deadline* deadline = nullptr);

class Projection {
 public:
  // With a deadline the construction polls it and throws SetupTimeUp once it has passed.
  Projection(const GroundTask& task, std::vector<int32_t> pattern,
             const Deadline* deadline = nullptr);

  const std::vector<int32_t>& pattern() const { return pattern_; }
  int64_t num_states() const { return num_states_; }
  int64_t abstract_state(StateView state) const {
    int64_t index = 0;
    for (size_t i = 0; i < pattern_.size(); ++i) index += multiplier_[i] * state[pattern_[i]];
    return index;
  }
  // Task operators that have an abstract operator (that change some pattern variable).
  const std::vector<int32_t>& relevant_operators() const { return ground_ops_; }
  int32_t num_abstract_operators() const { return static_cast<int32_t>(ops_begin_.size()) - 1; }
  // The task operators of abstract operator a, in id order.
  std::span<const int32_t> task_operators(int32_t a) const {
    return {ground_ops_.data() + ops_begin_[a], ground_ops_.data() + ops_begin_[a + 1]};
  }
  // An optimal abstract path from abstract state `start` (its states, start first), given the
  // distances of goal_distances(op_costs): at each state the target of the first edge whose
  // cost plus the target's distance is the state's distance. Just {start} when start is a goal
  // or has no path; stops if it would revisit a state (zero-cost cycles).
  std::vector<int64_t> abstract_path(const std::vector<int64_t>& distances,
                                     std::span<const int64_t> op_costs, int64_t start) const;
  // The abstract operators of the edges s -> t whose cost plus t's distance is s's distance.
  std::vector<int32_t> step_operators(const std::vector<int64_t>& distances,
                                      std::span<const int64_t> op_costs, int64_t s,
                                      int64_t t) const;
  bool is_goal_state(int64_t s) const { return is_goal_[static_cast<size_t>(s)] != 0; }

  // With a deadline: polled, SetupTimeUp once it has passed.
  std::vector<int64_t> goal_distances(std::span<const int64_t> op_costs,
                                      const Deadline* deadline = nullptr) const;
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
