// The self-contained HTML plan player: the plan's states as embedded JSON and a small canvas
// renderer with render.cpp's colours and geometry. No external resources, so the file plays
// offline and from file:// URLs.
#include <algorithm>
#include <cstdio>
#include <string>
#include <unordered_map>

#include "flax/errors.hpp"
#include "flax/mazenamo.hpp"
#include "mazenamo/internal.hpp"
#include "base/markup.hpp"

namespace flax::mazenamo {

namespace {

// A JSON string literal that is also safe inside <script>: '<', '>' and '&' are escaped so that
// no "</script>" can end the block early.
void append_json_string(std::string* out, const std::string& text) {
  out->push_back('"');
  for (unsigned char c : text) {
    switch (c) {
      case '"': out->append("\\\""); break;
      case '\\': out->append("\\\\"); break;
      case '\n': out->append("\\n"); break;
      case '\t': out->append("\\t"); break;
      case '<': out->append("\\u003c"); break;
      case '>': out->append("\\u003e"); break;
      case '&': out->append("\\u0026"); break;
      default:
        if (c < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out->append(buffer);
        } else {
          out->push_back(static_cast<char>(c));
        }
    }
  }
  out->push_back('"');
}


char terrain_code(Terrain terrain) {
  switch (terrain) {
    case Terrain::kFloor: return '.';
    case Terrain::kWall: return '#';
    case Terrain::kHeavy: return 'H';
    case Terrain::kLight: return 'L';
    case Terrain::kLightOnHeavy: return 'X';
  }
  return '.';
}

std::string hex_color(uint32_t rgb) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%06x", rgb);
  return buffer;
}

// The page around the data. %CELL% etc. are filled in below; the canvas sits at the top-left
// corner (no margins) so a screenshot's pixel (x, y) is the maze's pixel (x, y).
constexpr const char* kPage = R"HTML(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>%TITLE%</title>
<style>
  html, body { margin: 0; padding: 0; background: #202020; color: #e0e0e0;
               font: 14px/1.4 sans-serif; }
  #maze { display: block; }
  #controls { padding: 8px; display: flex; gap: 6px; align-items: center; flex-wrap: wrap; }
  button { font: inherit; min-width: 2.5em; }
  #slider { flex: 1 1 200px; }
  #action { padding: 0 8px 8px; font-family: monospace; white-space: pre-wrap; }
  #overlay-controls { padding: 0 8px 8px; display: flex; gap: 6px; align-items: center;
                      flex-wrap: wrap; }
  #overlay-controls[hidden] { display: none; }
  .key { border: 3px solid; padding: 0 4px; }
  .key.pruned { border-color: #5a5a5a; background: #5a5a5a; }
</style>
</head>
<body>
<canvas id="maze"></canvas>
<div id="controls">
  <button id="first" title="first step (Home)">|&#x25C0;</button>
  <button id="back" title="step back (Left)">&#x25C0;</button>
  <button id="play" title="play / pause (Space)">play</button>
  <button id="forward" title="step forward (Right)">&#x25B6;</button>
  <button id="last" title="last step (End)">&#x25B6;|</button>
  <input id="slider" type="range" min="0" value="0" step="1">
  <span id="counter"></span>
</div>
<div id="overlay-controls" hidden>
  <label for="sets">object sets of</label>
  <select id="sets"></select>
  <span class="key" style="border-color:%KEPT%">kept</span>
  <span class="key" style="border-color:%ROUGH%">rough plan</span>
  <span class="key" style="border-color:%RULE%">rule</span>
  <span class="key pruned">pruned</span>
</div>
<div id="action"></div>
<script id="plan-data" type="application/json">%DATA%</script>
<script>
(function () {
  "use strict";
  var data = JSON.parse(document.getElementById("plan-data").textContent);
  var n = data.size, px = data.cell, last = data.states.length - 1;
  var C = data.colors;
  var canvas = document.getElementById("maze");
  canvas.width = n * px; canvas.height = n * px;
  var ctx = canvas.getContext("2d");
  var slider = document.getElementById("slider");
  var playButton = document.getElementById("play");
  slider.max = String(last);
  var step = 0, timer = null;

  function square(x, y, inset, color) {
    ctx.fillStyle = color;
    ctx.fillRect(x + inset * px, y + inset * px, px * (1 - 2 * inset), px * (1 - 2 * inset));
  }
  function draw(state) {
    ctx.fillStyle = C.floor;
    ctx.fillRect(0, 0, n * px, n * px);
    for (var row = 0; row < n; ++row) {
      for (var col = 0; col < n; ++col) {
        var cell = row * n + col, x = col * px, y = row * px, t = state.grid.charAt(cell);
        if (cell === data.goal) square(x, y, 0, C.goal);
        if (t === "#") square(x, y, 0, C.wall);
        else if (t === "H") square(x, y, %HEAVY%, C.heavy);
        else if (t === "L") square(x, y, %LIGHT%, C.light);
        else if (t === "X") {
          var lift = %LIFT% * px;
          square(x, y, %HEAVY%, C.heavy);
          square(x - lift + 0.04 * px, y - lift + 0.04 * px, %STACKED%, "#000000");
          square(x - lift, y - lift, %STACKED%, C.light);
        }
      }
    }
    ctx.strokeStyle = C.grid; ctx.lineWidth = 1;
    ctx.beginPath();
    for (var i = 0; i <= n; ++i) {
      ctx.moveTo(i * px + 0.5, 0); ctx.lineTo(i * px + 0.5, n * px);
      ctx.moveTo(0, i * px + 0.5); ctx.lineTo(n * px, i * px + 0.5);
    }
    ctx.stroke();
  }
  // Last, over any overlay: the robot and what it holds.
  function drawRobot(state) {
    var cx = (state.robot % n + 0.5) * px, cy = (Math.floor(state.robot / n) + 0.5) * px;
    ctx.save();
    ctx.translate(cx, cy);
    ctx.rotate((state.heading - 1) * Math.PI / 2);
    ctx.beginPath();
    ctx.moveTo(-0.38 * px, -0.31 * px); ctx.lineTo(0.37 * px, 0); ctx.lineTo(-0.38 * px, 0.31 * px);
    ctx.closePath();
    ctx.fillStyle = C.robot; ctx.fill();
    ctx.restore();
    if (state.holding) {
      var h = %HELD% * px;
      ctx.fillStyle = C.light; ctx.fillRect(cx - h, cy - h, 2 * h, 2 * h);
      ctx.strokeStyle = "#000000"; ctx.lineWidth = Math.max(1, px / 32);
      ctx.strokeRect(cx - h, cy - h, 2 * h, 2 * h);
    }
  }
  // The object sets of one attempt of the run (data.overlay), over the state on screen: pruned
  // cells and boxes washed out, kept ones framed in their set's colour; boxes where they stand
  // now. Mirrors render.cpp's draw_marks.
  var overlay = data.overlay || null, setIndex = overlay ? overlay.initial : 0;
  var setColor = { k: C.kept, r: C.rough, u: C.rule };
  function mark(x, y, side, code, width) {
    if (code === "p") {
      ctx.fillStyle = "rgba(0,0,0," + (width === null ? "0.55" : "0.6") + ")";
      ctx.fillRect(x, y, side, side);
      return;
    }
    var w = Math.max(1.5, px / (width === null ? 14 : 10));
    ctx.strokeStyle = setColor[code]; ctx.lineWidth = w;
    ctx.strokeRect(x + w / 2, y + w / 2, side - w, side - w);
  }
  function drawOverlay() {
    if (!overlay) return;
    var sets = overlay.steps[setIndex];
    for (var cell = 0; cell < n * n; ++cell) {
      var code = sets.cells.charAt(cell);
      if (code === "-") continue;
      var x = (cell % n) * px, y = Math.floor(cell / n) * px;
      if (code === "p") mark(x + 1, y + 1, px - 1, code, null);
      else mark(x + 0.06 * px, y + 0.06 * px, px * 0.88, code, null);
    }
    for (var b = 0; b < overlay.boxes.length; ++b) {
      var box = overlay.boxes[b], at = box.cells[step];
      if (at < 0) continue;
      var stacked = box.stacked.charAt(step) === "1";
      var inset = stacked ? %STACKED% : (box.light ? %LIGHT% : %HEAVY%);
      var lift = stacked ? %LIFT% * px : 0;
      mark((at % n) * px + inset * px - lift, Math.floor(at / n) * px + inset * px - lift,
           px * (1 - 2 * inset), sets.boxes.charAt(b), 1);
    }
  }
  function show(i) {
    step = Math.max(0, Math.min(last, i));
    draw(data.states[step]);
    drawOverlay();
    drawRobot(data.states[step]);
    slider.value = String(step);
    document.getElementById("counter").textContent = "step " + step + " / " + last;
    var text = step === 0 ? "initial state" : "after " + data.actions[step - 1];
    if (step < last) text += "\nnext: " + data.actions[step];
    else if (last > 0) text += "\nplan complete";
    document.getElementById("action").textContent = text;
  }
  function pause() {
    if (timer !== null) { clearInterval(timer); timer = null; }
    playButton.textContent = "play";
  }
  function play() {
    if (step >= last) show(0);
    playButton.textContent = "pause";
    timer = setInterval(function () {
      if (step >= last) pause(); else show(step + 1);
    }, 400);
  }
  function stepFromHash() {
    var match = /step=(\d+)/.exec(window.location.hash);
    return match ? parseInt(match[1], 10) : 0;
  }
  // #set=N (1-based) opens the sets of attempt N.
  function setFromHash() {
    var match = /set=(\d+)/.exec(window.location.hash);
    if (!overlay || !match) return;
    setIndex = Math.max(0, Math.min(overlay.steps.length - 1, parseInt(match[1], 10) - 1));
    document.getElementById("sets").value = String(setIndex);
  }
  if (overlay) {
    var select = document.getElementById("sets");
    for (var s = 0; s < overlay.steps.length; ++s) {
      var option = document.createElement("option");
      option.value = String(s);
      option.textContent = overlay.steps[s].label;
      select.appendChild(option);
    }
    select.value = String(setIndex);
    select.onchange = function () { setIndex = parseInt(select.value, 10); show(step); };
    document.getElementById("overlay-controls").hidden = false;
  }
  playButton.onclick = function () { if (timer === null) play(); else pause(); };
  document.getElementById("first").onclick = function () { pause(); show(0); };
  document.getElementById("last").onclick = function () { pause(); show(last); };
  document.getElementById("back").onclick = function () { pause(); show(step - 1); };
  document.getElementById("forward").onclick = function () { pause(); show(step + 1); };
  slider.oninput = function () { pause(); show(parseInt(slider.value, 10)); };
  document.addEventListener("keydown", function (e) {
    if (e.key === " ") { e.preventDefault(); playButton.onclick(); }
    else if (e.key === "ArrowLeft") { pause(); show(step - 1); }
    else if (e.key === "ArrowRight") { pause(); show(step + 1); }
    else if (e.key === "Home") { pause(); show(0); }
    else if (e.key === "End") { pause(); show(last); }
  });
  window.addEventListener("hashchange", function () {
    pause(); setFromHash(); show(stepFromHash());
  });
  setFromHash();
  show(stepFromHash());
})();
</script>
</body>
</html>
)HTML";

