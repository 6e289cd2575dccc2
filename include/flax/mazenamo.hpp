// MazeNamo: maze navigation among movable obstacles, Flax's benchmark domain.
//
// Contract:
// - A Map is an n x n grid in row-major order: cell index = row * n + col, row 0 at the top.
//   It is a full state of the domain: terrain per cell, the robot's cell and heading, the goal
//   cell, and whether the robot holds a light box.
// - Text and JSON formats round-trip exactly (docs/mazenamo.md describes both). Bad input throws
//   ParseError "file:line:column: what was wrong, what was expected" (exit 33).
// - generate() depends only on its options and seed: our own RNG (xoshiro256** seeded by
//   SplitMix64) and integer-only sampling make the same seed give the same maze on every platform.
// - write_problem() produces the reference suites' encoding (../shared/reference/mazenamo): a
//   reference task read by map_from_task() and written again parses to an equal LiftedTask.
// - Rendering draws MiniGrid's colours; plan frames come from flax::simulate, so every frame shows
//   the boxes exactly where the validator's states put them.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flax/lifted_task.hpp"
#include "flax/plan.hpp"

namespace flax::mazenamo {

enum class Terrain : uint8_t {
  kFloor,
  kWall,          // an immovable obstacle (the border and inner walls)
  kHeavy,         // can be pushed, never lifted; a light box may be placed on it
  kLight,         // can be pushed, or picked up and placed
  kLightOnHeavy,  // a light box stacked on a heavy box: both stay put until the light one is lifted
};

// Clockwise order, so turning right is +1 mod 4.
enum class Heading : uint8_t { kUp, kRight, kDown, kLeft };

const char* to_string(Heading heading);  // "up", "right", "down", "left"

struct Map {
  int size = 0;                 // n: the grid is n x n
  std::vector<Terrain> cells;   // n * n, row-major
  int robot = 0;                // cell index; the robot stands on floor
  Heading heading = Heading::kUp;
  int goal = 0;                 // cell index the robot must reach
  bool holding_light = false;   // the robot carries a light box

  int index(int row, int col) const { return row * size + col; }
  int row(int cell) const { return cell / size; }
  int col(int cell) const { return cell % size; }
  Terrain at(int row, int col) const { return cells[index(row, col)]; }

  friend bool operator==(const Map&, const Map&) = default;
};

// Throws FlaxError(kBadInput) naming the first broken invariant (robot off the grid or not on
// floor, goal on a wall, wrong cell count, ...). Every reader calls it.
void check_map(const Map& map, const std::string& label);

// ---- Text and JSON -------------------------------------------------------------------------

std::string map_to_text(const Map& map);
Map parse_map_text(std::string_view text, const std::string& file);

std::string map_to_json(const Map& map);  // pretty-printed, ends with a newline
Map parse_map_json(std::string_view text, const std::string& file);

// Reads a map file: JSON when the first non-blank character is '{', text otherwise.
Map load_map(const std::string& path);

// ---- Random mazes --------------------------------------------------------------------------

// A small, fast, fully specified PRNG: xoshiro256** with a SplitMix64-expanded seed.
class Rng {
 public:
  explicit Rng(uint64_t seed);
  uint64_t next();
  // Uniform in [0, bound) by rejection of the biased tail; bound > 0.
  uint64_t below(uint64_t bound);

