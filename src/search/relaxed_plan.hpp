// RelaxedPlanner: a relaxed plan of a state, read off the h^add best supporters (FF's
// extraction), each operator taken once. h^FF is its cost; BFWS keeps the facts it adds as the
// subgoals its #r counts.
//
// Contract: compute() returns false when some goal fact is unreachable in the delete relaxation
// (a reliable dead end). Otherwise plan() lists the relaxed plan's operators in extraction order
// (goal facts first, then backwards through best supporters), which is deterministic;
// applicable_ops() those of them applicable in the state (FF's "helpful actions": the preferred
// operators), in the same order; cost() the sum of their costs under the cost type. The spans
// stay valid until the next compute(). Nothing is allocated per call once sized.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "flax/ground_task.hpp"
#include "search/delete_relaxed_exploration.hpp"
#include "search/heuristic.hpp"

namespace flax::search {

class RelaxedPlanner {
 public:
  // Building the relaxed task polls `deadline` (throws SetupTimeUp, search/setup_poller.hpp).
  RelaxedPlanner(const GroundTask& task, CostType cost_type, const Deadline& deadline = Deadline());

  bool compute(StateView state);

  std::span<const int32_t> plan() const { return plan_; }
  std::span<const int32_t> applicable_ops() const { return applicable_; }
  int64_t cost() const { return cost_; }

  // The facts (RelaxedExploration numbering: fact_offset[var] + value) that the plan's
  // operators make true and that do not hold in the state, sorted, without repeats.
  void added_facts(StateView state, std::vector<int32_t>& facts) const;
  int32_t fact_id(int var, int value) const { return exploration_.fact_id(var, value); }
  int num_facts() const { return exploration_.num_facts(); }

 private:
  const GroundTask& task_;
  RelaxedExploration exploration_;
  std::vector<uint32_t> fact_mark_;
  std::vector<uint32_t> op_mark_;
  std::vector<int32_t> stack_;
  std::vector<int32_t> plan_;
  std::vector<int32_t> applicable_;
  int64_t cost_ = 0;
  uint32_t epoch_ = 0;
};

}  // namespace flax::search
