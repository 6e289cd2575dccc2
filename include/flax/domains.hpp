// Task generators and pictures for the reference domains beyond MazeNamo: SokomindPlus and
// DifficultLogistics (docs/domains.md).
//
// Contract:
// - generate_*(options, seed) is a pure function of its arguments: the same options and seed
//   give the same task text, byte for byte, on every machine. Task i of a suite uses
//   task_seed(suite seed, i), so any task can be regenerated alone.
// - The text is in the reference layout (the files of ../shared/reference/DOMAIN/train): the
//   same object names, predicates and goal form, so the reference domain files, rule files and
//   shipped models apply unchanged.
// - Generated tasks are not guaranteed solvable; build_suite() solves each one and keeps only
//   the solved ones, sorted into difficulty levels by planner time (as MazeNamo's builder does).
// - Bad options throw FlaxError(kUsage) naming the option and the accepted range.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "flax/lifted_task.hpp"
#include "flax/plan.hpp"

namespace flax::domains {

// The domains with a generator, by their PDDL names.
const std::vector<std::string>& generated_domains();  // sokomindplus, difficultlogistics

// SplitMix64 of (suite seed, index): the seed of task `index` of a suite.
uint64_t task_seed(uint64_t suite_seed, uint64_t index);

// ---- SokomindPlus --------------------------------------------------------------------------

// A square grid, cells numbered row-major from the top left (p<row * size + col>), no border
// walls (the grid's edge bounds it), as in the reference tasks.
struct SokoGrid {
  int size = 0;
  std::vector<bool> wall;  // size * size
  int robot = 0;
  std::vector<int> boxes;      // the cell of box b<i>
  std::vector<int> goal_cell;  // per box: its goal cell, -1 for a clutter box
};

// How a generator lays out a task. kClassic: the sixth session's generators, unchanged (a seed
// gives the same task as then). kReference: calibrated to the statistics of the reference
// training sets (docs/domains.md, "Profiles"): SokomindPlus goal boxes as far from their goals
// as there (about size/2 on average) with clutter free to stand in their way; DifficultLogistics
// stacks of at most two, a key package in every city, goal packages mostly buried, goals never
// in a locked hub.
enum class Profile { kClassic, kReference };

struct SokoOptions {
  int size = 10;
  double wall_fraction = 0.2;  // of the cells
  double box_fraction = 0.12;  // clutter and goal boxes together, of the cells
  int goal_boxes_min = 1, goal_boxes_max = 2;
  Profile profile = Profile::kClassic;
};

// Walls and clutter at random; each goal box is placed on its goal cell and pulled away from it
// (reverse pushes) so that it is at least pushable back; the robot ends where the last pull left
// it. The rest (clutter in the way, the robot's reach) is left to the planner. kClassic: a random
// walk of size/2 to size pulls whose cells are kept free of walls and clutter. kReference: pulls
// that each take the box one cell further from its goal (Manhattan distance), up to a distance
// drawn from 1..size; only walls avoid its path, so clutter may block it, as in the reference.
SokoGrid generate_sokomindplus(const SokoOptions& options, uint64_t seed);
std::string sokomindplus_problem_text(const SokoGrid& grid,
                                      const std::string& name = "sokomindplus_problem");
// The grid of a SokomindPlus task (reference layout: square grid of p<i> cells, walls are the
// cells neither empty nor under a box). Throws FlaxError(kBadInput) for a task that is not one.
SokoGrid sokomindplus_grid(const LiftedTask& task);
// The grid after each step of a plan (states[0] is the initial grid); throws FlaxError(kBadInput)
// for a plan that is not valid on the task.
std::vector<SokoGrid> sokomindplus_states(const LiftedTask& task, const Plan& plan);

// A sound proof that a SokomindPlus grid has no plan, or nullopt where none is found (the task
// may still be unsolvable). Two facts, each a relaxation of the task: (1) frozen boxes: the
// greatest set of boxes each of which has a wall or a box of the set beside it on both axes (one
// horizontal and one vertical neighbour) can never move, since the first of them to move would
// need both cells of an axis free; they are walls for good. (2) One goal box alone: removing a
// box from a task only frees cells (its pushes become steps), so a goal box that cannot reach its
// goal cell with only the robot, the walls and the frozen boxes (an exhaustive search of box cell
// and robot cell) cannot reach it in the task. The reason names the box and the cells.
std::optional<std::string> sokomindplus_dead_end(const SokoGrid& grid);

// Pictures: the grid as SVG (walls dark, goal cells ringed in the colour of their box, goal
// boxes coloured, clutter boxes grey, the robot a disc) and an HTML player that steps through a
// plan (the frames are inline SVG; the page needs nothing else).
std::string render_sokomindplus_svg(const SokoGrid& grid, int cell_pixels = 32);
std::string render_sokomindplus_html(const std::vector<SokoGrid>& states,
                                     const std::vector<std::string>& actions,
                                     const std::string& title);

// ---- DifficultLogistics --------------------------------------------------------------------

struct LogisticsOptions {
  int cities = 2;
  int locations_min = 3, locations_max = 5;  // per city, one of them its airport
  int packages_min = 2, packages_max = 6;    // per city, in stacks
  int goals_min = 1, goals_max = 2;
  double locked_probability = 0.5;  // per city: one locked hub opened by a key
  Profile profile = Profile::kClassic;
};

// kReference (as the reference training tasks): stacks of at most two packages, one key package
// in every city (locked hub or not), goal packages drawn first from those with a package on top,
// a goal in another city one time in three, never in a locked hub.

std::string generate_difficultlogistics(const LogisticsOptions& options, uint64_t seed,
                                        const std::string& name = "difficultlogistics_problem");

// ---- Suites --------------------------------------------------------------------------------

inline constexpr std::array<const char*, 4> kSuiteLevels = {"easy", "medium", "hard", "expert"};

struct SuiteOptions {
  std::string domain;  // sokomindplus or difficultlogistics
  SokoOptions soko;
  LogisticsOptions logistics;
  int64_t count = 100;  // tasks to try (indices 0 .. count-1)
  uint64_t seed = 0;
  std::string out_dir;
  std::string engine = "lama-first";
  // Solve-time boundaries in seconds: easy < t0 <= medium < t1 <= hard < t2 <= expert <= cap.
  std::array<double, 3> thresholds = {0.5, 2.0, 10.0};
  std::array<int64_t, 4> quota = {-1, -1, -1, -1};  // per level; -1: unlimited
  double cap_seconds = 60;
  bool solve = true;  // false: every task goes to DIR/generated, unsolved
  // true: tasks that reach the cap go to DIR/too-hard (their solvability unknown; unsolvable
  // ones, proved so, are still dropped) instead of being dropped.
  bool keep_too_hard = false;
  bool quiet = false;
};

struct SuiteSummary {
  int64_t tried = 0;
  std::array<int64_t, 4> kept = {0, 0, 0, 0};
  int64_t unsolved = 0, too_hard = 0, over_quota = 0, generated = 0;
};

// Writes DIR/<level>/DOMAIN_problem_<i>.pddl (and .plan, the planner's plan; DIR/too-hard/ with
// keep_too_hard, without a plan), DIR/domain.pddl
// and DIR/<level>/domain.pddl (each level is a `flax bench` suite), and DIR/manifest.tsv
// (index, seed, verdict, seconds, plan length, one line per task). Solve
// times are wall clock, so a task near a threshold may change level between machines; the tasks
// themselves do not.
SuiteSummary build_suite(const SuiteOptions& options, std::ostream* progress);

}  // namespace flax::domains
