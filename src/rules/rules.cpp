// Reading and applying the reference's rule files; the meaning is RULES.md's.
//
// Loading checks everything that can be checked against the domain (predicates, arities,
// positions, bound variables), so that applying a rule never meets a malformed one.
#include "flax/rules.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "flax/errors.hpp"
#include "flax/pddl.hpp"
#include "jsonio/read.hpp"

namespace flax {

namespace {

// ordered_json keeps the file's order: rules apply in it ("rule10" after "rule9").
using Json = nlohmann::ordered_json;

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string json_kind(const Json& value) { return value.type_name(); }

// Errors name the file and, past the top level, the rule: "file: rule NAME: reason".
class RuleReader {
 public:
  RuleReader(const std::string& file, const Domain& domain) : file_(file), domain_(domain) {}

  Json parse_root(std::string_view text) const {
    const Json root = jsonio::parse<Json>(text, file_, "a JSON object of rules");
    if (!root.is_object()) {
      throw FlaxError(
          ExitCode::kBadInput,
          fmt::format("{}: expected a JSON object of rules, got {}", file_, json_kind(root)));
    }
    return root;
  }

  void set_rule(const std::string& rule) { rule_ = rule; }

  [[noreturn]] void fail(const std::string& reason) const {
    throw FlaxError(ExitCode::kBadInput, fmt::format("{}: rule {}: {}", file_, rule_, reason));
  }

  PredicateId predicate(const std::string& name, const std::string& section) const {
    const std::optional<PredicateId> id = domain_.find_predicate(lower(name));
    if (!id) {
      fail(fmt::format("{} names predicate '{}', which domain '{}' does not declare", section, name,
                       domain_.name));
    }
    return *id;
  }

  int arity(PredicateId predicate) const { return domain_.predicates[predicate].arity(); }
  const std::string& predicate_name(PredicateId predicate) const {
    return domain_.predicates[predicate].name;
  }

  // A list of non-negative integers.
  std::vector<int> integers(const Json& value, const std::string& section) const {
    if (!value.is_array())
      fail(fmt::format("{}: expected a list of integers, got {}", section, json_kind(value)));
    std::vector<int> out;
    for (const Json& item : value) {
      if (!item.is_number_integer() || item.get<int64_t>() < 0 || item.get<int64_t>() > 1000) {
        fail(fmt::format("{}: expected non-negative integers, got {}", section, item.dump()));
      }
      out.push_back(item.get<int>());
    }
    return out;
  }

  // Positions into the arguments of `predicate`.
  std::vector<int> positions(const Json& value, PredicateId predicate,
                             const std::string& section) const {
    std::vector<int> out = integers(value, section);
    for (int position : out) {
      if (position >= arity(predicate)) {
        fail(
            fmt::format("{}: argument position {} is out of range: {} has {} argument{} "
                        "(positions are 0-based)",
                        section, position, predicate_name(predicate), arity(predicate),
                        arity(predicate) == 1 ? "" : "s"));
      }
    }
    return out;
  }

  const Json& object(const Json& value, const std::string& section) const {
    if (!value.is_object()) {
      fail(fmt::format("{}: expected an object, got {}", section, json_kind(value)));
    }
    return value;
  }

