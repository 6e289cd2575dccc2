// NoveltyTables: the novelty measure of width-based search (Lipovetzky & Geffner), per
// partition of the state space. A state's novelty in partition P is the size of the smallest
// tuple of its facts (1 or 2 here) that no state evaluated before in P contained; 3 stands for
// "more than 2" (or more than the tables' width).
//
// Contract:
// - Facts are dense ids in [0, num_facts). Partitions are dense ids handed out by the caller.
// - evaluate(partition, facts, new_facts) returns the novelty of the state whose facts (one per
//   variable) are `facts`, and records all its tuples in the partition. When `new_facts` is not
//   null, the caller guarantees that every tuple of `facts` without a fact of `new_facts` was
//   recorded in this partition before (the parent's partition was the same): only tuples with a
//   new fact are looked at, O(|new| * |facts|) instead of O(|facts|^2).
// - Pairs are kept as one dense triangular bit table per partition, allocated when the
//   partition first stores a pair. A table of 16 MiB or more is mapped straight from the kernel
//   (mmap), so it is fresh zero pages that the kernel maps only where a bit is touched: a
//   state's pairs lie in the rows of its facts, a few pages each. Not calloc: flax's main()
//   keeps blocks below 256 MiB in the heap (mallopt), and calloc must clear a recycled heap
//   block by hand, touching all of it. At 50x50 MazeNamo (issue 19) a PLOI round's 742 MB table
//   (108,953 facts) came from the heap the previous round's tables had freed, and its clearing
//   took the run from 430 to 1,061 MB in one evaluation. (A 15x15 task's table is 2.5 MB per
//   partition; clearing it by vector::assign was about 40% of a short search's time.) Smaller
//   tables come from calloc. Once the pair tables would pass `pair_budget_bytes`, new partitions measure width 1 only (their
//   states get 1 or 3): memory stays bounded and results stay deterministic (the cut depends
//   only on the order of evaluations).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <span>
#include <vector>

namespace flax::search {

// Frees a pair table: munmap for a mapped one (`mapped_bytes` > 0), free for one from calloc.
struct NoveltyTableDeleter {
  size_t mapped_bytes = 0;
  void operator()(uint64_t* p) const;
};

class NoveltyTables {
 public:
  NoveltyTables(int32_t num_facts, int max_width, int64_t pair_budget_bytes);

  int evaluate(int32_t partition, std::span<const int32_t> facts,
               const std::vector<int32_t>* new_facts);

  int max_width() const { return max_width_; }
  int64_t memory_bytes() const;

 private:
  using Table = std::unique_ptr<uint64_t[], NoveltyTableDeleter>;
  static Table zeroed_table(uint64_t words);
  struct Partition {
    std::vector<uint64_t> facts;  // bit per fact
    // Bit per unordered pair {a, b}, a != b (pair_words_ words); null: width 1 only.
    Table pairs;
    bool pairs_refused = false;
  };
  Partition& partition(int32_t id);
  // Sets the bit; returns whether it was clear. A bit already set is only read: most tuples of
  // a state were seen before, and writing them anyway would dirty every cache line touched
  // (a 15x15 or 18x18 task's pair table is megabytes).
  static bool test_and_set(uint64_t* bits, uint64_t index) {
    uint64_t& word = bits[index >> 6];
    const uint64_t mask = uint64_t{1} << (index & 63);
    if ((word & mask) != 0) return false;
    word |= mask;
    return true;
  }
  static uint64_t pair_index(int32_t a, int32_t b) {
    if (a < b) std::swap(a, b);
    return static_cast<uint64_t>(a) * static_cast<uint64_t>(a - 1) / 2 + static_cast<uint64_t>(b);
  }

  int32_t num_facts_;
  int max_width_;
  int64_t pair_budget_bytes_;
  int64_t pair_bytes_used_ = 0;
  uint64_t pair_words_ = 0;
  std::vector<Partition> partitions_;
};

}  // namespace flax::search
