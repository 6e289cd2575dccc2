// The search work counter behind flax::search_work_done() (flax/expansion_hook.hpp): a per-thread
// count, in units of about one novelty pair test or one step of a relaxed exploration, that the
// engines' inner loops add to once per call (never per iteration), so that the count costs one
// thread-local add per evaluation. Deterministic: the same search counts the same work.
#pragma once

#include <cstdint>

namespace flax::search {

inline thread_local uint64_t search_work_units = 0;

inline void count_search_work(uint64_t units) { search_work_units += units; }

// What an expansion costs besides its successors and evaluations (unpacking, the applicable
// operators, the limit checks), and each generated successor besides its evaluation (packing,
// hashing, the engine's copies of the state). Estimates, not fitted: on SokomindPlus the novelty
// tests are most of the count and of the time, and the count runs at 550-650 million units a
// second on a full 18x18 task and on a pruned one alike (docs/methods.md, "Turns in work"); on
// MazeNamo, where these parts weigh more, at about 174 million.
inline constexpr uint64_t kExpansionWork = 32;
inline uint64_t successor_work(uint64_t num_variables) { return 16 + num_variables / 2; }

}  // namespace flax::search
