#include "ground/instances.hpp"

#include <algorithm>
#include <bit>
#include <utility>

#include "flax/names.hpp"

namespace flax::grounding {

std::vector<int32_t> rank_objects(const LiftedTask& task) {
  std::vector<ObjectId> by_name(task.num_objects());
  for (ObjectId o = 0; o < task.num_objects(); ++o) by_name[o] = o;
  std::sort(by_name.begin(), by_name.end(), [&](ObjectId a, ObjectId b) {
    return natural_less(task.object_names[a], task.object_names[b]);
  });
  std::vector<int32_t> rank(task.num_objects(), 0);
  for (size_t r = 0; r < by_name.size(); ++r) rank[by_name[r]] = static_cast<int32_t>(r);
  return rank;
}

// Sorting once, before anything else touches the instances, lets every later pass read memory
// sequentially. When the schema and the argument ranks fit in 64 bits the sort compares one
// packed key.
std::vector<int32_t> canonical_instance_order(const Exploration& explored, const LiftedTask& task,
                                              const std::vector<int32_t>& object_rank,
                                              const Deadline& deadline) {
  Poller poll(deadline);
  const Domain& domain = *task.domain;
  const int32_t n = explored.num_instances();
  auto args_of = [&](int32_t op) {
    return std::span<const ObjectId>(explored.args.data() + explored.args_begin[op],
                                     explored.args.data() + explored.args_begin[op + 1]);
  };
  const int rank_bits = std::max(
      1, static_cast<int>(std::bit_width(static_cast<unsigned>(std::max(1, task.num_objects())))));
  const int action_bits = std::max(
      1, static_cast<int>(std::bit_width(static_cast<unsigned>(domain.actions.size()))));
  size_t max_arity = 0;
  for (const ActionSchema& a : domain.actions) max_arity = std::max(max_arity, a.parameters.size());
  std::vector<int32_t> order(n);
  for (int32_t op = 0; op < n; ++op) order[op] = op;
  if (action_bits + rank_bits * static_cast<int>(max_arity) <= 64) {
    std::vector<std::pair<uint64_t, int32_t>> keyed(n);
    for (int32_t op = 0; op < n; ++op) {
      poll();
      uint64_t key = static_cast<uint64_t>(explored.action[op]);
      size_t k = 0;
      for (ObjectId o : args_of(op)) {
        key = (key << rank_bits) | static_cast<uint64_t>(object_rank[o]);
        ++k;
      }
      key <<= rank_bits * (max_arity - k);
      keyed[op] = {key, op};
    }
    std::sort(keyed.begin(), keyed.end(), [&](const auto& x, const auto& y) {
      poll();
      return x < y;
    });
    for (int32_t i = 0; i < n; ++i) order[i] = keyed[i].second;
  } else {
    std::sort(order.begin(), order.end(), [&](int32_t x, int32_t y) {
      poll();
      const ActionId ax = explored.action[x], ay = explored.action[y];
      if (ax != ay) return ax < ay;
      auto gx = args_of(x), gy = args_of(y);
      for (size_t k = 0; k < gx.size(); ++k) {
        if (gx[k] != gy[k]) return object_rank[gx[k]] < object_rank[gy[k]];
      }
      return false;
    });
  }
  return order;
}

ResolvedEffects resolve_effects(const Exploration& explored, const LiftedTask& task,
                                const Deadline& deadline) {
  Poller poll(deadline);
  const Domain& domain = *task.domain;
  auto fluent = [&](PredicateId p) { return explored.fluent_predicate[p] != 0; };
  ResolvedEffects out;
  const int32_t n = explored.num_instances();
  // Per schema: which fluent positive precondition (slot) each delete effect repeats, if any.
  std::vector<std::vector<int>> delete_slot(domain.actions.size());
  for (size_t a = 0; a < domain.actions.size(); ++a) {
    const ActionSchema& schema = domain.actions[a];
    std::vector<const Literal*> slots;
    for (const Literal& l : schema.precondition) {
      if (!l.negated && l.predicate != kEqualityPredicate && fluent(l.predicate)) {
        slots.push_back(&l);
      }
    }
    for (const Literal& d : schema.delete_effects) {
      int slot = -1;
      for (size_t s = 0; s < slots.size(); ++s) {
        if (slots[s]->predicate == d.predicate && slots[s]->args == d.args) {
          slot = static_cast<int>(s);
          break;
        }
      }
      delete_slot[a].push_back(slot);
    }
  }
  std::vector<ObjectId> scratch;
  for (int32_t op = 0; op < n; ++op) {
    poll();
    const ActionId a = explored.action[op];
    const ActionSchema& schema = domain.actions[a];
    const ObjectId* args = explored.args.data() + explored.args_begin[op];
    auto instantiate = [&](const Literal& l) {
      scratch.clear();
      for (const Term& t : l.args) {
        scratch.push_back(t.is_parameter() ? args[t.parameter_index()] : t.object_id());
      }
      return explored.atoms.find(l.predicate, scratch);
    };
    const int32_t* matched = explored.pre.data() + explored.pre_begin[op];
    std::span<const int32_t> adds(explored.add.data() + explored.add_begin[op],
                                  explored.add.data() + explored.add_begin[op + 1]);
    for (const Literal& l : schema.precondition) {
      if (!l.negated || l.predicate == kEqualityPredicate || !fluent(l.predicate)) continue;
      const int32_t id = instantiate(l);
      if (id >= 0) out.negative.values.push_back(id);  // an unreachable atom is never true
    }
    out.negative.close_row();
    for (size_t k = 0; k < schema.delete_effects.size(); ++k) {
      const int slot = delete_slot[a][k];
      const int32_t id = slot >= 0 ? matched[slot] : instantiate(schema.delete_effects[k]);
      if (id < 0) continue;
      if (std::find(adds.begin(), adds.end(), id) != adds.end()) continue;
      out.deletes.values.push_back(id);
    }
    out.deletes.close_row();
  }
  return out;
}

StaticAtoms find_static_atoms(const Exploration& explored, const Rows& deletes) {
  const int32_t num_atoms = explored.atoms.size();
  std::vector<uint8_t> deleted(num_atoms, 0);
  for (int32_t d : deletes.values) deleted[d] = 1;
  StaticAtoms out;
  out.always_true.assign(num_atoms, 0);
  for (int32_t a = 0; a < num_atoms; ++a) {
    const bool is_fluent = explored.fluent_predicate[explored.atoms.predicate(a)] != 0;
    if (!is_fluent || (explored.initially_true[a] && !deleted[a])) {
      out.always_true[a] = explored.initially_true[a];
      ++out.count;
    }
  }
  return out;
}

// One pass in canonical order writes every row of the final instances sequentially.
Instances canonical_instances(Exploration& explored, std::vector<int32_t> order,
                              ResolvedEffects effects, const StaticAtoms& statics,
                              const Deadline& deadline) {
  Poller poll(deadline);
  const std::vector<uint8_t>& static_true = statics.always_true;
  const int32_t n = explored.num_instances();
  auto append_clean = [&](Rows& target, std::span<const int32_t> source, bool drop_static) {
    const size_t start = target.values.size();
    for (int32_t a : source) {
      if (!drop_static || !static_true[a]) target.values.push_back(a);
    }
    // Rows are a handful of atoms: insertion sort, then drop repeats.
    int32_t* row = target.values.data() + start;
    const size_t size = target.values.size() - start;
    for (size_t i = 1; i < size; ++i) {
      const int32_t value = row[i];
      size_t j = i;
      for (; j > 0 && row[j - 1] > value; --j) row[j] = row[j - 1];
      row[j] = value;
    }
    size_t kept = 0;
    for (size_t i = 0; i < size; ++i) {
      if (kept == 0 || row[kept - 1] != row[i]) row[kept++] = row[i];
    }
    target.values.resize(start + kept);
    target.close_row();
  };
  auto reserve = [&](Rows& rows, size_t values) {
    rows.begin.reserve(static_cast<size_t>(n) + 1);
    rows.values.reserve(values);
  };
  Instances out;
  reserve(out.pre, explored.pre.size());
  reserve(out.adds, explored.add.size());
  reserve(out.deletes, effects.deletes.values.size());
  reserve(out.negative, effects.negative.values.size());
  out.args_begin.reserve(static_cast<size_t>(n) + 1);
  out.args.reserve(explored.args.size());
  out.action.resize(n);
  out.alive.assign(n, 1);
  for (int32_t i = 0; i < n; ++i) {
    poll();
    const int32_t op = order[i];
    out.action[i] = explored.action[op];
    out.args.insert(out.args.end(), explored.args.begin() + explored.args_begin[op],
                    explored.args.begin() + explored.args_begin[op + 1]);
    out.args_begin.push_back(static_cast<uint32_t>(out.args.size()));
    append_clean(out.pre,
                 {explored.pre.data() + explored.pre_begin[op],
                  explored.pre.data() + explored.pre_begin[op + 1]},
                 true);
    append_clean(out.negative, effects.negative.row(op), false);
    std::span<const int32_t> pre = out.pre.row(i);
    for (int32_t a : out.negative.row(i)) {
      if (static_true[a] || contains(pre, a)) out.alive[i] = 0;
    }
    append_clean(out.adds,
                 {explored.add.data() + explored.add_begin[op],
                  explored.add.data() + explored.add_begin[op + 1]},
                 true);
    append_clean(out.deletes, effects.deletes.row(op), false);
  }
  std::vector<ActionId>().swap(explored.action);
  std::vector<uint32_t>().swap(explored.args_begin);
  std::vector<ObjectId>().swap(explored.args);
  std::vector<int32_t>().swap(explored.pre);
  std::vector<uint32_t>().swap(explored.pre_begin);
  std::vector<int32_t>().swap(explored.add);
  std::vector<uint32_t>().swap(explored.add_begin);
  return out;
}

RelevantAtoms relevant_atoms(const Exploration& explored, const StaticAtoms& statics,
                             const std::vector<int32_t>& object_rank, const Deadline& deadline) {
  Poller poll(deadline);
  const AtomTable& atoms = explored.atoms;
  RelevantAtoms out;
  for (int32_t a = 0; a < atoms.size(); ++a) {
    if (explored.fluent_predicate[atoms.predicate(a)] && !statics.always_true[a]) {
      out.atoms.push_back(a);
    }
  }
  std::sort(out.atoms.begin(), out.atoms.end(), [&](int32_t x, int32_t y) {
    poll();
    if (atoms.predicate(x) != atoms.predicate(y)) return atoms.predicate(x) < atoms.predicate(y);
    auto ax = atoms.args(x), ay = atoms.args(y);
    for (size_t k = 0; k < ax.size() && k < ay.size(); ++k) {
      if (ax[k] != ay[k]) return object_rank[ax[k]] < object_rank[ay[k]];
    }
    return ax.size() < ay.size();
  });
  out.position.assign(atoms.size(), -1);
  for (size_t i = 0; i < out.atoms.size(); ++i) {
    out.position[out.atoms[i]] = static_cast<int32_t>(i);
  }
  return out;
}

}  // namespace flax::grounding
