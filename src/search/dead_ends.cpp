// Unsolvability proofs from projections (contract in flax/search.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "flax/search.hpp"
#include "search/projection.hpp"

namespace flax {

namespace {

// Whether the projection on `pattern` (mutex-aware) leaves the initial state without a path to
// the goal; false when the deadline stopped its construction.
bool dead_end_in(const GroundTask& task, std::vector<int32_t> pattern,
                 const std::vector<int64_t>& costs, const Deadline& deadline, int64_t* states) {
  const search::Projection projection(task, std::move(pattern), /*use_mutexes=*/true, deadline);
  *states = projection.num_states();
  if (projection.interrupted()) return false;
  const std::vector<int64_t> distance = projection.goal_distances(costs);
  return distance[projection.abstract_state(task.initial_state)] == search::kNoPath;
}

}  // namespace

std::optional<std::string> projection_unsolvability_proof(const GroundTask& task,
                                                          const ProjectionProofLimits& limits) {
  if (limits.max_states <= 0 || task.num_operators() > limits.max_operators) return std::nullopt;
  std::vector<int64_t> costs(task.operators.size());
  for (size_t o = 0; o < task.operators.size(); ++o) costs[o] = task.operators[o].cost;
  std::vector<char> seeded(task.num_variables(), 0);
  for (const FactPair& goal : task.goal) {
    if (seeded[goal.var]) continue;
    if (limits.deadline.expired()) return std::nullopt;
    const FactPair seed[] = {goal};
    std::vector<int32_t> pattern = search::select_pattern(task, limits.max_states, seed, /*multi_valued_only=*/true);
    for (int32_t v : pattern) {
      for (const FactPair& g : task.goal) seeded[g.var] = seeded[g.var] || g.var == v;
    }
    int64_t states = 0;
    if (dead_end_in(task, pattern, costs, limits.deadline, &states)) {
      return fmt::format("the projection on {} variables ({} abstract states) around the goal "
                         "variable {} has no path from the initial state to the goal",
                         pattern.size(), states, goal.var);
    }
  }
  return std::nullopt;
}

}  // namespace flax
