// The child runner and one row end to end, with a fake planner (a shell script) in place of
// `flax plan`: each "method" name selects one behaviour, so every failure mode is reproducible.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <set>
#include <thread>

#include "harness/test_util.hpp"
#include "flax/harness.hpp"

namespace flax::harness {
namespace {

using testing::ScratchDir;
using Clock = std::chrono::steady_clock;

constexpr const char* kDomain = R"((define (domain walk)
  (:requirements :strips :typing)
  (:types cell)
  (:predicates (at ?c - cell) (adj ?a ?b - cell))
  (:action move
    :parameters (?from ?to - cell)
    :precondition (and (at ?from) (adj ?from ?to))
    :effect (and (not (at ?from)) (at ?to))))
)";

constexpr const char* kProblem = R"((define (problem walk-3) (:domain walk)
  (:objects c1 c2 c3 - cell)
  (:init (at c1) (adj c1 c2) (adj c2 c3))
  (:goal (at c3)))
)";

// $1 stats file, $2 plan file, $3 behaviour.
constexpr const char* kFakePlanner = R"SH(stats="$1"; plan="$2"
case "$3" in
  good)
    printf '(move c1 c2)\n(move c2 c3)\n; cost = 2 (unit cost)\n' > "$plan"
    printf '{"status":"solved","exit_code":0,"method":"pure","total_seconds":0.25,"plan_length":2,"plan_cost":2,"plan_valid":true,"peak_memory_kb":1000,"objects_total":3,"steps":[{"step":"ploi","objects":2,"threshold":0.81,"seconds":0.1,"status":"unsolvable"},{"step":"full","objects":3,"threshold":null,"seconds":0.15,"status":"solved"}]}' > "$stats" ;;
  bad)
    printf '(move c1 c3)\n' > "$plan"
    printf '{"status":"solved","exit_code":0,"total_seconds":0.1,"plan_valid":true}' > "$stats" ;;
  noplan)
    printf '{"status":"solved","exit_code":0,"total_seconds":0.1}' > "$stats" ;;
  slow)
    printf '(move c1 c2)\n(move c2 c3)\n' > "$plan"
    printf '{"status":"solved","exit_code":0,"total_seconds":99}' > "$stats" ;;
  unsolvable)
    printf '{"status":"unsolvable","exit_code":11,"total_seconds":0.5,"objects_total":3}' > "$stats"
    exit 11 ;;
  garbled)
    printf '{"status":"solved", "total_sec' > "$stats" ;;
  weird)
    printf '{"status":"happy"}' > "$stats" ;;
  nostats)
    echo "something went wrong" >&2 ;;
  oom)
    exit 22 ;;
  crash)
    echo "about to crash" >&2
    kill -SEGV $$ ;;
  sleep)
    sleep 30 ;;
  ulimit)
    printf '{"status":"error","exit_code":33,"detail":"ulimit %s"}' "$(ulimit -v)" > "$stats"
    exit 33 ;;
esac
)SH";

class RunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.write("domain.pddl", kDomain);
    for (const char* task : {"p1.pddl", "p2.pddl", "p3.pddl"}) dir_.write(task, kProblem);
    dir_.write("fake.sh", kFakePlanner);
    config_.command = {"/bin/sh", dir_.file("fake.sh"), "{stats}", "{plan}", "{method}"};
    config_.grace_seconds = 0.3;
    config_.memory_mb = 0;
    config_.scratch_dir = dir_.path();
  }

  RunSpec spec(const std::string& method, const std::string& task = "p1.pddl",
               double budget = 5) const {
    RunSpec run;
    run.suite = "walk";
    run.task = task;
    run.domain_path = dir_.file("domain.pddl");
    run.problem_path = dir_.file(task);
    run.method = method;
    run.budget = budget;
    return run;
  }

  Row run(const std::string& method, double budget = 5) {
    return execute_run(spec(method, "p1.pddl", budget), config_);
  }

  ScratchDir dir_;
  RunnerConfig config_;
};

TEST_F(RunnerTest, SolvedRunIsRevalidatedAndRecordsTheStats) {
  Row row = run("good");
  EXPECT_EQ(row.status, RunStatus::kSolved) << row.error;
  EXPECT_TRUE(row.solved);
  EXPECT_EQ(row.plan_length, 2);
  EXPECT_EQ(row.plan_cost, 2);
  EXPECT_EQ(row.planner_time_s, 0.25);
  EXPECT_EQ(row.objects_total, 3);
  ASSERT_EQ(row.steps.size(), 2u);
  EXPECT_EQ(row.steps[0].objects, 2);
  EXPECT_EQ(row.steps[0].threshold, 0.81);
  EXPECT_EQ(row.steps[1].step, StepKind::kFull);
  EXPECT_EQ(row.exit_code, 0);
  EXPECT_GT(row.time_s, 0);
  EXPECT_DOUBLE_EQ(row.overrun_s, row.time_s - 5);  // ended this far past its 5 s budget
  EXPECT_GT(row.peak_memory_kb, 0);
  EXPECT_EQ(row.error, "");
  EXPECT_GE(row.harness_overhead_s, 0);
}

