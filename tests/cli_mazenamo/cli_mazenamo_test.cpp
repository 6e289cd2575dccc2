// `flax mazenamo` and `flax render` end to end, including the HTML player in headless Chromium.
#include <cairo.h>
#include <gtest/gtest.h>

#include "cli_fixture.hpp"
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <nlohmann/json.hpp>
#include <string>

#include "flax/mazenamo.hpp"
#include "flax/pddl.hpp"
#include "flax/plan.hpp"
#include "flax/training.hpp"

namespace {

namespace fs = std::filesystem;
using namespace flax;

const std::string kExamples = std::string(FLAX_SOURCE_DIR) + "/data/examples/";
const std::string kTask = kExamples + "mazenamo_10x10.pddl";
const std::string kPlan = kExamples + "mazenamo_10x10.plan";

using flax::testing_cli::quote;
using flax::testing_cli::slurp;

// The shared fixture (tests/cli_fixture.hpp), with the exit code returned and the output kept.
class FlaxMazenamo : public ::flax::testing_cli::CliTest {
 protected:
  int flax(const std::string& args) {
    const ::flax::testing_cli::Result run = CliTest::flax(args);
    out_ = run.out;
    err_ = run.err;
    return run.code;
  }

  std::string out_, err_;
};

TEST_F(FlaxMazenamo, ShowAndConvert) {
  ASSERT_EQ(flax("mazenamo show " + quote(kTask)), 0) << err_;
  EXPECT_EQ(out_, slurp(kExamples + "mazenamo_10x10.map"));
  ASSERT_EQ(flax("mazenamo show " + quote(kExamples + "mazenamo_10x10.map") + " --json"), 0);
  EXPECT_EQ(out_, slurp(kExamples + "mazenamo_10x10.json"));
  ASSERT_EQ(flax("mazenamo convert " + quote(kExamples + "mazenamo_10x10.json") + " --out " +
                 quote(path("t.pddl"))),
            0)
      << err_;
  EXPECT_EQ(slurp(path("t.pddl")), slurp(kTask));
  EXPECT_EQ(flax("mazenamo convert " + quote(kTask) + " --out " + quote(path("t.bmp"))), 2);
  std::ofstream(path("bad.map")) << "###\n#?G\n#>#\n";
  EXPECT_EQ(flax("mazenamo show " + quote(path("bad.map"))), 33);
  EXPECT_NE(err_.find("bad.map:2:2: unknown map character '?'"), std::string::npos) << err_;
}

// A maze that box reachability proves unsolvable (two heavy boxes block each other in the
// corridor to the goal; flax/mazenamo.hpp): `flax plan` says so at once, with every method,
// exit 11, without grounding or searching.
TEST_F(FlaxMazenamo, PlanProvesABlockedMazeUnsolvable) {
  std::string map = "#########\n#>.L.HHG#\n";
  for (int row = 2; row < 9; ++row) map += "#########\n";
  std::ofstream(path("blocked.map")) << map;
  ASSERT_EQ(flax("mazenamo convert " + quote(path("blocked.map")) + " --out " +
                 quote(path("blocked.pddl"))),
            0)
      << err_;
  const std::string domain = std::string(FLAX_SOURCE_DIR) + "/data/domains/mazenamo.pddl";
  for (const char* method : {"pure", "flax"}) {
    EXPECT_EQ(flax("plan " + quote(domain) + " " + quote(path("blocked.pddl")) + " --method " +
                   method + " --threads 1 --time-limit 60 --stats-json " + quote(path("s.json"))),
              11)
        << err_;
    EXPECT_EQ(out_, "");
    EXPECT_NE(err_.find("unsolvable after"), std::string::npos) << err_;
    EXPECT_NE(err_.find("box reachability: the goal cell (row 1, column 7) lies outside the 4 "
                        "cells the robot can ever stand on"),
              std::string::npos)
        << err_;
    const nlohmann::json stats = nlohmann::json::parse(slurp(path("s.json")));
    EXPECT_EQ(stats["status"], "unsolvable");
    EXPECT_TRUE(stats["steps"].empty()) << stats.dump();
  }
  // The bundled example is not touched by the check: it plans as before.
  EXPECT_EQ(flax("plan " + quote(domain) + " " + quote(kTask) + " --threads 1 --quiet"), 0)
      << err_;
}

TEST_F(FlaxMazenamo, GenerateWithoutSolvingResumes) {
  std::string out = path("set");
  ASSERT_EQ(flax("mazenamo generate --size 8 --count 3 --seed 11 --out " + quote(out) +
                 " --no-solve --quiet"),
            0)
      << err_;
  ASSERT_EQ(flax("mazenamo generate --size 8 --count 5 --seed 11 --out " + quote(out) +
                 " --no-solve"),
            0)
      << err_;
  EXPECT_NE(out_.find("wrote 5 mazes"), std::string::npos) << out_;
  EXPECT_NE(out_.find("(3 resumed)"), std::string::npos) << out_;
  EXPECT_NE(err_.find("ETA"), std::string::npos) << err_;
  EXPECT_EQ(slurp(out + "/generated/domain.pddl"), mazenamo::domain_pddl());
  for (int i = 0; i < 5; ++i) {
    mazenamo::Map map = mazenamo::generate({.size = 8}, mazenamo::maze_seed(11, i));
    std::string name = out + "/generated/mazenamo_" + std::to_string(i);
    EXPECT_EQ(slurp(name + ".map"), mazenamo::map_to_text(map)) << i;
    EXPECT_EQ(slurp(name + ".pddl"), mazenamo::write_problem(map, "mazenamo_" + std::to_string(i)));
  }
  // Five manifest lines after the two header lines.
  std::istringstream manifest(slurp(out + "/manifest.tsv"));
  std::string line;
  int lines = 0;
  while (std::getline(manifest, line)) lines += line.empty() || line[0] == '#' ? 0 : 1;
  EXPECT_EQ(lines, 5);
  // Another seed in the same directory is refused rather than mixed in.
  EXPECT_EQ(flax("mazenamo generate --size 8 --count 5 --seed 12 --out " + quote(out) +
                 " --no-solve"),
            33);
}

TEST_F(FlaxMazenamo, GenerateSolvesSortsAndResumes) {
  std::string out = path("solved");
  const std::string common = "mazenamo generate --size 7 --seed 5 --jobs 2 --quiet --out " +
                             quote(out) + " --thresholds 0.002,0.01,0.05 --cap 5 --quota -1,-1,-1,-1";
  ASSERT_EQ(flax(common + " --count 6"), 0) << err_;
  ASSERT_EQ(flax(common + " --count 12"), 0) << err_;
  EXPECT_NE(out_.find("12 mazes decided (6 resumed)"), std::string::npos) << out_;
  std::istringstream manifest(slurp(out + "/manifest.tsv"));
  std::string line;
  int decided = 0, kept = 0;
  while (std::getline(manifest, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    int index;
    std::string seed, verdict;
    double seconds;
    int length;
    fields >> index >> seed >> verdict >> seconds >> length;
    EXPECT_EQ(index, decided) << "verdicts are committed in index order";
    ++decided;
    int level = -1;
    for (int l = 0; l < 4; ++l) {
      if (verdict == training::kLevelNames[l]) level = l;
    }
    if (level < 0) {
      EXPECT_TRUE(verdict == "trivial" || verdict == "unsolved" || verdict == "too-hard")
          << verdict;
      if (verdict == "trivial") {
        EXPECT_LT(length, 5) << line;
      }
      continue;
    }
    ++kept;
    // The level follows the recorded solve time and the thresholds.
    const double bounds[3] = {0.002, 0.01, 0.05};
    int expected = 0;
    while (expected < 3 && seconds >= bounds[expected]) ++expected;
    // Four decimals are recorded: allow a boundary case either side.
    if (seconds != bounds[0] && seconds != bounds[1] && seconds != bounds[2]) {
      EXPECT_EQ(level, expected) << line;
    }
    std::string base = out + "/" + verdict + "/mazenamo_" + std::to_string(index);
    LiftedTask task = load_task(out + "/" + verdict + "/domain.pddl", base + ".pddl");
    Plan plan = load_plan(base + ".plan", task);
    EXPECT_TRUE(validate(task, plan).valid) << base;
    EXPECT_EQ(static_cast<int>(plan.steps.size()), length);
    EXPECT_GE(length, 5);  // ceil(0.1 * 49)
    EXPECT_EQ(mazenamo::load_map(base + ".map"), mazenamo::map_from_task(task));
  }
  EXPECT_EQ(decided, 12);
  EXPECT_GT(kept, 0);
}

TEST_F(FlaxMazenamo, GenerateOnlyEasyStopsAtTheQuota) {
  // Only easy mazes wanted: a slower maze is over quota (its search stops at the easy boundary),
  // nothing lands in the other levels, and the run ends once two easy mazes are kept. The easy
  // boundary is far above a 7x7 maze's solve time even under sanitizers, so this does not hang
  // on timing.
  std::string out = path("easy-only");
  ASSERT_EQ(flax("mazenamo generate --size 7 --seed 5 --jobs 2 --quiet --count 200 --out " +
                 quote(out) + " --thresholds 1,2,3 --cap 5 --quota 2,0,0,0"),
            0)
      << err_;
  std::istringstream manifest(slurp(out + "/manifest.tsv"));
  std::string line;
  int easy = 0, decided = 0;
  while (std::getline(manifest, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    int index;
    std::string seed, verdict;
    fields >> index >> seed >> verdict;
    ++decided;
    EXPECT_TRUE(verdict == "easy" || verdict == "over-quota" || verdict == "trivial" ||
                verdict == "unsolved")
        << line;
    if (verdict == "easy") ++easy;
  }
  EXPECT_EQ(easy, 2);
  EXPECT_LT(decided, 200);
  for (const char* level : {"medium", "hard", "expert"}) {
    int files = 0;
    if (std::filesystem::exists(out + "/" + level)) {
      for (const auto& entry : std::filesystem::directory_iterator(out + "/" + level)) {
        files += entry.path().extension() == ".map";
      }
    }
    EXPECT_EQ(files, 0) << level;
  }
}

// A decoded PNG file; pixel() is 0xRRGGBB.
class Png {
 public:
  explicit Png(const std::string& file) : surface_(cairo_image_surface_create_from_png(file.c_str())) {}
  ~Png() { cairo_surface_destroy(surface_); }
  bool ok() const { return cairo_surface_status(surface_) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(surface_); }
  uint32_t pixel(int x, int y) const {
    const unsigned char* row =
        cairo_image_surface_get_data(surface_) + y * cairo_image_surface_get_stride(surface_);
    uint32_t argb;
    std::memcpy(&argb, row + 4 * x, 4);
    return argb & 0xffffff;
  }
  // The colour at a point of a cell of a 10 x 10 maze drawn at `px` pixels per cell.
  uint32_t cell(int index, int px, double fx = 0.5, double fy = 0.5) const {
    return pixel(static_cast<int>((index % 10 + fx) * px), static_cast<int>((index / 10 + fy) * px));
  }

 private:
  cairo_surface_t* surface_;
};

TEST_F(FlaxMazenamo, RenderImagesFramesAndPlayer) {
  ASSERT_EQ(flax("render " + quote(kTask) + " --out " + quote(path("start.png")) + " --cell 20"),
            0)
      << err_;
  Png start(path("start.png"));
  ASSERT_TRUE(start.ok());
  EXPECT_EQ(start.cell(13, 20), mazenamo::colors::kHeavy);
  EXPECT_EQ(start.cell(26, 20), mazenamo::colors::kLight);
  EXPECT_EQ(start.cell(31, 20), mazenamo::colors::kGoal);
  ASSERT_EQ(flax("render " + quote(kTask) + " --plan " + quote(kPlan) + " --out " +
                 quote(path("end.svg")) + " --frames " + quote(path("frames")) + " --cell 20"),
            0)
      << err_;
  EXPECT_NE(slurp(path("end.svg")).find("<svg"), std::string::npos);
  EXPECT_TRUE(fs::exists(path("frames/frame_0019.png")));
  EXPECT_FALSE(fs::exists(path("frames/frame_0020.png")));
  Png stacked(path("frames/frame_0009.png"));
  EXPECT_EQ(stacked.cell(17, 20), mazenamo::colors::kLight);
  EXPECT_EQ(stacked.cell(17, 20, 0.82, 0.82), mazenamo::colors::kHeavy);
  EXPECT_EQ(stacked.cell(13, 20), mazenamo::colors::kFloor);
  ASSERT_EQ(flax("render " + quote(kTask) + " --plan " + quote(kPlan) + " --out " +
                 quote(path("player.html"))),
            0)
      << err_;
  EXPECT_NE(slurp(path("player.html")).find("plan-data"), std::string::npos);
  // A plan that breaks at its first step is refused with the validator's exit code.
  std::ofstream(path("bad.plan")) << "(moveforwardwhenup r p11 p1)\n";
  EXPECT_EQ(flax("render " + quote(kTask) + " --plan " + quote(path("bad.plan")) + " --out " +
                 quote(path("bad.html"))),
            1)
      << err_;
}

// Headless Chromium opens the player at step 9 (URL #step=9) and screenshots it.
TEST_F(FlaxMazenamo, PlayerShowsTheMazeInChromium) {
  if (std::system("command -v chromium >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "chromium is not installed (scripts/install-deps.sh installs it)";
  }
  ASSERT_EQ(flax("render " + quote(kTask) + " --plan " + quote(kPlan) + " --out " +
                 quote(path("player.html")) + " --cell 32"),
            0)
      << err_;
  fs::create_directories(dir_ / "profile");
  std::string shot = path("shot.png");
  std::string command =
      "timeout 60 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync "
      "--hide-scrollbars --force-device-scale-factor=1 --user-data-dir=" +
      quote(path("profile")) + " --screenshot=" + quote(shot) + " --window-size=400,480 " +
      quote("file://" + path("player.html") + "#step=9") + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  Png png(shot);
  ASSERT_TRUE(png.ok());
  ASSERT_EQ(png.width(), 400);
  const int px = 32;
  EXPECT_EQ(png.cell(0, px), mazenamo::colors::kWall);
  EXPECT_EQ(png.cell(31, px), mazenamo::colors::kGoal);
  EXPECT_EQ(png.cell(46, px), mazenamo::colors::kHeavy);
  EXPECT_EQ(png.cell(58, px), mazenamo::colors::kLight);
  // Step 9, not step 0: the heavy box left p13 and carries the light box from p26 on p17; the
  // robot stands on p16.
  EXPECT_EQ(png.cell(13, px), mazenamo::colors::kFloor);
  EXPECT_EQ(png.cell(26, px), mazenamo::colors::kFloor);
  EXPECT_EQ(png.cell(17, px), mazenamo::colors::kLight);
  EXPECT_EQ(png.cell(17, px, 0.82, 0.82), mazenamo::colors::kHeavy);
  EXPECT_EQ(png.cell(16, px), mazenamo::colors::kRobot);
}

// The picture of a whole plan: a title band, the final state, the robot's path from a ring on
// its start, every moved box dashed where it started with an arrow to where it ended, a legend.
TEST_F(FlaxMazenamo, PlanPictureShowsPathMovesLegendAndTitle) {
  const int px = 32;
  ASSERT_EQ(flax("render " + quote(kTask) + " --plan " + quote(kPlan) + " --method flax --out " +
                 quote(path("plan.png")) + " --cell 32"),
            0)
      << err_;
  const LiftedTask task = mazenamo::load_task_or_map(kTask);
  const Plan plan = load_plan(kPlan, task);
  const mazenamo::PlanTrace trace = mazenamo::trace_plan(task, plan);
  const std::vector<mazenamo::Map> states = mazenamo::plan_states(task, plan);
  mazenamo::RenderOptions options;
  options.cell_pixels = px;
  options.trace = &trace;
  options.title = "x";
  const mazenamo::PictureLayout layout = mazenamo::picture_layout(states.back(), options);
  Png png(path("plan.png"));
  ASSERT_TRUE(png.ok());
  ASSERT_EQ(png.width(), layout.width);
  ASSERT_GT(layout.maze_top, 0);
  auto at = [&](double col, double row) {
    return png.pixel(static_cast<int>(col * px), layout.maze_top + static_cast<int>(row * px));
  };
  // Text is antialiased: count dark grey as ink.
  auto ink = [&](int x, int y) {
    const uint32_t p = png.pixel(x, y);
    return ((p >> 16) & 0xff) < 0x60 && ((p >> 8) & 0xff) < 0x60 && (p & 0xff) < 0x60;
  };
  // The title: white band with dark text in it.
  EXPECT_EQ(png.pixel(1, 1), 0xffffffu);
  int dark = 0;
  for (int y = 0; y < layout.maze_top; ++y) {
    for (int x = 0; x < layout.width; ++x) dark += ink(x, y);
  }
  EXPECT_GT(dark, 50) << "title text";
  // The maze below it: the final state's walls and goal where the map has them.
  const mazenamo::Map& end = states.back();
  EXPECT_EQ(at(0.5, 0.5), mazenamo::colors::kWall);
  EXPECT_EQ(at(end.col(end.goal) + 0.9, end.row(end.goal) + 0.9), mazenamo::colors::kGoal);
  // The ring on the robot's start.
  const int start = trace.robot.front();
  EXPECT_EQ(at(end.col(start) + 0.5 + 0.22, end.row(start) + 0.5), mazenamo::colors::kPath);
  // The path: the line shows between consecutive cells of the robot's way, except where a box's
  // arrow runs over it (the robot walks behind the boxes it pushes and carries).
  std::set<int> box_cells;
  for (const mazenamo::PlanTrace::Box& box : trace.boxes) {
    if (!box.moved()) continue;
    for (size_t i = 0; i < box.cells.size(); ++i) {
      box_cells.insert(box.cells[i] < 0 ? trace.robot[i] : box.cells[i]);  // held: with the robot
    }
  }
  std::vector<int> way;
  for (int cell : trace.robot) {
    if (way.empty() || way.back() != cell) way.push_back(cell);
  }
  ASSERT_GT(way.size(), 3u);
  int open = 0, on_path = 0;
  for (size_t i = 0; i + 1 < way.size(); ++i) {
    if (box_cells.count(way[i]) || box_cells.count(way[i + 1])) continue;
    const double col = (end.col(way[i]) + end.col(way[i + 1])) / 2.0 + 0.5;
    const double row = (end.row(way[i]) + end.row(way[i + 1])) / 2.0 + 0.5;
    ++open;
    on_path += at(col, row) == mazenamo::colors::kPath;
  }
  EXPECT_GE(open, 1);
  EXPECT_EQ(on_path, open);
  // Every moved box: its colour on its dashed outline where it started, and its arrowhead on
  // the cell where it ended (the colour of a box ending there: a light box placed on a moved
  // heavy one shares its cell).
  auto end_colors = [&](int cell) {
    std::set<uint32_t> found;
    for (const mazenamo::PlanTrace::Box& box : trace.boxes) {
      const int last = box.cells.back() < 0 ? trace.robot.back() : box.cells.back();
      if (box.moved() && last == cell) {
        found.insert(box.light ? mazenamo::colors::kLight : mazenamo::colors::kHeavyMove);
      }
    }
    return found;
  };
  int moved = 0;
  for (const mazenamo::PlanTrace::Box& box : trace.boxes) {
    if (!box.moved()) continue;
    ++moved;
    const uint32_t color = box.light ? mazenamo::colors::kLight : mazenamo::colors::kHeavyMove;
    const int from = box.cells.front();
    const double inset = box.light ? 0.28 : 0.10;
    int outline = 0;
    for (int x = 0; x < px; ++x) {
      outline += png.pixel(end.col(from) * px + x,
                           layout.maze_top + end.row(from) * px +
                               static_cast<int>(inset * px + std::max(1.5, px / 14.0) / 2)) ==
                 color;
    }
    EXPECT_GT(outline, 3) << box.name << " dashed at its start";
    std::vector<int> cells;
    for (size_t i = 0; i < box.cells.size(); ++i) {
      const int cell = box.cells[i] < 0 ? trace.robot[i] : box.cells[i];
      if (cells.empty() || cells.back() != cell) cells.push_back(cell);
    }
    ASSERT_GE(cells.size(), 2u) << box.name;
    if (box.cells.back() < 0) continue;  // held at the end: the robot is drawn over the head
    const int to = cells.back(), before = cells[cells.size() - 2];
    // A point inside the head, a fifth of a cell back from its tip.
    const double col = end.col(to) + 0.5 - 0.2 * (end.col(to) - end.col(before) > 0 ? 1 :
                                                  end.col(to) - end.col(before) < 0 ? -1 : 0);
    const double row = end.row(to) + 0.5 - 0.2 * (end.row(to) - end.row(before) > 0 ? 1 :
                                                  end.row(to) - end.row(before) < 0 ? -1 : 0);
    EXPECT_EQ(end_colors(to).count(at(col, row)), 1u) << box.name << " arrow ends on cell " << to;
  }
  EXPECT_GE(moved, 2);
  // The legend under the maze: the path's colour and text.
  int legend_path = 0, legend_text = 0;
  for (int y = layout.legend_top; y < layout.height; ++y) {
    for (int x = 0; x < layout.width; ++x) {
      legend_path += png.pixel(x, y) == mazenamo::colors::kPath;
      legend_text += ink(x, y);
    }
  }
  EXPECT_GT(legend_path, 20);
  EXPECT_GT(legend_text, 50);
  // SVG: the same picture, the same size.
  ASSERT_EQ(flax("render " + quote(kTask) + " --plan " + quote(kPlan) + " --out " +
                 quote(path("plan.svg")) + " --cell 32"),
            0)
      << err_;
  EXPECT_NE(slurp(path("plan.svg")).find("height=\"" + std::to_string(layout.height)),
            std::string::npos);
}

// The player with --sets: a selector over the run's steps; each step's sets drawn over the
// state on screen. A light box pruned in step 1 and kept later is washed out with #set=1 and
// plain with the later step.
TEST_F(FlaxMazenamo, PlayerShowsTheObjectSetsOfEveryStepInChromium) {
  if (std::system("command -v chromium >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "chromium is not installed (scripts/install-deps.sh installs it)";
  }
  const std::string domain = std::string(FLAX_SOURCE_DIR) + "/data/domains/mazenamo.pddl";
  ASSERT_EQ(flax("plan " + quote(domain) + " " + quote(kTask) + " --method flax --probe-nodes 0 --threads 1 "
                 "--quiet --stats-json " + quote(path("s.json")) + " --plan-file " +
                 quote(path("p.plan"))),
            0)
      << err_;
  ASSERT_EQ(flax("render " + quote(kTask) + " --plan " + quote(path("p.plan")) + " --sets " +
                 quote(path("s.json")) + " --out " + quote(path("player.html")) + " --cell 32"),
            0)
      << err_;
  const std::string page = slurp(path("player.html"));
  EXPECT_NE(page.find("\"overlay\""), std::string::npos);
  EXPECT_NE(page.find("step 1 of "), std::string::npos) << "the steps' labels";
  const nlohmann::json stats = nlohmann::json::parse(slurp(path("s.json")));
  const mazenamo::Map map = mazenamo::map_from_task(mazenamo::load_task_or_map(kTask));
  auto added_in = [&](const std::string& name) {
    for (size_t i = 0; i < stats["steps"].size(); ++i) {
      for (const auto& added : stats["steps"][i]["added"]) {
        if (added["name"] == name) return static_cast<int>(i) + 1;
      }
    }
    return 0;
  };
  int cell = -1, step = 0;
  for (int c = 0; c < map.size * map.size && cell < 0; ++c) {
    const int added = added_in("o" + std::to_string(c + 1));
    if (map.cells[c] == mazenamo::Terrain::kLight && added > 1) cell = c, step = added;
  }
  ASSERT_GE(cell, 0) << "a light box kept after step 1";
  auto shoot = [&](const std::string& hash, const std::string& name) {
    fs::create_directories(dir_ / ("profile-" + name));
    const std::string command =
        "timeout 60 chromium --headless --no-sandbox --disable-gpu --disable-quic "
        "--no-first-run --disable-background-networking --disable-component-update "
        "--disable-sync --hide-scrollbars --force-device-scale-factor=1 --user-data-dir=" +
        quote(path("profile-" + name)) + " --screenshot=" + quote(path(name)) +
        " --window-size=400,520 " + quote("file://" + path("player.html") + hash) +
        " >/dev/null 2>&1";
    return std::system(command.c_str()) == 0;
  };
  ASSERT_TRUE(shoot("#step=0&set=1", "set1.png"));
  ASSERT_TRUE(shoot("#step=0&set=" + std::to_string(step), "setk.png"));
  Png first(path("set1.png")), later(path("setk.png"));
  ASSERT_TRUE(first.ok() && later.ok());
  const int px = 32;
  // Pruned in step 1: under its cell's wash and its own (yellow at 45% of 40%); kept later: its
  // own wash gone, framed in the kept colour.
  const uint32_t washed = first.cell(cell, px), kept = later.cell(cell, px);
  EXPECT_EQ(washed & 0xff, 0u) << std::hex << washed;
  EXPECT_EQ((washed >> 16) & 0xff, (washed >> 8) & 0xff) << std::hex << washed;
  EXPECT_LT((washed >> 16) & 0xff, 0x40u) << std::hex << washed;
  EXPECT_GT((washed >> 16) & 0xff, 0x20u) << std::hex << washed;
  EXPECT_GT((kept >> 16) & 0xff, ((washed >> 16) & 0xff) + 0x30) << std::hex << kept;
  EXPECT_EQ(later.cell(cell, px, 0.33, 0.5), mazenamo::colors::kSetKept);
  EXPECT_NE(first.cell(cell, px, 0.33, 0.5), mazenamo::colors::kSetKept);
  // The goal cell is in every set (a goal object): framed in the kept colour.
  EXPECT_EQ(first.cell(map.goal, px, 0.1, 0.5), mazenamo::colors::kSetKept);
  EXPECT_EQ(later.cell(map.goal, px, 0.1, 0.5), mazenamo::colors::kSetKept);
}

}  // namespace
