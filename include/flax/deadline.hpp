// Deadline: the one wall-clock budget that flows from the CLI into every engine.
//
// Engines poll expired() often enough (every few hundred expansions at most) that a run never
// overshoots by more than a few milliseconds. A default-constructed Deadline never expires.
#pragma once

#include <chrono>
#include <limits>

namespace flax {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  Deadline() : end_(Clock::time_point::max()) {}
  explicit Deadline(Clock::time_point end) : end_(end) {}

  // A deadline `seconds` from now; a non-positive or infinite value means "already expired" and
  // "never", respectively.
  static Deadline in_seconds(double seconds) {
    if (seconds == std::numeric_limits<double>::infinity()) return Deadline();
    auto now = Clock::now();
    if (seconds <= 0) return Deadline(now);
    return Deadline(now + std::chrono::duration_cast<Clock::duration>(
                              std::chrono::duration<double>(seconds)));
  }

  static Deadline never() { return Deadline(); }

  bool expired() const { return end_ != Clock::time_point::max() && Clock::now() >= end_; }
  bool unlimited() const { return end_ == Clock::time_point::max(); }

  // Seconds left (0 when expired, +inf when unlimited).
  double remaining_seconds() const {
    if (unlimited()) return std::numeric_limits<double>::infinity();
    auto left = std::chrono::duration<double>(end_ - Clock::now()).count();
    return left > 0 ? left : 0.0;
  }

  // The earlier of this deadline and one `seconds` from now.
  Deadline sooner(double seconds) const {
    Deadline other = in_seconds(seconds);
    return other.end_ < end_ ? other : *this;
  }

  Clock::time_point end() const { return end_; }

 private:
  Clock::time_point end_;
};

}  // namespace flax
