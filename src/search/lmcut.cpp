// LM-cut (Helmert & Domshlak 2009): h^max over the delete relaxation, then repeatedly a cut of
// the justification graph that separates the state from the goal, whose cheapest operator cost
// is added to h and subtracted from every operator of the cut, until h^max(goal) is 0.
//
// Relaxed operators keep all their effects and one cost: a cut is a set of operators, and an
// operator whose effects were split into independently priced unary operators could pay its
// cost in two cuts, which would lose admissibility. h^max propagates per effect all the same.
// After each cut only the cut operators got cheaper, so h^max is repaired by a decrease-only
// Dijkstra that starts at their effects instead of being recomputed from scratch.
//
// make_lmcut_pdb(): a projection (projection.hpp) is evaluated first on the task's costs, and
// LM-cut runs on the costs its saturated cost function leaves; the two values add up.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "base/bucket_queue.hpp"
#include "search/heuristic.hpp"
#include "search/delete_relaxation.hpp"
#include "search/projection.hpp"

namespace flax::search {
namespace {

// Buckets up to 2^20: h^max keys under general action costs are rarely larger.
using HmaxQueue = base::BucketQueue<int64_t{1} << 20>;

enum Zone : uint8_t { kUnmarked = 0, kGoalZone = 1, kBeforeGoalZone = 2 };

// Value: the type of costs and h^max values, int32_t when every sum of operator costs fits
// (make_lmcut() checks), else int64_t. Everything an evaluation reads about one operator sits
// in one record, and its preconditions and effects in one stretch of `lists_`: the repair and
// the cut search follow linked lists in no memory order, and one or two cache lines per
// operator instead of seven is most of their time.
template <typename Value>
class LmCutHeuristic final : public Heuristic {
 public:
  static constexpr Value kInfinity = std::numeric_limits<Value>::max() / 4;

  // pattern non-null: a projection on it first (make_lmcut_pdb()).
  LmCutHeuristic(const GroundTask& task, CostType cost_type,
                 const std::vector<int32_t>* pattern) {
    RelaxedTask relaxed = RelaxedTask::build(task, /*artificial=*/true, cost_type,
                                             RelaxedTask::Achievers::kIndexed);
    if (pattern != nullptr) {
      // The projection first, on the task's costs; LM-cut gets what its saturated costs leave.
      first_ = std::make_unique<Projection>(task, *pattern);
      std::vector<int64_t> costs(task.operators.size());
      for (size_t o = 0; o < costs.size(); ++o) costs[o] = relaxed.cost[o];
      first_distance_ = first_->goal_distances(costs);
      const std::vector<int64_t> saturated =
          first_->saturated_costs(first_distance_, task.num_operators());
      for (size_t o = 0; o < costs.size(); ++o) relaxed.cost[o] -= saturated[o];
    }
    num_props_ = relaxed.num_props;
    true_prop_ = relaxed.true_prop;
    goal_prop_ = relaxed.goal_prop;
    fact_offset_ = relaxed.fact_offset;
    const int32_t ops = relaxed.num_ops;
    const int32_t task_ops = task.num_operators();
    ops_.resize(ops);
    base_cost_.resize(ops);
    num_pre_.resize(ops);
    // Internal operator i is the task's operator task_ops - 1 - i; the goal operator stays last
    // (docs/search.md, "LM-cut next to Fast Downward's": the order decides which of several
    // preconditions of equal h^max becomes a supporter).
    for (int32_t i = 0; i < ops; ++i) {
      const int32_t o = i < task_ops ? task_ops - 1 - i : i;
      Op& op = ops_[i];
      op.pre_begin = static_cast<int32_t>(lists_.size());
      lists_.insert(lists_.end(), relaxed.pre.begin() + relaxed.pre_begin[o],
                    relaxed.pre.begin() + relaxed.pre_begin[o + 1]);
      op.eff_begin = static_cast<int32_t>(lists_.size());
      lists_.insert(lists_.end(), relaxed.eff.begin() + relaxed.eff_begin[o],
                    relaxed.eff.begin() + relaxed.eff_begin[o + 1]);
      op.eff_end = static_cast<int32_t>(lists_.size());
      base_cost_[i] = static_cast<Value>(relaxed.cost[o]);
      num_pre_[i] = relaxed.pre_begin[o + 1] - relaxed.pre_begin[o];
    }
    // Per proposition, the operators requiring it and those adding it, in internal order.
    index_lists(/*effects=*/false, pre_of_begin_, pre_of_);
    index_lists(/*effects=*/true, ach_begin_, ach_);
    unsatisfied_.resize(ops);
    first_supported_.resize(num_props_);
    hmax_.resize(num_props_);
    zone_.resize(num_props_);
    state_props_.reserve(task.variables.size() + 1);
  }

