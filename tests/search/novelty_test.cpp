// NoveltyTables: its answers against a brute-force record of the tuples seen, and the work it
// counts; its memory: a large pair table costs the pages its bits touch, whatever the heap
// holds (issue 19: a 50x50 MazeNamo round's 742 MB table was cleared by hand out of a recycled
// heap block, and the run went from 430 to 1,061 MB in one evaluation).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <cstdint>
#include <map>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "search/novelty.hpp"
#include "search/search_work.hpp"

namespace flax::search {
namespace {

int64_t resident_kb() {
  std::FILE* file = std::fopen("/proc/self/statm", "r");
  if (file == nullptr) return -1;
  long size = 0, resident = 0;
  const int read = std::fscanf(file, "%ld %ld", &size, &resident);
  std::fclose(file);
  return read == 2 ? resident * 4 : -1;
}

// What evaluate() must answer, kept as sets: per partition, the facts and pairs seen.
class BruteNovelty {
 public:
  int evaluate(int partition, const std::vector<int32_t>& facts) {
    auto& [singles, pairs] = seen_[partition];
    bool novel1 = false, novel2 = false;
    for (size_t i = 0; i < facts.size(); ++i) {
      novel1 |= singles.insert(facts[i]).second;
      for (size_t j = 0; j < i; ++j) {
        novel2 |= pairs.insert(std::minmax(facts[i], facts[j])).second;
      }
    }
    return novel1 ? 1 : (novel2 ? 2 : 3);
  }

 private:
  std::map<int, std::pair<std::set<int32_t>, std::set<std::pair<int32_t, int32_t>>>> seen_;
};

TEST(Novelty, AnswersAsARecordOfEveryTupleSeenWhateverTheFactsOrder) {
  // States of 8 variables with 10 values each (facts 10v + value), in three partitions; a
  // child changes one or two variables of a state evaluated before in its partition and passes
  // the changed facts (the incremental path), others are evaluated whole. Half the states list
  // their facts shuffled, so both of the pair loops' orders are taken.
  const int vars = 8, values = 10;
  std::mt19937 random(7);
  NoveltyTables tables(vars * values, 2, int64_t{1} << 30);
  BruteNovelty brute;
  std::vector<std::vector<std::vector<int32_t>>> evaluated(3);
  int answers[4] = {0, 0, 0, 0};
  for (int n = 0; n < 2000; ++n) {
    const int partition = static_cast<int>(random() % 3);
    std::vector<int32_t> facts(vars);
    std::vector<int32_t> changed;
    const bool child = !evaluated[partition].empty() && random() % 4 != 0;
    if (child) {
      const auto& parents = evaluated[partition];
      facts = parents[random() % parents.size()];
      for (int k = 0, m = 1 + static_cast<int>(random() % 2); k < m; ++k) {
        const size_t at = random() % facts.size();
        const int32_t var = facts[at] / values;
        const int32_t fact = var * values + static_cast<int32_t>(random() % values);
        if (fact == facts[at]) continue;
        facts[at] = fact;
        changed.erase(std::remove_if(changed.begin(), changed.end(),
                                     [&](int32_t f) { return f / values == var; }),
                      changed.end());
        changed.push_back(fact);
      }
    } else {
      for (int v = 0; v < vars; ++v) {
        facts[v] = v * values + static_cast<int32_t>(random() % values);
      }
      if (random() % 2 == 0) std::shuffle(facts.begin(), facts.end(), random);
    }
    const uint64_t work_before = search_work_units;
    const int got = tables.evaluate(partition, facts, child ? &changed : nullptr);
    const uint64_t work = search_work_units - work_before;
    ASSERT_EQ(got, brute.evaluate(partition, facts)) << "state " << n;
    // One unit a tuple looked at: the changed facts and their pairs, or all of them.
    const uint64_t looked = child ? changed.size() : facts.size();
    EXPECT_EQ(work, looked + (child ? looked * vars : vars * (vars - 1) / 2)) << "state " << n;
    ++answers[got];
    evaluated[partition].push_back(facts);
  }
  // Every answer occurred.
  EXPECT_GT(answers[1], 0);
  EXPECT_GT(answers[2], 0);
  EXPECT_GT(answers[3], 0);
}

TEST(Novelty, ALargePairTableCostsOnlyThePagesItsBitsTouch) {
#if defined(__GLIBC__)
  // As flax's main(): blocks below 256 MiB stay in the heap, freed ones are not given back.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
  // Heap blocks obtained and freed without being touched: the heap's top now holds 192 MiB that
  // are not resident. A table taken from them by calloc would be cleared by hand.
  {
    std::vector<void*> blocks;
    for (int i = 0; i < 4; ++i) blocks.push_back(std::malloc(size_t{48} << 20));
    for (void* block : blocks) std::free(block);
  }
  // 45,000 facts: a 127 MB table. One state of 300 facts sets its pairs in 300 rows of at most
  // 5.6 KB each.
  const int vars = 300, values = 150;
  std::vector<int32_t> facts(vars);
  for (int v = 0; v < vars; ++v) facts[v] = v * values + (v * 7) % values;
  NoveltyTables tables(vars * values, 2, int64_t{1} << 30);
  const int64_t before = resident_kb();
  ASSERT_GT(before, 0);
  EXPECT_EQ(tables.evaluate(0, facts, nullptr), 1);
  std::vector<int32_t> child = facts;
  child[5] = 5 * values + 1;
  const std::vector<int32_t> changed = {child[5]};
  EXPECT_EQ(tables.evaluate(0, child, &changed), 1);  // a new fact
  EXPECT_EQ(tables.evaluate(0, child, &changed), 3);  // nothing new
  const int64_t grown = resident_kb() - before;
  EXPECT_GT(tables.memory_bytes(), int64_t{120} << 20);  // the table is there
  EXPECT_LT(grown, 32 * 1024) << "resident memory grew by " << grown << " KB";
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 128 * 1024);
#endif
}

}  // namespace
}  // namespace flax::search
