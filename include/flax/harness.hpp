// The benchmark harness: suites of tasks, one child process per run, results as JSON Lines, and
// the paper's table (success rate and weighted planning time per suite and method).
//
// Contract:
// - A run is one (suite, task, method, seed); that tuple is its key. Every run executes in its
//   own child process (its own process group) under a hard wall-clock cap (budget + grace,
//   SIGKILL on overrun) and an address-space cap, so a crash or a runaway costs one row.
// - The child writes the stats JSON of docs/stats-json (the contract of `flax plan
//   --stats-json`). A missing or garbled stats file is a failed row that says why.
// - The harness re-validates every plan a child returns on the full task; a plan that does not
//   validate is a failed row with status "invalid-plan", never a success.
// - Rows are appended to the results file as they finish, one JSON object per line, each written
//   with a single write(2): an interrupted benchmark loses at most the row being written, and a
//   truncated last line is dropped on resume.
// - Metrics: SR = solved / runs; WPT = mean over runs of the time, a failed run counting as the
//   full budget. WPT% = mean over runs of time / budget. Seeds are aggregated by mean and sample
//   standard deviation over the per-seed values.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flax/names.hpp"
#include "flax/run_record.hpp"

namespace flax::harness {

// ---------------------------------------------------------------------------------------------
// Suites and the list of runs.

using flax::natural_less;  // flax/names.hpp

// The paper's budgets by maze size found in a suite folder's name: 10x10 -> 5 s, 12x12 -> 20 s,
// 15x15 -> 40 s. nullopt when the name carries none of them.
std::optional<double> budget_from_name(std::string_view name);

struct Suite {
  std::string name;                // the folder's base name, e.g. "10x10_easy"
  std::string dir;                 // as given
  std::string domain_path;         // --domain or DIR/domain.pddl
  std::vector<std::string> tasks;  // problem file names in natural order
  double budget = 0;               // seconds
};

// Lists the tasks of `dir`: every .pddl file except the domain, in natural order, the first
// `first` of them when first > 0. The domain is `domain_path` when non-empty, else
// DIR/domain.pddl. Throws FlaxError (kBadInput) when the folder, the domain or every task is
// missing.
Suite discover_suite(const std::string& dir, const std::string& domain_path, int first);

struct RunSpec {
  std::string suite;
  std::string task;          // problem file name, the key within the suite
  std::string domain_path;
  std::string problem_path;
  std::string method;
  int seed = 0;
  double budget = 0;         // seconds
  std::string model;         // "" = the planner's default
  std::string key() const;   // suite \t task \t method \t seed
};

// Rows in a stable order: suite, task, method, seed (the loops nest in that order).
// `models[seed]` is the model of that seed ("" for none); seeds are 0 .. models.size()-1.
std::vector<RunSpec> plan_runs(const std::vector<Suite>& suites,
                               const std::vector<std::string>& methods,
                               const std::vector<std::string>& models);

// Shard `index` of `count` (0-based): the runs whose position in `runs` is index mod count.
// Shards partition the runs exactly. Throws FlaxError (kUsage) unless 0 <= index < count.
std::vector<RunSpec> shard(const std::vector<RunSpec>& runs, int index, int count);

// Parses "i/N" into {i, N}; throws FlaxError (kUsage) on anything else.
std::pair<int, int> parse_shard(std::string_view text);

// ---------------------------------------------------------------------------------------------
// Result rows and the JSON Lines file.

// A row's steps are the record's (flax/run_record.hpp) without the `added` lists.
using flax::StepRecord;

struct Row {
  std::string suite, task, method;
  int seed = 0;
  double budget = 0;
  RunStatus status = RunStatus::kError;  // the planner's, or one only the harness gives
  bool solved = false;
  double time_s = 0;                    // child wall time, measured by the harness
  double overrun_s = 0;  // time_s - budget: how far past its budget the child ended (< 0: before)
  std::optional<double> planner_time_s; // total_seconds from the stats
  int64_t plan_length = 0;
  int64_t plan_cost = 0;
  std::optional<int64_t> objects_total;
  std::vector<StepRecord> steps;
  int64_t peak_memory_kb = 0;  // the child's maximum resident set (wait4), else the stats'
  int exit_code = -1;          // -1 when the child did not exit normally
  int signal = 0;              // the signal that ended the child, 0 if none
  std::string error;           // why the run failed, "" when solved
  double harness_overhead_s = 0;  // harness time around the run minus the child's own time
  double cpu_s = 0;               // user + system time of the child
  std::string model;   // the model file the planner used (from its stats), "" for none
  std::string commit;  // the planner binary's commit (its stats, else RunnerConfig::commit)
  // Where it ran (flax/slurm.hpp): the node's name, its CPU model and the CPUs the run was
  // pinned to ("" when not pinned). Rows written before these were recorded have "".
  std::string node, cpu_model, cpus;
  std::string key() const;
};

std::string row_to_json(const Row& row);  // one line, no newline
// Throws FlaxError (kBadInput) naming `where` when the text is not a row.
Row row_from_json(std::string_view line, const std::string& where);

struct ResultsFile {
  std::vector<Row> rows;
  std::vector<std::string> warnings;  // "file:line: why" for every skipped line
  int64_t good_bytes = 0;             // length of the prefix made of complete lines
  bool truncated_tail = false;        // the file ends in a partial line
};

// Reads a results file; a missing file is an empty result. Lines that are not rows are skipped
// with a warning; a final line without newline is an interrupted write (truncated_tail). A
// gzip-compressed file (the shipped docs/results/*.jsonl.gz) is read the same way; a damaged
// one throws FlaxError (kBadInput).
ResultsFile read_results(const std::string& path);
bool is_gzip_file(const std::string& path);

// Appends rows, one write(2) each. Opening cuts a truncated tail so the next row starts a line;
// a gzip-compressed file cannot be appended to (FlaxError kUsage).
class ResultsWriter {
 public:
  explicit ResultsWriter(const std::string& path);  // throws FlaxError when it cannot open
  ~ResultsWriter();
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;
  void append(const Row& row);  // thread-safe

