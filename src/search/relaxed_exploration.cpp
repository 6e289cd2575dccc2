#include "search/relaxed_exploration.hpp"

#include <algorithm>
#include <functional>

namespace flax::search {

RelaxedExploration::RelaxedExploration(const GroundTask& task) {
  const int num_vars = task.num_variables();
  fact_offset_.resize(num_vars + 1);
  for (int v = 0; v < num_vars; ++v) {
    fact_offset_[v + 1] = fact_offset_[v] + task.variables[v].domain_size();
  }
  const int num_facts = fact_offset_[num_vars];
  const int num_ops = task.num_operators();

  pre_begin_.reserve(num_ops + 1);
  eff_begin_.reserve(num_ops + 1);
  std::vector<int32_t> consumer_count(num_facts, 0);
  for (const GroundOperator& op : task.operators) {
    pre_begin_.push_back(static_cast<int32_t>(pre_facts_.size()));
    eff_begin_.push_back(static_cast<int32_t>(eff_facts_.size()));
    for (const FactPair& pre : op.preconditions) {
      int32_t fact = fact_id(pre.var, pre.value);
      pre_facts_.push_back(fact);
      ++consumer_count[fact];
    }
    for (const FactPair& eff : op.effects) eff_facts_.push_back(fact_id(eff.var, eff.value));
    op_cost_.push_back(op.cost);
    num_pre_.push_back(static_cast<int32_t>(op.preconditions.size()));
    if (op.preconditions.empty()) no_pre_ops_.push_back(static_cast<int32_t>(op_cost_.size() - 1));
  }
  pre_begin_.push_back(static_cast<int32_t>(pre_facts_.size()));
  eff_begin_.push_back(static_cast<int32_t>(eff_facts_.size()));

  consumer_begin_.assign(num_facts + 1, 0);
  for (int f = 0; f < num_facts; ++f) consumer_begin_[f + 1] = consumer_begin_[f] + consumer_count[f];
  consumers_.resize(pre_facts_.size());
  std::vector<int32_t> fill(consumer_begin_.begin(), consumer_begin_.end() - 1);
  for (int op = 0; op < num_ops; ++op) {
    for (int32_t i = pre_begin_[op]; i < pre_begin_[op + 1]; ++i) {
      consumers_[fill[pre_facts_[i]]++] = op;
    }
  }

  is_goal_.assign(num_facts, 0);
  for (const FactPair& g : task.goal) {
    int32_t fact = fact_id(g.var, g.value);
    if (!is_goal_[fact]) goal_facts_.push_back(fact);
    is_goal_[fact] = 1;
  }
  fact_cost_.assign(num_facts, kUnreached);
  supporter_.assign(num_facts, -1);
  op_state_.resize(num_ops);
  for (int op = 0; op < num_ops; ++op) {
    op_reset_add_.push_back({op_cost_[op], num_pre_[op]});
    op_reset_max_.push_back({0, num_pre_[op]});
  }
}

void RelaxedExploration::push(int64_t key, int32_t fact) {
  ++queued_;
  if (key < kMaxBuckets) {
    if (key >= static_cast<int64_t>(buckets_.size())) buckets_.resize(key + 1);
    buckets_[key].push_back(fact);
    highest_bucket_ = std::max(highest_bucket_, key);
  } else {
    far_heap_.emplace_back(key, fact);
    std::push_heap(far_heap_.begin(), far_heap_.end(), std::greater<>{});
  }
}

int32_t RelaxedExploration::pop(int64_t& key) {
  --queued_;
  while (current_bucket_ <= highest_bucket_) {
    auto& bucket = buckets_[current_bucket_];
    if (!bucket.empty()) {
      key = current_bucket_;
      int32_t fact = bucket.back();
      bucket.pop_back();
      return fact;
    }
    ++current_bucket_;
  }
  std::pop_heap(far_heap_.begin(), far_heap_.end(), std::greater<>{});
  key = far_heap_.back().first;
  int32_t fact = far_heap_.back().second;
  far_heap_.pop_back();
  return fact;
}

bool RelaxedExploration::explore(std::span<const int32_t> state, Mode mode) {
  std::fill(fact_cost_.begin(), fact_cost_.end(), kUnreached);
  std::fill(supporter_.begin(), supporter_.end(), -1);
  const auto& reset = mode == Mode::kAdd ? op_reset_add_ : op_reset_max_;
  std::copy(reset.begin(), reset.end(), op_state_.begin());
  // Leftovers of an evaluation that stopped early.
  for (int64_t b = current_bucket_; b <= highest_bucket_; ++b) buckets_[b].clear();
  far_heap_.clear();
  current_bucket_ = 0;
  highest_bucket_ = -1;
  queued_ = 0;

  int goals_left = static_cast<int>(goal_facts_.size());
  if (goals_left == 0) return true;
  for (int v = 0; v < static_cast<int>(state.size()); ++v) {
    int32_t fact = fact_offset_[v] + state[v];
    fact_cost_[fact] = 0;
    push(0, fact);
  }
  for (int32_t op : no_pre_ops_) {
    const int64_t value = op_cost_[op];
    for (int32_t i = eff_begin_[op]; i < eff_begin_[op + 1]; ++i) {
      int32_t fact = eff_facts_[i];
      if (value < fact_cost_[fact]) {
        fact_cost_[fact] = value;
        supporter_[fact] = op;
        push(value, fact);
      }
    }
  }

  while (queued_ > 0) {
    int64_t key;
    const int32_t fact = pop(key);
    if (key > fact_cost_[fact]) continue;  // stale entry
    if (is_goal_[fact]) {
      // Each goal fact settles once: later entries for it are stale or carry the same key,
      // and a same-key duplicate would only arise from a second strict improvement, impossible.
      if (--goals_left == 0) break;
    }
    for (int32_t c = consumer_begin_[fact]; c < consumer_begin_[fact + 1]; ++c) {
      const int32_t op = consumers_[c];
      OpState& state_of_op = op_state_[op];
      if (mode == Mode::kAdd) {
        state_of_op.value += key;
      } else if (key > state_of_op.value) {
        state_of_op.value = key;
      }
      if (--state_of_op.unsatisfied != 0) continue;
      const int64_t value =
          mode == Mode::kAdd ? state_of_op.value : state_of_op.value + op_cost_[op];
      for (int32_t i = eff_begin_[op]; i < eff_begin_[op + 1]; ++i) {
        const int32_t effect = eff_facts_[i];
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
