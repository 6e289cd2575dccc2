// BucketQueue: the min-priority queue of the Dijkstra-like sweeps over the delete relaxation
// (h^max, h^add, h^FF, LM-cut): int32 items on non-negative integer keys.
//
// Contract:
// - Keys below kBucketLimit go into one bucket per key (O(1) push, amortised O(1) pop); larger
//   keys, which only general action costs produce, into a binary heap. Every heap key exceeds
//   every bucket key, so draining the buckets first keeps the order.
// - pop() returns an entry of the smallest key. Among equal bucket keys the entry pushed last
//   leaves first (LIFO); heap entries leave in (key, item) order. Callers break supporter ties by
//   this order, so it is part of the contract (and why kBucketLimit is a parameter: moving it
//   would reorder entries between the two).
// - A push below the current minimum is allowed (LM-cut repairs h^max after a cut) and moves the
//   scan back; a sweep that never does so pays nothing for it.
// - clear() keeps every allocation: a sweep per state allocates nothing once the queue is sized.
// - Stale entries are the caller's business (lazy deletion: compare the key with the item's
//   current cost after pop()).
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace flax::base {

template <int64_t kBucketLimit>
class BucketQueue {
 public:
  void push(int64_t key, int32_t item) {
    ++size_;
    if (key < kBucketLimit) {
      if (key >= static_cast<int64_t>(buckets_.size())) buckets_.resize(key + 1);
      buckets_[key].push_back(item);
      if (key > highest_) highest_ = key;
      if (key < current_) current_ = key;
    } else {
      heap_.emplace_back(key, item);
      std::push_heap(heap_.begin(), heap_.end(), std::greater<>{});
    }
  }

  bool empty() const { return size_ == 0; }
  size_t size() const { return size_; }

  // (key, item). Precondition: !empty().
  std::pair<int64_t, int32_t> pop() {
    --size_;
    while (current_ <= highest_) {
      std::vector<int32_t>& bucket = buckets_[current_];
      if (!bucket.empty()) {
        const int32_t item = bucket.back();
        bucket.pop_back();
        return {current_, item};
      }
      ++current_;
    }
    // Unreachable when the precondition holds; spelled out so that no path reads heap_.back()
    // of an empty heap.
    if (heap_.empty()) return {kBucketLimit, -1};
    const std::pair<int64_t, int32_t> top = heap_.front();
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>{});
    heap_.pop_back();
    return top;
  }

  void clear() {
    // Buckets below current_ are empty: the scan passed them, and a lower push moves it back.
    for (int64_t b = current_; b <= highest_; ++b) buckets_[b].clear();
    heap_.clear();
    current_ = 0;
    highest_ = -1;
    size_ = 0;
  }

 private:
  std::vector<std::vector<int32_t>> buckets_;
  int64_t current_ = 0;   // no bucket below it holds an entry
  int64_t highest_ = -1;  // no bucket above it holds an entry
  size_t size_ = 0;
  std::vector<std::pair<int64_t, int32_t>> heap_;
};

}  // namespace flax::base
