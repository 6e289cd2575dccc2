// `flax scene abstract|plan|generate` and `flax render SCENE` end to end, through the real binary:
// files written, exit codes, messages, the plan validated by `flax validate`, and the HTML skill
// player run in headless Chromium.
#include <gtest/gtest.h>

#include "cli_fixture.hpp"
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const std::string kExamples = std::string(FLAX_SOURCE_DIR) + "/data/examples/";
const std::string kDomain = std::string(FLAX_SOURCE_DIR) + "/data/domains/mazenamo.pddl";

using flax::testing_cli::quote;
using flax::testing_cli::slurp;

// The shared fixture (tests/cli_fixture.hpp), with the exit code returned and the output kept.
class FlaxScene : public ::flax::testing_cli::CliTest {
 protected:
  int flax(const std::string& args) {
    const ::flax::testing_cli::Result run = CliTest::flax(args);
    out_ = run.out;
    err_ = run.err;
    return run.code;
  }

  std::string out_, err_;
};

TEST_F(FlaxScene, AbstractWritesAProblemAndAMappingThatAgree) {
  ASSERT_EQ(flax("scene abstract " + quote(kExamples + "scene_aisle.json") + " --out " +
                 quote(path("task.pddl")) + " --mapping " + quote(path("map.json")) + " --seed 4"),
            0)
      << err_;
  EXPECT_NE(err_.find("stepping stones"), std::string::npos) << err_;
  const std::string task = slurp(path("task.pddl"));
  nlohmann::json mapping = nlohmann::json::parse(slurp(path("map.json")));
  EXPECT_EQ(mapping["seed"], 4);
  // Every position and obstacle of the problem is in the mapping, and the racks span 8 each.
  int rack_south = 0;
  for (const auto& [name, o] : mapping["obstacles"].items()) {
    EXPECT_NE(task.find("\t\t" + name + " - obstacle\n"), std::string::npos) << name;
    rack_south += o["scene_id"] == "rack_south";
  }
  EXPECT_EQ(rack_south, 8);
  for (const auto& [name, p] : mapping["positions"].items()) {
    EXPECT_NE(task.find("\t\t" + name + " - pos\n"), std::string::npos) << name;
  }
  // The same seed gives the same file.
  ASSERT_EQ(flax("scene abstract " + quote(kExamples + "scene_aisle.json") + " --out " +
                 quote(path("again.pddl")) + " --seed 4 --quiet"),
            0);
  EXPECT_EQ(slurp(path("again.pddl")), task);
}

TEST_F(FlaxScene, PlanWritesSkillsWhosePlanValidates) {
  ASSERT_EQ(flax("scene plan " + quote(kExamples + "scene_stacked.json") + " --out " +
                 quote(path("skills.json")) + " --plan-file " + quote(path("plan.txt")) +
                 " --task-out " + quote(path("task.pddl")) + " --time-limit 30"),
            0)
      << err_;
  EXPECT_NE(err_.find("packing 1/3 (seed 0)"), std::string::npos) << err_;
  nlohmann::json skills = nlohmann::json::parse(slurp(path("skills.json")));
  EXPECT_EQ(skills["format"], "flax-skills");
  EXPECT_EQ(skills["method"], "flax");
  ASSERT_FALSE(skills["skills"].empty());
  ASSERT_EQ(flax("validate " + quote(kDomain) + " " + quote(path("task.pddl")) + " " +
                 quote(path("plan.txt"))),
            0)
      << out_ << err_;
  EXPECT_NE(out_.find("valid"), std::string::npos);
  // The skill file draws over its scene: PNG, SVG and the player.
  for (const char* out : {"route.png", "route.svg", "player.html"}) {
    ASSERT_EQ(flax("render " + quote(kExamples + "scene_stacked.json") + " --plan " +
                   quote(path("skills.json")) + " --out " + quote(path(out))),
              0)
        << out << ": " << err_;
    EXPECT_GT(fs::file_size(path(out)), 500u) << out;
  }
}

TEST_F(FlaxScene, BadScenesExit33WithTheJsonPath) {
  std::ofstream(path("bad.json")) << R"({"format": "flax-scene", "version": 1, "unit": 1,
    "bounds": {"min": [0, 0], "max": [5, 5]},
    "movable": [{"id": "b", "class": "squishy", "center": [2, 2], "size": [0.5, 0.5]}],
    "robot": {"pose": [1, 1, 0]}, "goal": {"point": [4, 4]}})";
  EXPECT_EQ(flax("scene plan " + quote(path("bad.json")) + " --out " + quote(path("s.json"))), 33);
  EXPECT_NE(err_.find("$.movable[0].class"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(path("s.json")));
  EXPECT_EQ(
      flax("scene abstract " + quote(path("missing.json")) + " --out " + quote(path("t.pddl"))),
      33);
  EXPECT_EQ(flax("render " + quote(path("bad.json")) + " --out " + quote(path("x.png"))), 33);
}