 private:
  const std::string& file_;
  const Domain& domain_;
  std::string rule_;
};

RelaxationRule read_relaxation_rule(const RuleReader& reader, const std::string& name,
                                    const Json& body) {
  static const std::set<std::string> kKeys = {"pre_compute", "precond",        "delete_objects",
                                              "add_objects", "delete_effects", "add_effects"};
  RelaxationRule rule;
  rule.name = name;
  reader.object(body, "the rule");
  for (const auto& [key, value] : body.items()) {
    if (!kKeys.count(key)) {
      reader.fail(
          fmt::format("unknown key '{}', expected pre_compute, precond, delete_objects, "
                      "add_objects, delete_effects or add_effects",
                      key));
    }
  }

  if (!body.contains("precond")) reader.fail("missing 'precond'");
  const Json& precond = reader.object(body["precond"], "precond");
  if (precond.size() != 1) {
    reader.fail(fmt::format("precond must name exactly one predicate, got {}", precond.size()));
  }
  for (const auto& [predicate_name, positions] : precond.items()) {
    rule.precond.predicate = reader.predicate(predicate_name, "precond");
    rule.precond.args =
        reader.positions(positions, rule.precond.predicate, "precond " + predicate_name);
  }
  // Variable k of precond is the k-th argument of the atom it fires on.
  std::set<int> bound(rule.precond.args.begin(), rule.precond.args.end());

  if (body.contains("pre_compute")) {
    for (const auto& [predicate_name, positions] :
         reader.object(body["pre_compute"], "pre_compute").items()) {
      RulePredicateArgs table{reader.predicate(predicate_name, "pre_compute"), {}};
      const std::string section = "pre_compute " + predicate_name;
      table.args = reader.positions(positions, table.predicate, section);
      if (table.args.size() != 2 || table.args[0] == table.args[1]) {
        reader.fail(section + ": expected two different positions [from, to]");
      }
      rule.pre_compute.push_back(std::move(table));
    }
  }
  std::set<int> derivable = bound;
  for (const RulePredicateArgs& table : rule.pre_compute) {
    if (bound.count(table.args[0])) derivable.insert(table.args[1]);
  }
  const auto check_bound = [&](int variable, const std::string& section) {
    if (!derivable.count(variable)) {
      reader.fail(fmt::format("{}: variable {} is bound neither by precond nor by pre_compute",
                              section, variable));
    }
  };

  if (body.contains("delete_objects")) {
    rule.delete_objects = reader.integers(body["delete_objects"], "delete_objects");
    for (int variable : rule.delete_objects) check_bound(variable, "delete_objects");
  }
  if (body.contains("add_objects")) {
    if (!reader.integers(body["add_objects"], "add_objects").empty()) {
      reader.fail("add_objects must be empty: the reference gives it no meaning (RULES.md)");
    }
  }
  for (const char* key : {"delete_effects", "add_effects"}) {
    if (!body.contains(key)) continue;
    auto& effects = std::string(key) == "delete_effects" ? rule.delete_effects : rule.add_effects;
    for (const auto& [predicate_name, variables] : reader.object(body[key], key).items()) {
      const std::string section = fmt::format("{} {}", key, predicate_name);
      RulePredicateArgs effect{reader.predicate(predicate_name, key), {}};
      effect.args = reader.integers(variables, section);
      if (static_cast<int>(effect.args.size()) != reader.arity(effect.predicate)) {
        reader.fail(
            fmt::format("{}: {} has {} argument{}, the rule gives {}", section,
                        reader.predicate_name(effect.predicate), reader.arity(effect.predicate),
                        reader.arity(effect.predicate) == 1 ? "" : "s", effect.args.size()));
      }
      for (int variable : effect.args) check_bound(variable, section);
      effects.push_back(std::move(effect));
    }
  }
  return rule;
}

// The variables of one firing of a rule, resolved lazily through the pre_compute tables.
class Binding {
 public:
  Binding(const RelaxationRule& rule, const std::vector<std::vector<ObjectId>>& tables,
          const GroundAtom& fired_on)
      : rule_(rule), tables_(tables), atom_(fired_on) {}

  // The object of `variable` for an effect on `predicate` (-1: none), or nullopt when the
  // pre_compute table has no entry, which skips the effect.
  std::optional<ObjectId> value(int variable, PredicateId predicate) const {
    if (std::count(rule_.precond.args.begin(), rule_.precond.args.end(), variable)) {
      return atom_.args[variable];
    }
    // The effect's own predicate's table first (RULES.md), then any table that binds it.
    int chosen = -1;
    for (size_t t = 0; t < rule_.pre_compute.size(); ++t) {
      const RulePredicateArgs& table = rule_.pre_compute[t];
      if (table.args[1] != variable ||
          !std::count(rule_.precond.args.begin(), rule_.precond.args.end(), table.args[0])) {
        continue;
      }
      if (table.predicate == predicate) {
        chosen = static_cast<int>(t);
        break;
      }
      if (chosen < 0) chosen = static_cast<int>(t);
    }
    if (chosen < 0) return std::nullopt;  // excluded at load time
    const ObjectId key = atom_.args[rule_.pre_compute[chosen].args[0]];
    const ObjectId found = tables_[chosen][key];
    if (found < 0) return std::nullopt;
    return found;
  }

  // All of an effect's arguments, or nullopt when one has no value.
  std::optional<std::vector<ObjectId>> values(const RulePredicateArgs& effect) const {
    std::vector<ObjectId> args;
    for (int variable : effect.args) {
      const std::optional<ObjectId> object = value(variable, effect.predicate);
      if (!object) return std::nullopt;
      args.push_back(*object);
    }
    return args;
  }

