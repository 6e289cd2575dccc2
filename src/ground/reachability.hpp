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
#include <optional>
#include <vector>

#include "flax/deadline.hpp"
#include "flax/lifted_task.hpp"
#include "ground/atom_table.hpp"

namespace flax::grounding {

struct TimeUp {};

// Polls a deadline on every 2^shift-th call (a steady-clock read costs ~20 ns, a call of a
// grounding loop a few): throws TimeUp once it has expired. Every stage's long loops call one, so
// grounding stops within milliseconds of its deadline (docs/grounding.md, "Limits").
class Poller {
 public:
  explicit Poller(const Deadline& deadline, int shift = 12)
      : deadline_(deadline), mask_((uint64_t{1} << shift) - 1) {}
  void operator()() {
    if ((++count_ & mask_) == 0 && deadline_.expired()) throw TimeUp{};
  }

 private:
  const Deadline& deadline_;
  uint64_t mask_;
  uint64_t count_ = 0;
};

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

// Cost-bounded exploration, the first stage of partial grounding (docs/grounding.md, "Partial
// grounding"). Fluent atoms are processed in order of their additive relaxed cost (h^add with unit
// action costs: an instance costs 1 plus the costs of its fluent preconditions; initial atoms cost
// 0), ties by atom id, so the exploration is deterministic. Once every positive goal atom has been
// reached, with h^add cost D, atoms costing more than ceil(bound_factor * max(D, 1)) trigger
// nothing.
// - The instances returned are exactly those whose fluent preconditions all cost at most the
//   bound; their atoms are the initial ones and their add effects. That is the relaxed
//   reachability of a sub-task with the same initial state and goal and a subset of the operators,
//   so the later stages ground it correctly and any plan of it is a plan of the full task.
// - `full_below` > 0: when the complete exploration has at most this many instances it is
//   returned whole (the bound is ignored): small tasks ground exactly as explore() grounds them.
//   Exploration past the bound stops as soon as the count is exceeded.
// - Without a reachable goal the exploration runs to completion (and the goal check then proves
//   the full task unsolvable).
// explore(), or nothing once it has found more than `max_instances` action instances (auto
// grounding's size test: below the cap the result is explore()'s, at explore()'s cost).
std::optional<Exploration> explore_capped(const LiftedTask& task, const Deadline& deadline,
                                          int64_t max_instances);

// `max_instances` > 0: the exploration stops once it has found more than that many instances
// (checked between atoms, so it may pass the cap by one atom's joins) and keeps what it found:
// the cheapest instances, closed under their atoms, a sub-task whose goal may be out of reach
// (`ExploreOutcome::capped`). It bounds the memory of the exploration and of everything after it.
//
// `preferred` (one flag per object of the task, or empty) with `off_focus_penalty` > 0: the
// focused order (issue 19). An atom's cost is the key (level, h^add), packed as
// level << 32 | h^add and compared level first; an instance's level is its dearest
// precondition's plus `off_focus_penalty` per argument whose object is not preferred, its h^add
// 1 plus its preconditions' as above. So what the exploration reaches first, and what a capped
// one keeps, is what the preferred objects (e.g. a rough plan's) can do, then the fewest objects
// beyond them. An instance's key still exceeds each precondition's, so everything above (the
// prefix, the sub-task, final costs when popped) holds for the keys; the bound at factor f is
// the goal's level plus floor(log2 f), and within it h^add up to f times the goal's.
struct ExploreLimits {
  double bound_factor = 1.0;
  int64_t full_below = 0;
  int64_t max_instances = 0;
  const std::vector<uint8_t>* preferred = nullptr;
  int64_t off_focus_penalty = 0;
};

struct ExploreOutcome {
  bool complete = true;     // nothing was cut: the result equals explore()'s
  int64_t goal_cost = -1;   // h^add of the goal when first reached; -1: never reached
  int64_t cost_bound = -1;  // the bound applied; -1: none
  int64_t instances_seen = 0;  // instances found before stopping, cut ones included
  bool capped = false;         // stopped by ExploreLimits::max_instances
};

Exploration explore_bounded(const LiftedTask& task, const Deadline& deadline,
                            const ExploreLimits& limits, ExploreOutcome& outcome);

// Whether every positive goal atom is reachable in the delete relaxation (explore()'s
// relaxation), by explore()'s complete exploration without keeping any action instance: its
// memory is the reached atoms' only, so it completes on tasks whose instances would not fit in
// memory. Stops as soon as the goal atoms have all been reached. false proves the task
// unsolvable. Throws TimeUp when the deadline expires first.
bool goal_relaxed_reachable(const LiftedTask& task, const Deadline& deadline);

}  // namespace flax::grounding
