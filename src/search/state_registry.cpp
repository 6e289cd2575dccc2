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
    : packer_(packer), words_(packer.num_words()) {}

uint64_t StateRegistry::hash(const PackedWord* packed) const {
  uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (int i = 0; i < words_; ++i) h = mix(h ^ packed[i]) + static_cast<uint64_t>(i);
  return h;
}

bool StateRegistry::equal(const PackedWord* a, const PackedWord* b) const {
  return std::memcmp(a, b, static_cast<size_t>(words_) * sizeof(PackedWord)) == 0;
}

std::pair<StateId, bool> StateRegistry::insert(const PackedWord* state) {
  const base::IdHashTable::Probe probe =
      table_.probe(hash(state), [&](int32_t id) { return equal(packed(id), state); });
  if (probe.id >= 0) return {probe.id, false};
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
  ++size_;
  table_.place(probe.slot, id, [&](int32_t stored) { return hash(packed(stored)); });
  return {id, true};
}

}  // namespace flax::search
