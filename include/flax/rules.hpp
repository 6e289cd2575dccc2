// Domain rules in the reference implementation's JSON format (../shared/reference/RULES.md):
// relaxation rules build Step 2's rule-relaxed task, complementary rules grow Step 3's object set.
//
// Contract:
// - Files are read unchanged from the reference. Every predicate a file names must be declared
//   by the domain, every argument position must lie within the predicate's arity, and every
//   variable an effect uses must be bound; otherwise loading throws FlaxError(kBadInput) with
//   "file: rule NAME: reason" (malformed JSON: "file:line:column: malformed JSON: ..."). A rule
//   that loaded is applied without further failure.
// - Rules are applied in file order. Names are case-insensitive (the files use lower case).
// - relax: each rule fires once per initial atom of its precond predicate, with bindings taken
//   from the task as it stands before that rule; it removes objects (never goal objects or
//   constants), removes and adds initial atoms (deletes first, so an atom both deleted and added
//   stays), and then drops every atom that mentions a removed object. The goal is unchanged.
//   "add_objects", present in some reference files, has no meaning in the reference; it is
//   accepted only when empty.
// - additions / complement: one pass over the initial atoms; every condition is tested against the set given
//   (not a closure). Single-pair entries (unary markers) add their objects when the set holds
//   none of the condition's arguments; entries with two or more pairs add the complementary
//   arguments of every pair whose condition argument is in the set.
// - Deterministic: the same task, rules and set give the same result and the same attribution.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "flax/lifted_task.hpp"

namespace flax {

// One predicate and a list of variables (relaxation) or argument positions (complementary).
struct RulePredicateArgs {
  PredicateId predicate = 0;
  std::vector<int> args;
  friend bool operator==(const RulePredicateArgs&, const RulePredicateArgs&) = default;
};

struct RelaxationRule {
  std::string name;  // the JSON key, e.g. "rule0"
  // pre_compute {P: [i, j]}: args = {i, j}; binds variable j to the j-th argument of the initial
  // atom of P whose i-th argument is variable i's value (the first such atom in sorted order).
  std::vector<RulePredicateArgs> pre_compute;
  // precond {P: [k...]}: the rule fires once per initial atom of P, binding variable k to its
  // k-th argument for each listed k.
  RulePredicateArgs precond;
  std::vector<int> delete_objects;                // variables whose objects leave the task
  std::vector<RulePredicateArgs> delete_effects;  // args: one variable per predicate argument
  std::vector<RulePredicateArgs> add_effects;
  friend bool operator==(const RelaxationRule&, const RelaxationRule&) = default;
};

class RelaxationRules {
 public:
  // Parses `json_text` (the contents of `file`) against `domain`'s predicates.
  static RelaxationRules parse(std::string_view json_text, const std::string& file,
                               const Domain& domain);
  static RelaxationRules load(const std::string& path, const Domain& domain);

  // The rule-relaxed task. `removed`, when given, receives the removed objects (ids of `task`).
  LiftedTask apply(const LiftedTask& task, std::vector<ObjectId>* removed = nullptr) const;

  const std::string& file() const { return file_; }
  const std::vector<RelaxationRule>& rules() const { return rules_; }

 private:
  std::string file_;
  std::vector<RelaxationRule> rules_;
};

struct ComplementaryRule {
  std::string name;  // the JSON key: the predicate's name as written, e.g. "oat"
  PredicateId predicate = 0;
  // Paired argument positions: pair k is (cond[k], cmpl[k]).
  std::vector<std::vector<int>> cond;
  std::vector<std::vector<int>> cmpl;
  bool single_pair() const { return cond.size() == 1; }
  friend bool operator==(const ComplementaryRule&, const ComplementaryRule&) = default;
};

class ComplementaryRules {
 public:
  static ComplementaryRules parse(std::string_view json_text, const std::string& file,
                                  const Domain& domain);
  static ComplementaryRules load(const std::string& path, const Domain& domain);

  // The objects the rules add to `objects` (ids of `task`), each once with the name of the first
  // rule that adds it: single-pair rules first, then the others, each group in file order.
  // Objects already in the set are not listed.
  std::vector<std::pair<ObjectId, std::string>> additions(
      const LiftedTask& task, const std::vector<ObjectId>& objects) const;

  // `objects` together with what additions() lists, sorted and without duplicates; restrict() the
  // task to it for Step 3's simplified task.
  std::vector<ObjectId> complement(const LiftedTask& task,
                                   const std::vector<ObjectId>& objects) const;

  const std::string& file() const { return file_; }
  const std::vector<ComplementaryRule>& rules() const { return rules_; }

 private:
  std::string file_;
  std::vector<ComplementaryRule> rules_;
};

}  // namespace flax
