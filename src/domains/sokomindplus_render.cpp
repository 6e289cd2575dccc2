// SokomindPlus pictures: an SVG of one grid and an HTML player of a plan (flax/domains.hpp).
// SVG needs no library and scales in any browser; the player embeds one SVG per state.
#include <fmt/format.h>

#include <string>
#include <vector>

#include "flax/domains.hpp"
#include "base/markup.hpp"

namespace flax::domains {

namespace {

// Distinct hues for goal boxes; clutter is grey so that the boxes that matter stand out.
constexpr const char* kGoalColours[] = {"#e6550d", "#3182bd", "#31a354", "#756bb1",
                                        "#d6616b", "#e7ba52", "#17becf", "#8c564b"};
constexpr const char* kClutter = "#9e9e9e";
constexpr const char* kWall = "#37474f";
constexpr const char* kFloor = "#fafafa";
constexpr const char* kRobot = "#212121";


}  // namespace

std::string render_sokomindplus_svg(const SokoGrid& grid, int cell_pixels) {
  const int n = grid.size;
  const int s = cell_pixels;
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{0}\" viewBox=\"0 0 {0} "
      "{0}\">\n<rect width=\"{0}\" height=\"{0}\" fill=\"{1}\"/>\n",
      n * s, kFloor);
  for (int cell = 0; cell < n * n; ++cell) {
    const int x = (cell % n) * s, y = (cell / n) * s;
    if (grid.wall[cell]) {
      out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>\n", x, y,
                         s, s, kWall);
    } else {
      out += fmt::format(
          "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" "
          "stroke=\"#e0e0e0\"/>\n",
          x, y, s, s);
    }
  }
  // Goal cells under the boxes: a ring in the colour of the box that must reach them.
  int goal_index = 0;
  for (size_t b = 0; b < grid.boxes.size(); ++b) {
    if (grid.goal_cell[b] < 0) continue;
    const int cell = grid.goal_cell[b];
    const char* colour = kGoalColours[goal_index++ % 8];
    out += fmt::format(
        "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"none\" stroke=\"{}\" "
        "stroke-width=\"{}\"><title>goal of b{}</title></circle>\n",
        (cell % n) * s + s / 2, (cell / n) * s + s / 2, s * 0.38, colour, std::max(2, s / 10), b);
  }
  goal_index = 0;
  for (size_t b = 0; b < grid.boxes.size(); ++b) {
    const int cell = grid.boxes[b];
    if (cell < 0) continue;
    const bool goal = grid.goal_cell[b] >= 0;
    const char* colour = goal ? kGoalColours[goal_index++ % 8] : kClutter;
    const int inset = std::max(2, s / 8);
    out += fmt::format(
        "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" rx=\"{}\" fill=\"{}\" "
        "stroke=\"#424242\"><title>b{}{}</title></rect>\n",
        (cell % n) * s + inset, (cell / n) * s + inset, s - 2 * inset, s - 2 * inset, inset / 2,
        colour, b, goal ? " (goal box)" : " (clutter)");
    if (goal && cell == grid.goal_cell[b]) {
      out += fmt::format(
          "<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"middle\" "
          "fill=\"white\">&#10003;</text>\n",
          (cell % n) * s + s / 2, (cell / n) * s + s * 2 / 3, s / 2);
    }
  }
  if (grid.robot >= 0) {
    out += fmt::format(
        "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\"><title>robot r</title>"
        "</circle>\n",
        (grid.robot % n) * s + s / 2, (grid.robot / n) * s + s / 2, s * 0.3, kRobot);
  }
  out += "</svg>\n";
  return out;
}

std::string render_sokomindplus_html(const std::vector<SokoGrid>& states,
                                     const std::vector<std::string>& actions,
                                     const std::string& title) {
  std::string frames;
  for (size_t i = 0; i < states.size(); ++i) {
    frames += fmt::format("<div class=\"frame\" id=\"f{}\"{}>\n{}</div>\n", i,
                          i == 0 ? "" : " hidden", render_sokomindplus_svg(states[i]));
  }
  std::string steps = "<li>(initial state)</li>\n";
  for (const std::string& action : actions) steps += "<li>" + markup_escape(action) + "</li>\n";
  return fmt::format(R"(<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>{0}</title>
<style>
body {{ font-family: sans-serif; margin: 1em; }}
#stage {{ display: flex; gap: 1.5em; align-items: flex-start; }}
ol {{ max-height: 70vh; overflow-y: auto; font-family: monospace; margin: 0; }}
li.now {{ background: #fff3c4; }}
.legend span {{ display: inline-block; width: 1em; height: 1em; vertical-align: middle; }}
</style></head><body>
<h1>{0}</h1>
<p class="legend"><span style="background:{3}"></span> wall &nbsp;
<span style="background:{4}"></span> goal box (ring: its goal cell) &nbsp;
<span style="background:{5}"></span> clutter box &nbsp;
<span style="background:{6};border-radius:50%"></span> robot</p>
<p><button id="first">|&lt;</button> <button id="prev">&lt;</button>
<button id="play">play</button> <button id="next">&gt;</button> <button id="last">&gt;|</button>
<input id="slider" type="range" min="0" max="{2}" value="0"> <span id="label"></span></p>
<div id="stage"><div>
{1}</div><ol start="0">
{7}</ol></div>
<script>
const count = {2} + 1;
let now = 0, timer = null;
const items = document.querySelectorAll('ol li');
function show(i) {{
  now = Math.max(0, Math.min(count - 1, i));
  document.querySelectorAll('.frame').forEach((f, k) => f.hidden = k !== now);
  items.forEach((li, k) => li.className = k === now ? 'now' : '');
  document.getElementById('slider').value = now;
  document.getElementById('label').textContent = 'step ' + now + ' of ' + (count - 1);
}}
document.getElementById('first').onclick = () => show(0);
document.getElementById('prev').onclick = () => show(now - 1);
document.getElementById('next').onclick = () => show(now + 1);
document.getElementById('last').onclick = () => show(count - 1);
document.getElementById('slider').oninput = e => show(+e.target.value);
document.getElementById('play').onclick = () => {{
  if (timer) {{ clearInterval(timer); timer = null; return; }}
  if (now === count - 1) show(0);
  timer = setInterval(() => {{ if (now === count - 1) {{ clearInterval(timer); timer = null; }}
                               else show(now + 1); }}, 300);
}};
document.addEventListener('keydown', e => {{
  if (e.key === 'ArrowRight') show(now + 1);
  if (e.key === 'ArrowLeft') show(now - 1);
}});
show(0);
</script></body></html>
)",
                     markup_escape(title), frames, states.size() - 1, kWall, kGoalColours[0], kClutter,
                     kRobot, steps);
}

}  // namespace flax::domains
