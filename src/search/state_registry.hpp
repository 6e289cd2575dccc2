// StateRegistry: every state a search has seen, stored once, packed, in one contiguous buffer.
//
// Contract: ids are dense from 0 in registration order and stable for the registry's lifetime.
// The set of registered states is a base::IdHashTable of ids (linear probing, load factor <= 0.5)
// that hashes and compares the packed words in place, so a state costs num_words * 8 bytes plus
// about 8 bytes of table.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "base/id_hash_table.hpp"
#include "search/heuristic.hpp"
#include "search/packed_state.hpp"

namespace flax::search {

class StateRegistry {
 public:
  explicit StateRegistry(const StatePacker& packer);

  // Registers the packed state (num_words words); returns its id and whether it is new.
  std::pair<StateId, bool> insert(const PackedWord* packed);

  const PackedWord* packed(StateId id) const {
    return buffer_.data() + static_cast<size_t>(id) * words_;
  }
  void unpack(StateId id, std::span<int32_t> values) const { packer_.unpack(packed(id), values); }

  int32_t size() const { return size_; }
  const StatePacker& packer() const { return packer_; }
  int64_t memory_bytes() const {
    return static_cast<int64_t>(buffer_.capacity() * sizeof(PackedWord) +
                                static_cast<size_t>(table_.memory_bytes()));
  }

 private:
  uint64_t hash(const PackedWord* packed) const;
  bool equal(const PackedWord* a, const PackedWord* b) const;

  const StatePacker& packer_;
  int words_;
  int32_t size_ = 0;
  std::vector<PackedWord> buffer_;
  base::IdHashTable table_;
};

}  // namespace flax::search
