// Scene -> positions, stepping stones, directional adjacency, and the MazeNamo problem.
//
// The stepping stones are a seeded, saturating front packing (a relative of Bridson's Poisson-disk
// sampling): every circle is active until retired, and the oldest active circle tries, in order,
// the snug points tangent to it and to a circle near it (the near circles in seeded random order),
// the points 2r from it and r from a straight side (of the workspace or of an obstacle), and
// kRandomTries random points on the ring at 2r around it; the first that overlaps nothing becomes
// a stone (so every stone touches the circle it grew from), and a circle none of whose candidates
// fits retires. The obstacles' positions come first, so in a floor plan of walls and racks the
// front starts from them and fills the aisles in step with them; snug points first make touching
// pairs many, so the adjacency graph is connected wherever the free space is. The reference's
// unseeded random ring sampling leaves trees grown from different circles that rarely come within
// reach of each other. (On 30 generated 12x12 warehouses, pure, 5 s, one packing each: with stones
// kept 2r from boxes' positions 23 were solved and 6 abstractions proven unsolvable; with
// kObstacleGap, 30 solved.)
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unordered_map>

#include "flax/mazenamo.hpp"
#include "flax/pddl.hpp"
#include "flax/scene.hpp"
#include "scene/internal.hpp"

namespace flax::scene {

namespace {

constexpr int kRandomTries = 12;
// How close a stone may come to an obstacle's position, in radii. Stones keep 2r from each other
// (two robots' circles), but an obstacle is kept clear by its own rectangle (r from it, checked
// separately); demanding 2r from its centre too would leave a hole beside every box that stands a
// few centimetres off the unit lattice, as real boxes do.
constexpr double kObstacleGap = 1.8;

// Uniform buckets of side `cell` over the workspace; each holds indices.
class Grid {
 public:
  Grid(Vec2 lo, Vec2 hi, double cell) : lo_(lo), cell_(cell) {
    nx_ = std::max(1, static_cast<int>(std::ceil((hi.x - lo.x) / cell)) + 1);
    ny_ = std::max(1, static_cast<int>(std::ceil((hi.y - lo.y) / cell)) + 1);
    buckets_.resize(static_cast<size_t>(nx_) * ny_);
  }
  // Clamped as doubles first: a far-away query must not overflow the cast.
  int cx(double x) const {
    return static_cast<int>(std::clamp((x - lo_.x) / cell_, 0.0, nx_ - 1.0));
  }
  int cy(double y) const {
    return static_cast<int>(std::clamp((y - lo_.y) / cell_, 0.0, ny_ - 1.0));
  }
  void add(Vec2 p, int id) { buckets_[cy(p.y) * nx_ + cx(p.x)].push_back(id); }
  void add_box(Vec2 lo, Vec2 hi, int id) {
    for (int y = cy(lo.y); y <= cy(hi.y); ++y) {
      for (int x = cx(lo.x); x <= cx(hi.x); ++x) buckets_[y * nx_ + x].push_back(id);
    }
  }
  // Calls f(id) for every id in the buckets meeting the box [lo, hi] (ids may repeat for boxes).
  template <typename F>
  void visit(Vec2 lo, Vec2 hi, F&& f) const {
    for (int y = cy(lo.y); y <= cy(hi.y); ++y) {
      for (int x = cx(lo.x); x <= cx(hi.x); ++x) {
        for (int id : buckets_[y * nx_ + x]) f(id);
      }
    }
  }

