#include "ground/reachability.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <queue>

#include "flax/work_meter.hpp"

namespace flax::grounding {
namespace {

struct CompiledLiteral {
  PredicateId predicate = 0;
  std::vector<Term> args;
  bool fluent = false;
  int record_slot = -1;  // position among the fluent positive literals
};

// A test that needs no atom of its own: a negative static literal, `=` or `not =`. It is checked
// as soon as its last parameter is bound (`kind` and the index into the schema's list).
enum class FilterKind : uint8_t { kNegativeStatic, kEqual, kNotEqual };
struct Filter {
  FilterKind kind = FilterKind::kEqual;
  int index = 0;
};

struct CompiledSchema {
  ActionId id = 0;
  int num_parameters = 0;
  std::vector<CompiledLiteral> positive;
  std::vector<CompiledLiteral> negative_static;
  std::vector<std::pair<Term, Term>> equal;
  std::vector<std::pair<Term, Term>> not_equal;
  std::vector<std::vector<ObjectId>> parameter_objects;  // per parameter
  std::vector<std::vector<uint8_t>> parameter_allows;    // per parameter, per object
  std::vector<std::vector<Filter>> filters_of;           // per parameter: the filters naming it
  std::vector<Filter> constant_filters;                  // filters naming no parameter
  std::vector<int> free_parameters;  // in no positive literal; smallest type first
  int num_fluent_positive = 0;
};

class Explorer {
 public:
  Explorer(const LiftedTask& task, const Deadline& deadline) : task_(task), deadline_(deadline) {}

  Exploration run() {
    prepare();
    for (int32_t next = 0; next < result_.atoms.size(); ++next) {
      const PredicateId predicate = result_.atoms.predicate(next);
      if (!result_.fluent_predicate[predicate]) continue;
      if ((next & 255) == 0 && (count_work(256), deadline_.expired())) throw TimeUp{};
      process(next);
    }
    return std::move(result_);
  }

  // run()'s complete exploration keeping no action instance (only the atoms they add), which
  // stops as soon as every positive goal atom has been interned: whether the goal is reachable
  // in the delete relaxation. Its memory is the atom table's, so it completes where the
  // instances would not fit (issue 19: a capped round reached no goal).
  bool goal_reachable() {
    keep_instances_ = false;
    prepare();
    std::vector<GroundAtom> goal;
    for (const GoalLiteral& literal : task_.goal) {
      if (!literal.negated) goal.push_back(literal.atom);
    }
    size_t found = 0;
    auto all_found = [&] {
      while (found < goal.size() &&
             result_.atoms.find(goal[found].predicate, goal[found].args) >= 0) {
        ++found;
      }
      return found == goal.size();
    };
    if (all_found()) return true;
    for (int32_t next = 0; next < result_.atoms.size(); ++next) {
      const PredicateId predicate = result_.atoms.predicate(next);
      if (!result_.fluent_predicate[predicate]) continue;
      if ((next & 255) == 0) {
        if ((count_work(256), deadline_.expired())) throw TimeUp{};
        if (all_found()) return true;
      }
      process(next);
    }
    return all_found();
  }

