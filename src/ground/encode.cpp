#include "ground/encode.hpp"

#include <algorithm>
#include <utility>

#include "base/state_packing.hpp"
#include "flax/errors.hpp"
#include "flax/work_meter.hpp"

namespace flax::grounding {

std::optional<std::string> encode(const EncodingInput& in, const Deadline& deadline,
                                  GroundTask& out, GroundingStats& stats) {
  const size_t num_atoms = in.explored.atoms.size();
  out.atoms.reserve(in.relevant.atoms.size());
  for (int32_t a : in.relevant.atoms) out.atoms.push_back(in.explored.atoms.atom(a));
  std::vector<FactPair> fact_of(num_atoms, FactPair{-1, -1});
  std::vector<uint8_t> is_binary;
  for (size_t v = 0; v < in.variable_atoms.size(); ++v) {
    for (size_t i = 0; i < in.variable_atoms[v].size(); ++i) {
      fact_of[in.variable_atoms[v][i]] = {static_cast<int32_t>(v), static_cast<int32_t>(i)};
    }
    is_binary.push_back(in.variable_atoms[v].size() == 1);
  }
  const size_t num_vars = in.variable_atoms.size();
  std::vector<uint8_t> none_used(num_vars, 0);
  std::vector<int32_t> none_value(num_vars);
  for (size_t v = 0; v < num_vars; ++v) {
    none_value[v] = static_cast<int32_t>(in.variable_atoms[v].size());
  }

  out.initial_state.assign(num_vars, 0);
  for (size_t v = 0; v < num_vars; ++v) {
    int32_t value = none_value[v];
    for (size_t i = 0; i < in.variable_atoms[v].size(); ++i) {
      if (in.explored.initially_true[in.variable_atoms[v][i]]) value = static_cast<int32_t>(i);
    }
    out.initial_state[v] = value;
    if (value == none_value[v]) none_used[v] = 1;
  }

  // Instances are already in canonical order (canonical_instances).
  std::vector<int32_t> order;
  for (size_t op = 0; op < in.instances.alive.size(); ++op) {
    if (in.instances.alive[op]) order.push_back(static_cast<int32_t>(op));
  }
  out.operators.reserve(order.size());
  out.unit_cost = true;
  std::vector<int32_t> pre_value(num_vars, -1);
  std::vector<int32_t> eff_value(num_vars, -1);
  std::vector<int32_t> touched;
  std::vector<FactPair> pre_facts, eff_facts;
  for (size_t position = 0; position < order.size(); ++position) {
    const int32_t op = order[position];
    if ((position & 4095) == 0 && (count_work(4096), deadline.expired())) throw TimeUp{};
    bool applicable = true;
    touched.clear();
    auto set_pre = [&](FactPair f) {
      if (pre_value[f.var] >= 0 && pre_value[f.var] != f.value) applicable = false;
      if (pre_value[f.var] < 0 && eff_value[f.var] < 0) touched.push_back(f.var);
      pre_value[f.var] = f.value;
    };
    for (int32_t a : in.instances.pre.row(op)) set_pre(fact_of[a]);
    for (int32_t a : in.instances.negative.row(op)) {
      set_pre({fact_of[a].var, none_value[fact_of[a].var]});
    }
    bool conflicting_adds = false;
    for (int32_t a : in.instances.adds.row(op)) {
      const FactPair f = fact_of[a];
      if (eff_value[f.var] >= 0 && eff_value[f.var] != f.value) conflicting_adds = true;
      if (pre_value[f.var] < 0 && eff_value[f.var] < 0) touched.push_back(f.var);
      eff_value[f.var] = f.value;
    }
    for (int32_t a : in.instances.deletes.row(op)) {
      const FactPair f = fact_of[a];
      if (eff_value[f.var] >= 0) continue;  // another atom of the variable becomes true
      if (is_binary[f.var] || pre_value[f.var] == f.value) {
        if (pre_value[f.var] < 0) touched.push_back(f.var);
        eff_value[f.var] = none_value[f.var];
      } else if (pre_value[f.var] < 0) {
        throw FlaxError(ExitCode::kInternal,
                        "grounding: delete of " + in.task.atom_string(in.explored.atoms.atom(a)) +
                            " needs a conditional effect");
      }  // else the variable holds another value, so the atom is already false
    }
    pre_facts.clear();
    eff_facts.clear();
    if (applicable && !conflicting_adds) {
      std::sort(touched.begin(), touched.end());
      for (int32_t v : touched) {
        if (pre_value[v] >= 0) pre_facts.push_back({v, pre_value[v]});
        if (eff_value[v] >= 0 && eff_value[v] != pre_value[v]) {
          eff_facts.push_back({v, eff_value[v]});
        }
      }
    }
    for (int32_t v : touched) pre_value[v] = eff_value[v] = -1;
    if (eff_facts.empty()) continue;  // never applicable, or changes nothing
    for (const FactPair& f : eff_facts) {
      if (f.value == none_value[f.var]) none_used[f.var] = 1;
    }
    for (const FactPair& f : pre_facts) {
      if (f.value == none_value[f.var]) none_used[f.var] = 1;
    }
    GroundOperator& ground_op = out.operators.emplace_back();
    ground_op.action = in.instances.action[op];
    auto args = in.instances.args_of(op);
    ground_op.args.assign(args.begin(), args.end());
    ground_op.preconditions.assign(pre_facts.begin(), pre_facts.end());
    ground_op.effects.assign(eff_facts.begin(), eff_facts.end());
    ground_op.cost =
        in.task.uses_action_costs() ? in.task.action_cost(ground_op.action, ground_op.args) : 1;
    if (ground_op.cost != 1) out.unit_cost = false;
  }

  // Goal.
  std::vector<FactPair> goal;
  for (int32_t a : in.goal.positive) goal.push_back(fact_of[a]);
  for (int32_t a : in.goal.negative) {
    goal.push_back({fact_of[a].var, none_value[fact_of[a].var]});
    none_used[fact_of[a].var] = 1;
  }
  std::sort(goal.begin(), goal.end());
  goal.erase(std::unique(goal.begin(), goal.end()), goal.end());
  for (size_t i = 1; i < goal.size(); ++i) {
    if (goal[i].var == goal[i - 1].var) {
      return "the goal requires two values of one variable";
    }
  }
  out.goal = std::move(goal);

  out.variables.resize(num_vars);
  for (size_t v = 0; v < num_vars; ++v) {
    for (int32_t a : in.variable_atoms[v]) {
      out.variables[v].value_atoms.push_back(in.relevant.position[a]);
    }
    if (none_used[v] || is_binary[v]) out.variables[v].value_atoms.push_back(-1);
  }

  out.atom_facts.assign(in.relevant.atoms.size(), FactPair{-1, -1});
  for (size_t i = 0; i < in.relevant.atoms.size(); ++i) {
    out.atom_facts[i] = fact_of[in.relevant.atoms[i]];
  }
  for (const auto& members : in.mutexes.groups) {
    std::vector<FactPair> group;
    for (int32_t a : members) group.push_back(fact_of[a]);
    std::sort(group.begin(), group.end());
    out.mutex_groups.push_back(std::move(group));
  }

  stats.reachable_atoms = static_cast<int64_t>(in.relevant.atoms.size());
  stats.static_atoms = in.static_atoms;
  stats.operators = out.num_operators();
  stats.variables = out.num_variables();
  std::vector<int> domain_sizes;
  for (const GroundVariable& var : out.variables) {
    if (var.domain_size() > 2) ++stats.mutex_groups;
    domain_sizes.push_back(var.domain_size());
  }
  stats.state_bytes = base::pack_variables(domain_sizes).bytes_per_state();
  return std::nullopt;
}

}  // namespace flax::grounding
