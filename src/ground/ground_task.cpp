// ground(): the grounding pipeline, one stage per file of src/ground/ (docs/grounding.md):
//   reachability.cpp  relaxed reachability: atoms and action instances (Exploration)
//   goal.cpp          the goal checks that can prove the task unsolvable early
//   instances.cpp     canonical order, deletes and negative preconditions, static atoms
//   mutexes.cpp       lifted invariants (invariants.cpp) instantiated and proved: mutex groups
//   variables.cpp     the greedy choice of finite-domain variables
//   encode.cpp        the SAS+ encoding into a GroundTask and the statistics
// Each stage is a function of what earlier stages produced; this file only sequences them, checks
// the deadline between them and turns a stage's "unsolvable" into the result.
#include "flax/ground_task.hpp"

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <utility>

#include "ground/encode.hpp"
#include "ground/goal.hpp"
#include "ground/instances.hpp"
#include "ground/mutexes.hpp"
#include "ground/reachability.hpp"
#include "ground/restrict.hpp"
#include "ground/rows.hpp"
#include "ground/stages.hpp"
#include "ground/variables.hpp"

namespace flax {
namespace {

using grounding::EncodingInput;
using grounding::Exploration;
using grounding::GoalAtoms;
using grounding::Instances;
using grounding::MutexGroups;
using grounding::RelevantAtoms;
using grounding::ResolvedEffects;
using grounding::Rows;
using grounding::StaticAtoms;
using grounding::TimeUp;

void check_deadline(const Deadline& deadline) {
  if (deadline.expired()) throw TimeUp{};
}

void set_unsolvable(GroundingResult& result, std::string reason) {
  result.status = GroundingStatus::kUnsolvable;
  result.reason = std::move(reason);
}

}  // namespace

namespace grounding {

void finish_stages(const LiftedTask& task, Exploration explored, const Deadline& deadline,
                   GroundingResult& result) {
  if (auto failure = grounding::relaxed_goal_failure(task, explored)) {
    return set_unsolvable(result, std::move(*failure));
  }
  const std::vector<int32_t> object_rank = grounding::rank_objects(task);
  std::vector<int32_t> order = grounding::canonical_instance_order(explored, task, object_rank, deadline);
  check_deadline(deadline);
  ResolvedEffects effects = grounding::resolve_effects(explored, task, deadline);
  const StaticAtoms statics = grounding::find_static_atoms(explored, effects.deletes);
  GoalAtoms goal;
  if (auto failure = grounding::simplify_goal(task, explored, statics, goal)) {
    return set_unsolvable(result, std::move(*failure));
  }
  Instances instances =
      grounding::canonical_instances(explored, std::move(order), std::move(effects), statics,
                                     deadline);
  const RelevantAtoms relevant = grounding::relevant_atoms(explored, statics, object_rank, deadline);
  const size_t num_atoms = static_cast<size_t>(explored.atoms.size());
  const Rows adders = grounding::invert(instances.adds, num_atoms, instances.alive);
  const Rows deleters = grounding::invert(instances.deletes, num_atoms, instances.alive);
  check_deadline(deadline);
  const MutexGroups mutexes =
      grounding::prove_mutexes(task, explored, relevant, instances, adders, deadline);
  check_deadline(deadline);
  grounding::prune_contradictions(mutexes, instances);
  if (auto failure = grounding::goal_mutex_failure(task, explored, goal, mutexes)) {
    return set_unsolvable(result, std::move(*failure));
  }
  const std::vector<std::vector<int32_t>> variable_atoms =
      grounding::choose_variables(num_atoms, instances, deleters, goal, relevant, mutexes, deadline);
  check_deadline(deadline);
  const EncodingInput input{task,     explored, instances,      relevant,
                            goal,     mutexes,  variable_atoms, statics.count};
  if (auto failure = grounding::encode(input, deadline, result.task, result.stats)) {
    return set_unsolvable(result, std::move(*failure));
  }
  check_deadline(deadline);
}

}  // namespace grounding

namespace {

// Runs `stages` and turns TimeUp into the time-limit result; the seconds count from `start`.
template <class Stages>
GroundingResult run_guarded(std::chrono::steady_clock::time_point start, Stages&& stages) {
  GroundingResult result;
  try {
    stages(result);
  } catch (const grounding::TimeUp&) {
    result = GroundingResult();
    result.status = GroundingStatus::kTimeLimit;
    result.reason = "the deadline expired while grounding";
  }
  if (result.status != GroundingStatus::kOk) result.task = GroundTask();
  result.stats.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

GroundingResult ground(const LiftedTask& task, const Deadline& deadline) {
  return run_guarded(std::chrono::steady_clock::now(), [&](GroundingResult& result) {
    grounding::finish_stages(task, grounding::explore(task, deadline), deadline, result);
  });
}

namespace grounding {

GroundingResult ground_explored(const LiftedTask& task, std::chrono::steady_clock::time_point start,
                                const std::function<Exploration()>& explore_task,
                                const Deadline& deadline) {
  return run_guarded(start, [&](GroundingResult& result) {
    Exploration explored = explore_task();
    check_deadline(deadline);
    finish_stages(task, std::move(explored), deadline, result);
  });
}

}  // namespace grounding

std::string operator_name(const GroundOperator& op, const LiftedTask& task) {
  std::string name = "(" + task.domain->actions.at(op.action).name;
  for (ObjectId o : op.args) {
    name += ' ';
    name += task.object_names.at(o);
  }
  name += ')';
  return name;
}

}  // namespace flax
