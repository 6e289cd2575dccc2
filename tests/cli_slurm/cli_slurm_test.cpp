// `flax bench --slurm` and `flax train --labels-only --slurm` end to end. Two parts:
// - Without Slurm: the sweep folder is written, its shards are run by hand (`--sweep DIR
//   --shard i/N`, what an array task runs) and collected; the merge must equal a local run.
// - Against a real single-node Slurm cluster that the suite starts itself on this machine
//   (slurm_cluster.sh: munged, slurmctld, slurmd, all in a temporary folder, stopped at the end
//   and by a watchdog should the test die): an array of 4 tasks, then a cancelled task and
//   `--collect --resume` resubmitting only its shard. Skipped with the reason where Slurm cannot
//   run (not installed, not root). Not built under the sanitizers (cmake/FlaxTests.cmake lists
//   it as skipped there): the Release stage runs it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "flax/harness.hpp"
#include "flax/slurm.hpp"

namespace {

namespace fs = std::filesystem;
using flax::harness::read_results;
using flax::harness::Row;

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

Result sh(const std::string& command) {
  Result result;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string flax() { return FLAX_BINARY; }

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

std::string make_temp_dir(const char* name) {
  std::string pattern = (fs::temp_directory_path() / (std::string(name) + "-XXXXXX")).string();
  return mkdtemp(pattern.data()) != nullptr ? pattern : "";
}

// A walking domain: tasks of several lengths and one that cannot be solved, so the verdicts
// differ between rows and are the same on every machine.
void write_suite(const std::string& dir) {
  fs::create_directories(dir);
  std::ofstream(dir + "/domain.pddl") << R"((define (domain walk) (:requirements :strips)
  (:predicates (at ?c) (adj ?a ?b))
  (:action move :parameters (?from ?to) :precondition (and (at ?from) (adj ?from ?to))
    :effect (and (not (at ?from)) (at ?to)))))";
  for (int length = 1; length <= 4; ++length) {
    std::ostringstream task;
    task << "(define (problem w" << length << ") (:domain walk) (:objects";
    for (int i = 0; i <= length; ++i) task << " c" << i;
    task << ")\n  (:init (at c0)";
    for (int i = 0; i < length; ++i) task << " (adj c" << i << " c" << i + 1 << ")";
    task << ") (:goal (at c" << length << ")))\n";
    std::ofstream(dir + "/walk_" + std::to_string(length) + ".pddl") << task.str();
  }
  std::ofstream(dir + "/walk_stuck.pddl")
      << "(define (problem s) (:domain walk) (:objects a b c)\n"
         "  (:init (at a) (adj a b)) (:goal (at c)))\n";
}

// What must agree between two runs of the same sweep: the key and the verdict.
std::map<std::string, std::string> verdicts(const std::vector<Row>& rows) {
  std::map<std::string, std::string> out;
  for (const Row& row : rows) {
    out[row.key()] = std::string(to_string(row.status)) + " solved=" +
                     (row.solved ? "1" : "0") + " length=" + std::to_string(row.plan_length) +
                     " cost=" + std::to_string(row.plan_cost);
  }
  return out;
}

class SweepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(flax())) GTEST_SKIP() << "build the flax target first: " << flax();
    dir_ = make_temp_dir("flax-sweep-test");
    ASSERT_FALSE(dir_.empty());
    write_suite(dir_ + "/walk");
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }
  // The sweep: 5 tasks x 1 method x 2 seeds = 10 runs of the real planner. Each needs a few
  // milliseconds; the 10 s budget only keeps a heavily loaded machine from turning a verdict
  // into a time limit in one of the two runs compared.
  std::string sweep_args() const {
    return " --suite " + dir_ + "/walk --method pure --seeds 2 --time-limit 10 --no-progress";
  }
  std::vector<Row> local_rows() {
    const std::string out = dir_ + "/local.jsonl";
    Result local = sh(flax() + " bench" + sweep_args() + " --jobs 2 --out " + out);
    EXPECT_EQ(local.exit_code, 0) << local.output;
    return read_results(out).rows;
  }
  std::string dir_;
};

