// Cairo rendering of maps (PNG, SVG) and frames of a plan.
//
// The geometry here (insets of boxes, the robot's triangle) is mirrored by the canvas renderer
// of html_player.cpp, so a PNG frame and the player's picture of the same state agree.
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "flax/errors.hpp"
#include "flax/mazenamo.hpp"
#include "mazenamo/internal.hpp"

namespace flax::mazenamo {

namespace {

void set_color(cairo_t* cr, uint32_t rgb) {
  cairo_set_source_rgb(cr, ((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0,
                       (rgb & 0xff) / 255.0);
}

void fill_square(cairo_t* cr, double x, double y, double size, double inset, uint32_t rgb) {
  cairo_rectangle(cr, x + inset * size, y + inset * size, size * (1 - 2 * inset),
                  size * (1 - 2 * inset));
  set_color(cr, rgb);
  cairo_fill(cr);
}

void draw_map(cairo_t* cr, const Map& map, double px) {
  set_color(cr, colors::kFloor);
  cairo_paint(cr);
  for (int row = 0; row < map.size; ++row) {
    for (int col = 0; col < map.size; ++col) {
      double x = col * px, y = row * px;
      int cell = map.index(row, col);
      if (cell == map.goal) fill_square(cr, x, y, px, 0, colors::kGoal);
      switch (map.cells[cell]) {
        case Terrain::kFloor: break;
        case Terrain::kWall: fill_square(cr, x, y, px, 0, colors::kWall); break;
        case Terrain::kHeavy: fill_square(cr, x, y, px, kHeavyInset, colors::kHeavy); break;
        case Terrain::kLight: fill_square(cr, x, y, px, kLightInset, colors::kLight); break;
        case Terrain::kLightOnHeavy: {
          fill_square(cr, x, y, px, kHeavyInset, colors::kHeavy);
          double lift = kStackLift * px;
          // A dark rim under the light box reads as a shadow: it sits on the heavy one.
          fill_square(cr, x - lift + 0.04 * px, y - lift + 0.04 * px, px, kStackedLightInset,
                      0x000000);
          fill_square(cr, x - lift, y - lift, px, kStackedLightInset, colors::kLight);
          break;
        }
      }
    }
  }
  // Grid lines on top, one pixel, like MiniGrid's tiles.
  set_color(cr, colors::kGridLine);
  cairo_set_line_width(cr, 1.0);
  for (int i = 0; i <= map.size; ++i) {
    cairo_move_to(cr, i * px + 0.5, 0);
    cairo_line_to(cr, i * px + 0.5, map.size * px);
    cairo_move_to(cr, 0, i * px + 0.5);
    cairo_line_to(cr, map.size * px, i * px + 0.5);
  }
  cairo_stroke(cr);
}

// The robot: a triangle pointing right, rotated to its heading, and the box it carries.
void draw_robot(cairo_t* cr, const Map& map, double px) {
  double cx = (map.col(map.robot) + 0.5) * px, cy = (map.row(map.robot) + 0.5) * px;
  cairo_save(cr);
  cairo_translate(cr, cx, cy);
  cairo_rotate(cr, (static_cast<int>(map.heading) - 1) * M_PI / 2);
  cairo_move_to(cr, -0.38 * px, -0.31 * px);
  cairo_line_to(cr, 0.37 * px, 0);
  cairo_line_to(cr, -0.38 * px, 0.31 * px);
  cairo_close_path(cr);
  set_color(cr, colors::kRobot);
  cairo_fill(cr);
  cairo_restore(cr);
  if (map.holding_light) {
    // The carried box sits on the robot, outlined so it stands out against the red.
    double half = kHeldBoxHalf * px;
    cairo_rectangle(cr, cx - half, cy - half, 2 * half, 2 * half);
    set_color(cr, colors::kLight);
    cairo_fill_preserve(cr);
    set_color(cr, 0x000000);
    cairo_set_line_width(cr, std::max(1.0, px / 32));
    cairo_stroke(cr);
  }
}

uint32_t set_color_of(ObjectSet set) {
  switch (set) {
    case ObjectSet::kKept: return colors::kSetKept;
    case ObjectSet::kRoughPlan: return colors::kSetRoughPlan;
    case ObjectSet::kRule: return colors::kSetRule;
    case ObjectSet::kPruned: break;
  }
  return 0x808080;
}

// The square an object occupies in its cell: the floor, a box, or a stacked box.
void object_square(const ObjectMark& mark, const Map& map, double px, double* x, double* y,
                   double* side) {
  double cx = map.col(mark.cell) * px, cy = map.row(mark.cell) * px;
  double inset = 0.0;
  switch (mark.kind) {
    case ObjectMark::kCell: inset = 0.06; break;
    case ObjectMark::kObstacle:
      inset = map.cells[mark.cell] == Terrain::kLight ? kLightInset : kHeavyInset;
      break;
    case ObjectMark::kStacked:
      inset = kStackedLightInset;
      cx -= kStackLift * px;
      cy -= kStackLift * px;
      break;
  }
  *x = cx + inset * px;
  *y = cy + inset * px;
  *side = px * (1 - 2 * inset);
}

// Pruned objects washed out (cells first, so a pruned box on a kept cell still shows), kept
// ones framed in their set's colour.
void draw_marks(cairo_t* cr, const Map& map, const std::vector<ObjectMark>& marks, double px) {
  for (int pass = 0; pass < 2; ++pass) {
    for (const ObjectMark& mark : marks) {
      if ((mark.kind == ObjectMark::kCell) != (pass == 0)) continue;
      double x, y, side;
      object_square(mark, map, px, &x, &y, &side);
      if (mark.set == ObjectSet::kPruned) {
        if (mark.kind == ObjectMark::kCell) {
          cairo_rectangle(cr, map.col(mark.cell) * px + 1, map.row(mark.cell) * px + 1, px - 1,
                          px - 1);
        } else {
          cairo_rectangle(cr, x, y, side, side);
        }
        cairo_set_source_rgba(cr, 0.0, 0.0, 0.0, mark.kind == ObjectMark::kCell ? 0.55 : 0.6);
        cairo_fill(cr);
        continue;
      }
      const double width = std::max(1.5, px / (mark.kind == ObjectMark::kCell ? 14.0 : 10.0));
      cairo_rectangle(cr, x + width / 2, y + width / 2, side - width, side - width);
      set_color(cr, set_color_of(mark.set));
      cairo_set_line_width(cr, width);
      cairo_stroke(cr);
    }
  }
}

double legend_height(const RenderOptions& options) {
  return options.marks.empty() ? 0.0 : std::max(18.0, 0.9 * options.cell_pixels);
}

// Whole pixels, so that the maze below the title stays on the pixel grid (exact colours).
double band_height(const RenderOptions& options) {
  return std::floor(std::max(20.0, 0.8 * options.cell_pixels));
}

double title_height(const RenderOptions& options) {
  return options.title.empty() ? 0.0 : band_height(options);
}

// Two lines: the robot's path, the moved boxes.
double trace_legend_height(const RenderOptions& options) {
  return options.trace == nullptr ? 0.0
                                  : 2 * std::floor(std::max(16.0, 0.6 * options.cell_pixels));
}

// Selects a font size at most `size` at which `text` fits in `width`.
void fit_font(cairo_t* cr, const std::string& text, double size, double width) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  if (extents.x_advance > width && extents.x_advance > 0) {
    cairo_set_font_size(cr, std::max(6.0, size * width / extents.x_advance));
  }
}

void draw_title(cairo_t* cr, const std::string& title, double width, double height) {
  set_color(cr, 0xffffff);
  cairo_rectangle(cr, 0, 0, width, height);
  cairo_fill(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  fit_font(cr, title, height * 0.6, width - 8);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, title.c_str(), &extents);
  set_color(cr, 0x000000);
  cairo_move_to(cr, std::max(2.0, (width - extents.x_advance) / 2), height * 0.7);
  cairo_show_text(cr, title.c_str());
}

void cell_center(const Map& map, int cell, double px, double* x, double* y) {
  *x = (map.col(cell) + 0.5) * px;
  *y = (map.row(cell) + 0.5) * px;
}

// A line through cell centres (consecutive repeats and -1 entries skipped), optionally ending in
// an arrowhead; drawn twice, dark and wide under the colour, so it reads on any tile.
void draw_way(cairo_t* cr, const Map& map, const std::vector<int>& cells, double px,
              uint32_t rgb, double width, bool arrow) {
  std::vector<int> way;
  for (int cell : cells) {
    if (cell >= 0 && (way.empty() || way.back() != cell)) way.push_back(cell);
  }
  if (way.size() < 2) return;
  double x0, y0, x1, y1;
  cell_center(map, way[way.size() - 2], px, &x0, &y0);
  cell_center(map, way.back(), px, &x1, &y1);
  const double angle = std::atan2(y1 - y0, x1 - x0);
  const double head = std::max(5.0, 0.32 * px);
  // The line stops where the head starts, so the head's tip lies on the last cell's centre.
  const double end_x = x1 - std::cos(angle) * head * 0.8, end_y = y1 - std::sin(angle) * head * 0.8;
  for (int pass = 0; pass < 2; ++pass) {
    const double w = pass == 0 ? width + std::max(2.0, px / 16) : width;
    if (pass == 0) {
      cairo_set_source_rgba(cr, 0, 0, 0, 0.85);
    } else {
      set_color(cr, rgb);
    }
    cairo_set_line_width(cr, w);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    for (size_t i = 0; i < way.size(); ++i) {
      double x, y;
      cell_center(map, way[i], px, &x, &y);
      if (arrow && i + 1 == way.size()) x = end_x, y = end_y;
      if (i == 0) {
        cairo_move_to(cr, x, y);
      } else {
        cairo_line_to(cr, x, y);
      }
    }
    cairo_stroke(cr);
    if (arrow) {
      const double grow = pass == 0 ? std::max(1.5, px / 24) : 0.0;
      cairo_move_to(cr, x1 + std::cos(angle) * grow, y1 + std::sin(angle) * grow);
      cairo_line_to(cr, x1 - std::cos(angle - 0.45) * (head + grow),
                    y1 - std::sin(angle - 0.45) * (head + grow));
      cairo_line_to(cr, x1 - std::cos(angle + 0.45) * (head + grow),
                    y1 - std::sin(angle + 0.45) * (head + grow));
      cairo_close_path(cr);
      cairo_fill(cr);
    }
  }
}

// Where a box started: its square, dashed, in its colour.
void draw_ghost(cairo_t* cr, const Map& map, const PlanTrace::Box& box, double px) {
  const int cell = box.cells.front();
  const double inset = box.stacked.front() ? kStackedLightInset
                                           : (box.light ? kLightInset : kHeavyInset);
  double lift = box.stacked.front() ? kStackLift * px : 0.0;
  const double width = std::max(1.5, px / 14);
  const double x = map.col(cell) * px + inset * px - lift + width / 2;
  const double y = map.row(cell) * px + inset * px - lift + width / 2;
  const double side = px * (1 - 2 * inset) - width;
  const double dash = std::max(2.0, px / 10);
  cairo_set_dash(cr, &dash, 1, 0);
  cairo_set_line_width(cr, width);
  cairo_rectangle(cr, x, y, side, side);
  set_color(cr, box.light ? colors::kLight : colors::kHeavyMove);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}

// The robot's path (under it, from a ring on its start) and every moved box's way.
void draw_trace(cairo_t* cr, const Map& map, const PlanTrace& trace, double px) {
  draw_way(cr, map, trace.robot, px, colors::kPath, std::max(2.0, px / 9), false);
  double sx, sy;
  cell_center(map, trace.robot.front(), px, &sx, &sy);
  cairo_arc(cr, sx, sy, 0.22 * px, 0, 2 * M_PI);
  set_color(cr, colors::kPath);
  cairo_set_line_width(cr, std::max(2.0, px / 10));
  cairo_stroke(cr);
  for (const PlanTrace::Box& box : trace.boxes) {
    if (box.moved()) draw_ghost(cr, map, box, px);
  }
  for (const PlanTrace::Box& box : trace.boxes) {
    if (!box.moved()) continue;
    // A held box travels with the robot.
    std::vector<int> way = box.cells;
    for (size_t s = 0; s < way.size(); ++s) {
      if (way[s] < 0) way[s] = trace.robot[s];
    }
    draw_way(cr, map, way, px, box.light ? colors::kLight : colors::kHeavyMove,
             std::max(1.5, px / 14), true);
  }
}

// Under the maze, two lines: what the ring and the line, the dashed squares and the arrows mean.
void draw_trace_legend(cairo_t* cr, double top, double width, double height, int moved) {
  set_color(cr, 0xffffff);
  cairo_rectangle(cr, 0, top, width, height);
  cairo_fill(cr);
  const double row = height / 2, unit = row * 0.6, x = unit * 0.5;
  const std::string robot = "robot: where it started, the way it went";
  const std::string boxes = std::to_string(moved) + (moved == 1 ? " box" : " boxes") +
                            " moved: dashed where it stood, arrow to where it ended";
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  fit_font(cr, boxes, row * 0.6, width - x - unit * 3.2);
  // The robot: a ring and a line.
  double mid = top + row / 2;
  cairo_arc(cr, x + unit * 0.35, mid, unit * 0.35, 0, 2 * M_PI);
  set_color(cr, colors::kPath);
  cairo_set_line_width(cr, std::max(1.5, unit / 6));
  cairo_stroke(cr);
  cairo_move_to(cr, x + unit * 0.7, mid);
  cairo_line_to(cr, x + unit * 2.4, mid);
  cairo_set_line_width(cr, std::max(2.0, unit / 4));
  cairo_stroke(cr);
  set_color(cr, 0x000000);
  cairo_move_to(cr, x + unit * 2.8, mid + row * 0.2);
  cairo_show_text(cr, robot.c_str());
  // A moved box: a dashed square and an arrow.
  mid = top + row * 1.5;
  const double dash = std::max(2.0, unit / 5);
  cairo_set_dash(cr, &dash, 1, 0);
  cairo_rectangle(cr, x, mid - unit * 0.4, unit * 0.8, unit * 0.8);
  set_color(cr, colors::kLight);
  cairo_set_line_width(cr, std::max(1.5, unit / 6));
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_move_to(cr, x + unit * 1.0, mid);
  cairo_line_to(cr, x + unit * 1.9, mid);
  cairo_stroke(cr);
  cairo_move_to(cr, x + unit * 2.4, mid);
  cairo_line_to(cr, x + unit * 1.8, mid - unit * 0.35);
  cairo_line_to(cr, x + unit * 1.8, mid + unit * 0.35);
  cairo_close_path(cr);
  cairo_fill(cr);
  set_color(cr, 0x000000);
  cairo_move_to(cr, x + unit * 2.8, mid + row * 0.2);
  cairo_show_text(cr, boxes.c_str());
}

// The marks of a run's object sets are placed on the initial state; on a plan's final state a
// moved box's mark goes where the box ended (none while it is held).
std::vector<ObjectMark> marks_at_end(const std::vector<ObjectMark>& marks, const PlanTrace& trace) {
  std::vector<ObjectMark> moved;
  for (ObjectMark mark : marks) {
    if (mark.kind != ObjectMark::kCell) {
      const PlanTrace::Box* box = nullptr;
      for (const PlanTrace::Box& candidate : trace.boxes) {
        if (candidate.cells.front() == mark.cell &&
            candidate.stacked.front() == (mark.kind == ObjectMark::kStacked)) {
          box = &candidate;
        }
      }
      if (box != nullptr) {
        if (box->cells.back() < 0) continue;
        mark.cell = box->cells.back();
        mark.kind = box->stacked.back() ? ObjectMark::kStacked : ObjectMark::kObstacle;
      }
    }
    moved.push_back(mark);
  }
  return moved;
}

void draw_legend(cairo_t* cr, double top, double width, double height) {
  set_color(cr, 0xffffff);
  cairo_rectangle(cr, 0, top, width, height);
  cairo_fill(cr);
  struct Entry {
    const char* text;
    uint32_t color;
    bool pruned;
  };
  const Entry entries[] = {{"kept", colors::kSetKept, false},
                           {"rough plan", colors::kSetRoughPlan, false},
                           {"rule", colors::kSetRule, false},
                           {"pruned", 0x5a5a5a, true}};
  const double box = height * 0.5;
  const double slot = width / 4;
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, std::max(8.0, std::min(height * 0.45, slot / 9)));
  for (int i = 0; i < 4; ++i) {
    const double x = i * slot + box * 0.4, y = top + (height - box) / 2;
    cairo_rectangle(cr, x, y, box, box);
    set_color(cr, entries[i].color);
    if (entries[i].pruned) {
      cairo_fill(cr);
    } else {
      cairo_set_line_width(cr, std::max(1.5, box / 5));
      cairo_stroke(cr);
    }
    set_color(cr, 0x000000);
    cairo_move_to(cr, x + box * 1.4, top + height * 0.68);
    cairo_show_text(cr, entries[i].text);
  }
}

int moved_boxes(const PlanTrace& trace) {
  int moved = 0;
  for (const PlanTrace::Box& box : trace.boxes) moved += box.moved();
  return moved;
}

// The whole picture: the title, the maze, the plan's trace and the object sets over it, and
// their legends.
void draw_picture(cairo_t* cr, const Map& map, const RenderOptions& options) {
  const double px = options.cell_pixels;
  const double side = map.size * px;
  set_color(cr, 0xffffff);
  cairo_paint(cr);
  if (!options.title.empty()) draw_title(cr, options.title, side, title_height(options));
  cairo_save(cr);
  cairo_translate(cr, 0, title_height(options));
  cairo_rectangle(cr, 0, 0, side, side);
  cairo_clip(cr);
  draw_map(cr, map, px);
  if (!options.marks.empty()) {
    draw_marks(cr, map,
               options.trace != nullptr ? marks_at_end(options.marks, *options.trace)
                                        : options.marks,
               px);
  }
  if (options.trace != nullptr) draw_trace(cr, map, *options.trace, px);
  draw_robot(cr, map, px);
  cairo_restore(cr);
  double top = title_height(options) + side;
  if (options.trace != nullptr) {
    draw_trace_legend(cr, top, side, trace_legend_height(options), moved_boxes(*options.trace));
    top += trace_legend_height(options);
  }
  if (!options.marks.empty()) draw_legend(cr, top, side, legend_height(options));
}

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

int image_side(const Map& map, const RenderOptions& options) {
  if (options.cell_pixels < 4 || options.cell_pixels > 512) {
    throw FlaxError(ExitCode::kUsage, "cell size must be between 4 and 512 pixels");
  }
  return map.size * options.cell_pixels;
}

int image_height(const Map& map, const RenderOptions& options) {
  return image_side(map, options) +
         static_cast<int>(title_height(options) + trace_legend_height(options) +
                          legend_height(options));
}

Surface draw_image(const Map& map, const RenderOptions& options) {
  int side = image_side(map, options);
  Surface surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, side, image_height(map, options)));
  Context cr(cairo_create(surface.get()));
  draw_picture(cr.get(), map, options);
  cairo_surface_flush(surface.get());
  return surface;
}

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::string extension_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