  std::string name() const override { return first_ ? "pdb+lmcut" : "lmcut"; }

  int64_t evaluate(StateView state, StateId /*id*/, std::vector<int32_t>* /*preferred*/) override {
    state_props_.clear();
    state_props_.push_back(true_prop_);
    for (size_t v = 0; v < state.size(); ++v) state_props_.push_back(fact_offset_[v] + state[v]);
    int64_t h = 0;
    if (first_) {
      h = first_distance_[static_cast<size_t>(first_->abstract_state(state))];
      if (h == kNoPath) return kDeadEnd;
    }
    compute_hmax();
    if (hmax_[goal_prop_] >= kInfinity) return kDeadEnd;
    while (hmax_[goal_prop_] != 0) {
      mark_goal_zone();
      find_cut();
      Value cut_cost = kInfinity;
      for (int32_t op : cut_) cut_cost = std::min(cut_cost, ops_[op].cost);
      h += cut_cost;
      for (int32_t op : cut_) ops_[op].cost -= cut_cost;
      repair_hmax();
    }
    return h;
  }

 private:
  struct Op {
    int32_t pre_begin = 0;  // preconditions: lists_[pre_begin, eff_begin)
    int32_t eff_begin = 0;  // effects: lists_[eff_begin, eff_end)
    int32_t eff_end = 0;
    int32_t supporter = -1;  // -1 while the operator is unreached
    int32_t next = -1;       // the next operator with the same supporter, -1 for none
    int32_t prev = -1;       // the previous one, -1 at the head of the list
    Value cost = 0;          // reduced by the cuts found so far
    Value value = 0;         // h^max of the supporter plus the current cost
  };

  // Counting sort of the operators' preconditions (or effects) by proposition: each
  // proposition's list holds its operators in increasing internal order.
  void index_lists(bool effects, std::vector<int32_t>& begin, std::vector<int32_t>& index) const {
    begin.assign(static_cast<size_t>(num_props_) + 1, 0);
    for (const Op& op : ops_) {
      const int32_t from = effects ? op.eff_begin : op.pre_begin;
      const int32_t to = effects ? op.eff_end : op.eff_begin;
      for (int32_t k = from; k < to; ++k) ++begin[static_cast<size_t>(lists_[k]) + 1];
    }
    for (int32_t p = 0; p < num_props_; ++p) begin[p + 1] += begin[p];
    index.assign(static_cast<size_t>(begin[num_props_]), 0);
    std::vector<int32_t> fill(begin.begin(), begin.end() - 1);
    for (int32_t o = 0; o < static_cast<int32_t>(ops_.size()); ++o) {
      const Op& op = ops_[o];
      const int32_t from = effects ? op.eff_begin : op.pre_begin;
      const int32_t to = effects ? op.eff_end : op.eff_begin;
      for (int32_t k = from; k < to; ++k) index[fill[lists_[k]]++] = o;
    }
  }

  void relax_effects(const Op& op) {
    const Value value = op.value;
    for (int32_t i = op.eff_begin; i < op.eff_end; ++i) {
      const int32_t effect = lists_[i];
      if (value < hmax_[effect]) {
        hmax_[effect] = value;
        queue_.push(value, effect);
      }
    }
  }

  void link_supporter(int32_t o, int32_t prop) {
    Op& op = ops_[o];
    op.supporter = prop;
    const int32_t head = first_supported_[prop];
    op.next = head;
    op.prev = -1;
    if (head >= 0) ops_[head].prev = o;
    first_supported_[prop] = o;
  }

  void unlink_supporter(int32_t o) {
    const Op& op = ops_[o];
    if (op.prev >= 0) {
      ops_[op.prev].next = op.next;
    } else {
      first_supported_[op.supporter] = op.next;
    }
    if (op.next >= 0) ops_[op.next].prev = op.prev;
  }