 private:
  Vec2 lo_;
  double cell_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> buckets_;
};

// "p12": appended rather than concatenated (g++ 12's -Wrestrict misfires on "p" + string).
std::string numbered(char prefix, size_t n) {
  std::string out(1, prefix);
  out.append(std::to_string(n));
  return out;
}

double dist(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

const char* direction_predicate(Direction d) {
  switch (d) {
    case Direction::kUp:
      return "upTo";
    case Direction::kRight:
      return "rightTo";
    case Direction::kDown:
      return "downTo";
    case Direction::kLeft:
      return "leftTo";
  }
  return "upTo";
}

const char* heading_predicate(Direction d) {
  switch (d) {
    case Direction::kUp:
      return "dirIsUp";
    case Direction::kRight:
      return "dirIsRight";
    case Direction::kDown:
      return "dirIsDown";
    case Direction::kLeft:
      return "dirIsLeft";
  }
  return "dirIsUp";
}

std::string sanitize(const std::string& name) {
  std::string out;
  for (char c : name) {
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
  }
  if (out.empty() || !std::isalpha(static_cast<unsigned char>(out[0]))) out = "s" + out;
  return out;
}

}  // namespace

Abstraction abstract_scene(const Scene& scene, uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  Abstraction a;
  a.seed = seed;
  const double r = scene.unit / 2;
  a.radius = r;
  const double eps = 1e-6 * r;

  // Obstacle positions: one per unit along a fixed obstacle's longer side, one per box.
  std::map<std::string, int> fixed_index, movable_index;
  for (size_t i = 0; i < scene.fixed.size(); ++i)
    fixed_index[scene.fixed[i].id] = static_cast<int>(i);
  for (size_t i = 0; i < scene.movable.size(); ++i) {
    movable_index[scene.movable[i].id] = static_cast<int>(i);
  }
  std::vector<std::vector<int>> fixed_positions(scene.fixed.size());
  std::vector<std::vector<int>> fixed_symbols(scene.fixed.size());
  auto add_position = [&](Vec2 at, PositionKind kind, const std::string& obstacle) {
    Position p;
    p.name = numbered('p', a.positions.size());
    p.at = at;
    p.kind = kind;
    p.obstacle = obstacle;
    a.positions.push_back(std::move(p));
    return static_cast<int>(a.positions.size()) - 1;
  };
  for (size_t i = 0; i < scene.fixed.size(); ++i) {
    const FixedObstacle& f = scene.fixed[i];
    const bool along_x = f.rect.size.x >= f.rect.size.y;
    const double length = along_x ? f.rect.size.x : f.rect.size.y;
    const int parts = std::max(1, static_cast<int>(std::lround(length / scene.unit)));
    const double step = length / parts;
    const double c = std::cos(f.rect.yaw), s = std::sin(f.rect.yaw);
    const Vec2 axis = along_x ? Vec2{c, s} : Vec2{-s, c};
    Vec2 center = f.rect.center;
    if (parts == 1) {
      Vec2 lo = f.rect.aabb_min(), hi = f.rect.aabb_max();
      center = {(lo.x + hi.x) / 2, (lo.y + hi.y) / 2};
    }
    for (int k = 0; k < parts; ++k) {
      const double t = (k - (parts - 1) / 2.0) * step;
      int pos = add_position({center.x + t * axis.x, center.y + t * axis.y},
                             PositionKind::kObstacle, f.id);
      fixed_positions[i].push_back(pos);
      ObstacleSymbol sym;
      sym.name = numbered('o', a.obstacles.size() + 1);
      sym.scene_id = f.id;
      sym.movable = false;
      sym.position = pos;
      sym.part = k;
      sym.parts = parts;
      fixed_symbols[i].push_back(static_cast<int>(a.obstacles.size()));
      a.obstacles.push_back(std::move(sym));
    }
  }
  std::vector<int> movable_symbol(scene.movable.size(), -1);
  // Bases first, so a stacked box finds its base's position and symbol.
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t i = 0; i < scene.movable.size(); ++i) {
      const MovableObstacle& m = scene.movable[i];
      if ((pass == 0) != m.on.empty()) continue;
      ObstacleSymbol sym;
      sym.scene_id = m.id;
      sym.movable = true;
      sym.box_class = m.box_class;
      if (m.on.empty()) {
        Vec2 lo = m.rect.aabb_min(), hi = m.rect.aabb_max();
        sym.position =
            add_position({(lo.x + hi.x) / 2, (lo.y + hi.y) / 2}, PositionKind::kObstacle, m.id);
      } else if (auto it = movable_index.find(m.on); it != movable_index.end()) {
        const ObstacleSymbol& base = a.obstacles[movable_symbol[it->second]];
        sym.position = base.position;
        sym.on = base.name;
      } else {
        // On a fixed obstacle: the part of it nearest the box.
        int f = fixed_index.at(m.on);
        int best = fixed_symbols[f][0];
        for (int s : fixed_symbols[f]) {
          if (dist(a.positions[a.obstacles[s].position].at, m.rect.center) <
              dist(a.positions[a.obstacles[best].position].at, m.rect.center)) {
            best = s;
          }
        }
        sym.position = a.obstacles[best].position;
        sym.on = a.obstacles[best].name;
      }
      sym.name = numbered('o', a.obstacles.size() + 1);
      movable_symbol[i] = static_cast<int>(a.obstacles.size());
      a.obstacles.push_back(std::move(sym));
    }
  }

