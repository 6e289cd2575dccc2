// The limits of `flax plan` seen from outside, as a controller or the harness sees them
// (docs/hardening.md): a task that cannot be solved within its budget ends soon after the
// budget with exit 23, its result line and its stats file; a task whose grounding does not fit
// in --memory-limit ends with exit 22 and a message instead of being killed. The overrun is
// asserted loosely here (the machine running the tests may be loaded); `flax bench` and
// bench/process_budget measure it precisely.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "cli_fixture.hpp"

namespace flax::testing_cli {
namespace {

// The shipped 15x15 example: the full task (method pure) takes seconds to solve, far more than
// the budgets below.
const char* kTask = " data/domains/mazenamo.pddl data/examples/mazenamo_15x15.pddl";

class Limits : public CliTest {
 protected:
  // `flax plan` from the source tree, timed around the whole process.
  Result plan(const std::string& options, double* wall_seconds) {
    const auto start = std::chrono::steady_clock::now();
    Result run =
        flax_in(FLAX_SOURCE_DIR, std::string("plan") + kTask + " --method pure --quiet " + options);
    *wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return run;
  }
};

TEST_F(Limits, ATaskThatCannotBeSolvedInTimeEndsAtItsBudget) {
  double wall = 0;
  Result run = plan("--time-limit 0.3 --stats-json " + quote(path("stats.json")), &wall);
  ASSERT_EQ(run.code, 23) << run.err;
  EXPECT_NE(run.err.find("flax plan: time-limit after "), std::string::npos) << run.err;
  EXPECT_EQ(count_lines(run.err), 1) << run.err;
  EXPECT_NE(slurp(path("stats.json")).find("\"status\": \"time-limit\""), std::string::npos);
  // Loose: the process boundary is held to 20 ms at p99 on an idle machine (docs/hardening.md);
  // a shared test machine can delay the exit itself.
  EXPECT_LT(wall, 0.3 + 0.5) << "wall " << wall << " s for a 0.3 s budget";
  EXPECT_GT(wall, 0.2) << "stopped long before its budget";
}

// A search that runs into its time limit reports how far it got: blind A* on woodworking p03
// (grounded in a millisecond, far more states than a second holds) writes its expansions to the
// stats file whether the engine stops itself or the budget guard has to end the process (then
// with the running search's counters). Before the eighth session the file had zeros whenever
// the guard fired, which a loaded machine made common.
TEST_F(Limits, ATimeLimitedSearchWritesItsExpansions) {
  double wall = 0;
  const auto start = std::chrono::steady_clock::now();
  Result run = flax_in(FLAX_SOURCE_DIR,
                       "plan tests/data/ipc/woodworking-opt08-strips/domain.pddl "
                       "tests/data/ipc/woodworking-opt08-strips/p03.pddl --method pure --quiet "
                       "--search astar-blind --time-limit 1 --stats-json " +
                           quote(path("stats.json")));
  wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(run.code, 23) << run.err;
  const std::string stats = slurp(path("stats.json"));
  EXPECT_NE(stats.find("\"status\": \"time-limit\""), std::string::npos) << stats;
  EXPECT_EQ(stats.find("\"expansions\": 0,"), std::string::npos) << stats;
  EXPECT_NE(stats.find("\"expansions\": "), std::string::npos) << stats;
  EXPECT_LT(wall, 1.0 + 0.5) << "wall " << wall << " s for a 1 s budget";
}

TEST_F(Limits, GroundingBeyondTheMemoryLimitEndsWithExit22AndAMessage) {
#if defined(FLAX_SANITIZED)
  GTEST_SKIP() << "RLIMIT_AS (--memory-limit) cannot apply under AddressSanitizer, which "
                  "reserves terabytes of address space";
#else
  double wall = 0;
  Result run = plan("--memory-limit 60 --stats-json " + quote(path("stats.json")), &wall);
  ASSERT_EQ(run.code, 22) << run.err;
  EXPECT_EQ(count_lines(run.err), 1) << run.err;
  EXPECT_NE(run.err.find("flax plan: memory-limit after "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("(limit 60 MB)"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("memory ran out while grounding"), std::string::npos) << run.err;
  EXPECT_NE(slurp(path("stats.json")).find("\"status\": \"memory-limit\""), std::string::npos);
#endif
}

}  // namespace
}  // namespace flax::testing_cli