PictureLayout picture_layout(const Map& map, const RenderOptions& options) {
  PictureLayout layout;
  layout.width = image_side(map, options);
  layout.height = image_height(map, options);
  layout.maze_top = static_cast<int>(title_height(options));
  layout.legend_top = layout.maze_top + layout.width;
  return layout;
}

bool PlanTrace::Box::moved() const {
  for (int cell : cells) {
    if (cell != cells.front()) return true;
  }
  return false;
}

PlanTrace trace_plan(const LiftedTask& task, const Plan& plan) {
  const std::vector<Map> maps = plan_states(task, plan);  // throws for an invalid plan
  const std::vector<std::vector<GroundAtom>> states = simulate(task, plan);
  const Map& start = maps.front();
  const auto o_at = task.domain->find_predicate("oat");
  const auto upon = task.domain->find_predicate("upon");
  const auto r_at = task.domain->find_predicate("rat");
  if (!o_at || !upon || !r_at) {
    throw FlaxError(ExitCode::kBadInput, "trace: not a MazeNamo task (no oAt, upon or rAt)");
  }
  auto cell_of = [&](ObjectId cell_object) {
    return std::stoi(task.object_names[cell_object].substr(1));
  };
  PlanTrace trace;
  std::vector<int> box_of(task.num_objects(), -1);
  for (const GroundAtom& atom : states.front()) {
    if (atom.predicate != *o_at) continue;
    const int cell = cell_of(atom.args[1]);
    if (start.cells[cell] == Terrain::kWall || start.cells[cell] == Terrain::kFloor) continue;
    bool on_heavy = false;
    for (const GroundAtom& other : states.front()) {
      if (other.predicate == *upon && other.args[0] == atom.args[0]) on_heavy = true;
    }
    PlanTrace::Box box;
    box.name = task.object_names[atom.args[0]];
    box.light = on_heavy || start.cells[cell] == Terrain::kLight;
    box_of[atom.args[0]] = static_cast<int>(trace.boxes.size());
    trace.boxes.push_back(std::move(box));
  }
  std::sort(trace.boxes.begin(), trace.boxes.end(), [&](const auto& a, const auto& b) {
    return *task.find_object(a.name) < *task.find_object(b.name);
  });
  for (size_t i = 0; i < trace.boxes.size(); ++i) {
    box_of[*task.find_object(trace.boxes[i].name)] = static_cast<int>(i);
  }
  for (size_t s = 0; s < states.size(); ++s) {
    trace.robot.push_back(maps[s].robot);
    for (PlanTrace::Box& box : trace.boxes) {
      box.cells.push_back(-1);
      box.stacked.push_back(false);
    }
    for (const GroundAtom& atom : states[s]) {
      if (atom.predicate != *o_at && atom.predicate != *upon) continue;
      const int box = box_of[atom.args[0]];
      if (box < 0) continue;
      if (atom.predicate == *o_at) trace.boxes[box].cells.back() = cell_of(atom.args[1]);
      if (atom.predicate == *upon) trace.boxes[box].stacked.back() = true;
    }
  }
  return trace;
}

