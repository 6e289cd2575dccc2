#include "base/parallel_for.hpp"

#include <thread>
#include <vector>

namespace flax::base::internal {

void run_on_threads(int threads, const std::function<void()>& worker) {
  std::vector<std::thread> pool;
  pool.reserve(static_cast<size_t>(threads - 1));
  // The worker catches the body's exceptions itself, so only thread creation can throw here;
  // the guard joins whatever was started before rethrowing.
  struct JoinAll {
    std::vector<std::thread>& pool;
    ~JoinAll() {
      for (std::thread& thread : pool) {
        if (thread.joinable()) thread.join();
      }
    }
  } join_all{pool};
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
}

}  // namespace flax::base::internal
