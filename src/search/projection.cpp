// Projections onto a pattern (contract in projection.hpp).
#include "search/projection.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <utility>

namespace flax::search {

std::vector<int32_t> select_pattern(const GroundTask& task, int64_t max_states) {
  return select_pattern(task, max_states, task.goal, false);
}

std::vector<int32_t> select_pattern(const GroundTask& task, int64_t max_states,
                                    std::span<const FactPair> seeds, bool multi_valued_only) {
  const int32_t vars = task.num_variables();
  std::vector<int32_t> pattern;
  std::vector<char> in(vars, 0), excluded(vars, 0);
  int64_t states = 1;
  auto try_add = [&](int32_t v) {
    const int64_t d = task.variables[v].domain_size();
    if (states * d > max_states) {
      excluded[v] = 1;
      return;
    }
    states *= d;
    in[v] = 1;
    pattern.push_back(v);
  };
  for (const FactPair& g : seeds) {
    if (!in[g.var] && !excluded[g.var]) try_add(g.var);
  }
  std::vector<int64_t> count(vars);
  for (;;) {
    std::fill(count.begin(), count.end(), 0);
    for (const GroundOperator& op : task.operators) {
      bool changes = false;
      for (const FactPair& e : op.effects) changes = changes || in[e.var];
      if (!changes) continue;
      for (const FactPair& p : op.preconditions) ++count[p.var];
    }
    int32_t best = -1;
    for (int32_t v = 0; v < vars; ++v) {
      if (in[v] || excluded[v] || count[v] == 0) continue;
      if (multi_valued_only && task.variables[v].domain_size() <= 2) continue;
      if (best < 0 || count[v] > count[best] ||
          (count[v] == count[best] &&
           task.variables[v].domain_size() < task.variables[best].domain_size())) {
        best = v;
      }
    }
    if (best < 0) break;
    try_add(best);
  }
  std::sort(pattern.begin(), pattern.end());
  return pattern;
}

namespace {

using Facts = std::vector<std::pair<int32_t, int32_t>>;  // (pattern position, value)

// Calls visit(state index) for every abstract state that agrees with `fixed` (values per
// position, -1 where free).
void for_each_state(const std::vector<int32_t>& fixed, const std::vector<int32_t>& domain,
                    const std::vector<int64_t>& multiplier,
                    const std::function<void(int64_t)>& visit) {
  const size_t k = fixed.size();
  std::vector<int32_t> values(k), free;
  for (size_t i = 0; i < k; ++i) {
    values[i] = fixed[i] >= 0 ? fixed[i] : 0;
    if (fixed[i] < 0) free.push_back(static_cast<int32_t>(i));
  }
  for (;;) {
    int64_t index = 0;
    for (size_t i = 0; i < k; ++i) index += multiplier[i] * values[i];
    visit(index);
    size_t j = 0;
    while (j < free.size()) {
      const int32_t pos = free[j];
      if (++values[pos] < domain[pos]) break;
      values[pos] = 0;
      ++j;
    }
    if (j == free.size()) return;
  }
}

}  // namespace

Projection::Projection(const GroundTask& task, std::vector<int32_t> pattern)
    : pattern_(std::move(pattern)) {
  const size_t k = pattern_.size();
  std::vector<int32_t> position(task.num_variables(), -1);
  std::vector<int32_t> domain(k);
  multiplier_.assign(k, 1);
  for (size_t i = 0; i < k; ++i) {
    position[pattern_[i]] = static_cast<int32_t>(i);
    domain[i] = task.variables[pattern_[i]].domain_size();
    multiplier_[i] = num_states_;
    num_states_ *= domain[i];
  }

  // Abstract operators, keyed by restricted preconditions and effects (effects that restate a
  // precondition are no change and dropped).
  std::map<std::pair<Facts, Facts>, std::vector<int32_t>> merged;
  for (int32_t o = 0; o < task.num_operators(); ++o) {
    const GroundOperator& op = task.operators[o];
    Facts pre, eff;
    for (const FactPair& p : op.preconditions) {
      if (position[p.var] >= 0) pre.emplace_back(position[p.var], p.value);
    }
    for (const FactPair& e : op.effects) {
      const int32_t pos = position[e.var];
      if (pos < 0) continue;
      bool restated = false;
      for (const auto& [ppos, pvalue] : pre) restated = restated || (ppos == pos && pvalue == e.value);
      if (!restated) eff.emplace_back(pos, e.value);
    }
    if (eff.empty()) continue;
    merged[{std::move(pre), std::move(eff)}].push_back(o);
  }

  // Transitions: counted, then filled.
  edge_begin_.assign(static_cast<size_t>(num_states_) + 1, 0);
  std::vector<std::pair<Facts, Facts>> keys;
  ops_begin_.push_back(0);
  for (auto& [key, ops] : merged) {
    keys.push_back(key);
    ground_ops_.insert(ground_ops_.end(), ops.begin(), ops.end());
    ops_begin_.push_back(static_cast<int32_t>(ground_ops_.size()));
  }
  std::vector<int32_t> fixed(k);
  auto transitions = [&](const std::function<void(int64_t, int64_t, int32_t)>& visit) {
    for (size_t a = 0; a < keys.size(); ++a) {
      const Facts& pre = keys[a].first;
      const Facts& eff = keys[a].second;
      std::fill(fixed.begin(), fixed.end(), -1);
      for (const auto& [pos, value] : pre) fixed[pos] = value;
      for_each_state(fixed, domain, multiplier_, [&](int64_t source) {
        int64_t target = source;
        for (const auto& [pos, value] : eff) {
          const int64_t old = (source / multiplier_[pos]) % domain[pos];
          target += multiplier_[pos] * (value - old);
        }
        if (target != source) visit(source, target, static_cast<int32_t>(a));
      });
    }
  };
  transitions([&](int64_t source, int64_t, int32_t) { ++edge_begin_[source + 1]; });
  for (int64_t s = 0; s < num_states_; ++s) edge_begin_[s + 1] += edge_begin_[s];
  edge_target_.resize(static_cast<size_t>(edge_begin_[num_states_]));
  edge_op_.resize(edge_target_.size());
  std::vector<int64_t> fill(edge_begin_.begin(), edge_begin_.end() - 1);
  transitions([&](int64_t source, int64_t target, int32_t a) {
    const int64_t slot = fill[source]++;
    edge_target_[slot] = static_cast<int32_t>(target);
    edge_op_[slot] = a;
  });

  // Abstract goal states.
  is_goal_.assign(static_cast<size_t>(num_states_), 0);
  std::fill(fixed.begin(), fixed.end(), -1);
  for (const FactPair& g : task.goal) {
    if (position[g.var] >= 0) fixed[position[g.var]] = g.value;
  }
  for_each_state(fixed, domain, multiplier_, [&](int64_t s) { is_goal_[s] = 1; });
}

void Projection::abstract_costs(std::span<const int64_t> op_costs, std::vector<int64_t>& out) const {
  const size_t ops = ops_begin_.size() - 1;
  out.resize(ops);
  for (size_t a = 0; a < ops; ++a) {
    int64_t best = kNoPath;
    for (int32_t i = ops_begin_[a]; i < ops_begin_[a + 1]; ++i) {
      best = std::min(best, op_costs[ground_ops_[i]]);
    }
    out[a] = best;
  }
}

std::vector<int64_t> Projection::goal_distances(std::span<const int64_t> op_costs) const {
  std::vector<int64_t> cost;
  abstract_costs(op_costs, cost);
  // Backward edges from the forward ones.
  const size_t states = static_cast<size_t>(num_states_);
  std::vector<int64_t> begin(states + 1, 0);
  for (size_t s = 0; s < states; ++s) {
    for (int64_t i = edge_begin_[s]; i < edge_begin_[s + 1]; ++i) ++begin[edge_target_[i] + 1];
  }
  for (size_t s = 0; s < states; ++s) begin[s + 1] += begin[s];
  std::vector<int32_t> from(edge_target_.size());
  std::vector<int64_t> edge_cost(edge_target_.size());
  std::vector<int64_t> fill(begin.begin(), begin.end() - 1);
  for (size_t s = 0; s < states; ++s) {
    for (int64_t i = edge_begin_[s]; i < edge_begin_[s + 1]; ++i) {
      const int64_t slot = fill[edge_target_[i]]++;
      from[slot] = static_cast<int32_t>(s);
      edge_cost[slot] = cost[edge_op_[i]];
    }
  }
  std::vector<int64_t> distance(states, kNoPath);
  using Item = std::pair<int64_t, int32_t>;
  std::vector<Item> heap;
  for (size_t s = 0; s < states; ++s) {
    if (is_goal_[s]) {
      distance[s] = 0;
      heap.emplace_back(0, static_cast<int32_t>(s));
    }
  }
  std::make_heap(heap.begin(), heap.end(), std::greater<>());
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), std::greater<>());
    const auto [d, s] = heap.back();
    heap.pop_back();
    if (d > distance[s]) continue;
    for (int64_t i = begin[s]; i < begin[s + 1]; ++i) {
      const int64_t nd = d + edge_cost[i];
      if (nd < distance[from[i]]) {
        distance[from[i]] = nd;
        heap.emplace_back(nd, from[i]);
        std::push_heap(heap.begin(), heap.end(), std::greater<>());
      }
    }
  }
  return distance;
}

std::vector<int64_t> Projection::saturated_costs(const std::vector<int64_t>& distances,
                                                 int32_t num_operators) const {
  std::vector<int64_t> abstract(ops_begin_.size() - 1, 0);
  for (int64_t s = 0; s < num_states_; ++s) {
    if (distances[s] == kNoPath) continue;
    for (int64_t i = edge_begin_[s]; i < edge_begin_[s + 1]; ++i) {
      const int64_t t = distances[edge_target_[i]];
      if (t == kNoPath) continue;
      abstract[edge_op_[i]] = std::max(abstract[edge_op_[i]], distances[s] - t);
    }
  }
  std::vector<int64_t> saturated(num_operators, 0);
  for (size_t a = 0; a + 1 < ops_begin_.size(); ++a) {
    for (int32_t i = ops_begin_[a]; i < ops_begin_[a + 1]; ++i) saturated[ground_ops_[i]] = abstract[a];
  }
  return saturated;
}

}  // namespace flax::search
