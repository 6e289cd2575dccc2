// The heuristic interface every engine evaluates states through (Fast Downward's Evaluator,
// reduced to what Flax's engines use).
//
// A state is seen as one value per variable of the GroundTask. StateId is the state's index in
// the engine's state registry: stable for the lifetime of one search, dense from 0.
// Heuristics are deterministic: the same state (and, for path-dependent ones, the same history of
// notifications) gives the same value and the same preferred operators in the same order.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "flax/deadline.hpp"
#include "flax/ground_task.hpp"

namespace flax::search {

using StateView = std::span<const int32_t>;
using StateId = int32_t;

inline constexpr int64_t kDeadEnd = std::numeric_limits<int64_t>::max();

// The operator costs a heuristic reads (Fast Downward's cost_type): the task's own (kNormal), or
// 1 for every operator (kOne, LAMA's "one"). A view on the task, not a copy of it: the engines
// always charge the task's own costs for g and the plan cost.
enum class CostType { kNormal, kOne };

inline int64_t operator_cost(const GroundOperator& op, CostType cost_type) {
  return cost_type == CostType::kOne ? 1 : op.cost;
}

class Heuristic {
 public:
  virtual ~Heuristic() = default;
  virtual std::string name() const = 0;

  // h(state), or kDeadEnd when the heuristic proves no goal is reachable. When `preferred` is not
  // null, appends the state's preferred operators (ids into GroundTask::operators), deduplicated.
  virtual int64_t evaluate(StateView state, StateId id, std::vector<int32_t>* preferred) = 0;

  // Whether kDeadEnd is a proof (safe to prune and to report "unsolvable" from).
  virtual bool dead_ends_are_reliable() const { return true; }

  // Path-dependent heuristics (landmark count) keep per-state data. The engine calls
  // notify_initial_state once before the first evaluate, and notify_transition for every
  // generated successor (including already registered ones) before evaluating it.
  virtual bool path_dependent() const { return false; }
  virtual void notify_initial_state(StateView /*state*/, StateId /*id*/) {}
  virtual void notify_transition(StateView /*parent*/, StateId /*parent_id*/, int32_t /*op*/,
                                 StateView /*child*/, StateId /*child_id*/) {}
};

// Factories. The task must outlive the heuristic.
std::unique_ptr<Heuristic> make_blind(const GroundTask& task,
                                      CostType cost_type = CostType::kNormal);
std::unique_ptr<Heuristic> make_hmax(const GroundTask& task,
                                     CostType cost_type = CostType::kNormal);
std::unique_ptr<Heuristic> make_hadd(const GroundTask& task,
                                     CostType cost_type = CostType::kNormal);
std::unique_ptr<Heuristic> make_hff(const GroundTask& task,
                                    CostType cost_type = CostType::kNormal);
// Admissible LM-cut (Helmert & Domshlak 2009).
std::unique_ptr<Heuristic> make_lmcut(const GroundTask& task,
                                      CostType cost_type = CostType::kNormal);
// A projection first, then LM-cut on the costs the projection leaves: h = h^P(s) + LM-cut(s)
// under c - c_P, where c_P are the projection's saturated costs (the least costs that keep its
// goal distances). c_P + (c - c_P) = c, a cost partitioning, so the sum is admissible; LM-cut
// then finds fewer cuts, as the operators the projection pays for are free. The pattern is
// select_pattern() (projection.hpp) within `max_states` abstract states: on MazeNamo the robot's
// position and direction, whose turns and moves the delete relaxation counts poorly.
inline constexpr int64_t kDefaultLmCutPdbStates = 1000;
std::unique_ptr<Heuristic> make_lmcut_pdb(const GroundTask& task,
                                          CostType cost_type = CostType::kNormal,
                                          int64_t max_states = kDefaultLmCutPdbStates);
// A* on one projection alone (a table lookup per state), on a pattern grown from
// select_pattern(task, base_states) by counterexamples (refine_pattern() in projection.hpp)
// within `max_states` abstract states: on MazeNamo the robot's position and direction, whether
// its hand is empty, and whether the cells its abstract route walks through are empty.
// Admissible and consistent for every pattern; kDeadEnd only where the projection proves it.
inline constexpr int64_t kDefaultRefinedPdbStates = 50000;
inline constexpr int kDefaultPdbRefinements = 20;
// With a deadline, the refinement polls it and throws SetupTimeUp (setup_poller.hpp) once it
// has passed.
std::unique_ptr<Heuristic> make_refined_pdb(
    const GroundTask& task, CostType cost_type = CostType::kNormal,
    int64_t base_states = kDefaultLmCutPdbStates, int64_t max_states = kDefaultRefinedPdbStates,
    int max_refinements = kDefaultPdbRefinements, const Deadline* deadline = nullptr);
// LAMA's landmark count: RHW-style landmarks and orderings from the relaxed planning graph,
// reached-landmark tracking along paths, preferred operators that achieve needed landmarks
// (falling back to relaxed-plan operators). It counts landmarks, so reads no operator cost.
std::unique_ptr<Heuristic> make_landmark_count(const GroundTask& task);

}  // namespace flax::search
