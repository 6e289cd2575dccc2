#include "search/state_registry.hpp"

#include <algorithm>
#include <cstring>

#include "flax/errors.hpp"

namespace flax::search {

namespace {

inline uint64_t mix(uint64_t x) {
  // SplitMix64 finaliser: cheap and spreads low-entropy packed words over all bits.
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

}  // namespace

StateRegistry::StateRegistry(const StatePacker& packer)
    : packer_(packer), words_(packer.num_words()) {
  table_.assign(1024, -1);
  mask_ = table_.size() - 1;
}

uint64_t StateRegistry::hash(const PackedWord* packed) const {
  uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (int i = 0; i < words_; ++i) h = mix(h ^ packed[i]) + static_cast<uint64_t>(i);
  return h;
}

bool StateRegistry::equal(const PackedWord* a, const PackedWord* b) const {
  return std::memcmp(a, b, static_cast<size_t>(words_) * sizeof(PackedWord)) == 0;
}

void StateRegistry::grow() {
  std::vector<int32_t> bigger(table_.size() * 2, -1);
  const uint64_t mask = bigger.size() - 1;
  for (int32_t id : table_) {
    if (id < 0) continue;
    uint64_t slot = hash(packed(id)) & mask;
    while (bigger[slot] >= 0) slot = (slot + 1) & mask;
    bigger[slot] = id;
  }
  table_.swap(bigger);
  mask_ = mask;
}

std::pair<StateId, bool> StateRegistry::insert(const PackedWord* state) {
  uint64_t slot = hash(state) & mask_;
  while (true) {
    int32_t id = table_[slot];
    if (id < 0) break;
    if (equal(packed(id), state)) return {id, false};
    slot = (slot + 1) & mask_;
  }
  if (size_ == INT32_MAX) throw std::bad_alloc();
  // `state` may point into buffer_ (a caller re-inserting a stored state); copy before growing.
  const StateId id = size_;
  const size_t old = buffer_.size();
  if (state >= buffer_.data() && state < buffer_.data() + old) {
    std::vector<PackedWord> copy(state, state + words_);
    buffer_.insert(buffer_.end(), copy.begin(), copy.end());
  } else {
    buffer_.insert(buffer_.end(), state, state + words_);
  }
  table_[slot] = id;
  ++size_;
  if (static_cast<uint64_t>(size_) * 2 > table_.size()) grow();
  return {id, true};
}

}  // namespace flax::search
