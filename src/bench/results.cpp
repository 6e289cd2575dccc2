// Result rows as JSON Lines: one object per line, appended with one write(2) per row.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "flax/bench.hpp"
#include "flax/errors.hpp"

namespace flax::bench {

using nlohmann::json;

std::string Row::key() const {
  return suite + '\t' + task + '\t' + method + '\t' + std::to_string(seed);
}

std::string row_to_json(const Row& row) {
  json j;
  j["suite"] = row.suite;
  j["task"] = row.task;
  j["method"] = row.method;
  j["seed"] = row.seed;
  j["budget"] = row.budget;
  j["status"] = row.status;
  j["solved"] = row.solved;
  j["time_s"] = row.time_s;
  j["planner_time_s"] = row.planner_time_s ? json(*row.planner_time_s) : json(nullptr);
  j["plan_length"] = row.plan_length;
  j["plan_cost"] = row.plan_cost;
  j["objects_total"] = row.objects_total ? json(*row.objects_total) : json(nullptr);
  json steps = json::array();
  for (const StepRecord& step : row.steps) {
    json s;
    s["step"] = step.step;
    s["objects"] = step.objects;
    s["threshold"] = step.threshold ? json(*step.threshold) : json(nullptr);
    s["seconds"] = step.seconds;
    if (step.ground_seconds) s["ground_seconds"] = *step.ground_seconds;
    s["status"] = step.status;
    steps.push_back(std::move(s));
  }
  j["steps"] = std::move(steps);
  j["peak_memory_kb"] = row.peak_memory_kb;
  j["exit_code"] = row.exit_code;
  j["signal"] = row.signal;
  j["error"] = row.error;
  j["harness_overhead_s"] = row.harness_overhead_s;
  j["cpu_s"] = row.cpu_s;
  j["model"] = row.model;
  // Invalid UTF-8 in an error text (a child's stderr) must not make a row unwritable.
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

namespace {

template <typename T>
T field(const json& j, const char* name, const std::string& where) {
  auto it = j.find(name);
  if (it == j.end()) {
    throw FlaxError(ExitCode::kBadInput, where + ": row has no \"" + std::string(name) + "\"");
  }
  try {
    return it->get<T>();
  } catch (const json::exception&) {
    throw FlaxError(ExitCode::kBadInput,
                    where + ": row field \"" + std::string(name) + "\" has the wrong type");
  }
}

template <typename T>
T optional_field(const json& j, const char* name, T fallback) {
  auto it = j.find(name);
  if (it == j.end() || it->is_null()) return fallback;
  try {
    return it->get<T>();
  } catch (const json::exception&) {
    return fallback;
  }
}

}  // namespace

Row row_from_json(std::string_view line, const std::string& where) {
  json j;
  try {
    j = json::parse(line);
  } catch (const json::parse_error& e) {
    throw FlaxError(ExitCode::kBadInput, where + ": not a JSON row: " + e.what());
  }
  if (!j.is_object()) throw FlaxError(ExitCode::kBadInput, where + ": not a JSON object");
  Row row;
  row.suite = field<std::string>(j, "suite", where);
  row.task = field<std::string>(j, "task", where);
  row.method = field<std::string>(j, "method", where);
  row.seed = field<int>(j, "seed", where);
  row.budget = field<double>(j, "budget", where);
  row.status = field<std::string>(j, "status", where);
  row.solved = field<bool>(j, "solved", where);
  row.time_s = field<double>(j, "time_s", where);
  if (auto it = j.find("planner_time_s"); it != j.end() && it->is_number()) {
    row.planner_time_s = it->get<double>();
  }
  row.plan_length = optional_field<int64_t>(j, "plan_length", 0);
  row.plan_cost = optional_field<int64_t>(j, "plan_cost", 0);
  if (auto it = j.find("objects_total"); it != j.end() && it->is_number_integer()) {
    row.objects_total = it->get<int64_t>();
  }
  if (auto it = j.find("steps"); it != j.end() && it->is_array()) {
    for (const json& s : *it) {
      if (!s.is_object()) continue;
      StepRecord step;
      step.step = optional_field<std::string>(s, "step", "");
      step.objects = optional_field<int64_t>(s, "objects", 0);
      if (auto t = s.find("threshold"); t != s.end() && t->is_number()) {
        step.threshold = t->get<double>();
      }
      step.seconds = optional_field<double>(s, "seconds", 0);
      if (auto g = s.find("ground_seconds"); g != s.end() && g->is_number()) {
        step.ground_seconds = g->get<double>();
      }
      step.status = optional_field<std::string>(s, "status", "");
      row.steps.push_back(std::move(step));
    }
  }
  row.peak_memory_kb = optional_field<int64_t>(j, "peak_memory_kb", 0);
  row.exit_code = optional_field<int>(j, "exit_code", -1);
  row.signal = optional_field<int>(j, "signal", 0);
  row.error = optional_field<std::string>(j, "error", "");
  row.harness_overhead_s = optional_field<double>(j, "harness_overhead_s", 0);
  row.cpu_s = optional_field<double>(j, "cpu_s", 0);
  row.model = optional_field<std::string>(j, "model", "");
  if (row.budget <= 0) throw FlaxError(ExitCode::kBadInput, where + ": row budget must be > 0");
  return row;
}

ResultsFile read_results(const std::string& path) {
  ResultsFile result;
  std::ifstream in(path, std::ios::binary);
  if (!in) return result;
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  size_t start = 0;
  int line_number = 0;
  while (start < text.size()) {
    ++line_number;
    size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      // An interrupted write: the row will be run again and written whole.
      result.truncated_tail = true;
      result.warnings.push_back(path + ":" + std::to_string(line_number) +
                                ": incomplete last line ignored (interrupted write)");
      break;
    }
    std::string_view line(text.data() + start, end - start);
    result.good_bytes = static_cast<int64_t>(end + 1);
    start = end + 1;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    try {
      result.rows.push_back(row_from_json(line, path + ":" + std::to_string(line_number)));
    } catch (const FlaxError& e) {
      result.warnings.push_back(std::string(e.what()) + " (line skipped)");
    }
  }
  return result;
}

ResultsWriter::ResultsWriter(const std::string& path) : path_(path) {
  ResultsFile existing = read_results(path);
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw FlaxError(ExitCode::kBadInput,
                    "flax bench: cannot open " + path + " for appending: " + std::strerror(errno));
  }
  if (existing.truncated_tail && ::ftruncate(fd_, existing.good_bytes) != 0) {
    int error = errno;
    ::close(fd_);
    throw FlaxError(ExitCode::kBadInput, "flax bench: cannot cut the incomplete last line of " +
                                             path + ": " + std::strerror(error));
  }
}

ResultsWriter::~ResultsWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsWriter::append(const Row& row) {
  std::string line = row_to_json(row) + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  size_t written = 0;
  while (written < line.size()) {
    ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw FlaxError(ExitCode::kInternal,
                      "flax bench: cannot write to " + path_ + ": " + std::strerror(errno));
    }
    written += static_cast<size_t>(n);
  }
}

}  // namespace flax::bench
