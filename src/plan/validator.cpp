// The validator: replays a plan from the initial state under STRIPS semantics.
//
// One engine serves validate() (hash-set state, for speed) and simulate() (sorted-vector state,
// for callers that want every intermediate state), so both judge steps identically.
#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <span>
#include <string>
#include <vector>

#include "flax/errors.hpp"
#include "flax/plan.hpp"
#include "plan/atom_set.hpp"

namespace flax {

namespace {

using plan_internal::AtomSet;

// The state simulate() reports: the sorted atom vector the public API promises.
class SortedState {
 public:
  explicit SortedState(const std::vector<GroundAtom>& init) : atoms_(init) {}

  bool contains(PredicateId predicate, std::span<const ObjectId> args) const {
    probe_.predicate = predicate;
    probe_.args.assign(args.begin(), args.end());
    return std::binary_search(atoms_.begin(), atoms_.end(), probe_);
  }
  void insert(PredicateId predicate, std::span<const ObjectId> args) {
    GroundAtom atom{predicate, {args.begin(), args.end()}};
    auto where = std::lower_bound(atoms_.begin(), atoms_.end(), atom);
    if (where == atoms_.end() || *where != atom) atoms_.insert(where, std::move(atom));
  }
  void erase(PredicateId predicate, std::span<const ObjectId> args) {
    GroundAtom atom{predicate, {args.begin(), args.end()}};
    auto where = std::lower_bound(atoms_.begin(), atoms_.end(), atom);
    if (where != atoms_.end() && *where == atom) atoms_.erase(where);
  }
  const std::vector<GroundAtom>& atoms() const { return atoms_; }

