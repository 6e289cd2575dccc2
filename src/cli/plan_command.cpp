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
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <system_error>

#include "cli/budget_guard.hpp"
#include "cli/command.hpp"
#include "cli/options.hpp"
#include "flax/deadline.hpp"
#include "flax/errors.hpp"
#include "flax/ground_task.hpp"
#include "flax/learn.hpp"
#include "flax/mazenamo.hpp"
#include "flax/methods.hpp"
#include "flax/rules.hpp"
#include "flax/run_record.hpp"
#include "flax/pddl.hpp"
#include "flax/plan.hpp"
#include "flax/portfolio.hpp"
#include "flax/search.hpp"

namespace flax::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct PlanOptions {
  std::string domain;
  std::string problem;
  std::string engine = kDefaultEngine;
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
  int64_t probe_nodes = kDefaultProbeNodes;  // flax's probe of the full task; 0: none
  double full_probe_fraction = 0.0;  // the full task before the last pruned step; 0: none
  double cut_step1_fraction = kDefaultCutStep1Fraction;  // step 1 on large tasks
  double last_step_round_share = kDefaultLastStepRoundShare;  // last steps' cut rounds
  // When the full task runs beside the last pruned step: "after" or "alongside"; empty: the
  // domain's default (DomainDefaults::full_task_alongside: throughout for flax on SokomindPlus;
  // full_task_alongside_above/up_to: alongside on MazeNamo mazes of 1,001-2,000 objects).
  std::string full_task;
  // With the full task throughout: its turns after a fruitless step 1, in the pipeline's
  // (MethodOptions::full_task_weight); 0: the domain's default.
  double full_task_weight = 0.0;
  double full_task_weight_step1 = 0.0;  // the same during step 1; 0: the domain's default
  // What those turns are counted in (MethodOptions::alongside_turns): "expansions", "work";
  // empty: the domain's default (DomainDefaults::turns_in_work).
  std::string turns;
  // Step 1's clock with the full task throughout (MethodOptions::step1_on_pipeline_share):
  // "wall" (the default) or "share".
  std::string step1_clock = "wall";
  // Where bfws prunes goal dead ends (MethodOptions::goal_dead_ends): "pruned" (the default),
  // "all" or "off".
  std::string goal_dead_ends = "pruned";
  bool explain = false;
  // 0 (the default): default_threads(), the machine's cores; 1: the method alone. Deterministic
  // either way (the portfolio's virtual clock, flax/portfolio.hpp).
  int threads = 0;
  std::string grounding = "auto";  // auto, full or partial (flax/solve.hpp)
  std::string focus_order = to_string(GroundingPolicy{}.focus);  // off, after-cap or always
  int64_t focus_penalty = GroundingPolicy{}.focus_penalty;
};

// What one planning call produced; the only thing the reporting code reads.
struct PlanOutcome {
  RunStatus status = RunStatus::kError;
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
  std::optional<PortfolioRecord> portfolio;  // --threads above 1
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

// The model and rules explicit or the defaults shipped for the task's domain, resolved where
// every front end resolves them (resolve_method_inputs, flax/methods.hpp).
// Located here, loaded by the members that need them (plan_with_method).
MethodInputs method_inputs(const PlanOptions& options, const LiftedTask& task) {
  MethodRequest request;
  request.method = options.method;
  request.model = options.model;
  request.relax_rules = options.relax_rules;
  request.comp_rules = options.comp_rules;
  request.seed = options.seed;
  return locate_method_inputs(request, *task.domain);
}

// The portfolio hook of every member that needs the model or the rules: the first such member
// loads them (on its own thread, while a pure member already grounds), the others wait for that
// load and share it; a load that fails is every such member's error.
std::function<void(MethodOptions&)> load_inputs_hook(MethodInputs& inputs, const Domain& domain) {
  struct SharedLoad {
    std::once_flag once;
    std::exception_ptr error;
  };
  auto shared = std::make_shared<SharedLoad>();
  return [&inputs, &domain, shared](MethodOptions& options) {
    std::call_once(shared->once, [&] {
      try {
        load_method_inputs(inputs, domain);
      } catch (...) {
        shared->error = std::current_exception();
      }
    });
    if (shared->error) std::rethrow_exception(shared->error);
    options.model = inputs.model ? &*inputs.model : nullptr;
    options.relaxation_rules = inputs.relaxation ? &*inputs.relaxation : nullptr;
    options.complementary_rules = inputs.complementary ? &*inputs.complementary : nullptr;
  };
}

// The steps a single-method call has finished so far (MethodOptions::on_step), for the budget
// guard's report: the method's thread appends, the guard's thread copies. A portfolio's members
// log nothing (their steps interleave; the guard then reports none, as before).
//
// The running search's counters (LiveSearchCounters) belong to the step that is not logged
// yet: run_search leaves them standing when the engine returns, and `add` clears them under the
// same lock as it appends the step, so the guard's `snapshot` sees each search's figures exactly
// once (in the counters while its step is still running, in the step once it is logged),
// whenever it fires.
class StepLog {
 public:
  struct Snapshot {
    std::vector<StepReport> steps;
    SearchStats running;  // the counters of the search still running (zero where none)
  };

