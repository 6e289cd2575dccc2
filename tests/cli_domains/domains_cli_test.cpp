// The command line for SokomindPlus and DifficultLogistics: `flax plan` picks flax with the
// domain's model and rules; `flax generate` is deterministic and writes the reference layout;
// `flax render` draws SokomindPlus tasks and plays plans.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace flax::testing_cli {
namespace {

class DomainsCli : public CliTest {};

// The first task (by name) a generated level holds, without its extension.
std::string first_task(const std::string& level_dir) {
  std::vector<std::string> tasks;
  for (const auto& entry : std::filesystem::directory_iterator(level_dir)) {
    const std::string name = entry.path().filename().string();
    if (name.ends_with(".pddl") && name != "domain.pddl") tasks.push_back(entry.path().string());
  }
  EXPECT_FALSE(tasks.empty()) << level_dir;
  if (tasks.empty()) return level_dir + "/none";
  std::sort(tasks.begin(), tasks.end());
  return tasks[0].substr(0, tasks[0].size() - 5);
}

TEST_F(DomainsCli, PlanPicksFlaxWithEachDomainsModelAndRulesAndValidates) {
  const std::string soko = path("soko");
  const Result gen = flax("generate --domain sokomindplus --size 6 --count 3 --seed 4 --out " +
                          quote(soko) + " --thresholds 5,10,15 --cap 20 --quiet");
  ASSERT_EQ(gen.code, 0) << gen.err;
  const std::string task = first_task(soko + "/easy") + ".pddl";
  const Result plan =
      flax("plan " + quote(source("data/domains/sokomindplus.pddl")) + " " + quote(task) +
           " --time-limit 60 --threads 1 --plan-file " + quote(path("soko.plan")));
  ASSERT_EQ(plan.code, 0) << plan.err;
  EXPECT_NE(
      plan.err.find("flax plan: method flax (the full task alongside from step 1: the "
                    "domain's default); model " + source("data/models/sokomindplus.json") +
                    "; rules " + source("data/rules/sokomindplus_relaxation_rules_1.json")),
      std::string::npos)
      << plan.err;
  const Result valid = flax("validate " + quote(source("data/domains/sokomindplus.pddl")) + " " +
                            quote(task) + " " + quote(path("soko.plan")));
  EXPECT_EQ(valid.code, 0) << valid.out << valid.err;

  const std::string logistics = path("logistics");
  ASSERT_EQ(flax("generate --domain difficultlogistics --count 2 --seed 4 --no-solve --out " +
                 quote(logistics))
                .code,
            0);
  const Result dl =
      flax("plan " + quote(source("data/domains/difficultlogistics.pddl")) + " " +
           quote(logistics + "/generated/difficultlogistics_problem_0.pddl") + " --time-limit 60");
  EXPECT_NE(dl.err.find("flax plan: method flax; model " +
                        source("data/models/difficultlogistics.json") + "; rules " +
                        source("data/rules/difficultlogistics_relaxation_rules_1_corrected.json")),
            std::string::npos)
      << dl.err;
  // Solved, or honestly out of time on a busy machine; never a wrong plan.
  EXPECT_TRUE(dl.code == 0 || dl.code == 23) << dl.code << dl.err;
}

TEST_F(DomainsCli, PlanRunsTheFullTaskAlongsideOnSokomindPlusOnlyByDefault) {
  // SokomindPlus's default (DomainDefaults::full_task_alongside and full_task_from_step1: the
  // full task beside the whole pipeline), for flax; `--full-task` wins;
  // MazeNamo and DifficultLogistics keep MethodOptions' own default (after).
  const std::string soko = path("soko");
  const Result gen = flax("generate --domain sokomindplus --size 6 --count 3 --seed 4 --out " +
                          quote(soko) + " --thresholds 5,10,15 --cap 20 --quiet");
  ASSERT_EQ(gen.code, 0) << gen.err;
  const std::string domain = quote(source("data/domains/sokomindplus.pddl"));
  const std::string task = quote(first_task(soko + "/easy") + ".pddl");
  const std::string note = "(the full task alongside";
  // The method alone (--threads 1): in a portfolio the pure member is the full task already.
  const Result by_default = flax("plan " + domain + " " + task + " --time-limit 60 --threads 1");
  EXPECT_TRUE(by_default.code == 0 || by_default.code == 23) << by_default.err;
  EXPECT_NE(by_default.err.find("method flax " + note + " from step 1: the domain's default); "
                                "model"),
            std::string::npos)
      << by_default.err;
  const Result last_step =
      flax("plan " + domain + " " + task + " --time-limit 60 --threads 1 --full-task alongside");
  EXPECT_TRUE(last_step.code == 0 || last_step.code == 23) << last_step.err;
  EXPECT_NE(last_step.err.find("method flax " + note + " the last pruned step); model"),
            std::string::npos)
      << last_step.err;
  const Result after = flax("plan " + domain + " " + task + " --time-limit 60 --full-task after");
  EXPECT_TRUE(after.code == 0 || after.code == 23) << after.err;
  EXPECT_NE(after.err.find("flax plan: method flax; model"), std::string::npos) << after.err;
  EXPECT_EQ(after.err.find(note), std::string::npos) << after.err;
  // Only flax gets the domain's default (the baselines keep MethodOptions' own).
  for (const char* method : {"pure", "ploi", "ploi+comp"}) {
    const Result other =
        flax("plan " + domain + " " + task + " --time-limit 60 --method " + method);
    EXPECT_EQ(other.err.find(note), std::string::npos) << method << other.err;
  }
  const Result faithful = flax("plan " + domain + " " + task + " --time-limit 60 --no-fallback");
  EXPECT_EQ(faithful.err.find(note), std::string::npos) << faithful.err;
  const Result portfolio = flax("plan " + domain + " " + task + " --time-limit 60 --threads 2");
  EXPECT_EQ(portfolio.err.find(note), std::string::npos) << portfolio.err;
  const Result bad = flax("plan " + domain + " " + task + " --full-task sideways");
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find("--full-task"), std::string::npos) << bad.err;
  const Result weighted =
      flax("plan " + domain + " " + task + " --time-limit 60 --threads 1 --full-task-weight 2");
  EXPECT_EQ(weighted.code, 0) << weighted.err;
  EXPECT_NE(weighted.err.find(note), std::string::npos) << weighted.err;
  const Result bad_weight = flax("plan " + domain + " " + task + " --full-task-weight 0");
  EXPECT_EQ(bad_weight.code, 2) << bad_weight.err;
  EXPECT_NE(bad_weight.err.find("--full-task-weight"), std::string::npos) << bad_weight.err;
  const Result bad_share = flax("plan " + domain + " " + task + " --last-round-share 0");
  EXPECT_EQ(bad_share.code, 2) << bad_share.err;
  EXPECT_NE(bad_share.err.find("--last-round-share"), std::string::npos) << bad_share.err;

