// Result rows as JSON Lines: one object per line, appended with one write(2) per row.
#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <type_traits>

#include "flax/harness.hpp"
#include "flax/errors.hpp"
#include "jsonio/read.hpp"

namespace flax::harness {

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
  j["overrun_s"] = row.overrun_s;
  j["planner_time_s"] = row.planner_time_s ? json(*row.planner_time_s) : json(nullptr);
  j["plan_length"] = row.plan_length;
  j["plan_cost"] = row.plan_cost;
  j["objects_total"] = row.objects_total ? json(*row.objects_total) : json(nullptr);
  json steps = json::array();
  for (StepRecord step : row.steps) {
    step.added.reset();  // the stats file keeps them; a row stays one short line
    steps.push_back(step);
  }
  j["steps"] = std::move(steps);
  j["peak_memory_kb"] = row.peak_memory_kb;
  j["exit_code"] = row.exit_code;
  j["signal"] = row.signal;
  j["error"] = row.error;
  j["harness_overhead_s"] = row.harness_overhead_s;
  j["cpu_s"] = row.cpu_s;
  j["model"] = row.model;
  j["commit"] = row.commit;
  j["node"] = row.node;
  j["cpu_model"] = row.cpu_model;
  j["cpus"] = row.cpus;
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
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    // Range-checked: a float such as 1e30 is no int (the cast would be undefined).
    if (const std::optional<T> v = jsonio::integral<T>(*it)) return *v;
  } else {
    try {
      return it->get<T>();
    } catch (const json::exception&) {
    }
  }
  throw FlaxError(ExitCode::kBadInput,
                  where + ": row field \"" + std::string(name) + "\" has the wrong type");
}

template <typename T>
T optional_field(const json& j, const char* name, T fallback) {
  auto it = j.find(name);
  if (it == j.end() || it->is_null()) return fallback;
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    return jsonio::integral<T>(*it).value_or(fallback);
  } else {
    try {
      return it->get<T>();
    } catch (const json::exception&) {
      return fallback;
    }
  }
}

}  // namespace

Row row_from_json(std::string_view line, const std::string& where) {
  const json j = jsonio::parse(line, where, "a JSON row of flax bench", false);
  if (!j.is_object()) throw FlaxError(ExitCode::kBadInput, where + ": not a JSON object");
  Row row;
  row.suite = field<std::string>(j, "suite", where);
  row.task = field<std::string>(j, "task", where);
  row.method = field<std::string>(j, "method", where);
  row.seed = field<int>(j, "seed", where);
  row.budget = field<double>(j, "budget", where);
  {
    const std::string status = field<std::string>(j, "status", where);
    auto parsed = parse_run_status(status);
    if (!parsed) {
      throw FlaxError(ExitCode::kBadInput, where + ": row status \"" + status + "\" is unknown");
    }
    row.status = *parsed;
  }
  row.solved = field<bool>(j, "solved", where);
  row.time_s = field<double>(j, "time_s", where);
  if (auto it = j.find("planner_time_s"); it != j.end() && it->is_number()) {
    row.planner_time_s = it->get<double>();
  }
  row.plan_length = optional_field<int64_t>(j, "plan_length", 0);
  row.plan_cost = optional_field<int64_t>(j, "plan_cost", 0);
  if (auto it = j.find("objects_total"); it != j.end()) {
    if (const std::optional<int64_t> v = jsonio::integral<int64_t>(*it)) row.objects_total = *v;
  }
  if (auto it = j.find("steps"); it != j.end() && it->is_array()) {
    for (size_t i = 0; i < it->size(); ++i) {
      row.steps.push_back(step_record_from_json((*it)[i], where + ": steps[" +
                                                              std::to_string(i) + "]"));
    }
  }
  row.peak_memory_kb = optional_field<int64_t>(j, "peak_memory_kb", 0);
  // Rows written before the field existed: the same figure, from the same two numbers.
  row.overrun_s = optional_field<double>(j, "overrun_s", row.time_s - row.budget);
  row.exit_code = optional_field<int>(j, "exit_code", -1);
  row.signal = optional_field<int>(j, "signal", 0);
  row.error = optional_field<std::string>(j, "error", "");
  row.harness_overhead_s = optional_field<double>(j, "harness_overhead_s", 0);
  row.cpu_s = optional_field<double>(j, "cpu_s", 0);
  row.model = optional_field<std::string>(j, "model", "");
  row.commit = optional_field<std::string>(j, "commit", "");
  row.node = optional_field<std::string>(j, "node", "");
  row.cpu_model = optional_field<std::string>(j, "cpu_model", "");
  row.cpus = optional_field<std::string>(j, "cpus", "");
  if (row.budget <= 0) throw FlaxError(ExitCode::kBadInput, where + ": row budget must be > 0");
  return row;
}

bool is_gzip_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[2] = {0, 0};
  return in.read(magic, 2) && static_cast<unsigned char>(magic[0]) == 0x1f &&
         static_cast<unsigned char>(magic[1]) == 0x8b;
}

namespace {

std::string read_gzip(const std::string& path) {
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr) {
    throw FlaxError(ExitCode::kBadInput, path + ": cannot open: " + std::strerror(errno));
  }
  std::string text;
  char chunk[1 << 16];
  int n = 0;
  while ((n = gzread(file, chunk, sizeof chunk)) > 0) text.append(chunk, static_cast<size_t>(n));
  int code = Z_OK;
  const char* message = gzerror(file, &code);
  std::string why = n < 0 || code != Z_OK ? std::string(message) : "";
  gzclose(file);
  // A truncated or corrupt archive: what came before may be fine, but the file as a whole is
  // not what the benchmark wrote, so say so rather than report on part of it.
  if (!why.empty()) throw FlaxError(ExitCode::kBadInput, path + ": damaged gzip file: " + why);
  return text;
}

}  // namespace

ResultsFile read_results(const std::string& path) {
  ResultsFile result;
  std::string text;
  if (is_gzip_file(path)) {
    text = read_gzip(path);
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in) return result;
    std::stringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
  }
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
  if (is_gzip_file(path)) {
    throw FlaxError(ExitCode::kUsage, "flax bench: " + path + " is gzip-compressed and cannot be "
                                      "appended to; gunzip it first, or write to a new file");
  }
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

}  // namespace flax::harness