 private:
  std::vector<GroundAtom> atoms_;
  mutable GroundAtom probe_;
};

std::string type_name(const LiftedTask& task, TypeId type) {
  const auto& types = task.domain->types;
  if (type >= 0 && type < static_cast<TypeId>(types.size())) return types[type].name;
  return fmt::format("<type {}>", type);
}

std::string type_spec_string(const LiftedTask& task, const TypeSpec& spec) {
  if (spec.size() == 1) return type_name(task, spec[0]);
  std::string text = "(either";
  for (TypeId type : spec) fmt::format_to(std::back_inserter(text), " {}", type_name(task, type));
  text += ")";
  return text;
}

// What went wrong with one step; empty `problem` and `unsatisfied` mean it applied.
struct StepCheck {
  std::string problem;  // a structural or type error, decided before any precondition
  std::vector<GoalLiteral> unsatisfied;
  bool applicable() const { return problem.empty() && unsatisfied.empty(); }
};

// Instantiates a schema's terms with a step's arguments.
void bind_terms(const std::vector<Term>& terms, const std::vector<ObjectId>& step_args,
                std::vector<ObjectId>& out) {
  out.clear();
  for (const Term& term : terms) {
    out.push_back(term.is_parameter() ? step_args[term.parameter_index()] : term.object_id());
  }
}

// Structural checks that keep a hand-built Plan from indexing out of bounds, then types.
std::string check_shape_and_types(const LiftedTask& task, const PlanStep& step) {
  const Domain& domain = *task.domain;
  if (step.action < 0 || step.action >= static_cast<ActionId>(domain.actions.size())) {
    return fmt::format("action id {} does not exist in domain '{}'", step.action, domain.name);
  }
  const ActionSchema& schema = domain.actions[step.action];
  if (step.args.size() != schema.parameters.size()) {
    return fmt::format("action '{}' takes {} arguments, got {}", schema.name,
                       schema.parameters.size(), step.args.size());
  }
  for (size_t i = 0; i < step.args.size(); ++i) {
    const ObjectId arg = step.args[i];
    if (arg < 0 || arg >= task.num_objects()) {
      return fmt::format("argument {} is object id {}, which does not exist in the task", i + 1,
                         arg);
    }
    const TypeSpec& wanted = schema.parameters[i].type;
    if (!wanted.empty() && !domain.matches(task.object_types[arg], wanted)) {
      return fmt::format("argument {} ({}) is '{}' of type {}, expected {}", i + 1,
                         schema.parameters[i].name, task.object_names[arg],
                         type_name(task, task.object_types[arg]), type_spec_string(task, wanted));
    }
  }
  return "";
}

template <typename State>
bool holds(const State& state, PredicateId predicate, std::span<const ObjectId> args) {
  if (predicate == kEqualityPredicate) return args.size() == 2 && args[0] == args[1];
  return state.contains(predicate, args);
}

template <typename State>
StepCheck check_step(const LiftedTask& task, const PlanStep& step, const State& state,
                     std::vector<ObjectId>& scratch) {
  StepCheck check;
  check.problem = check_shape_and_types(task, step);
  if (!check.problem.empty()) return check;
  const ActionSchema& schema = task.domain->actions[step.action];
  for (const Literal& literal : schema.precondition) {
    bind_terms(literal.args, step.args, scratch);
    if (holds(state, literal.predicate, scratch) == literal.negated) {
      check.unsatisfied.push_back(
          GoalLiteral{GroundAtom{literal.predicate, scratch}, literal.negated});
    }
  }
  return check;
}

template <typename State>
void apply_step(const LiftedTask& task, const PlanStep& step, State& state,
                std::vector<ObjectId>& scratch) {
  const ActionSchema& schema = task.domain->actions[step.action];
  // Deletes first, so that an atom both deleted and added holds afterwards.
  for (const Literal& effect : schema.delete_effects) {
    bind_terms(effect.args, step.args, scratch);
    state.erase(effect.predicate, scratch);
  }
  for (const Literal& effect : schema.add_effects) {
    bind_terms(effect.args, step.args, scratch);
    state.insert(effect.predicate, scratch);
  }
}

int64_t step_cost(const LiftedTask& task, const PlanStep& step) {
  return task.uses_action_costs() ? task.action_cost(step.action, step.args) : 1;
}

std::string join_literals(const std::vector<GoalLiteral>& literals, const LiftedTask& task) {
  std::string text;
  for (const GoalLiteral& literal : literals) {
    if (!text.empty()) text += ", ";
    text += literal_string(literal, task);
  }
  return text;
}

// step_string() for a step that may be malformed (a hand-built Plan), never throwing.
std::string describe_step(const PlanStep& step, const LiftedTask& task) {
  if (check_shape_and_types(task, step).empty()) return step_string(step, task);
  std::string text = "(";
  const auto& actions = task.domain->actions;
  text += step.action >= 0 && step.action < static_cast<ActionId>(actions.size())
              ? actions[step.action].name
              : fmt::format("<action {}>", step.action);
  for (ObjectId arg : step.args) {
    text += " ";
    text += arg >= 0 && arg < task.num_objects() ? task.object_names[arg]
                                                 : fmt::format("<object {}>", arg);
  }
  return text + ")";
}

}  // namespace

std::string literal_string(const GoalLiteral& literal, const LiftedTask& task) {
  std::string text = "(";
  const auto& predicates = task.domain->predicates;
  if (literal.atom.predicate == kEqualityPredicate) {
    text += "=";
  } else if (literal.atom.predicate >= 0 &&
             literal.atom.predicate < static_cast<PredicateId>(predicates.size())) {
    text += predicates[literal.atom.predicate].name;
  } else {
    text += fmt::format("<predicate {}>", literal.atom.predicate);
  }
  for (ObjectId arg : literal.atom.args) {
    text += " ";
    text += arg >= 0 && arg < task.num_objects() ? task.object_names[arg]
                                                 : fmt::format("<object {}>", arg);
  }
  text += ")";
  return literal.negated ? fmt::format("(not {})", text) : text;
}

ValidationResult validate(const LiftedTask& task, const Plan& plan) {
  ValidationResult result;
  AtomSet state(*task.domain, task.num_objects());
  state.reserve(task.init.size() + plan.steps.size());
  for (const GroundAtom& atom : task.init) state.insert(atom.predicate, atom.args);

  std::vector<ObjectId> scratch;
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& step = plan.steps[i];
    StepCheck check = check_step(task, step, state, scratch);
    if (!check.applicable()) {
      result.failed_step = static_cast<int>(i);
      result.message = fmt::format("step {} {}: ", i + 1, describe_step(step, task));
      if (!check.problem.empty()) {
        result.message += check.problem;
      } else {
        result.message += (check.unsatisfied.size() == 1 ? "unsatisfied precondition "
                                                         : "unsatisfied preconditions ") +
                          join_literals(check.unsatisfied, task);
      }
      for (const GoalLiteral& literal : check.unsatisfied) {
        result.unsatisfied.push_back(literal.atom);
      }
      result.unsatisfied_literals = std::move(check.unsatisfied);
      result.step_problem = std::move(check.problem);
      return result;
    }
    apply_step(task, step, state, scratch);
    result.cost += step_cost(task, step);
  }

  for (const GoalLiteral& goal : task.goal) {
    if (holds(state, goal.atom.predicate, goal.atom.args) == goal.negated) {
      result.unmet_goals.push_back(goal);
    }
  }
  if (!result.unmet_goals.empty()) {
    result.message = fmt::format("goal not reached after {} steps: unmet {}", plan.steps.size(),
                                 join_literals(result.unmet_goals, task));
    return result;
  }
  result.valid = true;
  result.message = fmt::format("valid, cost {}", result.cost);
  return result;
}

std::vector<std::vector<GroundAtom>> simulate(const LiftedTask& task, const Plan& plan) {
  std::vector<std::vector<GroundAtom>> states;
  SortedState state(task.init);
  states.push_back(state.atoms());
  std::vector<ObjectId> scratch;
  for (const PlanStep& step : plan.steps) {
    if (!check_step(task, step, state, scratch).applicable()) break;
    apply_step(task, step, state, scratch);
    states.push_back(state.atoms());
  }
  return states;
}

}  // namespace flax
