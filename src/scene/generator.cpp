// Warehouse-like scenes for benchmarks: border walls, rows of racks separated by aisles and cut
// by cross-aisles, light and heavy boxes (some light ones on heavy ones) standing in the aisles,
// the robot and the goal on free floor. All choices are integer draws from our own PRNG, so a
// seed gives the same scene everywhere.
#include <algorithm>
#include <cmath>
#include <string>

#include "flax/mazenamo.hpp"
#include "flax/scene.hpp"

namespace flax::scene {

Scene generate_scene(const SceneGeneratorOptions& options, uint64_t seed) {
  const int n = options.size;
  if (n < 10 || n > 30) {
    throw FlaxError(ExitCode::kUsage,
                    "scene size " + std::to_string(n) + " is outside 10 .. 30 units");
  }
  if (!(options.unit > 0)) throw FlaxError(ExitCode::kUsage, "the unit must be positive");
  mazenamo::Rng rng(seed);
  const double u = options.unit;
  Scene scene;
  scene.name =
      "warehouse_" + std::to_string(n) + "x" + std::to_string(n) + "_" + std::to_string(seed);
  scene.unit = u;
  scene.bounds_min = {0, 0};
  scene.bounds_max = {n * u, n * u};
  auto wall = [&](const std::string& id, double x0, double y0, double x1, double y1,
                  FixedKind kind) {
    FixedObstacle f;
    f.id = id;
    f.kind = kind;
    f.rect.center = {(x0 + x1) / 2 * u, (y0 + y1) / 2 * u};
    f.rect.size = {(x1 - x0) * u, (y1 - y0) * u};
    scene.fixed.push_back(f);
  };
  wall("wall_south", 0, 0, n, 1, FixedKind::kWall);
  wall("wall_north", 0, n - 1, n, n, FixedKind::kWall);
  wall("wall_west", 0, 1, 1, n - 1, FixedKind::kWall);
  wall("wall_east", n - 1, 1, n, n - 1, FixedKind::kWall);

  // occupied[y][x] for the unit cells of the interior.
  std::vector<std::vector<char>> used(n, std::vector<char>(n, 0));
  for (int i = 0; i < n; ++i) used[0][i] = used[n - 1][i] = used[i][0] = used[i][n - 1] = 1;
  int racks = 0;
  int y = 1;
  while (true) {
    y += 1 + static_cast<int>(rng.below(2));  // an aisle of 1 or 2 units
    if (y + 2 > n - 1) break;                 // a rack row needs an aisle after it
    int x = 1 + 1 + static_cast<int>(rng.below(2));
    while (true) {
      const int length = 2 + static_cast<int>(rng.below(4));  // 2 .. 5 units
      const int end = std::min(x + length, n - 2);
      if (end - x < 2) break;
      wall("rack_" + std::to_string(++racks), x, y, end, y + 1, FixedKind::kRack);
      for (int k = x; k < end; ++k) used[y][k] = 1;
      x = end + 1 + static_cast<int>(rng.below(2));  // a cross-aisle of 1 or 2 units
      if (x >= n - 3) break;
    }
    y += 1;
  }

  std::vector<std::pair<int, int>> free_cells;
  for (int cy = 1; cy < n - 1; ++cy) {
    for (int cx = 1; cx < n - 1; ++cx) {
      if (!used[cy][cx]) free_cells.push_back({cx, cy});
    }
  }
  auto draw_cell = [&]() {
    size_t k = rng.below(free_cells.size());
    auto cell = free_cells[k];
    free_cells[k] = free_cells.back();
    free_cells.pop_back();
    return cell;
  };
  // The robot and the goal first, so no box lands on them; the goal far enough to need a route.
  auto robot_cell = draw_cell();
  std::pair<int, int> goal_cell = free_cells.front();
  for (int tries = 0; tries < 64; ++tries) {
    goal_cell = free_cells[rng.below(free_cells.size())];
    if (std::abs(goal_cell.first - robot_cell.first) +
            std::abs(goal_cell.second - robot_cell.second) >=
        n / 2) {
      break;
    }
  }
  free_cells.erase(std::find(free_cells.begin(), free_cells.end(), goal_cell));
  scene.robot.position = {(robot_cell.first + 0.5) * u, (robot_cell.second + 0.5) * u};
  scene.robot.yaw = static_cast<double>(rng.below(4)) * M_PI / 2;
  scene.robot.footprint = {0.7 * u, 0.5 * u};
  scene.goal.point = {(goal_cell.first + 0.5) * u, (goal_cell.second + 0.5) * u};

  int boxes = options.boxes >= 0 ? options.boxes : static_cast<int>(free_cells.size() / 8);
  boxes = std::min<int>(boxes, static_cast<int>(free_cells.size()));
  std::vector<size_t> heavy_free;  // heavy boxes with nothing on them
  int light = 0, heavy = 0;
  for (int b = 0; b < boxes; ++b) {
    MovableObstacle m;
    const bool stack = !heavy_free.empty() && rng.below(100) < 15;
    if (stack) {
      size_t k = rng.below(heavy_free.size());
      const MovableObstacle& base = scene.movable[heavy_free[k]];
      m.on = base.id;
      m.rect.center = base.rect.center;
      heavy_free.erase(heavy_free.begin() + static_cast<std::ptrdiff_t>(k));
      m.box_class = BoxClass::kLight;
    } else {
      auto cell = draw_cell();
      m.box_class = rng.below(100) < 35 ? BoxClass::kHeavy : BoxClass::kLight;
      // A little play within the cell, as boxes never stand exactly on a grid.
      const double jx = (static_cast<double>(rng.below(11)) - 5) * 0.01;
      const double jy = (static_cast<double>(rng.below(11)) - 5) * 0.01;
      m.rect.center = {(cell.first + 0.5 + jx) * u, (cell.second + 0.5 + jy) * u};
    }
    const double side = m.box_class == BoxClass::kHeavy ? 0.8 : 0.6;
    m.rect.size = {side * u, side * u};
    m.id = m.box_class == BoxClass::kHeavy ? "heavy_" + std::to_string(++heavy)
                                           : "light_" + std::to_string(++light);
    if (m.box_class == BoxClass::kHeavy) heavy_free.push_back(scene.movable.size());
    scene.movable.push_back(std::move(m));
  }
  return scene;
}

}  // namespace flax::scene
