#include "search/relaxed_plan.hpp"

#include <algorithm>

namespace flax::search {

RelaxedPlanner::RelaxedPlanner(const GroundTask& task, CostType cost_type, const Deadline& deadline)
    : task_(task),
      exploration_(task, cost_type, deadline),
      fact_mark_(exploration_.num_facts(), 0),
      op_mark_(exploration_.num_operators(), 0) {
  stack_.reserve(exploration_.num_facts());
}

bool RelaxedPlanner::compute(StateView state) {
  plan_.clear();
  applicable_.clear();
  cost_ = 0;
  if (!exploration_.explore(state, RelaxedExploration::Mode::kAdd)) return false;
  if (++epoch_ == 0) {  // wrapped: forget every mark
    std::fill(fact_mark_.begin(), fact_mark_.end(), 0);
    std::fill(op_mark_.begin(), op_mark_.end(), 0);
    epoch_ = 1;
  }
  stack_.clear();
  for (int32_t fact : exploration_.goal_facts()) {
    if (fact_mark_[fact] != epoch_) {
      fact_mark_[fact] = epoch_;
      stack_.push_back(fact);
    }
  }
  while (!stack_.empty()) {
    const int32_t fact = stack_.back();
    stack_.pop_back();
    const int32_t op = exploration_.best_supporter(fact);
    if (op < 0 || op_mark_[op] == epoch_) continue;  // a fact of the state, or op counted
    op_mark_[op] = epoch_;
    plan_.push_back(op);
    cost_ += exploration_.cost(op);
    bool applicable = true;
    for (int32_t pre : exploration_.preconditions(op)) {
      if (exploration_.best_supporter(pre) >= 0) applicable = false;
      if (fact_mark_[pre] != epoch_) {
        fact_mark_[pre] = epoch_;
        stack_.push_back(pre);
      }
    }
    if (applicable) applicable_.push_back(op);
  }
  return true;
}

void RelaxedPlanner::added_facts(StateView state, std::vector<int32_t>& facts) const {
  facts.clear();
  for (int32_t op : plan_) {
    for (const FactPair& e : task_.operators[op].effects) {
      if (state[e.var] != e.value) facts.push_back(exploration_.fact_id(e.var, e.value));
    }
  }
  std::sort(facts.begin(), facts.end());
  facts.erase(std::unique(facts.begin(), facts.end()), facts.end());
}

}  // namespace flax::search
