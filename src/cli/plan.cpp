// `flax plan DOMAIN PROBLEM`: load, ground, search, validate, print.
//
// The planning itself is the methods layer's (include/flax/methods.hpp): plan_with_method() runs
// the chosen method (pure: the full task) and returns a PlanOutcome; everything around it
// (options, output, statistics, exit codes) only reads PlanOutcome.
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
#include "flax/learn.hpp"
#include "flax/methods.hpp"
#include "flax/rules.hpp"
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
  std::string method;  // empty: flax where the domain ships a model and rules, else pure
  std::string model;
  int seed = 0;  // selects the shipped model trained with this seed
  std::string relax_rules;
  std::string comp_rules;
  bool no_fallback = false;
  bool explain = false;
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
  std::string method = "pure";
  std::string model;              // the importance model's file, for learned methods
  std::vector<StepReport> steps;  // one per planning attempt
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

// Everything a method needs besides the task: the model and the rules, explicit or the defaults
// shipped for the task's domain.
struct MethodInputs {
  Method method = Method::kPure;
  std::optional<ImportanceModel> model;
  std::string model_path;
  std::optional<RelaxationRules> relaxation;
  std::optional<ComplementaryRules> complementary;
};

MethodInputs method_inputs(const PlanOptions& options, const LiftedTask& task) {
  MethodInputs inputs;
  const std::string& domain = task.domain->name;
  std::string model_path = options.model;
  std::string relax_path = options.relax_rules;
  std::string comp_path = options.comp_rules;
  if (model_path.empty()) model_path = default_model_path(domain, options.seed).value_or("");
  if (model_path.empty() && options.seed != 0 && options.method != "pure") {
    throw FlaxError(ExitCode::kUsage,
                    fmt::format("flax plan: no model of seed {} for domain '{}': expected "
                                "data/{} (flax train --seed {} makes one), or give --model",
                                options.seed, domain, default_model_name(domain, options.seed),
                                options.seed));
  }
  if (relax_path.empty()) relax_path = default_relaxation_rules_path(domain).value_or("");
  if (comp_path.empty()) comp_path = default_complementary_rules_path(domain).value_or("");
  if (options.method.empty()) {
    bool shipped = !model_path.empty() && !relax_path.empty() && !comp_path.empty();
    inputs.method = shipped ? Method::kFlax : Method::kPure;
  } else {
    inputs.method = parse_method(options.method);
  }
  const Method m = inputs.method;
  auto require = [&](const std::string& path, const char* what, const char* flag) {
    if (path.empty()) {
      throw FlaxError(ExitCode::kUsage,
                      fmt::format("flax plan: method {} needs {} and domain '{}' ships none; "
                                  "give {}", to_string(m), what, domain, flag));
    }
  };
  if (m != Method::kPure) {
    require(model_path, "an importance model", "--model");
    inputs.model = ImportanceModel::load(model_path, domain);
    inputs.model_path = model_path;
  }
  if (m == Method::kPloiRelax || m == Method::kFlax) {
    require(relax_path, "relaxation rules", "--relax-rules");
    inputs.relaxation = RelaxationRules::load(relax_path, *task.domain);
  }
  if (m == Method::kPloiComp || m == Method::kFlax) {
    require(comp_path, "complementary rules", "--comp-rules");
    inputs.complementary = ComplementaryRules::load(comp_path, *task.domain);
  }
  return inputs;
}

// Runs the chosen method. Its plan has been validated on the full task by the methods layer;
// it is validated once more here, since a wrong plan must never reach the user.
PlanOutcome plan_with_method(const LiftedTask& task, const PlanOptions& options,
                             const MethodInputs& inputs, const Deadline& deadline) {
  MethodOptions method_options;
  method_options.method = inputs.method;
  method_options.engine = options.engine;
  // The budget covers the whole call: the method gets what parsing and loading left of it.
  method_options.time_limit =
      deadline.unlimited() ? 0.0 : std::max(deadline.remaining_seconds(), 1e-6);
  method_options.memory_limit_mb = options.memory_limit_mb;
  method_options.node_limit = options.node_limit;
  method_options.fallback = !options.no_fallback;
  method_options.model = inputs.model ? &*inputs.model : nullptr;
  method_options.relaxation_rules = inputs.relaxation ? &*inputs.relaxation : nullptr;
  method_options.complementary_rules = inputs.complementary ? &*inputs.complementary : nullptr;
  MethodResult result = run_method(task, method_options);

  PlanOutcome outcome;
  outcome.method = to_string(inputs.method);
  outcome.model = inputs.model_path;
  outcome.status = to_string(result.status);
  outcome.exit_code = exit_code_for(result.status);
  for (const StepReport& step : result.steps) {
    outcome.grounding = step.grounding;
    outcome.grounded = true;
    outcome.search.expansions += step.search.expansions;
    outcome.search.evaluations += step.search.evaluations;
    outcome.search.generated += step.search.generated;
    outcome.search.registered_states += step.search.registered_states;
    outcome.search.seconds += step.search.seconds;
    outcome.search.state_bytes = step.search.state_bytes;
    if (result.status == SearchStatus::kUnsolvable) outcome.detail = step.detail;
  }
  outcome.steps = std::move(result.steps);
  if (result.status == SearchStatus::kSolved && result.plan) {
    const ValidationResult validation = validate(task, *result.plan);
    if (!validation.valid) {
      throw FlaxError(ExitCode::kInternal, "flax: internal error: the " + outcome.method +
                                               " plan failed validation: " + validation.message);
    }
    outcome.plan = std::move(result.plan);
    outcome.plan_cost = validation.cost;
  }
  return outcome;
}

