// `flax plan`'s header and result lines on stderr, `-` for standard input, --memory-limit.
#include <gtest/gtest.h>
#include <sched.h>

#include <algorithm>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <atomic>
#include <optional>
#include <thread>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace flax::testing_cli {
namespace {

const std::string kDomain = source("data/domains/mazenamo.pddl");
const std::string kTask = source("data/examples/mazenamo_10x10.pddl");
const std::string kBigTask = source("data/examples/mazenamo_15x15.pddl");

const char* kCorridorDomain = R"((define (domain corridor)
  (:requirements :strips :typing)
  (:types cell)
  (:predicates (at ?c - cell) (next ?a ?b - cell))
  (:action step :parameters (?a ?b - cell)
    :precondition (and (at ?a) (next ?a ?b))
    :effect (and (at ?b) (not (at ?a)))))
)";
const char* kCorridorProblem = R"((define (problem p) (:domain corridor)
  (:objects c0 c1 c2 c3 - cell)
  (:init (at c0) (next c0 c1) (next c1 c2) (next c2 c3))
  (:goal (at c3)))
)";

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

using PlanLines = CliTest;

// What `flax plan --threads`'s default must be here: the cores this process may run on (the
// machine's, or fewer under an affinity mask), which `flax` inherits.
int expected_default_threads() {
  unsigned cores = std::thread::hardware_concurrency();
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (sched_getaffinity(0, sizeof allowed, &allowed) == 0 && CPU_COUNT(&allowed) > 0) {
    cores = cores == 0 ? CPU_COUNT(&allowed) : std::min<unsigned>(cores, CPU_COUNT(&allowed));
  }
  return std::clamp(static_cast<int>(cores), 1, 64);
}

TEST_F(PlanLines, HeaderNamesMethodModelRulesAndResultNamesTheStep) {
  const Result run = flax("plan " + quote(kDomain) + " " + quote(kTask) + " --stats-json " +
                       quote(path("s.json")));
  ASSERT_EQ(run.code, 0) << run.err;
  const std::vector<std::string> err = lines(run.err);
  ASSERT_GE(err.size(), 2u);
  const std::string& header = err.front();
  EXPECT_EQ(header.rfind("flax plan: method flax; model ", 0), 0u) << header;
  EXPECT_NE(header.find("data/models/mazenamo.json; rules "), std::string::npos) << header;
  EXPECT_NE(header.find("mazenamo_relaxation_rules_1.json, "), std::string::npos) << header;
  EXPECT_NE(header.find("mazenamo_complementary_rules.json; search bfws; time limit none; "
                        "memory limit none"),
            std::string::npos)
      << header;
  // The result line is the last one, and agrees with the statistics.
  const auto stats = nlohmann::json::parse(slurp(path("s.json")));
  const auto& steps = stats["steps"];
  size_t found = steps.size();
  while (found-- > 0 && steps[found]["status"] != "solved") {
  }
  ASSERT_LT(found, steps.size());
  const std::string expected_step =
      "found by step " + std::to_string(found + 1) + " of " + std::to_string(steps.size()) +
      " (" + steps[found]["step"].get<std::string>();
  const std::string expected_objects = " with " + std::to_string(steps[found]["objects"].get<int>()) +
                                       " of " + std::to_string(stats["objects_total"].get<int>()) +
                                       " objects kept";
  const std::string& result = err.back();
  EXPECT_EQ(result.rfind("flax plan: solved after ", 0), 0u) << result;
  EXPECT_NE(result.find(": plan length " + std::to_string(stats["plan_length"].get<int>()) +
                        ", cost "),
            std::string::npos)
      << result;
  EXPECT_NE(result.find(expected_step), std::string::npos) << result << "\n" << expected_step;
  EXPECT_NE(result.find(expected_objects), std::string::npos) << result;
}

