// Stage 2 of grounding: from the relaxed exploration to the operator instances and atoms that
// the later stages work on, in canonical order and with static atoms compiled away.
//
// Contract:
// - rank_objects: per object, its rank when objects are sorted by name (digit runs compared as
//   numbers), so that nothing downstream depends on the order of the input.
// - canonical_instance_order: position -> discovery index of the explored instances, sorted by
//   (schema, argument ranks).
// - resolve_effects: per explored instance (discovery order), the atoms of its negative fluent
//   preconditions and of its deletes, against the final atom set; an atom that is never reached is
//   never true, so it is left out, and a deleted atom the instance also adds stays true.
// - find_static_atoms: atoms of static predicates, plus fluent atoms true initially and deleted
//   by no instance; `always_true` says which of them hold.
// - canonical_instances: the instances in canonical order; pre and adds without static atoms,
//   every row sorted and without repeats; an instance whose negative precondition is always true
//   or is one of its own preconditions is dead (alive = 0). Consumes the exploration's instance
//   rows (they are released; its atoms stay).
// - relevant_atoms: the atoms that become facts (fluent, reachable, not static) by (predicate,
//   argument ranks), and per atom its position in that order (-1 for the others).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "flax/lifted_task.hpp"
#include "ground/reachability.hpp"
#include "ground/rows.hpp"

namespace flax::grounding {

std::vector<int32_t> rank_objects(const LiftedTask& task);

// Every function below that takes a Deadline throws TimeUp once it has expired.
std::vector<int32_t> canonical_instance_order(const Exploration& explored, const LiftedTask& task,
                                              const std::vector<int32_t>& object_rank,
                                              const Deadline& deadline);

struct ResolvedEffects {
  Rows negative;  // per instance (discovery order): atoms of negative fluent preconditions
  Rows deletes;   // per instance (discovery order): atoms deleted and not added
};

ResolvedEffects resolve_effects(const Exploration& explored, const LiftedTask& task,
                                const Deadline& deadline);

struct StaticAtoms {
  std::vector<uint8_t> always_true;  // per atom: static and true
  int64_t count = 0;                 // static atoms, true or not (GroundingStats::static_atoms)
};

StaticAtoms find_static_atoms(const Exploration& explored, const Rows& deletes);

struct Instances {
  std::vector<ActionId> action;  // per instance, canonical order
  std::vector<uint32_t> args_begin{0};
  std::vector<ObjectId> args;
  Rows pre, negative, adds, deletes;  // atom ids, each row sorted and unique
  std::vector<uint8_t> alive;         // 0: never applicable (later stages may clear more)

  size_t size() const { return alive.size(); }
  std::span<const ObjectId> args_of(size_t i) const {
    return {args.data() + args_begin[i], args.data() + args_begin[i + 1]};
  }
};

// Takes `order` and `effects` by value: both are released before it returns.
Instances canonical_instances(Exploration& explored, std::vector<int32_t> order,
                              ResolvedEffects effects, const StaticAtoms& statics,
                              const Deadline& deadline);

struct RelevantAtoms {
  std::vector<int32_t> atoms;     // canonical order
  std::vector<int32_t> position;  // per atom: index into `atoms`, or -1
};

RelevantAtoms relevant_atoms(const Exploration& explored, const StaticAtoms& statics,
                             const std::vector<int32_t>& object_rank, const Deadline& deadline);

}  // namespace flax::grounding
