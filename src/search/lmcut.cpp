// LM-cut (Helmert & Domshlak 2009): h^max over the delete relaxation, then repeatedly a cut of
// the justification graph that separates the state from the goal, whose cheapest operator cost
// is added to h and subtracted from every operator of the cut, until h^max(goal) is 0.
//
// Relaxed operators keep all their effects and one cost: a cut is a set of operators, and an
// operator whose effects were split into independently priced unary operators could pay its
// cost in two cuts, which would lose admissibility. h^max propagates per effect all the same.
// After each cut only the cut operators got cheaper, so h^max is repaired by a decrease-only
// Dijkstra that starts at their effects instead of being recomputed from scratch.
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

namespace flax::search {
namespace {

constexpr int64_t kInfinity = std::numeric_limits<int64_t>::max() / 4;

// Buckets up to 2^20: h^max keys under general action costs are rarely larger.
using HmaxQueue = base::BucketQueue<int64_t{1} << 20>;

enum Zone : uint8_t { kUnmarked = 0, kGoalZone = 1, kBeforeGoalZone = 2 };

class LmCutHeuristic final : public Heuristic {
 public:
  LmCutHeuristic(const GroundTask& task, CostType cost_type)
      : task_(task), relaxed_(RelaxedTask::build(task, /*artificial=*/true, cost_type)) {
    const int32_t props = relaxed_.num_props;
    const int32_t ops = relaxed_.num_ops;
    cost_.resize(ops);
    op_value_.resize(ops);
    unsatisfied_.resize(ops);
    supporter_.resize(ops);
    next_supported_.resize(ops);
    prev_supported_.resize(ops);
    first_supported_.resize(props);
    hmax_.resize(props);
    zone_.resize(props);
    state_props_.reserve(task.variables.size() + 1);
  }

  std::string name() const override { return "lmcut"; }

  int64_t evaluate(StateView state, StateId /*id*/, std::vector<int32_t>* /*preferred*/) override {
    state_props_.clear();
    state_props_.push_back(relaxed_.true_prop);
    for (size_t v = 0; v < state.size(); ++v) {
      state_props_.push_back(relaxed_.fact(static_cast<int32_t>(v), state[v]));
    }
    compute_hmax();
    const int32_t goal = relaxed_.goal_prop;
    if (hmax_[goal] >= kInfinity) return kDeadEnd;
    int64_t h = 0;
    while (hmax_[goal] != 0) {
      mark_goal_zone();
      find_cut();
      int64_t cut_cost = kInfinity;
      for (int32_t op : cut_) cut_cost = std::min(cut_cost, cost_[op]);
      h += cut_cost;
      for (int32_t op : cut_) cost_[op] -= cut_cost;
      repair_hmax();
    }
    return h;
  }

 private:
  void relax_effects(int32_t op) {
    const int64_t value = op_value_[op];
    for (int32_t i = relaxed_.eff_begin[op]; i < relaxed_.eff_begin[op + 1]; ++i) {
      int32_t effect = relaxed_.eff[i];
      if (value < hmax_[effect]) {
        hmax_[effect] = value;
        queue_.push(value, effect);
      }
    }
  }

  void link_supporter(int32_t op, int32_t prop) {
    supporter_[op] = prop;
    const int32_t head = first_supported_[prop];
    next_supported_[op] = head;
    prev_supported_[op] = -1;
    if (head >= 0) prev_supported_[head] = op;
    first_supported_[prop] = op;
  }

  void unlink_supporter(int32_t op) {
    const int32_t prev = prev_supported_[op];
    const int32_t next = next_supported_[op];
    if (prev >= 0) {
      next_supported_[prev] = next;
    } else {
      first_supported_[supporter_[op]] = next;
    }
    if (next >= 0) prev_supported_[next] = prev;
  }

