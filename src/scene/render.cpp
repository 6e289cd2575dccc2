// Scene pictures with cairo (PNG, SVG): the floor plan to scale, the positions (black dots for
// obstacle positions, teal rings of radius r for stepping stones), the adjacency graph, and, from
// a skill file, the robot's route and the boxes it moved.
#include <cairo-svg.h>
#include <cairo.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "flax/pddl.hpp"
#include "flax/scene.hpp"
#include "scene/internal.hpp"
#include "jsonio/read.hpp"

namespace flax::scene {

namespace {

void set_color(cairo_t* cr, uint32_t rgb, double alpha = 1.0) {
  cairo_set_source_rgba(cr, ((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0,
                        (rgb & 0xff) / 255.0, alpha);
}

struct View {
  double scale = 48;  // pixels per metre
  double margin = 12;
  Vec2 lo, hi;
  double x(double mx) const { return margin + (mx - lo.x) * scale; }
  double y(double my) const { return margin + (hi.y - my) * scale; }  // y up in the scene
  int width() const { return static_cast<int>(std::ceil(2 * margin + (hi.x - lo.x) * scale)); }
  int height() const { return static_cast<int>(std::ceil(2 * margin + (hi.y - lo.y) * scale)); }
};

void rect_path(cairo_t* cr, const View& v, const Rect& rect) {
  std::vector<Vec2> c = rect.corners();
  cairo_move_to(cr, v.x(c[0].x), v.y(c[0].y));
  for (int i = 1; i < 4; ++i) cairo_line_to(cr, v.x(c[i].x), v.y(c[i].y));
  cairo_close_path(cr);
}

void draw_box(cairo_t* cr, const View& v, const Rect& rect, uint32_t rgb, bool ghost) {
  rect_path(cr, v, rect);
  if (ghost) {
    set_color(cr, rgb, 0.25);
    cairo_fill_preserve(cr);
    const double dash[] = {4.0, 3.0};
    cairo_set_dash(cr, dash, 2, 0);
    set_color(cr, rgb);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    return;
  }
  set_color(cr, rgb);
  cairo_fill_preserve(cr);
  set_color(cr, 0x000000, 0.6);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
}

void draw(cairo_t* cr, const Scene& scene, const Abstraction& a, const SkillTrace* trace,
          const View& v, const SceneRenderOptions& options) {
  set_color(cr, 0xffffff);
  cairo_paint(cr);
  cairo_rectangle(cr, v.x(scene.bounds_min.x), v.y(scene.bounds_max.y),
                  (scene.bounds_max.x - scene.bounds_min.x) * v.scale,
                  (scene.bounds_max.y - scene.bounds_min.y) * v.scale);
  set_color(cr, colors::kFloor);
  cairo_fill_preserve(cr);
  set_color(cr, 0x000000);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  // The goal under everything else.
  if (scene.goal.is_region) {
    cairo_rectangle(cr, v.x(scene.goal.region_min.x), v.y(scene.goal.region_max.y),
                    (scene.goal.region_max.x - scene.goal.region_min.x) * v.scale,
                    (scene.goal.region_max.y - scene.goal.region_min.y) * v.scale);
    set_color(cr, colors::kGoal, 0.3);
    cairo_fill(cr);
  }
  const Vec2 g = a.positions[a.goal_position].at;
  cairo_arc(cr, v.x(g.x), v.y(g.y), a.radius * v.scale, 0, 2 * M_PI);
  set_color(cr, colors::kGoal, 0.45);
  cairo_fill(cr);

  for (const FixedObstacle& f : scene.fixed) {
    draw_box(cr, v, f.rect, f.kind == FixedKind::kRack ? colors::kRack : colors::kWall, false);
  }
  std::map<std::string, const SkillTrace::BoxMove*> moved;
  if (trace) {
    for (const auto& m : trace->moved_boxes) moved[m.id] = &m;
  }
  for (int pass = 0; pass < 2; ++pass) {  // bases, then the boxes standing on them
    for (const MovableObstacle& m : scene.movable) {
      if ((pass == 0) != m.on.empty()) continue;
      draw_box(cr, v, m.rect, m.box_class == BoxClass::kLight ? colors::kLight : colors::kHeavy,
               moved.count(m.id) > 0);
    }
  }

  if (options.graph) {
    set_color(cr, colors::kEdge);
    cairo_set_line_width(cr, std::max(0.8, v.scale * a.radius * 0.04));
    for (const Edge& e : a.edges) {
      if (e.from > e.to) continue;  // each undirected pair once
      const Vec2 p = a.positions[e.from].at, q = a.positions[e.to].at;
      cairo_move_to(cr, v.x(p.x), v.y(p.y));
      cairo_line_to(cr, v.x(q.x), v.y(q.y));
    }
    cairo_stroke(cr);
  }
  for (const Position& p : a.positions) {
    if (p.kind == PositionKind::kSteppingStone) {
      cairo_arc(cr, v.x(p.at.x), v.y(p.at.y), a.radius * v.scale * 0.96, 0, 2 * M_PI);
      set_color(cr, colors::kStone);
      cairo_set_line_width(cr, std::max(1.0, v.scale * a.radius * 0.05));
      cairo_stroke(cr);
      cairo_arc(cr, v.x(p.at.x), v.y(p.at.y), std::max(1.5, a.radius * v.scale * 0.1), 0, 2 * M_PI);
      cairo_fill(cr);
    } else if (p.kind == PositionKind::kRobot) {
      cairo_arc(cr, v.x(p.at.x), v.y(p.at.y), a.radius * v.scale * 0.96, 0, 2 * M_PI);
      set_color(cr, colors::kRobot);
      cairo_set_line_width(cr, std::max(1.0, v.scale * a.radius * 0.05));
      cairo_stroke(cr);
    } else if (p.kind == PositionKind::kObstacle) {
      cairo_arc(cr, v.x(p.at.x), v.y(p.at.y), std::max(2.0, a.radius * v.scale * 0.2), 0, 2 * M_PI);
      set_color(cr, 0xffffff);
      cairo_fill_preserve(cr);
      set_color(cr, colors::kObstaclePosition);
      cairo_set_line_width(cr, 1.0);
      cairo_stroke(cr);
      cairo_arc(cr, v.x(p.at.x), v.y(p.at.y), std::max(1.2, a.radius * v.scale * 0.12), 0,
                2 * M_PI);
      cairo_fill(cr);
    }
  }

  if (trace) {
    // Where the moved boxes ended, with an arrow from where they stood.
    for (const auto& m : trace->moved_boxes) {
      for (const MovableObstacle& box : scene.movable) {
        if (box.id != m.id) continue;
        Rect at = box.rect;
        at.center = m.to;
        draw_box(cr, v, at, box.box_class == BoxClass::kLight ? colors::kLight : colors::kHeavy,
                 false);
        cairo_move_to(cr, v.x(m.from.x), v.y(m.from.y));
        cairo_line_to(cr, v.x(m.to.x), v.y(m.to.y));
        set_color(cr, 0xff6f00);
        cairo_set_line_width(cr, 2.0);
        cairo_stroke(cr);
      }
    }
    if (trace->robot_path.size() > 1) {
      cairo_move_to(cr, v.x(trace->robot_path[0].x), v.y(trace->robot_path[0].y));
      for (Vec2 p : trace->robot_path) cairo_line_to(cr, v.x(p.x), v.y(p.y));
      set_color(cr, colors::kPath, 0.85);
      cairo_set_line_width(cr, std::max(2.0, v.scale * a.radius * 0.12));
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
      cairo_stroke(cr);
    }
  }

  // The robot: its footprint and an arrow along its heading.
  const Robot& robot = scene.robot;
  Rect body{robot.position, robot.footprint, robot.yaw};
  rect_path(cr, v, body);
  set_color(cr, colors::kRobot, 0.85);
  cairo_fill(cr);
  const double len = 0.45 * std::max(robot.footprint.x, robot.footprint.y);
  const double hx = std::cos(robot.yaw), hy = std::sin(robot.yaw);
  cairo_move_to(cr, v.x(robot.position.x), v.y(robot.position.y));
  cairo_line_to(cr, v.x(robot.position.x + len * hx), v.y(robot.position.y + len * hy));
  set_color(cr, 0xffffff);
  cairo_set_line_width(cr, std::max(1.5, v.scale * 0.05));
  cairo_stroke(cr);
}

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

Vec2 json_point(const nlohmann::json& value) {
  return {value.at(0).get<double>(), value.at(1).get<double>()};
}

}  // namespace

SkillTrace load_skill_trace(const Scene& scene, const std::string& skills_file) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(read_file(skills_file));
  } catch (const nlohmann::json::exception& error) {
    throw FlaxError(ExitCode::kBadInput, skills_file + ": not JSON: " + error.what());
  }
  SkillTrace trace;
  try {
    if (doc.at("format").get<std::string>() != "flax-skills") {
      scene_error(skills_file, "$.format", "expected \"flax-skills\"");
    }
    const std::optional<uint64_t> seed = jsonio::integral<uint64_t>(doc.at("seed"));
    if (!seed) scene_error(skills_file, "$.seed", "expected a non-negative integer");
    trace.seed = *seed;
    Abstraction a = abstract_scene(scene, trace.seed);
    std::map<std::string, Vec2> at;
    for (const Position& p : a.positions) at[p.name] = p.at;
    std::map<std::string, Vec2> first, now;
    for (const ObstacleSymbol& o : a.obstacles) {
      if (o.movable) first[o.scene_id] = now[o.scene_id] = a.positions[o.position].at;
    }
    trace.robot_path.push_back(a.positions[a.robot_position].at);
    std::map<std::string, size_t> box_index;
    SkillTrace::Frame frame;
    frame.robot = a.positions[a.robot_position].at;
    frame.yaw = direction_yaw(static_cast<Direction>(a.heading));
    for (size_t i = 0; i < scene.movable.size(); ++i) {
      box_index[scene.movable[i].id] = i;
      frame.boxes.push_back(first.at(scene.movable[i].id));
      frame.held.push_back(false);
    }
    trace.frames.push_back(frame);
    auto box = [&](const nlohmann::json& s, const std::string& path) {
      const std::string id = s.at("object").get<std::string>();
      auto it = box_index.find(id);
      if (it == box_index.end()) scene_error(skills_file, path + ".object", "no box '" + id + "'");
      return it->second;
    };
    const auto& skills = doc.at("skills");
    for (size_t i = 0; i < skills.size(); ++i) {
      const auto& s = skills[i];
      const std::string path = "$.skills[" + std::to_string(i) + "]";
      std::map<std::string, Vec2> t;
      if (s.contains("targets")) {
        for (auto it = s["targets"].begin(); it != s["targets"].end(); ++it) {
          const std::string name = it.value().at("position").get<std::string>();
          Vec2 p = json_point(it.value().at("at"));
          auto known = at.find(name);
          if (known == at.end() ||
              std::hypot(known->second.x - p.x, known->second.y - p.y) > 1e-6) {
            scene_error(skills_file, path + ".targets." + it.key(),
                        "position " + name + " is not where the scene's packing of seed " +
                            std::to_string(trace.seed) + " puts it (wrong scene?)");
          }
          t[it.key()] = p;
        }
      }
      const std::string kind = s.at("skill").get<std::string>();
      trace.actions.push_back(s.value("action", kind));
      auto need = [&](const char* role) {
        if (!t.count(role)) scene_error(skills_file, path + ".targets", std::string("no ") + role);
        return t[role];
      };
      if (kind == "move") {
        trace.robot_path.push_back(need("to"));
        frame.robot = need("to");
      } else if (kind == "push") {
        trace.robot_path.push_back(need("object"));
        frame.robot = need("object");
        now[s.at("object").get<std::string>()] = need("target");
        frame.boxes[box(s, path)] = need("target");
      } else if (kind == "place") {
        now[s.at("object").get<std::string>()] = need("target");
        frame.boxes[box(s, path)] = need("target");
        frame.held[box(s, path)] = false;
      } else if (kind == "pick_up") {
        frame.held[box(s, path)] = true;
      } else if (kind != "turn") {
        scene_error(skills_file, path + ".skill", "unknown skill \"" + kind + "\"");
      }
      frame.yaw = s.at("heading_after").at("yaw").get<double>();
      trace.frames.push_back(frame);
    }
    for (const auto& [id, from] : first) {
      Vec2 to = now[id];
      if (std::hypot(to.x - from.x, to.y - from.y) > 1e-9)
        trace.moved_boxes.push_back({id, from, to});
    }
  } catch (const nlohmann::json::exception& error) {
    throw FlaxError(ExitCode::kBadInput, skills_file + ": malformed skill file: " + error.what());
  }
  return trace;
}

void render_scene(const Scene& scene, const std::string& skills_file, const std::string& out_path,
                  const SceneRenderOptions& options, uint64_t seed) {
  std::optional<SkillTrace> trace;
  if (!skills_file.empty()) {
    trace = load_skill_trace(scene, skills_file);
    seed = trace->seed;
  }
  const Abstraction a = abstract_scene(scene, seed);
  View v;
  v.scale = options.pixels_per_unit / scene.unit;
  v.lo = scene.bounds_min;
  v.hi = scene.bounds_max;
  std::string ext = std::filesystem::path(out_path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface;
  if (ext == ".png") {
    surface.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, v.width(), v.height()));
  } else if (ext == ".svg") {
    surface.reset(cairo_svg_surface_create(out_path.c_str(), v.width(), v.height()));
  } else {
    throw FlaxError(ExitCode::kUsage, out_path + ": expected a .png, .svg or .html output");
  }
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw FlaxError(ExitCode::kBadInput, out_path + ": cannot write the picture");
  }
  {
    std::unique_ptr<cairo_t, ContextDeleter> cr(cairo_create(surface.get()));
    draw(cr.get(), scene, a, trace ? &*trace : nullptr, v, options);
  }
  cairo_surface_flush(surface.get());
  if (ext == ".png") {
    if (cairo_surface_write_to_png(surface.get(), out_path.c_str()) != CAIRO_STATUS_SUCCESS) {
      throw FlaxError(ExitCode::kBadInput, out_path + ": cannot write the picture");
    }
  } else {
    cairo_surface_finish(surface.get());
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
      throw FlaxError(ExitCode::kBadInput, out_path + ": cannot write the picture");
    }
  }
}

}  // namespace flax::scene
