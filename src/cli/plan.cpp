// `flax plan DOMAIN PROBLEM`: load, ground, search, validate, print.
//
// The work is split so that a methods layer can take over: plan_symbolically() is the whole
// "ground, search, map back, validate" pipeline on one LiftedTask and returns a PlanOutcome;
// everything around it (options, output, statistics, exit codes) only reads PlanOutcome. A
// `--method` option replaces that one call.
//
// Exit codes (docs/exit-codes.md): 0 plan found, 11 proven unsolvable (by grounding or search),
// 12 search stopped without proof (open list exhausted with unreliable dead ends, or the node
// limit), 22 out of memory, 23 out of time, 33/34 bad or unsupported input, 35 internal error
// (e.g. a plan the validator rejects: it is never printed).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "cli/command.hpp"
#include "flax/deadline.hpp"
#include "flax/errors.hpp"
#include "flax/ground_task.hpp"
#include "flax/pddl.hpp"
#include "flax/plan.hpp"
#include "flax/search.hpp"

namespace flax::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct PlanOptions {
  std::string domain;
  std::string problem;
  std::string engine = "lama-first";
  double time_limit = std::numeric_limits<double>::infinity();
  int64_t memory_limit_mb = 0;
  int64_t node_limit = 0;
  std::string plan_file;
  std::string stats_json;
  bool quiet = false;
};

// What one planning call produced; the only thing the reporting code reads.
struct PlanOutcome {
  std::string status = "error";  // the stats-json vocabulary
  ExitCode exit_code = ExitCode::kInternal;
  std::optional<Plan> plan;       // set only when validated
  int64_t plan_cost = 0;
  GroundingStats grounding;
  bool grounded = false;
  SearchStats search;
  std::string detail;             // e.g. why grounding proved the task unsolvable
};

ExitCode exit_code_for(SearchStatus status) {
  switch (status) {
    case SearchStatus::kSolved: return ExitCode::kPlanFound;
    case SearchStatus::kUnsolvable: return ExitCode::kUnsolvable;
    case SearchStatus::kExhausted:
    case SearchStatus::kNodeLimit: return ExitCode::kSearchExhausted;
    case SearchStatus::kMemoryLimit: return ExitCode::kOutOfMemory;
    case SearchStatus::kTimeLimit: return ExitCode::kOutOfTime;
  }
  return ExitCode::kInternal;
}

// Ground `task`, search it, map the operators back to lifted steps and validate the plan.
PlanOutcome plan_symbolically(const LiftedTask& task, const PlanOptions& options,
                              const Deadline& deadline) {
  PlanOutcome outcome;
  GroundingResult grounding = ground(task, deadline);
  outcome.grounding = grounding.stats;
  outcome.grounded = true;
  if (grounding.status == GroundingStatus::kUnsolvable) {
    outcome.status = to_string(SearchStatus::kUnsolvable);
    outcome.exit_code = ExitCode::kUnsolvable;
    outcome.detail = "grounding proved the task unsolvable: " + grounding.reason;
    return outcome;
  }
  if (grounding.status == GroundingStatus::kTimeLimit) {
    outcome.status = to_string(SearchStatus::kTimeLimit);
    outcome.exit_code = ExitCode::kOutOfTime;
    outcome.detail = "time limit reached while grounding";
    return outcome;
  }

  SearchOptions search_options;
  search_options.engine = options.engine;
  search_options.deadline = deadline;
  search_options.memory_limit_mb = options.memory_limit_mb;
  search_options.node_limit = options.node_limit;
  const SearchResult result = run_search(grounding.task, search_options);
  outcome.search = result.stats;
  outcome.status = to_string(result.status);
  outcome.exit_code = exit_code_for(result.status);
  if (result.status != SearchStatus::kSolved) return outcome;

  Plan plan;
  for (int32_t op : result.plan) {
    const GroundOperator& ground_op = grounding.task.operators[op];
    plan.steps.push_back(PlanStep{ground_op.action, ground_op.args});
  }
  const ValidationResult validation = validate(task, plan);
  if (!validation.valid) {
    throw FlaxError(ExitCode::kInternal,
                    "flax: internal error: the " + options.engine +
                        " plan failed validation: " + validation.message);
  }
  outcome.plan = std::move(plan);
  outcome.plan_cost = validation.cost;
  return outcome;
}

nlohmann::json stats_json(const PlanOptions& options, const PlanOutcome& outcome,
                          const LiftedTask* task, double total_seconds) {
  nlohmann::json json;
  json["status"] = outcome.status;
  json["exit_code"] = static_cast<int>(outcome.exit_code);
  json["method"] = "pure";
  json["search"] = options.engine;
  json["time_limit"] = std::isinf(options.time_limit) ? nlohmann::json(nullptr)
                                                      : nlohmann::json(options.time_limit);
  json["memory_limit_mb"] = options.memory_limit_mb;
  json["node_limit"] = options.node_limit;
  json["total_seconds"] = total_seconds;
  json["plan_length"] = outcome.plan ? outcome.plan->steps.size() : 0;
  json["plan_cost"] = outcome.plan_cost;
  json["plan_valid"] = outcome.plan.has_value();
  json["peak_memory_kb"] = process_peak_memory_kb();
  json["objects_total"] = task ? task->num_objects() : 0;
  const double step_seconds = outcome.grounding.seconds + outcome.search.seconds;
  json["steps"] = nlohmann::json::array(
      {{{"step", "full"},
        {"objects", task ? task->num_objects() : 0},
        {"threshold", nullptr},
        {"seconds", step_seconds},
        {"status", outcome.status}}});
  json["grounding"] = {{"atoms", outcome.grounding.reachable_atoms},
                       {"static_atoms", outcome.grounding.static_atoms},
                       {"operators", outcome.grounding.operators},
                       {"variables", outcome.grounding.variables},
                       {"mutex_groups", outcome.grounding.mutex_groups},
                       {"state_bytes", outcome.search.state_bytes > 0
                                           ? outcome.search.state_bytes
                                           : outcome.grounding.state_bytes},
                       {"seconds", outcome.grounding.seconds}};
  json["search_stats"] = {{"expansions", outcome.search.expansions},
                          {"evaluations", outcome.search.evaluations},
                          {"generated", outcome.search.generated},
                          {"registered_states", outcome.search.registered_states},
                          {"seconds", outcome.search.seconds}};
  if (!outcome.detail.empty()) json["detail"] = outcome.detail;
  return json;
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw FlaxError(ExitCode::kBadInput, "flax: cannot write '" + path + "'");
  out << text;
  if (!out.flush()) throw FlaxError(ExitCode::kBadInput, "flax: cannot write '" + path + "'");
}

