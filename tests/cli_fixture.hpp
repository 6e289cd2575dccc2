// Runs the built `flax` binary the way a user's shell does, for the command-line tests.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace flax::testing_cli {

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

inline std::string source(const std::string& relative) {
  return std::string(FLAX_SOURCE_DIR) + "/" + relative;
}

struct Result {
  int code = -1;
  std::string out, err;
};

// A temporary folder per test and `flax ARGS [< stdin_file]` in it.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(std::filesystem::exists(FLAX_BINARY)) << "build the flax target first";
    dir_ = std::filesystem::temp_directory_path() /
           ("flax_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // `flax ARGS` with standard input from `stdin_file`.
  Result flax(const std::string& args, const std::string& stdin_file = "/dev/null") {
    return run(quote(FLAX_BINARY) + " " + args, stdin_file);
  }
  // `flax ARGS` run from `folder` (so that messages name files relative to it), under
  // `timeout SECONDS` when seconds > 0, which turns a hang into exit 124 instead of a stuck test.
  Result flax_in(const std::string& folder, const std::string& args, int timeout_seconds = 0) {
    std::string command = "cd " + quote(folder) + " && ";
    if (timeout_seconds > 0) command += "timeout " + std::to_string(timeout_seconds) + " ";
    return run(command + quote(FLAX_BINARY) + " " + args, "/dev/null");
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  }

  std::filesystem::path dir_;

 private:
  // In a subshell, so that `command` may go on with shell commands ("... & pid=$!; ...") whose
  // output is captured too. `code` is -1 when the shell did not exit normally.
  Result run(const std::string& command, const std::string& stdin_file) {
    const std::string line = "(" + command + ") <" + quote(stdin_file) + " >" +
                             quote(path("out")) + " 2>" + quote(path("err"));
    const int status = std::system(line.c_str());
    Result result;
    result.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = slurp(path("out"));
    result.err = slurp(path("err"));
    return result;
  }
};

inline int count_lines(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n';
  return lines;
}

}  // namespace flax::testing_cli
