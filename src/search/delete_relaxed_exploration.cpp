#include "search/delete_relaxed_exploration.hpp"

#include <algorithm>

#include "search/search_work.hpp"

namespace flax::search {

RelaxedExploration::RelaxedExploration(const GroundTask& task, CostType cost_type,
                                       const Deadline& deadline)
    : relaxed_(RelaxedTask::build(task, /*artificial=*/false, cost_type,
                                  RelaxedTask::Achievers::kNotIndexed, deadline)) {
  const int num_facts = relaxed_.num_facts;
  const int num_ops = relaxed_.num_ops;
  is_goal_.assign(num_facts, 0);
  for (int32_t fact : relaxed_.goal_facts) {
    if (!is_goal_[fact]) goal_facts_.push_back(fact);
    is_goal_[fact] = 1;
  }
  fact_cost_.assign(num_facts, kUnreached);
  supporter_.assign(num_facts, -1);
  op_state_.resize(num_ops);
  op_reset_add_.reserve(num_ops);
  op_reset_max_.reserve(num_ops);
  for (int op = 0; op < num_ops; ++op) {
    const int32_t num_pre = relaxed_.pre_begin[op + 1] - relaxed_.pre_begin[op];
    if (num_pre == 0) no_pre_ops_.push_back(op);
    op_reset_add_.push_back({relaxed_.cost[op], num_pre});
    op_reset_max_.push_back({0, num_pre});
  }
}

bool RelaxedExploration::explore(std::span<const int32_t> state, Mode mode) {
  std::fill(fact_cost_.begin(), fact_cost_.end(), kUnreached);
  std::fill(supporter_.begin(), supporter_.end(), -1);
  const auto& reset = mode == Mode::kAdd ? op_reset_add_ : op_reset_max_;
  std::copy(reset.begin(), reset.end(), op_state_.begin());
  queue_.clear();  // leftovers of an evaluation that stopped early

  // The work (search/search_work.hpp): the resets above (cheap per element), then one unit a
  // fact settled and an operator touched.
  uint64_t work = (fact_cost_.size() + op_state_.size()) / 8;
  struct Count {
    uint64_t& work;
    ~Count() { count_search_work(work); }
  } count{work};
  int goals_left = static_cast<int>(goal_facts_.size());
  if (goals_left == 0) return true;
  for (int v = 0; v < static_cast<int>(state.size()); ++v) {
    const int32_t fact = relaxed_.fact(v, state[v]);
    fact_cost_[fact] = 0;
    push(0, fact);
  }
  const int32_t* eff_begin = relaxed_.eff_begin.data();
  const int32_t* eff = relaxed_.eff.data();
  const int64_t* op_cost = relaxed_.cost.data();
  for (int32_t op : no_pre_ops_) {
    const int64_t value = op_cost[op];
    for (int32_t i = eff_begin[op]; i < eff_begin[op + 1]; ++i) {
      const int32_t fact = eff[i];
      if (value < fact_cost_[fact]) {
        fact_cost_[fact] = value;
        supporter_[fact] = op;
        push(value, fact);
      }
    }
  }

  const int32_t* consumer_begin = relaxed_.pre_of_begin.data();
  const int32_t* consumers = relaxed_.pre_of.data();
  while (!queue_.empty()) {
    const auto [key, fact] = queue_.pop();
    if (key > fact_cost_[fact]) continue;  // stale entry
    if (is_goal_[fact]) {
      // Each goal fact settles once: later entries for it are stale or carry the same key,
      // and a same-key duplicate would only arise from a second strict improvement, impossible.
      if (--goals_left == 0) break;
    }
    work += 1 + static_cast<uint64_t>(consumer_begin[fact + 1] - consumer_begin[fact]);
    for (int32_t c = consumer_begin[fact]; c < consumer_begin[fact + 1]; ++c) {
      const int32_t op = consumers[c];
      OpState& state_of_op = op_state_[op];
      if (mode == Mode::kAdd) {
        state_of_op.value += key;
      } else if (key > state_of_op.value) {
        state_of_op.value = key;
      }
      if (--state_of_op.unsatisfied != 0) continue;
      const int64_t value =
          mode == Mode::kAdd ? state_of_op.value : state_of_op.value + op_cost[op];
      for (int32_t i = eff_begin[op]; i < eff_begin[op + 1]; ++i) {
        const int32_t effect = eff[i];
        if (value < fact_cost_[effect]) {
          fact_cost_[effect] = value;
          supporter_[effect] = op;
          push(value, effect);
        }
      }
    }
  }
  return goals_left == 0;
}

int64_t RelaxedExploration::goal_cost(Mode mode) const {
  int64_t total = 0;
  for (int32_t fact : goal_facts_) {
    total = mode == Mode::kAdd ? total + fact_cost_[fact] : std::max(total, fact_cost_[fact]);
  }
  return total;
}

}  // namespace flax::search
