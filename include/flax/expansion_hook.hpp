// A per-thread hook that every search engine calls once per expansion.
//
// The methods layer uses it to let two searches take turns on one core (MethodOptions::
// full_task_alongside, docs/methods.md): each runs on its own thread and, through its hook, hands
// the core to the other after a fixed number of expansions and waits for its turn to come back.
// A hook is installed for the current thread only, for the lifetime of a ScopedExpansionHook
// (nested hooks replace the outer one until they end). It may block; it must not throw. Without
// one, an expansion pays one thread-local read.
#pragma once

#include <cstdint>
#include <functional>

namespace flax {

// The search work this thread has done so far, in deterministic units of about one novelty pair
// test or one step of a relaxed exploration (a few nanoseconds here): every engine counts its
// evaluations, successors and expansions (src/search/search_work.hpp). The turns between two
// searches on one core can be counted in it instead of in expansions, whose cost differs
// several-fold between a pruned task and the full one (MethodOptions::alongside_turns).
uint64_t search_work_done();

class ScopedExpansionHook {
 public:
  explicit ScopedExpansionHook(std::function<void()> hook);
  ~ScopedExpansionHook();
  ScopedExpansionHook(const ScopedExpansionHook&) = delete;
  ScopedExpansionHook& operator=(const ScopedExpansionHook&) = delete;

 private:
  std::function<void()> hook_;
  const std::function<void()>* outer_;
};

}  // namespace flax
