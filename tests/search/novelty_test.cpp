// NoveltyTables: a partition's pairs kept as a hash set (tables above the dense limit) give the
// same novelty as the dense table, evaluation for evaluation; the set turns into the dense table
// once it would take half its bytes; a budget too small for either leaves width 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "search/novelty.hpp"

namespace flax::search {
namespace {

// A deterministic walk of states: `vars` variables of `values` values each (fact id = var *
// values + value), each step changing one to three variables, in one of `partitions`
// partitions; the parent's partition is reused half of the time, with the changed facts passed.
struct Step {
  int32_t partition;
  std::vector<int32_t> facts;
  std::vector<int32_t> changed;
  bool incremental;
};

std::vector<Step> walk(int vars, int values, int partitions, int steps, uint32_t seed) {
  std::mt19937 random(seed);
  std::vector<int32_t> facts(vars);
  for (int v = 0; v < vars; ++v) facts[v] = v * values;
  std::vector<Step> out;
  std::vector<int32_t> seen_partition(partitions, 0);
  int32_t partition = 0;
  for (int s = 0; s < steps; ++s) {
    Step step;
    const int changes = 1 + static_cast<int>(random() % 3);
    for (int c = 0; c < changes; ++c) {
      const int v = static_cast<int>(random() % vars);
      const int32_t fact = v * values + static_cast<int32_t>(random() % values);
      if (fact == facts[v]) continue;
      facts[v] = fact;
      step.changed.push_back(fact);
    }
    // Incremental only within a partition that saw the parent (the contract's condition).
    const bool stay = s > 0 && random() % 2 == 0;
    if (!stay) partition = static_cast<int32_t>(random() % partitions);
    step.incremental = stay;
    step.partition = partition;
    step.facts = facts;
    out.push_back(std::move(step));
  }
  return out;
}

std::vector<int> novelties(NoveltyTables& tables, const std::vector<Step>& steps) {
  std::vector<int> out;
  for (const Step& step : steps) {
    out.push_back(tables.evaluate(step.partition, step.facts,
                                  step.incremental ? &step.changed : nullptr));
  }
  return out;
}

TEST(Novelty, SparsePairsGiveTheDenseTablesNovelty) {
  const int vars = 40, values = 25;  // 1,000 facts: a 62 KB dense table per partition
  const std::vector<Step> steps = walk(vars, values, 6, 4000, 7);
  NoveltyTables dense(vars * values, 2, int64_t{1} << 30);
  NoveltyTables sparse(vars * values, 2, int64_t{1} << 30, /*dense_limit_bytes=*/0);
  const std::vector<int> expected = novelties(dense, steps);
  EXPECT_EQ(novelties(sparse, steps), expected);
  // Every value occurs: the walk exercises width 1, width 2 and "more than 2".
  for (int w : {1, 2, 3}) EXPECT_NE(std::count(expected.begin(), expected.end(), w), 0) << w;
  // The sets grew past their first 1,024 slots and, at half a table's bytes, became tables:
  // no more memory than the dense tables, and the same again afterwards.
  EXPECT_LE(sparse.memory_bytes(), dense.memory_bytes());
  const std::vector<Step> more = walk(vars, values, 6, 2000, 8);
  EXPECT_EQ(novelties(sparse, more), novelties(dense, more));
}

TEST(Novelty, ALargeTableStartsSparseAndSmall) {
  // 100,000 facts: 625 MB as a dense table; one state of 300 facts records 44,850 pairs.
  const int vars = 300, values = 333;
  const std::vector<Step> steps = walk(vars, values, 2, 50, 3);
  NoveltyTables tables(vars * values, 2, int64_t{1} << 30);
  const std::vector<int> got = novelties(tables, steps);
  EXPECT_EQ(got.front(), 1);
  EXPECT_LT(tables.memory_bytes(), int64_t{8} << 20);
}

TEST(Novelty, ABudgetTooSmallForTheSetsLeavesWidthOne) {
  const int vars = 40, values = 25;
  const std::vector<Step> steps = walk(vars, values, 4, 3000, 11);
  NoveltyTables width1(vars * values, 1, 0);
  // Room for the first sets only: they are dropped when they must grow, so every partition
  // ends at width 1, and from then on the answers are width 1's.
  NoveltyTables tight(vars * values, 2, 4 * 1024 * 8, /*dense_limit_bytes=*/0);
  const std::vector<int> tight_run = novelties(tight, steps);
  const std::vector<Step> more = walk(vars, values, 4, 1000, 12);
  NoveltyTables width1_again(vars * values, 1, 0);
  novelties(width1_again, steps);
  EXPECT_EQ(novelties(tight, more), novelties(width1_again, more));
  EXPECT_LE(tight.memory_bytes(), 4 * 1024 * 8 + 4 * 16 * 8);
  // Deterministic: the same walk, the same answers.
  NoveltyTables tight_again(vars * values, 2, 4 * 1024 * 8, 0);
  EXPECT_EQ(novelties(tight_again, steps), tight_run);
}

}  // namespace
}  // namespace flax::search
