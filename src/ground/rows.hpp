// Rows: the grounder's compressed lists (CSR), one row of int32 values per operator instance or
// per atom, shared by every stage after reachability.
//
// Contract: row r is values[begin[r] .. begin[r + 1]); rows are appended in order with
// close_row(). invert() turns "instance -> atoms" into "atom -> instances", skipping dead
// instances, with every atom's instances in increasing order.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

namespace flax::grounding {

struct Rows {
  std::vector<uint32_t> begin{0};
  std::vector<int32_t> values;
  std::span<const int32_t> row(size_t r) const {
    return {values.data() + begin[r], values.data() + begin[r + 1]};
  }
  void close_row() { begin.push_back(static_cast<uint32_t>(values.size())); }
  size_t size() const { return begin.size() - 1; }
};

inline Rows invert(const Rows& source, size_t num_atoms, const std::vector<uint8_t>& alive) {
  std::vector<uint32_t> count(num_atoms + 1, 0);
  for (size_t op = 0; op < source.size(); ++op) {
    if (!alive[op]) continue;
    for (int32_t atom : source.row(op)) ++count[atom + 1];
  }
  Rows rows;
  rows.begin.assign(num_atoms + 1, 0);
  for (size_t a = 0; a < num_atoms; ++a) rows.begin[a + 1] = rows.begin[a] + count[a + 1];
  rows.values.assign(rows.begin[num_atoms], 0);
  std::vector<uint32_t> fill(rows.begin.begin(), rows.begin.end() - 1);
  for (size_t op = 0; op < source.size(); ++op) {
    if (!alive[op]) continue;
    for (int32_t atom : source.row(op)) rows.values[fill[atom]++] = static_cast<int32_t>(op);
  }
  return rows;
}

inline bool contains(std::span<const int32_t> sorted, int32_t value) {
  return std::binary_search(sorted.begin(), sorted.end(), value);
}

}  // namespace flax::grounding
