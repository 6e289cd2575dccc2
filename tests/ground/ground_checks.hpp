// Test helpers for the grounder: an independent STRIPS simulation that a grounding must agree
// with, a name-based rendering of a grounding (to compare groundings of permuted inputs), and a
// way to permute a task's objects and initial atoms.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "flax/ground_task.hpp"
#include "flax/lifted_task.hpp"
#include "flax/pddl.hpp"

namespace flax::testing {

inline LiftedTask task_from_text(const std::string& domain, const std::string& problem) {
  return parse_problem(problem, "<problem>", parse_domain(domain, "<domain>"));
}

// "(pred a b)" of a value, or "none-of(first atom)" for a "none of those" value.
inline std::string fact_string(const GroundTask& g, const LiftedTask& t, FactPair f) {
  const GroundVariable& var = g.variables.at(f.var);
  const int32_t atom = var.value_atoms.at(f.value);
  if (atom >= 0) return t.atom_string(g.atoms.at(atom));
  return std::string("none-of").append(t.atom_string(g.atoms.at(var.value_atoms.at(0))));
}

// Everything of a grounding, spelled with names only: equal for permuted inputs.
inline std::vector<std::string> render(const GroundTask& g, const LiftedTask& t) {
  // Built by appending: g++ 12 misreports `"literal" + std::string&&` under -Werror=restrict.
  std::vector<std::string> lines;
  auto line_of = [](const char* head) { return std::string(head); };
  for (const GroundAtom& a : g.atoms) lines.push_back(line_of("atom ").append(t.atom_string(a)));
  for (int v = 0; v < g.num_variables(); ++v) {
    std::string line = line_of("var");
    for (int value = 0; value < g.variables[v].domain_size(); ++value) {
      line.append(" ").append(fact_string(g, t, {v, value}));
    }
    line.append(" init ").append(fact_string(g, t, {v, g.initial_state[v]}));
    lines.push_back(line);
  }
  for (const GroundOperator& op : g.operators) {
    std::string line = operator_name(op, t);
    line.append(" cost ").append(std::to_string(op.cost)).append(" pre");
    for (FactPair f : op.preconditions) line.append(" ").append(fact_string(g, t, f));
    line.append(" eff");
    for (FactPair f : op.effects) line.append(" ").append(fact_string(g, t, f));
    lines.push_back(line);
  }
  for (FactPair f : g.goal) lines.push_back(line_of("goal ").append(fact_string(g, t, f)));
  for (const auto& group : g.mutex_groups) {
    std::string line = line_of("mutex");
    for (FactPair f : group) line.append(" ").append(fact_string(g, t, f));
    lines.push_back(line);
  }
  return lines;
}

// The same task with its problem objects and initial atoms in another order.
inline LiftedTask permuted(const LiftedTask& task, uint32_t seed) {
  std::mt19937 rng(seed);
  const int n = task.num_objects();
  std::vector<ObjectId> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin() + task.num_constants(), order.end(), rng);
  std::vector<ObjectId> new_id(n);
  for (int i = 0; i < n; ++i) new_id[order[i]] = i;
  LiftedTask p = task;
  for (int i = 0; i < n; ++i) {
    p.object_names[i] = task.object_names[order[i]];
    p.object_types[i] = task.object_types[order[i]];
  }
  auto remap = [&](std::vector<ObjectId>& args) {
    for (ObjectId& a : args) a = new_id[a];
  };
  for (GroundAtom& a : p.init) remap(a.args);
  std::shuffle(p.init.begin(), p.init.end(), rng);
  for (GoalLiteral& g : p.goal) remap(g.atom.args);
  p.function_values.clear();
  for (auto [const_key, value] : task.function_values) {
    auto key = const_key;
    remap(key.second);
    p.function_values[key] = value;
  }
  p.normalize();
  return p;
}