TEST_F(SweepTest, ShardsRunByHandCollectToTheLocalResult) {
  const std::string sweep = dir_ + "/sweep";
  Result wrote = sh(flax() + " bench" + sweep_args() + " --slurm --array-size 3 --partition "
                    "short --time 10 --out " + sweep);
  ASSERT_EQ(wrote.exit_code, 0) << wrote.output;
  EXPECT_NE(wrote.output.find("10 runs (1 suites x 1 methods x 2 seeds)"), std::string::npos)
      << wrote.output;
  const std::string script = read_text(sweep + "/job.sh");
  EXPECT_NE(script.find("#SBATCH --array=0-2\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --partition=short\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --time=10\n"), std::string::npos) << script;
  EXPECT_NE(script.find(" bench --sweep " + sweep + " --shard \"${SLURM_ARRAY_TASK_ID}\"/3"),
            std::string::npos)
      << script;

  // Before any shard ran: everything missing, exit 3, shards listed.
  Result empty = sh(flax() + " bench --collect " + sweep);
  EXPECT_EQ(empty.exit_code, 3) << empty.output;
  EXPECT_NE(empty.output.find("0 present, 10 missing"), std::string::npos) << empty.output;
  EXPECT_NE(empty.output.find("--collect " + sweep + " --resume"), std::string::npos);

  for (int shard : {0, 2}) {
    Result ran = sh(flax() + " bench --sweep " + sweep + " --shard " + std::to_string(shard) +
                    "/3 --no-progress");
    ASSERT_EQ(ran.exit_code, 0) << ran.output;
  }
  Result partial = sh(flax() + " bench --collect " + sweep);
  EXPECT_EQ(partial.exit_code, 3) << partial.output;
  EXPECT_NE(partial.output.find("shard 1/3: 3 of 3 runs missing"), std::string::npos)
      << partial.output;
  EXPECT_EQ(partial.output.find("shard 0/3"), std::string::npos) << partial.output;
  // A shard of another size is refused.
  Result wrong = sh(flax() + " bench --sweep " + sweep + " --shard 1/4");
  EXPECT_EQ(wrong.exit_code, 2) << wrong.output;

  ASSERT_EQ(sh(flax() + " bench --sweep " + sweep + " --shard 1/3 --no-progress").exit_code, 0);
  Result complete = sh(flax() + " bench --collect " + sweep + " --out " + dir_ + "/merged.jsonl");
  ASSERT_EQ(complete.exit_code, 0) << complete.output;
  const std::vector<Row> merged = read_results(dir_ + "/merged.jsonl").rows;
  ASSERT_EQ(merged.size(), 10u);
  EXPECT_EQ(verdicts(merged), verdicts(local_rows()));
  int solved = 0;
  for (const Row& row : merged) {
    solved += row.solved;
    EXPECT_FALSE(row.node.empty());
    EXPECT_FALSE(row.cpu_model.empty());
    EXPECT_FALSE(row.cpus.empty()) << "an array task's run is pinned to a CPU";
  }
  EXPECT_EQ(solved, 8);  // the stuck task is unsolvable under both seeds

  // flax report reads the folder as it reads the merged file.
  Result folder = sh(flax() + " report " + sweep);
  Result file = sh(flax() + " report " + dir_ + "/merged.jsonl");
  ASSERT_EQ(folder.exit_code, 0) << folder.output;
  EXPECT_EQ(folder.output, file.output);
}

TEST_F(SweepTest, ReportFlagsMixedHardwareAndIncompleteSweeps) {
  std::vector<Row> rows = local_rows();
  ASSERT_EQ(rows.size(), 10u);
  {
    flax::harness::ResultsWriter writer(dir_ + "/mixed.jsonl");
    for (size_t i = 0; i < rows.size(); ++i) {
      rows[i].cpu_model = i < 4 ? "Intel Xeon Gold 6248" : "AMD EPYC 7742";
      rows[i].node = i < 4 ? "n1" : "n2";
      writer.append(rows[i]);
    }
  }
  Result report = sh(flax() + " report " + dir_ + "/mixed.jsonl");
  ASSERT_EQ(report.exit_code, 0) << report.output;
  EXPECT_NE(report.output.find("MIXED HARDWARE: the rows come from 2 CPU models on 2 nodes "
                               "(AMD EPYC 7742: 6 rows; Intel Xeon Gold 6248: 4 rows)"),
            std::string::npos)
      << report.output;
  EXPECT_NE(report.output.find("walk pure"), std::string::npos) << report.output;

  const std::string sweep = dir_ + "/sweep";
  ASSERT_EQ(sh(flax() + " bench" + sweep_args() + " --slurm --array-size 2 --out " + sweep)
                .exit_code,
            0);
  ASSERT_EQ(sh(flax() + " bench --sweep " + sweep + " --shard 0/2 --no-progress").exit_code, 0);
  Result incomplete = sh(flax() + " report " + sweep);
  ASSERT_EQ(incomplete.exit_code, 0) << incomplete.output;
  EXPECT_NE(incomplete.output.find("is INCOMPLETE: 10 runs in 2 shards: 5 present, 5 missing"),
            std::string::npos)
      << incomplete.output;
}

