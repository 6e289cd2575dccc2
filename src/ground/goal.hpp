// The grounder's goal checks, one per stage whose result can make the task unsolvable.
//
// Contract: each returns the reason the task is unsolvable (the text of
// GroundingResult::reason), or nothing when the goal may still be reached.
// - relaxed_goal_failure, after reachability: a positive goal atom that is unreachable or static
//   and false, or a negated goal on a static true atom.
// - simplify_goal, after static atoms are known: fills `goal` with the goal atoms that remain
//   (reachable and not always true); fails on a negated goal on an always-true atom.
// - goal_mutex_failure, after mutex groups are proved: two positive goal atoms of one group, or
//   an atom required both true and false.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "flax/lifted_task.hpp"
#include "ground/instances.hpp"
#include "ground/mutexes.hpp"
#include "ground/reachability.hpp"

namespace flax::grounding {

struct GoalAtoms {
  std::vector<int32_t> positive;  // atom ids, in the order of LiftedTask::goal
  std::vector<int32_t> negative;
};

std::optional<std::string> relaxed_goal_failure(const LiftedTask& task,
                                                const Exploration& explored);

std::optional<std::string> simplify_goal(const LiftedTask& task, const Exploration& explored,
                                         const StaticAtoms& statics, GoalAtoms& goal);

std::optional<std::string> goal_mutex_failure(const LiftedTask& task, const Exploration& explored,
                                              const GoalAtoms& goal, const MutexGroups& mutexes);

}  // namespace flax::grounding