  // Knuth's generalisation of Dijkstra over the atoms: an instance costs at least as much as its
  // dearest precondition, so an atom's cost is final when it is popped, and the instances found
  // up to any popped cost are a prefix of the discovery order (their atoms a prefix of the ids).
  Exploration run_bounded(const ExploreLimits& limits, ExploreOutcome& outcome) {
    bounded_ = true;
    if (limits.preferred != nullptr && limits.off_focus_penalty > 0 &&
        static_cast<int>(limits.preferred->size()) == task_.num_objects()) {
      preferred_ = limits.preferred;
      off_focus_penalty_ = limits.off_focus_penalty;
    }
    prepare();
    std::vector<GroundAtom> goal;
    for (const GoalLiteral& literal : task_.goal) {
      if (!literal.negated) goal.push_back(literal.atom);
    }
    size_t goal_found = 0;
    std::vector<int32_t> goal_ids;
    int64_t bound = -1;
    bool cut = false;
    int32_t cut_instances = 0;
    int32_t cut_atoms = 0;
    uint64_t popped = 0;
    outcome = ExploreOutcome();
    while (!queue_.empty()) {
      const auto [cost, id] = queue_.top();
      if (processed_[id] || cost != cost_[id]) {
        queue_.pop();
        continue;
      }
      if (bound < 0) {
        while (goal_found < goal.size()) {
          const int32_t g = result_.atoms.find(goal[goal_found].predicate, goal[goal_found].args);
          if (g < 0) break;
          goal_ids.push_back(g);
          ++goal_found;
        }
        // Every instance still to come costs more than `cost`, so an atom costing at most
        // cost + 1 has its final cost: the goal's cost is taken once all of its atoms have theirs
        // (the exact h^add, whatever order the joins found the atoms in).
        const int64_t final_below = cost + 1;  // (a structured binding: not captured, for clang)
        if (goal_found == goal.size() &&
            std::all_of(goal_ids.begin(), goal_ids.end(),
                        [&](int32_t g) { return cost_[g] <= final_below; })) {
          int64_t goal_cost = 0;
          for (int32_t g : goal_ids) goal_cost += cost_[g];
          outcome.goal_cost = goal_cost;
          // A goal of cost 0 still gets a bound that grows with the factor, so that rounds of
          // growing factors always end with a complete exploration.
          if (preferred_ != nullptr) {
            bound = focused_bound(goal_ids, limits.bound_factor);
            outcome.goal_cost = goal_cost & kBaseMask;
          } else {
            const double scaled = static_cast<double>(std::max<int64_t>(goal_cost, 1)) *
                                  std::max(0.0, limits.bound_factor);
            bound = scaled >= 9e18 ? std::numeric_limits<int64_t>::max()
                                   : static_cast<int64_t>(std::ceil(scaled));
          }
          outcome.cost_bound = bound;
        }
      }
      if (bound >= 0 && cost > bound && !cut) {
        cut = true;
        cut_instances = result_.num_instances();
        cut_atoms = result_.atoms.size();
        if (limits.full_below <= 0) break;
      }
      if (cut && result_.num_instances() > limits.full_below) break;
      // The instance cap (a memory cap): the instances found so far, with the atoms interned so
      // far, are closed under each other (every precondition was interned before its instance,
      // every add effect while it was emitted), so they are a sub-task too, of the cheapest
      // instances; the goal may lie beyond it.
      if (!cut && limits.max_instances > 0 && result_.num_instances() > limits.max_instances) {
        cut = true;
        outcome.capped = true;
        cut_instances = result_.num_instances();
        cut_atoms = result_.atoms.size();
        break;
      }
      queue_.pop();
      if ((++popped & 255) == 0 && (count_work(256), deadline_.expired())) throw TimeUp{};
      process(id);
    }
    outcome.instances_seen = result_.num_instances();
    outcome.complete = queue_.empty();
    if (!outcome.complete) truncate(cut_instances, cut_atoms);
    if (outcome.complete) outcome.cost_bound = -1;
    return std::move(result_);
  }

 private:
  void process(int32_t atom) {
    mark_processed(atom);
    for (auto [schema_index, literal_index] : triggers_[result_.atoms.predicate(atom)]) {
      execute(schemas_[schema_index], literal_index, atom);
    }
  }

  // Keeps the first `instances` instances and the first `atoms` atoms, which are closed under
  // those instances (see run_bounded()).
  void truncate(int32_t instances, int32_t atoms) {
    Exploration& e = result_;
    e.action.resize(instances);
    e.args.resize(e.args_begin[instances]);
    e.args_begin.resize(instances + 1);
    e.pre.resize(e.pre_begin[instances]);
    e.pre_begin.resize(instances + 1);
    e.add.resize(e.add_begin[instances]);
    e.add_begin.resize(instances + 1);
    AtomTable kept;
    for (int32_t id = 0; id < atoms; ++id) kept.insert(e.atoms.predicate(id), e.atoms.args(id));
    e.atoms = std::move(kept);
    e.initially_true.resize(atoms);
  }

