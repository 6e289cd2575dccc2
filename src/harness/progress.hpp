// The benchmark's progress bar on stderr: done/total, successes so far, elapsed time and ETA.
//
// On a terminal it redraws one line with '\r' (at most ten times a second); elsewhere (a log
// file, CI) it prints a whole line every few seconds so that logs stay readable. Thread-safe.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace flax::harness {

class Progress {
 public:
  // `total` runs to do in this session; `skipped` were already done (resume).
  Progress(int64_t total, int64_t skipped, bool enabled);
  void finished(bool solved);
  // Prints a whole line (a warning) without tearing the bar.
  void message(const std::string& text);
  void done();

  // The bar's text for the given counts, without '\r' or newline (exposed for tests).
  static std::string line(int64_t done, int64_t total, int64_t solved, double elapsed_s);

 private:
  void draw(bool force);

  std::mutex mutex_;
  int64_t total_ = 0, skipped_ = 0, done_ = 0, solved_ = 0;
  bool enabled_ = true, tty_ = false, drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace flax::harness