  // h^max from scratch with original costs. An operator's supporter is the precondition reached
  // last, which under Dijkstra order is one of maximal h^max.
  void compute_hmax() {
    const int32_t ops = static_cast<int32_t>(ops_.size());
    for (int32_t o = 0; o < ops; ++o) {
      Op& op = ops_[o];
      op.cost = base_cost_[o];
      op.value = kInfinity;
      op.supporter = -1;
    }
    std::copy(num_pre_.begin(), num_pre_.end(), unsatisfied_.begin());
    std::fill(first_supported_.begin(), first_supported_.end(), -1);
    std::fill(hmax_.begin(), hmax_.end(), kInfinity);
    queue_.clear();
    for (int32_t p : state_props_) {
      hmax_[p] = 0;
      queue_.push(0, p);
    }
    while (!queue_.empty()) {
      auto [key, prop] = queue_.pop();
      const Value value = static_cast<Value>(key);
      if (value > hmax_[prop]) continue;
      for (int32_t i = pre_of_begin_[prop]; i < pre_of_begin_[prop + 1]; ++i) {
        const int32_t o = pre_of_[i];
        if (--unsatisfied_[o] == 0) {
          link_supporter(o, prop);
          Op& op = ops_[o];
          op.value = value + op.cost;
          relax_effects(op);
        }
      }
    }
  }

  // The goal zone: propositions from which the goal is reached through zero-cost operators of
  // the justification graph (edges run from an operator's supporter to each of its effects).
  void mark_goal_zone() {
    std::fill(zone_.begin(), zone_.end(), kUnmarked);
    stack_.clear();
    zone_[goal_prop_] = kGoalZone;
    stack_.push_back(goal_prop_);
    while (!stack_.empty()) {
      const int32_t prop = stack_.back();
      stack_.pop_back();
      for (int32_t i = ach_begin_[prop]; i < ach_begin_[prop + 1]; ++i) {
        const Op& op = ops_[ach_[i]];
        const int32_t support = op.supporter;
        if (op.cost == 0 && support >= 0 && zone_[support] != kGoalZone) {
          zone_[support] = kGoalZone;
          stack_.push_back(support);
        }
      }
    }
  }

  // Forward from the state through the justification graph without entering the goal zone; the
  // operators whose edges cross into it form the cut. Since h^max(goal) > 0 no state
  // proposition lies in the goal zone, and every cut operator has a positive cost.
  void find_cut() {
    cut_.clear();
    stack_.clear();
    for (int32_t p : state_props_) {
      zone_[p] = kBeforeGoalZone;
      stack_.push_back(p);
    }
    while (!stack_.empty()) {
      const int32_t prop = stack_.back();
      stack_.pop_back();
      for (int32_t o = first_supported_[prop]; o >= 0;) {
        const Op& op = ops_[o];
        bool crosses = false;
        for (int32_t k = op.eff_begin; k < op.eff_end; ++k) {
          if (zone_[lists_[k]] == kGoalZone) {
            crosses = true;
            break;
          }
        }
        if (crosses) {
          cut_.push_back(o);
        } else {
          for (int32_t k = op.eff_begin; k < op.eff_end; ++k) {
            const int32_t effect = lists_[k];
            if (zone_[effect] == kUnmarked) {
              zone_[effect] = kBeforeGoalZone;
              stack_.push_back(effect);
            }
          }
        }
        o = op.next;
      }
    }
  }

  // Only the cut operators became cheaper, so h^max values only decrease, starting at their
  // effects. An operator needs a new value only when its supporter decreased; it then takes the
  // precondition of maximal h^max as its new supporter.
  void repair_hmax() {
    queue_.clear();
    for (int32_t o : cut_) {
      Op& op = ops_[o];
      op.value = hmax_[op.supporter] + op.cost;
      relax_effects(op);
    }
    while (!queue_.empty()) {
      auto [key, prop] = queue_.pop();
      const Value value = static_cast<Value>(key);
      if (value > hmax_[prop]) continue;
      for (int32_t o = first_supported_[prop], next = 0; o >= 0; o = next) {
        Op& op = ops_[o];
        next = op.next;
        int32_t best = prop;
        Value best_value = value;
        for (int32_t k = op.pre_begin; k < op.eff_begin; ++k) {
          const int32_t pre = lists_[k];
          if (hmax_[pre] > best_value) {
            best_value = hmax_[pre];
            best = pre;
          }
        }
        if (best != prop) {
          unlink_supporter(o);
          link_supporter(o, best);
        }
        const Value new_value = best_value + op.cost;
        if (new_value < op.value) {
          op.value = new_value;
          relax_effects(op);
        }
      }
    }
  }