  // The robot and the goal.
  a.robot_position = add_position(scene.robot.position, PositionKind::kRobot, "");
  a.heading = static_cast<int>(yaw_direction(scene.robot.yaw));
  const Goal& goal = scene.goal;
  std::optional<int> goal_position;
  Vec2 goal_at = goal.point;
  if (goal.is_region) {
    // The lattice point of the region nearest its centre where a robot's circle clears every
    // fixed obstacle (else one merely outside them).
    const Vec2 c{(goal.region_min.x + goal.region_max.x) / 2,
                 (goal.region_min.y + goal.region_max.y) / 2};
    const double step = std::max({scene.unit / 8, (goal.region_max.x - goal.region_min.x) / 256,
                                  (goal.region_max.y - goal.region_min.y) / 256});
    std::vector<Vec2> lattice;
    const int nx = static_cast<int>((goal.region_max.x - goal.region_min.x) / (2 * step));
    const int ny = static_cast<int>((goal.region_max.y - goal.region_min.y) / (2 * step));
    for (int y = -ny; y <= ny; ++y) {
      for (int x = -nx; x <= nx; ++x) lattice.push_back({c.x + x * step, c.y + y * step});
    }
    std::stable_sort(lattice.begin(), lattice.end(),
                     [&](Vec2 p, Vec2 q) { return dist(p, c) < dist(q, c); });
    std::optional<Vec2> clear, outside;
    for (Vec2 p : lattice) {
      double nearest = 1e300;
      for (const FixedObstacle& f : scene.fixed)
        nearest = std::min(nearest, distance_to_rect(p, f.rect));
      if (!clear && nearest >= r - eps) clear = p;
      if (!outside && nearest > eps) outside = p;
      if (clear) break;
    }
    if (!clear && !outside) {
      scene_error(scene.name.empty() ? "scene" : scene.name, "$.goal.region",
                  "no point of the goal region is clear of the fixed obstacles");
    }
    goal_at = clear ? *clear : *outside;
  }
  for (size_t i = 0; i < scene.movable.size() && !goal_position; ++i) {
    if (scene.movable[i].rect.contains(goal_at)) {
      goal_position = a.obstacles[movable_symbol[i]].position;
    }
  }
  if (!goal_position && dist(goal_at, scene.robot.position) < eps) goal_position = a.robot_position;
  a.goal_position = goal_position ? *goal_position : add_position(goal_at, PositionKind::kGoal, "");

  // Spatial indices: circles by centre, obstacles (fixed and movable) by their boxes.
  const double cell = kLongReach * r;
  Grid circles(scene.bounds_min, scene.bounds_max, cell);
  for (size_t i = 0; i < a.positions.size(); ++i)
    circles.add(a.positions[i].at, static_cast<int>(i));
  std::vector<Rect> solid;  // fixed then movable
  for (const FixedObstacle& f : scene.fixed) solid.push_back(f.rect);
  for (const MovableObstacle& m : scene.movable) solid.push_back(m.rect);
  Grid solids(scene.bounds_min, scene.bounds_max, cell);
  for (size_t i = 0; i < solid.size(); ++i) {
    solids.add_box(solid[i].aabb_min(), solid[i].aabb_max(), static_cast<int>(i));
  }