  void prepare() {
    const Domain& domain = *task_.domain;
    const int num_predicates = static_cast<int>(domain.predicates.size());
    result_.fluent_predicate.assign(num_predicates, 0);
    for (const ActionSchema& schema : domain.actions) {
      for (const Literal& l : schema.add_effects) mark_fluent(l.predicate);
      for (const Literal& l : schema.delete_effects) mark_fluent(l.predicate);
    }
    build_index_layout();
    for (const GroundAtom& atom : task_.init) {
      auto [id, inserted] = result_.atoms.insert(atom.predicate, atom.args);
      if (!inserted) continue;
      result_.initially_true.push_back(1);
      processed_.push_back(0);
      if (!result_.fluent_predicate[atom.predicate]) mark_processed(id);
    }
    for (ActionId a = 0; a < static_cast<ActionId>(domain.actions.size()); ++a) compile(a);
    if (bounded_) {
      cost_.assign(result_.atoms.size(), 0);
      for (int32_t id = 0; id < result_.atoms.size(); ++id) {
        if (result_.fluent_predicate[result_.atoms.predicate(id)]) queue_.push({0, id});
      }
    }

    for (CompiledSchema& schema : schemas_) {
      if (schema.num_fluent_positive == 0) execute(schema, -1, -1);
    }
  }
  void mark_fluent(PredicateId predicate) {
    if (predicate >= 0) result_.fluent_predicate[predicate] = 1;
  }

  void build_index_layout() {
    const Domain& domain = *task_.domain;
    const size_t num_objects = static_cast<size_t>(task_.num_objects());
    by_predicate_.assign(domain.predicates.size(), {});
    position_base_.assign(domain.predicates.size(), 0);
    size_t total = 0;
    for (size_t p = 0; p < domain.predicates.size(); ++p) {
      position_base_[p] = total;
      total += static_cast<size_t>(domain.predicates[p].arity()) * num_objects;
    }
    by_position_.assign(total, {});
    triggers_.assign(domain.predicates.size(), {});
  }

  std::vector<int32_t>& position_list(PredicateId predicate, int position, ObjectId value) {
    return by_position_[position_base_[predicate] +
                        static_cast<size_t>(position) * task_.num_objects() + value];
  }

  void mark_processed(int32_t id) {
    processed_[id] = 1;
    const PredicateId predicate = result_.atoms.predicate(id);
    by_predicate_[predicate].push_back(id);
    auto args = result_.atoms.args(id);
    for (size_t k = 0; k < args.size(); ++k) {
      position_list(predicate, static_cast<int>(k), args[k]).push_back(id);
    }
  }

  void compile(ActionId action) {
    const Domain& domain = *task_.domain;
    const ActionSchema& source = domain.actions[action];
    CompiledSchema schema;
    schema.id = action;
    schema.num_parameters = static_cast<int>(source.parameters.size());
    for (const Parameter& parameter : source.parameters) {
      std::vector<ObjectId> objects;
      std::vector<uint8_t> allows(task_.num_objects(), 0);
      for (ObjectId o = 0; o < task_.num_objects(); ++o) {
        if (object_matches(task_, o, parameter.type)) {
          objects.push_back(o);
          allows[o] = 1;
        }
      }
      schema.parameter_objects.push_back(std::move(objects));
      schema.parameter_allows.push_back(std::move(allows));
    }
    for (const Literal& literal : source.precondition) {
      if (literal.predicate == kEqualityPredicate) {
        auto pair = std::make_pair(literal.args.at(0), literal.args.at(1));
        (literal.negated ? schema.not_equal : schema.equal).push_back(pair);
        continue;
      }
      const bool fluent = result_.fluent_predicate[literal.predicate] != 0;
      if (literal.negated) {
        // A negative fluent precondition is assumed satisfiable in the relaxation.
        if (!fluent) schema.negative_static.push_back({literal.predicate, literal.args, false, -1});
        continue;
      }
      CompiledLiteral compiled{literal.predicate, literal.args, fluent, -1};
      if (fluent) compiled.record_slot = schema.num_fluent_positive++;
      schema.positive.push_back(std::move(compiled));
    }
    for (int i = 0; i < static_cast<int>(schema.positive.size()); ++i) {
      if (!schema.positive[i].fluent) continue;
      triggers_[schema.positive[i].predicate].emplace_back(static_cast<int>(schemas_.size()), i);
    }
    // Filters, by the parameters they name.
    schema.filters_of.assign(schema.num_parameters, {});
    auto add_filter = [&](Filter filter, const std::vector<Term>& terms) {
      std::vector<int> named;
      for (const Term& term : terms) {
        if (!term.is_parameter()) continue;
        const int p = term.parameter_index();
        if (std::find(named.begin(), named.end(), p) == named.end()) named.push_back(p);
      }
      if (named.empty()) schema.constant_filters.push_back(filter);
      for (int p : named) schema.filters_of[p].push_back(filter);
    };
    for (size_t i = 0; i < schema.negative_static.size(); ++i) {
      add_filter({FilterKind::kNegativeStatic, static_cast<int>(i)},
                 schema.negative_static[i].args);
    }
    for (size_t i = 0; i < schema.equal.size(); ++i) {
      const std::vector<Term> terms{schema.equal[i].first, schema.equal[i].second};
      add_filter({FilterKind::kEqual, static_cast<int>(i)}, terms);
    }
    for (size_t i = 0; i < schema.not_equal.size(); ++i) {
      const std::vector<Term> terms{schema.not_equal[i].first, schema.not_equal[i].second};
      add_filter({FilterKind::kNotEqual, static_cast<int>(i)}, terms);
    }
    std::vector<uint8_t> in_positive(schema.num_parameters, 0);
    for (const CompiledLiteral& literal : schema.positive) {
      for (const Term& term : literal.args) {
        if (term.is_parameter()) in_positive[term.parameter_index()] = 1;
      }
    }
    for (int p = 0; p < schema.num_parameters; ++p) {
      if (!in_positive[p]) schema.free_parameters.push_back(p);
    }
    std::stable_sort(schema.free_parameters.begin(), schema.free_parameters.end(),
                     [&](int a, int b) {
                       return schema.parameter_objects[a].size() <
                              schema.parameter_objects[b].size();
                     });
    schemas_.push_back(std::move(schema));
  }

