// Durations and memory sizes on the command line (src/cli/options.hpp): the parser itself, and
// every subcommand that takes one, through the binary: accepted forms reach the command, bad
// ones are one line and exit 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli/options.hpp"
#include "cli_fixture.hpp"

namespace flax::testing_cli {
namespace {

using cli::parse_duration;
using cli::parse_megabytes;

TEST(Duration, FastDownwardForms) {
  EXPECT_EQ(parse_duration("30").value, 30.0);
  EXPECT_EQ(parse_duration("30s").value, 30.0);
  EXPECT_EQ(parse_duration("0.5").value, 0.5);
  EXPECT_EQ(parse_duration(".25s").value, 0.25);
  EXPECT_EQ(parse_duration("5m").value, 300.0);
  EXPECT_EQ(parse_duration("5min").value, 300.0);
  EXPECT_EQ(parse_duration("1h").value, 3600.0);
  EXPECT_EQ(parse_duration("1.5H").value, 5400.0);
  EXPECT_EQ(parse_duration("8760h").value, 8760.0 * 3600);
  EXPECT_EQ(parse_duration("0", /*allow_zero=*/true).value, 0.0);
}

TEST(Duration, RefusalsSayWhatIsExpected) {
  for (const char* bad : {"", "s", "-1", "+5", "1e3", "inf", "nan", "5x", "5 m", "1.2.3", "0x10",
                          "5mm", "0", "0.0s"}) {
    const auto parsed = parse_duration(bad);
    EXPECT_FALSE(parsed.value) << bad;
    EXPECT_NE(parsed.error.find("expected"), std::string::npos) << bad << ": " << parsed.error;
  }
  const auto huge = parse_duration(std::string(300, '9'));
  ASSERT_FALSE(huge.value);
  EXPECT_NE(huge.error.find("out of range"), std::string::npos) << huge.error;
  EXPECT_LT(huge.error.size(), 100u) << "the message quotes a short prefix, not 300 digits";
  EXPECT_FALSE(parse_duration("8761h").value);
}

TEST(Memory, FastDownwardForms) {
  EXPECT_EQ(parse_megabytes("512").value, 512);
  EXPECT_EQ(parse_megabytes("512M").value, 512);
  EXPECT_EQ(parse_megabytes("512m").value, 512);
  EXPECT_EQ(parse_megabytes("512MB").value, 512);
  EXPECT_EQ(parse_megabytes("4G").value, 4096);
  EXPECT_EQ(parse_megabytes("4GiB").value, 4096);
  EXPECT_EQ(parse_megabytes("1.5g").value, 1536);
  EXPECT_EQ(parse_megabytes("2T").value, 2 * 1024 * 1024);
  EXPECT_EQ(parse_megabytes("2048K").value, 2);
  EXPECT_EQ(parse_megabytes("1K").value, 1);  // rounded up to whole MiB
  EXPECT_EQ(parse_megabytes("0").value, 0);   // no limit
}

TEST(Memory, RefusalsSayWhatIsExpected) {
  for (const char* bad : {"", "G", "-1", "4X", "4 G", "1e9", "inf", "4GG", "4Gb2"}) {
    const auto parsed = parse_megabytes(bad);
    EXPECT_FALSE(parsed.value) << bad;
    EXPECT_NE(parsed.error.find("expected"), std::string::npos) << bad << ": " << parsed.error;
  }
  const auto huge = parse_megabytes(std::string(300, '9') + "G");
  ASSERT_FALSE(huge.value);
  EXPECT_NE(huge.error.find("out of range"), std::string::npos) << huge.error;
  EXPECT_LT(huge.error.size(), 100u);
  EXPECT_FALSE(parse_megabytes("1025T").value);
}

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

class Units : public CliTest {
 protected:
  // A usage error: exit 2 and exactly one short line naming the option.
  void ExpectUsage(const std::string& args, const std::string& option) {
    const Result run = flax(args);
    EXPECT_EQ(run.code, 2) << args << "\n" << run.err;
    EXPECT_EQ(count_lines(run.err), 1) << args << "\n" << run.err;
    EXPECT_NE(run.err.find(option), std::string::npos) << args << "\n" << run.err;
    EXPECT_LT(run.err.size(), 240u) << run.err;
  }
};

TEST_F(Units, PlanTakesDurationsAndSizes) {
  const std::string task =
      quote(write("d.pddl", kCorridorDomain)) + " " + quote(write("p.pddl", kCorridorProblem));
  for (const char* limit : {"30", "30s", "0.5", "5m", "1h"}) {
    const Result run = flax("plan " + task + " --time-limit " + limit + " --stats-json " +
                         quote(path("s.json")));
    ASSERT_EQ(run.code, 0) << limit << "\n" << run.err;
    const auto stats = nlohmann::json::parse(slurp(path("s.json")));
    EXPECT_EQ(stats["time_limit"].get<double>(), *parse_duration(limit).value) << limit;
  }
  for (const char* memory : {"4G", "512M", "2048"}) {
    const Result run = flax("plan " + task + " --memory-limit " + memory + " --stats-json " +
                         quote(path("s.json")));
    ASSERT_EQ(run.code, 0) << memory << "\n" << run.err;
    const auto stats = nlohmann::json::parse(slurp(path("s.json")));
    EXPECT_EQ(stats["memory_limit_mb"].get<int64_t>(), *parse_megabytes(memory).value);
    EXPECT_NE(run.err.find("memory limit " + std::to_string(*parse_megabytes(memory).value) +
                           " MB of address space"),
              std::string::npos)
        << run.err;
  }
  ExpectUsage("plan " + task + " --time-limit 5x", "--time-limit");
  ExpectUsage("plan " + task + " --time-limit 1e400", "--time-limit");
  ExpectUsage("plan " + task + " --time-limit 0", "--time-limit");
  ExpectUsage("plan " + task + " --time-limit -3", "--time-limit");
  ExpectUsage("plan " + task + " --time-limit " + std::string(300, '9'), "out of range");
  ExpectUsage("plan " + task + " --memory-limit 4X", "--memory-limit");
  ExpectUsage("plan " + task + " --memory-limit " + std::string(300, '9'), "out of range");
  ExpectUsage("plan " + task + " --memory-limit 99999999999999999999999999", "out of range");
  ExpectUsage("plan " + task + " --no-such-option", "--no-such-option");
  // Counts: no 300-digit bound in the message, no silent overflow.
  ExpectUsage("plan " + task + " --node-limit -5", "expected a whole number");
  ExpectUsage("plan " + task + " --node-limit 99999999999999999999999", "--node-limit");
  ExpectUsage("plan " + task + " --seed -1", "--seed");
  ExpectUsage("render " + quote(source("data/examples/mazenamo_10x10.pddl")) + " --out " +
                  quote(path("x.png")) + " --step -1",
              "--step");
}

TEST_F(Units, BenchBudgetsAndMemoryCap) {
  std::filesystem::create_directories(path("suite"));
  write("suite/domain.pddl", kCorridorDomain);
  write("suite/p1.pddl", kCorridorProblem);
  const std::string common = "bench --suite " + quote(path("suite")) + " --method pure --out " +
                             quote(path("r.jsonl"));
  // --dry-run lists each row with its budget in seconds.
  Result run = flax(common + " --time-limit 2m --dry-run");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("\tpure\t0\t120\ttodo"), std::string::npos) << run.out;
  run = flax(common + " --budget " + quote(path("suite")) + "=1.5m --dry-run");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("\t90\ttodo"), std::string::npos) << run.out;
  ExpectUsage(common + " --time-limit 2x --dry-run", "--time-limit");
  ExpectUsage(common + " --budget suite=soon --dry-run", "--budget");
  ExpectUsage(common + " --grace forever --dry-run", "--grace");
  ExpectUsage(common + " --memory-limit lots --dry-run", "--memory-limit");