  // Stepping stones.
  const Vec2 lo{scene.bounds_min.x + r - eps, scene.bounds_min.y + r - eps};
  const Vec2 hi{scene.bounds_max.x - r + eps, scene.bounds_max.y - r + eps};
  auto fits = [&](Vec2 c) {
    if (c.x < lo.x || c.y < lo.y || c.x > hi.x || c.y > hi.y) return false;
    bool ok = true;
    const Vec2 blo{c.x - 2 * r, c.y - 2 * r}, bhi{c.x + 2 * r, c.y + 2 * r};
    circles.visit(blo, bhi, [&](int id) {
      const double need =
          a.positions[id].kind == PositionKind::kObstacle ? kObstacleGap * r : 2 * r;
      if (ok && dist(c, a.positions[id].at) < need - eps) ok = false;
    });
    if (!ok) return false;
    solids.visit({c.x - r, c.y - r}, {c.x + r, c.y + r}, [&](int id) {
      if (ok && distance_to_rect(c, solid[id]) < r - eps) ok = false;
    });
    return ok;
  };
  mazenamo::Rng rng(seed);
  std::vector<int> active(a.positions.size());
  for (size_t i = 0; i < active.size(); ++i) active[i] = static_cast<int>(i);
  std::vector<int> near;
  size_t head = 0;  // the oldest circle still active: the front grows in order
  while (head < active.size()) {
    const size_t pick = head;
    const Vec2 c = a.positions[active[pick]].at;
    std::optional<Vec2> found;
    {
      near.clear();
      circles.visit({c.x - 4 * r, c.y - 4 * r}, {c.x + 4 * r, c.y + 4 * r},
                    [&](int id) { near.push_back(id); });
      std::sort(near.begin(), near.end());
      // The seed decides which snug spot is taken first.
      for (size_t i = near.size(); i > 1; --i) std::swap(near[i - 1], near[rng.below(i)]);
      for (int id : near) {
        const Vec2 n = a.positions[id].at;
        const double d = dist(c, n);
        if (d < eps || d > 4 * r) continue;
        const double h = std::sqrt(std::max(0.0, 4 * r * r - d * d / 4));
        const Vec2 m{(c.x + n.x) / 2, (c.y + n.y) / 2};
        const Vec2 perp{-(n.y - c.y) / d, (n.x - c.x) / d};
        for (int side : {1, -1}) {
          Vec2 q{m.x + side * h * perp.x, m.y + side * h * perp.y};
          if (fits(q)) {
            found = q;
            break;
          }
        }
        if (found) break;
      }
    }
    if (!found) {
      // Snug against a straight side: points 2r from the circle and r from a side of the
      // workspace or of an obstacle near it, which is what lets a stone into a passage exactly
      // one unit wide.
      auto try_line = [&](Vec2 l0, Vec2 u) {
        const double t0 = (c.x - l0.x) * u.x + (c.y - l0.y) * u.y;
        const Vec2 f{l0.x + t0 * u.x, l0.y + t0 * u.y};
        const double h = dist(c, f);
        if (h > 2 * r) return;
        const double s = std::sqrt(std::max(0.0, 4 * r * r - h * h));
        for (int side : {1, -1}) {
          Vec2 q{f.x + side * s * u.x, f.y + side * s * u.y};
          if (!found && fits(q)) found = q;
        }
      };
      try_line({scene.bounds_min.x, lo.y}, {1, 0});
      try_line({scene.bounds_min.x, hi.y}, {1, 0});
      try_line({lo.x, scene.bounds_min.y}, {0, 1});
      try_line({hi.x, scene.bounds_min.y}, {0, 1});
      near.clear();
      solids.visit({c.x - 3 * r, c.y - 3 * r}, {c.x + 3 * r, c.y + 3 * r},
                   [&](int id) { near.push_back(id); });
      std::sort(near.begin(), near.end());
      near.erase(std::unique(near.begin(), near.end()), near.end());
      for (int id : near) {
        if (found) break;
        const std::vector<Vec2> k = solid[id].corners();
        for (int e = 0; e < 4 && !found; ++e) {
          const Vec2 p0 = k[e], p1 = k[(e + 1) % 4];
          const double len = dist(p0, p1);
          const Vec2 u{(p1.x - p0.x) / len, (p1.y - p0.y) / len};
          // Corners run counter-clockwise, so the outward normal is u turned clockwise.
          try_line({p0.x + r * u.y, p0.y - r * u.x}, u);
        }
      }
    }
    for (int t = 0; t < kRandomTries && !found; ++t) {
      const double angle = 2 * M_PI * static_cast<double>(rng.next() >> 11) * 0x1.0p-53;
      Vec2 q{c.x + 2 * r * std::cos(angle), c.y + 2 * r * std::sin(angle)};
      if (fits(q)) found = q;
    }
    if (found) {
      int id = add_position(*found, PositionKind::kSteppingStone, "");
      circles.add(*found, id);
      active.push_back(id);
    } else {
      ++head;
    }
  }

