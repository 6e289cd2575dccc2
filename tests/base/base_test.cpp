#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/bucket_queue.hpp"
#include "base/id_hash_table.hpp"
#include "base/markup.hpp"
#include "base/parallel_for.hpp"
#include "base/state_packing.hpp"

namespace flax::base {
namespace {

TEST(StatePacking, BitsPerDomainSize) {
  EXPECT_EQ(packed_bits(0), 0);
  EXPECT_EQ(packed_bits(1), 0);
  EXPECT_EQ(packed_bits(2), 1);
  EXPECT_EQ(packed_bits(3), 2);
  EXPECT_EQ(packed_bits(4), 2);
  EXPECT_EQ(packed_bits(5), 3);
  EXPECT_EQ(packed_bits(int64_t{1} << 20), 20);
  EXPECT_EQ(packed_bits((int64_t{1} << 20) + 1), 21);
}

TEST(StatePacking, AtLeastOneWordAndConstantsTakeNoBits) {
  EXPECT_EQ(pack_variables(std::vector<int>{}).num_words, 1);
  const PackedLayout constants = pack_variables(std::vector<int>{1, 1, 1});
  EXPECT_EQ(constants.num_words, 1);
  for (const PackedSlot& slot : constants.slots) EXPECT_EQ(slot.mask, 0u);
  // 64 binary variables fill one word exactly; a constant beside them costs nothing.
  std::vector<int> sizes(64, 2);
  sizes.push_back(1);
  EXPECT_EQ(pack_variables(sizes).num_words, 1);
  sizes.push_back(2);
  EXPECT_EQ(pack_variables(sizes).bytes_per_state(), 16);
}

TEST(StatePacking, WidestFirstAndNeverStraddling) {
  // 13 variables of 18 bits: three per word, so five words; the ten 1-bit ones fill the gaps.
  std::vector<int> sizes(13, (1 << 17) + 1);
  for (int i = 0; i < 10; ++i) sizes.push_back(2);
  const PackedLayout layout = pack_variables(sizes);
  EXPECT_EQ(layout.num_words, 5);
  std::vector<int> used(layout.num_words, 0);
  for (size_t v = 0; v < sizes.size(); ++v) {
    const PackedSlot& slot = layout.slots[v];
    const int bits = packed_bits(sizes[v]);
    EXPECT_EQ(slot.mask, (uint64_t{1} << bits) - 1);
    EXPECT_LE(slot.shift + bits, 64) << v;
    used[slot.word] += bits;
  }
  for (int bits : used) EXPECT_LE(bits, 64);
  // Ties keep variable order: the first 18-bit variable takes word 0 at shift 0.
  EXPECT_EQ(layout.slots[0].word, 0);
  EXPECT_EQ(layout.slots[0].shift, 0);
  EXPECT_EQ(layout.slots[1].shift, 18);
}

TEST(BucketQueue, SmallestKeyFirstLifoAmongEqualBucketKeys) {
  BucketQueue<16> queue;
  queue.push(3, 30);
  queue.push(1, 10);
  queue.push(3, 31);
  queue.push(40, 7);  // heap
  queue.push(20, 9);  // heap
  queue.push(20, 8);  // heap: (key, item) order
  queue.push(1, 11);
  std::vector<std::pair<int64_t, int32_t>> popped;
  while (!queue.empty()) popped.push_back(queue.pop());
  const std::vector<std::pair<int64_t, int32_t>> expected = {
      {1, 11}, {1, 10}, {3, 31}, {3, 30}, {20, 8}, {20, 9}, {40, 7}};
  EXPECT_EQ(popped, expected);
}

TEST(BucketQueue, PushBelowTheScanAndClear) {
  BucketQueue<1 << 10> queue;
  queue.push(5, 1);
  queue.push(9, 2);
  EXPECT_EQ(queue.pop(), (std::pair<int64_t, int32_t>{5, 1}));
  queue.push(2, 3);  // below the key just popped: LM-cut's repair does this
  EXPECT_EQ(queue.pop(), (std::pair<int64_t, int32_t>{2, 3}));
  EXPECT_EQ(queue.pop(), (std::pair<int64_t, int32_t>{9, 2}));
  EXPECT_TRUE(queue.empty());
  queue.push(7, 4);
  queue.push(2000, 5);
  queue.clear();
  EXPECT_TRUE(queue.empty());
  queue.push(4, 6);
  EXPECT_EQ(queue.size(), 1u);
  EXPECT_EQ(queue.pop(), (std::pair<int64_t, int32_t>{4, 6}));
}

TEST(IdHashTable, DenseIdsThroughGrowth) {
  std::vector<std::string> keys;
  IdHashTable table;
  auto hash_of = [&](const std::string& s) { return std::hash<std::string>{}(s); };
  auto insert = [&](const std::string& key) {
    const uint64_t hash = hash_of(key);
    const IdHashTable::Probe probe = table.probe(hash, [&](int32_t id) { return keys[id] == key; });
    if (probe.id >= 0) return probe.id;
    const auto id = static_cast<int32_t>(keys.size());
    keys.push_back(key);
    table.place(probe.slot, id, [&](int32_t stored) { return hash_of(keys[stored]); });
    return id;
  };
  for (int i = 0; i < 5000; ++i) ASSERT_EQ(insert(std::to_string(i * 7 + 3)), i);
  EXPECT_EQ(table.size(), 5000u);
  EXPECT_GE(table.memory_bytes(), int64_t{5000} * 2 * 4);
  for (int i = 4999; i >= 0; --i) ASSERT_EQ(insert(std::to_string(i * 7 + 3)), i);
  const std::string absent = "absent";
  EXPECT_EQ(table.probe(hash_of(absent), [&](int32_t id) { return keys[id] == absent; }).id, -1);
}

TEST(ParallelFor, EveryIndexOnce) {
  for (int threads : {1, 2, 4}) {
    std::vector<std::atomic<int>> hits(1000);
    parallel_for(hits.size(), threads, [&](size_t i) { ++hits[i]; });
    for (const auto& h : hits) ASSERT_EQ(h.load(), 1) << threads;
  }
  parallel_for(0, 4, [](size_t) { FAIL(); });
}

TEST(ParallelFor, FirstExceptionIsRethrownAndStopsTheHandOut) {
  // Every item but the throwing one takes a millisecond, so the other threads cannot drain the
  // whole range in the moment between the throw and the stop (which they could with empty items
  // on a loaded machine): without the stop this takes about a second and runs every item.
  constexpr int kItems = 2000;
  std::atomic<int> ran{0};
  EXPECT_THROW(parallel_for(kItems, 3,
                            [&](size_t i) {
                              ++ran;
                              if (i == 10) throw std::runtime_error("item 10");
                              std::this_thread::sleep_for(std::chrono::milliseconds(1));
                            }),
               std::runtime_error);
  EXPECT_LT(ran.load(), kItems);
}

TEST(ParallelFor, FalseStops) {
  std::atomic<int> ran{0};
  parallel_for(100000, 1, [&](size_t i) {
    ++ran;
    return i < 4;
  });
  EXPECT_EQ(ran.load(), 5);
}

}  // namespace
}  // namespace flax::base

TEST(MarkupEscape, ReplacesWhatMarkupWouldReadAsItsOwn) {
  EXPECT_EQ(flax::markup_escape("box <b> & \"lid\" 'x'"),
            "box &lt;b&gt; &amp; &quot;lid&quot; &#39;x&#39;");
  EXPECT_EQ(flax::markup_escape("plain-name_1"), "plain-name_1");
  EXPECT_EQ(flax::markup_escape(""), "");
}
