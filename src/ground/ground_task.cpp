// ground(): relaxed reachability, static compilation, invariant-based finite-domain variables.
// docs/grounding.md explains the steps and how the result compares with Fast Downward's.
#include "flax/ground_task.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <queue>
#include <string_view>

#include "flax/errors.hpp"
#include "flax/names.hpp"
#include "ground/atom_table.hpp"
#include "ground/invariants.hpp"
#include "ground/reachability.hpp"

namespace flax {
namespace {

using grounding::AtomTable;
using grounding::Exploration;
using grounding::Invariant;

// Compressed rows: row r is values[begin[r] .. begin[r+1]).
struct Rows {
  std::vector<uint32_t> begin{0};
  std::vector<int32_t> values;
  std::span<const int32_t> row(size_t r) const {
    return {values.data() + begin[r], values.data() + begin[r + 1]};
  }
  void close_row() { begin.push_back(static_cast<uint32_t>(values.size())); }
  size_t size() const { return begin.size() - 1; }
};

// Rows indexed by atom: for every atom, the ops that list it in `source`.
Rows invert(const Rows& source, size_t num_atoms, const std::vector<uint8_t>& alive) {
  std::vector<uint32_t> count(num_atoms + 1, 0);
  for (size_t op = 0; op < source.size(); ++op) {
    if (!alive[op]) continue;
    for (int32_t atom : source.row(op)) ++count[atom + 1];
  }
  Rows rows;
  rows.begin.assign(num_atoms + 1, 0);
  for (size_t a = 0; a < num_atoms; ++a) rows.begin[a + 1] = rows.begin[a] + count[a + 1];
  rows.values.assign(rows.begin[num_atoms], 0);
  std::vector<uint32_t> fill(rows.begin.begin(), rows.begin.end() - 1);
  for (size_t op = 0; op < source.size(); ++op) {
    if (!alive[op]) continue;
    for (int32_t atom : source.row(op)) rows.values[fill[atom]++] = static_cast<int32_t>(op);
  }
  return rows;
}

bool contains(std::span<const int32_t> sorted, int32_t value) {
  return std::binary_search(sorted.begin(), sorted.end(), value);
}

class Grounder {
 public:
  Grounder(const LiftedTask& task, const Deadline& deadline)
      : task_(task), domain_(*task.domain), deadline_(deadline) {}

  void run(GroundingResult& result) {
    explored_ = grounding::explore(task_, deadline_);
    if (!check_relaxed_goal(result)) return;
    rank_objects();
    sort_instances();
    check_deadline();
    resolve_operators();
    find_static_atoms();
    if (!simplify_goal(result)) return;
    simplify_operators();
    order_atoms();
    check_deadline();
    prove_mutexes();
    check_deadline();
    prune_contradictions();
    if (!check_goal_mutexes(result)) return;
    choose_variables();
    check_deadline();
    encode(result);
    check_deadline();
  }

 private:
  void check_deadline() const {
    if (deadline_.expired()) throw grounding::TimeUp{};
  }

  bool fluent(PredicateId p) const { return explored_.fluent_predicate[p] != 0; }

  int32_t find_atom(const GroundAtom& atom) const {
    return explored_.atoms.find(atom.predicate, atom.args);
  }

  bool unsolvable(GroundingResult& result, const std::string& reason) {
    result.status = GroundingStatus::kUnsolvable;
    result.reason = reason;
    return false;
  }

  bool check_relaxed_goal(GroundingResult& result) {
    for (const GoalLiteral& goal : task_.goal) {
      const int32_t id = find_atom(goal.atom);
      const std::string name = task_.atom_string(goal.atom);
      if (!fluent(goal.atom.predicate)) {
        if (!goal.negated && id < 0) {
          return unsolvable(result, "goal atom " + name + " is static and false initially");
        }
        if (goal.negated && id >= 0) {
          return unsolvable(result, "goal (not " + name + ") but " + name + " is static and true");
        }
      } else if (!goal.negated && id < 0) {
        return unsolvable(result, "goal atom " + name + " is unreachable");
      }
    }
    return true;
  }

