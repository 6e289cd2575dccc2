// Search: engines and heuristics over a GroundTask.
//
// run_search() configurations (SearchOptions::engine):
//   bfws         best-first width search BFWS(f5): novelty within (#goals, #relaxed-plan
//                subgoals) partitions (the default: kDefaultEngine; docs/search.md says why)
//   lama-first   lazy greedy best-first search, alternating h^FF and landmark count, preferred
//                operators with boosting
//   gbfs-ff      eager greedy best-first search with h^FF and preferred operators
//   astar-lmcut  A* with LM-cut (optimal)
//   astar-blind  A* with the blind heuristic (optimal)
//   astar-hmax   A* with h^max (optimal)
// Every engine honours the Deadline, the memory limit and the node limit, and is deterministic.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "flax/deadline.hpp"
#include "flax/ground_task.hpp"

namespace flax {

// kExhausted: the open list ran empty, but some state was pruned by a heuristic whose dead ends
// are not proofs, so unsolvability is not proven (exit code 12). kNodeLimit also maps to 12.
enum class SearchStatus { kSolved, kUnsolvable, kTimeLimit, kMemoryLimit, kNodeLimit, kExhausted };

// "solved", "unsolvable", "time-limit", "memory-limit", "node-limit", "exhausted" (the
// vocabulary of docs/stats-json.md).
const char* to_string(SearchStatus status);

// The engine every method, `flax plan` and the Python module use unless told otherwise.
inline constexpr const char* kDefaultEngine = "bfws";

struct SearchOptions {
  std::string engine = kDefaultEngine;
  Deadline deadline{};
  int64_t memory_limit_mb = 0;   // 0: no limit
  int64_t node_limit = 0;        // max expansions; 0: no limit
  // bfws only: never keep a successor whose operator puts a goal variable on a value from which
  // that variable's domain transition graph cannot reach its goal value (a dead end, and one in
  // the delete relaxation, so proofs stay proofs; docs/search.md, "Goal dead ends"). Off by
  // default: the methods turn it on for their pruned subtasks (MethodOptions::goal_dead_ends).
  bool prune_goal_dead_ends = false;
};

struct SearchStats {
  int64_t expansions = 0;
  int64_t evaluations = 0;
  int64_t generated = 0;
  int64_t registered_states = 0;
  // The search work counted (search_work_done(), flax/expansion_hook.hpp): deterministic units
  // of about a novelty pair test or a relaxed exploration step each.
  int64_t work = 0;
  double seconds = 0.0;
  int64_t peak_memory_kb = 0;    // of the process, at the end of search
  int64_t state_bytes = 0;
  // A*: the heuristic's value of the initial state (-1: not evaluated, or a dead end), and the
  // wall seconds spent inside heuristic evaluations (part of `seconds`).
  int64_t initial_h = -1;
  double heuristic_seconds = 0.0;
  // A*: the name of the heuristic it searched with ("lmcut", "pdb", ...; astar-auto's choice);
  // empty for the other engines.
  std::string heuristic;
  // bfws with goal dead ends pruned (SearchOptions::prune_goal_dead_ends): the new successors it
  // dropped because their operator put a goal variable on a value its domain transition graph
  // cannot lead back to the goal from (docs/search.md, "Goal dead ends"); 0 otherwise.
  int64_t goal_dead_ends = 0;
};

// The counters of the running search, readable from another thread: `flax plan`'s budget
// guard reports them when it must end a search that overran its deadline (docs/hardening.md).
// Every engine publishes them only while `enabled` is set (by flax plan, with one method; a
// portfolio runs several searches at once and leaves it off): at its start, every 256
// expansions and when it returns (A* also after its initial evaluation, with its initial h). No
// engine clears them: the caller that records the finished search's figures does (flax plan's
// step log, when it logs the step), so that a reader finds each search's figures in one place or
// the other. A step that runs several searches in turn (partial grounding's rounds) shows only
// the latest round's here, and of two searches taking turns (the full task alongside) the one
// that published last: an undercount, never a double count. (Until the fourteenth session only
// A* published, and a bfws search that overran its deadline was reported with zero counters.)
struct LiveSearchCounters {
  std::atomic<bool> enabled{false};
  std::atomic<int64_t> expansions{0};
  std::atomic<int64_t> evaluations{0};
  std::atomic<int64_t> generated{0};
  std::atomic<int64_t> initial_h{-1};
};
LiveSearchCounters& live_search_counters();

struct SearchResult {
  SearchStatus status = SearchStatus::kUnsolvable;
  std::vector<int32_t> plan;     // operator ids into GroundTask::operators
  int64_t plan_cost = 0;
  SearchStats stats;
};

// Throws FlaxError(kUsage) for an unknown engine name.
// Named run_search, not search: flax::search is the namespace of src/search (heuristic.hpp),
// and C++ forbids a function and a namespace of the same name in one scope.
SearchResult run_search(const GroundTask& task, const SearchOptions& options);

// The units one expansion counts on the portfolio's virtual clock (flax/work_meter.hpp) while
// run_search() searches `task` with `engine`: grows with its operators, since an evaluation walks
// them (src/search/search.cpp has the figures behind it).
uint64_t expansion_work_units_for(const GroundTask& task, const std::string& engine);

// A cheap proof that `task` has no plan (docs/methods.md, "No wasted slices"). For each goal
// variable in turn (skipping those already in an earlier pattern), the projection onto it and
// the variables that most often condition its changes (within `max_states` abstract states),
// with transitions ruled out by proven mutexes. Such a projection keeps every path of the task,
// so an initial state that reaches no abstract goal state proves the task unsolvable: in
// Sokoban-like tasks, a goal box that cannot be pushed to its goal cell even with every other
// box gone. Returns the proof's description, or nothing (no proof found; the deadline passed;
// more than `max_operators` operators, where the projections would cost too much).
struct ProjectionProofLimits {
  int64_t max_states = 0;  // 0: no proof attempted
  int64_t max_operators = 0;
  Deadline deadline{};
};
std::optional<std::string> projection_unsolvability_proof(const GroundTask& task,
                                                          const ProjectionProofLimits& limits);

// Peak resident memory of this process (VmHWM), in KiB; 0 where /proc is unavailable.
int64_t process_peak_memory_kb();

// The engine names run_search() accepts, in the order of the table above; the only list of them.
std::vector<std::string> search_engines();
// The same, as "bfws, lama-first, ..." for messages and --help.
std::string engine_list_text();

}  // namespace flax