  ObjectId value_of(const Term& term) const {
    return term.is_parameter() ? binding_[term.parameter_index()] : term.object_id();
  }

  // Binds `literal` to `atom`; returns false (bindings untouched) on a mismatch. Parameters it
  // newly bound are appended to `newly_bound`.
  bool unify(const CompiledSchema& schema, const CompiledLiteral& literal, int32_t atom,
             std::vector<int>& newly_bound, size_t mark) {
    auto args = result_.atoms.args(atom);
    for (size_t k = 0; k < literal.args.size(); ++k) {
      const Term& term = literal.args[k];
      const ObjectId value = args[k];
      if (!term.is_parameter()) {
        if (term.object_id() != value) return undo(newly_bound, mark);
        continue;
      }
      const int p = term.parameter_index();
      if (binding_[p] >= 0) {
        if (binding_[p] != value) return undo(newly_bound, mark);
        continue;
      }
      if (!schema.parameter_allows[p][value]) return undo(newly_bound, mark);
      binding_[p] = value;
      newly_bound.push_back(p);
    }
    return true;
  }

  bool undo(std::vector<int>& newly_bound, size_t mark) {
    while (newly_bound.size() > mark) {
      binding_[newly_bound.back()] = -1;
      newly_bound.pop_back();
    }
    return false;
  }

  // The processed atom among `candidates` (an index list holding every processed atom that
  // could match) equal to `values`, or -1. Short lists (a cell's neighbours, an object's position)
  // are scanned; a long one is skipped for a hash lookup.
  int32_t find_processed(PredicateId predicate, const std::vector<int32_t>& candidates,
                         const ObjectId* values, size_t arity) const {
    constexpr size_t kMaxScan = 8;
    if (candidates.size() > kMaxScan) {
      const int32_t id = result_.atoms.find(predicate, {values, arity});
      return id >= 0 && processed_[id] ? id : -1;
    }
    for (int32_t id : candidates) {
      const ObjectId* args = result_.atoms.args(id).data();
      size_t k = 0;
      while (k < arity && args[k] == values[k]) ++k;
      if (k == arity) return id;
    }
    return -1;
  }

  // Whether the filter holds; one naming an unbound parameter holds for now (it is checked again
  // when its last parameter is bound).
  bool filter_holds(const CompiledSchema& schema, const Filter& filter) {
    switch (filter.kind) {
      case FilterKind::kEqual: {
        const auto& [a, b] = schema.equal[filter.index];
        const ObjectId x = value_of(a);
        const ObjectId y = value_of(b);
        return x < 0 || y < 0 || x == y;
      }
      case FilterKind::kNotEqual: {
        const auto& [a, b] = schema.not_equal[filter.index];
        const ObjectId x = value_of(a);
        const ObjectId y = value_of(b);
        return x < 0 || y < 0 || x != y;
      }
      case FilterKind::kNegativeStatic: {
        const CompiledLiteral& literal = schema.negative_static[filter.index];
        scratch_.clear();
        for (const Term& term : literal.args) {
          const ObjectId v = value_of(term);
          if (v < 0) return true;
          scratch_.push_back(v);
        }
        const int32_t id = result_.atoms.find(literal.predicate, scratch_);
        return id < 0 || !processed_[id];
      }
    }
    return true;
  }

