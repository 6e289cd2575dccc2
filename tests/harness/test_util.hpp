// Helpers shared by the harness tests: scratch folders and hand-made rows.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "flax/harness.hpp"

namespace flax::harness::testing {

// A fresh folder under the system temp dir, removed with the object.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "flax-bench-test-XXXXXX").string();
    char* made = mkdtemp(pattern.data());
    path_ = made != nullptr ? made : "";
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name), std::ios::binary) << text;
  }

 private:
  std::string path_;
};

// One step of a row, as the harness records it.
inline StepRecord make_step(StepKind kind, int64_t objects, std::optional<double> threshold,
                            double seconds, std::optional<double> ground_seconds,
                            SearchStatus status) {
  StepRecord step;
  step.step = kind;
  step.objects = objects;
  step.threshold = threshold;
  step.seconds = seconds;
  step.ground_seconds = ground_seconds;
  step.status = status;
  return step;
}

inline Row make_row(const std::string& suite, const std::string& task, const std::string& method,
                    int seed, double budget, bool solved, double time_s) {
  Row row;
  row.suite = suite;
  row.task = task;
  row.method = method;
  row.seed = seed;
  row.budget = budget;
  row.solved = solved;
  row.status = solved ? RunStatus::kSolved : RunStatus::kTimeLimit;
  row.time_s = time_s;
  row.planner_time_s = time_s * 0.9;
  return row;
}

}  // namespace flax::harness::testing
