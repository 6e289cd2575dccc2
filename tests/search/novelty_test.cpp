// NoveltyTables' memory: a large pair table costs the pages its bits touch, whatever the heap
// holds (issue 19: a 50x50 MazeNamo round's 742 MB table was cleared by hand out of a recycled
// heap block, and the run went from 430 to 1,061 MB in one evaluation).
#include <gtest/gtest.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "search/novelty.hpp"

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
