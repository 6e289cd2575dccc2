// SetupPoller: the deadline inside an engine's set-up. On a ground task of millions of operators
// building the successor generator or the relaxed task's arrays takes seconds, so those loops
// poll like grounding's (ground/reachability.hpp, Poller): every 2^shift-th call reads the clock
// and throws SetupTimeUp once the deadline has passed. run_search() reports it as a time limit
// (flax/search.hpp), so no engine starts searching after its deadline.
#pragma once

#include <cstdint>

#include "flax/deadline.hpp"
#include "flax/work_meter.hpp"

namespace flax::search {

struct SetupTimeUp {};

class SetupPoller {
 public:
  explicit SetupPoller(const Deadline& deadline, int shift = 12)
      : deadline_(deadline), mask_((uint64_t{1} << shift) - 1) {}
  void operator()() {
    if ((++count_ & mask_) == 0) {
      count_work(mask_ + 1);  // the portfolio's virtual clock (flax/work_meter.hpp)
      check();
    }
  }
  // Reads the clock now.
  void check() const {
    if (deadline_.expired()) throw SetupTimeUp{};
  }

 private:
  const Deadline& deadline_;
  uint64_t mask_;
  uint64_t count_ = 0;
};

}  // namespace flax::search
