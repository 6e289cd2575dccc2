// The work meter: a per-thread count of the work a computation has done, in units that do not
// depend on the machine's speed or load (the portfolio's virtual clock, flax/portfolio.hpp).
//
// Work is counted where the code already polls its deadline: grounding's loops (atoms processed,
// action instances emitted, operators encoded, mutex candidates), the engines' set-up loops, the
// projection proof, and every expansion of every engine (LimitChecker::check; an expansion
// counts expansion_work_units() units, which run_search() sets from the ground task's size,
// since an evaluation walks the relaxed task). The GNN's scoring counts its node updates. The
// counts are deterministic: the same computation on the same input counts the same work at the
// same points, on any machine; only where a wall-clock deadline ends a computation does the
// total depend on timing.
//
// A meter is installed for the current thread only, for the lifetime of a ScopedWorkMeter. Without
// one, count_work() pays one thread-local read. The meter itself (WorkMeter::add) compares its
// count with a shared bound and requests its member's stop once it has passed it: the caller's
// next deadline poll then sees the stop (Deadline::with_stop), so the counting sites need no
// other change.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stop_token>

namespace flax {

// A point on the virtual clock: the work done, then the member index (which breaks ties: at
// equal work the lower index comes first). Members are fewer than 256.
inline uint64_t work_key(uint64_t work, uint64_t member) {
  constexpr uint64_t kMaxWork = (uint64_t{1} << 55) - 1;
  return ((work < kMaxWork ? work : kMaxWork) << 8) | (member & 255);
}

// Each meter fills cache lines of its own: the portfolio allocates one a member, side by side,
// and a member's thread writes its count at every grounding loop and expansion. Two counts on one
// line would bounce it between the cores at each write (false sharing). 128 bytes: two lines,
// since the adjacent-line prefetcher pairs them. On 12x12_toohard the change was within noise
// (docs/methods.md, "Determinism: the virtual clock"): the pure member's slowdown beside a flax
// member there is the cores' shared cache and memory bandwidth, not the meters.
inline constexpr size_t kWorkMeterAlignment = 128;

struct alignas(kWorkMeterAlignment) WorkMeter {
  // Written by the meter's own thread only; others may read it (the portfolio does).
  std::atomic<uint64_t> count{0};
  uint64_t member = 0;
  // The smallest key at which some member answered so far (no answer: the maximum).
  const std::atomic<uint64_t>* bound = nullptr;
  // Requested once the count has passed the bound.
  std::stop_source stop{std::nostopstate};

  void add(uint64_t units) {
    const uint64_t now = count.load(std::memory_order_relaxed) + units;
    count.store(now, std::memory_order_relaxed);
    if (bound != nullptr && work_key(now, member) > bound->load(std::memory_order_acquire)) {
      stop.request_stop();  // a no-op after the first time
    }
  }
};

namespace detail {
inline thread_local WorkMeter* current_work_meter = nullptr;
inline thread_local uint64_t expansion_units = 1;
}  // namespace detail

// Adds `units` to the current thread's meter, if any.
inline void count_work(uint64_t units) {
  if (WorkMeter* meter = detail::current_work_meter) meter->add(units);
}

// The units one expansion counts on this thread (at least 1; run_search() sets it).
inline uint64_t expansion_work_units() { return detail::expansion_units; }

class ScopedWorkMeter {
 public:
  explicit ScopedWorkMeter(WorkMeter* meter) : outer_(detail::current_work_meter) {
    detail::current_work_meter = meter;
  }
  ~ScopedWorkMeter() { detail::current_work_meter = outer_; }
  ScopedWorkMeter(const ScopedWorkMeter&) = delete;
  ScopedWorkMeter& operator=(const ScopedWorkMeter&) = delete;

 private:
  WorkMeter* outer_;
};

// Sets expansion_work_units() for the current thread while it lives.
class ScopedExpansionUnits {
 public:
  explicit ScopedExpansionUnits(uint64_t units) : outer_(detail::expansion_units) {
    detail::expansion_units = units > 0 ? units : 1;
  }
  ~ScopedExpansionUnits() { detail::expansion_units = outer_; }
  ScopedExpansionUnits(const ScopedExpansionUnits&) = delete;
  ScopedExpansionUnits& operator=(const ScopedExpansionUnits&) = delete;

 private:
  uint64_t outer_;
};

}  // namespace flax
