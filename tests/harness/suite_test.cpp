#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "harness/test_util.hpp"
#include "flax/harness.hpp"
#include "flax/errors.hpp"

namespace flax::harness {
namespace {

using testing::ScratchDir;

TEST(NaturalLess, NumbersCompareByValue) {
  std::vector<std::string> names = {"mazenamo_problem_10.pddl", "mazenamo_problem_2.pddl",
                                    "mazenamo_problem_1.pddl", "mazenamo_problem_100.pddl",
                                    "a.pddl", "mazenamo_problem_02.pddl"};
  std::sort(names.begin(), names.end(),
            [](const std::string& a, const std::string& b) { return natural_less(a, b); });
  EXPECT_EQ(names, (std::vector<std::string>{"a.pddl", "mazenamo_problem_1.pddl",
                                             "mazenamo_problem_2.pddl", "mazenamo_problem_02.pddl",
                                             "mazenamo_problem_10.pddl",
                                             "mazenamo_problem_100.pddl"}));
  EXPECT_FALSE(natural_less("x7", "x7"));
  EXPECT_TRUE(natural_less("x", "x1"));
  // Digit runs longer than any integer type still compare.
  EXPECT_TRUE(natural_less("t99999999999999999999999", "t100000000000000000000000"));
}

TEST(BudgetFromName, PaperBudgetsByMazeSize) {
  EXPECT_EQ(budget_from_name("10x10_easy"), 5.0);
  EXPECT_EQ(budget_from_name("12x12_hard"), 20.0);
  EXPECT_EQ(budget_from_name("mazenamo_15x15_expert"), 40.0);
  EXPECT_EQ(budget_from_name("110x100_easy"), std::nullopt);
  EXPECT_EQ(budget_from_name("logistics"), std::nullopt);
}

TEST(DiscoverSuite, ListsTasksInNaturalOrderWithoutTheDomain) {
  ScratchDir dir;
  for (const char* name : {"domain.pddl", "p_10.pddl", "p_2.pddl", "p_1.pddl", "notes.txt"}) {
    dir.write(name, "x");
  }
  Suite suite = discover_suite(dir.path(), "", 0);
  EXPECT_EQ(suite.tasks, (std::vector<std::string>{"p_1.pddl", "p_2.pddl", "p_10.pddl"}));
  EXPECT_EQ(suite.domain_path, dir.file("domain.pddl"));
  Suite first_two = discover_suite(dir.path() + "/", "", 2);
  EXPECT_EQ(first_two.tasks, (std::vector<std::string>{"p_1.pddl", "p_2.pddl"}));
  EXPECT_EQ(first_two.name, suite.name);
}

TEST(DiscoverSuite, ExplicitDomainInsideTheFolderIsNotATask) {
  ScratchDir dir;
  for (const char* name : {"maze-domain.pddl", "p_1.pddl"}) dir.write(name, "x");
  Suite suite = discover_suite(dir.path(), dir.file("maze-domain.pddl"), 0);
  EXPECT_EQ(suite.tasks, (std::vector<std::string>{"p_1.pddl"}));
}

TEST(DiscoverSuite, MissingDomainOrTasksIsAClearError) {
  ScratchDir dir;
  dir.write("p_1.pddl", "x");
  try {
    discover_suite(dir.path(), "", 0);
    FAIL() << "expected an error";
  } catch (const FlaxError& e) {
    EXPECT_EQ(e.code(), ExitCode::kBadInput);
    EXPECT_NE(std::string(e.what()).find("--domain"), std::string::npos) << e.what();
  }
  ScratchDir empty;
  empty.write("domain.pddl", "x");
  EXPECT_THROW(discover_suite(empty.path(), "", 0), FlaxError);
  EXPECT_THROW(discover_suite(empty.file("nope"), "", 0), FlaxError);
}

std::vector<RunSpec> sample_runs() {
  Suite a{"a", "/a", "/a/domain.pddl", {"t1.pddl", "t2.pddl", "t3.pddl"}, 5};
  Suite b{"b", "/b", "/b/domain.pddl", {"t1.pddl", "t2.pddl"}, 20};
  return plan_runs({a, b}, {"pure", "flax"}, {"m0.json", "m1.json", "m2.json"});
}

TEST(PlanRuns, EveryTaskMethodAndSeedOnce) {
  std::vector<RunSpec> runs = sample_runs();
  ASSERT_EQ(runs.size(), (3u + 2u) * 2u * 3u);
  std::set<std::string> keys;
  for (const RunSpec& run : runs) keys.insert(run.key());
  EXPECT_EQ(keys.size(), runs.size());
  EXPECT_EQ(runs[0].problem_path, "/a/t1.pddl");
  EXPECT_EQ(runs[0].model, "m0.json");
  EXPECT_EQ(runs[1].seed, 1);
  EXPECT_EQ(runs[1].model, "m1.json");
  EXPECT_EQ(runs[3].method, "flax");
  EXPECT_EQ(runs.back().budget, 20);
}

TEST(Shard, ShardsPartitionTheRowsExactly) {
  std::vector<RunSpec> runs = sample_runs();
  for (int count : {1, 2, 3, 7, 31, 40}) {
    std::multiset<std::string> seen;
    size_t largest = 0, smallest = runs.size();
    for (int index = 0; index < count; ++index) {
      std::vector<RunSpec> mine = shard(runs, index, count);
      largest = std::max(largest, mine.size());
      smallest = std::min(smallest, mine.size());
      for (const RunSpec& run : mine) seen.insert(run.key());
    }
    std::multiset<std::string> all;
    for (const RunSpec& run : runs) all.insert(run.key());
    EXPECT_EQ(seen, all) << count << " shards";
    EXPECT_LE(largest - smallest, 1u) << count << " shards";
  }
  EXPECT_THROW(shard(runs, 2, 2), FlaxError);
  EXPECT_THROW(shard(runs, -1, 2), FlaxError);
}

TEST(ParseShard, AcceptsIOverNOnly) {
  EXPECT_EQ(parse_shard("0/4"), std::make_pair(0, 4));
  EXPECT_EQ(parse_shard("3/4"), std::make_pair(3, 4));
  for (const char* bad : {"4/4", "1", "a/b", "1/0", "-1/3", "1/3x", "/3", ""}) {
    EXPECT_THROW(parse_shard(bad), FlaxError) << bad;
  }
}

}  // namespace
}  // namespace flax::harness