 private:
  const RelaxationRule& rule_;
  const std::vector<std::vector<ObjectId>>& tables_;
  const GroundAtom& atom_;
};

// The atoms of `predicate` in a sorted init.
std::pair<std::vector<GroundAtom>::const_iterator, std::vector<GroundAtom>::const_iterator>
atoms_of(const std::vector<GroundAtom>& init, PredicateId predicate) {
  const auto by_predicate = [](const GroundAtom& atom, PredicateId p) {
    return atom.predicate < p;
  };
  const auto first = std::lower_bound(init.begin(), init.end(), predicate, by_predicate);
  auto last = first;
  while (last != init.end() && last->predicate == predicate) ++last;
  return {first, last};
}

}  // namespace

RelaxationRules RelaxationRules::parse(std::string_view json_text, const std::string& file,
                                       const Domain& domain) {
  RuleReader reader(file, domain);
  const Json root = reader.parse_root(json_text);
  RelaxationRules rules;
  rules.file_ = file;
  for (const auto& [name, body] : root.items()) {
    reader.set_rule(name);
    rules.rules_.push_back(read_relaxation_rule(reader, name, body));
  }
  return rules;
}

RelaxationRules RelaxationRules::load(const std::string& path, const Domain& domain) {
  return parse(read_file(path), path, domain);
}

LiftedTask RelaxationRules::apply(const LiftedTask& task, std::vector<ObjectId>* removed) const {
  const int num_objects = task.num_objects();
  std::vector<char> is_goal_object(num_objects, 0);
  for (ObjectId object : task.goal_objects()) is_goal_object[object] = 1;
  // Constants stay as goal objects do: action schemas refer to them.
  for (ObjectId object = 0; object < task.num_constants(); ++object) is_goal_object[object] = 1;
  const auto mentions_goal_object = [&](const std::vector<ObjectId>& args) {
    return std::any_of(args.begin(), args.end(), [&](ObjectId o) { return is_goal_object[o]; });
  };

  std::vector<char> is_removed(num_objects, 0);
  std::vector<GroundAtom> init = task.init;
  for (const RelaxationRule& rule : rules_) {
    // Lookup tables from the atoms as they stand before this rule; the first atom wins.
    std::vector<std::vector<ObjectId>> tables;
    for (const RulePredicateArgs& entry : rule.pre_compute) {
      std::vector<ObjectId> table(num_objects, -1);
      const auto [first, last] = atoms_of(init, entry.predicate);
      for (auto atom = first; atom != last; ++atom) {
        ObjectId& slot = table[atom->args[entry.args[0]]];
        if (slot < 0) slot = atom->args[entry.args[1]];
      }
      tables.push_back(std::move(table));
    }

    std::vector<GroundAtom> deletes;
    std::vector<GroundAtom> adds;
    const auto [first, last] = atoms_of(init, rule.precond.predicate);
    for (auto atom = first; atom != last; ++atom) {
      const Binding binding(rule, tables, *atom);
      for (int variable : rule.delete_objects) {
        const std::optional<ObjectId> object = binding.value(variable, -1);
        if (object && !is_goal_object[*object]) is_removed[*object] = 1;
      }
      for (const RulePredicateArgs& effect : rule.delete_effects) {
        std::optional<std::vector<ObjectId>> args = binding.values(effect);
        if (args && !mentions_goal_object(*args)) {
          deletes.push_back(GroundAtom{effect.predicate, std::move(*args)});
        }
      }
      for (const RulePredicateArgs& effect : rule.add_effects) {
        std::optional<std::vector<ObjectId>> args = binding.values(effect);
        if (args) adds.push_back(GroundAtom{effect.predicate, std::move(*args)});
      }
    }

    std::sort(deletes.begin(), deletes.end());
    std::vector<GroundAtom> next;
    next.reserve(init.size() + adds.size());
    for (GroundAtom& atom : init) {
      if (!std::binary_search(deletes.begin(), deletes.end(), atom))
        next.push_back(std::move(atom));
    }
    for (GroundAtom& atom : adds) next.push_back(std::move(atom));
    std::erase_if(next, [&](const GroundAtom& atom) {
      return std::any_of(atom.args.begin(), atom.args.end(),
                         [&](ObjectId o) { return is_removed[o]; });
    });
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    init = std::move(next);
  }

  LiftedTask relaxed = task;
  relaxed.init = std::move(init);
  std::vector<ObjectId> keep;
  for (ObjectId object = 0; object < num_objects; ++object) {
    if (is_removed[object]) {
      if (removed) removed->push_back(object);
    } else {
      keep.push_back(object);
    }
  }
  return relaxed.restrict(keep);
}

ComplementaryRules ComplementaryRules::parse(std::string_view json_text, const std::string& file,
                                             const Domain& domain) {
  RuleReader reader(file, domain);
  const Json root = reader.parse_root(json_text);
  ComplementaryRules rules;
  rules.file_ = file;
  for (const auto& [name, body] : root.items()) {
    reader.set_rule(name);
    ComplementaryRule rule;
    rule.name = name;
    rule.predicate = reader.predicate(name, "the rule");
    reader.object(body, "the rule");
    for (const auto& [key, value] : body.items()) {
      if (key != "cond" && key != "cmpl") {
        reader.fail(fmt::format("unknown key '{}', expected cond and cmpl", key));
      }
    }
    for (const char* key : {"cond", "cmpl"}) {
      if (!body.contains(key)) reader.fail(fmt::format("missing '{}'", key));
      const Json& lists = body[key];
      if (!lists.is_array() || lists.empty()) {
        reader.fail(fmt::format("{}: expected a non-empty list of position lists, got {}", key,
                                lists.dump()));
      }
      auto& out = std::string(key) == "cond" ? rule.cond : rule.cmpl;
      for (const Json& positions : lists) {
        out.push_back(reader.positions(positions, rule.predicate, key));
        if (out.back().empty()) reader.fail(fmt::format("{}: a position list is empty", key));
      }
    }
    if (rule.cond.size() != rule.cmpl.size()) {
      reader.fail(fmt::format("cond and cmpl must pair up, got {} and {} lists", rule.cond.size(),
                              rule.cmpl.size()));
    }
    rules.rules_.push_back(std::move(rule));
  }
  return rules;
}

ComplementaryRules ComplementaryRules::load(const std::string& path, const Domain& domain) {
  return parse(read_file(path), path, domain);
}

std::vector<std::pair<ObjectId, std::string>> ComplementaryRules::additions(
    const LiftedTask& task, const std::vector<ObjectId>& objects) const {
  const int num_objects = task.num_objects();
  std::vector<char> in_set(num_objects, 0);
  for (ObjectId object : objects) {
    if (object < 0 || object >= num_objects) {
      throw FlaxError(ExitCode::kInternal,
                      fmt::format("complementary rules: object id {} is not in the task", object));
    }
    in_set[object] = 1;
  }
  std::vector<char> added(num_objects, 0);
  std::vector<std::pair<ObjectId, std::string>> result;
  const auto add_positions = [&](const GroundAtom& atom, const std::vector<int>& positions,
                                 const std::string& rule) {
    for (int position : positions) {
      const ObjectId object = atom.args[position];
      if (!in_set[object] && !added[object]) {
        added[object] = 1;
        result.emplace_back(object, rule);
      }
    }
  };
  const auto any_in_set = [&](const GroundAtom& atom, const std::vector<int>& positions) {
    return std::any_of(positions.begin(), positions.end(),
                       [&](int position) { return in_set[atom.args[position]] != 0; });
  };
  // Conditions read `in_set` only, never `added`: one pass, not a closure.
  for (bool single_pass : {true, false}) {
    for (const ComplementaryRule& rule : rules_) {
      if (rule.single_pair() != single_pass) continue;
      const auto [first, last] = atoms_of(task.init, rule.predicate);
      for (auto atom = first; atom != last; ++atom) {
        for (size_t pair = 0; pair < rule.cond.size(); ++pair) {
          const bool condition_in_set = any_in_set(*atom, rule.cond[pair]);
          // A single pair is a marker: it adds what the set lacks entirely.
          if (rule.single_pair() ? !condition_in_set : condition_in_set) {
            add_positions(*atom, rule.cmpl[pair], rule.name);
          }
        }
      }
    }
  }
  return result;
}

std::vector<ObjectId> ComplementaryRules::complement(const LiftedTask& task,
                                                     const std::vector<ObjectId>& objects) const {
  std::vector<ObjectId> result = objects;
  for (const auto& [object, rule] : additions(task, objects)) result.push_back(object);
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
}

}  // namespace flax