  // Adjacency. A fixed obstacle standing on an endpoint does not block its own edges.
  std::vector<std::vector<int>> fixed_on(a.positions.size());
  for (size_t i = 0; i < scene.fixed.size(); ++i) {
    for (int p : fixed_positions[i]) fixed_on[p].push_back(static_cast<int>(i));
  }
  Grid walls(scene.bounds_min, scene.bounds_max, cell);
  for (size_t i = 0; i < scene.fixed.size(); ++i) {
    walls.add_box(scene.fixed[i].rect.aabb_min(), scene.fixed[i].rect.aabb_max(),
                  static_cast<int>(i));
  }
  std::vector<int> candidates;
  for (size_t i = 0; i < a.positions.size(); ++i) {
    const Vec2 p = a.positions[i].at;
    candidates.clear();
    circles.visit({p.x - cell, p.y - cell}, {p.x + cell, p.y + cell},
                  [&](int id) { candidates.push_back(id); });
    std::sort(candidates.begin(), candidates.end());
    for (int j : candidates) {
      if (j == static_cast<int>(i)) continue;
      const Vec2 q = a.positions[j].at;
      auto dir = neighbour_direction(p, q, r);
      if (!dir) continue;
      bool blocked = false;
      walls.visit({std::min(p.x, q.x), std::min(p.y, q.y)},
                  {std::max(p.x, q.x), std::max(p.y, q.y)}, [&](int f) {
                    if (blocked) return;
                    auto own = [&](int pos) {
                      return std::find(fixed_on[pos].begin(), fixed_on[pos].end(), f) !=
                             fixed_on[pos].end();
                    };
                    if (own(static_cast<int>(i)) || own(j)) return;
                    if (segment_crosses_rect(p, q, scene.fixed[f].rect)) blocked = true;
                  });
      if (!blocked) a.edges.push_back({static_cast<int>(i), j, *dir});
    }
  }

