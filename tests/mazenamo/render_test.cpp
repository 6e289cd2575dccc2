#include <cairo.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cstring>
#include <set>
#include <sstream>
#include <unistd.h>

#include "flax/errors.hpp"
#include "flax/mazenamo.hpp"
#include "flax/pddl.hpp"
#include "flax/plan.hpp"

namespace flax::mazenamo {
namespace {

namespace fs = std::filesystem;

const std::string kExamples = std::string(FLAX_SOURCE_DIR) + "/data/examples/";

struct PngReader {
  const std::string* bytes;
  size_t offset = 0;
};

cairo_status_t read_png_bytes(void* closure, unsigned char* data, unsigned int length) {
  auto* reader = static_cast<PngReader*>(closure);
  if (reader->offset + length > reader->bytes->size()) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, reader->bytes->data() + reader->offset, length);
  reader->offset += length;
  return CAIRO_STATUS_SUCCESS;
}

// A decoded PNG; pixel() returns 0xRRGGBB.
class Image {
 public:
  explicit Image(const std::string& png) {
    PngReader reader{&png};
    surface_ = cairo_image_surface_create_from_png_stream(read_png_bytes, &reader);
  }
  ~Image() { cairo_surface_destroy(surface_); }
  bool ok() const { return cairo_surface_status(surface_) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(surface_); }
  int height() const { return cairo_image_surface_get_height(surface_); }
  uint32_t pixel(int x, int y) const {
    const unsigned char* row =
        cairo_image_surface_get_data(surface_) + y * cairo_image_surface_get_stride(surface_);
    uint32_t argb;
    std::memcpy(&argb, row + 4 * x, 4);
    return argb & 0xffffff;
  }

 private:
  cairo_surface_t* surface_;
};

// The colour at a point of a cell, given in fractions of the cell.
uint32_t at_cell(const Image& image, int px, int row, int col, double fx = 0.5, double fy = 0.5) {
  return image.pixel(static_cast<int>((col + fx) * px), static_cast<int>((row + fy) * px));
}

TEST(Render, PngShowsEveryTerrainInMiniGridColours) {
  Map map = parse_map_text(
      "######\n"
      "#>.X.#\n"
      "#.HL.#\n"
      "#..h.#\n"
      "#....#\n"
      "######\n",
      "m");
  std::string png = render_png(map, {.cell_pixels = 20, .marks = {}});
  Image image(png);
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image.width(), 120);
  EXPECT_EQ(image.height(), 120);
  EXPECT_EQ(at_cell(image, 20, 0, 0), colors::kWall);
  EXPECT_EQ(at_cell(image, 20, 1, 2), colors::kFloor);
  EXPECT_EQ(at_cell(image, 20, 2, 2), colors::kHeavy);
  EXPECT_EQ(at_cell(image, 20, 2, 3), colors::kLight);
  // The light box on top of the heavy one: yellow in the middle, blue rim at the bottom right.
  EXPECT_EQ(at_cell(image, 20, 1, 3), colors::kLight);
  EXPECT_EQ(at_cell(image, 20, 1, 3, 0.8, 0.8), colors::kHeavy);
  // The goal under a heavy box: green around the blue box.
  EXPECT_EQ(at_cell(image, 20, 3, 3), colors::kHeavy);
  EXPECT_EQ(at_cell(image, 20, 3, 3, 0.06, 0.5), colors::kGoal);
  // The robot faces right: red at the centre and near the right tip, black near the left corners.
  EXPECT_EQ(at_cell(image, 20, 1, 1), colors::kRobot);
  EXPECT_EQ(at_cell(image, 20, 1, 1, 0.7, 0.5), colors::kRobot);
  EXPECT_EQ(at_cell(image, 20, 1, 1, 0.8, 0.15), colors::kFloor);
  // Turned up, the tip is at the top.
  map.heading = Heading::kUp;
  Image up(render_png(map, {.cell_pixels = 20, .marks = {}}));
  EXPECT_EQ(at_cell(up, 20, 1, 1, 0.5, 0.3), colors::kRobot);
  EXPECT_EQ(at_cell(up, 20, 1, 1, 0.15, 0.25), colors::kFloor);
  // A held box sits on the robot.
  map.holding_light = true;
  Image holding(render_png(map, {.cell_pixels = 20, .marks = {}}));
  EXPECT_EQ(at_cell(holding, 20, 1, 1), colors::kLight);
}