 private:
  uint64_t state_[4];
};

struct GeneratorOptions {
  int size = 10;
  // Probabilities of an interior cell, in parts per million; the rest is floor (the paper's
  // 20% / 10% / 15% / 55%).
  int wall_ppm = 200000;
  int heavy_ppm = 100000;
  int light_ppm = 150000;
};

// The paper's generator: border walls; each interior cell independently a wall, heavy box, light
// box or floor; the robot on a uniformly chosen floor cell with a uniform heading; the goal on a
// uniformly chosen other floor cell. A draw with fewer than two floor cells is redrawn from the
// same stream. Throws FlaxError(kUsage) for size < 3 or probabilities outside [0, 1].
Map generate(const GeneratorOptions& options, uint64_t seed);

// The seed of the index-th maze of a data set seeded with `seed` (SplitMix64 of both), so each
// maze can be regenerated alone.
uint64_t maze_seed(uint64_t dataset_seed, uint64_t index);

// ---- PDDL ------------------------------------------------------------------------------------

// The MazeNamo domain (identical to data/domains/mazenamo.pddl), built into the library.
const std::string& domain_pddl();

// The problem in the reference encoding. Object names: `r`; cells `p{k}`; the obstacle on cell k
// `o{k+1}`; a light box stacked on cell k's heavy box `o{n*n+k+1}`; a held box `o0`.
std::string write_problem(const Map& map, const std::string& problem_name = "mazenamo_problem");

// domain_pddl() parsed once (thread-safe).
std::shared_ptr<const Domain> builtin_domain();

// write_problem(map) parsed against `domain` (the built-in one when null).
LiftedTask task_from_map(const Map& map, std::shared_ptr<const Domain> domain = nullptr,
                         const std::string& problem_name = "mazenamo_problem");

// A task from a file that holds either a PDDL problem (first token '(') or a map (text or
// JSON). A problem is parsed against `domain_path`, or the built-in domain when it is empty.
LiftedTask load_task_or_map(const std::string& path, const std::string& domain_path = "");

// The map of a MazeNamo task's initial state. Throws FlaxError(kBadInput) when the task is not a
// MazeNamo grid task (cells not named p0 .. p{n*n-1}, adjacency facts not those of the grid,
// inconsistent occupancy, goal not a single `rAt`).
Map map_from_task(const LiftedTask& task);

// A sound proof that a maze cannot be solved, or nothing: box reachability, a monotone
// over-approximation of the reachable states that, unlike the delete relaxation of the PDDL
// task, keeps a box's position and the emptiness of its cell together. Sets that only grow: the
// cells the robot can stand on, the cells that can be empty, per box the cells it can stand on
// (on the ground), and the light boxes that can be held; rules for a move, a push, a pick-up (from
// the ground or from a heavy box) and a placement (docs/mazenamo.md, "Proving a maze unsolvable").
// Every reachable state has its robot on a robot cell, so a goal cell outside them proves the
// maze unsolvable: the reason names the goal cell and how many cells the robot can reach.
// A worklist over the robot cells; at most 30 ms at 50x50 (16 ms on average), 4 ms at 30x30.
std::optional<std::string> box_reachability_proof(const Map& map);
// A second sound proof, for mazes where heavy boxes wall the robot or the goal in: keep only the
// heavy boxes that border the goal's side of the maze (the cells reachable from the goal without
// crossing a wall or a heavy box), or else those that border the robot's side, take every other
// box away (a relaxation: every plan of the maze is a plan of the smaller one, a push of a box
// taken away becoming a move), and search the smaller maze's states (robot cell and kept boxes'
// cells) breadth-first to exhaustion. Nothing when the sides meet, when more than
// `max_boxes` boxes border a side, when the search passes `max_states`, or when the robot
// reaches the goal there. Milliseconds on 30x30 and 50x50 mazes (docs/mazenamo.md).
struct GateProofLimits {
  int max_boxes = 16;
  size_t max_states = 50000;
};
std::optional<std::string> gate_box_proof(const Map& map, const GateProofLimits& limits = {});
// The same for a task, when it is a MazeNamo grid task (its domain is named mazenamo and
// map_from_task() reads it): box reachability, then the gate boxes; nothing otherwise, so any
// front end may call it on any task.
std::optional<std::string> unsolvable_proof(const LiftedTask& task);

// Reads any state of a MazeNamo task (e.g. from flax::simulate) as a map. Precomputes the
// task's cell and obstacle tables once, so a plan's states convert fast.
class StateReader {
 public:
  explicit StateReader(const LiftedTask& task);
  Map read(const std::vector<GroundAtom>& state) const;