  // --memory-limit 1G reaches each run as a 1 GiB address-space cap, the same quantity
  // `flax plan --memory-limit 1G` caps: the fake planner reports its `ulimit -v` (KiB).
  write("fake.sh", "printf '{\"status\":\"error\",\"detail\":\"ulimit %s\"}' \"$(ulimit -v)\" "
                   "> \"$1\"\n");
  run = flax(common + " --memory-limit 1G --time-limit 5 --no-progress --planner-command " +
             quote("/bin/sh " + path("fake.sh") + " {stats}"));
  ASSERT_EQ(run.code, 0) << run.err;
  const auto row = nlohmann::json::parse(slurp(path("r.jsonl")));
  EXPECT_EQ(row["error"], "ulimit 1048576") << row.dump();
}

TEST_F(Units, TrainAndMazenamoTakeDurations) {
  ExpectUsage("train --domain " + quote(source("data/domains/mazenamo.pddl")) +
                  " --problems " + quote(source("data/examples")) + " --out " +
                  quote(path("m.json")) + " --time-cap 2minutes",
              "--time-cap");
  Result run = flax("mazenamo generate --size 6 --count 1 --seed 1 --no-solve --quiet --cap 1h "
                 "--min-time 0 --thresholds 1s,0.5m,1h --out " + quote(path("set")));
  EXPECT_EQ(run.code, 0) << run.err;
  ExpectUsage("mazenamo generate --size 6 --count 1 --seed 1 --cap 1y --out " +
                  quote(path("set2")),
              "--cap");
  ExpectUsage("mazenamo generate --size 6 --count 1 --seed 1 --thresholds 1,2,x --out " +
                  quote(path("set3")),
              "--thresholds");
  run = flax("mazenamo time " + quote(source("data/examples/mazenamo_10x10.pddl")) + " --cap 1m");
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("\tsolved\t"), std::string::npos) << run.out;
  ExpectUsage("mazenamo time " + quote(source("data/examples/mazenamo_10x10.pddl")) +
                  " --cap 1e9",
              "--cap");
}

}  // namespace
}  // namespace flax::testing_cli
