// solve(): ground, search, translate to the full task, validate there once (contract in
// include/flax/solve.hpp).

#include "flax/solve.hpp"

#include <algorithm>
#include <chrono>
#include <new>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <fmt/format.h>

#include "flax/errors.hpp"

namespace flax {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

Plan to_lifted_plan(const GroundTask& ground_task, const std::vector<int32_t>& operator_ids) {
  Plan plan;
  plan.steps.reserve(operator_ids.size());
  for (int32_t id : operator_ids) {
    const GroundOperator& op = ground_task.operators[id];
    plan.steps.push_back(PlanStep{op.action, op.args});
  }
  return plan;
}

void finish_solved(const GroundTask& grounded, const SearchResult& searched, const LiftedTask& task,
                   const LiftedTask* full, SolveResult& result) {
  const auto validate_start = Clock::now();
  Plan plan = to_lifted_plan(grounded, searched.plan);
  result.search_cost = searched.plan_cost;
  std::optional<Plan> on_full = full ? translate_plan(plan, task, *full) : plan;
  if (!on_full) {
    result.invalid_reason = "the plan names an object or action the full task does not have";
  } else {
    const ValidationResult validation = validate(full ? *full : task, *on_full);
    if (validation.valid) {
      result.cost = validation.cost;
      result.plan_on_full = std::move(on_full);
    } else {
      result.invalid_reason = validation.message;
    }
  }
  result.plan = std::move(plan);
  result.validate_seconds = seconds_since(validate_start);
}

// Takes the grounding's outcome into `result`; false when there is nothing to search.
bool take_grounding(const GroundingResult& grounded, SolveResult& result) {
  result.grounding_status = grounded.status;
  if (grounded.status == GroundingStatus::kUnsolvable) {
    result.status = SearchStatus::kUnsolvable;
    result.detail = "grounding proved the task unsolvable: " + grounded.reason;
    return false;
  }
  if (grounded.status == GroundingStatus::kTimeLimit) {
    result.status = SearchStatus::kTimeLimit;
    return false;
  }
  result.grounded = true;
  return true;
}

// The check's search: blind, capped in expansions and in time.
SearchResult exhaustive_check(const GroundTask& task, const SearchOptions& options,
                              const ExhaustiveCheck& check) {
  SearchOptions blind = options;
  blind.engine = "astar-blind";
  blind.node_limit =
      options.node_limit > 0 ? std::min(options.node_limit, check.nodes) : check.nodes;
  if (!options.deadline.unlimited()) {
    blind.deadline = options.deadline.sooner(options.deadline.remaining_seconds() * check.share);
  }
  return run_search(task, blind);
}

void add_search_stats(const SearchStats& round, SearchStats& total) {
  total.expansions += round.expansions;
  total.evaluations += round.evaluations;
  total.generated += round.generated;
  total.registered_states += round.registered_states;
  total.work += round.work;
  total.goal_dead_ends += round.goal_dead_ends;
  total.seconds += round.seconds;
  total.peak_memory_kb = std::max(total.peak_memory_kb, round.peak_memory_kb);
  total.state_bytes = round.state_bytes;
  total.heuristic_seconds += round.heuristic_seconds;
  // Of the last task searched.
  if (round.initial_h >= 0) total.initial_h = round.initial_h;
  if (!round.heuristic.empty()) total.heuristic = round.heuristic;
}

// The exhaustive check first (when on), then the engine if the check could not decide; the
// check's effort is reported with the engine's.
SearchResult search_task(const GroundTask& task, const SearchOptions& options,
                         const ExhaustiveCheck& check, SolveResult& result) {
  if (check.nodes <= 0 || task.num_operators() > check.max_operators) {
    return run_search(task, options);
  }
  if (check.projection_states > 0) {
    const auto started = Clock::now();
    const auto proof = projection_unsolvability_proof(
        task, {.max_states = check.projection_states,
               .max_operators = check.projection_max_operators,
               .deadline = options.deadline.unlimited()
                               ? options.deadline
                               : options.deadline.sooner(options.deadline.remaining_seconds() *
                                                         check.projection_share)});
    if (proof) {
      result.decided_by_check = true;
      result.detail = "projection check: " + *proof;
      SearchResult proved;
      proved.status = SearchStatus::kUnsolvable;
      proved.stats.seconds = seconds_since(started);
      proved.stats.peak_memory_kb = process_peak_memory_kb();
      return proved;
    }
  }
  SearchResult checked = exhaustive_check(task, options, check);
  if (checked.status == SearchStatus::kSolved || checked.status == SearchStatus::kUnsolvable) {
    result.decided_by_check = true;
    if (checked.status == SearchStatus::kUnsolvable) {
      result.detail = fmt::format("exhaustive check: every one of the {} reachable states "
                                  "explored, none is a goal",
                                  checked.stats.registered_states);
    }
    return checked;
  }
  SearchResult searched = run_search(task, options);
  // The check's effort counts; the states, the initial value and the heuristic are the engine's.
  const SearchStats engine = searched.stats;
  add_search_stats(checked.stats, searched.stats);
  searched.stats.registered_states = engine.registered_states;
  searched.stats.initial_h = engine.initial_h;
  searched.stats.heuristic = engine.heuristic;
  return searched;
}

SolveResult solve_on(GroundingResult grounded, Clock::time_point start, const LiftedTask& task,
                     const LiftedTask* full, const SearchOptions& options,
                     const ExhaustiveCheck& check) {
  SolveResult result;
  result.grounding = grounded.stats;
  result.grounding.rounds = 1;
  if (take_grounding(grounded, result)) {
    SearchResult searched = search_task(grounded.task, options, check, result);
    result.search = searched.stats;
    result.status = searched.status;
    if (searched.status == SearchStatus::kSolved) {
      finish_solved(grounded.task, searched, task, full, result);
    }
  }
  result.seconds = seconds_since(start);
  return result;
}

// Under --memory-limit (RLIMIT_AS) an allocation can fail while grounding; unwinding has freed
// the partial tables, so there is room again to report it as the memory limit.
SolveResult out_of_memory(Clock::time_point start) {
  SolveResult result;
  result.status = SearchStatus::kMemoryLimit;
  result.detail = "memory ran out while grounding";
  result.seconds = seconds_since(start);
  return result;
}

SolveResult solve_on(const LiftedTask& task, const LiftedTask* full, const SearchOptions& options,
                     const ExhaustiveCheck& check) {
  const auto start = Clock::now();
  GroundingResult grounded;
  try {
    grounded = ground(task, options.deadline);
  } catch (const std::bad_alloc&) {
    return out_of_memory(start);
  }
  return solve_on(std::move(grounded), start, task, full, options, check);
}

// The policy's instance cap, lowered to fit a memory limit (about kBytesPerInstance each, the
// search's set-up included: docs/grounding.md, "The memory cap").
int64_t instance_cap(const GroundingPolicy& policy, const SearchOptions& options) {
  int64_t cap = policy.max_instances;
  if (options.memory_limit_mb > 0) {
    const int64_t fits = options.memory_limit_mb * 1024 * 1024 / GroundingPolicy::kBytesPerInstance;
    cap = cap > 0 ? std::min(cap, fits) : fits;
  }
  return std::max<int64_t>(cap, 0);
}

// Per object of `task`: whether the policy names it as a focus object; empty when the focused
// order is off or names no object of `task`.
std::vector<uint8_t> focus_flags(const LiftedTask& task, const GroundingPolicy& policy) {
  if (policy.focus == FocusMode::kOff || policy.focus_penalty <= 0 ||
      policy.focus_objects.empty()) {
    return {};
  }
  std::vector<uint8_t> flags(task.num_objects(), 0);
  bool any = false;
  for (const std::string& name : policy.focus_objects) {
    if (auto id = task.find_object(name)) {
      flags[*id] = 1;
      any = true;
    }
  }
  if (!any) flags.clear();
  return flags;
}

// Returns the heap's free pages to the system (glibc), so that a later search bounded by
// resident memory does not count what an earlier one freed.
void release_free_memory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

SolveResult solve_in_rounds(const LiftedTask& task, const LiftedTask* full,
                            const SearchOptions& options, const GroundingPolicy& policy,
                            const ExhaustiveCheck& check) {
  const auto start = Clock::now();
  SolveResult result;
  double ground_seconds = 0.0;
  double factor = policy.first_factor;
  // Once a round was cut, the task's exploration is known to exceed auto's threshold (that is
  // what let the round cut it): later rounds skip the capped whole-task attempt.
  bool known_too_big = policy.known_too_big;
  const int64_t max_instances = instance_cap(policy, options);
  // `deadline`, ended no later than the policy's cut deadline.
  auto cut_bounded = [&policy](const Deadline& deadline) {
    return policy.cut_deadline.end() < deadline.end() ? deadline.at(policy.cut_deadline.end())
                                                      : deadline;
  };
  // The focused order's flags, per object of `task` (empty: none of the names is in it).
  std::vector<uint8_t> preferred = focus_flags(task, policy);
  bool focused = !preferred.empty() && policy.focus == FocusMode::kAlways;
  for (int round = 1;; ++round, factor *= policy.growth) {
    PartialGroundingOptions partial{factor, 0, max_instances};
    if (policy.mode == GroundingMode::kAuto && !known_too_big) {
      partial.full_below = policy.auto_full_below;
    }
    if (focused) {
      partial.preferred_objects = preferred;
      partial.off_focus_penalty = policy.focus_penalty;
    }
    // Once the task is known to be cut, the policy's cut deadline bounds its rounds too.
    const Deadline ground_deadline =
        (known_too_big && (round > 1 || policy.cut_deadline_now)) ? cut_bounded(options.deadline)
                                                                  : options.deadline;
    GroundingResult grounded;
    try {
      grounded = ground_partial(task, partial, ground_deadline);
    } catch (const std::bad_alloc&) {
      SolveResult failed = out_of_memory(start);
      failed.search = result.search;
      return failed;
    }
    ground_seconds += grounded.stats.seconds;
    SearchStats searched_so_far = result.search;
    result = SolveResult();
    result.search = searched_so_far;
    result.grounding = grounded.stats;
    result.grounding.seconds = ground_seconds;
    result.grounding.rounds = round;
    const bool cut = grounded.stats.partial;
    // A capped round is the last: a larger factor would keep the same cheapest instances.
    const bool capped = cut && grounded.stats.capped;
    known_too_big = known_too_big || cut;
    // after-cap: the cap kept the cheapest instances in cost order; ground this round again,
    // same factor, in the focused order (the preferred objects' instances first), and stay
    // focused. The cost-ordered round is not searched.
    if (capped && !focused && !preferred.empty() && policy.focus == FocusMode::kAfterCap &&
        !options.deadline.expired()) {
      focused = true;
      factor /= policy.growth;
      continue;
    }
    if (!take_grounding(grounded, result)) {
      if (capped && grounded.status == GroundingStatus::kUnsolvable) {
        // The cheapest instances reach no goal: is the goal beyond the cap, or nowhere? On the
        // whole task the complete exploration of its atoms alone (no instances kept: it fits
        // where the round did not) decides; an unreachable goal proves the task unsolvable
        // (issue 19: a 30x30 maze whose goal cell is walled in ended at the cap in 7 s of a 60 s
        // budget). A pruned task's attempt still ends at the cap: proving each of PLOI's sets
        // unsolvable only kept PLOI going where the relax step was faster (20x20 #4, 30x30 #10).
        const bool whole_task = full == nullptr || task.num_objects() >= full->num_objects();
        std::optional<bool> reachable;
        if (whole_task) {
          const auto proof_start = Clock::now();
          reachable = goal_reachable_in_relaxation(task, ground_deadline);
          ground_seconds += seconds_since(proof_start);
          result.grounding.seconds = ground_seconds;
        }
        if (reachable && !*reachable) {
          result.status = SearchStatus::kUnsolvable;
          result.detail = fmt::format(
              "the goal is unreachable in the delete relaxation (the complete exploration of "
              "the task's atoms, past the memory cap of {} action instances)",
              max_instances);
          break;
        }
        result.status = SearchStatus::kMemoryLimit;
        result.detail = fmt::format("the goal lies beyond the memory cap of {} action instances "
                                    "(the {} cheapest{} reach no goal)",
                                    max_instances, grounded.stats.instances_seen,
                                    focused ? " in the focused order" : "");
        break;
      }
      if (cut && grounded.status == GroundingStatus::kUnsolvable) continue;
      break;
    }
    SearchOptions round_options = options;
    if (cut) round_options.deadline = cut_bounded(options.deadline);
    if (cut && !policy.cut_engine.empty()) round_options.engine = policy.cut_engine;
    // The cut rounds' memory bound, where the caller's own limit is not lower.
    const bool memory_bounded =
        cut && policy.cut_search_memory_mb > 0 &&
        (options.memory_limit_mb <= 0 || policy.cut_search_memory_mb < options.memory_limit_mb);
    if (memory_bounded) round_options.memory_limit_mb = policy.cut_search_memory_mb;
    if (cut && !capped) {
      round_options.deadline =
          round_options.deadline.sooner(round_options.deadline.remaining_seconds() *
                                        policy.round_share);
    }
    // On a cut task the check's "unsolvable" holds for that round only; the loop goes on.
    SearchResult searched = search_task(grounded.task, round_options, check, result);
    if (memory_bounded && searched.status == SearchStatus::kMemoryLimit &&
        !policy.memory_bound_engine.empty() && policy.memory_bound_engine != round_options.engine &&
        !round_options.deadline.expired()) {
      // The bound stopped this engine: the same round again with the leaner one, after giving
      // the first search's freed heap back to the system (resident memory is what is bounded).
      add_search_stats(searched.stats, result.search);
      release_free_memory();
      SearchOptions lean = round_options;
      lean.engine = policy.memory_bound_engine;
      searched = run_search(grounded.task, lean);
    }
    add_search_stats(searched.stats, result.search);
    result.status = searched.status;
    if (searched.status == SearchStatus::kSolved) {
      finish_solved(grounded.task, searched, task, full, result);
      break;
    }
    const bool final_status = searched.status == SearchStatus::kNodeLimit ||
                              searched.status == SearchStatus::kMemoryLimit;
    if (memory_bounded && searched.status == SearchStatus::kMemoryLimit) {
      // The bound, not the memory itself: ends the attempt as the instance cap does (and the
      // freed heap goes back, so that the next attempt starts below the bound).
      release_free_memory();
      result.grounding.capped = true;
      result.detail = fmt::format("the search of a cut round reached its memory bound of {} MiB",
                                  policy.cut_search_memory_mb);
    }
    if (capped && (searched.status == SearchStatus::kUnsolvable ||
                   searched.status == SearchStatus::kExhausted)) {
      // Not a proof (a sub-task's): the memory cap is what stopped the attempt.
      result.status = SearchStatus::kMemoryLimit;
      result.detail = fmt::format("no plan within the memory cap of {} action instances{}",
                                  max_instances, focused ? " (focused order)" : "");
    }
    if (!cut || capped || final_status || cut_bounded(options.deadline).expired()) break;
  }
  result.seconds = seconds_since(start);
  return result;
}

}  // namespace

