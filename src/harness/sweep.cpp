// Benchmark sweeps: the frozen run list in DIR/sweep.json, and collecting the shards back.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unordered_map>

#include "flax/errors.hpp"
#include "jsonio/read.hpp"
#include "flax/slurm.hpp"

namespace flax::slurm {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

constexpr int kSweepVersion = 1;

}  // namespace

// FNV-1a, 64 bits: names a sweep, not a security measure.
std::string content_id(const std::string& text) {
  uint64_t hash = 0xcbf29ce484222325ull;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001b3ull;
  }
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(hash));
  return std::string(buffer, 12);
}

namespace {

ordered_json sweep_body(const Sweep& sweep) {
  ordered_json body;
  body["array_size"] = sweep.array_size;
  ordered_json suites = ordered_json::array();
  for (const harness::Suite& suite : sweep.suites) {
    suites.push_back({{"name", suite.name},
                      {"dir", suite.dir},
                      {"domain", suite.domain_path},
                      {"budget", suite.budget},
                      {"tasks", suite.tasks}});
  }
  body["suites"] = std::move(suites);
  body["methods"] = sweep.methods;
  body["models"] = sweep.models;
  body["runner"] = {{"command", sweep.command},
                    {"grace_seconds", sweep.grace_seconds},
                    {"memory_mb", sweep.memory_mb},
                    {"keep_plans", sweep.keep_plans_dir},
                    {"commit", sweep.commit}};
  return body;
}

// Reads `j[name]` as T, or throws naming the JSON path and what was expected.
template <typename T>
T member(const json& j, const std::string& name, const std::string& where,
         const char* expected) {
  auto it = j.find(name);
  if (it == j.end()) {
    throw FlaxError(ExitCode::kBadInput, where + "." + name + ": missing (expected " + expected + ")");
  }
  try {
    return it->get<T>();
  } catch (const json::exception&) {
    throw FlaxError(ExitCode::kBadInput, where + "." + name + ": expected " + expected);
  }
}

std::string pretty_key(const harness::RunSpec& run) {
  return run.suite + "/" + run.task + " " + run.method + " seed " + std::to_string(run.seed);
}

std::optional<int> shard_of_file(const fs::path& path) {
  const std::string name = path.filename().string();
  if (name.rfind("shard-", 0) != 0 || path.extension() != ".jsonl") return std::nullopt;
  const std::string digits = name.substr(6, name.size() - 6 - 6);
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos ||
      digits.size() > 9) {
    return std::nullopt;
  }
  return std::stoi(digits);
}

}  // namespace

std::vector<harness::RunSpec> Sweep::runs() const {
  return harness::plan_runs(suites, methods, models);
}

std::string shard_path(const std::string& dir, int index) {
  return (fs::path(dir) / "shards" / ("shard-" + std::to_string(index) + ".jsonl")).string();
}

std::string sweep_job_name(const Sweep& sweep) { return "flax-bench-" + sweep.id; }

bool is_sweep_dir(const std::string& dir) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(dir) / kSweepFile, ec);
}

void write_sweep(const std::string& dir, Sweep* sweep) {
  if (sweep->array_size < 1) throw FlaxError(ExitCode::kUsage, "a sweep needs an array size >= 1");
  const ordered_json body = sweep_body(*sweep);
  sweep->id = content_id(body.dump());
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw FlaxError(ExitCode::kUsage, dir + " is a file; a sweep needs a folder (--out DIR)");
  }
  if (is_sweep_dir(dir)) {
    const Sweep existing = read_sweep(dir);
    if (existing.id != sweep->id) {
      throw FlaxError(ExitCode::kUsage,
                      dir + " already holds another sweep (id " + existing.id + ", this one " +
                          sweep->id + "): choose a new folder, or collect that one");
    }
  }
  for (const char* sub : {"shards", "logs"}) {
    fs::create_directories(fs::path(dir) / sub, ec);
    if (ec) {
      throw FlaxError(ExitCode::kBadInput,
                      "cannot create " + (fs::path(dir) / sub).string() + ": " + ec.message());
    }
  }
  ordered_json file;
  file["format"] = "flax-sweep";
  file["version"] = kSweepVersion;
  file["kind"] = "bench";
  file["id"] = sweep->id;
  file["runs"] = sweep->runs().size();
  for (auto it = body.begin(); it != body.end(); ++it) file[it.key()] = it.value();
  const fs::path path = fs::path(dir) / kSweepFile;
  const fs::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary);
    out << file.dump(1) << "\n";
    if (!out) throw FlaxError(ExitCode::kBadInput, "cannot write " + temporary.string());
  }
  fs::rename(temporary, path, ec);
  if (ec) throw FlaxError(ExitCode::kBadInput, "cannot write " + path.string() + ": " + ec.message());
}

