#include "cli/budget_guard.hpp"

#include <fcntl.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "flax/errors.hpp"

namespace flax::cli {
namespace {

using Clock = std::chrono::steady_clock;

// Seconds since the kernel started this process; 0 when /proc cannot tell.
double seconds_since_start() {
  std::ifstream in("/proc/self/stat");
  std::string stat;
  std::getline(in, stat);
  // Field 2 (the command name) may hold spaces and parentheses: count fields after the last ')'.
  const size_t close = stat.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream fields(stat.substr(close + 1));
  std::string field;
  unsigned long long start_ticks = 0;
  for (int i = 3; i <= 22 && fields >> field; ++i) {
    if (i == 22) start_ticks = std::strtoull(field.c_str(), nullptr, 10);
  }
  const long ticks_per_second = sysconf(_SC_CLK_TCK);
  timespec now{};
  if (start_ticks == 0 || ticks_per_second <= 0 || clock_gettime(CLOCK_BOOTTIME, &now) != 0) {
    return 0;
  }
  const double elapsed = static_cast<double>(now.tv_sec) + now.tv_nsec * 1e-9 -
                         static_cast<double>(start_ticks) / ticks_per_second;
  // A clock step or a container's odd boot time must not swallow the budget.
  return elapsed > 0 && elapsed < 60 ? elapsed : 0;
}

// With read(2) into a stack buffer: the guard thread allocates nothing until it fires, so it never
// makes malloc reserve an arena for it (64 MB of address space, which --memory-limit counts).
int64_t resident_kb() {
  const int fd = open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char text[128];
  const ssize_t n = read(fd, text, sizeof text - 1);
  close(fd);
  if (n <= 0) return 0;
  text[n] = '\0';
  // statm: total program size, then the resident set, in pages.
  const char* resident = std::strchr(text, ' ');
  if (resident == nullptr) return 0;
  const long long pages = std::strtoll(resident + 1, nullptr, 10);
  return static_cast<int64_t>(pages) * (sysconf(_SC_PAGESIZE) / 1024);
}

}  // namespace

Clock::time_point process_start() {
  static const Clock::time_point start =
      Clock::now() - std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(seconds_since_start()));
  return start;
}

double exit_reserve_seconds() {
  // Writing the result and the stats file takes about a millisecond; the kernel frees the
  // resident pages at exit at roughly 10 GB/s on the machines measured (docs/hardening.md).
  // Both are doubled for a loaded machine.
  const double gigabytes = static_cast<double>(resident_kb()) / (1024.0 * 1024.0);
  return 0.004 + 0.2 * gigabytes;
}

BudgetGuard::BudgetGuard(Clock::time_point end, std::function<void()> on_expiry)
    : end_(end), on_expiry_(std::move(on_expiry)), thread_([this] { watch(); }) {}

BudgetGuard::~BudgetGuard() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    claimed_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

bool BudgetGuard::claim() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (fired_) {
    // The guard holds the lock no longer than to write the outputs and exit; this thread must
    // not write anything meanwhile.
    for (;;) wake_.wait(lock);
  }
  claimed_ = true;
  lock.unlock();
  wake_.notify_all();
  return true;
}

void BudgetGuard::watch() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!claimed_) {
    // Re-read the resident set now and then: the reserve grows with the search space.
    const auto fire_at = end_ - std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(exit_reserve_seconds()));
    const auto now = Clock::now();
    if (now >= fire_at) {
      fired_ = true;
      on_expiry_();
      std::fflush(nullptr);
      std::_Exit(static_cast<int>(ExitCode::kOutOfTime));
    }
    wake_.wait_for(lock, std::min<Clock::duration>(fire_at - now, std::chrono::milliseconds(20)));
  }
}

int finish(int code) {
  std::fflush(nullptr);
#if !defined(FLAX_SANITIZED)
  std::_Exit(code);
#endif
  return code;
}

}  // namespace flax::cli