  // The filters naming a parameter bound since `mark` (in bound_stack_) all hold.
  bool filters_hold(const CompiledSchema& schema, size_t mark) {
    for (size_t k = mark; k < bound_stack_.size(); ++k) {
      for (const Filter& filter : schema.filters_of[bound_stack_[k]]) {
        if (!filter_holds(schema, filter)) return false;
      }
    }
    return true;
  }

  void poll() {
    if ((++work_ & 4095) == 0 && (count_work(4096), deadline_.expired())) throw TimeUp{};
  }

  // Runs the join of `schema` with its positive literal `trigger` (or none: -1) bound to
  // `trigger_atom`.
  void execute(CompiledSchema& schema, int trigger, int32_t trigger_atom) {
    binding_.assign(schema.num_parameters, -1);
    matched_.assign(schema.num_fluent_positive, -1);
    done_.assign(schema.positive.size(), 0);
    trigger_atom_ = trigger_atom;
    trigger_slot_ = -1;
    bound_stack_.clear();
    for (const Filter& filter : schema.constant_filters) {
      if (!filter_holds(schema, filter)) return;
    }
    int remaining = static_cast<int>(schema.positive.size());
    if (trigger >= 0) {
      const CompiledLiteral& literal = schema.positive[trigger];
      if (!unify(schema, literal, trigger_atom, bound_stack_, 0)) return;
      if (!filters_hold(schema, 0)) return;
      matched_[literal.record_slot] = trigger_atom;
      trigger_slot_ = literal.record_slot;
      done_[trigger] = 1;
      --remaining;
    }
    join(schema, remaining);
  }

  // The join, planned as it runs: of the positive literals not yet matched, a fully bound one is
  // a lookup and goes first; otherwise the one with the shortest index list under the current
  // bindings (the list of the predicate, or of a bound argument position) is scanned. An empty
  // list ends the branch before anything else is tried, so a literal that cannot match yet (no
  // `upon` atom processed) costs one look at its list, whatever the order of the schema.
  // Filters are checked as soon as their parameters are bound; parameters in no positive literal
  // are enumerated last. The order affects only the work, never the instances found.
  void join(CompiledSchema& schema, int remaining) {
    if (remaining == 0) {
      enumerate(schema, 0);
      return;
    }
    int best = -1;
    bool best_bound = false;
    const std::vector<int32_t>* best_list = nullptr;
    ObjectId values[16];
    for (size_t i = 0; i < schema.positive.size(); ++i) {
      if (done_[i]) continue;
      const CompiledLiteral& literal = schema.positive[i];
      const std::vector<int32_t>* list = &by_predicate_[literal.predicate];
      bool all_bound = true;
      const size_t arity = literal.args.size();
      for (size_t k = 0; k < arity; ++k) {
        const ObjectId v = value_of(literal.args[k]);
        if (k < 16) values[k] = v;
        if (v < 0) {
          all_bound = false;
          continue;
        }
        const std::vector<int32_t>& by_value =
            position_list(literal.predicate, static_cast<int>(k), v);
        if (by_value.size() < list->size()) list = &by_value;
      }
      if (list->empty()) return;
      if (all_bound && arity <= 16) {
        best = static_cast<int>(i);
        best_bound = true;
        best_list = list;
        break;
      }
      if (best_list == nullptr || list->size() < best_list->size()) {
        best = static_cast<int>(i);
        best_list = list;
      }
    }
    const CompiledLiteral& literal = schema.positive[best];
    const bool exclude_trigger = literal.fluent && literal.record_slot < trigger_slot_;
    done_[best] = 1;
    if (best_bound) {
      poll();
      const int32_t id =
          find_processed(literal.predicate, *best_list, values, literal.args.size());
      if (id >= 0 && !(exclude_trigger && id == trigger_atom_)) {
        if (literal.record_slot >= 0) matched_[literal.record_slot] = id;
        join(schema, remaining - 1);
      }
      done_[best] = 0;
      return;
    }
    const size_t mark = bound_stack_.size();
    // Index lists only grow at the end, and not during a join: iterate by position anyway.
    const std::vector<int32_t>& candidates = *best_list;
    const size_t count = candidates.size();
    for (size_t c = 0; c < count; ++c) {
      poll();
      const int32_t id = candidates[c];
      if (exclude_trigger && id == trigger_atom_) continue;
      if (!unify(schema, literal, id, bound_stack_, mark)) continue;
      if (filters_hold(schema, mark)) {
        if (literal.record_slot >= 0) matched_[literal.record_slot] = id;
        join(schema, remaining - 1);
      }
      undo(bound_stack_, mark);
    }
    done_[best] = 0;
  }

