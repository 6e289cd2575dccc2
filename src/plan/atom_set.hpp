// AtomSet: the validator's state, a set of ground atoms with constant-time membership.
//
// Contract:
// - Membership, insertion and erasure cost O(1) expected and allocate nothing in the common case,
//   so a plan over a task with thousands of initial atoms validates in microseconds.
// - An atom is packed into one 64-bit key (predicate in the high bits, each argument in a fixed
//   width below) whenever the task's sizes allow; otherwise a byte-string key is used. The two
//   representations behave identically; `force_generic` selects the second one for tests.
// - Equality "atoms" (kEqualityPredicate) are never stored: callers decide them directly.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <unordered_set>
#include <vector>

#include "flax/lifted_task.hpp"

namespace flax::plan_internal {

class AtomSet {
 public:
  AtomSet(const Domain& domain, int num_objects, bool force_generic = false);

  bool contains(PredicateId predicate, std::span<const ObjectId> args) const;
  void insert(PredicateId predicate, std::span<const ObjectId> args);
  void erase(PredicateId predicate, std::span<const ObjectId> args);

  // Room for `count` atoms without rehashing.
  void reserve(size_t count);

  size_t size() const { return packed_ ? packed_size_ : generic_atoms_.size(); }
  bool packed() const { return packed_; }

 private:
  // Open addressing with linear probing; two key values are reserved as markers, and no packed
  // atom can take them because its predicate field is never all ones.
  static constexpr uint64_t kEmpty = ~uint64_t{0};
  static constexpr uint64_t kErased = ~uint64_t{0} - 1;

  uint64_t pack(PredicateId predicate, std::span<const ObjectId> args) const;
  std::string generic_key(PredicateId predicate, std::span<const ObjectId> args) const;
  size_t slot_of(uint64_t key) const;
  void grow();
  void rehash(size_t capacity);

  bool packed_ = false;
  int object_bits_ = 0;
  int predicate_shift_ = 0;
  std::vector<uint64_t> slots_;
  size_t packed_size_ = 0;
  size_t used_slots_ = 0;  // live keys plus erased markers: what limits probing
  std::unordered_set<std::string> generic_atoms_;
};

}  // namespace flax::plan_internal
