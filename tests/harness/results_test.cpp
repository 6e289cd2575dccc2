#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/test_util.hpp"
#include "flax/harness.hpp"
#include "flax/errors.hpp"
#include "flax/run_record.hpp"

namespace flax::harness {
namespace {

using testing::make_row;
using testing::make_step;
using testing::ScratchDir;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

Row full_row() {
  Row row = make_row("10x10_easy", "mazenamo_problem_3.pddl", "ploi+comp", 2, 5, true, 1.25);
  row.plan_length = 17;
  row.plan_cost = 17;
  row.objects_total = 412;
  row.steps = {make_step(StepKind::kPloi, 40, 0.81, 0.2, 0.05, SearchStatus::kUnsolvable),
               make_step(StepKind::kComplement, 55, std::nullopt, 0.9, std::nullopt,
                         SearchStatus::kSolved)};
  row.peak_memory_kb = 51234;
  row.exit_code = 0;
  row.harness_overhead_s = 0.004;
  row.cpu_s = 1.1;
  row.model = "models/m2.json";
  row.commit = "0ba7492-dirty";
  row.error = "tab\there \"quoted\" \xff invalid utf-8";
  return row;
}

TEST(Rows, JsonRoundTripKeepsEveryField) {
  Row row = full_row();
  std::string line = row_to_json(row);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  Row back = row_from_json(line, "x");
  EXPECT_EQ(back.key(), row.key());
  EXPECT_EQ(back.budget, row.budget);
  EXPECT_EQ(back.status, row.status);
  EXPECT_EQ(back.solved, row.solved);
  EXPECT_EQ(back.time_s, row.time_s);
  EXPECT_EQ(back.planner_time_s, row.planner_time_s);
  EXPECT_EQ(back.plan_length, 17);
  EXPECT_EQ(back.plan_cost, 17);
  EXPECT_EQ(back.objects_total, 412);
  ASSERT_EQ(back.steps.size(), 2u);
  EXPECT_EQ(back.steps[0].step, StepKind::kPloi);
  EXPECT_EQ(back.steps[0].objects, 40);
  EXPECT_EQ(back.steps[0].threshold, 0.81);
  EXPECT_EQ(back.steps[1].threshold, std::nullopt);
  EXPECT_EQ(back.steps[0].ground_seconds, 0.05);
  EXPECT_EQ(back.steps[1].ground_seconds, std::nullopt);
  EXPECT_EQ(back.steps[1].status, SearchStatus::kSolved);
  EXPECT_EQ(back.peak_memory_kb, 51234);
  EXPECT_EQ(back.exit_code, 0);
  EXPECT_EQ(back.harness_overhead_s, 0.004);
  EXPECT_EQ(back.cpu_s, 1.1);
  EXPECT_EQ(back.model, "models/m2.json");
  EXPECT_EQ(back.commit, "0ba7492-dirty");
  // Invalid UTF-8 from a child's stderr is replaced, not a reason to lose the row.
  EXPECT_EQ(back.error, "tab\there \"quoted\" \xEF\xBF\xBD invalid utf-8");
  // Serialising the parsed row gives the same line.
  Row clean = row;
  clean.error = "plain";
  EXPECT_EQ(row_to_json(row_from_json(row_to_json(clean), "x")), row_to_json(clean));
}

TEST(Rows, BadRowsNameTheirPlace) {
  try {
    row_from_json(R"({"suite":"s","task":"t","method":"m","seed":0})", "results.jsonl:7");
    FAIL();
  } catch (const FlaxError& e) {
    EXPECT_NE(std::string(e.what()).find("results.jsonl:7"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("budget"), std::string::npos) << e.what();
  }
  EXPECT_THROW(row_from_json("{not json", "f:1"), FlaxError);
  EXPECT_THROW(row_from_json("[1,2]", "f:1"), FlaxError);
  EXPECT_THROW(row_from_json(R"({"suite":1})", "f:1"), FlaxError);
}

TEST(ResultsFile, WriterAppendsOneLinePerRowAndReaderReadsThemBack) {
  ScratchDir dir;
  std::string path = dir.file("r.jsonl");
  {
    ResultsWriter writer(path);
    writer.append(full_row());
    writer.append(make_row("s", "p2", "pure", 0, 5, false, 5));
  }
  {
    ResultsWriter writer(path);  // reopening appends
    writer.append(make_row("s", "p3", "pure", 0, 5, true, 1));
  }
  ResultsFile file = read_results(path);
  EXPECT_TRUE(file.warnings.empty());
  EXPECT_FALSE(file.truncated_tail);
  ASSERT_EQ(file.rows.size(), 3u);
  EXPECT_EQ(file.rows[0].key(), full_row().key());
  EXPECT_EQ(file.rows[2].task, "p3");
  EXPECT_EQ(file.good_bytes, static_cast<int64_t>(slurp(path).size()));
}

TEST(ResultsFile, MissingFileIsEmpty) {
  ResultsFile file = read_results("/nonexistent/flax/results.jsonl");
  EXPECT_TRUE(file.rows.empty());
  EXPECT_TRUE(file.warnings.empty());
}

TEST(ResultsFile, TruncatedLastLineIsIgnoredAndCutByTheNextWriter) {
  ScratchDir dir;
  std::string path = dir.file("r.jsonl");
  std::string first = row_to_json(make_row("s", "p1", "pure", 0, 5, true, 1)) + "\n";
  std::string second = row_to_json(make_row("s", "p2", "pure", 0, 5, true, 2));
  dir.write("r.jsonl", first + second.substr(0, second.size() / 2));
  ResultsFile file = read_results(path);
  EXPECT_TRUE(file.truncated_tail);
  ASSERT_EQ(file.rows.size(), 1u);
  EXPECT_EQ(file.good_bytes, static_cast<int64_t>(first.size()));
  ASSERT_EQ(file.warnings.size(), 1u);
  EXPECT_NE(file.warnings[0].find("r.jsonl:2"), std::string::npos) << file.warnings[0];
  {
    ResultsWriter writer(path);
    writer.append(make_row("s", "p2", "pure", 0, 5, true, 2));
  }
  EXPECT_EQ(slurp(path), first + second + "\n");
}

TEST(ResultsFile, GarbledMiddleLineIsSkippedWithItsLineNumber) {
  ScratchDir dir;
  std::string good = row_to_json(make_row("s", "p1", "pure", 0, 5, true, 1)) + "\n";
  dir.write("r.jsonl", good + "{\"suite\": garbage}\n\n" + good);
  ResultsFile file = read_results(dir.file("r.jsonl"));
  EXPECT_EQ(file.rows.size(), 2u);
  ASSERT_EQ(file.warnings.size(), 1u);
  EXPECT_NE(file.warnings[0].find("r.jsonl:2"), std::string::npos) << file.warnings[0];
  EXPECT_FALSE(file.truncated_tail);
}

void write_gzip(const std::string& path, const std::string& text) {
  gzFile file = gzopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  ASSERT_EQ(gzwrite(file, text.data(), static_cast<unsigned>(text.size())),
            static_cast<int>(text.size()));
  ASSERT_EQ(gzclose(file), Z_OK);
}

TEST(ResultsFile, GzippedFileReadsLikeThePlainOne) {
  ScratchDir dir;
  const std::string text = row_to_json(full_row()) + "\n" +
                           row_to_json(make_row("s", "t", "pure", 0, 5, false, 5)) + "\n";
  dir.write("r.jsonl", text);
  write_gzip(dir.file("r.jsonl.gz"), text);
  EXPECT_FALSE(is_gzip_file(dir.file("r.jsonl")));
  EXPECT_TRUE(is_gzip_file(dir.file("r.jsonl.gz")));
  ResultsFile plain = read_results(dir.file("r.jsonl"));
  ResultsFile zipped = read_results(dir.file("r.jsonl.gz"));
  ASSERT_EQ(zipped.rows.size(), 2u);
  EXPECT_TRUE(zipped.warnings.empty());
  for (size_t i = 0; i < 2; ++i) EXPECT_EQ(row_to_json(zipped.rows[i]), row_to_json(plain.rows[i]));
  // Appending plain text to an archive would corrupt it.
  EXPECT_THROW(ResultsWriter(dir.file("r.jsonl.gz")), FlaxError);
}

TEST(ResultsFile, TruncatedGzipIsAnErrorNotAPartialReport) {
  ScratchDir dir;
  std::string text;
  for (int i = 0; i < 200; ++i) {
    std::string task = "t";
    task += std::to_string(i);
    text += row_to_json(make_row("s", task, "pure", 0, 5, true, 1));
    text += '\n';
  }
  write_gzip(dir.file("r.jsonl.gz"), text);
  const std::string whole = slurp(dir.file("r.jsonl.gz"));
  dir.write("cut.jsonl.gz", whole.substr(0, whole.size() / 2));
  try {
    read_results(dir.file("cut.jsonl.gz"));
    FAIL() << "a truncated archive was read";
  } catch (const FlaxError& e) {
    EXPECT_EQ(e.code(), ExitCode::kBadInput);
    EXPECT_NE(std::string(e.what()).find("damaged gzip file"), std::string::npos) << e.what();
  }
}

// The shipped results (docs/results/*.jsonl.gz) are the compatibility fixture of the row schema:
// every line of every file still reads.
TEST(ResultsFile, ShippedResultsStillRead) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(FLAX_SOURCE_DIR "/docs/results")) {
    if (entry.path().string().size() < 9 ||
        entry.path().string().substr(entry.path().string().size() - 9) != ".jsonl.gz") {
      continue;
    }
    ++files;
    const std::string path = entry.path().string();
    ResultsFile file = read_results(path);
    EXPECT_TRUE(file.warnings.empty()) << path << ": " << file.warnings.front();
    EXPECT_FALSE(file.rows.empty()) << path;
    int64_t with_steps = 0;
    for (const Row& row : file.rows) with_steps += row.steps.empty() ? 0 : 1;
    EXPECT_GT(with_steps, 0) << path;
  }
  EXPECT_GE(files, 1);
}

// The record: what the writer writes, the reader reads back, field for field.
TEST(RunRecord, JsonRoundTrip) {
  RunRecord record;
  record.status = RunStatus::kSolved;
  record.exit_code = 0;
  record.method = "flax";
  record.model = "data/models/mazenamo.json";
  record.search = "lama-first";
  record.total_seconds = 0.5;
  record.plan_length = 12;
  record.plan_cost = 12;
  record.plan_valid = true;
  record.objects_total = 80;
  StepRecord step = make_step(StepKind::kPloi, 20, 0.81, 0.25, 0.125, SearchStatus::kSolved);
  step.started_at = 0.1;
  step.plan_valid_on_full = true;
  step.operators = 300;
  step.expansions = 42;
  step.work = 4200;
  step.goal_dead_ends = 17;
  step.added = std::vector<AddedObject>{{"robot", "goal"}, {"box3", "score 0.930"}};
  record.steps = {step};
  record.grounding = GroundingRecord{1, 2, 3, 4, 5, 6, 0.5};
  record.search_stats = SearchRecord{7, 8, 9, 10, 0.25, 11, 0.125, 12, 13};
  EXPECT_EQ(nlohmann::json(record)["search_stats"]["initial_h"], 11);
  EXPECT_EQ(nlohmann::json(record)["search_stats"]["work"], 12);
  EXPECT_EQ(nlohmann::json(record)["search_stats"]["goal_dead_ends"], 13);
  EXPECT_EQ(nlohmann::json(record)["steps"][0]["work"], 4200);
  EXPECT_EQ(nlohmann::json(record)["steps"][0]["goal_dead_ends"], 17);
  {
    // Left out when none were dropped (every search without the pruning).
    RunRecord plain = record;
    plain.search_stats->goal_dead_ends = 0;
    plain.steps[0].goal_dead_ends.reset();
    EXPECT_FALSE(nlohmann::json(plain)["search_stats"].contains("goal_dead_ends"));
    EXPECT_FALSE(nlohmann::json(plain)["steps"][0].contains("goal_dead_ends"));
  }
  record.detail = "why";
  record.commit = "abc123";
  const nlohmann::json json = record;
  EXPECT_EQ(json["status"], "solved");
  EXPECT_TRUE(json["time_limit"].is_null());
  EXPECT_EQ(json["steps"][0]["step"], "ploi");
  EXPECT_EQ(json["steps"][0]["added"][1]["reason"], "score 0.930");
  const RunRecord back = run_record_from_json(nlohmann::json::parse(json.dump()));
  EXPECT_EQ(nlohmann::json(back), json);
}

TEST(RunRecord, BadFieldsNameTheirPath) {
  auto message = [](const std::string& text) -> std::string {
    try {
      run_record_from_json(nlohmann::json::parse(text));
    } catch (const FlaxError& e) {
      EXPECT_EQ(e.code(), ExitCode::kBadInput);
      return e.what();
    }
    return "(accepted)";
  };
  EXPECT_EQ(message(R"({"exit_code":0})"), "status: missing");
  EXPECT_EQ(message(R"({"status":"happy"})"),
            "status: unknown status \"happy\", expected one of solved, unsolvable, exhausted, "
            "time-limit, memory-limit, node-limit, error");
  // The harness's own statuses never come from a planner.
  EXPECT_NE(message(R"({"status":"crash"})").find("unknown status \"crash\""),
            std::string::npos);
  EXPECT_EQ(message(R"({"status":"solved","total_seconds":"fast"})"),
            "total_seconds: expected a number");
  EXPECT_EQ(message(R"({"status":"solved","steps":[{"step":"full","status":"solved"},)"
                    R"({"step":"full","status":"solved","seconds":"x"}]})"),
            "steps[1].seconds: expected a number");
  EXPECT_NE(message(R"({"status":"solved","steps":[{"step":"warp","status":"solved"}]})")
                .find("steps[0].step: unknown step \"warp\", expected one of ploi, relax, "),
            std::string::npos);
  // What older writers left out is not an error.
  EXPECT_EQ(message(R"({"status":"error","exit_code":33})"), "(accepted)");
}

}  // namespace
}  // namespace flax::harness