std::string render_png(const Map& map, const RenderOptions& options) {
  check_map(map, "render");
  Surface surface = draw_image(map, options);
  std::string bytes;
  if (cairo_surface_write_to_png_stream(surface.get(), append_bytes, &bytes) !=
      CAIRO_STATUS_SUCCESS) {
    throw FlaxError(ExitCode::kInternal, "cairo could not encode the PNG");
  }
  return bytes;
}

void render_image(const Map& map, const std::string& path, const RenderOptions& options) {
  check_map(map, "render");
  std::string ext = extension_of(path);
  if (ext == ".png") {
    Surface surface = draw_image(map, options);
    if (cairo_surface_write_to_png(surface.get(), path.c_str()) != CAIRO_STATUS_SUCCESS) {
      throw FlaxError(ExitCode::kBadInput, path + ": cannot write the PNG file");
    }
  } else if (ext == ".svg") {
    int side = image_side(map, options);
    Surface surface(cairo_svg_surface_create(path.c_str(), side, image_height(map, options)));
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
      throw FlaxError(ExitCode::kBadInput, path + ": cannot write the SVG file");
    }
    {
      Context cr(cairo_create(surface.get()));
      draw_picture(cr.get(), map, options);
    }
    cairo_surface_finish(surface.get());
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
      throw FlaxError(ExitCode::kBadInput, path + ": cannot write the SVG file");
    }
  } else {
    throw FlaxError(ExitCode::kUsage,
                    path + ": unknown image format \"" + ext + "\", expected .png or .svg");
  }
}

