// Stage 4 of grounding: the choice of finite-domain variables, a greedy cover of the relevant
// atoms by mutex groups, as in Fast Downward's translator.
//
// Contract:
// - The group with the most atoms not yet covered becomes a variable (ties: earlier group first).
//   Before a group is taken it loses its covered atoms, atoms that occur negated in a live
//   precondition or the goal (they need binary variables), and atoms whose deletion could not be
//   expressed without a conditional effect (some live instance deletes the atom without requiring
//   it and neither requires nor adds another member), repeatedly until stable.
// - Every relevant atom not covered gets a variable of its own (a binary variable).
// - Result: per variable its atoms (at least one), variables sorted by the canonical position of
//   their first atom; every relevant atom is in exactly one variable.
#pragma once

#include <cstdint>
#include <vector>

#include "ground/goal.hpp"
#include "ground/instances.hpp"
#include "ground/mutexes.hpp"
#include "ground/rows.hpp"

namespace flax::grounding {

// `deleters`: per atom, the live instances that delete it (invert(instances.deletes, ...)).
std::vector<std::vector<int32_t>> choose_variables(size_t num_atoms, const Instances& instances,
                                                   const Rows& deleters, const GoalAtoms& goal,
                                                   const RelevantAtoms& relevant,
                                                   const MutexGroups& mutexes,
                                                   const Deadline& deadline);

}  // namespace flax::grounding
