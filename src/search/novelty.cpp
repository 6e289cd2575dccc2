#include "search/novelty.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <cstdlib>
#include <new>
#include <utility>

#include "search/search_work.hpp"

namespace flax::search {

NoveltyTables::NoveltyTables(int32_t num_facts, int max_width, int64_t pair_budget_bytes)
    : num_facts_(num_facts),
      max_width_(std::clamp(max_width, 1, 2)),
      pair_budget_bytes_(pair_budget_bytes) {
  const uint64_t n = static_cast<uint64_t>(num_facts);
  pair_words_ = (n * (n > 0 ? n - 1 : 0) / 2 + 63) / 64;
}

void NoveltyTableDeleter::operator()(uint64_t* p) const {
  if (p == nullptr) return;
  if (mapped_bytes > 0) {
    munmap(p, mapped_bytes);
  } else {
    std::free(p);
  }
}

NoveltyTables::Table NoveltyTables::zeroed_table(uint64_t words) {
  constexpr uint64_t kMapFromBytes = uint64_t{16} << 20;
  const uint64_t bytes = words * sizeof(uint64_t);
  if (bytes >= kMapFromBytes) {
    void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    return Table(static_cast<uint64_t*>(p), NoveltyTableDeleter{static_cast<size_t>(bytes)});
  }
  void* p = std::calloc(words, sizeof(uint64_t));
  if (p == nullptr) throw std::bad_alloc();
  return Table(static_cast<uint64_t*>(p), NoveltyTableDeleter{0});
}

NoveltyTables::Partition& NoveltyTables::partition(int32_t id) {
  if (id >= static_cast<int32_t>(partitions_.size())) partitions_.resize(id + 1);
  Partition& p = partitions_[id];
  if (p.facts.empty()) p.facts.assign((static_cast<size_t>(num_facts_) + 63) / 64, 0);
  if (max_width_ >= 2 && !p.pairs && !p.pairs_refused && pair_words_ > 0) {
    const int64_t bytes = static_cast<int64_t>(pair_words_ * sizeof(uint64_t));
    if (pair_bytes_used_ + bytes <= pair_budget_bytes_) {
      // Zero pages the kernel maps as bits are set, for a large table (see the header).
      p.pairs = zeroed_table(pair_words_);
      pair_bytes_used_ += bytes;
    } else {
      p.pairs_refused = true;
    }
  }
  return p;
}

int NoveltyTables::evaluate(int32_t id, std::span<const int32_t> facts,
                            const std::vector<int32_t>* new_facts) {
  Partition& p = partition(id);
  // The work (search/search_work.hpp): one unit a tuple looked at.
  const uint64_t n = facts.size();
  const uint64_t looked = new_facts ? new_facts->size() : n;
  count_search_work(looked + (p.pairs ? (new_facts ? looked * n : n * (n - 1) / 2) : 0));
  bool novel1 = false;
  bool novel2 = false;
  if (new_facts) {
    for (int32_t f : *new_facts) novel1 |= test_and_set(p.facts.data(), static_cast<uint64_t>(f));
    if (p.pairs) {
      uint64_t* pairs = p.pairs.get();
      for (int32_t f : *new_facts) {
        const uint64_t row = static_cast<uint64_t>(f) * static_cast<uint64_t>(f - 1) / 2;
        for (int32_t g : facts) {
          if (g < f) {
            novel2 |= test_and_set(pairs, row + static_cast<uint64_t>(g));
          } else if (g != f) {
            novel2 |= test_and_set(pairs, pair_index(f, g));
          }
        }
      }
    }
  } else {
    for (int32_t f : facts) novel1 |= test_and_set(p.facts.data(), static_cast<uint64_t>(f));
    if (p.pairs) {
      // Row by row: the pairs of facts[i] with the smaller facts lie in facts[i]'s row of the
      // triangle (facts come one per variable, in increasing id order, so the inner loop walks
      // one row forwards); pair_index() only for a pair out of that order.
      uint64_t* pairs = p.pairs.get();
      for (size_t i = 0; i < facts.size(); ++i) {
        const int32_t a = facts[i];
        const uint64_t row = static_cast<uint64_t>(a) * static_cast<uint64_t>(a - 1) / 2;
        for (size_t j = 0; j < i; ++j) {
          const int32_t b = facts[j];
          novel2 |= test_and_set(pairs, b < a ? row + static_cast<uint64_t>(b) : pair_index(a, b));
        }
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
  }
  return total;
}

}  // namespace flax::search