// Random walks through the grounded task, checked step by step against the STRIPS semantics of
// the lifted task: the same operators apply, successors agree atom for atom, mutex groups hold,
// and the goal test agrees.
inline void check_against_strips(const LiftedTask& task, const GroundTask& g, int walks, int steps,
                                 uint32_t seed) {
  std::map<GroundAtom, int> index;
  auto intern = [&](const GroundAtom& a) {
    auto [it, inserted] = index.emplace(a, static_cast<int>(index.size()));
    return it->second;
  };
  std::vector<int> ground_atom_id;
  for (const GroundAtom& a : g.atoms) ground_atom_id.push_back(intern(a));
  struct Strips {
    std::vector<std::pair<int, bool>> pre;  // atom, positive
    bool equalities_hold = true;
    std::vector<int> add, del;
  };
  std::vector<Strips> strips;
  auto instantiate = [&](const Literal& l, const std::vector<ObjectId>& args) {
    GroundAtom a{l.predicate, {}};
    for (const Term& t : l.args) {
      a.args.push_back(t.is_parameter() ? args.at(t.parameter_index()) : t.object_id());
    }
    return a;
  };
  for (const GroundOperator& op : g.operators) {
    const ActionSchema& schema = task.domain->actions.at(op.action);
    Strips s;
    for (const Literal& l : schema.precondition) {
      GroundAtom a = instantiate(l, op.args);
      if (l.predicate == kEqualityPredicate) {
        if ((a.args[0] == a.args[1]) == l.negated) s.equalities_hold = false;
        continue;
      }
      s.pre.emplace_back(intern(a), !l.negated);
    }
    for (const Literal& l : schema.add_effects) s.add.push_back(intern(instantiate(l, op.args)));
    for (const Literal& l : schema.delete_effects) s.del.push_back(intern(instantiate(l, op.args)));
    EXPECT_TRUE(s.equalities_hold) << operator_name(op, task) << " violates an (in)equality";
    strips.push_back(std::move(s));
  }
  std::vector<std::pair<int, bool>> goal;
  for (const GoalLiteral& l : task.goal) goal.emplace_back(intern(l.atom), !l.negated);

  std::vector<int> init_ids;
  for (const GroundAtom& a : task.init) init_ids.push_back(intern(a));

  std::mt19937 rng(seed);
  for (int walk = 0; walk < walks; ++walk) {
    std::vector<char> truth(index.size(), 0);
    for (int a : init_ids) truth[a] = 1;
    std::vector<int32_t> state = g.initial_state;
    for (int step = 0; step <= steps; ++step) {
      // The finite-domain state decodes to exactly the true non-static atoms.
      std::vector<char> decoded(g.atoms.size(), 0);
      for (int v = 0; v < g.num_variables(); ++v) {
        const int32_t atom = g.variables[v].value_atoms.at(state[v]);
        if (atom >= 0) decoded[atom] = 1;
      }
      for (size_t a = 0; a < g.atoms.size(); ++a) {
        ASSERT_EQ(decoded[a] != 0, truth[ground_atom_id[a]] != 0)
            << "walk " << walk << " step " << step << ": " << task.atom_string(g.atoms[a]);
      }
      for (const auto& group : g.mutex_groups) {
        int count = 0;
        for (FactPair f : group) count += state[f.var] == f.value;
        ASSERT_LE(count, 1) << "a mutex group is violated at step " << step;
      }
      bool strips_goal = std::all_of(goal.begin(), goal.end(),
                                     [&](auto p) { return (truth[p.first] != 0) == p.second; });
      bool fdr_goal = std::all_of(g.goal.begin(), g.goal.end(),
                                  [&](FactPair f) { return state[f.var] == f.value; });
      ASSERT_EQ(strips_goal, fdr_goal) << "goal tests disagree at step " << step;
      std::vector<int> applicable;
      for (int o = 0; o < g.num_operators(); ++o) {
        const GroundOperator& op = g.operators[o];
        const bool fdr = std::all_of(op.preconditions.begin(), op.preconditions.end(),
                                     [&](FactPair f) { return state[f.var] == f.value; });
        const bool reference = std::all_of(strips[o].pre.begin(), strips[o].pre.end(), [&](auto p) {
          return (truth[p.first] != 0) == p.second;
        });
        ASSERT_EQ(fdr, reference) << operator_name(op, task) << " at step " << step;
        if (fdr) applicable.push_back(o);
      }
      if (applicable.empty() || step == steps) break;
      const int o =
          applicable[std::uniform_int_distribution<size_t>(0, applicable.size() - 1)(rng)];
      for (int d : strips[o].del) truth[d] = 0;
      for (int a : strips[o].add) truth[a] = 1;
      for (FactPair f : g.operators[o].effects) state[f.var] = f.value;
    }
  }
}

// Structural checks of the header's contract.
inline void check_contract(const GroundTask& g) {
  ASSERT_EQ(static_cast<int>(g.initial_state.size()), g.num_variables());
  ASSERT_EQ(g.atom_facts.size(), g.atoms.size());
  std::vector<int> seen(g.atoms.size(), 0);
  for (int v = 0; v < g.num_variables(); ++v) {
    const auto& values = g.variables[v].value_atoms;
    ASSERT_FALSE(values.empty());
    EXPECT_LE(std::count(values.begin(), values.end(), -1), 1);
    for (int value = 0; value < static_cast<int>(values.size()); ++value) {
      if (values[value] < 0) continue;
      ++seen[values[value]];
      EXPECT_EQ(g.atom_facts[values[value]], (FactPair{v, value}));
    }
    EXPECT_LT(g.initial_state[v], g.variables[v].domain_size());
  }
  for (int s : seen) EXPECT_EQ(s, 1) << "every atom is the value of exactly one variable";
  auto sorted_unique_vars = [](const std::vector<FactPair>& facts) {
    for (size_t i = 1; i < facts.size(); ++i) {
      if (facts[i - 1].var >= facts[i].var) return false;
    }
    return true;
  };
  for (const GroundOperator& op : g.operators) {
    EXPECT_TRUE(sorted_unique_vars(op.preconditions));
    EXPECT_TRUE(sorted_unique_vars(op.effects));
    EXPECT_FALSE(op.effects.empty());
    for (FactPair f : op.effects) {
      auto it = std::find_if(op.preconditions.begin(), op.preconditions.end(),
                             [&](FactPair p) { return p.var == f.var; });
      EXPECT_TRUE(it == op.preconditions.end() || it->value != f.value) << "a no-op effect";
    }
  }
  EXPECT_TRUE(sorted_unique_vars(g.goal));
}

}  // namespace flax::testing