TEST_F(SweepTest, BadClusterOptionsAreOneLineAndExit2) {
  const std::string sweep = dir_ + "/sweep";
  for (const std::string& extra :
       {std::string(" --slurm --out ") + sweep,  // neither --array-size nor --time
        " --slurm --time 5x --out " + sweep, " --slurm --array-size 2 --shard 0/2 --out " + sweep,
        " --slurm --array-size 2 --sbatch-option account --out " + sweep}) {
    Result bad = sh(flax() + " bench" + sweep_args() + extra);
    EXPECT_EQ(bad.exit_code, 2) << extra << "\n" << bad.output;
  }
  Result resume = sh(flax() + " bench" + sweep_args() + " --resume --out " + dir_ + "/r.jsonl");
  EXPECT_EQ(resume.exit_code, 2) << resume.output;
  // The array size from --time: 10 runs of at most 10 + 3 + 1 s, 60 s per task -> 3 tasks;
  // 180 s per task -> 1 task.
  ASSERT_EQ(sh(flax() + " bench" + sweep_args() + " --slurm --time 1 --out " + dir_ + "/three")
                .exit_code,
            0);
  EXPECT_NE(read_text(dir_ + "/three/job.sh").find("#SBATCH --array=0-2\n"), std::string::npos);
  ASSERT_EQ(sh(flax() + " bench" + sweep_args() + " --slurm --time 3 --out " + sweep).exit_code, 0);
  EXPECT_NE(read_text(sweep + "/job.sh").find("#SBATCH --array=0\n"), std::string::npos);
  // Another sweep into the same folder is refused, the same one is not.
  EXPECT_EQ(sh(flax() + " bench" + sweep_args() + " --slurm --time 3 --out " + sweep).exit_code, 0);
  EXPECT_EQ(sh(flax() + " bench" + sweep_args() + " --slurm --array-size 2 --out " + sweep)
                .exit_code,
            2);
  Result not_a_sweep = sh(flax() + " bench --collect " + dir_ + "/walk");
  EXPECT_EQ(not_a_sweep.exit_code, 33) << not_a_sweep.output;
}

TEST_F(SweepTest, LabelShardsFillTheSharedCache) {
  const std::string sweep = dir_ + "/labels";
  const std::string train = flax() + " train --domain " + dir_ + "/walk/domain.pddl --problems " +
                            dir_ + "/walk --time-cap 5";
  Result wrote = sh(train + " --labels-only --slurm --array-size 2 --out " + sweep);
  ASSERT_EQ(wrote.exit_code, 0) << wrote.output;
  EXPECT_NE(read_text(sweep + "/job.sh").find(" train --labels-only --sweep " + sweep), std::string::npos);
  Result none = sh(flax() + " train --collect " + sweep);
  EXPECT_EQ(none.exit_code, 3) << none.output;
  EXPECT_NE(none.output.find("5 problems in 2 shards: 5 missing"), std::string::npos) << none.output;
  ASSERT_EQ(sh(flax() + " train --labels-only --sweep " + sweep + " --shard 1/2").exit_code, 0);
  Result half = sh(flax() + " train --collect " + sweep);
  EXPECT_EQ(half.exit_code, 3) << half.output;
  EXPECT_NE(half.output.find("shard 0/2: 3 missing"), std::string::npos) << half.output;
  EXPECT_EQ(half.output.find("shard 1/2"), std::string::npos) << half.output;
  ASSERT_EQ(sh(flax() + " train --labels-only --sweep " + sweep + " --shard 0/2").exit_code, 0);
  Result full = sh(flax() + " train --collect " + sweep);
  ASSERT_EQ(full.exit_code, 0) << full.output;
  EXPECT_NE(full.output.find("4 labeled, 1 unsolvable, 0 missing"), std::string::npos)
      << full.output;
  // Training then finds every label in the cache and searches nothing.
  Result trained = sh(train + " --label-cache " + sweep + "/labels --epochs 2 --out " + dir_ +
                      "/model.json");
  ASSERT_EQ(trained.exit_code, 0) << trained.output;
  EXPECT_NE(trained.output.find("4 of 5 tasks labelled (5 from the cache)"), std::string::npos)
      << trained.output;
}

