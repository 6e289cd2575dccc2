// One run (child process, stats, re-validation) and a whole benchmark (workers, resume, rows).
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>
#include <unordered_set>

#include "base/parallel_for.hpp"
#include "harness/progress.hpp"
#include "flax/harness.hpp"
#include "flax/errors.hpp"
#include "jsonio/read.hpp"
#include "flax/pddl.hpp"
#include "flax/plan.hpp"
#include "flax/slurm.hpp"

namespace flax::harness {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

// The planner's deadline is polled, so it may overshoot by a few milliseconds; more than this and
// a plan does not count as found within the budget.
constexpr double kBudgetTolerance = 0.05;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string format_number(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

// The last `limit` bytes of a file, on one line: enough to say why a child failed.
std::string file_tail(const std::string& path, size_t limit = 400) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  if (text.size() > limit) text = "..." + text.substr(text.size() - limit);
  for (char& c : text) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  return text;
}

std::string with_stderr(const std::string& message, const std::string& stderr_path) {
  std::string tail = file_tail(stderr_path);
  return tail.empty() ? message : message + "; stderr: " + tail;
}

std::string signal_name(int signal) {
  const char* name = sigabbrev_np(signal);
  return name != nullptr ? std::string("SIG") + name : "signal " + std::to_string(signal);
}

std::string substitute(std::string word, const RunSpec& run, const std::string& stats_path,
                       const std::string& plan_path) {
  const std::pair<const char*, std::string> replacements[] = {
      {"{domain}", run.domain_path}, {"{problem}", run.problem_path},
      {"{method}", run.method},      {"{budget}", format_number(run.budget)},
      {"{seed}", std::to_string(run.seed)}, {"{model}", run.model},
      {"{stats}", stats_path},       {"{plan}", plan_path}};
  for (const auto& [pattern, value] : replacements) {
    size_t at = 0;
    while ((at = word.find(pattern, at)) != std::string::npos) {
      word.replace(at, std::strlen(pattern), value);
      at += value.size();
    }
  }
  return word;
}

std::vector<std::string> command_for(const RunSpec& run, const RunnerConfig& config,
                                     const std::string& stats_path, const std::string& plan_path) {
  std::vector<std::string> argv;
  for (const std::string& word : config.command) {
    if (word == "{model-option}") {
      if (!run.model.empty() && run.method != "pure") {
        argv.push_back("--model");
        argv.push_back(run.model);
      } else if (run.seed != 0 && run.method != "pure") {
        argv.push_back("--seed");  // the planner's shipped model of that seed
        argv.push_back(std::to_string(run.seed));
      }
      continue;
    }
    argv.push_back(substitute(word, run, stats_path, plan_path));
  }
  return argv;
}

std::string scratch_root(const RunnerConfig& config) {
  if (!config.scratch_dir.empty()) return config.scratch_dir;
  const char* tmp = std::getenv("TMPDIR");
  return tmp != nullptr && tmp[0] != '\0' ? tmp : "/tmp";
}

std::atomic<uint64_t> run_counter{0};

// Fills the row from the stats file (the run's record, flax/run_record.hpp); returns "" or why
// the file is not usable.
std::string read_stats(const std::string& stats_path, Row* row, bool* plan_valid) {
  std::error_code ec;
  if (!fs::exists(stats_path, ec)) return "no stats file written";
  std::ifstream in(stats_path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  RunRecord stats;
  json document;
  try {
    document = jsonio::parse(buffer.str(), stats_path, "a flax stats file");
  } catch (const FlaxError& e) {
    return e.what();  // names the file, the line and the column
  }
  try {
    stats = run_record_from_json(document);
  } catch (const FlaxError& e) {
    return std::string("stats file: ") + e.what();
  }
  row->status = stats.status;
  row->planner_time_s = stats.total_seconds;
  row->objects_total = stats.objects_total;
  row->plan_length = stats.plan_length;
  row->plan_cost = stats.plan_cost;
  if (row->peak_memory_kb == 0) row->peak_memory_kb = stats.peak_memory_kb;
  *plan_valid = stats.plan_valid;
  row->steps = std::move(stats.steps);
  row->error = stats.detail;
  // The model the planner actually loaded (the shipped one when the run named none; none for
  // pure), not the one the run asked for.
  row->model = stats.model.value_or("");
  if (!stats.commit.empty()) row->commit = stats.commit;
  return "";
}

// Statuses a planner's exit code implies, for a child that exited without stats.
RunStatus status_from_exit_code(int code) {
  switch (code) {
    case static_cast<int>(ExitCode::kUnsolvable): return RunStatus::kUnsolvable;
    case static_cast<int>(ExitCode::kSearchExhausted): return RunStatus::kExhausted;
    case static_cast<int>(ExitCode::kOutOfMemory): return RunStatus::kMemoryLimit;
    case static_cast<int>(ExitCode::kOutOfTime): return RunStatus::kTimeLimit;
    default: return RunStatus::kBadStats;
  }
}

// The CPUs runs are pinned to, each handed to the run that takes it while no other has it (the
// least used one when there are more runs at a time than CPUs).
class CpuPool {
 public:
  explicit CpuPool(std::vector<int> cpus) : cpus_(std::move(cpus)), users_(cpus_.size(), 0) {}
  int take() {
    if (cpus_.empty()) return -1;
    std::lock_guard<std::mutex> lock(mutex_);
    const size_t best = static_cast<size_t>(
        std::min_element(users_.begin(), users_.end()) - users_.begin());
    ++users_[best];
    return static_cast<int>(best);
  }
  void give_back(int slot) {
    std::lock_guard<std::mutex> lock(mutex_);
    --users_[static_cast<size_t>(slot)];
  }
  int cpu(int slot) const { return cpus_[static_cast<size_t>(slot)]; }

 private:
  std::vector<int> cpus_;
  std::vector<int> users_;
  std::mutex mutex_;
};

struct CpuSlot {
  CpuPool& pool;
  int slot;
  int cpu = -1;
  explicit CpuSlot(CpuPool& owner) : pool(owner), slot(owner.take()) {
    if (slot >= 0) cpu = pool.cpu(slot);
  }
  ~CpuSlot() {
    if (slot >= 0) pool.give_back(slot);
  }
  CpuSlot(const CpuSlot&) = delete;
  CpuSlot& operator=(const CpuSlot&) = delete;
  RunnerConfig config(const RunnerConfig& shared) const {
    RunnerConfig mine = shared;
    mine.cpus = {cpu};
    return mine;
  }
};

// Slurm (scancel, its time limit) signals every process of a job, the runs' children too: a
// child can die of that SIGTERM before this process has seen its own. Its row would say "crash"
// and a resumed shard would skip the run, so such a row is dropped once the interrupt arrives
// (the harness itself only ever sends SIGKILL). A child killed alone is still a crash.
bool killed_with_the_job(const Row& row, const std::atomic<bool>* interrupt) {
  if (interrupt == nullptr || row.status != RunStatus::kCrash ||
      (row.signal != SIGTERM && row.signal != SIGINT && row.signal != SIGHUP)) {
    return false;
  }
  for (int waited = 0; waited < 100 && !interrupt->load(); ++waited) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return interrupt->load();
}

}  // namespace

std::vector<std::string> flax_plan_command(const std::string& flax_binary, int threads) {
  return {flax_binary, "plan",         "{domain}", "{problem}", "--method",
          "{method}",  "--time-limit", "{budget}", "{model-option}", "--stats-json",
          "{stats}",   "--plan-file",  "{plan}",   "--quiet", "--threads", std::to_string(threads)};
}

PlanChecker default_plan_checker() {
  // Parsing the domain once per suite keeps validation cheap; tasks are parsed per row.
  struct Cache {
    std::mutex mutex;
    std::map<std::string, std::shared_ptr<const Domain>> domains;
  };
  auto cache = std::make_shared<Cache>();
  return [cache](const RunSpec& run, const std::string& plan_path, int64_t* length,
                 int64_t* cost) -> std::string {
    std::shared_ptr<const Domain> domain;
    try {
      std::lock_guard<std::mutex> lock(cache->mutex);
      auto& slot = cache->domains[run.domain_path];
      if (!slot) slot = load_domain(run.domain_path);
      domain = slot;
    } catch (const FlaxError& e) {
      return std::string("the harness cannot read the domain: ") + e.what();
    }
    LiftedTask task;
    try {
      task = parse_problem(read_file(run.problem_path), run.problem_path, domain);
    } catch (const FlaxError& e) {
      return std::string("the harness cannot read the task: ") + e.what();
    }
    Plan plan;
    try {
      plan = load_plan(plan_path, task);
    } catch (const FlaxError& e) {
      return std::string("the plan file does not parse: ") + e.what();
    }
    ValidationResult result = validate(task, plan);
    if (!result.valid) return "the plan does not validate: " + result.message;
    *length = static_cast<int64_t>(plan.steps.size());
    *cost = result.cost;
    return "";
  };
}

Row execute_run(const RunSpec& run, const RunnerConfig& config,
                const std::atomic<bool>* interrupt) {
  const auto harness_start = Clock::now();
  Row row;
  row.suite = run.suite;
  row.task = run.task;
  row.method = run.method;
  row.seed = run.seed;
  row.budget = run.budget;
  row.model = run.model;
  row.commit = config.commit;
  row.node = slurm::this_host().node;
  row.cpu_model = slurm::this_host().cpu_model;
  row.cpus = slurm::cpu_list_text(config.cpus);

  const std::string prefix = (fs::path(scratch_root(config)) /
                              ("flax-run-" + std::to_string(getpid()) + "-" +
                               std::to_string(run_counter.fetch_add(1))))
                                 .string();
  const std::string stats_path = prefix + ".stats.json";
  const std::string plan_path = prefix + ".plan";
  const std::string stderr_path = prefix + ".stderr";
  std::error_code ec;
  for (const auto& path : {stats_path, plan_path, stderr_path}) fs::remove(path, ec);

  ChildLimits limits;
  limits.wall_seconds = run.budget + config.grace_seconds;
  limits.memory_mb = config.memory_mb;
  limits.cpus = config.cpus;
  ChildOutcome outcome =
      run_child(command_for(run, config, stats_path, plan_path), limits, stderr_path, interrupt);
  row.time_s = outcome.wall_seconds;
  row.overrun_s = outcome.wall_seconds - run.budget;
  row.cpu_s = outcome.cpu_seconds;
  row.peak_memory_kb = outcome.max_rss_kb;
  row.exit_code = outcome.exit_code;
  row.signal = outcome.signal;

  switch (outcome.end) {
    case ChildOutcome::End::kSpawnFailed:
      row.status = RunStatus::kSpawnFailed;
      row.error = outcome.error;
      break;
    case ChildOutcome::End::kInterrupted:
      row.status = RunStatus::kInterrupted;
      row.error = "the benchmark was interrupted";
      break;
    case ChildOutcome::End::kTimedOut:
      row.status = RunStatus::kTimeout;
      row.error = with_stderr("killed after " + format_number(limits.wall_seconds) +
                                  " s (budget + grace)",
                              stderr_path);
      break;
    case ChildOutcome::End::kSignaled:
      row.status = RunStatus::kCrash;
      row.error = with_stderr("killed by " + signal_name(outcome.signal), stderr_path);
      break;
    case ChildOutcome::End::kExited: {
      bool plan_valid = false;
      std::string stats_problem = read_stats(stats_path, &row, &plan_valid);
      if (!stats_problem.empty()) {
        row.status = status_from_exit_code(outcome.exit_code);
        row.error = with_stderr(stats_problem + " (exit code " +
                                    std::to_string(outcome.exit_code) + ")",
                                stderr_path);
        break;
      }
      if (row.status != RunStatus::kSolved) {
        if (row.error.empty()) {
          row.error = with_stderr(std::string("planner status ") + to_string(row.status),
                                  stderr_path);
        }
        break;
      }
      if (!fs::exists(plan_path, ec)) {
        row.status = RunStatus::kInvalidPlan;
        row.error = "the planner reported a plan but wrote no plan file";
        break;
      }
      int64_t length = 0, cost = 0;
      PlanChecker checker = config.checker ? config.checker : default_plan_checker();
      std::string problem = checker(run, plan_path, &length, &cost);
      if (!problem.empty()) {
        row.status = RunStatus::kInvalidPlan;
        row.error = problem + (plan_valid ? " (the planner claimed it valid)" : "");
        break;
      }
      row.plan_length = length;
      row.plan_cost = cost;
      double planner_time = row.planner_time_s.value_or(row.time_s);
      if (planner_time > run.budget + kBudgetTolerance) {
        row.status = RunStatus::kOverBudget;
        row.error = "solved after " + format_number(planner_time) + " s, budget " +
                    format_number(run.budget) + " s";
        break;
      }
      row.solved = true;
      row.error.clear();
      if (!config.keep_plans_dir.empty()) {
        fs::path target = fs::path(config.keep_plans_dir) / run.suite / run.method /
                          ("seed" + std::to_string(run.seed)) /
                          (fs::path(run.task).stem().string() + ".plan");
        fs::create_directories(target.parent_path(), ec);
        fs::copy_file(plan_path, target, fs::copy_options::overwrite_existing, ec);
      }
      break;
    }
  }
  for (const auto& path : {stats_path, plan_path, stderr_path}) fs::remove(path, ec);
  double child_time = row.planner_time_s.value_or(row.time_s);
  row.harness_overhead_s = std::max(0.0, seconds_since(harness_start) - child_time);
  return row;
}

BenchSummary run_benchmark(const std::vector<RunSpec>& runs, const RunnerConfig& config,
                           const BenchOptions& options, const std::atomic<bool>* interrupt) {
  BenchSummary summary;
  summary.planned = static_cast<int64_t>(runs.size());
  ResultsFile existing = read_results(options.out_path);
  for (const std::string& warning : existing.warnings) {
    std::cerr << "flax bench: " << warning << "\n";
  }
  std::unordered_set<std::string> done;
  for (const Row& row : existing.rows) done.insert(row.key());
  std::vector<const RunSpec*> todo;
  for (const RunSpec& run : runs) {
    if (done.count(run.key()) != 0) {
      ++summary.skipped;
    } else {
      todo.push_back(&run);
    }
  }
  ResultsWriter writer(options.out_path);

  RunnerConfig shared_config = config;
  if (!shared_config.checker) shared_config.checker = default_plan_checker();
  Progress progress(static_cast<int64_t>(todo.size()), summary.skipped, options.progress);

  CpuPool cpu_pool(options.pin_cpus);
  std::atomic<bool> stop{false};
  std::mutex mutex;  // guards summary and the first error
  std::exception_ptr first_error;
  // Children poll `stop`; this forwards the caller's interrupt to it, and is joined on every path.
  struct Watcher {
    std::atomic<bool> done{false};
    std::thread thread;
    ~Watcher() {
      done = true;
      if (thread.joinable()) thread.join();
    }
  } watcher;
  watcher.thread = std::thread([&] {
    while (!watcher.done.load()) {
      if (interrupt != nullptr && interrupt->load()) stop = true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  // false ends the hand-out of further runs (interrupted, or an error to rethrow below).
  base::parallel_for(todo.size(), std::max(1, options.jobs), [&](size_t index) {
    if (stop.load()) return false;
    try {
      CpuSlot slot(cpu_pool);
      Row row = slot.cpu < 0 ? execute_run(*todo[index], shared_config, &stop)
                             : execute_run(*todo[index], slot.config(shared_config), &stop);
      if (row.status == RunStatus::kInterrupted) return false;
      if (killed_with_the_job(row, interrupt)) return false;
      writer.append(row);
      std::lock_guard<std::mutex> lock(mutex);
      ++summary.executed;
      if (row.solved) ++summary.solved;
      summary.overheads.push_back(row.harness_overhead_s);
      if (row.status == RunStatus::kInvalidPlan) {
        ++summary.invalid_plans;
        progress.message("flax bench: WARNING: INVALID PLAN: " + row.suite + "/" + row.task +
                         " method " + row.method + " seed " + std::to_string(row.seed) + ": " +
                         row.error);
      }
      progress.finished(row.solved);
      return true;
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!first_error) first_error = std::current_exception();
      stop = true;
      return false;
    }
  });
  watcher.done = true;
  watcher.thread.join();
  progress.done();
  if (first_error) std::rethrow_exception(first_error);
  summary.interrupted = interrupt != nullptr && interrupt->load() &&
                        summary.executed + summary.skipped < summary.planned;
  return summary;
}

}  // namespace flax::harness
