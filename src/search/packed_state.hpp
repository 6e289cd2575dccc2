// StatePacker: a state as a few 64-bit words instead of one int per variable.
//
// Contract: the layout is base::pack_variables() of the task's domain sizes (the one packing rule
// of Flax, also behind GroundingStats::state_bytes): ceil(log2(d)) bits per variable, never
// straddling a word, at least one word per state; get/set are one shift and one mask.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "base/state_packing.hpp"
#include "flax/ground_task.hpp"

namespace flax::search {

using PackedWord = uint64_t;

class StatePacker {
 public:
  explicit StatePacker(const GroundTask& task);

  int num_words() const { return num_words_; }
  int num_variables() const { return static_cast<int>(slots_.size()); }
  int64_t bytes_per_state() const { return int64_t{num_words_} * 8; }

  int32_t get(const PackedWord* packed, int var) const {
    const base::PackedSlot& s = slots_[var];
    return static_cast<int32_t>((packed[s.word] >> s.shift) & s.mask);
  }
  void set(PackedWord* packed, int var, int32_t value) const {
    const base::PackedSlot& s = slots_[var];
    packed[s.word] = (packed[s.word] & ~(s.mask << s.shift)) |
                     (static_cast<PackedWord>(value) << s.shift);
  }

  void pack(std::span<const int32_t> values, PackedWord* packed) const;
  void unpack(const PackedWord* packed, std::span<int32_t> values) const;

 private:
  std::vector<base::PackedSlot> slots_;
  int num_words_ = 0;
};

}  // namespace flax::search
