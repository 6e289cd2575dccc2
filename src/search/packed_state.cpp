#include "search/packed_state.hpp"

#include <algorithm>
#include <utility>

namespace flax::search {

StatePacker::StatePacker(const GroundTask& task) {
  std::vector<int> domain_sizes(task.variables.size());
  for (size_t v = 0; v < task.variables.size(); ++v) {
    domain_sizes[v] = task.variables[v].domain_size();
  }
  base::PackedLayout layout = base::pack_variables(domain_sizes);
  slots_ = std::move(layout.slots);
  num_words_ = layout.num_words;
}

void StatePacker::pack(std::span<const int32_t> values, PackedWord* packed) const {
  std::fill(packed, packed + num_words_, PackedWord{0});
  for (int v = 0; v < num_variables(); ++v) set(packed, v, values[v]);
}

void StatePacker::unpack(const PackedWord* packed, std::span<int32_t> values) const {
  for (int v = 0; v < num_variables(); ++v) values[v] = get(packed, v);
}

}  // namespace flax::search