  // h^max from scratch with original costs. An operator's supporter is the precondition reached
  // last, which under Dijkstra order is one of maximal h^max.
  void compute_hmax() {
    const int32_t ops = relaxed_.num_ops;
    std::copy(relaxed_.cost.begin(), relaxed_.cost.end(), cost_.begin());
    std::fill(op_value_.begin(), op_value_.end(), kInfinity);
    std::fill(supporter_.begin(), supporter_.end(), -1);
    std::fill(first_supported_.begin(), first_supported_.end(), -1);
    for (int32_t o = 0; o < ops; ++o) {
      unsatisfied_[o] = relaxed_.pre_begin[o + 1] - relaxed_.pre_begin[o];
    }
    std::fill(hmax_.begin(), hmax_.end(), kInfinity);
    queue_.clear();
    for (int32_t p : state_props_) {
      hmax_[p] = 0;
      queue_.push(0, p);
    }
    while (!queue_.empty()) {
      auto [value, prop] = queue_.pop();
      if (value > hmax_[prop]) continue;
      for (int32_t i = relaxed_.pre_of_begin[prop]; i < relaxed_.pre_of_begin[prop + 1]; ++i) {
        int32_t op = relaxed_.pre_of[i];
        if (--unsatisfied_[op] == 0) {
          link_supporter(op, prop);
          op_value_[op] = value + cost_[op];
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
    zone_[relaxed_.goal_prop] = kGoalZone;
    stack_.push_back(relaxed_.goal_prop);
    while (!stack_.empty()) {
      int32_t prop = stack_.back();
      stack_.pop_back();
      for (int32_t i = relaxed_.ach_begin[prop]; i < relaxed_.ach_begin[prop + 1]; ++i) {
        int32_t op = relaxed_.ach[i];
        int32_t support = supporter_[op];
        if (cost_[op] == 0 && support >= 0 && zone_[support] != kGoalZone) {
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
      int32_t prop = stack_.back();
      stack_.pop_back();
      for (int32_t op = first_supported_[prop]; op >= 0; op = next_supported_[op]) {
        const int32_t eff_begin = relaxed_.eff_begin[op];
        const int32_t eff_end = relaxed_.eff_begin[op + 1];
        bool crosses = false;
        for (int32_t k = eff_begin; k < eff_end; ++k) {
          if (zone_[relaxed_.eff[k]] == kGoalZone) {
            crosses = true;
            break;
          }
        }
        if (crosses) {
          cut_.push_back(op);
          continue;
        }
        for (int32_t k = eff_begin; k < eff_end; ++k) {
          int32_t effect = relaxed_.eff[k];
          if (zone_[effect] == kUnmarked) {
            zone_[effect] = kBeforeGoalZone;
            stack_.push_back(effect);
          }
        }
      }
    }
  }

  // Only the cut operators became cheaper, so h^max values only decrease, starting at their
  // effects. An operator needs a new value only when its supporter decreased; it then takes the
  // precondition of maximal h^max as its new supporter.
  void repair_hmax() {
    queue_.clear();
    for (int32_t op : cut_) {
      op_value_[op] = hmax_[supporter_[op]] + cost_[op];
      relax_effects(op);
    }
    while (!queue_.empty()) {
      auto [value, prop] = queue_.pop();
      if (value > hmax_[prop]) continue;
      for (int32_t op = first_supported_[prop], next = 0; op >= 0; op = next) {
        next = next_supported_[op];
        int32_t best = prop;
        int64_t best_value = value;
        for (int32_t k = relaxed_.pre_begin[op]; k < relaxed_.pre_begin[op + 1]; ++k) {
          int32_t pre = relaxed_.pre[k];
          if (hmax_[pre] > best_value) {
            best_value = hmax_[pre];
            best = pre;
          }
        }
        if (best != prop) {
          unlink_supporter(op);
          link_supporter(op, best);
        }
        int64_t new_value = best_value + cost_[op];
        if (new_value < op_value_[op]) {
          op_value_[op] = new_value;
          relax_effects(op);
        }
      }
    }
  }

  const GroundTask& task_;
  RelaxedTask relaxed_;
  std::vector<int64_t> cost_;      // per operator, reduced by the cuts found so far
  std::vector<int64_t> op_value_;  // h^max of the supporter plus the current cost
  std::vector<int32_t> unsatisfied_;
  std::vector<int32_t> supporter_;  // -1 while the operator is unreached
  // The operators each proposition supports, as intrusive doubly linked lists: the cut search
  // and the h^max repair follow justification-graph edges, and walking these lists visits each
  // edge once instead of every operator the proposition is a precondition of.
  std::vector<int32_t> first_supported_;  // per proposition, -1 for none
  std::vector<int32_t> next_supported_;   // per operator
  std::vector<int32_t> prev_supported_;   // per operator, -1 at a list's head
  std::vector<int64_t> hmax_;
  std::vector<uint8_t> zone_;
  std::vector<int32_t> state_props_;
  std::vector<int32_t> cut_;
  std::vector<int32_t> stack_;
  HmaxQueue queue_;
};

}  // namespace

std::unique_ptr<Heuristic> make_lmcut(const GroundTask& task, CostType cost_type) {
  return std::make_unique<LmCutHeuristic>(task, cost_type);
}

}  // namespace flax::search