void print_statistics(const PlanOutcome& outcome, double total_seconds) {
  const GroundingStats& g = outcome.grounding;
  const SearchStats& s = outcome.search;
  std::string text;
  if (outcome.grounded) {
    text += fmt::format("atoms: {}\noperators: {}\nvariables: {}\nbytes per state: {}\n",
                        g.reachable_atoms, g.operators, g.variables,
                        s.state_bytes > 0 ? s.state_bytes : g.state_bytes);
    text += fmt::format("grounding time: {:.3f} s\n", g.seconds);
  }
  text += fmt::format(
      "expansions: {}\nevaluations: {}\ngenerated: {}\nsearch time: {:.3f} s\n", s.expansions,
      s.evaluations, s.generated, s.seconds);
  text += fmt::format("peak memory: {} KB\n", process_peak_memory_kb());
  text += fmt::format("total time: {:.3f} s\nstatus: {}\n", total_seconds, outcome.status);
  if (outcome.plan) {
    text += fmt::format("plan length: {}\nplan cost: {}\n", outcome.plan->steps.size(),
                        outcome.plan_cost);
  }
  if (!outcome.detail.empty()) text += outcome.detail + "\n";
  std::fputs(text.c_str(), stderr);
}

int run_plan(const PlanOptions& options) {
  const auto start = Clock::now();
  const Deadline deadline = Deadline::in_seconds(options.time_limit);
  auto seconds_so_far = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };

  std::optional<LiftedTask> task;
  PlanOutcome outcome;
  try {
    // Validate the engine name before the (possibly long) grounding.
    const auto engines = search_engines();
    if (std::find(engines.begin(), engines.end(), options.engine) == engines.end()) {
      throw FlaxError(ExitCode::kUsage, "flax plan: unknown --search '" + options.engine +
                                            "' (expected one of: " + fmt::format("{}", fmt::join(engines, ", ")) + ")");
    }
    task = load_task(options.domain, options.problem);
    outcome = plan_symbolically(*task, options, deadline);
  } catch (const FlaxError& error) {
    if (!options.stats_json.empty()) {
      outcome.status = "error";
      outcome.exit_code = error.code();
      outcome.detail = error.what();
      write_text_file(options.stats_json,
                      stats_json(options, outcome, task ? &*task : nullptr, seconds_so_far())
                          .dump(2) + "\n");
    }
    throw;
  }

  const double total_seconds = seconds_so_far();
  if (outcome.plan) {
    const std::string text = write_plan(*outcome.plan, *task);
    if (options.plan_file.empty()) {
      std::fputs(text.c_str(), stdout);
      std::fflush(stdout);
    } else {
      write_text_file(options.plan_file, text);
    }
  }
  if (!options.quiet) print_statistics(outcome, total_seconds);
  if (!options.stats_json.empty()) {
    write_text_file(options.stats_json,
                    stats_json(options, outcome, &*task, total_seconds).dump(2) + "\n");
  }
  return static_cast<int>(outcome.exit_code);
}

std::function<int()> setup(CLI::App& app) {
  auto options = std::make_shared<PlanOptions>();
  app.add_option("domain", options->domain, "PDDL domain file")->required();
  app.add_option("problem", options->problem, "PDDL problem file")->required();
  app.add_option("--search", options->engine,
                 "lama-first (default), gbfs-ff, astar-lmcut, astar-blind or astar-hmax");
  app.add_option("--time-limit", options->time_limit,
                 "seconds for the whole call (parsing, grounding, search)")
      ->check(CLI::PositiveNumber);
  app.add_option("--memory-limit", options->memory_limit_mb,
                 "MB of resident memory; search stops with exit 22 beyond it")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--node-limit", options->node_limit, "maximum expansions (exit 12 when reached)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--plan-file", options->plan_file, "write the plan here instead of stdout");
  app.add_option("--stats-json", options->stats_json,
                 "write statistics as JSON (docs/stats-json.md)");
  app.add_flag("-q,--quiet", options->quiet, "no statistics on stderr");
  app.footer(
      "Exit codes: 0 plan found, 11 proven unsolvable, 12 stopped without proof (exhausted or "
      "node limit), 22 out of memory, 23 out of time, 33 malformed input, 34 unsupported PDDL, "
      "35 internal error (docs/exit-codes.md).");
  return [options] { return run_plan(*options); };
}

const bool registered = register_command(
    {"plan", "find a plan: ground, search, validate; the plan in IPC format on stdout", setup});

}  // namespace
}  // namespace flax::cli
