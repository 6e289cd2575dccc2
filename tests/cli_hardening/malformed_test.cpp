// The malformed-input catalogue (tests/data/malformed/catalogue.tsv, docs/hardening.md): every
// broken file is handed to the real `flax` binary as a user would hand it over, from the source
// tree (so messages carry the same relative paths as the table). Each must end with the table's
// exit code and the table's exact one-line message, within a time cap: never a crash, a hang, a
// sanitizer report or exit 0.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace flax::testing_cli {
namespace {

struct Case {
  std::string file;
  int code = 0;
  std::string stream;  // "err": the message is stderr's last line; "out": stdout's first
  std::string args;
  std::string message;
};

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  size_t start = 0;
  for (size_t end; (end = line.find(separator, start)) != std::string::npos; start = end + 1) {
    fields.push_back(line.substr(start, end - start));
  }
  fields.push_back(line.substr(start));
  return fields;
}

std::vector<Case> catalogue() {
  std::ifstream in(source("tests/data/malformed/catalogue.tsv"));
  std::vector<Case> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields = split(line, '\t');
    if (fields.size() != 5) {
      ADD_FAILURE() << "catalogue.tsv: expected 5 tab-separated fields: " << line;
      continue;
    }
    cases.push_back({fields[0], std::stoi(fields[1]), fields[2], fields[3], fields[4]});
  }
  return cases;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size()) {
    text.replace(at, from.size(), to);
  }
  return text;
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

std::string last_line(const std::string& text) {
  size_t end = text.find_last_not_of('\n');
  if (end == std::string::npos) return "";
  size_t start = text.rfind('\n', end);
  return text.substr(start == std::string::npos ? 0 : start + 1,
                     end - (start == std::string::npos ? 0 : start + 1) + 1);
}

class Catalogue : public CliTest {};

TEST_F(Catalogue, HasAtLeastFiftyCasesAndEveryFileIsListed) {
  std::vector<Case> cases = catalogue();
  EXPECT_GE(cases.size(), 50u);
  std::vector<std::string> listed;
  for (const Case& c : cases) listed.push_back(c.file);
  for (const auto& entry :
       std::filesystem::directory_iterator(source("tests/data/malformed"))) {
    std::string name = entry.path().filename().string();
    if (name == "catalogue.tsv" || name == "README.md") continue;
    EXPECT_NE(std::find(listed.begin(), listed.end(), name), listed.end())
        << name << " is in tests/data/malformed but not in catalogue.tsv";
  }
}

TEST_F(Catalogue, EveryInputEndsWithItsCodeAndMessage) {
  for (const Case& c : catalogue()) {
    SCOPED_TRACE(c.file);
    EXPECT_NE(c.code, 0) << "the catalogue lists only inputs that must fail";
    std::string args = replace_all(c.args, "{file}", "tests/data/malformed/" + c.file);
    args = replace_all(args, "{tmp}", dir_.string());
    // From the source tree, so that the message names the file as the table does.
    const Result run = flax_in(FLAX_SOURCE_DIR, args, 60);
    ASSERT_NE(run.code, -1) << args;
    EXPECT_EQ(run.code, c.code) << args << "\nstderr: " << run.err;
    EXPECT_EQ(c.stream == "out" ? first_line(run.out) : last_line(run.err), c.message) << args;
    const std::string& err = run.err;
    EXPECT_EQ(err.find("Sanitizer"), std::string::npos) << err;
    EXPECT_EQ(err.find("runtime error"), std::string::npos) << err;
  }
}

}  // namespace
}  // namespace flax::testing_cli
