// AtomTable: interns ground atoms (predicate, argument tuple) into dense ids.
//
// Contract:
// - Ids are dense from 0 in insertion order and never change; arguments live in one flat array,
//   so interning allocates nothing per atom beyond amortised vector growth.
// - find() never inserts; insert() returns the existing id when the atom is already present.
// - The set is a base::IdHashTable of ids; each atom's hash is kept, so growing the table and
//   rejecting a probe rarely touch the arguments.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "base/id_hash_table.hpp"
#include "flax/lifted_task.hpp"

namespace flax::grounding {

class AtomTable {
 public:

  int32_t size() const { return static_cast<int32_t>(predicates_.size()); }
  PredicateId predicate(int32_t atom) const { return predicates_[atom]; }
  std::span<const ObjectId> args(int32_t atom) const {
    return {arguments_.data() + offsets_[atom], arguments_.data() + offsets_[atom + 1]};
  }

  int32_t find(PredicateId predicate, std::span<const ObjectId> args) const {
    const uint64_t hash = hash_of(predicate, args);
    return table_.probe(hash, [&](int32_t id) {
      return hashes_[id] == hash && equals(id, predicate, args);
    }).id;
  }

  // (id, inserted)
  std::pair<int32_t, bool> insert(PredicateId predicate, std::span<const ObjectId> args) {
    const uint64_t hash = hash_of(predicate, args);
    const base::IdHashTable::Probe probe = table_.probe(hash, [&](int32_t id) {
      return hashes_[id] == hash && equals(id, predicate, args);
    });
    if (probe.id >= 0) return {probe.id, false};
    const int32_t id = size();
    predicates_.push_back(predicate);
    arguments_.insert(arguments_.end(), args.begin(), args.end());
    offsets_.push_back(static_cast<uint32_t>(arguments_.size()));
    hashes_.push_back(hash);
    table_.place(probe.slot, id, [&](int32_t stored) { return hashes_[stored]; });
    return {id, true};
  }

  GroundAtom atom(int32_t id) const {
    auto a = args(id);
    return GroundAtom{predicate(id), std::vector<ObjectId>(a.begin(), a.end())};
  }

 private:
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

  std::vector<PredicateId> predicates_;
  std::vector<uint32_t> offsets_{0};
  std::vector<ObjectId> arguments_;
  std::vector<uint64_t> hashes_;
  base::IdHashTable table_;
};

}  // namespace flax::grounding