TEST_F(PlanLines, SaysWhenItFallsBackToPure) {
  const Result run = flax("plan " + quote(write("d.pddl", kCorridorDomain)) + " " +
                       quote(write("p.pddl", kCorridorProblem)));
  ASSERT_EQ(run.code, 0) << run.err;
  const std::vector<std::string> err = lines(run.err);
  ASSERT_FALSE(err.empty());
  EXPECT_EQ(err.front(),
            "flax plan: method pure (the full task: domain 'corridor' has no model "
            "(data/models/corridor.json) and no relaxation rules and no complementary rules, so "
            "not flax); model none; rules none; search bfws; time limit none; memory "
            "limit none; threads " + std::to_string(expected_default_threads()));
  EXPECT_EQ(err.back().rfind("flax plan: solved after ", 0), 0u) << err.back();
  EXPECT_NE(err.back().find("found by step 1 of 1 (full) with 4 of 4 objects kept"),
            std::string::npos)
      << err.back();
}

// `--threads` defaults to the cores (a portfolio where there are several), `--threads 1` is the
// method alone, and an affinity mask of one core gives one thread.
TEST_F(PlanLines, ThreadsDefaultToTheCoresTheProcessMayUse) {
  const int cores = expected_default_threads();
  const std::string task = quote(kDomain) + " " + quote(kTask) + " --method pure";
  const Result plain = flax("plan " + task + " --stats-json " + quote(path("s.json")));
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_NE(lines(plain.err).front().find("; threads " + std::to_string(cores)), std::string::npos)
      << plain.err;
  const nlohmann::json stats = nlohmann::json::parse(slurp(path("s.json")));
  EXPECT_EQ(stats.contains("portfolio"), cores > 1) << stats.dump();
  const Result one = flax("plan " + task + " --threads 1");
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_NE(lines(one.err).front().find("; threads 1"), std::string::npos) << one.err;
  if (std::system("taskset -c 0 true >/dev/null 2>&1") == 0) {
    const std::string command = "taskset -c 0 " + quote(FLAX_BINARY) + " plan " + task +
                                " >/dev/null 2>" + quote(path("pinned.err"));
    ASSERT_EQ(std::system(command.c_str()), 0);
    const std::string pinned = slurp(path("pinned.err"));
    EXPECT_NE(lines(pinned).front().find("; threads 1"), std::string::npos) << pinned;
  }
}

// A portfolio's output is the same on every run (the virtual clock, docs/methods.md): the plan,
// the winner and its work count, with the machine loaded by a busy loop in half the runs.
TEST_F(PlanLines, APortfolioGivesTheSameOutputOnEveryRun) {
  const std::string args = "plan " + quote(kDomain) + " " + quote(kTask) +
                           " --threads 3 --quiet --stats-json " +
                           quote(path("s.json"));
  std::string first_plan, first_winner;
  int64_t first_work = -1;
  for (int run_index = 0; run_index < 4; ++run_index) {
    std::optional<std::thread> busy;
    std::atomic<bool> done{false};
    if (run_index % 2 == 1) {
      busy.emplace([&done] {
        volatile uint64_t x = 0;
        while (!done.load()) x = x + 1;
      });
    }
    const Result r = flax(args);
    done = true;
    if (busy) busy->join();
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json stats = nlohmann::json::parse(slurp(path("s.json")));
    const std::string winner = stats["portfolio"]["winner"].get<std::string>();
    int64_t work = -1;
    for (const auto& member : stats["portfolio"]["members"]) {
      if (member["name"] == winner) work = member["work"].get<int64_t>();
    }
    if (run_index == 0) {
      first_plan = r.out, first_winner = winner, first_work = work;
      continue;
    }
    EXPECT_EQ(r.out, first_plan) << "run " << run_index;
    EXPECT_EQ(winner, first_winner) << "run " << run_index;
    EXPECT_EQ(work, first_work) << "run " << run_index;
  }
}

