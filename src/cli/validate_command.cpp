// `flax validate DOMAIN PROBLEM PLAN`: the validator on the command line.
//
// Prints "valid, cost N" and exits 0; or names the first failing step (1-based), its text and
// each unsatisfied precondition, or the unmet goal atoms, and exits 1. Unreadable or malformed
// input is a FlaxError (exit 33), printed by main().
#include <fmt/format.h>

#include <string>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "flax/errors.hpp"
#include "flax/pddl.hpp"
#include "flax/plan.hpp"

namespace flax::cli {
namespace {

struct ValidateOptions {
  std::string domain;
  std::string problem;
  std::string plan;
  bool quiet = false;
};

int run_validate(const ValidateOptions& options) {
  at_most_one_stdin("flax validate", {options.domain, options.problem, options.plan});
  const LiftedTask task = load_task_arg("flax validate", options.domain, options.problem);
  const Plan plan = options.plan == "-" ? parse_plan(read_input("-"), "<stdin>", task)
                                        : load_plan(options.plan, task);
  const ValidationResult result = validate(task, plan);
  if (result.valid) {
    if (!options.quiet) fmt::print("valid, cost {}\n", result.cost);
    return static_cast<int>(ExitCode::kPlanFound);
  }
  if (options.quiet) return static_cast<int>(ExitCode::kInvalidPlan);
  if (result.failed_step >= 0) {
    fmt::print("invalid: step {} of {} is not applicable: {}\n", result.failed_step + 1,
               plan.steps.size(), step_string(plan.steps[result.failed_step], task));
    if (!result.step_problem.empty()) fmt::print("  {}\n", result.step_problem);
    for (const GoalLiteral& literal : result.unsatisfied_literals) {
      fmt::print("  unsatisfied precondition: {}\n", literal_string(literal, task));
    }
  } else {
    fmt::print("invalid: all {} steps apply, but the goal does not hold\n", plan.steps.size());
    for (const GoalLiteral& goal : result.unmet_goals) {
      fmt::print("  unmet goal: {}\n", literal_string(goal, task));
    }
  }
  return static_cast<int>(ExitCode::kInvalidPlan);
}

std::function<int()> setup(CLI::App& app) {
  auto options = std::make_shared<ValidateOptions>();
  app.add_option("domain", options->domain, "PDDL domain file (- reads standard input)")
      ->required();
  app.add_option("problem", options->problem, "PDDL problem file (- reads standard input)")
      ->required();
  app.add_option("plan", options->plan,
                 "plan in the IPC format, one (action arg ...) per line (- reads standard input; "
                 "one of the three files at most)")
      ->required();
  app.add_flag("-q,--quiet", options->quiet, "print nothing; the exit code alone tells");
  app.footer(
      "Exit codes: 0 valid, 1 invalid plan, 2 bad command line, 33 malformed input, "
      "34 unsupported PDDL (see docs/exit-codes.md).");
  return [options] { return run_validate(*options); };
}

const bool registered = register_command(
    {"validate", "check a plan against a task: \"valid, cost N\" or why not", setup});

}  // namespace
}  // namespace flax::cli
