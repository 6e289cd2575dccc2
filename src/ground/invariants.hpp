// Lifted invariant synthesis: sets of fluent atoms of which at most one is true in any state.
//
// Contract:
// - An Invariant has `num_parameters` parameters; each part names a fluent predicate and, for
//   every parameter, the argument position it fixes. The remaining positions are "counted": an
//   instance (one object per parameter) is the set of all atoms of its parts that agree with it.
// - Candidates start from single predicates with at most one counted position and are refined,
//   as in Fast Downward's translator (Helmert 2009), by adding the part that would balance an
//   unbalanced add effect. A returned invariant passed a syntactic check on every schema: each add
//   effect of it that is not already a precondition is matched by a deleted precondition of the
//   same instance, and no schema adds two atoms of one instance.
// - The lifted check is only a filter: the grounder re-proves every instance on the reachable
//   ground operators, so a syntactically lucky candidate never yields a wrong mutex.
// - Deterministic: the result depends on the domain alone.
#pragma once

#include <cstdint>
#include <vector>

#include "flax/deadline.hpp"
#include "flax/lifted_task.hpp"

namespace flax::grounding {

struct InvariantPart {
  PredicateId predicate = 0;
  std::vector<int> fixed;  // per invariant parameter: the argument position it binds
  friend bool operator==(const InvariantPart&, const InvariantPart&) = default;
  friend auto operator<=>(const InvariantPart&, const InvariantPart&) = default;
};

struct Invariant {
  int num_parameters = 0;
  std::vector<InvariantPart> parts;  // sorted by predicate, one per predicate
  friend bool operator==(const Invariant&, const Invariant&) = default;
  friend auto operator<=>(const Invariant&, const Invariant&) = default;
};

std::vector<Invariant> synthesize_invariants(const Domain& domain,
                                             const std::vector<uint8_t>& fluent_predicate,
                                             const Deadline& deadline);

}  // namespace flax::grounding
