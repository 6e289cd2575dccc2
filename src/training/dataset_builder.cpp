// The MazeNamo data-set builder (contract in include/flax/training.hpp).
#include "flax/training.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <ostream>
#include <sstream>
#include <thread>

#include "flax/errors.hpp"
#include "flax/ground_task.hpp"
#include "flax/mazenamo.hpp"
#include "flax/plan.hpp"
#include "flax/search.hpp"
#include "flax/solve.hpp"

namespace flax::training {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// A maze's fate. Kept levels are 0..3; the rest are discards.
enum class Verdict { kEasy, kMedium, kHard, kExpert, kTrivial, kUnsolved, kTooHard, kOverQuota,
                     kGenerated };

const char* verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::kEasy: return "easy";
    case Verdict::kMedium: return "medium";
    case Verdict::kHard: return "hard";
    case Verdict::kExpert: return "expert";
    case Verdict::kTrivial: return "trivial";
    case Verdict::kUnsolved: return "unsolved";
    case Verdict::kTooHard: return "too-hard";
    case Verdict::kOverQuota: return "over-quota";
    case Verdict::kGenerated: return "generated";
  }
  return "?";
}

bool parse_verdict(const std::string& name, Verdict* out) {
  for (int v = 0; v <= static_cast<int>(Verdict::kGenerated); ++v) {
    if (name == verdict_name(static_cast<Verdict>(v))) {
      *out = static_cast<Verdict>(v);
      return true;
    }
  }
  return false;
}

int level_of(Verdict verdict) {
  int v = static_cast<int>(verdict);
  return v <= 3 ? v : -1;
}

struct Outcome {
  Verdict verdict = Verdict::kUnsolved;
  int level = -1;              // the solve-time level, before quotas
  double seconds = 0;
  int64_t plan_length = -1;
  int64_t expansions = 0;
  mazenamo::Map map;
  std::string plan_text;       // IPC format, when solved
};

// `solve_cap` <= `cap`: where every level from some k up has its quota filled, a maze slower
// than level k's lower boundary could only be over quota, so its search stops there.
Outcome solve_maze(const DatasetOptions& options, const std::array<double, 3>& thresholds,
                   double cap, double solve_cap, double min_seconds, uint64_t seed) {
  Outcome outcome;
  outcome.map = mazenamo::generate({.size = options.size}, seed);
  if (!options.solve) {
    outcome.verdict = Verdict::kGenerated;
    return outcome;
  }
  SolveRun run = solve_for_dataset(mazenamo::task_from_map(outcome.map), options.engine,
                                   solve_cap, options.memory_limit_mb);
  outcome.seconds = run.seconds;
  outcome.expansions = run.expansions;
  outcome.plan_length = run.plan_length;
  outcome.plan_text = std::move(run.plan_text);
  if (run.status == "unsolved") {
    outcome.verdict = Verdict::kUnsolved;
    return outcome;
  }
  if (solve_cap < cap && (run.status != "solved" || outcome.seconds >= solve_cap)) {
    outcome.verdict = Verdict::kOverQuota;
    return outcome;
  }
  if (run.status != "solved" || outcome.seconds > cap) {
    outcome.verdict = Verdict::kTooHard;
    return outcome;
  }
  const int64_t min_length = (int64_t{options.size} * options.size + 9) / 10;  // ceil(0.1 n^2)
  if (outcome.seconds < min_seconds || outcome.plan_length < min_length) {
    outcome.verdict = Verdict::kTrivial;
    return outcome;
  }
  int level = 0;
  while (level < 3 && outcome.seconds >= thresholds[level]) ++level;
  outcome.level = level;
  outcome.verdict = static_cast<Verdict>(level);
  return outcome;
}

std::string manifest_header(const DatasetOptions& options) {
  return fmt::format("# flax mazenamo dataset: size={} seed={} solve={} engine={}", options.size,
                     options.seed, options.solve ? 1 : 0, options.engine);
}

