// The HTML skill player: one self-contained page (no external resources) that draws the scene to
// scale on a canvas, with the positions and the adjacency graph, and plays the skills: the robot
// moves, turns, pushes, lifts and places boxes frame by frame, the current skill written out.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "flax/scene.hpp"
#include "scene/internal.hpp"
#include "base/markup.hpp"

namespace flax::scene {

namespace {

// JSON that is also safe inside <script>: no "</script>" can close the block early.
std::string script_json(const nlohmann::json& value) {
  std::string text = value.dump();
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<') {
      out += "\\u003c";
    } else if (c == '>') {
      out += "\\u003e";
    } else if (c == '&') {
      out += "\\u0026";
    } else {
      out += c;
    }
  }
  return out;
}


nlohmann::json corners(const Rect& rect) {
  nlohmann::json out = nlohmann::json::array();
  for (Vec2 p : rect.corners()) out.push_back({p.x, p.y});
  return out;
}

const char* kPlayerScript = R"JS(
const D = JSON.parse(document.getElementById('data').textContent);
const cv = document.getElementById('view'), cx = cv.getContext('2d');
const S = D.scale, M = 12;
cv.width = Math.ceil(2 * M + (D.hi[0] - D.lo[0]) * S);
cv.height = Math.ceil(2 * M + (D.hi[1] - D.lo[1]) * S);
const X = x => M + (x - D.lo[0]) * S, Y = y => M + (D.hi[1] - y) * S;
const hex = c => '#' + c.toString(16).padStart(6, '0');
function poly(pts, fill, stroke, dash) {
  cx.beginPath(); cx.moveTo(X(pts[0][0]), Y(pts[0][1]));
  for (let i = 1; i < pts.length; i++) cx.lineTo(X(pts[i][0]), Y(pts[i][1]));
  cx.closePath(); if (fill) { cx.fillStyle = fill; cx.fill(); }
  if (stroke) { cx.setLineDash(dash || []); cx.strokeStyle = stroke; cx.lineWidth = 1; cx.stroke();
    cx.setLineDash([]); }
}
function boxAt(b, c, alpha) {
  const dx = c[0] - b.center[0], dy = c[1] - b.center[1];
  cx.globalAlpha = alpha;
  poly(b.corners.map(p => [p[0] + dx, p[1] + dy]), hex(b.light ? D.colors.light : D.colors.heavy),
       '#000000');
  cx.globalAlpha = 1;
}
function draw(k) {
  const F = D.frames[k];
  cx.fillStyle = '#ffffff'; cx.fillRect(0, 0, cv.width, cv.height);
  poly([[D.lo[0], D.lo[1]], [D.hi[0], D.lo[1]], [D.hi[0], D.hi[1]], [D.lo[0], D.hi[1]]],
       hex(D.colors.floor), '#000000');
  cx.beginPath(); cx.arc(X(D.goal[0]), Y(D.goal[1]), D.radius * S, 0, 2 * Math.PI);
  cx.fillStyle = hex(D.colors.goal); cx.globalAlpha = 0.45; cx.fill(); cx.globalAlpha = 1;
  for (const f of D.fixed) poly(f.corners, hex(f.rack ? D.colors.rack : D.colors.wall), '#000000');
  cx.strokeStyle = hex(D.colors.edge); cx.lineWidth = 1; cx.beginPath();
  for (const e of D.edges) { cx.moveTo(X(e[0]), Y(e[1])); cx.lineTo(X(e[2]), Y(e[3])); }
  cx.stroke();
  for (const p of D.stones) {
    cx.beginPath(); cx.arc(X(p[0]), Y(p[1]), D.radius * S * 0.96, 0, 2 * Math.PI);
    cx.strokeStyle = hex(D.colors.stone); cx.stroke();
  }
  for (const p of D.obstaclePositions) {
    cx.beginPath(); cx.arc(X(p[0]), Y(p[1]), Math.max(2, D.radius * S * 0.15), 0, 2 * Math.PI);
    cx.fillStyle = hex(D.colors.obstaclePosition); cx.fill();
  }
  // Bases first, then the boxes on them; a held box rides on the robot.
  const order = D.boxes.map((b, i) => i).sort(
      (a, b) => D.boxes[a].stackLevel - D.boxes[b].stackLevel);
  for (const i of order) if (!F.held[i]) boxAt(D.boxes[i], F.boxes[i], 1);
  const a = F.yaw, c = Math.cos(a), s = Math.sin(a), L = D.footprint[0] / 2, W = D.footprint[1] / 2;
  const r = F.robot, body = [[-L, -W], [L, -W], [L, W], [-L, W]].map(
      q => [r[0] + c * q[0] - s * q[1], r[1] + s * q[0] + c * q[1]]);
  cx.globalAlpha = 0.85; poly(body, hex(D.colors.robot)); cx.globalAlpha = 1;
  cx.beginPath(); cx.moveTo(X(r[0]), Y(r[1])); cx.lineTo(X(r[0] + c * L), Y(r[1] + s * L));
  cx.strokeStyle = '#ffffff'; cx.lineWidth = 2; cx.stroke(); cx.lineWidth = 1;
  for (let i = 0; i < D.boxes.length; i++) if (F.held[i]) boxAt(D.boxes[i], r, 0.9);
  const label = k === 0 ? 'start' : (k + '/' + (D.frames.length - 1) + ': ' + D.actions[k - 1]);
  document.getElementById('step').textContent = label;
  document.getElementById('slider').value = k;
  document.body.dataset.step = k;
}
let k = 0, timer = null;
const slider = document.getElementById('slider');
slider.max = D.frames.length - 1;
function go(n) { k = Math.max(0, Math.min(D.frames.length - 1, n)); draw(k); }
document.getElementById('prev').onclick = () => go(k - 1);
document.getElementById('next').onclick = () => go(k + 1);
slider.oninput = () => go(+slider.value);
document.getElementById('play').onclick = () => {
  if (timer) { clearInterval(timer); timer = null; return; }
  if (k === D.frames.length - 1) go(0);
  timer = setInterval(() => { if (k >= D.frames.length - 1) { clearInterval(timer); timer = null; }
    else go(k + 1); }, 400);
};
const m = /step=(\d+)/.exec(location.hash);
go(m ? +m[1] : 0);
document.body.dataset.ready = 'yes';
)JS";

}  // namespace

