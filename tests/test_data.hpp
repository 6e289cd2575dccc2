// Where the tests find their material, and which checks a clone of the repository alone runs.
//
// tests/data/ lives in the repository: a curated copy of the reference and IPC files the suites
// need, laid out exactly as ../shared is (tests/data/README.md names each source and its licence),
// so every test that reads it runs in any clone. ../shared, beside the clone (FLAX_SHARED_DIR),
// holds the full corpora; only the checks that sweep them (every file parses, every IPC optimal
// cost, every reference task) read it. Such a check starts with FLAX_SKIP_WITHOUT_SHARED, so a
// clone without ../shared reports it as skipped, saying why, instead of failing; CI has ../shared
// and runs it.
#pragma once

#include <gtest/gtest.h>

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace flax::testing {

// A file of tests/data, e.g. test_data("reference/domains/mazenamo.pddl").
inline std::string test_data(const std::string& rest) {
  return std::string(FLAX_TEST_DATA_DIR) + "/" + rest;
}

// ../shared as an absolute path without "..", for messages.
inline std::string shared_dir() {
  return std::filesystem::path(FLAX_SHARED_DIR).lexically_normal().string();
}

inline bool have_shared() { return std::filesystem::is_directory(FLAX_SHARED_DIR); }

// A file of ../shared; only for checks guarded by FLAX_SKIP_WITHOUT_SHARED.
inline std::string shared(const std::string& rest) { return shared_dir() + "/" + rest; }

// One row of ipc/optimal_costs.tsv: Fast Downward's seq-opt-lmcut on the task.
struct IpcTask {
  std::string ipc_dir;                    // the table's folder, ending in '/'
  std::string domain_file, problem_file;  // relative to ipc_dir
  int64_t optimal_cost = 0, fd_expansions = 0;
  double fd_wall_s = 0;
  std::string domain_path() const { return ipc_dir + domain_file; }
  std::string problem_path() const { return ipc_dir + problem_file; }
};

// gtest prints a failing test's parameter: the problem file names the task.
inline void PrintTo(const IpcTask& task, std::ostream* os) { *os << task.problem_file; }

// The rows of an optimal_costs.tsv (tests/data's or ../shared's); empty if the file is missing.
inline std::vector<IpcTask> read_ipc_table(const std::string& path) {
  std::vector<IpcTask> tasks;
  const std::string dir = std::filesystem::path(path).parent_path().string() + "/";
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream fields(line);
    IpcTask t;
    t.ipc_dir = dir;
    fields >> t.domain_file >> t.problem_file >> t.optimal_cost >> t.fd_expansions >> t.fd_wall_s;
    if (fields) tasks.push_back(t);
  }
  return tasks;
}

// The tasks of tests/data/ipc, and those of ../shared/ipc that tests/data lacks (none without
// ../shared). Parameterised tests instantiate both: the first runs everywhere, the two together
// cover the full table where ../shared exists.
inline std::vector<IpcTask> data_ipc_tasks() {
  return read_ipc_table(test_data("ipc/optimal_costs.tsv"));
}
inline std::vector<IpcTask> shared_only_ipc_tasks() {
  if (!have_shared()) return {};
  const std::vector<IpcTask> ours = data_ipc_tasks();
  std::vector<IpcTask> rest;
  for (const IpcTask& t : read_ipc_table(shared("ipc/optimal_costs.tsv"))) {
    bool copied = false;
    for (const IpcTask& o : ours) copied |= o.problem_file == t.problem_file;
    if (!copied) rest.push_back(t);
  }
  return rest;
}

// "blocks/probBLOCKS-4-1.pddl" -> "blocks_probBLOCKS_4_1": a gtest parameter name.
inline std::string ipc_test_name(const IpcTask& task) {
  std::string name = task.problem_file;
  if (name.ends_with(".pddl")) name.resize(name.size() - 5);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

}  // namespace flax::testing

// Skips the calling test, saying which folder is missing and what did not run.
#define FLAX_SKIP_WITHOUT_SHARED(what)                                         \
  do {                                                                         \
    if (!::flax::testing::have_shared()) {                                     \
      GTEST_SKIP() << "../shared not found: " << ::flax::testing::shared_dir() \
                   << " does not exist, so " << what                           \
                   << " did not run (it runs where ../shared is, as in CI)";   \
    }                                                                          \
  } while (false)
