// `flax bench` and `flax report` as a user runs them. The planner is a fake shell script here
// (--planner-command), so these tests do not depend on the planner; one test runs the real
// `flax plan` on two reference tasks when it is available.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "flax/harness.hpp"

namespace {

namespace fs = std::filesystem;
using flax::harness::read_results;
using flax::harness::Row;
using flax::RunStatus;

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
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string flax() { return FLAX_BINARY; }

// Sanitizer builds reserve terabytes of address space: no RLIMIT_AS for them.
#if defined(FLAX_SANITIZED)
constexpr const char* kMemory = " --memory-limit 0";
#else
constexpr const char* kMemory = "";
#endif

class CliBench : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(flax())) GTEST_SKIP() << "build the flax target first: " << flax();
    char pattern[] = "/tmp/flax-cli-bench-XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
    fs::create_directories(dir_ + "/walk_suite");
    write("walk_suite/domain.pddl", R"((define (domain walk) (:requirements :strips)
  (:predicates (at ?c) (adj ?a ?b))
  (:action move :parameters (?from ?to) :precondition (and (at ?from) (adj ?from ?to))
    :effect (and (not (at ?from)) (at ?to)))))");
    for (int i : {1, 2, 10}) {
      write("walk_suite/walk_" + std::to_string(i) + ".pddl",
            "(define (problem w) (:domain walk) (:objects a b c)\n"
            "  (:init (at a) (adj a b) (adj b c)) (:goal (at c)))\n");
    }
    // Solves with a fixed time; "slow" methods fail.
    write("fake.sh", R"SH(case "$3" in
  slow) printf '{"status":"time-limit","total_seconds":2}' > "$1"; exit 23 ;;
  *) printf '(move a b)\n(move b c)\n' > "$2"
     printf '{"status":"solved","total_seconds":0.5,"objects_total":3,"steps":[{"step":"full","objects":3,"seconds":0.5,"status":"solved"}]}' > "$1" ;;
esac
)SH");
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ + "/" + name) << text;
  }
  std::string bench(const std::string& extra) {
    return flax() + " bench --suite " + dir_ + "/walk_suite --planner-command '/bin/sh " + dir_ +
           "/fake.sh {stats} {plan} {method}' --time-limit 2 --no-progress" + kMemory + " " +
           extra;
  }
  std::string dir_;
};

TEST_F(CliBench, RunsResumesAndReports) {
  std::string out = dir_ + "/results.jsonl";
  Result first = run_shell(bench("--method fast slow --jobs 2 --out " + out));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_NE(first.output.find("6 runs done (3 solved)"), std::string::npos) << first.output;
  EXPECT_NE(first.output.find("harness overhead per run: median"), std::string::npos);
  auto rows = read_results(out).rows;
  ASSERT_EQ(rows.size(), 6u);
  for (const Row& row : rows) {
    EXPECT_EQ(row.suite, "walk_suite");
    EXPECT_EQ(row.budget, 2);
    EXPECT_EQ(row.solved, row.method == "fast") << row.status << " " << row.error;
    if (row.solved) {
      EXPECT_EQ(row.plan_length, 2);
    }
  }
  Result again = run_shell(bench("--method fast slow --out " + out));
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("0 runs done (0 solved), 6 already in"), std::string::npos)
      << again.output;

  Result report = run_shell(flax() + " report " + out + " --time planner --svg " + dir_ +
                            "/chart.svg");
  ASSERT_EQ(report.exit_code, 0) << report.output;
  EXPECT_NE(report.output.find("| walk_suite | 2 s | 3 | 100.0% | 0.50 s (25.0%) | 0.0% | 2.00 s "
                               "(100.0%) |"),
            std::string::npos)
      << report.output;
  EXPECT_TRUE(fs::file_size(dir_ + "/chart.svg") > 500);
  Result csv = run_shell(flax() + " report " + out + " --format csv");
  EXPECT_EQ(csv.exit_code, 0);
  EXPECT_EQ(csv.output.rfind("suite,budget_s,", 0), 0u) << csv.output;
  Result json = run_shell(flax() + " report " + out + " --format json --out " + dir_ + "/r.json");
  EXPECT_EQ(json.exit_code, 0) << json.output;
  std::ifstream in(dir_ + "/r.json");
  auto parsed = nlohmann::json::parse(in);
  EXPECT_EQ(parsed["rows"], 6);
}

TEST_F(CliBench, ShardsOfTheDryRunPartitionTheRows) {
  std::string common = "--method m1 m2 --first 2 --dry-run --out " + dir_ + "/none.jsonl";
  Result all = run_shell(bench(common));
  ASSERT_EQ(all.exit_code, 0) << all.output;
  EXPECT_NE(all.output.find("walk_1.pddl\tm1\t0\t2\ttodo"), std::string::npos) << all.output;
  EXPECT_EQ(all.output.find("walk_10.pddl"), std::string::npos) << "--first 2 in natural order";
  std::multiset<std::string> shards;
  for (int i = 0; i < 3; ++i) {
    Result part = run_shell(bench(common + " --shard " + std::to_string(i) + "/3"));
    ASSERT_EQ(part.exit_code, 0) << part.output;
    std::istringstream lines(part.output);
    for (std::string line; std::getline(lines, line);) shards.insert(line);
  }
  std::multiset<std::string> whole;
  std::istringstream lines(all.output);
  for (std::string line; std::getline(lines, line);) whole.insert(line);
  EXPECT_EQ(shards, whole);
  EXPECT_EQ(whole.size(), 4u);
}

