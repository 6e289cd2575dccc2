#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "flax/errors.hpp"
#include "flax/mazenamo.hpp"
#include "flax/pddl.hpp"
#include "test_data.hpp"

namespace flax::mazenamo {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> reference_problems(const std::string& reference) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(reference + "/mazenamo")) {
    if (entry.path().extension() == ".pddl") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(MazenamoDomain, BuiltInCopyEqualsShippedAndReference) {
  const std::string reference_domain = testing::test_data("reference/domains/mazenamo.pddl");
  EXPECT_EQ(domain_pddl(), read_file(std::string(FLAX_SOURCE_DIR) + "/data/domains/mazenamo.pddl"));
  EXPECT_EQ(domain_pddl(), read_file(reference_domain));
  EXPECT_EQ(*builtin_domain(), *load_domain(reference_domain));
}

// Every reference task under `reference` read back as a map and written again: the same text,
// byte for byte, and so (parsed) an equal LiftedTask. Returns the number checked.
int check_round_trips(const std::string& reference) {
  std::vector<fs::path> files = reference_problems(reference);
  auto domain = builtin_domain();
  int checked = 0;
  for (const fs::path& file : files) {
    std::string text = read_file(file.string());
    LiftedTask task = parse_problem(text, file.string(), domain);
    Map map = map_from_task(task);
    std::string written = write_problem(map, task.problem_name);
    EXPECT_EQ(written, text) << file;
    // A parse of our text is an equal task even if formatting ever drifts.
    if (checked % 10 == 0) {
      EXPECT_TRUE(parse_problem(written, "written", domain) == task) << file;
    }
    ++checked;
  }
  return checked;
}

TEST(MazenamoPddl, TestDataReferenceTasksRoundTrip) {
  EXPECT_GE(check_round_trips(testing::test_data("reference")), 44);
}

TEST(MazenamoPddl, EveryReferenceTaskRoundTrips) {
  FLAX_SKIP_WITHOUT_SHARED("the round trip of all 900 reference tasks of ../shared");
  EXPECT_GE(check_round_trips(testing::shared("reference")), 900);
}

TEST(MazenamoPddl, StackedAndHeldBoxesRoundTrip) {
  Map map = parse_map_text(
      "######\n"
      "#>.X.#\n"
      "#.HL.#\n"
      "#..x.#\n"
      "#..L.#\n"
      "######\n"
      "holding: light\n",
      "stacked");
  LiftedTask task = task_from_map(map);
  EXPECT_EQ(map_from_task(task), map);
  // The stacked light box on cell 9 is o{36+9+1}; the held box is o0.
  auto stacked = task.find_object("o46");
  auto heavy = task.find_object("o10");
  ASSERT_TRUE(stacked && heavy);
  auto upon = task.domain->find_predicate("upon");
  EXPECT_TRUE(std::binary_search(task.init.begin(), task.init.end(),
                                 GroundAtom{*upon, {*stacked, *heavy}}));
  auto holding = task.domain->find_predicate("holding");
  EXPECT_TRUE(std::binary_search(task.init.begin(), task.init.end(),
                                 GroundAtom{*holding, {*task.find_object("r"),
                                                       *task.find_object("o0")}}));
  EXPECT_FALSE(task.domain->find_predicate("handempty") &&
               std::binary_search(task.init.begin(), task.init.end(),
                                  GroundAtom{*task.domain->find_predicate("handempty"), {}}));
}

TEST(MazenamoPddl, GeneratedTasksRoundTrip) {
  for (uint64_t seed = 0; seed < 20; ++seed) {
    Map map = generate({.size = 15}, seed);
    LiftedTask task = task_from_map(map);
    EXPECT_EQ(map_from_task(task), map);
    EXPECT_EQ(write_problem(map_from_task(task)), write_problem(map));
  }
}

std::string reader_error(const std::string& problem) {
  try {
    map_from_task(parse_problem(problem, "bad.pddl", builtin_domain()));
  } catch (const FlaxError& e) {
    EXPECT_EQ(e.code(), ExitCode::kBadInput);
    return e.what();
  }
  return "no error";
}

TEST(MazenamoPddl, RejectsTasksThatAreNotGrids) {
  Map map = generate({.size = 5}, 3);
  std::string text = write_problem(map);
  // Drop one adjacency fact.
  std::string missing = text;
  size_t at = missing.find("\t\t(upTo p1 p6)\n");
  ASSERT_NE(at, std::string::npos);
  missing.erase(at, std::string("\t\t(upTo p1 p6)\n").size());
  EXPECT_NE(reader_error(missing).find("expected 80 adjacency facts, found 79"), std::string::npos);
  // A wrong adjacency.
  std::string wrong = text;
  wrong.replace(wrong.find("(upTo p1 p6)"), 12, "(upTo p1 p7)");
  EXPECT_NE(reader_error(wrong).find("(upto p1 p7) is not an adjacency"), std::string::npos);
  // posEmpty on a wall.
  std::string occupied = text;
  occupied.insert(occupied.find("(oAt o1 p0)"), "(posEmpty p0)\n\t\t");
  EXPECT_NE(reader_error(occupied).find("posEmpty of p0"), std::string::npos);
  // A goal that is not rAt.
  std::string goal = text;
  goal.replace(goal.find("(rAt r p" + std::to_string(map.goal) + ")\n    )"),
               std::string("(rAt r p" + std::to_string(map.goal) + ")").size(), "(handempty)");
  EXPECT_NE(reader_error(goal).find("single (rAt r p)"), std::string::npos);
}

TEST(MazenamoPddl, LoadsMapsAndProblems) {
  std::string examples = std::string(FLAX_SOURCE_DIR) + "/data/examples/";
  LiftedTask from_map = load_task_or_map(examples + "mazenamo_10x10.map");
  LiftedTask from_pddl = load_task_or_map(examples + "mazenamo_10x10.pddl");
  EXPECT_TRUE(from_map == from_pddl);
  LiftedTask with_domain = load_task_or_map(examples + "mazenamo_10x10.pddl",
                                            std::string(FLAX_SOURCE_DIR) +
                                                "/data/domains/mazenamo.pddl");
  EXPECT_TRUE(with_domain == from_pddl);
  EXPECT_EQ(map_from_task(from_pddl), load_map(examples + "mazenamo_10x10.map"));
  EXPECT_EQ(load_map(examples + "mazenamo_10x10.json"), load_map(examples + "mazenamo_10x10.map"));
}

}  // namespace
}  // namespace flax::mazenamo
