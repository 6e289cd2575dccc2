#include "harness/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace flax::harness {

namespace {

using Clock = std::chrono::steady_clock;

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  auto total = static_cast<int64_t>(std::llround(seconds));
  char text[32];
  if (total >= 3600) {
    std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", static_cast<long long>(total / 3600),
                  static_cast<long long>(total / 60 % 60), static_cast<long long>(total % 60));
  } else {
    std::snprintf(text, sizeof text, "%lld:%02lld", static_cast<long long>(total / 60),
                  static_cast<long long>(total % 60));
  }
  return text;
}

}  // namespace

Progress::Progress(int64_t total, int64_t skipped, bool enabled)
    : total_(total), skipped_(skipped), enabled_(enabled), tty_(isatty(STDERR_FILENO) != 0) {
  start_ = last_draw_ = Clock::now();
  if (enabled_ && skipped_ > 0) {
    std::fprintf(stderr, "flax bench: resuming: %lld runs already done, %lld to go\n",
                 static_cast<long long>(skipped_), static_cast<long long>(total_));
  }
}

std::string Progress::line(int64_t done, int64_t total, int64_t solved, double elapsed_s) {
  constexpr int kWidth = 24;
  int filled = total > 0 ? static_cast<int>(kWidth * done / total) : kWidth;
  std::string bar(static_cast<size_t>(filled), '#');
  bar.append(static_cast<size_t>(kWidth - filled), '.');
  double eta = done > 0 ? elapsed_s / static_cast<double>(done) * static_cast<double>(total - done)
                        : NAN;
  char text[160];
  std::snprintf(text, sizeof text, "[%s] %lld/%lld runs, %lld solved, %lld failed | %s elapsed, "
                "ETA %s", bar.c_str(), static_cast<long long>(done),
                static_cast<long long>(total), static_cast<long long>(solved),
                static_cast<long long>(done - solved), clock_text(elapsed_s).c_str(),
                done == total ? "0:00" : clock_text(eta).c_str());
  return text;
}

void Progress::draw(bool force) {
  if (!enabled_) return;
  auto now = Clock::now();
  double since_last = std::chrono::duration<double>(now - last_draw_).count();
  if (!force && since_last < (tty_ ? 0.1 : 5.0)) return;
  last_draw_ = now;
  std::string text = line(done_, total_, solved_,
                          std::chrono::duration<double>(now - start_).count());
  if (tty_) {
    std::fprintf(stderr, "\r%s\x1b[K", text.c_str());
    drawn_ = true;
  } else {
    std::fprintf(stderr, "flax bench: %s\n", text.c_str());
  }
  std::fflush(stderr);
}

void Progress::finished(bool solved) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  if (solved) ++solved_;
  draw(done_ == total_ && tty_);
}

void Progress::message(const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (tty_ && drawn_) std::fprintf(stderr, "\r\x1b[K");
  std::fprintf(stderr, "%s\n", text.c_str());
  drawn_ = false;
  draw(true);
}

void Progress::done() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!enabled_) return;
  if (tty_) {
    draw(true);
    std::fprintf(stderr, "\n");
  } else {
    draw(true);
  }
  std::fflush(stderr);
}

}  // namespace flax::harness