TEST_F(CliBench, UsageErrorsSayWhatIsMissing) {
  Result no_budget = run_shell(flax() + " bench --suite " + dir_ +
                               "/walk_suite --method pure --out " + dir_ + "/x.jsonl");
  EXPECT_EQ(no_budget.exit_code, 2);
  EXPECT_NE(no_budget.output.find("no budget for suite"), std::string::npos) << no_budget.output;
  Result bad_method = run_shell(flax() + " bench --suite " + dir_ +
                                "/walk_suite --method magic --time-limit 1 --out x.jsonl");
  EXPECT_EQ(bad_method.exit_code, 2);
  EXPECT_NE(bad_method.output.find("unknown method \"magic\""), std::string::npos);
  Result seeds = run_shell(flax() + " bench --suite " + dir_ +
                           "/walk_suite --method flax --seeds 3 --time-limit 1 --model-pattern " +
                           dir_ + "/m.json --out x.jsonl");
  EXPECT_EQ(seeds.exit_code, 2);
  EXPECT_NE(seeds.output.find("--model-pattern has no {seed}"), std::string::npos)
      << seeds.output;
  Result shard = run_shell(bench("--method m --shard 3/3 --out x.jsonl"));
  EXPECT_EQ(shard.exit_code, 2);
  EXPECT_NE(shard.output.find("0-based"), std::string::npos) << shard.output;
  Result budget = run_shell(bench("--method m --budget elsewhere=3 --out x.jsonl"));
  EXPECT_EQ(budget.exit_code, 2);
  EXPECT_NE(budget.output.find("no such --suite"), std::string::npos) << budget.output;
  Result no_file = run_shell(flax() + " report " + dir_ + "/missing.jsonl");
  EXPECT_EQ(no_file.exit_code, 33);
}

TEST_F(CliBench, RealPlannerOnTwoReferenceTasks) {
  Result help = run_shell(flax() + " plan --help");
  if (help.output.find("--stats-json") == std::string::npos ||
      help.output.find("--method") == std::string::npos) {
    GTEST_SKIP() << "flax plan has no --method/--stats-json yet";
  }
  std::string reference = FLAX_TEST_DATA_DIR "/reference";
  std::string out = dir_ + "/real.jsonl";
  Result run = run_shell(flax() + " bench --suite " + reference +
                         "/mazenamo/10x10_easy --domain " + reference +
                         "/domains/mazenamo.pddl --first 2 --method pure --jobs 2 "
                         "--no-progress --out " + out + kMemory);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  auto rows = read_results(out).rows;
  ASSERT_EQ(rows.size(), 2u);
  for (const Row& row : rows) {
    EXPECT_EQ(row.budget, 5) << "10x10 suites default to the paper's 5 s";
    EXPECT_EQ(row.status, RunStatus::kSolved) << row.error;
    EXPECT_GT(row.plan_length, 0);
    EXPECT_TRUE(row.objects_total.has_value());
  }
}

// The shipped example alone (no ../shared): every row names the model the planner loaded and the
// commit of the binary, and the report reads the rows gzipped as they ship in docs/results.
TEST_F(CliBench, RowsRecordTheModelUsedAndTheCommit) {
  const std::string source = FLAX_SOURCE_DIR;
  fs::create_directories(dir_ + "/maze_suite");
  fs::copy_file(source + "/data/domains/mazenamo.pddl", dir_ + "/maze_suite/domain.pddl");
  fs::copy_file(source + "/data/examples/mazenamo_10x10.pddl",
                dir_ + "/maze_suite/mazenamo_10x10.pddl");
  const std::string out = dir_ + "/maze.jsonl";
  Result run = run_shell(flax() + " bench --suite " + dir_ + "/maze_suite --method flax --method "
                         "pure --time-limit 20 --jobs 1 --no-progress --out " + out + kMemory);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  auto rows = read_results(out).rows;
  ASSERT_EQ(rows.size(), 2u);
  Result version = run_shell(flax() + " plan " + source + "/data/domains/mazenamo.pddl " + source +
                             "/data/examples/mazenamo_10x10.pddl --method pure --quiet "
                             "--stats-json " + dir_ + "/s.json");
  ASSERT_EQ(version.exit_code, 0) << version.output;
  const std::string commit =
      nlohmann::json::parse(std::ifstream(dir_ + "/s.json"))["commit"].get<std::string>();
  EXPECT_FALSE(commit.empty());
  for (const Row& row : rows) {
    EXPECT_EQ(row.status, RunStatus::kSolved) << row.error;
    EXPECT_EQ(row.commit, commit) << row.method;
    if (row.method == "pure") {
      EXPECT_EQ(row.model, "") << "pure loads no model";
    } else {
      // No --model-pattern: the planner's shipped model, named by the path it loaded.
      EXPECT_EQ(fs::path(row.model).filename(), "mazenamo.json") << row.model;
      EXPECT_TRUE(fs::exists(row.model)) << row.model;
    }
  }
  // gzip the results, as they ship, and report from the archive directly.
  ASSERT_EQ(run_shell("gzip -k " + out).exit_code, 0);
  Result plain = run_shell(flax() + " report " + out + " --format json");
  Result zipped = run_shell(flax() + " report " + out + ".gz --format json");
  ASSERT_EQ(zipped.exit_code, 0) << zipped.output;
  EXPECT_EQ(zipped.output, plain.output);
  // Appending to the archive would corrupt it: bench refuses.
  Result append = run_shell(flax() + " bench --suite " + dir_ + "/maze_suite --method pure "
                            "--time-limit 20 --no-progress --out " + out + ".gz" + kMemory);
  EXPECT_EQ(append.exit_code, 2) << append.output;
  EXPECT_NE(append.output.find("gzip"), std::string::npos) << append.output;
}

}  // namespace
