// Suites, the list of runs and sharding.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>

#include "flax/harness.hpp"
#include "flax/errors.hpp"

namespace flax::harness {

namespace fs = std::filesystem;

std::optional<double> budget_from_name(std::string_view name) {
  // A hand scan rather than std::regex: g++ 12 warns falsely inside <regex> under sanitizers.
  auto is_digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  const std::pair<std::string_view, double> sizes[] = {{"10x10", 5.0}, {"12x12", 20.0},
                                                       {"15x15", 40.0}};
  for (const auto& [size, budget] : sizes) {
    for (size_t at = name.find(size); at != std::string_view::npos; at = name.find(size, at + 1)) {
      bool clean_start = at == 0 || !is_digit(name[at - 1]);
      size_t after = at + size.size();
      bool clean_end = after == name.size() || !is_digit(name[after]);
      if (clean_start && clean_end) return budget;
    }
  }
  return std::nullopt;
}

Suite discover_suite(const std::string& dir, const std::string& domain_path, int first) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw FlaxError(ExitCode::kBadInput, "flax bench: suite " + dir + ": not a folder");
  }
  Suite suite;
  suite.dir = dir;
  fs::path path = fs::path(dir).lexically_normal();
  if (path.filename().empty()) path = path.parent_path();
  suite.name = path.filename().string();
  if (suite.name.empty() || suite.name == ".") suite.name = fs::absolute(path).filename().string();
  suite.domain_path = domain_path.empty() ? (fs::path(dir) / "domain.pddl").string() : domain_path;
  if (!fs::is_regular_file(suite.domain_path, ec)) {
    throw FlaxError(ExitCode::kBadInput,
                    "flax bench: suite " + dir + ": no domain file " + suite.domain_path +
                        (domain_path.empty() ? " (expected DIR/domain.pddl or --domain FILE)" : ""));
  }
  fs::path domain_canonical = fs::weakly_canonical(suite.domain_path, ec);
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file()) continue;
    if (entry.path().extension() != ".pddl") continue;
    if (entry.path().filename() == "domain.pddl") continue;
    if (fs::weakly_canonical(entry.path(), ec) == domain_canonical) continue;
    suite.tasks.push_back(entry.path().filename().string());
  }
  if (ec) throw FlaxError(ExitCode::kBadInput, "flax bench: suite " + dir + ": " + ec.message());
  std::sort(suite.tasks.begin(), suite.tasks.end(),
            [](const std::string& a, const std::string& b) { return natural_less(a, b); });
  if (first > 0 && static_cast<size_t>(first) < suite.tasks.size()) suite.tasks.resize(first);
  if (suite.tasks.empty()) {
    throw FlaxError(ExitCode::kBadInput, "flax bench: suite " + dir + ": no task (.pddl) files");
  }
  return suite;
}

std::string RunSpec::key() const {
  return suite + '\t' + task + '\t' + method + '\t' + std::to_string(seed);
}

std::vector<RunSpec> plan_runs(const std::vector<Suite>& suites,
                               const std::vector<std::string>& methods,
                               const std::vector<std::string>& models) {
  std::vector<RunSpec> runs;
  for (const Suite& suite : suites) {
    for (const std::string& task : suite.tasks) {
      for (const std::string& method : methods) {
        for (size_t seed = 0; seed < models.size(); ++seed) {
          RunSpec run;
          run.suite = suite.name;
          run.task = task;
          run.domain_path = suite.domain_path;
          run.problem_path = (fs::path(suite.dir) / task).string();
          run.method = method;
          run.seed = static_cast<int>(seed);
          run.budget = suite.budget;
          run.model = models[seed];
          runs.push_back(std::move(run));
        }
      }
    }
  }
  return runs;
}

std::vector<RunSpec> shard(const std::vector<RunSpec>& runs, int index, int count) {
  if (count < 1 || index < 0 || index >= count) {
    throw FlaxError(ExitCode::kUsage, "flax bench: shard " + std::to_string(index) + "/" +
                                          std::to_string(count) +
                                          ": expected i/N with N >= 1 and 0 <= i < N");
  }
  std::vector<RunSpec> mine;
  for (size_t i = static_cast<size_t>(index); i < runs.size(); i += static_cast<size_t>(count)) {
    mine.push_back(runs[i]);
  }
  return mine;
}

std::pair<int, int> parse_shard(std::string_view text) {
  auto slash = text.find('/');
  auto bad = [&] {
    return FlaxError(ExitCode::kUsage, "flax bench: --shard " + std::string(text) +
                                           ": expected i/N (0-based i, e.g. 0/4 ... 3/4)");
  };
  if (slash == std::string_view::npos) throw bad();
  int index = 0, count = 0;
  auto parse = [&](std::string_view part, int* value) {
    auto result = std::from_chars(part.data(), part.data() + part.size(), *value);
    return result.ec == std::errc() && result.ptr == part.data() + part.size() && !part.empty();
  };
  if (!parse(text.substr(0, slash), &index) || !parse(text.substr(slash + 1), &count)) throw bad();
  if (count < 1 || index < 0 || index >= count) throw bad();
  return {index, count};
}

}  // namespace flax::harness
