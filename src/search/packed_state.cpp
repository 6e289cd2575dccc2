#include "search/packed_state.hpp"

#include <algorithm>
#include <numeric>

namespace flax::search {

namespace {

int bits_for(int domain_size) {
  int bits = 1;
  while (bits < 63 && (int64_t{1} << bits) < domain_size) ++bits;
  return bits;
}

}  // namespace

StatePacker::StatePacker(const GroundTask& task) {
  const int n = task.num_variables();
  slots_.resize(n);
  std::vector<int> bits(n);
  for (int v = 0; v < n; ++v) bits[v] = bits_for(task.variables[v].domain_size());

  // Widest first, then first fit: a simple bin packing that rarely wastes a word.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return bits[a] > bits[b]; });
  std::vector<int> used_bits;
  for (int v : order) {
    int word = 0;
    while (word < static_cast<int>(used_bits.size()) && used_bits[word] + bits[v] > 64) ++word;
    if (word == static_cast<int>(used_bits.size())) used_bits.push_back(0);
    slots_[v].word = word;
    slots_[v].shift = used_bits[word];
    slots_[v].mask = bits[v] == 64 ? ~PackedWord{0} : ((PackedWord{1} << bits[v]) - 1);
    used_bits[word] += bits[v];
  }
  num_words_ = std::max<int>(1, static_cast<int>(used_bits.size()));
}

void StatePacker::pack(std::span<const int32_t> values, PackedWord* packed) const {
  std::fill(packed, packed + num_words_, PackedWord{0});
  for (int v = 0; v < num_variables(); ++v) set(packed, v, values[v]);
}

void StatePacker::unpack(const PackedWord* packed, std::span<int32_t> values) const {
  for (int v = 0; v < num_variables(); ++v) values[v] = get(packed, v);
}

}  // namespace flax::search
