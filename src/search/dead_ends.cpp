// Unsolvability proofs from projections (contract in flax/search.hpp).
//
// Each projection is searched forward from the initial abstract state, its transitions made on
// the fly, and the search stops at the first abstract goal state: on the common case (no proof)
// that is a few abstract states, and a proof costs at most the reachable part of the projection.
#include <fmt/format.h>

#include <utility>
#include <vector>

#include "flax/search.hpp"
#include "flax/work_meter.hpp"
#include "search/projection.hpp"

namespace flax {

namespace {

using PatternFact = std::pair<int32_t, int32_t>;  // (position in the pattern, value)

struct AbstractOperator {
  std::vector<PatternFact> pre, eff, ruled_out;
};

enum class Reach { kGoal, kNoGoal, kInterrupted };

// Breadth-first search of the projection of `task` onto `pattern`, with every operator's
// preconditions outside the pattern ruling out the pattern facts proven mutex with them.
Reach explore(const GroundTask& task, const std::vector<int32_t>& pattern,
              const Deadline& deadline, int64_t* states_seen) {
  const int32_t vars = task.num_variables();
  const size_t k = pattern.size();
  std::vector<int32_t> position(vars, -1), domain(k);
  std::vector<int64_t> multiplier(k);
  int64_t num_states = 1;
  for (size_t i = 0; i < k; ++i) {
    position[pattern[i]] = static_cast<int32_t>(i);
    domain[i] = task.variables[pattern[i]].domain_size();
    multiplier[i] = num_states;
    num_states *= domain[i];
  }
  // Facts of all variables, numbered var by var.
  std::vector<int32_t> fact_offset(vars + 1, 0);
  for (int32_t v = 0; v < vars; ++v) {
    fact_offset[v + 1] = fact_offset[v] + task.variables[v].domain_size();
  }
  std::vector<std::vector<PatternFact>> partners(fact_offset[vars]);
  for (const std::vector<FactPair>& group : task.mutex_groups) {
    std::vector<PatternFact> inside;
    for (const FactPair& f : group) {
      if (position[f.var] >= 0) inside.emplace_back(position[f.var], f.value);
    }
    if (inside.empty()) continue;
    for (const FactPair& f : group) {
      if (position[f.var] >= 0) continue;
      auto& list = partners[fact_offset[f.var] + f.value];
      list.insert(list.end(), inside.begin(), inside.end());
    }
  }

  // Abstract operators, filed under their first pattern precondition (or under "always").
  std::vector<int32_t> bucket_offset(k + 1, 0);
  for (size_t i = 0; i < k; ++i) bucket_offset[i + 1] = bucket_offset[i] + domain[i];
  std::vector<std::vector<int32_t>> buckets(bucket_offset[k]);
  std::vector<int32_t> always;
  std::vector<AbstractOperator> ops;
  for (int32_t o = 0; o < task.num_operators(); ++o) {
    if ((o & 4095) == 4095 && (count_work(4096), deadline.expired())) return Reach::kInterrupted;
    const GroundOperator& op = task.operators[o];
    AbstractOperator a;
    for (const FactPair& e : op.effects) {
      if (position[e.var] >= 0) a.eff.emplace_back(position[e.var], e.value);
    }
    if (a.eff.empty()) continue;
    for (const FactPair& p : op.preconditions) {
      if (position[p.var] >= 0) {
        a.pre.emplace_back(position[p.var], p.value);
      } else {
        const auto& list = partners[fact_offset[p.var] + p.value];
        a.ruled_out.insert(a.ruled_out.end(), list.begin(), list.end());
      }
    }
    const int32_t id = static_cast<int32_t>(ops.size());
    if (a.pre.empty()) {
      always.push_back(id);
    } else {
      buckets[bucket_offset[a.pre[0].first] + a.pre[0].second].push_back(id);
    }
    ops.push_back(std::move(a));
  }

  std::vector<int32_t> goal_value(k, -1);
  for (const FactPair& g : task.goal) {
    if (position[g.var] >= 0) goal_value[position[g.var]] = g.value;
  }
  std::vector<int32_t> values(k);
  auto decode = [&](int64_t s) {
    for (size_t i = 0; i < k; ++i) values[i] = static_cast<int32_t>((s / multiplier[i]) % domain[i]);
  };
  auto is_goal = [&]() {
    for (size_t i = 0; i < k; ++i) {
      if (goal_value[i] >= 0 && values[i] != goal_value[i]) return false;
    }
    return true;
  };

  int64_t init = 0;
  for (size_t i = 0; i < k; ++i) init += multiplier[i] * task.initial_state[pattern[i]];
  std::vector<char> seen(static_cast<size_t>(num_states), 0);
  std::vector<int64_t> queue{init};
  seen[init] = 1;
  decode(init);
  if (is_goal()) return Reach::kGoal;
  for (size_t head = 0; head < queue.size(); ++head) {
    if ((head & 1023) == 1023 && (count_work(1024), deadline.expired())) return Reach::kInterrupted;
    const int64_t s = queue[head];
    decode(s);
    auto try_op = [&](int32_t id) -> bool {
      const AbstractOperator& a = ops[id];
      for (const auto& [pos, value] : a.pre) {
        if (values[pos] != value) return false;
      }
      for (const auto& [pos, value] : a.ruled_out) {
        if (values[pos] == value) return false;
      }
      int64_t t = s;
      for (const auto& [pos, value] : a.eff) t += multiplier[pos] * (value - values[pos]);
      if (seen[t]) return false;
      seen[t] = 1;
      queue.push_back(t);
      // The goal test on t's values, without disturbing `values` (s's).
      for (size_t i = 0; i < k; ++i) {
        if (goal_value[i] < 0) continue;
        if ((t / multiplier[i]) % domain[i] != goal_value[i]) return false;
      }
      return true;
    };
    for (size_t i = 0; i < k; ++i) {
      for (int32_t id : buckets[bucket_offset[i] + values[i]]) {
        if (try_op(id)) return Reach::kGoal;
      }
    }
    for (int32_t id : always) {
      if (try_op(id)) return Reach::kGoal;
    }
  }
  *states_seen = static_cast<int64_t>(queue.size());
  return Reach::kNoGoal;
}

}  // namespace

std::optional<std::string> projection_unsolvability_proof(const GroundTask& task,
                                                          const ProjectionProofLimits& limits) {
  if (limits.max_states <= 0 || task.num_operators() > limits.max_operators) return std::nullopt;
  std::vector<char> covered(task.num_variables(), 0);
  for (const FactPair& goal : task.goal) {
    if (covered[goal.var]) continue;
    if (limits.deadline.expired()) return std::nullopt;
    const FactPair seed[] = {goal};
    const std::vector<int32_t> pattern =
        search::select_pattern(task, limits.max_states, seed, /*multi_valued_only=*/true);
    for (int32_t v : pattern) covered[v] = 1;
    int64_t reached = 0;
    const Reach reach = explore(task, pattern, limits.deadline, &reached);
    if (reach == Reach::kInterrupted) return std::nullopt;
    if (reach == Reach::kNoGoal) {
      return fmt::format("the projection on {} variables around goal variable {} reaches {} "
                         "abstract states from the initial state, none a goal",
                         pattern.size(), goal.var, reached);
    }
  }
  return std::nullopt;
}

}  // namespace flax
