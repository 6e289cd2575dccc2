// solve(): the one way Flax turns a lifted task into a validated plan. Ground, search, map the
// plan back to the full task, validate it there once, with its cost. The methods, the label
// generator, the dataset builder and the tests all call this; nothing else chains the grounder,
// the search and the validator by hand.
//
// Contract:
// - `task` is what is grounded and searched; `full` (defaults to `task`) is what the plan must
//   hold on. A plan found on `task` is translated to `full` by object names (translate_plan) and
//   validated there exactly once; `plan_on_full` and `cost` are set only when it is valid, and
//   callers may trust them without validating again.
// - The one deadline of `options` covers grounding and search. Grounding that proves the task
//   unsolvable gives kUnsolvable (with `detail` saying why), grounding out of time kTimeLimit.
// - A found plan that does not hold on `full` is not an error here: `status` stays kSolved,
//   `plan` is the plan on `task`, and `invalid_reason` says why it failed on `full`. Whether that
//   is a bug (task == full) or an expected outcome of pruning (a restriction) is the caller's call.
// - Deterministic: the same task and options give the same plan and the same expansions.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "flax/deadline.hpp"
#include "flax/ground_task.hpp"
#include "flax/lifted_task.hpp"
#include "flax/plan.hpp"
#include "flax/search.hpp"