  const std::string maze_domain = quote(source("data/domains/mazenamo.pddl"));
  const std::string maze = quote(source("data/examples/mazenamo_10x10.pddl"));
  const Result mazenamo = flax("plan " + maze_domain + " " + maze + " --time-limit 60");
  ASSERT_EQ(mazenamo.code, 0) << mazenamo.err;
  EXPECT_NE(mazenamo.err.find("flax plan: method flax; model"), std::string::npos)
      << mazenamo.err;
  EXPECT_EQ(mazenamo.err.find(note), std::string::npos) << mazenamo.err;
  const Result asked =
      flax("plan " + maze_domain + " " + maze + " --time-limit 60 --threads 1 --full-task alongside");
  ASSERT_EQ(asked.code, 0) << asked.err;
  EXPECT_NE(asked.err.find("method flax " + note + " the last pruned step); model"),
            std::string::npos)
      << asked.err;

  const std::string logistics = path("logistics");
  ASSERT_EQ(flax("generate --domain difficultlogistics --count 1 --seed 4 --no-solve --out " +
                 quote(logistics))
                .code,
            0);
  const Result dl =
      flax("plan " + quote(source("data/domains/difficultlogistics.pddl")) + " " +
           quote(logistics + "/generated/difficultlogistics_problem_0.pddl") + " --time-limit 60");
  EXPECT_NE(dl.err.find("flax plan: method flax; model"), std::string::npos) << dl.err;
  EXPECT_EQ(dl.err.find(note), std::string::npos) << dl.err;
}

TEST_F(DomainsCli, GenerateIsTheSameTwiceAndRefusesBadOptions) {
  for (const char* run : {"a", "b"}) {
    ASSERT_EQ(flax("generate --domain difficultlogistics --count 3 --seed 9 --no-solve --quiet "
                   "--out " +
                   quote(path(run)))
                  .code,
              0);
  }
  for (int i = 0; i < 3; ++i) {
    const std::string name = "/generated/difficultlogistics_problem_" + std::to_string(i) + ".pddl";
    EXPECT_EQ(slurp(path("a") + name), slurp(path("b") + name)) << name;
    EXPECT_FALSE(slurp(path("a") + name).empty());
  }
  const Result bad = flax("generate --domain blocks --count 1 --seed 0 --out " + quote(path("c")));
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--domain blocks: expected sokomindplus or difficultlogistics"),
            std::string::npos)
      << bad.err;
  const Result size =
      flax("generate --domain sokomindplus --size 3 --count 1 --seed 0 --out " + quote(path("d")));
  EXPECT_EQ(size.code, 2);
  EXPECT_NE(size.err.find("--size 3: expected 4 to 64"), std::string::npos) << size.err;
}