void print_explanation(const PlanOutcome& outcome, const LiftedTask& task) {
  std::string text = fmt::format("method {} on {} objects\n", outcome.method, task.num_objects());
  for (size_t i = 0; i < outcome.steps.size(); ++i) {
    const StepReport& step = outcome.steps[i];
    text += fmt::format("step {}: {:<10} objects {:>5}", i + 1, step.step, step.objects);
    if (step.threshold) text += fmt::format("  threshold {:.4f}", *step.threshold);
    text += fmt::format("  at {:.3f} s  took {:.3f} s (grounding {:.3f} s)  {}{}\n",
                        step.started_at, step.seconds, step.ground_seconds, to_string(step.status),
                        step.status == SearchStatus::kSolved
                            ? (step.plan_valid_on_full ? ", plan valid on the full task"
                                                       : ", plan NOT valid on the full task")
                            : "");
    if (!step.added.empty()) {
      text += fmt::format("  added {}:", step.added.size());
      for (const AddedObject& added : step.added) {
        text += fmt::format(" {} ({})", added.name, added.reason);
      }
      text += "\n";
    }
  }
  std::fputs(text.c_str(), stderr);
}

nlohmann::json stats_json(const PlanOptions& options, const PlanOutcome& outcome,
                          const LiftedTask* task, double total_seconds) {
  nlohmann::json json;
  json["status"] = outcome.status;
  json["exit_code"] = static_cast<int>(outcome.exit_code);
  json["method"] = outcome.method;
  json["model"] = outcome.model.empty() ? nlohmann::json(nullptr) : nlohmann::json(outcome.model);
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
  json["steps"] = nlohmann::json::array();
  for (const StepReport& step : outcome.steps) {
    nlohmann::json added = nlohmann::json::array();
    for (const AddedObject& a : step.added) added.push_back({{"name", a.name}, {"reason", a.reason}});
    json["steps"].push_back({{"step", step.step},
                             {"objects", step.objects},
                             {"threshold", step.threshold ? nlohmann::json(*step.threshold)
                                                          : nlohmann::json(nullptr)},
                             {"started_at", step.started_at},
                             {"seconds", step.seconds},
                             {"ground_seconds", step.ground_seconds},
                             {"status", to_string(step.status)},
                             {"plan_valid_on_full", step.plan_valid_on_full},
                             {"operators", step.grounding.operators},
                             {"expansions", step.search.expansions},
                             {"added", added}});
  }
  json["grounding"] = {{"atoms", outcome.grounding.reachable_atoms},
                       {"static_atoms", outcome.grounding.static_atoms},
                       {"operators", outcome.grounding.operators},
                       {"variables", outcome.grounding.variables},
                       {"mutex_groups", outcome.grounding.mutex_groups},
                       // base::pack_variables() sizes both, so they agree whenever search ran.
                       {"state_bytes", outcome.grounding.state_bytes},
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
                        g.state_bytes);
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
    const MethodInputs inputs = method_inputs(options, *task);
    outcome = plan_with_method(*task, options, inputs, deadline);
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
  if (options.explain) print_explanation(outcome, *task);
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
  app.add_option("--method", options->method,
                 "flax, ploi, ploi+comp, ploi+relax or pure (default: flax where the domain ships "
                 "a model and rules, else pure; docs/methods.md)");
  app.add_option("--model", options->model, "importance model (default: data/models/DOMAIN.json)");
  app.add_option("--seed", options->seed,
                 "training seed of the shipped model to use: 0 (default) is data/models/DOMAIN.json, "
                 "S > 0 is data/models/DOMAIN_seedS.json; ignored with --model")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--relax-rules", options->relax_rules,
                 "relaxation rules (default: data/rules/DOMAIN_relaxation_rules_1.json)");
  app.add_option("--comp-rules", options->comp_rules,
                 "complementary rules (default: data/rules/DOMAIN_complementary_rules.json)");
  app.add_flag("--no-fallback", options->no_fallback,
               "paper-faithful: never fall back to the full task when a method would give up");
  app.add_flag("--explain", options->explain,
               "per step: object count, what was added and why, time, planner status");
  app.footer(
      "Methods: see docs/methods.md. "
      "Exit codes: 0 plan found, 11 proven unsolvable, 12 stopped without proof (exhausted or "
      "node limit), 22 out of memory, 23 out of time, 33 malformed input, 34 unsupported PDDL, "
      "35 internal error (docs/exit-codes.md).");
  return [options] { return run_plan(*options); };
}

const bool registered = register_command(
    {"plan", "find a plan: ground, search, validate; the plan in IPC format on stdout", setup});

}  // namespace
}  // namespace flax::cli