namespace flax {

struct SolveResult {
  SearchStatus status = SearchStatus::kTimeLimit;
  bool grounded = false;                   // grounding finished with a task to search
  GroundingStatus grounding_status = GroundingStatus::kOk;
  std::optional<Plan> plan;                // the plan on the task searched, when solved
  std::optional<Plan> plan_on_full;        // set only when valid on the full task
  int64_t cost = 0;                        // the validator's cost of plan_on_full
  int64_t search_cost = 0;                 // the cost the search reported for `plan`
  std::string invalid_reason;              // solved, but not valid on the full task: why
  GroundingStats grounding;
  SearchStats search;
  double seconds = 0.0;                    // wall time of the whole call
  double validate_seconds = 0.0;           // of which: translation and validation
  std::string detail;                      // e.g. why grounding proved the task unsolvable
  bool decided_by_check = false;           // the exhaustive check proved or solved it
};

// A cheap complete check before the engine, for pruned subtasks (docs/methods.md, "No wasted
// slices"): a blind uniform-cost search of at most `nodes` expansions and `share` of the time
// left. Blind search has no dead ends to trust, so an empty open list proves the task
// unsolvable in milliseconds where the engine's heuristic (h^FF, landmarks) would wander the
// same small state space for its whole slice; a plan it finds is optimal and kept. Anything else
// (the node or time cap) hands the task to the engine, having cost at most the cap.
// A task of more than `max_operators` operators is not checked: the blind search's own set-up
// (its successor generator) costs about 0.75 s of CPU per million operators before its first
// expansion, and no such task was ever decided by the check (issue 19: the largest decided in the
// fifth session's 20x20-50x50 runs had 147k operators).
//
// Before the blind search, when `projection_states` > 0: projection_unsolvability_proof()
// (flax/search.hpp) with that many abstract states per projection, on tasks of at most
// `projection_max_operators` operators, within `projection_share` of the time left. It proves
// in milliseconds what blind search cannot exhaust, e.g. a pruned Sokoban grid where a goal box
// can no longer reach its cell.
struct ExhaustiveCheck {
  int64_t nodes = 0;     // 0: no check
  double share = 0.1;    // of the deadline's time left, when the deadline is finite
  int64_t max_operators = 500000;
  int64_t projection_states = 0;  // 0: no projection proof
  int64_t projection_max_operators = 200000;
  double projection_share = 0.01;
};

// `options.deadline` bounds grounding and search together.
SolveResult solve(const LiftedTask& task, const SearchOptions& options);
// Plans on `task` (a restriction or relaxation of `full`) and validates the plan on `full`.
SolveResult solve(const LiftedTask& task, const LiftedTask& full, const SearchOptions& options);
// As above, with `grounded` the caller's grounding of `task` (e.g. derived by FullGrounding,
// flax/ground_restrict.hpp; its stats are the result's), and the exhaustive check first.
SolveResult solve(GroundingResult grounded, const LiftedTask& task, const LiftedTask& full,
                  const SearchOptions& options, const ExhaustiveCheck& check);

// How solve() grounds `task` (docs/grounding.md, "Choosing the grounding"):
//   full     ground() everything, then search (what the two overloads above do);
//   partial  rounds: ground_partial() with bound factor first_factor * growth^k, search the
//            sub-task with round_share of the time left; a plan ends it, anything else but a
//            node or memory limit starts round k+1; a round that cut nothing is final;
//   auto     partial, where a task whose complete exploration finds at most auto_full_below
//            action instances is grounded whole in round 0 (so it is exactly `full`).
// "Unsolvable" is only reported from a round that cut nothing: a sub-task's is not the task's.
enum class GroundingMode { kAuto, kFull, kPartial };
const char* to_string(GroundingMode mode);  // "auto", "full", "partial"
// Throws FlaxError(kUsage) naming the accepted values (and why "lifted" is not one of them).
GroundingMode parse_grounding_mode(const std::string& name);

// When a cut round explores in the focused order (GroundingPolicy::focus_objects; docs/
// grounding.md, "The focused order"):
//   off        never: every cut round is cost-ordered (h^add);
//   after-cap  from the first round that the memory cap cut on: that round is grounded again in
//              the focused order at the same factor (the cap kept the cheapest instances and
//              they were not enough), and every later round stays focused;
//   always     every cut round.
enum class FocusMode { kOff, kAfterCap, kAlways };
const char* to_string(FocusMode mode);  // "off", "after-cap", "always"
// Throws FlaxError(kUsage) naming the accepted values.
FocusMode parse_focus_mode(const std::string& name);

struct GroundingPolicy {
  GroundingMode mode = GroundingMode::kFull;
  int64_t auto_full_below = 600000;
  double first_factor = 1.0;
  double growth = 2.0;
  double round_share = 0.5;
  // auto: the caller knows that the task's exploration passes auto_full_below (a restriction of
  // it to fewer objects did: relaxed reachability only grows with objects), so round 0 skips
  // the capped whole-task attempt and goes straight to the cut.
  bool known_too_big = false;
  // The memory cap (partial and auto rounds): a round keeps at most about this many action
  // instances, the cheapest in the cost-ordered exploration, even below its bound, and is then the
  // last round (a larger factor would keep the same instances): its search gets all the time
  // left, and if the goal lies beyond the cap or that sub-task has no plan, the attempt ends with
  // kMemoryLimit (not a proof of anything). 0: no cap. A memory limit of the search options
  // (SearchOptions::memory_limit_mb) lowers it to memory_limit_mb MiB / kBytesPerInstance.
  // The default, 1.5M, keeps a 50x50 MazeNamo round within about 1 GB (docs/grounding.md,
  // "The memory cap"); a task grounded whole (auto below auto_full_below, or full) is not capped.
  int64_t max_instances = 1500000;
  // The engine of a cut round's search (a task past auto_full_below, or any partial round that
  // cut); empty: the caller's SearchOptions::engine, as for a task grounded whole.
  std::string cut_engine{};
  // The focused order (issue 19): the objects the caller knows are relevant (by name: the task
  // may be a restriction; names it lacks are ignored), e.g. a rough plan's. In a focused round an
  // action instance's key is (level, h^add): its level is its dearest precondition's plus
  // focus_penalty per argument that is not a focus object, and keys compare level first, so the
  // instances a cut or capped round keeps are what the focus objects can do, then the fewest
  // steps out of them, each level in h^add order. Empty, kOff or a penalty of 0: cost order.
  // Only the methods' last steps set focus_objects (docs/grounding.md, "The focused order").
  std::vector<std::string> focus_objects = {};
  FocusMode focus = FocusMode::kAlways;
  int64_t focus_penalty = 1;
  // The memory bound of a cut round's search (issue 19; docs/grounding.md, "The search's memory
  // bound on cut rounds"): the round's search stops once the process's resident memory passes
  // this many MiB (SearchOptions::memory_limit_mb, where that is not lower already). The same
  // round is then searched again with memory_bound_engine (when set and not the engine that
  // stopped), under the same bound, for the time left; if that stops too (or there is none),
  // the attempt ends with kMemoryLimit as at the instance cap (GroundingStats::capped set: a
  // method's pruned last step then hands over to the fallback). At 50x50 MazeNamo BFWS's
  // searches of 5-14M expansions on focused rounds of 4,600-8,000 operators took runs to
  // 1.1-1.4 GB; lama-first solved one of them (#38) in 480k expansions and 236 MB. 0 (the
  // default): none; the methods set it for their last steps (MethodOptions::
  // last_step_search_memory_mb). A task grounded whole is not bounded.
  int64_t cut_search_memory_mb = 0;
  std::string memory_bound_engine = "lama-first";
  // A cut round ends by this deadline too (besides SearchOptions::deadline, whichever is
  // sooner): its search, and the grounding of the rounds after a cut one. With cut_deadline_now
  // and known_too_big (the caller knows the task passes auto's threshold), round 1's grounding
  // ends by it as well. Default: never. (flax's shorter step 1: MethodOptions::
  // cut_step1_fraction.)
  Deadline cut_deadline{};
  bool cut_deadline_now = false;
  static constexpr int64_t kBytesPerInstance = 700;
};

// The solve() above with the grounding chosen by `grounding`; SolveResult::grounding describes the
// last round (`rounds`, `partial`, and `seconds` summed over the rounds); `search` sums them.
// `check` runs before the engine in every round (on a cut round its "unsolvable" only moves on
// to the next round).
SolveResult solve(const LiftedTask& task, const LiftedTask& full, const SearchOptions& options,
                  const GroundingPolicy& grounding, const ExhaustiveCheck& check = {});

}  // namespace flax
