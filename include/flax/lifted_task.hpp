// LiftedTask: a PDDL domain and problem after parsing, with every name interned.
//
// Contract:
// - Names are lower-case (PDDL is case-insensitive); every table is indexed by a dense id.
// - A task shares its Domain (types, constants, predicates, functions, action schemas) with every
//   task derived from it by restrict(); only the problem part (objects, init, goal) is copied.
// - Objects 0 .. domain->constants.size()-1 are the domain's constants, in declaration order; the
//   problem's objects follow. Action schemas refer to constants by these ids, so restrict() always
//   keeps the constants.
// - Initial atoms are a set: no duplicates, stored sorted (by predicate, then arguments), so two
//   tasks are equal exactly when their tables are equal.
// - Type 0 is the root type "object". Untyped domains put every object in it.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace flax {

using TypeId = int32_t;
using ObjectId = int32_t;
using PredicateId = int32_t;
using FunctionId = int32_t;
using ActionId = int32_t;

// A parameter's type: the object must belong to (a subtype of) one of these. `(either a b)` has
// two entries; a plain type has one.
using TypeSpec = std::vector<TypeId>;

struct Type {
  std::string name;
  TypeId parent = -1;  // -1 only for the root "object"
  friend bool operator==(const Type&, const Type&) = default;
};

struct Predicate {
  std::string name;
  std::vector<std::string> parameter_names;  // "?x", kept for the writer
  std::vector<TypeSpec> parameter_types;
  int arity() const { return static_cast<int>(parameter_types.size()); }
  friend bool operator==(const Predicate&, const Predicate&) = default;
};

// A numeric function. Only `total-cost` (nullary) and static cost functions are supported.
struct Function {
  std::string name;
  std::vector<std::string> parameter_names;
  std::vector<TypeSpec> parameter_types;
  int arity() const { return static_cast<int>(parameter_types.size()); }
  friend bool operator==(const Function&, const Function&) = default;
};

// A term of an action schema: a constant (object id >= 0) or the schema's i-th parameter.
struct Term {
  int32_t code = 0;  // >= 0: object id; < 0: parameter -(code + 1)

  static Term object(ObjectId id) { return Term{id}; }
  static Term parameter(int index) { return Term{-(index + 1)}; }
  bool is_parameter() const { return code < 0; }
  int parameter_index() const { return -code - 1; }
  ObjectId object_id() const { return code; }
  friend bool operator==(const Term&, const Term&) = default;
  friend auto operator<=>(const Term&, const Term&) = default;
};

// Equality `(= ?a ?b)` is a literal whose predicate is kEqualityPredicate.
inline constexpr PredicateId kEqualityPredicate = -1;

struct Literal {
  PredicateId predicate = 0;
  std::vector<Term> args;
  bool negated = false;
  friend bool operator==(const Literal&, const Literal&) = default;
  friend auto operator<=>(const Literal&, const Literal&) = default;
};

struct Parameter {
  std::string name;  // "?x"
  TypeSpec type;
  friend bool operator==(const Parameter&, const Parameter&) = default;
};

// The cost an action adds to total-cost: a constant, or a static function of its terms.
struct CostExpression {
  int64_t constant = 0;
  FunctionId function = -1;  // >= 0: the cost is function(args) looked up in the initial state
  std::vector<Term> args;
  bool present = false;  // the action has an (increase (total-cost) ...) effect
  friend bool operator==(const CostExpression&, const CostExpression&) = default;
};

struct ActionSchema {
  std::string name;
  std::vector<Parameter> parameters;
  std::vector<Literal> precondition;  // a conjunction; may hold negated and equality literals
  std::vector<Literal> add_effects;   // positive literals
  std::vector<Literal> delete_effects;  // stored positive: the atoms the action makes false
  CostExpression cost;
  friend bool operator==(const ActionSchema&, const ActionSchema&) = default;
};