std::string format_duration(double seconds) {
  if (!(seconds < 1e9)) return "?";
  int64_t s = static_cast<int64_t>(seconds + 0.5);
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, s / 60 % 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

void write_file(const fs::path& path, const std::string& contents) {
  // Write aside and rename, so an interrupted run never leaves a half-written task behind.
  fs::path temporary = path;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << contents;
    if (!out) throw FlaxError(ExitCode::kBadInput, temporary.string() + ": cannot write");
  }
  fs::rename(temporary, path);
}

}  // namespace

SolveRun solve_for_dataset(const LiftedTask& task, const std::string& engine, double cap_seconds,
                           int64_t memory_limit_mb) {
  SearchOptions search_options;
  search_options.engine = engine;
  search_options.deadline = Deadline::in_seconds(cap_seconds);
  search_options.memory_limit_mb = memory_limit_mb;
  SolveResult solved = solve(task, search_options);
  SolveRun run;
  // The level thresholds were calibrated on grounding plus search; validation is not counted.
  run.seconds = solved.seconds - solved.validate_seconds;
  run.expansions = solved.search.expansions;
  switch (solved.status) {
    case SearchStatus::kSolved: break;
    case SearchStatus::kTimeLimit:
    case SearchStatus::kMemoryLimit:
    case SearchStatus::kNodeLimit:
      run.status = "too-hard";
      return run;
    case SearchStatus::kUnsolvable:
    case SearchStatus::kExhausted:
      run.status = "unsolved";
      return run;
  }
  if (!solved.plan_on_full) {
    throw FlaxError(ExitCode::kInternal,
                    fmt::format("{}: the planner's plan is invalid: {}", task.problem_name,
                                solved.invalid_reason));
  }
  run.status = "solved";
  run.plan_length = static_cast<int64_t>(solved.plan_on_full->steps.size());
  run.plan_text = write_plan(*solved.plan_on_full, task);
  return run;
}

std::array<double, 3> default_thresholds(int size) {
  // Geometric midpoints between the median solve times of the reference 10 x 10 levels
  // (docs/mazenamo.md); larger mazes scale with the number of cells, as grounding does.
  const std::array<double, 3> base = {0.11, 0.21, 1.1};
  double scale = std::max(1.0, (double(size) * size) / 100.0);
  return {base[0] * scale, base[1] * scale, base[2] * scale};
}

double default_cap(int size) { return 60.0 * std::max(1.0, (double(size) * size) / 100.0); }

double default_min_seconds(int /*size*/) { return 0.0; }

