// The scene file: strict JSON reading (every field checked, unknown keys refused, so a typo never
// silently drops an obstacle), the abstractability checks, and writing back.
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "flax/pddl.hpp"
#include "flax/scene.hpp"
#include "jsonio/read.hpp"
#include "scene/internal.hpp"

namespace flax::scene {

namespace {

using nlohmann::json;

std::string fmt_point(Vec2 p) {
  std::ostringstream out;
  out << "(" << p.x << ", " << p.y << ")";
  return out.str();
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void fail(const std::string& path, const std::string& reason) const {
    scene_error(file_, path, reason);
  }

  const json& object(const json& parent, const std::string& key, const std::string& path) const {
    if (!parent.contains(key)) fail(path + "." + key, "missing (expected an object)");
    const json& value = parent.at(key);
    if (!value.is_object()) fail(path + "." + key, "expected an object");
    return value;
  }

  void only_keys(const json& value, const std::string& path,
                 std::initializer_list<const char*> keys) const {
    for (auto it = value.begin(); it != value.end(); ++it) {
      bool known = false;
      for (const char* k : keys) known = known || it.key() == k;
      if (!known) {
        std::string list;
        for (const char* k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
        fail(path + "." + it.key(), "unknown field (expected one of: " + list + ")");
      }
    }
  }

  double number(const json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "expected a number");
    double d = v.get<double>();
    if (!std::isfinite(d)) fail(path, "expected a finite number");
    return d;
  }

  double number_at(const json& parent, const std::string& key, const std::string& path,
                   std::optional<double> fallback = std::nullopt) const {
    if (!parent.contains(key)) {
      if (fallback) return *fallback;
      fail(path + "." + key, "missing (expected a number)");
    }
    return number(parent.at(key), path + "." + key);
  }

  Vec2 pair(const json& parent, const std::string& key, const std::string& path,
            bool positive = false) const {
    const std::string p = path + "." + key;
    if (!parent.contains(key)) fail(p, "missing (expected [x, y] in metres)");
    const json& v = parent.at(key);
    if (!v.is_array() || v.size() != 2) fail(p, "expected [x, y] in metres");
    Vec2 out{number(v[0], p + "[0]"), number(v[1], p + "[1]")};
    if (positive && (out.x <= 0 || out.y <= 0)) fail(p, "expected two positive lengths");
    return out;
  }

  std::string string_at(const json& parent, const std::string& key, const std::string& path,
                        bool required = true) const {
    const std::string p = path + "." + key;
    if (!parent.contains(key)) {
      if (required) fail(p, "missing (expected a string)");
      return "";
    }
    if (!parent.at(key).is_string()) fail(p, "expected a string");
    return parent.at(key).get<std::string>();
  }

  Rect rect(const json& v, const std::string& path) const {
    Rect r;
    r.center = pair(v, "center", path);
    r.size = pair(v, "size", path, true);
    r.yaw = number_at(v, "yaw", path, 0.0);
    return r;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

void check_inside(const Reader& reader, const Scene& scene, const Rect& rect,
                  const std::string& path, const std::string& what) {
  const double tol = 1e-6 * scene.unit;
  Vec2 lo = rect.aabb_min(), hi = rect.aabb_max();
  if (lo.x < scene.bounds_min.x - tol || lo.y < scene.bounds_min.y - tol ||
      hi.x > scene.bounds_max.x + tol || hi.y > scene.bounds_max.y + tol) {
    reader.fail(path, what + " extends outside the bounds");
  }
}

// Refuses scenes that parse but have no sound abstraction, naming the objects involved.
void check_scene(const Reader& reader, const Scene& scene) {
  const double tol = 1e-6 * scene.unit;
  std::map<std::string, std::string> path_of;  // id -> JSON path
  for (size_t i = 0; i < scene.fixed.size(); ++i) {
    path_of[scene.fixed[i].id] = "$.fixed[" + std::to_string(i) + "]";
  }
  for (size_t i = 0; i < scene.movable.size(); ++i) {
    path_of[scene.movable[i].id] = "$.movable[" + std::to_string(i) + "]";
  }
  for (size_t i = 0; i < scene.fixed.size(); ++i) {
    check_inside(reader, scene, scene.fixed[i].rect, path_of[scene.fixed[i].id],
                 "fixed obstacle '" + scene.fixed[i].id + "'");
  }
  std::map<std::string, const MovableObstacle*> movable_by_id;
  for (const MovableObstacle& box : scene.movable) movable_by_id[box.id] = &box;
  std::map<std::string, std::string> carried;  // base id -> the box on it
  for (size_t i = 0; i < scene.movable.size(); ++i) {
    const MovableObstacle& box = scene.movable[i];
    const std::string path = path_of[box.id];
    check_inside(reader, scene, box.rect, path, "box '" + box.id + "'");
    if (std::max(box.rect.size.x, box.rect.size.y) > scene.unit * (1 + 1e-9)) {
      reader.fail(path + ".size", "box '" + box.id + "' is larger than the unit (" +
                                      std::to_string(scene.unit) + " m): a box takes one position");
    }
    if (box.on.empty()) continue;
    const std::string on_path = path + ".on";
    if (box.on == box.id) reader.fail(on_path, "box '" + box.id + "' cannot stand on itself");
    if (!path_of.count(box.on)) reader.fail(on_path, "no obstacle has the id '" + box.on + "'");
    if (box.box_class != BoxClass::kLight) {
      reader.fail(on_path,
                  "only a light box can stand on another obstacle ('" + box.id + "' is heavy)");
    }
    const Rect* base = nullptr;
    if (auto it = movable_by_id.find(box.on); it != movable_by_id.end()) {
      if (it->second->box_class != BoxClass::kHeavy) {
        reader.fail(on_path, "'" + box.id + "' stands on '" + box.on +
                                 "', which is light: a box stands on a heavy box or a fixed "
                                 "obstacle");
      }
      if (!it->second->on.empty()) {
        reader.fail(on_path, "'" + box.on + "' itself stands on '" + it->second->on +
                                 "': stacks are at most two high");
      }
      base = &it->second->rect;
    } else {
      for (const FixedObstacle& f : scene.fixed) {
        if (f.id == box.on) base = &f.rect;
      }
    }
    if (!base->contains(box.rect.center, tol)) {
      reader.fail(on_path, "the centre of '" + box.id + "' " + fmt_point(box.rect.center) +
                               " is not over '" + box.on + "'");
    }
    if (carried.count(box.on)) {
      reader.fail(on_path, "'" + box.on + "' already carries '" + carried[box.on] + "'");
    }
    carried[box.on] = box.id;
  }
  // Overlaps: boxes with boxes and with fixed obstacles, except a box and what it stands on.
  for (size_t i = 0; i < scene.movable.size(); ++i) {
    const MovableObstacle& a = scene.movable[i];
    for (size_t j = i + 1; j < scene.movable.size(); ++j) {
      const MovableObstacle& b = scene.movable[j];
      if (a.on == b.id || b.on == a.id) continue;
      if (rects_overlap(a.rect, b.rect, tol)) {
        reader.fail(path_of[b.id], "box '" + b.id + "' overlaps box '" + a.id + "'");
      }
    }
    for (const FixedObstacle& f : scene.fixed) {
      if (a.on == f.id) continue;
      if (rects_overlap(a.rect, f.rect, tol)) {
        reader.fail(path_of[a.id], "box '" + a.id + "' overlaps fixed obstacle '" + f.id + "'");
      }
    }
  }
  // The robot.
  const Robot& robot = scene.robot;
  const Vec2 p = robot.position;
  if (p.x < scene.bounds_min.x || p.y < scene.bounds_min.y || p.x > scene.bounds_max.x ||
      p.y > scene.bounds_max.y) {
    reader.fail("$.robot.pose", "the robot at " + fmt_point(p) + " is outside the bounds");
  }
  if (std::max(robot.footprint.x, robot.footprint.y) > scene.unit * (1 + 1e-9)) {
    reader.fail("$.robot.footprint", "the robot's footprint is larger than the unit (" +
                                         std::to_string(scene.unit) +
                                         " m): the abstraction gives the robot one position");
  }
  Rect body{p, robot.footprint, robot.yaw};
  for (const FixedObstacle& f : scene.fixed) {
    if (rects_overlap(body, f.rect, tol)) {
      reader.fail("$.robot.pose", "the robot overlaps fixed obstacle '" + f.id + "'");
    }
  }
  for (const MovableObstacle& b : scene.movable) {
    if (rects_overlap(body, b.rect, tol)) {
      reader.fail("$.robot.pose", "the robot overlaps box '" + b.id + "'");
    }
  }
  // The goal.
  const Goal& goal = scene.goal;
  auto outside = [&](Vec2 q) {
    return q.x < scene.bounds_min.x || q.y < scene.bounds_min.y || q.x > scene.bounds_max.x ||
           q.y > scene.bounds_max.y;
  };
  if (!goal.is_region) {
    if (outside(goal.point)) {
      reader.fail("$.goal.point", "the goal " + fmt_point(goal.point) + " is outside the bounds");
    }
    for (const FixedObstacle& f : scene.fixed) {
      if (f.rect.contains(goal.point, -tol)) {
        reader.fail("$.goal.point", "the goal " + fmt_point(goal.point) +
                                        " lies inside fixed obstacle '" + f.id + "'");
      }
    }
  } else {
    if (outside(goal.region_min) || outside(goal.region_max)) {
      reader.fail("$.goal.region", "the goal region is not inside the bounds");
    }
    Rect region{
        {(goal.region_min.x + goal.region_max.x) / 2, (goal.region_min.y + goal.region_max.y) / 2},
        {goal.region_max.x - goal.region_min.x, goal.region_max.y - goal.region_min.y},
        0};
    for (const FixedObstacle& f : scene.fixed) {
      if (f.rect.contains(region.corners()[0], -tol) &&
          f.rect.contains(region.corners()[2], -tol)) {
        reader.fail("$.goal.region", "the goal region lies inside fixed obstacle '" + f.id + "'");
      }
    }
  }
}

}  // namespace

Scene parse_scene(std::string_view text, const std::string& file) {
  Reader reader(file);
  const json doc = jsonio::parse(text, file, "a flax-scene file");
  if (!doc.is_object()) reader.fail("$", "expected an object (a flax-scene file)");
  reader.only_keys(
      doc, "$",
      {"format", "version", "name", "unit", "bounds", "fixed", "movable", "robot", "goal"});
  if (reader.string_at(doc, "format", "$") != "flax-scene") {
    reader.fail("$.format", "expected \"flax-scene\"");
  }
  if (!doc.contains("version") || !doc["version"].is_number_integer()) {
    reader.fail("$.version", "missing or not an integer (expected 1)");
  }
  if (doc["version"].get<int64_t>() != kSceneFormatVersion) {
    reader.fail("$.version", "version " + doc["version"].dump() +
                                 " is not supported (this Flax reads version 1)");
  }
  Scene scene;
  scene.name = reader.string_at(doc, "name", "$", false);
  scene.unit = reader.number_at(doc, "unit", "$");
  if (scene.unit <= 0) reader.fail("$.unit", "expected a positive length in metres");
  const json& bounds = reader.object(doc, "bounds", "$");
  reader.only_keys(bounds, "$.bounds", {"min", "max"});
  scene.bounds_min = reader.pair(bounds, "min", "$.bounds");
  scene.bounds_max = reader.pair(bounds, "max", "$.bounds");
  if (scene.bounds_max.x - scene.bounds_min.x < scene.unit ||
      scene.bounds_max.y - scene.bounds_min.y < scene.unit) {
    reader.fail("$.bounds", "expected max - min to be at least one unit on both axes");
  }
  // The abstraction makes O(area / unit^2) positions: keep it to what a planner can take.
  if ((scene.bounds_max.x - scene.bounds_min.x) / scene.unit > kMaxUnitsPerSide ||
      (scene.bounds_max.y - scene.bounds_min.y) / scene.unit > kMaxUnitsPerSide) {
    reader.fail("$.bounds", "the workspace spans more than " + std::to_string(kMaxUnitsPerSide) +
                                " units on a side");
  }
  std::map<std::string, std::string> seen;  // id -> path
  auto take_id = [&](const json& item, const std::string& path) {
    std::string id = reader.string_at(item, "id", path);
    if (id.empty()) reader.fail(path + ".id", "expected a non-empty id");
    if (seen.count(id)) reader.fail(path + ".id", "id '" + id + "' is also used at " + seen[id]);
    seen[id] = path;
    return id;
  };
  if (doc.contains("fixed")) {
    if (!doc["fixed"].is_array()) reader.fail("$.fixed", "expected an array");
    for (size_t i = 0; i < doc["fixed"].size(); ++i) {
      const json& item = doc["fixed"][i];
      const std::string path = "$.fixed[" + std::to_string(i) + "]";
      if (!item.is_object()) reader.fail(path, "expected an object");
      reader.only_keys(item, path, {"id", "kind", "center", "size", "yaw"});
      FixedObstacle f;
      f.id = take_id(item, path);
      std::string kind = reader.string_at(item, "kind", path, false);
      if (kind.empty() || kind == "wall") {
        f.kind = FixedKind::kWall;
      } else if (kind == "rack") {
        f.kind = FixedKind::kRack;
      } else {
        reader.fail(path + ".kind", "\"" + kind + "\": expected \"wall\" or \"rack\"");
      }
      f.rect = reader.rect(item, path);
      scene.fixed.push_back(std::move(f));
    }
  }
  if (doc.contains("movable")) {
    if (!doc["movable"].is_array()) reader.fail("$.movable", "expected an array");
    for (size_t i = 0; i < doc["movable"].size(); ++i) {
      const json& item = doc["movable"][i];
      const std::string path = "$.movable[" + std::to_string(i) + "]";
      if (!item.is_object()) reader.fail(path, "expected an object");
      reader.only_keys(item, path, {"id", "class", "center", "size", "yaw", "on"});
      MovableObstacle m;
      m.id = take_id(item, path);
      std::string cls = reader.string_at(item, "class", path);
      if (cls == "light") {
        m.box_class = BoxClass::kLight;
      } else if (cls == "heavy") {
        m.box_class = BoxClass::kHeavy;
      } else {
        reader.fail(path + ".class", "\"" + cls + "\": expected \"light\" or \"heavy\"");
      }
      m.rect = reader.rect(item, path);
      m.on = reader.string_at(item, "on", path, false);
      scene.movable.push_back(std::move(m));
    }
  }
  const json& robot = reader.object(doc, "robot", "$");
  reader.only_keys(robot, "$.robot", {"pose", "footprint"});
  if (!robot.contains("pose") || !robot["pose"].is_array() || robot["pose"].size() != 3) {
    reader.fail("$.robot.pose", "expected [x, y, yaw] (metres, radians)");
  }
  scene.robot.position = {reader.number(robot["pose"][0], "$.robot.pose[0]"),
                          reader.number(robot["pose"][1], "$.robot.pose[1]")};
  scene.robot.yaw = reader.number(robot["pose"][2], "$.robot.pose[2]");
  if (robot.contains("footprint")) {
    scene.robot.footprint = reader.pair(robot, "footprint", "$.robot", true);
  }
  const json& goal = reader.object(doc, "goal", "$");
  reader.only_keys(goal, "$.goal", {"point", "region"});
  if (goal.contains("point") == goal.contains("region")) {
    reader.fail("$.goal", "expected exactly one of \"point\" and \"region\"");
  }
  if (goal.contains("point")) {
    scene.goal.point = reader.pair(goal, "point", "$.goal");
  } else {
    const json& region = reader.object(goal, "region", "$.goal");
    reader.only_keys(region, "$.goal.region", {"min", "max"});
    scene.goal.is_region = true;
    scene.goal.region_min = reader.pair(region, "min", "$.goal.region");
    scene.goal.region_max = reader.pair(region, "max", "$.goal.region");
    if (scene.goal.region_max.x <= scene.goal.region_min.x ||
        scene.goal.region_max.y <= scene.goal.region_min.y) {
      reader.fail("$.goal.region", "expected max > min on both axes");
    }
  }
  check_scene(reader, scene);
  return scene;
}

Scene load_scene(const std::string& path) { return parse_scene(read_file(path), path); }

bool is_scene_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream text;
  text << in.rdbuf();
  const std::string all = text.str();
  size_t start = all.find_first_not_of(" \t\r\n");
  if (start == std::string::npos || all[start] != '{') return false;
  // The format tag anywhere: a broken scene still goes to the scene reader, whose error names
  // the JSON path, rather than to the MazeNamo map reader.
  return all.find("\"flax-scene\"") != std::string::npos;
}

std::string scene_to_json(const Scene& scene) {
  nlohmann::ordered_json doc;  // the format tag first, as people write it
  doc["format"] = "flax-scene";
  doc["version"] = kSceneFormatVersion;
  if (!scene.name.empty()) doc["name"] = scene.name;
  doc["unit"] = scene.unit;
  doc["bounds"] = {{"min", {scene.bounds_min.x, scene.bounds_min.y}},
                   {"max", {scene.bounds_max.x, scene.bounds_max.y}}};
  doc["fixed"] = nlohmann::ordered_json::array();
  for (const FixedObstacle& f : scene.fixed) {
    doc["fixed"].push_back({{"id", f.id},
                            {"kind", f.kind == FixedKind::kRack ? "rack" : "wall"},
                            {"center", {f.rect.center.x, f.rect.center.y}},
                            {"size", {f.rect.size.x, f.rect.size.y}},
                            {"yaw", f.rect.yaw}});
  }
  doc["movable"] = nlohmann::ordered_json::array();
  for (const MovableObstacle& m : scene.movable) {
    nlohmann::ordered_json item = {{"id", m.id},
                                   {"class", m.box_class == BoxClass::kLight ? "light" : "heavy"},
                                   {"center", {m.rect.center.x, m.rect.center.y}},
                                   {"size", {m.rect.size.x, m.rect.size.y}},
                                   {"yaw", m.rect.yaw}};
    if (!m.on.empty()) item["on"] = m.on;
    doc["movable"].push_back(std::move(item));
  }
  doc["robot"] = {{"pose", {scene.robot.position.x, scene.robot.position.y, scene.robot.yaw}},
                  {"footprint", {scene.robot.footprint.x, scene.robot.footprint.y}}};
  if (scene.goal.is_region) {
    doc["goal"] = {{"region",
                    {{"min", {scene.goal.region_min.x, scene.goal.region_min.y}},
                     {"max", {scene.goal.region_max.x, scene.goal.region_max.y}}}}};
  } else {
    doc["goal"] = {{"point", {scene.goal.point.x, scene.goal.point.y}}};
  }
  return doc.dump(2) + "\n";
}

}  // namespace flax::scene