  // Binds the parameters in no positive literal, from `next` on in schema.free_parameters.
  void enumerate(CompiledSchema& schema, size_t next) {
    if (next == schema.free_parameters.size()) {
      emit(schema);
      return;
    }
    const int p = schema.free_parameters[next];
    const size_t mark = bound_stack_.size();
    for (ObjectId o : schema.parameter_objects[p]) {
      poll();
      binding_[p] = o;
      bound_stack_.push_back(p);
      if (filters_hold(schema, mark)) enumerate(schema, next + 1);
      bound_stack_.pop_back();
    }
    binding_[p] = -1;
  }

  // The focused order's key of the instance being emitted: (level, h^add) with level = the
  // dearest precondition's level plus the instance's own arguments outside the focus (h^max-like,
  // so that a level counts the objects left along one chain, not summed over every
  // precondition), h^add summed as usual. Lexicographic, so an instance's key exceeds each
  // precondition's. Out of line: emit() is the exploration's hot path on every task.
  [[gnu::noinline]] int64_t focused_key() const {
    int64_t level = 0;
    int64_t base = 1;
    for (int32_t m : matched_) {
      level = std::max(level, cost_[m] >> kLevelShift);
      base += cost_[m] & kBaseMask;
    }
    for (ObjectId o : binding_) {
      if (!(*preferred_)[o]) level += off_focus_penalty_;
    }
    level = std::min(level, kMaxLevel);
    return (level << kLevelShift) | std::min(base, kBaseMask);
  }

  void emit(const CompiledSchema& schema) {
    if ((++emitted_ & 4095) == 0 && (count_work(4096), deadline_.expired())) throw TimeUp{};
    if (emitted_ > max_instances_) throw TooManyInstances{};
    if (!keep_instances_) {
      add_atoms_only(schema);
      return;
    }
    result_.action.push_back(schema.id);
    result_.args.insert(result_.args.end(), binding_.begin(), binding_.end());
    result_.args_begin.push_back(static_cast<uint32_t>(result_.args.size()));
    result_.pre.insert(result_.pre.end(), matched_.begin(), matched_.end());
    result_.pre_begin.push_back(static_cast<uint32_t>(result_.pre.size()));
    const ActionSchema& source = task_.domain->actions[schema.id];
    int64_t instance_cost = 1;
    if (bounded_ && preferred_ == nullptr) {
      for (int32_t m : matched_) instance_cost += cost_[m];
    } else if (bounded_) {
      instance_cost = focused_key();
    }
    for (const Literal& effect : source.add_effects) {
      scratch_.clear();
      for (const Term& term : effect.args) scratch_.push_back(value_of(term));
      auto [id, inserted] = result_.atoms.insert(effect.predicate, scratch_);
      if (inserted) {
        result_.initially_true.push_back(0);
        processed_.push_back(0);
      }
      result_.add.push_back(id);
      if (!bounded_) continue;
      if (inserted) {
        cost_.push_back(instance_cost);
        queue_.push({instance_cost, id});
      } else if (!processed_[id] && instance_cost < cost_[id]) {
        cost_[id] = instance_cost;
        queue_.push({instance_cost, id});
      }
    }
    result_.add_begin.push_back(static_cast<uint32_t>(result_.add.size()));
  }

  // emit() of goal_reachable(): the add effects are interned (and so processed later), the
  // instance is not kept.
  void add_atoms_only(const CompiledSchema& schema) {
    const ActionSchema& source = task_.domain->actions[schema.id];
    for (const Literal& effect : source.add_effects) {
      scratch_.clear();
      for (const Term& term : effect.args) scratch_.push_back(value_of(term));
      auto [id, inserted] = result_.atoms.insert(effect.predicate, scratch_);
      (void)id;
      if (inserted) {
        result_.initially_true.push_back(0);
        processed_.push_back(0);
      }
    }
  }