TEST_F(FlaxScene, AnUnreachableGoalExits11NamingTheLastPacking) {
  std::ofstream(path("vault.json")) << R"({"format": "flax-scene", "version": 1, "unit": 1,
    "bounds": {"min": [0, 0], "max": [8, 5]},
    "fixed": [
      {"id": "w", "center": [4.5, 2.5], "size": [0.2, 3.2]},
      {"id": "e", "center": [7.5, 2.5], "size": [0.2, 3.2]},
      {"id": "s", "center": [6, 1], "size": [3.2, 0.2]},
      {"id": "n", "center": [6, 4], "size": [3.2, 0.2]}],
    "robot": {"pose": [1, 1, 0]}, "goal": {"point": [6, 2.5]}})";
  EXPECT_EQ(flax("scene plan " + quote(path("vault.json")) + " --out " + quote(path("s.json")) +
                 " --max-packings 2 --seed 5"),
            11);
  EXPECT_NE(err_.find("no plan after 2 packings"), std::string::npos) << err_;
  EXPECT_NE(err_.find("packing seed 6 is proven unsolvable"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(path("s.json")));
}

TEST_F(FlaxScene, GenerateWritesSeededWarehousesAndABenchSuite) {
  ASSERT_EQ(flax("scene generate --size 10 --count 3 --seed 7 --out " + quote(path("a")) +
                 " --pddl --quiet"),
            0)
      << err_;
  ASSERT_EQ(
      flax("scene generate --size 10 --count 3 --seed 7 --out " + quote(path("b")) + " --quiet"),
      0);
  for (int i = 0; i < 3; ++i) {
    const std::string name = "scene_000" + std::to_string(i);
    EXPECT_EQ(slurp(path("a/" + name + ".json")), slurp(path("b/" + name + ".json")));
    EXPECT_TRUE(fs::exists(path("a/" + name + ".pddl")));
  }
  EXPECT_TRUE(fs::exists(path("a/domain.pddl")));
  EXPECT_NE(slurp(path("a/scene_0000.json")), slurp(path("a/scene_0001.json")));
  // The largest size, drawn by `flax render` (a long file: the format tag is found anyway).
  ASSERT_EQ(
      flax("scene generate --size 30 --count 1 --seed 3 --out " + quote(path("big")) + " --quiet"),
      0);
  ASSERT_EQ(flax("render " + quote(path("big/scene_0000.json")) + " --out " +
                 quote(path("big.png")) + " --cell 12"),
            0)
      << err_;
  EXPECT_TRUE(fs::exists(path("big.png")));
  EXPECT_EQ(flax("scene generate --size 40 --count 1 --seed 1 --out " + quote(path("c"))), 2);
  EXPECT_NE(err_.find("outside 10 .. 30"), std::string::npos) << err_;
}

// Headless Chromium opens the player at a step: the script ran and shows that step's action.
TEST_F(FlaxScene, PlayerPlaysTheSkillsInChromium) {
  if (std::system("command -v chromium >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "chromium is not installed (scripts/install-deps.sh installs it)";
  }
  ASSERT_EQ(flax("scene plan " + quote(kExamples + "scene_aisle.json") + " --out " +
                 quote(path("skills.json")) + " --quiet"),
            0)
      << err_;
  ASSERT_EQ(flax("render " + quote(kExamples + "scene_aisle.json") + " --plan " +
                 quote(path("skills.json")) + " --out " + quote(path("player.html"))),
            0)
      << err_;
  nlohmann::json skills = nlohmann::json::parse(slurp(path("skills.json")));
  const size_t step = std::min<size_t>(3, skills["skills"].size());
  fs::create_directories(dir_ / "profile");
  std::string command =
      "timeout 60 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync "
      "--user-data-dir=" +
      quote(path("profile")) + " --dump-dom " +
      quote("file://" + path("player.html") + "#step=" + std::to_string(step)) + " >" +
      quote(path("dom.html")) + " 2>/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const std::string dom = slurp(path("dom.html"));
  EXPECT_NE(dom.find("data-ready=\"yes\""), std::string::npos) << dom.substr(0, 400);
  EXPECT_NE(dom.find("data-step=\"" + std::to_string(step) + "\""), std::string::npos);
  const std::string action = skills["skills"][step - 1]["action"].get<std::string>();
  EXPECT_NE(dom.find(std::to_string(step) + "/" + std::to_string(skills["skills"].size()) + ": " +
                     action),
            std::string::npos)
      << action;
}

}  // namespace