// ---------------------------------------------------------------------------------------------
// A real Slurm.

class SlurmCluster : public SweepTest {
 public:
  static void SetUpTestSuite() {
    cluster_ = make_temp_dir("flax-slurm");
    if (cluster_.empty()) {
      skip_reason_ = "cannot make a temporary folder";
      return;
    }
    const Result up = sh("bash " + std::string(FLAX_SOURCE_DIR) +
                         "/tests/cli_slurm/slurm_cluster.sh start " + cluster_ + " " +
                         std::to_string(getpid()));
    if (up.exit_code != 0) {
      skip_reason_ = "no Slurm cluster on this machine: " + up.output;
      return;
    }
    setenv("SLURM_CONF", (cluster_ + "/slurm.conf").c_str(), 1);
  }
  static void TearDownTestSuite() {
    if (cluster_.empty()) return;
    sh("bash " + std::string(FLAX_SOURCE_DIR) + "/tests/cli_slurm/slurm_cluster.sh stop " +
       cluster_);
    std::error_code ec;
    fs::remove_all(cluster_, ec);
    unsetenv("SLURM_CONF");
  }

 protected:
  void SetUp() override {
    if (!skip_reason_.empty()) GTEST_SKIP() << skip_reason_;
    SweepTest::SetUp();
  }
  // Polls squeue until no task of `name` is pending or running (generous: on a loaded 2-core
  // machine the array's tasks queue behind each other).
  void wait_for(const std::string& name, double seconds = 180) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < deadline) {
      if (flax::slurm::active_tasks(name).empty()) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    ADD_FAILURE() << name << " still queued after " << seconds << " s:\n"
                  << sh("squeue; tail -n 20 " + cluster_ + "/log/slurmctld.log").output;
  }
  std::string job_name(const std::string& sweep) {
    return flax::slurm::sweep_job_name(flax::slurm::read_sweep(sweep));
  }
  std::string logs(const std::string& sweep) {
    return sh("tail -n 5 " + sweep + "/logs/*").output;
  }
  static std::string cluster_, skip_reason_;
};

std::string SlurmCluster::cluster_;
std::string SlurmCluster::skip_reason_;

TEST_F(SlurmCluster, ArrayOfFourMatchesTheLocalRun) {
  const std::string sweep = dir_ + "/sweep";
  Result submitted = sh(flax() + " bench" + sweep_args() +
                        " --slurm --submit --array-size 4 --cpus-per-task 1 --time 5 --out " +
                        sweep);
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;
  EXPECT_NE(submitted.output.find("submitted job array"), std::string::npos) << submitted.output;
  wait_for(job_name(sweep));

  Result collected = sh(flax() + " bench --collect " + sweep);
  ASSERT_EQ(collected.exit_code, 0) << collected.output << logs(sweep);
  const std::vector<Row> merged = read_results(sweep + "/results.jsonl").rows;
  ASSERT_EQ(merged.size(), 10u);
  EXPECT_EQ(verdicts(merged), verdicts(local_rows()));
  // Four array tasks ran, each logged where it ran; every row names its node and CPU.
  int logs_found = 0;
  for (const auto& entry : fs::directory_iterator(sweep + "/logs")) {
    const std::string log = read_text(entry.path().string());
    EXPECT_NE(log.find("flax bench: shard "), std::string::npos) << log;
    ++logs_found;
  }
  EXPECT_EQ(logs_found, 4);
  for (const Row& row : merged) {
    EXPECT_EQ(row.node, flax::slurm::this_host().node);
    EXPECT_EQ(row.cpu_model, flax::slurm::this_host().cpu_model);
    ASSERT_FALSE(row.cpus.empty());
    EXPECT_EQ(row.cpus.find_first_not_of("0123456789"), std::string::npos)
        << "one CPU per run: " << row.cpus;
  }
}

