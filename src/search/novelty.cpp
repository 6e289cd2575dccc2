#include "search/novelty.hpp"

#include <algorithm>
#include <new>
#include <utility>

namespace flax::search {

NoveltyTables::NoveltyTables(int32_t num_facts, int max_width, int64_t pair_budget_bytes,
                             int64_t dense_limit_bytes)
    : num_facts_(num_facts),
      max_width_(std::clamp(max_width, 1, 2)),
      pair_budget_bytes_(pair_budget_bytes),
      dense_limit_bytes_(dense_limit_bytes) {
  const uint64_t n = static_cast<uint64_t>(num_facts);
  pair_words_ = (n * (n > 0 ? n - 1 : 0) / 2 + 63) / 64;
}

namespace {

constexpr size_t kFirstSetSlots = 1024;

// splitmix64's finaliser: neighbouring pair indices (one row of the table) land far apart.
size_t slot_of(uint64_t key, size_t mask) {
  key ^= key >> 30;
  key *= 0xBF58476D1CE4E5B9ULL;
  key ^= key >> 27;
  key *= 0x94D049BB133111EBULL;
  key ^= key >> 31;
  return static_cast<size_t>(key) & mask;
}

// Inserts `key` (non-zero) into `slots` (a power of two, never full); returns whether it was new.
bool insert_key(std::vector<uint64_t>& slots, uint64_t key) {
  const size_t mask = slots.size() - 1;
  for (size_t at = slot_of(key, mask);; at = (at + 1) & mask) {
    if (slots[at] == key) return false;
    if (slots[at] == 0) {
      slots[at] = key;
      return true;
    }
  }
}

}  // namespace

bool NoveltyTables::allocate_dense(Partition& p) {
  const int64_t bytes = static_cast<int64_t>(pair_words_ * sizeof(uint64_t));
  const int64_t freed =
      p.sparse ? static_cast<int64_t>(p.sparse->slots.size() * sizeof(uint64_t)) : 0;
  if (pair_bytes_used_ - freed + bytes > pair_budget_bytes_) return false;
  // calloc: zeroed lazily by the kernel for large blocks (see the header).
  p.pairs.reset(static_cast<uint64_t*>(std::calloc(pair_words_, sizeof(uint64_t))));
  if (!p.pairs) throw std::bad_alloc();
  if (p.sparse) {
    for (uint64_t key : p.sparse->slots) {
      if (key != 0) test_and_set(p.pairs.get(), key - 1);
    }
    p.sparse.reset();
  }
  pair_bytes_used_ += bytes - freed;
  return true;
}

NoveltyTables::Partition& NoveltyTables::partition(int32_t id) {
  if (id >= static_cast<int32_t>(partitions_.size())) partitions_.resize(id + 1);
  Partition& p = partitions_[id];
  if (p.facts.empty()) p.facts.assign((static_cast<size_t>(num_facts_) + 63) / 64, 0);
  if (max_width_ >= 2 && !p.pairs && !p.sparse && !p.pairs_refused && pair_words_ > 0) {
    const int64_t dense_bytes = static_cast<int64_t>(pair_words_ * sizeof(uint64_t));
    if (dense_bytes <= dense_limit_bytes_) {
      if (!allocate_dense(p)) p.pairs_refused = true;
    } else {
      const int64_t bytes = static_cast<int64_t>(kFirstSetSlots * sizeof(uint64_t));
      if (pair_bytes_used_ + bytes <= pair_budget_bytes_) {
        p.sparse = std::make_unique<PairSet>();
        p.sparse->slots.assign(kFirstSetSlots, 0);
        pair_bytes_used_ += bytes;
      } else {
        p.pairs_refused = true;
      }
    }
  }
  return p;
}

bool NoveltyTables::record_pair(Partition& p, uint64_t index) {
  if (p.pairs) return test_and_set(p.pairs.get(), index);
  if (!p.sparse) return false;
  PairSet& set = *p.sparse;
  if (2 * (set.count + 1) > set.slots.size()) {
    // Full enough to grow: into the dense table once the set would take half its bytes, else
    // twice the slots; neither within the budget: the partition measures width 1 from now on.
    const int64_t grown = static_cast<int64_t>(2 * set.slots.size() * sizeof(uint64_t));
    const int64_t dense_bytes = static_cast<int64_t>(pair_words_ * sizeof(uint64_t));
    if (2 * grown >= dense_bytes && allocate_dense(p)) {
      return test_and_set(p.pairs.get(), index);
    }
    const int64_t current = static_cast<int64_t>(set.slots.size() * sizeof(uint64_t));
    if (pair_bytes_used_ - current + grown > pair_budget_bytes_) {
      pair_bytes_used_ -= current;
      p.sparse.reset();
      p.pairs_refused = true;
      return false;
    }
    std::vector<uint64_t> slots(2 * set.slots.size(), 0);
    for (uint64_t key : set.slots) {
      if (key != 0) insert_key(slots, key);
    }
    set.slots = std::move(slots);
    pair_bytes_used_ += grown - current;
  }
  const bool fresh = insert_key(set.slots, index + 1);
  set.count += fresh;
  return fresh;
}

int NoveltyTables::evaluate(int32_t id, std::span<const int32_t> facts,
                            const std::vector<int32_t>* new_facts) {
  Partition& p = partition(id);
  bool novel1 = false;
  bool novel2 = false;
  if (new_facts) {
    for (int32_t f : *new_facts) novel1 |= test_and_set(p.facts.data(), static_cast<uint64_t>(f));
    if (p.sparse) {
      for (int32_t f : *new_facts) {
        for (int32_t g : facts) {
          if (g != f) novel2 |= record_pair(p, pair_index(f, g));
        }
      }
    } else if (p.pairs) {
      for (int32_t f : *new_facts) {
        for (int32_t g : facts) {
          if (g != f) novel2 |= test_and_set(p.pairs.get(), pair_index(f, g));
        }
      }
    }
  } else {
    for (int32_t f : facts) novel1 |= test_and_set(p.facts.data(), static_cast<uint64_t>(f));
    if (p.sparse) {
      for (size_t i = 0; i < facts.size(); ++i) {
        for (size_t j = 0; j < i; ++j) {
          novel2 |= record_pair(p, pair_index(facts[i], facts[j]));
        }
      }
    } else if (p.pairs) {
      for (size_t i = 0; i < facts.size(); ++i) {
        for (size_t j = 0; j < i; ++j)
          novel2 |= test_and_set(p.pairs.get(), pair_index(facts[i], facts[j]));
      }
    }
  }
  return novel1 ? 1 : (novel2 ? 2 : 3);
}

int64_t NoveltyTables::memory_bytes() const {
  int64_t total = 0;
  for (const Partition& p : partitions_) {
    total += static_cast<int64_t>(p.facts.capacity() * sizeof(uint64_t));
    if (p.pairs) total += static_cast<int64_t>(pair_words_ * sizeof(uint64_t));
    if (p.sparse) total += static_cast<int64_t>(p.sparse->slots.capacity() * sizeof(uint64_t));
  }
  return total;
}

}  // namespace flax::search
