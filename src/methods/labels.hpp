// Training labels for the importance network: an object is important when it is an argument of
// some action of an optimal plan, or appears in the goal (PLOI's definition).
//
// Contract:
// - A task is labelled by grounding and searching it with `engine` (astar-lmcut: optimal) under
//   `time_cap_seconds`; tasks that run out of time (or memory) are skipped and counted, as are
//   tasks proven unsolvable. The learn room never sees search: this file is the bridge.
// - With a cache directory, each result (including a time-out, with the cap it had) is stored as
//   <cache_dir>/<content hash>.json, the hash being over the domain text, the problem text and the
//   engine. A cached time-out is reused only for a cap no larger than the one it ran with. A
//   damaged cache file is ignored and recomputed, never trusted.
// - Labelling runs on `threads` worker threads; results are returned in input order, so the
//   output does not depend on scheduling.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "flax/learn.hpp"
#include "flax/lifted_task.hpp"

namespace flax {

struct LabelOptions {
  std::string engine = "astar-lmcut";
  double time_cap_seconds = 120.0;
  int threads = 2;
  std::string cache_dir;  // empty: no cache
};

enum class LabelStatus { kLabeled, kTimeLimit, kUnsolvable };
const char* to_string(LabelStatus status);

struct TaskLabel {
  LabelStatus status = LabelStatus::kTimeLimit;
  std::vector<ObjectId> important;  // sorted, unique; empty unless kLabeled
  double seconds = 0.0;             // time spent now (0 when taken from the cache)
  bool from_cache = false;
};

// Labels one task (no cache).
TaskLabel label_task(const LiftedTask& task, const LabelOptions& options);

struct LabelSet {
  std::vector<LabeledTask> examples;       // the labelled tasks, in input order
  std::vector<std::string> example_files;  // their problem files
  int timed_out = 0;
  int unsolvable = 0;
  int from_cache = 0;
};

// Loads `domain_path` once and labels every problem file (cache as in LabelOptions).
// `progress`, when set, is called once per file (from one thread at a time, in completion order).
LabelSet label_problems(const std::string& domain_path, const std::vector<std::string>& problems,
                        const LabelOptions& options,
                        const std::function<void(const std::string& file, const TaskLabel&)>&
                            progress = nullptr);

// The .pddl problem files of each directory (sorted by name, files whose name contains "domain"
// left out); a path that is a file is taken as is. A missing path: FlaxError(kBadInput).
std::vector<std::string> problem_files(const std::vector<std::string>& paths);

}  // namespace flax