Sweep read_sweep(const std::string& dir) {
  const std::string path = (fs::path(dir) / kSweepFile).string();
  std::ifstream in(path);
  if (!in) throw FlaxError(ExitCode::kBadInput, path + ": cannot read (not a sweep folder?)");
  std::stringstream text;
  text << in.rdbuf();
  const json j = jsonio::parse(text.str(), path, "a sweep.json of flax bench --slurm");
  const std::string where = path + ": $";
  if (!j.is_object()) throw FlaxError(ExitCode::kBadInput, where + ": expected an object");
  if (member<std::string>(j, "format", where, "\"flax-sweep\"") != "flax-sweep" ||
      member<std::string>(j, "kind", where, "\"bench\"") != "bench") {
    throw FlaxError(ExitCode::kBadInput, where + ": not a flax bench sweep (format/kind)");
  }
  if (member<int>(j, "version", where, "a number") != kSweepVersion) {
    throw FlaxError(ExitCode::kBadInput, where + ".version: expected " +
                                             std::to_string(kSweepVersion));
  }
  Sweep sweep;
  sweep.id = member<std::string>(j, "id", where, "a string");
  sweep.array_size = member<int>(j, "array_size", where, "a number");
  if (sweep.array_size < 1) throw FlaxError(ExitCode::kBadInput, where + ".array_size: expected >= 1");
  const json suites = member<json>(j, "suites", where, "an array");
  if (!suites.is_array()) throw FlaxError(ExitCode::kBadInput, where + ".suites: expected an array");
  for (size_t i = 0; i < suites.size(); ++i) {
    const std::string at = where + ".suites[" + std::to_string(i) + "]";
    harness::Suite suite;
    suite.name = member<std::string>(suites[i], "name", at, "a string");
    suite.dir = member<std::string>(suites[i], "dir", at, "a string");
    suite.domain_path = member<std::string>(suites[i], "domain", at, "a string");
    suite.budget = member<double>(suites[i], "budget", at, "a number");
    suite.tasks = member<std::vector<std::string>>(suites[i], "tasks", at, "an array of strings");
    if (!(suite.budget > 0)) throw FlaxError(ExitCode::kBadInput, at + ".budget: expected > 0");
    sweep.suites.push_back(std::move(suite));
  }
  sweep.methods = member<std::vector<std::string>>(j, "methods", where, "an array of strings");
  sweep.models = member<std::vector<std::string>>(j, "models", where, "an array of strings");
  if (sweep.models.empty()) throw FlaxError(ExitCode::kBadInput, where + ".models: expected one per seed");
  const json runner = member<json>(j, "runner", where, "an object");
  const std::string at = where + ".runner";
  sweep.command = member<std::vector<std::string>>(runner, "command", at, "an array of strings");
  if (sweep.command.empty()) throw FlaxError(ExitCode::kBadInput, at + ".command: empty");
  sweep.grace_seconds = member<double>(runner, "grace_seconds", at, "a number");
  sweep.memory_mb = member<int64_t>(runner, "memory_mb", at, "a number");
  sweep.keep_plans_dir = member<std::string>(runner, "keep_plans", at, "a string");
  sweep.commit = member<std::string>(runner, "commit", at, "a string");
  if (content_id(sweep_body(sweep).dump()) != sweep.id) {
    throw FlaxError(ExitCode::kBadInput, where + ".id: does not match the sweep's content "
                                                 "(was sweep.json edited by hand?)");
  }
  return sweep;
}