TEST_F(DomainsCli, GenerateReferenceProfileIsTheSameTwiceAndKeepsTooHardTasks) {
  for (const char* run : {"ra", "rb"}) {
    ASSERT_EQ(flax("generate --domain sokomindplus --profile reference --size 12 --count 3 "
                   "--seed 9 --no-solve --quiet --out " +
                   quote(path(run)))
                  .code,
              0);
  }
  ASSERT_EQ(flax("generate --domain sokomindplus --size 12 --count 3 --seed 9 --no-solve --quiet "
                 "--out " +
                 quote(path("rc")))
                .code,
            0);
  for (int i = 0; i < 3; ++i) {
    const std::string name = "/generated/sokomindplus_problem_" + std::to_string(i) + ".pddl";
    EXPECT_EQ(slurp(path("ra") + name), slurp(path("rb") + name)) << name;
    EXPECT_NE(slurp(path("ra") + name), slurp(path("rc") + name)) << name;  // classic differs
  }
  const Result bad = flax("generate --domain sokomindplus --profile hard --count 1 --seed 0 --out " +
                          quote(path("rd")));
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--profile hard: expected classic or reference"), std::string::npos)
      << bad.err;
  // A cap no search meets: every task reaches it; --keep-too-hard writes them to too-hard/.
  const Result kept = flax(
      "generate --domain difficultlogistics --profile reference --count 2 --seed 9 --quiet "
      "--cap 0.000001 --thresholds 0.000001,0.000001,0.000001 --keep-too-hard --out " +
      quote(path("re")));
  ASSERT_EQ(kept.code, 0) << kept.err;
  EXPECT_NE(kept.out.find("too-hard 2"), std::string::npos) << kept.out;
  EXPECT_FALSE(slurp(path("re") + "/too-hard/difficultlogistics_problem_0.pddl").empty());
  EXPECT_FALSE(slurp(path("re") + "/too-hard/domain.pddl").empty());
}

TEST_F(DomainsCli, GenerateDropsTheSokomindPlusTasksItProvesDead) {
  // The calibrated 18x18 suite's task 3 (seed 21): its goal box b49 can only be pushed into a
  // corner (docs/results/domains-calibrated.md, ninth session). A cap no search meets keeps the
  // others as too hard without solving them; the proof needs no search.
  const Result run = flax(
      "generate --domain sokomindplus --profile reference --size 18 --count 4 --seed 21 "
      "--cap 0.000001 --thresholds 0.000001,0.000001,0.000001 --keep-too-hard --out " +
      quote(path("dead")));
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("too-hard 3; discarded: unsolved 1"), std::string::npos) << run.out;
  EXPECT_NE(run.err.find("sokomindplus_problem_3: unsolved"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("goal box b49 at p289 cannot reach its goal p182"), std::string::npos)
      << run.err;
  EXPECT_NE(slurp(path("dead") + "/manifest.tsv").find("\tunsolved\t"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(path("dead") + "/too-hard/sokomindplus_problem_3.pddl"));
  EXPECT_TRUE(std::filesystem::exists(path("dead") + "/too-hard/sokomindplus_problem_2.pddl"));
}

TEST_F(DomainsCli, RenderDrawsASokomindPlusTaskAndPlaysAPlan) {
  ASSERT_EQ(flax("generate --domain sokomindplus --size 6 --count 2 --seed 4 --out " +
                 quote(path("s")) + " --thresholds 5,10,15 --cap 20 --quiet")
                .code,
            0);
  const std::string stem = first_task(path("s") + "/easy");
  const std::string task = stem + ".pddl";
  const Result svg = flax("render " + quote(task) + " --out " + quote(path("t.svg")));
  ASSERT_EQ(svg.code, 0) << svg.err;
  EXPECT_NE(slurp(path("t.svg")).find("<title>robot r</title>"), std::string::npos);
  const Result html = flax("render " + quote(task) + " --plan " + quote(stem + ".plan") +
                           " --out " + quote(path("t.html")));
  ASSERT_EQ(html.code, 0) << html.err;
  EXPECT_NE(slurp(path("t.html")).find("id=\"f1\""), std::string::npos);
  const Result png = flax("render " + quote(task) + " --out " + quote(path("t.png")));
  EXPECT_EQ(png.code, 2);
  EXPECT_NE(png.err.find(".svg (the grid) or .html (the plan player)"), std::string::npos);
}

}  // namespace
}  // namespace flax::testing_cli
