// End-to-end planning: parse, ground, search, validate, on IPC and MazeNamo tasks, and the
// `flax plan` command's output, statistics and exit codes.
//
// IpcEasy/*: the tasks of ipc/optimal_costs.tsv on which Fast Downward's A* (LM-cut) expanded at
// most kEasyExpansions states: Data/* those copied into tests/data, Shared/* the rest of
// ../shared's table where it exists. lama-first and gbfs-ff must return plans the validator
// accepts; astar-blind, wherever it finishes within kBlindNodeLimit expansions and 2 s, must return
// exactly the listed optimal cost. IpcBlind.MustFinish names tasks where it has to finish.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "flax/ground_task.hpp"
#include "flax/pddl.hpp"
#include "flax/plan.hpp"
#include "flax/search.hpp"
#include "oneway_task.hpp"
#include "test_data.hpp"
#include "flax/solve.hpp"

namespace flax {
namespace {

constexpr int64_t kEasyExpansions = 300;
constexpr int64_t kBlindNodeLimit = 300000;

using testing::IpcTask;

std::string data(const std::string& rest) { return testing::test_data(rest); }

std::vector<IpcTask> easy(const std::vector<IpcTask>& tasks) {
  std::vector<IpcTask> out;
  for (const IpcTask& t : tasks) {
    if (t.fd_expansions <= kEasyExpansions) out.push_back(t);
  }
  return out;
}

std::string test_name(const ::testing::TestParamInfo<IpcTask>& info) {
  return testing::ipc_test_name(info.param);
}

class IpcEasy : public ::testing::TestWithParam<IpcTask> {};

TEST_P(IpcEasy, BlindIsOptimalAndSatisficingPlansValidate) {
  const IpcTask& t = GetParam();
  const LiftedTask lifted = load_task(t.domain_path(), t.problem_path());
  for (const char* engine : {"astar-blind", "lama-first", "gbfs-ff"}) {
    SearchOptions options;
    options.engine = engine;
    options.deadline = Deadline::in_seconds(20);
    const bool blind = std::string(engine) == "astar-blind";
    if (blind) {
      options.node_limit = kBlindNodeLimit;
      options.deadline = Deadline::in_seconds(2);
    }
    const SolveResult result = solve(lifted, options);
    ASSERT_TRUE(result.grounded) << engine;
    if (blind && (result.status == SearchStatus::kNodeLimit ||
                  result.status == SearchStatus::kTimeLimit)) {
      continue;  // "agrees wherever it finishes"
    }
    ASSERT_EQ(result.status, SearchStatus::kSolved) << engine << ": " << to_string(result.status);
    ASSERT_TRUE(result.plan_on_full.has_value()) << engine << ": " << result.invalid_reason;
    EXPECT_EQ(result.cost, result.search_cost) << engine;
    if (blind) {
      EXPECT_EQ(result.cost, t.optimal_cost);
    } else {
      EXPECT_GE(result.cost, t.optimal_cost) << engine;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Data, IpcEasy, ::testing::ValuesIn(easy(testing::data_ipc_tasks())),
                         test_name);
// Empty without ../shared; IpcEasyShared.Table then says so.
INSTANTIATE_TEST_SUITE_P(Shared, IpcEasy,
                         ::testing::ValuesIn(easy(testing::shared_only_ipc_tasks())), test_name);

TEST(IpcEasyShared, Table) {
  FLAX_SKIP_WITHOUT_SHARED("IpcEasy on the easy tasks of ../shared/ipc/optimal_costs.tsv "
                           "(only Data/*, those of tests/data, ran)");
  EXPECT_GE(easy(testing::shared_only_ipc_tasks()).size(), 40u);
}

TEST(IpcBlind, MustFinish) {
  const std::vector<std::pair<std::string, int64_t>> tasks = {
      {"blocks/probBLOCKS-4-1.pddl", 10}, {"miconic/s1-0.pddl", 4},
      {"gripper/prob01.pddl", 11},        {"rovers/p01.pddl", 10},
      {"satellite/p01-pfile1.pddl", 9},   {"storage/p04.pddl", 8},
      {"tpp/p02.pddl", 8}};
  for (const auto& [problem, optimal] : tasks) {
    const std::string domain_dir = problem.substr(0, problem.find('/'));
    const LiftedTask lifted =
        load_task(data("ipc/" + domain_dir + "/domain.pddl"), data("ipc/" + problem));
    SearchOptions options;
    options.engine = "astar-blind";
    options.node_limit = kBlindNodeLimit;
    const SolveResult result = solve(lifted, options);
    ASSERT_TRUE(result.grounded) << problem;
    ASSERT_EQ(result.status, SearchStatus::kSolved) << problem;
    EXPECT_TRUE(result.plan_on_full.has_value()) << problem << ": " << result.invalid_reason;
    EXPECT_EQ(result.cost, optimal) << problem;
    EXPECT_EQ(result.search_cost, optimal) << problem;
  }
}

TEST(MazeNamo, LamaFirstSolvesEasyTaskWithValidPlan) {
  const LiftedTask lifted =
      load_task(data("reference/domains/mazenamo.pddl"),
                data("reference/mazenamo/10x10_easy/mazenamo_problem_0.pddl"));
  for (const char* engine : {"lama-first", "gbfs-ff"}) {
    SearchOptions options;
    options.engine = engine;
    options.deadline = Deadline::in_seconds(30);
    const SolveResult result = solve(lifted, options);
    ASSERT_TRUE(result.grounded) << engine;
    ASSERT_EQ(result.status, SearchStatus::kSolved) << engine;
    ASSERT_TRUE(result.plan_on_full.has_value()) << engine << ": " << result.invalid_reason;
    // Same input, same plan.
    const SolveResult again = solve(lifted, options);
    ASSERT_TRUE(again.plan.has_value()) << engine;
    EXPECT_EQ(write_plan(*again.plan, lifted), write_plan(*result.plan, lifted)) << engine;
    EXPECT_EQ(again.search.expansions, result.search.expansions) << engine;
  }
}

// --- the command ---

struct CommandResult {
  int exit_code = -1;
  std::string out;
};

CommandResult run_flax(const std::string& arguments) {
  const std::string command = std::string(FLAX_BINARY) + " " + arguments + " 2>/dev/null";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) result.out.append(buffer, n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

class PlanCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(FLAX_BINARY)) GTEST_SKIP() << "flax binary not built";
    dir_ = std::filesystem::temp_directory_path() /
           ("flax_plan_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

// A one-way corridor: the goal is reachable only in one direction.
const char* kCorridorDomain = R"(
(define (domain corridor)
  (:requirements :strips :typing)
  (:types cell)
  (:predicates (at ?c - cell) (next ?a ?b - cell))
  (:action step :parameters (?a ?b - cell)
    :precondition (and (at ?a) (next ?a ?b))
    :effect (and (at ?b) (not (at ?a)))))
)";

std::string corridor_problem(const std::string& start, const std::string& goal) {
  return "(define (problem p) (:domain corridor) (:objects c0 c1 c2 c3 - cell)\n"
         " (:init (at " + start + ") (next c0 c1) (next c1 c2) (next c2 c3))\n"
         " (:goal (at " + goal + ")))\n";
}

TEST_F(PlanCommand, PrintsValidatedPlanAndStatistics) {
  const std::string domain = write("d.pddl", kCorridorDomain);
  const std::string problem = write("p.pddl", corridor_problem("c0", "c3"));
  for (const char* engine : {"lama-first", "gbfs-ff", "astar-blind", "astar-hmax", "astar-lmcut"}) {
    const CommandResult r = run_flax("plan " + domain + " " + problem + " --search " + engine +
                                     " --stats-json " + path("s.json"));
    ASSERT_EQ(r.exit_code, 0) << engine;
    EXPECT_NE(r.out.find("(step c0 c1)\n(step c1 c2)\n(step c2 c3)\n"), std::string::npos)
        << r.out;
    nlohmann::json stats = nlohmann::json::parse(std::ifstream(path("s.json")));
    EXPECT_EQ(stats["status"], "solved");
    EXPECT_EQ(stats["exit_code"], 0);
    EXPECT_EQ(stats["search"], engine);
    EXPECT_EQ(stats["plan_length"], 3);
    EXPECT_EQ(stats["plan_cost"], 3);
    EXPECT_EQ(stats["plan_valid"], true);
    EXPECT_EQ(stats["method"], "pure");
    EXPECT_TRUE(stats["commit"].is_string() && !stats["commit"].get<std::string>().empty());
    EXPECT_TRUE(stats["time_limit"].is_null());
    EXPECT_GT(stats["peak_memory_kb"].get<int64_t>(), 0);
    EXPECT_EQ(stats["steps"].size(), 1u);
    EXPECT_EQ(stats["grounding"]["operators"], 3);
    EXPECT_GE(stats["search_stats"]["expansions"].get<int64_t>(), 1);
  }
  // --plan-file: the plan goes there, not to stdout; the validator agrees.
  const CommandResult r = run_flax("plan " + domain + " " + problem + " --quiet --plan-file " +
                                   path("plan.txt"));
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(run_flax("validate " + domain + " " + problem + " " + path("plan.txt")).exit_code, 0);
}

// --grounding: each mode plans the example; the stats say how it was grounded; a bad value (and
// "lifted", which Flax does not have) is a usage error before any work.
TEST_F(PlanCommand, GroundingModes) {
  const std::string domain = std::string(FLAX_SOURCE_DIR) + "/data/domains/mazenamo.pddl";
  const std::string problem = std::string(FLAX_SOURCE_DIR) + "/data/examples/mazenamo_10x10.pddl";
  for (const char* mode : {"auto", "full", "partial"}) {
    const std::string stats = path(std::string(mode) + ".json");
    ASSERT_EQ(run_flax("plan " + domain + " " + problem + " --method pure --quiet --grounding " +
                       mode + " --stats-json " + stats + " --plan-file " + path("p.txt"))
                  .exit_code,
              0)
        << mode;
    const nlohmann::json g = nlohmann::json::parse(std::ifstream(stats))["grounding"];
    EXPECT_EQ(g["rounds"].get<int64_t>() >= 1, true) << mode;
    // The example is small: auto grounds it whole; partial cuts it in round 1.
    EXPECT_EQ(g["partial"].get<bool>(), std::string(mode) == "partial") << mode;
    EXPECT_EQ(run_flax("validate " + domain + " " + problem + " " + path("p.txt")).exit_code, 0);
  }
  for (const char* bad : {"lifted", "none"}) {
    EXPECT_EQ(run_flax("plan " + domain + " " + problem + " --grounding " + bad).exit_code, 2)
        << bad;
  }
}

TEST_F(PlanCommand, SeedSelectsTheShippedModelOfThatSeed) {
  const std::string domain = std::string(FLAX_SOURCE_DIR) + "/data/domains/mazenamo.pddl";
  const std::string problem = std::string(FLAX_SOURCE_DIR) + "/data/examples/mazenamo_10x10.pddl";
  for (int seed : {0, 1, 2}) {
    const std::string stats = path("seed" + std::to_string(seed) + ".json");
    ASSERT_EQ(run_flax("plan " + domain + " " + problem + " --method ploi --quiet --seed " +
                       std::to_string(seed) + " --stats-json " + stats)
                  .exit_code,
              0);
    const std::string model = nlohmann::json::parse(std::ifstream(stats))["model"];
    const std::string expected = seed == 0 ? "/models/mazenamo.json"
                                           : "/models/mazenamo_seed" + std::to_string(seed) + ".json";
    EXPECT_EQ(model.substr(model.size() - expected.size()), expected) << model;
  }
  // A seed no model was trained with: a usage error naming the file to make.
  const CommandResult missing =
      run_flax("plan " + domain + " " + problem + " --seed 9 --quiet 2>&1");
  EXPECT_EQ(missing.exit_code, 2);
}

// --goal-dead-ends on the one-way task (tests/oneway_task.hpp: unsolvable, its proof searches
// every state, exit 11). "all" drops the dead end's states on the full task, the same proof in
// fewer expansions; pure's default ("pruned": pruned object sets only) searches the full task as
// "off" does; a bad value is a usage error.
TEST_F(PlanCommand, GoalDeadEndsAreDroppedWhereAsked) {
  const std::string domain = write("oneway.pddl", test_tasks::kOneWayDomain);
  const std::string problem = write("oneway_p.pddl", test_tasks::kOneWayProblem);
  auto expansions = [&](const std::string& mode) {
    const std::string stats = path(mode + ".json");
    const std::string flag = mode.empty() ? "" : " --goal-dead-ends " + mode;
    const CommandResult r = run_flax("plan " + domain + " " + problem +
                                     " --method pure --threads 1 --quiet" + flag +
                                     " --stats-json " + stats);
    EXPECT_EQ(r.exit_code, 11) << mode;
    const nlohmann::json search = nlohmann::json::parse(std::ifstream(stats))["search_stats"];
    // The dropped successors are reported exactly when the pruning ran.
    EXPECT_EQ(search.contains("goal_dead_ends"), mode == "all") << search.dump();
    if (mode == "all") {
      EXPECT_GT(search["goal_dead_ends"].get<int64_t>(), 0);
    }
    return search["expansions"].get<int64_t>();
  };
  const int64_t all = expansions("all");
  const int64_t off = expansions("off");
  EXPECT_LT(all, off);
  EXPECT_EQ(expansions(""), off);
  EXPECT_EQ(expansions("pruned"), off);
  EXPECT_EQ(run_flax("plan " + domain + " " + problem + " --goal-dead-ends sometimes 2>&1").exit_code,
            2);
}

TEST_F(PlanCommand, Step1ClockIsWallOrShare) {
  const std::string domain = write("d.pddl", kCorridorDomain);
  const std::string problem = write("p.pddl", corridor_problem("c0", "c3"));
  for (const char* clock : {"wall", "share"}) {
    EXPECT_EQ(run_flax("plan " + domain + " " + problem + " --threads 1 --quiet --step1-clock " +
                       clock).exit_code,
              0)
        << clock;
  }
  EXPECT_EQ(run_flax("plan " + domain + " " + problem + " --step1-clock sundial").exit_code, 2);
}

TEST_F(PlanCommand, ExitCodes) {
  const std::string domain = write("d.pddl", kCorridorDomain);
  // The goal lies behind the start: grounding proves it unreachable.
  const std::string backwards = write("b.pddl", corridor_problem("c2", "c0"));
  CommandResult r = run_flax("plan " + domain + " " + backwards + " --stats-json " + path("s.json"));
  EXPECT_EQ(r.exit_code, 11);
  EXPECT_EQ(r.out, "");
  const nlohmann::json unsolvable = nlohmann::json::parse(std::ifstream(path("s.json")));
  EXPECT_EQ(unsolvable["status"], "unsolvable");
  EXPECT_NE(unsolvable.value("detail", "").find("grounding proved the task unsolvable: goal atom"),
            std::string::npos)
      << unsolvable.dump();

  const std::string problem = write("p.pddl", corridor_problem("c0", "c3"));
  EXPECT_EQ(run_flax("plan " + domain + " " + problem + " --search astar-magic").exit_code, 2);
  EXPECT_EQ(run_flax("plan " + domain + " " + problem + " --node-limit 1 --search astar-blind")
                .exit_code,
            12);
  const std::string broken = write("broken.pddl", "(define (problem p) (:domain corridor)");
  r = run_flax("plan " + domain + " " + broken + " --stats-json " + path("e.json"));
  EXPECT_EQ(r.exit_code, 33);
  nlohmann::json stats = nlohmann::json::parse(std::ifstream(path("e.json")));
  EXPECT_EQ(stats["status"], "error");
  EXPECT_EQ(stats["exit_code"], 33);
}

}  // namespace
}  // namespace flax
