// Plans: the IPC plan format and the validator, the final judge of every plan Flax returns.
//
// Contract:
// - A Plan names actions and objects by id in one task; translate_plan() moves it to another task
//   (say, from a restricted task to the full one) by names.
// - parse_plan() accepts exactly the IPC format (see below) and never guesses: anything else is a
//   ParseError naming file:line:column (exit 33). Names are case-insensitive.
// - validate() is the final judge: STRIPS semantics with typed parameters, negative and equality
//   preconditions, delete effects applied before add effects (an atom both deleted and added
//   holds afterwards). Costs: LiftedTask::action_cost() when the task minimises total-cost, else 1
//   per step. States are hash sets, so a step costs time in its own size, not the state's.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flax/lifted_task.hpp"

namespace flax {

struct PlanStep {
  ActionId action = 0;
  std::vector<ObjectId> args;
  friend bool operator==(const PlanStep&, const PlanStep&) = default;
};

struct Plan {
  std::vector<PlanStep> steps;
  friend bool operator==(const Plan&, const Plan&) = default;
};

// Parses the IPC format: one "(action arg ...)" per line, ';' comments, blank lines allowed.
// Unknown actions or objects, wrong arity: ParseError "file:line:column: ..." (exit 33).
Plan parse_plan(std::string_view text, const std::string& file, const LiftedTask& task);
Plan load_plan(const std::string& path, const LiftedTask& task);

// "(action a b)" lines and a final "; cost = N (unit cost)" or "; cost = N (general cost)" line.
std::string write_plan(const Plan& plan, const LiftedTask& task);
std::string step_string(const PlanStep& step, const LiftedTask& task);

// Maps a plan of one task onto another by action and object names (e.g. from a restricted task
// to the full task). Returns nullopt if some object does not exist in `to`.
std::optional<Plan> translate_plan(const Plan& plan, const LiftedTask& from, const LiftedTask& to);

struct ValidationResult {
  bool valid = false;
  int64_t cost = 0;                      // cost of the applied prefix (all steps when valid)
  int failed_step = -1;                  // 0-based index of the first inapplicable step, -1 if none
  std::string message;                   // "valid, cost N" or what failed and why
  std::vector<GroundAtom> unsatisfied;   // failing step's unmet preconditions (negated listed too)
  std::vector<GoalLiteral> unmet_goals;  // when every step applied but the goal does not hold
  // `unsatisfied` with each literal's polarity: negated = the atom holds but must not. Equality
  // literals use kEqualityPredicate. Empty when the step failed its argument types instead.
  std::vector<GoalLiteral> unsatisfied_literals;
  // Why the failing step is malformed when no literal is to blame (an argument of the wrong type,
  // an id out of range); empty otherwise.
  std::string step_problem;
};

// "(pred a b)", "(not (pred a b))", "(= a b)": a literal of `task` as PDDL text.
std::string literal_string(const GoalLiteral& literal, const LiftedTask& task);

// Applies every step from the initial state (type checks, preconditions incl. negation and
// equality, delete-then-add effects) and checks the goal.
ValidationResult validate(const LiftedTask& task, const Plan& plan);

// The states a plan visits: states[0] is the initial state, states[i] after step i-1. Each state
// is a sorted vector of atoms. Stops early (shorter result) at the first inapplicable step.
std::vector<std::vector<GroundAtom>> simulate(const LiftedTask& task, const Plan& plan);

}  // namespace flax
