// h^max, h^add, h^FF and blind: the heuristics built on the delete relaxation (and the one that
// is not). Every evaluation reuses the scratch arrays sized at construction.
#include <algorithm>
#include <limits>

#include "search/heuristic.hpp"
#include "search/delete_relaxed_exploration.hpp"

namespace flax::search {

namespace {

bool is_goal_state(const GroundTask& task, StateView state) {
  for (const FactPair& g : task.goal) {
    if (state[g.var] != g.value) return false;
  }
  return true;
}

class BlindHeuristic final : public Heuristic {
 public:
  BlindHeuristic(const GroundTask& task, CostType cost_type) : task_(task) {
    min_cost_ = 0;
    if (!task.operators.empty()) {
      min_cost_ = std::numeric_limits<int64_t>::max();
      for (const GroundOperator& op : task.operators) {
        min_cost_ = std::min(min_cost_, operator_cost(op, cost_type));
      }
    }
  }
  std::string name() const override { return "blind"; }
  int64_t evaluate(StateView state, StateId, std::vector<int32_t>*) override {
    return is_goal_state(task_, state) ? 0 : min_cost_;
  }

 private:
  const GroundTask& task_;
  int64_t min_cost_;
};

class CostHeuristic final : public Heuristic {
 public:
  CostHeuristic(const GroundTask& task, CostType cost_type, RelaxedExploration::Mode mode)
      : exploration_(task, cost_type), mode_(mode) {}
  std::string name() const override {
    return mode_ == RelaxedExploration::Mode::kMax ? "hmax" : "hadd";
  }
  int64_t evaluate(StateView state, StateId, std::vector<int32_t>*) override {
    if (!exploration_.explore(state, mode_)) return kDeadEnd;
    return exploration_.goal_cost(mode_);
  }

 private:
  RelaxedExploration exploration_;
  RelaxedExploration::Mode mode_;
};

// h^FF: the cost of a relaxed plan read off the h^add best supporters, each operator counted
// once. Preferred operators: relaxed-plan operators applicable in the state.
class FFHeuristic final : public Heuristic {
 public:
  FFHeuristic(const GroundTask& task, CostType cost_type)
      : exploration_(task, cost_type),
        fact_mark_(exploration_.num_facts(), 0),
        op_mark_(exploration_.num_operators(), 0) {
    stack_.reserve(exploration_.num_facts());
  }
  std::string name() const override { return "ff"; }

  int64_t evaluate(StateView state, StateId, std::vector<int32_t>* preferred) override {
    if (!exploration_.explore(state, RelaxedExploration::Mode::kAdd)) return kDeadEnd;
    if (++epoch_ == 0) {  // wrapped: forget every mark
      std::fill(fact_mark_.begin(), fact_mark_.end(), 0);
      std::fill(op_mark_.begin(), op_mark_.end(), 0);
      epoch_ = 1;
    }
    int64_t total = 0;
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
      total += exploration_.cost(op);
      bool applicable = true;
      for (int32_t pre : exploration_.preconditions(op)) {
        if (exploration_.best_supporter(pre) >= 0) applicable = false;
        if (fact_mark_[pre] != epoch_) {
          fact_mark_[pre] = epoch_;
          stack_.push_back(pre);
        }
      }
      if (preferred && applicable) preferred->push_back(op);
    }
    return total;
  }

 private:
  RelaxedExploration exploration_;
  std::vector<uint32_t> fact_mark_;
  std::vector<uint32_t> op_mark_;
  std::vector<int32_t> stack_;
  uint32_t epoch_ = 0;
};

}  // namespace

std::unique_ptr<Heuristic> make_blind(const GroundTask& task, CostType cost_type) {
  return std::make_unique<BlindHeuristic>(task, cost_type);
}
std::unique_ptr<Heuristic> make_hmax(const GroundTask& task, CostType cost_type) {
  return std::make_unique<CostHeuristic>(task, cost_type, RelaxedExploration::Mode::kMax);
}
std::unique_ptr<Heuristic> make_hadd(const GroundTask& task, CostType cost_type) {
  return std::make_unique<CostHeuristic>(task, cost_type, RelaxedExploration::Mode::kAdd);
}
std::unique_ptr<Heuristic> make_hff(const GroundTask& task, CostType cost_type) {
  return std::make_unique<FFHeuristic>(task, cost_type);
}

}  // namespace flax::search
