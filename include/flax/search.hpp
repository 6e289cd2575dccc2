// Search: engines and heuristics over a GroundTask.
//
// Configurations (SearchOptions::engine):
//   lama-first   lazy greedy best-first search, alternating h^FF and landmark count, preferred
//                operators with boosting (the default)
//   gbfs-ff      eager greedy best-first search with h^FF and preferred operators
//   astar-lmcut  A* with LM-cut (optimal)
//   astar-blind  A* with the blind heuristic (optimal)
//   astar-hmax   A* with h^max (optimal)
// Every engine honours the Deadline, the memory limit and the node limit, and is deterministic.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "flax/deadline.hpp"
#include "flax/ground_task.hpp"

namespace flax {

enum class SearchStatus { kSolved, kUnsolvable, kTimeLimit, kMemoryLimit, kNodeLimit };

const char* to_string(SearchStatus status);

struct SearchOptions {
  std::string engine = "lama-first";
  Deadline deadline;
  int64_t memory_limit_mb = 0;   // 0: no limit
  int64_t node_limit = 0;        // max expansions; 0: no limit
};

struct SearchStats {
  int64_t expansions = 0;
  int64_t evaluations = 0;
  int64_t generated = 0;
  int64_t registered_states = 0;
  double seconds = 0.0;
  int64_t peak_memory_kb = 0;    // of the process, at the end of search
  int64_t state_bytes = 0;
};

struct SearchResult {
  SearchStatus status = SearchStatus::kUnsolvable;
  std::vector<int32_t> plan;     // operator ids into GroundTask::operators
  int64_t plan_cost = 0;
  SearchStats stats;
};

// Throws FlaxError(kUsage) for an unknown engine name.
SearchResult search(const GroundTask& task, const SearchOptions& options);

// The list of engine names accepted by search().
std::vector<std::string> search_engines();

}  // namespace flax
