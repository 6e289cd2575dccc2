#include "base/state_packing.hpp"

#include <algorithm>
#include <bit>
#include <numeric>

namespace flax::base {

int packed_bits(int64_t domain_size) {
  if (domain_size <= 1) return 0;
  return std::bit_width(static_cast<uint64_t>(domain_size - 1));
}

PackedLayout pack_variables(std::span<const int> domain_sizes) {
  const int n = static_cast<int>(domain_sizes.size());
  PackedLayout layout;
  layout.slots.resize(n);
  std::vector<int> bits(n);
  for (int v = 0; v < n; ++v) bits[v] = packed_bits(domain_sizes[v]);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return bits[a] > bits[b]; });
  std::vector<int> used_bits;
  for (int v : order) {
    if (bits[v] == 0) continue;  // slot stays {0, 0, 0}: reads 0, stores nothing
    int word = 0;
    while (word < static_cast<int>(used_bits.size()) && used_bits[word] + bits[v] > 64) ++word;
    if (word == static_cast<int>(used_bits.size())) used_bits.push_back(0);
    PackedSlot& slot = layout.slots[v];
    slot.word = word;
    slot.shift = used_bits[word];
    slot.mask = bits[v] >= 64 ? ~uint64_t{0} : ((uint64_t{1} << bits[v]) - 1);
    used_bits[word] += bits[v];
  }
  layout.num_words = std::max(1, static_cast<int>(used_bits.size()));
  return layout;
}

}  // namespace flax::base