struct Domain {
  std::string name;
  std::vector<std::string> requirements;  // as written, lower-case, e.g. ":typing"
  std::vector<Type> types;                // types[0] is "object"
  std::vector<std::string> constant_names;
  std::vector<TypeId> constant_types;
  std::vector<Predicate> predicates;
  std::vector<Function> functions;
  std::vector<ActionSchema> actions;

  std::unordered_map<std::string, TypeId> type_index;
  std::unordered_map<std::string, PredicateId> predicate_index;
  std::unordered_map<std::string, FunctionId> function_index;
  std::unordered_map<std::string, ActionId> action_index;

  bool typed() const { return types.size() > 1; }
  // True when `type` equals `ancestor` or descends from it.
  bool is_subtype(TypeId type, TypeId ancestor) const;
  bool matches(TypeId type, const TypeSpec& spec) const;

  std::optional<TypeId> find_type(const std::string& name) const;
  std::optional<PredicateId> find_predicate(const std::string& name) const;
  std::optional<FunctionId> find_function(const std::string& name) const;
  std::optional<ActionId> find_action(const std::string& name) const;

  // Structural equality of the tables (the name indexes follow from them).
  friend bool operator==(const Domain& a, const Domain& b);
};

struct GroundAtom {
  PredicateId predicate = 0;
  std::vector<ObjectId> args;
  friend bool operator==(const GroundAtom&, const GroundAtom&) = default;
  friend auto operator<=>(const GroundAtom&, const GroundAtom&) = default;
};

struct GoalLiteral {
  GroundAtom atom;
  bool negated = false;
  friend bool operator==(const GoalLiteral&, const GoalLiteral&) = default;
  friend auto operator<=>(const GoalLiteral&, const GoalLiteral&) = default;
};

class LiftedTask {
 public:
  std::shared_ptr<const Domain> domain;
  std::string problem_name;
  std::vector<std::string> object_names;  // constants first, then the problem's objects
  std::vector<TypeId> object_types;
  std::vector<GroundAtom> init;           // sorted, unique
  // Initial values of numeric functions, (function, args) -> value. total-cost is not stored.
  std::map<std::pair<FunctionId, std::vector<ObjectId>>, int64_t> function_values;
  std::vector<GoalLiteral> goal;          // a conjunction, in the order written
  bool metric_total_cost = false;         // (:metric minimize (total-cost))

  int num_objects() const { return static_cast<int>(object_names.size()); }
  int num_constants() const { return static_cast<int>(domain->constant_names.size()); }
  std::optional<ObjectId> find_object(const std::string& name) const;

  // Action costs count when the problem asks to minimise total-cost; otherwise every action costs 1.
  bool uses_action_costs() const { return metric_total_cost; }

  // Cost of `action` instantiated with `args` (one object per parameter). Throws FlaxError
  // (kBadInput) when a cost function has no value for these arguments.
  int64_t action_cost(ActionId action, const std::vector<ObjectId>& args) const;

  // Objects named in the goal (the "goal objects" that Flax always keeps).
  std::vector<ObjectId> goal_objects() const;

  // A task with the objects of `keep`, all constants and all goal objects (a goal is never
  // dropped), and exactly the initial atoms and function values whose arguments all lie in that
  // set. Objects keep their relative order and are renumbered densely; plans move between tasks
  // by object and action names. The goal is unchanged.
  LiftedTask restrict(const std::vector<ObjectId>& keep) const;

  // Sorts and deduplicates init and rebuilds the name index; call after editing tables by hand.
  void normalize();

  // "(pred a b)" for diagnostics and writers.
  std::string atom_string(const GroundAtom& atom) const;

  // Same domain contents (compared structurally, not by pointer), objects, init, functions, goal
  // and metric. The problem's name is a label and is not compared.
  friend bool operator==(const LiftedTask& a, const LiftedTask& b);

  // name -> id, kept in step with object_names by the parser, restrict() and normalize().
  std::unordered_map<std::string, ObjectId> object_index;
};

}  // namespace flax