 private:
  std::string path_;
  int fd_ = -1;
  std::mutex mutex_;
};

// ---------------------------------------------------------------------------------------------
// Running a child.

struct ChildLimits {
  double wall_seconds = 0;    // <= 0: none
  int64_t memory_mb = 0;      // RLIMIT_AS; <= 0: none
  std::vector<int> cpus = {};  // CPU affinity of the child; empty: inherited
};

struct ChildOutcome {
  enum class End { kExited, kSignaled, kTimedOut, kSpawnFailed, kInterrupted };
  End end = End::kSpawnFailed;
  int exit_code = -1;
  int signal = 0;
  double wall_seconds = 0;
  double cpu_seconds = 0;
  int64_t max_rss_kb = 0;
  std::string error;  // why it could not start
};

// Runs argv[0] (searched in PATH) with stdout to /dev/null and stderr to `stderr_path` (or
// /dev/null when empty), in its own process group, under `limits`. The whole group is killed
// when the wall cap passes or `*interrupt` becomes true.
ChildOutcome run_child(const std::vector<std::string>& argv, const ChildLimits& limits,
                       const std::string& stderr_path,
                       const std::atomic<bool>* interrupt = nullptr);

// ---------------------------------------------------------------------------------------------
// One run and a whole benchmark.

// Checks a plan file against the task; returns "" when valid (and sets length and cost), else
// why not. The default loads the task with flax::load_task and validates with flax::validate.
using PlanChecker = std::function<std::string(const RunSpec& run, const std::string& plan_path,
                                              int64_t* length, int64_t* cost)>;
PlanChecker default_plan_checker();

struct RunnerConfig {
  // argv of a run; placeholders {domain} {problem} {method} {budget} {seed} {model} {stats}
  // {plan} are replaced in every word. An argument "{model-option}" becomes "--model MODEL" (two
  // words) when the run has a model and the method is not "pure", "--seed S" when it has none
  // and a seed S > 0 (the planner's shipped model of that seed), and disappears otherwise.
  std::vector<std::string> command;
  double grace_seconds = 3;  // the wall cap is budget + grace
  int64_t memory_mb = 4096;
  std::string scratch_dir;   // where the per-run files go; "" = $TMPDIR or /tmp
  PlanChecker checker;       // empty = default_plan_checker()
  std::string keep_plans_dir;  // when non-empty, valid plans are copied to DIR/suite/method/...
  // The planner binary's commit, for rows whose child wrote no stats (a crash, a time-out);
  // "" when unknown (a foreign --planner-command).
  std::string commit;
  std::vector<int> cpus;  // the run's CPU affinity (ChildLimits::cpus); empty: inherited
};

// The command `flax plan` runs for a benchmark: the contract of the stats JSON. Each run gets
// `threads` threads (`flax plan --threads`; 1, the default, keeps Table I comparable).
std::vector<std::string> flax_plan_command(const std::string& flax_binary, int threads = 1);

// Runs one row. Never throws for the run's own failures: they become the row's status.
Row execute_run(const RunSpec& run, const RunnerConfig& config,
                const std::atomic<bool>* interrupt = nullptr);

struct BenchOptions {
  int jobs = 1;
  std::string out_path;
  bool progress = true;  // the progress bar on stderr
  // When non-empty, each run is pinned to one of these CPUs, one that no other running run has
  // while there is one (an array task's allocation, flax/slurm.hpp allocated_cpus()).
  std::vector<int> pin_cpus;
};

struct BenchSummary {
  int64_t planned = 0;   // rows of this shard
  int64_t skipped = 0;   // already in the results file
  int64_t executed = 0;
  int64_t solved = 0;
  int64_t invalid_plans = 0;
  bool interrupted = false;
  std::vector<double> overheads;  // harness overhead of each executed row
};

// Resumes `out_path`: runs whose key is already there are skipped; the others run `jobs` at a
// time, each row appended as it finishes. Stops early (killing running children, writing none
// of their rows) once `*interrupt` is true.
BenchSummary run_benchmark(const std::vector<RunSpec>& runs, const RunnerConfig& config,
                           const BenchOptions& options,
                           const std::atomic<bool>* interrupt = nullptr);

// ---------------------------------------------------------------------------------------------
// Metrics and reports.

enum class TimeSource { kWall, kPlanner };

struct Stat {
  double mean = 0;
  double std = 0;  // sample standard deviation over seeds; 0 with one seed
  int seeds = 0;
};

struct Cell {  // one suite and method
  Stat sr;       // fraction in [0, 1]
  Stat wpt_s;    // seconds
  Stat wpt_pct;  // percent of the budget
  int64_t runs = 0;
  int64_t solved = 0;
  std::map<std::string, int64_t> statuses;
};

struct Gain {  // Flax against PLOI, relative, in percent
  double sr_gain_pct = 0;        // (SR_flax - SR_ploi) / SR_ploi
  double wpt_reduction_pct = 0;  // (WPT_ploi - WPT_flax) / WPT_ploi, on WPT%
  bool sr_defined = false;       // false when SR_ploi is 0
  bool wpt_defined = false;
};

struct SuiteTable {
  std::string suite;
  double budget = 0;  // the budget of the suite's rows (the largest, if they differ)
  int64_t tasks = 0;
  std::map<std::string, Cell> cells;  // by method
  std::optional<Gain> gain;
};

// Where a method's time goes, summed over all its runs (every suite and seed).
struct TimeBreakdown {
  int64_t runs = 0;
  int64_t with_planner_time = 0;                 // runs whose stats gave the planner's own time
  std::map<std::string, double> step_seconds;    // per step kind ("ploi", "relax", ...)
  std::map<std::string, int64_t> step_count;     // attempts per step kind
  double ground_seconds = 0;                     // grounding, within the steps (where recorded)
  bool ground_recorded = false;
  double other_seconds = 0;    // planner time outside the steps: parsing, GNN scoring, restriction
                               // and the final validation
  double harness_seconds = 0;  // wall time outside the planner's own: process start, reaping
  std::map<std::string, int64_t> solved_by;  // step kind whose plan was returned
};

// How well a method's runs kept their limits, over all its runs (every suite and seed):
// docs/hardening.md. Overruns are over the runs that ended at the budget (time-limit, killed by
// the harness, a plan after the budget), where the budget is what the caller waits for.
struct ResourceFigures {
  int64_t runs = 0;
  int64_t at_budget = 0;                // runs that ended at the budget
  int64_t over_20ms = 0;                // of those, ended more than 20 ms past it
  double overrun_p50_s = 0, overrun_p99_s = 0, overrun_max_s = 0;
  int64_t peak_memory_p50_kb = 0, peak_memory_p99_kb = 0, peak_memory_max_kb = 0;  // all runs
};

// The p-th percentile (0..100) by the nearest-rank method: the smallest value with at least p%
// of the values at or below it; 0 for none.
double percentile(std::vector<double> values, double p);

std::map<std::string, ResourceFigures> resource_figures(const std::vector<const Row*>& rows);

struct Report {
  std::vector<std::string> methods;  // pure, ploi, ploi+comp, ploi+relax, flax, then others
  std::vector<SuiteTable> suites;    // in order of first appearance in the rows
  std::map<std::string, Cell> average;  // SR and WPT% averaged over suites (per seed first)
  std::optional<Gain> average_gain;
  int64_t rows = 0;
  int64_t duplicates = 0;  // rows whose key appeared before (the last one wins)
  std::vector<std::string> invalid_plans;  // "suite/task method seed S: why"
  std::optional<double> overhead_median_s;
  std::vector<std::string> warnings;
  // Per suite and method, the times of the solved runs and the run count (for the chart).
  std::map<std::string, std::map<std::string, std::pair<std::vector<double>, int64_t>>> solve_times;
  std::map<std::string, TimeBreakdown> time_breakdown;  // per method
  std::map<std::string, ResourceFigures> resources;      // per method
  // Rows per CPU model and the number of nodes (rows that record them); more than one model is
  // flagged in `warnings` (MIXED HARDWARE).
  std::map<std::string, int64_t> cpu_models;
  int64_t nodes = 0;
};

Report make_report(const std::vector<Row>& rows, TimeSource time_source = TimeSource::kWall);

std::string render_markdown(const Report& report);
std::string render_resources(const Report& report);  // the markdown table of `resources`
std::string render_csv(const Report& report);
std::string render_json(const Report& report);
// The paper's Figure 1: per suite, the fraction solved by time t for each method.
std::string render_svg(const Report& report, bool log_time = false);

double median(std::vector<double> values);

// Growth with the task's size (flax report --scaling). A suite whose name holds a size "NxM"
// (the first one) has N*M cells; its rows go to the series "METHOD LABEL", LABEL being the rest
// of the name ("30x30-full" -> "full"; none: the method alone). Suites without a size are left
// out. Per series and size: runs, solved, the median wall and CPU time and the median and
// maximum peak memory of all runs (failed ones at the time they ended); per series the
// least-squares slope k of log(median) against log(cells) (y ~ cells^k), where two sizes or more
// have positive values.
struct ScalingPoint {
  int64_t cells = 0;
  int64_t runs = 0, solved = 0;
  double budget_s = 0;
  double median_time_s = 0, median_cpu_s = 0;
  double median_peak_mb = 0, max_peak_mb = 0;
};
struct ScalingSeries {
  std::string name;
  std::vector<ScalingPoint> points;  // by cells, ascending
  std::optional<double> cpu_exponent, memory_exponent;
};
std::vector<ScalingSeries> scaling_series(const std::vector<Row>& rows);
std::string render_scaling_markdown(const std::vector<ScalingSeries>& series);
// Two log-log panels: median CPU time and median peak memory against cells, one line a series.
std::string render_scaling_svg(const std::vector<ScalingSeries>& series);

}  // namespace flax::harness