  // Deletes and negative preconditions of every reachable instance, now that the set of reachable
  // atoms is final. A deleted atom that is also added stays true (add after delete).
  void resolve_operators() {
    const int32_t n = explored_.num_instances();
    // Per schema: which fluent positive precondition (slot) each delete effect repeats, if any.
    std::vector<std::vector<int>> delete_slot(domain_.actions.size());
    for (size_t a = 0; a < domain_.actions.size(); ++a) {
      const ActionSchema& schema = domain_.actions[a];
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
      const ActionId a = explored_.action[op];
      const ActionSchema& schema = domain_.actions[a];
      const ObjectId* args = explored_.args.data() + explored_.args_begin[op];
      auto instantiate = [&](const Literal& l) {
        scratch.clear();
        for (const Term& t : l.args) {
          scratch.push_back(t.is_parameter() ? args[t.parameter_index()] : t.object_id());
        }
        return explored_.atoms.find(l.predicate, scratch);
      };
      const int32_t* matched = explored_.pre.data() + explored_.pre_begin[op];
      std::span<const int32_t> adds(explored_.add.data() + explored_.add_begin[op],
                                    explored_.add.data() + explored_.add_begin[op + 1]);
      for (const Literal& l : schema.precondition) {
        if (!l.negated || l.predicate == kEqualityPredicate || !fluent(l.predicate)) continue;
        const int32_t id = instantiate(l);
        if (id >= 0) negative_.values.push_back(id);  // an unreachable atom is never true
      }
      negative_.close_row();
      for (size_t k = 0; k < schema.delete_effects.size(); ++k) {
        const int slot = delete_slot[a][k];
        const int32_t id = slot >= 0 ? matched[slot] : instantiate(schema.delete_effects[k]);
        if (id < 0) continue;
        if (std::find(adds.begin(), adds.end(), id) != adds.end()) continue;
        deletes_.values.push_back(id);
      }
      deletes_.close_row();
    }
  }

  // A fluent atom that is true initially and deleted by no reachable operator is static too.
  void find_static_atoms() {
    const int32_t num_atoms = explored_.atoms.size();
    std::vector<uint8_t> deleted(num_atoms, 0);
    for (int32_t d : deletes_.values) deleted[d] = 1;
    static_true_.assign(num_atoms, 0);
    for (int32_t a = 0; a < num_atoms; ++a) {
      const bool is_fluent = fluent(explored_.atoms.predicate(a));
      if (!is_fluent || (explored_.initially_true[a] && !deleted[a])) {
        static_true_[a] = explored_.initially_true[a];
        ++static_atoms_;
      }
    }
  }

  bool simplify_goal(GroundingResult& result) {
    for (const GoalLiteral& goal : task_.goal) {
      if (!fluent(goal.atom.predicate)) continue;
      const int32_t id = find_atom(goal.atom);
      if (id < 0) continue;  // negated and unreachable: always satisfied
      if (static_true_[id]) {
        if (goal.negated) {
          return unsolvable(result, "goal (not " + task_.atom_string(goal.atom) + ") but " +
                                        task_.atom_string(goal.atom) + " is always true");
        }
        continue;
      }
      (goal.negated ? goal_negative_ : goal_positive_).push_back(id);
    }
    return true;
  }

