// Importance labels from optimal plans, and their cache.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "flax/errors.hpp"
#include "flax/pddl.hpp"
#include "flax/training.hpp"

namespace flax::training {
namespace {

namespace fs = std::filesystem;

// A robot on a line of cells c0..c4 must reach c2; c3 and c4 play no part. The spare cell "s"
// is linked to c0 but the optimal plan never enters it.
constexpr const char* kDomain = R"(
(define (domain line)
  (:requirements :strips :typing)
  (:types cell)
  (:predicates (at ?c - cell) (next ?a - cell ?b - cell))
  (:action go :parameters (?a - cell ?b - cell)
    :precondition (and (at ?a) (next ?a ?b)) :effect (and (at ?b) (not (at ?a)))))
)";

constexpr const char* kProblem = R"(
(define (problem p) (:domain line)
  (:objects c0 c1 c2 c3 c4 s - cell)
  (:init (at c0) (next c0 c1) (next c1 c2) (next c2 c3) (next c3 c4) (next c0 s) (next s c0))
  (:goal (at c2)))
)";

constexpr const char* kUnsolvable = R"(
(define (problem q) (:domain line)
  (:objects c0 c1 - cell)
  (:init (at c1) (next c0 c1))
  (:goal (at c0)))
)";

std::vector<std::string> names(const LiftedTask& task, const std::vector<ObjectId>& objects) {
  std::vector<std::string> out;
  for (ObjectId o : objects) out.push_back(task.object_names[o]);
  return out;
}

fs::path scratch_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("flax_labels_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

TEST(Labels, PlanArgumentsAndGoalObjects) {
  auto domain = parse_domain(kDomain, "<line>");
  const LiftedTask task = parse_problem(kProblem, "<p>", domain);
  const TaskLabel label = label_task(task, LabelOptions{});
  ASSERT_EQ(label.status, LabelStatus::kLabeled);
  EXPECT_EQ(names(task, label.important), (std::vector<std::string>{"c0", "c1", "c2"}));
}

TEST(Labels, UnsolvableIsSkippedAndCounted) {
  const fs::path dir = scratch_dir("unsolvable");
  write(dir / "domain.pddl", kDomain);
  write(dir / "a.pddl", kProblem);
  write(dir / "b.pddl", kUnsolvable);
  const auto files = problem_files({dir.string()});
  ASSERT_EQ(files.size(), 2u);  // domain.pddl is not a problem
  LabelOptions options;
  const LabelSet set = label_problems((dir / "domain.pddl").string(), files, options);
  EXPECT_EQ(set.examples.size(), 1u);
  EXPECT_EQ(set.unsolvable, 1);
  EXPECT_EQ(set.timed_out, 0);
  fs::remove_all(dir);
}

TEST(Labels, CacheIsReusedAndKeyedByContent) {
  const fs::path dir = scratch_dir("cache");
  write(dir / "domain.pddl", kDomain);
  write(dir / "a.pddl", kProblem);
  LabelOptions options;
  options.cache_dir = (dir / "cache").string();
  const std::vector<std::string> files = {(dir / "a.pddl").string()};
  const LabelSet first = label_problems((dir / "domain.pddl").string(), files, options);
  EXPECT_EQ(first.from_cache, 0);
  const LabelSet second = label_problems((dir / "domain.pddl").string(), files, options);
  EXPECT_EQ(second.from_cache, 1);
  ASSERT_EQ(second.examples.size(), 1u);
  EXPECT_EQ(second.examples[0].important, first.examples[0].important);
  // A damaged entry is recomputed, not trusted.
  for (const auto& entry : fs::directory_iterator(options.cache_dir)) write(entry.path(), "{oops");
  const LabelSet third = label_problems((dir / "domain.pddl").string(), files, options);
  EXPECT_EQ(third.from_cache, 0);
  EXPECT_EQ(third.examples[0].important, first.examples[0].important);
  fs::remove_all(dir);
}

TEST(Labels, MissingDirectoryIsBadInput) {
  try {
    problem_files({"/nonexistent/flax/problems"});
    FAIL();
  } catch (const FlaxError& e) {
    EXPECT_EQ(e.code(), ExitCode::kBadInput);
  }
}

}  // namespace
}  // namespace flax::training
