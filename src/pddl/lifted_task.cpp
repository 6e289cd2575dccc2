#include "flax/lifted_task.hpp"

#include <algorithm>

#include "flax/errors.hpp"

namespace flax {

bool Domain::is_subtype(TypeId type, TypeId ancestor) const {
  // Bounded by the number of types so that a corrupted (cyclic) table cannot hang a caller.
  for (size_t steps = 0; type >= 0 && steps <= types.size(); ++steps) {
    if (type == ancestor) return true;
    if (static_cast<size_t>(type) >= types.size()) return false;
    type = types[type].parent;
  }
  return false;
}

bool Domain::matches(TypeId type, const TypeSpec& spec) const {
  for (TypeId allowed : spec) {
    if (is_subtype(type, allowed)) return true;
  }
  return false;
}

namespace {

template <typename Index>
auto find_in(const Index& index, const std::string& name)
    -> std::optional<typename Index::mapped_type> {
  auto it = index.find(name);
  if (it == index.end()) return std::nullopt;
  return it->second;
}

}  // namespace

std::optional<TypeId> Domain::find_type(const std::string& name) const {
  return find_in(type_index, name);
}
std::optional<PredicateId> Domain::find_predicate(const std::string& name) const {
  return find_in(predicate_index, name);
}
std::optional<FunctionId> Domain::find_function(const std::string& name) const {
  return find_in(function_index, name);
}
std::optional<ActionId> Domain::find_action(const std::string& name) const {
  return find_in(action_index, name);
}

bool operator==(const Domain& a, const Domain& b) {
  return a.name == b.name && a.requirements == b.requirements && a.types == b.types &&
         a.constant_names == b.constant_names && a.constant_types == b.constant_types &&
         a.predicates == b.predicates && a.functions == b.functions && a.actions == b.actions;
}

std::optional<ObjectId> LiftedTask::find_object(const std::string& name) const {
  return find_in(object_index, name);
}

int64_t LiftedTask::action_cost(ActionId action, const std::vector<ObjectId>& args) const {
  if (!uses_action_costs()) return 1;
  const ActionSchema& schema = domain->actions.at(action);
  const CostExpression& cost = schema.cost;
  // Under a total-cost metric an action without an increase effect adds nothing.
  if (!cost.present) return 0;
  if (cost.function < 0) return cost.constant;
  std::vector<ObjectId> values;
  values.reserve(cost.args.size());
  for (const Term& term : cost.args) {
    if (term.is_parameter()) {
      values.push_back(args.at(term.parameter_index()));
    } else {
      values.push_back(term.object_id());
    }
  }
  auto it = function_values.find({cost.function, values});
  if (it == function_values.end()) {
    std::string call = "(" + domain->functions.at(cost.function).name;
    for (ObjectId id : values) call += " " + object_names.at(id);
    call += ")";
    throw FlaxError(ExitCode::kBadInput, "action '" + schema.name + "' costs " + call +
                                             ", which the problem's :init gives no value");
  }
  return it->second;
}

std::vector<ObjectId> LiftedTask::goal_objects() const {
  std::vector<ObjectId> objects;
  for (const GoalLiteral& literal : goal) {
    objects.insert(objects.end(), literal.atom.args.begin(), literal.atom.args.end());
  }
  std::sort(objects.begin(), objects.end());
  objects.erase(std::unique(objects.begin(), objects.end()), objects.end());
  return objects;
}

LiftedTask LiftedTask::restrict(const std::vector<ObjectId>& keep) const {
  const int n = num_objects();
  std::vector<char> kept(n, 0);
  for (int i = 0; i < num_constants(); ++i) kept[i] = 1;
  for (ObjectId id : keep) {
    if (id < 0 || id >= n) {
      throw FlaxError(ExitCode::kInternal, "restrict: object id " + std::to_string(id) +
                                               " out of range, expected 0.." +
                                               std::to_string(n - 1));
    }
    kept[id] = 1;
  }
  for (const GoalLiteral& literal : goal) {
    for (ObjectId id : literal.atom.args) kept[id] = 1;
  }

  LiftedTask result;
  result.domain = domain;
  result.problem_name = problem_name;
  result.metric_total_cost = metric_total_cost;
  std::vector<ObjectId> renumbered(n, -1);
  for (int i = 0; i < n; ++i) {
    if (!kept[i]) continue;
    renumbered[i] = result.num_objects();
    result.object_names.push_back(object_names[i]);
    result.object_types.push_back(object_types[i]);
  }
  auto map_args = [&](const std::vector<ObjectId>& args, std::vector<ObjectId>& out) {
    out.clear();
    for (ObjectId id : args) {
      if (renumbered[id] < 0) return false;
      out.push_back(renumbered[id]);
    }
    return true;
  };
  // Renumbering keeps the relative order of objects, so init stays sorted.
  std::vector<ObjectId> mapped;
  for (const GroundAtom& atom : init) {
    if (map_args(atom.args, mapped)) result.init.push_back(GroundAtom{atom.predicate, mapped});
  }
  for (const auto& [key, value] : function_values) {
    if (map_args(key.second, mapped))
      result.function_values.emplace(std::pair{key.first, mapped}, value);
  }
  for (const GoalLiteral& literal : goal) {
    map_args(literal.atom.args, mapped);
    result.goal.push_back(GoalLiteral{GroundAtom{literal.atom.predicate, mapped}, literal.negated});
  }
  result.object_index.reserve(result.object_names.size());
  for (int i = 0; i < result.num_objects(); ++i) result.object_index[result.object_names[i]] = i;
  return result;
}

void LiftedTask::normalize() {
  std::sort(init.begin(), init.end());
  init.erase(std::unique(init.begin(), init.end()), init.end());
  object_index.clear();
  object_index.reserve(object_names.size());
  for (int i = 0; i < num_objects(); ++i) object_index[object_names[i]] = i;
}

std::string LiftedTask::atom_string(const GroundAtom& atom) const {
  std::string text = "(";
  if (atom.predicate == kEqualityPredicate) {
    text += "=";
  } else if (atom.predicate >= 0 && atom.predicate < static_cast<int>(domain->predicates.size())) {
    text += domain->predicates[atom.predicate].name;
  } else {
    text += "<predicate " + std::to_string(atom.predicate) + ">";
  }
  for (ObjectId id : atom.args) {
    text += " ";
    if (id >= 0 && id < num_objects()) {
      text += object_names[id];
    } else {
      text += "<object " + std::to_string(id) + ">";
    }
  }
  text += ")";
  return text;
}

bool operator==(const LiftedTask& a, const LiftedTask& b) {
  bool same_domain = a.domain == b.domain || (a.domain && b.domain && *a.domain == *b.domain);
  return same_domain && a.object_names == b.object_names && a.object_types == b.object_types &&
         a.init == b.init && a.function_values == b.function_values && a.goal == b.goal &&
         a.metric_total_cost == b.metric_total_cost;
}

}  // namespace flax
