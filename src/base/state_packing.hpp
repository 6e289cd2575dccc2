// State packing: where each finite-domain variable lives inside a state of 64-bit words.
//
// Contract (the one rule every room uses: the grounder's GroundingStats::state_bytes, the
// search's StatePacker and every reported "bytes per state"):
// - A variable with domain size d takes ceil(log2(d)) bits: 0 for d <= 1 (its only value is 0
//   and needs no storage), 1 for d = 2, 2 for d = 3 or 4, and so on.
// - Variables never straddle two words: widest first (ties in variable order), each into the
//   first word with room, so reading a variable is one shift and one mask.
// - A state takes at least one word, even when no variable needs a bit: a registry stores states
//   as rows of words and a row of zero words could not be told apart from its neighbours.
// - A pure function of the domain sizes, hence deterministic; depends on nothing in Flax.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace flax::base {

struct PackedSlot {
  int32_t word = 0;
  int32_t shift = 0;
  uint64_t mask = 0;  // 0 for a variable of one value
};

struct PackedLayout {
  std::vector<PackedSlot> slots;  // per variable
  int num_words = 1;
  int64_t bytes_per_state() const { return int64_t{num_words} * 8; }
};

// Bits variable of `domain_size` values takes (see the contract).
int packed_bits(int64_t domain_size);

PackedLayout pack_variables(std::span<const int> domain_sizes);

}  // namespace flax::base
