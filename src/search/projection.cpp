// Projections onto a pattern (contract in projection.hpp).
#include "search/projection.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <utility>

#include "search/setup_poller.hpp"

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

// The deadline a poller watches: the given one, or one that never expires.
static const Deadline& or_never(const Deadline* deadline) {
  static const Deadline never;
  return deadline ? *deadline : never;
}

Projection::Projection(const GroundTask& task, std::vector<int32_t> pattern,
                       const Deadline* deadline)
    : pattern_(std::move(pattern)) {
  // Every 2^4-th operator or abstract operator reads the clock: each visits at most
  // num_states_ abstract states (50,000 for astar-cegar-pdb), so a poll comes every few ms.
  SetupPoller poll(or_never(deadline), 4);
  poll.check();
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
    poll();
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
      poll();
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

std::vector<int64_t> Projection::goal_distances(std::span<const int64_t> op_costs,
                                                const Deadline* deadline) const {
  SetupPoller poll(or_never(deadline), 10);
  poll.check();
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
    poll();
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

namespace flax::search {

std::vector<int64_t> Projection::abstract_path(const std::vector<int64_t>& distances,
                                               std::span<const int64_t> op_costs,
                                               int64_t start) const {
  std::vector<int64_t> path{start};
  if (distances[static_cast<size_t>(start)] == kNoPath) return path;
  std::vector<int64_t> cost;
  abstract_costs(op_costs, cost);
  std::vector<char> seen(static_cast<size_t>(num_states_), 0);
  int64_t s = start;
  while (!is_goal_[static_cast<size_t>(s)]) {
    seen[static_cast<size_t>(s)] = 1;
    int64_t next = -1;
    for (int64_t i = edge_begin_[s]; i < edge_begin_[s + 1]; ++i) {
      const int64_t t = distances[edge_target_[i]];
      if (t == kNoPath || cost[edge_op_[i]] == kNoPath) continue;
      if (cost[edge_op_[i]] + t == distances[s]) {
        next = edge_target_[i];
        break;
      }
    }
    if (next < 0 || seen[static_cast<size_t>(next)]) break;
    path.push_back(next);
    s = next;
  }
  return path;
}

std::vector<int32_t> Projection::step_operators(const std::vector<int64_t>& distances,
                                                std::span<const int64_t> op_costs, int64_t s,
                                                int64_t t) const {
  std::vector<int64_t> cost;
  abstract_costs(op_costs, cost);
  std::vector<int32_t> ops;
  for (int64_t i = edge_begin_[s]; i < edge_begin_[s + 1]; ++i) {
    if (edge_target_[i] != t || cost[edge_op_[i]] == kNoPath) continue;
    if (cost[edge_op_[i]] + distances[t] == distances[s]) ops.push_back(edge_op_[i]);
  }
  return ops;
}

std::vector<int32_t> refine_pattern(const GroundTask& task, std::vector<int32_t> pattern,
                                    int64_t max_states, int max_refinements,
                                    const Deadline* deadline) {
  SetupPoller poll(or_never(deadline), 6);
  constexpr int64_t kMaxRefinedTransitions = int64_t{1} << 24;
  const int32_t vars = task.num_variables();
  std::vector<char> in(vars, 0), skipped(vars, 0);
  int64_t states = 1;
  for (int32_t v : pattern) {
    in[v] = 1;
    states *= task.variables[v].domain_size();
  }
  std::vector<int64_t> costs(task.operators.size());
  for (size_t o = 0; o < costs.size(); ++o) costs[o] = task.operators[o].cost;
  // The variables a step's flaw names, best first: the failed preconditions of the step's task
  // operator with fewest of them (ties: the smallest sum of their domain sizes, then the first),
  // smaller domains first. On MazeNamo an abstract move merges a move (the cell ahead must be
  // empty) with the pushes of every obstacle (which must be there): the binary emptiness wins.
  auto flaw_variables = [&](std::span<const int32_t> ops, const std::vector<int32_t>& values,
                            int32_t* best_op) {
    std::vector<int32_t> best;
    int64_t best_size = 0;
    for (int32_t o : ops) {
      std::vector<int32_t> failed;
      int64_t size = 0;
      for (const FactPair& p : task.operators[o].preconditions) {
        if (values[p.var] != p.value) {
          failed.push_back(p.var);
          size += task.variables[p.var].domain_size();
        }
      }
      if (best.empty() || failed.size() < best.size() ||
          (failed.size() == best.size() && size < best_size)) {
        best = std::move(failed);
        best_size = size;
        *best_op = o;
      }
      if (best.empty()) break;
    }
    std::stable_sort(best.begin(), best.end(), [&](int32_t a, int32_t b) {
      return task.variables[a].domain_size() < task.variables[b].domain_size();
    });
    return best;
  };
  // At most how many transitions the projection on the pattern plus v would have: per task
  // operator that changes a pattern variable, the abstract states that agree with its
  // preconditions on the pattern (merging only lowers it). Keeps the transition table's memory
  // bounded on tasks with many operators that few pattern variables constrain.
  auto transitions_bound = [&](int32_t v) {
    const int64_t new_states = states * task.variables[v].domain_size();
    int64_t total = 0;
    for (const GroundOperator& op : task.operators) {
      poll();
      bool changes = false;
      for (const FactPair& e : op.effects) changes = changes || in[e.var] || e.var == v;
      if (!changes) continue;
      int64_t n = new_states;
      for (const FactPair& p : op.preconditions) {
        if (in[p.var] || p.var == v) n /= task.variables[p.var].domain_size();
      }
      total += n;
      if (total > kMaxRefinedTransitions) break;
    }
    return total;
  };
  for (int round = 0; round < max_refinements; ++round) {
    std::sort(pattern.begin(), pattern.end());
    poll.check();
    const Projection projection(task, pattern, deadline);
    const std::vector<int64_t> distances = projection.goal_distances(costs, deadline);
    const int64_t start = projection.abstract_state(task.initial_state);
    if (distances[static_cast<size_t>(start)] == kNoPath) break;
    const std::vector<int64_t> path = projection.abstract_path(distances, costs, start);
    std::vector<int32_t> values = task.initial_state;
    std::vector<int32_t> candidates;
    for (size_t step = 0; step + 1 < path.size(); ++step) {
      // Every task operator of every optimal abstract operator of this step, in order.
      std::vector<int32_t> ops;
      for (int32_t a : projection.step_operators(distances, costs, path[step], path[step + 1])) {
        const std::span<const int32_t> task_ops = projection.task_operators(a);
        ops.insert(ops.end(), task_ops.begin(), task_ops.end());
      }
      if (ops.empty()) break;
      int32_t applicable = -1;
      for (int32_t o : ops) {
        bool ok = true;
        for (const FactPair& p : task.operators[o].preconditions) ok = ok && values[p.var] == p.value;
        if (ok) {
          applicable = o;
          break;
        }
      }
      if (applicable < 0) {
        // A flaw: note its variables, then go on as if the operator with fewest failed
        // preconditions had applied, to find the flaws further on (a flaw whose variables
        // are all too large for the budget does not end the refinement).
        int32_t forced = -1;
        const std::vector<int32_t> flaw = flaw_variables(ops, values, &forced);
        candidates.insert(candidates.end(), flaw.begin(), flaw.end());
        applicable = forced;
      }
      for (const FactPair& e : task.operators[applicable].effects) values[e.var] = e.value;
    }
    {
      for (const FactPair& g : task.goal) {
        if (values[g.var] != g.value) candidates.push_back(g.var);
      }
    }
    int32_t chosen = -1;
    for (int32_t v : candidates) {
      if (in[v] || skipped[v]) continue;
      if (states * task.variables[v].domain_size() > max_states ||
          transitions_bound(v) > kMaxRefinedTransitions) {
        skipped[v] = 1;
        continue;
      }
      chosen = v;
      break;
    }
    if (chosen < 0) break;
    in[chosen] = 1;
    states *= task.variables[chosen].domain_size();
    pattern.push_back(chosen);
  }
  std::sort(pattern.begin(), pattern.end());
  return pattern;
}

}  // namespace flax::search