TEST_F(RunnerTest, InvalidPlanIsAFailureThatSaysWhy) {
  Row row = run("bad");
  EXPECT_EQ(row.status, RunStatus::kInvalidPlan);
  EXPECT_FALSE(row.solved);
  EXPECT_NE(row.error.find("does not validate"), std::string::npos) << row.error;
  EXPECT_NE(row.error.find("claimed it valid"), std::string::npos) << row.error;
  Row missing = run("noplan");
  EXPECT_EQ(missing.status, RunStatus::kInvalidPlan);
  EXPECT_NE(missing.error.find("no plan file"), std::string::npos) << missing.error;
}

TEST_F(RunnerTest, PlanAfterTheBudgetDoesNotCount) {
  Row row = run("slow");
  EXPECT_EQ(row.status, RunStatus::kOverBudget);
  EXPECT_FALSE(row.solved);
}

TEST_F(RunnerTest, PlannerFailuresKeepTheirStatus) {
  Row row = run("unsolvable");
  EXPECT_EQ(row.status, RunStatus::kUnsolvable);
  EXPECT_EQ(row.exit_code, 11);
  EXPECT_FALSE(row.solved);
  EXPECT_EQ(row.planner_time_s, 0.5);
}

TEST_F(RunnerTest, MissingOrGarbledStatsIsAFailedRowWithTheReason) {
  Row garbled = run("garbled");
  EXPECT_EQ(garbled.status, RunStatus::kBadStats);
  EXPECT_NE(garbled.error.find("malformed JSON, expected a flax stats file"), std::string::npos) << garbled.error;
  Row weird = run("weird");
  EXPECT_EQ(weird.status, RunStatus::kBadStats);
  EXPECT_NE(weird.error.find("unknown status \"happy\""), std::string::npos) << weird.error;
  Row missing = run("nostats");
  EXPECT_EQ(missing.status, RunStatus::kBadStats);
  EXPECT_NE(missing.error.find("no stats file"), std::string::npos) << missing.error;
  EXPECT_NE(missing.error.find("something went wrong"), std::string::npos) << missing.error;
  // Without stats, an exit code with a known meaning still names the failure.
  Row oom = run("oom");
  EXPECT_EQ(oom.status, RunStatus::kMemoryLimit);
  EXPECT_EQ(oom.exit_code, 22);
}

TEST_F(RunnerTest, CrashingChildIsOneCrashRow) {
  Row row = run("crash");
  EXPECT_EQ(row.status, RunStatus::kCrash);
  EXPECT_EQ(row.signal, SIGSEGV);
  EXPECT_EQ(row.exit_code, -1);
  EXPECT_NE(row.error.find("SIGSEGV"), std::string::npos) << row.error;
  EXPECT_NE(row.error.find("about to crash"), std::string::npos) << row.error;
}

TEST_F(RunnerTest, RunawayChildIsKilledAtBudgetPlusGrace) {
  auto start = Clock::now();
  Row row = run("sleep", 0.2);
  double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_EQ(row.status, RunStatus::kTimeout);
  EXPECT_EQ(row.signal, SIGKILL);
  EXPECT_GE(row.time_s, 0.5);
  EXPECT_LT(elapsed, 3.0);
}

TEST_F(RunnerTest, MemoryCapReachesTheChild) {
  config_.memory_mb = 300;
  Row row = run("ulimit");
  EXPECT_EQ(row.status, RunStatus::kError);
  EXPECT_EQ(row.error, "ulimit 307200");  // kB
}

TEST_F(RunnerTest, CommandThatCannotStartIsOneRow) {
  config_.command = {dir_.file("no-such-planner")};
  Row row = run("good");
  EXPECT_EQ(row.status, RunStatus::kSpawnFailed);
  EXPECT_NE(row.error.find("no-such-planner"), std::string::npos) << row.error;
}

TEST_F(RunnerTest, ModelOptionOnlyForLearnedMethods) {
  // The fake planner echoes its arguments into the detail of an "error" stats file.
  dir_.write("echo.sh",
             "printf '{\"status\":\"error\",\"detail\":\"%s\"}' \"$*\" > \"$1\"\n");
  config_.command = {"/bin/sh", dir_.file("echo.sh"), "{stats}", "{method}", "{model-option}",
                     "b={budget}", "s={seed}"};
  RunSpec learned = spec("flax");
  learned.model = "m.json";
  learned.seed = 3;
  learned.budget = 2.5;
  Row row = execute_run(learned, config_);
  EXPECT_EQ(row.error, row.error.substr(0, row.error.find(' ')) + " flax --model m.json b=2.5 s=3");
  RunSpec pure = learned;
  pure.method = "pure";
  row = execute_run(pure, config_);
  EXPECT_NE(row.error.find(" pure b=2.5 s=3"), std::string::npos) << row.error;
  EXPECT_EQ(row.error.find("--model"), std::string::npos) << row.error;
}

