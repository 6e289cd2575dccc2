// RelaxedExploration: the cost-based reachability analysis behind h^max, h^add and h^FF, over
// the delete relaxation of a GroundTask in the one layout of src/search (RelaxedTask, without
// artificial propositions).
//
// Facts are (var, value) pairs numbered densely. An operator is kept whole (rather than split
// into one unary operator per effect as in Fast Downward) because all its unary parts share the
// same preconditions and cost: counting unsatisfied preconditions once per operator is the same
// analysis with fewer counters. Exploration is generalised Dijkstra on base::BucketQueue; it stops
// as soon as every goal fact is settled.
//
// Contract: after explore(state, mode) returns true, fact_cost(f) is the h^max / h^add cost of
// every settled fact and best_supporter(f) the operator that first achieved that cost (-1 for
// facts of the state); ties go to the operator triggered first, which is deterministic. No memory
// is allocated per call once the first call has sized the queue.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "base/bucket_queue.hpp"
#include "flax/ground_task.hpp"
#include "search/delete_relaxation.hpp"
#include "search/heuristic.hpp"

namespace flax::search {

class RelaxedExploration {
 public:
  enum class Mode { kMax, kAdd };

  // Operator costs as `cost_type` says (a view: the task is not copied).
  // Building the relaxed task polls `deadline` (throws SetupTimeUp).
  RelaxedExploration(const GroundTask& task, CostType cost_type,
                     const Deadline& deadline = Deadline());

  // Returns false when some goal fact is unreachable (a reliable dead end).
  bool explore(std::span<const int32_t> state, Mode mode);

  // max (kMax) or sum (kAdd) over the goal facts; valid after explore() returned true.
  int64_t goal_cost(Mode mode) const;

  int32_t fact_id(int var, int value) const { return relaxed_.fact(var, value); }
  int num_facts() const { return relaxed_.num_facts; }
  int64_t fact_cost(int32_t fact) const { return fact_cost_[fact]; }
  int32_t best_supporter(int32_t fact) const { return supporter_[fact]; }
  std::span<const int32_t> preconditions(int32_t op) const {
    return {relaxed_.pre.data() + relaxed_.pre_begin[op],
            relaxed_.pre.data() + relaxed_.pre_begin[op + 1]};
  }
  std::span<const int32_t> goal_facts() const { return goal_facts_; }
  int64_t cost(int32_t op) const { return relaxed_.cost[op]; }
  int num_operators() const { return relaxed_.num_ops; }

  static constexpr int64_t kUnreached = INT64_MAX / 4;

 private:
  void push(int64_t key, int32_t fact) { queue_.push(key, fact); }

  RelaxedTask relaxed_;
  std::vector<int32_t> no_pre_ops_;
  std::vector<int32_t> goal_facts_;  // deduplicated

  // Per-evaluation scratch.
  std::vector<int64_t> fact_cost_;
  std::vector<int32_t> supporter_;
  // Unsatisfied-precondition count and accumulated cost side by side: one cache line per
  // operator touched. op_reset_ holds the values every evaluation starts from.
  struct OpState {
    int64_t value;
    int32_t unsatisfied;
  };
  std::vector<OpState> op_state_;
  std::vector<OpState> op_reset_add_, op_reset_max_;
  std::vector<uint8_t> is_goal_;

  // Buckets up to 2^16, a heap for the rare larger keys (h^add sums of general costs).
  base::BucketQueue<int64_t{1} << 16> queue_;
};

}  // namespace flax::search