DatasetSummary build_dataset(const DatasetOptions& options, std::ostream* progress) {
  if (options.out_dir.empty()) throw FlaxError(ExitCode::kUsage, "--out DIR is required");
  if (options.count < 0) throw FlaxError(ExitCode::kUsage, "--count must be non-negative");
  if (options.jobs < 1 || options.jobs > 256) {
    throw FlaxError(ExitCode::kUsage, "--jobs must be between 1 and 256");
  }
  // Validate the size once, up front, rather than in a worker.
  mazenamo::generate({.size = options.size}, 0);
  std::array<double, 3> thresholds = options.thresholds;
  if (thresholds == std::array<double, 3>{0, 0, 0}) thresholds = default_thresholds(options.size);
  double cap = options.cap_seconds > 0 ? options.cap_seconds : default_cap(options.size);
  double min_seconds =
      options.min_seconds >= 0 ? options.min_seconds : default_min_seconds(options.size);
  if (!(thresholds[0] <= thresholds[1] && thresholds[1] <= thresholds[2] &&
        thresholds[2] <= cap && thresholds[0] >= 0)) {
    throw FlaxError(ExitCode::kUsage,
                    fmt::format("thresholds must rise and stay under the cap: {},{},{} cap {}",
                                thresholds[0], thresholds[1], thresholds[2], cap));
  }

  const fs::path root(options.out_dir);
  std::error_code error;
  fs::create_directories(root, error);
  if (error) throw FlaxError(ExitCode::kBadInput, options.out_dir + ": cannot create directory");
  const fs::path manifest_path = root / "manifest.tsv";
  const std::string header = manifest_header(options);

  DatasetSummary summary;
  std::map<int64_t, Verdict> resumed;
  if (fs::exists(manifest_path)) {
    std::ifstream in(manifest_path);
    std::string line;
    int line_number = 0;
    while (std::getline(in, line)) {
      ++line_number;
      if (line_number == 1) {
        if (line != header) {
          throw FlaxError(ExitCode::kBadInput,
                          fmt::format("{}:1: manifest of another run (\"{}\"), expected \"{}\"; "
                                      "use another --out directory",
                                      manifest_path.string(), line, header));
        }
        continue;
      }
      if (line.empty() || line[0] == '#') continue;
      std::istringstream fields(line);
      int64_t index = -1;
      std::string seed, verdict_text;
      Verdict verdict;
      if (!(fields >> index >> seed >> verdict_text) || index < 0 ||
          !parse_verdict(verdict_text, &verdict)) {
        throw FlaxError(ExitCode::kBadInput,
                        fmt::format("{}:{}: malformed manifest line, expected INDEX SEED VERDICT",
                                    manifest_path.string(), line_number));
      }
      resumed[index] = verdict;
    }
  }
  std::ofstream manifest(manifest_path, std::ios::app);
  if (!manifest) throw FlaxError(ExitCode::kBadInput, manifest_path.string() + ": cannot write");
  if (resumed.empty() && fs::file_size(manifest_path) == 0) {
    manifest << header << "\n# index\tseed\tverdict\tsolve_seconds\tplan_length\texpansions\n";
    manifest.flush();
  }

  auto quota_full = [&](int level) {
    return options.quota[level] >= 0 && summary.kept[level] >= options.quota[level];
  };
  auto all_full = [&] {
    if (!options.solve) return false;
    for (int level = 0; level < 4; ++level) {
      if (!quota_full(level)) return false;
    }
    return true;
  };
  auto count_verdict = [&](Verdict verdict) {
    ++summary.decided;
    int level = level_of(verdict);
    if (level >= 0) {
      ++summary.kept[level];
      return;
    }
    switch (verdict) {
      case Verdict::kTrivial: ++summary.trivial; break;
      case Verdict::kUnsolved: ++summary.unsolved; break;
      case Verdict::kTooHard: ++summary.too_hard; break;
      case Verdict::kOverQuota: ++summary.over_quota; break;
      default: break;
    }
  };
  for (const auto& [index, verdict] : resumed) {
    if (index < options.count) count_verdict(verdict);
  }
  summary.resumed = summary.decided;

  std::vector<fs::path> folders;
  if (options.solve) {
    for (const char* level : kLevelNames) folders.push_back(root / level);
  } else {
    folders.push_back(root / "generated");
  }
  for (const fs::path& folder : folders) {
    fs::create_directories(folder, error);
    if (error) throw FlaxError(ExitCode::kBadInput, folder.string() + ": cannot create directory");
    if (!fs::exists(folder / "domain.pddl")) {
      write_file(folder / "domain.pddl", mazenamo::domain_pddl());
    }
  }

  // Workers solve mazes in any order; this thread commits their outcomes in index order.
  std::mutex mutex;
  std::condition_variable ready;
  std::map<int64_t, Outcome> finished;
  std::atomic<int64_t> next_index{0};
  std::atomic<bool> stop{all_full()};
  // Which levels' quotas are filled, for the workers (summary belongs to this thread).
  std::array<std::atomic<bool>, 4> level_full{};
  auto publish_full_levels = [&] {
    for (int level = 0; level < 4; ++level) level_full[level] = options.solve && quota_full(level);
  };
  publish_full_levels();
  auto solve_cap = [&] {
    double result = cap;
    for (int level = 3; level >= 1 && level_full[level].load(); --level) {
      result = std::min(result, thresholds[level - 1]);
    }
    return result;
  };
  std::exception_ptr failure;
  auto worker = [&] {
    for (;;) {
      int64_t index = next_index.fetch_add(1);
      if (index >= options.count || stop.load()) return;
      if (resumed.count(index)) continue;
      Outcome outcome;
      try {
        outcome = solve_maze(options, thresholds, cap, solve_cap(), min_seconds,
                             mazenamo::maze_seed(options.seed, static_cast<uint64_t>(index)));
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        stop = true;
        ready.notify_all();
        return;
      }
      std::lock_guard lock(mutex);
      finished.emplace(index, std::move(outcome));
      ready.notify_all();
    }
  };
  std::vector<std::thread> threads;
  // Joins the workers on every exit path, an exception from this thread included.
  struct JoinGuard {
    std::atomic<bool>* stop;
    std::vector<std::thread>* threads;
    ~JoinGuard() {
      *stop = true;
      for (std::thread& thread : *threads) {
        if (thread.joinable()) thread.join();
      }
    }
  } join_guard{&stop, &threads};
  for (int j = 0; j < options.jobs; ++j) threads.emplace_back(worker);

  const auto start = Clock::now();
  auto last_report = start - std::chrono::seconds(10);
  int64_t solved_now = 0;
  auto report = [&](bool final_line) {
    if (options.quiet || progress == nullptr) return;
    auto now = Clock::now();
    if (!final_line && now - last_report < std::chrono::milliseconds(1000)) return;
    last_report = now;
    double seconds = std::chrono::duration<double>(now - start).count();
    int64_t remaining = options.count - summary.decided;
    double eta = solved_now > 0 ? seconds / solved_now * remaining : 1e18;
    if (options.solve) {
      // The ETA assumes every maze is tried; full quotas end the run sooner.
      *progress << fmt::format(
          "mazenamo: {}/{} mazes, kept easy {} medium {} hard {} expert {}, discarded {}, "
          "{:.1f} s elapsed, ETA {}\n",
          summary.decided, options.count, summary.kept[0], summary.kept[1], summary.kept[2],
          summary.kept[3], summary.trivial + summary.unsolved + summary.too_hard + summary.over_quota,
          seconds, final_line ? "done" : format_duration(eta));
    } else {
      *progress << fmt::format("mazenamo: {}/{} mazes written, {:.1f} s elapsed, ETA {}\n",
                               summary.decided, options.count, seconds,
                               final_line ? "done" : format_duration(eta));
    }
    progress->flush();
  };

  for (int64_t index = 0; index < options.count; ++index) {
    if (resumed.count(index)) continue;
    Outcome outcome;
    {
      std::unique_lock lock(mutex);
      auto done = [&] { return finished.count(index) > 0 || failure || stop.load(); };
      while (!ready.wait_for(lock, std::chrono::milliseconds(500), done)) {
        lock.unlock();
        report(false);
        lock.lock();
      }
      if (failure || !finished.count(index)) break;
      outcome = std::move(finished.at(index));
      finished.erase(index);
    }
    Verdict verdict = outcome.verdict;
    int level = level_of(verdict);
    if (level >= 0 && quota_full(level)) verdict = Verdict::kOverQuota;
    const std::string name = fmt::format("mazenamo_{}", index);
    uint64_t seed = mazenamo::maze_seed(options.seed, static_cast<uint64_t>(index));
    if (level_of(verdict) >= 0 || verdict == Verdict::kGenerated) {
      const fs::path folder = verdict == Verdict::kGenerated ? root / "generated"
                                                               : root / kLevelNames[level];
      write_file(folder / (name + ".map"), mazenamo::map_to_text(outcome.map));
      write_file(folder / (name + ".pddl"), mazenamo::write_problem(outcome.map, name));
      if (!outcome.plan_text.empty()) write_file(folder / (name + ".plan"), outcome.plan_text);
    }
    manifest << fmt::format("{}\t{}\t{}\t{:.4f}\t{}\t{}\n", index, seed, verdict_name(verdict),
                            outcome.seconds, outcome.plan_length, outcome.expansions);
    manifest.flush();
    count_verdict(verdict);
    publish_full_levels();
    ++solved_now;
    report(false);
    if (all_full()) {
      summary.quotas_filled = true;
      stop = true;
      break;
    }
  }
  stop = true;
  for (std::thread& thread : threads) thread.join();
  std::lock_guard lock(mutex);
  if (failure) std::rethrow_exception(failure);
  summary.quotas_filled = all_full();
  report(true);
  return summary;
}

}  // namespace flax::training