TEST_F(PlanLines, QuietRunOnTheTimeLimitStillPrintsItsResultLine) {
  const Result run = flax("plan " + quote(kDomain) + " " + quote(kBigTask) +
                       " --method pure --time-limit 0.001 --quiet");
  EXPECT_EQ(run.code, 23) << run.err;
  EXPECT_EQ(run.out, "");
  ASSERT_EQ(count_lines(run.err), 1) << run.err;
  EXPECT_EQ(run.err.rfind("flax plan: time-limit after ", 0), 0u) << run.err;
  EXPECT_NE(run.err.find("(limit 0.001 s): no plan"), std::string::npos) << run.err;
  // Quiet and solved: the result line alone.
  const Result solved = flax("plan " + quote(kDomain) + " " + quote(kTask) + " --quiet");
  ASSERT_EQ(solved.code, 0);
  ASSERT_EQ(count_lines(solved.err), 1) << solved.err;
  EXPECT_EQ(solved.err.rfind("flax plan: solved after ", 0), 0u) << solved.err;
}

TEST_F(PlanLines, DashReadsTheDomainOrTheProblemFromStandardInput) {
  const std::string domain = write("d.pddl", kCorridorDomain);
  const std::string problem = write("p.pddl", kCorridorProblem);
  const Result files = flax("plan " + quote(domain) + " " + quote(problem));
  ASSERT_EQ(files.code, 0) << files.err;
  EXPECT_EQ(files.out, "(step c0 c1)\n(step c1 c2)\n(step c2 c3)\n; cost = 3 (unit cost)\n");
  const Result domain_in = flax("plan - " + quote(problem), domain);
  EXPECT_EQ(domain_in.code, 0) << domain_in.err;
  EXPECT_EQ(domain_in.out, files.out);
  const Result problem_in = flax("plan " + quote(domain) + " -", problem);
  EXPECT_EQ(problem_in.code, 0) << problem_in.err;
  EXPECT_EQ(problem_in.out, files.out);
  // Not both: standard input holds one file.
  const Result both = flax("plan - -", domain);
  EXPECT_EQ(both.code, 2);
  EXPECT_EQ(both.err, "flax plan: only one of the input files can be '-' (standard input)\n");
  // Errors in standard input name it.
  const std::string broken = write("broken.pddl", "(define (problem p) (:domain corridor)\n");
  const Result bad = flax("plan " + quote(domain) + " -", broken);
  EXPECT_EQ(bad.code, 33);
  EXPECT_EQ(bad.err.rfind("<stdin>:", 0), 0u) << bad.err;
  // validate and score read "-" too.
  write("plan.txt", files.out);
  const Result validated = flax("validate " + quote(domain) + " " + quote(problem) + " -",
                             path("plan.txt"));
  EXPECT_EQ(validated.code, 0) << validated.err;
  EXPECT_EQ(validated.out, "valid, cost 3\n");
  const Result scored = flax("score " + quote(kDomain) + " -", kTask);
  EXPECT_EQ(scored.code, 0) << scored.err;
  EXPECT_EQ(scored.out, flax("score " + quote(kDomain) + " " + quote(kTask)).out);
}

// (Sanitizer builds cannot cap the address space; their search's resident-set check stops at
// once instead: exit 22 either way.)
TEST_F(PlanLines, MemoryLimitBelowWhatThePlannerNeedsIsExit22) {
  const Result run = flax("plan " + quote(write("d.pddl", kCorridorDomain)) + " " +
                          quote(write("p.pddl", kCorridorProblem)) + " --memory-limit 1M "
                          "--stats-json " + quote(path("s.json")));
  EXPECT_EQ(run.code, 22) << run.err;
  const auto stats = nlohmann::json::parse(slurp(path("s.json")));
  EXPECT_EQ(stats["exit_code"], 22);
  EXPECT_EQ(stats["memory_limit_mb"], 1);
}

}  // namespace
}  // namespace flax::testing_cli
