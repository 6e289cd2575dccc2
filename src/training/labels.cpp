// Importance labels from optimal plans (contract in include/flax/training.hpp).
#include "flax/training.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "base/parallel_for.hpp"
#include "flax/deadline.hpp"
#include "flax/errors.hpp"
#include "flax/names.hpp"
#include "flax/ground_task.hpp"
#include "flax/pddl.hpp"
#include "flax/search.hpp"
#include "flax/solve.hpp"
#include "jsonio/read.hpp"

namespace flax::training {
namespace {

namespace fs = std::filesystem;

constexpr int kCacheVersion = 1;

// FNV-1a, 64 bits: a content key for the cache, not a security measure.
uint64_t fnv1a(const std::string& text, uint64_t hash = 0xcbf29ce484222325ull) {
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

std::string cache_key(const std::string& domain_text, const std::string& problem_text,
                      const std::string& engine) {
  uint64_t hash = fnv1a(domain_text);
  hash = fnv1a("\n;; problem\n", hash);
  hash = fnv1a(problem_text, hash);
  hash = fnv1a("\n;; engine " + engine, hash);
  std::ostringstream out;
  out << std::hex;
  out.width(16);
  out.fill('0');
  out << hash;
  return out.str();
}

// What a cache file says, if it is a readable entry of this cache version and engine that still
// holds for the options (a time limit recorded under a shorter cap does not: a longer cap might
// succeed). A damaged or foreign entry reads as no entry: the task is labelled again.
struct CacheEntry {
  LabelStatus status = LabelStatus::kTimeLimit;
  std::vector<std::string> important;  // object names, for kLabeled
};

std::optional<CacheEntry> read_cache_entry(const fs::path& path, const LabelOptions& options) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    const nlohmann::json entry = nlohmann::json::parse(in);
    if (jsonio::integral<int>(entry.at("version")) != kCacheVersion) return std::nullopt;
    if (entry.at("engine").get<std::string>() != options.engine) return std::nullopt;
    const std::string status = entry.at("status").get<std::string>();
    CacheEntry out;
    if (status == "time-limit") {
      if (entry.at("time_cap_seconds").get<double>() < options.time_cap_seconds) return std::nullopt;
      out.status = LabelStatus::kTimeLimit;
    } else if (status == "unsolvable") {
      out.status = LabelStatus::kUnsolvable;
    } else if (status == "labeled") {
      out.status = LabelStatus::kLabeled;
      out.important = entry.at("important").get<std::vector<std::string>>();
    } else {
      return std::nullopt;
    }
    return out;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

std::optional<TaskLabel> read_cache(const fs::path& path, const LiftedTask& task,
                                    const LabelOptions& options) {
  const std::optional<CacheEntry> entry = read_cache_entry(path, options);
  if (!entry) return std::nullopt;
  TaskLabel label;
  label.from_cache = true;
  label.status = entry->status;
  for (const std::string& name : entry->important) {
    const auto object = task.find_object(name);
    if (!object) return std::nullopt;  // the entry does not belong to this task
    label.important.push_back(*object);
  }
  std::sort(label.important.begin(), label.important.end());
  return label;
}

void write_cache(const fs::path& path, const std::string& problem_file, const LiftedTask& task,
                 const TaskLabel& label, const LabelOptions& options) {
  nlohmann::ordered_json entry;
  entry["version"] = kCacheVersion;
  entry["problem"] = fs::path(problem_file).filename().string();
  entry["engine"] = options.engine;
  entry["status"] = to_string(label.status);
  entry["time_cap_seconds"] = options.time_cap_seconds;
  std::vector<std::string> names;
  for (ObjectId o : label.important) names.push_back(task.object_names[o]);
  entry["important"] = names;
  // Write then rename, so a crash never leaves a half-written entry under the real name.
  const fs::path temporary = path.string() + ".tmp" +
                             std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()));
  {
    std::ofstream out(temporary);
    if (!out) return;  // the cache is an optimisation; failing to write it is not an error
    out << entry.dump(1) << "\n";
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) fs::remove(temporary, error);
}

}  // namespace

const char* to_string(LabelStatus status) {
  switch (status) {
    case LabelStatus::kLabeled:
      return "labeled";
    case LabelStatus::kTimeLimit:
      return "time-limit";
    case LabelStatus::kUnsolvable:
      return "unsolvable";
  }
  return "?";
}