char set_code(ObjectSet set) {
  switch (set) {
    case ObjectSet::kKept: return 'k';
    case ObjectSet::kRoughPlan: return 'r';
    case ObjectSet::kRule: return 'u';
    case ObjectSet::kPruned: break;
  }
  return 'p';
}

// "overlay": the movable boxes' positions per state (from the trace) and, per attempt, a set
// code per cell (every cell p{k} of a MazeNamo task is an object) and per box.
void append_overlay(std::string* data, const Map& first, size_t num_states,
                    const RenderOptions& options) {
  if (options.trace == nullptr || options.trace->robot.size() != num_states) {
    throw FlaxError(ExitCode::kInternal, "render_html: an overlay needs the plan's trace");
  }
  const PlanTrace& trace = *options.trace;
  const int cells = first.size * first.size;
  std::unordered_map<std::string, int> box_index;
  for (size_t b = 0; b < trace.boxes.size(); ++b) {
    box_index[trace.boxes[b].name] = static_cast<int>(b);
  }
  const int initial =
      std::clamp(options.overlay_step, 0, static_cast<int>(options.overlay.size()) - 1);
  *data += ",\"overlay\":{\"initial\":" + std::to_string(initial) + ",\"boxes\":[";
  for (size_t b = 0; b < trace.boxes.size(); ++b) {
    const PlanTrace::Box& box = trace.boxes[b];
    if (b > 0) *data += ',';
    *data += "{\"light\":" + std::string(box.light ? "true" : "false") + ",\"cells\":[";
    for (size_t s = 0; s < box.cells.size(); ++s) {
      if (s > 0) *data += ',';
      *data += std::to_string(box.cells[s]);
    }
    *data += "],\"stacked\":\"";
    for (bool stacked : box.stacked) *data += stacked ? '1' : '0';
    *data += "\"}";
  }
  *data += "],\"steps\":[";
  for (size_t i = 0; i < options.overlay.size(); ++i) {
    const OverlayStep& step = options.overlay[i];
    std::string cell_codes(static_cast<size_t>(cells), 'p');
    std::string box_codes(trace.boxes.size(), 'p');
    for (const auto& [name, set] : step.objects) {
      if (auto it = box_index.find(name); it != box_index.end()) {
        box_codes[static_cast<size_t>(it->second)] = set_code(set);
      } else if (name.size() > 1 && name[0] == 'p' &&
                 name.find_first_not_of("0123456789", 1) == std::string::npos) {
        const int cell = std::stoi(name.substr(1));
        if (cell < cells) cell_codes[static_cast<size_t>(cell)] = set_code(set);
      }
    }
    if (i > 0) *data += ',';
    *data += "{\"label\":";
    append_json_string(data, step.label);
    *data += ",\"cells\":\"" + cell_codes + "\",\"boxes\":\"" + box_codes + "\"}";
  }
  *data += "]}";
}