std::string render_scene_html(const Scene& scene, const std::string& skills_file,
                              const std::string& title, double pixels_per_unit, uint64_t seed) {
  std::optional<SkillTrace> trace;
  if (!skills_file.empty()) {
    trace = load_skill_trace(scene, skills_file);
    seed = trace->seed;
  }
  const Abstraction a = abstract_scene(scene, seed);
  nlohmann::json d;
  d["scale"] = pixels_per_unit / scene.unit;
  d["lo"] = {scene.bounds_min.x, scene.bounds_min.y};
  d["hi"] = {scene.bounds_max.x, scene.bounds_max.y};
  d["radius"] = a.radius;
  d["goal"] = {a.positions[a.goal_position].at.x, a.positions[a.goal_position].at.y};
  d["footprint"] = {scene.robot.footprint.x, scene.robot.footprint.y};
  d["colors"] = {{"floor", colors::kFloor}, {"wall", colors::kWall},
                 {"rack", colors::kRack},   {"light", colors::kLight},
                 {"heavy", colors::kHeavy}, {"robot", colors::kRobot},
                 {"goal", colors::kGoal},   {"edge", colors::kEdge},
                 {"stone", colors::kStone}, {"obstaclePosition", colors::kObstaclePosition}};
  d["fixed"] = nlohmann::json::array();
  for (const FixedObstacle& f : scene.fixed) {
    d["fixed"].push_back({{"corners", corners(f.rect)}, {"rack", f.kind == FixedKind::kRack}});
  }
  d["boxes"] = nlohmann::json::array();
  for (const MovableObstacle& m : scene.movable) {
    d["boxes"].push_back({{"id", m.id},
                          {"corners", corners(m.rect)},
                          {"center", {m.rect.center.x, m.rect.center.y}},
                          {"light", m.box_class == BoxClass::kLight},
                          {"stackLevel", m.on.empty() ? 0 : 1}});
  }
  d["edges"] = nlohmann::json::array();
  for (const Edge& e : a.edges) {
    if (e.from > e.to) continue;
    const Vec2 p = a.positions[e.from].at, q = a.positions[e.to].at;
    d["edges"].push_back({p.x, p.y, q.x, q.y});
  }
  d["stones"] = nlohmann::json::array();
  d["obstaclePositions"] = nlohmann::json::array();
  for (const Position& p : a.positions) {
    if (p.kind == PositionKind::kSteppingStone) d["stones"].push_back({p.at.x, p.at.y});
    if (p.kind == PositionKind::kObstacle) d["obstaclePositions"].push_back({p.at.x, p.at.y});
  }
  d["frames"] = nlohmann::json::array();
  d["actions"] = nlohmann::json::array();
  auto add_frame = [&](const SkillTrace::Frame& f) {
    nlohmann::json boxes = nlohmann::json::array();
    for (Vec2 b : f.boxes) boxes.push_back({b.x, b.y});
    d["frames"].push_back(
        {{"robot", {f.robot.x, f.robot.y}}, {"yaw", f.yaw}, {"boxes", boxes}, {"held", f.held}});
  };
  if (trace) {
    for (const auto& f : trace->frames) add_frame(f);
    for (const auto& s : trace->actions) d["actions"].push_back(s);
  } else {
    SkillTrace::Frame f;
    f.robot = scene.robot.position;
    f.yaw = scene.robot.yaw;
    for (const MovableObstacle& m : scene.movable) {
      f.boxes.push_back(m.rect.center);
      f.held.push_back(false);
    }
    add_frame(f);
  }
  std::string page;
  page += "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + markup_escape(title) +
          "</title>\n<style>body{font-family:sans-serif;margin:12px}#step{font-family:monospace;"
          "margin:6px 0}canvas{border:1px solid #ccc}</style></head><body>\n";
  page += "<h3>" + markup_escape(title) + "</h3>\n";
  page +=
      "<div><button id=\"play\">play/pause</button> <button id=\"prev\">&lt;</button> "
      "<button id=\"next\">&gt;</button> <input id=\"slider\" type=\"range\" min=\"0\" "
      "value=\"0\" style=\"width:320px\"></div>\n<div id=\"step\"></div>\n"
      "<canvas id=\"view\"></canvas>\n";
  page += "<script type=\"application/json\" id=\"data\">" + script_json(d) + "</script>\n";
  page += "<script>" + std::string(kPlayerScript) + "</script>\n</body></html>\n";
  return page;
}

void render_scene_file(const std::string& scene_path, const std::string& skills_path,
                       const std::string& out_path, double pixels_per_unit) {
  if (out_path.empty()) {
    throw FlaxError(ExitCode::kUsage, "a scene is drawn to --out FILE (.png, .svg or .html)");
  }
  const Scene scene = load_scene(scene_path);
  std::string ext = std::filesystem::path(out_path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".html" || ext == ".htm") {
    const std::string page = render_scene_html(
        scene, skills_path, std::filesystem::path(scene_path).filename().string(), pixels_per_unit);
    std::ofstream out(out_path, std::ios::binary | std::ios::trunc);
    out << page;
    out.flush();
    if (!out) throw FlaxError(ExitCode::kBadInput, out_path + ": cannot write file");
    return;
  }
  SceneRenderOptions options;
  options.pixels_per_unit = pixels_per_unit;
  render_scene(scene, skills_path, out_path, options);
}

}  // namespace flax::scene