TEST(Render, ObjectSetsOverTheMaze) {
  // Row 1: robot, floor, heavy box, light box. Kept: the robot's cell and the heavy box with its
  // cell; the light box from the rough plan, its cell by a rule; the rest pruned.
  Map map = parse_map_text(
      "######\n"
      "#>.HL#\n"
      "#....#\n"
      "#....#\n"
      "#..G.#\n"
      "######\n",
      "m");
  LiftedTask task = task_from_map(map);
  auto cell = [&](int row, int col) { return "p" + std::to_string(map.index(row, col)); };
  auto box_at = [&](int row, int col) {
    const auto o_at = task.domain->find_predicate("oat");
    const auto p = task.find_object(cell(row, col));
    for (const GroundAtom& atom : task.init) {
      if (atom.predicate == *o_at && atom.args[1] == *p) return task.object_names[atom.args[0]];
    }
    return std::string();
  };
  ASSERT_FALSE(box_at(1, 3).empty());
  ASSERT_FALSE(box_at(1, 4).empty());
  std::vector<std::pair<std::string, ObjectSet>> sets = {
      {cell(1, 1), ObjectSet::kKept},     {cell(1, 3), ObjectSet::kKept},
      {cell(2, 2), ObjectSet::kKept},
      {box_at(1, 3), ObjectSet::kKept},   {box_at(1, 4), ObjectSet::kRoughPlan},
      {cell(1, 4), ObjectSet::kRule}};
  RenderOptions options{.cell_pixels = 40, .marks = object_marks(task, sets)};
  EXPECT_EQ(options.marks.size(), 36u + 2u);  // every cell, both boxes; walls stay plain
  Image image(render_png(map, options));
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image.width(), 240);
  EXPECT_GT(image.height(), 240);  // the legend under the maze
  // A kept cell: its floor stays black inside a cyan frame.
  EXPECT_EQ(at_cell(image, 40, 2, 2, 0.09, 0.5), colors::kSetKept);
  EXPECT_EQ(at_cell(image, 40, 2, 2, 0.5, 0.5), colors::kFloor);
  // The kept heavy box keeps its colour; the rough-plan light box is framed magenta on a cell
  // framed orange.
  EXPECT_EQ(at_cell(image, 40, 1, 3, 0.5, 0.5), colors::kHeavy);
  EXPECT_EQ(at_cell(image, 40, 1, 4, 0.5, 0.5), colors::kLight);
  EXPECT_EQ(at_cell(image, 40, 1, 4, 0.31, 0.5), colors::kSetRoughPlan);
  EXPECT_EQ(at_cell(image, 40, 1, 4, 0.09, 0.5), colors::kSetRule);
  // A pruned floor cell is washed to dark grey, not left black or white.
  EXPECT_EQ(at_cell(image, 40, 3, 1, 0.09, 0.5), colors::kFloor);  // no frame, black stays black
  const uint32_t pruned_wall = at_cell(image, 40, 0, 0);  // a pruned wall cell
  EXPECT_NE(pruned_wall, colors::kWall);
  EXPECT_LT(pruned_wall & 0xff, colors::kWall & 0xff);
  // Unknown names are refused.
  EXPECT_THROW(object_marks(task, {{"nobody", ObjectSet::kKept}}), FlaxError);
}

