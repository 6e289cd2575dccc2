// Stage 5 of grounding: the SAS+ encoding of the chosen variables into a GroundTask, and the
// grounding statistics.
//
// Contract:
// - Variable v's values are its atoms in order, then "none of those" (-1) when the variable is
//   binary, or when the initial state, a precondition, an effect or the goal uses it.
// - Per live instance at most one precondition and one effect per variable; effects that do not
//   change the value are dropped, and an operator left without effects (or whose preconditions or
//   adds contradict each other) is dropped. Operator ids follow the canonical instance order.
//   Costs: LiftedTask::action_cost when the task uses action costs, else 1.
// - A delete that only a conditional effect could express is an internal error (FlaxError
//   kInternal): choose_variables never lets one through.
// - Returns the reason the task is unsolvable when the goal needs two values of one variable
//   (then `task` and `stats` are unspecified); otherwise fills both. stats.state_bytes is
//   base::pack_variables() of the domain sizes, the packing the search uses.
// - Throws TimeUp when the deadline expires.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "flax/deadline.hpp"
#include "flax/ground_task.hpp"
#include "ground/goal.hpp"
#include "ground/instances.hpp"
#include "ground/mutexes.hpp"
#include "ground/reachability.hpp"

namespace flax::grounding {

struct EncodingInput {
  const LiftedTask& task;
  const Exploration& explored;  // atoms and the initial state
  const Instances& instances;
  const RelevantAtoms& relevant;
  const GoalAtoms& goal;
  const MutexGroups& mutexes;
  const std::vector<std::vector<int32_t>>& variable_atoms;  // choose_variables()
  int64_t static_atoms = 0;
};

std::optional<std::string> encode(const EncodingInput& in, const Deadline& deadline,
                                  GroundTask& task, GroundingStats& stats);

}  // namespace flax::grounding
