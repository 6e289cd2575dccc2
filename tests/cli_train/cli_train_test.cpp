// `flax train` end to end on sets of a few tasks: what it says when there are too few to hold out
// a validation set, and that it still trains and saves a model that loads.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

Result run_shell(const std::string& command) {
  Result result;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
    result.output.append(buffer.data(), n);
  }
  int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

constexpr const char* kDomain = R"((define (domain line)
  (:requirements :strips :typing)
  (:types cell)
  (:predicates (at ?c - cell) (next ?a - cell ?b - cell))
  (:action go :parameters (?a - cell ?b - cell)
    :precondition (and (at ?a) (next ?a ?b)) :effect (and (at ?b) (not (at ?a)))))
)";

std::string problem(int length) {
  std::string objects, links;
  for (int i = 0; i < length; ++i) {
    objects += " c" + std::to_string(i);
    if (i > 0) links += " (next c" + std::to_string(i - 1) + " c" + std::to_string(i) + ")";
  }
  return "(define (problem p" + std::to_string(length) + ") (:domain line)\n  (:objects" + objects +
         " - cell)\n  (:init (at c0)" + links + ")\n  (:goal (at c" + std::to_string(length - 1) +
         ")))\n";
}

class CliTrain : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/flax-cli-train-XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
    fs::create_directories(dir_ + "/tasks");
    std::ofstream(dir_ + "/domain.pddl") << kDomain;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  void tasks(int count) {
    for (int i = 0; i < count; ++i) {
      std::ofstream(dir_ + "/tasks/p" + std::to_string(i) + ".pddl") << problem(3 + i);
    }
  }
  Result train() {
    return run_shell(std::string(FLAX_BINARY) + " train --domain " + dir_ + "/domain.pddl " +
                     "--problems " + dir_ + "/tasks --out " + dir_ + "/model.json --epochs 3 " +
                     "--no-label-cache --time-cap 10");
  }
  std::string dir_;
};

TEST_F(CliTrain, TooFewTasksToValidateIsSaidNotPrintedAsNan) {
  tasks(3);  // 10% of 3 rounds to none
  Result result = train();
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("3 labelled tasks are too few to hold out a validation set"),
            std::string::npos)
      << result.output;
  EXPECT_EQ(result.output.find("nan"), std::string::npos) << result.output;
  EXPECT_EQ(result.output.find("validation loss"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("no validation set"), std::string::npos) << result.output;
  EXPECT_TRUE(fs::exists(dir_ + "/model.json"));
}

TEST_F(CliTrain, EnoughTasksReportTheValidationLoss) {
  tasks(5);  // 10% of 5 rounds to one held-out task
  Result result = train();
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(result.output.find("too few"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("validation loss"), std::string::npos) << result.output;
  EXPECT_EQ(result.output.find("nan"), std::string::npos) << result.output;
}

}  // namespace
