#include "plan/atom_set.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

namespace flax::plan_internal {

namespace {

uint64_t mix(uint64_t key) {
  // A 64-bit finalizer: packed keys differ mostly in their low bits, which must reach every bit
  // of the slot index.
  key ^= key >> 33;
  key *= 0xff51afd7ed558ccdULL;
  key ^= key >> 33;
  key *= 0xc4ceb9fe1a85ec53ULL;
  key ^= key >> 33;
  return key;
}

}  // namespace

AtomSet::AtomSet(const Domain& domain, int num_objects, bool force_generic) {
  int max_arity = 0;
  for (const Predicate& predicate : domain.predicates) {
    max_arity = std::max(max_arity, predicate.arity());
  }
  object_bits_ = std::max(1, static_cast<int>(std::bit_width(static_cast<uint32_t>(num_objects))));
  // bit_width(n) rather than bit_width(n - 1): the predicate field then never is all ones.
  const int predicate_bits = std::max(
      1, static_cast<int>(std::bit_width(static_cast<uint32_t>(domain.predicates.size()))));
  predicate_shift_ = max_arity * object_bits_;
  packed_ = !force_generic && predicate_shift_ + predicate_bits <= 64;
  if (packed_) slots_.assign(64, kEmpty);
}

uint64_t AtomSet::pack(PredicateId predicate, std::span<const ObjectId> args) const {
  uint64_t key = 0;
  for (ObjectId arg : args) key = (key << object_bits_) | static_cast<uint64_t>(arg);
  // Arguments fill the low bits from a fixed origin, so atoms of different arities never meet.
  return key | static_cast<uint64_t>(predicate) << predicate_shift_;
}

std::string AtomSet::generic_key(PredicateId predicate, std::span<const ObjectId> args) const {
  std::string key((args.size() + 1) * sizeof(int32_t), '\0');
  std::memcpy(key.data(), &predicate, sizeof(int32_t));
  if (!args.empty()) std::memcpy(key.data() + sizeof(int32_t), args.data(), args.size_bytes());
  return key;
}

size_t AtomSet::slot_of(uint64_t key) const {
  const size_t mask = slots_.size() - 1;
  size_t slot = mix(key) & mask;
  while (slots_[slot] != kEmpty && slots_[slot] != key) slot = (slot + 1) & mask;
  return slot;
}

void AtomSet::rehash(size_t capacity) {
  std::vector<uint64_t> old = std::move(slots_);
  slots_.assign(capacity, kEmpty);
  for (uint64_t key : old) {
    if (key != kEmpty && key != kErased) slots_[slot_of(key)] = key;
  }
  used_slots_ = packed_size_;
}

void AtomSet::grow() {
  // Erased markers vanish in the rehash, so a table full of them may keep its size.
  size_t capacity = slots_.size();
  while (packed_size_ * 4 + 4 > capacity) capacity *= 2;
  rehash(capacity);
}

void AtomSet::reserve(size_t count) {
  if (!packed_) {
    generic_atoms_.reserve(count);
    return;
  }
  // grow() triggers at half load; leave room for a plan's additions as well.
  size_t capacity = slots_.size();
  while (capacity < 4 * count) capacity *= 2;
  if (capacity > slots_.size()) rehash(capacity);
}

bool AtomSet::contains(PredicateId predicate, std::span<const ObjectId> args) const {
  if (!packed_) return generic_atoms_.count(generic_key(predicate, args)) > 0;
  return slots_[slot_of(pack(predicate, args))] != kEmpty;
}

void AtomSet::insert(PredicateId predicate, std::span<const ObjectId> args) {
  if (!packed_) {
    generic_atoms_.insert(generic_key(predicate, args));
    return;
  }
  const uint64_t key = pack(predicate, args);
  const size_t slot = slot_of(key);
  if (slots_[slot] == key) return;
  // Erased markers are not reused here; grow() sweeps them out when they crowd the table.
  slots_[slot] = key;
  ++packed_size_;
  ++used_slots_;
  if (used_slots_ * 2 > slots_.size()) grow();
}

void AtomSet::erase(PredicateId predicate, std::span<const ObjectId> args) {
  if (!packed_) {
    generic_atoms_.erase(generic_key(predicate, args));
    return;
  }
  const size_t slot = slot_of(pack(predicate, args));
  if (slots_[slot] == kEmpty) return;
  slots_[slot] = kErased;
  --packed_size_;
}

}  // namespace flax::plan_internal