void replace_all(std::string* text, const std::string& key, const std::string& value) {
  for (size_t pos = text->find(key); pos != std::string::npos;
       pos = text->find(key, pos + value.size())) {
    text->replace(pos, key.size(), value);
  }
}

}  // namespace

std::string render_html(const std::vector<Map>& states, const std::vector<std::string>& actions,
                        const std::string& title, const RenderOptions& options) {
  if (states.empty()) throw FlaxError(ExitCode::kInternal, "render_html: no states");
  if (actions.size() + 1 != states.size() && !(actions.empty() && states.size() == 1)) {
    throw FlaxError(ExitCode::kInternal, "render_html: expected one action per transition");
  }
  const Map& first = states[0];
  for (const Map& state : states) {
    check_map(state, "render_html");
    if (state.size != first.size || state.goal != first.goal) {
      throw FlaxError(ExitCode::kInternal, "render_html: states of different mazes");
    }
  }
  std::string data;
  const size_t cells = first.cells.size();
  data.reserve(states.size() * (cells + 64) + actions.size() * 48 + 256);
  data += "{\"size\":" + std::to_string(first.size) + ",\"cell\":" +
          std::to_string(options.cell_pixels) + ",\"goal\":" + std::to_string(first.goal);
  data += ",\"colors\":{\"floor\":\"" + hex_color(colors::kFloor) + "\",\"grid\":\"" +
          hex_color(colors::kGridLine) + "\",\"wall\":\"" + hex_color(colors::kWall) +
          "\",\"heavy\":\"" + hex_color(colors::kHeavy) + "\",\"light\":\"" +
          hex_color(colors::kLight) + "\",\"goal\":\"" + hex_color(colors::kGoal) +
          "\",\"robot\":\"" + hex_color(colors::kRobot) + "\",\"kept\":\"" +
          hex_color(colors::kSetKept) + "\",\"rough\":\"" + hex_color(colors::kSetRoughPlan) +
          "\",\"rule\":\"" + hex_color(colors::kSetRule) + "\"}";
  data += ",\"states\":[";
  for (size_t i = 0; i < states.size(); ++i) {
    const Map& state = states[i];
    if (i > 0) data += ',';
    data += "{\"grid\":\"";
    for (Terrain t : state.cells) data += terrain_code(t);
    data += "\",\"robot\":" + std::to_string(state.robot) +
            ",\"heading\":" + std::to_string(static_cast<int>(state.heading)) +
            ",\"holding\":" + (state.holding_light ? "1" : "0") + "}";
  }
  data += "],\"actions\":[";
  for (size_t i = 0; i < actions.size(); ++i) {
    if (i > 0) data += ',';
    append_json_string(&data, actions[i]);
  }
  data += "]";
  if (!options.overlay.empty()) append_overlay(&data, first, states.size(), options);
  data += "}";

  std::string page = kPage;
  replace_all(&page, "%TITLE%", markup_escape(title));
  replace_all(&page, "%HEAVY%", std::to_string(kHeavyInset));
  replace_all(&page, "%LIGHT%", std::to_string(kLightInset));
  replace_all(&page, "%STACKED%", std::to_string(kStackedLightInset));
  replace_all(&page, "%LIFT%", std::to_string(kStackLift));
  replace_all(&page, "%HELD%", std::to_string(kHeldBoxHalf));
  replace_all(&page, "%KEPT%", hex_color(colors::kSetKept));
  replace_all(&page, "%ROUGH%", hex_color(colors::kSetRoughPlan));
  replace_all(&page, "%RULE%", hex_color(colors::kSetRule));
  replace_all(&page, "%DATA%", data);  // last: the data may contain any of the keys above
  return page;
}

}  // namespace flax::mazenamo
