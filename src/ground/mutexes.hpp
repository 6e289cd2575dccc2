// Stage 3 of grounding: mutex groups, the lifted invariants (invariants.hpp) instantiated on the
// relevant atoms and each instance proved on the reachable ground operators.
//
// Contract:
// - prove_mutexes keeps an instance of a lifted invariant (two or more relevant atoms) only when
//   an induction over the live instances proves it: at most one of its atoms is true initially,
//   and every instance that makes one of its atoms true (not already a precondition) deletes
//   another one that it requires, and never makes two true. So a wrong mutex cannot come out,
//   whatever the lifted synthesis let through.
// - Groups are sorted (atoms by canonical position, groups lexicographically) and unique;
//   of_atom lists, per atom, the groups that contain it in increasing order.
// - prune_contradictions marks dead every live instance that requires two atoms of one group.
// - Throws TimeUp when the deadline expires.
#pragma once

#include <cstdint>
#include <vector>

#include "flax/deadline.hpp"
#include "flax/lifted_task.hpp"
#include "ground/instances.hpp"
#include "ground/reachability.hpp"
#include "ground/rows.hpp"

namespace flax::grounding {

struct MutexGroups {
  std::vector<std::vector<int32_t>> groups;  // atom ids
  std::vector<std::vector<int32_t>> of_atom;  // per atom: indices into `groups`
};

// `adders`: per atom, the live instances that add it (invert(instances.adds, ...)).
MutexGroups prove_mutexes(const LiftedTask& task, const Exploration& explored,
                          const RelevantAtoms& relevant, const Instances& instances,
                          const Rows& adders, const Deadline& deadline);

void prune_contradictions(const MutexGroups& mutexes, Instances& instances);

}  // namespace flax::grounding
