// Cairo rendering of maps (PNG, SVG) and frames of a plan.
//
// The geometry here (insets of boxes, the robot's triangle) is mirrored by the canvas renderer
// of html_player.cpp, so a PNG frame and the player's picture of the same state agree.
#include <cairo-svg.h>
#include <cairo.h>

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

  // The robot: a triangle pointing right, rotated to its heading.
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

// The whole picture: the maze, the object sets over it and their legend.
void draw_picture(cairo_t* cr, const Map& map, const RenderOptions& options) {
  const double px = options.cell_pixels;
  draw_map(cr, map, px);
  if (options.marks.empty()) return;
  draw_marks(cr, map, options.marks, px);
  draw_legend(cr, map.size * px, map.size * px, legend_height(options));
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

Surface draw_image(const Map& map, const RenderOptions& options) {
  int side = image_side(map, options);
  int height = side + static_cast<int>(legend_height(options));
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, side, height));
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
    Surface surface(cairo_svg_surface_create(path.c_str(), side,
                                             side + legend_height(options)));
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
