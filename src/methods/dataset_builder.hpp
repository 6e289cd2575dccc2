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
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "flax/lifted_task.hpp"

namespace flax::methods {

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

}  // namespace flax::methods