int64_t Collection::missing_count() const {
  int64_t count = 0;
  for (const auto& [shard, keys] : missing) count += static_cast<int64_t>(keys.size());
  return count;
}

Collection collect_sweep(const std::string& dir) {
  const Sweep sweep = read_sweep(dir);
  const std::vector<harness::RunSpec> runs = sweep.runs();
  Collection collection;
  collection.expected = static_cast<int64_t>(runs.size());
  std::unordered_map<std::string, size_t> position;
  for (size_t i = 0; i < runs.size(); ++i) {
    position.emplace(runs[i].key(), i);
    ++collection.shard_runs[static_cast<int>(i % static_cast<size_t>(sweep.array_size))];
  }

  // Shard files in index order; other .jsonl files in shards/ are read too (a copy a user put
  // there still counts, and is named if it holds foreign or duplicate rows).
  std::vector<std::pair<int, fs::path>> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(dir) / "shards", ec)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".jsonl") continue;
    files.emplace_back(shard_of_file(entry.path()).value_or(-1), entry.path());
  }
  std::sort(files.begin(), files.end());

  std::vector<std::optional<harness::Row>> found(runs.size());
  std::vector<int> seen(runs.size(), 0);
  for (const auto& [index, path] : files) {
    harness::ResultsFile file = harness::read_results(path.string());
    collection.warnings.insert(collection.warnings.end(), file.warnings.begin(),
                               file.warnings.end());
    for (harness::Row& row : file.rows) {
      auto it = position.find(row.key());
      const std::string label = path.filename().string() + ": " + row.suite + "/" + row.task +
                                " " + row.method + " seed " + std::to_string(row.seed);
      if (it == position.end()) {
        collection.foreign.push_back(label);
        continue;
      }
      const int owner = static_cast<int>(it->second % static_cast<size_t>(sweep.array_size));
      if (index != owner) {
        collection.misplaced.push_back(label + " (belongs to shard " + std::to_string(owner) + ")");
      }
      ++seen[it->second];
      found[it->second] = std::move(row);  // the last one wins, as in flax report
    }
  }
  for (size_t i = 0; i < runs.size(); ++i) {
    if (seen[i] > 1) {
      collection.duplicates.push_back(pretty_key(runs[i]) + " (" + std::to_string(seen[i]) +
                                      " rows)");
    }
    if (found[i]) {
      collection.rows.push_back(std::move(*found[i]));
    } else {
      collection.missing[static_cast<int>(i % static_cast<size_t>(sweep.array_size))].push_back(
          pretty_key(runs[i]));
    }
  }
  return collection;
}

std::string describe(const Collection& collection, size_t limit) {
  std::ostringstream out;
  const int64_t missing = collection.missing_count();
  out << collection.expected << " runs in " << collection.shard_runs.size() << " shards: "
      << collection.rows.size() << " present, " << missing << " missing";
  if (!collection.duplicates.empty()) out << ", " << collection.duplicates.size() << " duplicated";
  if (!collection.foreign.empty()) out << ", " << collection.foreign.size() << " foreign rows";
  out << "\n";
  size_t shown = 0;
  for (const auto& [shard, keys] : collection.missing) {
    out << "  shard " << shard << "/" << collection.shard_runs.size() << ": " << keys.size()
        << " of " << collection.shard_runs.at(shard) << " runs missing";
    for (size_t i = 0; i < keys.size() && shown < limit; ++i, ++shown) {
      out << (i == 0 ? ": " : ", ") << keys[i];
    }
    if (shown >= limit && !keys.empty()) out << " ...";
    out << "\n";
  }
  auto list = [&](const std::vector<std::string>& items, const char* what) {
    if (items.empty()) return;
    out << "  " << items.size() << " " << what << ":";
    for (size_t i = 0; i < items.size() && i < limit; ++i) out << (i == 0 ? " " : "; ") << items[i];
    if (items.size() > limit) out << " ...";
    out << "\n";
  };
  list(collection.duplicates, "runs with more than one row (the last is kept)");
  list(collection.foreign, "rows of runs not in this sweep (left out)");
  list(collection.misplaced, "rows in another shard's file (kept)");
  return out.str();
}

}  // namespace flax::slurm
