// The record of a run: the one schema behind `flax plan --stats-json` (docs/stats-json.md), the
// bench harness that reads it back, the result rows of `flax bench`, the reports and the tests.
// Step kinds and statuses are enums here, each with its one spelling; nothing else in Flax spells
// them as strings.
//
// Contract:
// - Field names are those of docs/stats-json.md and docs/bench.md; new fields may be added,
//   none is renamed or removed (shipped results in docs/results/ must stay readable).
// - to_json writes every field that is set; an std::optional that is empty is left out, except
//   where the document promises null (threshold, model, time_limit).
// - run_record_from_json() accepts what the writer writes and what older writers wrote (missing
//   optional fields take their defaults). A present field of the wrong type, an unknown status or
//   step kind, or a missing "status" throws FlaxError(kBadInput) naming the JSON path and what
//   was expected, e.g. `steps[2].seconds: expected a number`. from_json() does the same.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flax/search.hpp"

namespace flax {

// ---------------------------------------------------------------------------------------------
// Step kinds: what one planning attempt of a method was.

enum class StepKind {
  kPloi,        // a restriction to the goal objects and the objects scored above a threshold
  kRelax,       // the rule-relaxed full task (step 2's rough plan)
  kEnhanced,    // ploi+relax: the set after adding the rough plan's objects
  kComplement,  // the set closed under the complementary rules
  kFull,        // the full task (pure)
  kFallback,    // the full task after a method's own steps gave up
};

// In pipeline order; the order of reports.
const std::vector<StepKind>& step_kinds();
const char* to_string(StepKind kind);
std::optional<StepKind> parse_step_kind(std::string_view name);

// ---------------------------------------------------------------------------------------------
// Statuses. The planner's own (the stats file) come first; the harness adds the rest for runs
// whose child failed in a way the planner could not report.

enum class RunStatus {
  kSolved, kUnsolvable, kExhausted, kTimeLimit, kMemoryLimit, kNodeLimit, kError,
  // Harness only:
  kCrash,        // the child died of a signal
  kTimeout,      // killed at budget + grace
  kInvalidPlan,  // the harness's own validation rejected the plan
  kBadStats,     // no usable stats file
  kSpawnFailed,  // the child could not be started
  kOverBudget,   // solved, but after the budget
  kInterrupted,  // the benchmark was stopped; such rows are never written
};

const std::vector<RunStatus>& run_statuses();
const char* to_string(RunStatus status);
std::optional<RunStatus> parse_run_status(std::string_view name);
bool is_planner_status(RunStatus status);  // one a stats file may carry
RunStatus run_status(SearchStatus status);
std::ostream& operator<<(std::ostream& out, RunStatus status);
std::ostream& operator<<(std::ostream& out, StepKind kind);

std::optional<SearchStatus> parse_search_status(std::string_view name);

// ---------------------------------------------------------------------------------------------
// The record.

// Why an object entered the set of an attempt.
struct AddedObject {
  std::string name;
  std::string reason;  // "goal", "score 0.93", "rough plan", "rule oat"
};

// One planning attempt as recorded. The stats file carries every field; result rows carry all
// but `added` (and rows written before a field existed lack it).
struct StepRecord {
  StepKind step = StepKind::kFull;
  int64_t objects = 0;
  std::optional<double> threshold;       // ploi attempts
  std::optional<double> started_at;      // seconds since the call began
  double seconds = 0;
  std::optional<double> ground_seconds;
  SearchStatus status = SearchStatus::kTimeLimit;
  std::optional<bool> plan_valid_on_full;
  std::optional<int64_t> operators;      // of the ground task searched
  std::optional<int64_t> expansions;
  std::optional<int64_t> work;           // SearchStats::work of the step's searches
  std::optional<int64_t> goal_dead_ends; // SearchStats::goal_dead_ends, when above 0
  std::optional<std::vector<AddedObject>> added;
  // Set (true) only when it happened: the exhaustive check decided the attempt (solved or proved
  // unsolvable; docs/methods.md), and its ground task was derived from the full task's one
  // exploration (flax/ground_restrict.hpp).
  std::optional<bool> decided_by_check;
  std::optional<bool> derived_grounding;
};

struct GroundingRecord {
  int64_t atoms = 0, static_atoms = 0, operators = 0, variables = 0, mutex_groups = 0;
  int64_t state_bytes = 0;
  double seconds = 0;
  // Partial grounding (flax/solve.hpp); absent in records written before it existed.
  std::optional<bool> partial = std::nullopt;  // the task searched last held only some operators
  std::optional<int64_t> rounds = std::nullopt;  // groundings tried (seconds sums them)
  std::optional<int64_t> cost_bound = std::nullopt;  // the last round's h^add bound, if it cut
};

struct SearchRecord {
  int64_t expansions = 0, evaluations = 0, generated = 0, registered_states = 0;
  double seconds = 0;
  std::optional<int64_t> initial_h;  // A*'s h of the initial state (of the last task searched)
  double heuristic_seconds = 0;      // of `seconds`: inside heuristic evaluations (A*)
  int64_t work = 0;  // SearchStats::work; 0 in records written before it existed
  int64_t goal_dead_ends = 0;  // SearchStats::goal_dead_ends (written only when above 0)
};

// One member of a portfolio (`flax plan --threads N`, flax/portfolio.hpp).
struct PortfolioMemberRecord {
  std::string name;             // "flax/lama-first", "pure/lama-first", ...
  RunStatus status = RunStatus::kError;
  double seconds = 0;           // its wall time
  int64_t steps = 0;            // its planning attempts
  bool stopped = false;         // stopped by the clock: it could no longer answer first
  int64_t plan_cost = 0;        // of its valid plan (0: none)
  int64_t work = 0;             // its count on the virtual clock when it returned (flax/work_meter.hpp)
  double finished_at = 0;       // seconds from the portfolio's start to its return
};

struct PortfolioRecord {
  int64_t threads = 1;
  std::optional<std::string> winner;  // the member whose plan is the result; null: none
  std::vector<PortfolioMemberRecord> members;
};

// The stats file of one `flax plan` call.
struct RunRecord {
  RunStatus status = RunStatus::kError;  // a planner status
  int exit_code = 0;
  std::string method;
  std::optional<std::string> model;      // the model file actually used; null for pure
  std::string search;                    // the engine
  std::optional<double> time_limit;      // null: none
  int64_t memory_limit_mb = 0, node_limit = 0;
  std::optional<double> total_seconds;
  int64_t plan_length = 0, plan_cost = 0;
  bool plan_valid = false;
  int64_t peak_memory_kb = 0;
  std::optional<int64_t> objects_total;
  std::vector<StepRecord> steps;
  std::optional<GroundingRecord> grounding;
  std::optional<SearchRecord> search_stats;
  std::string detail;                    // why unsolvable, or the error message; "" = none
  std::string commit;                    // build_commit() of the binary that wrote it
  // Set when the call ran a portfolio (--threads above 1): then `steps` are the winner's (or,
  // without a winner, those of the member whose status is the result's).
  std::optional<PortfolioRecord> portfolio;
};

void to_json(nlohmann::json& json, StepKind kind);
void from_json(const nlohmann::json& json, StepKind& kind);
void to_json(nlohmann::json& json, RunStatus status);
void from_json(const nlohmann::json& json, RunStatus& status);
void to_json(nlohmann::json& json, const AddedObject& added);
void to_json(nlohmann::json& json, const StepRecord& step);
void from_json(const nlohmann::json& json, StepRecord& step);
void to_json(nlohmann::json& json, const RunRecord& record);
void from_json(const nlohmann::json& json, RunRecord& record);

// `where` prefixes the path in error messages (e.g. the file name).
StepRecord step_record_from_json(const nlohmann::json& json, const std::string& where);
RunRecord run_record_from_json(const nlohmann::json& json, const std::string& where = "");

// The commit this binary was built from (`git describe --always --dirty` at configure time),
// "unknown" when it was configured outside a git checkout.
const char* build_commit();

}  // namespace flax