TaskLabel label_task(const LiftedTask& task, const LabelOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const Deadline deadline = Deadline::in_seconds(options.time_cap_seconds);
  TaskLabel label;
  auto finish = [&](LabelStatus status) {
    label.status = status;
    label.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return label;
  };
  SearchOptions search;
  search.engine = options.engine;
  search.deadline = deadline;
  const SolveResult result = solve(task, search);
  label.ground_seconds = result.grounding.seconds;
  label.search_seconds = result.search.seconds;
  label.heuristic_seconds = result.search.heuristic_seconds;
  label.heuristic = result.search.heuristic;
  label.validate_seconds = result.validate_seconds;
  label.expansions = result.search.expansions;
  label.operators = result.grounding.operators;
  switch (result.status) {
    case SearchStatus::kSolved:
      break;
    case SearchStatus::kTimeLimit:
    case SearchStatus::kMemoryLimit:
    case SearchStatus::kNodeLimit:
      return finish(LabelStatus::kTimeLimit);
    case SearchStatus::kUnsolvable:
    case SearchStatus::kExhausted:
      return finish(LabelStatus::kUnsolvable);
  }
  // Labels from a plan the validator rejects would teach the network a wrong answer.
  if (!result.plan_on_full) {
    throw FlaxError(ExitCode::kInternal, task.problem_name + ": the labelling plan is invalid: " +
                                             result.invalid_reason);
  }
  std::vector<char> important(task.num_objects(), 0);
  for (const PlanStep& step : result.plan_on_full->steps) {
    for (ObjectId o : step.args) important.at(o) = 1;
  }
  for (ObjectId o : task.goal_objects()) important.at(o) = 1;
  for (ObjectId o = 0; o < task.num_objects(); ++o)
    if (important[o]) label.important.push_back(o);
  return finish(LabelStatus::kLabeled);
}

LabelSet label_problems(const std::string& domain_path, const std::vector<std::string>& problems,
                        const LabelOptions& options,
                        const std::function<void(const std::string&, const TaskLabel&)>& progress) {
  const std::string domain_text = read_file(domain_path);
  const auto domain = parse_domain(domain_text, domain_path);
  if (!options.cache_dir.empty()) {
    std::error_code error;
    fs::create_directories(options.cache_dir, error);
    if (error) {
      throw FlaxError(ExitCode::kBadInput,
                      options.cache_dir + ": cannot create the label cache directory: " +
                          error.message());
    }
  }

  struct Slot {
    std::optional<LiftedTask> task;
    TaskLabel label;
  };
  std::vector<Slot> slots(problems.size());
  // Parse first, on this thread: a bad file is reported before any search time is spent.
  std::vector<std::string> texts(problems.size());
  for (size_t i = 0; i < problems.size(); ++i) {
    texts[i] = read_file(problems[i]);
    slots[i].task = parse_problem(texts[i], problems[i], domain);
  }

  std::mutex progress_mutex;
  // Each task writes only its own slot, so the result does not depend on the thread schedule.
  base::parallel_for(problems.size(), options.threads, [&](size_t i) {
    const LiftedTask& task = *slots[i].task;
    std::optional<TaskLabel> label;
    fs::path cache_path;
    if (!options.cache_dir.empty()) {
      cache_path = fs::path(options.cache_dir) /
                   (cache_key(domain_text, texts[i], options.engine) + ".json");
      label = read_cache(cache_path, task, options);
    }
    if (!label) {
      label = label_task(task, options);
      if (!cache_path.empty()) write_cache(cache_path, problems[i], task, *label, options);
    }
    slots[i].label = *label;
    if (progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      progress(problems[i], *label);
    }
  });

  LabelSet set;
  for (size_t i = 0; i < problems.size(); ++i) {
    const TaskLabel& label = slots[i].label;
    if (label.from_cache) ++set.from_cache;
    if (label.status == LabelStatus::kTimeLimit) ++set.timed_out;
    if (label.status == LabelStatus::kUnsolvable) ++set.unsolvable;
    if (label.status != LabelStatus::kLabeled) continue;
    set.examples.push_back(LabeledTask{std::move(*slots[i].task), label.important});
    set.example_files.push_back(problems[i]);
  }
  return set;
}

std::optional<LabelStatus> cached_label_status(const std::string& domain_text,
                                               const std::string& problem_path,
                                               const LabelOptions& options) {
  if (options.cache_dir.empty()) return std::nullopt;
  const fs::path path = fs::path(options.cache_dir) /
                        (cache_key(domain_text, read_file(problem_path), options.engine) + ".json");
  const std::optional<CacheEntry> entry = read_cache_entry(path, options);
  if (!entry) return std::nullopt;
  return entry->status;
}

std::vector<std::string> problem_files(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const std::string& path : paths) {
    std::error_code error;
    if (fs::is_regular_file(path, error)) {
      files.push_back(path);
      continue;
    }
    if (!fs::is_directory(path, error))
      throw FlaxError(ExitCode::kBadInput, path + ": no such problem file or directory");
    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator(path)) {
      const std::string name = entry.path().filename().string();
      if (!entry.is_regular_file() || entry.path().extension() != ".pddl") continue;
      if (name.find("domain") != std::string::npos) continue;
      found.push_back(entry.path().string());
    }
    std::sort(found.begin(), found.end(),
              [](const std::string& a, const std::string& b) { return natural_less(a, b); });
    files.insert(files.end(), found.begin(), found.end());
  }
  return files;
}

}  // namespace flax::training
