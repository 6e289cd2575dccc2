// The PDDL writer: the inverse of the parser on the tables it builds.
//
// Every table is printed in id order, and in the form the parser reads back to the same id: each
// type is declared on its own, so declaration order is id order; adds are printed before deletes
// and the cost last, which is how the parser files them.
#include <string>

#include "flax/pddl.hpp"

namespace flax {
namespace {

class Writer {
 public:
  static constexpr size_t kLineWidth = 90;

  explicit Writer(const Domain& domain) : domain_(domain) {}

  std::string take() { return std::move(out_); }

  void domain() {
    out_ += "(define (domain " + domain_.name + ")\n";
    if (!domain_.requirements.empty()) {
      out_ += "  (:requirements";
      for (const std::string& r : domain_.requirements) out_ += " " + r;
      out_ += ")\n";
    }
    if (domain_.types.size() > 1) {
      out_ += "  (:types";
      for (size_t i = 1; i < domain_.types.size(); ++i) {
        const Type& type = domain_.types[i];
        out_ +=
            "\n    " + type.name + " - " + domain_.types[type.parent < 0 ? 0 : type.parent].name;
      }
      out_ += ")\n";
    }
    if (!domain_.constant_names.empty()) {
      out_ += "  (:constants";
      typed_names(domain_.constant_names, domain_.constant_types, 0);
      out_ += ")\n";
    }
    out_ += "  (:predicates";
    for (const Predicate& p : domain_.predicates) {
      out_ += "\n    (" + p.name;
      variables(p.parameter_names, p.parameter_types);
      out_ += ")";
    }
    out_ += ")\n";
    if (!domain_.functions.empty()) {
      out_ += "  (:functions";
      for (const Function& f : domain_.functions) {
        out_ += "\n    (" + f.name;
        variables(f.parameter_names, f.parameter_types);
        out_ += ") - number";
      }
      out_ += ")\n";
    }
    for (const ActionSchema& action : domain_.actions) schema(action);
    out_ += ")\n";
  }

  void problem(const LiftedTask& task) {
    out_ += "(define (problem " + task.problem_name + ")\n";
    out_ += "  (:domain " + domain_.name + ")\n";
    if (task.num_objects() > task.num_constants()) {
      out_ += "  (:objects";
      typed_names(task.object_names, task.object_types, task.num_constants());
      out_ += ")\n";
    }
    out_ += "  (:init";
    if (task.metric_total_cost) out_ += "\n    (= (total-cost) 0)";
    for (const GroundAtom& atom : task.init) out_ += "\n    " + task.atom_string(atom);
    for (const auto& [key, value] : task.function_values) {
      out_ += "\n    (= (" + domain_.functions[key.first].name;
      for (ObjectId id : key.second) out_ += " " + task.object_names[id];
      out_ += ") " + std::to_string(value) + ")";
    }
    out_ += ")\n";
    out_ += "  (:goal (and";
    for (const GoalLiteral& literal : task.goal) {
      out_ += "\n    ";
      if (literal.negated) out_ += "(not ";
      out_ += task.atom_string(literal.atom);
      if (literal.negated) out_ += ")";
    }
    out_ += "))\n";
    if (task.metric_total_cost) out_ += "  (:metric minimize (total-cost))\n";
    out_ += ")\n";
  }

 private:
  std::string type_spec(const TypeSpec& spec) const {
    if (spec.size() == 1) return domain_.types[spec[0]].name;
    std::string text = "(either";
    for (TypeId t : spec) text += " " + domain_.types[t].name;
    return text + ")";
  }

  void variables(const std::vector<std::string>& names, const std::vector<TypeSpec>& types) {
    for (size_t i = 0; i < names.size(); ++i) {
      out_ += " " + names[i];
      // In a typed domain "- object" is spelled out: a bare name would take the next name's type.
      if (domain_.typed()) out_ += " - " + type_spec(types[i]);
    }
  }

  // Names from `from` on, consecutive names of one type sharing one "- type".
  void typed_names(const std::vector<std::string>& names, const std::vector<TypeId>& types,
                   int from) {
    const int n = static_cast<int>(names.size());
    for (int i = from; i < n;) {
      int end = i;
      out_ += "\n    ";
      size_t line_start = out_.size();
      while (end < n && types[end] == types[i]) {
        if (end > i) {
          if (out_.size() - line_start + names[end].size() > kLineWidth) {
            out_ += "\n    ";
            line_start = out_.size();
          } else {
            out_ += " ";
          }
        }
        out_ += names[end];
        ++end;
      }
      if (domain_.typed()) out_ += " - " + domain_.types[types[i]].name;
      i = end;
    }
  }

  void term(const Term& t, const ActionSchema& action) {
    out_ += " ";
    out_ += t.is_parameter() ? action.parameters[t.parameter_index()].name
                             : domain_.constant_names[t.object_id()];
  }

  void literal(const Literal& l, const ActionSchema& action, bool negated) {
    if (negated) out_ += "(not ";
    out_ += "(";
    out_ +=
        l.predicate == kEqualityPredicate ? std::string("=") : domain_.predicates[l.predicate].name;
    for (const Term& t : l.args) term(t, action);
    out_ += ")";
    if (negated) out_ += ")";
  }

  void schema(const ActionSchema& action) {
    out_ += "  (:action " + action.name + "\n    :parameters (";
    for (size_t i = 0; i < action.parameters.size(); ++i) {
      const Parameter& p = action.parameters[i];
      if (i > 0) out_ += " ";
      out_ += p.name;
      if (domain_.typed()) out_ += " - " + type_spec(p.type);
    }
    out_ += ")\n    :precondition (and";
    for (const Literal& l : action.precondition) {
      out_ += "\n      ";
      literal(l, action, l.negated);
    }
    out_ += ")\n    :effect (and";
    for (const Literal& l : action.add_effects) {
      out_ += "\n      ";
      literal(l, action, false);
    }
    for (const Literal& l : action.delete_effects) {
      out_ += "\n      ";
      literal(l, action, true);
    }
    if (action.cost.present) {
      out_ += "\n      (increase (total-cost) ";
      if (action.cost.function >= 0) {
        out_ += "(" + domain_.functions[action.cost.function].name;
        for (const Term& t : action.cost.args) term(t, action);
        out_ += ")";
      } else {
        out_ += std::to_string(action.cost.constant);
      }
      out_ += ")";
    }
    out_ += "))\n";
  }

  const Domain& domain_;
  std::string out_;
};

}  // namespace

std::string write_domain(const Domain& domain) {
  Writer writer(domain);
  writer.domain();
  return writer.take();
}

std::string write_problem(const LiftedTask& task) {
  Writer writer(*task.domain);
  writer.problem(task);
  return writer.take();
}

}  // namespace flax