  // Static atoms leave preconditions and effects; instances whose preconditions contradict
  // themselves die.
  // One pass in canonical order writes every row of the final operators sequentially (static
  // atoms removed, rows sorted and unique) and releases the exploration's rows.
  void simplify_operators() {
    const int32_t n = explored_.num_instances();
    auto append_clean = [&](Rows& target, std::span<const int32_t> source, bool drop_static) {
      const size_t start = target.values.size();
      for (int32_t a : source) {
        if (!drop_static || !static_true_[a]) target.values.push_back(a);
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
    Rows negative, deletes, args;
    reserve(pre_, explored_.pre.size());
    reserve(adds_, explored_.add.size());
    reserve(deletes, deletes_.values.size());
    reserve(negative, negative_.values.size());
    args.begin.reserve(static_cast<size_t>(n) + 1);
    args.values.reserve(explored_.args.size());
    std::vector<ActionId> actions(n);
    alive_.assign(n, 1);
    for (int32_t i = 0; i < n; ++i) {
      const int32_t op = order_[i];
      actions[i] = explored_.action[op];
      args.values.insert(args.values.end(), explored_.args.begin() + explored_.args_begin[op],
                         explored_.args.begin() + explored_.args_begin[op + 1]);
      args.close_row();
      append_clean(pre_,
                   {explored_.pre.data() + explored_.pre_begin[op],
                    explored_.pre.data() + explored_.pre_begin[op + 1]},
                   true);
      append_clean(negative, negative_.row(op), false);
      std::span<const int32_t> pre = pre_.row(i);
      for (int32_t a : negative.row(i)) {
        if (static_true_[a] || contains(pre, a)) alive_[i] = 0;
      }
      append_clean(adds_,
                   {explored_.add.data() + explored_.add_begin[op],
                    explored_.add.data() + explored_.add_begin[op + 1]},
                   true);
      append_clean(deletes, deletes_.row(op), false);
    }
    negative_ = std::move(negative);
    deletes_ = std::move(deletes);
    explored_.action = std::move(actions);
    explored_.args_begin = std::move(args.begin);
    explored_.args = std::move(args.values);
    std::vector<int32_t>().swap(explored_.pre);
    std::vector<uint32_t>().swap(explored_.pre_begin);
    std::vector<int32_t>().swap(explored_.add);
    std::vector<uint32_t>().swap(explored_.add_begin);
    std::vector<int32_t>().swap(order_);
  }

  void rank_objects() {
    std::vector<ObjectId> by_name(task_.num_objects());
    for (ObjectId o = 0; o < task_.num_objects(); ++o) by_name[o] = o;
    std::sort(by_name.begin(), by_name.end(), [&](ObjectId a, ObjectId b) {
      return natural_less(task_.object_names[a], task_.object_names[b]);
    });
    object_rank_.assign(task_.num_objects(), 0);
    for (size_t r = 0; r < by_name.size(); ++r) object_rank_[by_name[r]] = static_cast<int32_t>(r);
  }

  // Puts the instances in their final, canonical order (schema, then argument names) before
  // anything else touches them, so that every later pass reads memory sequentially. When the
  // schema and the argument ranks fit in 64 bits the sort compares one packed key.
  void sort_instances() {
    const int32_t n = explored_.num_instances();
    auto args_of = [&](int32_t op) {
      return std::span<const ObjectId>(explored_.args.data() + explored_.args_begin[op],
                                       explored_.args.data() + explored_.args_begin[op + 1]);
    };
    const int rank_bits = std::max(
        1,
        static_cast<int>(std::bit_width(static_cast<unsigned>(std::max(1, task_.num_objects())))));
    const int action_bits = std::max(
        1, static_cast<int>(std::bit_width(static_cast<unsigned>(domain_.actions.size()))));
    size_t max_arity = 0;
    for (const ActionSchema& a : domain_.actions)
      max_arity = std::max(max_arity, a.parameters.size());
    std::vector<int32_t> order(n);
    for (int32_t op = 0; op < n; ++op) order[op] = op;
    if (action_bits + rank_bits * static_cast<int>(max_arity) <= 64) {
      std::vector<std::pair<uint64_t, int32_t>> keyed(n);
      for (int32_t op = 0; op < n; ++op) {
        uint64_t key = static_cast<uint64_t>(explored_.action[op]);
        size_t k = 0;
        for (ObjectId o : args_of(op)) {
          key = (key << rank_bits) | static_cast<uint64_t>(object_rank_[o]);
          ++k;
        }
        key <<= rank_bits * (max_arity - k);
        keyed[op] = {key, op};
      }
      std::sort(keyed.begin(), keyed.end());
      for (int32_t i = 0; i < n; ++i) order[i] = keyed[i].second;
    } else {
      std::sort(order.begin(), order.end(), [&](int32_t x, int32_t y) {
        const ActionId ax = explored_.action[x], ay = explored_.action[y];
        if (ax != ay) return ax < ay;
        auto gx = args_of(x), gy = args_of(y);
        for (size_t k = 0; k < gx.size(); ++k) {
          if (gx[k] != gy[k]) return object_rank_[gx[k]] < object_rank_[gy[k]];
        }
        return false;
      });
    }
    order_ = std::move(order);
  }

  // The relevant atoms (reachable, fluent, not static) in canonical order: by predicate, then
  // by argument names, so that the order does not depend on the order of the input.
  void order_atoms() {
    const AtomTable& atoms = explored_.atoms;
    for (int32_t a = 0; a < atoms.size(); ++a) {
      if (fluent(atoms.predicate(a)) && !static_true_[a]) relevant_.push_back(a);
    }
    std::sort(relevant_.begin(), relevant_.end(), [&](int32_t x, int32_t y) {
      if (atoms.predicate(x) != atoms.predicate(y)) return atoms.predicate(x) < atoms.predicate(y);
      auto ax = atoms.args(x), ay = atoms.args(y);
      for (size_t k = 0; k < ax.size() && k < ay.size(); ++k) {
        if (ax[k] != ay[k]) return object_rank_[ax[k]] < object_rank_[ay[k]];
      }
      return ax.size() < ay.size();
    });
    canonical_.assign(atoms.size(), -1);
    for (size_t i = 0; i < relevant_.size(); ++i)
      canonical_[relevant_[i]] = static_cast<int32_t>(i);
    adders_ = invert(adds_, atoms.size(), alive_);
    deleters_ = invert(deletes_, atoms.size(), alive_);
  }

  // Instantiates the lifted invariants on the relevant atoms and keeps each instance that an
  // induction over the reachable operators proves: at most one atom true initially, and every
  // operator that makes one atom of it true (that was not a precondition) deletes another one
  // that it requires, and never makes two true.
  void prove_mutexes() {
    const std::vector<Invariant> invariants =
        grounding::synthesize_invariants(domain_, explored_.fluent_predicate, deadline_);
    const AtomTable& atoms = explored_.atoms;
    std::vector<int32_t> instance_of(atoms.size(), -1);
    std::vector<std::vector<int32_t>> instances;
    std::vector<ObjectId> key;
    for (size_t i = 0; i < invariants.size(); ++i) {
      const Invariant& invariant = invariants[i];
      AtomTable keys;
      std::vector<std::vector<int32_t>> members;
      std::vector<int32_t> touched;
      for (int32_t a : relevant_) {
        const PredicateId p = atoms.predicate(a);
        const grounding::InvariantPart* part = nullptr;
        for (const auto& candidate : invariant.parts) {
          if (candidate.predicate == p) part = &candidate;
        }
        if (part == nullptr) continue;
        key.clear();
        auto args = atoms.args(a);
        for (int position : part->fixed) key.push_back(args[position]);
        auto [id, inserted] = keys.insert(0, key);
        if (inserted) members.emplace_back();
        members[id].push_back(a);
        instance_of[a] = id;
        touched.push_back(a);
      }
      for (size_t id = 0; id < members.size(); ++id) {
        if (members[id].size() < 2) continue;
        if (instance_holds(members[id], static_cast<int32_t>(id), instance_of)) {
          instances.push_back(std::move(members[id]));
        }
      }
      for (int32_t a : touched) instance_of[a] = -1;
      check_deadline();
    }
    for (auto& members : instances) {
      std::sort(members.begin(), members.end(),
                [&](int32_t x, int32_t y) { return canonical_[x] < canonical_[y]; });
    }
    std::sort(instances.begin(), instances.end(), [&](const auto& x, const auto& y) {
      return std::lexicographical_compare(
          x.begin(), x.end(), y.begin(), y.end(),
          [&](int32_t a, int32_t b) { return canonical_[a] < canonical_[b]; });
    });
    instances.erase(std::unique(instances.begin(), instances.end()), instances.end());
    mutexes_ = std::move(instances);
    mutexes_of_atom_.assign(atoms.size(), {});
    for (size_t m = 0; m < mutexes_.size(); ++m) {
      for (int32_t a : mutexes_[m]) mutexes_of_atom_[a].push_back(static_cast<int32_t>(m));
    }
  }

  bool instance_holds(const std::vector<int32_t>& members, int32_t id,
                      const std::vector<int32_t>& instance_of) const {
    int initially = 0;
    for (int32_t a : members) initially += explored_.initially_true[a];
    if (initially > 1) return false;
    for (int32_t a : members) {
      for (int32_t op : adders_.row(a)) {
        std::span<const int32_t> pre = pre_.row(op);
        int fresh = 0;
        for (int32_t b : adds_.row(op)) {
          if (instance_of[b] == id && !contains(pre, b)) ++fresh;
        }
        if (fresh == 0) continue;
        if (fresh > 1) return false;
        bool balanced = false;
        for (int32_t d : deletes_.row(op)) {
          if (instance_of[d] == id && contains(pre, d)) {
            balanced = true;
            break;
          }
        }
        if (!balanced) return false;
      }
    }
    return true;
  }

  // An operator that requires two atoms of one mutex group can never apply.
  void prune_contradictions() {
    std::vector<int32_t> seen_by(mutexes_.size(), -1);
    for (size_t op = 0; op < alive_.size(); ++op) {
      if (!alive_[op]) continue;
      std::span<const int32_t> pre = pre_.row(op);
      if (pre.size() < 2) continue;
      for (int32_t a : pre) {
        for (int32_t m : mutexes_of_atom_[a]) {
          if (seen_by[m] == static_cast<int32_t>(op)) alive_[op] = 0;
          seen_by[m] = static_cast<int32_t>(op);
        }
      }
    }
  }

  bool check_goal_mutexes(GroundingResult& result) {
    for (size_t i = 0; i < goal_positive_.size(); ++i) {
      for (size_t j = i + 1; j < goal_positive_.size(); ++j) {
        const auto& gi = mutexes_of_atom_[goal_positive_[i]];
        const auto& gj = mutexes_of_atom_[goal_positive_[j]];
        for (int32_t m : gi) {
          if (std::find(gj.begin(), gj.end(), m) == gj.end()) continue;
          return unsolvable(result, "goal atoms " + atom_name(goal_positive_[i]) + " and " +
                                        atom_name(goal_positive_[j]) + " are mutually exclusive");
        }
      }
      for (int32_t n : goal_negative_) {
        if (n == goal_positive_[i]) {
          return unsolvable(result, "goal requires " + atom_name(n) + " and its negation");
        }
      }
    }
    return true;
  }

  std::string atom_name(int32_t a) const { return task_.atom_string(explored_.atoms.atom(a)); }

  // Drops from `members` (in place) every atom whose deletion could not be expressed without a
  // conditional effect: an operator deletes it without requiring it, and neither requires nor
  // adds another member.
  void keep_expressible(std::vector<int32_t>& members, std::vector<uint32_t>& mark,
                        uint32_t& stamp) const {
    bool changed = true;
    while (changed && members.size() >= 2) {
      changed = false;
      ++stamp;
      for (int32_t a : members) mark[a] = stamp;
      for (size_t i = 0; i < members.size();) {
        const int32_t d = members[i];
        bool expressible = true;
        for (int32_t op : deleters_.row(d)) {
          if (!alive_[op] || contains(pre_.row(op), d)) continue;
          bool determined = false;
          for (int32_t b : adds_.row(op)) determined = determined || mark[b] == stamp;
          for (int32_t b : pre_.row(op)) determined = determined || mark[b] == stamp;
          if (!determined) {
            expressible = false;
            break;
          }
        }
        if (expressible) {
          ++i;
          continue;
        }
        mark[d] = 0;
        members.erase(members.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
      }
    }
  }

  // Greedy cover: the largest group (counting atoms not yet covered) becomes a variable, as in
  // Fast Downward's translator; atoms left over, and atoms that occur negated, get binary
  // variables.
  void choose_variables() {
    const size_t num_atoms = explored_.atoms.size();
    std::vector<uint8_t> binary_only(num_atoms, 0);
    for (size_t op = 0; op < alive_.size(); ++op) {
      if (!alive_[op]) continue;
      for (int32_t a : negative_.row(op)) binary_only[a] = 1;
    }
    for (int32_t a : goal_negative_) binary_only[a] = 1;
    std::vector<uint8_t> covered(num_atoms, 0);
    std::vector<uint32_t> mark(num_atoms, 0);
    uint32_t stamp = 0;
    std::vector<std::vector<int32_t>> current = mutexes_;
    // (uncovered size, -index): larger groups first, earlier (canonical) groups on ties.
    std::priority_queue<std::pair<size_t, int64_t>> queue;
    for (size_t m = 0; m < current.size(); ++m) {
      queue.emplace(current[m].size(), -static_cast<int64_t>(m));
    }
    while (!queue.empty()) {
      auto [size, negative_index] = queue.top();
      queue.pop();
      std::vector<int32_t>& members = current[static_cast<size_t>(-negative_index)];
      std::erase_if(members, [&](int32_t a) { return covered[a] || binary_only[a]; });
      keep_expressible(members, mark, stamp);
      if (members.size() < 2) continue;
      if (members.size() < size) {
        queue.emplace(members.size(), negative_index);
        continue;
      }
      for (int32_t a : members) covered[a] = 1;
      variable_atoms_.push_back(members);
    }
    for (int32_t a : relevant_) {
      if (!covered[a]) variable_atoms_.push_back({a});
    }
    std::sort(variable_atoms_.begin(), variable_atoms_.end(),
              [&](const auto& x, const auto& y) { return canonical_[x[0]] < canonical_[y[0]]; });
  }

  void encode(GroundingResult& result) {
    GroundTask& out = result.task;
    const size_t num_atoms = explored_.atoms.size();
    out.atoms.reserve(relevant_.size());
    for (int32_t a : relevant_) out.atoms.push_back(explored_.atoms.atom(a));
    std::vector<FactPair> fact_of(num_atoms, FactPair{-1, -1});
    std::vector<uint8_t> is_binary;
    for (size_t v = 0; v < variable_atoms_.size(); ++v) {
      for (size_t i = 0; i < variable_atoms_[v].size(); ++i) {
        fact_of[variable_atoms_[v][i]] = {static_cast<int32_t>(v), static_cast<int32_t>(i)};
      }
      is_binary.push_back(variable_atoms_[v].size() == 1);
    }
    const size_t num_vars = variable_atoms_.size();
    std::vector<uint8_t> none_used(num_vars, 0);
    std::vector<int32_t> none_value(num_vars);
    for (size_t v = 0; v < num_vars; ++v) {
      none_value[v] = static_cast<int32_t>(variable_atoms_[v].size());
    }

    out.initial_state.assign(num_vars, 0);
    for (size_t v = 0; v < num_vars; ++v) {
      int32_t value = none_value[v];
      for (size_t i = 0; i < variable_atoms_[v].size(); ++i) {
        if (explored_.initially_true[variable_atoms_[v][i]]) value = static_cast<int32_t>(i);
      }
      out.initial_state[v] = value;
      if (value == none_value[v]) none_used[v] = 1;
    }

    // Instances are already in canonical order (sort_instances).
    auto args_of = [&](int32_t op) {
      return std::span<const ObjectId>(explored_.args.data() + explored_.args_begin[op],
                                       explored_.args.data() + explored_.args_begin[op + 1]);
    };
    std::vector<int32_t> order;
    for (size_t op = 0; op < alive_.size(); ++op) {
      if (alive_[op]) order.push_back(static_cast<int32_t>(op));
    }
    out.operators.reserve(order.size());
    out.unit_cost = true;
    std::vector<int32_t> pre_value(num_vars, -1);
    std::vector<int32_t> eff_value(num_vars, -1);
    std::vector<int32_t> touched;
    std::vector<FactPair> pre_facts, eff_facts;
    for (size_t position = 0; position < order.size(); ++position) {
      const int32_t op = order[position];
      if ((position & 4095) == 0) check_deadline();
      bool applicable = true;
      touched.clear();
      auto set_pre = [&](FactPair f) {
        if (pre_value[f.var] >= 0 && pre_value[f.var] != f.value) applicable = false;
        if (pre_value[f.var] < 0 && eff_value[f.var] < 0) touched.push_back(f.var);
        pre_value[f.var] = f.value;
      };
      for (int32_t a : pre_.row(op)) set_pre(fact_of[a]);
      for (int32_t a : negative_.row(op)) set_pre({fact_of[a].var, none_value[fact_of[a].var]});
      bool conflicting_adds = false;
      for (int32_t a : adds_.row(op)) {
        const FactPair f = fact_of[a];
        if (eff_value[f.var] >= 0 && eff_value[f.var] != f.value) conflicting_adds = true;
        if (pre_value[f.var] < 0 && eff_value[f.var] < 0) touched.push_back(f.var);
        eff_value[f.var] = f.value;
      }
      for (int32_t a : deletes_.row(op)) {
        const FactPair f = fact_of[a];
        if (eff_value[f.var] >= 0) continue;  // another atom of the variable becomes true
        if (is_binary[f.var] || pre_value[f.var] == f.value) {
          if (pre_value[f.var] < 0) touched.push_back(f.var);
          eff_value[f.var] = none_value[f.var];
        } else if (pre_value[f.var] < 0) {
          throw FlaxError(ExitCode::kInternal,
                          "grounding: delete of " + atom_name(a) + " needs a conditional effect");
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
      ground_op.action = explored_.action[op];
      auto args = args_of(op);
      ground_op.args.assign(args.begin(), args.end());
      ground_op.preconditions.assign(pre_facts.begin(), pre_facts.end());
      ground_op.effects.assign(eff_facts.begin(), eff_facts.end());
      ground_op.cost =
          task_.uses_action_costs() ? task_.action_cost(ground_op.action, ground_op.args) : 1;
      if (ground_op.cost != 1) out.unit_cost = false;
    }

    // Goal.
    std::vector<FactPair> goal;
    for (int32_t a : goal_positive_) goal.push_back(fact_of[a]);
    for (int32_t a : goal_negative_) {
      goal.push_back({fact_of[a].var, none_value[fact_of[a].var]});
      none_used[fact_of[a].var] = 1;
    }
    std::sort(goal.begin(), goal.end());
    goal.erase(std::unique(goal.begin(), goal.end()), goal.end());
    for (size_t i = 1; i < goal.size(); ++i) {
      if (goal[i].var == goal[i - 1].var) {
        unsolvable(result, "the goal requires two values of one variable");
        result.task = GroundTask();
        return;
      }
    }
    out.goal = std::move(goal);

    out.variables.resize(num_vars);
    for (size_t v = 0; v < num_vars; ++v) {
      for (int32_t a : variable_atoms_[v]) out.variables[v].value_atoms.push_back(canonical_[a]);
      if (none_used[v] || is_binary[v]) out.variables[v].value_atoms.push_back(-1);
    }

    out.atom_facts.assign(relevant_.size(), FactPair{-1, -1});
    for (size_t i = 0; i < relevant_.size(); ++i) out.atom_facts[i] = fact_of[relevant_[i]];
    for (const auto& members : mutexes_) {
      std::vector<FactPair> group;
      for (int32_t a : members) group.push_back(fact_of[a]);
      std::sort(group.begin(), group.end());
      out.mutex_groups.push_back(std::move(group));
    }

    GroundingStats& stats = result.stats;
    stats.reachable_atoms = static_cast<int64_t>(relevant_.size());
    stats.static_atoms = static_atoms_;
    stats.operators = out.num_operators();
    stats.variables = out.num_variables();
    std::vector<int> widths;
    for (const GroundVariable& var : out.variables) {
      if (var.domain_size() > 2) ++stats.mutex_groups;
      const int bits =
          var.domain_size() <= 1 ? 0 : std::bit_width(static_cast<unsigned>(var.domain_size() - 1));
      if (bits > 0) widths.push_back(bits);
    }
    stats.state_bytes = packed_state_bytes(widths);
  }

  // First-fit decreasing into 64-bit words; a variable never straddles two words.
  static int64_t packed_state_bytes(std::vector<int> widths) {
    std::sort(widths.rbegin(), widths.rend());
    std::vector<int> free_bits;
    for (int w : widths) {
      bool placed = false;
      for (int& f : free_bits) {
        if (f >= w) {
          f -= w;
          placed = true;
          break;
        }
      }
      if (!placed) free_bits.push_back(64 - w);
    }
    return static_cast<int64_t>(free_bits.size()) * 8;
  }

  const LiftedTask& task_;
  const Domain& domain_;
  const Deadline& deadline_;
  Exploration explored_;
  std::vector<uint8_t> alive_;
  std::vector<int32_t> order_;  // canonical position -> discovery index
  Rows pre_, negative_, adds_, deletes_;
  Rows adders_, deleters_;
  std::vector<uint8_t> static_true_;
  int64_t static_atoms_ = 0;
  std::vector<int32_t> goal_positive_, goal_negative_;
  std::vector<int32_t> object_rank_;
  std::vector<int32_t> relevant_;   // canonical order
  std::vector<int32_t> canonical_;  // atom -> index in relevant_, or -1
  std::vector<std::vector<int32_t>> mutexes_;
  std::vector<std::vector<int32_t>> mutexes_of_atom_;
  std::vector<std::vector<int32_t>> variable_atoms_;
};

}  // namespace

GroundingResult ground(const LiftedTask& task, const Deadline& deadline) {
  const auto start = std::chrono::steady_clock::now();
  GroundingResult result;
  try {
    Grounder grounder(task, deadline);
    grounder.run(result);
  } catch (const grounding::TimeUp&) {
    result = GroundingResult();
    result.status = GroundingStatus::kTimeLimit;
    result.reason = "the deadline expired while grounding";
  }
  if (result.status != GroundingStatus::kOk) result.task = GroundTask();
  result.stats.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::string operator_name(const GroundOperator& op, const LiftedTask& task) {
  std::string name = "(" + task.domain->actions.at(op.action).name;
  for (ObjectId o : op.args) {
    name += ' ';
    name += task.object_names.at(o);
  }
  name += ')';
  return name;
}

}  // namespace flax
