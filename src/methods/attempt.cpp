// plan_attempt: ground, search, translate to the full task, validate there.

#include <chrono>

#include "flax/methods.hpp"

namespace flax {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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

}  // namespace

AttemptResult plan_attempt(const LiftedTask& subtask, const LiftedTask* full,
                           const SearchOptions& search, const Deadline& deadline) {
  auto start = std::chrono::steady_clock::now();
  AttemptResult result;
  GroundingResult grounded = ground(subtask, deadline);
  result.grounding = grounded.stats;
  if (grounded.status == GroundingStatus::kUnsolvable) {
    result.status = SearchStatus::kUnsolvable;
    result.detail = "grounding proved the task unsolvable: " + grounded.reason;
    result.seconds = seconds_since(start);
    return result;
  }
  if (grounded.status == GroundingStatus::kTimeLimit) {
    result.status = SearchStatus::kTimeLimit;
    result.seconds = seconds_since(start);
    return result;
  }
  SearchOptions options = search;
  options.deadline = deadline;
  SearchResult searched = run_search(grounded.task, options);
  result.search = searched.stats;
  result.status = searched.status;
  if (searched.status == SearchStatus::kSolved) {
    Plan plan = to_lifted_plan(grounded.task, searched.plan);
    const LiftedTask& judge = full ? *full : subtask;
    std::optional<Plan> on_full = full ? translate_plan(plan, subtask, *full) : plan;
    if (on_full && validate(judge, *on_full).valid) result.plan_on_full = std::move(on_full);
    result.plan_on_subtask = std::move(plan);
  }
  result.seconds = seconds_since(start);
  return result;
}

}  // namespace flax