  const LiftedTask& task_;
  const Deadline& deadline_;
  bool keep_instances_ = true;
  Exploration result_;
  std::vector<uint8_t> processed_;
  std::vector<std::vector<int32_t>> by_predicate_;
  std::vector<size_t> position_base_;
  std::vector<std::vector<int32_t>> by_position_;
  std::vector<std::vector<std::pair<int, int>>> triggers_;  // predicate -> (schema, plan)
  std::vector<CompiledSchema> schemas_;
  std::vector<ObjectId> binding_;
  std::vector<int32_t> matched_;
  std::vector<int> bound_stack_;
  std::vector<uint8_t> done_;  // per positive literal of the running schema: matched
  int trigger_slot_ = -1;
  uint64_t work_ = 0;  // join steps, for the deadline polls
  std::vector<ObjectId> scratch_;
  int32_t trigger_atom_ = -1;
  uint64_t emitted_ = 0;

 public:
  struct TooManyInstances {};
  uint64_t max_instances_ = std::numeric_limits<uint64_t>::max();

 private:
  // Cost-bounded exploration only: per atom its h^add cost, and the queue of (cost, atom).
  bool bounded_ = false;
  const std::vector<uint8_t>* preferred_ = nullptr;  // the focused order: per object
  int64_t off_focus_penalty_ = 0;
  static constexpr int kLevelShift = 32;
  static constexpr int64_t kBaseMask = (int64_t{1} << kLevelShift) - 1;
  static constexpr int64_t kMaxLevel = int64_t{1} << 30;  // keys stay below 2^62

  // The focused order's bound: the goal's level (the dearest goal atom's) plus one per doubling
  // of the factor past 1, and within that level h^add up to the factor times the goal's (summed
  // over the goal atoms), so that growing factors still reach every instance.
  int64_t focused_bound(const std::vector<int32_t>& goal_ids, double factor) const {
    int64_t level = 0;
    int64_t base = 0;
    for (int32_t g : goal_ids) {
      level = std::max(level, cost_[g] >> kLevelShift);
      base += cost_[g] & kBaseMask;
    }
    const double f = std::max(0.0, factor);
    const int64_t extra = f >= 2.0 ? static_cast<int64_t>(std::floor(std::log2(f))) : 0;
    if (level + extra >= kMaxLevel) return std::numeric_limits<int64_t>::max();
    const double scaled = static_cast<double>(std::max<int64_t>(base, 1)) * f;
    const int64_t within = scaled >= static_cast<double>(kBaseMask)
                               ? kBaseMask
                               : static_cast<int64_t>(std::ceil(scaled));
    return ((level + extra) << kLevelShift) | within;
  }
  std::vector<int64_t> cost_;
  std::priority_queue<std::pair<int64_t, int32_t>, std::vector<std::pair<int64_t, int32_t>>,
                      std::greater<>>
      queue_;
};

}  // namespace

bool object_matches(const LiftedTask& task, ObjectId object, const TypeSpec& spec) {
  if (spec.empty()) return true;
  const Domain& domain = *task.domain;
  for (TypeId wanted : spec) {
    for (TypeId t = task.object_types[object]; t >= 0; t = domain.types[t].parent) {
      if (t == wanted) return true;
      if (domain.types[t].parent == t) break;  // defensive: a malformed self-parent
    }
  }
  return false;
}

Exploration explore(const LiftedTask& task, const Deadline& deadline) {
  Explorer explorer(task, deadline);
  return explorer.run();
}

std::optional<Exploration> explore_capped(const LiftedTask& task, const Deadline& deadline,
                                          int64_t max_instances) {
  Explorer explorer(task, deadline);
  explorer.max_instances_ = static_cast<uint64_t>(std::max<int64_t>(max_instances, 0));
  try {
    return explorer.run();
  } catch (const Explorer::TooManyInstances&) {
    return std::nullopt;
  }
}

Exploration explore_bounded(const LiftedTask& task, const Deadline& deadline,
                            const ExploreLimits& limits, ExploreOutcome& outcome) {
  Explorer explorer(task, deadline);
  return explorer.run_bounded(limits, outcome);
}

bool goal_relaxed_reachable(const LiftedTask& task, const Deadline& deadline) {
  Explorer explorer(task, deadline);
  return explorer.goal_reachable();
}

}  // namespace flax::grounding
