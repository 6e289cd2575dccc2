// ground_partial(): cost-bounded exploration, then the same stages as ground() (contract in
// include/flax/ground_task.hpp; design in docs/grounding.md, "Partial grounding").
#include <chrono>
#include <optional>

#include "flax/ground_task.hpp"
#include "ground/reachability.hpp"
#include "ground/stages.hpp"

namespace flax {

GroundingResult ground_partial(const LiftedTask& task, const PartialGroundingOptions& options,
                               const Deadline& deadline) {
  const auto start = std::chrono::steady_clock::now();
  GroundingResult result;
  grounding::ExploreOutcome outcome;
  bool focused = false;
  try {
    // A task under the size threshold is explored in explore()'s order, so the default path on
    // small tasks costs exactly what ground() costs; a larger one pays for the capped attempt.
    std::optional<grounding::Exploration> whole;
    if (options.full_below > 0) {
      whole = grounding::explore_capped(task, deadline, options.full_below);
    }
    if (whole) {
      grounding::finish_stages(task, std::move(*whole), deadline, result);
    } else {
      const bool focus = options.off_focus_penalty > 0 &&
                         static_cast<int>(options.preferred_objects.size()) == task.num_objects();
      const grounding::ExploreLimits limits{options.bound_factor, 0, options.max_instances,
                                            focus ? &options.preferred_objects : nullptr,
                                            focus ? options.off_focus_penalty : 0};
      focused = focus;
      grounding::Exploration explored =
          grounding::explore_bounded(task, deadline, limits, outcome);
      grounding::finish_stages(task, std::move(explored), deadline, result);
    }
  } catch (const grounding::TimeUp&) {
    result = GroundingResult();
    result.status = GroundingStatus::kTimeLimit;
    result.reason = "the deadline expired while grounding";
  }
  if (result.status != GroundingStatus::kOk) result.task = GroundTask();
  result.stats.partial = !outcome.complete;
  result.stats.goal_cost = outcome.goal_cost;
  result.stats.cost_bound = outcome.cost_bound;
  result.stats.instances_seen = outcome.instances_seen;
  result.stats.capped = outcome.capped;
  result.stats.focused = focused && result.stats.partial;
  if (result.status == GroundingStatus::kUnsolvable && result.stats.partial) {
    result.reason = "the partial task: " + result.reason;
  }
  result.stats.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::optional<bool> goal_reachable_in_relaxation(const LiftedTask& task,
                                                 const Deadline& deadline) {
  try {
    return grounding::goal_relaxed_reachable(task, deadline);
  } catch (const grounding::TimeUp&) {
    return std::nullopt;
  }
}

}  // namespace flax
