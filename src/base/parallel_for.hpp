// parallel_for: runs a body once per index on a few threads; the one thread pool of Flax.
//
// Contract:
// - body(i) runs exactly once for every i in [0, count) unless the run stops early (below), on
//   at most `threads` threads, the calling thread being one of them (threads <= 1, or count <= 1:
//   everything runs on the calling thread, in index order). Indices are handed out one at a time
//   in increasing order, so long items balance; which thread runs an index is not deterministic,
//   so a body that needs a deterministic result writes it to slot i and the caller reads slots
//   in order afterwards.
// - A body may return bool: false stops the hand-out of further indices (bodies already running
//   finish). A body that throws stops the hand-out the same way, and parallel_for rethrows the
//   first exception on the calling thread once every thread has finished.
// - Returns only after every thread has been joined, on every path.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <type_traits>

namespace flax::base {

namespace internal {
// Runs worker() on `threads` threads (the caller's included) and joins them all.
void run_on_threads(int threads, const std::function<void()>& worker);
}  // namespace internal

template <class Body>
void parallel_for(size_t count, int threads, Body&& body) {
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::exception_ptr first_error;
  auto worker = [&] {
    while (!stop.load()) {
      const size_t i = next.fetch_add(1);
      if (i >= count) return;
      try {
        if constexpr (std::is_same_v<std::invoke_result_t<Body&, size_t>, bool>) {
          if (!body(i)) stop = true;
        } else {
          body(i);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!first_error) first_error = std::current_exception();
        stop = true;
      }
    }
  };
  const int used = count < 2 || threads < 2
                       ? 1
                       : static_cast<int>(std::min<size_t>(static_cast<size_t>(threads), count));
  if (used == 1) {
    worker();
  } else {
    internal::run_on_threads(used, worker);
  }
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace flax::base