TEST_F(RunnerTest, BenchmarkResumesAfterAnInterruptedWriteToTheSameTable) {
  std::vector<RunSpec> runs;
  for (const char* task : {"p1.pddl", "p2.pddl", "p3.pddl"}) {
    for (const char* method : {"good", "unsolvable", "crash"}) runs.push_back(spec(method, task));
  }
  BenchOptions options;
  options.jobs = 3;
  options.progress = false;
  options.out_path = dir_.file("all.jsonl");
  BenchSummary all = run_benchmark(runs, config_, options);
  EXPECT_EQ(all.executed, 9);
  EXPECT_EQ(all.solved, 3);
  EXPECT_EQ(all.overheads.size(), 9u);
  ResultsFile complete = read_results(options.out_path);
  ASSERT_EQ(complete.rows.size(), 9u);
  std::set<std::string> keys;
  for (const Row& row : complete.rows) keys.insert(row.key());
  EXPECT_EQ(keys.size(), 9u);
  // The planner's own time is deterministic here, the wall clock is not.
  const std::string table = render_csv(make_report(complete.rows, TimeSource::kPlanner));

  // An interrupted run: four rows written, the fifth cut in the middle.
  std::string partial;
  for (int i = 0; i < 4; ++i) partial += row_to_json(complete.rows[i]) + "\n";
  std::string fifth = row_to_json(complete.rows[4]);
  partial += fifth.substr(0, fifth.size() - 7);
  dir_.write("resumed.jsonl", partial);
  options.out_path = dir_.file("resumed.jsonl");
  BenchSummary resumed = run_benchmark(runs, config_, options);
  EXPECT_EQ(resumed.skipped, 4);
  EXPECT_EQ(resumed.executed, 5);
  ResultsFile after = read_results(options.out_path);
  EXPECT_TRUE(after.warnings.empty());
  ASSERT_EQ(after.rows.size(), 9u);
  EXPECT_EQ(render_csv(make_report(after.rows, TimeSource::kPlanner)), table);

  // Everything done: a third start runs nothing.
  BenchSummary again = run_benchmark(runs, config_, options);
  EXPECT_EQ(again.executed, 0);
  EXPECT_EQ(again.skipped, 9);
}

TEST_F(RunnerTest, InterruptKillsRunningChildrenAndWritesNoPartialRow) {
  std::vector<RunSpec> runs = {spec("sleep", "p1.pddl", 20), spec("sleep", "p2.pddl", 20)};
  BenchOptions options;
  options.jobs = 2;
  options.progress = false;
  options.out_path = dir_.file("interrupted.jsonl");
  std::atomic<bool> interrupt{false};
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    interrupt = true;
  });
  auto start = Clock::now();
  BenchSummary summary = run_benchmark(runs, config_, options, &interrupt);
  stopper.join();
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 3.0);
  EXPECT_TRUE(summary.interrupted);
  EXPECT_EQ(summary.executed, 0);
  EXPECT_TRUE(read_results(options.out_path).rows.empty());
}

TEST(RunChild, ExitCodeSignalAndWallClock) {
  ChildOutcome ok = run_child({"/bin/sh", "-c", "exit 7"}, {}, "");
  EXPECT_EQ(ok.end, ChildOutcome::End::kExited);
  EXPECT_EQ(ok.exit_code, 7);
  ChildOutcome segv = run_child({"/bin/sh", "-c", "kill -SEGV $$"}, {}, "");
  EXPECT_EQ(segv.end, ChildOutcome::End::kSignaled);
  EXPECT_EQ(segv.signal, SIGSEGV);
  ChildOutcome killed = run_child({"/bin/sh", "-c", "kill -KILL $$"}, {5, 0}, "");
  EXPECT_EQ(killed.end, ChildOutcome::End::kSignaled) << "killed by itself, not by the cap";
  ChildLimits cap{0.3, 0};
  ChildOutcome slow = run_child({"/bin/sh", "-c", "sleep 20; exit 0"}, cap, "");
  EXPECT_EQ(slow.end, ChildOutcome::End::kTimedOut);
  EXPECT_GE(slow.wall_seconds, 0.3);
  EXPECT_LT(slow.wall_seconds, 2.0);
  ChildOutcome missing = run_child({"/nonexistent/planner"}, {}, "");
  EXPECT_EQ(missing.end, ChildOutcome::End::kSpawnFailed);
}

}  // namespace
}  // namespace flax::harness