  // The problem text.
  std::vector<int> occupant(a.positions.size(), 0);
  for (const ObstacleSymbol& o : a.obstacles) ++occupant[o.position];
  std::vector<bool> has_top(a.obstacles.size(), false);
  std::map<std::string, int> symbol_index;
  for (size_t i = 0; i < a.obstacles.size(); ++i)
    symbol_index[a.obstacles[i].name] = static_cast<int>(i);
  for (const ObstacleSymbol& o : a.obstacles) {
    if (!o.on.empty()) has_top[symbol_index[o.on]] = true;
  }
  std::string out;
  out.reserve(a.positions.size() * 160 + 512);
  out += "; A flax scene abstraction (flax scene abstract), seed " + std::to_string(seed) + ".\n";
  out += "; positions " + std::to_string(a.positions.size()) + ", edges " +
         std::to_string(a.edges.size()) + ", obstacles " + std::to_string(a.obstacles.size()) +
         "; the mapping file traces every symbol to the scene.\n";
  out += "(define (problem scene_" + sanitize(scene.name.empty() ? "scene" : scene.name) + ")\n";
  out += "    (:domain mazenamo)\n    (:objects\n\t\tr - robot\n";
  for (const Position& p : a.positions) out += "\t\t" + p.name + " - pos\n";
  for (const ObstacleSymbol& o : a.obstacles) out += "\t\t" + o.name + " - obstacle\n";
  out += "    )\n    (:init\n";
  out += "\t\t(rAt r " + a.positions[a.robot_position].name + ")\n\t\t(handempty)\n";
  out += std::string("\t\t(") + heading_predicate(static_cast<Direction>(a.heading)) + " r)\n";
  for (size_t i = 0; i < a.positions.size(); ++i) {
    if (occupant[i] == 0) out += "\t\t(posEmpty " + a.positions[i].name + ")\n";
  }
  for (size_t i = 0; i < a.obstacles.size(); ++i) {
    const ObstacleSymbol& o = a.obstacles[i];
    out += "\t\t(oAt " + o.name + " " + a.positions[o.position].name + ")\n";
    if (!o.movable) continue;
    out += std::string("\t\t(") + (o.box_class == BoxClass::kLight ? "isLight " : "isHeavy ") +
           o.name + ")\n";
    out += "\t\t(isMoveable " + o.name + ")\n";
    if (o.on.empty()) out += "\t\t(onGround " + o.name + ")\n";
    if (!has_top[i]) out += "\t\t(clear " + o.name + ")\n";
    if (!o.on.empty()) out += "\t\t(upon " + o.name + " " + o.on + ")\n";
  }
  for (const Edge& e : a.edges) {
    out += std::string("\t\t(") + direction_predicate(e.direction) + " " + a.positions[e.to].name +
           " " + a.positions[e.from].name + ")\n";
  }
  out += "    )\n    (:goal\n\t\t(rAt r " + a.positions[a.goal_position].name + ")\n    )\n)\n";
  a.problem_pddl = std::move(out);
  a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return a;
}

LiftedTask abstraction_task(const Abstraction& abstraction) {
  return parse_problem(abstraction.problem_pddl, "<scene abstraction>", mazenamo::builtin_domain());
}

std::string mapping_json(const Scene& scene, const Abstraction& a) {
  nlohmann::ordered_json doc;
  doc["format"] = "flax-scene-mapping";
  doc["version"] = 1;
  doc["scene"] = scene.name;
  doc["seed"] = a.seed;
  doc["unit"] = scene.unit;
  doc["radius"] = a.radius;
  doc["robot"] = "r";
  doc["robot_position"] = a.positions[a.robot_position].name;
  doc["goal_position"] = a.positions[a.goal_position].name;
  doc["heading"] = to_string(static_cast<Direction>(a.heading));
  nlohmann::ordered_json positions = nlohmann::ordered_json::object();
  for (const Position& p : a.positions) {
    nlohmann::ordered_json item;
    item["at"] = {p.at.x, p.at.y};
    item["kind"] = to_string(p.kind);
    if (!p.obstacle.empty()) item["obstacle"] = p.obstacle;
    positions[p.name] = std::move(item);
  }
  doc["positions"] = std::move(positions);
  nlohmann::ordered_json obstacles = nlohmann::ordered_json::object();
  for (const ObstacleSymbol& o : a.obstacles) {
    nlohmann::ordered_json item;
    item["scene_id"] = o.scene_id;
    item["kind"] = o.movable ? (o.box_class == BoxClass::kLight ? "light" : "heavy") : "fixed";
    item["position"] = a.positions[o.position].name;
    if (o.parts > 1) {
      item["part"] = o.part;
      item["parts"] = o.parts;
    }
    if (!o.on.empty()) item["on"] = o.on;
    obstacles[o.name] = std::move(item);
  }
  doc["obstacles"] = std::move(obstacles);
  doc["edges"] = a.edges.size();
  return doc.dump(2) + "\n";
}

}  // namespace flax::scene
