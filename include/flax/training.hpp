// Training: what turns tasks into training material for the importance network and data sets
// for benchmarks. The room above the planner (methods) and the learner (learn): it plans with
// solve() (flax/solve.hpp) and writes MazeNamo files, so the planner library itself links neither
// MazeNamo nor cairo.
//
// Two parts, each with its contract below: the label generator behind `flax train`, and the
// MazeNamo data-set builder behind `flax mazenamo generate` / `flax mazenamo time`.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "flax/learn.hpp"
#include "flax/lifted_task.hpp"

namespace flax::training {

// ---------------------------------------------------------------------------------------------
// Labels.
//
// Training labels for the importance network: an object is important when it is an argument of
// some action of an optimal plan, or appears in the goal (PLOI's definition).
//
// Contract:
// - A task is labelled by grounding and searching it with `engine` (an optimal engine:
//   astar-auto by default, which picks astar-cegar-pdb's projection or LM-cut per task from
//   their initial values; the shipped models were labelled with astar-lmcut) under
//   `time_cap_seconds`; tasks that run out of time (or memory) are skipped and counted, as are
//   tasks proven unsolvable. The learn room never sees search: this module is the bridge.
// - With a cache directory, each result (including a time-out, with the cap it had) is stored as
//   <cache_dir>/<content hash>.json, the hash being over the domain text, the problem text and the
//   engine. A cached time-out is reused only for a cap no larger than the one it ran with. A
//   damaged cache file is ignored and recomputed, never trusted.
// - Labelling runs on `threads` worker threads; results are returned in input order, so the
//   output does not depend on scheduling.

struct LabelOptions {
  std::string engine = "astar-auto";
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
  // Where `seconds` went (all 0 from the cache): grounding, the search (of which inside the
  // heuristic), translating and validating the plan; and the search's expansions.
  double ground_seconds = 0.0;
  double search_seconds = 0.0;
  double heuristic_seconds = 0.0;
  double validate_seconds = 0.0;
  int64_t expansions = 0;
  int64_t operators = 0;
  std::string heuristic;  // the heuristic A* searched with (astar-auto's choice); "" from the cache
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

// The status of the usable cache entry for `problem_path` under options.cache_dir (a label, a
// proof of unsolvability, or a time-out whose cap was at least options.time_cap_seconds), or
// nullopt when label_problems would have to search it again. What a cluster collection checks
// before training (docs/cluster.md); reads the two files and the entry, parses no PDDL.
std::optional<LabelStatus> cached_label_status(const std::string& domain_text,
                                               const std::string& problem_path,
                                               const LabelOptions& options);

// The .pddl problem files of each directory (sorted by name, files whose name contains "domain"
// left out); a path that is a file is taken as is. A missing path: FlaxError(kBadInput).
std::vector<std::string> problem_files(const std::vector<std::string>& paths);

// ---------------------------------------------------------------------------------------------
// MazeNamo data sets.
//
// The MazeNamo dataset builder behind `flax mazenamo generate` (docs/mazenamo.md, "Data sets").
//
// Contract:
// - Maze i of a run is generate({size}, maze_seed(seed, i)): any maze can be regenerated alone.
// - With solving, each maze is grounded and searched (lama-first by default) under `cap_seconds`.
//   Unsolved, too-hard (cap reached), trivial (faster than `min_seconds`, or a plan shorter than
//   0.1 * n^2 steps) mazes are discarded; the rest are sorted into easy / medium / hard / expert by
//   solve time against `thresholds` and kept while their level's quota has room. A maze's verdict
//   is committed in index order, so the kept set depends only on the verdicts, not on which
//   worker finished first. Solve times are wall-clock, so verdicts near a threshold can differ
//   between machines and runs; everything else is deterministic.
// - Output: DIR/<level>/mazenamo_<i>.{pddl,map,plan} plus DIR/<level>/domain.pddl, and
//   DIR/manifest.tsv with one line per decided maze. A run that finds a manifest resumes: the
//   mazes it lists are not solved again and count toward the quotas. Without solving, the mazes
//   go to DIR/generated/ (no plan) and the manifest records them the same way.
// - Workers are threads (`jobs`); progress with an ETA goes to `progress` (stderr in the CLI).

inline constexpr std::array<const char*, 4> kLevelNames = {"easy", "medium", "hard", "expert"};

struct DatasetOptions {
  int size = 10;
  int64_t count = 100;        // mazes to try (indices 0 .. count-1)
  uint64_t seed = 0;
  std::string out_dir;
  bool solve = true;
  int jobs = 2;
  std::string engine = "lama-first";
  // Solve-time boundaries in seconds: easy < t0 <= medium < t1 <= hard < t2 <= expert <= cap.
  std::array<double, 3> thresholds = {0.0, 0.0, 0.0};  // {0,0,0}: default_thresholds(size)
  std::array<int64_t, 4> quota = {300, 200, 100, 100};  // per level; -1: unlimited
  double cap_seconds = 0;     // 0: default_cap(size)
  double min_seconds = -1;    // < 0: default_min_seconds(size)
  int64_t memory_limit_mb = 0;
  bool quiet = false;         // no progress lines
};

// Defaults per maze size (docs/mazenamo.md explains how they were chosen).
std::array<double, 3> default_thresholds(int size);
double default_cap(int size);
double default_min_seconds(int size);

struct DatasetSummary {
  int64_t decided = 0;                 // mazes with a verdict, including resumed ones
  int64_t resumed = 0;                 // verdicts read from an existing manifest
  std::array<int64_t, 4> kept = {0, 0, 0, 0};
  int64_t trivial = 0, unsolved = 0, too_hard = 0, over_quota = 0;
  bool quotas_filled = false;
};

// How the builder solves one task: ground + search under one deadline of `cap_seconds`, the
// plan checked by the validator. `flax mazenamo time` runs exactly this on given tasks, which is
// how the default thresholds were calibrated.
struct SolveRun {
  std::string status;          // "solved", "unsolved", "too-hard"
  double seconds = 0;          // grounding plus search, wall clock
  int64_t plan_length = -1;
  int64_t expansions = 0;
  std::string plan_text;       // IPC format when solved
};
SolveRun solve_for_dataset(const LiftedTask& task, const std::string& engine, double cap_seconds,
                           int64_t memory_limit_mb);

// Throws FlaxError(kUsage) for inconsistent options, FlaxError(kBadInput) for an unreadable or
// foreign manifest (another size or seed).
DatasetSummary build_dataset(const DatasetOptions& options, std::ostream* progress);

}  // namespace flax::training
