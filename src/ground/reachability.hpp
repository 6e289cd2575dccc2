// Relaxed reachability: the atoms and action instances reachable when deletes are ignored.
//
// Contract:
// - A predicate is static when no action schema adds or deletes it; its atoms are exactly the
//   initial ones. Every initial atom and every atom added by a reachable action is interned.
// - Action instances are found by joining each schema's positive preconditions over the static
//   facts and the reached fluent facts (semi-naive: an instance is produced once, when the last of
//   its fluent preconditions is reached), never by enumerating parameter tuples; only parameters
//   that occur in no positive precondition range over their type's objects.
// - In the relaxation a negative precondition on a fluent predicate is assumed satisfiable; one
//   on a static predicate, and every (in)equality, is checked.
// - Instances are listed in discovery order (the caller sorts them); for each, `pre` holds the atom
//   matched by each positive fluent precondition in schema order (duplicates possible) and `add`
//   the atoms of its add effects.
// - Throws TimeUp when the deadline expires.
#pragma once

#include <cstdint>
#include <vector>

#include "flax/deadline.hpp"
#include "flax/lifted_task.hpp"
#include "ground/atom_table.hpp"

namespace flax::grounding {

struct TimeUp {};

struct Exploration {
  AtomTable atoms;
  std::vector<uint8_t> fluent_predicate;  // per predicate
  std::vector<uint8_t> initially_true;    // per atom

  std::vector<ActionId> action;  // per instance
  std::vector<uint32_t> args_begin{0};
  std::vector<ObjectId> args;
  std::vector<uint32_t> pre_begin{0};
  std::vector<int32_t> pre;
  std::vector<uint32_t> add_begin{0};
  std::vector<int32_t> add;

  int32_t num_instances() const { return static_cast<int32_t>(action.size()); }
};

// Per object: whether it may be bound to a parameter of type `spec` (subtypes and either).
bool object_matches(const LiftedTask& task, ObjectId object, const TypeSpec& spec);

Exploration explore(const LiftedTask& task, const Deadline& deadline);

}  // namespace flax::grounding