TEST_F(SlurmCluster, ResumeResubmitsOnlyTheCancelledShard) {
  // A fake planner that solves at once, except for the first attempt at method m3 seed 1 (the
  // second run of shard 1), which hangs until the harness or Slurm kills it: shard 1 is then
  // surely still running, with one row written, when it is cancelled. Should the job's SIGTERM
  // reach only the `sleep` (the shell can outlive it), the script dies of SIGTERM itself, as a
  // real planner would, instead of going on to write a plan: that had made the test flaky.
  const std::string planner = dir_ + "/slow.sh";
  std::ofstream(planner) << "if [ \"$3 $4\" = 'm3 1' ] && mkdir " + dir_ + "/hung 2>/dev/null; "
                            "then sleep 60; kill -TERM $$; fi\nprintf '(move c0 c1)\\n' > \"$2\"\n"
                            "printf '{\"status\":\"solved\",\"total_seconds\":0.1}' > \"$1\"\n";
  const std::string sweep = dir_ + "/sweep";
  const std::string suite = " --suite " + dir_ + "/walk --method fake --seeds 2 --time-limit 30 "
                            "--first 1 --no-progress --planner-command '/bin/sh " + planner +
                            " {stats} {plan} {method} {seed}'";
  // walk_1 only: 2 runs (seeds 0, 1) per method; 4 methods -> 8 runs, 2 per shard.
  Result submitted = sh(flax() + " bench" + suite + " --method m2 m3 m4 --slurm --submit "
                        "--array-size 4 --out " + sweep);
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;
  const std::string first = read_text(sweep + "/submissions.jsonl");
  const std::string job = nlohmann::json::parse(first.substr(0, first.find('\n')))["job"];
  const std::string name = job_name(sweep);

  // Cancel task 1 while its second run hangs.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline &&
         (read_results(flax::slurm::shard_path(sweep, 1)).rows.empty() ||
          !fs::exists(dir_ + "/hung"))) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_EQ(sh("scancel " + job + "_1").exit_code, 0);
  wait_for(name);
  const size_t rows_before = read_results(flax::slurm::shard_path(sweep, 1)).rows.size();
  ASSERT_EQ(rows_before, 1u) << "task 1 should have been cancelled in its second run\n"
                             << logs(sweep);

  Result missing = sh(flax() + " bench --collect " + sweep);
  EXPECT_EQ(missing.exit_code, 3) << missing.output << logs(sweep);
  EXPECT_NE(missing.output.find("shard 1/4: " + std::to_string(2 - rows_before) + " of 2 runs "
                                "missing"),
            std::string::npos)
      << missing.output;
  for (int other : {0, 2, 3}) {
    EXPECT_EQ(missing.output.find("shard " + std::to_string(other) + "/4"), std::string::npos)
        << missing.output;
  }

  Result resumed = sh(flax() + " bench --collect " + sweep + " --resume");
  EXPECT_EQ(resumed.exit_code, 3) << resumed.output;  // still incomplete when it returns
  EXPECT_NE(resumed.output.find("resubmitted shards 1 as job array"), std::string::npos)
      << resumed.output;
  // The resubmission names array index 1 alone.
  const std::string submissions = read_text(sweep + "/submissions.jsonl");
  EXPECT_NE(submissions.rfind("\"array\":\"1\""), std::string::npos) << submissions;
  EXPECT_EQ(std::count(submissions.begin(), submissions.end(), '\n'), 2);
  wait_for(name);

  Result complete = sh(flax() + " bench --collect " + sweep);
  ASSERT_EQ(complete.exit_code, 0) << complete.output << logs(sweep);
  EXPECT_EQ(read_results(sweep + "/results.jsonl").rows.size(), 8u);
  // The resumed shard ran only what it lacked: no run twice.
  EXPECT_EQ(read_results(flax::slurm::shard_path(sweep, 1)).rows.size(), 2u);
}

}  // namespace
