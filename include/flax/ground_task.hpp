// GroundTask: a lifted task grounded by relaxed reachability into a finite-domain (SAS+) task.
//
// Contract:
// - Every variable's values are ground atoms of the lifted task, plus at most one "none of
//   those" value (atom index -1). A fact the grounder proves static is compiled away.
// - Operators have at most one precondition and one effect per variable, both sorted by
//   variable, and no conditional effects: the grounder only merges atoms into a variable when
//   every operator that deletes one of them either requires it or adds another of them.
// - Negative preconditions and goals are expressible: an atom that occurs negated lives in a
//   variable where "not atom" is a single value (a binary variable).
// - Operator ids are dense and in a canonical order (by action schema, then argument tuple), so
//   the same task grounds to the same operator list whatever the order of its input. Arguments,
//   and atoms, are ordered by object name (digit runs compared as numbers), not by object id.
// - Every operator changes at least one variable; one whose preconditions contradict a mutex
//   group is dropped. Atoms that are true initially and deleted by no reachable operator are
//   compiled away like static ones.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "flax/deadline.hpp"
#include "flax/lifted_task.hpp"

namespace flax {

struct FactPair {
  int32_t var = 0;
  int32_t value = 0;
  friend bool operator==(const FactPair&, const FactPair&) = default;
  friend auto operator<=>(const FactPair&, const FactPair&) = default;
};

struct GroundVariable {
  std::vector<int32_t> value_atoms;  // per value: index into GroundTask::atoms, or -1 ("none")
  int domain_size() const { return static_cast<int>(value_atoms.size()); }
};

struct GroundOperator {
  ActionId action = 0;                  // the lifted schema
  std::vector<ObjectId> args;           // its arguments, one per parameter
  std::vector<FactPair> preconditions;  // sorted by var, one per var
  std::vector<FactPair> effects;        // sorted by var, one per var
  int64_t cost = 1;
};

struct GroundTask {
  std::vector<GroundAtom> atoms;  // the reachable, non-static atoms
  std::vector<GroundVariable> variables;
  std::vector<GroundOperator> operators;
  std::vector<int32_t> initial_state;  // one value per variable
  std::vector<FactPair> goal;          // sorted by var
  bool unit_cost = true;               // every operator costs 1
  // Per atom (same index as `atoms`): the fact that represents it.
  std::vector<FactPair> atom_facts;
  // Proven mutex groups (at most one fact of each is true in every reachable state), each sorted;
  // every group has at least two facts. Includes groups that did not become variables.
  std::vector<std::vector<FactPair>> mutex_groups;

  int num_variables() const { return static_cast<int>(variables.size()); }
  int num_operators() const { return static_cast<int>(operators.size()); }
};

struct GroundingStats {
  int64_t reachable_atoms = 0;  // atoms of the GroundTask (reachable, not static)
  int64_t static_atoms = 0;     // initial atoms of static predicates, plus fluent atoms proven
                                // always true (true initially, deleted by no reachable operator)
  int64_t operators = 0;
  int64_t variables = 0;
  int64_t mutex_groups = 0;  // variables with more than two values
  int64_t state_bytes = 0;   // bytes per packed state: ceil(log2(domain)) bits per variable,
                             // packed into 64-bit words that no variable straddles
  double seconds = 0.0;
  // Partial grounding (ground_partial()); ground() leaves these as they are.
  bool partial = false;          // the task holds only the operators below `cost_bound`
  int64_t goal_cost = -1;        // h^add of the goal in the exploration (unit costs); -1: n/a
  int64_t cost_bound = -1;       // -1: no bound was applied
  int64_t instances_seen = 0;    // action instances the exploration found, cut ones included
  bool capped = false;           // the cut was PartialGroundingOptions::max_instances, not the bound
  bool focused = false;          // the exploration was in the focused order (preferred objects)
  int rounds = 0;                // solve(): groundings tried before this one, plus one
};

enum class GroundingStatus { kOk, kUnsolvable, kTimeLimit };

struct GroundingResult {
  GroundingStatus status = GroundingStatus::kOk;
  GroundTask task;
  GroundingStats stats;
  std::string reason;  // for kUnsolvable: e.g. the unreachable goal atom
};

// Grounds `task`. Unreachable goals give kUnsolvable at once.
GroundingResult ground(const LiftedTask& task, const Deadline& deadline = Deadline());

// Partial grounding (docs/grounding.md): only the action instances whose preconditions have an
// additive relaxed cost (h^add, unit costs) of at most ceil(bound_factor * h^add(goal)).
// - The result is the GroundTask of a sub-task of `task`: same initial state and goal, a subset
//   of the operators. Its plans are plans of `task`; its unsolvability is not `task`'s unless
//   `stats.partial` is false (nothing was cut, and the result equals ground(task)'s).
// - `full_below` > 0: a task whose complete exploration finds at most that many action instances
//   is grounded whole, exactly as ground() grounds it.
// - `max_instances` > 0 (a memory cap): the cost-ordered exploration keeps at most about that many
//   action instances, the cheapest ones, even below the bound (`stats.capped`; the goal may then
//   be out of reach of the sub-task, which grounding reports as unsolvable, for the sub-task).
// - `preferred_objects` (one flag per object of `task`) with `off_focus_penalty` > 0: the
//   focused order (docs/grounding.md, "The focused order"): atoms are ranked by (level, h^add),
//   level first, where an instance's level is its dearest precondition's plus the penalty for
//   each argument that is not a preferred object; so a cut or capped round keeps what the
//   preferred objects can do first, then the fewest objects beyond them, each level by h^add.
//   The bound at factor f: the goal's level plus floor(log2 f), and h^add up to f times the
//   goal's within it. Still a sub-task; only the cut exploration is focused (a task grounded
//   whole through `full_below` is not, nor one the bound cut nothing of: `stats.focused`).
struct PartialGroundingOptions {
  double bound_factor = 1.0;
  int64_t full_below = 0;
  int64_t max_instances = 0;
  std::vector<uint8_t> preferred_objects = {};
  int64_t off_focus_penalty = 0;
};
GroundingResult ground_partial(const LiftedTask& task, const PartialGroundingOptions& options,
                               const Deadline& deadline = Deadline());

// Whether every positive goal atom of `task` is reachable in its delete relaxation (the
// exploration's relaxation: negative fluent preconditions assumed satisfiable), decided by a
// complete exploration that keeps no action instance: its memory is the reachable atoms' only,
// so it completes where the instances would not fit (a round capped by `max_instances` whose
// instances reach no goal). Stops as soon as the goal atoms are all reached. false proves `task`
// unsolvable; std::nullopt: the deadline expired first.
std::optional<bool> goal_reachable_in_relaxation(const LiftedTask& task,
                                                 const Deadline& deadline = Deadline());

// "(action a b)" of a ground operator.
std::string operator_name(const GroundOperator& op, const LiftedTask& task);

}  // namespace flax
