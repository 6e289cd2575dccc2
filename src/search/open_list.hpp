// Open lists for the engines.
//
// Contract: every list is deterministic. Entries with equal keys leave in insertion order (FIFO),
// so the same search on the same task expands the same states in the same order.
//   KeyedOpenList      a priority queue on (primary, secondary) keys, FIFO among ties. GBFS uses
//                      (h, 0) or (h, g); A* uses (f, h).
//   BucketOpenList     FIFO buckets on one small non-negative integer key (GBFS on h): O(1)
//                      push and amortised O(1) pop, 8 bytes per (parent, operator) entry.
//   AlternationOpenList several bucket lists taken in turn: the non-empty list with the lowest
//                      priority counter is popped and its counter incremented. boost() lowers the
//                      counters of the "preferred" lists, so that after progress the search
//                      follows preferred operators for a while (LAMA's boosting, +1000).
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace flax::search {

template <class Entry>
class KeyedOpenList {
 public:
  void push(int64_t primary, int64_t secondary, const Entry& entry) {
    heap_.push_back({primary, secondary, next_sequence_++, entry});
    std::push_heap(heap_.begin(), heap_.end(), Later{});
  }
  Entry pop() {
    std::pop_heap(heap_.begin(), heap_.end(), Later{});
    Entry entry = heap_.back().entry;
    heap_.pop_back();
    return entry;
  }
  // Keys of the entry pop() would return.
  int64_t top_primary() const { return heap_.front().primary; }
  bool empty() const { return heap_.empty(); }
  size_t size() const { return heap_.size(); }
  int64_t memory_bytes() const { return static_cast<int64_t>(heap_.capacity() * sizeof(Item)); }
  void clear() { heap_.clear(); }

 private:
  struct Item {
    int64_t primary;
    int64_t secondary;
    uint64_t sequence;
    Entry entry;
  };
  // std heaps keep the "largest" on top: an item is larger when it should leave first.
  struct Later {
    bool operator()(const Item& a, const Item& b) const {
      if (a.primary != b.primary) return a.primary > b.primary;
      if (a.secondary != b.secondary) return a.secondary > b.secondary;
      return a.sequence > b.sequence;
    }
  };
  std::vector<Item> heap_;
  uint64_t next_sequence_ = 0;
};

template <class Entry>
class BucketOpenList {
 public:
  void push(int64_t key, const Entry& entry) {
    if (key >= static_cast<int64_t>(buckets_.size())) buckets_.resize(key + 1);
    buckets_[key].items.push_back(entry);
    if (key < lowest_) lowest_ = key;
    ++size_;
  }
  // Precondition: !empty().
  Entry pop() {
    while (buckets_[lowest_].head == buckets_[lowest_].items.size()) ++lowest_;
    Bucket& bucket = buckets_[lowest_];
    Entry entry = bucket.items[bucket.head++];
    if (bucket.head == bucket.items.size()) {
      bucket.items.clear();
      bucket.head = 0;
    }
    --size_;
    return entry;
  }
  bool empty() const { return size_ == 0; }
  size_t size() const { return size_; }
  int64_t memory_bytes() const {
    int64_t total = static_cast<int64_t>(buckets_.capacity() * sizeof(Bucket));
    for (const Bucket& b : buckets_) total += static_cast<int64_t>(b.items.capacity() * sizeof(Entry));
    return total;
  }

 private:
  struct Bucket {
    std::vector<Entry> items;
    size_t head = 0;
  };
  std::vector<Bucket> buckets_;
  int64_t lowest_ = std::numeric_limits<int64_t>::max();
  size_t size_ = 0;
};

template <class Entry>
class AlternationOpenList {
 public:
  // Adds a sub-list; `preferred` marks the lists that boost() favours. Returns its index.
  int add_list(bool preferred) {
    lists_.emplace_back();
    priorities_.push_back(0);
    preferred_.push_back(preferred);
    return static_cast<int>(lists_.size()) - 1;
  }
  void push(int list, int64_t key, const Entry& entry) { lists_[list].push(key, entry); }
  bool empty() const {
    for (const auto& list : lists_) {
      if (!list.empty()) return false;
    }
    return true;
  }
  // Precondition: !empty().
  Entry pop() {
    int best = -1;
    for (int i = 0; i < static_cast<int>(lists_.size()); ++i) {
      if (lists_[i].empty()) continue;
      if (best < 0 || priorities_[i] < priorities_[best]) best = i;
    }
    ++priorities_[best];
    return lists_[best].pop();
  }
  void boost(int64_t amount) {
    for (size_t i = 0; i < lists_.size(); ++i) {
      if (preferred_[i]) priorities_[i] -= amount;
    }
  }
  int num_lists() const { return static_cast<int>(lists_.size()); }
  size_t size() const {
    size_t total = 0;
    for (const auto& list : lists_) total += list.size();
    return total;
  }
  int64_t memory_bytes() const {
    int64_t total = 0;
    for (const auto& list : lists_) total += list.memory_bytes();
    return total;
  }
  int64_t priority(int list) const { return priorities_[list]; }

 private:
  std::vector<BucketOpenList<Entry>> lists_;
  std::vector<int64_t> priorities_;
  std::vector<bool> preferred_;
};

}  // namespace flax::search