SolveResult solve(const LiftedTask& task, const SearchOptions& options) {
  return solve_on(task, nullptr, options, {});
}

SolveResult solve(const LiftedTask& task, const LiftedTask& full, const SearchOptions& options) {
  return solve_on(task, &full, options, {});
}

SolveResult solve(GroundingResult grounded, const LiftedTask& task, const LiftedTask& full,
                  const SearchOptions& options, const ExhaustiveCheck& check) {
  const auto start = Clock::now() - std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(grounded.stats.seconds));
  return solve_on(std::move(grounded), start, task, &full, options, check);
}

SolveResult solve(const LiftedTask& task, const LiftedTask& full, const SearchOptions& options,
                  const GroundingPolicy& grounding, const ExhaustiveCheck& check) {
  const LiftedTask* on_full = &full == &task ? nullptr : &full;
  if (grounding.mode == GroundingMode::kFull) return solve_on(task, on_full, options, check);
  return solve_in_rounds(task, on_full, options, grounding, check);
}

const char* to_string(GroundingMode mode) {
  switch (mode) {
    case GroundingMode::kAuto: return "auto";
    case GroundingMode::kFull: return "full";
    case GroundingMode::kPartial: return "partial";
  }
  return "?";
}

const char* to_string(FocusMode mode) {
  switch (mode) {
    case FocusMode::kOff: return "off";
    case FocusMode::kAfterCap: return "after-cap";
    case FocusMode::kAlways: return "always";
  }
  return "?";
}

FocusMode parse_focus_mode(const std::string& name) {
  for (FocusMode mode : {FocusMode::kOff, FocusMode::kAfterCap, FocusMode::kAlways}) {
    if (name == to_string(mode)) return mode;
  }
  throw FlaxError(ExitCode::kUsage,
                  "unknown focus order '" + name + "', expected off, after-cap or always");
}

GroundingMode parse_grounding_mode(const std::string& name) {
  for (GroundingMode mode : {GroundingMode::kAuto, GroundingMode::kFull, GroundingMode::kPartial}) {
    if (name == to_string(mode)) return mode;
  }
  if (name == "lifted") {
    throw FlaxError(ExitCode::kUsage,
                    "grounding 'lifted' is not available: Flax has no lifted successor generator "
                    "(docs/grounding.md says why partial grounding was built instead); expected "
                    "auto, full or partial");
  }
  throw FlaxError(ExitCode::kUsage,
                  "unknown grounding '" + name + "', expected auto, full or partial");
}

}  // namespace flax