  int32_t num_props_ = 0;
  int32_t true_prop_ = -1;
  int32_t goal_prop_ = -1;
  std::vector<int32_t> fact_offset_;
  std::vector<Op> ops_;
  std::vector<int32_t> lists_;  // per operator: its preconditions, then its effects
  std::vector<Value> base_cost_;
  std::vector<int32_t> num_pre_;
  std::vector<int32_t> pre_of_begin_, pre_of_;  // per proposition: the operators requiring it
  std::vector<int32_t> ach_begin_, ach_;        // per proposition: the operators adding it
  std::vector<int32_t> unsatisfied_;
  // The operators each proposition supports, as intrusive doubly linked lists (Op::next and
  // Op::prev): the cut search and the h^max repair follow justification-graph edges, and
  // walking these lists visits each edge once instead of every operator the proposition is a
  // precondition of.
  std::vector<int32_t> first_supported_;  // per proposition, -1 for none
  std::vector<Value> hmax_;
  std::vector<uint8_t> zone_;
  std::vector<int32_t> state_props_;
  std::vector<int32_t> cut_;
  std::vector<int32_t> stack_;
  HmaxQueue queue_;
  std::unique_ptr<Projection> first_;  // null: plain LM-cut
  std::vector<int64_t> first_distance_;
};

std::unique_ptr<Heuristic> make(const GroundTask& task, CostType cost_type,
                                const std::vector<int32_t>* pattern) {
  // h^max and every cut cost are at most the sum of all operator costs.
  int64_t total = 0;
  bool fits = true;
  for (const GroundOperator& op : task.operators) {
    total += operator_cost(op, cost_type);
    if (total > std::numeric_limits<int32_t>::max() / 8) {
      fits = false;
      break;
    }
  }
  if (fits) return std::make_unique<LmCutHeuristic<int32_t>>(task, cost_type, pattern);
  return std::make_unique<LmCutHeuristic<int64_t>>(task, cost_type, pattern);
}

// A projection's goal distances alone: one table lookup per state.
class ProjectionHeuristic final : public Heuristic {
 public:
  ProjectionHeuristic(const GroundTask& task, CostType cost_type, std::vector<int32_t> pattern,
                      const Deadline* deadline)
      : projection_(task, std::move(pattern), deadline) {
    std::vector<int64_t> costs(task.operators.size());
    for (size_t o = 0; o < costs.size(); ++o) costs[o] = operator_cost(task.operators[o], cost_type);
    distance_ = projection_.goal_distances(costs, deadline);
  }
  std::string name() const override { return "pdb"; }
  int64_t evaluate(StateView state, StateId /*id*/, std::vector<int32_t>* /*preferred*/) override {
    const int64_t h = distance_[static_cast<size_t>(projection_.abstract_state(state))];
    return h == kNoPath ? kDeadEnd : h;
  }

 private:
  Projection projection_;
  std::vector<int64_t> distance_;
};

}  // namespace

std::unique_ptr<Heuristic> make_refined_pdb(const GroundTask& task, CostType cost_type,
                                            int64_t base_states, int64_t max_states,
                                            int max_refinements, const Deadline* deadline) {
  std::vector<int32_t> pattern =
      refine_pattern(task, select_pattern(task, std::max<int64_t>(base_states, 1)),
                     std::max<int64_t>(max_states, 1), max_refinements, deadline);
  return std::make_unique<ProjectionHeuristic>(task, cost_type, std::move(pattern), deadline);
}

std::unique_ptr<Heuristic> make_lmcut(const GroundTask& task, CostType cost_type) {
  return make(task, cost_type, nullptr);
}

std::unique_ptr<Heuristic> make_lmcut_pdb(const GroundTask& task, CostType cost_type,
                                          int64_t max_states) {
  const std::vector<int32_t> pattern = select_pattern(task, std::max<int64_t>(max_states, 1));
  return make(task, cost_type, &pattern);
}

}  // namespace flax::search