  void add(const StepReport& step) {
    std::lock_guard<std::mutex> lock(mutex_);
    steps_.push_back(step);
    LiveSearchCounters& live = live_search_counters();
    live.expansions.store(0);
    live.evaluations.store(0);
    live.generated.store(0);
    live.initial_h.store(-1);
  }

  Snapshot snapshot() const {
    std::lock_guard<std::mutex> lock(mutex_);
    Snapshot snap{steps_, {}};
    const LiveSearchCounters& live = live_search_counters();
    if (live.enabled.load()) {
      snap.running.expansions = live.expansions.load();
      snap.running.evaluations = live.evaluations.load();
      snap.running.generated = live.generated.load();
      snap.running.initial_h = live.initial_h.load();
    }
    return snap;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<StepReport> steps_;
};

// The outcome's totals over its steps: the last step's grounding, the searches' sums, the last
// searched task's initial h and heuristic, and (for a proof or a memory cap) its detail.
void add_steps(PlanOutcome& outcome, std::vector<StepReport> steps, SearchStatus status) {
  for (const StepReport& step : steps) {
    outcome.grounding = step.grounding;
    outcome.grounded = true;
    outcome.search.expansions += step.search.expansions;
    outcome.search.evaluations += step.search.evaluations;
    outcome.search.generated += step.search.generated;
    outcome.search.registered_states += step.search.registered_states;
    outcome.search.work += step.search.work;
    outcome.search.goal_dead_ends += step.search.goal_dead_ends;
    outcome.search.seconds += step.search.seconds;
    outcome.search.heuristic_seconds += step.search.heuristic_seconds;
    outcome.search.initial_h = step.search.initial_h;  // of the last task searched
    outcome.search.heuristic = step.search.heuristic;
    outcome.search.state_bytes = step.search.state_bytes;
    if (status == SearchStatus::kUnsolvable || status == SearchStatus::kMemoryLimit) {
      outcome.detail = step.detail;
    }
  }
  outcome.steps = std::move(steps);
}

// Runs the chosen method. Its plan has been validated on the full task, once, by solve() inside
// the methods layer (flax/solve.hpp); this file trusts that result.
PlanOutcome plan_with_method(const LiftedTask& task, const PlanOptions& options,
                             MethodInputs& inputs, const Deadline& deadline, StepLog* log) {
  // A MazeNamo maze whose goal box reachability puts out of the robot's reach is unsolvable,
  // whatever the method (flax/mazenamo.hpp): no grounding, no search (issue 19: 20x20 maze 25
  // of seed 19 ran to the end of its 60 s budget).
  if (std::optional<std::string> proof = mazenamo::unsolvable_proof(task)) {
    PlanOutcome proved;
    proved.method = to_string(inputs.method);
    proved.model = inputs.model_path;
    proved.status = run_status(SearchStatus::kUnsolvable);
    proved.exit_code = ExitCode::kUnsolvable;
    proved.detail = std::move(*proof);
    return proved;
  }
  MethodOptions method_options;
  method_options.method = inputs.method;
  method_options.engine = options.engine;
  // The budget covers the whole call: the method gets what parsing and loading left of it.
  method_options.time_limit =
      deadline.unlimited() ? 0.0 : std::max(deadline.remaining_seconds(), 1e-6);
  method_options.memory_limit_mb = options.memory_limit_mb;
  method_options.node_limit = options.node_limit;
  method_options.fallback = !options.no_fallback;
  method_options.probe_nodes = options.probe_nodes;
  method_options.full_probe_fraction = options.full_probe_fraction;
  method_options.cut_step1_fraction = options.cut_step1_fraction;
  method_options.last_step_round_share = options.last_step_round_share;
  // --full-task, else the domain's defaults (its size rule included); then the turn weights
  // the user set.
  apply_full_task_choice(method_options, inputs, options.full_task);
  if (options.full_task_weight > 0) method_options.full_task_weight = options.full_task_weight;
  if (options.full_task_weight_step1 > 0) {
    method_options.full_task_weight_step1 = options.full_task_weight_step1;
  }
  method_options.step1_on_pipeline_share = options.step1_clock == "share";
  if (!options.turns.empty()) {
    method_options.alongside_turns = options.turns == "work"
                                         ? MethodOptions::TurnMeasure::kWork
                                         : MethodOptions::TurnMeasure::kExpansions;
  }
  method_options.goal_dead_ends = options.goal_dead_ends == "all"
                                     ? MethodOptions::GoalDeadEnds::kAll
                                     : options.goal_dead_ends == "off"
                                           ? MethodOptions::GoalDeadEnds::kOff
                                           : MethodOptions::GoalDeadEnds::kPrunedSets;
  method_options.grounding.mode = parse_grounding_mode(options.grounding);
  method_options.grounding.focus = parse_focus_mode(options.focus_order);
  method_options.grounding.focus_penalty = options.focus_penalty;
  const int threads = options.threads > 0 ? options.threads : default_threads();
  std::vector<PortfolioMember> members = portfolio_members(method_options, threads);
  // The budget guard's live search counters: for a call that runs the method alone.
  live_search_counters().enabled.store(members.size() == 1);
  const auto load_inputs = load_inputs_hook(inputs, *task.domain);
  for (PortfolioMember& member : members) {
    if (member.options.method != Method::kPure) member.prepare = load_inputs;
  }
  if (log != nullptr && members.size() == 1) {
    members[0].options.on_step = [log](const StepReport& step) { log->add(step); };
  }
  PortfolioResult ran = run_portfolio(task, members);
  MethodResult result = std::move(ran.result);

  PlanOutcome outcome;
  if (members.size() > 1) {
    PortfolioRecord& record = outcome.portfolio.emplace();
    record.threads = threads;
    if (ran.winner) record.winner = members[*ran.winner].name;
    for (const PortfolioMemberResult& member : ran.members) {
      record.members.push_back(PortfolioMemberRecord{
          .name = member.name, .status = run_status(member.result.status),
          .seconds = member.result.seconds,
          .steps = static_cast<int64_t>(member.result.steps.size()),
          .stopped = member.stopped, .plan_cost = member.result.plan ? member.result.plan_cost : 0,
          .work = static_cast<int64_t>(member.work), .finished_at = member.finished_at});
    }
  }
  outcome.method = to_string(inputs.method);
  outcome.model = inputs.model_path;
  outcome.status = run_status(result.status);
  outcome.exit_code = exit_code_for(result.status);
  add_steps(outcome, std::move(result.steps), result.status);
  if (result.status == SearchStatus::kSolved) {
    // The methods layer returns a status "solved" only with a plan that solve() validated on the
    // full task; anything else is a broken contract, never a plan to print.
    if (!result.plan) {
      throw FlaxError(ExitCode::kInternal,
                      "flax: internal error: the " + outcome.method + " method reported a plan "
                      "but returned none");
    }
    outcome.plan = std::move(result.plan);
    outcome.plan_cost = result.plan_cost;
  }
  return outcome;
}

void print_explanation(const PlanOutcome& outcome, const LiftedTask& task) {
  std::string text = fmt::format("method {} on {} objects\n", outcome.method, task.num_objects());
  for (size_t i = 0; i < outcome.steps.size(); ++i) {
    const StepReport& step = outcome.steps[i];
    text += fmt::format("step {}: {:<10} objects {:>5}", i + 1, to_string(step.step),
                        step.objects);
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

// The stats file: the run's record (flax/run_record.hpp, docs/stats-json.md).
nlohmann::json stats_json(const PlanOptions& options, const PlanOutcome& outcome,
                          const LiftedTask* task, double total_seconds) {
  RunRecord record;
  record.status = outcome.status;
  record.exit_code = static_cast<int>(outcome.exit_code);
  record.method = outcome.method;
  if (!outcome.model.empty()) record.model = outcome.model;
  record.search = options.engine;
  if (!std::isinf(options.time_limit)) record.time_limit = options.time_limit;
  record.memory_limit_mb = options.memory_limit_mb;
  record.node_limit = options.node_limit;
  record.total_seconds = total_seconds;
  record.plan_length = outcome.plan ? static_cast<int64_t>(outcome.plan->steps.size()) : 0;
  record.plan_cost = outcome.plan_cost;
  record.plan_valid = outcome.plan.has_value();
  record.peak_memory_kb = process_peak_memory_kb();
  record.objects_total = task ? task->num_objects() : 0;
  for (const StepReport& step : outcome.steps) record.steps.push_back(to_record(step));
  const GroundingStats& g = outcome.grounding;
  record.grounding = GroundingRecord{
      .atoms = g.reachable_atoms, .static_atoms = g.static_atoms, .operators = g.operators,
      .variables = g.variables, .mutex_groups = g.mutex_groups,
      .state_bytes = g.state_bytes,  // base::pack_variables() sizes both grounding and search
      .seconds = g.seconds};
  if (g.rounds > 0) {
    record.grounding->partial = g.partial;
    record.grounding->rounds = g.rounds;
    if (g.partial) record.grounding->cost_bound = g.cost_bound;
  }
  const SearchStats& s = outcome.search;
  record.search_stats = SearchRecord{.expansions = s.expansions, .evaluations = s.evaluations,
                                     .generated = s.generated,
                                     .registered_states = s.registered_states,
                                     .seconds = s.seconds,
                                     .initial_h = s.initial_h >= 0
                                                      ? std::optional<int64_t>(s.initial_h)
                                                      : std::nullopt,
                                     .heuristic_seconds = s.heuristic_seconds,
                                     .work = s.work,
                                     .goal_dead_ends = s.goal_dead_ends};
  record.detail = outcome.detail;
  record.commit = build_commit();
  record.portfolio = outcome.portfolio;
  return record;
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
  if (s.goal_dead_ends > 0) text += fmt::format("goal dead ends dropped: {}\n", s.goal_dead_ends);
  if (!s.heuristic.empty()) text += fmt::format("heuristic: {}\n", s.heuristic);
  if (s.initial_h >= 0) text += fmt::format("initial h: {}\n", s.initial_h);
  if (s.heuristic_seconds > 0)
    text += fmt::format("heuristic time: {:.3f} s\n", s.heuristic_seconds);
  text += fmt::format("peak memory: {} KB\n", process_peak_memory_kb());
  text += fmt::format("total time: {:.3f} s\nstatus: {}\n", total_seconds,
                      to_string(outcome.status));
  if (outcome.plan) {
    text += fmt::format("plan length: {}\nplan cost: {}\n", outcome.plan->steps.size(),
                        outcome.plan_cost);
  }
  if (!outcome.detail.empty()) text += outcome.detail + "\n";
  std::fputs(text.c_str(), stderr);
}

std::string limit_text(double seconds) {
  return std::isinf(seconds) ? "none" : fmt::format("{} s", seconds);
}

// The header line: what this call plans with, before it starts.
void print_header(const PlanOptions& options, const MethodInputs& inputs) {
  const int threads = options.threads > 0 ? options.threads : default_threads();
  std::string method = to_string(inputs.method);
  if (!inputs.defaulted_to_pure.empty()) {
    method += " (the full task: " + inputs.defaulted_to_pure + ")";
  }
  const bool pruned_last_step = inputs.method != Method::kPure && inputs.method != Method::kPloi;
  MethodOptions where;
  apply_full_task_choice(where, inputs, options.full_task);
  const bool from_step1 = where.full_task_from_step1 && inputs.method != Method::kPure;
  if (where.full_task_alongside && !options.no_fallback && threads <= 1 &&
      (pruned_last_step || from_step1)) {
    method += from_step1 ? " (the full task alongside from step 1"
                         : " (the full task alongside the last pruned step";
    method += options.full_task.empty() ? ": the domain's default)" : ")";
  }
  std::vector<std::string> rules;
  if (!inputs.relax_path.empty()) rules.push_back(inputs.relax_path);
  if (!inputs.comp_path.empty()) rules.push_back(inputs.comp_path);
  fmt::print(stderr,
             "flax plan: method {}; model {}; rules {}; search {}; time limit {}; memory limit "
             "{}; threads {}\n",
             method, inputs.model_path.empty() ? "none" : inputs.model_path,
             rules.empty() ? "none" : fmt::format("{}", fmt::join(rules, ", ")), options.engine,
             limit_text(options.time_limit),
             options.memory_limit_mb > 0
                 ? fmt::format("{} MB of address space", options.memory_limit_mb)
                 : "none",
             threads);
}

// The result line, printed by every call that got as far as planning, --quiet or not.
void print_result(const PlanOptions& options, const PlanOutcome& outcome, int objects_total,
                  double total_seconds) {
  std::string text = fmt::format("flax plan: {} after {:.3f} s", to_string(outcome.status), total_seconds);
  if (outcome.status == RunStatus::kTimeLimit) text += " (limit " + limit_text(options.time_limit) + ")";
  if (outcome.status == RunStatus::kMemoryLimit && options.memory_limit_mb > 0) {
    text += fmt::format(" (limit {} MB)", options.memory_limit_mb);
  }
  auto step_text = [&](size_t i) {
    const StepReport& step = outcome.steps[i];
    // flax's first step on the full task is its probe (MethodOptions::probe_nodes).
    const bool probe = i == 0 && step.step == StepKind::kFull && outcome.method == "flax";
    std::string where = fmt::format("step {} of {} ({}", i + 1, outcome.steps.size(),
                                    probe ? "full, the probe" : to_string(step.step));
    if (step.threshold) where += fmt::format(", threshold {:.4f}", *step.threshold);
    return where + fmt::format(") with {} of {} objects kept", step.objects, objects_total);
  };
  if (outcome.plan) {
    text += fmt::format(": plan length {}, cost {}", outcome.plan->steps.size(), outcome.plan_cost);
    if (outcome.portfolio && outcome.portfolio->winner) {
      text += ", portfolio member " + *outcome.portfolio->winner;
    }
    for (size_t i = outcome.steps.size(); i-- > 0;) {
      if (outcome.steps[i].status == SearchStatus::kSolved && outcome.steps[i].plan_valid_on_full) {
        text += ", found by " + step_text(i);
        break;
      }
    }
  } else {
    text += ": no plan";
    if (!outcome.steps.empty()) text += "; last " + step_text(outcome.steps.size() - 1);
    if (!outcome.detail.empty()) text += "; " + outcome.detail;
  }
  fmt::print(stderr, "{}\n", text);
}

// --memory-limit caps the address space, as Fast Downward's driver does (RLIMIT_AS), so that
// `flax plan` and `flax bench` (which sets the same limit on each run) mean the same thing. An
// allocation past it fails: search reports it as memory-limit, anything else as out of memory;
// both exit 22.
void cap_address_space(int64_t megabytes) {
  if (megabytes <= 0) return;
#if defined(FLAX_SANITIZED)
  // Sanitizer builds reserve terabytes of shadow memory: only the search's resident-set check
  // (MethodOptions::memory_limit_mb) applies there.
  return;
#else
  struct rlimit limit {};
  if (getrlimit(RLIMIT_AS, &limit) != 0) return;
  rlim_t bytes = static_cast<rlim_t>(megabytes) << 20;
  if (limit.rlim_max != RLIM_INFINITY && limit.rlim_max < bytes) bytes = limit.rlim_max;
  if (limit.rlim_cur != RLIM_INFINITY && limit.rlim_cur < bytes) return;  // already tighter
  long pages = 0;
  if (std::FILE* statm = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(statm, "%ld", &pages) != 1) pages = 0;
    std::fclose(statm);
  }
  const int64_t used_mb = (static_cast<int64_t>(pages) * sysconf(_SC_PAGESIZE)) >> 20;
  if (used_mb >= megabytes) {
    throw FlaxError(ExitCode::kOutOfMemory,
                    fmt::format("flax plan: --memory-limit {} MB is below the {} MB of address "
                                "space the process uses before planning",
                                megabytes, used_mb));
  }
  limit.rlim_cur = bytes;
  setrlimit(RLIMIT_AS, &limit);
#endif
}

// The engines' deadline: the budget counted from the process's start (what a caller timing the
// process sees), less what the exit needs, less a margin so that the engines normally stop
// themselves, with their statistics, before the BudgetGuard has to (budget_guard.hpp).
Deadline engine_deadline(double time_limit, Clock::time_point start) {
  if (std::isinf(time_limit)) return Deadline::never();
  if (time_limit <= 0) return Deadline(Clock::now());
  // An engine can overrun its deadline by tens of milliseconds on a loaded machine (a table of a
  // million states growing, the teardown of its states and tables): 2% of the budget, at most
  // 0.2 s, more margin lets it return its statistics before the BudgetGuard ends the process
  // in most such runs (when not, the guard writes the running search's counters).
  const double margin = 0.010 + exit_reserve_seconds() + std::min(0.02 * time_limit, 0.2);
  return Deadline(start + std::chrono::duration_cast<Clock::duration>(
                              std::chrono::duration<double>(std::max(time_limit - margin, 0.0))));
}

// The outcome of a call that ran out of memory outside the search's own checks (grounding and
// the search catch their allocation failures; scoring, rules and translation do not).
PlanOutcome out_of_memory_outcome(const MethodInputs& inputs) {
  PlanOutcome outcome;
  outcome.method = to_string(inputs.method);
  outcome.model = inputs.model_path;
  outcome.status = RunStatus::kMemoryLimit;
  outcome.exit_code = ExitCode::kOutOfMemory;
  outcome.detail = "memory ran out while planning";
  return outcome;
}

// What the BudgetGuard writes when it ends the process: the result line and the stats file of a
// time-limit run, with the steps that had finished (a single method's; none for a portfolio) but
// not the statistics of the step that was still running.
void report_stopped_at_budget(const PlanOptions& options, const std::string& method,
                              const std::string& model, const LiftedTask& task, double seconds,
                              const StepLog& log) {
  PlanOutcome late;
  late.method = method;
  late.model = model;
  late.status = RunStatus::kTimeLimit;
  late.exit_code = ExitCode::kOutOfTime;
  StepLog::Snapshot snap = log.snapshot();
  add_steps(late, std::move(snap.steps), SearchStatus::kTimeLimit);
  late.detail = late.steps.empty()
                    ? "stopped at the budget while the method was still running"
                    : fmt::format("stopped at the budget while the method was still running, "
                                  "after {} finished step{}",
                                  late.steps.size(), late.steps.size() == 1 ? "" : "s");
  // The running search's counters (LiveSearchCounters), on top of the finished steps'.
  late.search.expansions += snap.running.expansions;
  late.search.evaluations += snap.running.evaluations;
  late.search.generated += snap.running.generated;
  if (snap.running.initial_h >= 0) late.search.initial_h = snap.running.initial_h;
  print_result(options, late, task.num_objects(), seconds);
  if (options.stats_json.empty()) return;
  try {
    write_text_file(options.stats_json, stats_json(options, late, &task, seconds).dump(2) + "\n");
  } catch (const FlaxError& error) {
    std::fprintf(stderr, "%s\n", error.what());
  }
}

int run_plan(const PlanOptions& options) {
  const auto start = process_start();
  const Deadline deadline = engine_deadline(options.time_limit, start);
  auto seconds_so_far = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };

  std::optional<LiftedTask> task;
  PlanOutcome outcome;
  StepLog log;  // before the guard, which reads it until the process ends
  std::optional<BudgetGuard> guard;
  try {
    // Validate the engine name before the (possibly long) grounding.
    const auto engines = search_engines();
    if (std::find(engines.begin(), engines.end(), options.engine) == engines.end()) {
      throw FlaxError(ExitCode::kUsage, "flax plan: unknown --search '" + options.engine +
                                            "' (expected one of: " + engine_list_text() + ")");
    }
    parse_grounding_mode(options.grounding);  // a bad value is refused before any work
    parse_focus_mode(options.focus_order);
    task = load_task_arg("flax plan", options.domain, options.problem);
    MethodInputs inputs = method_inputs(options, *task);
    if (!options.quiet) print_header(options, inputs);
    if (!std::isinf(options.time_limit)) {
      // Ends the process at the budget should the engines overrun it (budget_guard.hpp). Started
      // before the address space is capped, which its thread's stack must not count against;
      // without a thread (none could start) the engines' own deadline still applies.
      const LiftedTask* loaded = &*task;
      const auto budget_end = start + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(options.time_limit));
      try {
        guard.emplace(budget_end, [&options, method = std::string(to_string(inputs.method)),
                                   model = inputs.model_path, loaded, &seconds_so_far, &log] {
          report_stopped_at_budget(options, method, model, *loaded, seconds_so_far(), log);
        });
      } catch (const std::system_error&) {
        guard.reset();
      }
    }
    cap_address_space(options.memory_limit_mb);
    try {
      outcome = plan_with_method(*task, options, inputs, deadline, &log);
    } catch (const std::bad_alloc&) {
      outcome = out_of_memory_outcome(inputs);
    }
    if (guard) guard->claim();
  } catch (const FlaxError& error) {
    if (guard) guard->claim();
    if (!options.stats_json.empty()) {
      outcome.status = RunStatus::kError;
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
  print_result(options, outcome, task->num_objects(), total_seconds);
  if (!options.stats_json.empty()) {
    write_text_file(options.stats_json,
                    stats_json(options, outcome, &*task, total_seconds).dump(2) + "\n");
  }
  return finish(static_cast<int>(outcome.exit_code));
}

std::function<int()> setup(CLI::App& app) {
  auto options = std::make_shared<PlanOptions>();
  app.add_option("domain", options->domain, "PDDL domain file (- reads standard input)")
      ->required();
  app.add_option("problem", options->problem, "PDDL problem file (- reads standard input)")
      ->required();
  app.add_option("--search", options->engine,
                 std::string("the search engine (default ") + kDefaultEngine +
                     "): " + engine_list_text());
  app.add_option("--time-limit", options->time_limit,
                 "for the whole call (parsing, grounding, search): 30, 30s, 5m, 1h, 0.5 "
                 "(seconds without a unit); exit 23 when it runs out")
      ->transform(Duration());
  app.add_option("--memory-limit", options->memory_limit_mb,
                 "cap on the process's address space (virtual memory, RLIMIT_AS, as Fast "
                 "Downward and flax bench --memory-limit): 512M, 4G, or MiB without a unit; "
                 "0: none; exit 22 when reached")
      ->transform(MemorySize());
  app.add_option("--node-limit", options->node_limit, "maximum expansions (exit 12 when reached)")
      ->check(WholeNumber(std::numeric_limits<int64_t>::max() / 2));
  app.add_option("--plan-file", options->plan_file, "write the plan here instead of stdout");
  app.add_option("--stats-json", options->stats_json,
                 "write statistics as JSON (docs/stats-json.md)");
  app.add_flag("-q,--quiet", options->quiet,
               "on stderr only the result line (no header line, no statistics)");
  app.add_option("--method", options->method,
                 method_list_text() + " (default: flax where the domain ships a model and rules, else "
                 "pure; docs/methods.md)");
  app.add_option("--model", options->model, "importance model (default: data/models/DOMAIN.json)");
  app.add_option("--seed", options->seed,
                 "training seed of the shipped model to use: 0 (default) is data/models/DOMAIN.json, "
                 "S > 0 is data/models/DOMAIN_seedS.json; ignored with --model")
      ->check(WholeNumber(std::numeric_limits<int>::max()));
  app.add_option("--relax-rules", options->relax_rules,
                 "relaxation rules (default: data/rules/DOMAIN_relaxation_rules_1.json)");
  app.add_option("--comp-rules", options->comp_rules,
                 "complementary rules (default: data/rules/DOMAIN_complementary_rules.json)");
  app.add_option("--full-probe", options->full_probe_fraction,
                 "with fallback: the full task for this fraction of the budget before a "
                 "method's last pruned step (default 0: none; docs/methods.md)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--large-step1", options->cut_step1_fraction,
                 "flax: step 1's end as a fraction of the budget on a task of more "
                 "than 1,000 objects, or once a PLOI attempt's task was too big to ground whole "
                 "(default 1/12; 1/6 or more: the paper's B/6 everywhere; docs/grounding.md)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--last-round-share", options->last_step_round_share,
                 "the last steps (complement, enhanced, fallback) of a task too big to ground "
                 "whole: the share of the time left each cut round gets before the next, bigger "
                 "one (default: see docs/grounding.md)")
      ->check(CLI::Range(0.01, 1.0));
  app.add_option("--full-task", options->full_task,
                 "with fallback, when the full task runs beside a method's pruned steps: after "
                 "the last one (at 3/4 of the budget), alongside it (taking turns on one core "
                 "from that step's start) or throughout (alongside from step 1 on); default: "
                 "the domain's (throughout for flax on SokomindPlus, alongside on MazeNamo "
                 "mazes of 1,001-2,000 objects, after elsewhere; docs/methods.md)")
      ->check(CLI::IsMember({"after", "alongside", "throughout"}));
  app.add_option("--full-task-weight", options->full_task_weight,
                 "with the full task throughout: once step 1 has ended without a plan, the "
                 "full task's turns are W times the pipeline's (default: the domain's: 0.25 "
                 "for flax on SokomindPlus, 1 elsewhere; docs/methods.md)")
      ->check(CLI::Range(0.01, 1000.0));
  app.add_option("--full-task-weight-step1", options->full_task_weight_step1,
                 "the same during step 1 (default: the domain's, 1 elsewhere)")
      ->check(CLI::Range(0.01, 1000.0));
  app.add_option("--turns", options->turns,
                 "what the turns of the full task alongside are counted in: expansions (1,000 "
                 "a turn) or work (search work units, about equal time; 5 million a turn); "
                 "default: the domain's (work for flax on SokomindPlus, expansions elsewhere; "
                 "docs/methods.md, \"Turns in work\")")
      ->check(CLI::IsMember({"expansions", "work"}));
  app.add_option("--step1-clock", options->step1_clock,
                 "with the full task throughout: step 1's slice (B/6) on the wall clock (wall) "
                 "or on the pipeline's share of the core beside the full task (share: step 1 "
                 "ends at B/6 x (1 + the step-1 weight), B/3 with equal turns; never past B/2); "
                 "default wall (docs/methods.md, \"Step 1 on the pipeline's share\")")
      ->check(CLI::IsMember({"wall", "share"}));
  app.add_option("--goal-dead-ends", options->goal_dead_ends,
                 "where bfws drops the successors that put a goal object where its goal cannot "
                 "be reached from (its variable's domain transition graph): pruned (default: "
                 "the subtasks of pruned object sets), all (the full task too) or off "
                 "(docs/search.md, \"Goal dead ends\")")
      ->check(CLI::IsMember({"pruned", "all", "off"}));
  app.add_flag("--no-fallback", options->no_fallback,
               "paper-faithful: never fall back to the full task when a method would give up");
  app.add_option("--probe-nodes", options->probe_nodes,
                 "flax: first try the full task for at most this many expansions (and 4% of "
                 "the budget) on tasks of at most 300 objects; 0: no probe, the paper's Flax "
                 "(docs/methods.md, \"The probe\")")
      ->check(CLI::Range(int64_t{0}, int64_t{1} << 40));
  app.add_option("--threads", options->threads,
                 "portfolio members run at once, one thread each (default 0: the machine's "
                 "cores; 1: the method alone): the method, pure, pure with the other engine, a "
                 "second importance schedule; the first answer on a clock of counted work wins, "
                 "so the result is the same on every run (docs/methods.md)")
      ->check(CLI::Range(0, 64));
  app.add_option("--grounding", options->grounding,
                 "auto (default), full or partial: auto grounds the whole task unless its "
                 "relaxed exploration finds more than 600,000 action instances, then grounds in "
                 "rounds of growing h^add bounds (docs/grounding.md)");
  app.add_option("--focus-order", options->focus_order,
                 "off, after-cap or always (default): whether the last steps' cut rounds (a "
                 "task too big to ground whole) keep the action instances of the goal's, the "
                 "rough plan's and the complementary rules' objects first, then the fewest "
                 "objects beyond them, instead of the cheapest in h^add; after-cap: only from "
                 "the first round the memory cap cut (docs/grounding.md, \"The focused order\")");
  app.add_option("--focus-penalty", options->focus_penalty,
                 "the focused order's level per argument outside the focus objects (default 1; "
                 "0: cost order only)")
      ->check(CLI::Range(int64_t{0}, int64_t{1} << 20));
  app.add_flag("--explain", options->explain,
               "per step: object count, what was added and why, time, planner status");
  app.footer(
      "On stderr: a header line (method, model, rules, limits), the statistics, and one result "
      "line (status, time, the step that found the plan and the objects it kept). "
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