TEST(Render, WritesPngAndSvgByExtension) {
  Map map = generate({.size = 8}, 5);
  fs::path dir = fs::temp_directory_path() / ("flax_render_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  render_image(map, (dir / "m.png").string());
  render_image(map, (dir / "m.svg").string());
  std::ifstream png((dir / "m.png").string(), std::ios::binary);
  std::string magic(8, '\0');
  png.read(magic.data(), 8);
  EXPECT_EQ(magic, "\x89PNG\r\n\x1a\n");
  std::ifstream svg((dir / "m.svg").string());
  std::stringstream text;
  text << svg.rdbuf();
  EXPECT_NE(text.str().find("<svg"), std::string::npos);
  EXPECT_THROW(render_image(map, (dir / "m.bmp").string()), FlaxError);
  fs::remove_all(dir);
}

// The example plan: frames follow flax::simulate, box for box.
TEST(Render, PlanFramesShowTheValidatorsStates) {
  LiftedTask task = load_task(kExamples + "../domains/mazenamo.pddl", kExamples + "mazenamo_10x10.pddl");
  Plan plan = load_plan(kExamples + "mazenamo_10x10.plan", task);
  ASSERT_TRUE(validate(task, plan).valid);
  std::vector<Map> states = plan_states(task, plan);
  std::vector<std::vector<GroundAtom>> simulated = simulate(task, plan);
  ASSERT_EQ(states.size(), plan.steps.size() + 1);
  ASSERT_EQ(simulated.size(), states.size());
  PredicateId o_at = *task.domain->find_predicate("oat");
  PredicateId is_heavy = *task.domain->find_predicate("isheavy");
  PredicateId is_light = *task.domain->find_predicate("islight");
  std::set<ObjectId> heavy, light;
  for (const GroundAtom& atom : task.init) {
    if (atom.predicate == is_heavy) heavy.insert(atom.args[0]);
    if (atom.predicate == is_light) light.insert(atom.args[0]);
  }
  const int px = 16;
  for (size_t i = 0; i < states.size(); ++i) {
    // Where the validator's state puts each box, read straight from its oAt atoms.
    std::vector<int> heavy_at(100, 0), light_at(100, 0);
    for (const GroundAtom& atom : simulated[i]) {
      if (atom.predicate != o_at) continue;
      int cell = std::stoi(task.object_names[atom.args[1]].substr(1));
      if (heavy.count(atom.args[0])) ++heavy_at[cell];
      if (light.count(atom.args[0])) ++light_at[cell];
    }
    Image image(render_png(states[i], {.cell_pixels = px, .marks = {}}));
    ASSERT_TRUE(image.ok());
    for (int cell = 0; cell < 100; ++cell) {
      int row = cell / 10, col = cell % 10;
      if (cell == states[i].robot) continue;
      uint32_t centre = at_cell(image, px, row, col);
      uint32_t rim = at_cell(image, px, row, col, 0.82, 0.82);
      if (light_at[cell] && heavy_at[cell]) {
        EXPECT_EQ(centre, colors::kLight) << "state " << i << " cell " << cell;
        EXPECT_EQ(rim, colors::kHeavy) << "state " << i << " cell " << cell;
      } else if (light_at[cell]) {
        EXPECT_EQ(centre, colors::kLight) << "state " << i << " cell " << cell;
      } else if (heavy_at[cell]) {
        EXPECT_EQ(centre, colors::kHeavy) << "state " << i << " cell " << cell;
      } else {
        EXPECT_NE(centre, colors::kLight) << "state " << i << " cell " << cell;
        EXPECT_NE(centre, colors::kHeavy) << "state " << i << " cell " << cell;
      }
    }
  }
  // The story of the plan: the heavy box pushed to p17, the light box stacked on it, the robot
  // ends on the goal holding the second light box.
  EXPECT_EQ(states[5].cells[17], Terrain::kHeavy);
  EXPECT_EQ(states[9].cells[17], Terrain::kLightOnHeavy);
  EXPECT_TRUE(states.back().holding_light);
  EXPECT_EQ(states.back().robot, states.back().goal);
}

TEST(Render, InvalidPlanIsRefused) {
  LiftedTask task = load_task(kExamples + "../domains/mazenamo.pddl", kExamples + "mazenamo_10x10.pddl");
  Plan plan = load_plan(kExamples + "mazenamo_10x10.plan", task);
  std::swap(plan.steps[0], plan.steps[1]);
  try {
    plan_states(task, plan);
    FAIL() << "expected an error";
  } catch (const FlaxError& e) {
    EXPECT_EQ(e.code(), ExitCode::kInvalidPlan);
    EXPECT_NE(std::string(e.what()).find("step 1"), std::string::npos) << e.what();
  }
}

TEST(Render, HtmlPlayerEmbedsEveryState) {
  LiftedTask task = load_task_or_map(kExamples + "mazenamo_10x10.pddl");
  Plan plan = load_plan(kExamples + "mazenamo_10x10.plan", task);
  std::vector<Map> states = plan_states(task, plan);
  std::vector<std::string> actions;
  for (const PlanStep& step : plan.steps) actions.push_back(step_string(step, task));
  actions[0] += " </script><b>";  // must not end the data block
  std::string html = render_html(states, actions, "<example>");
  EXPECT_EQ(html.find("<b>"), std::string::npos);
  EXPECT_NE(html.find("&lt;example&gt;"), std::string::npos);
  size_t data = html.find("id=\"plan-data\"");
  ASSERT_NE(data, std::string::npos);
  size_t end = html.find("</script>", data);
  std::string json = html.substr(data, end - data);
  size_t grids = 0;
  for (size_t pos = json.find("{\"grid\":"); pos != std::string::npos;
       pos = json.find("{\"grid\":", pos + 1)) {
    ++grids;
  }
  EXPECT_EQ(grids, states.size());
  EXPECT_NE(json.find("(pushobstaclewhenright r o14 p12 p13 p14)"), std::string::npos);
  for (const char* control : {"id=\"play\"", "id=\"slider\"", "id=\"back\"", "id=\"forward\"",
                              "id=\"action\"", "step="}) {
    EXPECT_NE(html.find(control), std::string::npos) << control;
  }
  EXPECT_EQ(html.find("http"), std::string::npos);  // self-contained: nothing to fetch
}

}  // namespace
}  // namespace flax::mazenamo
