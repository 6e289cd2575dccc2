// RelaxedExploration: the delete relaxation of a GroundTask in flat arrays, and the cost-based
// reachability analysis behind h^max, h^add and h^FF.
//
// Facts are (var, value) pairs numbered densely. An operator is kept whole (rather than split
// into one unary operator per effect as in Fast Downward) because all its unary parts share the
// same preconditions and cost: counting unsatisfied preconditions once per operator is the same
// analysis with fewer counters. Exploration is generalised Dijkstra on a bucket queue; it stops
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

#include "flax/ground_task.hpp"

namespace flax::search {

class RelaxedExploration {
 public:
  enum class Mode { kMax, kAdd };

  explicit RelaxedExploration(const GroundTask& task);

  // Returns false when some goal fact is unreachable (a reliable dead end).
  bool explore(std::span<const int32_t> state, Mode mode);

  // max (kMax) or sum (kAdd) over the goal facts; valid after explore() returned true.
  int64_t goal_cost(Mode mode) const;

  int32_t fact_id(int var, int value) const { return fact_offset_[var] + value; }
  int num_facts() const { return static_cast<int>(fact_cost_.size()); }
  int64_t fact_cost(int32_t fact) const { return fact_cost_[fact]; }
  int32_t best_supporter(int32_t fact) const { return supporter_[fact]; }
  std::span<const int32_t> preconditions(int32_t op) const {
    return {pre_facts_.data() + pre_begin_[op], pre_facts_.data() + pre_begin_[op + 1]};
  }
  std::span<const int32_t> goal_facts() const { return goal_facts_; }
  int64_t cost(int32_t op) const { return op_cost_[op]; }
  int num_operators() const { return static_cast<int>(op_cost_.size()); }

  static constexpr int64_t kUnreached = INT64_MAX / 4;

 private:
  void push(int64_t key, int32_t fact);
  int32_t pop(int64_t& key);

  std::vector<int32_t> fact_offset_;
  std::vector<int32_t> pre_begin_, pre_facts_;      // CSR: op -> precondition facts
  std::vector<int32_t> eff_begin_, eff_facts_;      // CSR: op -> effect facts
  std::vector<int32_t> consumer_begin_, consumers_;  // CSR: fact -> ops it is a precondition of
  std::vector<int32_t> num_pre_;
  std::vector<int32_t> no_pre_ops_;
  std::vector<int64_t> op_cost_;
  std::vector<int32_t> goal_facts_;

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

  // Bucket queue for small keys, a binary heap for the rare huge ones (h^add sums).
  static constexpr int64_t kMaxBuckets = 1 << 16;
  std::vector<std::vector<int32_t>> buckets_;
  int64_t current_bucket_ = 0;
  int64_t highest_bucket_ = -1;
  size_t queued_ = 0;
  std::vector<std::pair<int64_t, int32_t>> far_heap_;
};

}  // namespace flax::search
