#include "ground/goal.hpp"

#include <algorithm>

namespace flax::grounding {

std::optional<std::string> relaxed_goal_failure(const LiftedTask& task,
                                                const Exploration& explored) {
  for (const GoalLiteral& goal : task.goal) {
    const int32_t id = explored.atoms.find(goal.atom.predicate, goal.atom.args);
    const std::string name = task.atom_string(goal.atom);
    if (!explored.fluent_predicate[goal.atom.predicate]) {
      if (!goal.negated && id < 0) return "goal atom " + name + " is static and false initially";
      if (goal.negated && id >= 0) {
        return "goal (not " + name + ") but " + name + " is static and true";
      }
    } else if (!goal.negated && id < 0) {
      return "goal atom " + name + " is unreachable";
    }
  }
  return std::nullopt;
}

std::optional<std::string> simplify_goal(const LiftedTask& task, const Exploration& explored,
                                         const StaticAtoms& statics, GoalAtoms& out) {
  for (const GoalLiteral& goal : task.goal) {
    if (!explored.fluent_predicate[goal.atom.predicate]) continue;
    const int32_t id = explored.atoms.find(goal.atom.predicate, goal.atom.args);
    if (id < 0) continue;  // negated and unreachable: always satisfied
    if (statics.always_true[id]) {
      if (goal.negated) {
        return "goal (not " + task.atom_string(goal.atom) + ") but " +
               task.atom_string(goal.atom) + " is always true";
      }
      continue;
    }
    (goal.negated ? out.negative : out.positive).push_back(id);
  }
  return std::nullopt;
}

std::optional<std::string> goal_mutex_failure(const LiftedTask& task, const Exploration& explored,
                                              const GoalAtoms& goal, const MutexGroups& mutexes) {
  auto atom_name = [&](int32_t a) { return task.atom_string(explored.atoms.atom(a)); };
  for (size_t i = 0; i < goal.positive.size(); ++i) {
    for (size_t j = i + 1; j < goal.positive.size(); ++j) {
      const auto& gi = mutexes.of_atom[goal.positive[i]];
      const auto& gj = mutexes.of_atom[goal.positive[j]];
      for (int32_t m : gi) {
        if (std::find(gj.begin(), gj.end(), m) == gj.end()) continue;
        return "goal atoms " + atom_name(goal.positive[i]) + " and " + atom_name(goal.positive[j]) +
               " are mutually exclusive";
      }
    }
    for (int32_t n : goal.negative) {
      if (n == goal.positive[i]) return "goal requires " + atom_name(n) + " and its negation";
    }
  }
  return std::nullopt;
}

}  // namespace flax::grounding