std::vector<ObjectMark> object_marks(const LiftedTask& task,
                                     const std::vector<std::pair<std::string, ObjectSet>>& sets) {
  const Map map = map_from_task(task);
  std::vector<ObjectSet> set_of(task.num_objects(), ObjectSet::kPruned);
  for (const auto& [name, set] : sets) {
    const auto id = task.find_object(name);
    if (!id) throw FlaxError(ExitCode::kBadInput, "object set: the task has no object " + name);
    set_of[*id] = set;
  }
  const auto o_at = task.domain->find_predicate("oat");
  const auto upon = task.domain->find_predicate("upon");
  std::vector<ObjectMark> marks;
  std::vector<bool> stacked(task.num_objects(), false);
  if (upon) {
    for (const GroundAtom& atom : task.init) {
      if (atom.predicate == *upon) stacked[atom.args[0]] = true;
    }
  }
  for (int cell = 0; cell < map.size * map.size; ++cell) {
    char name[24];
    std::snprintf(name, sizeof name, "p%d", cell);  // (g++ 12 warns falsely on "p" + string)
    if (auto id = task.find_object(name)) {
      marks.push_back({cell, ObjectMark::kCell, set_of[*id]});
    }
  }
  if (o_at) {
    for (const GroundAtom& atom : task.init) {
      if (atom.predicate != *o_at) continue;
      const std::string& cell_name = task.object_names[atom.args[1]];
      const int cell = std::stoi(cell_name.substr(1));
      const Terrain terrain = map.cells[cell];
      if (terrain == Terrain::kWall || terrain == Terrain::kFloor) continue;  // walls stay plain
      marks.push_back({cell, stacked[atom.args[0]] ? ObjectMark::kStacked : ObjectMark::kObstacle,
                       set_of[atom.args[0]]});
    }
  }
  return marks;
}

std::vector<std::string> render_frames(const std::vector<Map>& states, const std::string& dir,
                                       const std::string& extension, const RenderOptions& options) {
  if (extension != "png" && extension != "svg") {
    throw FlaxError(ExitCode::kUsage, "frame format must be png or svg, got " + extension);
  }
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw FlaxError(ExitCode::kBadInput, dir + ": cannot create directory");
  std::vector<std::string> paths;
  for (size_t i = 0; i < states.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04zu.", i);
    std::string path = (std::filesystem::path(dir) / (name + extension)).string();
    render_image(states[i], path, options);
    paths.push_back(path);
  }
  return paths;
}

}  // namespace flax::mazenamo
