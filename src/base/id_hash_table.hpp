// IdHashTable: the open-addressing set of dense ids behind the atom table (grounding) and the
// state registry (search). The keys live with the caller (atoms in flat argument arrays, states
// as rows of packed words); the table stores only their ids, so an entry costs 4 bytes of slot
// and load <= 1/2 keeps about 8 bytes per key.
//
// Contract:
// - Linear probing over a power-of-two number of slots (at least 1024), load factor <= 1/2.
// - probe(hash, is_key) visits the slots of `hash` in order and returns either the id for which
//   is_key(id) held, or the empty slot where the key belongs. place(slot, id, hash_of) stores a
//   new id there, then grows (doubling) when the load would exceed 1/2, re-placing every id by
//   hash_of(id). Between probe() and place() the caller may store the new key, so that hash_of
//   can see it; any other change to the table in between invalidates the slot.
// - Ids are dense in placement order: the n-th place() stores id n - 1 (both users number their
//   keys so). Growing re-places them in id order, so it reads the caller's keys sequentially.
//   The table never renumbers ids, so nothing outside it depends on its layout.
// - No erasure (neither user needs it; the validator's AtomSet, which does, keeps its own table).
#pragma once

#include <cstdint>
#include <vector>

namespace flax::base {

class IdHashTable {
 public:
  struct Probe {
    int32_t id;     // the id found, or -1
    uint64_t slot;  // where a new id goes when id < 0
  };

  IdHashTable() : slots_(1024, -1), mask_(1023) {}

  template <class IsKey>
  Probe probe(uint64_t hash, IsKey&& is_key) const {
    for (uint64_t slot = hash & mask_;; slot = (slot + 1) & mask_) {
      const int32_t id = slots_[slot];
      if (id < 0) return {-1, slot};
      if (is_key(id)) return {id, slot};
    }
  }

  template <class HashOf>
  void place(uint64_t slot, int32_t id, HashOf&& hash_of) {
    slots_[slot] = id;
    ++size_;
    if (size_ * 2 > slots_.size()) grow(hash_of);
  }

  size_t size() const { return size_; }
  int64_t memory_bytes() const { return static_cast<int64_t>(slots_.capacity() * sizeof(int32_t)); }

 private:
  template <class HashOf>
  void grow(HashOf&& hash_of) {
    std::vector<int32_t> bigger(slots_.size() * 2, -1);
    const uint64_t mask = bigger.size() - 1;
    for (int32_t id = 0; id < static_cast<int32_t>(size_); ++id) {
      uint64_t slot = hash_of(id) & mask;
      while (bigger[slot] >= 0) slot = (slot + 1) & mask;
      bigger[slot] = id;
    }
    slots_.swap(bigger);
    mask_ = mask;
  }

  std::vector<int32_t> slots_;
  uint64_t mask_;
  size_t size_ = 0;
};

}  // namespace flax::base