 private:
  const LiftedTask* task_;
  int size_ = 0;
  int goal_ = 0;
  std::vector<int> cell_of_object_;       // -1: not a cell
  std::vector<Terrain> kind_of_object_;   // kWall / kHeavy / kLight for obstacles
  std::vector<bool> is_obstacle_;
  PredicateId o_at_ = -1, r_at_ = -1, upon_ = -1, holding_ = -1;
  PredicateId dir_up_ = -1, dir_down_ = -1, dir_left_ = -1, dir_right_ = -1;
};

// One map per state the plan visits (initial state first). Throws FlaxError(kInvalidPlan) naming
// the step when a step is inapplicable, so a frame never shows an impossible state.
std::vector<Map> plan_states(const LiftedTask& task, const Plan& plan);

// ---- Rendering -------------------------------------------------------------------------------

// Where an object stands in a method's object set, for pictures like the paper's importance-set
// figure: kept by step 1 (goal or GNN score), added from the rough plan, added by a
// complementary rule, or pruned.
enum class ObjectSet : uint8_t { kPruned, kKept, kRoughPlan, kRule };

// One object drawn with its set: a cell (its floor), or an obstacle standing on `cell` (the
// light box on a heavy one when `stacked`). Objects without a mark are drawn plainly.
struct ObjectMark {
  enum Kind : uint8_t { kCell, kObstacle, kStacked };
  int cell = 0;
  Kind kind = kCell;
  ObjectSet set = ObjectSet::kPruned;
};

// What a plan did, for pictures: where the robot and every movable box stood in each state the
// plan visits (states[0] the initial one), by object.
struct PlanTrace {
  struct Box {
    std::string name;             // the task's object
    bool light = false;           // light (can be lifted) or heavy
    std::vector<int> cells;       // per state; -1 while the robot holds it
    std::vector<bool> stacked;    // per state: a light box on a heavy one
    // Whether it ever left its first cell (held counts as having left).
    bool moved() const;
  };
  std::vector<int> robot;         // the robot's cell per state
  std::vector<Box> boxes;         // every heavy and light box, in object order
};

// The trace of a valid plan; FlaxError(kInvalidPlan) as plan_states() for an inapplicable step.
PlanTrace trace_plan(const LiftedTask& task, const Plan& plan);

// One attempt of a method's run (a step of `flax plan --stats-json`), for the player's overlay.
struct OverlayStep {
  std::string label;                                        // "step 2: ploi, 17 objects, ..."
  std::vector<std::pair<std::string, ObjectSet>> objects;   // kept objects; the rest are pruned
};

struct RenderOptions {
  int cell_pixels = 32;
  // With marks: pruned cells and boxes are washed out, the others framed in their set's colour
  // (colors::kSetKept, kSetRoughPlan, kSetRule), and a legend is drawn under the maze.
  std::vector<ObjectMark> marks;
  // With a trace (images of a plan's final state): the robot's path from its start, every box
  // that moved drawn where it started (dashed) with an arrow along its way to where it ended,
  // and a legend of these under the maze.
  const PlanTrace* trace = nullptr;
  // Drawn above the maze when not empty (images only; the player uses it as its heading).
  std::string title{};
  // The player only: an object-set overlay per attempt, chosen with a selector; needs `trace`
  // to follow the boxes as they move. `overlay_step` is the one shown first (0-based).
  std::vector<OverlayStep> overlay{};
  int overlay_step = 0;
};

// Where the parts of an image lie, in pixels: the title band, the maze, the legends.
struct PictureLayout {
  int width = 0, height = 0;
  int maze_top = 0;     // the maze's top row; cell (r, c) starts at (c * px, maze_top + r * px)
  int legend_top = 0;   // below the maze
};
PictureLayout picture_layout(const Map& map, const RenderOptions& options);

// Marks for every cell and obstacle of a MazeNamo task, from object names and their sets; an
// object `sets` does not name is pruned. Throws FlaxError(kBadInput) for a name the task lacks.
std::vector<ObjectMark> object_marks(const LiftedTask& task,
                                     const std::vector<std::pair<std::string, ObjectSet>>& sets);

// PNG (a .png path) or SVG (a .svg path) of one map, drawn with cairo. Throws FlaxError(kUsage)
// for another extension and FlaxError(kBadInput) when the file cannot be written.
void render_image(const Map& map, const std::string& path, const RenderOptions& options = {});

// The same picture as PNG bytes in memory.
std::string render_png(const Map& map, const RenderOptions& options = {});

// One image per state: DIR/frame_0000.png (or .svg per `extension`), ...; returns the paths.
std::vector<std::string> render_frames(const std::vector<Map>& states, const std::string& dir,
                                       const std::string& extension = "png",
                                       const RenderOptions& options = {});

// A self-contained HTML page that plays a plan: the states as embedded JSON drawn by a small
// canvas renderer with the same colours; play, pause, step back/forward, a slider and the current
// action written out. `#step=N` in the URL opens step N. actions[i] leads from states[i] to
// states[i+1]; an empty `actions` shows a single map.
std::string render_html(const std::vector<Map>& states, const std::vector<std::string>& actions,
                        const std::string& title, const RenderOptions& options = {});

// MiniGrid's colours as 0xRRGGBB, exposed so that tests can check rendered pixels.
namespace colors {
inline constexpr uint32_t kFloor = 0x000000;
inline constexpr uint32_t kGridLine = 0x646464;
inline constexpr uint32_t kWall = 0x646464;
inline constexpr uint32_t kHeavy = 0x0000ff;
inline constexpr uint32_t kLight = 0xffff00;
inline constexpr uint32_t kGoal = 0x00ff00;
inline constexpr uint32_t kRobot = 0xff0000;
inline constexpr uint32_t kSetKept = 0x00e5ff;       // cyan: goal or GNN score
inline constexpr uint32_t kSetRoughPlan = 0xff40ff;  // magenta: the rough plan
inline constexpr uint32_t kSetRule = 0xff9100;       // orange: a complementary rule
inline constexpr uint32_t kPath = 0xff6060;          // the robot's path
inline constexpr uint32_t kHeavyMove = 0x4d94ff;     // a heavy box's way (blue lifted off black)
}  // namespace colors

}  // namespace flax::mazenamo
