// Every domain and problem in shared/ parses, and writing then re-reading gives an equal task.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "flax/errors.hpp"
#include "flax/pddl.hpp"

namespace flax {
namespace {

namespace fs = std::filesystem;

const fs::path kShared = FLAX_SHARED_DIR;

std::vector<fs::path> pddl_files_under(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".pddl") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Parses every problem against `domain_path`, checks the round trip of each, returns the count.
int check_suite(const fs::path& domain_path, const std::vector<fs::path>& problems) {
  std::shared_ptr<const Domain> domain;
  try {
    domain = load_domain(domain_path.string());
  } catch (const FlaxError& e) {
    ADD_FAILURE() << e.what();
    return 0;
  }
  std::string domain_text = write_domain(*domain);
  std::shared_ptr<const Domain> reread;
  try {
    reread = parse_domain(domain_text, "<written " + domain_path.string() + ">");
  } catch (const FlaxError& e) {
    ADD_FAILURE() << e.what() << "\n" << domain_text;
    return 0;
  }
  EXPECT_TRUE(*domain == *reread) << domain_path << "\n" << domain_text;
  int count = 0;
  for (const fs::path& problem_path : problems) {
    try {
      LiftedTask task =
          parse_problem(read_file(problem_path.string()), problem_path.string(), domain);
      std::string text = write_problem(task);
      LiftedTask again = parse_problem(text, "<written>", reread);
      EXPECT_TRUE(task == again) << problem_path << "\n" << text;
      EXPECT_EQ(task.problem_name, again.problem_name);
      EXPECT_TRUE(std::is_sorted(task.init.begin(), task.init.end()));
      EXPECT_FALSE(task.goal.empty()) << problem_path;
      ++count;
    } catch (const FlaxError& e) {
      ADD_FAILURE() << e.what();
    }
  }
  return count;
}

TEST(Corpus, IpcDomainsAndProblems) {
  int suites = 0, problems = 0;
  for (const auto& entry : fs::directory_iterator(kShared / "ipc")) {
    if (!entry.is_directory()) continue;
    fs::path domain = entry.path() / "domain.pddl";
    ASSERT_TRUE(fs::exists(domain)) << entry.path();
    std::vector<fs::path> tasks;
    for (const fs::path& file : pddl_files_under(entry.path())) {
      if (file.filename() != "domain.pddl") tasks.push_back(file);
    }
    SCOPED_TRACE(domain.string());
    problems += check_suite(domain, tasks);
    ++suites;
  }
  EXPECT_GE(suites, 25);
  EXPECT_GE(problems, 100);
}

TEST(Corpus, ReferenceSuites) {
  int problems = 0;
  for (const char* name : {"mazenamo", "sokomindplus", "difficultlogistics"}) {
    fs::path domain = kShared / "reference" / "domains" / (std::string(name) + ".pddl");
    SCOPED_TRACE(domain.string());
    problems += check_suite(domain, pddl_files_under(kShared / "reference" / name));
  }
  EXPECT_GE(problems, 1300);
}

}  // namespace
}  // namespace flax
