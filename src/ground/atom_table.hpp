// AtomTable: interns ground atoms (predicate, argument tuple) into dense ids.
//
// Contract:
// - Ids are dense from 0 in insertion order and never change; arguments live in one flat array,
//   so interning allocates nothing per atom beyond amortised vector growth.
// - find() never inserts; insert() returns the existing id when the atom is already present.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "flax/lifted_task.hpp"

namespace flax::grounding {

class AtomTable {
 public:
  AtomTable() { slots_.assign(1024, -1); }

  int32_t size() const { return static_cast<int32_t>(predicates_.size()); }
  PredicateId predicate(int32_t atom) const { return predicates_[atom]; }
  std::span<const ObjectId> args(int32_t atom) const {
    return {arguments_.data() + offsets_[atom], arguments_.data() + offsets_[atom + 1]};
  }

  int32_t find(PredicateId predicate, std::span<const ObjectId> args) const {
    const uint64_t hash = hash_of(predicate, args);
    for (uint64_t slot = hash & mask();; slot = (slot + 1) & mask()) {
      const int32_t id = slots_[slot];
      if (id < 0) return -1;
      if (hashes_[id] == hash && equals(id, predicate, args)) return id;
    }
  }

  // (id, inserted)
  std::pair<int32_t, bool> insert(PredicateId predicate, std::span<const ObjectId> args) {
    const uint64_t hash = hash_of(predicate, args);
    uint64_t slot = hash & mask();
    for (;; slot = (slot + 1) & mask()) {
      const int32_t id = slots_[slot];
      if (id < 0) break;
      if (hashes_[id] == hash && equals(id, predicate, args)) return {id, false};
    }
    const int32_t id = size();
    predicates_.push_back(predicate);
    arguments_.insert(arguments_.end(), args.begin(), args.end());
    offsets_.push_back(static_cast<uint32_t>(arguments_.size()));
    hashes_.push_back(hash);
    slots_[slot] = id;
    if (static_cast<uint64_t>(size()) * 2 > slots_.size()) grow();
    return {id, true};
  }

  GroundAtom atom(int32_t id) const {
    auto a = args(id);
    return GroundAtom{predicate(id), std::vector<ObjectId>(a.begin(), a.end())};
  }

 private:
  uint64_t mask() const { return slots_.size() - 1; }

  static uint64_t hash_of(PredicateId predicate, std::span<const ObjectId> args) {
    uint64_t h = 0x9e3779b97f4a7c15ULL ^ static_cast<uint64_t>(static_cast<uint32_t>(predicate));
    for (ObjectId a : args) {
      h ^= static_cast<uint64_t>(static_cast<uint32_t>(a)) + 0x9e3779b97f4a7c15ULL + (h << 6) +
           (h >> 2);
      h *= 0xff51afd7ed558ccdULL;
    }
    h ^= h >> 33;
    return h;
  }

  bool equals(int32_t id, PredicateId predicate, std::span<const ObjectId> args) const {
    if (predicates_[id] != predicate) return false;
    const uint32_t begin = offsets_[id];
    if (offsets_[id + 1] - begin != args.size()) return false;
    for (size_t i = 0; i < args.size(); ++i) {
      if (arguments_[begin + i] != args[i]) return false;
    }
    return true;
  }

  void grow() {
    std::vector<int32_t> bigger(slots_.size() * 2, -1);
    const uint64_t new_mask = bigger.size() - 1;
    for (int32_t id = 0; id < size(); ++id) {
      uint64_t slot = hashes_[id] & new_mask;
      while (bigger[slot] >= 0) slot = (slot + 1) & new_mask;
      bigger[slot] = id;
    }
    slots_ = std::move(bigger);
  }

  std::vector<PredicateId> predicates_;
  std::vector<uint32_t> offsets_{0};
  std::vector<ObjectId> arguments_;
  std::vector<uint64_t> hashes_;
  std::vector<int32_t> slots_;
};

}  // namespace flax::grounding
